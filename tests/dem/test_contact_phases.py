"""Contact phases recorded by the impact recorder and the classes erosion-post gives them, on single particles of
the real demDriver without liquid: a dry bounce is a `bounce` whose first-bounce state is its end state (its
normal loss rate is 1 - e_pw), a particle pressed onto the wall and launched along it is a `slide` whose path is
its displacement, and a bounce under gravity followed by its hop's return is one `bounce` and one `landing`."""

from __future__ import annotations

import math

import pytest

from contraction.steps.dem import Particle, single_impact
from erosion_post.contacts import classify_contacts, contact_scales

from .conftest import case_with, run_particles
from .test_wall_impact import DT, GAP

G = 9.81
ANGLES = [(10.0, 0.5), (30.0, 3.0), (50.0, 1.0), (70.0, 2.0), (90.0, 0.5), (90.0, 3.0)]


def _classes(case, table):
    m, p = case.dem.materials, case.dem.particles
    scales = contact_scales(p.d, p.rho, m.E_p, m.nu_p, m.E_w, m.nu_w, None)
    return classify_contacts(table, table[["nx", "ny", "nz"]].to_numpy(float), scales)


@pytest.fixture(scope="module")
def dry(tmp_path_factory, dem_driver):
    case = case_with(f"dem.dt={DT}", "dem.gravity=[0.0, 0.0, 0.0]")
    out = {}
    for angle, speed in ANGLES:
        particles = single_impact(case.geometry, case.dem.particles, angle, speed, gap=GAP)
        v_n = speed * math.sin(math.radians(angle))
        steps = int((GAP / v_n + 4e-4) / DT)
        out[(angle, speed)] = run_particles(case, tmp_path_factory.mktemp(f"dry-{angle:g}-{speed:g}"), particles,
                                            steps)["impacts"]
    return case, out


@pytest.mark.parametrize("angle,speed", ANGLES)
def test_dry_impact_is_a_bounce_with_the_walls_restitution(dry, angle, speed):
    case, tables = dry
    table = tables[(angle, speed)]
    assert len(table) == 1
    row = table.iloc[0]
    assert _classes(case, table)["contact_class"].tolist() == ["bounce"]
    # the first bounce of a dry contact ends at the separation: its state is the end state
    assert row["step_b"] == row["step_off"] and row["t_b"] == row["t_off"]
    for a in "xyz":
        assert row[f"v{a}_b"] == row[f"v{a}_out"] and row[f"J{a}"] == 0.0 and row[f"J{a}_b"] == 0.0
    vn_in, vn_b = -row["vz_in"], row["vz_b"]
    kappa_b = 1.0 - vn_b / vn_in
    assert kappa_b == pytest.approx(1.0 - case.dem.materials.e_pw, rel=0.03)


@pytest.fixture(scope="module")
def slide(tmp_path_factory, dem_driver):
    # pressed onto the reducing wall by gravity (+z, into the wall), launched along it (+x) touching it
    case = case_with(f"dem.dt={DT}", f"dem.gravity=[0.0, 0.0, {G}]")
    r_p = case.dem.particles.d / 2
    r0 = 0.5 * (case.geometry.D1 + case.geometry.D2) / 2 - 4e-3
    particles = [Particle(1, "I", (r0, 0.0, case.geometry.z_step - r_p + 1e-8), (0.2, 0.0, 0.0))]
    return case, run_particles(case, tmp_path_factory.mktemp("slide"), particles, int(0.01 / DT))["impacts"]


def test_particle_launched_along_the_wall_slides(slide):
    case, table = slide
    on_wall = table[table["wall"] == "reducingWall"]
    assert len(on_wall) == 1
    row = on_wall.iloc[0]
    assert _classes(case, on_wall)["contact_class"].tolist() == ["slide"]
    # the slide path is the displacement along the wall (a straight slide), and it slowed down by friction
    displacement = math.hypot(row["x_off"] - row["x"], row["y_off"] - row["y"])
    assert displacement > 1e-3
    assert row["path"] == pytest.approx(displacement, rel=1e-3)
    assert row["vx_out"] < 0.2


@pytest.fixture(scope="module")
def hop(tmp_path_factory, dem_driver):
    # straight down onto the wall at 0.3 m/s under gravity: the rebound (e_pw = 0.36) hops 0.6 mm and lands
    case = case_with(f"dem.dt={DT}", f"dem.gravity=[0.0, 0.0, {G}]")
    particles = single_impact(case.geometry, case.dem.particles, 90.0, 0.3, gap=GAP)
    t_hop = 2 * 0.36 * 0.3 / G
    return case, run_particles(case, tmp_path_factory.mktemp("hop"), particles, int((t_hop + 2e-3) / DT))["impacts"]


def test_bounce_then_its_landing(hop):
    case, table = hop
    on_wall = table[table["wall"] == "reducingWall"].sort_values("t_on")
    assert len(on_wall) >= 2
    classes = _classes(case, on_wall.reset_index(drop=True))
    assert classes["contact_class"].tolist()[:2] == ["bounce", "landing"]
    assert classes["first_contact"].tolist()[:2] == [True, False]
    assert classes["flight_s"].iloc[1] == pytest.approx(2 * -on_wall["vz_b"].iloc[0] / G, rel=0.05)
