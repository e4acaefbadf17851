"""Validation of turbulentDispersion in frozen homogeneous turbulence (docs/validation.md, "Turbulent dispersion").

A box of liquid with uniform k and omega and no mean flow (foam-templates/coupledBox + dispersionBox, frozenFlow);
tracer-like particles (relaxation time << eddy lifetime) on a lattice at its centre, no contacts between them.
Each component of a particle's velocity follows the eddies' fluctuations: a normal value of variance
sigma^2 = 2k/3 held for the eddy lifetime t_e = C_mu^(3/4) k / (epsilon sqrt(2/3)), then a new one. By Taylor's
theorem (1921) the mean square displacement grows as 2 D t once t >> t_e, with D the integral of the velocity's
autocorrelation. For holds of fixed length T the autocorrelation is the triangle sigma^2 (1 - |s|/T), so
D = sigma^2 T / 2; the coupling steps dt quantise the holds (the time left of an eddy carries to the next: holds of
m dt and (m + 1) dt, a share f = t_e/dt - m of the longer ones, mean t_e), and a renewal process of independent
holds T_j has D = sigma^2 <T^2> / (2 <T>) = sigma^2 dt^2 ((1 - f) m^2 + f (m + 1)^2) / (2 t_e). A particle's lag
behind the liquid (tau_p) does not change the long-time D: its displacement differs from the liquid's by a bounded
amount.

The Langevin walk (walk langevin) draws each component as an Ornstein-Uhlenbeck process of time scale
T = nu_t / (Sc_t sigma^2) (here nu_t = k / omega of kOmegaSST without mean shear, so T = 1.5 / omega), sampled
every coupling interval dt (w_{j+1} = a w_j + sqrt(1 - a^2) z, a = exp(-dt/T)) and held over it scaled by
sqrt(c), c = tanh(x/2) / (x/2) with x = dt / T. The held values correlate as a^|j| with variance c sigma^2, so
the displacement over n intervals has the variance n dt^2 c sigma^2 (1 + a) / (1 - a) for large n, and
D = c sigma^2 dt (1 + a) / (2 (1 - a)) = sigma^2 T: Taylor's value of an exponential autocorrelation, at any dt.

Heavy particles drifting through the eddies (the crossing of trajectories): gravity gives them a terminal velocity
v_t = r sigma through the same box, their relaxation time still << T. Csanady (1963, J. Atmos. Sci. 20, 201) has
their long-time dispersion coefficient fall to D_0 / sqrt(1 + beta^2 r^2) along the drift and to
D_0 / sqrt(1 + 4 beta^2 r^2) across it (the continuity effect: the transverse autocorrelation of the liquid
velocity has a negative loop), beta = 1 here. The Langevin walk with `crossing directional` relaxes along the
slip it sees with T / sqrt(1 + r^2) and across it with T / sqrt(1 + 4 r^2), r = |u_r| / sigma: Csanady's ratios by
its definition; with `crossing magnitude` (its default) every component relaxes with the first: Csanady's along,
1 / sqrt(1 + r^2) across. The discrete walk's crossing time -tau_p ln(1 - L_e / (tau_p |u_r|)) exists only for
L_e < tau_p |u_r|: these particles never cross an eddy and keep D_0. All are measured against Csanady's (a finding,
not an acceptance).
"""

from __future__ import annotations

import csv
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Sequence

import numpy as np

from ..files import atomic_path, atomic_write_json
from ..steps.foamrun import run_foam
from .coupled_box import CROSSINGS, prepare_box_case, require_choice

C_MU = 0.09


