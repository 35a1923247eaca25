"""Endurance-time curves: how long a joint holds a constant relative load f = L / MVC from a
rested start, one function per model (the three-compartment model's is in
:mod:`~ergofatigue.model.endurance.three_compartment`, with the rest of that model).

Parameters are those of :mod:`~ergofatigue.model.endurance.parameters`, where each source and
how far it was checked is described.

References
----------
.. [1] Ma L., Chablat D., Bennis F., Zhang W., Guillaume F. A new muscle fatigue and recovery
   model and its ergonomics application in human simulation. Virtual and Physical Prototyping
   5(3):123–137, 2010, Eq. (2).
.. [2] Frey-Law L.A., Avin K.G. Endurance time is joint-specific: a modelling and meta-analysis
   investigation. Ergonomics 53(1):109–129, 2010 (PMC2891087), Table 2.
.. [3] Hincapié-Ramos J.D., Guo X., Moghadasian P., Irani P. Consumed endurance: a metric to
   quantify arm fatigue of mid-air interactions. Proc. CHI 2014, 1063–1072.
"""

from __future__ import annotations

import numpy as np

from ergofatigue.model import fatigue
from ergofatigue.model.endurance.parameters import (
    CE_A_S,
    CE_EXPONENT,
    CE_OFFSET_S,
    CE_THRESHOLD_PERCENT,
)
from ergofatigue.model.fatigue import K_PER_MIN


def ma_endurance_time_s(relative_load, *, k_per_min=K_PER_MIN):
    """Ma et al.'s maximum endurance time [s] at relative load f = L/MVC: −ln(f)/(k·f).

    Eq. (2) of [1]_ integrated from F = MVC to F = L; k [1/min] (Table 1 of [1]_: 1.0). 0 for
    f ≥ 1, unbounded (inf) for f = 0. Computed by :func:`ergofatigue.model.fatigue.endurance_time_s`.
    """
    f = np.asarray(relative_load, dtype=float)
    return fatigue.endurance_time_s(f, np.ones_like(f), k_per_min=k_per_min)


def frey_law_avin_endurance_time_s(relative_load, *, b0_s, b1):
    """Frey-Law & Avin's power model [s]: ET = b0·f^b1, f = L/MVC as a fraction ([2]_, Table 2).

    Parameters
    ----------
    relative_load : array_like
        f, > 0 (f = 0 gives inf).
    b0_s, b1 : float
        Coefficients of :data:`~ergofatigue.model.endurance.parameters.FREY_LAW_AVIN_POWER` for the
        joint region; b0 in seconds.
    """
    f = np.asarray(relative_load, dtype=float)
    with np.errstate(divide="ignore"):
        return np.where(f > 0, b0_s * np.power(np.where(f > 0, f, 1.0), b1), np.inf)


def consumed_endurance_time_s(relative_load):
    """Endurance [s] of Consumed Endurance [3]_: 1236.5/(S − 15)^0.618 − 72.5, S = 100·f % MVC.

    inf for S ≤ 15 % MVC (the curve's asymptote); for S near 100 % it gives about 7 s.
    """
    s = 100.0 * np.asarray(relative_load, dtype=float)
    above = s > CE_THRESHOLD_PERCENT
    gap = np.where(above, s - CE_THRESHOLD_PERCENT, 1.0)
    return np.where(above, np.maximum(CE_A_S / gap**CE_EXPONENT - CE_OFFSET_S, 0.0), np.inf)
