"""Allrun's arguments: a missing value, too many ranks, a directory as case file, a path with a space; relative
paths from the caller's directory. Each refused with one line before anything is written."""

from __future__ import annotations

import os

import pytest

from ..conftest import ROOT, SHIPPED_CASE
from .conftest import one_line_error, run, snapshot

ALLRUN = ROOT / "cases" / "contraction" / "Allrun"


@pytest.mark.parametrize("args, fragments", [
    (["-np"], ("-np needs a value",)),
    (["-dir"], ("-dir needs a value",)),
    (["-np", "1000"], ("-np 1000 is more than the", f"allowed: 1 to {os.cpu_count()}")),
    (["-np", "two"], ("-np two must be a positive integer",)),
    (["-np", "0"], ("-np 0 must be a positive integer",)),
    (["-case", "."], ("is a directory, not a case file",)),
    (["-case", "nothere.toml"], ("nothere.toml not found",)),
    (["-dir", "with space/m"], ("has a space in its path",)),
    (["--bogus"], ("unknown option --bogus", "allowed: -np N, -case FILE, -dir DIR")),
])
def test_bad_arguments(tmp_path, args, fragments):
    before = snapshot(tmp_path, ROOT / "cases")
    one_line_error(run([ALLRUN, *(["-dir", "m"] if "-dir" not in args else []), *args], cwd=tmp_path, timeout=30),
                   *fragments)
    assert snapshot(tmp_path, ROOT / "cases") == before


def test_relative_case_is_taken_from_the_callers_directory(tmp_path):
    # a case file that check refuses: the refusal names the caller's file, and nothing lands in cases/
    (tmp_path / "my.toml").write_text(SHIPPED_CASE.read_text().replace("inlet_velocity = 2.5", "inlet_velocity = -1"))
    before = snapshot(ROOT / "cases")
    r = run([ALLRUN, "-case", "my.toml", "-dir", "runs/my"], cwd=tmp_path, timeout=60)
    assert r.returncode != 0 and "inlet_velocity" in r.stderr, r.stderr
    assert snapshot(ROOT / "cases") == before
    assert not (tmp_path / "runs" / "my" / "member.toml").exists()
