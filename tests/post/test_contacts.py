"""Contact classes (bounce, slide, landing) on synthetic event rows, the Hertz time against the case file's own,
and the analysis using the bounces' first-bounce state for the loss rates and the wall-only loss."""

import numpy as np
import pandas as pd
import pytest

from erosion_post.cli import main
from erosion_post.contacts import (BOUNCE_HERTZ_FACTOR, LANDING_VN_FRACTION, classify_contacts, contact_scales,
                                   wall_only_velocity)
from fixtures import eventgen as eg

D, RHO = 0.65e-3, 1850.0
SCALES = contact_scales(D, RHO, 5.7e7, 0.25, 2.06e11, 0.3, 0.375)


def _rows(*specs):
    """(id, t_on, duration, vn_in, complete) -> contact rows on the reducing wall (normal -z)."""
    rows = [dict(id=i, layer="I", t_on=t, t_off=t + dur, x=0.015, y=0.0, z=0.3997, vx_in=0.5, vy_in=0.0,
                 vz_in=vn, vx_out=0.4, vy_out=0.0, vz_out=-0.3 * vn, complete=c) for i, t, dur, vn, c in specs]
    return eg.impact_frame(rows)


def test_hertz_time_agrees_with_the_case_files():
    from contraction.config.caseconfig import load_case
    from tests.conftest import SHIPPED_CASE
    spec = load_case(SHIPPED_CASE).dem
    from contraction.config.demconfig import hertz_contact_time
    m, p = spec.materials, spec.particles
    scales = contact_scales(p.d, p.rho, m.E_p, m.nu_p, m.E_w, m.nu_w, None)
    for v in (0.05, 0.5, 2.0):
        assert scales.hertz_time(np.array([v]))[0] == pytest.approx(hertz_contact_time(spec, v), rel=2e-3)
    # the paper's particle at 1 m/s: ~25 us; tau_p = rho d^2 / (18 mu) = 1.16e-4 s in the crosslinked fluid
    assert SCALES.hertz_time(np.array([1.0]))[0] == pytest.approx(2.55e-5, rel=0.02)
    assert SCALES.relaxation_time == pytest.approx(1.16e-4, rel=0.01)


def test_classes():
    t_h = SCALES.hertz_time(np.array([1.0]))[0]
    flight_limit = SCALES.landing_flight
    table = _rows(
        (1, 0.010, 1.5 * t_h, 1.0, 1),                        # bounce
        (1, 0.010 + 1.5 * t_h + 0.5 * flight_limit, 2 * t_h, 0.9, 1),   # back after a short flight: landing
        (2, 0.020, 10 * BOUNCE_HERTZ_FACTOR * t_h, 1.0, 1),   # stays long: slide
        (3, 0.030, 1.5 * t_h, 1.0, 1),                        # bounce ...
        (3, 0.050, 1.5 * t_h, 0.9 * LANDING_VN_FRACTION, 1),  # ... long flight, weak return: landing
        (4, 0.040, 1.5 * t_h, 1.0, 1),                        # bounce ...
        (4, 0.060, 1.5 * t_h, 0.8, 1),                        # ... long flight, strong return: a bounce of its own
        (5, 0.070, 0.5 * t_h, 1.0, 0),                        # still open at the end of the run: slide
    )
    out = classify_contacts(table, table[["nx", "ny", "nz"]].to_numpy(float), SCALES)
    by = list(zip(table["id"], out["contact_class"]))
    # the table is in onset order
    assert by == [(1, "bounce"), (1, "landing"), (2, "slide"), (3, "bounce"), (4, "bounce"), (3, "landing"),
                  (4, "bounce"), (5, "slide")]
    assert out["first_contact"].tolist() == [True, False, True, True, True, False, False, True]
    assert out["flight_s"].iloc[1] == pytest.approx(0.5 * flight_limit, rel=1e-6)


def test_wall_only_velocity_removes_the_liquid_and_gravity():
    v = np.array([[1.0, 0.0, -0.5]])
    out = wall_only_velocity(v, np.array([[2.66e-7, 0.0, 0.0]]), 2.66e-7, np.array([0.0, 0.0, 9.81]), np.array([1e-3]))
    np.testing.assert_allclose(out, [[0.0, 0.0, -0.5 - 9.81e-3]])