@dataclass(frozen=True)
class TaylorSpec:
    k: float = 1e-4                 # turbulence energy (m2/s2): sigma = sqrt(2k/3) = 8.2 mm/s
    eddy_lifetime: float = 0.02     # t_e (s): sets epsilon
    d: float = 0.2e-3               # tracer diameter (m)
    rho_p: float = 1000.0           # neutrally buoyant
    rho_f: float = 1000.0
    mu: float = 0.02                # tau_p = rho d^2 / (18 mu) = 0.11 ms << t_e
    g: float = 0.0
    fluctuation: str = "isotropic"
    walk: str = "eddyInteraction"    # or langevin
    crossing: str = "magnitude"      # the Langevin walk's crossing of trajectories: magnitude | directional
    schmidt: float = 1.0             # Sc_t of the Langevin walk (its default)
    seed: int = 1
    n_side: int = 12                # particles on an n^3 lattice
    spacing: float = 0.5e-3
    end_time: float = 2.0           # 100 eddy lifetimes
    cfd_dt: float = 1e-3            # the coupling interval (t_e / 20)
    dem_dt: float = 5e-5
    dump_every: int = 200           # DEM steps between position dumps (10 ms)
    box: float = 0.04
    cells: int = 4
    drop: float = 0.0                # the box's extra depth below (m): what drifting particles fall in the run
    youngs_modulus: float = 1e4     # contacts are excluded: only the Rayleigh check sees it
    poisson_ratio: float = 0.3
    np: int = 1

    def __post_init__(self) -> None:
        for name in ("k", "eddy_lifetime", "d", "rho_p", "rho_f", "mu", "end_time", "cfd_dt", "dem_dt"):
            if not getattr(self, name) > 0:
                raise ValueError(f"dispersion validation: {name} = {getattr(self, name)} must be > 0")
        if self.fluctuation not in ("isotropic", "anisotropic"):
            raise ValueError(f"dispersion validation: fluctuation = {self.fluctuation!r}; allowed: isotropic, "
                             "anisotropic")
        if self.walk not in ("eddyInteraction", "langevin"):
            raise ValueError(f"dispersion validation: walk = {self.walk!r}; allowed: eddyInteraction, langevin")
        require_choice("dispersion validation", "crossing", self.crossing, CROSSINGS)
        steps = self.cfd_dt / self.dem_dt
        if abs(steps - round(steps)) > 1e-9:
            raise ValueError(f"dispersion validation: cfd_dt / dem_dt = {steps} must be an integer")

    @property
    def epsilon(self) -> float:
        """epsilon of the lifetime: t_e = C_mu^(3/4) k / (epsilon sqrt(2/3))."""
        return C_MU**0.75 * self.k / (self.eddy_lifetime * math.sqrt(2.0 / 3.0))

    @property
    def omega(self) -> float:
        return self.epsilon / (C_MU * self.k)

    @property
    def sigma(self) -> float:
        return math.sqrt(2.0 * self.k / 3.0)

    @property
    def relaxation_time(self) -> float:
        return self.rho_p * self.d**2 / (18.0 * self.mu)


def langevin_time_scale(s: TaylorSpec) -> float:
    """T = nu_t / (Sc_t sigma^2) with kOmegaSST's nu_t = k / omega (no mean shear): 1.5 / (Sc_t omega)."""
    return (s.k / s.omega) / (s.schmidt * s.sigma**2)


def taylor_diffusivity(s: TaylorSpec) -> float:
    """The model's own long-time dispersion coefficient per component (module docstring)."""
    if s.walk == "langevin":
        T = langevin_time_scale(s)
        x = s.cfd_dt / T
        a = math.exp(-x)
        c = math.tanh(x / 2) / (x / 2)
        return c * s.sigma**2 * s.cfd_dt * (1 + a) / (2 * (1 - a))
    ratio = s.eddy_lifetime / s.cfd_dt
    m = math.floor(ratio + 1e-12)
    f = ratio - m
    return s.sigma**2 * s.cfd_dt**2 * ((1 - f) * m**2 + f * (m + 1) ** 2) / (2.0 * s.eddy_lifetime)


def settling_velocity(s: TaylorSpec) -> float:
    """The terminal velocity (m/s) of the spec's particle under gravity g and buoyancy with the box's drag law
    (Schiller & Naumann): (rho_p - rho_f) g = 18 mu v (1 + 0.15 Re^0.687) / d^2."""
    from scipy.optimize import brentq

    weight = (s.rho_p - s.rho_f) * s.g * s.d**2 / (18 * s.mu)
    if weight <= 0:
        return 0.0
    return float(brentq(lambda v: v * (1 + 0.15 * (s.rho_f * v * s.d / s.mu) ** 0.687) - weight, 0.0, weight))


