"""Structured hexahedral O-grid of the sudden contraction, built with the gmsh API.

Cross-section (both pipes share the inner part, so the mesh is conformal at the step)::

      annulus blocks (4): r from D2/2 to D1/2, upstream pipe only; their top faces are the reducing wall
      inner blocks  (4): from the core square to r = D2/2
      core square   (1): the butterfly's centre

The cross-section is extruded from z = 0 to z = L1 (all nine blocks) and the five inner blocks on from z = L1
to z = L1 + L2. The cell sizes come from ``mesh_sizing`` (physical wall sizes, bounded growth): axially the
extrusion layers take them directly; radially the blocks are meshed uniformly and their node rings then moved
to the graded positions: in the annulus to graded radii (its rings are circles), in the inner blocks along each
node's line between the core square and the circle r = D2/2 (the transfinite patch's rings are the blends
(1 - t) E + t A of the two), so every face stays planar.
Patches come from physical groups: inlet, outlet, upstreamWall, reducingWall, downstreamWall; written as
MSH 2.2 ASCII for gmshToFoam.
"""

from __future__ import annotations

import math
import os
import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..config.caseconfig import Geometry, MeshSpec

PATCHES = ("inlet", "outlet", "upstreamWall", "reducingWall", "downstreamWall")
WALLS = ("upstreamWall", "reducingWall", "downstreamWall")


def cumulative(sizes: np.ndarray) -> list[float]:
    """Cumulative fractions (0, 1] of a line's cell sizes: gmsh's extrusion ``heights``."""
    c = np.cumsum(sizes)
    return list(c / c[-1])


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


