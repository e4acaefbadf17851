"""DEM sections of the case file: [particles], [materials], [dem], [release], [recorders].

Validated once, like the rest of the case (one-line :class:`CaseError` naming the parameter and the allowed
range). Defaults are the paper's (Table 3) with a softened particle stiffness: E_p = 5.7e7 Pa makes the
DEM step 2e-6 s about 0.2 of the Rayleigh time (the paper's ratio); the Rayleigh check of Eq. 34 rejects a
step above 30 % of it before anything is rendered.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from .casefile import CaseError, Geometry, Section, table_of

RELEASE_MODES = ("layers", "feed")
WET_MODELS = ("none", "lubrication")
#: the forms of the event tables (erosion_post.readers.TABLE_FORMS, docs/event-tables.md)
TABLE_FORMS = ("csv", "parquet")
#: what the Parquet tables keep of the snapshots (erosion_post.table_forms.SNAPSHOTS_KEPT)
SNAPSHOTS_KEPT = ("all", "near-impacts")
#: largest DEM step as a fraction of the Rayleigh time (above 30 % a case is refused)
MAX_RAYLEIGH_FRACTION = 0.3


@dataclass(frozen=True)
class Particles:
    d: float = 0.65e-3          # diameter (m)
    rho: float = 1850.0         # density (kg/m3)

    @property
    def radius(self) -> float:
        return self.d / 2

    @property
    def mass(self) -> float:
        return self.rho * math.pi * self.d**3 / 6


@dataclass(frozen=True)
class Materials:
    e_pp: float = 0.95          # particle-particle normal restitution
    e_pw: float = 0.36          # particle-wall normal restitution
    mu_pp: float = 0.1          # sliding friction
    mu_pw: float = 0.1
    mur_pp: float = 0.01        # rolling friction (CDT)
    mur_pw: float = 0.01
    E_p: float = 5.7e7          # particle Young's modulus (softened; ceramsite ~ 1e11)
    nu_p: float = 0.25
    E_w: float = 2.06e11        # super 13Cr steel
    nu_w: float = 0.3


@dataclass(frozen=True)
class DemNumerics:
    dt: float = 2e-6            # DEM time step (s)
    steps: int = 0              # DEM steps of a DEM-only run (0: end_time / dt)
    end_time: float = 0.2       # simulated time of a DEM-only run (s), when steps = 0
    skin: float = 1e-3          # neighbour skin (m): larger skin, fewer mesh neighbour rebuilds
    bin_size: float = 4e-3      # neighbour bin (m); 0: LIGGGHTS' default, half the cut-off (d + skin). The wall
                                # meshes' neighbour lists visit every bin a triangle overlaps at each rebuild:
                                # 4 mm bins make a dilute release (the paper's) ~6x cheaper than the default
                                # with identical results; dense packings want the default
    gravity: tuple[float, float, float] = (0.0, -9.81, 0.0)  # m/s2; the axis z is horizontal by default
    coupling_every: int = 20    # CFD step / DEM step (the paper: 4e-5 / 2e-6)
    write_every: int = 5000     # DEM steps between restart / table writes
    thermo_every: int = 1000
    vtk_every: int = 1000       # DEM steps between particle VTK frames (DEM/post/vtk/particles.pvd)
    processors: str = "* * *"   # LIGGGHTS processor grid (x y z)

    @property
    def n_steps(self) -> int:
        return self.steps if self.steps > 0 else int(round(self.end_time / self.dt))


@dataclass(frozen=True)
class Release:
    mode: str = "layers"        # layers (the paper's two layers I, J) | feed (continuous, layer F)
    seed: int = 1               # member's seed: positions (layers) and LIGGGHTS insertion (feed)
    distance: float = 0.300     # layer I plane upstream of the reducing wall (m)
    layer_gap: float = 5e-5     # surface gap between layer I and layer J (m)
    n_per_layer: int = 60       # particles per layer ...
    n_spread: int = 5           # ... +- this, drawn from the seed
    plane_width: float = 0.010  # virtual plane, tangential side (m)
    plane_height: float = 0.003 # virtual plane, radial side (m)
    wall_gap: float = 0.5e-3    # clearance of the plane from the upstream wall (m)
    speed: float = -1.0         # launch speed along +z (m/s); < 0: the local liquid velocity
    velocity_file: str = ""     # per-particle velocities "id vx vy vz" (e.g. sampled CFD), overrides speed
    concentration: float = 50.0 # feed: solids concentration (kg/m3; the experiment's 50)
    feed_length: float = 0.005  # feed: axial length of the insertion slab (m)
    arrival_factor: float = 0.0 # layers: > 0 ends the run at this multiple of the slowest particle's travel time
                                # from its release to the reducing wall (dem.end_time and dem.steps are then
                                # not used): runs long enough for the release at every velocity


@dataclass(frozen=True)
class Recorders:
    collision_distance: float = 0.005   # record pair contacts within this distance of the reducing wall (m)
    snapshot_distance: float = 0.005    # snapshot particles within this distance of the reducing wall (m)
    snapshot_every: int = 10            # ... every N DEM steps (0: no snapshots)
    table_format: str = "csv"           # the event tables at the end of the coupled step: csv (as recorded) |
                                        # parquet (converted, docs/event-tables.md: a feed's tables)
    snapshots_kept: str = "all"         # parquet: all | near-impacts (only the rows the analysis reads)


@dataclass(frozen=True)
class WetContacts:
    """The liquid film between a particle and a wall or another particle (docs/wet-contacts.md)."""
    model: str = "none"         # none (the paper's dry contacts) | lubrication (demCore::Lubrication)
    roughness: float = 3e-6     # gap (m) between the mean surfaces when the asperities touch, where the dry
                                # Hertz contact begins: the film is the contact gap plus it thick (sintered
                                # proppant: ~1 % of the radius)
    outer_cutoff: float = 2.0   # gap in radii (pairs: reduced radii) up to which the film force acts in full;
                                # it fades linearly to zero at twice that gap
    pairs: bool = True          # also between particles (the leading squeeze-film term)
    stokes_drag: bool = False   # DEM-only runs: the liquid at rest drags every particle with Stokes' 6 pi mu a v
                                # (validation set-ups); coupled runs take the drag from the coupling instead


@dataclass(frozen=True)
class DemSpec:
    particles: Particles
    materials: Materials
    dem: DemNumerics
    release: Release
    recorders: Recorders
    wet: WetContacts = WetContacts()

    @property
    def rayleigh_time(self) -> float:
        return rayleigh_time(self.particles, self.materials)


def rayleigh_time(p: Particles, m: Materials) -> float:
    """Eq. 34: dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))."""
    G = m.E_p / (2 * (1 + m.nu_p))
    return math.pi * p.radius * math.sqrt(p.rho / G) / (0.1631 * m.nu_p + 0.8766)


def hertz_contact_time(spec: DemSpec, speed: float) -> float:
    """Elastic Hertz contact duration of a particle-wall impact at speed (s): 2.87 (m^2 / (R E*^2 v))^(1/5)."""
    p, m = spec.particles, spec.materials
    e_star = 1.0 / ((1 - m.nu_p**2) / m.E_p + (1 - m.nu_w**2) / m.E_w)
    return 2.87 * (p.mass**2 / (p.radius * e_star**2 * max(speed, 1e-12))) ** 0.2


def _vector(section: Section, key: str, default: tuple[float, float, float]) -> tuple[float, float, float]:
    value = section.table.get(key, list(default))
    if (not isinstance(value, (list, tuple)) or len(value) != 3
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)):
        raise CaseError(f"{section.source}: {section.name}.{key} = {value!r} must be three finite numbers [gx, gy, gz]")
    return (float(value[0]), float(value[1]), float(value[2]))


def _processors(section: Section, key: str, default: str) -> str:
    value = section.table.get(key, default)
    words = str(value).split() if isinstance(value, str) else []
    if len(words) != 3 or not all(w == "*" or (w.isdigit() and int(w) >= 1) for w in words):
        raise CaseError(f"{section.source}: {section.name}.{key} = {value!r} is not a processor grid; "
                        "allowed: three words, each '*' or a positive integer, e.g. '* * *' or '1 2 1'")
    return " ".join(words)


def _velocity_file(s: Section, source: str) -> str:
    """release.velocity_file: a file name (relative ones from the case file's folder) that exists, or ''."""
    value = s.table.get("velocity_file", Release.velocity_file)
    if not isinstance(value, str):
        raise CaseError(f"{source}: release.velocity_file = {value!r} is not a file name; allowed: a string, "
                        "e.g. \"velocities.txt\"")
    if not value:
        return ""
    path = Path(value)
    if not path.is_absolute():
        path = Path(source).parent / path
    if not path.is_file():
        raise CaseError(f"{source}: release.velocity_file = {value!r}: {path} not found (a relative name is taken "
                        "from the case file's folder)")
    return str(path.resolve())


def parse_dem(raw: Mapping[str, Any], source: str = "case", geometry: Geometry | None = None) -> DemSpec:
    """Validate the DEM sections of a raw case mapping."""
    P, M, N, R, C = Particles(), Materials(), DemNumerics(), Release(), Recorders()
    s = Section(source, "particles", table_of(raw, "particles", source), {"d", "rho"})
    particles = Particles(d=s.number("d", P.d, lo=0.0, hi=0.1), rho=s.number("rho", P.rho, lo=0.0, hi=1e5))

    s = Section(source, "materials", table_of(raw, "materials", source), set(Materials.__dataclass_fields__))
    materials = Materials(
        e_pp=s.number("e_pp", M.e_pp, lo=0.0, hi=1.0), e_pw=s.number("e_pw", M.e_pw, lo=0.0, hi=1.0),
        mu_pp=s.number("mu_pp", M.mu_pp, lo=0.0, hi=10.0, lo_open=False),
        mu_pw=s.number("mu_pw", M.mu_pw, lo=0.0, hi=10.0, lo_open=False),
        mur_pp=s.number("mur_pp", M.mur_pp, lo=0.0, hi=10.0, lo_open=False),
        mur_pw=s.number("mur_pw", M.mur_pw, lo=0.0, hi=10.0, lo_open=False),
        E_p=s.number("E_p", M.E_p, lo=0.0, hi=1e13), nu_p=s.number("nu_p", M.nu_p, lo=-1.0, hi=0.5, hi_open=True),
        E_w=s.number("E_w", M.E_w, lo=0.0, hi=1e13), nu_w=s.number("nu_w", M.nu_w, lo=-1.0, hi=0.5, hi_open=True),
    )

    s = Section(source, "dem", table_of(raw, "dem", source), set(DemNumerics.__dataclass_fields__))
    numerics = DemNumerics(
        dt=s.number("dt", N.dt, lo=0.0, hi=1e-2),
        steps=s.integer("steps", N.steps, lo=0, hi=10**10),
        end_time=s.number("end_time", N.end_time, lo=0.0, hi=1e4),
        skin=s.number("skin", N.skin, lo=0.0, hi=0.1),
        bin_size=s.number("bin_size", N.bin_size, lo=0.0, hi=1.0, lo_open=False),
        gravity=_vector(s, "gravity", N.gravity),
        coupling_every=s.integer("coupling_every", N.coupling_every, lo=1, hi=100000),
        write_every=s.integer("write_every", N.write_every, lo=1, hi=10**9),
        thermo_every=s.integer("thermo_every", N.thermo_every, lo=1, hi=10**9),
        vtk_every=s.integer("vtk_every", N.vtk_every, lo=1, hi=2**31 - 2),
        processors=_processors(s, "processors", N.processors),
    )

    s = Section(source, "release", table_of(raw, "release", source), set(Release.__dataclass_fields__))
    release = Release(
        mode=s.choice("mode", R.mode, RELEASE_MODES),
        seed=s.integer("seed", R.seed, lo=0, hi=2**31 - 1),
        distance=s.number("distance", R.distance, lo=0.0, hi=100.0),
        layer_gap=s.number("layer_gap", R.layer_gap, lo=0.0, hi=0.1, lo_open=False),
        n_per_layer=s.integer("n_per_layer", R.n_per_layer, lo=1, hi=100000),
        n_spread=s.integer("n_spread", R.n_spread, lo=0, hi=100000),
        plane_width=s.number("plane_width", R.plane_width, lo=0.0, hi=10.0),
        plane_height=s.number("plane_height", R.plane_height, lo=0.0, hi=10.0),
        wall_gap=s.number("wall_gap", R.wall_gap, lo=0.0, hi=1.0, lo_open=False),
        speed=s.number("speed", R.speed, lo=None, hi=1000.0),
        velocity_file=_velocity_file(s, source),
        concentration=s.number("concentration", R.concentration, lo=0.0, hi=5000.0),
        feed_length=s.number("feed_length", R.feed_length, lo=0.0, hi=10.0),
        arrival_factor=s.number("arrival_factor", R.arrival_factor, lo=0.0, hi=100.0, lo_open=False),
    )
    if release.n_spread >= release.n_per_layer:
        raise CaseError(f"{source}: release.n_spread = {release.n_spread} must be smaller than release.n_per_layer "
                        f"= {release.n_per_layer}")

    s = Section(source, "recorders", table_of(raw, "recorders", source), set(Recorders.__dataclass_fields__))
    recorders = Recorders(
        collision_distance=s.number("collision_distance", C.collision_distance, lo=None, hi=100.0),
        snapshot_distance=s.number("snapshot_distance", C.snapshot_distance, lo=0.0, hi=100.0, lo_open=False),
        snapshot_every=s.integer("snapshot_every", C.snapshot_every, lo=0, hi=10**9),
        table_format=s.choice("table_format", C.table_format, TABLE_FORMS),
        snapshots_kept=s.choice("snapshots_kept", C.snapshots_kept, SNAPSHOTS_KEPT),
    )
    if recorders.snapshots_kept != "all" and recorders.table_format != "parquet":
        raise CaseError(f"{source}: recorders.snapshots_kept = {recorders.snapshots_kept!r} needs "
                        f"recorders.table_format = \"parquet\" (it is {recorders.table_format!r}); allowed with csv: all")

    W = WetContacts()
    s = Section(source, "wet", table_of(raw, "wet", source), set(WetContacts.__dataclass_fields__))
    wet = WetContacts(
        model=s.choice("model", W.model, WET_MODELS),
        roughness=s.number("roughness", W.roughness, lo=0.0, hi=particles.radius, lo_open=False, hi_open=True),
        outer_cutoff=s.number("outer_cutoff", W.outer_cutoff, lo=0.0, hi=100.0),
        pairs=s.switch("pairs", W.pairs),
        stokes_drag=s.switch("stokes_drag", W.stokes_drag),
    )

    spec = DemSpec(particles=particles, materials=materials, dem=numerics, release=release, recorders=recorders,
                   wet=wet)
    fraction = numerics.dt / spec.rayleigh_time
    if fraction > MAX_RAYLEIGH_FRACTION:
        raise CaseError(
            f"{source}: dem.dt = {numerics.dt:g} s is {100 * fraction:.1f} % of the Rayleigh time "
            f"{spec.rayleigh_time:.4g} s (Eq. 34, d = {particles.d:g} m, E_p = {materials.E_p:g} Pa); allowed: "
            f"dt <= {MAX_RAYLEIGH_FRACTION * spec.rayleigh_time:.4g} s ({100 * MAX_RAYLEIGH_FRACTION:g} %)")
    if geometry is not None and release.mode == "layers":
        if release.distance >= geometry.L1:
            raise CaseError(f"{source}: release.distance = {release.distance} must be smaller than geometry.L1 = "
                            f"{geometry.L1}; allowed: 0 < distance < L1")
        if release.plane_height + release.wall_gap + particles.d >= (geometry.D1 - geometry.D2) / 2 + geometry.D2 / 2:
            raise CaseError(f"{source}: release.plane_height = {release.plane_height} does not fit in the upstream pipe")
    return spec
