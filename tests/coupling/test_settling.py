"""A single particle settling from rest in a quiescent liquid, couplingFoam + LIGGGHTS (real binaries), against
the drag law's own solution: terminal velocity within 1 %, approach curve within 2 % of the terminal velocity.
Two regimes: Stokes (Re_p ~ 1e-3, the paper's particle in the crosslinked fluid) and Re_p ~ 5."""

from __future__ import annotations

import numpy as np
import pytest
from contraction.steps.coupling_output import read_diagnostics
from contraction.validation.settling import SettlingSpec, approach_curve, run_settling

pytestmark = pytest.mark.openfoam

CASES = {
    # the paper's ceramsite in the crosslinked guar fluid: tau_p = 0.12 ms
    "stokes": SettlingSpec(),
    # a 1 mm sphere in a 10 mPa s liquid: Re_p ~ 5, beyond Dalla Valle's Stokes branch
    "re5": SettlingSpec(d=1e-3, rho_p=2500.0, rho_f=1000.0, mu=0.01, dem_dt=1e-5, dem_steps_per_cfd=10,
                        end_time=0.08),
}


@pytest.fixture(scope="module", params=list(CASES))
def settled(request, tmp_path_factory):
    spec = CASES[request.param]
    return spec, run_settling(spec, tmp_path_factory.mktemp(request.param) / "run")


def test_reynolds_regimes_span_one(settled):
    spec, r = settled
    re = spec.rho_f * r["v_terminal"] * spec.d / spec.mu
    assert (re < 1) if spec.mu > 0.1 else (re > 1)


def test_terminal_velocity_within_one_percent(settled):
    _, r = settled
    assert r["v"][-1] == pytest.approx(r["v_terminal"], rel=1e-2)


def test_approach_curve_within_two_percent(settled):
    spec, r = settled
    reference = approach_curve(spec, r["t"], r["alpha"])
    assert np.max(np.abs(r["v"] - reference)) / r["v_terminal"] < 2e-2
    # it does approach: half-way after a few relaxation times, not at once
    assert r["v"][0] < 0.5 * r["v_terminal"]


def test_diagnostics_locate_the_particle_every_step(settled):
    _, r = settled
    diag = read_diagnostics(r["run_dir"] / "CFD")
    assert len(diag) == round(r["spec"]["end_time"] / (r["spec"]["dem_dt"] * r["spec"]["dem_steps_per_cfd"]))
    assert (diag["nTotal"] == 1).all() and (diag["nLocated"] == 1).all() and (diag["nOutside"] == 0).all()
    timing = (r["run_dir"] / "CFD/postProcessing/coupling/timing.dat").read_text()
    assert "tDEM_s" in timing and "tExchange_s" in timing


@pytest.mark.parametrize("law", ["SchillerNaumann", "DiFelice", "GidaspowErgunWenYu"])
def test_every_drag_law_settles_at_its_own_terminal_velocity(tmp_path, law):
    """The C++ laws against their Python statements (coupling/src/cfdemCloud/subModels/drag vs drag_laws.py),
    at Re_p ~ 5 and the particle's cell void fraction (~0.99 in the 2.5 mm cells)."""
    spec = SettlingSpec(d=1e-3, rho_p=2500.0, rho_f=1000.0, mu=0.01, dem_dt=1e-5, dem_steps_per_cfd=10,
                        end_time=0.08, drag=law)
    r = run_settling(spec, tmp_path / "run")
    # the void fraction is computed only for a law with a voidage factor (frozen flow): alpha = 1 otherwise
    if law == "SchillerNaumann":
        assert r["alpha"] == 1.0
    else:
        assert 0.9 < r["alpha"] < 1.0
    assert r["v"][-1] == pytest.approx(r["v_terminal"], rel=1e-2)
    assert np.max(np.abs(r["v"] - approach_curve(spec, r["t"], r["alpha"]))) / r["v_terminal"] < 2e-2


def test_added_mass_settles_with_the_added_inertia(tmp_path):
    """coupling.added_mass through couplingFoam + LIGGGHTS: the DEM carries m + C_M rho_f V (its density), the
    virtualMass force (C_M rho_f V Du/Dt, zero in the liquid at rest) is selected and runs, and the particle
    follows (m + C_M rho_f V) dv/dt = (rho_p - rho_f) V g - K v: within 2 % of the terminal velocity, where the
    curve without the added mass is 5 % off; the terminal velocity is the same."""
    from dataclasses import replace
    spec = SettlingSpec(added_mass=0.5)
    r = run_settling(spec, tmp_path / "run")
    with_added_mass = approach_curve(spec, r["t"], r["alpha"])
    without = approach_curve(replace(spec, added_mass=0.0), r["t"], r["alpha"])
    assert np.max(np.abs(r["v"] - with_added_mass)) / r["v_terminal"] < 2e-2
    assert np.max(np.abs(r["v"] - without)) / r["v_terminal"] > 5e-2
    assert r["v"][-1] == pytest.approx(r["v_terminal"], rel=1e-2)
    props = (tmp_path / "run" / "CFD" / "constant" / "couplingProperties").read_text()
    assert "forceModels         (drag Archimedes virtualMass);" in props
    log = (tmp_path / "run" / "CFD" / "log.couplingFoam").read_text()
    assert "virtualMass(C_M 0.5)" in log


def test_added_mass_is_refused_with_two_way_coupling():
    with pytest.raises(ValueError, match="added_mass > 0 needs coupling_mode frozenFlow or oneWay"):
        SettlingSpec(added_mass=0.5, coupling_mode="twoWay")
