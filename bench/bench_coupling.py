#!/usr/bin/env python3
"""Benchmark of the coupling (not a test): on the contraction mesh, the same number of CFD steps of

    A  the stock pimpleFoam (liquid only)
    B  couplingFoam, two-way, 120 particles (the paper's two layers), the default d(alpha)/dt from the particle
       volume flux; also one-way (B1: the liquid does not feel the particles, the machinery of the coupling alone)
       and two-way with d(alpha)/dt differenced in time (B2: the layers' void fraction jumps from cell to cell)
    C  couplingFoam, two-way, 10,000 particles (a lattice filling the upstream pipe)
    D  LIGGGHTS alone (the packaged `liggghts` binary) on C's particles for the same DEM steps (its own loop
       time), run right after C in every repeat: the DEM ratio is reported per repeat, as the median of those
       paired ratios, and as the ratio of the medians

measured side by side in one run, the variants interleaved over --repeats (medians of wall and of CPU time: on this
2-core machine one run's wall time varies by up to 40 %); prints B/A, C/A and DEM-part(C)/D (targets: <= 1.10,
<= 1.5, <= 1.2).

    .venv/bin/python bench/bench_coupling.py [--preset medium] [--steps 50] [--repeats 3] [--variants a,b]
        [--out runs/bench-coupling]
    (make bench [BENCH_ARGS="--variants coupled-10k --repeats 5"])
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from contraction.config.caseconfig import load_case  # noqa: E402
from contraction.steps.coupled import prepare_coupled, run_coupled  # noqa: E402
from contraction.steps.dem import render_dem  # noqa: E402
from contraction.steps.flowcase import prepare_flow, solve_flow  # noqa: E402
from contraction.steps.foamrun import foam_env, run_foam  # noqa: E402

from benchlib import lattice_particles, pressure_iterations, rotated, timed  # noqa: E402


VARIANTS = ("pimpleFoam", "coupled-120", "coupled-120-oneWay", "coupled-120-timeDerivative", "coupled-10k")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="medium", choices=["coarse", "medium", "fine"])
    ap.add_argument("--steps", type=int, default=50, help="CFD steps of every run")
    ap.add_argument("--particles", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=3, help="interleaved repeats of every run (medians reported)")
    ap.add_argument("--variants", default="all",
                    help=f"comma-separated subset of {', '.join(VARIANTS)} (default all; coupled-10k brings "
                         "LIGGGHTS alone)")
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench-coupling")
    args = ap.parse_args()
    if args.repeats < 1 or args.steps < 1:
        ap.error(f"--repeats {args.repeats} / --steps {args.steps}: allowed >= 1")
    chosen = list(VARIANTS) if args.variants == "all" else args.variants.split(",")
    unknown = sorted(set(chosen) - set(VARIANTS))
    if unknown:
        ap.error(f"--variants: unknown {', '.join(unknown)}; allowed: {', '.join(VARIANTS)}")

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

    n_dem = args.steps * case.dem.dem.coupling_every
    particles = lattice_particles(args.particles, case.geometry.D1, case.dem.particles.d, 0.02,
                                  case.flow.inlet_velocity)

    def set_entry(run: Path, dict_file: str, entry: str, value: str) -> None:
        run_foam("foamDictionary", run / "CFD", [dict_file, "-entry", entry, "-set", value])

    def pimple(run: Path) -> None:
        set_entry(run, "system/controlDict", "application", "pimpleFoam")

    def one_way(run: Path) -> None:
        set_entry(run, "constant/couplingProperties", "couplingMode", "oneWay")

    def time_derivative(run: Path) -> None:
        set_entry(run, "constant/couplingProperties", "ddtAlpha", "timeDerivative")

    def lattice(run: Path) -> None:
        render_dem(case, run, particles)

    # name, set-up after the member's rendering, run
    variants = [
        ("pimpleFoam", pimple, lambda run: run_foam("pimpleFoam", run / "CFD")),    # A: stock, no particles
        ("coupled-120", None, lambda run: run_coupled(case, run)),                  # B: the paper's two layers
        ("coupled-120-oneWay", one_way, lambda run: run_coupled(case, run)),        # B1
        ("coupled-120-timeDerivative", time_derivative, lambda run: run_coupled(case, run)),   # B2
        ("coupled-10k", lattice, lambda run: run_coupled(case, run)),               # C: 10,000 particles
    ]
    assert [name for name, _, _ in variants] == list(VARIANTS)
    variants = [v for v in variants if v[0] in chosen]
    wall: dict[str, list[float]] = {name: [] for name, _, _ in variants}
    cpu: dict[str, list[float]] = {name: [] for name, _, _ in variants}
    dem_part: list[float] = []
    liggghts_loop: list[float] = []
    liggghts_process: list[float] = []
    liggghts = shutil.which("liggghts", path=foam_env()["PATH"])

    def liggghts_alone() -> None:
        """D: LIGGGHTS alone, same particles and DEM steps (the DEM-only input, no coupling fixes, no recorders),
        its own loop time (tDEM counts only the runs too); right after C, so that the two share the machine's
        state of the moment."""
        split_c = json.loads((args.out / "coupled-10k/CFD/coupled-summary.json").read_text())["wall_time_split_s"]
        dem_part.append(split_c["tDEM"])
        dem = args.out / "coupled-10k" / "DEM"
        (dem / "in.bench").write_text(f"include in.dem\nrun {n_dem}\n")
        cmd = [liggghts, "-in", "in.bench", "-screen", "log.bench.screen", "-log", "log.bench"]
        w, _ = timed(lambda: subprocess.run(cmd, cwd=dem, check=True, env=foam_env(), stdout=subprocess.DEVNULL))
        liggghts_process.append(w)
        liggghts_loop.append(sum(float(line.split()[3]) for line in (dem / "log.bench").read_text().splitlines()
                                 if line.startswith("Loop time of")))

    # the repeats interleave the variants, each repeat in an order rotated by one, so that a slow spell of the
    # machine lands neither on one variant nor on one position
    for repeat in range(args.repeats):
        for name, setup, run in rotated(variants, repeat):
            r = member(name)
            if setup is not None:
                setup(r)
            print(f"repeat {repeat + 1}/{args.repeats}: {name} ...", flush=True)
            w, c = timed(lambda: run(r))
            wall[name].append(w)
            cpu[name].append(c)
            if name == "coupled-10k":
                liggghts_alone()
    med = {name: statistics.median(v) for name, v in wall.items()}
    med_cpu = {name: statistics.median(v) for name, v in cpu.items()}
    labels = {"coupled-120": "B_over_A", "coupled-120-oneWay": "B1_oneWay_over_A",
              "coupled-120-timeDerivative": "B2_timeDerivative_over_A", "coupled-10k": "C_over_A"}

    def ratios(m: dict[str, float]) -> dict[str, float]:
        if "pimpleFoam" not in m:
            return {}
        return {label: m[name] / m["pimpleFoam"] for name, label in labels.items() if name in m}

    # DEM part against LIGGGHTS alone: C's DEM and D run back to back in every repeat, so their ratio per
    # repeat cancels a slow spell of the machine that a ratio of medians does not
    dem_per_repeat = [a / b for a, b in zip(dem_part, liggghts_loop)]

    report = {
        "preset": args.preset, "cells": cells, "cfd_steps": args.steps, "dem_steps": n_dem,
        "repeats": args.repeats, "particles": {"B": 120, "C": len(particles)},
        "wall_time_s": wall, "cpu_time_s": cpu, "median_wall_time_s": med, "median_cpu_time_s": med_cpu,
        "dem_part_C_s": dem_part, "liggghts_alone_loop_s": liggghts_loop,
        "liggghts_alone_process_s": liggghts_process,
        "split_last_repeat_s": {name: json.loads((args.out / name / "CFD/coupled-summary.json").read_text())
                         ["wall_time_split_s"] for name in wall if name != "pimpleFoam"},
        "ratios_median_wall": ratios(med),
        "ratios_median_cpu": ratios(med_cpu),
        "ratio_DEM_C_over_liggghts_per_repeat": dem_per_repeat,
        "ratio_DEM_C_over_liggghts_paired": statistics.median(dem_per_repeat) if dem_part else None,
        "ratio_DEM_C_over_liggghts": (statistics.median(dem_part) / statistics.median(liggghts_loop)
                                      if dem_part else None),
        "p_iterations_last_repeat": {name: pressure_iterations(args.out / name / "CFD") for name in wall},
        "targets": {"B_over_A": 1.10, "C_over_A": 1.5, "DEM_C_over_liggghts": 1.2},
    }
    (args.out / "bench-coupling.json").write_text(json.dumps(report, indent=2))
    print(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
