"""Real recordings refused before issue 18 and accepted now, each within a stated bound: IK noise
just past a joint limit, time stamps rounded to their printed precision, non-uniform stamps
resampled on request, per-column zeros and signs, OpenSim presets and the left arm."""

from __future__ import annotations

import numpy as np
import pytest

from ergofatigue.errors import TaskFileError
from ergofatigue.taskfile import load_task
from tests.pipeline.recording_files import read, write_csv, write_opensim, write_task


def _spec(tmp_path, **section):
    return load_task(write_task(tmp_path, {"file": "r.csv", **section})).motion


def _elbow_csv(tmp_path, elbow, t=None):
    t = np.arange(elbow.size) * 0.01 if t is None else t
    return write_csv(
        tmp_path / "r.csv", t, {"shoulder_flexion": np.full(t.size, 20.0), "elbow_flexion": elbow}
    )


@pytest.mark.parametrize("beyond", ["keep", "clamp"])
def test_ik_noise_within_the_tolerance_is_kept_or_clamped_and_counted(tmp_path, beyond):
    """arm26_InverseKinematics.mot starts at r_elbow_flex = −0.0544°: within the default 5°
    of the elbow's 0° limit."""
    elbow = np.linspace(-0.0544, 40.0, 200)
    elbow[1] = -0.02
    _elbow_csv(tmp_path, elbow)
    rec = read(tmp_path / "r.csv", _spec(tmp_path, beyond_range=beyond))
    got = rec.angles_deg["elbow_flexion"]
    if beyond == "clamp":
        assert got[0] == 0.0 and got[1] == 0.0 and got.min() == 0.0
    else:
        assert got[0] == -0.0544 and got[1] == -0.02
    (note,) = rec.notes
    assert "elbow_flexion" in note and "2 frame(s) outside" in note and "0.0544°" in note
    assert ("clamped" if beyond == "clamp" else "kept") in note


def test_beyond_the_tolerance_is_refused_naming_it(tmp_path):
    elbow = np.linspace(0.0, 40.0, 200)
    elbow[50] = -2.5
    _elbow_csv(tmp_path, elbow)
    with pytest.raises(TaskFileError) as error:
        read(tmp_path / "r.csv", _spec(tmp_path, range_tolerance_deg=2.0))
    (problem,) = error.value.problems
    assert problem.line == 52 and problem.field == "elbow_flexion"
    assert "by more than motion.range_tolerance_deg = 2°" in problem.reason


@pytest.mark.parametrize(
    ("rate_hz", "decimals"),
    [(60, 3), (60, 4), (120, 6)],  # steps 6 %, 0.6 % and 0.01 % apart: beyond and within 1 %
)
def test_time_stamps_rounded_to_their_printed_precision_are_the_uniform_grid(
    tmp_path, rate_hz, decimals
):
    """Within 1 % too: the median step of 60 Hz printed with 4 decimals is 0.0167 s, 0.2 %
    off, and the derivatives with it."""
    exact = np.arange(300) / rate_hz
    path = write_csv(
        tmp_path / "r.csv",
        exact,
        {"elbow_flexion": 30 + 10 * np.sin(exact)},
        time_fmt=f"%.{decimals}f",
    )
    unit = 10.0**-decimals
    assert len({round(float(v) / unit) for v in np.diff(np.round(exact, decimals))}) == 2
    rec = read(path, _spec(tmp_path))
    # The grid that fits the printed stamps: within their rounding of the true grid.
    np.testing.assert_allclose(rec.time_s, exact, rtol=0, atol=0.5 * unit)
    # The fit's step: its error, about the rounding over the recording's length.
    assert rec.step_s == pytest.approx(1 / rate_hz, abs=unit / 300) and not rec.resampled
    assert np.ptp(np.diff(rec.time_s)) < 1e-12
    assert f"printed to {unit:g} s" in rec.notes[0]


def test_a_dropped_frame_is_not_taken_for_rounding(tmp_path):
    """100 Hz printed with 2 decimals has no rounding jitter: a missing frame is a gap."""
    t = np.delete(np.arange(100) * 0.01, 49)
    _elbow_csv(tmp_path, np.full(t.size, 30.0), t)
    with pytest.raises(TaskFileError, match="has a gap or jitter"):
        read(tmp_path / "r.csv", _spec(tmp_path))


def test_non_uniform_stamps_are_resampled_on_request(tmp_path):
    rng = np.random.default_rng(4)
    t = np.cumsum(rng.uniform(0.005, 0.015, 400))
    elbow = 40 + 20 * np.sin(t)
    path = write_csv(tmp_path / "r.csv", t, {"elbow_flexion": elbow}, time_fmt="%.6f")
    with pytest.raises(TaskFileError, match=r"set motion\.resample"):
        read(path, _spec(tmp_path))
    rec = read(path, _spec(tmp_path, resample=True))
    assert rec.resampled and "resampled by linear interpolation" in rec.notes[0]
    stamps = np.round(t, 6)
    median = np.median(np.diff(stamps))
    np.testing.assert_allclose(np.diff(rec.time_s), median, rtol=1e-9)
    expected = np.interp(rec.time_s, stamps, np.round(elbow, 6))
    np.testing.assert_allclose(rec.angles_deg["elbow_flexion"], expected, rtol=0, atol=1e-12)


def test_offset_and_negate_per_column(tmp_path):
    t = np.arange(100) * 0.01
    write_csv(tmp_path / "r.csv", t, {"a": np.full(100, 10.0), "b": np.full(100, -30.0)})
    spec = _spec(
        tmp_path,
        columns={"shoulder_flexion": "a", "elbow_flexion": "b"},
        negate=["elbow_flexion"],
        offset_deg={"shoulder_flexion": 5.0, "elbow_flexion": 60.0},
    )
    rec = read(tmp_path / "r.csv", spec)
    assert rec.angles_deg["shoulder_flexion"][0] == 15.0  # 10 + 5
    assert rec.angles_deg["elbow_flexion"][0] == 90.0  # −(−30) + 60


