#!/usr/bin/env python3
"""Benchmark of the coupling (not a test): on the contraction mesh, the same number of CFD steps of

    A  the stock pimpleFoam (liquid only)
    B  couplingFoam, two-way, 120 particles (the paper's two layers), the default d(alpha)/dt from the particle
       volume flux; also one-way (B1: the liquid does not feel the particles, the machinery of the coupling alone)
       and two-way with d(alpha)/dt differenced in time (B2: the layers' void fraction jumps from cell to cell)
    C  couplingFoam, two-way, 10,000 particles (a lattice filling the upstream pipe)
    D  LIGGGHTS alone (the packaged `liggghts` binary) on C's particles for the same DEM steps (its own loop
       time, the median of three runs: a 0.5 s loop varies by +-20 % from run to run here)

measured side by side in one run; prints B/A, C/A and DEM-part(C)/D (targets: <= 1.10, <= 1.5, <= 1.2).

    .venv/bin/python bench/bench_coupling.py [--preset medium] [--steps 50] [--out runs/bench-coupling]
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from contraction.caseconfig import load_case  # noqa: E402
from contraction.coupled import prepare_coupled, run_coupled  # noqa: E402
from contraction.dem import Particle, render_dem  # noqa: E402
from contraction.flowcase import prepare_flow, solve_flow  # noqa: E402
from contraction.foamrun import foam_env, run_foam  # noqa: E402
from contraction.inlet_profile import laminar_newtonian  # noqa: E402


def lattice_particles(n: int, D1: float, d: float, z0: float, U: float) -> list[Particle]:
    """n particles on a square lattice (spacing 1.6 d) in cross-sections of the upstream pipe from z0 on."""
    a = 1.6 * d
    R = D1 / 2 - d
    ring = [(x, y) for x in np.arange(-R, R, a) for y in np.arange(-R, R, a) if math.hypot(x, y) < R]
    out: list[Particle] = []
    z = z0
    while len(out) < n:
        for x, y in ring:
            if len(out) == n:
                break
            u = float(laminar_newtonian(np.array([math.hypot(x, y)]), D1 / 2, U)[0])
            out.append(Particle(len(out) + 1, "I", (float(x), float(y), float(z)), (0.0, 0.0, u)))
        z += a
    return out


def pressure_iterations(cfd: Path) -> int:
    """Linear-solver iterations for p over the run (from the solver's log)."""
    log = next(cfd.glob("log.*Foam"))
    return sum(int(line.rsplit("No Iterations", 1)[1]) for line in log.read_text().splitlines()
               if "Solving for p," in line)


def timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="medium", choices=["coarse", "medium", "fine"])
    ap.add_argument("--steps", type=int, default=50, help="CFD steps of every run")
    ap.add_argument("--particles", type=int, default=10_000)
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench-coupling")
    args = ap.parse_args()

    base = args.out / "flow-base"
    overrides = [f"mesh.preset={args.preset}", "coupling.mode=twoWay", "release.distance=0.1"]
    case0 = load_case(ROOT / "cases/contraction/case.toml", overrides)
    assert case0.dem is not None
    cfd_dt = case0.dem.dem.dt * case0.dem.dem.coupling_every
    overrides.append(f"dem.end_time={args.steps * cfd_dt!r}")
    overrides.append(f"dem.write_every={10 * args.steps * case0.dem.dem.coupling_every}")
    case = load_case(ROOT / "cases/contraction/case.toml", overrides)
    if not (base / "flow" / "flow-summary.json").is_file():
        shutil.rmtree(base, ignore_errors=True)
        print(f"steady flow on the {args.preset} mesh ...", flush=True)
        prepare_flow(case, base)
        solve_flow(case, base)
    cells = json.loads((base / "flow" / "flow-summary.json").read_text())["cells"]

    def member(name: str) -> Path:
        run = args.out / name
        shutil.rmtree(run, ignore_errors=True)
        run.mkdir(parents=True)
        shutil.copytree(base / "flow", run / "flow")
        shutil.copy2(base / "run.json", run / "run.json")
        prepare_coupled(case, run)
        return run

    results: dict[str, float] = {}
    # A: stock pimpleFoam on the same case (no particles)
    a = member("pimpleFoam")
    run_foam("foamDictionary", a / "CFD", ["system/controlDict", "-entry", "application", "-set", "pimpleFoam"])
    results["pimpleFoam"] = timed(lambda: run_foam("pimpleFoam", a / "CFD"))

    # B: the paper's two layers
    b = member("coupled-120")
    results["coupled_120"] = timed(lambda: run_coupled(case, b))
    b1 = member("coupled-120-oneWay")
    run_foam("foamDictionary", b1 / "CFD", ["constant/couplingProperties", "-entry", "couplingMode", "-set", "oneWay"])
    results["coupled_120_oneWay"] = timed(lambda: run_coupled(case, b1))
    b2 = member("coupled-120-timeDerivative")
    run_foam("foamDictionary", b2 / "CFD",
             ["constant/couplingProperties", "-entry", "ddtAlpha", "-set", "timeDerivative"])
    results["coupled_120_timeDerivative"] = timed(lambda: run_coupled(case, b2))
    # C: 10,000 particles
    c = member("coupled-10k")
    particles = lattice_particles(args.particles, case.geometry.D1, case.dem.particles.d, 0.02,
                                  case.flow.inlet_velocity)
    render_dem(case, c, particles)
    results["coupled_10k"] = timed(lambda: run_coupled(case, c))
    split_c = json.loads((c / "CFD/coupled-summary.json").read_text())["wall_time_split_s"]
    split_b = json.loads((b / "CFD/coupled-summary.json").read_text())["wall_time_split_s"]

    # D: LIGGGHTS alone, same particles and DEM steps (the DEM-only input, no coupling fixes, no recorders)
    dem = c / "DEM"
    n_dem = args.steps * case.dem.dem.coupling_every
    (dem / "in.bench").write_text(f"include in.dem\nrun {n_dem}\n")
    liggghts = shutil.which("liggghts")
    cmd = [liggghts, "-in", "in.bench", "-screen", "log.bench.screen", "-log", "log.bench"]
    process_s: list[float] = []
    loop_s: list[float] = []
    for _ in range(3):
        process_s.append(timed(lambda: subprocess.run(cmd, cwd=dem, check=True, env=foam_env(),
                                                      stdout=subprocess.DEVNULL)))
        # the run's own loop time (without start-up and reading the STLs), as tDEM counts only the runs
        loop_s.append(sum(float(line.split()[3]) for line in (dem / "log.bench").read_text().splitlines()
                          if line.startswith("Loop time of")))
    results["liggghts_alone_10k_process"] = statistics.median(process_s)
    results["liggghts_alone_10k"] = statistics.median(loop_s)

    report = {
        "preset": args.preset, "cells": cells, "cfd_steps": args.steps, "dem_steps": n_dem,
        "particles": {"B": 120, "C": len(particles)}, "wall_time_s": results,
        "liggghts_alone_10k_loop_runs_s": loop_s,
        "split_s": {"B": split_b, "C": split_c},
        "ratio_B_over_A": results["coupled_120"] / results["pimpleFoam"],
        "ratio_B1_oneWay_over_A": results["coupled_120_oneWay"] / results["pimpleFoam"],
        "ratio_B2_timeDerivative_over_A": results["coupled_120_timeDerivative"] / results["pimpleFoam"],
        "p_iterations": {name: pressure_iterations(args.out / name / "CFD")
                         for name in ("pimpleFoam", "coupled-120", "coupled-120-oneWay",
                                      "coupled-120-timeDerivative", "coupled-10k")},
        "ratio_C_over_A": results["coupled_10k"] / results["pimpleFoam"],
        "ratio_DEM_C_over_liggghts": split_c["tDEM"] / results["liggghts_alone_10k"],
    }
    (args.out / "bench-coupling.json").write_text(json.dumps(report, indent=2))
    print(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
