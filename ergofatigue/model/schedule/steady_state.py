"""The periodic steady state of a work–rest cycle: capacity at the start and end of a bout
once the cycle has settled, the margin it keeps over the load, and whether it is sustainable.

The fixed point F*, F*_end of one cycle's affine map is derived in
:mod:`ergofatigue.model.schedule.cycle` (Section 5.1.2 of [1]_, Figures 10 and 11).

References
----------
.. [1] Ma L., Chablat D., Bennis F., Zhang W., Guillaume F. A new muscle fatigue and recovery
   model and its ergonomics application in human simulation. Virtual and Physical Prototyping
   5(3):123-137, 2010, Section 5.1.2.
"""

from __future__ import annotations

import numpy as np

from ergofatigue.model.fatigue import K_PER_MIN, R_PER_MIN, RecoveryMode
from ergofatigue.model.schedule.cycle import _cycle, _steady


def steady_state_nm(
    work_s,
    rest_s,
    load_nm,
    strength_nm,
    *,
    mode: RecoveryMode = "switch",
    k_per_min=K_PER_MIN,
    r_per_min=R_PER_MIN,
):
    """Capacity [N·m] at the start and at the end of a work bout in the periodic steady state.

    The fixed point of one cycle's affine map (:mod:`~ergofatigue.model.schedule.cycle`): with
    a = exp(-λ_w·T_w) and b = exp(-R·T_r), F* = (MVC·(1 - b) + b·E_w·(1 - a)) / (1 - a·b) and
    F*_end = E_w·(1 - a) + a·F*. In switch mode (E_w = 0, λ_w = k·L/MVC)
    F* = MVC·(1 - b)/(1 - a·b) (docs/paper-notes.md, "Closed forms"); in combined mode
    E_w = R·MVC/λ_w, λ_w = k·L/MVC + R.

    Parameters
    ----------
    work_s, rest_s : array_like
        Durations [s] of the work bout and of the rest after it, ≥ 0.
    load_nm : array_like
        Joint torque magnitude L [N·m] during work, ≥ 0.
    strength_nm : array_like
        Joint strength MVC [N·m], > 0.
    mode : {"switch", "combined"}
        Recovery mode, see :mod:`ergofatigue.model.fatigue`.
    k_per_min, r_per_min : float
        Fatigue and recovery ratios k and R [1/min], Table 1 of [1]_.

    Returns
    -------
    start_nm, end_nm : ndarray
        F* and F*_end, broadcast shape of the inputs. Without rest, switch mode has F* = 0 for
        any L > 0 (capacity decays to nothing); without load, F* = F*_end = MVC.
    """
    start, _, end = _steady(
        _cycle(work_s, rest_s, load_nm, strength_nm, mode, k_per_min, r_per_min)
    )
    return start, end


def margin_nm(
    work_s,
    rest_s,
    load_nm,
    strength_nm,
    *,
    mode: RecoveryMode = "switch",
    k_per_min=K_PER_MIN,
    r_per_min=R_PER_MIN,
):
    """Steady end-of-bout capacity minus the load [N·m], F*_end - L; ≥ 0 when sustainable.

    Parameters as in :func:`steady_state_nm`.
    """
    _, end = steady_state_nm(
        work_s, rest_s, load_nm, strength_nm, mode=mode, k_per_min=k_per_min, r_per_min=r_per_min
    )
    return end - np.asarray(load_nm, dtype=float)


def is_sustainable(
    work_s,
    rest_s,
    load_nm,
    strength_nm,
    *,
    mode: RecoveryMode = "switch",
    k_per_min=K_PER_MIN,
    r_per_min=R_PER_MIN,
):
    """Whether the cycle can be repeated forever: F*_end ≥ L (failure is F strictly below L).

    docs/paper-notes.md: "The cycle is sustainable when a·F* ≥ L". Parameters as in
    :func:`steady_state_nm`; returns a bool array.
    """
    return (
        margin_nm(
            work_s,
            rest_s,
            load_nm,
            strength_nm,
            mode=mode,
            k_per_min=k_per_min,
            r_per_min=r_per_min,
        )
        >= 0
    )
