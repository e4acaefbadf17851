"""DEM wall STLs: closed-form areas within 1 %, every normal into the liquid, metres, read back by meshio."""

from __future__ import annotations

import math
import warnings

import meshio
import numpy as np
import pytest

from contraction.config.caseconfig import load_case
from contraction.casegen.wall_stl import triangle_normals_areas, write_wall_stls


@pytest.fixture(scope="module")
def stls(tmp_path_factory, default_case):
    case = load_case(default_case)
    out = tmp_path_factory.mktemp("stl")
    counts = write_wall_stls(case.geometry, case.stl, out)
    with warnings.catch_warnings():
        # meshio's binary-STL test multiplies the ASCII header's bytes read as a triangle count: a harmless overflow
        warnings.filterwarnings("ignore", message="overflow encountered", category=RuntimeWarning)
        meshes = {name: meshio.read(out / f"{name}.stl") for name in counts}
    return case, counts, meshes


def test_triangle_counts_are_dem_sized(stls):
    _, counts, meshes = stls
    assert sum(counts.values()) < 10_000
    for name, m in meshes.items():
        assert len(m.cells_dict["triangle"]) == counts[name]


def test_areas_within_one_percent(stls):
    case, _, meshes = stls
    g = case.geometry
    exact = {"upstreamWall": math.pi * g.D1 * g.L1, "reducingWall": math.pi / 4 * (g.D1**2 - g.D2**2),
             "downstreamWall": math.pi * g.D2 * g.L2}
    for name, m in meshes.items():
        _, area = triangle_normals_areas(m.points, m.cells_dict["triangle"])
        assert area.sum() == pytest.approx(exact[name], rel=1e-2), name


def test_normals_point_into_the_liquid(stls):
    case, _, meshes = stls
    g = case.geometry
    for name, m in meshes.items():
        tris = m.cells_dict["triangle"]
        n, _ = triangle_normals_areas(m.points, tris)
        c = m.points[tris].mean(axis=1)
        if name == "reducingWall":
            assert np.allclose(c[:, 2], g.L1)
            assert np.all(n[:, 2] < -0.999999), "reducing wall faces the oncoming flow (-z)"
        else:
            inward = -c[:, :2] / np.linalg.norm(c[:, :2], axis=1, keepdims=True)
            assert np.all(np.einsum("ij,ij->i", n[:, :2], inward) > 0.99), name
            assert np.all(abs(n[:, 2]) < 1e-9)


def test_coordinates_in_metres_on_the_circles(stls):
    case, _, meshes = stls
    g = case.geometry
    up = meshes["upstreamWall"].points
    assert np.allclose(np.hypot(up[:, 0], up[:, 1]), g.D1 / 2, rtol=1e-6)
    assert up[:, 2].min() == pytest.approx(0.0, abs=1e-9) and up[:, 2].max() == pytest.approx(g.L1)
    dn = meshes["downstreamWall"].points
    assert np.allclose(np.hypot(dn[:, 0], dn[:, 1]), g.D2 / 2, rtol=1e-6)
    assert dn[:, 2].max() == pytest.approx(g.L1 + g.L2)
