"""Strength surfaces in task files: tables from YAML rows and CSV files, read at the task's
posture; one-line errors naming file, field and reason (exit code 2).
"""

from __future__ import annotations

import json

import pytest

from ergofatigue.errors import TaskFileError
from ergofatigue.pipeline.evaluate import evaluate
from ergofatigue.taskfile import load_task, parse_yaml, task_from_data
from tests.body.test_strength import bilinear, bilinear_rows
from tests.conftest import TASKS

EXAMPLE = TASKS / "examples" / "drilling-3.5kg-strength-surface.yaml"


def test_example_task_equals_the_constant_strength_task():
    """The example's tables hold Table 5's values: the same results as drilling-3.5kg.yaml."""
    from_tables = evaluate(load_task(EXAMPLE), str(EXAMPLE))
    constant = evaluate(load_task(TASKS / "drilling-3.5kg.yaml"))
    assert [r.strength_nm for r in from_tables.rows] == pytest.approx(
        [r.strength_nm for r in constant.rows], rel=1e-15
    )
    assert [r.endurance_s for r in from_tables.rows] == pytest.approx(
        [r.endurance_s for r in constant.rows], rel=1e-12
    )


def _task_with(tmp_path, surface_yaml, posture="{shoulder_flexion: 30, elbow_flexion: 90}"):
    text = (TASKS / "drilling-3.5kg.yaml").read_text()
    text = text.replace("posture: {shoulder_flexion: 30, elbow_flexion: 90}", f"posture: {posture}")
    text = text.replace(
        "  elbow_flexion: {mean_nm: 75.141, sd_nm: 18.470}",
        f"  elbow_flexion:\n    surface: {surface_yaml}",
    )
    path = tmp_path / "task.yaml"
    path.write_text(text)
    return path


def _write_csv(folder, name="elbow.csv", rows=None):
    rows = bilinear_rows() if rows is None else rows
    lines = [
        "# a comment: the table's source",
        "elbow_flexion_deg,shoulder_flexion_deg,mean_nm,sd_nm",
    ]
    lines += [",".join(f"{v:.12g}" for v in row) for row in rows]
    (folder / name).write_text("\n".join(lines) + "\n")


def test_csv_relative_to_the_task_file_and_interpolated(tmp_path):
    folder = tmp_path / "tables"
    folder.mkdir()
    _write_csv(folder)
    path = _task_with(
        tmp_path,
        "{axes: [elbow_flexion, shoulder_flexion], csv: tables/elbow.csv}",
        posture="{shoulder_flexion: 37, elbow_flexion: 101}",
    )
    result = evaluate(load_task(path), str(path))
    elbow = next(r for r in result.rows if r.joint == "elbow_flexion" and r.z == 0.0)
    assert elbow.strength_nm == pytest.approx(bilinear(101.0, 37.0), abs=1e-11)
    member = next(r for r in result.rows if r.joint == "elbow_flexion" and r.z == -2.0)
    assert member.strength_nm == pytest.approx(bilinear(101.0, 37.0) * (1 - 2 * 0.2), abs=1e-11)


def test_posture_outside_the_grid_is_one_line_exit_2(tmp_path, cli):
    _write_csv(tmp_path)
    path = _task_with(
        tmp_path,
        "{axes: [elbow_flexion, shoulder_flexion], csv: elbow.csv}",
        posture="{shoulder_flexion: 30, elbow_flexion: 150}",
    )
    narrow = [r for r in bilinear_rows() if r[0] <= 90.0]
    _write_csv(tmp_path, rows=narrow)
    out = cli("evaluate", path)
    assert out.returncode == 2
    lines = out.stderr.decode().strip().splitlines()
    assert len(lines) == 1, lines
    (problem,) = lines
    assert problem.startswith(f"{path}:") and "strength.elbow_flexion.surface.csv" in problem
    assert "elbow_flexion = 150° is outside the table's grid (0° to 90°)" in problem
    assert "clamp: true" in problem
    # `validate` (loading alone) reports the same problem.
    with pytest.raises(TaskFileError) as error:
        load_task(path)
    assert str(error.value) == problem
    # Just beyond the edge: every digit, not "90° is outside … (0° to 90°)".
    path = _task_with(
        tmp_path,
        "{axes: [elbow_flexion, shoulder_flexion], csv: elbow.csv}",
        posture="{shoulder_flexion: 30, elbow_flexion: 90.0000001}",
    )
    with pytest.raises(TaskFileError, match=r"elbow_flexion = 90\.0000001° is outside"):
        load_task(path)


def test_clamp_uses_the_edge_and_says_so(tmp_path, cli):
    narrow = [r for r in bilinear_rows() if r[0] <= 90.0]
    _write_csv(tmp_path, rows=narrow)
    path = _task_with(
        tmp_path,
        "{axes: [elbow_flexion, shoulder_flexion], csv: elbow.csv, clamp: true}",
        posture="{shoulder_flexion: 30, elbow_flexion: 150}",
    )
    out = cli("evaluate", path, "--format", "json")
    assert out.returncode == 1, out.stderr  # 30 s work without rest fails the built-in policy
    (task,) = json.loads(out.stdout)["tasks"]
    elbow = next(r for r in task["rows"] if r["joint"] == "elbow_flexion" and r["z"] == 0.0)
    assert elbow["strength_nm"] == pytest.approx(bilinear(90.0, 30.0), abs=1e-11)
    (note,) = [n for n in task["notes"] if "clamped" in n]
    assert "strength.elbow_flexion" in note and "elbow_flexion 150° → 90°" in note


