"""Mesh convergence of the wall-impact statistics: the members of one configuration (a velocity, a fluid, one or
more seeds, the same releases) on several mesh levels, each level's near-wall cells (``mesh.wall_cell`` at the
step, ``mesh.edge_cell`` at the inner edge) ``ratio`` times finer than the previous one, everything else equal.

Layout (this module owns it)::

    RUNS/<name>/convergence/
        levels/L<k>/...          level k as a study (sweep): its members, its flow
        pictures/L<k>/wall.png   the reducing wall's inner edge with the mesh, the tracks and the first contacts
    levels.csv               one row per level: cells, near-wall cell size, wall time, the scalars below
        profiles.csv             per level and radial bin: impacts, speed, normal and tangential velocity, angle,
                                 crater depth (pooled over the seeds), erosion depth (mean over the seeds)
        gci.csv                  per scalar: observed order and grid convergence index of the three finest levels
        profiles.png             the per-bin profiles of every level
        convergence.json, convergence.md

The scalars: particles touching the reducing wall, the mean first-contact speed, normal and tangential velocity
and angle of each particle's first contact with it (DEM/post/impacts.csv), the largest crater depth and the peak
erosion depth (analysis/).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from erosion_post.outputs import strict_values

from ..config.caseconfig import CaseError, parse_case, same_mesh
from ..files import atomic_write_text, save_figure
from ..results import publish as publish_results
from ..results import started as results_started
from ..steps.events import first_contact_rows
from .gci import grid_convergence
from .markdown import md_table
from .study import StudyError, common_raw, members_of, sweep, sweep_spec

#: the scalars of a level, their labels and units
SCALARS: dict[str, str] = {
    "n_touching": "particles touching the reducing wall (per seed)",
    "speed": "mean first-contact speed (m/s)",
    "vn": "mean first-contact normal velocity (m/s)",
    "vt": "mean first-contact tangential velocity (m/s)",
    "angle_deg": "mean first-contact angle (deg)",
    "crater_max_um": "largest crater depth (um)",
    "depth_peak_um": "peak erosion depth (um)",
}
#: acceptance: relative difference of the two finest levels, and of the base level to the finest
TOLERANCES: dict[str, float] = {"vn": 0.05, "vt": 0.05, "n_touching": 0.10, "crater_profile": 0.10}
MIN_BIN_IMPACTS = 10
PROFILE_COLUMNS = ("speed_in", "vn_in", "vt_in", "angle_deg", "crater_um")


# ------------------------------------------------------------------------------------------- levels
@dataclass(frozen=True)
class ConvergenceSpec:
    name: str
    case: Path
    levels: int = 3
    ratio: float = 1.5
    seeds: int = 3
    seed0: int = 1
    preset: str | None = None
    overrides: tuple[str, ...] = ()
    np: int = 1

    def __post_init__(self) -> None:
        if not 3 <= self.levels <= 8:
            raise StudyError(f"--levels {self.levels}: allowed: 3 to 8 (three levels give the observed order)")
        if not (math.isfinite(self.ratio) and 1.5 <= self.ratio <= 4):
            raise StudyError(f"--ratio {self.ratio}: allowed: 1.5 to 4 (Celik et al. ask for > 1.3)")


def convergence_dir(runs_dir: Path, name: str) -> Path:
    return Path(runs_dir) / name / "convergence"


LEVEL_KEYS = ("mesh.wall_cell", "mesh.edge_cell", "mesh.wall_growth")


def level_sizes(spec: ConvergenceSpec) -> list[tuple[float, float, float]]:
    """(wall_cell, edge_cell, wall_growth) of each level, level 0 = the case's own with the --set overrides
    (coarsest): the wall cells
    (in particle diameters) divided by ratio^k and the near-wall growth's excess over 1 too, so that the cell
    size at any distance y within the near-wall layer, ~ wall_cell + (wall_growth - 1) y, shrinks by the ratio;
    beyond the layer the cells grow as before (the far field)."""
    raw = common_raw(_level_sweep_spec(spec, 0, ()))
    try:
        mesh = parse_case(raw, str(spec.case)).mesh
    except CaseError as exc:
        raise StudyError(str(exc)) from None
    return [(mesh.wall_cell / spec.ratio**k, mesh.edge_cell / spec.ratio**k,
             1 + (mesh.wall_growth - 1) / spec.ratio**k) for k in range(spec.levels)]


def _level_sweep_spec(spec: ConvergenceSpec, k: int, extra: Sequence[str]):
    return sweep_spec(f"L{k}", spec.case, velocities=None, fluids=None, repeats=spec.seeds, seed0=spec.seed0,
                      preset=spec.preset, overrides=[*spec.overrides, *extra], np=spec.np)


def level_specs(spec: ConvergenceSpec, sizes: Sequence[tuple[float, float, float]]):
    out = []
    for k, (wall, edge, growth) in enumerate(sizes):
        out.append(_level_sweep_spec(spec, k, (f"mesh.wall_cell={wall!r}", f"mesh.edge_cell={edge!r}",
                                               f"mesh.wall_growth={growth!r}")))
    return out


# ------------------------------------------------------------------------------------------- metrics
def first_contacts(impacts: pd.DataFrame, wall: str = "reducingWall") -> pd.DataFrame:
    """Each particle's first contact with ``wall``: speed, normal (towards the wall) and tangential velocity at
    onset and the impact angle to the wall plane."""
    rows = first_contact_rows(impacts, wall)
    v = rows[["vx_in", "vy_in", "vz_in"]].to_numpy(float)
    n = rows[["nx", "ny", "nz"]].to_numpy(float)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    vn = -np.einsum("ij,ij->i", v, n)                      # the normals point into the liquid
    vt = np.linalg.norm(v + vn[:, None] * n, axis=1)
    return pd.DataFrame({"id": rows["id"].to_numpy(), "speed": np.linalg.norm(v, axis=1), "vn": vn, "vt": vt,
                         "angle_deg": np.degrees(np.arctan2(vn, vt))})


def member_metrics(member_dir: Path) -> dict[str, Any]:
    """The first contacts, the per-bin impacts and the erosion profile of one finished member."""
    impacts = pd.read_csv(member_dir / "DEM/post/impacts.csv")
    analysis = pd.read_csv(member_dir / "analysis/impacts.csv")
    profile = pd.read_csv(member_dir / "analysis/profile.csv")
    return {"first": first_contacts(impacts), "analysis": analysis, "profile": profile}


def level_scalars(members: Sequence[Mapping[str, Any]]) -> dict[str, float]:
    """The scalars of a level: first contacts pooled over the members, counts per member."""
    first = pd.concat([m["first"] for m in members], ignore_index=True)
    analysis = pd.concat([m["analysis"] for m in members], ignore_index=True)
    depth = pd.concat([m["profile"][["L_mm", "depth_paper_um"]] for m in members]).groupby("L_mm").mean()
    nan = math.nan
    return {
        "n_touching": len(first) / len(members),
        "speed": float(first["speed"].mean()) if len(first) else nan,
        "vn": float(first["vn"].mean()) if len(first) else nan,
        "vt": float(first["vt"].mean()) if len(first) else nan,
        "angle_deg": float(first["angle_deg"].mean()) if len(first) else nan,
        "crater_max_um": float(analysis["crater_um"].max()) if len(analysis) else nan,
        "depth_peak_um": float(depth["depth_paper_um"].max()) if len(depth) else nan,
    }


def level_profile(members: Sequence[Mapping[str, Any]]) -> pd.DataFrame:
    """Per radial bin of the sample: impacts pooled over the members (count and means) and the members' mean
    erosion depth."""
    analysis = pd.concat([m["analysis"] for m in members], ignore_index=True)
    analysis = analysis[analysis["bin"] >= 0]
    grouped = analysis.groupby("bin")
    prof = grouped[list(PROFILE_COLUMNS)].mean()
    prof.insert(0, "n_impacts", grouped.size())
    bins = members[0]["profile"][["L_mm"]].copy()
    bins.index.name = "bin"
    depth = pd.concat([m["profile"]["depth_paper_um"] for m in members], axis=1).mean(axis=1)
    out = bins.join(prof, how="left")
    out["n_impacts"] = out["n_impacts"].fillna(0).astype(int)
    out["depth_paper_um"] = depth.to_numpy()
    return out.reset_index()


def profile_difference(fine: pd.DataFrame, other: pd.DataFrame, column: str = "crater_um",
                       min_impacts: int = MIN_BIN_IMPACTS) -> float:
    """Largest relative difference of ``column`` over the bins with at least ``min_impacts`` impacts in both."""
    both = fine.merge(other, on="bin", suffixes=("_f", "_o"))
    ok = (both["n_impacts_f"] >= min_impacts) & (both["n_impacts_o"] >= min_impacts)
    if not ok.any():
        return math.nan
    f, o = both.loc[ok, f"{column}_f"].to_numpy(), both.loc[ok, f"{column}_o"].to_numpy()
    return float(np.max(np.abs(o - f) / np.abs(f)))


def relative(a: float, b: float) -> float:
    return abs(a - b) / abs(b) if b != 0 else math.inf


# ------------------------------------------------------------------------------------------- the study
def level_rows(levels: Sequence[Any], study_dirs: Sequence[Path], sizes: Sequence[tuple[float, float, float]]
               ) -> tuple[list[dict[str, Any]], list[pd.DataFrame]]:
    from .report import step_wall_times
    rows, profiles = [], []
    for k, (lvl, study_dir, (wall, edge, growth)) in enumerate(zip(levels, study_dirs, sizes)):
        # the members this run asked for (a level folder may hold others from an earlier run)
        member_dirs = [study_dir / m.name for m in members_of(lvl)]
        members = [member_metrics(d) for d in member_dirs]
        run = json.loads((member_dirs[0] / "run.json").read_text())
        mesh = run["mesh"]
        flow = json.loads((member_dirs[0] / "flow/flow-summary.json").read_text())
        member_wall = sum(t for d in member_dirs for s, t in step_wall_times(d).items() if s in ("dem", "coupled"))
        row = {"level": k, "member_dir": str(member_dirs[0]), "mesh": mesh, "wall_cell_d": wall, "edge_cell_d": edge, "wall_growth": growth,
               "wall_cell_m": mesh["wall_cell_m"],
               "edge_cell_m": mesh["edge_cell_m"], "cells": mesh["cells"], "seeds": len(members),
               "wall_time_flow_s": flow.get("wall_time_total_s", math.nan),
               "wall_time_members_s": member_wall, **level_scalars(members)}
        rows.append(row)
        prof = level_profile(members)
        prof.insert(0, "level", k)
        profiles.append(prof)
    return rows, profiles


def gci_table(rows: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Celik's GCI for every scalar on the three finest levels (h: the axial wall cell)."""
    fine3 = sorted(rows, key=lambda r: r["wall_cell_m"])[:3]
    h = [r["wall_cell_m"] for r in fine3]
    out = []
    for key in SCALARS:
        g = grid_convergence(*(float(r[key]) for r in fine3), *h)
        out.append({"quantity": key, **g.as_dict()})
    return out


