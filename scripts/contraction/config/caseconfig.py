"""Case files: load ``cases/<name>/case.toml``, apply overrides, validate every value once.

A case file describes one member of a study (geometry, mesh preset, liquid, inlet velocity, run options).
Every value is checked before anything is written; a bad value raises :class:`CaseError` whose message is
one line naming the parameter, the value and the allowed range.
"""

from __future__ import annotations

import copy
import math
import tomllib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Mapping

from .casefile import CaseError, Geometry, Section, table_of  # noqa: F401 - CaseError, Geometry are used from here
from .demconfig import DemSpec, parse_dem
from .mesh_sizing import MeshSizing

# The liquids of the paper (section 3.3, Table 3) and a shear-thinning option.
FLUIDS: dict[str, dict[str, Any]] = {
    # crosslinked guar fracturing fluid: Re(D1, 2.5 m/s) = 340, laminar
    "crosslinked": {"model": "newtonian", "rho": 1020.0, "mu": 0.375, "turbulence": "laminar"},
    # base fluid before crosslinking: Re(D1, 2.5 m/s) ~ 4,900, turbulent (RANS)
    "base": {"model": "newtonian", "rho": 1020.0, "mu": 0.026, "turbulence": "kOmegaSST"},
    # Ostwald-de Waele liquid tau = K gamma_dot^n (K in Pa s^n); laminar
    "powerLaw": {"model": "powerLaw", "rho": 1020.0, "K": 1.2, "n": 0.6, "mu_min": 1e-3, "mu_max": 10.0,
                 "turbulence": "laminar"},
}
TURBULENCE_MODELS = ("laminar", "kOmegaSST", "kEpsilon")

# Structured O-grid presets (scripts/contraction/config/mesh_sizing.py): the wall cells are physical sizes (in particle
# diameters at the step, in D1 at the upstream wall), the presets differ in the azimuthal resolution, the growth
# rate away from the walls and the largest axial cell. The wall sizes are the converged ones of the mesh study
# (README.md, "Mesh convergence"): the axial cell at the step is 0.133 d (0.087 mm), the radial cell at the inner
# edge 0.233 d, growing by 1.1 within 5 d of the walls; with 0.2 d / 0.35 d and the growth 1.22 everywhere the
# first-contact tangential velocity was 5 % below the finer levels'.
MESH_PRESETS: dict[str, dict[str, float]] = {
    "coarse": {"n_theta": 10, "growth": 1.3, "largest_cell": 1.2},
    "medium": {"n_theta": 20, "growth": 1.15, "largest_cell": 0.4},
    "fine": {"n_theta": 32, "growth": 1.1, "largest_cell": 0.2},
}
MESH_DEFAULTS: dict[str, float] = {
    # the mesh study's level 1 (make convergence: 0.2 d, 0.35 d, 1.15 refined by 1.5)
    "wall_cell": 0.2 / 1.5,  # axial cell on both faces of the step / particle diameter (0.133)
    "edge_cell": 0.35 / 1.5, # radial cell at r = D2/2 (inner edge, downstream pipe wall) / particle diameter
    "wall_layer": 5.0,       # near-wall layer at the step and the inner edge / particle diameter ...
    "wall_growth": 1.1,      # ... in which the cells grow by at most this
    "pipe_wall_cell": 0.02,  # radial cell at the upstream pipe wall / D1
    "core_fraction": 0.35,   # half-side of the butterfly core square / (D2/2)
}
#: bulk inlet velocities a case may have (m/s): below 1 cm/s the liquid no longer carries the particles to the
#: reducing wall (the 0.65 mm ceramsite settles at ~0.01 m/s in the base fluid), above 100 m/s no pipe flow of
#: fracturing fluid runs
INLET_VELOCITY_RANGE = (0.01, 100.0)
#: the downstream pipe and the reducing wall are at least this many particle diameters wide
MIN_PIPE_DIAMETERS = 5
#: the largest mesh a case may ask for (cells): beyond it `check` stops before any work
MAX_MESH_CELLS = 20_000_000
STL_DEFAULTS: dict[str, float] = {
    "n_theta": 48,           # triangles' vertices around the circumference
    "n_z_up": 24,            # axial segments on the upstream wall, graded towards the step
    "n_z_down": 16,          # axial segments on the downstream wall
    "n_r": 4,                # radial segments on the reducing wall
    "axial_grading": 0.2,    # segment length at the step / at the far end
}


