"""`make slurm SUBMIT=1` against a real SLURM (the private cluster of scripts/local-slurm): a tiny study of two
members (shortened pipes, coarse near-wall cells, a short coupled run) on 2 MPI ranks each.

1. The first submission, with the srun launcher, has its second member made to fail (a file where its flow/
   case folder goes): the first member finishes, the array task of the second fails, and the report job
   (afterany) still runs and reports the one finished member.
2. The cause removed, the same study is submitted again with the mpirun launcher: only the unfinished member is
   in the array; it finishes and the report covers both.
3. Both members' event tables and analysis equal those of the same members run locally (`contraction sweep`).
"""

from __future__ import annotations

import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ..conftest import DEFAULT_CASE, ROOT

pytestmark = [pytest.mark.openfoam]

STUDY = "cluster"
FIRST, SECOND = "u2.5-crosslinked-s1", "u2.5-crosslinked-s2"
TINY = ("geometry.L1=0.06", "geometry.L2=0.03", "release.distance=0.03", "dem.end_time=0.02",
        "mesh.wall_cell=0.9", "mesh.edge_cell=1.5", "flow.max_iterations=400")
WAIT_S = 900


def _make_slurm(runs: Path, env: dict[str, str], launcher: str) -> subprocess.CompletedProcess:
    return subprocess.run(["make", "--no-print-directory", "slurm", f"CASE={DEFAULT_CASE}", f"STUDY={STUDY}",
                           f"RUNS={runs}", "VELOCITIES=2.5", "FLUIDS=crosslinked", "REPEATS=2", "PRESET=coarse", "NP=2",
                           f"LAUNCHER={launcher}", "TIME=00:20:00", "SUBMIT=1", f"SET={' '.join(TINY)}"],
                          cwd=ROOT, env=env, capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=600)


def _contraction(*args: str | Path, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "contraction.cli", *map(str, args)], cwd=ROOT, env=env,
                          capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=900)


