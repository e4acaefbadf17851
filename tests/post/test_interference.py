"""Interference criterion (Eq. 23-26), follower search with the KD-tree, snapshot matching."""

import numpy as np
import pandas as pd
import pytest

from erosion_post.interference import (
    InterferenceParams, Leaders, analyse_pairs, closed_gap, contact_travel, critical_distance,
    critical_distance_release, find_followers, first_contact_normal, rebounds, release_time, snapshot_at_or_before,
)
from fixtures import eventgen as eg

D = 0.65e-3
M = 1850.0 * np.pi * D**3 / 6  # 2.6602e-7 kg


def test_release_and_critical_distance_by_hand():
    # i rebounds at 0.3 m/s: t_r = d / 0.3 = 2.1667e-3 s
    tr = release_time(np.array([0.3, 0.0, -0.1]), D)
    assert tr[0] == pytest.approx(2.16667e-3, rel=1e-5) and np.isnan(tr[1:]).all()  # no rebound: no release time
    # a rebound below 5 % of the normal impact velocity is none either
    assert rebounds(np.array([1.0, 1.0]), np.array([0.04, 0.06])).tolist() == [False, True]
    assert np.isnan(release_time(np.array([0.04]), D, rebounds(np.array([1.0]), np.array([0.04]))))[0]
    # j at 1.0 m/s to the wall, i leaving at 0.3: c_z = 1.3 -> L_z = 1.3 * 2.1667e-3 = 2.8167e-3 m
    # catching up at c_y = 0.5 m/s -> L_y = 1.0833e-3 m
    # Eq. 25: L_pr = sqrt((1.0833e-3 - 0.65e-3)^2 + (2.8167e-3 - 0.65e-3)^2) = sqrt(1.8778e-7 + 4.6944e-6) = 2.2096e-3
    lpr = critical_distance_release(np.array([0.5]), np.array([1.3]), tr[:1], D)
    assert lpr[0] == pytest.approx(2.2096e-3, rel=1e-4)
    # Eq. 23: t_e = 7.9 us, |v_j| cos(beta) = 1.0 * 0.8 -> L_pe = 6.32e-6 m ; Eq. 26: L_p = 2.2159e-3
    lpe = contact_travel(np.array([7.9e-6]), np.array([[0.6, 0.0, 0.8]]), np.array([[0.0, 0.0, 1.0]]))
    assert lpe[0] == pytest.approx(6.32e-6)
    assert critical_distance(lpr, lpe)[0] == pytest.approx(2.2096e-3 + 6.32e-6, rel=1e-4)


def test_ill_defined_closing_speeds():
    # j never catches up (c <= 0): no gap closed; with an infinite release time and c > 0 the gap is infinite
    assert closed_gap(np.array([-0.5, 0.0, 0.5]), np.array([1e-3, np.inf, np.inf])).tolist() == [0.0, 0.0, np.inf]
    # a short release closes less than one diameter: the bracket (L - d) is clipped at 0
    assert critical_distance_release(np.array([0.1]), np.array([0.1]), np.array([1e-3]), D)[0] == 0.0


def test_snapshot_at_or_before_with_tolerance():
    times = np.array([0.0, 1e-5, 2e-5])
    idx = snapshot_at_or_before(times, np.array([0.5e-5, 1e-5, 2.9e-5, 3.5e-5, -1e-6]), 1e-5)
    # 0.5e-5 -> snapshot 0; exactly at 1e-5 -> 1; 2.9e-5 -> 2 (0.9e-5 lag); 3.5e-5 -> lag 1.5e-5 > tol; before all -> none
    assert idx.tolist() == [0, 1, 2, -1, -1]


