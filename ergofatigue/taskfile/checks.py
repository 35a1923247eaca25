"""Checks of a valid task that look beyond its own fields: the strengths of its population,
the strength tables and recording it names.

Each check returns ``(location, reason)`` pairs (or :class:`~ergofatigue.errors.Problem` s);
:func:`ergofatigue.taskfile.load.task_from_data` reports them with the file and line. The files
are read with the plain readers of :mod:`ergofatigue.iotools`.
"""

from __future__ import annotations

from typing import Any

from ergofatigue.body.strength import SurfaceGrid, grid_from_rows, interpolate_nm
from ergofatigue.errors import Problem, TaskFileError
from ergofatigue.iotools.regular_file import regular_file_problem
from ergofatigue.iotools.strength_table import read_table_csv
from ergofatigue.model.percentiles import percentile_of_z, z_of_percentile
from ergofatigue.taskfile.reading import KeyLines, beside_task
from ergofatigue.taskfile.schema import Strength, StrengthSurface, Task
from ergofatigue.taskfile.wording import line_of

Location = tuple[str, ...]


def surface_grid(surface: StrengthSurface, task_path: str) -> SurfaceGrid:
    """The surface's table: its ``rows``, or its ``csv`` file read relative to ``task_path``.

    Raises ``ValueError`` with the reason (file and line, for a CSV table).
    """
    if surface.rows is not None:
        return grid_from_rows(surface.axes, surface.rows)
    assert surface.csv is not None  # the schema gives one of the two
    return read_table_csv(beside_task(task_path, surface.csv), surface.axes)


def posture_angles(task: Task, axes: tuple[str, ...]) -> list[float] | None:
    """The task's anatomical angles [deg] on ``axes``; None when it gives torques, not a posture."""
    if task.torques_nm is not None:
        return None
    posture = task.posture
    return [0.0 if posture is None else float(getattr(posture, axis)) for axis in axes]


def surface_at_posture(
    task: Task, surface: StrengthSurface, path: str, field: str
) -> tuple[float, float, SurfaceGrid, list[float]]:
    """Mean and SD [N·m] of a strength surface at the task's posture, the grid and the angles.

    ``field`` is the entry's place in the file (e.g. ``strength.elbow_flexion``). Raises
    :class:`TaskFileError` (one problem: file, field, reason) for a table that cannot be read
    or a posture outside its grid (unless the surface clamps).
    """
    where = f"{field}.surface"
    angles = posture_angles(task, surface.axes)
    if angles is None:
        raise TaskFileError.single(
            path,
            where,
            "a strength surface needs the task's posture, but the task gives torques_nm instead",
        )
    try:
        grid = surface_grid(surface, path)
        mean, sd = interpolate_nm(grid, angles, clamp=surface.clamp)
    except ValueError as error:
        raise TaskFileError.single(
            path, where + (".csv" if surface.csv else ""), str(error)
        ) from None
    return float(mean), float(sd), grid, angles


def strength_entries(task: Task) -> list[tuple[Location, Strength]]:
    """Every strength of the task, with its place: ``strength`` and ``capability.strength_by_sex``."""
    entries: list[tuple[Location, Strength]] = [
        (("strength", action), strength) for action, strength in task.strength.items()
    ]
    if task.capability is not None:
        entries += [
            (("capability", "strength_by_sex", sex, action), strength)
            for sex, table in task.capability.strength_by_sex.items()
            for action, strength in table.items()
        ]
    return entries


def surface_problems(task: Task, path: str) -> list[tuple[Location, str]]:
    """(location, reason) of every strength surface of ``task`` that cannot be used.

    The table is read and the task's posture is looked up in it, as evaluating will do
    (:func:`ergofatigue.pipeline.strengths.strength_at_posture`).
    """
    problems = []
    for loc, strength in strength_entries(task):
        if strength.surface is None:
            continue
        try:
            surface_at_posture(task, strength.surface, path, ".".join(loc))
        except TaskFileError as error:
            problem = error.problems[0]
            problems.append((tuple(problem.field.split(".")), problem.reason))
    return problems


def motion_problems(task: Task, path: str) -> list[tuple[Location, str]]:
    """(location, reason) of what makes a motion task unusable before its recording is read:
    a recording that is not there (or not a regular file), a strength table that cannot be
    read. (The recording's contents, and its postures on a strength surface, are checked when
    it is evaluated: it may be large.)
    """
    assert task.motion is not None
    problems: list[tuple[Location, str]] = []
    recording = regular_file_problem(beside_task(path, task.motion.file))
    if recording is not None:
        problems.append((("motion", "file"), recording))
    for action, strength in task.strength.items():
        if strength.surface is not None:
            try:
                surface_grid(strength.surface, path)
            except ValueError as error:
                problems.append((("strength", action, "surface"), str(error)))
    return problems


def impossible_strengths(task: Task, path: str, data: Any, key_lines: KeyLines) -> list[Problem]:
    """Strengths mean + z·SD ≤ 0 for a member of the population or of a criterion."""
    members = [(z, percentile_of_z(z)) for z in task.population.z_scores()]
    if task.population.percentiles is not None:
        members = list(zip(task.population.z_scores(), task.population.percentiles, strict=True))
    members += [
        (z_of_percentile(c.percentile), c.percentile)
        for c in task.criteria or ()
        if c.percentile is not None
    ]
    problems = []
    for action, strength in task.strength.items():
        if strength.mean_nm is None:  # a surface: checked per member when evaluated
            continue
        z, percentile = min(members)
        value = strength.mean_nm + z * strength.sd_nm
        if value <= 0:
            problems.append(
                Problem(
                    path,
                    f"strength.{action}",
                    f"mean + z·SD = {value:.4g} N·m ≤ 0 at percentile {percentile:.4g} % "
                    f"(z = {z:+.3g}): no such worker; narrow the population or check the SD",
                    line_of(data, ("strength", action), key_lines),
                )
            )
    return problems