def _wait_for_queue(env: dict[str, str], jobs: list[str]) -> float:
    """Wait until none of the jobs is queued or running; returns the seconds waited."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < WAIT_S:
        out = subprocess.run(["squeue", "-h", "-j", ",".join(jobs)], env=env, capture_output=True,
                             text=True).stdout.strip()
        if not out:
            return time.monotonic() - t0
        time.sleep(2)
    pytest.fail(f"SLURM jobs {jobs} still queued after {WAIT_S} s")


def _job_ids(stdout: str) -> list[str]:
    found = re.search(r"member array job (\d+) \(\d+ tasks\), report job (\d+)", stdout)
    assert found, stdout
    return list(found.groups())


def _same_tables(a: Path, b: Path) -> None:
    for table in ("DEM/post/impacts.csv", "DEM/post/collisions.csv", "analysis/impacts.csv"):
        ta, tb = pd.read_csv(a / table), pd.read_csv(b / table)
        assert list(ta.columns) == list(tb.columns) and len(ta) == len(tb), table
        num = ta.select_dtypes("number").columns
        np.testing.assert_allclose(tb[num].to_numpy(float), ta[num].to_numpy(float), rtol=1e-12, atol=1e-15,
                                   err_msg=table)
        other = [c for c in ta.columns if c not in num]
        assert (ta[other].to_numpy() == tb[other].to_numpy()).all(), table


@pytest.fixture(scope="module")
def submitted(local_slurm, tmp_path_factory):
    runs = tmp_path_factory.mktemp("slurm-runs")
    env = local_slurm
    # render, then break the second member: a file where its flow case folder goes makes its mesh step fail
    r = _contraction("sweep", DEFAULT_CASE, "--study", STUDY, "--runs-dir", runs, "--velocities", "2.5",
                     "--fluids", "crosslinked", "--repeats", "2", "--preset", "coarse", "--np", "2",
                     *[a for s in TINY for a in ("--set", s)], "--render-only", env=env)
    assert r.returncode == 0, r.stderr
    broken = runs / STUDY / SECOND / "flow"
    broken.write_text("corrupted: a file where the member's flow/ case folder belongs\n")
    t0 = time.monotonic()
    first = _make_slurm(runs, env, "srun")
    assert first.returncode == 0, first.stdout + first.stderr
    first_wait = _wait_for_queue(env, _job_ids(first.stdout))
    first_report = (runs / STUDY / "report" / "report.md").read_text() \
        if (runs / STUDY / "report" / "report.md").is_file() else ""
    first_members = (runs / STUDY / "slurm" / "members.txt").read_text().splitlines()
    finished_first = {m: (runs / STUDY / m / ".done" / "member").is_file() for m in (FIRST, SECOND)}
    first_logs = {p.name: p.read_text(errors="replace") for p in (runs / STUDY / "slurm" / "logs").iterdir()}
    broken.unlink()
    second = _make_slurm(runs, env, "mpirun")
    assert second.returncode == 0, second.stdout + second.stderr
    second_wait = _wait_for_queue(env, _job_ids(second.stdout))
    return {"runs": runs, "first": first, "second": second, "first_report": first_report,
            "first_members": first_members, "finished_first": finished_first, "first_logs": first_logs,
            "waits": (first_wait, second_wait), "wall_s": time.monotonic() - t0}


def test_a_failed_member_leaves_the_other_and_the_report_job(submitted):
    s = submitted
    study = s["runs"] / STUDY
    assert s["first_members"] == [str(study / FIRST), str(study / SECOND)]
    assert s["finished_first"] == {FIRST: True, SECOND: False}
    member_logs = {k: v for k, v in s["first_logs"].items() if k.startswith("member-")}
    assert len(member_logs) == 2, sorted(s["first_logs"])
    failed = [v for v in member_logs.values() if "step mesh failed" in v or "contraction: error" in v]
    assert len(failed) == 1, member_logs
    assert any(k.startswith("report-") for k in s["first_logs"])
    assert "1 of 2 members finished" in s["first_report"]
    # the srun launcher ran the member's 2-rank coupled run through srun with the pmix plugin
    assert "slurm/bin/mpirun: srun --ntasks=2 --mpi=pmix" in (study / FIRST / "CFD" / "log.couplingFoam").read_text()


def test_the_resubmission_runs_only_the_unfinished_member(submitted):
    s = submitted
    study = s["runs"] / STUDY
    assert "array of the 1 unfinished of 2 members" in s["second"].stdout
    assert (study / "slurm" / "members.txt").read_text().splitlines() == [str(study / SECOND)]
    assert re.search(r"^#SBATCH --array=1-1$", (study / "slurm" / "members.sbatch").read_text(), re.M)
    assert all((study / m / ".done" / "member").is_file() for m in (FIRST, SECOND))
    report = (study / "report" / "report.md").read_text()
    assert "2 of 2 members finished" in report
    assert (study / "report" / "pictures" / FIRST / "wall.png").is_file()
    # the mpirun launcher: Open MPI's own mpirun in the allocation, no srun shim
    assert "slurm/bin/mpirun" not in (study / SECOND / "CFD" / "log.couplingFoam").read_text()
    assert not (study / "slurm" / "bin" / "mpirun").exists()


def test_members_equal_a_local_run_of_the_same_members(submitted, tmp_path):
    s = submitted
    local = tmp_path / "local"
    r = _contraction("sweep", DEFAULT_CASE, "--study", STUDY, "--runs-dir", local, "--velocities", "2.5",
                     "--fluids", "crosslinked", "--repeats", "2", "--preset", "coarse", "--np", "2", "-j", "1",
                     "--no-progress", *[a for x in TINY for a in ("--set", x)])
    assert r.returncode == 0, r.stdout + r.stderr
    for m in (FIRST, SECOND):
        _same_tables(local / STUDY / m, s["runs"] / STUDY / m)
    print(f"SLURM submissions: {s['wall_s']:.0f} s (waits {s['waits'][0]:.0f} s, {s['waits'][1]:.0f} s)")
