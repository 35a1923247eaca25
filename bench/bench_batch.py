"""Batch throughput: `ergofatigue evaluate FOLDER` over 10 000 generated task files.

Generates varied tasks (worker, posture, held mass, push force, strengths, schedule, criteria)
in a temporary folder, runs the console script once over the folder (JSON report to a file) and
once per file on a sample, and prints tasks per second, the speed-up over the per-file loop and
the peak resident memory of the batch run (ru_maxrss of the child processes: the largest of the
main process and its workers). Usage: python bench/bench_batch.py [N_TASKS] [JOBS]
"""

from __future__ import annotations

import os
import random
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# The console script of this interpreter's install, as the tests run it; PATH may hold a
# wrapper instead (pyenv's shims add ~100 ms of shell to every start).
_BESIDE = Path(sys.executable).with_name("ergofatigue")
SCRIPT = str(_BESIDE) if _BESIDE.exists() else shutil.which("ergofatigue") or "ergofatigue"

TEMPLATE = """\
name: generated task {i}
worker: {{sex: {sex}, height_m: {height:.3f}, mass_kg: {mass:.1f}}}
population: {{percentiles: [5, 25, 50, 75, 95]}}
posture: {{shoulder_flexion: {sf:.1f}, shoulder_adduction: {sa:.1f}, elbow_flexion: {ef:.1f}}}
loads:
  held_mass_kg: {held:.2f}
  forces:
    - {{magnitude_n: {push:.2f}, direction: along_forearm}}
strength:
  shoulder_flexion: {{mean_nm: {s1:.2f}, sd_nm: {s1sd:.2f}}}
  shoulder_extension: {{mean_nm: {s1:.2f}, sd_nm: {s1sd:.2f}}}
  shoulder_adduction: {{mean_nm: {s2:.2f}, sd_nm: {s2sd:.2f}}}
  shoulder_abduction: {{mean_nm: {s2:.2f}, sd_nm: {s2sd:.2f}}}
  elbow_flexion: {{mean_nm: {s4:.2f}, sd_nm: {s4sd:.2f}}}
  elbow_extension: {{mean_nm: {s4:.2f}, sd_nm: {s4sd:.2f}}}
# Humeral rotation carries a torque in these postures but has no strength here: left unjudged
# on purpose, as 0.1 did with a note (a loaded action without strength is an error now).
unevaluated: [humeral_internal_rotation, humeral_external_rotation]
cycle: {{work_s: {work:.0f}, rest_s: {rest:.0f}, required_cycles: {required}}}
criteria:
  - {{percentile: 5, sustainable: true}}
  - {{percentile: 50, min_cycles_per_shift: 100}}
"""


def generate(folder: Path, n: int, seed: int = 1) -> None:
    """``n`` varied task files in 20 group folders below ``folder`` (also the signal tests')."""
    for g in range(20):
        (folder / f"group{g:02d}").mkdir(parents=True, exist_ok=True)
    rng = random.Random(seed)
    for i in range(n):
        s1, s2, s4 = rng.uniform(60, 90), rng.uniform(50, 80), rng.uniform(55, 85)
        text = TEMPLATE.format(
            i=i,
            sex=rng.choice(["male", "female"]),
            height=rng.uniform(1.5, 1.95),
            mass=rng.uniform(50, 110),
            sf=rng.uniform(0, 120),
            sa=rng.uniform(-60, 20),
            ef=rng.uniform(10, 140),
            held=rng.uniform(0, 4),
            push=rng.uniform(0, 40),
            s1=s1,
            s1sd=0.23 * s1,
            s2=s2,
            s2sd=0.23 * s2,
            s4=s4,
            s4sd=0.24 * s4,
            work=rng.choice([10, 20, 30, 60]),
            rest=rng.choice([0, 15, 30, 60, 120]),
            required=rng.choice([100, 500, 2000]),
        )
        (folder / f"group{i % 20:02d}" / f"task{i:05d}.yaml").write_text(text)


def main(n: int = 10_000, jobs: int = 2, sample: int = 20) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "tasks"
        generate(folder, n)
        report = Path(tmp) / "report.json"
        load = os.getloadavg()[0]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        done = subprocess.run(
            [
                SCRIPT,
                "evaluate",
                str(folder),
                "--format",
                "json",
                "--output",
                str(report),
                "--jobs",
                str(jobs),
            ],
            capture_output=True,
        )
        batch_s = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        peak_mb = after.ru_maxrss / 1024
        # CPU time of the run and its workers: steadier than wall time on a shared machine.
        cpu_s = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
        if done.returncode not in (0, 1):
            raise SystemExit(done.stderr.decode()[:2000])
        files = sorted(folder.rglob("*.yaml"))[:sample]
        start = time.perf_counter()
        for path in files:
            subprocess.run(
                [SCRIPT, "evaluate", str(path), "--format", "json"],
                capture_output=True,
                check=False,
            )
        per_file_s = (time.perf_counter() - start) / len(files)
    print(
        f"batch: {n} tasks in {batch_s:.2f} s with --jobs {jobs}: {n / batch_s:.0f} tasks/s "
        f"(exit code {done.returncode}, report {report.name}); CPU time of all its processes "
        f"{cpu_s:.2f} s = {cpu_s / n * 1000:.2f} ms per task; load average before {load:.2f}"
    )
    print(
        f"per-file loop: {per_file_s * 1000:.0f} ms per file over a sample of {len(files)}: "
        f"{1 / per_file_s:.2f} tasks/s"
    )
    print(f"speed-up of the batch over the per-file loop: {per_file_s * n / batch_s:.0f}x")
    print(f"peak memory (max RSS of the batch run's processes): {peak_mb:.0f} MB")


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:]]
    main(*args)
