"""Benchmark (not a test): the erosion-post analysis at a continuous feed's scale, from CSV and from Parquet.

Synthetic reducing-wall impacts with every contact-phase column (tests/fixtures/eventgen.py: leader/follower
pairs with physically shaped kinematics) and snapshot frames holding each pair and --background other particles
near the wall, written as the recorders' CSV and converted to Parquet (erosion-post convert). Each figure is
measured in its own process (its wall time and peak resident memory):

  read whole, CSV       today's reader of a CSV table held in memory whole (the path before the streamed one)
  streamed, CSV         the analysis' reader: impacts whole, the snapshots a few frames at a time
  streamed, Parquet     the same from the Parquet tables
  ... near impacts      the same from Parquet with the snapshots kept near the impacts (what the analysis reads)
  impacts only          the paper's case: the impacts alone, no snapshots (CSV and Parquet)

    .venv/bin/python bench/bench_post.py [--impacts 1000000] [--snapshots 10000000] [--out DIR]

Targets (issue "event tables at scale"): 1e6 impacts and 1e7 snapshot rows analysed in <= 10 s with <= 2 GiB
from the new tables; the impacts alone in <= 2 s. The figures and the tables' sizes go to OUT/bench-post.json.
"""

from __future__ import annotations

import argparse
import json
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.csv as pacsv

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from fixtures import eventgen as eg  # noqa: E402

from erosion_post.analyze import RunInputs, analyze_inputs, load_inputs  # noqa: E402
from erosion_post.params import AnalysisParams  # noqa: E402
from erosion_post.readers import IMPACTS, SNAPSHOTS, read_table  # noqa: E402
from erosion_post.run_config import read_run_config  # noqa: E402
from erosion_post.snapshots import snapshots_in_memory  # noqa: E402
from erosion_post.table_forms import to_parquet  # noqa: E402

ANALYSIS_TARGET_S = 10.0
MEMORY_TARGET_MB = 2048.0
IMPACTS_ONLY_TARGET_S = 2.0


