"""The wet-contact model (demCore::Lubrication) through the real demDriver in the contraction's walls: the approach
of a sphere under a constant force against Brenner (1961), immersed normal impacts against the rigid rough sphere's
creeping-flow theory and the Legendre et al. (2006) fit, and the pair film's momentum balance on 1 and 2 ranks."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest
from contraction.config.caseconfig import CaseError
from contraction.validation import immersed_contacts as ic
from contraction.validation.wet_contacts import brenner_correction

from ..dem.conftest import case_with


@pytest.fixture(scope="module")
def approach(tmp_path_factory, dem_driver):
    return ic.approach(tmp_path_factory.mktemp("approach"))


@pytest.mark.parametrize("gap", [2.0, 1.0, 0.5, 0.2, 0.1, 0.05])
def test_approach_speed_follows_brenner(approach, gap):
    """Within 5 % of v = F / (6 pi mu a lambda) from 2 to 0.05 radii (measured: < 0.1 %)."""
    k = int(np.argmin(np.abs(approach.gap_over_a - gap)))
    assert approach.gap_over_a[k] == pytest.approx(gap, rel=1e-3)
    assert approach.speed[k] / approach.brenner[k] == pytest.approx(1.0, abs=0.05)
    # the film acts: the speed is Brenner's, not the free Stokes speed F / (6 pi mu a)
    stokes = approach.speed[k] * float(brenner_correction(1.0 + approach.gap_over_a[k]))
    assert approach.speed[k] < stokes / 1.5


def test_approach_ends_at_the_asperities_contact(approach):
    """The film is the contact gap plus the roughness thick: the sphere reaches the asperities' contact (film
    thickness = roughness) with a finite speed, and the dry contact takes over."""
    case = ic.wet_case()
    rough_over_a = case.dem.wet.roughness / case.dem.particles.radius
    assert approach.gap_over_a.min() == pytest.approx(rough_over_a, rel=0.01)
    assert approach.speed[-1] > 0


@pytest.fixture(scope="module")
def restitution(tmp_path_factory, dem_driver):
    return ic.restitution_curve(tmp_path_factory.mktemp("restitution"), ic.TEST_STOKES)


def test_immersed_restitution_follows_the_rough_sphere_theory(restitution):
    """The paper's wall (e_pw = 0.36): the DEM's effective restitution is the creeping-flow theory of a rigid rough
    sphere, e = e_dry - (1 + e_dry) Lambda / St, at every St, across the rebound threshold too (measured: within
    0.003)."""
    df = restitution
    assert df["e_dry"].iloc[0] == pytest.approx(0.36, abs=0.02)
    assert (df["e"] - df["rough_sphere"]).abs().max() <= 0.01, df.to_string()
    rebound = df[df["e"] > 0]
    assert len(rebound) >= 6 and len(df[(df["e"] == 0) & (df["St"] > 20)]) >= 2   # the threshold is in the grid


def test_immersed_restitution_against_legendre(restitution, tmp_path):
    """Against the Legendre et al. fit e_dry exp(-35/St*), at each impact's St* = (rho_p + rho_f/2) v d / (9 mu),
    the fit's own variable with the liquid's added mass (1.28 St here): no rebound below St = 5; for St >= 20
    within 0.1 wherever the rigid rough sphere's theory (the model's physics, without added mass) is; that is all
    but St 21.4 - 36, the window below and just above the theory's threshold St_c = 29, where the fit is 0.10 -
    0.17 and the model rebounds less (docs/wet-contacts.md): there the DEM is within 0.15 of it."""
    df = restitution
    assert (df["St_star"] / df["St"]).to_numpy() == pytest.approx(1 + 0.5 * 1020.0 / 1850.0, rel=1e-9)
    low, high = df[df["St"] < 5], df[df["St"] >= 20]
    assert len(low) >= 2 and (low["e"] < 0.05).all(), df.to_string()
    off = (high["e"] - high["legendre"]).abs()
    theory_off = (high["rough_sphere"] - high["legendre"]).abs()
    window = high[theory_off > 0.1]
    assert (off[theory_off <= 0.1] <= 0.1).all(), df.to_string()
    assert off.max() <= 0.15, df.to_string()
    assert len(window) >= 3 and window["St"].between(21.0, 36.5).all(), df.to_string()
    # in the window the model rebounds less than the fit: it is the fit that lies above
    assert (window["legendre"] > window["e"]).all(), df.to_string()
    # it does rebound at large St, and the wet restitution stays below the dry one
    assert high["e"].iloc[-1] > 0.3 and (df["e"] < df["e_dry"]).all()
    png = ic.restitution_figure({"e_pw = 0.36": df}, tmp_path / "restitution.png")
    assert png.stat().st_size > 10_000


def test_nearly_elastic_sphere_follows_the_theory(tmp_path, dem_driver):
    """e_dry = 0.97 (the experiments' glass and steel): the DEM follows the rough sphere's theory here too, below
    and above its threshold (St_c = 15.7)."""
    df = ic.restitution_curve(tmp_path, (15.0, 20.0, 30.0, 100.0), e_pw=0.97)
    assert df["e_dry"].iloc[0] == pytest.approx(0.97, abs=0.01)
    assert (df["e"] - df["rough_sphere"]).abs().max() <= 0.01, df.to_string()
    assert df["e"].iloc[0] == 0 and (df["e"].iloc[1:] > 0).all()


def test_undecided_rebound_is_not_called_no_rebound():
    """A track that ends while the particle still has the speed to reach the film's edge is undecided (None); one
    that cannot reach it any more is a rebound of 0."""
    gap = np.array([3.0, 1.0, 0.1, 0.0, 0.1, 0.5])          # in, contact, out to 0.5 radii
    v = np.array([1.0, 0.9, 0.5, 0.0, -0.2, -0.1])          # towards the wall positive
    tau, a = 1e-3, 1e-3                                       # the speed 0.1 m/s carries 0.1 radii at most
    assert ic.rebound_speed(gap, v, 2.0, tau, a) == 0.0
    assert ic.rebound_speed(gap, v, 2.0, 100 * tau, a) is None
    crossing = np.append(gap, 2.5), np.append(v, -0.05)
    assert ic.rebound_speed(*crossing, 2.0, tau, a) == pytest.approx(0.0625)


@pytest.mark.parametrize("np_", [1, 2])
def test_pair_film_is_equal_and_opposite(tmp_path, dem_driver, np_):
    """Two spheres closing head on without drag: the pair's momentum stays the same (the film forces are equal
    and opposite, also when the pair straddles two ranks) and the closing speed they lose before touching is the
    film's impulse over the reduced mass."""
    r = ic.pair_squeeze(tmp_path / "pair", np_=np_)
    assert r.momentum_drift < 1e-12
    assert r.closing_in - r.closing_at_contact == pytest.approx(r.expected_loss, rel=0.02)
    totals = json.loads((tmp_path / "pair" / "DEM" / "post" / "wetContacts.json").read_text())
    assert totals["pair_film_steps"] > 0 and totals["pair_film_work_J"] < 0
    assert totals["wall_film_particle_steps"] == 0