def _two_bounces_and_a_slide(bounce: float, slide: float, impulse: float) -> list[dict]:
    """Three contacts in one bin: bounces of the given duration leaving at 0.36 and 0.46 of the impact normal
    speed, the second pushed by the liquid's impulse (-z) on the way; a slide of the given duration."""
    rows = []
    for k, (dur, vz_b, jz_b) in enumerate(((bounce, -0.36, 0.0), (bounce, -0.46, impulse), (slide, -0.02, 0.0))):
        rows.append(dict(id=k + 1, layer="F", t_on=0.01 * (k + 1), t_off=0.01 * (k + 1) + dur,
                         x=0.0131 + 1e-5 * k, y=0.0, z=0.399675, vx_in=2.0, vy_in=0.0, vz_in=1.0, vx_out=3.0,
                         vy_out=0.0, vz_out=0.5, vx_b=1.8, vy_b=0.0, vz_b=vz_b, Jz_b=jz_b,
                         t_b=0.01 * (k + 1) + dur))
    return rows


def test_loss_rates_from_the_first_bounce_and_slides_left_out(tmp_path):
    # two bounces in one bin: first-bounce normal rebound 0.36 of the impact (the end state, after a slide-like
    # push by the liquid, says otherwise); a long slide in the same bin does not enter the loss rate
    t_h = SCALES.hertz_time(np.array([1.0]))[0]
    rows = _two_bounces_and_a_slide(1.2 * t_h, 20 * t_h, -0.1 * RHO * np.pi * D**3 / 6)
    run = eg.write_run(tmp_path / "run", impacts=eg.impact_frame(rows), stl=False,
                       cfg=eg.config(**{"release.mode": "feed", "release.n_particles": 10}))
    assert main(["analyze", str(run), "--quiet"]) == 0
    prof = pd.read_csv(run / "analysis" / "profile.csv")
    b = prof.iloc[int(np.argmax(prof["n_impacts"].to_numpy()))]
    assert (b["n_impacts"], b["n_bounce"], b["n_slide"], b["n_landing"]) == (3, 2, 1, 0)
    # Eq. 27 of the bin's mean speeds over the two bounces: 1 - (0.36 + 0.46) / 2 = 59 %
    assert b["kappa_n"] == pytest.approx(59.0, rel=1e-6)
    # wall only: the second bounce's liquid impulse -0.1 m/s (towards the liquid, -z) removed: 0.36 each -> 64 %
    assert b["kappa_n_wall"] == pytest.approx(64.0, rel=1e-6)
    # tangential from the first-bounce state (1.8 of 2.0), not the end state (3.0): 10 %
    assert b["kappa_t"] == pytest.approx(10.0, rel=1e-6)
    import json
    contacts = json.loads((run / "analysis" / "summary.json").read_text())["contacts"]
    assert (contacts["bounce"], contacts["slide"], contacts["landing"]) == (2, 1, 0)
    assert "landings" in contacts["excluded"]["erosion, crater depth, interference"]


def test_added_mass_runs_remove_the_liquid_impulse_through_the_dem_mass(tmp_path):
    """With the liquid's added mass (run.json particles.dem_rho = rho_p + rho_f / 2) the DEM turned the liquid's
    impulse into velocity through its own, larger mass, and its Hertz contacts last (dem_rho / rho)^(2/5) longer:
    the analysis uses both, so the bounces above, recorded by an added-mass run, give the same loss rates (their
    contacts, just inside the bounce limit of the DEM's Hertz time, would be slides by the particle's)."""
    dem_rho = RHO + 0.5 * 1020.0
    dem_mass = dem_rho * np.pi * D**3 / 6
    scales = contact_scales(D, dem_rho, 5.7e7, 0.25, 2.06e11, 0.3, 0.375)
    t_h = scales.hertz_time(np.array([1.0]))[0]
    assert t_h / SCALES.hertz_time(np.array([1.0]))[0] == pytest.approx((dem_rho / RHO) ** 0.4)
    near = 0.99 * BOUNCE_HERTZ_FACTOR * t_h
    assert near > BOUNCE_HERTZ_FACTOR * SCALES.hertz_time(np.array([1.0]))[0]
    rows = _two_bounces_and_a_slide(near, 20 * t_h, -0.1 * dem_mass)
    run = eg.write_run(tmp_path / "run", impacts=eg.impact_frame(rows), stl=False,
                       cfg=eg.config(**{"release.mode": "feed", "release.n_particles": 10,
                                        "particles.dem_rho": dem_rho}))
    assert main(["analyze", str(run), "--quiet"]) == 0
    prof = pd.read_csv(run / "analysis" / "profile.csv")
    b = prof.iloc[int(np.argmax(prof["n_impacts"].to_numpy()))]
    assert (b["n_impacts"], b["n_bounce"], b["n_slide"], b["n_landing"]) == (3, 2, 1, 0)
    assert b["kappa_n_wall"] == pytest.approx(64.0, rel=1e-6)
