"""Validation of turbulentDispersion against turbulent deposition in a vertical pipe (docs/validation.md,
"Turbulent deposition").

The toolkit's own fully developed RANS pipe flow (foam-templates/pipeFlow: a periodic slice, one cell long, an
O-grid graded to y+ < 1, kOmegaSST integrated to the wall, driven at the bulk velocity by meanVelocityForce);
its friction velocity from the force balance of the driving pressure gradient G, u*^2 = G R / 2. Frozen in
couplingFoam, it carries particles of one size per run, spread uniformly over the pipe's cross-section with the
liquid's velocity at their radius, no contacts between them; a particle deposits at its first contact with the
wall (the measurements' droplets stick), which the impact recorder logs. Over the second half of the run the
particles still airborne deposit at a constant rate lambda (the first half lets the near-wall concentration
develop from the uniform start); the deposition velocity is the flux over the bulk concentration,
V_d = lambda V / A = lambda D / 4, and V+ = V_d / u* against tau+ = tau_p u*^2 / nu.

Every numerical choice follows a scale of the particle or the flow: the coupling interval tau_p / 4 (the model's
own limit is tau_p / 3 where eddies are shorter than it), at most one wall time unit nu / u*^2 (the buffer
layer's eddies live several of them); the DEM step such that a particle moving at twice u* towards the wall
crosses at most half its diameter per step (its first contact cannot be stepped over); the contact stiffness
such that that step is 15 % of the Rayleigh time (the contact itself does not count).
"""

from __future__ import annotations

import csv
import math
import re
import shutil
import warnings
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Sequence

import numpy as np

from ..casegen.render import FOAM_TEMPLATES, LIGGGHTS_TEMPLATES, render_tree
from ..casegen.wall_stl import triangle_normals_areas
from ..config.demconfig import MAX_RAYLEIGH_FRACTION
from ..files import atomic_path, atomic_write_json
from ..steps.foamrun import run_foam
from .coupled_box import BOX_PATCHES, CROSSINGS, NO_DISPERSION, WALK_OF, require_choice

FLUCTUATIONS = ("anisotropic", "isotropic")
#: the share of the Rayleigh time the DEM step is given (the coupling's check allows MAX_RAYLEIGH_FRACTION)
RAYLEIGH_SHARE = 0.15
POISSON = 0.3
FLOW_FIELDS = ("U", "p", "k", "omega", "nut")


@dataclass(frozen=True)
class PipeSpec:
    """The pipe and its liquid: Liu & Agarwal's (1974) tube and air, at Re = 10,000."""
    reynolds: float = 10_000.0
    diameter: float = 12.7e-3        # m
    nu: float = 1.5e-5               # m2/s (air)
    rho_f: float = 1.2               # kg/m3
    length: float = 2e-3             # m, the periodic slice (the flow depends on r only)
    first_cell_plus: float = 1.0     # the wall cell's height in wall units (its centre at y+ = 0.5)
    n_core: int = 24                 # cells along each side of the core square (4 n_core around the wall)
    n_radial: int = 40               # cells from the core square to the wall
    core_half_side: float = 0.4      # of R
    max_iterations: int = 5000
    residual: float = 1e-10          # of k and omega (their converged residuals are ~1e-12)

    def __post_init__(self) -> None:
        for name in ("reynolds", "diameter", "nu", "rho_f", "length", "first_cell_plus"):
            if not getattr(self, name) > 0:
                raise ValueError(f"deposition validation: pipe {name} = {getattr(self, name)} must be > 0")
        if not 0.1 <= self.core_half_side <= 0.6:
            raise ValueError(f"deposition validation: core_half_side = {self.core_half_side}; allowed: 0.1 - 0.6")

    @property
    def radius(self) -> float:
        return self.diameter / 2

    @property
    def bulk_velocity(self) -> float:
        return self.reynolds * self.nu / self.diameter

    @property
    def blasius_friction_velocity(self) -> float:
        """u* of Blasius' friction factor f = 0.316 Re^-1/4 (the mesh's first estimate; the flow gives the value)."""
        return self.bulk_velocity * math.sqrt(0.316 * self.reynolds**-0.25 / 8)


@dataclass(frozen=True)
class DepositionSpec:
    pipe: PipeSpec = field(default_factory=PipeSpec)
    rho_p: float = 920.0             # kg/m3 (olive oil: Liu & Agarwal's droplets)
    tau_plus: tuple[float, ...] = (0.3, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0)
    fluctuations: tuple[str, ...] = FLUCTUATIONS
    particles: int = 4000            # per size
    duration_plus: float = 1500.0    # run length in wall time units (at least 20 tau+)
    g: float = 9.81
    seed: int = 1
    np: int = 1
    well_mixed: bool = True          # also run the well-mixed check (tracers, anisotropic)
    crossing: str = "magnitude"      # the Langevin walk's crossing of trajectories (CROSSINGS)

    def __post_init__(self) -> None:
        if not self.tau_plus or min(self.tau_plus) <= 0:
            raise ValueError(f"deposition validation: tau_plus = {self.tau_plus}; allowed: values > 0")
        bad = [f for f in self.fluctuations if f not in FLUCTUATIONS]
        if bad or not self.fluctuations:
            raise ValueError(f"deposition validation: fluctuations = {self.fluctuations}; allowed: "
                             f"{', '.join(FLUCTUATIONS)}")
        if self.particles < 10:
            raise ValueError(f"deposition validation: particles = {self.particles}; allowed: >= 10")
        require_choice("deposition validation", "crossing", self.crossing, CROSSINGS)
        if not self.duration_plus >= 10:
            raise ValueError(f"deposition validation: duration_plus = {self.duration_plus}; allowed: >= 10")