def test_pair_film_on_two_ranks_is_the_serial_one(tmp_path, dem_driver):
    one = ic.pair_squeeze(tmp_path / "np1", np_=1).track
    two = ic.pair_squeeze(tmp_path / "np2", np_=2).track
    np.testing.assert_allclose(two[["gap", "closing"]].to_numpy(), one[["gap", "closing"]].to_numpy(),
                               rtol=0, atol=1e-15)


def test_power_law_film_viscosity_follows_the_film_shear_rate(tmp_path, dem_driver):
    """A power-law liquid (the case's powerLaw, n = 0.6): the film's viscosity is K g^(n-1) at the squeeze
    film's own shear rate, so the closing speed at contact is the film equation's with that viscosity, and
    differs from a Newtonian liquid at either end of the clip."""
    extra = ["fluid.name='powerLaw'"]
    r = ic.pair_squeeze(tmp_path / "pl", extra=extra)
    case = case_with(*ic.BASE_SET, *extra)
    f, p, wet = case.fluid, case.dem.particles, case.dem.wet
    gap0 = 1.1 * 2 * wet.outer_cutoff * p.radius / 2
    expected = ic.power_law_pair_closing(r.closing_in, K=f.K, n=f.n, mu_min=f.mu_min, mu_max=f.mu_max, a=p.radius,
                                         m=p.mass, roughness=wet.roughness, outer_cutoff=wet.outer_cutoff, gap0=gap0)
    assert r.closing_at_contact == pytest.approx(expected, rel=0.02)
    for mu in (f.mu_min, f.mu_max):
        newtonian = ic.pair_film_loss(mu, p.radius, p.mass, wet.roughness, wet.outer_cutoff)
        assert abs((r.closing_in - r.closing_at_contact) - newtonian) > 0.1 * min(newtonian, r.closing_in)
    assert r.momentum_drift < 1e-12