def gravity_for_drift(s: TaylorSpec, ratio: float) -> float:
    """The gravity (m/s2) that settles the spec's particle at v_t = ratio sigma (its inverse of settling_velocity)."""
    v = ratio * s.sigma
    return 18 * s.mu * v * (1 + 0.15 * (s.rho_f * v * s.d / s.mu) ** 0.687) / ((s.rho_p - s.rho_f) * s.d**2)


def csanady_ratios(ratio: float, beta: float = 1.0) -> tuple[float, float]:
    """Csanady's (1963) long-time dispersion of a particle drifting at v_t = ratio sigma over the tracers' D_0:
    (along the drift, across it) = (1 / sqrt(1 + beta^2 r^2), 1 / sqrt(1 + 4 beta^2 r^2))."""
    return 1 / math.sqrt(1 + (beta * ratio) ** 2), 1 / math.sqrt(1 + 4 * (beta * ratio) ** 2)


def template_values(s: TaylorSpec) -> dict[str, object]:
    h = s.box / 2
    side = (s.n_side - 1) * s.spacing
    c0 = -side / 2 - 0.25 * s.spacing
    nz = s.cells * max(1, math.ceil((s.box + s.drop) / s.box))
    return {
        "xmin": -h, "xmax": h, "ymin": -h, "ymax": h, "zmin": -h - s.drop, "zmax": h, "nx": s.cells, "ny": s.cells,
        "nz": nz, "bottom_type": "wall", "top_type": "wall", "bottom_u_type": "noSlip", "top_u_type": "noSlip",
        "sides_u_type": "noSlip", "top_p_type": "zeroGradient", "u_inlet": 0.0, "u_x": 0.0,
        "end_time": s.end_time, "cfd_dt": s.cfd_dt, "write_every": max(1, round(s.end_time / s.cfd_dt)),
        "np": s.np, "nu": s.mu / s.rho_f, "coupling_mode": "frozenFlow", "void_fraction_model": "centre",
        "alpha_min": 0.2, "vf_deposit": "divided", "vf_bandwidth": 3 * s.d, "ddt_alpha": "particleFlux",
        "drag_model": "SchillerNaumann", "interpolation": "true",
        "force_models": "(drag Archimedes turbulentDispersion)", "added_mass": 0.0, "dem_density": s.rho_p,
        "dispersion_fluctuation": s.fluctuation, "dispersion_walk": s.walk,
        "dispersion_crossing": s.crossing, "dispersion_seed": s.seed,
        "rho_fluid": s.rho_f, "gz": -s.g, "youngs_modulus": s.youngs_modulus, "poisson_ratio": s.poisson_ratio,
        "rho_particle": s.rho_p, "d_min": s.d, "k": s.k, "omega": s.omega,
        # DEM
        "skin": s.d, "dem_dt": s.dem_dt, "g": s.g, "d": s.d, "spacing": s.spacing,
        "v0": -settling_velocity(s) if s.g > 0 else 0.0,
        "sx0": c0, "sx1": c0 + s.n_side * s.spacing, "sy0": c0, "sy1": c0 + s.n_side * s.spacing,
        "sz0": c0, "sz1": c0 + s.n_side * s.spacing, "dump_every": s.dump_every,
    }


