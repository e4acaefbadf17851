"""The cost of turbulentDispersion: the coupled step of one base-fluid member (kOmegaSST) with
coupling.turbulent_dispersion = none and anisotropic, in one run, interleaved repeats.

Each repeat renders two members (the shipped case, --preset mesh, base fluid at --velocity, a short release)
that share one steady flow (run.flow_cache), runs them up to and including the coupled step, and reads the
coupled step's wall time from its marker (.done/coupled, the time the report shows too). The mesh, flow and DEM
release steps are not timed. Target (issue 28): the coupled step with dispersion at most 1.3 x the one without.
Writes OUT/bench-dispersion.json; --publish also writes docs/results/bench-dispersion.md.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import tomli_w

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from benchlib import median, rotated  # noqa: E402
from contraction.config.caseconfig import apply_overrides, load_case  # noqa: E402

CASE_FILE = ROOT / "cases" / "contraction" / "case.toml"
VARIANTS = ("none", "anisotropic")
TARGET = 1.3


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", type=Path, default=CASE_FILE, help="the case file (default: the shipped one)")
    ap.add_argument("--preset", default="coarse", choices=["coarse", "medium", "fine"])
    ap.add_argument("--velocity", type=float, default=3.5,
                    help="inlet velocity in m/s (default 3.5: the most eddies; allowed 0.5 to 10)")
    ap.add_argument("--end-time", type=float, default=0.2,
                    help="simulated coupled time in s (default 0.2, a member's own: the case file's dem.end_time; "
                         "the model's one-time set-up, ~0.8 s of cell fields on the coarse mesh, is part of it; "
                         "allowed 0.005 to 1)")
    ap.add_argument("--repeats", type=int, default=3, help="interleaved repeats (medians reported; default 3)")
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench-dispersion")
    ap.add_argument("--flow-cache", type=Path, default=None,
                    help="a flow cache to take the steady flow from (default OUT/flows; e.g. a study's flows/)")
    ap.add_argument("--publish", action="store_true",
                    help="also write docs/results/bench-dispersion.md, stamped with the commit")
    args = ap.parse_args(argv)
    if args.repeats < 1:
        ap.error(f"--repeats {args.repeats}: allowed >= 1")
    if not 0.5 <= args.velocity <= 10:
        ap.error(f"--velocity {args.velocity:g}: allowed 0.5 to 10 m/s")
    if not 0.005 <= args.end_time <= 1:
        ap.error(f"--end-time {args.end_time:g}: allowed 0.005 to 1 s")
    return args


def overrides(args: argparse.Namespace, variant: str) -> list[str]:
    cache = str(args.flow_cache.resolve()) if args.flow_cache is not None else "../flows"
    return [f"mesh.preset={args.preset}", "fluid.name=base", f"flow.inlet_velocity={args.velocity!r}",
            "release.distance=0.02", f"dem.end_time={args.end_time!r}", "dem.write_every=100000",
            f"coupling.turbulent_dispersion={variant}", f"run.flow_cache={json.dumps(cache)}"]


def render_member(args: argparse.Namespace, run_dir: Path, variant: str) -> None:
    load_case(args.case, overrides(args, variant))        # the same checks as a case file
    if run_dir.exists():
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)
    raw = apply_overrides(tomllib.loads(args.case.read_text()), overrides(args, variant))
    (run_dir / "member.toml").write_text(tomli_w.dumps(raw))


def coupled_seconds(args: argparse.Namespace, run_dir: Path) -> float:
    r = subprocess.run([sys.executable, "-m", "contraction.cli", "member", "--run-dir", str(run_dir),
                        "--until", "coupled"], capture_output=True, text=True, stdin=subprocess.DEVNULL, cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"bench-dispersion: {run_dir} failed:\n{r.stderr[-2000:]}")
    return float((run_dir / ".done" / "coupled").read_text().splitlines()[0].split()[0])


def results_table(report: dict) -> str:
    rows = ["`bench/bench_dispersion.py`: the coupled step (couplingFoam + LIGGGHTS, frozen flow) of one "
            f"base-fluid member at {report['velocity']} m/s on the {report['preset']} mesh, {report['end_time']} s "
            f"simulated, {report['repeats']} interleaved repeats; medians of its wall time "
            "(`runs/bench-dispersion/bench-dispersion.json` has every time):", "",
            "| coupling.turbulent_dispersion | coupled step | ratio to none |", "|---|---|---|"]
    for v in VARIANTS:
        rows.append(f"| `{v}` | {report['median_s'][v]:.1f} s | {report['median_s'][v] / report['median_s']['none']:.3f} |")
    rows += ["", f"Target: at most {TARGET} x; measured {report['ratio']:.3f} x "
                 f"({'met' if report['ratio'] <= TARGET else 'NOT met'})."]
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    source = None
    if args.publish:
        from contraction.results import started
        source = started("bench-dispersion")
    args.out.mkdir(parents=True, exist_ok=True)
    times: dict[str, list[float]] = {v: [] for v in VARIANTS}
    for repeat in range(args.repeats):
        for v in rotated(VARIANTS, repeat):
            run_dir = args.out / f"{v}-r{repeat + 1}"
            render_member(args, run_dir, v)
            print(f"repeat {repeat + 1}/{args.repeats}: {v} ...", flush=True)
            times[v].append(coupled_seconds(args, run_dir))
    med = {v: median(t) for v, t in times.items()}
    report = {"preset": args.preset, "velocity": args.velocity, "end_time": args.end_time, "repeats": args.repeats,
              "coupled_step_s": times, "median_s": med, "ratio": med["anisotropic"] / med["none"],
              "target": TARGET}
    (args.out / "bench-dispersion.json").write_text(json.dumps(report, indent=2) + "\n")
    if args.publish:
        from contraction.results import publish
        publish("bench-dispersion", results_table(report), source=source)
    print(results_table(report))
    return 0 if report["ratio"] <= TARGET else 1


if __name__ == "__main__":
    sys.exit(main())