# --------------------------------------------------------------------------------------- the pipe flow
def geometric_ratio(length: float, first: float, n: int) -> float:
    """The ratio r of n cells in geometric progression from ``first`` that fill ``length``."""
    if first * n >= length:
        return 1.0
    lo, hi = 1.0 + 1e-12, 2.0
    while first * (hi**n - 1) / (hi - 1) < length:
        hi *= 2
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if first * (mid**n - 1) / (mid - 1) < length:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def pipe_values(p: PipeSpec, np_: int = 1) -> dict[str, object]:
    R = p.radius
    s = p.core_half_side * R
    first = p.first_cell_plus * p.nu / p.blasius_friction_velocity
    r = geometric_ratio(R - s, first, p.n_radial)       # the blocks' mid-edges: their wall cells are the largest
    ub = p.bulk_velocity
    k0 = 1.5 * (0.05 * ub) ** 2
    return {"s": s, "c": R / math.sqrt(2), "r": R, "lz": p.length, "n_core": p.n_core, "n_radial": p.n_radial,
            "grading": r ** (p.n_radial - 1), "u_bulk": ub, "nu": p.nu, "k_init": k0,
            "omega_init": math.sqrt(k0) / (0.09**0.25 * 0.07 * p.diameter), "max_iterations": p.max_iterations,
            "residual": p.residual, "np": np_}


def _latest(case: Path) -> Path:
    times = [d for d in case.iterdir() if d.is_dir() and _is_number(d.name) and float(d.name) > 0]
    if not times:
        raise RuntimeError(f"{case}: no solution time written")
    return max(times, key=lambda d: float(d.name))