def _leaders(x, n=None, ids=None, t=None):
    x = np.atleast_2d(x)
    k = len(x)
    n = np.tile([0.0, 0.0, -1.0], (k, 1)) if n is None else n
    z = np.zeros((k, 3))
    return Leaders(ids=np.arange(1, k + 1) if ids is None else ids, t_on=np.zeros(k) if t is None else t,
                   x=x, n=n, v_in=z, v_out=z, w_out=z, te=np.zeros(k))


def test_kdtree_follower_matches_brute_force():
    rng = np.random.default_rng(7)
    n_frames, per = 20, 40
    snap = pd.DataFrame({
        "t": np.repeat(np.arange(n_frames) * 1e-5, per), "id": np.arange(n_frames * per) + 100,
        "layer": rng.choice(["I", "J"], n_frames * per),
        "x": rng.uniform(-0.02, 0.02, n_frames * per), "y": rng.uniform(-0.02, 0.02, n_frames * per),
        "z": rng.uniform(0.39, 0.4, n_frames * per), "vx": 0.0, "vy": 0.0, "vz": 0.0,
    })
    frame_of_snap = np.repeat(np.arange(n_frames), per)
    lead_x = np.column_stack([rng.uniform(-0.02, 0.02, 50), rng.uniform(-0.02, 0.02, 50), np.full(50, 0.3997)])
    lead_frame = rng.integers(0, n_frames, 50)
    leaders = _leaders(lead_x, ids=np.arange(50) + 1)
    cand = snap["layer"].to_numpy() == "J"
    got = find_followers(leaders, lead_frame, snap, frame_of_snap, cand, np.zeros(50), neighbours=n_frames * per)
    xyz = snap[["x", "y", "z"]].to_numpy()
    for k in range(50):  # brute force: nearest J in the same frame with z_j < z_i (behind, normal -z)
        ok = cand & (frame_of_snap == lead_frame[k]) & (xyz[:, 2] < lead_x[k, 2])
        if not ok.any():
            assert got[k] == -1
            continue
        dist = np.where(ok, np.linalg.norm(xyz - lead_x[k], axis=1), np.inf)
        assert got[k] == int(np.argmin(dist))


def _params(**kw):
    return InterferenceParams(d=D, mass=M, en=0.95, et0=0.4, mu=0.1, **kw)


def test_known_answer_classification_and_share():
    # two bins: 1.0-1.25 mm (1 of 4 pairs clustered) and 4.0-4.25 mm (3 of 4 clustered)
    specs = [eg.PairSpec(1.1, 1.0, 2.0, 0.3, 1.4, 1.0, g) for g in (0.5, 2.0, 3.0, 1.5)]
    specs += [eg.PairSpec(4.1, 0.6, 0.6, 0.2, 0.4, 0.5, g) for g in (0.3, 0.6, 0.9, 1.2)]
    impacts, snaps = eg.pair_tables(specs)
    lead = impacts[impacts["layer"] == "I"].reset_index(drop=True)
    n = np.tile([0.0, 0.0, -1.0], (len(lead), 1))
    vn_in = lead["vz_in"].to_numpy()
    H = np.sqrt(M * vn_in**2 / (np.pi * D * 2.1e6))
    leaders = Leaders(
        ids=lead["id"].to_numpy(), t_on=lead["t_on"].to_numpy(), x=lead[["x", "y", "z"]].to_numpy(), n=n,
        v_in=lead[["vx_in", "vy_in", "vz_in"]].to_numpy(), v_out=lead[["vx_out", "vy_out", "vz_out"]].to_numpy(),
        w_out=np.zeros((len(lead), 3)), te=H / vn_in,
    )
    pairs, stats = analyse_pairs(leaders, snaps, snaps["layer"].to_numpy() == "J", _params(), 1e-5)
    assert stats["with_partner"] == 8
    assert pairs["partner_id"].tolist() == (lead["id"] + 1).tolist()  # the decoys (level with i) are skipped
    expected = np.array([eg.expected_lp(s) for s in specs])
    # L_p = v_j (d / v_n' + t_e): e.g. first pair 1.0 * (0.65e-3 / 0.3 + 7.876e-6) = 2.1745e-3 m
    assert expected[0] == pytest.approx(2.1745e-3, rel=1e-4)
    assert pairs["Lp_m"].to_numpy() == pytest.approx(expected, rel=1e-9)
    assert pairs["L_m"].to_numpy() == pytest.approx(expected * [s.gap_factor for s in specs], rel=1e-9)
    assert pairs["clustered"].tolist() == [True, False, False, False, True, True, True, False]
    # release time d / v_n'
    assert pairs["tr_s"].to_numpy()[:4] == pytest.approx(D / 0.3)
    # independent pairs are not decayed; clustered ones are
    lam = pairs["lambda"].to_numpy()
    assert np.all(lam[~pairs["clustered"].to_numpy(dtype=bool)] == 1.0)
    assert np.all((lam[pairs["clustered"].to_numpy(dtype=bool)] > 0) & (lam[pairs["clustered"].to_numpy(dtype=bool)] < 1))


