"""Endurance and fatigue models beside Ma et al.'s: a registry, one function per model.

Every model answers the same question — how long can a joint hold a constant relative load
f = L / MVC from a rested start — and, where the model has its own recovery, whether a
work–rest cycle is sustainable and the least rest that makes it so. The registry
(:data:`REGISTRY`) maps each name of :data:`EnduranceModelName` to its function, its equation,
parameters, source and domain of validity; nothing chooses a model by if/elif.

- :mod:`~ergofatigue.model.endurance.parameters`: the published numbers, with how far each
  source was checked, and the joint region of each of the arm's joints
- :mod:`~ergofatigue.model.endurance.curves`: the endurance-time curves of Ma et al., Frey-Law
  & Avin and Consumed Endurance
- :mod:`~ergofatigue.model.endurance.three_compartment`: the three-compartment model (3CC,
  3CC-r): endurance, work–rest cycles in closed form, and the full ODE
- :mod:`~ergofatigue.model.endurance.registry`: :data:`REGISTRY`, :func:`endurance_time_s` and
  :func:`native_schedule`
- :mod:`~ergofatigue.model.endurance.fit`: Ma's k fitted to another model's curve, and the ICC
  of the two
"""

from ergofatigue.model.endurance.curves import (
    consumed_endurance_time_s,
    frey_law_avin_endurance_time_s,
    ma_endurance_time_s,
)
from ergofatigue.model.endurance.fit import FIT_GRID, MaFit, fit_ma_k, icc_absolute_agreement
from ergofatigue.model.endurance.parameters import (
    CE_A_S,
    CE_DOMAIN,
    CE_EXPONENT,
    CE_OFFSET_S,
    CE_THRESHOLD_PERCENT,
    FREY_LAW_AVIN_DOMAIN,
    FREY_LAW_AVIN_POWER,
    JOINT_REGION,
    NEAREST_REGION_ONLY,
    THREE_COMPARTMENT_DOMAIN,
    THREE_COMPARTMENT_F_R_PER_S,
    THREE_COMPARTMENT_LD_PER_S,
    THREE_COMPARTMENT_LR_PER_S,
    THREE_COMPARTMENT_REST_MULTIPLIER,
)
from ergofatigue.model.endurance.registry import (
    DEFAULT_MODEL,
    MODEL_NAMES,
    REGISTRY,
    EnduranceModel,
    EnduranceModelName,
    ScheduleBasis,
    endurance_time_s,
    native_schedule,
    region_of,
)
from ergofatigue.model.endurance.three_compartment import (
    simulate_three_compartment,
    three_compartment_endurance_time_s,
    three_compartment_min_rest_s,
    three_compartment_ode_endurance_s,
    three_compartment_rhs,
    three_compartment_steady_fatigued,
    three_compartment_sustainable,
)

__all__ = [
    "CE_A_S",
    "CE_DOMAIN",
    "CE_EXPONENT",
    "CE_OFFSET_S",
    "CE_THRESHOLD_PERCENT",
    "DEFAULT_MODEL",
    "FIT_GRID",
    "FREY_LAW_AVIN_DOMAIN",
    "FREY_LAW_AVIN_POWER",
    "JOINT_REGION",
    "MODEL_NAMES",
    "NEAREST_REGION_ONLY",
    "REGISTRY",
    "THREE_COMPARTMENT_DOMAIN",
    "THREE_COMPARTMENT_F_R_PER_S",
    "THREE_COMPARTMENT_LD_PER_S",
    "THREE_COMPARTMENT_LR_PER_S",
    "THREE_COMPARTMENT_REST_MULTIPLIER",
    "EnduranceModel",
    "EnduranceModelName",
    "MaFit",
    "ScheduleBasis",
    "consumed_endurance_time_s",
    "endurance_time_s",
    "fit_ma_k",
    "frey_law_avin_endurance_time_s",
    "icc_absolute_agreement",
    "ma_endurance_time_s",
    "native_schedule",
    "region_of",
    "simulate_three_compartment",
    "three_compartment_endurance_time_s",
    "three_compartment_min_rest_s",
    "three_compartment_ode_endurance_s",
    "three_compartment_rhs",
    "three_compartment_steady_fatigued",
    "three_compartment_sustainable",
]
