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
        [--out runs/bench-coupling] [--flow-cache DIR]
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
from typing import Callable

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from contraction.casegen.render import render_text  # noqa: E402
from contraction.config.caseconfig import Case, load_case  # noqa: E402
from contraction.steps.coupled import prepare_coupled, run_coupled  # noqa: E402
from contraction.steps.dem import render_dem  # noqa: E402
from contraction.steps.flowcache import take_flow  # noqa: E402
from contraction.steps.flowcase import prepare_flow, solve_flow  # noqa: E402
from contraction.steps.foamrun import foam_env, run_foam, set_dict_entry  # noqa: E402

from benchlib import lattice_particles, pressure_iterations, rotated, timed  # noqa: E402


VARIANTS = ("pimpleFoam", "coupled-120", "coupled-120-oneWay", "coupled-120-timeDerivative", "coupled-10k")
#: the ratios reported against A and what each variant's label is
LABELS = {"coupled-120": "B_over_A", "coupled-120-oneWay": "B1_oneWay_over_A",
          "coupled-120-timeDerivative": "B2_timeDerivative_over_A", "coupled-10k": "C_over_A"}
TARGETS = {"B_over_A": 1.10, "C_over_A": 1.5, "DEM_C_over_liggghts": 1.2}
BENCH_INPUT = ROOT / "liggghts-input" / "bench" / "in.bench"


def parse_args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", type=Path, default=ROOT / "cases" / "contraction" / "case.toml",
                    help="the case file (default: the shipped one)")
    ap.add_argument("--preset", default="medium", choices=["coarse", "medium", "fine"])
    ap.add_argument("--steps", type=int, default=50, help="CFD steps of every run")
    ap.add_argument("--particles", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=3, help="interleaved repeats of every run (medians reported)")
    ap.add_argument("--variants", default="all",
                    help=f"comma-separated subset of {', '.join(VARIANTS)} (default all; coupled-10k brings "
                         "LIGGGHTS alone)")
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench-coupling")
    ap.add_argument("--flow-cache", type=Path, default=None,
                    help="a flow cache (a study's flows/) to take the steady flow from, or compute it into, instead "
                         "of computing it in OUT (the flow is not timed)")
    ap.add_argument("--publish", action="store_true",
                    help="also write the table into docs/results/bench-coupling.md, stamped with the commit (make bench)")
    args = ap.parse_args()
    if args.repeats < 1 or args.steps < 1:
        ap.error(f"--repeats {args.repeats} / --steps {args.steps}: allowed >= 1")
    args.chosen = list(VARIANTS) if args.variants == "all" else args.variants.split(",")
    unknown = sorted(set(args.chosen) - set(VARIANTS))
    if unknown:
        ap.error(f"--variants: unknown {', '.join(unknown)}; allowed: {', '.join(VARIANTS)}")
    return args


def bench_case(preset: str, steps: int, case_file: Path = ROOT / "cases" / "contraction" / "case.toml") -> Case:
    """The case (the shipped one by default), two-way, on ``preset``, running ``steps`` CFD steps."""
    overrides = [f"mesh.preset={preset}", "coupling.mode=twoWay", "release.distance=0.1"]
    case0 = load_case(case_file, overrides)
    assert case0.dem is not None
    cfd_dt = case0.dem.dem.dt * case0.dem.dem.coupling_every
    overrides += [f"dem.end_time={steps * cfd_dt!r}", f"dem.write_every={10 * steps * case0.dem.dem.coupling_every}"]
    return load_case(case_file, overrides)


def base_flow(case: Case, base: Path, preset: str, cache: Path | None = None) -> int:
    """The steady flow every variant starts from (computed once into ``base``, or taken from the flow cache
    ``cache``); returns its cells."""
    if not (base / "flow" / "flow-summary.json").is_file():
        shutil.rmtree(base, ignore_errors=True)
        if cache is not None:
            take_flow(case, base, cache.resolve())
        else:
            print(f"steady flow on the {preset} mesh ...", flush=True)
            prepare_flow(case, base)
            solve_flow(case, base)
    return json.loads((base / "flow" / "flow-summary.json").read_text())["cells"]


