"""Start-up cost: `ergofatigue evaluate` on the example task vs. the import floor of its deps.

Runs both commands interleaved, N times each, and prints the medians and their ratio
(target: evaluate ≤ 1.5 × floor). Usage: python bench/bench_startup.py [N]

``python bench/bench_startup.py --instructions`` counts instead the instructions each runs once
under valgrind (about a minute): the same to ±1 % from run to run however busy the machine is,
where the timed ratio moves by ±0.1 on a shared one; the figure to compare two versions by.

Both run with bytecode caching on, as an installed package runs (pip writes the .pyc files of
every dependency): with ``PYTHONDONTWRITEBYTECODE`` set, only ergofatigue's own modules would
be compiled from source on every run, and the comparison would be unfair. The first (warm-up)
run writes the caches.
"""

from __future__ import annotations

import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FLOOR = [
    sys.executable,
    "-c",
    "import numpy, yaml, typer; from pydantic import BaseModel; "
    "from rich.console import Console; from rich.table import Table",
]
# The console script of this interpreter's install, as the tests run it; PATH may hold a
# wrapper instead (pyenv's shims add ~100 ms of shell to every start).
_BESIDE = Path(sys.executable).with_name("ergofatigue")
SCRIPT = str(_BESIDE) if _BESIDE.exists() else shutil.which("ergofatigue") or "ergofatigue"
EVALUATE = [SCRIPT, "evaluate", str(ROOT / "tasks" / "drilling-3.5kg.yaml")]


ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def wall_s(command: list[str]) -> tuple[float, float]:
    """(wall time, CPU time) of one run [s]: CPU time (user + system) of the child is less
    disturbed by other work on a shared machine."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(
        command, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV
    )
    # 1: the paper's task is evaluated and fails the built-in policy (no rest); anything else
    # is a broken run, not a start-up to time.
    if done.returncode not in (0, 1):
        raise SystemExit(f"{command}: exit code {done.returncode}")
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def instructions(command: list[str]) -> int:
    """Instructions one run executes (valgrind's callgrind; its profile is thrown away)."""
    done = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", *command],
        check=False,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        env=ENV,
        text=True,
    )
    found = re.search(r"Collected : (\d+)", done.stderr)
    if done.returncode not in (0, 1) or found is None:
        raise SystemExit(f"{command} under valgrind: exit code {done.returncode}")
    return int(found.group(1))


def main_instructions() -> None:
    wall_s(FLOOR), wall_s(EVALUATE)  # write the bytecode caches
    f, e = instructions(FLOOR), instructions(EVALUATE)
    print(
        f"instructions  import floor {f / 1e6:7.1f} M, evaluate (table) {e / 1e6:7.1f} M: ", end=""
    )
    print(f"ratio {e / f:.3f} (target ≤ 1.5)")


def main(runs: int = 15) -> None:
    wall_s(FLOOR), wall_s(EVALUATE)  # warm the file cache and write the bytecode caches
    floor, evaluate = [], []
    for _ in range(runs):
        floor.append(wall_s(FLOOR))
        evaluate.append(wall_s(EVALUATE))
    for kind, index in (("wall", 0), ("CPU", 1)):
        f = statistics.median(r[index] for r in floor)
        e = statistics.median(r[index] for r in evaluate)
        print(
            f"{kind:4}  import floor {f * 1000:7.1f} ms, evaluate (table) {e * 1000:7.1f} ms, ",
            end="",
        )
        print(f"medians over {runs} runs: ratio {e / f:.2f} (target ≤ 1.5)")


if __name__ == "__main__":
    if sys.argv[1:] == ["--instructions"]:
        main_instructions()
    else:
        main(int(sys.argv[1]) if len(sys.argv) > 1 else 15)
