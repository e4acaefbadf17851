"""A member whose coupled run ends before any particle reaches the reducing wall is a result, not a failure:
its analysis holds zero counts and zero erosion with a warning, the sweep counts it as finished and the report
aggregates it."""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest

from ..conftest import DEFAULT_CASE
from .conftest import STUDY, TINY_SET, contraction

pytestmark = [pytest.mark.openfoam]

EMPTY = "empty"
MEMBER = "u2.5-crosslinked-s1"


def test_member_without_reducing_wall_impact_finishes(tiny_study):
    runs = tiny_study.runs
    # the tiny study's release 30 mm upstream at 2.5 m/s reaches the wall after ~12 ms: stop at 4 ms
    sets = [s for s in TINY_SET if not s.startswith("dem.end_time")] + ["dem.end_time=0.004"]
    args = ["sweep", str(DEFAULT_CASE), "--study", EMPTY, "--runs-dir", str(runs), "--velocities", "2.5",
            "--fluids", "crosslinked", "--repeats", "1", "--preset", "coarse", "-j", "1", "--np", "1"]
    for s in sets:
        args += ["--set", s]
    assert contraction(*args, "--render-only").returncode == 0
    # the same mesh and flow as the tiny study's crosslinked member: its content-keyed cache entry is reused
    shutil.copytree(runs / STUDY / "flows", runs / EMPTY / "flows", dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns("*.lock"))
    r = contraction(*args)
    assert r.returncode == 0, r.stdout + r.stderr
    member = runs / EMPTY / MEMBER
    assert (member / ".done" / "member").is_file()
    summary = json.loads((member / "analysis" / "summary.json").read_text())
    assert summary["no_reducing_wall_impacts"] is True and summary["counts"]["impacts_reducing_wall"] == 0
    assert "no impact on the reducing wall" in (member / "log.analyze").read_text()
    prof = pd.read_csv(member / "analysis" / "profile.csv")
    assert (prof["n_impacts"] == 0).all() and (prof["depth_paper_um"] == 0).all()
    rep = contraction("report", "--study", EMPTY, "--runs-dir", runs)
    assert rep.returncode == 0, rep.stderr
    md = (runs / EMPTY / "report" / "report.md").read_text()
    assert "1 of 1 members finished" in md