@pytest.mark.parametrize(
    ("section", "field"),
    [
        ({"negate": ["forearm_pronation"]}, "motion.negate.forearm_pronation"),
        ({"offset_deg": {"forearm_pronation": 100.0}}, "motion.offset_deg.forearm_pronation"),
    ],
)
def test_a_sign_or_offset_for_a_joint_without_a_column_is_refused(tmp_path, section, field):
    """It was ignored in silence (an offset meant for another joint, or a missing column)."""
    t = np.arange(100) * 0.01
    write_csv(tmp_path / "r.csv", t, {"a": np.full(100, 10.0), "b": np.full(100, 30.0)})
    columns = {"shoulder_flexion": "a", "elbow_flexion": "b"}
    with pytest.raises(TaskFileError) as error:
        read(tmp_path / "r.csv", _spec(tmp_path, columns=columns, **section))
    (problem,) = error.value.problems
    assert problem.field == field
    assert "no column of this recording is mapped to forearm_pronation" in problem.reason
    assert "mapped: shoulder_flexion, elbow_flexion" in problem.reason
    # An offset of 0 changes nothing: accepted.
    read(tmp_path / "r.csv", _spec(tmp_path, columns=columns, offset_deg={"forearm_pronation": 0}))


def _hamner_like(tmp_path, side="r"):
    t = np.arange(120) / 120.0
    columns = {
        f"arm_flex_{side}": 20 + 10 * np.sin(t),
        f"arm_add_{side}": -10 + 0 * t,
        f"arm_rot_{side}": 5 + 0 * t,
        f"elbow_flex_{side}": 80 + 5 * np.cos(t),
        f"pro_sup_{side}": 10 + 0 * t,
    }
    write_opensim(tmp_path / "r.mot", t, columns)
    return columns


@pytest.mark.parametrize("preset", ["opensim-hamner", "opensim-rajagopal"])
@pytest.mark.parametrize("side", ["right", "left"])
def test_presets_map_the_opensim_arm(tmp_path, preset, side):
    columns = _hamner_like(tmp_path, side[0])
    spec = load_task(write_task(tmp_path, {"file": "r.mot", "preset": preset, "side": side})).motion
    rec = read(tmp_path / "r.mot", spec)
    s = side[0]
    for joint, column in (
        ("shoulder_flexion", f"arm_flex_{s}"),
        ("shoulder_adduction", f"arm_add_{s}"),
        ("humeral_rotation", f"arm_rot_{s}"),
        ("elbow_flexion", f"elbow_flex_{s}"),
    ):
        np.testing.assert_allclose(rec.angles_deg[joint], columns[column], atol=5e-9)
    assert "forearm_pronation" not in rec.angles_deg  # the models' zero is not established


def test_arm26_has_no_left_arm(tmp_path):
    t = np.arange(50) / 120.0
    write_opensim(tmp_path / "r.mot", t, {"r_shoulder_elev": 0 * t, "r_elbow_flex": 10 + 0 * t})
    spec = load_task(
        write_task(tmp_path, {"file": "r.mot", "preset": "opensim-arm26", "side": "left"})
    ).motion
    with pytest.raises(TaskFileError, match="opensim-arm26 has no left arm"):
        read(tmp_path / "r.mot", spec)


def test_isb_shoulder_columns_are_converted(tmp_path):
    from ergofatigue.body.shoulder_angles import isb_to_arm_deg

    t = np.arange(120) / 60.0
    plane, elevation, axial = 60 + 10 * np.sin(t), 40 + 20 * t, -20 + 5 * np.cos(t)
    write_csv(
        tmp_path / "r.csv",
        t,
        {"pe": plane, "el": elevation, "ar": axial, "elbow": 70 + 0 * t},
        fmt="%.9f",
    )
    section = {
        "shoulder_isb": {"plane_of_elevation": "pe", "elevation": "el", "axial_rotation": "ar"},
        "columns": {"elbow_flexion": "elbow"},
    }
    rec = read(tmp_path / "r.csv", _spec(tmp_path, **section))
    expected = isb_to_arm_deg(np.round(plane, 9), np.round(elevation, 9), np.round(axial, 9))
    for joint, value in zip(
        ("shoulder_flexion", "shoulder_adduction", "humeral_rotation"), expected, strict=True
    ):
        np.testing.assert_allclose(rec.angles_deg[joint], value, atol=1e-9)
    assert rec.angles_deg["elbow_flexion"][0] == 70.0


def test_isb_columns_and_shoulder_columns_together_are_refused(tmp_path):
    section = {
        "shoulder_isb": {"plane_of_elevation": "a", "elevation": "b", "axial_rotation": "c"},
        "columns": {"shoulder_flexion": "d"},
    }
    with pytest.raises(TaskFileError, match="shoulder_isb gives the shoulder's three joints"):
        _spec(tmp_path, **section)


def test_columns_add_to_a_preset(tmp_path):
    columns = _hamner_like(tmp_path)
    section = {
        "file": "r.mot",
        "preset": "opensim-hamner",
        "columns": {"forearm_pronation": "pro_sup_r"},
        "offset_deg": {"forearm_pronation": -45.0},
    }
    rec = read(tmp_path / "r.mot", load_task(write_task(tmp_path, section)).motion)
    np.testing.assert_allclose(rec.angles_deg["forearm_pronation"], columns["pro_sup_r"] - 45.0)
    np.testing.assert_allclose(rec.angles_deg["shoulder_flexion"], columns["arm_flex_r"])
