"""One member of a study (velocity x fluid x seed), end to end, as ``cases/contraction/Allrun`` runs it:

    mesh     gmsh O-grid -> gmshToFoam -> checkMesh; DEM wall STLs; inlet profile   (flow/)
    flow     steady liquid flow (simpleFoam), checked against developed-flow theory  (flow/flow-summary.json)
             (with run.flow_cache, as in a sweep: both taken from the study's shared flows, flowcache.py)
    dem      coupled case CFD/ from the converged flow, DEM input and release from the seed  (CFD/, DEM/)
    coupled  couplingFoam + LIGGGHTS: event tables DEM/post/*.csv                     (CFD/coupled-summary.json)
    analyze  erosion-post analyze                                                     (analysis/)

The member's case file is ``<run_dir>/member.toml``. Each step logs to ``<run_dir>/log.<step>`` and leaves
``<run_dir>/.done/<step>`` when it succeeded; ``.done/member`` marks the end. A marker records the step's wall
time, a digest of its inputs (the case-file parameters the step reads, and the marker of the step before it) and
a stamp of its own. A step counts as done only when its digest matches the member's current inputs and its
outputs (``STEP_OUTPUTS``) exist: a member.toml edited after the run, or an event table deleted, makes that step
and every later one run again, with a line saying why.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
import time
import traceback
from pathlib import Path
from typing import Callable

from ..config.caseconfig import Case, CaseError, load_case
from .rundir import (  # noqa: F401
    OWNED_ENTRIES,
    RUN_FILE,
    STEPS,
    MemberBusy,
    done_marker,
    member_file,
    member_lock,
    step_log,
    update_run,
    write_marker,
)


class StepError(RuntimeError):
    """A member step failed (one line: the step, the reason, the log)."""


def is_done(run_dir: Path, step: str) -> bool:
    """Whether the step's marker exists (see :func:`step_state` for whether it is still valid)."""
    return done_marker(run_dir, step).is_file()


#: the case-file sections (Case.to_dict) each step reads; a later step reads everything its predecessors read
_STEP_READS = {"mesh": ("geometry", "mesh", "stl", "flow_cache"), "flow": ("fluid", "flow"),
               "dem": ("coupling", "dem"), "coupled": (), "analyze": ()}
STEP_INPUTS: dict[str, tuple[str, ...]] = {
    step: tuple(k for s in STEPS[:i + 1] for k in _STEP_READS[s]) for i, step in enumerate(STEPS)}
#: what a done step leaves in the run directory: a done step with one of them missing is done again
STEP_OUTPUTS: dict[str, tuple[str, ...]] = {
    "mesh": ("flow/constant/polyMesh/faces", "flow/mesh-summary.json", "DEM/meshes/reducingWall.stl"),
    "flow": ("flow/flow-summary.json",),
    "dem": ("CFD/system/controlDict", "DEM/in.coupled", "DEM/particles.data"),
    "coupled": ("CFD/coupled-summary.json", "DEM/post/impacts.csv"),
    "analyze": ("analysis/summary.json", "analysis/profile.csv", "analysis/impacts.csv"),
}


def _output_exists(run_dir: Path, output: str) -> bool:
    """Whether a step's output is there; an event table in either of its forms (docs/event-tables.md)."""
    path = run_dir / output
    if path.parent.name == "post" and path.suffix == ".csv":
        return path.exists() or path.with_suffix(".parquet").exists()
    return path.exists()


def _marker_fields(path: Path) -> dict[str, str]:
    """A marker's ``key value`` lines (its first line is the wall time in s, read by the report)."""
    try:
        lines = path.read_text().splitlines()
    except OSError:
        return {}
    return dict(ln.split(" ", 1) for ln in lines[1:] if " " in ln)


#: case-file options added after members were first recorded: at their default they read as their absence, so
#: that a member done before they existed is not redone for them
LATER_OPTIONS: dict[str, dict[str, object]] = {"coupling": {"added_mass": 0.0, "pressure_gradient": False,
                                                           "turbulent_dispersion": "none"},
                                              "dem.recorders": {"table_format": "csv", "snapshots_kept": "all"}}


