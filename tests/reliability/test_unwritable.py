"""Folders the toolkit cannot write: one line naming the folder, a non-zero exit, nothing written, no traceback.

The folders are made read-only: by their permission bits for a user, and for root (the CI machine runs the tests
as root, whom the bits do not stop) with the immutable flag, ``chattr +i``; only where root meets a file system
without that flag are the tests skipped, saying so."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from ..conftest import ROOT, SHIPPED_CASE
from .conftest import decoys, one_line_error, run, snapshot

FIXTURE_RUN = ROOT / "tests" / "fixtures" / "run_small"
CONTRACTION = [sys.executable, "-m", "contraction.cli"]
EROSION_POST = [sys.executable, "-m", "erosion_post.cli"]


@contextmanager
def immutable(*dirs: Path) -> Iterator[None]:
    """The folders unwritable for this user: read-only permission bits for a user, the immutable flag for root
    (whom the bits do not stop)."""
    if os.getuid() != 0:
        modes = {d: d.stat().st_mode for d in dirs}
        try:
            for d in dirs:
                d.chmod(0o555)
            yield
        finally:
            for d, mode in modes.items():
                d.chmod(mode)
        return
    chattr = shutil.which("chattr")
    if chattr is None:
        pytest.fail("chattr not found: make setup installs e2fsprogs, which has it")
    done = []
    try:
        for d in dirs:
            if subprocess.run([chattr, "+i", str(d)], capture_output=True).returncode != 0:
                pytest.skip(f"{d}: the file system has no immutable flag (chattr +i failed), and root ignores "
                            "the permission bits")
            done.append(d)
        yield
    finally:
        for d in done:
            subprocess.run([chattr, "-i", str(d)], capture_output=True)


def test_member_in_an_unwritable_run_directory(tmp_path):
    run_dir = tmp_path / "member"
    run_dir.mkdir()
    shutil.copy2(SHIPPED_CASE, run_dir / "member.toml")
    keep = decoys(tmp_path)
    before = snapshot(tmp_path)
    with immutable(run_dir):
        one_line_error(run([*CONTRACTION, "member", "--run-dir", run_dir]), str(run_dir), "could not create")
    assert snapshot(tmp_path) == before and keep.is_dir()


def test_flow_under_an_unwritable_folder(tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir()
    before = snapshot(tmp_path)
    with immutable(locked):
        one_line_error(run([*CONTRACTION, "flow", SHIPPED_CASE, "--run-dir", locked / "run"]), str(locked / "run"))
    assert snapshot(tmp_path) == before


def test_sweep_into_an_unwritable_runs_folder(tmp_path):
    locked = tmp_path / "runs"
    locked.mkdir()
    before = snapshot(tmp_path)
    with immutable(locked):
        one_line_error(run([*CONTRACTION, "sweep", SHIPPED_CASE, "--study", "s", "--runs-dir", locked,
                            "--render-only"]), str(locked / "s"))
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("target", ["run_dir", "parent"])
def test_allrun_into_an_unwritable_run_directory(tmp_path, target):
    locked = tmp_path / "locked"
    locked.mkdir()
    run_dir = locked if target == "run_dir" else locked / "member"
    before = snapshot(tmp_path)
    with immutable(locked):
        one_line_error(run(["bash", ROOT / "cases/contraction/Allrun", "-dir", run_dir]),
                       f"cannot write the run directory {run_dir}")
    assert snapshot(tmp_path) == before


def test_analyze_of_an_unwritable_run(tmp_path):
    run_dir = tmp_path / "run"
    shutil.copytree(FIXTURE_RUN, run_dir)
    before = snapshot(tmp_path)
    with immutable(run_dir):
        one_line_error(run([*EROSION_POST, "analyze", run_dir]), f"{run_dir}: not writable")
    assert snapshot(tmp_path) == before


def test_analyze_profiles_into_an_unwritable_folder(tmp_path):
    run_dir, locked = tmp_path / "run", tmp_path / "locked"
    shutil.copytree(FIXTURE_RUN, run_dir)
    locked.mkdir()
    before = snapshot(tmp_path)
    with immutable(locked):
        one_line_error(run([*EROSION_POST, "analyze", run_dir, "--profiles", locked / "p"]),
                       f"{locked}: not writable")
    assert snapshot(tmp_path) == before
