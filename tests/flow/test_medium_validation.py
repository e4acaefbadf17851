"""Slow validation (`make validate`, not in `make test`): the laminar 2.5 m/s crosslinked flow on the medium mesh
(downstream pipe lengthened to 1.5 m so that the flow develops), far-upstream and far-downstream dp/dz within 3 %
of Hagen-Poiseuille. Measured: +0.17 % and +0.80 % (235,200 cells, 2 ranks, ~14 min on 2 cores)."""

from __future__ import annotations

import json

import pytest

from tests.conftest import require, run_contraction

pytestmark = [pytest.mark.slow, pytest.mark.openfoam, pytest.mark.mpi]


def test_medium_mesh_pressure_gradients_within_three_percent(tmp_path, default_case):
    require("simpleFoam", "gmshToFoam", "mpirun")
    run_dir = tmp_path / "medium"
    proc = run_contraction("flow", default_case, "--run-dir", run_dir, "--np", "2",
                           "--set", "mesh.preset=medium", "--set", "geometry.L2=1.5", "--set", "mesh.largest_cell=1.2",
                           "--set", "flow.residual=1e-6")
    assert proc.returncode == 0, proc.stderr
    s = json.loads((run_dir / "flow" / "flow-summary.json").read_text())
    assert s["cells"] > 180_000 and s["downstream_x_plus"] >= 0.05
    assert abs(s["dpdz_upstream_error"]) < 0.03
    assert abs(s["dpdz_downstream_error"]) < 0.03
    assert s["outlet_flux_m3s"] == pytest.approx(s["inlet_flux_m3s"], rel=1e-3)
