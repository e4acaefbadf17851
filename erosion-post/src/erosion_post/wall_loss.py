"""Mass loss per impact -> wall-thickness loss, per radial bin and per wall triangle.

The simulation releases N particles (layers or feed); in reality particles arrive at the mass flow
mdot = c Q (concentration x liquid flow rate). Each simulated particle stands for mdot / (N m_p)
real particles per second, so the wall mass removed per second from a region is
mdot / N x sum over the region's impacts of ER (kg/kg), and the thickness lost over an exposure
time T is  h = mdot T sum(ER) / (N rho_wall A).  (impact share = impacts in the region / N.)
"""

from __future__ import annotations

import math

import warnings

import meshio
import numpy as np

from erosion_post.errors import InputError


def particle_mass_flow(concentration: float, flow_rate: float) -> float:
    """Particle mass flow mdot = c Q, kg/s (c in kg/m3 of suspension, Q in m3/s)."""
    return concentration * flow_rate


def pipe_flow_rate(velocity: float, diameter: float) -> float:
    """Q = U pi D^2 / 4."""
    return velocity * math.pi * diameter**2 / 4.0


def thickness_loss(
    er_sum: np.ndarray, mass_flow: float, n_released: int, exposure_time: float, wall_density: float,
    area: np.ndarray,
) -> np.ndarray:
    """h = mdot T sum(ER) / (N rho_wall A), metres; NaN where the area is 0."""
    area = np.asarray(area, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = mass_flow * exposure_time * np.asarray(er_sum, dtype=float) / (n_released * wall_density * area)
    return np.where(area > 0, h, np.nan)


def triangle_areas(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    a, b, c = (points[triangles[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def read_wall_mesh(path: str) -> tuple[np.ndarray, np.ndarray]:
    """Points and triangles of a wall STL (metres)."""
    try:
        # meshio tests whether an STL is binary by reading its triangle count from the header as a 32-bit
        # integer: for an ASCII file that product overflows (harmlessly) with a RuntimeWarning; keep it quiet
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="overflow encountered", category=RuntimeWarning)
            mesh = meshio.read(path)
    except Exception as exc:  # meshio raises many types for a bad file
        raise InputError(f"{path}: cannot read STL ({type(exc).__name__}: {exc})") from None
    tris = [block.data for block in mesh.cells if block.type == "triangle"]
    if not tris:
        raise InputError(f"{path}: no triangles in the STL")
    return np.asarray(mesh.points, dtype=float), np.vstack(tris).astype(np.int64)


def sum_per_triangle(tri: np.ndarray, values: np.ndarray, n_triangles: int, path: str) -> np.ndarray:
    """Sum of ``values`` per triangle index; an index outside the STL is an error."""
    tri = np.asarray(tri, dtype=np.int64)
    bad = np.flatnonzero((tri < 0) | (tri >= n_triangles))
    if bad.size:
        raise InputError(
            f"impacts.csv: reducing-wall row {bad[0]}: tri={tri[bad[0]]} is not a triangle of {path} "
            f"(0..{n_triangles - 1})"
        )
    return np.bincount(tri, weights=np.nan_to_num(values), minlength=n_triangles)


def erosion_map(points: np.ndarray, triangles: np.ndarray, cell_data: dict[str, np.ndarray]) -> meshio.Mesh:
    """A triangle mesh carrying per-triangle fields (for VTK output)."""
    return meshio.Mesh(points, [("triangle", triangles)], cell_data={k: [np.asarray(v)] for k, v in cell_data.items()})
