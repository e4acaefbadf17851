"""Run the packaged OpenFOAM and MPI executables on a case, with RunFunctions-style logs (log.<app>)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path
from typing import Sequence

from .. import ROOT

# where `make setup` builds coupling/ (FOAM_USER_APPBIN / FOAM_USER_LIBBIN of the dev prefix)
COUPLING_PLATFORM = ROOT / ".foam-dev" / "user" / "platforms" / "linux64GccDPInt32Opt"


class FoamError(RuntimeError):
    """An OpenFOAM (or mpirun) step failed; the message names the step and its log."""


def foam_path_problem(path: Path) -> str:
    """Why OpenFOAM cannot run a case under ``path`` ('' when it can): it splits its arguments and file names
    at white space, so a case path with a space, tab or newline fails deep inside gmshToFoam or the solver."""
    text = str(Path(path).resolve())
    if any(c.isspace() for c in text):
        return f"{text} has white space in its path, which OpenFOAM cannot use; choose a path without spaces"
    return ""


def foam_env() -> dict[str, str]:
    """Environment for the Debian OpenFOAM binaries: they need WM_PROJECT_DIR to find etc/controlDict."""
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    env.setdefault("USER", "root" if os.getuid() == 0 else env.get("LOGNAME", "user"))
    env["PATH"] = f"{COUPLING_PLATFORM / 'bin'}:{env.get('PATH', '')}"
    env["LD_LIBRARY_PATH"] = f"{COUPLING_PLATFORM / 'lib'}:{env.get('LD_LIBRARY_PATH', '')}".rstrip(":")
    return env


def mpirun_prefix(np: int) -> list[str]:
    """``mpirun -np N`` with the flags this machine needs (root, oversubscription on 2 cores)."""
    exe = shutil.which("mpirun")
    if exe is None:
        raise FoamError("mpirun not found: install openmpi-bin (make setup)")
    cmd = [exe, "-np", str(np), "--oversubscribe"]
    if os.getuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd


#: cells of the pressure solver's coarsest GAMG level, summed over the ranks. GAMG agglomerates each rank's
#: cells on their own, so a per-rank nCellsInCoarsestLevel gives np times the coarse cells on np ranks and another
#: convergence; dividing this total by np gives serial and parallel runs one hierarchy. Measured on the test mesh
#: (40,900 cells, 50 pimpleFoam steps): 10 / 50 / 200 / 400 / 800 / 1,600 coarse cells take 2,306 / 1,869 /
#: 1,468 / 1,177 / 990 / 856 PCG iterations in 14.6 / 12.0 / 9.8 / 8.9 / 8.9 / 10.6 s serial, and 400 cells as
#: 2 x 200 take 1,174 iterations in 4.9 s on 2 ranks
PRESSURE_COARSEST_CELLS = 400


def pressure_coarsest_cells(np: int) -> int:
    """nCellsInCoarsestLevel of the pressure solver on ``np`` ranks (see PRESSURE_COARSEST_CELLS)."""
    return max(10, round(PRESSURE_COARSEST_CELLS / max(1, np)))


def solver_iterations(log: Path, field: str) -> int:
    """Linear-solver iterations of ``field`` (p, Ux, ...) summed over a run, from an OpenFOAM solver's log
    (its 'Solving for <field>, ... No Iterations <n>' lines)."""
    pattern = re.compile(rf"Solving for {re.escape(field)}, .*No Iterations (\d+)")
    return sum(int(m.group(1)) for m in pattern.finditer(Path(log).read_text(errors="replace")))


def time_dirs(case_dir: Path) -> list[Path]:
    """Time directories of an OpenFOAM case, sorted by time (0 included)."""
    out = []
    for p in case_dir.iterdir() if case_dir.is_dir() else []:
        try:
            out.append((float(p.name), p))
        except ValueError:
            continue
    return [p for _, p in sorted(out) if p.is_dir()]


def _last_error(log: Path) -> str:
    text = log.read_text(errors="replace") if log.exists() else ""
    m = re.search(r"--> FOAM FATAL (?:IO )?ERROR:?\s*\n?(.*?)\n\s*\n", text, re.S)
    if m:
        return " ".join(m.group(1).split())[:300]
    tail = [ln for ln in text.strip().splitlines() if ln.strip()][-1:] or ["(empty log)"]
    return tail[0][:300]


def stop_process(proc: subprocess.Popen, grace_s: float = 10.0) -> None:
    """Stop a solver the command is leaving (Ctrl-C, SIGTERM): SIGTERM first, which mpirun passes on to its
    ranks (a SIGKILL would leave them running without it), then SIGKILL if it has not ended within grace_s."""
    if proc.poll() is not None:
        return
    proc.terminate()
    try:
        proc.wait(timeout=grace_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def run_foam(app: str, case: Path, args: Sequence[str] = (), *, np: int = 1, log_name: str | None = None,
             check: bool = True, cwd: Path | None = None) -> Path:
    """Run ``app`` in ``case`` (in parallel with ``-parallel`` when np > 1); output to ``case/log.<name>``.

    With ``cwd`` the process runs there and is given ``-case <case>`` (the coupled solver runs in the DEM
    folder, so that LIGGGHTS finds its relative paths)."""
    exe = shutil.which(app, path=foam_env()["PATH"])
    if exe is None:
        raise FoamError(f"{app} not found on PATH nor in {COUPLING_PLATFORM / 'bin'}: run `make setup`")
    cmd = [exe, *args]
    if cwd is not None:
        cmd += ["-case", str(Path(case).resolve())]
    if np > 1:
        cmd = mpirun_prefix(np) + cmd + ["-parallel"]
    log = case / f"log.{log_name or app}"
    with open(log, "w") as fh:
        proc = subprocess.Popen(cmd, cwd=cwd or case, env=foam_env(), stdout=fh, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL)
        try:
            proc.wait()
        except BaseException:
            stop_process(proc)
            raise
    if check and proc.returncode != 0:
        raise FoamError(f"{app} failed (exit {proc.returncode}) in {case}: {_last_error(log)} (see {log})")
    return log


def set_dict_entry(case_dir: Path, dict_file: str, entry: str, value: object) -> None:
    """Set one keyword of an OpenFOAM dictionary of a case (``entry``: a keyword, or a/b/c into sub-dictionaries),
    through foamlib; the rest of the file is kept."""
    from foamlib import FoamFile

    keys = tuple(entry.split("/"))
    FoamFile(Path(case_dir) / dict_file)[keys if len(keys) > 1 else keys[0]] = value
