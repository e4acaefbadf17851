"""The interference criterion (paper section 2.3, Eq. 23-26) and the Walton update of the
following particle (Eq. 8-17).

For each leader impact (layer I; layer F in feed mode) on the reducing wall at t_on:
1. the snapshot nearest in time at or before t_on, within a tolerance (default: one snapshot
   interval); the candidates' positions are advanced to t_on with their snapshot velocities;
2. the following particle j: the nearest follower-layer particle (layer J; any other F particle
   in feed mode) that is behind i, i.e. farther from the wall along the wall normal, found with one
   KD-tree over all snapshots (the snapshot index is a fourth coordinate far larger than the
   extent of the domain, so that neighbours never mix snapshots);
3. release time t_r, critical distance L_p = L_pr + L_pe, centre distance L, clustered = L < L_p;
4. for the pair, Walton's collision of i's rebound with j, the decay coefficients and the new
   impact angle of j.

Release time. The paper defines t_r as the time particle i needs, after the contact, to leave the
wall region in which j can still reach it (t_1 = t_e + t_r), and Eq. 24 states the condition on
the gaps j closes meanwhile. Taken with the measured gaps of the pair itself, Eq. 24-26 would make
the criterion circular (L_pr would be L minus about one diameter, never above L), so t_r is the
time i's rebound needs to move one release height h (default: one particle diameter) away from
the wall: t_r = h / v_iz', and the gaps closed during t_r are L_z = (v_jz + v_iz') t_r (meeting in
the normal direction) and L_y = (v_jy - v_iy') t_r (catching up along the line from j to i in the
wall plane). With h = d, L_z - d = v_jz t_r: the normal critical distance is what j travels during
the release. Ill-defined cases: a closing speed <= 0 (j never catches up in that direction)
closes no gap, so that term of Eq. 25 is 0; each bracket (L - d) of Eq. 25 is taken as max(L - d, 0)
(Eq. 25 assumes L >> d); i without a normal rebound has no release time (t_r NaN): it holds its place for its contact
(t_off - t_on), and L_pr is the gap j closes during that stay.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

from erosion_post.errors import InputError
from erosion_post.geometry import impact_angle, normal_component, tangential_part
from erosion_post.walton import SOLID_SPHERE_K, decay_coefficients, walton_collision

NORMAL_MODES = ("centreline", "contact")


@dataclass(frozen=True)
class InterferenceParams:
    d: float
    mass: float
    en: float
    et0: float
    mu: float
    K: float = SOLID_SPHERE_K
    release_height: float | None = None
    snapshot_tolerance: float | None = None
    neighbours: int = 16
    normal_mode: str = "centreline"

    def __post_init__(self) -> None:
        if self.normal_mode not in NORMAL_MODES:
            raise InputError(
                f"parameter collision_normal={self.normal_mode!r} is not allowed; allowed: {', '.join(NORMAL_MODES)}"
            )
        if self.neighbours < 1:
            raise InputError(f"parameter neighbours={self.neighbours!r} is out of range; allowed: >= 1")
        if self.release_height is not None and not self.release_height > 0:
            raise InputError(f"parameter release_height={self.release_height!r} is out of range; allowed: > 0")
        if self.snapshot_tolerance is not None and not self.snapshot_tolerance >= 0:
            raise InputError(f"parameter snapshot_tolerance={self.snapshot_tolerance!r} is out of range; allowed: >= 0")
        if not -1.0 <= self.et0 <= 1.0:
            raise InputError(f"parameter et0={self.et0!r} is out of range; allowed: [-1, 1]")

    @property
    def height(self) -> float:
        return self.d if self.release_height is None else self.release_height


@dataclass(frozen=True)
class Leaders:
    """Leader impacts: onset time, centre, unit wall normal into the fluid, rebound state, t_e."""

    ids: np.ndarray
    t_on: np.ndarray
    x: np.ndarray
    n: np.ndarray
    v_in: np.ndarray
    v_out: np.ndarray
    w_out: np.ndarray
    te: np.ndarray
    #: how long each leader stayed in contact (s): the time a leader that does not rebound holds its place
    stay: np.ndarray | None = None

    def subset(self, rows: np.ndarray) -> Leaders:
        """These leaders only (``rows`` into the arrays)."""
        return Leaders(ids=self.ids[rows], t_on=self.t_on[rows], x=self.x[rows], n=self.n[rows],
                       v_in=self.v_in[rows], v_out=self.v_out[rows], w_out=self.w_out[rows], te=self.te[rows],
                       stay=None if self.stay is None else self.stay[rows])


#: a leader rebounds when the normal velocity at the end of its first bounce is above this fraction of its
#: normal impact velocity; below it the liquid has taken the rebound (a restitution under 5 %, the dry e_pw is 0.36)
REBOUND_MIN_FRACTION = 0.05


def rebounds(vn_in: np.ndarray, vn_out: np.ndarray) -> np.ndarray:
    """Whether each leader rebounds (see REBOUND_MIN_FRACTION)."""
    return np.asarray(vn_out, dtype=float) > REBOUND_MIN_FRACTION * np.abs(np.asarray(vn_in, dtype=float))


# ---------------------------------------------------------------- snapshots and neighbour search


def snapshot_tolerance(times: np.ndarray, declared_interval: float | None) -> float:
    """Default tolerance between an impact and the snapshot used for it: one snapshot interval
    (from run.json when declared, else the median spacing of the snapshot times)."""
    if declared_interval is not None:
        return float(declared_interval)
    if times.size < 2:
        return 0.0
    return float(np.median(np.diff(times)))


def snapshot_at_or_before(times: np.ndarray, t_on: np.ndarray, tolerance: float) -> np.ndarray:
    """Index into the sorted unique ``times`` of the latest snapshot at or before each t_on, -1 when
    there is none within ``tolerance`` (a tiny slack of 1e-9 tolerance absorbs float rounding)."""
    idx = np.searchsorted(times, t_on * (1 + 1e-12) + 1e-15, side="right") - 1
    ok = idx >= 0
    lag = np.where(ok, t_on - times[np.maximum(idx, 0)], np.inf)
    ok &= lag <= tolerance * (1 + 1e-9) + 1e-15
    return np.where(ok, idx, -1)


def nearest_in_frames(points: np.ndarray, point_frames: np.ndarray, queries: np.ndarray, query_frames: np.ndarray,
                      k: int) -> np.ndarray:
    """Positions into ``points`` of the ``k`` nearest to each query among the points of the query's own frame,
    shape (queries, min(k, points)), ``len(points)`` where a frame has fewer: a KD-tree over the positions with the
    frame index as a fourth coordinate far larger than the domain, so that neighbours never mix frames."""
    extent = float(np.ptp(np.vstack([points, queries]), axis=0).max()) + 1.0
    scale = 10.0 * extent
    tree = cKDTree(np.column_stack([points, point_frames * scale]))
    k = min(k, len(points))
    _, pos = tree.query(np.column_stack([queries, query_frames * scale]), k=k, distance_upper_bound=0.5 * scale)
    return np.asarray(pos).reshape(len(queries), k)


def find_followers(
    leaders: Leaders, frame_of_leader: np.ndarray, snap: pd.DataFrame, frame_of_snap: np.ndarray,
    candidate: np.ndarray, lag: np.ndarray, neighbours: int,
) -> np.ndarray:
    """Row of ``snap`` holding the following particle of each leader (-1 when none).

    The follower is the nearest candidate particle (after advancing it by its velocity over ``lag``,
    the time from the snapshot to the impact) in the leader's snapshot that is not the leader and is
    behind it: (x_j - x_i).n > 0 with n the wall normal into the fluid.
    """
    result = np.full(leaders.ids.size, -1, dtype=np.int64)
    cand_rows = np.flatnonzero(candidate)
    active = np.flatnonzero(frame_of_leader >= 0)
    if cand_rows.size == 0 or active.size == 0:
        return result
    xyz = snap[["x", "y", "z"]].to_numpy(dtype=float)
    vel = snap[["vx", "vy", "vz"]].to_numpy(dtype=float)
    pos = nearest_in_frames(xyz[cand_rows], frame_of_snap[cand_rows], leaders.x[active], frame_of_leader[active],
                            neighbours)
    lead, slot = np.nonzero(pos < cand_rows.size)  # only the candidates the tree returned
    rows = cand_rows[pos[lead, slot]]
    leader = active[lead]
    ok = (frame_of_snap[rows] == frame_of_leader[leader]) & (snap["id"].to_numpy()[rows] != leaders.ids[leader])
    lead, rows, leader = lead[ok], rows[ok], leader[ok]
    sep = xyz[rows] + vel[rows] * lag[leader][:, None] - leaders.x[leader]
    behind = np.einsum("ij,ij->i", sep, leaders.n[leader]) > 0
    lead, rows, leader, sep = lead[behind], rows[behind], leader[behind], sep[behind]
    distance = np.einsum("ij,ij->i", sep, sep)
    order = np.lexsort((distance, lead))
    grouped = lead[order]                       # sorted: each leader's candidates together, nearest first
    first = np.flatnonzero(np.concatenate(([True], grouped[1:] != grouped[:-1]))) if grouped.size else grouped
    pick = order[first]
    result[leader[pick]] = rows[pick]
    return result


# ---------------------------------------------------------------- Eq. 23-26


def release_time(vn_out: np.ndarray, height: float, rebound: np.ndarray | None = None) -> np.ndarray:
    """t_r = h / v_iz': time for i's rebound to leave the wall region of height h (Eq. 24-25); NaN for a
    leader that does not rebound (no release time, never an arbitrarily large one)."""
    vn_out = np.asarray(vn_out, dtype=float)
    ok = vn_out > 0 if rebound is None else np.asarray(rebound, dtype=bool) & (vn_out > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(ok, height / vn_out, np.nan)


def closed_gap(closing_speed: np.ndarray, t_r: np.ndarray) -> np.ndarray:
    """Gap closed during the release, c t_r (Eq. 24); 0 when c <= 0 (j never catches up)."""
    with np.errstate(invalid="ignore"):
        return np.where(closing_speed > 0, closing_speed * t_r, 0.0)


def critical_distance_release(c_y: np.ndarray, c_z: np.ndarray, t_r: np.ndarray, d: float) -> np.ndarray:
    """L_pr = sqrt((L_y - d)^2 + (L_z - d)^2), Eq. 25, with L_y, L_z the gaps closed in t_r and each
    bracket clipped at 0."""
    gy = np.maximum(closed_gap(c_y, t_r) - d, 0.0)
    gz = np.maximum(closed_gap(c_z, t_r) - d, 0.0)
    with np.errstate(invalid="ignore"):
        return np.hypot(gy, gz)


def contact_travel(te: np.ndarray, v_j: np.ndarray, towards_i: np.ndarray) -> np.ndarray:
    """L_pe = t_e |v_j| cos(beta), Eq. 23: j's travel along the centre line during i's contact
    (beta between v_j and the line from j to i; negative when j moves away from i)."""
    return np.asarray(te, dtype=float) * np.einsum("ij,ij->i", v_j, towards_i)


def critical_distance(l_pr: np.ndarray, l_pe: np.ndarray) -> np.ndarray:
    """L_p = L_pr + L_pe, Eq. 26."""
    return l_pr + l_pe


def first_contact_normal(x_i: np.ndarray, v_i: np.ndarray, x_j: np.ndarray, v_j: np.ndarray, d: float) -> np.ndarray:
    """Unit vector i -> j at first contact (|x_j - x_i| = d) of straight-line motions; for pairs
    that miss (or already overlap) the direction at closest approach (a grazing contact)."""
    s = x_j - x_i
    u = v_j - v_i
    a = np.einsum("ij,ij->i", u, u)
    b = 2.0 * np.einsum("ij,ij->i", s, u)
    c = np.einsum("ij,ij->i", s, s) - d**2
    disc = b**2 - 4 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        t_hit = (-b - np.sqrt(np.maximum(disc, 0.0))) / (2 * a)
        t_min = np.maximum(-b / (2 * a), 0.0)
    hit = (disc >= 0) & (a > 0) & (t_hit >= 0)
    t = np.where(hit, t_hit, np.where(a > 0, t_min, 0.0))
    direction = s + u * t[:, None]
    norm = np.linalg.norm(direction, axis=1)
    return direction / np.where(norm > 0, norm, 1.0)[:, None]


# ---------------------------------------------------------------- the whole step


PAIR_COLUMNS = (
    "partner_id", "snapshot_lag_s", "L_m", "Ly_m", "Lz_m", "tr_s", "rebound", "Lpr_m", "Lpe_m", "Lp_m", "clustered",
    "lambda_n", "lambda_t", "lambda_e", "lambda", "lambda_n_raw", "lambda_t_raw", "lambda_e_raw",
    "sliding", "dangle_deg", "j_speed_in", "j_speed_out", "j_angle_in_deg", "j_angle_out_deg",
)


def analyse_pairs(
    leaders: Leaders, snap: pd.DataFrame | None, follower_mask: np.ndarray | None, params: InterferenceParams,
    declared_interval: float | None = None,
) -> tuple[pd.DataFrame, dict[str, float | int]]:
    """Pair quantities for every leader (NaN where no follower was found) and search statistics."""
    n_lead = leaders.ids.size
    cols = {c: np.full(n_lead, np.nan) for c in PAIR_COLUMNS}
    stats: dict[str, float | int] = {"leaders": n_lead, "with_snapshot": 0, "with_partner": 0, "tolerance_s": np.nan}
    if snap is None or n_lead == 0:
        return _pair_frame(cols), stats
    times, frame_of_snap = np.unique(snap["t"].to_numpy(dtype=float), return_inverse=True)
    tol = params.snapshot_tolerance if params.snapshot_tolerance is not None else snapshot_tolerance(times, declared_interval)
    frame = snapshot_at_or_before(times, leaders.t_on, tol)
    lag = np.where(frame >= 0, leaders.t_on - times[np.maximum(frame, 0)], np.nan)
    rows = find_followers(leaders, frame, snap, frame_of_snap, follower_mask, lag, params.neighbours)
    stats.update(with_snapshot=int((frame >= 0).sum()), with_partner=int((rows >= 0).sum()), tolerance_s=tol)
    has = np.flatnonzero(rows >= 0)
    if has.size == 0:
        return _pair_frame(cols), stats
    r = rows[has]
    n = leaders.n[has]
    x_i = leaders.x[has]
    v_i = leaders.v_out[has]
    v_j = snap[["vx", "vy", "vz"]].to_numpy(dtype=float)[r]
    w_j = snap[["wx", "wy", "wz"]].to_numpy(dtype=float)[r]
    x_j = snap[["x", "y", "z"]].to_numpy(dtype=float)[r] + v_j * lag[has][:, None]

    sep = x_i - x_j  # from j to i
    L = np.linalg.norm(sep, axis=1)
    towards_i = sep / np.where(L > 0, L, 1.0)[:, None]
    in_plane = tangential_part(sep, n)
    Ly = np.linalg.norm(in_plane, axis=1)
    vjt = tangential_part(v_j, n)
    vjt_norm = np.linalg.norm(vjt, axis=1)
    e_y = np.where(
        (Ly > 1e-12 * params.d)[:, None], in_plane / np.where(Ly > 0, Ly, 1.0)[:, None],
        vjt / np.where(vjt_norm > 0, vjt_norm, 1.0)[:, None],
    )
    vn_out = normal_component(v_i, n)
    vn_in = -normal_component(leaders.v_in[has], n)
    rebound = rebounds(vn_in, vn_out)
    c_z = -normal_component(v_j, n) + np.where(rebound, vn_out, 0.0)
    c_y = np.einsum("ij,ij->i", v_j - v_i, e_y)
    t_r = release_time(vn_out, params.height, rebound)
    # a leader that does not rebound holds its place for its contact: j closes the gap during that stay
    stay = leaders.stay[has] if leaders.stay is not None else np.zeros(has.size)
    l_pr = critical_distance_release(c_y, c_z, np.where(rebound, t_r, stay), params.d)
    l_pe = np.nan_to_num(contact_travel(leaders.te[has], v_j, towards_i))
    l_p = critical_distance(l_pr, l_pe)
    clustered = L < l_p

    n_ij = -towards_i if params.normal_mode == "centreline" else first_contact_normal(x_i, v_i, x_j, v_j, params.d)
    col = walton_collision(
        v_i, v_j, leaders.w_out[has], w_j, n_ij, params.d, en=params.en, et0=params.et0, mu=params.mu,
        K=params.K, mass=params.mass,
    )
    decay = decay_coefficients(v_j, col.v_j, w_j, col.w_j, col.dE, params.d, mass=params.mass)
    angle_in = _approach_angle(v_j, n)
    angle_out = _approach_angle(col.v_j, n)
    values = {
        "partner_id": snap["id"].to_numpy()[r], "snapshot_lag_s": lag[has], "L_m": L, "Ly_m": Ly,
        "Lz_m": -normal_component(sep, n), "tr_s": t_r, "rebound": rebound, "Lpr_m": l_pr, "Lpe_m": l_pe,
        "Lp_m": l_p,
        "clustered": clustered, "lambda_n": np.where(clustered, decay.n, 1.0),
        "lambda_t": np.where(clustered, decay.t, 1.0), "lambda_e": np.where(clustered, decay.e, 1.0),
        "lambda": np.where(clustered, decay.total, 1.0), "lambda_n_raw": decay.raw_n,
        "lambda_t_raw": decay.raw_t, "lambda_e_raw": decay.raw_e, "sliding": col.sliding,
        "dangle_deg": np.where(clustered, np.degrees(angle_out - angle_in), 0.0),
        "j_speed_in": np.linalg.norm(v_j, axis=1), "j_speed_out": np.linalg.norm(col.v_j, axis=1),
        "j_angle_in_deg": np.degrees(angle_in), "j_angle_out_deg": np.degrees(angle_out),
    }
    for name, value in values.items():
        cols[name][has] = value
    return _pair_frame(cols), stats


def _pair_frame(cols: dict[str, np.ndarray]) -> pd.DataFrame:
    absent = np.isnan(cols["L_m"])
    frame = pd.DataFrame({k: v for k, v in cols.items() if k not in ("clustered", "sliding", "partner_id")})
    frame = frame.drop(columns=["rebound"])
    for name in ("clustered", "sliding", "rebound"):
        frame[name] = pd.arrays.BooleanArray(np.nan_to_num(cols[name]).astype(bool), absent.copy())
    frame["partner_id"] = pd.arrays.IntegerArray(np.nan_to_num(cols["partner_id"]).astype(np.int64), absent.copy())
    return frame[list(PAIR_COLUMNS)]


def _approach_angle(v: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Impact angle of a velocity against the wall plane; 0 when it moves away from the wall."""
    vn = normal_component(v, n)
    vt = np.linalg.norm(tangential_part(v, n), axis=1)
    return np.where(vn < 0, impact_angle(vn, vt), 0.0)
