"""Helpers of the reliability suite: every bad input gets a non-zero exit, one line on stderr naming the input and
what is allowed, no traceback, and nothing written, changed or deleted outside what the command owns (decoys)."""

from __future__ import annotations

import subprocess
from pathlib import Path

from ..conftest import ROOT


def snapshot(*dirs: Path) -> dict[str, tuple[int, int, bytes]]:
    """(mtime_ns, size, first bytes) of every file and link below the directories: shows any change."""
    out: dict[str, tuple[int, int, bytes]] = {}
    for d in dirs:
        for p in sorted(d.rglob("*")):
            st = p.lstat()
            head = p.read_bytes()[:64] if p.is_file() and not p.is_symlink() else b""
            out[str(p)] = (st.st_mtime_ns, st.st_size, head)
        out[str(d)] = (0, int(d.exists()), b"")
    return out


def decoys(base: Path) -> Path:
    """A scratch tree a command must not touch: a user's notes and data beside and inside run-like folders."""
    d = base / "decoys"
    (d / "project" / "data").mkdir(parents=True)
    (d / "project" / "notes.txt").write_text("my notes\n")
    (d / "project" / "data" / "measurements.csv").write_text("L_mm,depth_um\n0.5,3\n")
    return d


def one_line_error(proc: subprocess.CompletedProcess, *fragments: str) -> str:
    """The command failed with exactly one non-empty line on stderr holding every fragment, no traceback."""
    assert proc.returncode != 0, (proc.stdout, proc.stderr)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert "Traceback" not in proc.stderr, proc.stderr
    assert len(lines) == 1, proc.stderr
    for f in fragments:
        assert f in lines[0], (f, lines[0])
    return lines[0]


def run(cmd: list[str | Path], cwd: Path = ROOT, timeout: float = 120, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, cwd=cwd, timeout=timeout,
                          stdin=subprocess.DEVNULL, **kw)