def case_mesh_level(spec: ConvergenceSpec, rows: Sequence[Mapping[str, Any]]) -> int | None:
    """The level whose mesh is the case file's own (its preset and default wall sizes, without the --set of
    the three refined keys), or None."""
    plain = ConvergenceSpec(**{**spec.__dict__, "overrides": tuple(
        o for o in spec.overrides if o.split("=", 1)[0].strip() not in LEVEL_KEYS)})
    try:
        mesh = parse_case(common_raw(_level_sweep_spec(plain, 0, ())), str(spec.case)).mesh.summary()
    except CaseError:
        return None
    return next((int(r["level"]) for r in rows if same_mesh(r["mesh"], mesh)), None)


def acceptance(rows: Sequence[Mapping[str, Any]], profiles: Sequence[pd.DataFrame],
               preset_level: int | None = None) -> dict[str, Any]:
    """The relative differences the mesh study is judged by, and whether each is within its tolerance."""
    order = sorted(range(len(rows)), key=lambda i: rows[i]["wall_cell_m"])
    f, s, base = order[0], order[1], max(range(len(rows)), key=lambda i: rows[i]["wall_cell_m"])
    checks = {
        "finest_two_vn": relative(rows[s]["vn"], rows[f]["vn"]),
        "finest_two_vt": relative(rows[s]["vt"], rows[f]["vt"]),
        "finest_two_n_touching": relative(rows[s]["n_touching"], rows[f]["n_touching"]),
        "finest_two_crater_profile": profile_difference(profiles[f], profiles[s]),
        "base_vn": relative(rows[base]["vn"], rows[f]["vn"]),
        "base_vt": relative(rows[base]["vt"], rows[f]["vt"]),
    }
    if preset_level is not None and preset_level != f:
        checks["case_mesh_vn"] = relative(rows[preset_level]["vn"], rows[f]["vn"])
        checks["case_mesh_vt"] = relative(rows[preset_level]["vt"], rows[f]["vt"])
    tol = {"case_mesh_vn": TOLERANCES["vn"], "case_mesh_vt": TOLERANCES["vt"],
           "finest_two_vn": TOLERANCES["vn"], "finest_two_vt": TOLERANCES["vt"],
           "finest_two_n_touching": TOLERANCES["n_touching"],
           "finest_two_crater_profile": TOLERANCES["crater_profile"], "base_vn": TOLERANCES["vn"],
           "base_vt": TOLERANCES["vt"]}
    return {k: {"difference": v, "tolerance": tol[k], "within": bool(v <= tol[k])} for k, v in checks.items()}