def test_dry_model_is_unchanged_by_the_option(tmp_path, dem_driver):
    """wet.model = none leaves no film: the impact is the dry one."""
    e = ic.dry_restitution(tmp_path / "dry")
    assert e == pytest.approx(0.36, abs=0.02)
    assert not (tmp_path / "dry" / "DEM" / "post" / "wetContacts.json").exists()


@pytest.mark.parametrize("override, text", [
    ("wet.model='wet'", "wet.model = 'wet' is not known; allowed: none, lubrication"),
    ("wet.roughness=-1e-6", "wet.roughness = -1e-06 is out of range"),
    ("wet.roughness=0.001", "wet.roughness = 0.001 is out of range"),
    ("wet.outer_cutoff=0", "wet.outer_cutoff = 0 is out of range"),
    ("wet.pairs=1", "wet.pairs = 1 is not a switch; allowed: true, false"),
    ("wet.film=1", "unknown parameter wet.film; allowed:"),
])
def test_bad_wet_settings_are_named(override, text):
    with pytest.raises(CaseError) as err:
        case_with(override)
    assert text in str(err.value)


def test_stokes_drag_needs_a_newtonian_liquid(tmp_path):
    from contraction.steps.dem import render_dem
    case = case_with("fluid.name='powerLaw'", "wet.model='lubrication'", "wet.stokes_drag=true")
    with pytest.raises(CaseError, match="wet.stokes_drag needs a Newtonian liquid"):
        render_dem(case, tmp_path / "run")
    assert not (tmp_path / "run").exists()


def test_driver_bad_wet_settings(tmp_path, dem_driver):
    from contraction.steps.dem import render_dem
    render_dem(case_with("release.n_per_layer=6", "release.n_spread=0"), tmp_path)
    dem = tmp_path / "DEM"
    for text, message in [("model dampers\nviscosity 0.1\n", "wet-contact model 'dampers' is not known; allowed: "
                                                               "none, lubrication"),
                          ("model lubrication\n", "viscosity (Pa s, > 0) is required for model lubrication"),
                          ("colour blue\n", "bad.txt:1: colour is not a wet-contact setting; allowed:"),
                          ("model lubrication\nviscosity 0.1\nwallFiles meshes/none.stl\n",
                           "wall STL meshes/none.stl not found")]:
        (dem / "bad.txt").write_text(text)
        proc = subprocess.run([str(dem_driver), "-in", "in.dem", "-steps", "10", "-recorders", "recorders.txt",
                               "-wet", "bad.txt"], cwd=dem, capture_output=True, text=True)
        assert proc.returncode != 0 and message in proc.stderr, proc.stderr
        assert not (dem / "post" / "impacts.csv").exists()


def test_ghost_cutoff_is_checked_on_two_ranks(tmp_path, dem_driver):
    """Pair films across ranks need ghosts out to the film's reach: the toolkit's input sets it; an input
    without it stops with the setting to use."""
    from contraction.steps.dem import DemError, render_dem, run_driver
    case = case_with("wet.model='lubrication'", "release.n_per_layer=6", "release.n_spread=0",
                     "dem.processors='2 1 1'")
    render_dem(case, tmp_path)
    setup = (tmp_path / "DEM" / "setup.in").read_text()
    assert "communicate     single vel yes cutoff" in setup
    run_driver(tmp_path / "DEM", 10, 2)
    (tmp_path / "DEM" / "setup.in").write_text(setup.replace("communicate     single vel yes cutoff",
                                                             "communicate     single vel yes #"))
    with pytest.raises(DemError, match="need a ghost cut-off of .* 'communicate single vel yes cutoff"):
        run_driver(tmp_path / "DEM", 10, 2)
