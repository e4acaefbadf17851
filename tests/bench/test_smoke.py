"""The benchmark scripts still run on today's contracts (tiny sizes; `make bench` runs them at full size and
the figures are theirs, not these tests')."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from ..conftest import DEFAULT_CASE, ROOT

pytestmark = pytest.mark.openfoam


def _bench(script: str, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(ROOT / "bench" / script), *args], capture_output=True, text=True,
                          cwd=ROOT, stdin=subprocess.DEVNULL, timeout=timeout)


def test_bench_post_runs_on_todays_event_tables(tmp_path):
    r = _bench("bench_post.py", "--impacts", "2000", "--snapshots", "20000", "--out", str(tmp_path / "bench"))
    assert r.returncode == 0, r.stderr[-2000:]
    assert "generated 2,000 impacts, 20,000 snapshot rows" in r.stdout
    report = json.loads((tmp_path / "bench" / "bench-post.json").read_text())
    figures = report["figures"]
    assert set(figures) == {"read whole, CSV", "streamed, CSV", "streamed, Parquet", "streamed, Parquet near impacts",
                            "impacts only, CSV", "impacts only, Parquet"}
    # every path pairs the same leaders; the impacts-only runs have no snapshots to pair with
    assert {figures[k]["pairs"] for k in ("read whole, CSV", "streamed, CSV", "streamed, Parquet",
                                          "streamed, Parquet near impacts")} == {1000}
    assert figures["impacts only, Parquet"]["pairs"] == 0
    assert sum(report["sizes"]["parquet"].values()) < sum(report["sizes"]["csv"].values())


def test_bench_dispersion_times_both_variants(tiny_study, tmp_path):
    out = tmp_path / "bench"
    flows = tmp_path / "flows"        # a copy: the tiny study's cache stays as the study left it
    shutil.copytree(tiny_study.study_dir / "flows", flows, ignore=shutil.ignore_patterns("*.lock"))
    r = _bench("bench_dispersion.py", "--case", str(DEFAULT_CASE), "--velocity", "2.5", "--end-time", "0.005", "--repeats", "1", "--out", str(out),
               "--flow-cache", str(flows))
    # exit 0 or 1 (the ratio against the target is not what a 0.005 s run measures)
    assert r.returncode in (0, 1), r.stderr[-2000:]
    report = json.loads((out / "bench-dispersion.json").read_text())
    assert set(report["coupled_step_s"]) == {"none", "anisotropic"}
    assert all(len(t) == 1 and t[0] > 0 for t in report["coupled_step_s"].values())
    assert "| `anisotropic` |" in r.stdout


def test_bench_coupling_runs_on_the_cached_flow(tiny_study, tmp_path):
    out = tmp_path / "bench"
    flows = tmp_path / "flows"        # a copy: the tiny study's cache stays as the study left it
    shutil.copytree(tiny_study.study_dir / "flows", flows, ignore=shutil.ignore_patterns("*.lock"))
    # the stock solver and the lattice variant with LIGGGHTS alone beside it: the set-up of the other three is
    # coupled-120's, ~30 s each (the member's rendering and release), for no path of the script they would add
    r = _bench("bench_coupling.py", "--case", str(DEFAULT_CASE), "--preset", "coarse", "--steps", "1", "--particles", "200", "--repeats", "1",
               "--variants", "pimpleFoam,coupled-10k", "--out", str(out), "--flow-cache", str(flows))
    assert r.returncode == 0, r.stderr[-2000:]
    # the cached flow: the tests' case on `coarse` at its own velocity and fluid is the tiny study's good member's
    assert "flow cache: reusing" in r.stdout and "steady flow on the" not in r.stdout, r.stdout[-2000:]
    report = json.loads((out / "bench-coupling.json").read_text())
    assert set(report["wall_time_s"]) == {"pimpleFoam", "coupled-10k"}
    assert all(len(t) == 1 and t[0] > 0 for t in report["wall_time_s"].values())
    assert report["particles"]["C"] == 200


@pytest.mark.mpi
def test_bench_scaling_runs_on_one_and_two_ranks(tmp_path):
    out = tmp_path / "bench"
    r = _bench("bench_scaling.py", "--preset", "coarse", "--ranks", "1,2", "--steps", "1", "--iterations", "2",
               "--base-iterations", "5", "--particles", "100", "--repeats", "1", "--out", str(out),
               "--variants", "steadyFlow,coupled-10k,dem-10k")
    assert r.returncode == 0, r.stderr[-2000:]
    report = json.loads((out / "bench-scaling.json").read_text())
    names = {row["run"] for row in report["table"]}
    for variant in ("steadyFlow", "coupled-10k", "dem-10k"):
        assert {f"{variant}-np1", f"{variant}-np2"} <= names, names
    assert all(t[0] > 0 for t in report["wall_time_s"].values())
    assert "speed-up" in r.stdout