def peak_rss_mb() -> float:
    """This process image's peak resident memory (VmHWM: getrusage's ru_maxrss would carry the parent's over
    the exec of a phase)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return float(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # kB on Linux


def synthetic_tables(n_impacts: int, n_snapshots: int, rng: np.random.Generator) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The pairs' impacts and snapshots, and other particles in the pairs' frames up to ``n_snapshots`` rows:
    spread over the annulus 2 - 12 mm behind the wall plane (the near-wall layer a feed fills), layers I and J."""
    n_pairs = max(n_impacts // 2, 1)
    impacts, snaps = eg.random_layers_run(n_pairs, rng, t_span=max(5.0 * n_pairs / 500_000, 0.01))
    extra = max(n_snapshots - len(snaps), 0)
    if extra:
        frames = snaps["t"].to_numpy()[rng.integers(0, len(snaps), extra)]
        r = eg.R_INNER + rng.uniform(0.0, 12.5e-3, extra)
        phi = rng.uniform(0.0, 2 * np.pi, extra)
        v = rng.normal(0.0, 0.5, (extra, 3)) + [0.0, 0.0, 1.5]
        other = pd.DataFrame({
            "t": frames, "id": 10 * n_pairs + np.arange(extra), "layer": np.where(rng.random(extra) < 0.5, "I", "J"),
            "x": r * np.cos(phi), "y": r * np.sin(phi), "z": eg.Z_CONTACT - rng.uniform(2e-3, 12e-3, extra),
            "vx": v[:, 0], "vy": v[:, 1], "vz": v[:, 2], "wx": rng.normal(0, 50, extra),
            "wy": rng.normal(0, 50, extra), "wz": np.zeros(extra)})
        snaps = pd.concat([snaps, other], ignore_index=True).sort_values(["t", "id"], kind="stable")
    snaps["step"] = np.round(snaps["t"].to_numpy() / 2e-6).astype(np.int64)
    return impacts.reset_index(drop=True), snaps.reset_index(drop=True)


def write_csv(frame: pd.DataFrame, path: Path) -> None:
    """The recorders' CSV (one plain header line, shortest round-trip floats), fast."""
    with path.open("wb") as fh:
        fh.write((",".join(frame.columns) + "\n").encode())
        pacsv.write_csv(pa.Table.from_pandas(frame, preserve_index=False), fh,
                        write_options=pacsv.WriteOptions(include_header=False, quoting_style="none"))


def make_runs(args: argparse.Namespace) -> dict:
    """The CSV run, its Parquet copy and the two impacts-only runs under --out; their sizes."""
    out = args.out
    if out.exists():
        shutil.rmtree(out)
    t0 = time.perf_counter()
    impacts, snaps = synthetic_tables(args.impacts, args.snapshots, np.random.default_rng(12345))
    t_gen = time.perf_counter() - t0
    cfg = eg.config(**{"release.n_particles": len(impacts)})
    sizes = {}
    for name, with_snaps in (("csv", True), ("impacts-csv", False)):
        run = eg.write_run(out / name, impacts=impacts.iloc[:0], cfg=cfg)
        post = run / "DEM" / "post"
        write_csv(impacts, post / "impacts.csv")
        if with_snaps:
            write_csv(snaps, post / "snapshots.csv")
    for source, target, kept in (("csv", "parquet", "all"), ("csv", "near", "near-impacts"),
                                 ("impacts-csv", "impacts-parquet", "all")):
        shutil.copytree(out / source, out / target)
        t0 = time.perf_counter()
        to_parquet(out / target / "DEM" / "post", snapshots=kept)
        sizes[f"convert {target} s"] = time.perf_counter() - t0
    for name in ("csv", "parquet", "near"):
        post = out / name / "DEM" / "post"
        sizes[name] = {p.name: p.stat().st_size for p in sorted(post.iterdir()) if p.is_file()}
    print(f"generated {len(impacts):,} impacts, {len(snaps):,} snapshot rows, {snaps['t'].nunique():,} snapshot "
          f"times in {t_gen:.1f} s; converted to Parquet in {sizes['convert parquet s']:.1f} s")
    return sizes


def phase(run_dir: Path, mode: str) -> dict:
    """One figure, in this process: read and analyse ``run_dir`` (mode ``whole``: read_table of each CSV table held
    whole; ``streamed``: the analysis' own reader)."""
    t0 = time.perf_counter()
    if mode == "whole":
        post = run_dir / "DEM" / "post"
        impacts = read_table(post / "impacts.csv", IMPACTS)
        snaps = snapshots_in_memory(read_table(post / "snapshots.csv", SNAPSHOTS))
        inputs = RunInputs(run_dir=run_dir, config=read_run_config(run_dir / "run.json"), impacts=impacts,
                           snapshots=snaps, collisions=None, stl=None, warnings=())
    else:
        inputs = load_inputs(run_dir)
    t_read = time.perf_counter() - t0
    result = analyze_inputs(inputs, AnalysisParams())
    total = time.perf_counter() - t0
    return {"read_s": t_read, "total_s": total, "peak_mb": peak_rss_mb(),
            "pairs": int(result.summary["counts"]["pairs"]), "impacts": int(len(inputs.impacts))}


def run_phase(run_dir: Path, mode: str) -> dict:
    r = subprocess.run([sys.executable, __file__, "--phase", mode, "--run", str(run_dir)], capture_output=True,
                       text=True, stdin=subprocess.DEVNULL)
    if r.returncode != 0:
        raise SystemExit(f"bench_post: {mode} {run_dir} failed:\n{r.stderr[-2000:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--impacts", type=int, default=1_000_000, help="reducing-wall impacts (default 1e6)")
    parser.add_argument("--snapshots", type=int, default=10_000_000, help="snapshot rows (default 1e7)")
    parser.add_argument("--out", type=Path, default=ROOT / "runs" / "bench-post",
                        help="folder of the synthetic runs and bench-post.json (replaced)")
    parser.add_argument("--publish", action="store_true",
                        help="also write docs/results/bench-post.md, stamped with the commit")
    parser.add_argument("--phase", choices=["whole", "streamed"], help=argparse.SUPPRESS)
    parser.add_argument("--run", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.phase:
        print(json.dumps(phase(args.run, args.phase)))
        return 0
    if args.impacts < 2 or args.snapshots < 0:
        parser.error(f"--impacts {args.impacts} / --snapshots {args.snapshots}: allowed >= 2 / >= 0")
    source = None
    if args.publish:
        sys.path.insert(0, str(ROOT / "scripts"))
        from contraction.results import started
        source = started("bench-post")
    sizes = make_runs(args)
    figures = {
        "read whole, CSV": run_phase(args.out / "csv", "whole"),
        "streamed, CSV": run_phase(args.out / "csv", "streamed"),
        "streamed, Parquet": run_phase(args.out / "parquet", "streamed"),
        "streamed, Parquet near impacts": run_phase(args.out / "near", "streamed"),
        "impacts only, CSV": run_phase(args.out / "impacts-csv", "streamed"),
        "impacts only, Parquet": run_phase(args.out / "impacts-parquet", "streamed"),
    }
    new, alone = figures["streamed, Parquet near impacts"], figures["impacts only, Parquet"]
    met = {"analysis": new["total_s"] <= ANALYSIS_TARGET_S, "memory": new["peak_mb"] <= MEMORY_TARGET_MB,
           "impacts only": alone["total_s"] <= IMPACTS_ONLY_TARGET_S}
    table = results_table(args, figures, sizes, met)
    print(table)
    (args.out / "bench-post.json").write_text(json.dumps(
        {"impacts": args.impacts, "snapshots": args.snapshots, "figures": figures, "sizes": sizes, "met": met},
        indent=2) + "\n")
    if args.publish:
        from contraction.results import publish
        publish("bench-post", table, source=source)
    return 0


def results_table(args: argparse.Namespace, figures: dict, sizes: dict, met: dict) -> str:
    csv_bytes, pq_bytes, near_bytes = (sum(sizes[k].values()) for k in ("csv", "parquet", "near"))
    rows = [f"`bench/bench_post.py`: {args.impacts:,} synthetic reducing-wall impacts (every contact-phase column) "
            f"and {args.snapshots:,} snapshot rows, each figure in its own process, one core "
            "(`runs/bench-post/bench-post.json` has them all):", "",
            "| path | read | read + analysis | peak memory | pairs |", "|---|---|---|---|---|"]
    for name, f in figures.items():
        rows.append(f"| {name} | {f['read_s']:.2f} s | {f['total_s']:.2f} s | {f['peak_mb']:.0f} MB | {f['pairs']:,} |")
    word = (lambda ok: "met" if ok else "NOT met")
    rows += ["", f"The tables: CSV {csv_bytes / 1e6:.0f} MB; Parquet {pq_bytes / 1e6:.0f} MB "
                 f"({100 * pq_bytes / csv_bytes:.0f} % of the CSV bytes, converted in {sizes['convert parquet s']:.1f} s); "
                 f"Parquet with the snapshots kept near the impacts {near_bytes / 1e6:.0f} MB "
                 f"({100 * near_bytes / csv_bytes:.1f} %, converted in {sizes['convert near s']:.1f} s).",
             "", f"Targets (the new tables: Parquet, the snapshots kept near the impacts): with snapshots <= "
                 f"{ANALYSIS_TARGET_S:g} s {word(met['analysis'])}, "
                 f"peak memory <= {MEMORY_TARGET_MB:.0f} MB {word(met['memory'])}; the impacts alone <= "
                 f"{IMPACTS_ONLY_TARGET_S:g} s {word(met['impacts only'])}."]
    return "\n".join(rows)


if __name__ == "__main__":
    sys.exit(main())
