"""Binary particle collisions with known velocities, far from the walls, no gravity: every pair found once,
pre-collision relative velocity exact, post-collision normal restitution within 2 % of e_pp = 0.95."""

from __future__ import annotations

import numpy as np
import pytest

from contraction.steps.dem import binary_collisions

from .conftest import case_with, run_particles

DT = 2.5e-7
# (v_i, v_j, impact parameter b/d): head-on, one at rest, oblique, 3D oblique
PAIRS = [((1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), 0.0),
         ((2.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.3),
         ((0.5, 0.0, 0.0), (-3.0, 0.0, 0.0), 0.6),
         ((1.5, 0.2, 0.1), (-1.0, 0.0, 0.3), 0.2),
         ((4.0, 0.0, 0.0), (-0.5, 0.0, 0.0), 0.0)]


@pytest.fixture(scope="module")
def collisions(tmp_path_factory, dem_driver):
    case = case_with(f"dem.dt={DT}", "dem.gravity=[0.0, 0.0, 0.0]", "recorders.collision_distance=-1.0")
    assert case.dem is not None
    particles = binary_collisions(case.geometry, case.dem.particles, PAIRS)
    tables = run_particles(case, tmp_path_factory.mktemp("binary"), particles, 3000)
    return case, particles, tables["collisions"]


def test_every_pair_found_once(collisions):
    _, particles, table = collisions
    expected = sorted((2 * k + 1, 2 * k + 2) for k in range(len(PAIRS)))
    assert sorted(zip(table["id_i"], table["id_j"])) == expected
    assert (table["complete"] == 1).all()
    assert list(table["layer_i"]) == ["I"] * len(PAIRS) and list(table["layer_j"]) == ["J"] * len(PAIRS)


def test_pre_collision_velocity_and_restitution(collisions):
    case, particles, table = collisions
    by_id = {p.id: p for p in particles}
    for _, row in table.iterrows():
        vi, vj = np.array(by_id[row["id_i"]].v), np.array(by_id[row["id_j"]].v)
        rel_in = row[["vxi_in", "vyi_in", "vzi_in"]].to_numpy(float) - row[["vxj_in", "vyj_in", "vzj_in"]].to_numpy(float)
        assert np.linalg.norm(rel_in - (vi - vj)) / np.linalg.norm(vi - vj) <= 1e-6
        n = row[["nx", "ny", "nz"]].to_numpy(float)
        assert row["vn_in"] == pytest.approx(rel_in @ n, rel=1e-12)
        e = -row["vn_out"] / row["vn_in"]
        assert e == pytest.approx(case.dem.materials.e_pp, rel=0.02), row[["id_i", "id_j"]].tolist()


def test_momentum_conserved(collisions):
    _, _, table = collisions
    for _, row in table.iterrows():
        p_in = sum(row[[f"v{c}{s}_in" for c in "xyz"]].to_numpy(float) for s in "ij")
        p_out = sum(row[[f"v{c}{s}_out" for c in "xyz"]].to_numpy(float) for s in "ij")
        np.testing.assert_allclose(p_out, p_in, atol=1e-12 * max(1.0, np.linalg.norm(p_in)))