def profiles_figure(profiles: Sequence[pd.DataFrame], rows: Sequence[Mapping[str, Any]], path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("n_impacts", "impacts per bin"), ("vn_in", "normal impact velocity (m/s)"),
              ("vt_in", "tangential impact velocity (m/s)"), ("crater_um", "crater depth (um)")]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), dpi=110, sharex=True)
    for ax, (col, label) in zip(axes.flat, panels):
        for prof, row in zip(profiles, rows):
            ax.plot(prof["L_mm"], prof[col], marker="o", ms=3,
                    label=f"L{row['level']}: wall cell {row['wall_cell_m'] * 1e3:.3g} mm, {row['cells']:,} cells")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("L, distance from the inner edge along the reducing wall (mm)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("Mesh convergence: per-bin profiles over the seeds")
    save_figure(fig, path)


def _fmt(v: Any) -> str:
    if v is None:
        return "nan"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.4g}"
    return str(v)


def markdown(result: Mapping[str, Any]) -> str:
    rows, gci, acc = result["levels"], result["gci"], result["acceptance"]
    cols = ["level", "wall_cell_d", "edge_cell_d", "wall_growth", "wall_cell_m", "cells", "seeds", "wall_time_flow_s",
            "wall_time_members_s", *SCALARS]
    lines = [f"# Mesh convergence: {result['name']}", "",
             f"Case `{result['case']}`, preset `{result['preset']}`, {result['seeds']} seed(s) from "
             f"{result['seed0']}, refinement ratio {result['ratio']} of the near-wall region: the wall cells "
             "(`mesh.wall_cell` axially at the step, `mesh.edge_cell` radially at the inner edge; in particle "
             "diameters) and the excess over 1 of the growth within the near-wall layer (`mesh.wall_growth`, over "
             "`mesh.wall_layer` diameters), so that the cells at every distance within the layer shrink by the "
             "ratio; beyond it the cells grow as before (the far field). Level 0 is the case's own mesh; the GCI's "
             "h is the axial wall cell. The case file's own mesh (without the --set of the refined keys) is "
             + (f"level L{result['case_mesh_level']}." if result.get("case_mesh_level") is not None
                else "none of the levels."), "",
             "| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(_fmt(r[c]) for c in cols) + " |" for r in rows]
    lines += ["", "Grid convergence index of the three finest levels (Celik et al. 2008; p: observed order, "
              "phi_ext: extrapolated value, GCI_fine21 of the finest level):", "",
              "| quantity | phi1 (finest) | phi2 | phi3 | behaviour | p | phi_ext | e_a21 | GCI_fine21 |",
              "|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {g['quantity']} | {_fmt(g['phi1'])} | {_fmt(g['phi2'])} | {_fmt(g['phi3'])} | {g['behaviour']} "
              f"| {_fmt(g['order'])} | {_fmt(g['phi_ext'])} | {_fmt(g['e_a21'])} | {_fmt(g['gci_fine21'])} |"
              for g in gci]
    lines += ["", "Acceptance (relative differences):", "", "| check | difference | tolerance | within |",
              "|---|---|---|---|"]
    lines += [f"| {k} | {_fmt(v['difference'])} | {v['tolerance']} | {'yes' if v['within'] else 'no'} |"
              for k, v in acc.items()]
    lines += ["", "![profiles](profiles.png)", ""]
    pictures = result.get("pictures") or []
    if pictures:
        lines += ["## The reducing wall's inner edge on each level", "",
                  "`contraction render --views wall` of each level's first member: the mesh in the axial plane, the "
                  "particle tracks and the particle centres at their first contact with the reducing wall (magenta "
                  "layer I, cyan layer J); the same camera on every level.", ""]
        for p in pictures:
            lines += ([f"![L{p['level']}]({p['file']})", "", f"*L{p['level']}: {p['member']}*", ""] if p["file"]
                      else [f"L{p['level']} not rendered: {p['reason']}", ""])
    return "\n".join(lines)


def _g(v: Any, digits: int = 4) -> str:
    """A number for the results table; n/a where it is not defined (no observed order, no extrapolation)."""
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}g}"


