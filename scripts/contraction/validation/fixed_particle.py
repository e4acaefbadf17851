"""One particle held at a fixed position next to a wall in a prescribed uniform flow (frozen liquid): the
void fraction the drag sees and the drag force, on boxes whose wall-normal cell size goes from several particle
diameters to a fraction of one. The check of a void-fraction model's mesh independence (``gaussian``,
``diffused``: the particle volume spread over a fixed physical bandwidth) against the cell-bound ``centre`` /
``divided``.

The particle is held by its density (1e7 kg/m3: over the run the drag changes its velocity by ~1e-4 of the
liquid's) without gravity; the liquid's velocity is the cell value (no interpolation), uniform along x, parallel
to the bottom wall, so that the drag changes with the mesh only through the void fraction.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..steps.coupling_output import read_diagnostics
from ..steps.foamrun import run_foam
from .coupled_box import prepare_box_case
from .settling import SettlingSpec, template_values


@dataclass(frozen=True)
class FixedParticleSpec:
    d: float = 0.65e-3               # particle diameter (m)
    gap: float = 0.5                 # surface gap to the bottom wall / d
    flow_velocity: float = 1.0       # uniform liquid velocity along x (m/s)
    wall_normal_cell: float = 1.0    # cell size normal to the wall / d
    lateral_cell: float = 1.0        # cell size along the wall / d
    lateral_size: float = 20.0       # box width / d
    height: float = 12.0             # box height / d
    void_fraction: str = "gaussian"
    deposit: str = "divided"
    averaging_width: float = 3.0     # bandwidth / d
    cfd_steps: int = 5
    drag: str = "DiFelice"           # a law with a voidage factor (alpha^(2 - chi))

    def settling_spec(self) -> SettlingSpec:
        n_lat = max(1, round(self.lateral_size / self.lateral_cell))
        n_z = max(1, round(self.height / self.wall_normal_cell))
        box = (self.lateral_size * self.d, self.lateral_size * self.d, self.height * self.d)
        dem_dt, per_cfd = 2e-6, 5
        return SettlingSpec(d=self.d, rho_p=1e7, g=0.0, drag=self.drag, coupling_mode="frozenFlow",
                            void_fraction=self.void_fraction, deposit=self.deposit,
                            averaging_width=self.averaging_width, dem_dt=dem_dt, dem_steps_per_cfd=per_cfd,
                            end_time=self.cfd_steps * dem_dt * per_cfd, box=box, cells=(n_lat, n_lat, n_z),
                            release_height=(0.5 + self.gap) * self.d)


def run_fixed_particle(spec: FixedParticleSpec, run_dir: str | Path) -> dict[str, float]:
    """Render, run couplingFoam + LIGGGHTS, return the last step's void fraction at the particle, drag (x),
    particle-volume conservation and exchange balance."""
    s = spec.settling_spec()
    values = template_values(s)
    values.update({"u_x": spec.flow_velocity, "interpolation": "false", "force_models": "(drag)",
                   "sides_u_type": "slip", "bottom_u_type": "slip", "top_u_type": "slip"})
    cfd = prepare_box_case("settling", values, run_dir, s.np)
    run_foam("couplingFoam", cfd)
    diag = read_diagnostics(cfd / "postProcessing/coupling/couplingDiagnostics.dat")
    last = diag.iloc[-1]
    # nan when the void fraction is not computed (a drag law without a voidage factor): reported as nan
    volume_error = np.max(np.abs(diag["particleVolumeInCells"] - diag["particleVolume"]) / diag["particleVolume"])
    return {"alpha": float(last["alphaAtParticles"]), "drag_x": float(last["dragX"]),
            "volume_error": float(volume_error), "balance": float(diag["balanceRelErr"].abs().max()),
            "located": int(last["nLocated"]), "cells": int(np.prod(s.cells))}


def with_cell(spec: FixedParticleSpec, wall_normal_cell: float, **changes: object) -> FixedParticleSpec:
    return dataclasses.replace(spec, wall_normal_cell=wall_normal_cell, **changes)
