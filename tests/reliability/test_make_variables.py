"""The Makefile checks every variable that reaches a shell before any command runs."""

from __future__ import annotations

import pytest

from ..conftest import ROOT
from .conftest import one_line_error, run, snapshot


@pytest.mark.parametrize("target, assignment, name", [
    ("slurm", "VELOCITIES=1.5;2.5", "VELOCITIES"),
    ("sweep", "FLUIDS=base&&touch pwned", "FLUIDS"),
    ("sweep", "SET=flow.inlet_velocity=1;touch pwned", "SET"),
    ("report", "STUDY=s1`touch pwned`", "STUDY"),
    ("flow", "RUN=a b", "RUN"),
    ("test", "K=x' or 'y", "K"),
    ("slurm", "PARTITION=p|touch pwned", "PARTITION"),
    ("convergence", "CONV_SEEDS=3>pwned", "CONV_SEEDS"),
])
def test_unsafe_variable_stops_make(tmp_path, target, assignment, name):
    runs = tmp_path / "runs"
    runs.mkdir()
    before = snapshot(tmp_path, ROOT / "runs") if (ROOT / "runs").exists() else snapshot(tmp_path)
    extra = [] if assignment.startswith("STUDY=") else ["STUDY=s1"]
    line = one_line_error(run(["make", "-s", "-C", ROOT, target, assignment, *extra, f"RUNS={runs}"], cwd=tmp_path,
                              timeout=30), f"{name}=", "allowed:")
    assert "Stop." in line
    after = snapshot(tmp_path, ROOT / "runs") if (ROOT / "runs").exists() else snapshot(tmp_path)
    assert after == before and not (tmp_path / "pwned").exists() and not (ROOT / "pwned").exists()


def test_safe_values_pass_the_check():
    r = run(["make", "-n", "-C", ROOT, "sweep", "STUDY=s1", "VELOCITIES=1.5,2.5", "SET=a.b=1 c.d=2e-3",
             "TIME=04:00:00"], timeout=30)
    assert r.returncode == 0, r.stderr
    assert "--velocities 1.5,2.5" in r.stdout and "--set a.b=1 --set c.d=2e-3" in r.stdout
    r = run(["make", "-n", "-C", ROOT, "test", "K=not (slow or mpi)"], timeout=30)
    assert r.returncode == 0 and "-k 'not (slow or mpi)'" in r.stdout
