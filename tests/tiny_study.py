"""The tiny study of the study and reliability tests: 2 real members (coarse mesh, 30 mm release, 0.03 s coupled
run) through the real pipeline (gmsh, simpleFoam, couplingFoam + LIGGGHTS, erosion-post), run once per session.

The base-fluid member is made to fail on purpose: a corrupted ``flow`` (a file where the member's flow case
folder goes) makes its mesh step fail; the crosslinked member finishes. Then the cause is removed and the same
sweep runs again.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

import pytest
import tomli_w

from .conftest import DEFAULT_CASE, ROOT, require

STUDY = "tiny"
#: short release and coupled run; OpenFOAM/LIGGGHTS writes (restarts) every 0.005 s
TINY_SET = ("release.distance=0.03", "dem.end_time=0.03", "dem.write_every=2500")
GOOD = "u2.5-crosslinked-s1"
BAD = "u2.5-base-s1"


def contraction(*args: str | Path, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "contraction.cli", *map(str, args)], capture_output=True,
                          text=True, cwd=ROOT, stdin=subprocess.DEVNULL, timeout=timeout)


def sweep_args(runs: Path, *extra: str) -> list[str]:
    args = ["sweep", str(DEFAULT_CASE), "--study", STUDY, "--runs-dir", str(runs), "--velocities", "2.5",
            "--fluids", "crosslinked,base", "--repeats", "1", "--preset", "coarse", "-j", "2", "--np", "1"]
    for s in TINY_SET:
        args += ["--set", s]
    return args + list(extra)


def good_member_copy(study_dir: Path, run_dir: Path, *, recorders: dict | None = None) -> Path:
    """A new member directory ``run_dir`` with the case of the study's finished crosslinked member, its flow taken
    from the study's cache (the same content key) instead of solved again; ``recorders`` changes that section."""
    raw = tomllib.loads((study_dir / GOOD / "member.toml").read_text())
    raw["run"]["flow_cache"] = str(study_dir / "flows")
    if recorders:
        raw.setdefault("recorders", {}).update(recorders)
    run_dir.mkdir(parents=True)
    (run_dir / "member.toml").write_text(tomli_w.dumps(raw))
    return run_dir


def tree_state(d: Path) -> dict[str, tuple[int, int]]:
    """(mtime_ns, size) of every file below d: shows whether anything was rewritten."""
    return {str(p.relative_to(d)): (p.stat().st_mtime_ns, p.stat().st_size) for p in sorted(d.rglob("*"))
            if p.is_file() and p.name not in (".sweep.lock", ".member.lock")}


@dataclass(frozen=True)
class TinyStudy:
    runs: Path
    first: subprocess.CompletedProcess       # the sweep with the corrupted member
    first_report: subprocess.CompletedProcess
    first_report_md: str                     # the report when only the crosslinked member had finished
    second: subprocess.CompletedProcess      # the same sweep after removing the cause
    good_before: dict[str, tuple[int, int]]  # the finished member's files before / after the second sweep
    good_after: dict[str, tuple[int, int]]
    first_seconds: float
    second_seconds: float
    finished_after_first: dict[str, bool]    # member -> .done/member after the first sweep
    status_after_first: dict[str, dict]      # member -> its sweep.json after the first sweep

    @property
    def study_dir(self) -> Path:
        return self.runs / STUDY


@pytest.fixture(scope="session")
def tiny_study(tmp_path_factory) -> TinyStudy:
    require("mpirun", "simpleFoam", "gmshToFoam")
    runs = tmp_path_factory.mktemp("runs")
    rendered = contraction(*sweep_args(runs, "--render-only"))
    assert rendered.returncode == 0, rendered.stderr
    bad_flow = runs / STUDY / BAD / "flow"
    bad_flow.write_text("corrupted: a file where the member's flow/ case folder belongs\n")

    t0 = time.perf_counter()
    first = contraction(*sweep_args(runs))
    first_seconds = time.perf_counter() - t0
    first_report = contraction("report", "--study", STUDY, "--runs-dir", runs)
    report_md = runs / STUDY / "report" / "report.md"
    first_report_md = report_md.read_text() if report_md.is_file() else ""

    finished_after_first = {m: (runs / STUDY / m / ".done" / "member").is_file() for m in (GOOD, BAD)}
    status_after_first = {m: read_json(runs / STUDY / m / "sweep.json") for m in (GOOD, BAD)}
    good_before = tree_state(runs / STUDY / GOOD)
    bad_flow.unlink()                                       # fix the cause
    t0 = time.perf_counter()
    second = contraction(*sweep_args(runs))
    second_seconds = time.perf_counter() - t0
    good_after = tree_state(runs / STUDY / GOOD)
    return TinyStudy(runs, first, first_report, first_report_md, second, good_before, good_after, first_seconds,
                     second_seconds, finished_after_first, status_after_first)


def read_json(path: Path) -> dict:
    return json.loads(path.read_text())
