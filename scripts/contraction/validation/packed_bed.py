"""Validation: liquid through a fixed bed of spheres (CFDEM's ErgunTest-like), two-way, `divided` void fraction.

The spheres sit frozen on a simple-cubic lattice of spacing a filling the column's cross-section; the bed voidage
is measured from the created particles (eps = 1 - N V_p / V_bed). Reference: Ergun (1952)
    dp/L = 150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 (1 - eps) rho U^2 / (eps^3 d),   U superficial.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

from ..steps.coupling_output import read_diagnostics
from ..steps.flow_analysis import read_last_value
from ..steps.foamrun import run_foam
from .coupled_box import prepare_box_case


@dataclass(frozen=True)
class PackedBedSpec:
    d: float = 0.5e-3             # sphere diameter (m)
    spacing: float = 0.55e-3      # lattice constant (m): eps = 1 - pi/6 (d/a)^3
    n_side: int = 18              # spheres across the column (and along the bed)
    column_layers: int = 40       # column height in lattice spacings (bed in the middle)
    rho_f: float = 1000.0
    mu: float = 1e-3
    rho_p: float = 2500.0
    superficial_velocity: float = 5e-3
    drag: str = "GidaspowErgunWenYu"
    void_fraction: str = "divided"
    cells_per_spacing: float = 0.5  # CFD cells per lattice spacing (0.5: a cell holds 2x2x2 spheres)
    dem_dt: float = 5e-6
    dem_steps_per_cfd: int = 40
    cfd_steps: int = 150
    youngs_modulus: float = 1e7
    np: int = 1

    @property
    def width(self) -> float:
        return self.n_side * self.spacing

    @property
    def bed_height(self) -> float:
        return self.n_side * self.spacing


def ergun_gradient(eps: float, d: float, mu: float, rho: float, U: float) -> float:
    """Ergun's pressure gradient (Pa/m) for superficial velocity U."""
    return 150 * mu * (1 - eps) ** 2 * U / (eps**3 * d * d) + 1.75 * (1 - eps) * rho * U * U / (eps**3 * d)


def template_values(s: PackedBedSpec) -> dict[str, object]:
    w, a = s.width, s.spacing
    height = s.column_layers * a
    # bed bottom on a cell face: the lattice spacings per cell divide its start
    per_cell = round(1 / s.cells_per_spacing)
    z0 = ((s.column_layers - s.n_side) // 2 // per_cell) * per_cell * a
    ncell_xy = max(1, round(s.n_side * s.cells_per_spacing))
    ncell_z = max(1, round(s.column_layers * s.cells_per_spacing))
    cfd_dt = s.dem_dt * s.dem_steps_per_cfd
    return {
        "xmin": 0.0, "xmax": w, "ymin": 0.0, "ymax": w, "zmin": 0.0, "zmax": height,
        "nx": ncell_xy, "ny": ncell_xy, "nz": ncell_z,
        "bottom_type": "patch", "top_type": "patch",
        "bottom_u_type": "fixedValue", "top_u_type": "zeroGradient", "sides_u_type": "slip",
        "top_p_type": "fixedValue", "u_inlet": s.superficial_velocity, "u_x": 0.0,
        "end_time": s.cfd_steps * cfd_dt, "cfd_dt": cfd_dt, "write_every": s.cfd_steps, "np": s.np,
        "nu": s.mu / s.rho_f, "coupling_mode": "twoWay", "void_fraction_model": s.void_fraction,
        "vf_deposit": "divided", "vf_bandwidth": 3 * s.d,
        "ddt_alpha": "particleFlux",
        "alpha_min": 0.2, "drag_model": s.drag, "interpolation": "false", "force_models": "(drag)", "added_mass": 0.0,
        "rho_fluid": s.rho_f, "gz": -9.81,
        "youngs_modulus": s.youngs_modulus, "poisson_ratio": 0.25, "rho_particle": s.rho_p, "d_min": s.d,
        "skin": 0.2 * s.d, "restitution": 0.9, "friction": 0.1, "dem_dt": s.dem_dt,
        "spacing": a, "d": s.d,
        # the block whose lattice cubes are filled (a small margin keeps points on its faces out)
        "bed_xmin": 0.0, "bed_xmax": w, "bed_ymin": 0.0, "bed_ymax": w,
        "bed_zmin": z0, "bed_zmax": z0 + s.bed_height,
    }


def run_packed_bed(s: PackedBedSpec, run_dir: str | Path) -> dict:
    run_dir = Path(run_dir)
    cfd = prepare_box_case("packedBed", template_values(s), run_dir, s.np)
    run_foam("couplingFoam", cfd, np=s.np)

    diag = read_diagnostics(cfd)
    n_particles = int(diag["nTotal"].iloc[-1])
    vp = math.pi * s.d**3 / 6
    eps = 1 - n_particles * vp / (s.width**2 * s.bed_height)
    dp = (read_last_value(next((cfd / "postProcessing/bottomPressure").glob("*/surfaceFieldValue.dat")))
          - read_last_value(next((cfd / "postProcessing/topPressure").glob("*/surfaceFieldValue.dat")))) * s.rho_f
    ergun = ergun_gradient(eps, s.d, s.mu, s.rho_f, s.superficial_velocity) * s.bed_height
    return {"n_particles": n_particles, "voidage": eps, "dp_Pa": dp, "dp_ergun_Pa": ergun,
            "error": dp / ergun - 1, "diagnostics": diag, "spec": asdict(s), "run_dir": run_dir}
