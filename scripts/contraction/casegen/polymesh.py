"""Read an OpenFOAM polyMesh (foamlib) and compute patch face centres and area vectors.

Face centres and areas follow OpenFOAM's primitiveMesh::makeFaceCentresAndAreas: a fan of triangles about the
face's point average, centres weighted by triangle area.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile


@dataclass(frozen=True)
class Patch:
    name: str
    type: str
    start: int
    size: int


def read_boundary(case: str | Path) -> dict[str, Patch]:
    entries = FoamFile(Path(case) / "constant/polyMesh/boundary")[None]
    return {name: Patch(name, str(d["type"]), int(d["startFace"]), int(d["nFaces"])) for name, d in entries}


def face_centres_and_areas(points: np.ndarray, faces: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Centres (n, 3) and area vectors (n, 3) of polygonal faces, OpenFOAM's way."""
    sizes = np.array([len(f) for f in faces])
    centres = np.empty((len(faces), 3))
    areas = np.empty((len(faces), 3))
    for n in np.unique(sizes):  # vectorised per polygon size (here: all quads)
        idx = np.nonzero(sizes == n)[0]
        verts = points[np.array([faces[i] for i in idx], dtype=np.int64)]      # (m, n, 3)
        mean = verts.mean(axis=1, keepdims=True)
        nxt = np.roll(verts, -1, axis=1)
        tri_c = (verts + nxt + mean) / 3.0                                    # (m, n, 3)
        tri_a = 0.5 * np.cross(nxt - verts, mean - verts)                     # (m, n, 3)
        area_vec = tri_a.sum(axis=1)
        mag = np.linalg.norm(area_vec, axis=1, keepdims=True)
        unit = area_vec / np.where(mag > 0, mag, 1.0)
        w = np.abs(np.einsum("mnk,mk->mn", tri_a, unit))                      # |projected triangle area|
        centres[idx] = np.einsum("mn,mnk->mk", w, tri_c) / w.sum(axis=1, keepdims=True)
        areas[idx] = area_vec
    return centres, areas


def patch_geometry(case: str | Path, patch: str) -> tuple[np.ndarray, np.ndarray]:
    """Face centres and outward area vectors of one boundary patch."""
    case = Path(case)
    boundary = read_boundary(case)
    if patch not in boundary:
        raise KeyError(f"patch '{patch}' not in {case}/constant/polyMesh/boundary; have: {', '.join(boundary)}")
    p = boundary[patch]
    points = np.asarray(FoamFile(case / "constant/polyMesh/points")[None], dtype=float)
    faces = FoamFile(case / "constant/polyMesh/faces")[None]
    return face_centres_and_areas(points, [np.asarray(f) for f in faces[p.start:p.start + p.size]])


def patch_areas(case: str | Path) -> dict[str, float]:
    """Total area of every boundary patch."""
    case = Path(case)
    boundary = read_boundary(case)
    points = np.asarray(FoamFile(case / "constant/polyMesh/points")[None], dtype=float)
    faces = FoamFile(case / "constant/polyMesh/faces")[None]
    out = {}
    for name, p in boundary.items():
        _, a = face_centres_and_areas(points, [np.asarray(f) for f in faces[p.start:p.start + p.size]])
        out[name] = float(np.linalg.norm(a, axis=1).sum())
    return out
