"""Allclean removes what the toolkit wrote into a member directory it can prove is one, and nothing else."""

from __future__ import annotations

import shutil

import pytest

from ..conftest import ROOT, SHIPPED_CASE
from .conftest import decoys, one_line_error, run, snapshot

ALLCLEAN = ROOT / "cases" / "contraction" / "Allclean"


def _member(d, *, extra: dict[str, str] | None = None):
    d.mkdir(parents=True)
    shutil.copy(SHIPPED_CASE, d / "member.toml")
    for sub in ("flow/constant", "DEM/post", "CFD/0", "analysis", ".done"):
        (d / sub).mkdir(parents=True)
    (d / "DEM" / "post" / "impacts.csv").write_text("id\n")
    (d / "run.json").write_text("{}\n")
    (d / "log.mesh").write_text("# step mesh\n")
    (d / ".done" / "mesh").write_text("1.0\n")
    for name, text in (extra or {}).items():
        (d / name).write_text(text)
    return d


def test_a_member_directory_is_removed(tmp_path):
    m = _member(tmp_path / "m")
    keep = decoys(tmp_path)
    before = snapshot(keep)
    r = run([ALLCLEAN, "-dir", m], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert not m.exists() and snapshot(keep) == before


def test_foreign_files_are_kept_and_named(tmp_path):
    m = _member(tmp_path / "m", extra={"my-notes.txt": "mine\n"})
    r = run([ALLCLEAN, "-dir", "m"], cwd=tmp_path)     # relative to the caller's directory
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in m.iterdir()) == ["my-notes.txt"]
    assert "kept 1 the toolkit did not write: my-notes.txt" in r.stdout


@pytest.mark.parametrize("why", ["positional", "missing", "symlink", "no-member-toml", "not-a-case", "file",
                                 "no-value"])
def test_refused_with_one_line_and_nothing_touched(tmp_path, why):
    keep = decoys(tmp_path)
    m = _member(tmp_path / "m")
    (tmp_path / "plain").mkdir()
    (tmp_path / "plain" / "data.csv").write_text("1,2\n")
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "member.toml").write_text("not = [toml\n")
    (tmp_path / "bad" / "results.csv").write_text("1\n")
    (tmp_path / "link").symlink_to(m)
    (tmp_path / "afile").write_text("x\n")
    args, fragments = {
        "positional": ([str(m)], ("unknown argument", "allowed: -dir RUN_DIR")),
        "missing": (["-dir", str(tmp_path / "nowhere")], ("nowhere: not found",)),
        "symlink": (["-dir", str(tmp_path / "link")], ("is a symbolic link",)),
        "no-member-toml": (["-dir", str(tmp_path / "plain")], ("not a member directory (no member.toml)",)),
        "not-a-case": (["-dir", str(tmp_path / "bad")], ("its member.toml is not a case file",)),
        "file": (["-dir", str(tmp_path / "afile")], ("is not a directory",)),
        "no-value": (["-dir"], ("-dir needs a directory",)),
    }[why]
    before = snapshot(tmp_path)
    one_line_error(run([ALLCLEAN, *args], cwd=tmp_path), *fragments)
    assert snapshot(tmp_path) == before and keep.exists()