def fresh_member(case: Case, base: Path, run: Path) -> Path:
    """A coupled member in ``run`` on the base flow."""
    shutil.rmtree(run, ignore_errors=True)
    run.mkdir(parents=True)
    shutil.copytree(base / "flow", run / "flow")
    shutil.copy2(base / "run.json", run / "run.json")
    prepare_coupled(case, run)
    return run


def set_entry(run: Path, dict_file: str, entry: str, value: str) -> None:
    """One keyword of an OpenFOAM dictionary of the member's CFD case."""
    set_dict_entry(run / "CFD", dict_file, entry, value)


def variant_table(case: Case, particles: list) -> list[tuple[str, Callable[[Path], None] | None, Callable[[Path], object]]]:
    """(name, set-up after the member's rendering, run) of every variant, in VARIANTS' order."""
    coupled = lambda run: run_coupled(case, run)  # noqa: E731
    table = [
        ("pimpleFoam", lambda run: set_entry(run, "system/controlDict", "application", "pimpleFoam"),
         lambda run: run_foam("pimpleFoam", run / "CFD")),                                  # A: stock, no particles
        ("coupled-120", None, coupled),                                                     # B: the paper's layers
        ("coupled-120-oneWay", lambda run: set_entry(run, "constant/couplingProperties", "couplingMode", "oneWay"),
         coupled),                                                                          # B1
        ("coupled-120-timeDerivative",
         lambda run: set_entry(run, "constant/couplingProperties", "ddtAlpha", "timeDerivative"), coupled),   # B2
        ("coupled-10k", lambda run: render_dem(case, run, particles), coupled),              # C: 10,000 particles
    ]
    assert [name for name, _, _ in table] == list(VARIANTS)
    return table


def liggghts_alone(out: Path, n_dem: int) -> tuple[float, float, float]:
    """D: LIGGGHTS alone on C's particles for the same DEM steps, right after C (so that the two share the
    machine's state of the moment): (C's DEM part, D's loop time, D's process wall time), s."""
    split_c = json.loads((out / "coupled-10k/CFD/coupled-summary.json").read_text())["wall_time_split_s"]
    dem = out / "coupled-10k" / "DEM"
    (dem / "in.bench").write_text(render_text(BENCH_INPUT.read_text(), {"n_steps": n_dem}, str(BENCH_INPUT)))
    liggghts = shutil.which("liggghts", path=foam_env()["PATH"])
    cmd = [liggghts, "-in", "in.bench", "-screen", "log.bench.screen", "-log", "log.bench"]
    w, _ = timed(lambda: subprocess.run(cmd, cwd=dem, check=True, env=foam_env(), stdout=subprocess.DEVNULL))
    loop = sum(float(line.split()[3]) for line in (dem / "log.bench").read_text().splitlines()
               if line.startswith("Loop time of"))
    return split_c["tDEM"], loop, w


def ratios(m: dict[str, float]) -> dict[str, float]:
    if "pimpleFoam" not in m:
        return {}
    return {label: m[name] / m["pimpleFoam"] for name, label in LABELS.items() if name in m}


def bench_report(args: argparse.Namespace, cells: int, n_dem: int, n_particles: int, wall: dict, cpu: dict,
                 dem: dict[str, list[float]]) -> dict:
    med = {name: statistics.median(v) for name, v in wall.items()}
    med_cpu = {name: statistics.median(v) for name, v in cpu.items()}
    # DEM part against LIGGGHTS alone: C's DEM and D run back to back in every repeat, so their ratio per
    # repeat cancels a slow spell of the machine that a ratio of medians does not
    per_repeat = [a / b for a, b in zip(dem["part"], dem["loop"])]
    return {
        "preset": args.preset, "cells": cells, "cfd_steps": args.steps, "dem_steps": n_dem,
        "repeats": args.repeats, "particles": {"B": 120, "C": n_particles},
        "wall_time_s": wall, "cpu_time_s": cpu, "median_wall_time_s": med, "median_cpu_time_s": med_cpu,
        "dem_part_C_s": dem["part"], "liggghts_alone_loop_s": dem["loop"],
        "liggghts_alone_process_s": dem["process"],
        "split_last_repeat_s": {name: json.loads((args.out / name / "CFD/coupled-summary.json").read_text())
                                ["wall_time_split_s"] for name in wall if name != "pimpleFoam"},
        "ratios_median_wall": ratios(med),
        "ratios_median_cpu": ratios(med_cpu),
        "ratio_DEM_C_over_liggghts_per_repeat": per_repeat,
        "ratio_DEM_C_over_liggghts_paired": statistics.median(per_repeat) if per_repeat else None,
        "ratio_DEM_C_over_liggghts": (statistics.median(dem["part"]) / statistics.median(dem["loop"])
                                      if dem["part"] else None),
        "p_iterations_last_repeat": {name: pressure_iterations(args.out / name / "CFD") for name in wall},
        "targets": TARGETS,
    }


