"""One work–rest cycle of Ma et al.'s model as an affine map of capacity: the derivation, and
the factors that the other modules of :mod:`ergofatigue.model.schedule` share.

A cycle is a work bout of ``work_s`` at constant load L followed by ``rest_s`` at zero load,
repeated; the worker starts rested (capacity F = MVC). This is Section 5.1.2 of [1]_ (Figures
10 and 11) with the steady state of ``docs/model.md#work-rest-cycles``.
Every function broadcasts over all its array arguments and uses no iteration and no ODE solver.

Derivation
----------
Each constant-load phase is an affine map of capacity (:func:`ergofatigue.model.fatigue.decay`), with
the rate λ_w and equilibrium E_w of :func:`ergofatigue.model.fatigue.decay_parameters`:

- work:  F ↦ E_w + (F - E_w)·a,   a = exp(-λ_w·T_w)  (switch mode: E_w = 0, λ_w = k·L/MVC, Eq. 2);
- rest:  F ↦ MVC + (F - MVC)·b,   b = exp(-R·T_r)    (both modes: Eq. 3 and 4).

One cycle, from the start of a bout to the start of the next, is F ↦ F* + (F - F*)·a·b, with

    F*     = (MVC·(1 - b) + b·E_w·(1 - a)) / (1 - a·b)        capacity at the start of work,
    F*_end = E_w·(1 - a) + a·F*                              capacity at the end of work,
    MVC - F* = b·(1 - a)·(MVC - E_w) / (1 - a·b)             the steady deficit.

In switch mode this is docs/paper-notes.md's F* = MVC·(1 - b)/(1 - a·b), F*_end = a·F*. From a rested
start, capacity at the start and at the end of the work bout of cycle n = 1, 2, ... is

    F_n = F* + (MVC - F*)·(a·b)^(n-1),    E_n = E_w·(1 - a) + a·F_n
                                              = F*_end + a·(MVC - F*)·(a·b)^(n-1).      (C)

Capacity moves towards E_w during work and towards MVC ≥ E_w during rest, so it falls during
each bout, rises during each rest, and its lowest value in cycle n is E_n, which decreases with
n towards F*_end. Failure is capacity strictly below the load, so the schedule is sustainable
when F*_end ≥ L, and otherwise first fails in the first cycle with E_n < L.

Every quantity is computed from 1 - a = -expm1(-λ_w·T_w) and the like, as sums of
non-negative terms, so tiny loads and very long or short phases lose no precision.

The names here are private to the package: :class:`_Cycle` holds a cycle's factors, and
:func:`_steady` and :func:`_bout` evaluate F*, F*_end and (C) from them for the public functions
of :mod:`~ergofatigue.model.schedule.steady_state`, :mod:`~ergofatigue.model.schedule.failure`,
:mod:`~ergofatigue.model.schedule.limits` and :mod:`~ergofatigue.model.schedule.shifts`.

References
----------
.. [1] Ma L., Chablat D., Bennis F., Zhang W., Guillaume F. A new muscle fatigue and recovery
   model and its ergonomics application in human simulation. Virtual and Physical Prototyping
   5(3):123-137, 2010, Section 5.1.2.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ergofatigue.model.fatigue import decay_parameters


class _Cycle(NamedTuple):
    """Inputs and factors of one work–rest cycle (internal).

    Each field keeps the shape of the inputs it depends on (work-phase fields do not depend on
    the rest, and so on), so that the costly functions run on the smallest arrays; the fields
    broadcast together.
    """

    work_s: np.ndarray
    rest_s: np.ndarray
    load: np.ndarray
    strength: np.ndarray
    work_rate: np.ndarray  # λ_w [1/s]
    work_eq: np.ndarray  # E_w [N·m]
    rest_rate: np.ndarray  # R [1/s]
    exponent: np.ndarray  # λ_w·T_w + R·T_r = -ln(a·b)
    a: np.ndarray
    b: np.ndarray
    one_minus_a: np.ndarray
    one_minus_b: np.ndarray
    one_minus_ab: np.ndarray
    gap: np.ndarray  # MVC - E_w ≥ 0


def _times(rate, duration):
    """rate·duration, with 0·inf -> 0: a phase that changes nothing does so however long."""
    rate, duration = np.broadcast_arrays(rate, duration)
    out = np.zeros(rate.shape)
    with np.errstate(over="ignore"):  # beyond float range is inf, the right limit here
        np.multiply(rate, duration, out=out, where=(rate > 0) & (duration > 0))
    return out


def _divide(numerator, denominator, where, fill):
    """numerator/denominator where ``where`` holds, ``fill`` elsewhere, without warnings."""
    numerator, denominator, where = np.broadcast_arrays(numerator, denominator, where)
    out = np.full(numerator.shape, fill, dtype=float)
    with np.errstate(over="ignore"):  # e.g. a subnormal load: inf is the right limit
        np.divide(numerator, denominator, out=out, where=where)
    return out


def _cycle(work_s, rest_s, load_nm, strength_nm, mode, k_per_min, r_per_min) -> _Cycle:
    work, rest, load, strength = (
        np.asarray(v, dtype=float) for v in (work_s, rest_s, load_nm, strength_nm)
    )
    work_rate, work_eq = decay_parameters(
        load, strength, mode=mode, k_per_min=k_per_min, r_per_min=r_per_min
    )
    rest_rate, _ = decay_parameters(
        np.zeros_like(strength), strength, mode=mode, k_per_min=k_per_min, r_per_min=r_per_min
    )
    x_work = _times(work_rate, work)
    x_rest = _times(rest_rate, rest)
    a, one_minus_a = np.exp(-x_work), -np.expm1(-x_work)
    b, one_minus_b = np.exp(-x_rest), -np.expm1(-x_rest)
    # 1 - a·b = (1 - a) + a·(1 - b): a sum of non-negative terms, accurate without expm1.
    fields = (
        work,
        rest,
        load,
        strength,
        work_rate,
        work_eq,
        rest_rate,
        x_work + x_rest,
        a,
        b,
        one_minus_a,
        one_minus_b,
        one_minus_a + a * one_minus_b,
        np.maximum(strength - work_eq, 0.0),
    )
    return _Cycle(*(np.asarray(v) for v in fields))


def _shape(c: _Cycle):
    return np.broadcast_shapes(*(v.shape for v in c))


def _select(c: _Cycle, index, shape) -> _Cycle:
    """The elements at ``index`` (into ``shape``) of every field, as 1-D arrays."""
    return _Cycle(*(np.broadcast_to(v, shape)[index] for v in c))


def _crossing_s(c: _Cycle, capacity, where):
    """Time [s] into a bout that starts at ``capacity`` until capacity falls to the load.

    t = ln((F - E_w)/(L - E_w)) / λ_w, Eq. (2) integrated in switch mode (E_w = 0); 0 when the
    bout starts at or below the load. Evaluated where ``where`` holds (failing bouts), else 0.
    """
    above = where & (capacity > c.load) & (c.load > c.work_eq)
    within = np.log1p(_divide(capacity - c.load, c.load - c.work_eq, above, 0.0))
    return np.minimum(_divide(within, c.work_rate, above, 0.0), c.work_s)


def _steady(c: _Cycle):
    """Steady start F*, deficit MVC - F* and end F*_end of the work bout (module docstring)."""
    # At rest 0 (b = 1) the general formula is E_w·(1-a)/(1-a): use E_w exactly, and MVC when
    # the bout does not fatigue either (a = 1: zero work or zero fatigue rate).
    general = _divide(
        c.strength * c.one_minus_b + c.b * c.work_eq * c.one_minus_a,
        c.one_minus_ab,
        c.one_minus_ab > 0,
        0.0,
    )
    no_rest = np.where(c.one_minus_a > 0, c.work_eq, c.strength)
    start = np.minimum(np.where(c.one_minus_b > 0, general, no_rest), c.strength)
    deficit = _divide(c.b * c.one_minus_a * c.gap, c.one_minus_ab, c.one_minus_ab > 0, 0.0)
    end = np.minimum(c.work_eq * c.one_minus_a + c.a * start, start)
    return start, np.minimum(deficit, c.strength), end


def _bout(c: _Cycle, start, deficit, cycle):
    """Capacity at the start and at the end of the work bout of cycle n, (C); F_1 = MVC exactly.

    E_n is F*_end's expression with F_n for F*, so E_n ≥ F*_end and E_n falls with n in floating
    point too: the first failing cycle is well defined and no cycle fails when F*_end ≥ L.
    """
    cycle = np.asarray(cycle, dtype=float)
    power = np.exp(-_times(c.exponent, cycle - 1.0))  # (a·b)^(n-1), accurate for large n
    start_n = np.where(cycle == 1.0, c.strength, np.minimum(start + deficit * power, c.strength))
    return start_n, np.minimum(c.work_eq * c.one_minus_a + c.a * start_n, start_n)
