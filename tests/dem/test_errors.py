"""Malformed or missing DEM input: one clear line naming the input and the allowed values, non-zero exit,
nothing written."""

from __future__ import annotations

import subprocess

import pytest

from contraction.config.caseconfig import CaseError

from ..conftest import run_contraction
from .conftest import DEFAULT_CASE, case_with


@pytest.mark.parametrize("override,words", [
    ("dem.dt=1e-5", ["dem.dt", "Rayleigh", "30 %"]),
    ("release.mode=burst", ["release.mode", "layers, feed"]),
    ("materials.e_pw=1.5", ["materials.e_pw", "(0.0, 1.0]"]),
    ("dem.processors='2 x 1'", ["dem.processors", "'*' or a positive integer"]),
    ("dem.gravity=[0, 1]", ["dem.gravity", "three finite numbers"]),
    ("recorders.snapshot_every=-3", ["recorders.snapshot_every", "0 to"]),
    ("particles.colour=3", ["particles.colour", "allowed: d, rho"]),
    ("release.n_spread=70", ["release.n_spread", "n_per_layer"]),
])
def test_case_errors_are_one_line(override, words):
    with pytest.raises(CaseError) as exc:
        case_with(override)
    msg = str(exc.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg, msg


def test_cli_rejects_before_writing(tmp_path):
    run_dir = tmp_path / "run"
    proc = run_contraction("dem", DEFAULT_CASE, "--run-dir", run_dir, "--set", "dem.dt=1e-5")
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Rayleigh" in lines[0], proc.stderr
    assert not run_dir.exists()


def _driver(dem_driver, cwd, *args):
    return subprocess.run([str(dem_driver), *args], cwd=cwd, capture_output=True, text=True, timeout=60)


def test_driver_missing_input(dem_driver, tmp_path):
    proc = _driver(dem_driver, tmp_path, "-in", "in.missing", "-steps", "10")
    assert proc.returncode != 0
    assert "demDriver: error: DEM input in.missing not found" in proc.stderr
    assert not (tmp_path / "post").exists()


@pytest.mark.parametrize("args,text", [
    (["-steps", "10"], "-in is required"),
    (["-in", "x", "-steps", "ten"], "-steps ten: expected an integer >= 0"),
    (["-in", "x", "-steps", "1", "-bogus"], "unknown option '-bogus'"),
])
def test_driver_bad_arguments(dem_driver, tmp_path, args, text):
    proc = _driver(dem_driver, tmp_path, *args)
    assert proc.returncode != 0 and text in proc.stderr, proc.stderr


def test_driver_bad_recorder_settings(dem_driver, tmp_path):
    from contraction.steps.dem import render_dem
    render_dem(case_with("release.n_per_layer=6", "release.n_spread=0"), tmp_path)
    (tmp_path / "DEM" / "bad.txt").write_text("snapshotEvery 10\ncolour blue\n")
    proc = _driver(dem_driver, tmp_path / "DEM", "-in", "in.dem", "-steps", "10", "-recorders", "bad.txt")
    assert proc.returncode != 0
    assert "bad.txt:2: colour is not a recorder setting; allowed:" in proc.stderr, proc.stderr
    (tmp_path / "DEM" / "bad.txt").write_text("wallNames upstreamWall nowhere\n")
    proc = _driver(dem_driver, tmp_path / "DEM", "-in", "in.dem", "-steps", "10", "-recorders", "bad.txt")
    assert proc.returncode != 0
    assert "wall nowhere is not a mesh/surface fix ID" in proc.stderr, proc.stderr
    assert not (tmp_path / "DEM" / "post" / "impacts.csv").exists()


def test_missing_stl_is_named(dem_driver, tmp_path):
    from contraction.steps.dem import DemError, render_dem, run_driver
    render_dem(case_with("release.n_per_layer=6", "release.n_spread=0"), tmp_path)
    (tmp_path / "DEM" / "meshes" / "reducingWall.stl").unlink()
    with pytest.raises(DemError) as exc:
        run_driver(tmp_path / "DEM", 10)
    assert "reducingWall.stl" in str(exc.value) and "\n" not in str(exc.value)
