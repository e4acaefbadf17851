"""Read the steady-flow function-object output and compare it with fully developed pipe-flow theory."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from foamlib import FoamFieldFile

from ..config.caseconfig import Case, Fluid, pipe_reynolds
from .foamrun import run_foam, time_dirs


def read_last_value(dat_file: Path) -> float:
    """Last value of a surfaceFieldValue.dat file (columns: time, value)."""
    rows = [ln.split() for ln in dat_file.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    if not rows:
        raise ValueError(f"{dat_file}: no data rows")
    return float(rows[-1][-1])


def read_cell_pressure(cfd: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cell centres' z and r and kinematic p at the latest time (``postProcess -func writeCellCentres``)."""
    times = [p for p in time_dirs(cfd) if float(p.name) > 0]
    if not times:
        raise FileNotFoundError(f"{cfd}: no solution time directory")
    latest = times[-1]
    if not (latest / "C").exists():
        run_foam("postProcess", cfd, ["-func", "writeCellCentres", "-time", latest.name],
                 log_name="postProcess.writeCellCentres")
    c = np.asarray(FoamFieldFile(latest / "C").internal_field, dtype=float)
    p = np.asarray(FoamFieldFile(latest / "p").internal_field, dtype=float)
    return c[:, 2], np.hypot(c[:, 0], c[:, 1]), p


def fit_gradient(z: np.ndarray, p: np.ndarray, z0: float, z1: float) -> float:
    """Least-squares slope dp/dz over z0 <= z <= z1."""
    sel = (z >= z0) & (z <= z1)
    if sel.sum() < 3:
        raise ValueError(f"fewer than 3 samples between z = {z0} and {z1}")
    return float(np.polyfit(z[sel], p[sel], 1)[0])


def developed_gradient(fluid: Fluid, D: float, U: float) -> float:
    """dp/dz (Pa/m, negative) of fully developed laminar pipe flow at bulk velocity U.

    Newtonian: Hagen-Poiseuille, -32 mu U / D^2. Power law: -4 tau_w / D with
    tau_w = K ((3n+1)/(4n) 8U/D)^n. Turbulent: Blasius, -f rho U^2 / (2D), f = 0.316 Re^-1/4 (indicative).
    """
    if fluid.turbulence != "laminar":
        assert fluid.mu is not None
        re = fluid.rho * U * D / fluid.mu
        return -0.316 * re ** -0.25 * fluid.rho * U * U / (2 * D)
    if fluid.model == "powerLaw":
        assert fluid.K is not None and fluid.n is not None
        tau_w = fluid.K * ((3 * fluid.n + 1) / (4 * fluid.n) * 8 * U / D) ** fluid.n
        return -4 * tau_w / D
    assert fluid.mu is not None
    return -32 * fluid.mu * U / D**2


def flow_summary(case: Case, cfd: Path) -> dict:
    """Fluxes, pressure drop and far up/downstream pressure gradients against theory."""
    g, rho = case.geometry, case.fluid.rho
    q_in = read_last_value(next((cfd / "postProcessing/inletFlux").glob("*/surfaceFieldValue.dat")))
    q_out = read_last_value(next((cfd / "postProcessing/outletFlux").glob("*/surfaceFieldValue.dat")))
    p_in = read_last_value(next((cfd / "postProcessing/inletPressure").glob("*/surfaceFieldValue.dat")))
    z, r, p = read_cell_pressure(cfd)
    core = r < 0.5 * g.D2 / 2           # developed flow: p is uniform over the section; use the core cells
    z, p = z[core], p[core]
    U1 = case.flow.inlet_velocity
    U2 = U1 * (g.D1 / g.D2) ** 2
    # far from inlet, step and outlet: the middle half upstream, 60-90 % of the downstream pipe
    up = fit_gradient(z, p, 0.25 * g.L1, 0.75 * g.L1) * rho
    down = fit_gradient(z, p, g.L1 + 0.6 * g.L2, g.L1 + 0.9 * g.L2) * rho
    up_th = developed_gradient(case.fluid, g.D1, U1)
    down_th = developed_gradient(case.fluid, g.D2, U2)
    return {
        "inlet_flux_m3s": -q_in,
        "outlet_flux_m3s": q_out,
        "flux_imbalance": (q_out + q_in) / -q_in,
        "pressure_drop_Pa": p_in * rho,
        "dpdz_upstream_Pa_m": up,
        "dpdz_upstream_theory_Pa_m": up_th,
        "dpdz_upstream_error": up / up_th - 1.0,
        "dpdz_downstream_Pa_m": down,
        "dpdz_downstream_theory_Pa_m": down_th,
        "dpdz_downstream_error": down / down_th - 1.0,
        "downstream_x_plus": (0.6 * g.L2) / (g.D2 * max(pipe_reynolds(case.fluid, g.D2, U2), 1e-30)),
        "reynolds_upstream": pipe_reynolds(case.fluid, g.D1, U1),
        "reynolds_downstream": pipe_reynolds(case.fluid, g.D2, U2),
    }


def is_developed(x_plus: float) -> bool:
    """Laminar entrance length ~0.05 Re D: x/(D Re) above that is fully developed."""
    return math.isfinite(x_plus) and x_plus >= 0.05