def results_table(result: Mapping[str, Any]) -> str:
    """docs/results/convergence.md's tables (``contraction convergence --publish``): the levels with their cells,
    wall times and scalars, the grid convergence index of the three finest, and the acceptance."""
    rows, case_level = result["levels"], result.get("case_mesh_level")
    flows = sum(float(r["wall_time_flow_s"]) for r in rows)
    members = sum(float(r["wall_time_members_s"]) for r in rows)
    lines = [f"`contraction convergence {result['case']}` with {result['seeds']} seed(s) from {result['seed0']} on "
             f"{len(rows)} levels, refinement ratio {result['ratio']}, preset `{result['preset']}`, overrides "
             + (", ".join(f"`{o}`" for o in result["overrides"]) or "none")
             + f". First contacts with the reducing wall, the seeds pooled; the peak erosion depth is the largest "
             f"bin of the seeds' mean profile (paper model, 1 h). Wall time: flows {flows / 60:.1f} min, members "
             f"{members / 60:.1f} min (the members' sum; they ran side by side).", ""]
    lines += md_table(
        ["level", "wall / edge cell (d)", "near-wall growth", "cells", "flow", "members", "particles touching (per "
         "seed)", "speed", "normal", "tangential (m/s)", "angle (deg)", "largest crater (um)",
         "peak erosion depth (um)"],
        [[f"L{r['level']}" + (" = case mesh" if r["level"] == case_level else ""),
          f"{_g(r['wall_cell_d'], 3)} / {_g(r['edge_cell_d'], 3)}", _g(r["wall_growth"]), f"{int(r['cells']):,}",
          f"{float(r['wall_time_flow_s']):,.0f} s", f"{float(r['wall_time_members_s']):,.0f} s",
          _g(r["n_touching"], 3), _g(r["speed"], 3), _g(r["vn"]), _g(r["vt"], 3), _g(r["angle_deg"], 3),
          _g(r["crater_max_um"], 3), _g(r["depth_peak_um"], 3)] for r in rows])
    lines += ["", "Grid convergence index of the three finest levels (Celik et al. 2008; p: observed order, "
              "phi_ext: extrapolated value; no order where the differences do not shrink with h):", ""]
    lines += md_table(["quantity", "finest", "p", "phi_ext", "GCI_fine21", "behaviour"],
                      [[SCALARS[g["quantity"]], _g(g["phi1"]), _g(g["order"], 2), _g(g["phi_ext"]),
                        "n/a" if g["gci_fine21"] is None or (isinstance(g["gci_fine21"], float)
                                                             and math.isnan(g["gci_fine21"]))
                        else f"{100 * float(g['gci_fine21']):.2g} %", g["behaviour"]] for g in result["gci"]])
    lines += ["", "Acceptance (relative differences):", ""]
    lines += md_table(["check", "difference", "tolerance", "within"],
                      [[k, f"{100 * v['difference']:.2g} %", f"{100 * v['tolerance']:g} %",
                        "yes" if v["within"] else "no"] for k, v in result["acceptance"].items()])
    return "\n".join(lines)


