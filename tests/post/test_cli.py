"""End to end through the CLI: known-answer run directories, malformed inputs (clear error, non-zero
exit, no output files), graceful degradation, VTK map, over-repeats profiles, compare, figures."""

import json

import meshio
import numpy as np
import pandas as pd
import pytest

from erosion_post.cli import main
from fixtures import eventgen as eg

REQUIRED = ["id", "layer", "t_on", "L_mm", "angle_deg", "vn_in", "vt_in", "vn_out", "vt_out", "kappa_n", "kappa_t",
            "crater_um", "te_s", "tr_s", "Lp_m", "L_m", "clustered", "lambda", "er_paper"]
D = 0.65e-3
M = 1850.0 * np.pi * D**3 / 6

# bin 1.0-1.25 mm: 4 pairs, 1 clustered (gap 0.5 L_p); bin 4.0-4.25 mm: 4 pairs, 3 clustered.
# i rebounds straight back (no tangential rebound) into j: a head-on Walton collision.
SPECS = [eg.PairSpec(1.1, 1.0, 2.0, 0.3, 0.0, 1.0, g) for g in (0.5, 2.0, 3.0, 1.5)] + [
    eg.PairSpec(4.1, 0.6, 0.6, 0.2, 0.0, 0.5, g) for g in (0.3, 0.6, 0.9, 1.2)]


def _run(tmp_path, name="run", *, collisions=None, snapshots=True, stl=True, **cfg):
    impacts, snaps = eg.pair_tables(SPECS)
    return eg.write_run(tmp_path / name, impacts=impacts, snapshots=snaps if snapshots else None,
                        collisions=collisions, cfg=eg.config(**{"release.n_particles": 1000, **cfg}), stl=stl)


def _outputs(run_dir):
    out = run_dir / "analysis"
    return sorted(p.name for p in out.iterdir()) if out.exists() else []


