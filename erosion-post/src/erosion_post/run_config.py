"""run.json: the case parameters as run (SI units), validated once with clear errors."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping

import jsonschema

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
    #: the density the DEM integrated the particles with: rho + C_M rho_f with the liquid's added mass (run.json
    #: particles.dem_rho; rho without it, and for records that predate it). Their weight was rho V g.
    dem_rho: float | None = None

    @property
    def mass(self) -> float:
        return self.rho * math.pi * self.d**3 / 6.0

    @property
    def dem_mass(self) -> float:
        """The mass the DEM's forces accelerated (with the added mass, if any): what turns an impulse into a
        velocity change and sets the contact's Hertz time."""
        return (self.dem_rho or self.rho) * math.pi * self.d**3 / 6.0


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


#: the run.json contract, shared with the toolkit that writes it (contraction validates what it wrote against it)
SCHEMA_FILE = Path(__file__).with_name("data") / "run.schema.json"


@lru_cache(maxsize=1)
def run_schema() -> dict[str, Any]:
    return json.loads(SCHEMA_FILE.read_text())


def _range(schema: Mapping[str, Any]) -> str:
    lo_open = "exclusiveMinimum" in schema
    lo = schema.get("exclusiveMinimum", schema.get("minimum"))
    hi = schema.get("exclusiveMaximum", schema.get("maximum"))
    left, right = ("(" if lo_open else "["), (")" if "exclusiveMaximum" in schema else "]")
    return f"{left}{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}{right}"


def _message(error: jsonschema.ValidationError) -> str:
    """One line naming the key (dotted path) and what is wrong with it."""
    key = ".".join(str(p) for p in error.absolute_path)
    value, kind = error.instance, error.validator
    if kind == "required":
        missing = error.message.split("'")[1]
        return f"required key '{key + '.' if key else ''}{missing}' is missing"
    if kind in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        return f"key '{key}'={value:g} is out of range; allowed: {_range(error.schema)}"
    if kind in ("enum", "const"):
        allowed = error.validator_value if kind == "enum" else [error.validator_value]
        return f"key '{key}'={value!r} is not allowed; allowed: {', '.join(map(str, allowed))}"
    if kind == "type":
        wanted = error.validator_value if isinstance(error.validator_value, list) else [error.validator_value]
        words = {"number": "a finite number", "integer": "an integer", "string": "a string", "object": "an object",
                 "array": "a list", "null": "null"}
        return f"key '{key}' must be {' or '.join(words.get(w, w) for w in wanted)}, got {value!r}"
    return f"key '{key}': {error.message}"


def _non_finite(node: Any, key: str = "") -> str | None:
    """The dotted key of the first NaN or infinite number (JSON's NaN / Infinity), None without one."""
    if isinstance(node, float) and not math.isfinite(node):
        return key
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        if (found := _non_finite(v, f"{key}.{k}" if key else str(k))) is not None:
            return found
    return None


def check_run_record(data: Any, where: str = "run.json") -> None:
    """Validate a run.json record against the schema; InputError (one line: the file, the key) on the first
    problem, the one most relevant by jsonschema's ranking."""
    if (bad := _non_finite(data)) is not None:
        raise InputError(f"{where}: key '{bad}' must be a finite number, got {data_at(data, bad)!r}")
    error = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(run_schema()).iter_errors(data))
    if error is not None:
        raise InputError(f"{where}: {_message(error)}")
    g = data["geometry"]
    if g["D2"] >= g["D1"]:
        raise InputError(f"{where}: geometry.D2={g['D2']:g} must be smaller than geometry.D1={g['D1']:g}")


def data_at(data: Any, key: str) -> Any:
    for part in key.split("."):
        data = data[int(part)] if isinstance(data, list) else data[part]
    return data


def read_run_config(path: Path | str) -> RunConfig:
    """Read run.json and validate it against the schema (SCHEMA_FILE)."""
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
    check_run_record(data, str(path))
    g, f, m, rel = data["geometry"], data["fluid"], data["materials"], data["release"]
    snaps = data.get("snapshots") or {}
    gravity = (data["dem"].get("gravity") or [0.0, 0.0, 0.0])
    return RunConfig(
        case=data["case"],
        member=data["member"],
        geometry=Geometry(D1=float(g["D1"]), D2=float(g["D2"]), L1=float(g["L1"]), L2=float(g["L2"]),
                          z_step=float(g["z_step"])),
        fluid=Fluid(name=f["name"], rho=float(f["rho"]), mu=None if f.get("mu") is None else float(f["mu"]),
                    model=f["model"]),
        inlet_velocity=float(data["inlet_velocity"]),
        seed=int(data["seed"]),
        particles=Particles(d=float(data["particles"]["d"]), rho=float(data["particles"]["rho"]),
                            dem_rho=None if data["particles"].get("dem_rho") is None
                            else float(data["particles"]["dem_rho"])),
        materials=Materials(**{k: float(m[k]) for k in ("e_pp", "e_pw", "mu_pp", "mu_pw", "E_p", "nu_p", "E_w",
                                                         "nu_w")}),
        dem_dt=float(data["dem"]["dt"]),
        cfd_dt=float(data["cfd"]["dt"]),
        release=Release(mode=rel["mode"], distance=float(rel["distance"]),
                        layer_gap=None if rel.get("layer_gap") is None else float(rel["layer_gap"]),
                        n_particles=rel.get("n_particles")),
        concentration=(data.get("feed") or {}).get("concentration"),
        gravity=(float(gravity[0]), float(gravity[1]), float(gravity[2])),
        snapshots=Snapshots(distance=snaps.get("distance"), every=snaps.get("every")),
        versions=data.get("versions") or {},
    )