def level_pictures(rows: Sequence[Mapping[str, Any]], out: Path) -> list[dict[str, Any]]:
    """View 2 (the reducing wall's inner edge with the mesh) of each level's first member: out/pictures/L<k>/."""
    from ..views.pictures import try_render

    entries = []
    for r in rows:
        member = Path(r["member_dir"])
        summary, reason = try_render(member, out / "pictures" / f"L{r['level']}", views=["wall"])
        entries.append({"level": r["level"], "member": member.name, "reason": reason,
                        "file": f"pictures/L{r['level']}/wall.png" if summary else ""})
    return entries


def write_outputs(spec: ConvergenceSpec, out: Path, rows: list[dict[str, Any]], profiles: list[pd.DataFrame]
                  ) -> dict[str, Any]:
    """levels.csv, profiles.csv, gci.csv, profiles.png, convergence.json and .md into ``out``."""
    gci = gci_table(rows)
    result = {"name": spec.name, "case": str(spec.case), "preset": spec.preset or "case file",
              "seeds": spec.seeds, "seed0": spec.seed0, "ratio": spec.ratio, "overrides": list(spec.overrides),
              "levels": rows, "gci": gci, "case_mesh_level": case_mesh_level(spec, rows)}
    result["acceptance"] = acceptance(rows, profiles, result["case_mesh_level"])
    table = [{k: v for k, v in r.items() if k not in ("mesh", "member_dir")} for r in rows]
    atomic_write_text(out / "levels.csv", pd.DataFrame(table).to_csv(index=False))
    atomic_write_text(out / "profiles.csv", pd.concat(profiles, ignore_index=True).to_csv(index=False))
    atomic_write_text(out / "gci.csv", pd.DataFrame(gci).to_csv(index=False))
    profiles_figure(profiles, rows, out / "profiles.png")
    result["pictures"] = level_pictures(rows, out)
    atomic_write_text(out / "convergence.json",
                      json.dumps(strict_values(result), indent=1, default=float, allow_nan=False) + "\n")
    atomic_write_text(out / "convergence.md", markdown(result))
    return result