def test_known_answer_profile(tmp_path, capsys):
    run = _run(tmp_path)
    assert main(["analyze", str(run), "--quiet"]) == 0
    assert _outputs(run) == ["contacts.csv", "erosion_map.vtk", "impacts.csv", "profile.csv", "profile_annulus.csv",
                            "summary.json"]
    imp = pd.read_csv(run / "analysis" / "impacts.csv")
    assert set(REQUIRED) <= set(imp.columns) and len(imp) == 16
    prof = pd.read_csv(run / "analysis" / "profile.csv")
    assert len(prof) == 22
    a, b = prof.iloc[4], prof.iloc[16]  # bins 1.0-1.25 mm and 4.0-4.25 mm
    assert (a["L_mm"], b["L_mm"]) == (1.125, 4.125)
    assert (a["n_impacts"], a["n_pairs"], a["n_clustered"]) == (8, 4, 1)
    assert a["clustered_share"] == 0.25 and b["clustered_share"] == 0.75
    assert prof["n_impacts"].sum() == 16

    # decay, head-on: bin a: v_j' = 1.0 - 0.975 * (0.3 + 1.0) = -0.2675 -> lambda_n = 0.2675;
    # dE / m = 0.25 * (1 - 0.95^2) * 1.3^2 = 0.04119375 -> lambda_e = 1 - sqrt(0.0823875) = 0.712968
    assert a["lambda"] == pytest.approx(0.2675 * (1 - np.sqrt(0.0823875)), rel=1e-6)
    # bin b: v_j' = 0.5 - 0.975 * 0.7 = -0.1825 -> 0.365 ; dE/m = 0.25 * 0.0975 * 0.49 -> 2 dE/(m 0.25) = 0.09555
    assert b["lambda"] == pytest.approx(0.365 * (1 - np.sqrt(0.09555)), rel=1e-6)

    # every impact in a bin has the same kinematics: independent crater and erosion are that impact's
    # bin a: v = (2, 0, 1): H = sqrt(M / (pi d P_n)) * 1 = 7.876 um ; alpha = atan(1/2) = 26.565 deg
    H_a = np.sqrt(M * 1.0**2 / (np.pi * D * 2.1e6)) * 1e6
    assert a["crater_indep_um"] == pytest.approx(H_a, rel=1e-9)
    # er = 7.8e-8 * 0.35 * sqrt(5)^1.57 * (5.9e-5 * 26.5651^2 - 7.2e-5 * 26.5651) = 3.8361e-9
    e_a = 7.8e-8 * 0.35 * np.sqrt(5.0) ** 1.57 * (5.9e-5 * 26.56505**2 - 7.2e-5 * 26.56505)
    assert e_a == pytest.approx(3.8361e-9, rel=1e-4)
    assert a["er_paper_indep"] == pytest.approx(e_a, rel=1e-5)
    # head-on: the clustered followers are thrown back (away from the wall): angle 0, no erosion, no crater.
    # Eq. 30 over the bin: 7 of 8 impacts independent in bin a, 5 of 8 in bin b
    assert a["er_paper"] == pytest.approx(e_a * 7 / 8, rel=1e-5)
    assert a["crater_cluster_um"] == pytest.approx(H_a * 7 / 8, rel=1e-9)
    assert b["er_paper"] == pytest.approx(b["er_paper_indep"] * 5 / 8, rel=1e-9)
    # wall loss: h = mdot T sum(ER) / (N rho A): mdot = 50 * 2.5 * pi * 0.05^2 / 4 = 0.2454369 kg/s, N = 1000
    area = np.pi * ((0.0125 + 1.25e-3) ** 2 - (0.0125 + 1.0e-3) ** 2)
    h = 0.2454369 * 3600 * 8 * e_a / (1000 * 7750 * area) * 1e6
    assert a["depth_paper_indep_um"] == pytest.approx(h, rel=1e-5)

    # row level: the leader rows carry the pair, the clustered follower rows the update
    lead = imp[imp["layer"] == "I"].sort_values("t_on")
    assert lead["clustered"].tolist() == [True, False, False, False, True, True, True, False]
    assert lead["partner_id"].tolist() == (lead["id"] + 1).tolist()
    follow = imp[imp["layer"] == "J"].sort_values("t_on")
    assert follow["cluster_impact"].tolist() == lead["clustered"].tolist()
    assert (follow.loc[follow["cluster_impact"], "er_paper"] == 0).all()

    # the per-triangle map carries the same eroded volume as the radial bins
    mesh = meshio.read(run / "analysis" / "erosion_map.vtk")
    pts, tris = mesh.points, mesh.cells_dict["triangle"]
    tri_area = 0.5 * np.linalg.norm(np.cross(pts[tris[:, 1]] - pts[tris[:, 0]], pts[tris[:, 2]] - pts[tris[:, 0]]), axis=1)
    vol_map = np.sum(mesh.cell_data["depth_paper_um"][0] * tri_area)
    ann = pd.read_csv(run / "analysis" / "profile_annulus.csv")
    assert vol_map == pytest.approx(np.sum(ann["depth_paper_um"] * ann["area_m2"]), rel=1e-9)

    # a bin's loss rates are Eq. 27 of its mean speeds (a grazing impact's own ratio would swamp a mean of
    # ratios): 1 - mean|v_n'| / mean|v_n| over the bin's impacts
    for row in (a, b):
        in_bin = imp[(imp["L_mm"] >= row["L_lo_mm"]) & (imp["L_mm"] < row["L_hi_mm"])]
        assert len(in_bin) == row["n_impacts"]
        for kappa, v_in, v_out in (("kappa_n", "vn_in", "vn_out"), ("kappa_t", "vt_in", "vt_out")):
            expected = 100 * (1 - in_bin[v_out].abs().mean() / in_bin[v_in].abs().mean())
            assert row[kappa] == pytest.approx(expected, rel=1e-9, abs=1e-9)

    summary = json.loads((run / "analysis" / "summary.json").read_text())
    assert summary["counts"]["pairs"] == 8 and summary["counts"]["clustered"] == 4
    assert summary["paper_f_discontinuity"]["f_above"] == pytest.approx(0.557312, rel=1e-5)
    assert summary["snapshot_tolerance_s"] == pytest.approx(1e-5)


def test_recorded_collisions_confusion_and_patterns(tmp_path):
    # pairs 1 and 2 of bin a: a recorded i-j collision 0.1 ms after the leader's impact (before j's impact)
    coll = eg.collision_frame([
        dict(id_i=1, id_j=2, layer_i="I", layer_j="J", t_on=1.1e-3, t_off=1.11e-3),
        dict(id_i=3, id_j=4, layer_i="I", layer_j="J", t_on=2.1e-3, t_off=2.11e-3),
    ])
    run = _run(tmp_path, collisions=coll)
    assert main(["analyze", str(run), "--quiet"]) == 0
    prof = pd.read_csv(run / "analysis" / "profile.csv")
    a, b = prof.iloc[4], prof.iloc[16]
    # bin a: pair 1 clustered & recorded (tp), pair 2 independent but recorded (fn), pairs 3, 4 (tn)
    assert (a["tp"], a["fp"], a["fn"], a["tn"]) == (1, 0, 1, 2)
    assert (b["tp"], b["fp"], b["fn"], b["tn"]) == (0, 3, 0, 1)
    # the follower hits the wall after the collision: IPE, second-impact speed sqrt(5)
    assert (a["n_IPE"], a["n_IIE"], a["n_SPE"]) == (2, 2, 0)
    assert a["v2_IPE"] == pytest.approx(np.sqrt(5.0))
    s = json.loads((run / "analysis" / "summary.json").read_text())["criterion_vs_recorded"]
    assert s["accuracy"] == pytest.approx((1 + 3) / 8)  # tp 1 + tn (2 + 1) of 8 pairs


