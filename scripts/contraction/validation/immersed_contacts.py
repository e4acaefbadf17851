"""Validation of the wet-contact model (demCore::Lubrication) with the real demDriver in the contraction's walls:
one particle in a liquid at rest (DEM-only, ``wet.stokes_drag``: Stokes' drag 6 pi mu a v), or two.

    approach(...)          a sphere pushed onto the reducing wall by a constant force (an axial gravity): its
                           approach speed against the gap, against Brenner's quasi-steady v = F / (6 pi mu a lambda)
    immersed_impact(...)   a sphere launched normally onto the reducing wall: the effective restitution, the
                           normal speeds where the film acts in full (gap outer_cutoff radii; beyond it the film
                           force only fades out) out over in, at the impact Stokes number St = rho_p v d / (9 mu)
                           of the speed there
    pair_squeeze(...)      two spheres approaching head on, far from the walls, without drag: the closing speed
                           the pair film takes, against the film's impulse, and the pair's momentum
    restitution_curve(...) immersed impacts over a range of St (the liquid's viscosity varied at 1 m/s)

The trajectories come from the snapshots table (every DEM step within snapshot_distance of the reducing wall).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pandas as pd

from .. import ROOT
from ..config.caseconfig import Case, load_case
from ..files import save_figure
from ..steps.dem import Particle, render_dem, run_driver, single_impact
from .wet_contacts import (
    added_mass_stokes_number,
    approach_velocity,
    brenner_correction,
    impact_stokes_number,
    legendre_restitution,
    rough_sphere_restitution,
)

DEFAULT_CASE = ROOT / "cases" / "contraction" / "case.toml"

#: the set-up every run shares: no gravity unless asked, the wet model on with the liquid at rest, one rank
BASE_SET = ("dem.gravity=[0.0, 0.0, 0.0]", "wet.model='lubrication'", "wet.stokes_drag=true",
            "recorders.snapshot_every=1", "recorders.snapshot_distance=0.004", "dem.processors='1 1 1'")


def wet_case(*overrides: str, case_file: Path = DEFAULT_CASE) -> Case:
    return load_case(case_file, [*BASE_SET, *overrides])


def _track(run_dir: Path, particle_id: int = 1) -> pd.DataFrame:
    s = pd.read_csv(run_dir / "DEM" / "post" / "snapshots.csv")
    return s[s["id"] == particle_id].sort_values("step").reset_index(drop=True)


def wall_gap(case: Case, z: np.ndarray) -> np.ndarray:
    """Surface gap of a particle below the reducing wall (z = z_step, normal -z)."""
    assert case.dem is not None
    return case.geometry.z_step - np.asarray(z) - case.dem.particles.radius


# --------------------------------------------------------------------------------------- approach
@dataclass(frozen=True)
class Approach:
    gap_over_a: np.ndarray      # the film's thickness (mean surfaces: contact gap + roughness) / radius per step
    speed: np.ndarray           # approach speed (m/s)
    brenner: np.ndarray         # Brenner's quasi-steady speed at the same gaps
    force: float                # the constant force (N)
    mu: float


def approach(run_dir: Path, *, mu: float = 0.375, accel: float = 100.0, start_gap: float = 3.0,
             dt: float = 2e-6, np_: int = 1) -> Approach:
    """A sphere (layer I) starting at rest start_gap radii below the reducing wall, pushed onto it by the constant
    force m accel (gravity along +z): its speed against Brenner's quasi-steady speed at the film's thickness (the
    gap between the mean surfaces, the gap of Brenner's smooth sphere), down to the asperities' contact. Inertia
    is negligible when the response time m / (6 pi mu a) is short against the time the speed takes to change
    (accel = 100 m/s2 in the crosslinked liquid: < 0.5 % down to 0.05 radii)."""
    case = wet_case(f"fluid.mu={mu!r}", f"dem.dt={dt!r}", f"dem.gravity=[0.0, 0.0, {accel!r}]")
    assert case.dem is not None
    p = case.dem.particles
    a, rough = p.radius, case.dem.wet.roughness
    (x0, y0, _), = [q.x for q in single_impact(case.geometry, p, 90.0, 1.0, gap=start_gap * a)]
    z0 = case.geometry.z_step - a - start_gap * a
    particles = [Particle(1, "I", (x0, y0, z0), (0.0, 0.0, 0.0))]
    force = p.mass * accel
    # time to reach the asperities' contact: the quasi-steady speed integrated (with 20 % to spare)
    films = np.geomspace(rough, start_gap * a + rough, 400)
    t_end = 1.2 * np.trapezoid(1.0 / approach_velocity(force, mu, a, a + films), films)
    steps = int(t_end / dt)
    render_dem(case, run_dir, particles)
    run_driver(run_dir / "DEM", steps, np_, steps)
    tr = _track(run_dir)
    gap = wall_gap(case, tr["z"].to_numpy())
    speed = tr["vz"].to_numpy()
    keep = gap > 0
    film = gap[keep] + rough
    return Approach(film / a, speed[keep], approach_velocity(force, mu, a, a + film), force, mu)


# --------------------------------------------------------------------------------------- added mass
@dataclass(frozen=True)
class StartFromRest:
    t: np.ndarray               # time (s)
    speed: np.ndarray           # speed along the push (m/s)
    theory: np.ndarray          # v = F / (6 pi mu a) (1 - exp(-t / tau)), tau = the DEM's mass / (6 pi mu a)
    without_added_mass: np.ndarray   # the same with tau = m / (6 pi mu a)
    terminal: float             # F / (6 pi mu a)
    tau: float                  # the DEM's mass / (6 pi mu a)


def start_from_rest(run_dir: Path, *, mu: float = 0.026, accel: float = 100.0, start_gap: float = 11.0,
                    dt: float = 2e-6, extra: Sequence[str] = ()) -> StartFromRest:
    """A sphere starting from rest start_gap radii below the reducing wall, pushed towards it by its weight
    m accel (gravity along +z) through the liquid at rest, against Stokes' drag: away from the wall (gaps > 2
    outer_cutoff radii, no film) v = F / (6 pi mu a) (1 - exp(-t / tau)) with tau the DEM's mass (with the added
    mass, coupling.added_mass, rho_i V; without it m) over 6 pi mu a. Run for three response times."""
    case = wet_case(f"fluid.mu={mu!r}", f"dem.dt={dt!r}", f"dem.gravity=[0.0, 0.0, {accel!r}]", *extra)
    assert case.dem is not None
    p, wet = case.dem.particles, case.dem.wet
    a = p.radius
    (x0, y0, _), = [q.x for q in single_impact(case.geometry, p, 90.0, 1.0, gap=start_gap * a)]
    z0 = case.geometry.z_step - a - start_gap * a
    gamma = 6 * math.pi * mu * a
    tau = p.mass * case.inertial_density / p.rho / gamma
    steps = int(3 * tau / dt)
    render_dem(case, run_dir, [Particle(1, "I", (x0, y0, z0), (0.0, 0.0, 0.0))])
    run_driver(run_dir / "DEM", steps, 1, steps)
    tr = _track(run_dir)
    far = wall_gap(case, tr["z"].to_numpy()) > 2.2 * wet.outer_cutoff * a
    t = tr["step"].to_numpy()[far] * dt
    terminal = p.mass * accel / gamma
    return StartFromRest(t, tr["vz"].to_numpy()[far], terminal * (1 - np.exp(-t / tau)),
                         terminal * (1 - np.exp(-t * gamma / p.mass)), terminal, tau)


# --------------------------------------------------------------------------------------- impacts
@dataclass(frozen=True)
class ImmersedImpact:
    stokes: float           # St of the approach speed where the film begins
    restitution: float      # out over in at that gap (0: no rebound through it)
    v_in: float
    v_out: float
    mu: float
    min_gap_over_a: float   # closest approach (negative: overlap, a dry contact)


def _crossing(gap: np.ndarray, v: np.ndarray, level: float, inward: bool) -> float | None:
    """Speed where the gap passes level, inwards (first) or outwards (first after the closest approach),
    interpolated linearly between the two steps around it."""
    k_min = int(np.argmin(gap))
    idx = range(0, k_min) if inward else range(k_min, len(gap) - 1)
    for k in idx:
        g0, g1 = gap[k], gap[k + 1]
        if (inward and g0 >= level > g1) or (not inward and g0 < level <= g1):
            f = (level - g0) / (g1 - g0)
            return float(v[k] + f * (v[k + 1] - v[k]))
    return None


class UndecidedRebound(RuntimeError):
    """The run ended before the rebound was decided (the particle neither crossed the film's edge nor provably
    stopped short of it)."""


def rebound_speed(gap: np.ndarray, v: np.ndarray, level: float, tau: float, a: float) -> float | None:
    """The outward speed where the gap (radii) passes level after the closest approach; 0 when the particle
    provably cannot reach it: out of contact, with no force but the liquid's (no gravity) and the contact's, which
    returns at most the speed it meets the wall with, it can travel at most s tau further, s its speed (Stokes' drag
    alone; the film only adds resistance); None when the track ends before either is decided. v is the velocity
    towards the wall (positive inwards)."""
    out = _crossing(gap, v, level, inward=False)
    if out is not None:
        return -out
    g_end, s_end = float(gap[-1]), abs(float(v[-1]))
    if g_end > 0 and g_end + s_end * tau / a < level:
        return 0.0
    return None


def immersed_impact(run_dir: Path, *, mu: float, speed: float = 1.0, e_pw: float | None = None,
                    dt: float = 2.5e-7, extra: Sequence[str] = (), max_extensions: int = 5) -> ImmersedImpact:
    """A sphere launched normally onto the reducing wall from 10 % beyond the film's reach (gap 2.2 x
    outer_cutoff radii) in a liquid of viscosity mu at rest; the restitution is the normal speed leaving over that
    entering where the film acts in full (gap outer_cutoff radii). dt = 2.5e-7 s resolves the Hertz contact
    (~100 steps).

    A slow rebound near the threshold takes many response times to cross the edge: the run is sized for a
    rebound at about a tenth of the launch speed and run again, twice as long each time, until the rebound is decided
    (rebound_speed), at most max_extensions times; then UndecidedRebound."""
    sets = [f"fluid.mu={mu!r}", f"dem.dt={dt!r}", *extra]
    if e_pw is not None:
        sets.append(f"materials.e_pw={e_pw!r}")
    case = wet_case(*sets)
    assert case.dem is not None
    p, wet = case.dem.particles, case.dem.wet
    a = p.radius
    edge = 2 * wet.outer_cutoff
    particles = single_impact(case.geometry, p, 90.0, speed, gap=1.1 * edge * a)
    # out and back through the film, with the Stokes drag on the way: 3 x the ballistic time, at most 2 x the
    # time the drag alone takes to stop it
    tau = p.mass * case.inertial_density / p.rho / (6 * math.pi * mu * a)     # with the added mass, if any
    t_end = min(3 * 2 * 1.1 * edge * a / speed + 2e-4, 2.0 * 3 * tau + 2 * 1.1 * edge * a / speed)
    steps = max(1000, int(t_end / dt))
    # without the drag, or with a body force, nothing bounds the travel: only crossing the edge decides
    tau_bound = tau if wet.stokes_drag and not any(case.dem.dem.gravity) else math.inf
    for _ in range(max_extensions + 1):
        render_dem(case, run_dir, particles)
        run_driver(run_dir / "DEM", steps, 1, steps)
        tr = _track(run_dir)
        gap = wall_gap(case, tr["z"].to_numpy()) / a
        v = tr["vz"].to_numpy()
        v_in = _crossing(gap, v, wet.outer_cutoff, inward=True)
        if v_in is None:
            # stopped by the drag before the film: St of the launch speed is far below any rebound
            v_in, v_out = 0.0, 0.0
            break
        v_out = rebound_speed(gap, v, wet.outer_cutoff, tau_bound, a)
        if v_out is not None:
            break
        steps *= 2
    else:
        raise UndecidedRebound(f"immersed impact in {run_dir} (mu = {mu:g} Pa s): the rebound is not decided "
                               f"after {steps // 2} steps")
    e = max(0.0, v_out / v_in) if v_in > 0 else 0.0
    st = float(impact_stokes_number(p.rho, max(v_in, 1e-30), p.d, mu))
    return ImmersedImpact(st, e, v_in, v_out, mu, float(gap.min()))


def viscosity_for_stokes(stokes: float, *, rho_p: float, d: float, speed: float) -> float:
    """The viscosity that makes St = rho_p v d / (9 mu)."""
    return rho_p * speed * d / (9.0 * stokes)


def restitution_curve(work_dir: Path, stokes: Sequence[float], *, e_pw: float | None = None,
                      speed: float = 1.0, extra: Sequence[str] = ()) -> pd.DataFrame:
    """Immersed impacts at the launch Stokes numbers (viscosity varied at the given speed); with the dry
    restitution of the same set-up (no liquid: wet.model = none, no drag) as e_dry. Columns: St (at the film's
    edge), St_star (the same impact's St* with the liquid's added mass, the variable of Legendre et al.'s fit),
    added_mass (the run's coupling.added_mass, C_M), St_dem (the Stokes number of the DEM's inertia: St, with
    the added mass St (rho_p + C_M rho_f) / rho_p), e, e_dry, legendre (the fit at St*, the experiments'
    variable), rough_sphere (the rigid rough sphere's theory at St_dem, with the case's roughness, measured where
    e is),
    rough_sphere_added_mass (the same theory for a sphere carrying the added mass of a sphere, C_M = 1/2: at
    St*), v_in, v_out, mu, min_gap_over_a, roughness_over_a, measured_at (radii)."""
    probe = wet_case(*extra)
    assert probe.dem is not None
    p, wet, rho_f = probe.dem.particles, probe.dem.wet, probe.fluid.rho
    inertia = probe.inertial_density / p.rho
    dry = dry_restitution(work_dir / "dry", e_pw=e_pw, speed=speed, extra=extra)
    rows = []
    for st in stokes:
        mu = viscosity_for_stokes(st, rho_p=p.rho, d=p.d, speed=speed)
        r = immersed_impact(work_dir / f"St{st:g}", mu=mu, speed=speed, e_pw=e_pw, extra=extra)
        st_in = max(r.stokes, 1e-9)
        st_star = float(added_mass_stokes_number(p.rho, rho_f, max(r.v_in, 1e-30), p.d, mu))
        theory = {"roughness_over_a": wet.roughness / p.radius, "measured_at": wet.outer_cutoff}
        rows.append({"St_launch": st, "St": r.stokes, "St_star": st_star, "added_mass": probe.coupling.added_mass,
                     "St_dem": r.stokes * inertia, "e": r.restitution, "e_dry": dry,
                     "legendre": float(legendre_restitution(max(st_star, 1e-9), dry)),
                     "rough_sphere": float(rough_sphere_restitution(max(st_in * inertia, 1e-9), dry, **theory)),
                     "rough_sphere_added_mass": float(rough_sphere_restitution(max(st_star, 1e-9), dry, **theory)),
                     "v_in": r.v_in, "v_out": r.v_out, "mu": r.mu, "min_gap_over_a": r.min_gap_over_a, **theory})
    return pd.DataFrame(rows)


def dry_restitution(run_dir: Path, *, e_pw: float | None = None, speed: float = 1.0, dt: float = 2.5e-7,
                    extra: Sequence[str] = ()) -> float:
    """The same normal impact without liquid (wet.model = none, no drag): the dry model's own restitution (with
    the extra settings of the wet runs, e.g. the added mass's DEM density, whose contact keeps e_pw)."""
    sets = [*extra, "wet.model='none'", "wet.stokes_drag=false", f"dem.dt={dt!r}"]
    if e_pw is not None:
        sets.append(f"materials.e_pw={e_pw!r}")
    case = wet_case(*sets)
    assert case.dem is not None
    a = case.dem.particles.radius
    particles = single_impact(case.geometry, case.dem.particles, 90.0, speed, gap=0.5 * a)
    steps = int(3 * 0.5 * a / speed / dt) + 2000
    render_dem(case, run_dir, particles)
    run_driver(run_dir / "DEM", steps, 1, steps)
    tr = _track(run_dir)
    return float(-tr["vz"].iloc[-1] / speed)


# --------------------------------------------------------------------------------------- pairs
@dataclass(frozen=True)
class PairSqueeze:
    closing_in: float          # closing speed before the film (m/s)
    closing_at_contact: float  # at the first step in contact (or the closest approach)
    expected_loss: float       # the film's impulse over the reduced mass (explicit estimate)
    momentum_drift: float      # |sum of m v| change over the run relative to m |v_i|
    track: pd.DataFrame


def power_law_pair_closing(v0: float, *, K: float, n: float, mu_min: float, mu_max: float, a: float, m: float,
                           roughness: float, outer_cutoff: float, gap0: float) -> float:
    """The closing speed two equal spheres keep at contact in a power-law liquid, from the film's equation of
    motion integrated over the gap (m* dV/dh = c(V, h), c = 6 pi mu a*^2 w(h) / (h + h_r)), the film viscosity
    K g^(n-1) clipped, at the shear rate g = (27/16) sqrt(2/3) V sqrt(a*/delta)/delta of the squeeze film."""
    from scipy.integrate import solve_ivp

    a_star, m_star = a / 2, m / 2
    full = outer_cutoff * a_star

    def rhs(h: float, y: np.ndarray) -> list[float]:
        v = max(float(y[0]), 0.0)
        delta = h + roughness
        w = 1.0 if h <= full else max(0.0, (2 * full - h) / full)
        rate = 27 / 16 * math.sqrt(2 / 3) * v * math.sqrt(a_star / delta) / delta
        mu = min(max(K * rate ** (n - 1) if rate > 0 else mu_max, mu_min), mu_max)
        return [6 * math.pi * mu * a_star**2 * w / delta / m_star]

    sol = solve_ivp(rhs, (gap0, 0.0), [v0], rtol=1e-10, atol=1e-12, max_step=roughness / 4)
    return float(sol.y[0, -1])


def pair_film_loss(mu: float, a: float, m: float, roughness: float, outer_cutoff: float) -> float:
    """Closing speed two equal spheres lose through the pair film before they touch (explicit, the speed
    changing little, from beyond the film's reach): m* dv = -c dh with c = 6 pi mu a*^2 / (h + r) (h the contact
    gap, r the roughness) gives 6 pi mu a*^2 / m* (ln((F + r) / r) + (2F + r) / F ln((2F + r) / (F + r)) - 1),
    F = outer_cutoff a*, a* = a/2, m* = m/2 (the second and third terms: the linear fade from F to 2F)."""
    a_star, m_star = a / 2, m / 2
    F, r = outer_cutoff * a_star, roughness
    film = math.log((F + r) / r) + (2 * F + r) / F * math.log((2 * F + r) / (F + r)) - 1.0
    return 6 * math.pi * mu * a_star**2 / m_star * film


def pair_squeeze(run_dir: Path, *, mu: float = 0.01, speed: float = 0.5, np_: int = 1,
                 dt: float = 2.5e-7, extra: Sequence[str] = ()) -> PairSqueeze:
    """Two spheres (I, J) approaching head on along x at +-speed on the pipe axis 5 mm upstream of the step
    (13 mm from the nearest wall), no drag: the film (and then the dry contact) between them only. On 2 ranks
    (processors 2 1 1, split at x = 0) the pair straddles the ranks. They start 10 % beyond the film's reach."""
    liquid = [f"fluid.mu={mu!r}"] if not any(e.startswith("fluid.") for e in extra) else []
    case = wet_case(*liquid, f"dem.dt={dt!r}", "wet.stokes_drag=false",
                    f"dem.processors='{np_} 1 1'", "recorders.snapshot_distance=0.02", *extra)
    assert case.dem is not None
    p = case.dem.particles
    a, wet = p.radius, case.dem.wet
    # start 10 % beyond the film's reach (twice outer_cutoff reduced radii, a* = a/2)
    gap0 = 1.1 * 2 * wet.outer_cutoff * a / 2
    z = case.geometry.z_step - 0.005
    particles = [Particle(1, "I", (-(a + gap0 / 2), 0.0, z), (speed, 0.0, 0.0)),
                 Particle(2, "J", (a + gap0 / 2, 0.0, z), (-speed, 0.0, 0.0))]
    # through the film and the contact and back out
    steps = int(3 * gap0 / (2 * speed) / dt) + 2000
    render_dem(case, run_dir, particles)
    run_driver(run_dir / "DEM", steps, np_, steps)
    i, j = _track(run_dir, 1), _track(run_dir, 2)
    gap = (j["x"] - i["x"]).to_numpy() - p.d
    closing = (i["vx"] - j["vx"]).to_numpy()
    k = int(np.argmax(gap <= 0)) if np.any(gap <= 0) else int(np.argmin(gap))
    mom = p.mass * (i["vx"].to_numpy() + j["vx"].to_numpy())
    return PairSqueeze(float(closing[0]), float(closing[k]),
                       pair_film_loss(mu, p.radius, p.mass, wet.roughness, wet.outer_cutoff),
                       float(np.max(np.abs(mom - mom[0])) / (p.mass * speed)),
                       pd.DataFrame({"step": i["step"], "gap": gap, "closing": closing,
                                     "vx_i": i["vx"], "vx_j": j["vx"]}))


# --------------------------------------------------------------------------------------- figure
#: the launch Stokes numbers of the validation (a 1-2-5 series, dense across the rebound threshold of both dry
#: restitutions) and of the figure's curves
TEST_STOKES = (1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 22.0, 25.0, 28.0, 30.0, 32.0, 35.0, 40.0, 50.0, 100.0, 200.0,
               500.0, 1000.0)
FIGURE_STOKES = (1.0, 2.0, 5.0, 10.0, 15.0, 17.0, 20.0, 22.0, 25.0, 28.0, 30.0, 32.0, 35.0, 40.0, 45.0, 50.0,
                 70.0, 100.0, 200.0, 500.0, 1000.0)


def restitution_figure(curves: dict[str, pd.DataFrame], path: Path) -> Path:
    """e against St for each curve (label -> restitution_curve table): the measured points and the rigid rough
    sphere's theory at the DEM's inertia (dashed), and per dry restitution the Legendre et al. fit with its +-0.1
    band, evaluated at the same impact's St* (with the added mass); written to path (PNG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.8), dpi=150)
    st = np.geomspace(1.0, 2000.0, 300)
    fits: set[float] = set()
    for (label, df), colour in zip(curves.items(), ("tab:blue", "tab:red", "tab:green", "tab:purple")):
        e_dry = float(df["e_dry"].iloc[0])
        # St* / St = 1 + rho_f / (2 rho_p) and the DEM's inertia over rho_p V, the same for every impact of a curve
        star = float((df["St_star"] / df["St"]).median())
        inertia = float((df["St_dem"] / df["St"]).median())
        if round(e_dry, 2) not in fits:
            fits.add(round(e_dry, 2))
            fit = legendre_restitution(star * st, e_dry)
            ax.plot(st, fit, color=colour, lw=1.2,
                    label=f"Legendre et al. 2006 at St* = {star:.2f} St, e_dry = {e_dry:.2f}")
            ax.fill_between(st, fit - 0.1, fit + 0.1, color=colour, alpha=0.12, lw=0)
        geometry = {"roughness_over_a": float(df["roughness_over_a"].iloc[0]),
                    "measured_at": float(df["measured_at"].iloc[0])}
        ax.plot(st, rough_sphere_restitution(inertia * st, e_dry, **geometry), color=colour, lw=1.0, ls="--",
                label=f"rigid rough sphere (theory), {label}")
        shown = df[df["St"] > 0.5]
        ax.plot(shown["St"], shown["e"], "o", color=colour, ms=5, label=f"toolkit, {label}")
    ax.set_xscale("log")
    ax.set_xlim(1.0, 2000.0)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("impact Stokes number St = rho_p v d / (9 mu)")
    ax.set_ylabel("effective restitution e")
    ax.set_title("Immersed normal impacts on the reducing wall (DEM, wet contacts)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    return save_figure(fig, path)


def approach_figure(result: Approach, path: Path) -> Path:
    """The approach speed against the gap, with Brenner's quasi-steady speed and the free Stokes speed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.5), dpi=150)
    g = result.gap_over_a
    keep = g >= 0.02
    ax.loglog(g[keep][::50], result.speed[keep][::50], "o", ms=3, label="toolkit (DEM, wet contacts)")
    ax.loglog(g[keep], result.brenner[keep], "-", lw=1.2, label="Brenner 1961, F / (6 pi mu a lambda)")
    stokes = result.brenner[keep] * brenner_correction(1.0 + g[keep])
    ax.loglog(g[keep], stokes, ":", lw=1.2, label="Stokes, no wall: F / (6 pi mu a)")
    ax.set_xlabel("film thickness (contact gap + roughness) / radius")
    ax.set_ylabel("approach speed (m/s)")
    ax.set_title(f"Sphere pushed onto the reducing wall, mu = {result.mu:g} Pa s")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return save_figure(fig, path)


def write_validation(out: Path) -> dict[str, Any]:
    """Run the three validations into out/ (runs/, CSVs, approach.png, restitution.png); returns a summary."""
    out.mkdir(parents=True, exist_ok=True)
    work = out / "runs"
    ap = approach(work / "approach")
    pd.DataFrame({"gap_over_a": ap.gap_over_a, "speed": ap.speed, "brenner": ap.brenner}).iloc[::20].to_csv(
        out / "approach.csv", index=False, float_format="%.9g")
    approach_figure(ap, out / "approach.png")
    curves = {"e_pw = 0.36 (the paper's wall)": restitution_curve(work / "e0.36", FIGURE_STOKES),
              "e_pw = 0.97 (the experiments' glass, steel)": restitution_curve(work / "e0.97", FIGURE_STOKES,
                                                                               e_pw=0.97),
              "e_pw = 0.36, added mass C_M = 0.5": restitution_curve(work / "e0.36-added-mass", FIGURE_STOKES,
                                                                     extra=("coupling.added_mass=0.5",))}
    for (label, df), name in zip(curves.items(), ("e0.36", "e0.97", "e0.36-added-mass")):
        df.assign(curve=label).to_csv(out / f"restitution_{name}.csv", index=False, float_format="%.6g")
    restitution_figure(curves, out / "restitution.png")
    pair = pair_squeeze(work / "pair")
    in_band = ((ap.gap_over_a >= 0.05) & (ap.gap_over_a <= 2.0))
    return {
        "approach_max_error": float(np.max(np.abs(ap.speed[in_band] / ap.brenner[in_band] - 1))),
        "restitution_max_error_St_ge_20": {label: float((df[df["St"] >= 20]["e"] - df[df["St"] >= 20]["legendre"])
                                                        .abs().max()) for label, df in curves.items()},
        "restitution_max_error_from_theory": {label: float((df["e"] - df["rough_sphere"]).abs().max())
                                              for label, df in curves.items()},
        "pair_loss": {"measured": pair.closing_in - pair.closing_at_contact, "film_impulse": pair.expected_loss},
        "pair_momentum_drift": pair.momentum_drift,
    }
