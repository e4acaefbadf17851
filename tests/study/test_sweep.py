"""The tiny real sweep: one member fails on purpose, the other finishes; the summary names the failed one and
its log; rerunning after fixing the cause completes only the failed member."""

from __future__ import annotations

import tomllib

import pandas as pd
import pytest

from contraction.config.caseconfig import parse_case

from .conftest import BAD, GOOD, STUDY, read_json

pytestmark = [pytest.mark.openfoam]


def _summary(stdout: str) -> list[str]:
    lines = stdout.splitlines()
    start = next(k for k, ln in enumerate(lines) if ln.startswith(f"sweep {STUDY}: 2 member(s):"))
    return lines[start:]


def test_failing_member_does_not_stop_the_other(tiny_study):
    r = tiny_study.first
    d = tiny_study.study_dir
    assert r.returncode == 1, r.stdout + r.stderr
    assert tiny_study.finished_after_first == {GOOD: True, BAD: False}
    for f in ("run.json", "flow/flow-summary.json", "DEM/post/impacts.csv", "DEM/post/collisions.csv",
              "DEM/post/snapshots.csv", "analysis/summary.json", "analysis/profile.csv"):
        assert (d / GOOD / f).is_file(), f
    assert len(pd.read_csv(d / GOOD / "DEM/post/impacts.csv")) > 0

    summary = _summary(r.stdout)
    assert "1 finished now, 0 already finished, 1 failed" in summary[0]
    failed = [ln for ln in summary if ln.strip().startswith(f"{BAD}:")]
    assert len(failed) == 1, summary
    assert "step mesh failed" in failed[0] and str(d / BAD / "log.mesh") in failed[0]
    assert not any(ln.strip().startswith(f"{GOOD}:") for ln in summary)
    status = tiny_study.status_after_first
    assert status[BAD]["status"] == "failed" and status[BAD]["returncode"] == 1
    assert status[BAD]["log"] == str(d / BAD / "log.mesh")
    assert status[GOOD]["status"] == "finished" and status[GOOD]["wall_time_s"] > 0
    # progress: one line per member as it ends
    assert f"finished  {GOOD}" in r.stderr and f"failed    {BAD}" in r.stderr


def test_members_are_rendered_complete_case_files(tiny_study):
    d = tiny_study.study_dir
    study = read_json(d / "study.json")
    assert [m["name"] for m in study["members"]] == [BAD, GOOD]
    assert study["parameters"]["fluids"] == ["crosslinked", "base"]
    for m in study["members"]:
        raw = tomllib.loads((d / m["name"] / "member.toml").read_text())
        case = parse_case(raw, "member.toml")
        assert (case.flow.inlet_velocity, case.fluid.name, case.dem.release.seed) == (m["velocity"], m["fluid"],
                                                                                      m["seed"])
        assert case.mesh.preset == "coarse" and case.dem.release.distance == 0.03
    run = read_json(d / GOOD / "run.json")
    assert run["member"] == GOOD


def test_rerun_completes_only_the_failed_member(tiny_study):
    r = tiny_study.second
    d = tiny_study.study_dir
    assert r.returncode == 0, r.stdout + r.stderr
    assert "1 finished now, 1 already finished, 0 failed" in _summary(r.stdout)[0]
    assert (d / BAD / ".done" / "member").is_file()
    assert read_json(d / BAD / "sweep.json")["status"] == "finished"
    # the finished member was not run again: not one of its files was rewritten
    assert tiny_study.good_before == tiny_study.good_after
    assert (d / GOOD / "log.sweep").read_text().count("==> ") == 1
    assert (d / BAD / "log.sweep").read_text().count("==> ") == 2


def test_coupled_run_keeps_its_last_two_writes(tiny_study):
    # coupling.keep_writes = 2 (purgeWrite): of the writes every 0.005 s of the 0.03 s run, 0.025 and 0.03 stay;
    # the LIGGGHTS restarts of every write stay (small), so a resume finds the latest complete one
    cfd = tiny_study.study_dir / GOOD / "CFD"
    writes = sorted(float(p.name) for p in cfd.iterdir() if p.name[0].isdigit() and float(p.name) > 0)
    assert writes == pytest.approx([0.025, 0.03]), writes
    restarts = sorted((tiny_study.study_dir / GOOD / "DEM" / "restart").glob("liggghts.restart.*[0-9]"))
    assert len(restarts) == 6, restarts