def _is_number(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


def _gradient_history(log: Path) -> np.ndarray:
    """meanVelocityForce's pressure gradient (m/s2) at each of its corrections, from the solver's log."""
    values = [float(line.rsplit("=", 1)[1]) for line in log.read_text().splitlines()
              if line.startswith("Pressure gradient source:")]
    return np.array(values)


def _wall_y_plus(dat: Path) -> tuple[float, float, float]:
    """(min, max, average) y+ of the wall cells' centres from OpenFOAM's yPlus function object."""
    for line in dat.read_text().splitlines():
        parts = line.split()
        if not line.startswith("#") and len(parts) == 5 and parts[1] == "wall":
            return float(parts[2]), float(parts[3]), float(parts[4])
    raise RuntimeError(f"{dat}: no y+ of the patch wall")


def solve_pipe_flow(p: PipeSpec, flow: Path, np_: int = 1) -> dict[str, float]:
    """Mesh and solve the periodic pipe in ``flow``; returns u*, the friction factor against Blasius, the wall
    cell's y+ and the liquid's axial velocity profile (r, U) at the cell centres."""
    from foamlib import FoamFieldFile

    if flow.exists():
        shutil.rmtree(flow)
    render_tree([FOAM_TEMPLATES / "pipeFlow"], flow, pipe_values(p, np_))
    run_foam("blockMesh", flow)
    run_foam("simpleFoam", flow)
    solution = _latest(flow)
    if int(float(solution.name)) >= p.max_iterations:
        raise RuntimeError(f"{flow}: simpleFoam did not converge to {p.residual} in {p.max_iterations} "
                           f"iterations (see {flow / 'log.simpleFoam'})")
    # the gradient of the last iteration (momentumSourceProperties is written only at regular write times, not
    # at the write of a converged stop)
    history = _gradient_history(flow / "log.simpleFoam")
    gradient = float(history[-1]) if len(history) else math.nan
    last = history[-200:]
    if len(last) < 200 or (last.max() - last.min()) > 1e-6 * abs(gradient):
        raise RuntimeError(f"{flow}: the driving pressure gradient has not settled over the last 200 iterations "
                           f"({last.min():.9g} - {last.max():.9g} m/s2; see {flow / 'log.simpleFoam'})")
    run_foam("postProcess", flow, ["-func", "writeCellCentres", "-time", solution.name])
    run_foam("simpleFoam", flow, ["-postProcess", "-func", "yPlus", "-time", solution.name], log_name="yPlus")
    y_plus = _wall_y_plus(flow / "postProcessing" / "yPlus" / solution.name / "yPlus.dat")
    u_star = math.sqrt(gradient * p.radius / 2)
    C = np.asarray(FoamFieldFile(solution / "C").internal_field, dtype=float)
    U = np.asarray(FoamFieldFile(solution / "U").internal_field, dtype=float)
    r = np.hypot(C[:, 0], C[:, 1])
    f = 8 * (u_star / p.bulk_velocity) ** 2
    return {"u_star": u_star, "gradient": gradient, "friction_factor": f,
            "friction_factor_blasius": 0.316 * p.reynolds**-0.25, "wall_cell_y_plus": y_plus[1],
            "wall_cell_y_plus_mean": y_plus[2],
            "R_plus": p.radius * u_star / p.nu, "iterations": int(float(solution.name)),
            "solution": str(solution), "profile_r": r.tolist(), "profile_u": U[:, 2].tolist()}


# --------------------------------------------------------------------------------------- one particle size
@dataclass(frozen=True)
class SizeRun:
    """The numbers of one particle size, each from its scale (module docstring)."""
    tau_plus: float
    tau_p: float
    d: float
    cfd_dt: float
    dem_dt: float
    end_time: float
    youngs_modulus: float
    skin: float


def size_run(spec: DepositionSpec, tau_plus: float, u_star: float, cfd_dt_plus: float | None = None) -> SizeRun:
    """The numbers of one size; ``cfd_dt_plus`` sets the coupling interval in wall time units (the well-mixed
    check's tracers: the Langevin walk's time scale, >= 5 wall units, not the particle's, sets it)."""
    p = spec.pipe
    t_wall = p.nu / u_star**2
    tau_p = tau_plus * t_wall
    d = math.sqrt(18 * p.rho_f * p.nu * tau_p / spec.rho_p)
    cfd_dt = cfd_dt_plus * t_wall if cfd_dt_plus else min(tau_p / 4, t_wall)
    substeps = max(1, math.ceil(cfd_dt / (0.5 * d / (2 * u_star))))
    dem_dt = cfd_dt / substeps
    # the Rayleigh time that makes dem_dt its RAYLEIGH_SHARE: G = rho (pi R / (t_R (0.1631 nu + 0.8766)))^2
    t_r = dem_dt / RAYLEIGH_SHARE
    G = spec.rho_p * (math.pi * 0.5 * d / (t_r * (0.1631 * POISSON + 0.8766))) ** 2
    steps = math.ceil(max(spec.duration_plus, 20 * tau_plus) * t_wall / cfd_dt)
    # the neighbour skin: 30 wall units (the axial drift rebuilds the lists every few tens of steps, and only
    # particles within it of the wall are paired with its triangles)
    skin = max(2 * d, 30 * t_wall * u_star)
    return SizeRun(tau_plus, tau_p, d, cfd_dt, dem_dt, steps * cfd_dt, 2 * (1 + POISSON) * G, skin)


def release(spec: DepositionSpec, run: SizeRun, profile_r: np.ndarray, profile_u: np.ndarray,
            seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Positions uniform over the cross-section (centres at least a diameter from the wall) and the periodic
    length, each with the liquid's axial velocity at its radius."""
    p = spec.pipe
    rng = np.random.default_rng(seed)
    r_max = p.radius - run.d
    r = r_max * np.sqrt(rng.random(spec.particles))
    phi = 2 * math.pi * rng.random(spec.particles)
    z = p.length * rng.random(spec.particles)
    order = np.argsort(profile_r)
    rr = np.concatenate([profile_r[order], [p.radius]])
    uu = np.concatenate([profile_u[order], [0.0]])
    x = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
    v = np.zeros_like(x)
    v[:, 2] = np.interp(r, rr, uu)
    return x, v


def particle_data(spec: DepositionSpec, run: SizeRun, x: np.ndarray, v: np.ndarray) -> str:
    """LIGGGHTS data file: type 2 particles (type 1 is the wall's material)."""
    h = spec.pipe.radius * 1.05
    lines = ["LIGGGHTS data file: turbulent deposition in a pipe (scripts/contraction/validation/deposition.py)",
             "", f"{len(x)} atoms", "2 atom types", "", f"{-h!r} {h!r} xlo xhi", f"{-h!r} {h!r} ylo yhi",
             f"0.0 {spec.pipe.length!r} zlo zhi", "", "Atoms", ""]
    # plain floats: numpy 2's repr of its scalars ("np.float64(...)") is not a number LIGGGHTS reads
    lines += [f"{i + 1} 2 {run.d!r} {spec.rho_p!r} {a!r} {b!r} {c!r}" for i, (a, b, c) in enumerate(x.tolist())]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {a!r} {b!r} {c!r} 0 0 0" for i, (a, b, c) in enumerate(v.tolist())]
    return "\n".join(lines) + "\n"


def prepare_size_case(spec: DepositionSpec, run: SizeRun, fluctuation: str, flow: Path, run_dir: Path,
                      x: np.ndarray, v: np.ndarray) -> Path:
    """The coupled case of one size: coupledBox's solver set-up on the pipe's mesh and frozen flow."""
    p = spec.pipe
    if run_dir.exists():
        shutil.rmtree(run_dir)
    cfd, dem = run_dir / "CFD", run_dir / "DEM"
    h = p.radius
    values = {
        **NO_DISPERSION, **BOX_PATCHES,
        # the box placeholders of coupledBox's blockMeshDict: the pipe's bounds (its mesh is the flow's)
        "xmin": -h, "xmax": h, "ymin": -h, "ymax": h, "zmin": 0.0, "zmax": p.length, "nx": 1, "ny": 1, "nz": 1,
        "bottom_type": "wall", "top_type": "wall", "bottom_u_type": "noSlip", "top_u_type": "noSlip",
        "sides_u_type": "noSlip", "top_p_type": "zeroGradient", "u_inlet": 0.0, "u_x": 0.0,
        "inlet_patch": "front", "outlet_patch": "back",
        "recorders_entry": 'recorders       "../DEM/recorders.txt";',
        "end_time": run.end_time, "cfd_dt": run.cfd_dt, "write_every": max(1, round(run.end_time / run.cfd_dt)),
        "np": spec.np, "nu": p.nu, "coupling_mode": "frozenFlow", "void_fraction_model": "centre",
        "alpha_min": 0.2, "vf_deposit": "divided", "vf_bandwidth": 3 * run.d, "ddt_alpha": "particleFlux",
        "drag_model": "SchillerNaumann", "interpolation": "true",
        "force_models": "(drag Archimedes turbulentDispersion)", "added_mass": 0.0, "dem_density": spec.rho_p,
        "dispersion_fluctuation": fluctuation, "dispersion_walk": WALK_OF[fluctuation],
        "dispersion_crossing": spec.crossing, "dispersion_seed": spec.seed,
        "rho_fluid": p.rho_f,
        "gz": spec.g, "youngs_modulus": run.youngs_modulus, "poisson_ratio": POISSON, "rho_particle": spec.rho_p,
        "d_min": run.d, "max_rayleigh_fraction": MAX_RAYLEIGH_FRACTION,
        # DEM
        "skin": run.skin, "dem_dt": run.dem_dt, "dump_every": round(run.end_time / run.dem_dt),
        "g": spec.g,
    }
    render_tree([FOAM_TEMPLATES / "coupledBox"], cfd, values)
    solution = _latest(flow)
    shutil.copy2(flow / "system" / "blockMeshDict", cfd / "system" / "blockMeshDict")
    shutil.copytree(flow / "constant" / "polyMesh", cfd / "constant" / "polyMesh")
    for f in ("transportProperties", "turbulenceProperties"):
        shutil.copy2(flow / "constant" / f, cfd / "constant" / f)
    for f in FLOW_FIELDS:
        shutil.copy2(solution / f, cfd / "0" / f)
    render_tree([LIGGGHTS_TEMPLATES / "deposition"], dem, values)
    shutil.copy2(flow / "pipeWall.stl", dem / "pipeWall.stl")
    (dem / "particles.data").write_text(particle_data(spec, run, x, v))
    (dem / "post").mkdir(parents=True, exist_ok=True)
    if spec.np > 1:
        run_foam("decomposePar", cfd, ["-force"])
    return cfd


def export_wall(flow: Path) -> Path:
    """The wall patch as the STL the DEM's mesh wall reads (flow/pipeWall.stl): the very faces the liquid's wall
    is made of, triangulated, their normals turned into the liquid (towards the axis) as the contraction's walls
    (casegen/wall_stl.py)."""
    import meshio

    for old in flow.glob("pipeWall*.stl"):
        old.unlink()
    run_foam("surfaceMeshExtract", flow, ["-patches", "(wall)", "-time", "0", "extracted.stl"])
    written = sorted(flow.glob("extracted*.stl"))
    if len(written) != 1:
        raise RuntimeError(f"{flow}: surfaceMeshExtract wrote {len(written)} STL files; expected one")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # meshio's binary-size probe of an ASCII file
        mesh = meshio.read(written[0])
    points, tris = np.asarray(mesh.points, dtype=float), np.asarray(mesh.cells_dict["triangle"])
    normals, _ = triangle_normals_areas(points, tris)
    centres = points[tris].mean(axis=1)
    outward = (normals[:, 0] * centres[:, 0] + normals[:, 1] * centres[:, 1]) > 0
    tris = np.where(outward[:, None], tris[:, [0, 2, 1]], tris)
    out = flow / "pipeWall.stl"
    with atomic_path(out, suffix=".stl") as tmp:
        meshio.write(tmp, meshio.Mesh(points, [("triangle", tris)]), file_format="stl", binary=False)
    written[0].unlink()
    return out


def first_contacts(impacts: Path, n: int) -> np.ndarray:
    """The time of each particle's first wall contact (inf where it had none), ids 1..n."""
    import pandas as pd

    t = np.full(n, np.inf)
    df = pd.read_csv(impacts, usecols=["id", "t_on"])
    if len(df):
        first = df.groupby("id")["t_on"].min()
        ids = first.index.to_numpy(dtype=int)
        if ids.min() < 1 or ids.max() > n:
            raise ValueError(f"{impacts}: particle ids {ids.min()} - {ids.max()} outside 1 - {n}")
        t[ids - 1] = first.to_numpy()
    return t


def deposition_rate(t_dep: np.ndarray, t0: float, t1: float) -> tuple[float, int, float]:
    """The rate lambda (1/s) at which airborne particles deposit in [t0, t1]: the deposits in it over the
    particle-time airborne in it (the maximum-likelihood rate of a constant-hazard process); (lambda, count,
    exposure)."""
    inside = (t_dep >= t0) & (t_dep < t1)
    exposure = float(np.clip(np.minimum(t_dep, t1) - t0, 0.0, None).sum())
    n = int(inside.sum())
    return (n / exposure if exposure > 0 else math.nan), n, exposure


def run_size(spec: DepositionSpec, run: SizeRun, fluctuation: str, flow: Path, flow_result: dict[str, object],
             run_dir: Path) -> dict[str, object]:
    x, v = release(spec, run, np.asarray(flow_result["profile_r"]), np.asarray(flow_result["profile_u"]),
                   spec.seed + int(round(100 * run.tau_plus)))
    cfd = prepare_size_case(spec, run, fluctuation, flow, run_dir, x, v)
    run_foam("couplingFoam", cfd, np=spec.np, cwd=run_dir / "DEM")
    t_dep = first_contacts(run_dir / "DEM" / "post" / "impacts.csv", len(x))
    lam, n, exposure = deposition_rate(t_dep, run.end_time / 2, run.end_time)
    u_star = float(flow_result["u_star"])  # type: ignore[arg-type]
    to_v_plus = spec.pipe.diameter / 4 / u_star
    v_plus = lam * to_v_plus
    # the rate quarter by quarter: constant once the near-wall concentration has developed
    quarters = [deposition_rate(t_dep, q * run.end_time / 4, (q + 1) * run.end_time / 4) for q in range(4)]
    dump, unit = run_dir / "DEM" / "post" / "positions.dump", spec.pipe.nu / u_star
    profile = near_wall_profile(dump, spec.pipe.radius, unit, t_dep)
    mixed = near_wall_profile(dump, spec.pipe.radius, unit, t_dep, airborne_only=False)
    t_l = near_wall_time_scale(cfd / "log.couplingFoam")
    return {"tau_plus": run.tau_plus, "fluctuation": fluctuation, "v_plus": v_plus,
            "v_plus_low": v_plus * max(0.0, 1 - 1.96 / math.sqrt(n)) if n else 0.0,
            "v_plus_high": v_plus * (1 + 1.96 / math.sqrt(n)) if n else math.nan,
            "n_particles": len(x), "n_deposited": n, "n_deposited_total": int(np.isfinite(t_dep).sum()),
            "v_plus_quarters": [q[0] * to_v_plus for q in quarters], "n_deposited_quarters": [q[1] for q in quarters],
            "airborne_share_by_y_plus_end": profile, "all_share_by_y_plus_end": mixed,
            "near_wall_t_plus": list(t_l) if t_l else None, "run": asdict(run), "run_dir": str(run_dir)}


#: the wall-distance bands (wall units) of the particles' profile at the end
PROFILE_BANDS = (0.0, 2.0, 5.0, 10.0, 30.0, 100.0, math.inf)
#: the band of the well-mixed check (where a walk without drift correction collects its particles)
NEAR_WALL_BAND = (0.0, 10.0)


def near_wall_profile(dump: Path, radius: float, wall_unit: float, t_dep: np.ndarray,
                      airborne_only: bool = True) -> dict[str, float]:
    """The concentration in each band of y+ at the run's end (from the last frame of the positions dump) over the
    mean concentration (uniform: 1 in every band): of the particles not yet deposited (``airborne_only``), or of
    all of them (the well-mixed check: tracers that start uniform must stay so)."""
    text = dump.read_text().split("ITEM: TIMESTEP")[-1].strip().splitlines()
    n = int(text[2])
    rows = np.array([line.split() for line in text[8:8 + n]], dtype=float)
    chosen = (~np.isfinite(t_dep[rows[:, 0].astype(int) - 1]) if airborne_only
              else np.ones(len(rows), dtype=bool))
    y_plus = (radius - np.hypot(rows[chosen, 1], rows[chosen, 2])) / wall_unit
    out = {}
    for lo, hi in list(zip(PROFILE_BANDS[:-1], PROFILE_BANDS[1:])) + [NEAR_WALL_BAND]:
        r_out, r_in = radius - lo * wall_unit, max(radius - hi * wall_unit, 0.0)
        area = (r_out**2 - r_in**2) / radius**2
        share = float(((y_plus >= lo) & (y_plus < hi)).sum()) / max(len(y_plus), 1)
        out[f"{lo:g}-{hi:g}"] = share / area
    return out


def near_wall_time_scale(log: Path) -> tuple[float, float] | None:
    """The range of the Langevin walk's T_L+ within 5 wall units of the wall, as couplingFoam logs it (None when
    the log has none: the eddy-interaction walk)."""
    m = re.search(r"within 5 wall units of a wall T_L\+ = (\S+) - (\S+)", log.read_text() if log.is_file() else "")
    return (float(m.group(1)), float(m.group(2))) if m else None


#: the well-mixed check: tracers (tau+ = 0.01: their turbophoretic drift, C ~ sigma^(-2 tau_p / T), is below 1 %
#: across the buffer layer; at tau+ = 0.3 it is already ~40 %), a coupling interval of a quarter wall time unit
#: (the Langevin walk's time scale is >= 5 there), a run of 300 wall time units (several near-wall mixing times
#: y+^2 / nu_t+ within y+ = 30)
WELL_MIXED = {"tau_plus": 0.01, "cfd_dt_plus": 0.25, "duration_plus": 300.0}


def well_mixed_bands(shares: dict[str, float], n: int, radius_plus: float) -> list[dict[str, float]]:
    """Each band's concentration over the mean with its statistical spread: a uniform suspension of n particles
    puts n A_band / A particles in it (Poisson), so C/C_mean has the standard deviation 1 / sqrt(n A_band / A)."""
    out = []
    for lo, hi in list(zip(PROFILE_BANDS[:-1], PROFILE_BANDS[1:])) + [NEAR_WALL_BAND]:
        r_out, r_in = 1 - lo / radius_plus, max(1 - hi / radius_plus, 0.0)
        expected = n * (r_out**2 - r_in**2)
        out.append({"band": f"{lo:g}-{hi:g}", "concentration": shares[f"{lo:g}-{hi:g}"],
                    "sigma": 1 / math.sqrt(expected) if expected > 0 else math.inf, "expected_count": expected})
    return out


def run_well_mixed(spec: DepositionSpec, flow: Path, flow_result: dict[str, object], run_dir: Path,
                   particles: int, duration_plus: float = WELL_MIXED["duration_plus"]) -> dict[str, object]:
    """Tracers that start uniform must stay uniform (the well-mixed condition the Langevin walk's drift is built
    on): the anisotropic walk's concentration by y+ at the end of the run, band by band against its spread."""
    u_star = float(flow_result["u_star"])  # type: ignore[arg-type]
    mixed_spec = replace(spec, particles=particles, duration_plus=duration_plus)
    run = size_run(mixed_spec, WELL_MIXED["tau_plus"], u_star, cfd_dt_plus=WELL_MIXED["cfd_dt_plus"])
    row = run_size(mixed_spec, run, "anisotropic", flow, flow_result, run_dir)
    bands = well_mixed_bands(row["all_share_by_y_plus_end"], particles,  # type: ignore[arg-type]
                             float(flow_result["R_plus"]))  # type: ignore[arg-type]
    worst = max(abs(b["concentration"] - 1) / b["sigma"] for b in bands)
    return {"tau_plus": run.tau_plus, "particles": particles, "duration_plus": duration_plus, "bands": bands,
            "worst_sigmas": worst, "passed": bool(worst <= 3.0), "near_wall_t_plus": row["near_wall_t_plus"],
            "run_dir": str(run_dir)}


# --------------------------------------------------------------------------------------- the published fits
def wood_1981(tau_plus: np.ndarray) -> np.ndarray:
    """Wood (1981, J. Aerosol Sci. 12, 275): V+ = 0.057 Sc^-2/3 + 4.5e-4 tau+^2, at most 0.13; the Brownian
    term is negligible for these particles."""
    return np.minimum(4.5e-4 * np.asarray(tau_plus, dtype=float) ** 2, 0.13)


def papavergos_hedley_1984(tau_plus: np.ndarray) -> np.ndarray:
    """Papavergos & Hedley (1984, Chem. Eng. Res. Des. 62, 275): 3.5e-4 tau+^2 for 0.2 < tau+ < 20 (the
    diffusion-impaction regime), 0.18 above it."""
    t = np.asarray(tau_plus, dtype=float)
    return np.where(t < 22.7, 3.5e-4 * t**2, 0.18)


#: the acceptance of issue 28: V+ (anisotropic) within these factors of the fits
ACCEPTANCE = ((1.0, 10.0, 3.0), (10.0, 100.0, 2.0))


def within_fits(tau_plus: float, v_plus: float) -> bool | None:
    """Whether V+ lies within the acceptance factor of both fits at tau+ (None outside the accepted range)."""
    for lo, hi, factor in ACCEPTANCE:
        if lo <= tau_plus <= hi and (lo == 1.0 or tau_plus > lo):
            fits = [float(wood_1981(np.array([tau_plus]))[0]), float(papavergos_hedley_1984(np.array([tau_plus]))[0])]
            return all(f / factor <= v_plus <= f * factor for f in fits) if v_plus > 0 else False
    return None


# --------------------------------------------------------------------------------------- the whole check
def write_deposition_csv(rows: Sequence[dict[str, object]], path: Path) -> None:
    """deposition.csv: one row per size: tau_plus, v_plus (anisotropic), v_plus_isotropic, n_particles,
    n_deposited (anisotropic, in the measured half), then the isotropic count and both fits."""
    by = {}
    for r in rows:
        by.setdefault(float(r["tau_plus"]), {})[r["fluctuation"]] = r  # type: ignore[arg-type]
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path, suffix=".csv") as tmp, open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["tau_plus", "v_plus", "v_plus_isotropic", "n_particles", "n_deposited",
                    "n_deposited_isotropic", "v_plus_wood_1981", "v_plus_papavergos_hedley_1984"])
        for t in sorted(by):
            a, i = by[t].get("anisotropic", {}), by[t].get("isotropic", {})
            w.writerow([f"{t:g}", _g(a.get("v_plus")), _g(i.get("v_plus")), a.get("n_particles", i.get("n_particles")),
                        a.get("n_deposited", ""), i.get("n_deposited", ""),
                        f"{float(wood_1981(np.array([t]))[0]):.4g}",
                        f"{float(papavergos_hedley_1984(np.array([t]))[0]):.4g}"])


