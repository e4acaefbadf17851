"""Fully developed inlet velocity profiles, written as a nonuniform field on the inlet faces.

Coded boundary conditions refuse to run as root in OpenFOAM v1912, so the profile is evaluated here at the
inlet face centres and written into 0/U with foamlib. The discrete profile is rescaled so that the volume flux
through the mesh's inlet faces equals U_mean times the inlet's mesh area exactly.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from foamlib import FoamFile

from ..config.caseconfig import Fluid
from .polymesh import patch_geometry


def laminar_newtonian(r: np.ndarray, R: float, U: float) -> np.ndarray:
    """Hagen-Poiseuille: u = 2 U (1 - r^2/R^2)."""
    return 2.0 * U * (1.0 - (r / R) ** 2)


def laminar_power_law(r: np.ndarray, R: float, U: float, n: float) -> np.ndarray:
    """Power-law fluid: u = U (3n+1)/(n+1) (1 - (r/R)^((n+1)/n))."""
    return U * (3 * n + 1) / (n + 1) * (1.0 - (r / R) ** ((n + 1) / n))


def turbulent_power_law(r: np.ndarray, R: float, U: float, m: float = 7.0) -> np.ndarray:
    """Turbulent 1/m power law: u = U (m+1)(2m+1)/(2 m^2) (1 - r/R)^(1/m)."""
    return U * (m + 1) * (2 * m + 1) / (2 * m * m) * np.clip(1.0 - r / R, 0.0, None) ** (1.0 / m)


def axial_profile(fluid: Fluid, r: np.ndarray, R: float, U: float) -> np.ndarray:
    if fluid.turbulence != "laminar":
        return turbulent_power_law(r, R, U)
    if fluid.model == "powerLaw":
        assert fluid.n is not None
        return laminar_power_law(r, R, U, fluid.n)
    return laminar_newtonian(r, R, U)


def write_inlet_profile(case: Path, fluid: Fluid, R: float, U: float) -> dict[str, float]:
    """Evaluate the profile on the inlet faces of ``case`` and write it into ``case/0/U``."""
    centres, area_vec = patch_geometry(case, "inlet")
    areas = np.linalg.norm(area_vec, axis=1)
    r = np.hypot(centres[:, 0], centres[:, 1])
    u = axial_profile(fluid, r, R, U)
    u *= U * areas.sum() / float(np.dot(u, areas))          # exact mean velocity on the mesh's inlet
    values = np.zeros((len(u), 3))
    values[:, 2] = u
    field = FoamFile(case / "0/U")
    field["boundaryField"]["inlet"]["value"] = values
    return {"inlet_faces": int(len(u)), "inlet_area": float(areas.sum()), "u_max": float(u.max())}
