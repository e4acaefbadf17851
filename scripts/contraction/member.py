"""One member of a study (velocity x fluid x seed), end to end, as ``cases/contraction/Allrun`` runs it:

    mesh     gmsh O-grid -> gmshToFoam -> checkMesh; DEM wall STLs; inlet profile   (flow/)
    flow     steady liquid flow (simpleFoam), checked against developed-flow theory  (flow/flow-summary.json)
             (with run.flow_cache, as in a sweep: both taken from the study's shared flows, flowcache.py)
    dem      coupled case CFD/ from the converged flow, DEM input and release from the seed  (CFD/, DEM/)
    coupled  couplingFoam + LIGGGHTS: event tables DEM/post/*.csv                     (CFD/coupled-summary.json)
    analyze  erosion-post analyze                                                     (analysis/)

The member's case file is ``<run_dir>/member.toml``. Each step logs to ``<run_dir>/log.<step>`` and leaves
``<run_dir>/.done/<step>`` when it succeeded; a step already done is skipped. ``.done/member`` marks the end.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
import traceback
from pathlib import Path
from typing import Callable

from .caseconfig import Case, CaseError, load_case

STEPS = ("mesh", "flow", "dem", "coupled", "analyze")


class StepError(RuntimeError):
    """A member step failed (one line: the step, the reason, the log)."""


def member_file(run_dir: Path) -> Path:
    return Path(run_dir) / "member.toml"


def done_marker(run_dir: Path, step: str) -> Path:
    return Path(run_dir) / ".done" / step


def is_done(run_dir: Path, step: str) -> bool:
    return done_marker(run_dir, step).is_file()


def _mesh(case: Case, run_dir: Path) -> dict:
    from .flowcache import cache_root, take_flow
    from .flowcase import prepare_flow
    shutil.rmtree(run_dir / "flow", ignore_errors=True)
    root = cache_root(case, run_dir)
    if root is not None:
        # mesh and steady flow shared with the study's other members of the same flow
        summary = take_flow(case, run_dir, root)
        return {"flow_cache_entry": json.loads((run_dir / "run.json").read_text())["flow_cache_entry"],
                "cells": summary["cells"]}
    return prepare_flow(case, run_dir)


def _flow(case: Case, run_dir: Path) -> dict:
    from .flowcache import cache_root
    from .flowcase import solve_flow
    summary = run_dir / "flow" / "flow-summary.json"
    if cache_root(case, run_dir) is not None and summary.is_file():
        return json.loads(summary.read_text()) | {"from_cache": True}   # taken with the mesh
    return solve_flow(case, run_dir)


def _dem(case: Case, run_dir: Path) -> dict:
    from .coupled import prepare_coupled
    cfd = prepare_coupled(case, run_dir)
    return {"cfd": str(cfd)}


def _coupled(case: Case, run_dir: Path) -> dict:
    from .coupled import run_coupled
    return run_coupled(case, run_dir)


def _analyze(case: Case, run_dir: Path) -> dict:
    exe = Path(sys.executable).with_name("erosion-post")
    cmd = [str(exe) if exe.exists() else "erosion-post", "analyze", str(run_dir)]
    proc = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    if proc.returncode != 0:
        raise StepError(proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else
                        f"erosion-post exited with {proc.returncode}")
    return {"erosion-post": proc.stdout.strip().splitlines()[-1] if proc.stdout.strip() else "done"}


STEP_FUNCTIONS: dict[str, Callable[[Case, Path], dict]] = {
    "mesh": _mesh, "flow": _flow, "dem": _dem, "coupled": _coupled, "analyze": _analyze,
}


def run_step(step: str, case: Case, run_dir: Path) -> dict:
    """Run one step with its log; raises StepError (one line) on failure."""
    log = run_dir / f"log.{step}"
    t0 = time.perf_counter()
    with open(log, "w") as fh:
        fh.write(f"# step {step} of member {run_dir.name}\n")
        try:
            result = STEP_FUNCTIONS[step](case, run_dir)
        except Exception as exc:  # noqa: BLE001 - every failure of a step is reported the same way
            fh.write(traceback.format_exc())
            reason = " ".join(str(exc).split()) or type(exc).__name__
            raise StepError(f"step {step} failed: {reason} (see {log})") from None
        elapsed = time.perf_counter() - t0
        fh.write(json.dumps(result, indent=2, default=str) + "\n")
        fh.write(f"# step {step} done in {elapsed:.1f} s\n")
    marker = done_marker(run_dir, step)
    marker.parent.mkdir(exist_ok=True)
    marker.write_text(f"{elapsed:.3f}\n")
    return result


def run_member(run_dir: str | Path, np: int | None = None, until: str | None = None,
               echo: Callable[[str], None] = print) -> None:
    """Run the member's remaining steps (up to ``until``)."""
    run_dir = Path(run_dir)
    if not member_file(run_dir).is_file():
        raise CaseError(f"{member_file(run_dir)} not found (a member directory holds its member.toml)")
    if until is not None and until not in STEPS:
        raise CaseError(f"--until {until!r} is not a step; allowed: {', '.join(STEPS)}")
    overrides = [f"run.np={np}"] if np is not None else []
    case = load_case(member_file(run_dir), overrides)
    for step in STEPS:
        if is_done(run_dir, step):
            echo(f"{run_dir.name}: {step} already done")
        else:
            # a step that did not finish is redone, and so is everything after it
            for later in STEPS[STEPS.index(step):]:
                done_marker(run_dir, later).unlink(missing_ok=True)
            done_marker(run_dir, "member").unlink(missing_ok=True)
            echo(f"{run_dir.name}: {step} ...")
            run_step(step, case, run_dir)
        if step == until:
            return
    done_marker(run_dir, "member").write_text("done\n")
    echo(f"{run_dir.name}: done")
