"""The limits of a sustainable cycle: the least rest after a given work bout, and the longest
work bout for a given rest.

Each solves F*_end = L (:mod:`ergofatigue.model.schedule.cycle`) in closed form for the rest
factor b or the work factor a.
"""

from __future__ import annotations

import numpy as np

from ergofatigue.model.fatigue import K_PER_MIN, R_PER_MIN, RecoveryMode
from ergofatigue.model.schedule.cycle import _cycle, _divide


def min_rest_s(
    work_s,
    load_nm,
    strength_nm,
    *,
    mode: RecoveryMode = "switch",
    k_per_min=K_PER_MIN,
    r_per_min=R_PER_MIN,
):
    """Shortest rest [s] after each bout that makes the work–rest cycle sustainable.

    Solving F*_end(b) = L (:mod:`~ergofatigue.model.schedule.cycle`) for b gives
    b = (E_1 - L) / (a·(MVC - L)), where E_1 = E_w·(1 - a) + a·MVC is the capacity at the end of
    the first bout, so

        T_r = ln(1 + (1 - a)·(L - E_w) / (E_1 - L)) / R.

    F*_end increases with the rest (dF*/db = (E_1 - MVC)/(1 - a·b)² ≤ 0), so every longer rest is
    sustainable too.

    Parameters
    ----------
    work_s, load_nm, strength_nm, mode, k_per_min, r_per_min
        As in :func:`~ergofatigue.model.schedule.steady_state_nm`.

    Returns
    -------
    ndarray
        The minimum rest [s]; 0 when sustainable with no rest (the load never drives capacity
        below L: L = 0, E_w ≥ L in combined mode, or a bout that does not fatigue); ``inf`` when
        impossible (E_1 ≤ L: the first bout already ends at or below the load, endurance ≤ work,
        which even an infinite rest cannot mend beyond E_1 = L).
    """
    c = _cycle(work_s, 0.0, load_nm, strength_nm, mode, k_per_min, r_per_min)
    first_end = np.minimum(c.work_eq * c.one_minus_a + c.a * c.strength, c.strength)  # as _bout
    headroom = first_end - c.load
    # (1 - a)·(L - E_w) > 0: the bout drives capacity towards an equilibrium below the load.
    excess = c.one_minus_a * (c.load - c.work_eq)
    needs_rest = excess > 0
    ratio = _divide(excess, headroom, needs_rest & (headroom > 0), 0.0)
    rest = _divide(np.log1p(ratio), c.rest_rate, c.rest_rate > 0, np.inf)
    # Without excess a bout cannot take capacity below the load, unless it starts below it.
    return np.where(
        headroom > 0,
        np.where(needs_rest, rest, 0.0),
        np.where(needs_rest | (headroom < 0), np.inf, 0.0),
    )


def max_work_s(
    rest_s,
    load_nm,
    strength_nm,
    *,
    mode: RecoveryMode = "switch",
    k_per_min=K_PER_MIN,
    r_per_min=R_PER_MIN,
):
    """Longest work bout [s] that a rest of ``rest_s`` after each bout keeps sustainable.

    Solving F*_end(a) = L for a, with E_w(1 - a) in F*_end, gives
    a = (L - E_w) / ((MVC - L)·(1 - b) + L - E_w), so

        T_w = ln(1 + (MVC - L)·(1 - b) / (L - E_w)) / λ_w.

    With unlimited rest (b = 0) this is the endurance time of Table 6 (switch mode).

    Parameters
    ----------
    rest_s, load_nm, strength_nm, mode, k_per_min, r_per_min
        As in :func:`~ergofatigue.model.schedule.steady_state_nm`.

    Returns
    -------
    ndarray
        The maximum work bout [s]; ``inf`` when unbounded (L = 0, or E_w ≥ L in combined mode);
        0 when no bout is sustainable (rest 0 with L > 0 in switch mode, or L ≥ MVC).
    """
    c = _cycle(0.0, rest_s, load_nm, strength_nm, mode, k_per_min, r_per_min)
    reachable = (c.load > c.work_eq) & (c.load <= c.strength)
    ratio = _divide((c.strength - c.load) * c.one_minus_b, c.load - c.work_eq, reachable, 0.0)
    work = _divide(np.log1p(ratio), c.work_rate, c.work_rate > 0, np.inf)
    return np.where(c.load <= c.work_eq, np.inf, np.where(reachable, work, 0.0))
