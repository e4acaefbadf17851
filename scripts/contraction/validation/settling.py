"""Validation: one particle settling from rest in a quiescent liquid column, through couplingFoam + LIGGGHTS.

Reference: the particle's equation of motion with the same drag law, buoyancy and gravity,
    (m + C_M rho_f V) dv/dt = (rho_p - rho_f) V g - K(|v|) v ,
solved with scipy (approach curve) and for dv/dt = 0 (terminal velocity); C_M the added-mass coefficient
(coupling.added_mass; 0 the paper's model), whose inertia the DEM carries in its density.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from ..config.caseconfig import DDT_ALPHA_FORMS, DEPOSIT_MODELS, VOID_FRACTION_MODELS
from ..steps.coupling_output import read_diagnostics
from ..steps.foamrun import run_foam
from .coupled_box import prepare_box_case, require_choice
from .drag_laws import DRAG_LAWS, drag_coefficient_K


@dataclass(frozen=True)
class SettlingSpec:
    d: float = 0.65e-3          # particle diameter (m)
    rho_p: float = 1850.0       # particle density (kg/m3)
    rho_f: float = 1020.0       # liquid density
    mu: float = 0.375           # liquid viscosity (Pa s)
    g: float = 9.81
    drag: str = "DallaValle"
    coupling_mode: str = "frozenFlow"
    ddt_alpha: str = "particleFlux"
    void_fraction: str = "centre"
    deposit: str = "divided"             # what `diffused` spreads
    averaging_width: float = 3.0         # `diffused` bandwidth / d
    dem_dt: float = 2e-6
    dem_steps_per_cfd: int = 5
    end_time: float = 1e-3
    youngs_modulus: float = 1e7
    poisson_ratio: float = 0.25
    box: tuple[float, float, float] = (0.01, 0.01, 0.02)
    cells: tuple[int, int, int] = (4, 4, 8)
    release_height: float = 0.015
    np: int = 1
    added_mass: float = 0.0              # C_M (coupling.added_mass)

    def __post_init__(self) -> None:
        for name, allowed in (("drag", DRAG_LAWS), ("deposit", DEPOSIT_MODELS),
                              ("void_fraction", VOID_FRACTION_MODELS), ("ddt_alpha", DDT_ALPHA_FORMS)):
            require_choice("settling", name, getattr(self, name), allowed)
        if not 0 <= self.added_mass <= 1:
            raise ValueError(f"settling: added_mass = {self.added_mass} is out of range; allowed: [0, 1]")
        if self.added_mass > 0 and self.coupling_mode == "twoWay":
            raise ValueError("settling: added_mass > 0 needs coupling_mode frozenFlow or oneWay")
        for name in ("d", "rho_p", "rho_f", "mu", "dem_dt", "end_time"):
            if getattr(self, name) <= 0:
                raise ValueError(f"settling: {name} = {getattr(self, name)} must be > 0")

    @property
    def volume(self) -> float:
        return math.pi * self.d**3 / 6

    @property
    def inertial_density(self) -> float:
        """rho_p + C_M rho_f: the DEM's density (Case.inertial_density)."""
        return self.rho_p + self.added_mass * self.rho_f

    @property
    def cfd_dt(self) -> float:
        return self.dem_dt * self.dem_steps_per_cfd


def net_weight(s: SettlingSpec) -> float:
    return (s.rho_p - s.rho_f) * s.volume * s.g


def terminal_velocity(s: SettlingSpec, alpha: float = 1.0) -> float:
    """Settling speed where drag balances weight minus buoyancy (alpha: the cell's void fraction)."""
    w = net_weight(s)
    stokes = w / (3 * math.pi * s.mu * s.d)
    return brentq(lambda v: drag_coefficient_K(s.drag, s.d, v, s.rho_f, s.mu, alpha) * v - w, 1e-9 * stokes,
                  10 * stokes, xtol=1e-15, rtol=1e-13)


def approach_curve(s: SettlingSpec, t: np.ndarray, alpha: float = 1.0) -> np.ndarray:
    """Settling speed against time from rest (positive downwards)."""
    m = s.inertial_density * s.volume
    w = net_weight(s)

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        v = y[0]
        return [(w - drag_coefficient_K(s.drag, s.d, abs(v), s.rho_f, s.mu, alpha) * v) / m]

    sol = solve_ivp(rhs, (0.0, float(t[-1])), [0.0], t_eval=t, rtol=1e-10, atol=1e-14, method="LSODA")
    return sol.y[0]


def template_values(s: SettlingSpec) -> dict[str, object]:
    lx, ly, lz = s.box
    nx, ny, nz = s.cells
    return {
        "xmin": -lx / 2, "xmax": lx / 2, "ymin": -ly / 2, "ymax": ly / 2, "zmin": 0.0, "zmax": lz,
        "nx": nx, "ny": ny, "nz": nz,
        "bottom_type": "wall", "top_type": "wall",
        "bottom_u_type": "noSlip", "top_u_type": "noSlip", "sides_u_type": "noSlip", "top_p_type": "zeroGradient",
        "u_inlet": 0.0, "u_x": 0.0,
        "end_time": s.end_time, "cfd_dt": s.cfd_dt, "write_every": max(1, round(s.end_time / s.cfd_dt)),
        "np": s.np, "nu": s.mu / s.rho_f,
        "coupling_mode": s.coupling_mode, "void_fraction_model": s.void_fraction, "alpha_min": 0.2,
        "vf_deposit": s.deposit, "vf_bandwidth": s.averaging_width * s.d,
        "ddt_alpha": s.ddt_alpha,
        "drag_model": s.drag, "interpolation": "true",
        "force_models": "(drag Archimedes virtualMass)" if s.added_mass > 0 else "(drag Archimedes)",
        "added_mass": s.added_mass, "dem_density": s.inertial_density,
        "rho_fluid": s.rho_f, "gz": -s.g,
        "youngs_modulus": s.youngs_modulus, "poisson_ratio": s.poisson_ratio, "rho_particle": s.rho_p,
        "d_min": s.d,
        # DEM
        "skin": s.d, "restitution": 0.9, "friction": 0.1, "dem_dt": s.dem_dt,
        "g": s.g * s.rho_p / s.inertial_density,      # the weight rho_p V g on the DEM's mass
        "x0": 0.0, "y0": 0.0, "z0": s.release_height, "d": s.d,
        "trajectory_every": 1, "trajectory_file": "../DEM/post/trajectory.txt",
    }


def prepare_settling(s: SettlingSpec, run_dir: str | Path) -> Path:
    """Render the CFD and DEM inputs and mesh the box; returns the CFD case directory."""
    return prepare_box_case("settling", template_values(s), run_dir, s.np)


def read_trajectory(run_dir: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    data = np.loadtxt(run_dir / "DEM" / "post" / "trajectory.txt", comments="#", ndmin=2)
    return data[:, 0], data[:, 1], data[:, 2]


def run_settling(s: SettlingSpec, run_dir: str | Path) -> dict:
    """Render and run the case; return the DEM trajectory and the analytic reference."""
    cfd = prepare_settling(s, run_dir)
    run_foam("couplingFoam", cfd, np=s.np)
    t, z, vz = read_trajectory(Path(run_dir))
    alpha = float(read_diagnostics(cfd)["alphaMin"].iloc[-1])    # the particle's cell (one particle, equal cells)
    return {"t": t, "z": z, "v": -vz, "alpha": alpha, "v_terminal": terminal_velocity(s, alpha),
            "spec": asdict(s), "run_dir": Path(run_dir)}