def test_degrades_without_snapshots_collisions_stl(tmp_path, capsys):
    run = _run(tmp_path, snapshots=False, stl=False)
    assert main(["analyze", str(run)]) == 0
    err = capsys.readouterr().err
    assert "snapshots.csv absent: no interference classification" in err
    assert "collisions.csv absent" in err and "reducingWall.stl absent" in err
    assert _outputs(run) == ["contacts.csv", "impacts.csv", "profile.csv", "profile_annulus.csv", "summary.json"]
    imp = pd.read_csv(run / "analysis" / "impacts.csv")
    assert imp["clustered"].isna().all()
    assert np.allclose(imp["er_paper"], imp["er_paper_indep"])


def _corrupt(run, how):
    path = run / "DEM" / "post" / "impacts.csv"
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    if how == "missing column":
        k = header.index("vz_out")
        path.write_text("\n".join(",".join(c for j, c in enumerate(l.split(",")) if j != k) for l in lines) + "\n")
    elif how == "text":
        cells = lines[5].split(",")
        cells[header.index("y")] = "abc"
        lines[5] = ",".join(cells)
        path.write_text("\n".join(lines) + "\n")
    elif how == "truncated":
        data = path.read_bytes()
        path.write_bytes(data[:-25])
    elif how == "empty":
        path.write_text("")
    elif how == "absent":
        path.unlink()
    elif how == "bad snapshots":
        (run / "DEM" / "post" / "snapshots.csv").write_text("t,id,layer,x\n0,1,I,0\n")


@pytest.mark.parametrize("how, message", [
    ("missing column", r"impacts.csv: line 1: missing column\(s\) 'vz_out'"),
    ("text", r"impacts.csv: line 6, column 'y': 'abc' is not a number"),
    ("truncated", r"impacts.csv: line 17: truncated last line"),
    ("empty", r"impacts.csv: empty file"),
    ("absent", r"impacts.csv: file not found"),
    ("bad snapshots", r"snapshots.csv: line 1: missing column\(s\)"),
])
def test_malformed_input_clear_error_nothing_written(tmp_path, capsys, how, message):
    good = _run(tmp_path, "good")
    bad = _run(tmp_path, "bad")
    _corrupt(bad, how)
    code = main(["analyze", str(good), str(bad), "--quiet", "--profiles", str(tmp_path / "agg")])
    err = capsys.readouterr().err.strip()
    assert code != 0
    assert len(err.splitlines()) == 1 and err.startswith("erosion-post: error: ")
    import re
    assert re.search(message, err), err
    assert _outputs(good) == [] and _outputs(bad) == [] and not (tmp_path / "agg").exists()


@pytest.mark.parametrize("args, message", [
    (["--pn", "-1"], r"parameter crater_pressure=-1.0 is out of range; allowed: > 0"),
    (["--et0", "3"], r"parameter et0=3.0 is out of range; allowed: \[-1, 1\]"),
    (["--bin-width-mm", "0"], r"parameter bin_width=0.0 is out of range"),
])
def test_bad_parameters(tmp_path, capsys, args, message):
    run = _run(tmp_path)
    assert main(["analyze", str(run), "--quiet", *args]) != 0
    err = capsys.readouterr().err.strip()
    import re
    assert len(err.splitlines()) == 1 and re.search(message, err), err
    assert _outputs(run) == []


def test_unknown_model_lists_allowed(tmp_path, capsys):
    run = _run(tmp_path)
    with pytest.raises(SystemExit) as exc:
        main(["analyze", str(run), "--models", "paper,bitter"])
    assert exc.value.code != 0
    assert "unknown erosion model 'bitter'; allowed: paper, finnie, oka, dnv, ecrc" in capsys.readouterr().err
    assert _outputs(run) == []


def test_old_model_name_ahlert_names_ecrc(tmp_path, capsys):
    run = _run(tmp_path)
    with pytest.raises(SystemExit) as exc:
        main(["analyze", str(run), "--models", "paper,ahlert"])
    assert exc.value.code != 0
    last = capsys.readouterr().err.strip().splitlines()[-1]  # argparse: usage lines, then the one error line
    assert last.endswith("unknown erosion model 'ahlert'; allowed: paper, finnie, oka, dnv, ecrc; the E/CRC model "
                         "(Zhang et al. 2007) formerly named 'ahlert' is now named 'ecrc'"), last
    assert _outputs(run) == []


