"""Structured hexahedral O-grid of the sudden contraction, built with the gmsh API.

Cross-section (both pipes share the inner part, so the mesh is conformal at the step)::

      annulus blocks (4): r from D2/2 to D1/2, upstream pipe only; their top faces are the reducing wall
      inner blocks  (4): from the core square to r = D2/2
      core square   (1): the butterfly's centre

The cross-section is extruded from z = 0 to z = L1 (all nine blocks) and the five inner blocks on from z = L1
to z = L1 + L2. The cell sizes come from ``mesh_sizing`` (physical wall sizes, bounded growth): axially the
extrusion layers take them directly; radially the inner blocks take one geometric progression ending at
r = D2/2 (a transfinite line's grading), and the annulus is meshed uniformly in radius and its node rings are
then moved to the graded radii (the rings are circles, so the move keeps every face planar).
Patches come from physical groups: inlet, outlet, upstreamWall, reducingWall, downstreamWall; written as
MSH 2.2 ASCII for gmshToFoam.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .caseconfig import Geometry, MeshSpec

PATCHES = ("inlet", "outlet", "upstreamWall", "reducingWall", "downstreamWall")
WALLS = ("upstreamWall", "reducingWall", "downstreamWall")


def cumulative(sizes: np.ndarray) -> list[float]:
    """Cumulative fractions (0, 1] of a line's cell sizes: gmsh's extrusion ``heights``."""
    c = np.cumsum(sizes)
    return list(c / c[-1])


def _progression(sizes: np.ndarray) -> float:
    """gmsh 'Progression' coefficient of a geometric line (each cell ``coef`` times the previous one)."""
    return float(sizes[1] / sizes[0]) if len(sizes) > 1 else 1.0


def _move_annulus_rings(R2: float, R1: float, z_top: float, radii: np.ndarray) -> None:
    """Move the annulus's node rings from their uniform radii R2 + k (R1 - R2)/n to ``radii[k]``."""
    import gmsh
    n = len(radii) - 1
    tags, coords, _ = gmsh.model.mesh.getNodes()
    xyz = coords.reshape(-1, 3)
    r = np.hypot(xyz[:, 0], xyz[:, 1])
    dr = (R1 - R2) / n
    ring = np.rint((r - R2) / dr).astype(int)
    sel = (r > R2 + 0.25 * dr) & (xyz[:, 2] <= z_top + 1e-9 * z_top)
    if not np.allclose(r[sel], R2 + ring[sel] * dr, rtol=0, atol=1e-9 * R1):
        raise RuntimeError("annulus nodes are not on the uniform rings the grading expects")
    for tag, (x, y, z), k, rk in zip(tags[sel], xyz[sel], ring[sel], r[sel]):
        f = radii[k] / rk
        gmsh.model.mesh.setNode(int(tag), [x * f, y * f, z], [])


