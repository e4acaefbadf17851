"""contraction report on the tiny study: the sections of report.md / report.html, with whatever subset of
members has finished."""

from __future__ import annotations

import json
import re
import shutil

import pandas as pd
import pytest
from contraction.studies.report import FIGURES

from .conftest import BAD, GOOD, STUDY, contraction, read_json

pytestmark = [pytest.mark.openfoam]


def _section(md: str, heading: str) -> str:
    start = md.index(f"## {heading}")
    end = md.find("\n## ", start + 3)
    return md[start:end if end > 0 else None]


def test_report_of_a_partial_study_says_what_is_missing(tiny_study):
    r = tiny_study.first_report
    assert r.returncode == 0, r.stderr
    md = tiny_study.first_report_md
    assert "1 of 2 members finished" in md
    diff = _section(md, "Base vs crosslinked fluid")
    assert "Not available: needs finished base and crosslinked members" in diff
    skipped = _section(md, "Skipped members")
    row = next(ln for ln in skipped.splitlines() if ln.startswith(f"| {BAD} |"))
    assert "| failed |" in row and "step mesh failed" in row and "log.mesh" in row


def test_report_sections(tiny_study):
    d = tiny_study.study_dir
    assert tiny_study.second.returncode == 0
    r = contraction("report", "--study", STUDY, "--runs-dir", tiny_study.runs)
    assert r.returncode == 0, r.stderr
    rep = d / "report"
    assert f"report: {rep / 'report.md'}" in r.stdout
    md, html = (rep / "report.md").read_text(), (rep / "report.html").read_text()
    assert "2 of 2 members finished" in md

    # figures equivalent to Fig. 10-18 and 20, embedded
    for name in FIGURES:
        assert (rep / "figures" / name).stat().st_size > 1000, name
        assert f"(figures/{name})" in md and f'src="figures/{name}"' in html

    # the claims table: every reference value, ours, the paper's, within
    claims = pd.read_csv(rep / "claims" / "claims.csv")
    table = _section(md, "Claims")
    for cid in claims["id"]:
        assert re.search(rf"^\| {re.escape(cid)} \|", table, re.M), cid
    assert ("| id | quantity | u (m/s) | paper | ours | unit | within | depends on | matching exposure (s) | basis |"
            in table)
    dmax = next(ln for ln in table.splitlines() if ln.startswith("| exp-dmax-2.5 |"))
    assert "exposure time = 3600 s" in dmax
    assert "| none |" in next(ln for ln in table.splitlines() if ln.startswith("| kappa-n-inner |"))
    assert "Of the judged claims free of the assumptions" in table
    contacts = _section(md, "Wall contacts: bounces, slides, landings")
    assert "| fluid | u (m/s) | runs | bounces | slides | landings | leaders without rebound |" in contacts
    assumptions = _section(md, "Assumptions behind the numbers")
    for label in ("exposure time", "particle concentration", "crater pressure", "release height", "contact-force"):
        assert f"| {label}" in assumptions, label

    # base minus crosslinked next to the experiment's 18.37 / 11.96 / 8.43 um
    diff = _section(md, "Base vs crosslinked fluid")
    assert "Not available" not in diff
    rows = {ln.split("|")[1].strip(): ln for ln in diff.splitlines() if re.match(r"^\| \d", ln)}
    for u, exp in (("1.5", "18.37"), ("2.5", "11.96"), ("3.5", "8.43")):
        assert exp in rows[u]
    ours = rows["2.5"].split("|")[3].strip()
    assert ours != "n/a" and float(ours) == float(f"{claims.set_index('id').loc['exp-dmax-2.5', 'ours']:.4g}")
    # the exposure assumption next to the absolute depths, the matching exposure and the ratio to 2.5 m/s
    assert "The absolute depths assume an exposure time of 3600 s" in diff
    assert "| matching exposure (s) | experiment ratio to 2.5 m/s | our ratio |" in diff
    assert "1.54 : 1" in rows["1.5"] and "0.70 : 1" in rows["3.5"]
    figs = _section(md, "Figures")
    assert figs.count("Absolute depths for an assumed exposure time of 3600 s") == 3

    # the confusion matrix: the members' criterion-vs-recorded counts summed
    conf = _section(md, "Interference criterion vs resolved collisions")
    totals = {k: sum(read_json(d / m / "analysis/summary.json")["criterion_vs_recorded"][k] for m in (GOOD, BAD))
              for k in ("tp", "fp", "fn", "tn")}
    t = {k: int(v) for k, v in totals.items()}
    assert t["tp"] + t["fp"] + t["fn"] + t["tn"] > 0
    assert f"| predicted clustered (L < L_p) | {t['tp']} | {t['fp']} |" in conf
    assert f"| predicted independent | {t['fn']} | {t['tn']} |" in conf

    # metadata and wall times per member
    members = _section(md, "Members, run metadata and wall times")
    for m in (GOOD, BAD):
        row = next(ln for ln in members.splitlines() if ln.startswith(f"| {m} |")).split("|")
        assert row[5].strip() == "finished"
        assert all(float(c) >= 0 for c in row[10:16]), row     # mesh .. analyze, sweep wall times
    assert "software" in _section(md, "Study parameters") and "openfoam" in md
    assert "None: every member" in _section(md, "Skipped members")
    for fluid in ("crosslinked", "base"):
        prof = pd.read_csv(rep / "profiles" / f"repeats_{fluid}_u2.5.csv")
        assert {"depth_paper_um_mean", "depth_paper_um_ci_lo", "depth_paper_um_ci_hi"} <= set(prof.columns)
    assert "<table>" in html and "<h2>" in html and "|---|" not in html

    # the three views of one member per group (contraction render), embedded, with the ParaView script
    pictures = _section(md, "Pictures")
    assert "Not rendered" not in pictures
    for m in (GOOD, BAD):
        for view in ("flow", "wall", "erosion"):
            png = rep / "pictures" / m / f"{view}.png"
            assert png.stat().st_size > 10_000, png
            assert f"(pictures/{m}/{view}.png)" in pictures and f'src="pictures/{m}/{view}.png"' in html
        assert (rep / "pictures" / m / "views.py").is_file()


