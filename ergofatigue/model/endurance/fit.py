"""Ma's model as a stand-in for another endurance model: its fatigue ratio k fitted to that
model's curve (least squares in log time), and the agreement of the two curves (ICC(A,1)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ergofatigue.model.endurance.curves import ma_endurance_time_s
from ergofatigue.model.endurance.registry import REGISTRY, endurance_time_s, region_of
from ergofatigue.model.fatigue import SECONDS_PER_MINUTE

#: Relative loads of the fit: 10–95 % MVC in 5 % steps, cut to each model's domain. Ma's MET is
#: 0 at f = 1, so f = 1 itself is left out of the log-time fit.
FIT_GRID = np.round(np.arange(0.10, 0.951, 0.05), 10)


@dataclass(frozen=True)
class MaFit:
    """Ma's model fitted to another endurance model (least squares in log time)."""

    model: str
    region: str
    k_per_min: float
    icc: float  # ICC(A,1) between the two curves' MET [min] over the grid
    rms_log: float  # RMS of ln(ET_model) − ln(MET_Ma) at the fitted k
    loads: tuple[float, ...]
    ratios: tuple[float, ...] = ()  # ET_model / MET_Ma at each load (1: the fit is exact)

    def ratio(self, relative_load) -> np.ndarray:
        """ET_model / MET_Ma(k_fit) at ``relative_load``: how far the stand-in is off there.
        inf where Ma's endurance is 0 (f ≥ 1) and the model's is not; nan where there is no
        ratio (both unbounded at f = 0, or both 0)."""
        f = np.asarray(relative_load, dtype=float)
        model = endurance_time_s(self.model, f, self.region)
        with np.errstate(divide="ignore", invalid="ignore"):  # the inf and nan promised above
            return model / ma_endurance_time_s(f, k_per_min=self.k_per_min)


def fit_ma_k(name: str, joint: str, *, grid=FIT_GRID) -> MaFit | None:
    """Fit Ma's k [1/min] to model ``name`` for ``joint``'s region over its valid loads.

    Minimises Σ (ln ET(f) − ln MET_Ma(f; k))² with MET_Ma = −ln(f)/(k·f) [min]. ln k enters
    linearly, so the least-squares solution is ln k = mean(ln(−ln f / f) − ln ET_min(f)).
    Points where the model is unbounded are left out. None when fewer than 3 points remain or
    the model has no parameters for the region.
    """
    model = REGISTRY[name]
    region = region_of(joint)
    if not model.applies_to(region):
        return None
    f = np.asarray(grid, dtype=float)
    f = f[model.in_domain(f) & (f < 1.0)]
    et_min = endurance_time_s(name, f, region) / SECONDS_PER_MINUTE
    keep = np.isfinite(et_min) & (et_min > 0)
    f, et_min = f[keep], et_min[keep]
    if f.size < 3:
        return None
    shape = np.log(-np.log(f) / f)  # ln MET_Ma at k = 1/min
    log_k = float(np.mean(shape - np.log(et_min)))
    fitted_min = np.exp(shape - log_k)
    residual = np.log(et_min) - np.log(fitted_min)
    return MaFit(
        name,
        region,
        float(np.exp(log_k)),
        icc_absolute_agreement(et_min, fitted_min),
        float(np.sqrt(np.mean(residual**2))),
        tuple(f.tolist()),
        tuple(np.exp(residual).tolist()),
    )


def icc_absolute_agreement(*columns) -> float:
    """ICC(A,1) of McGraw & Wong (1996): two-way model, absolute agreement, single measures.

    Rows are the targets (here: the loads), columns the raters (here: the two models);
    (MSR − MSE) / (MSR + (k − 1)·MSE + k·(MSC − MSE)/n) for n targets and k raters. Equal to
    Shrout & Fleiss's (1979) ICC(2,1).
    """
    data = np.column_stack([np.asarray(c, dtype=float) for c in columns])
    n, k = data.shape
    grand = data.mean()
    ss_rows = k * np.sum((data.mean(axis=1) - grand) ** 2)
    ss_cols = n * np.sum((data.mean(axis=0) - grand) ** 2)
    ss_error = np.sum((data - grand) ** 2) - ss_rows - ss_cols
    msr, msc = ss_rows / (n - 1), ss_cols / (k - 1)
    mse = ss_error / ((n - 1) * (k - 1))
    return float((msr - mse) / (msr + (k - 1) * mse + k * (msc - mse) / n))