def test_no_snapshot_within_tolerance():
    specs = [eg.PairSpec(1.1, 1.0, 2.0, 0.3, 1.4, 1.0, 0.5)]
    impacts, snaps = eg.pair_tables(specs)
    lead = impacts[impacts["layer"] == "I"].reset_index(drop=True)
    k = len(lead)
    leaders = Leaders(ids=lead["id"].to_numpy(), t_on=lead["t_on"].to_numpy() + 5e-5, x=lead[["x", "y", "z"]].to_numpy(),
                      n=np.tile([0.0, 0.0, -1.0], (k, 1)), v_in=np.zeros((k, 3)), v_out=np.zeros((k, 3)),
                      w_out=np.zeros((k, 3)), te=np.zeros(k))
    pairs, stats = analyse_pairs(leaders, snaps, snaps["layer"].to_numpy() == "J", _params(), 1e-5)
    assert stats["with_snapshot"] == 0 and pairs["clustered"].isna().all()
    pairs, stats = analyse_pairs(leaders, snaps, snaps["layer"].to_numpy() == "J", _params(snapshot_tolerance=1e-4), None)
    assert stats["with_partner"] == 1  # the wider tolerance finds it (positions advanced by v_j * 5e-5)


def test_first_contact_normal():
    # j 2 mm behind i on the axis, closing at 1 m/s: contact when the gap is d, along the axis
    n = first_contact_normal(np.zeros((1, 3)), np.zeros((1, 3)), np.array([[0.0, 0.0, -2e-3]]),
                             np.array([[0.0, 0.0, 1.0]]), D)
    assert n[0] == pytest.approx([0.0, 0.0, -1.0])
    # offset by 0.5 d sideways: contact normal has a sideways component 0.5 (sin of the contact angle)
    n = first_contact_normal(np.zeros((1, 3)), np.zeros((1, 3)), np.array([[0.5 * D, 0.0, -2e-3]]),
                             np.array([[0.0, 0.0, 1.0]]), D)
    assert n[0, 0] == pytest.approx(0.5) and n[0, 2] == pytest.approx(-np.sqrt(0.75))
    # a miss (offset 2 d): grazing direction perpendicular to the relative velocity
    n = first_contact_normal(np.zeros((1, 3)), np.zeros((1, 3)), np.array([[2 * D, 0.0, -2e-3]]),
                             np.array([[0.0, 0.0, 1.0]]), D)
    assert n[0] == pytest.approx([1.0, 0.0, 0.0])


def test_bad_parameters():
    from erosion_post.errors import InputError
    with pytest.raises(InputError, match="collision_normal='wall' is not allowed; allowed: centreline, contact"):
        _params(normal_mode="wall")
    with pytest.raises(InputError, match=r"et0=2 is out of range; allowed: \[-1, 1\]"):
        InterferenceParams(d=D, mass=M, en=0.95, et0=2, mu=0.1)