RUN_LABELS = {"pimpleFoam": "A pimpleFoam", "coupled-120": "B two-way, 120 particles",
              "coupled-120-oneWay": "B1 one-way, 120", "coupled-120-timeDerivative":
              "B2 two-way, 120, `ddtAlpha timeDerivative`", "coupled-10k": "C two-way, 10,000 particles"}


def results_table(report: dict) -> str:
    """docs/results/bench-coupling.md's table (--publish): median wall times, ratios to A, targets."""
    med, rat = report["median_wall_time_s"], report["ratios_median_wall"]
    rows = []
    for name, label in RUN_LABELS.items():
        if name in med:
            key = LABELS.get(name)
            target = TARGETS.get(key) if key else None
            rows.append(f"| {label} | {med[name]:.1f} s | {'' if key is None else f'{rat[key]:.2f}'} | "
                        f"{'' if target is None else f'<= {target:.2f}'} |")
    if report.get("dem_part_C_s"):
        part = statistics.median(report["dem_part_C_s"])
        alone = statistics.median(report["liggghts_alone_loop_s"])
        rows.append(f"| DEM part of C / LIGGGHTS alone | {part:.2f} s / {alone:.2f} s | "
                    f"{report['ratio_DEM_C_over_liggghts_paired']:.2f} paired, "
                    f"{report['ratio_DEM_C_over_liggghts']:.2f} of the medians | <= {TARGETS['DEM_C_over_liggghts']:.1f} |")
    return "\n".join([
        f"`bench/bench_coupling.py` on the {report['preset']} mesh ({report['cells']:,} cells), {report['cfd_steps']} "
        f"CFD steps ({report['dem_steps']:,} DEM steps), {report['repeats']} interleaved repeats, serial; medians of "
        "wall time (`runs/bench-coupling/bench-coupling.json` has every time):", "",
        "| run | time | ratio | target |", "|---|---|---|---|", *rows])


def main() -> int:
    args = parse_args()
    source = None
    if args.publish:
        from contraction.results import started
        source = started("bench-coupling")
    case = bench_case(args.preset, args.steps, args.case)
    base = args.out / "flow-base"
    cells = base_flow(case, base, args.preset, args.flow_cache)
    n_dem = args.steps * case.dem.dem.coupling_every
    particles = lattice_particles(args.particles, case.geometry.D1, case.dem.particles.d, 0.02,
                                  case.flow.inlet_velocity)
    variants = [v for v in variant_table(case, particles) if v[0] in args.chosen]
    wall: dict[str, list[float]] = {name: [] for name, _, _ in variants}
    cpu: dict[str, list[float]] = {name: [] for name, _, _ in variants}
    dem: dict[str, list[float]] = {"part": [], "loop": [], "process": []}
    # the repeats interleave the variants, each repeat in an order rotated by one, so that a slow spell of the
    # machine lands neither on one variant nor on one position
    for repeat in range(args.repeats):
        for name, setup, run in rotated(variants, repeat):
            r = fresh_member(case, base, args.out / name)
            if setup is not None:
                setup(r)
            print(f"repeat {repeat + 1}/{args.repeats}: {name} ...", flush=True)
            w, c = timed(lambda: run(r))
            wall[name].append(w)
            cpu[name].append(c)
            if name == "coupled-10k":
                for key, value in zip(("part", "loop", "process"), liggghts_alone(args.out, n_dem)):
                    dem[key].append(value)
    report = bench_report(args, cells, n_dem, len(particles), wall, cpu, dem)
    (args.out / "bench-coupling.json").write_text(json.dumps(report, indent=2))
    print(json.dumps(report, indent=2))
    if args.publish:
        from contraction.results import publish
        publish("bench-coupling", results_table(report), source=source)
    return 0


if __name__ == "__main__":
    sys.exit(main())
