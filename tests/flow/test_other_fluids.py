"""The base (turbulent, kOmegaSST) and power-law fluids run through the real simpleFoam."""

from __future__ import annotations

import json

import pytest

from tests.conftest import require, run_contraction

pytestmark = pytest.mark.openfoam


def test_power_law_fluid_pressure_gradient(tmp_path, default_case):
    """Developed power-law pipe flow: dp/dz = -4 K ((3n+1)/(4n) 8U/D)^n / D (upstream, 2.5 m/s)."""
    require("simpleFoam")
    run_dir = tmp_path / "pl"
    # the shear-thinning solution stalls at residuals ~3e-4 near the step; the developed upstream part is
    # reached within a few hundred iterations (0.5 % after 1500), so a short run checks it. The downstream pipe,
    # not checked here, is shortened to 50 mm: the upstream gradient is the same to 5 digits (+1.55 % after 300
    # iterations with 200 mm and 50 mm), in two thirds of the time
    proc = run_contraction("flow", default_case, "--run-dir", run_dir, "--set", 'fluid.name="powerLaw"',
                           "--set", "flow.max_iterations=300", "--set", "geometry.L2=0.05")
    assert proc.returncode == 0, proc.stderr
    s = json.loads((run_dir / "flow" / "flow-summary.json").read_text())
    K, n, U, D = 1.2, 0.6, 2.5, 0.05
    assert s["dpdz_upstream_theory_Pa_m"] == pytest.approx(-4 * K * ((3 * n + 1) / (4 * n) * 8 * U / D) ** n / D)
    assert abs(s["dpdz_upstream_error"]) < 0.05
    assert s["outlet_flux_m3s"] == pytest.approx(s["inlet_flux_m3s"], rel=1e-3)
    transport = (run_dir / "flow" / "constant" / "transportProperties").read_text()
    assert "transportModel  powerLaw;" in transport


def test_base_fluid_turbulent_case_runs(tmp_path, default_case):
    """kOmegaSST with wall functions and a 1/7 power-law inlet: converges a short run, mass conserved."""
    require("simpleFoam")
    run_dir = tmp_path / "base"
    proc = run_contraction("flow", default_case, "--run-dir", run_dir, "--set", 'fluid.name="base"',
                           "--set", "flow.max_iterations=150", "--set", "geometry.L2=0.05")
    assert proc.returncode == 0, proc.stderr
    cfd = run_dir / "flow"
    for f in ("k", "omega", "nut"):
        assert (cfd / "0" / f).is_file()
    assert "simulationType  RAS;" in (cfd / "constant" / "turbulenceProperties").read_text()
    s = json.loads((cfd / "flow-summary.json").read_text())
    assert s["reynolds_upstream"] == pytest.approx(4903.8, rel=1e-3)
    assert s["outlet_flux_m3s"] == pytest.approx(s["inlet_flux_m3s"], rel=1e-3)
    assert s["pressure_drop_Pa"] > 0
