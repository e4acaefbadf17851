"""Laminar 2.5 m/s crosslinked flow on the coarse mesh with the real simpleFoam, serial and on 2 MPI ranks.

Theory: Hagen-Poiseuille, dp/dz = -32 mu U / D^2 (upstream U = 2.5 m/s; downstream U (D1/D2)^2 = 10 m/s).
The downstream pipe of the paper (200 mm) is too short for the flow to develop at Re = 680 (entrance length
~0.05 Re D = 0.85 m), so the downstream check runs on a pipe lengthened to 1.5 m (x/(D Re) = 0.053 at the start
of the fitted stretch); the default geometry's downstream value is recorded, not compared.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from contraction.steps.foamrun import solver_iterations
from tests.conftest import require, run_contraction

pytestmark = pytest.mark.openfoam


def _run(tmp_path_factory, default_case, name: str, *extra: str) -> dict:
    require("simpleFoam", "gmshToFoam", "mpirun")
    run_dir = tmp_path_factory.mktemp(name) / "member"
    proc = run_contraction("flow", default_case, "--run-dir", run_dir, *extra)
    assert proc.returncode == 0, proc.stderr + proc.stdout
    return json.loads((run_dir / "flow" / "flow-summary.json").read_text()) | {"run_dir": str(run_dir)}


@pytest.fixture(scope="module")
def serial(tmp_path_factory, default_case):
    return _run(tmp_path_factory, default_case, "serial")


@pytest.fixture(scope="module")
def parallel(tmp_path_factory, default_case):
    return _run(tmp_path_factory, default_case, "mpi", "--np", "2")


@pytest.fixture(scope="module")
def long_downstream(tmp_path_factory, default_case):
    return _run(tmp_path_factory, default_case, "long", "--set", "geometry.L2=1.5", "--set", "mesh.largest_cell=1.6")


def test_inlet_and_outlet_flux_equal(serial):
    assert serial["inlet_flux_m3s"] > 0
    assert serial["outlet_flux_m3s"] == pytest.approx(serial["inlet_flux_m3s"], rel=1e-3)


def test_inlet_flux_is_the_bulk_velocity(serial):
    assert serial["inlet_flux_m3s"] == pytest.approx(2.5 * serial["inlet_area"], rel=1e-9)


def test_upstream_pressure_gradient_is_hagen_poiseuille(serial):
    assert serial["dpdz_upstream_theory_Pa_m"] == pytest.approx(-32 * 0.375 * 2.5 / 0.05**2)
    assert abs(serial["dpdz_upstream_error"]) < 0.05


def test_downstream_pressure_gradient_is_hagen_poiseuille_once_developed(long_downstream):
    assert long_downstream["downstream_x_plus"] >= 0.05
    assert long_downstream["dpdz_downstream_theory_Pa_m"] == pytest.approx(-32 * 0.375 * 10.0 / 0.025**2)
    assert abs(long_downstream["dpdz_downstream_error"]) < 0.05
    assert abs(long_downstream["dpdz_upstream_error"]) < 0.05
    assert long_downstream["outlet_flux_m3s"] == pytest.approx(long_downstream["inlet_flux_m3s"], rel=1e-3)


def test_two_mpi_ranks_match_serial(serial, parallel):
    assert parallel["np"] == 2
    for key in ("inlet_flux_m3s", "outlet_flux_m3s", "pressure_drop_Pa"):
        assert parallel[key] == pytest.approx(serial[key], rel=1e-6), key
    assert (Path(parallel["run_dir"]) / "flow" / "processor1").is_dir()


def test_two_mpi_ranks_take_the_serial_pressure_iterations(serial, parallel):
    # the pressure solver's settings must not make the parallel solve converge worse (foam-templates/steadyFlow:
    # the GAMG preconditioner's coarsest level is not solved directly, which on 2 ranks took 6x as long)
    logs = {run["np"]: Path(run["run_dir"]) / "flow" / "log.simpleFoam" for run in (serial, parallel)}
    p = {np_: solver_iterations(log, "p") for np_, log in logs.items()}
    assert p[1] > 0
    assert abs(p[2] - p[1]) <= 0.10 * p[1], p
    assert parallel["iterations"] == pytest.approx(serial["iterations"], rel=0.10)


def test_run_directory_layout(serial):
    run_dir = Path(serial["run_dir"])
    meta = json.loads((run_dir / "run.json").read_text())
    assert meta["status"] == "flow-done" and meta["geometry"]["z_step"] == 0.4
    assert meta["fluid"]["mu"] == 0.375 and meta["versions"]["openfoam"].startswith("1912")
    for wall in ("upstreamWall", "reducingWall", "downstreamWall"):
        assert (run_dir / "DEM" / "meshes" / f"{wall}.stl").is_file()


def test_existing_run_directory_is_not_overwritten(serial, default_case):
    proc = run_contraction("flow", default_case, "--run-dir", serial["run_dir"])
    assert proc.returncode == 2 and "--force" in proc.stderr


def test_converged_run_says_so(serial):
    assert serial["convergence"] == "residuals"
    assert serial["iterations"] < 4000
    assert set(serial["final_residuals"]) >= {"Ux", "Uy", "Uz", "p"}
    assert max(serial["final_residuals"].values()) < 1e-8


def test_stalled_run_ends_when_stationary(serial, tmp_path_factory, default_case):
    """Residuals that cannot reach residualControl (1e-14 here) stop the run once the inlet pressure and the
    peak speed are stationary (after 60 iterations, over a 20-iteration window, within 1e-3 of U2^2 and U2),
    long before max_iterations; the pressure drop is then within 1e-4 of the converged one."""
    s = _run(tmp_path_factory, default_case, "stall", "--set", "flow.residual=1e-14", "--set", "flow.stall_after=60",
             "--set", "flow.stall_window=20", "--set", "flow.stall_tolerance=1e-3")
    assert s["convergence"] == "stationary"
    assert 60 < s["iterations"] < serial["iterations"]
    assert s["pressure_drop_Pa"] == pytest.approx(serial["pressure_drop_Pa"], rel=1e-4)


def test_run_out_of_iterations_warns(tmp_path_factory, default_case):
    require("simpleFoam", "gmshToFoam")
    run_dir = tmp_path_factory.mktemp("short") / "member"
    proc = run_contraction("flow", default_case, "--run-dir", run_dir, "--set", "flow.max_iterations=5")
    assert proc.returncode == 0, proc.stderr
    s = json.loads((run_dir / "flow" / "flow-summary.json").read_text())
    assert s["convergence"] == "max_iterations" and s["iterations"] == 5
    assert "flow: warning:" in proc.stderr and "max_iterations = 5" in proc.stderr
