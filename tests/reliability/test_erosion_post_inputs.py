"""erosion-post on bad event tables, measured profiles, output paths and parameters: one line naming the file, row
and column (or the parameter and what is allowed), exit 2, and no output written."""

from __future__ import annotations

import os
import stat
import sys

import numpy as np
import pandas as pd
import pytest

from ..fixtures import eventgen as eg
from .conftest import one_line_error, run, snapshot

SPECS = [eg.PairSpec(1.1, 1.0, 2.0, 0.3, 0.0, 1.0, g) for g in (0.5, 2.0)]


def _post(*args) -> list[str]:
    return [sys.executable, "-m", "erosion_post.cli", *map(str, args)]


def _run_dir(tmp_path, edit=None, cfg=None):
    impacts, snaps = eg.pair_tables(SPECS)
    if edit is not None:
        impacts = edit(impacts.copy())
    return eg.write_run(tmp_path / "run", impacts=impacts, snapshots=snaps, stl=True,
                        cfg=cfg or eg.config(**{"release.n_particles": 100}))


def _set(col, row, value):
    def edit(frame):
        frame.loc[frame.index[row], col] = value
        return frame
    return edit


@pytest.mark.parametrize("edit, fragments", [
    (lambda f: pd.concat([f, f], ignore_index=True), ("impacts.csv: lines 2 and", "the same impacts row twice",
                                                       "id 1, wall reducingWall, t_on 0.001")),
    (_set("vx_in", 1, np.inf), ("line 3, column 'vx_in'", "is not a finite number")),
    (_set("vz_out", 2, 1e300), ("line 4, column 'vz_out'", "not a physical velocity", "allowed: |v| <= 1000 m/s")),
    (_set("t_on", 0, -0.001), ("line 2, column 't_on'", "negative time", "allowed: >= 0")),
    (_set("t_off", 1, 0.0), ("line 3: 't_off' 0 s is before 't_on'",)),
])
def test_bad_event_rows(tmp_path, edit, fragments):
    d = _run_dir(tmp_path, edit)
    before = snapshot(tmp_path)
    one_line_error(run(_post("analyze", d, "--quiet")), *fragments)
    assert snapshot(tmp_path) == before and not (d / "analysis").exists()


@pytest.mark.parametrize("args, fragments", [
    (["--sample-length-mm", "1e9"], ("sample_length=1000000.0 m is longer than any reducing wall", "<= 1 m")),
    (["--bin-width-mm", "1e-7"], ("bins", "allowed: <= 10000")),
])
def test_runaway_parameters_are_refused_before_work(tmp_path, args, fragments):
    d = _run_dir(tmp_path)
    one_line_error(run(_post("analyze", d, "--quiet", *args), timeout=20), *fragments)
    assert not (d / "analysis").exists()


@pytest.mark.parametrize("what, content, fragments", [
    ("run.json", b"\xff\xfe\x00binary", ("run.json: not a text file (run.json is UTF-8 JSON)",)),
    ("run.json", b'{"geometry": ', ("run.json: line 1, column 14: invalid JSON",)),
    ("DEM/post/impacts.csv", b"\xff\xfe\x00binary", ("impacts.csv", "missing column(s) 'id'")),
])
def test_unreadable_inputs(tmp_path, what, content, fragments):
    d = _run_dir(tmp_path)
    (d / what).write_bytes(content)
    before = snapshot(tmp_path)
    one_line_error(run(_post("analyze", d, "--quiet")), *fragments)
    assert snapshot(tmp_path) == before and not (d / "analysis").exists()


def test_analysis_path_taken_by_a_file(tmp_path):
    d = _run_dir(tmp_path)
    (d / "analysis").write_text("my file\n")
    before = snapshot(tmp_path)
    one_line_error(run(_post("analyze", d, "--quiet")), "analysis: exists and is not a directory")
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("text, fragments", [
    ("L_mm,depth_um\n0.5,3\n0.5,4\n1.0,5\n", ("lines 2 and 3: the same measured profile row twice (L_mm 0.5)",)),
    ("L_mm,depth_um\n0.5,3\n1.0,inf\n", ("line 3, column 'depth_um'", "not a finite number")),
])
def test_bad_measured_profile(tmp_path, text, fragments):
    d = _run_dir(tmp_path)
    assert run(_post("analyze", d, "--quiet")).returncode == 0
    measured = tmp_path / "measured.csv"
    measured.write_text(text)
    one_line_error(run(_post("compare", d, "--out", tmp_path / "cmp", "--measured", measured, "--quiet")),
                   "measured.csv", *fragments)
    assert not (tmp_path / "cmp").exists()


def test_compare_out_is_an_existing_file(tmp_path):
    d = _run_dir(tmp_path)
    assert run(_post("analyze", d, "--quiet")).returncode == 0
    (tmp_path / "out").write_text("keep me\n")
    one_line_error(run(_post("compare", d, "--out", tmp_path / "out", "--quiet")), "out: exists and is not a directory")
    assert (tmp_path / "out").read_text() == "keep me\n"


def test_outputs_follow_the_umask_and_stay_quiet(tmp_path):
    d = _run_dir(tmp_path)
    r = run(_post("analyze", d, "--quiet"), preexec_fn=lambda: os.umask(0o022))
    assert r.returncode == 0 and r.stderr == "", r.stderr      # no meshio overflow warning either
    for p in (d / "analysis").iterdir():
        assert stat.S_IMODE(p.stat().st_mode) == 0o644, p


def test_power_law_run_without_a_viscosity_analyses(tmp_path):
    cfg = eg.config(**{"release.n_particles": 100, "fluid.model": "powerLaw", "fluid.name": "powerLaw"})
    cfg["fluid"]["mu"] = None
    d = _run_dir(tmp_path, cfg=cfg)
    r = run(_post("analyze", d, "--quiet"))
    assert r.returncode == 0, r.stderr


def test_figures_of_runs_without_impacts_warn(tmp_path):
    impacts, snaps = eg.pair_tables(SPECS)
    d = eg.write_run(tmp_path / "run", impacts=impacts.iloc[:0], snapshots=snaps, stl=True,
                     cfg=eg.config(**{"release.n_particles": 100}))
    assert run(_post("analyze", d, "--quiet")).returncode == 0
    r = run(_post("figures", d, "--out", tmp_path / "figs"))
    assert r.returncode == 0
    assert "warning: no reducing-wall impact in any of the 1 run(s): the figures have axes and no data" in r.stderr


def test_overlapping_contacts_of_one_particle(tmp_path):
    def overlap(frame):
        extra = frame.iloc[[0]].copy()
        extra["t_on"] = frame["t_on"].iloc[0] + 0.5 * (frame["t_off"].iloc[0] - frame["t_on"].iloc[0])
        extra["t_off"] = extra["t_on"] + 1e-5
        return pd.concat([frame, extra], ignore_index=True)
    d = _run_dir(tmp_path, overlap)
    one_line_error(run(_post("analyze", d, "--quiet")), "overlapping contacts of id 1, wall reducingWall",
                   "before the t_off")
    assert not (d / "analysis").exists()
