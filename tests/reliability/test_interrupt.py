"""Ctrl-C (SIGINT to the whole process group) and SIGTERM (``kill PID``, ``timeout``) during a real steady flow:
one line, the command ended by that signal (as a shell loop or a scheduler expects), the solver stopped with
the command (no simpleFoam left running in the run directory) and run.json saying the step failed (interrupted),
not that it is running."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ..conftest import DEFAULT_CASE, ROOT, require

pytestmark = pytest.mark.openfoam


def _solvers_in(run_dir: Path) -> list[int]:
    """Live processes whose working directory is inside run_dir (simpleFoam runs in run_dir/flow)."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cwd = os.readlink(proc / "cwd")
            state = (proc / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z" and cwd.startswith(str(run_dir)):
            found.append(int(proc.name))
    return found


def _default_sigint() -> None:
    # what an interactive shell gives a foreground command (a background job of a script ignores SIGINT)
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize("sig, group, np_", [(signal.SIGINT, True, 1), (signal.SIGTERM, False, 1),
                                             (signal.SIGTERM, False, 2)], ids=["ctrl-c", "kill", "kill-2-ranks"])
def test_interrupted_flow_stops_the_solver_and_says_so(tmp_path, sig, group, np_):
    """With 2 ranks only the command gets the signal (``kill PID``): mpirun and its ranks must stop with it."""
    require("simpleFoam", "gmshToFoam", "mpirun")
    run_dir = tmp_path / "member"
    proc = subprocess.Popen([sys.executable, "-m", "contraction.cli", "flow", str(DEFAULT_CASE), "--run-dir",
                             str(run_dir), "--np", str(np_)], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, stdin=subprocess.DEVNULL, start_new_session=True,
                            preexec_fn=_default_sigint)
    log = run_dir / "flow" / "log.simpleFoam"
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None and "Time = 3\n" not in (
                log.read_text() if log.is_file() else ""):
            time.sleep(0.1)
        assert proc.poll() is None, "the flow ended before it could be interrupted: " + proc.stderr.read()
        assert _solvers_in(run_dir), "no solver running in the run directory"
        if group:
            os.killpg(proc.pid, sig)
        else:
            os.kill(proc.pid, sig)
        out, err = proc.communicate(timeout=60)
        assert proc.returncode == -sig, err
        assert err.strip().splitlines() == [f"contraction: interrupted ({sig.name}): stopped; a step that was "
                                            "running is not marked done"]
        deadline = time.monotonic() + 15
        while _solvers_in(run_dir) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert not _solvers_in(run_dir), "the solver outlived the interrupted command"
    finally:                         # whatever failed above: nothing of this test is left running
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        for pid in _solvers_in(run_dir):
            os.kill(pid, signal.SIGKILL)
    record = json.loads((run_dir / "run.json").read_text())
    assert record["status"] == "flow-failed" and record["failure"] == "interrupted"
    assert not (run_dir / "flow" / "flow-summary.json").exists()


def test_interrupted_meshing_is_not_a_sudden_death(tmp_path):
    """SIGTERM while gmsh meshes (gmsh.initialize resets SIGTERM's action in the C library, out of Python's sight,
    and a handler's exception inside a gmsh call becomes a ctypes.ArgumentError): the signal takes effect when
    gmsh returns, and the command ends by it with its one line; before, it vanished without a word, or printed a
    traceback."""
    proc = subprocess.Popen([sys.executable, "-m", "contraction.cli", "mesh", str(DEFAULT_CASE), "--out",
                             str(tmp_path / "mesh"), "--set", "mesh.preset=fine"], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        # start-up ~0.6 s, then gmsh meshes the fine preset for ~10 - 15 s (the medium one now takes under 3 s
        # into a tmpfs, too short to be caught meshing)
        time.sleep(3.0)
        assert proc.poll() is None, "the meshing ended before it could be interrupted: " + proc.stderr.read()
        os.kill(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == -signal.SIGTERM, err
    assert err.strip().splitlines() == ["contraction: interrupted (SIGTERM): stopped; a step that was running is "
                                        "not marked done"], err