@dataclass(frozen=True)
class MeshSpec:
    """The O-grid's sizing as given (wall sizes relative to the particle diameter and the pipes) and the
    geometry it is for; :attr:`sizing` gives the lengths in metres, :attr:`counts` the cells per line."""

    preset: str
    n_theta: int
    wall_cell: float        # in particle diameters
    edge_cell: float        # in particle diameters
    pipe_wall_cell: float   # in D1
    growth: float
    largest_cell: float     # in D2
    core_fraction: float
    particle_d: float       # m
    wall_layer: float = 5.0     # in particle diameters
    wall_growth: float = 1.1
    geometry: Geometry = field(default_factory=Geometry, repr=False)

    @property
    def sizing(self) -> MeshSizing:
        g = self.geometry
        return MeshSizing(n_theta=self.n_theta, wall_cell=self.wall_cell * self.particle_d,
                          edge_cell=self.edge_cell * self.particle_d, pipe_wall_cell=self.pipe_wall_cell * g.D1,
                          growth=self.growth, largest_cell=self.largest_cell * g.D2,
                          core_fraction=self.core_fraction, wall_layer=self.wall_layer * self.particle_d,
                          wall_growth=self.wall_growth)

    @property
    def counts(self) -> dict[str, int]:
        g = self.geometry
        return self.sizing.counts(g.D1, g.D2, g.L1, g.L2)

    @property
    def cells(self) -> int:
        g = self.geometry
        return self.sizing.cells(g.D1, g.D2, g.L1, g.L2)

    def summary(self) -> dict[str, Any]:
        """What run.json records of the mesh: the inputs, the sizes in metres and the cell counts."""
        s = self.sizing
        return {"preset": self.preset, "n_theta": self.n_theta, "wall_cell": self.wall_cell,
                "edge_cell": self.edge_cell, "pipe_wall_cell": self.pipe_wall_cell, "growth": self.growth,
                "largest_cell": self.largest_cell, "core_fraction": self.core_fraction,
                "wall_layer": self.wall_layer, "wall_growth": self.wall_growth,
                "particle_d": self.particle_d, "wall_cell_m": s.wall_cell, "edge_cell_m": s.edge_cell,
                "pipe_wall_cell_m": s.pipe_wall_cell, "largest_cell_m": s.largest_cell, **self.counts,
                "cells": self.cells}


@dataclass(frozen=True)
class StlSpec:
    n_theta: int
    n_z_up: int
    n_z_down: int
    n_r: int
    axial_grading: float


@dataclass(frozen=True)
class Fluid:
    name: str
    model: str
    rho: float
    mu: float | None
    turbulence: str
    K: float | None = None
    n: float | None = None
    mu_min: float | None = None
    mu_max: float | None = None

    @property
    def nu(self) -> float:
        """Kinematic viscosity (Newtonian) in m2/s."""
        assert self.mu is not None
        return self.mu / self.rho


@dataclass(frozen=True)
class Flow:
    inlet_velocity: float
    max_iterations: int = 4000
    residual: float = 1e-8
    turbulence_intensity: float = 0.05
    #: a run whose residuals stall ends when stationary (see foam-templates/steadyFlow/system/controlDict)
    stall_after: int = 1000
    stall_window: int = 200
    stall_tolerance: float = 1e-5