def step_reads(case: Case, step: str) -> dict[str, object]:
    """The case-file sections ``step`` reads (Case.to_dict), without the later options at their defaults."""
    d = case.to_dict()
    reads = {k: d[k] for k in STEP_INPUTS[step]}
    for section, defaults in LATER_OPTIONS.items():
        *outer, name = section.split(".")
        holder = reads
        for key in outer:
            holder = holder.get(key) if isinstance(holder, dict) else None
        if isinstance(holder, dict) and isinstance(holder.get(name), dict):
            holder[name] = {k: v for k, v in holder[name].items() if not (k in defaults and v == defaults[k])}
    return reads


def step_digest(case: Case, step: str, run_dir: Path) -> str:
    """The digest of what ``step`` is done from: the case-file sections it reads (step_reads) and the stamp of
    the step before it (so that a step redone makes every later one stale)."""
    i = STEPS.index(step)
    before = _marker_fields(done_marker(run_dir, STEPS[i - 1])).get("stamp", "") if i else ""
    text = json.dumps({"step": step, "reads": step_reads(case, step), "after": before},
                      sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def step_state(case: Case, run_dir: Path, step: str) -> str:
    """'' when the step is done and still valid, else why it must run: 'not done', 'its inputs changed ...',
    'its output ... is missing'."""
    marker = done_marker(run_dir, step)
    if not marker.is_file():
        return "not done"
    fields = _marker_fields(marker)
    # a marker without a digest was written before digests were recorded: its outputs decide
    if "inputs" in fields and fields["inputs"] != step_digest(case, step, run_dir):
        return "its inputs changed since it was done (member.toml, or an earlier step done again)"
    missing = [o for o in STEP_OUTPUTS[step] if not _output_exists(run_dir, o)]
    if missing:
        return f"its output {missing[0]} is missing"
    return ""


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
    warnings = [ln.split("warning: ", 1)[-1] for ln in proc.stderr.splitlines() if "warning:" in ln]
    return {"erosion-post": proc.stdout.strip().splitlines()[-1] if proc.stdout.strip() else "done",
            "warnings": warnings}


STEP_FUNCTIONS: dict[str, Callable[[Case, Path], dict]] = {
    "mesh": _mesh, "flow": _flow, "dem": _dem, "coupled": _coupled, "analyze": _analyze,
}


def run_step(step: str, case: Case, run_dir: Path) -> dict:
    """Run one step with its log; raises StepError (one line) on failure."""
    log = step_log(run_dir, step)
    t0 = time.perf_counter()
    if (run_dir / RUN_FILE).is_file():
        update_run(run_dir, {"status": f"{step}-running"}, remove=("failure",))
    with open(log, "w") as fh:
        fh.write(f"# step {step} of member {run_dir.name}\n")
        try:
            result = STEP_FUNCTIONS[step](case, run_dir)
        except KeyboardInterrupt:
            # Ctrl-C or SIGTERM (cli.Terminated): the child process is gone; the record says the step failed
            fh.write(f"# step {step} interrupted\n")
            if (run_dir / RUN_FILE).is_file():
                update_run(run_dir, {"status": f"{step}-failed", "failure": "interrupted"})
            raise
        except Exception as exc:  # noqa: BLE001 - every failure of a step is reported the same way
            fh.write(traceback.format_exc())
            reason = " ".join(str(exc).split()) or type(exc).__name__
            # the record the report reads (rundir.member_state), also for a member run outside a sweep
            update_run(run_dir, {"status": f"{step}-failed", "failure": reason})
            raise StepError(f"step {step} failed: {reason} (see {log})") from None
        elapsed = time.perf_counter() - t0
        fh.write(json.dumps(result, indent=2, default=str) + "\n")
        fh.write(f"# step {step} done in {elapsed:.1f} s\n")
    update_run(run_dir, {"status": f"{step}-done"})
    digest = step_digest(case, step, run_dir)
    write_marker(run_dir, step, elapsed, digest, f"{time.time_ns()}-{digest[:8]}")
    return result


#: what an interrupted step resumes from: an earlier run of the step that finished (and then no longer held) must
#: not be resumed from, so a step done again drops it first
STEP_RESUME_STATE: dict[str, tuple[str, ...]] = {"coupled": ("DEM/restart", "exchange")}

class CleanError(RuntimeError):
    """A directory Allclean refuses to touch (one line: which and why)."""


def clean_member(run_dir: Path) -> tuple[list[str], list[str]]:
    """Remove what the toolkit wrote into a member directory; returns (removed, kept) entry names.

    The directory must be a real one (not a symlink) holding a readable member case file (member.toml): the
    toolkit's own marker. Only the entries of :data:`OWNED_ENTRIES` are removed; anything else is kept and named,
    and the directory itself goes only when nothing is left in it. A member another command holds (its
    .member.lock) is left alone: MemberBusy."""
    run_dir = Path(run_dir)
    check_member_dir(run_dir)
    with member_lock(run_dir, "contraction clean"):
        return remove_owned(run_dir)


def check_member_dir(run_dir: Path) -> None:
    """CleanError unless ``run_dir`` is provably a member directory the toolkit rendered: a real directory (not
    a symbolic link) holding a member.toml that is a case file."""
    if run_dir.is_symlink():
        raise CleanError(f"{run_dir} is a symbolic link: give the member directory itself "
                         f"({run_dir.resolve()})")
    if not run_dir.exists():
        raise CleanError(f"{run_dir}: not found")
    if not run_dir.is_dir():
        raise CleanError(f"{run_dir} is not a directory")
    if not member_file(run_dir).is_file():
        raise CleanError(f"{run_dir} is not a member directory (no member.toml): left alone")
    try:
        load_case(member_file(run_dir))
    except CaseError as exc:
        raise CleanError(f"{run_dir} is not a member directory: its member.toml is not a case file ({exc}); "
                         "left alone") from None


def remove_owned(run_dir: Path) -> tuple[list[str], list[str]]:
    """The removal of :func:`clean_member` for a caller that checked the directory and holds its lock: the entries
    of :data:`OWNED_ENTRIES` go, the others are kept; the directory too when nothing is left. (removed, kept)"""
    removed, kept = [], []
    for entry in sorted(run_dir.iterdir(), key=lambda p: p.name):
        if entry.name not in OWNED_ENTRIES:
            kept.append(entry.name)
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry)
        else:
            entry.unlink()
        removed.append(entry.name)
    if not kept:
        run_dir.rmdir()
    return removed, kept


