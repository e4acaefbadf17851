"""run.json: the case parameters as run (SI units), validated once with clear errors."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from erosion_post.errors import InputError


@dataclass(frozen=True)
class Geometry:
    D1: float
    D2: float
    L1: float
    L2: float
    z_step: float

    @property
    def r_inner(self) -> float:
        """Radius of the inner edge of the reducing wall (= D2/2)."""
        return self.D2 / 2.0

    @property
    def annulus_width(self) -> float:
        return (self.D1 - self.D2) / 2.0


@dataclass(frozen=True)
class Fluid:
    name: str
    rho: float
    mu: float | None        # dynamic viscosity (Pa s); None for a non-Newtonian (powerLaw) fluid
    model: str


@dataclass(frozen=True)
class Particles:
    d: float
    rho: float

    @property
    def mass(self) -> float:
        return self.rho * math.pi * self.d**3 / 6.0


@dataclass(frozen=True)
class Materials:
    e_pp: float
    e_pw: float
    mu_pp: float
    mu_pw: float
    E_p: float
    nu_p: float
    E_w: float
    nu_w: float


@dataclass(frozen=True)
class Release:
    mode: str
    distance: float
    layer_gap: float | None = None
    n_particles: int | None = None


@dataclass(frozen=True)
class Snapshots:
    distance: float | None = None
    every: int | None = None


@dataclass(frozen=True)
class RunConfig:
    case: str
    member: str
    geometry: Geometry
    fluid: Fluid
    inlet_velocity: float
    seed: int
    particles: Particles
    materials: Materials
    dem_dt: float
    cfd_dt: float
    release: Release
    concentration: float | None = None
    snapshots: Snapshots = field(default_factory=Snapshots)
    versions: dict[str, Any] = field(default_factory=dict)
    gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)   # dem.gravity, m/s2 (absent: none)

    @property
    def snapshot_interval(self) -> float | None:
        """Time between snapshots from run.json (snapshots.every x dem.dt), when given."""
        if self.snapshots.every is None:
            return None
        return self.snapshots.every * self.dem_dt

    @property
    def flow_rate(self) -> float:
        """Liquid volume flow rate through the upstream pipe, m3/s."""
        return self.inlet_velocity * math.pi * self.geometry.D1**2 / 4.0


class _Reader:
    """Typed access to nested keys with one-line errors naming file and key."""

    def __init__(self, path: Path, data: dict[str, Any]) -> None:
        self.path = path
        self.data = data

    def raw(self, key: str, *, required: bool = True) -> Any:
        node: Any = self.data
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                if required:
                    raise InputError(f"{self.path}: required key '{key}' is missing")
                return None
            node = node[part]
        return node

    def text(self, key: str, allowed: tuple[str, ...] | None = None) -> str:
        value = self.raw(key)
        if not isinstance(value, str) or not value:
            raise InputError(f"{self.path}: key '{key}' must be a non-empty string, got {value!r}")
        if allowed is not None and value not in allowed:
            raise InputError(f"{self.path}: key '{key}'={value!r} is not allowed; allowed: {', '.join(allowed)}")
        return value

    def number(
        self, key: str, *, lo: float | None = None, hi: float | None = None, lo_open: bool = False,
        required: bool = True,
    ) -> float | None:
        value = self.raw(key, required=required)
        if value is None and not required:
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise InputError(f"{self.path}: key '{key}' must be a finite number, got {value!r}")
        value = float(value)
        below = lo is not None and (value <= lo if lo_open else value < lo)
        above = hi is not None and value > hi
        if below or above:
            left = "(" if lo_open else "["
            raise InputError(
                f"{self.path}: key '{key}'={value:g} is out of range; allowed: "
                f"{left}{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}]"
            )
        return value

    def integer(self, key: str, *, lo: int | None = None, required: bool = True) -> int | None:
        value = self.raw(key, required=required)
        if value is None and not required:
            return None
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(f"{self.path}: key '{key}' must be an integer, got {value!r}")
        if lo is not None and value < lo:
            raise InputError(f"{self.path}: key '{key}'={value} is out of range; allowed: >= {lo}")
        return value


def _gravity(r: "_Reader") -> tuple[float, float, float]:
    g = r.raw("dem.gravity", required=False)
    if g is None:
        return (0.0, 0.0, 0.0)
    if (not isinstance(g, list) or len(g) != 3
            or not all(isinstance(c, (int, float)) and not isinstance(c, bool) and math.isfinite(c) for c in g)):
        raise InputError(f"{r.path}: key 'dem.gravity' must be a list of three finite numbers, got {g!r}")
    return (float(g[0]), float(g[1]), float(g[2]))


def read_run_config(path: Path | str) -> RunConfig:
    """Read and validate run.json (see the run-directory contract in the README)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: file not found")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file (run.json is UTF-8 JSON)") from None
    if not text.strip():
        raise InputError(f"{path}: empty file")
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: line {exc.lineno}, column {exc.colno}: invalid JSON ({exc.msg})") from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: top level must be a JSON object")
    r = _Reader(path, data)
    pos = {"lo": 0.0, "lo_open": True}
    geometry = Geometry(
        D1=r.number("geometry.D1", **pos), D2=r.number("geometry.D2", **pos),
        L1=r.number("geometry.L1", **pos), L2=r.number("geometry.L2", **pos),
        z_step=r.number("geometry.z_step"),
    )
    if geometry.D2 >= geometry.D1:
        raise InputError(f"{path}: geometry.D2={geometry.D2:g} must be smaller than geometry.D1={geometry.D1:g}")
    materials = Materials(
        e_pp=r.number("materials.e_pp", lo=0.0, hi=1.0), e_pw=r.number("materials.e_pw", lo=0.0, hi=1.0),
        mu_pp=r.number("materials.mu_pp", lo=0.0), mu_pw=r.number("materials.mu_pw", lo=0.0),
        E_p=r.number("materials.E_p", **pos), nu_p=r.number("materials.nu_p", lo=-1.0, hi=0.5, lo_open=True),
        E_w=r.number("materials.E_w", **pos), nu_w=r.number("materials.nu_w", lo=-1.0, hi=0.5, lo_open=True),
    )
    mode = r.text("release.mode", allowed=("layers", "feed"))
    release = Release(
        mode=mode,
        distance=r.number("release.distance", **pos),
        layer_gap=r.number("release.layer_gap", lo=0.0, required=mode == "layers"),
        n_particles=r.integer("release.n_particles", lo=1, required=False),
    )
    snapshots = Snapshots()
    if r.raw("snapshots", required=False) is not None:
        snapshots = Snapshots(
            distance=r.number("snapshots.distance", required=False, **pos),
            every=r.integer("snapshots.every", lo=1, required=False),
        )
    versions = r.raw("versions", required=False) or {}
    if not isinstance(versions, dict):
        raise InputError(f"{path}: key 'versions' must be an object")
    return RunConfig(
        case=r.text("case"),
        member=r.text("member"),
        geometry=geometry,
        fluid=Fluid(
            name=r.text("fluid.name"), rho=r.number("fluid.rho", **pos),
            # a powerLaw fluid has no single viscosity (run.json's fluid.mu is null, K and n describe it)
            mu=r.number("fluid.mu", required=r.raw("fluid.model", required=False) != "powerLaw", **pos),
            model=r.text("fluid.model"),
        ),
        inlet_velocity=r.number("inlet_velocity", **pos),
        seed=r.integer("seed"),
        particles=Particles(d=r.number("particles.d", **pos), rho=r.number("particles.rho", **pos)),
        materials=materials,
        dem_dt=r.number("dem.dt", **pos),
        cfd_dt=r.number("cfd.dt", **pos),
        release=release,
        concentration=r.number("feed.concentration", required=False, **pos),
        gravity=_gravity(r),
        snapshots=snapshots,
        versions=versions,
    )