def _move_inner_rings(R2: float, s: float, nt: int, fractions: np.ndarray) -> None:
    """Move the inner blocks' node rings from their uniform parameters t = j/m to ``fractions[j]``.

    An inner block is the transfinite patch between a side of the core square E(u) and the quarter circle
    r = R2 A(u), both uniform in u, with straight uniform radial sides: its nodes are P = (1 - t) E(u) + t A(u).
    Each node's (u, t) is recovered from its position, and the node moved along its line to the new t."""
    import gmsh
    m = len(fractions) - 1
    tags, coords, _ = gmsh.model.mesh.getNodes()
    xyz = coords.reshape(-1, 3)
    x, y = xyz[:, 0], xyz[:, 1]
    r = np.hypot(x, y)
    sel = np.flatnonzero((r < R2 * (1 - 1e-9)) & (np.maximum(abs(x), abs(y)) > s * (1 + 1e-9)))
    phi = np.mod(np.arctan2(y[sel], x[sel]) - math.pi / 4, 2 * math.pi)
    block = np.minimum((phi // (math.pi / 2)).astype(int), 3)
    u = np.arange(nt + 1) / nt
    new_xy = np.empty((len(sel), 2))
    for k in range(4):
        a0 = math.pi / 4 + k * math.pi / 2
        c0 = s * math.sqrt(2) * np.array([math.cos(a0), math.sin(a0)])
        c1 = s * math.sqrt(2) * np.array([math.cos(a0 + math.pi / 2), math.sin(a0 + math.pi / 2)])
        E = c0[None, :] + u[:, None] * (c1 - c0)[None, :]                                   # (nt+1, 2)
        A = R2 * np.column_stack([np.cos(a0 + u * math.pi / 2), np.sin(a0 + u * math.pi / 2)])
        D = A - E
        rows = np.flatnonzero(block == k)
        P = np.column_stack([x[sel[rows]], y[sel[rows]]])                                  # (n, 2)
        rel = P[:, None, :] - E[None, :, :]                                                # (n, nt+1, 2)
        t = np.einsum("nik,ik->ni", rel, D) / np.einsum("ik,ik->i", D, D)[None, :]
        resid = np.linalg.norm(rel - t[:, :, None] * D[None, :, :], axis=2)
        i = np.argmin(resid, axis=1)
        ti = t[np.arange(len(rows)), i]
        j = np.rint(ti * m).astype(int)
        if resid[np.arange(len(rows)), i].max(initial=0) > 1e-8 * R2 or np.abs(ti * m - j).max(initial=0) > 1e-6:
            raise RuntimeError("inner-block nodes are not on the uniform lines the grading expects")
        tn = fractions[j]
        new_xy[rows] = (1 - tn)[:, None] * E[i] + tn[:, None] * A[i]
    for tag, (nx, ny), z in zip(tags[sel], new_xy, xyz[sel, 2]):
        gmsh.model.mesh.setNode(int(tag), [nx, ny, z], [])


def _cross_section(geo, geometry: Geometry, sizing) -> tuple[int, list[int], list[int]]:
    """The O-grid cross-section at z = 0 (transfinite, recombined): the core square, the four inner blocks to
    r = D2/2 and the four annulus blocks to r = D1/2 (surface tags)."""
    R1, R2 = geometry.D1 / 2, geometry.D2 / 2
    s, nt = sizing.core_fraction * R2, sizing.n_theta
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

    for c in edge + arc2 + arc1:
        geo.mesh.setTransfiniteCurve(c, nt + 1)
    for c in rad_in:  # uniform here; the rings move to the graded parameters after meshing
        geo.mesh.setTransfiniteCurve(c, len(sizing.radial_inner(geometry.D2)) + 1)
    for c in rad_out:  # uniform here; the rings move to the graded radii after meshing
        geo.mesh.setTransfiniteCurve(c, len(sizing.radial_annulus(geometry.D1, geometry.D2)) + 1)
    for srf in [core_surf, *inner, *outer]:
        geo.mesh.setTransfiniteSurface(srf)
        geo.mesh.setRecombine(2, srf)
    return core_surf, inner, outer


def _extrude(geo, base: list[tuple[int, int]], length: float, heights: list[float]
             ) -> tuple[list[int], list[int], list[list[int]]]:
    """Extrude surfaces along z in layers of the given cumulative heights: (tops, volumes, lateral surfaces of
    each block, one per boundary curve)."""
    ext = geo.extrude(base, 0, 0, length, [1] * len(heights), heights, recombine=True)
    # geo.extrude returns, per input surface: top, volume, then one lateral surface per boundary curve
    tops = [ext[6 * k][1] for k in range(len(base))]
    vols = [ext[6 * k + 1][1] for k in range(len(base))]
    lateral = [[e[1] for e in ext[6 * k + 2:6 * k + 6]] for k in range(len(base))]
    return tops, vols, lateral


def _write_msh(msh_path: str | Path) -> None:
    import gmsh

    gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
    gmsh.option.setNumber("Mesh.Binary", 0)
    gmsh.option.setNumber("Mesh.SaveAll", 0)
    Path(msh_path).parent.mkdir(parents=True, exist_ok=True)
    gmsh.write(str(msh_path))


@contextmanager
def _signals_deferred() -> Iterator[Callable[[], None]]:
    """Hold Ctrl-C and SIGTERM while gmsh works and act on them when it has finished; yields ``hold``, which
    installs the holding handlers again (after gmsh.initialize, which resets SIGTERM's action).

    gmsh.initialize resets SIGTERM to its default action in the C library (out of Python's sight) and finalize
    does not restore it: a later kill ended the process at once, leaving the running solver orphaned and run.json
    saying "running". And an exception a handler raises while ctypes converts the arguments of a gmsh call comes
    out as a ctypes.ArgumentError, not as the interrupt. So while gmsh runs the two signals are only recorded;
    afterwards the original handlers are restored and called for a recorded signal, so the interrupt happens in
    Python, when gmsh returns (the shipped presets mesh in under a minute). Blocking the two signals with
    pthread_sigmask instead does not hold them: a kill during gmsh still ended the process at once."""
    if threading.current_thread() is not threading.main_thread():   # only the main thread has signal handlers
        yield lambda: None
        return
    sigs = (signal.SIGINT, signal.SIGTERM)
    original = {s: signal.getsignal(s) for s in sigs}
    seen: list[int] = []

    def record(signum, frame) -> None:
        seen.append(signum)

    def hold() -> None:
        for s in sigs:
            if original[s] is not None and original[s] is not signal.SIG_IGN:
                signal.signal(s, record)

    hold()
    try:
        yield hold
    finally:
        for s in sigs:
            if original[s] is not None:
                signal.signal(s, original[s])
        if seen:
            handler = original[seen[0]]
            if callable(handler):
                handler(seen[0], None)
            elif handler == signal.SIG_DFL:
                os.kill(os.getpid(), seen[0])


def build_contraction(geometry: Geometry, spec: MeshSpec, msh_path: str | Path, *, verbose: bool = False) -> dict:
    """Mesh the contraction and write it as MSH 2.2 ASCII. Returns cell and node counts."""
    import gmsh

    R1, R2 = geometry.D1 / 2, geometry.D2 / 2
    sizing = spec.sizing
    with _signals_deferred() as hold:
        gmsh.initialize(["-noenv"], readConfigFiles=False, interruptible=False)
        hold()                              # initialize reset SIGTERM's action in the C library
        try:
            gmsh.option.setNumber("General.Terminal", 1 if verbose else 0)
            gmsh.model.add("contraction")
            geo = gmsh.model.geo
            core_surf, inner, outer = _cross_section(geo, geometry, sizing)

            # upstream pipe: all nine blocks, cells shrinking towards the step
            base = [(2, core_surf)] + [(2, t) for t in inner] + [(2, t) for t in outer]
            tops_up, vols_up, lateral_up = _extrude(geo, base, geometry.L1,
                                                    cumulative(sizing.axial_upstream(geometry.L1)))
            # downstream pipe: the five inner blocks, cells growing from the step
            tops_down, vols_down, lateral_down = _extrude(geo, [(2, t) for t in tops_up[0:5]], geometry.L2,
                                                          cumulative(sizing.axial_downstream(geometry.L2)))
            geo.synchronize()
            groups = {
                "inlet": [b[1] for b in base],
                "outlet": tops_down,
                "upstreamWall": [lateral_up[5 + k][2] for k in range(4)],       # from -arc1[k]
                "reducingWall": tops_up[5:9],
                "downstreamWall": [lateral_down[1 + k][2] for k in range(4)],   # from -arc2[k]
            }
            for name in PATCHES:
                gmsh.model.addPhysicalGroup(2, groups[name], name=name)
            gmsh.model.addPhysicalGroup(3, vols_up + vols_down, name="fluid")

            mesh = gmsh.model.mesh
            mesh.generate(3)
            annulus_r, inner_r = sizing.radial_annulus(geometry.D1, geometry.D2), sizing.radial_inner(geometry.D2)
            _move_annulus_rings(R2, R1, geometry.L1, R2 + np.concatenate([[0.0], np.cumsum(annulus_r)]))
            _move_inner_rings(R2, sizing.core_fraction * R2, sizing.n_theta,
                              np.concatenate([[0.0], np.cumsum(inner_r)]) / inner_r.sum())
            _write_msh(msh_path)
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