def stale_step(run_dir: Path) -> str:
    """'' when every step of a finished member still holds, else '<step>: why' for the first that does not.
    A member without a readable member.toml cannot be judged: '' (running it would report the case file)."""
    try:
        case = load_case(member_file(run_dir))
    except CaseError:
        return ""
    for step in STEPS:
        why = step_state(case, Path(run_dir), step)
        if why:
            return f"{step}: {why}"
    return ""


def run_member(run_dir: str | Path, np: int | None = None, until: str | None = None,
               echo: Callable[[str], None] = print) -> None:
    """Run the member's remaining steps (up to ``until``)."""
    run_dir = Path(run_dir)
    if not member_file(run_dir).is_file():
        raise CaseError(f"{member_file(run_dir)} not found (a member directory holds its member.toml)")
    from .foamrun import foam_path_problem
    problem = foam_path_problem(run_dir)
    if problem:
        raise CaseError(f"--run-dir: {problem}")
    if until is not None and until not in STEPS:
        raise CaseError(f"--until {until!r} is not a step; allowed: {', '.join(STEPS)}")
    overrides = [f"run.np={np}"] if np is not None else []
    case = load_case(member_file(run_dir), overrides)
    with member_lock(run_dir, f"contraction member --run-dir {run_dir}"):
        _run_steps(case, run_dir, until, echo)


def _run_steps(case: Case, run_dir: Path, until: str | None, echo: Callable[[str], None]) -> None:
    for step in STEPS:
        why = step_state(case, run_dir, step)
        if not why:
            echo(f"{run_dir.name}: {step} already done")
        else:
            # a step that did not finish (or no longer holds) is redone, and so is everything after it
            if why != "not done":
                echo(f"{run_dir.name}: {step} was done, but {why}: doing it and the steps after it again")
            for later in STEPS[STEPS.index(step):]:
                if why != "not done" or is_done(run_dir, later):
                    # a finished run's resume state is no interrupted run's: start those steps over
                    for rel in STEP_RESUME_STATE.get(later, ()):
                        shutil.rmtree(run_dir / rel, ignore_errors=True)
                done_marker(run_dir, later).unlink(missing_ok=True)
            done_marker(run_dir, "member").unlink(missing_ok=True)
            echo(f"{run_dir.name}: {step} ...")
            run_step(step, case, run_dir)
        if step == until:
            return
    done_marker(run_dir, "member").write_text("done\n")
    echo(f"{run_dir.name}: done")