@pytest.mark.parametrize(
    "csv_text, words",
    [
        (None, "cannot read"),
        ("elbow_flexion_deg,mean_nm,sd_nm\n0,1,1\n", "the header must name the columns"),
        (
            "elbow_flexion_deg,shoulder_flexion_deg,mean_nm,sd_nm\n0,0,x,1\n0,1,2,1\n",
            "line 2: mean_nm: 'x' is not a number",
        ),
        (
            "elbow_flexion_deg,shoulder_flexion_deg,mean_nm,sd_nm\n0,0,50,5\n0,10,50,5\n10,0,50,5\n",
            "is not a full grid",
        ),
        ("elbow_flexion_deg,shoulder_flexion_deg,mean_nm,sd_nm\n0,0,50\n", "line 2: 3 values"),
    ],
)
def test_bad_csv_is_named_with_line_and_reason(tmp_path, csv_text, words):
    if csv_text is not None:
        (tmp_path / "elbow.csv").write_text(csv_text)
    path = _task_with(tmp_path, "{axes: [elbow_flexion, shoulder_flexion], csv: elbow.csv}")
    with pytest.raises(TaskFileError) as error:
        load_task(path)
    (problem,) = error.value.problems
    assert problem.field == "strength.elbow_flexion.surface.csv"
    assert "elbow.csv" in problem.reason and words in problem.reason, problem.reason
    assert problem.line is not None


@pytest.mark.parametrize(
    "entry, words",
    [
        (
            "{mean_nm: 75, surface: {axes: [elbow_flexion], rows: [[0, 50, 5], [90, 60, 5]]}}",
            "either mean_nm/sd_nm or a surface",
        ),
        ("{sd_nm: 5}", "needs mean_nm"),
        (
            "{surface: {axes: [elbow_flexion], rows: [[0, 50, 5], [90, 60, 5]], csv: a.csv}}",
            "either as rows or as a csv file, not both",
        ),
        ("{surface: {axes: [elbow_flexion]}}", "give the table, as rows or as a csv file"),
        (
            "{surface: {axes: [elbow_flexion, elbow_flexion], rows: [[0, 0, 50, 5], [9, 9, 6, 5]]}}",
            "more than once",
        ),
    ],
)
def test_strength_entry_problems(entry, words):
    text = (
        (TASKS / "drilling-3.5kg.yaml")
        .read_text()
        .replace("  elbow_flexion: {mean_nm: 75.141, sd_nm: 18.470}", f"  elbow_flexion: {entry}")
    )
    data, lines = parse_yaml(text, "t.yaml")
    with pytest.raises(TaskFileError) as error:
        task_from_data(data, "t.yaml", lines)
    assert any(
        words in p.reason and p.field.startswith("strength.elbow_flexion")
        for p in error.value.problems
    ), error.value.problems


def test_one_axis_surface_inline():
    text = (
        (TASKS / "drilling-3.5kg.yaml")
        .read_text()
        .replace(
            "  elbow_flexion: {mean_nm: 75.141, sd_nm: 18.470}",
            "  elbow_flexion: {surface: {axes: [elbow_flexion], rows: [[60, 70, 17], [120, 80, 19]]}}",
        )
    )
    data, lines = parse_yaml(text, "t.yaml")
    result = evaluate(task_from_data(data, "t.yaml", lines), "t.yaml")
    elbow = next(r for r in result.rows if r.joint == "elbow_flexion" and r.z == 0.0)
    assert elbow.strength_nm == pytest.approx(75.0)  # halfway from 60° to 120°


def test_surface_needs_a_posture():
    text = """\
name: explicit torques
torques_nm: {elbow_flexion: 9.672}
strength:
  elbow_flexion: {surface: {axes: [elbow_flexion], rows: [[60, 70, 17], [120, 80, 19]]}}
cycle: {work_s: 30}
"""
    data, lines = parse_yaml(text, "t.yaml")
    with pytest.raises(TaskFileError) as error:
        task_from_data(data, "t.yaml", lines)
    assert "needs the task's posture" in error.value.problems[0].reason


def test_readme_surface_block_loads(tmp_path):
    """The README's strength-surface block, in a task beside the example CSV, is valid and
    gives Table 5's strengths."""
    import shutil

    from tests.conftest import ROOT

    text = (ROOT / "docs" / "capability.md").read_text()
    section = text[text.index("\n## Strength surfaces\n") :]
    block = section.split("```yaml\n")[1].split("```")[0]
    shutil.copy(TASKS / "examples" / "elbow-flexion-surface-male.csv", tmp_path)
    task_text = (TASKS / "drilling-3.5kg.yaml").read_text()
    start = task_text.index("strength:\n")
    end = task_text.index("cycle:")
    path = tmp_path / "readme.yaml"
    path.write_text(task_text[:start] + block + task_text[end:])
    result = evaluate(load_task(path), str(path))
    means = {r.joint: r.strength_nm for r in result.rows if r.z == 0.0}
    assert means == {"shoulder_flexion": 75.620, "elbow_flexion": 75.141}