def _g(v: object) -> str:
    return "" if v is None else f"{float(v):.4g}"  # type: ignore[arg-type]


def plot_deposition(rows: Sequence[dict[str, object]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.logspace(np.log10(0.1), np.log10(200), 200)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.loglog(t, wood_1981(t), "k-", lw=1, label="Wood (1981) fit")
    ax.loglog(t, papavergos_hedley_1984(t), "k--", lw=1, label="Papavergos & Hedley (1984) fit")
    for fl, marker in (("anisotropic", "o"), ("isotropic", "s")):
        sel = [r for r in rows if r["fluctuation"] == fl and float(r["v_plus"]) > 0]  # type: ignore[arg-type]
        if sel:
            x = np.array([float(r["tau_plus"]) for r in sel])  # type: ignore[arg-type]
            y = np.array([float(r["v_plus"]) for r in sel])  # type: ignore[arg-type]
            lo = np.array([float(r["v_plus_low"]) for r in sel])  # type: ignore[arg-type]
            hi = np.array([float(r["v_plus_high"]) for r in sel])  # type: ignore[arg-type]
            ax.errorbar(x, y, yerr=[y - np.maximum(lo, y * 1e-3), hi - y], fmt=marker, ms=5, capsize=2,
                        label=f"turbulentDispersion {fl}")
    ax.set_xlabel(r"$\tau^+ = \tau_p u_*^2 / \nu$")
    ax.set_ylabel(r"$V^+ = V_d / u_*$")
    ax.set_ylim(1e-6, 1)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("Turbulent deposition in a vertical pipe, Re = 10,000")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=120, format="png")
    plt.close(fig)


def results_table(result: dict[str, object]) -> str:
    """The Markdown of docs/results/deposition.md: the flow, then one row per size."""
    flow = result["flow"]
    rows = result["rows"]
    by: dict[float, dict[str, dict[str, object]]] = {}
    for r in rows:  # type: ignore[union-attr]
        by.setdefault(float(r["tau_plus"]), {})[str(r["fluctuation"])] = r
    spec = result["spec"]
    lines = [f"The pipe: D = {spec['pipe']['diameter'] * 1e3:g} mm, Re = {spec['pipe']['reynolds']:,.0f}, "
             f"air (nu = {spec['pipe']['nu']:g} m2/s), kOmegaSST to the wall: u* = {flow['u_star']:.4f} m/s, "
             f"friction factor {flow['friction_factor']:.5f} against Blasius' {flow['friction_factor_blasius']:.5f} "
             f"({100 * (flow['friction_factor'] / flow['friction_factor_blasius'] - 1):+.1f} %), R+ = "
             f"{flow['R_plus']:.0f}, the wall cells' centres at y+ <= {flow['wall_cell_y_plus']:.2f}. "
             f"{spec['particles']} particles of {spec['rho_p']:g} kg/m3 per size and variant, "
             f"{spec['duration_plus']:g} wall time units (at least 20 tau+); V+ from the deposits of the second "
             "half (95 % Poisson interval).", "",
             "| tau+ | d (um) | V+ anisotropic | deposits | V+ isotropic | deposits | Wood 1981 | "
             "Papavergos & Hedley 1984 | anisotropic within the fits' factor | all particles at y+ < 10 at the end "
             "(uniform: 1), anisotropic / isotropic |",
             "|---:|---:|---|---:|---|---:|---:|---:|---|---|"]

    def cell(r: dict[str, object] | None) -> tuple[str, str]:
        if not r:
            return "", ""
        v, lo, hi = float(r["v_plus"]), float(r["v_plus_low"]), float(r["v_plus_high"])  # type: ignore[arg-type]
        return (f"{v:.2g} ({lo:.2g} - {hi:.2g})" if r["n_deposited"] else "0"), str(r["n_deposited"])

    for t in sorted(by):
        a, i = by[t].get("anisotropic"), by[t].get("isotropic")
        any_r = a or i
        d = float(any_r["run"]["d"]) * 1e6  # type: ignore[index]
        ca, ci = cell(a), cell(i)
        ok = within_fits(t, float(a["v_plus"])) if a else None  # type: ignore[arg-type]
        lines.append(f"| {t:g} | {d:.2f} | {ca[0]} | {ca[1]} | {ci[0]} | {ci[1]} | "
                     f"{float(wood_1981(np.array([t]))[0]):.2g} | {float(papavergos_hedley_1984(np.array([t]))[0]):.2g} | "
                     f"{'n/a (outside 1 - 100)' if ok is None else ('yes' if ok else 'no')} | "
                     f"{_mixed(a)} / {_mixed(i)} |")
    mixed = result.get("well_mixed")
    if mixed:
        lines += ["", f"The well-mixed check (`anisotropic`, the Langevin walk): {mixed['particles']} tracers "
                  f"(tau+ = {mixed['tau_plus']:g}) released uniform, their concentration by y+ after "
                  f"{mixed['duration_plus']:g} wall time units over the mean (uniform: 1; the spread of a uniform "
                  f"suspension 1 / sqrt(expected count)): the largest departure {mixed['worst_sigmas']:.1f} "
                  f"standard deviations ({'within' if mixed['passed'] else 'beyond'} the 3 allowed).", "",
                  "| y+ band | C / C_mean | spread (1 sd) |", "|---|---:|---:|"]
        lines += [f"| {b['band']} | {b['concentration']:.2f} | {b['sigma']:.2f} |" for b in mixed["bands"]]
    return "\n".join(lines) + "\n"


def _mixed(r: dict[str, object] | None) -> str:
    band = f"{NEAR_WALL_BAND[0]:g}-{NEAR_WALL_BAND[1]:g}"
    shares = (r or {}).get("all_share_by_y_plus_end") or {}
    return f"{float(shares[band]):.2f}" if band in shares else ""  # type: ignore[index]


def write_deposition_validation(out: Path, spec: DepositionSpec, publish: bool = False) -> dict[str, object]:
    """Solve the pipe, run every size with every fluctuation into out/runs/deposition, and write
    out/deposition.csv, out/deposition.png and out/deposition.json (each whole, after the runs); with
    ``publish``, also docs/results/deposition.md (stamped with the commit the runs started on) and the figure
    docs/pictures/deposition.png."""
    from .. import results as R

    source = R.started("deposition") if publish else None
    out = Path(out)
    base = out / "runs" / "deposition"
    flow_dir = base / "flow"
    flow = solve_pipe_flow(spec.pipe, flow_dir)
    export_wall(flow_dir)
    u_star = float(flow["u_star"])  # type: ignore[arg-type]
    rows = []
    for tau_plus in spec.tau_plus:
        run = size_run(spec, tau_plus, u_star)
        for fl in spec.fluctuations:
            rows.append(run_size(spec, run, fl, flow_dir, flow, base / f"{fl}-tau{tau_plus:g}"))
    mixed = (run_well_mixed(spec, flow_dir, flow, base / "well-mixed", spec.particles)
             if "anisotropic" in spec.fluctuations and spec.well_mixed else None)
    checks = {f"{r['tau_plus']:g}": within_fits(float(r["tau_plus"]), float(r["v_plus"]))  # type: ignore[arg-type]
              for r in rows if r["fluctuation"] == "anisotropic"}
    accepted = [v for v in checks.values() if v is not None]
    result = {"flow": {k: v for k, v in flow.items() if not k.startswith("profile")}, "rows": rows,
              "within_fits": checks, "passed": bool(accepted) and all(accepted), "well_mixed": mixed,
              "acceptance": [{"tau_plus_from": lo, "tau_plus_to": hi, "factor": f} for lo, hi, f in ACCEPTANCE],
              "spec": asdict(spec)}
    write_deposition_csv(rows, out / "deposition.csv")
    plot_deposition(rows, out / "deposition.png")
    atomic_write_json(out / "deposition.json", result)
    if publish:
        R.publish("deposition", results_table(result), source=source)
        shutil.copy2(out / "deposition.png", R.ROOT / "docs" / "pictures" / "deposition.png")
    return result


def short_spec(np_: int = 1) -> DepositionSpec:
    """The short version `make test` runs: one size in the inertial regime (where a few hundred particles give
    tens of deposits), fewer particles, a coarser pipe."""
    return replace(DepositionSpec(), tau_plus=(20.0,), particles=400, duration_plus=300.0, np=np_,
                   pipe=replace(PipeSpec(), n_core=12, n_radial=24), well_mixed=False)
