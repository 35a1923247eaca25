"""Inputs that are not regular files are refused at once, never read until they block.

A FIFO given as a task file, as a strength table or inside a batch folder used to block
forever; ``/dev/zero`` was read up to the size limit (or called a missing file). Every test that
could hang runs with a timeout, so a regression fails instead of stopping the suite: the
console script with one (one smoke test), the command line in this process within
:func:`tests.conftest.no_hang`, the loaders in a thread.
"""

from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from ergofatigue.errors import TaskFileError
from ergofatigue.taskfile import load_task
from tests.conftest import TASKS, no_hang, run_cli

pytestmark = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")

TASK = (TASKS / "drilling-3.5kg.yaml").read_text()


def _load_within(path: Path, seconds: float = 10.0) -> BaseException | None:
    """load_task(path) in a daemon thread: the exception it raised (None if none). Fails the
    test if it does not return in time (the blocked thread dies with the interpreter)."""
    outcome: list[BaseException | None] = []

    def target() -> None:
        try:
            load_task(path)
            outcome.append(None)
        except BaseException as error:  # handed to the test, whatever it is
            outcome.append(error)

    thread = threading.Thread(target=target, daemon=True)
    thread.start()
    thread.join(seconds)
    assert outcome, f"load_task({path}) did not return within {seconds} s (blocked?)"
    return outcome[0]


def test_a_fifo_task_file_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    error = _load_within(fifo)
    assert isinstance(error, TaskFileError)
    assert str(error) == (
        f"{fifo}: cannot read the file: it is a FIFO (named pipe), not a regular file"
    )


def test_a_fifo_task_file_through_the_console_script(tmp_path):
    os.mkfifo(tmp_path / "pipe.yaml")
    (tmp_path / "box.yaml").write_text(TASK)
    out = run_cli("evaluate", "pipe.yaml", "box.yaml", "--format", "csv", cwd=tmp_path, timeout=30)
    assert out.returncode == 2
    lines = out.stderr.decode().splitlines()
    assert (
        lines[0] == "pipe.yaml: cannot read the file: it is a FIFO (named pipe), not a regular file"
    )
    assert not any("Traceback" in line for line in lines)
    assert b"Fuselage drilling" in out.stdout  # the other file is still evaluated


def test_a_fifo_inside_a_batch_folder_does_not_block(tmp_path, cli):
    """Nor is it skipped in silence: a task file the batch cannot read is its problem."""
    os.mkfifo(tmp_path / "pipe.yaml")
    (tmp_path / "box.yaml").write_text(TASK)
    with no_hang(30):  # a blocked open is interrupted: an internal error, exit code 3
        out = cli("evaluate", ".", "--format", "csv", cwd=tmp_path)
    assert b"Fuselage drilling" in out.stdout
    assert out.returncode == 2 and b"Traceback" not in out.stderr
    assert out.stderr.decode().splitlines()[0] == (
        "pipe.yaml: cannot read the file: it is a FIFO (named pipe), not a regular file"
    )


def test_a_link_to_a_fifo_inside_a_batch_folder_is_its_problem_too(tmp_path, cli):
    """A link to a special file is read as a task file (and refused), never skipped."""
    os.mkfifo(tmp_path / "pipe")
    (tmp_path / "link.yaml").symlink_to(tmp_path / "pipe")
    (tmp_path / "box.yaml").write_text(TASK)
    with no_hang(30):
        out = cli("validate", ".", cwd=tmp_path)
    assert out.returncode == 2 and b"Traceback" not in out.stderr
    assert out.stderr.decode().splitlines()[0] == (
        "link.yaml: cannot read the file: it is a FIFO (named pipe), not a regular file"
    )


def test_a_fifo_strength_table_is_refused_without_blocking(tmp_path):
    os.mkfifo(tmp_path / "table.csv")
    text = TASK.replace(
        "  elbow_flexion: {mean_nm: 75.141, sd_nm: 18.470}",
        "  elbow_flexion:\n    surface: {axes: [elbow_flexion], csv: table.csv}",
    )
    (tmp_path / "task.yaml").write_text(text)
    error = _load_within(tmp_path / "task.yaml")
    assert isinstance(error, TaskFileError)
    [problem] = error.problems
    assert problem.field == "strength.elbow_flexion.surface.csv"
    assert problem.reason == (
        f"cannot read {tmp_path / 'table.csv'}: it is a FIFO (named pipe), not a regular file"
    )


def test_a_fifo_recording_is_refused_without_blocking(tmp_path):
    os.mkfifo(tmp_path / "motion.csv")
    text = "\n".join(
        [
            "name: recorded",
            "strength: {elbow_flexion: {mean_nm: 75.141, sd_nm: 18.470}}",
            "cycle: {work_s: 30}",
            "motion: {file: motion.csv}",
        ]
    )
    (tmp_path / "task.yaml").write_text(text + "\n")
    error = _load_within(tmp_path / "task.yaml")
    assert isinstance(error, TaskFileError)
    assert [str(p) for p in error.problems] == [
        f"{tmp_path / 'task.yaml'}:4: motion.file: {tmp_path / 'motion.csv'}: it is a FIFO "
        "(named pipe), not a regular file"
    ]


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="needs /dev/zero")
def test_dev_zero_is_a_device_not_a_missing_or_large_file():
    error = _load_within(Path("/dev/zero"))
    assert isinstance(error, TaskFileError)
    assert str(error) == (
        "/dev/zero: cannot read the file: it is a character device, not a regular file"
    )


def test_a_folder_is_not_a_task_file(tmp_path):
    (tmp_path / "a.yaml").mkdir()
    with pytest.raises(TaskFileError, match="it is a folder, not a regular file"):
        load_task(tmp_path / "a.yaml")