COUPLING_MODES = ("frozenFlow", "oneWay", "twoWay")
DRAG_MODELS = ("DallaValle", "SchillerNaumann", "DiFelice", "GidaspowErgunWenYu")
VOID_FRACTION_MODELS = ("centre", "divided", "gaussian", "diffused")
DEPOSIT_MODELS = ("centre", "divided")              # what `diffused` spreads
DDT_ALPHA_FORMS = ("particleFlux", "timeDerivative")   # the continuity source d(alpha)/dt (Eq. 28)
DATA_EXCHANGES = ("twoWayMPI", "twoWayFiles")
#: the liquid's turbulent fluctuations on the particles (the force model turbulentDispersion): none, the discrete
#: random walk of Gosman & Ioannides (1983) on the RAS k (isotropic), or the drift-corrected Langevin walk whose
#: inner layer takes the rms of channel DNS in wall units (anisotropic; docs/model.md)
TURBULENT_DISPERSIONS = ("none", "isotropic", "anisotropic")


@dataclass(frozen=True)
class Coupling:
    """The coupled run (couplingFoam): constant/couplingProperties of the member."""

    mode: str = "frozenFlow"          # the paper's dilute case: the liquid is not solved again
    drag: str = "DallaValle"          # the paper's Eq. 5-7
    void_fraction: str = "gaussian"   # the particle volume spread over `averaging_width` particle diameters: the
                                      # void fraction and the drag do not change with cells smaller than that
    deposit: str = "divided"          # how `diffused` deposits before it spreads
    averaging_width: float = 3.0      # the bandwidth b of `gaussian` and `diffused`, in particle diameters
    ddt_alpha: str = "particleFlux"   # two-way: d(alpha)/dt from the particles' volume flux, or differenced in time
    exchange: str = "twoWayMPI"
    keep_writes: int = 2              # CFD time directories kept (purgeWrite; 0: all): the latest serves a resume,
                                      # the event tables hold the particle history
    added_mass: float = 0.0           # C_M of the liquid's added mass (0: none, the paper's; 0.5: a sphere in an
                                      # unbounded liquid): the DEM's inertia m + C_M rho_f V and the virtualMass force
                                      # C_M rho_f V Du/Dt (docs/model.md); frozenFlow and oneWay only
    pressure_gradient: bool = False   # the liquid's pressure gradient on the particle's volume, -V grad p (with
                                      # the added mass: Maxey & Riley's fluid-acceleration forces); off: the paper's
    turbulent_dispersion: str = "none"  # the RAS liquid's eddies on the particles (docs/model.md): none |
                                      # isotropic | anisotropic; a case file without the key gets anisotropic for
                                      # a RAS liquid and none for a laminar one (_parse_coupling)

    @property
    def force_models(self) -> str:
        """couplingProperties' forceModels: the paper's drag and buoyancy, and the forces switched on."""
        extra = (["pressureGradient"] * self.pressure_gradient + ["virtualMass"] * (self.added_mass > 0)
                 + ["turbulentDispersion"] * (self.turbulent_dispersion != "none"))
        return "(" + " ".join(["drag", "Archimedes", *extra]) + ")"


@dataclass(frozen=True)
class Case:
    name: str
    source: str
    geometry: Geometry
    mesh: MeshSpec
    stl: StlSpec
    fluid: Fluid
    flow: Flow
    np: int = 1
    dem_np: int = 1
    flow_cache: str = ""              # shared steady flows (flowcache.py), relative to the run directory
    coupling: Coupling = field(default_factory=Coupling)
    dem: "DemSpec | None" = None
    raw: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("raw")
        d["geometry"]["z_step"] = self.geometry.z_step
        d["mesh"] = self.mesh.summary()
        return d

    @property
    def inertial_density(self) -> float:
        """The density the DEM integrates the particles with: rho_p + C_M rho_f, the particle with the liquid it
        carries along (coupling.added_mass = C_M; rho_p without it). Their weight stays rho_p V g: the DEM's
        gravity is scaled by rho_p over this density."""
        assert self.dem is not None
        return self.dem.particles.rho + self.coupling.added_mass * self.fluid.rho

    @property
    def reynolds_upstream(self) -> float:
        """Bulk Reynolds number of the upstream pipe (see :func:`pipe_reynolds`)."""
        return pipe_reynolds(self.fluid, self.geometry.D1, self.flow.inlet_velocity)