def build_contraction(geometry: Geometry, spec: MeshSpec, msh_path: str | Path, *, verbose: bool = False) -> dict:
    """Mesh the contraction and write it as MSH 2.2 ASCII. Returns cell and node counts."""
    import gmsh

    R1, R2 = geometry.D1 / 2, geometry.D2 / 2
    sizing = spec.sizing
    s = sizing.core_fraction * R2
    nt = sizing.n_theta

    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 1 if verbose else 0)
        gmsh.model.add("contraction")
        geo = gmsh.model.geo

        centre = geo.addPoint(0, 0, 0)
        angles = [math.pi / 4 + k * math.pi / 2 for k in range(4)]
        core = [geo.addPoint(s * math.sqrt(2) * math.cos(a), s * math.sqrt(2) * math.sin(a), 0) for a in angles]
        p2 = [geo.addPoint(R2 * math.cos(a), R2 * math.sin(a), 0) for a in angles]
        p1 = [geo.addPoint(R1 * math.cos(a), R1 * math.sin(a), 0) for a in angles]

        edge = [geo.addLine(core[k], core[(k + 1) % 4]) for k in range(4)]
        arc2 = [geo.addCircleArc(p2[k], centre, p2[(k + 1) % 4]) for k in range(4)]
        arc1 = [geo.addCircleArc(p1[k], centre, p1[(k + 1) % 4]) for k in range(4)]
        rad_in = [geo.addLine(core[k], p2[k]) for k in range(4)]   # core corner -> r = R2
        rad_out = [geo.addLine(p2[k], p1[k]) for k in range(4)]    # r = R2 -> r = R1

        core_surf = geo.addPlaneSurface([geo.addCurveLoop(edge)])
        inner = [geo.addPlaneSurface([geo.addCurveLoop([edge[k], rad_in[(k + 1) % 4], -arc2[k], -rad_in[k]])])
                 for k in range(4)]
        outer = [geo.addPlaneSurface([geo.addCurveLoop([arc2[k], rad_out[(k + 1) % 4], -arc1[k], -rad_out[k]])])
                 for k in range(4)]

        mesh = gmsh.model.mesh
        for c in edge + arc2 + arc1:
            geo.mesh.setTransfiniteCurve(c, nt + 1)
        inner_r = sizing.radial_inner(geometry.D2)
        annulus_r = sizing.radial_annulus(geometry.D1, geometry.D2)
        for c in rad_in:  # oriented outwards: cells shrink towards r = R2
            geo.mesh.setTransfiniteCurve(c, len(inner_r) + 1, "Progression", _progression(inner_r))
        for c in rad_out:  # uniform here; the rings move to the graded radii after meshing
            geo.mesh.setTransfiniteCurve(c, len(annulus_r) + 1)
        for srf in [core_surf, *inner, *outer]:
            geo.mesh.setTransfiniteSurface(srf)
            geo.mesh.setRecombine(2, srf)

        # upstream pipe: all nine blocks, cells shrinking towards the step
        up_h = cumulative(sizing.axial_upstream(geometry.L1))
        base = [(2, core_surf)] + [(2, t) for t in inner] + [(2, t) for t in outer]
        ext_up = geo.extrude(base, 0, 0, geometry.L1, [1] * len(up_h), up_h, recombine=True)
        # geo.extrude returns, per input surface: top, volume, then one lateral surface per boundary curve
        tops_up, vols_up, lateral_up = [], [], []
        i = 0
        for _ in base:
            tops_up.append(ext_up[i][1])
            vols_up.append(ext_up[i + 1][1])
            lateral_up.append([e[1] for e in ext_up[i + 2:i + 6]])
            i += 6
        upstream_wall = [lateral_up[5 + k][2] for k in range(4)]      # from -arc1[k]
        reducing_wall = tops_up[5:9]

        # downstream pipe: the five inner blocks, cells growing from the step
        down_h = cumulative(sizing.axial_downstream(geometry.L2))
        base_down = [(2, t) for t in tops_up[0:5]]
        ext_down = geo.extrude(base_down, 0, 0, geometry.L2, [1] * len(down_h), down_h, recombine=True)
        tops_down, vols_down, lateral_down = [], [], []
        i = 0
        for _ in base_down:
            tops_down.append(ext_down[i][1])
            vols_down.append(ext_down[i + 1][1])
            lateral_down.append([e[1] for e in ext_down[i + 2:i + 6]])
            i += 6
        downstream_wall = [lateral_down[1 + k][2] for k in range(4)]  # from -arc2[k]

        geo.synchronize()
        groups = {
            "inlet": [b[1] for b in base],
            "outlet": tops_down,
            "upstreamWall": upstream_wall,
            "reducingWall": reducing_wall,
            "downstreamWall": downstream_wall,
        }
        for name in PATCHES:
            gmsh.model.addPhysicalGroup(2, groups[name], name=name)
        gmsh.model.addPhysicalGroup(3, vols_up + vols_down, name="fluid")

        mesh.generate(3)
        _move_annulus_rings(R2, R1, geometry.L1, R2 + np.concatenate([[0.0], np.cumsum(annulus_r)]))
        gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
        gmsh.option.setNumber("Mesh.Binary", 0)
        gmsh.option.setNumber("Mesh.SaveAll", 0)
        Path(msh_path).parent.mkdir(parents=True, exist_ok=True)
        gmsh.write(str(msh_path))

        types, tags, _ = mesh.getElements(3)
        counts = {gmsh.model.mesh.getElementProperties(t)[0]: len(tg) for t, tg in zip(types, tags)}
        node_tags, _, _ = mesh.getNodes()
    finally:
        gmsh.finalize()
    hexes = sum(v for k, v in counts.items() if k.lower().startswith("hexahedron"))
    total = sum(counts.values())
    if hexes != total:
        raise RuntimeError(f"mesh is not all-hexahedral: {counts}")
    return {"cells": hexes, "nodes": len(node_tags)}