def read_positions(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(steps, positions[frame, particle, xyz]) of a LIGGGHTS custom dump sorted by id (id x y z ...)."""
    steps, frames = [], []
    lines = path.read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            steps.append(int(lines[i + 1]))
            n = int(lines[i + 3])
            rows = np.array([line.split() for line in lines[i + 9:i + 9 + n]], dtype=float)
            frames.append(rows[np.argsort(rows[:, 0]), 1:4])
            i += 9 + n
        else:
            i += 1
    counts = {len(f) for f in frames}
    if len(counts) != 1:
        raise ValueError(f"{path}: the particle count changed between frames ({sorted(counts)}): a particle left")
    return np.array(steps), np.stack(frames)


def diffusivity(t: np.ndarray, x: np.ndarray, t_from: float) -> np.ndarray:
    """Per component, D from a least-squares line through the variance of the displacement for t >= t_from:
    <(x - x0 - <x - x0>)^2> = 2 D t + c (about the particles' mean displacement: a drift is not a spread)."""
    dx = x - x[0]
    msd = ((dx - dx.mean(axis=1, keepdims=True)) ** 2).mean(axis=1)   # frames x 3
    use = t >= t_from
    A = np.vstack([t[use], np.ones(use.sum())]).T
    slope = np.linalg.lstsq(A, msd[use], rcond=None)[0][0]
    return slope / 2.0


def run_box(s: TaylorSpec, run_dir: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Run the spec's box with couplingFoam: (times, positions[frame, particle, xyz], the long-time D per
    component, the time from which D is fitted: 10 of the walk's time scales)."""
    cfd = prepare_box_case("dispersion", template_values(s), run_dir, s.np, overlays=("dispersionBox",))
    run_foam("couplingFoam", cfd, np=s.np)
    steps, x = read_positions(run_dir / "DEM" / "post" / "positions.dump")
    t = steps * s.dem_dt
    lag = 10 * (langevin_time_scale(s) if s.walk == "langevin" else s.eddy_lifetime)
    return t, x, diffusivity(t, x, lag), lag


def run_taylor(s: TaylorSpec, run_dir: str | Path) -> dict[str, object]:
    """Run the box and compare its long-time D with the model's own (taylor_diffusivity)."""
    run_dir = Path(run_dir)
    _, x, D, _ = run_box(s, run_dir)
    ref = taylor_diffusivity(s)
    return {"D": D.tolist(), "D_mean": float(D.mean()), "reference": ref,
            "rel_error": float(D.mean() / ref - 1), "rel_error_components": (D / ref - 1).tolist(),
            "particles": int(x.shape[1]), "spec": asdict(s), "run_dir": str(run_dir)}


#: the heavy particles' density (kg/m3) in the crossing-trajectory runs: tau_p = 0.28 ms, 1/50 of the walk's T
HEAVY_DENSITY = 2500.0


def heavy_spec(s: TaylorSpec, ratio: float) -> TaylorSpec:
    """The spec's box with heavy particles settling at v_t = ratio sigma (gravity chosen for it), the box deep
    enough below for the run's fall (1.2 v_t end_time), and a coupling interval within half the shortest time
    scale the walk gives a particle slipping at twice the drift (T / sqrt(1 + 4 (2 r)^2), the directional
    crossing's across one; a multiple of the DEM step): the eddies' slip spreads it around v_t."""
    heavy = replace(s, rho_p=HEAVY_DENSITY)
    heavy = replace(heavy, g=gravity_for_drift(heavy, ratio))
    shortest = langevin_time_scale(heavy) / math.sqrt(1 + 4 * (2 * ratio) ** 2)
    steps = max(1, min(round(s.cfd_dt / s.dem_dt), math.floor(0.5 * shortest / s.dem_dt)))
    return replace(heavy, drop=1.2 * settling_velocity(heavy) * s.end_time, cfd_dt=steps * s.dem_dt)


def run_csanady(s: TaylorSpec, ratio: float, run_dir: str | Path) -> dict[str, object]:
    """Heavy particles drifting at v_t = ratio sigma through the box (heavy_spec): their long-time D along and
    across the drift over the tracers' D_0 (taylor_diffusivity), beside Csanady's ratios at the measured drift
    and the walk's own expectation (langevin: Csanady's, by the time scales it relaxes with; eddyInteraction: 1)."""
    run_dir = Path(run_dir)
    h = heavy_spec(s, ratio)
    t, x, D, lag = run_box(h, run_dir)
    use = t >= lag
    drift = -float(np.polyfit(t[use], (x[use, :, 2] - x[0, :, 2]).mean(axis=1), 1)[0])
    measured_ratio = drift / h.sigma
    d0 = taylor_diffusivity(h)
    along, across = float(D[2] / d0), float(D[:2].mean() / d0)
    ref_along, ref_across = csanady_ratios(measured_ratio)
    langevin = h.walk == "langevin"
    own_along = ref_along if langevin else 1.0
    own_across = ref_across if langevin and h.crossing == "directional" else own_along
    return {"walk": h.walk, "crossing": h.crossing if langevin else "", "drift_ratio": measured_ratio,
            "settling_velocity": drift,
            "settling_velocity_expected": settling_velocity(h), "gravity": h.g, "D": D.tolist(), "D_0": d0,
            "along": along, "across": across, "csanady_along": ref_along, "csanady_across": ref_across,
            "own_along": own_along, "own_across": own_across, "particles": int(x.shape[1]), "relaxation_time": h.relaxation_time,
            "spec": asdict(h), "run_dir": str(run_dir)}


def write_taylor_csv(results: dict[str, dict[str, object]], path: Path,
                     heavy: Sequence[dict[str, object]] = ()) -> None:
    """taylor.csv: quantity, model (this run), reference (the model's own D for the tracers; Csanady's ratio for
    the drifting heavy particles), rel_error."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path, suffix=".csv") as tmp, open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "model", "reference", "rel_error"])
        for name, r in results.items():
            for axis, D in zip("xyz", r["D"]):
                w.writerow([f"{name}: D_{axis} (m2/s)", f"{D:.6g}", f"{r['reference']:.6g}",
                            f"{D / r['reference'] - 1:.4f}"])
            w.writerow([f"{name}: D mean of the components (m2/s)", f"{r['D_mean']:.6g}", f"{r['reference']:.6g}",
                        f"{r['rel_error']:.4f}"])
        for c in heavy:
            walk = f"{c['walk']} ({c['crossing']} crossing)" if c["crossing"] else c["walk"]
            name = f"heavy, drift v_t/sigma = {c['drift_ratio']:.2f}, {walk}"
            for side in ("along", "across"):
                ref = float(c[f"csanady_{side}"])       # type: ignore[arg-type]
                val = float(c[side])                     # type: ignore[arg-type]
                w.writerow([f"{name}: D {side} the drift / D_0 against Csanady (1963)", f"{val:.4f}",
                            f"{ref:.4f}", f"{val / ref - 1:.4f}"])


#: the acceptance of the homogeneous-turbulence check: the mean of the three components' D within this of the
#: model's own Taylor value (issue 28; the statistical error of the full run is ~1.3 %)
TAYLOR_TOLERANCE = 0.05


#: the walks the check runs, each with the fluctuation it is chosen with by default (the box has no walls near
#: the tracers, so the anisotropic share is 1 there and the isotropic fluctuation stands for both)
TAYLOR_WALKS = ("eddyInteraction", "langevin")


#: the drift ratios v_t / sigma of the crossing-trajectory runs, and their simulated time (s: 150 of the walk's T,
#: the fall 1.2 v_t t within a box 2.5 - 4 times the tracers' depth)
CSANADY_DRIFTS = (1.0, 3.0)
#: the walks of the crossing-trajectory runs: the discrete one and the Langevin walk's two crossings
CSANADY_WALKS = (("eddyInteraction", "magnitude"), ("langevin", "magnitude"), ("langevin", "directional"))
CSANADY_END_TIME = 2.0


def write_taylor_validation(out: Path, spec: TaylorSpec, drifts: Sequence[float] = CSANADY_DRIFTS
                            ) -> dict[str, object]:
    """Run the homogeneous-turbulence check for each walk into out/runs/taylor-<walk> and the drifting heavy
    particles into out/runs/csanady-<walk>-<r>, and write out/taylor.csv and out/taylor.json (each written whole,
    after the runs); returns {walk: result, "csanady": [...], "passed": all tracer checks passed}."""
    out = Path(out)
    results: dict[str, dict[str, object]] = {}
    for walk in TAYLOR_WALKS:
        r = run_taylor(replace(spec, walk=walk), out / "runs" / f"taylor-{walk}")
        r["tolerance"] = TAYLOR_TOLERANCE
        r["passed"] = bool(abs(r["rel_error"]) <= TAYLOR_TOLERANCE)
        results[walk] = r
    heavy = [run_csanady(replace(spec, walk=walk, crossing=crossing,
                                 end_time=min(spec.end_time, CSANADY_END_TIME)), ratio,
                         out / "runs" / f"csanady-{walk}{'-' + crossing if walk == 'langevin' else ''}-{ratio:g}")
             for walk, crossing in CSANADY_WALKS for ratio in drifts]
    write_taylor_csv({f"tracers, {spec.fluctuation}, {w}": r for w, r in results.items()}, out / "taylor.csv",
                     heavy)
    summary: dict[str, object] = {**results, "csanady": heavy,
                                  "passed": all(r["passed"] for r in results.values())}
    atomic_write_json(out / "taylor.json", summary)
    return summary
