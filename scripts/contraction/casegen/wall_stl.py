"""Wall surfaces of the contraction as STL triangle meshes for LIGGGHTS (metres, normals into the fluid).

The DEM walls use their own, coarser surface resolution than the CFD mesh: LIGGGHTS' cost grows with the
triangle count. Vertices lie exactly on the circles; the triangle orientation (right-hand rule, which is what
LIGGGHTS reads, not the facet-normal line) makes every normal point into the liquid:

* upstreamWall, downstreamWall: towards the pipe axis;
* reducingWall (the annulus at z = L1, facing the oncoming flow): towards -z.
"""

from __future__ import annotations

from pathlib import Path

import meshio
import numpy as np

from ..config.caseconfig import Geometry, StlSpec
from ..files import atomic_path


def graded_heights(n: int, ratio: float, towards_end: bool) -> np.ndarray:
    """Cumulative fractions (0, 1] of ``n`` segments in geometric progression, the smallest ``ratio`` times
    the largest, sitting at the end of the line when ``towards_end`` (else at its start)."""
    sizes = ratio ** (np.arange(n) / max(n - 1, 1))
    if not towards_end:
        sizes = sizes[::-1]
    cum = np.cumsum(sizes)
    return cum / cum[-1]


def _cylinder(radius: float, z: np.ndarray, n_theta: int, theta0: float) -> tuple[np.ndarray, np.ndarray]:
    """Lateral surface of a cylinder, vertex rings at axial stations z; normals towards the axis."""
    th = theta0 + 2 * np.pi * np.arange(n_theta) / n_theta
    ring = np.column_stack([radius * np.cos(th), radius * np.sin(th)])
    pts = np.column_stack([np.tile(ring, (len(z), 1)), np.repeat(z, n_theta)])
    k = np.arange(n_theta)
    tris = []
    for i in range(len(z) - 1):
        a = i * n_theta + k
        b = i * n_theta + (k + 1) % n_theta
        c, d = a + n_theta, b + n_theta
        # (a, b, c): edge a->b runs with +theta, a->c with +z; e_theta x e_z = e_r (outwards): reverse it
        tris.append(np.column_stack([a, c, b]))
        tris.append(np.column_stack([b, c, d]))
    return pts, np.vstack(tris)


def _annulus(r_in: float, r_out: float, z: float, n_theta: int, n_r: int, theta0: float
             ) -> tuple[np.ndarray, np.ndarray]:
    """Flat annulus at height z, normals towards -z."""
    th = theta0 + 2 * np.pi * np.arange(n_theta) / n_theta
    radii = np.linspace(r_in, r_out, n_r + 1)
    pts = np.array([[r * np.cos(t), r * np.sin(t), z] for r in radii for t in th])
    k = np.arange(n_theta)
    tris = []
    for i in range(n_r):
        a = i * n_theta + k
        b = i * n_theta + (k + 1) % n_theta
        c, d = a + n_theta, b + n_theta
        # a->b is +theta, a->c is +r; e_theta x e_r = -e_z: keep this order
        tris.append(np.column_stack([a, b, c]))
        tris.append(np.column_stack([b, d, c]))
    return pts, np.vstack(tris)


def wall_surfaces(geometry: Geometry, spec: StlSpec) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Points and triangles of the three walls, keyed by patch name."""
    R1, R2, L1, L2 = geometry.D1 / 2, geometry.D2 / 2, geometry.L1, geometry.L2
    theta0 = np.pi / 4  # the CFD O-grid also has vertices at 45 deg
    z_up = np.concatenate([[0.0], L1 * graded_heights(spec.n_z_up, spec.axial_grading, True)])
    z_dn = L1 + np.concatenate([[0.0], L2 * graded_heights(spec.n_z_down, spec.axial_grading, False)])
    return {
        "upstreamWall": _cylinder(R1, z_up, spec.n_theta, theta0),
        "reducingWall": _annulus(R2, R1, L1, spec.n_theta, spec.n_r, theta0),
        "downstreamWall": _cylinder(R2, z_dn, spec.n_theta, theta0),
    }


def triangle_normals_areas(points: np.ndarray, tris: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals (right-hand rule on the vertex order) and areas of triangles."""
    p0, p1, p2 = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    cr = np.cross(p1 - p0, p2 - p0)
    mag = np.linalg.norm(cr, axis=1)
    return cr / mag[:, None], 0.5 * mag


def write_wall_stls(geometry: Geometry, spec: StlSpec, out_dir: str | Path) -> dict[str, int]:
    """Write ``<out_dir>/<wall>.stl`` (ASCII, metres). Returns triangle counts per wall."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    counts = {}
    for name, (pts, tris) in wall_surfaces(geometry, spec).items():
        with atomic_path(out_dir / f"{name}.stl") as tmp:
            meshio.write(tmp, meshio.Mesh(pts, [("triangle", tris)]), file_format="stl", binary=False)
        counts[name] = int(len(tris))
    return counts