def test_failed_report_keeps_the_previous_one(tiny_study, tmp_path):
    runs = tmp_path / "runs"
    shutil.copytree(tiny_study.study_dir, runs / STUDY, ignore=shutil.ignore_patterns("CFD", "flow", "snapshots.csv"))
    before = (runs / STUDY / "report" / "report.md").read_text()
    (runs / STUDY / GOOD / "analysis" / "profile.csv").write_text("L_mm,n_impacts\n0.125,\"unterminated\n")
    r = contraction("report", "--study", STUDY, "--runs-dir", runs)
    assert r.returncode != 0
    assert len(r.stderr.strip().splitlines()) == 1 and r.stderr.startswith("contraction: error:")
    assert (runs / STUDY / "report" / "report.md").read_text() == before
    assert not list((runs / STUDY).glob(".report.*"))


def test_report_against_a_baseline_study(tiny_study, tmp_path):
    """--baseline adds the wet-vs-dry section: per group both studies' rows labelled with the contact model the
    members recorded, the base-minus-crosslinked difference of both against the experiment, the profile figure.
    Here the baseline is a copy of the same (dry) study: the two rows of each group are the same."""
    runs = tmp_path / "runs"
    shutil.copytree(tiny_study.study_dir, runs / STUDY, ignore=shutil.ignore_patterns("CFD", "flow", "snapshots.csv"))
    shutil.copytree(runs / STUDY, runs / "base")
    r = contraction("report", "--study", STUDY, "--runs-dir", runs, "--baseline", "base")
    assert r.returncode == 0, r.stderr
    md = (runs / STUDY / "report" / "report.md").read_text()
    sec = _section(md, "Against the baseline study `base`")
    assert "baseline study `base`" in sec and "this study dry, baseline dry" in sec
    rows = [ln for ln in sec.splitlines() if ln.startswith("| crosslinked | 2.5 |")]
    assert len(rows) == 2 and rows[0].split("|")[4:] == rows[1].split("|")[4:]
    assert "| 2.5 | 11.96 |" in sec
    assert (runs / STUDY / "report" / "figures" / "wet_vs_dry_profiles.png").stat().st_size > 10_000
    # members run with the added mass are labelled with it
    for run_json in (runs / STUDY).glob("*/run.json"):
        record = json.loads(run_json.read_text())
        record.setdefault("coupling", {}).update(added_mass=0.5, pressure_gradient=True)
        run_json.write_text(json.dumps(record))
    assert contraction("report", "--study", STUDY, "--runs-dir", runs, "--baseline", "base").returncode == 0
    sec = _section((runs / STUDY / "report" / "report.md").read_text(), "Against the baseline study `base`")
    assert "this study dry, pressure gradient, added mass C_M 0.5, baseline dry" in sec
    bad = contraction("report", "--study", STUDY, "--runs-dir", runs, "--baseline", "nope")
    assert bad.returncode != 0 and "--baseline nope: no such study" in bad.stderr