def test_ecrc_depth_columns(tmp_path):
    run = _run(tmp_path)
    assert main(["analyze", str(run), "--quiet", "--models", "paper,ecrc"]) == 0
    header = (run / "analysis" / "profile.csv").read_text().splitlines()[0].split(",")
    assert "depth_ecrc_um" in header and "depth_paper_um" in header
    assert not [c for c in header if "ahlert" in c]


def test_help_on_each_command(capsys):
    for cmd in ("analyze", "compare", "figures"):
        with pytest.raises(SystemExit) as exc:
            main([cmd, "--help"])
        assert exc.value.code == 0
        assert "usage: erosion-post " + cmd in capsys.readouterr().out


def test_repeats_compare_figures(tmp_path, capsys):
    runs = []
    for seed, u in ((1, 2.5), (2, 2.5), (1, 1.5)):
        impacts, snaps = eg.random_layers_run(200, np.random.default_rng(seed))
        runs.append(str(eg.write_run(tmp_path / f"r{seed}-{u}", impacts=impacts, snapshots=snaps, stl=False,
                                     cfg=eg.config(**{"seed": seed, "inlet_velocity": u, "release.n_particles": 400}))))
    assert main(["analyze", *runs, "--quiet", "--profiles", str(tmp_path / "agg")]) == 0
    agg = pd.read_csv(tmp_path / "agg" / "repeats_crosslinked_u2.5.csv")
    p1 = pd.read_csv(tmp_path / "r1-2.5" / "analysis" / "profile.csv")
    p2 = pd.read_csv(tmp_path / "r2-2.5" / "analysis" / "profile.csv")
    both = p1["n_impacts"].notna() & p2["clustered_share"].notna() & p1["clustered_share"].notna()
    assert np.allclose(agg.loc[both, "clustered_share_mean"], (p1.loc[both, "clustered_share"] + p2.loc[both, "clustered_share"]) / 2)
    assert (agg.loc[both, "clustered_share_n"] == 2).all()

    measured = tmp_path / "measured.csv"
    measured.write_text("L_mm,depth_um\n0.5,3.0\n2.0,5.0\n5.0,7.0")  # no final newline: accepted for user files
    assert main(["compare", *runs, "--out", str(tmp_path / "cmp"), "--measured", str(measured),
                 "--measured-velocity", "2.5", "--quiet"]) == 0
    claims = pd.read_csv(tmp_path / "cmp" / "claims.csv")
    assert len(claims) == 33 and {"id", "paper", "ours", "within", "depends_on", "matching_exposure_s"} <= set(claims.columns)
    by_id = claims.set_index("id")
    assert by_id.loc["pn", "within"]
    assert by_id.loc["exp-dmax-2.5", "depends_on"].startswith("exposure time = 3600 s; particle concentration = ")
    assert by_id.loc["kappa-n-inner", "depends_on"] == "none" and by_id.loc["crater-ratio", "depends_on"] == "none"
    metrics = pd.read_csv(tmp_path / "cmp" / "metrics.csv")
    assert {"depth_paper_um", "depth_paper_indep_um"} <= set(metrics["quantity"])
    assert (tmp_path / "cmp" / "claims.md").read_text().startswith("# Claims")
    # a malformed measured profile: clear error, nothing written
    measured.write_text("L_mm,depth\n0.5,3\n")
    assert main(["compare", *runs, "--out", str(tmp_path / "cmp2"), "--measured", str(measured), "--quiet"]) != 0
    assert "missing column(s) 'depth_um'" in capsys.readouterr().err and not (tmp_path / "cmp2").exists()
    # ambiguous measured group
    measured.write_text("L_mm,depth_um\n0.5,3\n1,4\n")
    assert main(["compare", *runs, "--out", str(tmp_path / "cmp3"), "--measured", str(measured), "--quiet"]) != 0
    assert "choose one with --measured-fluid and --measured-velocity" in capsys.readouterr().err

    assert main(["figures", *runs, "--out", str(tmp_path / "figs"), "--quiet"]) == 0
    pngs = sorted(p.name for p in (tmp_path / "figs").glob("*.png"))
    assert len(pngs) == 14 and all((tmp_path / "figs" / p).read_bytes()[:4] == b"\x89PNG" for p in pngs)
    # figures/compare on a run that was never analysed: clear error
    raw = _run(tmp_path, "raw")
    assert main(["figures", str(raw), "--out", str(tmp_path / "f2"), "--quiet"]) != 0
    assert "run 'erosion-post analyze' on this run first" in capsys.readouterr().err
