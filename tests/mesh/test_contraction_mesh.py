"""The coarse contraction mesh through gmshToFoam: checkMesh OK, volume and patch areas against the analytic
values (the O-grid's polygonal circles lose area as 1 - sin(2 pi/n)/(2 pi/n), 0.29 % at n = 48)."""

from __future__ import annotations

import math
import re

import pytest

from contraction.config.caseconfig import load_case
from contraction.steps.flowcase import convert_mesh
from contraction.casegen.mesh import build_contraction
from contraction.casegen.polymesh import patch_areas, read_boundary
from contraction.casegen.render import FOAM_TEMPLATES, render_tree
from contraction.steps.flowcase import flow_template_values
from tests.conftest import SHIPPED_CASE, require

pytestmark = pytest.mark.openfoam


@pytest.fixture(scope="module")
def coarse_case(tmp_path_factory):
    require("gmshToFoam", "checkMesh", "foamDictionary")
    case = load_case(SHIPPED_CASE)
    cfd = tmp_path_factory.mktemp("mesh") / "CFD"
    render_tree([FOAM_TEMPLATES / "steadyFlow"], cfd, flow_template_values(case), skip={"0.RAS"})
    info = build_contraction(case.geometry, case.mesh, cfd / "mesh" / "contraction.msh")
    convert_mesh(cfd, cfd / "mesh" / "contraction.msh")
    return case, cfd, info


def test_cell_count_matches_preset(coarse_case):
    case, cfd, info = coarse_case
    assert info["cells"] == case.mesh.cells <= 150_000
    log = (cfd / "log.checkMesh").read_text()
    assert int(re.search(r"^\s*cells:\s+(\d+)", log, re.M).group(1)) == info["cells"]
    assert re.search(r"hexahedra:\s+(\d+)", log).group(1) == str(info["cells"])


def test_checkmesh_ok(coarse_case):
    _, cfd, _ = coarse_case
    log = (cfd / "log.checkMesh").read_text()
    assert "Mesh OK." in log
    assert "***" not in log, "checkMesh reported a failed check"


def test_fluid_volume_within_half_percent(coarse_case):
    case, cfd, _ = coarse_case
    g = case.geometry
    exact = math.pi / 4 * (g.D1**2 * g.L1 + g.D2**2 * g.L2)
    log = (cfd / "log.checkMesh").read_text()
    volume = float(re.search(r"Total volume = ([-+0-9.eE]*[0-9])", log).group(1))
    assert volume == pytest.approx(exact, rel=5e-3)


def test_patches_and_areas_within_half_percent(coarse_case):
    case, cfd, _ = coarse_case
    g = case.geometry
    exact = {
        "inlet": math.pi / 4 * g.D1**2,
        "outlet": math.pi / 4 * g.D2**2,
        "upstreamWall": math.pi * g.D1 * g.L1,
        "reducingWall": math.pi / 4 * (g.D1**2 - g.D2**2),
        "downstreamWall": math.pi * g.D2 * g.L2,
    }
    boundary = read_boundary(cfd)
    assert set(boundary) == set(exact)
    for wall in ("upstreamWall", "reducingWall", "downstreamWall"):
        assert boundary[wall].type == "wall"
    for patch in ("inlet", "outlet"):
        assert boundary[patch].type == "patch"
    areas = patch_areas(cfd)
    for name, a in exact.items():
        assert areas[name] == pytest.approx(a, rel=5e-3), name


def test_wall_cells_are_the_physical_sizes(coarse_case):
    """The cells at the step are mesh.wall_cell particle diameters long on both faces, the annulus's cell at
    the inner edge and the D2 blocks' cell at r = D2/2 mesh.edge_cell diameters thick (the latter on the
    block's mid-line, thinner on its diagonal), the upstream wall's cell pipe_wall_cell x D1; no cell is more
    than mesh.growth times its neighbour along a line, nor more than mesh.wall_growth within the near-wall
    layer."""
    import numpy as np
    from foamlib import FoamFile
    case, cfd, _ = coarse_case
    m, g = case.mesh, case.geometry
    d = case.dem.particles.d
    pts = np.asarray(FoamFile(cfd / "constant/polyMesh/points")[None])
    z = np.unique(np.round(pts[:, 2], 10))
    up, down = np.diff(z[z <= g.L1 + 1e-9]), np.diff(z[z >= g.L1 - 1e-9])
    assert up[-1] == pytest.approx(m.wall_cell * d, rel=1e-3)
    assert down[0] == pytest.approx(m.wall_cell * d, rel=1e-3)
    tol = 1 + 1e-6
    for cells in (up, down):
        assert max(np.max(cells[1:] / cells[:-1]), np.max(cells[:-1] / cells[1:])) <= m.growth * tol
    layer = m.wall_layer * d
    near_up = up[::-1][np.cumsum(up[::-1]) < layer]
    near_down = down[np.cumsum(down) < layer]
    for cells in (near_up, near_down):
        assert len(cells) > 5 and np.max(cells[1:] / cells[:-1]) <= m.wall_growth * tol
    R2 = g.D2 / 2
    ray = pts[(abs(pts[:, 2]) < 1e-12) & (abs(pts[:, 1]) < 1e-9) & (pts[:, 0] > 0)]   # theta = 0: a mid-line
    r = np.sort(ray[:, 0])
    inner = np.diff(r[(r >= m.core_fraction * R2 - 1e-9) & (r <= R2 + 1e-9)])
    outer = np.diff(r[r >= R2 - 1e-9])
    assert inner[-1] == pytest.approx(m.edge_cell * d, rel=1e-3)
    assert inner[0] <= 2 * m.core_fraction * R2 / m.n_theta * tol     # no jump from the core square's cells
    assert outer[0] == pytest.approx(m.edge_cell * d, rel=1e-3)
    assert outer[-1] <= m.pipe_wall_cell * g.D1 * tol
    for cells in (inner, outer):
        assert max(np.max(cells[1:] / cells[:-1]), np.max(cells[:-1] / cells[1:])) <= m.growth * tol
    assert len(inner) == m.counts["n_r_inner"] and len(outer) == m.counts["n_r_outer"]
