"""The fluid-acceleration forces against their definitions, through couplingFoam + LIGGGHTS (real binaries): a
particle at rest in a prescribed linear frozen liquid, no drag, no gravity (validation/fluid_acceleration.py).
virtualMass gives C_M rho_f V (U . grad) U, pressureGradient -rho_f V grad p, both on the DEM's mass
(rho_p + C_M rho_f) V, the fields read at the particle's centre (interpolation, the default) or its cell's centre
(interpolation false), within 1e-5."""

from __future__ import annotations

import pytest
from contraction.validation.fluid_acceleration import AccelerationSpec, run_acceleration

pytestmark = pytest.mark.openfoam


@pytest.mark.parametrize("force, added_mass, interpolation, pressure", [
    ("virtualMass", 0.5, True, "linear"), ("virtualMass", 0.5, False, "linear"),
    ("pressureGradient", 0.5, True, "linear"), ("pressureGradient", 0.0, False, "linear"),
    ("pressureGradient", 0.5, True, "quadratic"), ("pressureGradient", 0.5, False, "quadratic")])
def test_particle_accelerates_as_the_force_defines(tmp_path, force, added_mass, interpolation, pressure):
    """A grad p or Du/Dt that varies along z (virtualMass; pressureGradient with p = b z^2 / 2) tells the
    particle's centre (interpolated) from its cell's centre (not) apart: 6.7 %."""
    spec = AccelerationSpec(force=force, added_mass=added_mass, interpolation=interpolation, pressure=pressure)
    r = run_acceleration(spec, tmp_path / "run")
    assert r["acceleration"] == pytest.approx(r["expected"], rel=1e-5), r
    # a constant force: the speed grows linearly, and the particle stays in its cell
    assert r["linearity"] < 1e-3 and r["moved"] < 0.01 * r["cell_size"]


@pytest.mark.parametrize("force", ["virtualMass", "pressureGradient"])
def test_in_an_accelerating_liquid_the_local_acceleration_acts(tmp_path, force):
    """oneWay, the liquid solved: a channel whose inlet speed grows as a_t t carries a uniform liquid with
    Du/Dt = a_t and -grad p = a_t: the particle accelerates at C_M rho_f a_t / rho_i (virtualMass, its dU/dt
    differenced between coupling steps) or rho_f a_t / rho_i (pressureGradient): within 1e-4 (measured 3e-6)."""
    r = run_acceleration(AccelerationSpec(force=force, liquid="accelerating"), tmp_path / "run")
    assert r["acceleration"] == pytest.approx(r["expected"], rel=1e-4), r
    assert r["linearity"] < 1e-4 and r["moved"] < 0.01 * r["cell_size"]


def test_an_unknown_force_is_named():
    with pytest.raises(ValueError, match="force = 'lift' is not known; allowed: virtualMass, pressureGradient"):
        AccelerationSpec(force="lift")
    with pytest.raises(ValueError, match="liquid = 'swirl' is not known; allowed: strained, accelerating"):
        AccelerationSpec(liquid="swirl")
    with pytest.raises(ValueError, match="pressure = 'cubic' is not known; allowed: linear, quadratic"):
        AccelerationSpec(pressure="cubic")
    with pytest.raises(ValueError, match=r"offset = 0.5 cells leaves the particle's cell; allowed: \(-0.5, 0.5\)"):
        AccelerationSpec(offset=0.5)