def run_convergence(spec: ConvergenceSpec, runs_dir: Path, *, jobs: int = 1, force: bool = False,
                    progress: bool = True, echo: Callable[[str], None] = print, publish: bool = False) -> int:
    """Run every level (a sweep each, resuming) and write the convergence outputs (with ``publish`` also
    docs/results/convergence.md). Exit code as sweep's."""
    out = convergence_dir(runs_dir, spec.name)
    source = results_started("convergence") if publish else None
    sizes = level_sizes(spec)
    levels = level_specs(spec, sizes)
    for k, (lvl, (wall, edge, growth)) in enumerate(zip(levels, sizes)):
        echo(f"convergence {spec.name}: level L{k}, wall cell {wall:.4g} d, edge cell {edge:.4g} d, "
             f"near-wall growth {growth:.4g}")
        rc = sweep(lvl, out / "levels", jobs=jobs, force=force, progress=progress, echo=echo)
        if rc != 0:
            echo(f"convergence {spec.name}: level L{k} did not finish (exit {rc}); rerun to resume")
            return rc
    rows, profiles = level_rows(levels, [out / "levels" / f"L{k}" for k in range(len(levels))], sizes)
    result = write_outputs(spec, out, rows, profiles)
    for k, v in result["acceptance"].items():
        echo(f"  {k}: {_fmt(v['difference'])} (tolerance {v['tolerance']}): {'within' if v['within'] else 'NOT within'}")
    echo(f"convergence {spec.name}: {out / 'convergence.md'}")
    if publish:
        publish_results("convergence", results_table(result), source=source, echo=echo)
    return 0
