"""Single-particle impacts on the reducing wall without liquid: exact onset velocity, restitution, angle.

The particle (layer I) is launched at angle alpha to the wall plane (90 = normal) and speed U, touching the
reducing wall 2 mm inside the middle of the annulus. dt = 2.5e-7 s resolves the Hertz contact at the default
softened stiffness (~100-200 steps per contact); at the paper's dt = 2e-6 s (11-14 steps) e is off by up to
7 % (see dem.py).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from contraction.steps.dem import single_impact
from contraction.config.demconfig import hertz_contact_time
from contraction.casegen.wall_stl import wall_surfaces

from .conftest import case_with, run_particles

DT = 2.5e-7
GAP = 2e-5
CASES = [(10.0, 0.5), (30.0, 4.0), (45.0, 2.0), (60.0, 1.0), (90.0, 3.0), (75.0, 2.5)]


def _triangle_containing(points: np.ndarray, tris: np.ndarray, p: np.ndarray) -> list[int]:
    """Triangles of a flat z = const mesh whose (x, y) projection contains p."""
    out = []
    for k, (a, b, c) in enumerate(points[tris][:, :, :2]):
        m = np.array([b - a, c - a]).T
        u, v = np.linalg.solve(m, p[:2] - a)
        if u >= -1e-9 and v >= -1e-9 and u + v <= 1 + 1e-9:
            out.append(k)
    return out


@pytest.fixture(scope="module")
def impacts(tmp_path_factory, dem_driver):
    case = case_with(f"dem.dt={DT}", "dem.gravity=[0.0, 0.0, 0.0]")
    assert case.dem is not None
    out = {}
    for angle, speed in CASES:
        particles = single_impact(case.geometry, case.dem.particles, angle, speed, gap=GAP)
        v_n = speed * math.sin(math.radians(angle))
        steps = int((GAP / v_n + 3 * hertz_contact_time(case.dem, v_n)) / DT) + 200
        run_dir = tmp_path_factory.mktemp(f"impact-{angle:g}-{speed:g}")
        out[(angle, speed)] = (case, particles[0], run_particles(case, run_dir, particles, steps)["impacts"])
    return out


@pytest.mark.parametrize("angle,speed", CASES)
def test_single_impact(impacts, angle, speed):
    case, p, table = impacts[(angle, speed)]
    assert len(table) == 1, table
    row = table.iloc[0]
    assert (row["id"], row["layer"], row["wall"], row["complete"]) == (1, "I", "reducingWall", 1)

    v0 = np.array(p.v)
    v_in = row[["vx_in", "vy_in", "vz_in"]].to_numpy(float)
    v_out = row[["vx_out", "vy_out", "vz_out"]].to_numpy(float)
    n = row[["nx", "ny", "nz"]].to_numpy(float)
    np.testing.assert_allclose(n, [0.0, 0.0, -1.0], atol=1e-9)
    assert np.linalg.norm(v_in - v0) / np.linalg.norm(v0) <= 1e-6

    e = -(v_out @ n) / (v_in @ n)
    assert e == pytest.approx(case.dem.materials.e_pw, rel=0.02)

    vn = -(v_in @ n)
    vt = np.linalg.norm(v_in + vn * n)
    assert math.degrees(math.atan2(vn, vt)) == pytest.approx(angle, abs=1e-6)

    # the recorded triangle is the one under the contact point; the contact is resolved in time
    pts, tris = wall_surfaces(case.geometry, case.stl)["reducingWall"]
    centre = row[["x", "y", "z"]].to_numpy(float)
    assert int(row["tri"]) in _triangle_containing(pts, tris, centre)
    assert row["step_off"] - row["step_on"] >= 40
    assert row["t_off"] - row["t_on"] == pytest.approx((row["step_off"] - row["step_on"]) * DT, rel=1e-9)
