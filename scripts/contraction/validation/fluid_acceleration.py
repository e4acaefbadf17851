"""Validation of the fluid-acceleration forces (coupling.added_mass's virtualMass, coupling.pressure_gradient's
pressureGradient) against their definitions, through couplingFoam + LIGGGHTS: one particle at rest, without drag
and gravity, in a prescribed frozen liquid U = (0, 0, a z), p = b z (kinematic), in the liquid box
(foam-templates/coupledBox), or p = b z^2 / 2 (pressure = "quadratic"). The cell gradients (Gauss linear) of these
fields are exact in an interior cell of the uniform box: Du/Dt = (U . grad) U = (0, 0, a^2 z), grad p = (0, 0, b)
or (0, 0, b z). The particle starts off its cell's centre z_c, at
z_0 = z_c + offset (a fraction of the cell); the force models read the fields as couplingProperties'
interpolation says: cellPoint-interpolated at the particle's centre (true), exact for a linear field, or the cell's
value (false). The force is then constant to the particle's small displacement, and its axial speed grows as
v = A t with

    virtualMass:       A = C_M rho_f a^2 z / rho_i,   z = z_0 (interpolated) or z_c (the cell's value)
    pressureGradient:  A = -rho_f b / rho_i   or   -rho_f b z / rho_i (quadratic),

rho_i = rho_p + C_M rho_f the DEM's density (Case.inertial_density).

A second liquid checks the local part of Du/Dt in a solved (oneWay) liquid: the box as a channel whose inlet
speed grows as a_t t (slip sides), so that the liquid is uniform, U = (0, 0, a_t t), Du/Dt = dU/dt = a_t and
grad p = -a_t: virtualMass A = C_M rho_f a_t / rho_i (from the second coupling step, dU/dt being differenced
between the liquids of the last two), pressureGradient A = rho_f a_t / rho_i."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..steps.foamrun import run_foam
from .coupled_box import prepare_box_case, require_choice
from .settling import SettlingSpec, read_trajectory, template_values

FORCES = ("virtualMass", "pressureGradient")
LIQUIDS = ("strained", "accelerating")
PRESSURES = ("linear", "quadratic")


@dataclass(frozen=True)
class AccelerationSpec:
    force: str = "virtualMass"
    liquid: str = "strained"            # strained: frozen U = (0, 0, a z), p = b z | accelerating: oneWay ramp
    acceleration: float = 100.0         # a_t of the accelerating liquid (m/s2)
    strain: float = 100.0               # a: U_z = a z (1/s)
    pressure_slope: float = 10.0        # b: p = b z (m2/s2 per m) or b z^2 / 2 (per m2); kinematic
    pressure: str = "linear"            # linear: p = b z | quadratic: p = b z^2 / 2 (strained liquid)
    added_mass: float = 0.5             # C_M (the DEM's density rho_p + C_M rho_f)
    cell: tuple[int, int, int] = (2, 2, 4)   # the particle's cell (interior) in the 4 x 4 x 8 box
    offset: float = 0.3                 # the particle's start above its cell's centre (cells)
    interpolation: bool = True          # couplingProperties interpolation: the fields at the particle or its cell
    end_time: float = 1e-4

    def __post_init__(self) -> None:
        for name, allowed in (("force", FORCES), ("liquid", LIQUIDS), ("pressure", PRESSURES)):
            require_choice("fluid acceleration", name, getattr(self, name), allowed)
        if not -0.5 < self.offset < 0.5:
            raise ValueError(f"fluid acceleration: offset = {self.offset!r} cells leaves the particle's cell; "
                             "allowed: (-0.5, 0.5)")

    def settling_spec(self) -> SettlingSpec:
        mode = "oneWay" if self.liquid == "accelerating" else "frozenFlow"
        return dataclasses.replace(SettlingSpec(), g=0.0, added_mass=self.added_mass, end_time=self.end_time,
                                   coupling_mode=mode)


def cell_centres(s: SettlingSpec) -> np.ndarray:
    """The box's cell centres in blockMesh's order (x fastest, then y, then z)."""
    (lx, ly, lz), (nx, ny, nz) = s.box, s.cells
    x = -lx / 2 + (np.arange(nx) + 0.5) * lx / nx
    y = -ly / 2 + (np.arange(ny) + 0.5) * ly / ny
    z = (np.arange(nz) + 0.5) * lz / nz
    zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
    return np.column_stack([xx.ravel(), yy.ravel(), zz.ravel()])


def expected_acceleration(spec: AccelerationSpec, z_c: float, z_0: float) -> float:
    s = spec.settling_spec()
    if spec.liquid == "accelerating":
        share = spec.added_mass if spec.force == "virtualMass" else 1.0
        return share * s.rho_f * spec.acceleration / s.inertial_density
    z = z_0 if spec.interpolation else z_c
    if spec.force == "virtualMass":
        return spec.added_mass * s.rho_f * spec.strain**2 * z / s.inertial_density
    slope = spec.pressure_slope * (z if spec.pressure == "quadratic" else 1.0)
    return -s.rho_f * slope / s.inertial_density


def run_acceleration(spec: AccelerationSpec, run_dir: str | Path) -> dict[str, float]:
    """Render the box with the prescribed fields, run it, and fit v = A t to the particle's axial speed."""
    from foamlib import FoamFieldFile

    s = spec.settling_spec()
    centres = cell_centres(s)
    lz, (nx, ny, nz) = s.box[2], s.cells
    i, j, k = spec.cell
    x0, y0, z_c = centres[i + nx * (j + ny * k)]
    z0 = z_c + spec.offset * lz / nz
    values = template_values(s)
    values.update({"force_models": f"({spec.force})", "x0": float(x0), "y0": float(y0), "z0": float(z0),
                   "added_mass": spec.added_mass, "interpolation": "true" if spec.interpolation else "false"})
    if spec.liquid == "strained":
        values.update({"sides_u_type": "zeroGradient", "bottom_u_type": "zeroGradient", "top_u_type": "zeroGradient"})
    else:
        values.update({"bottom_type": "patch", "top_type": "patch", "sides_u_type": "slip",
                       "bottom_u_type": "fixedValue", "top_u_type": "zeroGradient", "top_p_type": "fixedValue"})
    cfd = prepare_box_case("settling", values, run_dir, s.np)
    if spec.liquid == "strained":
        u = np.zeros_like(centres)
        u[:, 2] = spec.strain * centres[:, 2]
        FoamFieldFile(cfd / "0" / "U").internal_field = u
        z = centres[:, 2]
        p = spec.pressure_slope * (z**2 / 2 if spec.pressure == "quadratic" else z)
        FoamFieldFile(cfd / "0" / "p").internal_field = p
    else:
        # the inlet's speed a_t t (a linear table over the run)
        u_file = cfd / "0" / "U"
        end = 10 * spec.end_time
        ramp = f"table ((0 (0 0 0)) ({end!r} (0 0 {spec.acceleration * end!r})))"
        text = u_file.read_text()
        fixed = "bottom\n    {\n        type            fixedValue;"
        if fixed not in text:
            raise RuntimeError(f"{u_file}: the inlet (bottom) block is not the template's")
        u_file.write_text(text.replace(fixed, "bottom\n    {\n        type            uniformFixedValue;\n"
                                              f"        uniformValue    {ramp};"))
    run_foam("couplingFoam", cfd)
    t, z, vz = read_trajectory(Path(run_dir))
    # the accelerating liquid's dU/dt is differenced: from the second coupling step on
    keep = t > 2.5 * s.cfd_dt if spec.liquid == "accelerating" else np.ones_like(t, dtype=bool)
    t, z, vz = t[keep], z[keep], vz[keep]
    slope, offset = (float(c) for c in np.polyfit(t, vz, 1))
    return {"acceleration": slope, "expected": expected_acceleration(spec, float(z_c), float(z0)),
            "z_c": float(z_c), "z_0": float(z0),
            "moved": float(np.max(np.abs(z - z0))), "cell_size": lz / nz,
            "linearity": float(np.max(np.abs(vz - slope * t - offset)) / max(abs(slope) * t[-1], 1e-30))}
