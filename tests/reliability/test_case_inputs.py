"""Case files, --set overrides and sweep arguments: one line naming the input and what is allowed, exit non-zero,
nothing written (the runs directory of the attempt stays empty)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from ..conftest import ROOT, SHIPPED_CASE
from .conftest import decoys, one_line_error, run, snapshot


def _contraction(*args) -> list[str]:
    return [sys.executable, "-m", "contraction.cli", *map(str, args)]


@pytest.mark.parametrize("case, sets, fragments", [
    ("dir", [], ("is a directory; give the .toml file",)),
    ("binary", [], ("not a text file (a case file is UTF-8 TOML)",)),
    ("broken", [], ("not valid TOML",)),
    ("shipped", ["geometry.D2=" + "1" * 400], ("geometry.D2", "(400 digits) is not a finite number",)),
    ("shipped", ["mesh.n_theta=" + "9" * 400], ("mesh.n_theta", "(400 digits) is out of range; allowed: 4 to 400")),
    ("shipped", ["geometry.D2=0.0001"], ("must each be at least 5 particle diameters",)),
    ("shipped", ["release.velocity_file=[1,2]"], ("release.velocity_file = [1, 2] is not a file name",)),
    ("shipped", ["release.velocity_file=nothere.txt"], ("nothere.txt not found", "case file's folder")),
    ("shipped", ["flow.inlet_velocity=1e-300"], ("flow.inlet_velocity", "out of range; allowed: [0.01, 100.0]")),
    ("shipped", ["mesh.wall_cell=0.0001"], ("more than 20,000,000 cells",)),
])
def test_bad_case_file(tmp_path, case, sets, fragments):
    path = {"dir": tmp_path / "adir", "binary": tmp_path / "bin.toml", "broken": tmp_path / "broken.toml",
            "shipped": SHIPPED_CASE}[case]
    (tmp_path / "adir").mkdir()
    (tmp_path / "bin.toml").write_bytes(b"\xff\xfe\x00\x01binary")
    (tmp_path / "broken.toml").write_text("[flow\ninlet_velocity = 2.5\n")
    keep = decoys(tmp_path)
    before = snapshot(tmp_path)
    args = [a for s in sets for a in ("--set", s)]
    one_line_error(run(_contraction("check", path, *args), cwd=tmp_path), *fragments)
    one_line_error(run(_contraction("mesh", path, "--out", tmp_path / "m", *args), cwd=tmp_path, timeout=60),
                   *fragments)
    assert snapshot(tmp_path) == before and keep.exists()


@pytest.mark.parametrize("velocities, fragments", [
    ("2.5,2.5000001", ("2.5000001 and 2.5 are the same velocity to the member names' 6 digits",)),
    ("2_5", ("'2_5' is not a number",)),
    ("1e-300", ("1e-300 is out of range; allowed: 0.01 to 100 m/s",)),
    ("inf", ("'inf' is not a number",)),
    ("1.5;2.5", ("'1.5;2.5' is not a number",)),
])
def test_bad_sweep_velocities(tmp_path, velocities, fragments):
    runs = tmp_path / "runs"
    runs.mkdir()
    one_line_error(run(_contraction("sweep", SHIPPED_CASE, "--study", "s", "--runs-dir", runs, "--velocities",
                                    velocities, "--render-only"), cwd=tmp_path), "--velocities", *fragments)
    assert list(runs.iterdir()) == []


def test_relative_velocity_file_follows_the_case_file(tmp_path):
    (tmp_path / "case").mkdir()
    case = tmp_path / "case" / "my.toml"
    case.write_text(SHIPPED_CASE.read_text())
    (tmp_path / "case" / "v.txt").write_text("1 0 0 -1\n")
    r = run(_contraction("check", case, "--set", "release.velocity_file=v.txt"), cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert str((tmp_path / "case" / "v.txt").resolve()) in r.stdout


@pytest.mark.parametrize("command", ["sweep", "flow", "member"])
def test_path_with_a_space_is_refused_up_front(tmp_path, command):
    spaced = tmp_path / "with space"
    if command == "sweep":
        args = ["sweep", SHIPPED_CASE, "--study", "s", "--runs-dir", spaced, "--render-only"]
    elif command == "flow":
        args = ["flow", SHIPPED_CASE, "--run-dir", spaced / "m"]
    else:
        (spaced / "m").mkdir(parents=True)
        (spaced / "m" / "member.toml").write_text(SHIPPED_CASE.read_text())
        args = ["member", "--run-dir", spaced / "m"]
    before = snapshot(tmp_path)
    one_line_error(run(_contraction(*args), cwd=tmp_path, timeout=60), "has white space in its path",
                   "OpenFOAM cannot use")
    assert snapshot(tmp_path) == before


def test_output_into_a_closed_pipe_ends_quietly():
    """`contraction check CASE | head -1`: the reader has gone before the output is written; the command stops
    with SIGPIPE's status (141) and no error line (not an 'error: Broken pipe' about a file it could not write)."""
    read_end, write_end = os.pipe()
    os.close(read_end)
    # buffered, as a user's shell has it: the output then reaches the pipe only when it is flushed
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    try:
        proc = subprocess.run(_contraction("check", SHIPPED_CASE), stdout=write_end, stderr=subprocess.PIPE,
                              text=True, cwd=ROOT, stdin=subprocess.DEVNULL, timeout=60, env=env)
    finally:
        os.close(write_end)
    assert proc.returncode == 141, proc.stderr
    assert proc.stderr == ""
