"""Case-file validation: bad parameters stop with one clear line before anything is written."""

from __future__ import annotations

from pathlib import Path

import pytest

from contraction.config.caseconfig import CaseError, MESH_PRESETS, load_case, parse_case
from contraction.steps.flow_analysis import developed_gradient
from tests.conftest import run_contraction

BAD = [
    ("geometry.D2=0.05", "geometry.D2", "D2 < D1"),
    ("geometry.D2=0.07", "geometry.D2", "D2 < D1"),
    ("geometry.L1=0", "geometry.L1", "allowed"),
    ("geometry.L2=-0.1", "geometry.L2", "allowed"),
    ("geometry.D1=-1", "geometry.D1", "allowed"),
    ("fluid.mu=0", "fluid.mu", "allowed"),
    ("fluid.mu=-0.3", "fluid.mu", "allowed"),
    ("fluid.name=honey", "fluid.name", "crosslinked, base, powerLaw"),
    ("mesh.preset=huge", "mesh.preset", "coarse, medium, fine"),
    ("flow.inlet_velocity=0", "flow.inlet_velocity", "allowed"),
    ("flow.inlet_velocity=-2.5", "flow.inlet_velocity", "allowed"),
    ("flow.inlet_velocty=2.5", "flow.inlet_velocty", "allowed"),
    ('geometry.D1="wide"', "geometry.D1", "not a finite number"),
    ('coupling.ddt_alpha="lagged"', "coupling.ddt_alpha", "particleFlux, timeDerivative"),
    ("coupling.added_mass=1.5", "coupling.added_mass", "allowed: [0.0, 1.0]"),
    ("coupling.added_mass=-0.5", "coupling.added_mass", "allowed: [0.0, 1.0]"),
    ("coupling.pressure_gradient=1", "coupling.pressure_gradient", "allowed: true, false"),
]


def test_added_mass_is_refused_with_two_way_coupling(default_case: Path) -> None:
    """twoWay would have to return the virtual-mass force to the liquid: the case stops and says what works."""
    with pytest.raises(CaseError, match=r"coupling.added_mass = 0.5 needs coupling.mode = frozenFlow or oneWay"):
        load_case(default_case, ["coupling.mode=twoWay", "coupling.added_mass=0.5"])
    assert load_case(default_case, ["coupling.mode=twoWay"]).coupling.added_mass == 0.0
    assert load_case(default_case, ["coupling.mode=oneWay", "coupling.added_mass=0.5"]).coupling.added_mass == 0.5


@pytest.mark.parametrize("sets, models", [
    ([], "(drag Archimedes)"),
    (["coupling.added_mass=0.5"], "(drag Archimedes virtualMass)"),
    (["coupling.pressure_gradient=true"], "(drag Archimedes pressureGradient)"),
    (["coupling.pressure_gradient=true", "coupling.added_mass=0.5"], "(drag Archimedes pressureGradient virtualMass)"),
])
def test_the_liquid_forces_follow_the_switches(default_case: Path, sets: list[str], models: str) -> None:
    assert load_case(default_case, sets).coupling.force_models == models


@pytest.mark.parametrize("override,name,hint", BAD)
def test_bad_parameter_is_one_clear_line_and_writes_nothing(tmp_path: Path, default_case: Path,
                                                             override: str, name: str, hint: str) -> None:
    run_dir = tmp_path / "run"
    proc = run_contraction("flow", default_case, "--run-dir", run_dir, "--set", override)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert name in lines[0] and hint in lines[0], lines[0]
    assert not run_dir.exists(), "nothing may be written for a bad case"


def test_missing_case_file(tmp_path: Path) -> None:
    proc = run_contraction("check", tmp_path / "nope.toml")
    assert proc.returncode == 2 and "not found" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


def test_default_case_resolves_to_the_paper_values(default_case: Path) -> None:
    case = load_case(default_case)
    g = case.geometry
    assert (g.D1, g.D2, g.L1, g.L2) == (0.05, 0.025, 0.4, 0.2)
    assert case.fluid.rho == 1020.0 and case.fluid.mu == 0.375 and case.fluid.turbulence == "laminar"
    assert case.reynolds_upstream == pytest.approx(340.0)


def test_base_fluid_is_turbulent_near_re_4900(default_case: Path) -> None:
    case = load_case(default_case, ["fluid.name=base"])
    assert case.fluid.turbulence == "kOmegaSST"
    assert case.reynolds_upstream == pytest.approx(1020 * 2.5 * 0.05 / 0.026)
    assert 4800 < case.reynolds_upstream < 5000


def test_power_law_reynolds_is_metzner_reed(default_case: Path) -> None:
    # K = 1.2 Pa s^n, n = 0.6, rho = 1020, U = 2.5 m/s, D = 0.05 m, by hand
    case = load_case(default_case, ["fluid.name=powerLaw"])
    by_hand = 1020 * 2.5**1.4 * 0.05**0.6 / (1.2 * 8**-0.4 * (2.8 / 2.4) ** 0.6)
    assert case.reynolds_upstream == pytest.approx(by_hand, rel=1e-12)
    # what makes it the right generalisation: the developed laminar friction factor is 16 / Re, as for a
    # Newtonian liquid (tau_w from the power-law pipe solution, independent of the Reynolds number's formula)
    f = -developed_gradient(case.fluid, 0.05, 2.5) * 0.05 / 4 / (0.5 * 1020 * 2.5**2)
    assert f == pytest.approx(16 / case.reynolds_upstream, rel=1e-12)


def test_power_law_rejects_newtonian_viscosity() -> None:
    with pytest.raises(CaseError, match="fluid.mu does not apply"):
        parse_case({"fluid": {"name": "powerLaw", "mu": 0.1}, "flow": {"inlet_velocity": 1.0}})


def test_preset_cell_counts() -> None:
    cells = {p: parse_case({"mesh": {"preset": p}, "flow": {"inlet_velocity": 1.0}}).mesh.cells
             for p in MESH_PRESETS}
    assert cells["coarse"] <= 110_000
    assert 300_000 <= cells["medium"] <= 450_000
    assert 900_000 <= cells["fine"] <= 1_300_000


def test_runaway_mesh_is_refused() -> None:
    with pytest.raises(CaseError, match=r"mesh.*more than 20,000,000 cells.*allowed"):
        parse_case({"mesh": {"wall_cell": 1e-6, "edge_cell": 1e-6, "growth": 1.0001}, "flow": {"inlet_velocity": 1.0}})
