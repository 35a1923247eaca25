"""The all-joint share as a range (issue 19): comonotone joints (one strength and k percentile
for every joint, ``overall``) and independent joints (``overall_independent``), both closed
forms, checked against the normal law directly and against sampled workers."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import ndtr

from ergofatigue.model.capability import VERDICTS, Job, percent_capable, strength_boundary_nm
from ergofatigue.pipeline.capability import JointPopulation, evaluate_capability
from ergofatigue.taskfile import load_task
from tests.conftest import TASKS

JOB = Job(work_s=30.0, rest_s=30.0, cycles=200)
#: Two joints of the 3.5 kg task (Table 5 strengths, arm-model torques), k fixed or spread.
FIXED = [
    JointPopulation("shoulder_flexion", "flexion", 27.6, 75.62, 17.476, 1.0),
    JointPopulation("elbow_flexion", "flexion", 10.1, 75.141, 18.47, 1.0),
]
SPREAD = [
    JointPopulation("shoulder_flexion", "flexion", 27.6, 75.62, 17.476, 1.02, 0.49),
    JointPopulation("elbow_flexion", "flexion", 10.1, 75.141, 18.47, 0.96, 0.29),
]


@pytest.mark.parametrize("verdict", VERDICTS)
def test_fixed_k_closed_forms(verdict):
    """Fixed k: comonotone 1 − Φ(max z*), independent Π (1 − Φ(z*_j)), among workers (S > 0
    at every joint: z > z0)."""
    result = percent_capable(FIXED, verdict, JOB)
    load = np.array([j.load_nm for j in FIXED])
    mean, sd = np.array([75.62, 75.141]), np.array([17.476, 18.47])
    z = (strength_boundary_nm(verdict, JOB, load, np.ones(2)) - mean) / sd
    z0 = float(np.max(-mean / sd))

    def share(v):
        return ndtr(-np.maximum(v, z0)) / ndtr(-z0)

    assert result.overall == pytest.approx(float(share(z.max())), abs=1e-12)
    assert result.overall_independent == pytest.approx(float(np.prod(share(z))), abs=1e-12)


@pytest.mark.parametrize("joints", [FIXED, SPREAD], ids=["fixed_k", "spread_k"])
@pytest.mark.parametrize("verdict", VERDICTS)
def test_independent_is_the_low_end(verdict, joints):
    result = percent_capable(joints, verdict, JOB)
    assert 0.0 <= result.overall_independent <= result.overall + 1e-12
    assert result.overall <= min(result.per_joint) + 1e-9


@pytest.mark.slow
def test_independent_joints_agree_with_sampled_workers():
    """2·10⁵ workers whose joints draw their own strength and k: the share within 4 SE (the
    tolerance follows the sample; 10⁶ workers took 14 s of root finding for a 2.2× tighter
    bound)."""
    rng = np.random.default_rng(19)
    n = 200_000
    passed = np.ones(n, dtype=bool)
    result = percent_capable(SPREAD, "cycles", JOB)
    for j in SPREAD:
        strength = j.strength_mean_nm + j.strength_sd_nm * rng.standard_normal(n)
        k = j.k_mean_per_min + j.k_sd_per_min * rng.standard_normal(n)
        while (bad := k <= 0).any():  # truncated to k > 0 by rejection
            k[bad] = j.k_mean_per_min + j.k_sd_per_min * rng.standard_normal(bad.sum())
        need = strength_boundary_nm("cycles", JOB, np.full(n, j.load_nm), k)
        passed &= strength >= need
    share = passed.mean()
    se = np.sqrt(share * (1 - share) / n)
    assert abs(share - result.overall_independent) < 4 * se + 1e-6


def test_report_gives_the_range_and_its_assumptions():
    path = TASKS / "examples" / "drilling-3.5kg-capability.yaml"
    result = evaluate_capability(load_task(path), str(path))
    for row in result.rows:
        if row.joint == "all":
            assert row.percent_capable_independent is not None
            assert row.percent_capable_independent <= row.percent_capable + 1e-9
        else:
            assert row.percent_capable_independent is None
    text = " ".join(result.assumptions)
    assert "comonotone" in text and "independent" in text and "higher k in men" in text
