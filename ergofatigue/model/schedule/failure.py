"""From a rested start: the first cycle in which capacity falls below the load and when, and
capacity at each bout of the first cycles.

Both evaluate (C) of :mod:`ergofatigue.model.schedule.cycle`, capacity at the start and end of
the work bout of cycle n, exactly and without iterating over cycles.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ergofatigue.model.fatigue import K_PER_MIN, R_PER_MIN, RecoveryMode
from ergofatigue.model.schedule.cycle import (
    _bout,
    _crossing_s,
    _Cycle,
    _cycle,
    _divide,
    _select,
    _shape,
    _steady,
    _times,
)


def first_failure(
    work_s,
    rest_s,
    load_nm,
    strength_nm,
    *,
    mode: RecoveryMode = "switch",
    k_per_min=K_PER_MIN,
    r_per_min=R_PER_MIN,
):
    """First cycle in which capacity falls strictly below the load, and when, from a rested start.

    By (C) of :mod:`~ergofatigue.model.schedule.cycle`, E_n - F*_end = a·(MVC - F*)·(a·b)^(n-1)
    =: D·q^(n-1), so with excess X = L - F*_end > 0 the first failing cycle is the least n with
    D·q^(n-1) < X, n = floor(ln(D/X) / (λ_w·T_w + R·T_r)) + 2 (or 1 when E_1 < L). The
    candidates n - 1, n and n + 1 are checked with (C) itself, so rounding in the logarithm cannot
    shift the answer.
    Within the failing bout capacity reaches L after t = ln((F_n - E_w)/(L - E_w)) / λ_w
    (Eq. 2 in switch mode), 0 when F_n ≤ L already (L ≥ MVC in the first cycle).

    Parameters as in :func:`~ergofatigue.model.schedule.steady_state_nm`.

    Returns
    -------
    cycle, time_s : ndarray
        The 1-based cycle (float) and the elapsed time [s] from the start of the first bout,
        including the rests before it; both ``inf`` when capacity never falls below the load,
        and also when the failing cycle lies beyond the float range (> 1e308 cycles, which only
        loads near 1e-300·MVC reach).
    """
    c = _cycle(work_s, rest_s, load_nm, strength_nm, mode, k_per_min, r_per_min)
    start, deficit, end = _steady(c)
    shape = _shape(c)
    # Cycle 1 starts rested whatever the rest: decide it on the smaller work-phase arrays. Its
    # end capacity is the expression of _bout for n = 1, so both agree.
    first_end = np.minimum(c.work_eq * c.one_minus_a + c.a * c.strength, c.strength)
    fails_first = first_end < c.load
    cycle = np.broadcast_to(np.where(fails_first, 1.0, np.inf), shape).copy()
    first_time = np.where(fails_first, _crossing_s(c, c.strength, fails_first), np.inf)
    time_s = np.broadcast_to(first_time, shape).copy()

    # Unsustainable elements that pass cycle 1 (few, in practice): search on them alone.
    later_mask = np.broadcast_to((end < c.load) & ~fails_first, shape)
    # Indices are faster than a mask.
    later: Any = np.nonzero(later_mask) if later_mask.ndim else later_mask
    f = _select(c, later, shape)
    f_start, f_deficit, f_end = (np.broadcast_to(v, shape)[later] for v in (start, deficit, end))

    def fails(n):
        return _bout(f, f_start, f_deficit, n)[1] < f.load

    # D·q^(n-1) < X with D = a·(MVC - F*) ≥ X = L - F*_end > 0; D = 0 only in a tie at
    # rounding level, which the candidates settle.
    drop = f.a * f_deficit
    estimate = drop > 0
    log_ratio = np.log(np.where(estimate, drop, 1.0)) - np.log(f.load - f_end)
    n = np.maximum(np.floor(_divide(log_ratio, f.exponent, estimate, 0.0)) + 2.0, 2.0)
    n = np.where(fails(n - 1.0), n - 1.0, np.where(fails(n), n, n + 1.0))
    capacity, _ = _bout(f, f_start, f_deficit, n)
    cycle[later] = n
    time_s[later] = _times(f.work_s + f.rest_s, n - 1.0) + _crossing_s(f, capacity, True)
    return cycle, time_s


def capacity_trace(
    work_s,
    rest_s,
    load_nm,
    strength_nm,
    n_cycles,
    *,
    mode: RecoveryMode = "switch",
    k_per_min=K_PER_MIN,
    r_per_min=R_PER_MIN,
):
    """Capacity [N·m] at the start and end of the work bout of cycles 1..``n_cycles``.

    Closed form (C) of :mod:`~ergofatigue.model.schedule.cycle`, F_n = F* + (MVC - F*)·(a·b)^(n-1)
    and E_n = E_w·(1 - a) + a·F_n, from a rested start (F_1 = MVC). Parameters as in
    :func:`~ergofatigue.model.schedule.steady_state_nm`.

    Returns
    -------
    start_nm, end_nm : ndarray
        Broadcast shape of the inputs plus a trailing cycle axis of length ``n_cycles``.
    """
    c = _cycle(work_s, rest_s, load_nm, strength_nm, mode, k_per_min, r_per_min)
    start, deficit, _ = _steady(c)
    with_cycle_axis = _Cycle(*(v[..., None] for v in c))
    return _bout(with_cycle_axis, start[..., None], deficit[..., None], np.arange(1, n_cycles + 1))