def pipe_reynolds(fluid: Fluid, D: float, U: float) -> float:
    """Reynolds number of the flow of ``fluid`` at bulk velocity U through a pipe of diameter D: rho U D / mu, and
    for a power-law fluid the Metzner-Reed generalised number rho U^(2-n) D^n / (K 8^(n-1) ((3n+1)/(4n))^n), whose
    laminar friction factor is 16 / Re as for a Newtonian liquid."""
    if fluid.mu is not None:
        return fluid.rho * U * D / fluid.mu
    assert fluid.K is not None and fluid.n is not None
    n = fluid.n
    return fluid.rho * U ** (2 - n) * D**n / (fluid.K * 8 ** (n - 1) * ((3 * n + 1) / (4 * n)) ** n)


# ------------------------------------------------------------------------------------------- parsing helpers
def _parse_override(text: str) -> tuple[list[str], Any]:
    if "=" not in text:
        raise CaseError(f"override '{text}': expected section.key=value, e.g. flow.inlet_velocity=3.5")
    key, value = text.split("=", 1)
    path = [p for p in key.strip().split(".") if p]
    if not path:
        raise CaseError(f"override '{text}': empty parameter name")
    try:
        parsed = tomllib.loads(f"v = {value.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        parsed = value.strip()  # bare word: a string such as fluid.name=base
    return path, parsed


def apply_overrides(raw: dict[str, Any], overrides: list[str]) -> dict[str, Any]:
    """Return a copy of ``raw`` with ``section.key=value`` overrides applied."""
    out = copy.deepcopy(raw)
    for text in overrides:
        path, value = _parse_override(text)
        node = out
        for p in path[:-1]:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise CaseError(f"override '{text}': '{p}' is not a section")
        node[path[-1]] = value
    return out


# ------------------------------------------------------------------------------------------- validation
TOP_SECTIONS = {"name", "description", "geometry", "mesh", "stl", "fluid", "flow", "run", "particles", "materials",
                "dem", "release", "recorders", "wet", "coupling"}


def _parse_geometry(raw: Mapping[str, Any], source: str) -> Geometry:
    g = Section(source, "geometry", table_of(raw, "geometry", source), {"D1", "D2", "L1", "L2"})
    D1 = g.number("D1", Geometry.D1, lo=0.0, hi=10.0)
    D2 = g.number("D2", Geometry.D2, lo=0.0, hi=10.0)
    if D2 >= D1:
        raise CaseError(f"{source}: geometry.D2 = {D2} must be smaller than geometry.D1 = {D1}; allowed: 0 < D2 < D1")
    return Geometry(D1=D1, D2=D2, L1=g.number("L1", Geometry.L1, lo=0.0, hi=100.0),
                    L2=g.number("L2", Geometry.L2, lo=0.0, hi=100.0))


def _parse_stl(raw: Mapping[str, Any], source: str) -> StlSpec:
    s = Section(source, "stl", table_of(raw, "stl", source), set(STL_DEFAULTS))
    return StlSpec(
        n_theta=s.integer("n_theta", int(STL_DEFAULTS["n_theta"]), lo=8, hi=2000),
        n_z_up=s.integer("n_z_up", int(STL_DEFAULTS["n_z_up"]), lo=1, hi=5000),
        n_z_down=s.integer("n_z_down", int(STL_DEFAULTS["n_z_down"]), lo=1, hi=5000),
        n_r=s.integer("n_r", int(STL_DEFAULTS["n_r"]), lo=1, hi=1000),
        axial_grading=s.number("axial_grading", STL_DEFAULTS["axial_grading"], lo=0.0, hi=1.0),
    )


def _parse_fluid(raw: Mapping[str, Any], source: str) -> Fluid:
    ft = table_of(raw, "fluid", source)
    f0 = Section(source, "fluid", ft, {"name", "rho", "mu", "K", "n", "mu_min", "mu_max", "turbulence"})
    fname = f0.choice("name", "crosslinked", list(FLUIDS))
    base = FLUIDS[fname]
    rho = f0.number("rho", base["rho"], lo=0.0, hi=1e5)
    turbulence = f0.choice("turbulence", base["turbulence"], TURBULENCE_MODELS)
    if base["model"] == "newtonian":
        if any(k in ft for k in ("K", "n", "mu_min", "mu_max")):
            raise CaseError(f"{source}: fluid.{fname} is Newtonian; K, n, mu_min, mu_max apply to fluid.name = 'powerLaw'")
        return Fluid(name=fname, model="newtonian", rho=rho, mu=f0.number("mu", base["mu"], lo=0.0, hi=1e4),
                     turbulence=turbulence)
    if "mu" in ft:
        raise CaseError(f"{source}: fluid.mu does not apply to fluid.name = 'powerLaw'; set fluid.K and fluid.n")
    mu_min = f0.number("mu_min", base["mu_min"], lo=0.0, hi=1e4)
    mu_max = f0.number("mu_max", base["mu_max"], lo=0.0, hi=1e6)
    if mu_max <= mu_min:
        raise CaseError(f"{source}: fluid.mu_max = {mu_max} must exceed fluid.mu_min = {mu_min}")
    if turbulence != "laminar":
        raise CaseError(f"{source}: fluid.turbulence = {turbulence!r} is not supported for powerLaw; allowed: laminar")
    return Fluid(name=fname, model="powerLaw", rho=rho, mu=None, turbulence=turbulence,
                 K=f0.number("K", base["K"], lo=0.0, hi=1e4), n=f0.number("n", base["n"], lo=0.05, hi=2.0),
                 mu_min=mu_min, mu_max=mu_max)


def _parse_flow(raw: Mapping[str, Any], source: str) -> Flow:
    fl = Section(source, "flow", table_of(raw, "flow", source),
                  {"inlet_velocity", "max_iterations", "residual", "turbulence_intensity", "stall_after",
                   "stall_window", "stall_tolerance"})
    return Flow(
        inlet_velocity=fl.number("inlet_velocity", None, lo=INLET_VELOCITY_RANGE[0], hi=INLET_VELOCITY_RANGE[1],
                                 lo_open=False),
        max_iterations=fl.integer("max_iterations", Flow.max_iterations, lo=1, hi=1_000_000),
        residual=fl.number("residual", Flow.residual, lo=0.0, hi=1.0),
        turbulence_intensity=fl.number("turbulence_intensity", Flow.turbulence_intensity, lo=0.0, hi=1.0),
        stall_after=fl.integer("stall_after", Flow.stall_after, lo=0, hi=1_000_000),
        stall_window=fl.integer("stall_window", Flow.stall_window, lo=2, hi=100_000),
        stall_tolerance=fl.number("stall_tolerance", Flow.stall_tolerance, lo=0.0, hi=1.0),
    )


def _parse_run(raw: Mapping[str, Any], source: str) -> tuple[int, int, str]:
    """(MPI ranks, DEM ranks of a twoWayFiles run, flow cache folder) of [run]."""
    r = Section(source, "run", table_of(raw, "run", source), {"np", "dem_np", "flow_cache"})
    nprocs = r.integer("np", 1, lo=1, hi=4096)
    dem_np = r.integer("dem_np", nprocs, lo=1, hi=4096)
    flow_cache = r.table.get("flow_cache", "")
    if not isinstance(flow_cache, str):
        raise CaseError(f"{source}: run.flow_cache = {flow_cache!r} must be a directory path (a string; "
                        "\"\" for none)")
    return nprocs, dem_np, flow_cache


def _parse_coupling(raw: Mapping[str, Any], source: str, fluid: Fluid) -> Coupling:
    c = Section(source, "coupling", table_of(raw, "coupling", source),
                 {"mode", "drag", "void_fraction", "deposit", "averaging_width", "ddt_alpha", "exchange",
                  "keep_writes", "added_mass", "pressure_gradient", "turbulent_dispersion"})
    mode = c.choice("mode", Coupling.mode, COUPLING_MODES)
    added_mass = c.number("added_mass", Coupling.added_mass, lo=0.0, hi=1.0, lo_open=False)
    if added_mass > 0 and mode == "twoWay":
        raise CaseError(f"{source}: coupling.added_mass = {added_mass!r} needs coupling.mode = frozenFlow or oneWay: "
                        "twoWay does not return the virtual-mass force to the liquid (allowed with twoWay: 0)")
    ras = fluid.turbulence != "laminar"
    dispersion = c.choice("turbulent_dispersion", "anisotropic" if ras else "none", TURBULENT_DISPERSIONS)
    if dispersion != "none" and not ras:
        raise CaseError(f"{source}: coupling.turbulent_dispersion = {dispersion!r} needs a RAS liquid (k and epsilon "
                        f"or omega); fluid {fluid.name!r} is laminar (allowed with it: 'none')")
    return Coupling(mode=mode,
                    drag=c.choice("drag", Coupling.drag, DRAG_MODELS),
                    void_fraction=c.choice("void_fraction", Coupling.void_fraction, VOID_FRACTION_MODELS),
                    deposit=c.choice("deposit", Coupling.deposit, DEPOSIT_MODELS),
                    averaging_width=c.number("averaging_width", Coupling.averaging_width, lo=0.0, hi=1000.0),
                    ddt_alpha=c.choice("ddt_alpha", Coupling.ddt_alpha, DDT_ALPHA_FORMS),
                    exchange=c.choice("exchange", Coupling.exchange, DATA_EXCHANGES),
                    keep_writes=c.integer("keep_writes", Coupling.keep_writes, lo=0, hi=10**9),
                    added_mass=added_mass,
                    pressure_gradient=c.switch("pressure_gradient", Coupling.pressure_gradient),
                    turbulent_dispersion=dispersion)


def parse_case(raw: Mapping[str, Any], source: str = "case") -> Case:
    """Validate a raw case mapping (as read from TOML) into a :class:`Case`."""
    unknown = sorted(set(raw) - TOP_SECTIONS)
    if unknown:
        raise CaseError(f"{source}: unknown section or key '{unknown[0]}'; allowed: {', '.join(sorted(TOP_SECTIONS))}")
    geometry = _parse_geometry(raw, source)
    stl = _parse_stl(raw, source)
    fluid = _parse_fluid(raw, source)
    flow = _parse_flow(raw, source)
    nprocs, dem_np, flow_cache = _parse_run(raw, source)
    coupling = _parse_coupling(raw, source, fluid)
    name = raw.get("name", "case")
    if not isinstance(name, str) or not name or any(c in name for c in "/ \t"):
        raise CaseError(f"{source}: name = {name!r} must be a non-empty word without '/' or spaces")
    dem = parse_dem(raw, source, geometry)
    d = dem.particles.d
    if geometry.D2 < MIN_PIPE_DIAMETERS * d or (geometry.D1 - geometry.D2) / 2 < MIN_PIPE_DIAMETERS * d:
        raise CaseError(f"{source}: geometry.D2 = {geometry.D2:g} m and the reducing wall's width "
                        f"{(geometry.D1 - geometry.D2) / 2:g} m must each be at least {MIN_PIPE_DIAMETERS} particle "
                        f"diameters ({MIN_PIPE_DIAMETERS * d:g} m) for the particles to pass and meet the wall")
    mesh = _parse_mesh(raw, source, geometry, d)
    return Case(name=name, source=source, geometry=geometry, mesh=mesh, stl=stl, fluid=fluid, flow=flow, np=nprocs,
                dem_np=dem_np, flow_cache=flow_cache, coupling=coupling, dem=dem, raw=dict(raw))


def same_mesh(a: Mapping[str, Any], b: Mapping[str, Any]) -> bool:
    """Whether two run.json mesh records (:meth:`MeshSpec.summary`) describe the same mesh."""
    exact = ("preset", "n_theta", "cells", "n_z_up", "n_z_down", "n_r_outer", "n_r_inner")
    close = ("wall_cell", "edge_cell", "wall_growth", "wall_layer", "growth", "largest_cell", "pipe_wall_cell",
             "core_fraction", "particle_d")
    try:
        return all(a.get(k) == b.get(k) for k in exact) and all(
            math.isclose(float(a[k]), float(b[k]), rel_tol=1e-9) for k in close)
    except (KeyError, TypeError, ValueError):
        return False


def _parse_mesh(raw: Mapping[str, Any], source: str, geometry: Geometry, particle_d: float) -> MeshSpec:
    m = Section(source, "mesh", table_of(raw, "mesh", source), {"preset", *MESH_PRESETS["coarse"], *MESH_DEFAULTS})
    preset = m.choice("preset", "coarse", list(MESH_PRESETS))
    p = MESH_PRESETS[preset]
    mesh = MeshSpec(
        preset=preset,
        n_theta=m.integer("n_theta", int(p["n_theta"]), lo=4, hi=400),
        wall_cell=m.number("wall_cell", MESH_DEFAULTS["wall_cell"], lo=0.0, hi=100.0),
        edge_cell=m.number("edge_cell", MESH_DEFAULTS["edge_cell"], lo=0.0, hi=100.0),
        pipe_wall_cell=m.number("pipe_wall_cell", MESH_DEFAULTS["pipe_wall_cell"], lo=0.0, hi=0.5),
        growth=m.number("growth", p["growth"], lo=1.0, hi=2.0, lo_open=False),
        largest_cell=m.number("largest_cell", p["largest_cell"], lo=0.0, hi=100.0),
        core_fraction=m.number("core_fraction", MESH_DEFAULTS["core_fraction"], lo=0.1, hi=0.6, lo_open=False,
                               hi_open=False),
        wall_layer=m.number("wall_layer", MESH_DEFAULTS["wall_layer"], lo=0.0, hi=1000.0, lo_open=False),
        wall_growth=m.number("wall_growth", MESH_DEFAULTS["wall_growth"], lo=1.0, hi=2.0, lo_open=False),
        particle_d=particle_d, geometry=geometry)
    try:
        cells = mesh.cells
    except ValueError:
        cells = MAX_MESH_CELLS + 1
    if cells > MAX_MESH_CELLS:
        raise CaseError(f"{source}: [mesh] asks for more than {MAX_MESH_CELLS:,} cells (the largest mesh the "
                        f"toolkit builds); allowed: coarser mesh.wall_cell, edge_cell, n_theta or a larger growth")
    return mesh


def read_case_file(path: str | Path) -> dict[str, Any]:
    """The raw tables of a case TOML file; one CaseError line for a missing, unreadable or malformed one."""
    path = Path(path)
    if path.is_dir():
        raise CaseError(f"case file {path} is a directory; give the .toml file")
    if not path.is_file():
        raise CaseError(f"case file {path} not found")
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise CaseError(f"{path}: not a text file (a case file is UTF-8 TOML)") from None
    except OSError as exc:
        raise CaseError(f"{path}: cannot read ({exc.strerror})") from None
    except tomllib.TOMLDecodeError as exc:
        raise CaseError(f"{path}: not valid TOML: {exc}") from None


def load_case(path: str | Path, overrides: list[str] | None = None) -> Case:
    """Read a case TOML file, apply ``section.key=value`` overrides and validate."""
    raw = read_case_file(path)
    return parse_case(apply_overrides(raw, overrides or []), source=str(path))
