"""Claims table (each value the paper states: ours, the paper's, within or not) and error metrics
against a measured profile.

Regions: "inner edge" = bins with L in [0, 1] mm, "outer" = bins with L in [4.5, 5.5] mm (the outer
end of the paper's sample). Region values pool the runs of a group: count-weighted means of the
per-bin values. A claim about one inlet velocity uses the group at that velocity (preferring a
fluid named like the claim's fluid); a claim needing runs that are absent is reported as n/a.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats
from tqdm import tqdm

from erosion_post.assumptions import CRITERION, DEPTH_SCALE, describe
from erosion_post.errors import InputError
from erosion_post.outputs import OutputBatch
from erosion_post.reference import read_measured_profile, reference_values, within
from erosion_post.results import RunGroup, group_runs, load_analysed

INNER_MM = (0.0, 1.0)
OUTER_MM = (4.5, 5.5)


def _pooled(group: RunGroup) -> pd.DataFrame:
    return pd.concat([r.profile for r in group.runs], ignore_index=True)


def region_value(group: RunGroup, column: str, weight: str, region: tuple[float, float] | None) -> float | None:
    """Count-weighted mean of a per-bin column over the bins of a region, pooled over the repeats."""
    prof = _pooled(group)
    if column not in prof or weight not in prof:
        return None
    if region is not None:
        prof = prof[(prof["L_lo_mm"] >= region[0] - 1e-9) & (prof["L_hi_mm"] <= region[1] + 1e-9)]
    v = prof[column].to_numpy(dtype=float)
    w = prof[weight].to_numpy(dtype=float)
    ok = np.isfinite(v) & (w > 0)
    return float(np.sum(v[ok] * w[ok]) / np.sum(w[ok])) if ok.any() else None


def mean_profile(group: RunGroup, column: str) -> pd.DataFrame:
    """Per-bin mean over repeats of one column (L_mm, mean)."""
    agg = group.profile()
    name = f"{column}_mean"
    if name not in agg:
        return pd.DataFrame({"L_mm": [], "mean": []})
    return pd.DataFrame({"L_mm": agg["L_mm"], "mean": agg[name]}).dropna()


def spearman(x: np.ndarray, y: np.ndarray) -> float | None:
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 3 or np.ptp(y[ok]) == 0:
        return None
    return float(stats.spearmanr(x[ok], y[ok]).statistic)


def _pick(groups: list[RunGroup], velocity: str, fluid: str) -> RunGroup | None:
    try:
        u = float(velocity)
    except (TypeError, ValueError):
        return None
    at_u = [g for g in groups if np.isclose(g.velocity, u)]
    key = (fluid or "").split("-")[0][:8].lower()
    preferred = [g for g in at_u if key and key in g.fluid.lower()]
    return (preferred or at_u or [None])[0]


def _fluid_series(groups: list[RunGroup], fluid: str) -> list[RunGroup]:
    key = (fluid or "").lower()[:8]
    named = [g for g in groups if key and key in g.fluid.lower()]
    chosen = named or groups
    fluids = sorted({g.fluid for g in chosen})
    return sorted([g for g in chosen if g.fluid == fluids[0]], key=lambda g: g.velocity) if fluids else []


def _base_and_crosslinked(groups: list[RunGroup], u: float) -> tuple[RunGroup | None, RunGroup | None]:
    at_u = [g for g in groups if np.isclose(g.velocity, u)]
    base = next((g for g in at_u if "base" in g.fluid.lower()), None)
    cross = next((g for g in at_u if "crosslink" in g.fluid.lower()), None)
    return base, cross


def depth_difference(groups: list[RunGroup], u: float) -> pd.DataFrame | None:
    """Per-bin mean erosion depth (paper model) of the base fluid minus the crosslinked fluid at u (L_mm, diff;
    the experiment's Fig. 8 quantity); None without both fluids at u."""
    base, cross = _base_and_crosslinked(groups, u)
    if base is None or cross is None:
        return None
    a, b = mean_profile(base, "depth_paper_um"), mean_profile(cross, "depth_paper_um")
    merged = a.merge(b, on="L_mm", suffixes=("_base", "_cross"))
    return pd.DataFrame({"L_mm": merged["L_mm"], "diff": merged["mean_base"] - merged["mean_cross"]})


Claim = Callable[[pd.Series, list[RunGroup], dict], tuple[float | None, str]]


def _profile_trend(column: str, weight: str) -> Claim:
    def claim(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
        g = _pick(groups, row["inlet_velocity"], row["fluid"])
        if g is None:
            return None, f"n/a: no runs at {row['inlet_velocity']} m/s"
        prof = mean_profile(g, column)
        return spearman(prof["L_mm"].to_numpy(), prof["mean"].to_numpy()), f"{g.label}, {len(g.runs)} run(s)"
    return claim


def _region(column: str, weight: str, region: tuple[float, float] | None, factor: float = 1.0) -> Claim:
    def claim(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
        g = _pick(groups, row["inlet_velocity"], row["fluid"])
        if g is None:
            return None, f"n/a: no runs at {row['inlet_velocity']} m/s"
        v = region_value(g, column, weight, region)
        return (None if v is None else v * factor), f"{g.label}, {len(g.runs)} run(s)"
    return claim


def _extreme(column: str, fn: str) -> Claim:
    def claim(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
        g = _pick(groups, row["inlet_velocity"], row["fluid"])
        if g is None:
            return None, f"n/a: no runs at {row['inlet_velocity']} m/s"
        prof = mean_profile(g, column)
        if prof.empty:
            return None, f"{g.label}: no data"
        return float(getattr(np, fn)(prof["mean"])), f"{g.label}, per-bin mean over repeats"
    return claim


def _ratio(num: str, den: str, weight: str, region: tuple[float, float] | None) -> Claim:
    def claim(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
        g = _pick(groups, row["inlet_velocity"], row["fluid"])
        if g is None:
            return None, f"n/a: no runs at {row['inlet_velocity']} m/s"
        a = region_value(g, num, weight, region)
        b = region_value(g, den, weight, region)
        if a is None or b is None or b == 0:
            return None, f"{g.label}: {num} or {den} missing (no recorded collisions?)"
        return a / b, f"{g.label}, {len(g.runs)} run(s)"
    return claim


def _dmax(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    diff = depth_difference(groups, float(row["inlet_velocity"]))
    if diff is None or diff.empty:
        return None, f"n/a: needs base and crosslinked runs at {row['inlet_velocity']} m/s"
    return float(diff["diff"].max()), "depth_paper_um, base minus crosslinked, per-bin mean over repeats"


#: the velocity the experiment's depth differences are compared against (the ratios 1.54 : 1 : 0.70)
RATIO_VELOCITY = 2.5


def _dmax_ratio(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    u = float(row["inlet_velocity"])
    diff, ref = depth_difference(groups, u), depth_difference(groups, RATIO_VELOCITY)
    if diff is None or ref is None or diff.empty or ref.empty:
        return None, f"n/a: needs base and crosslinked runs at {u:g} and {RATIO_VELOCITY:g} m/s"
    den = float(ref["diff"].max())
    if not den > 0:
        return None, f"n/a: no positive base-minus-crosslinked depth difference at {RATIO_VELOCITY:g} m/s"
    return float(diff["diff"].max()) / den, f"max depth difference at {u:g} over that at {RATIO_VELOCITY:g} m/s"


def _exp_peak(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    peaks = []
    for u in sorted({g.velocity for g in groups}):
        diff = depth_difference(groups, u)
        if diff is not None and not diff.empty and diff["diff"].max() > 0:
            peaks.append(float(diff["L_mm"].to_numpy()[int(np.argmax(diff["diff"].to_numpy()))]))
    if not peaks:
        return None, "n/a: needs base and crosslinked runs at the same velocity with a positive difference"
    return max(peaks), f"largest L of the maximum over {len(peaks)} velocity(ies) (bin centres)"


def _extreme_ratio(column: str) -> Claim:
    def claim(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
        g = _pick(groups, row["inlet_velocity"], row["fluid"])
        if g is None:
            return None, f"n/a: no runs at {row['inlet_velocity']} m/s"
        prof = mean_profile(g, column)
        if prof.empty or not prof["mean"].max() > 0:
            return None, f"{g.label}: no data"
        return float(prof["mean"].min() / prof["mean"].max()), f"{g.label}, per-bin mean over repeats, min / max"
    return claim


def _exp_trend(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    rhos = []
    for u in sorted({g.velocity for g in groups}):
        diff = depth_difference(groups, u)
        if diff is not None:
            rho = spearman(diff["L_mm"].to_numpy(), diff["diff"].to_numpy())
            if rho is not None:
                rhos.append(rho)
    if not rhos:
        return None, "n/a: needs base and crosslinked runs at the same velocity"
    return float(np.mean(rhos)), f"mean Spearman rho over {len(rhos)} velocity(ies)"


def _te_tr(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    g = _pick(groups, row["inlet_velocity"], row["fluid"])
    if g is None:
        return None, f"n/a: no runs at {row['inlet_velocity']} m/s"
    vals = [r.summary.get("te_over_tr_median") for r in g.runs]
    vals = [v for v in vals if v is not None]
    return (float(np.median(vals)) if vals else None), f"{g.label}, contact force '{g.runs[0].summary['parameters']['contact_force']}'"


def _pn(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    values = {r.summary["parameters"]["crater_pressure"] for g in groups for r in g.runs}
    return (values.pop() if len(values) == 1 else None), "parameter --pn"


def _series_over_u(column: str, weight: str, region: tuple[float, float] | None) -> Callable[[list[RunGroup], str], tuple[np.ndarray, np.ndarray, str]]:
    def series(groups: list[RunGroup], fluid: str) -> tuple[np.ndarray, np.ndarray, str]:
        chosen = _fluid_series(groups, fluid)
        us, vs = [], []
        for g in chosen:
            v = region_value(g, column, weight, region)
            if v is not None:
                us.append(g.velocity)
                vs.append(v)
        label = f"{chosen[0].fluid} at {', '.join(f'{u:g}' for u in us)} m/s" if chosen else "no runs"
        return np.array(us), np.array(vs), label
    return series


def _trend_over_u(column: str, weight: str, region: tuple[float, float] | None) -> Claim:
    series = _series_over_u(column, weight, region)

    def claim(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
        u, v, label = series(groups, row["fluid"])
        if u.size < 2:
            return None, f"n/a: needs at least two inlet velocities ({label})"
        if u.size == 2:
            return float(np.sign(v[1] - v[0])), f"sign of the change, {label}"
        return spearman(u, v), f"Spearman rho, {label}"
    return claim


def _decay_vs_u(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    u, v, label = _series_over_u("lambda", "n_clustered", (0.0, 5.5))(groups, row["fluid"])
    if u.size < 2:
        return None, f"n/a: needs at least two inlet velocities ({label})"
    slope = np.polyfit(u, v, 1)[0]
    return float(100.0 * slope / np.mean(v)), f"least-squares slope / mean, {label}"


def _err_gain(row: pd.Series, groups: list[RunGroup], ctx: dict) -> tuple[float | None, str]:
    metrics: pd.DataFrame | None = ctx.get("metrics")
    if metrics is None or metrics.empty:
        return None, "n/a: needs --measured"
    by = metrics.set_index("quantity")
    if "depth_paper_um" not in by.index or "depth_paper_indep_um" not in by.index:
        return None, "n/a: the paper model was not analysed"
    gain = by.loc["depth_paper_indep_um", "mean_rel_err_pct"] - by.loc["depth_paper_um", "mean_rel_err_pct"]
    return float(gain), f"{ctx['measured_group']}: mean relative error, % points"


@dataclass(frozen=True)
class Rule:
    """How one claim of the reference table is computed and the assumptions (assumptions.py) it depends on."""

    compute: Claim
    depends_on: tuple[str, ...] = ()
    #: the value is proportional to the exposure time (an absolute depth): the claims table gives the
    #: exposure that would match the paper
    scales_with_exposure: bool = False


_DEPTH = (*DEPTH_SCALE, *CRITERION)
CLAIMS: dict[str, Rule] = {
    "exp-dmax-1.5": Rule(_dmax, _DEPTH, True), "exp-dmax-2.5": Rule(_dmax, _DEPTH, True),
    "exp-dmax-3.5": Rule(_dmax, _DEPTH, True),
    # ratios between velocities: the exposure time cancels; the concentration cancels when it is the same at
    # every velocity
    "exp-dratio-1.5": Rule(_dmax_ratio, ("concentration", *CRITERION)),
    "exp-dratio-3.5": Rule(_dmax_ratio, ("concentration", *CRITERION)),
    # shapes along the radius: any positive scale factor cancels
    "exp-trend": Rule(_exp_trend, CRITERION), "exp-peak-inner": Rule(_exp_peak, CRITERION),
    "kappa-n-inner": Rule(_region("kappa_n", "n_bounce", INNER_MM)),
    "kappa-n-outer": Rule(_region("kappa_n", "n_bounce", OUTER_MM)),
    "kappa-n-trend": Rule(_profile_trend("kappa_n", "n_bounce")),
    "kappa-t-inner": Rule(_region("kappa_t", "n_bounce", INNER_MM)),
    "kappa-t-outer": Rule(_region("kappa_t", "n_bounce", OUTER_MM)),
    "vt-gt-vn": Rule(_ratio("vt_in", "vn_in", "n_impacts", (0.0, 5.5))),
    "pn": Rule(_pn, ("crater_pressure",)),
    "crater-min": Rule(_extreme("crater_indep_um", "min"), ("crater_pressure",)),
    "crater-max": Rule(_extreme("crater_indep_um", "max"), ("crater_pressure",)),
    # H ~ 1 / sqrt(P_n) cancels in the ratio and in the trend
    "crater-ratio": Rule(_extreme_ratio("crater_indep_um")),
    "crater-trend": Rule(_profile_trend("crater_indep_um", "n_impacts")),
    "te-vs-tr": Rule(_te_tr, CRITERION),
    "release-min": Rule(_extreme("tr_s", "min"), ("release_height",)),
    "release-max": Rule(_extreme("tr_s", "max"), ("release_height",)),
    # t_r = h / v_z': h cancels in the ratio
    "release-ratio": Rule(_extreme_ratio("tr_s")),
    "lp-trend": Rule(_profile_trend("Lp_m", "n_pairs"), CRITERION),
    "clustered-inner": Rule(_region("clustered_share", "n_pairs", INNER_MM, 100.0), CRITERION),
    "clustered-outer": Rule(_region("clustered_share", "n_pairs", OUTER_MM, 100.0), CRITERION),
    "decay-inner": Rule(_region("lambda", "n_clustered", INNER_MM), CRITERION),
    "decay-outer": Rule(_region("lambda", "n_clustered", OUTER_MM), CRITERION),
    "lp-vs-u": Rule(_trend_over_u("Lp_m", "n_pairs", (0.0, 5.5)), CRITERION),
    "decay-vs-u": Rule(_decay_vs_u, CRITERION),
    "depth-vs-u": Rule(_trend_over_u("depth_paper_um", "n_impacts", INNER_MM), ("concentration", *CRITERION)),
    "ipe-spe-inner": Rule(_ratio("v2_IPE", "v2_SPE", "n_impacts", INNER_MM)),
    "ipe-spe-outer": Rule(_ratio("v2_IPE", "v2_SPE", "n_impacts", OUTER_MM)),
    "err-gain": Rule(_err_gain, _DEPTH),
}


def matching_exposure(rule: Rule, ours: float | None, paper: float, summaries: Sequence[dict]) -> float | None:
    """The exposure time that would make an absolute-depth claim equal the paper's value: the depth is
    proportional to the exposure, so T x paper / ours (None when not one exposure was used or ours <= 0)."""
    if not rule.scales_with_exposure or ours is None or not np.isfinite(ours) or ours <= 0:
        return None
    exposures = {s.get("wall_loss", {}).get("exposure_time_s") for s in summaries}
    if len(exposures) != 1 or None in exposures:
        return None
    return float(exposures.pop()) * paper / ours


def profile_metrics(group: RunGroup, measured: pd.DataFrame) -> pd.DataFrame:
    """Error metrics of every depth column of the group's mean profile against a measured profile
    (ours interpolated linearly between bin centres at the measured L_mm; points outside our bins
    are skipped)."""
    agg = group.profile()
    L = agg["L_mm"].to_numpy()
    rows = []
    for col in [c[:-5] for c in agg.columns if c.startswith("depth_") and c.endswith("_mean")]:
        ours_bins = agg[f"{col}_mean"].to_numpy(dtype=float)
        ok = np.isfinite(ours_bins)
        x, y = measured["L_mm"].to_numpy(), measured["depth_um"].to_numpy()
        inside = (x >= L[ok].min()) & (x <= L[ok].max()) if ok.sum() >= 2 else np.zeros_like(x, dtype=bool)
        if inside.sum() < 2:
            continue
        ours = np.interp(x[inside], L[ok], ours_bins[ok])
        meas = y[inside]
        err = ours - meas
        nz = meas != 0
        rows.append({
            "quantity": col, "group": group.label, "n_points": int(inside.sum()),
            "rmse_um": float(np.sqrt(np.mean(err**2))), "mae_um": float(np.mean(np.abs(err))),
            "bias_um": float(np.mean(err)), "max_abs_um": float(np.max(np.abs(err))),
            "mean_rel_err_pct": float(100 * np.mean(np.abs(err[nz]) / np.abs(meas[nz]))) if nz.any() else float("nan"),
            "pearson_r": float(np.corrcoef(ours, meas)[0, 1]) if np.ptp(ours) > 0 and np.ptp(meas) > 0 else float("nan"),
        })
    return pd.DataFrame(rows, columns=[
        "quantity", "group", "n_points", "rmse_um", "mae_um", "bias_um", "max_abs_um", "mean_rel_err_pct", "pearson_r",
    ])


def claims_table(groups: list[RunGroup], ctx: dict) -> pd.DataFrame:
    """One row per reference value: ours, within or not, the basis, the assumptions the value depends on
    (``depends_on``: ``none`` for an assumption-free claim) and, for an absolute depth, the exposure time that
    would match the paper's value."""
    ref = reference_values()
    summaries = [r.summary for g in groups for r in g.runs]
    missing = sorted(set(ref["id"]) - set(CLAIMS))
    if missing:
        raise InputError(f"reference_values.csv: no rule for claim(s) {', '.join(missing)}")
    rows = []
    for _, row in ref.iterrows():
        rule = CLAIMS[row["id"]]
        ours, note = rule.compute(row, groups, ctx)
        lo, hi = float(row["value_min"]), float(row["value_max"]) if pd.notna(row["value_max"]) else np.inf
        rows.append({
            "id": row["id"], "quantity": row["quantity"], "where": f"{row['section']} {row['figure'] if pd.notna(row['figure']) else ''}".strip(),
            "inlet_velocity": row["inlet_velocity"] if pd.notna(row["inlet_velocity"]) else "",
            "paper": row["statement"], "paper_min": lo, "paper_max": hi, "unit": row["unit"], "kind": row["kind"],
            "ours": ours, "within": within(row["kind"], ours, lo, hi, float(row["rel_tol"])), "basis": note,
            "depends_on": describe(rule.depends_on, summaries),
            "matching_exposure_s": matching_exposure(rule, ours, lo, summaries),
        })
    return pd.DataFrame(rows)


def claims_markdown(table: pd.DataFrame, metrics: pd.DataFrame | None) -> str:
    def fmt(v: object) -> str:
        if v is None or (isinstance(v, float) and not np.isfinite(v)):
            return "n/a"
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    lines = [
        "# Claims: the paper's stated values against this analysis", "",
        "`depends on`: the assumptions the paper does not fix that decide our value (`none`: a comparison free "
        "of them); an absolute depth is proportional to the exposure time, and `matching exposure` is the one "
        "that would make it equal the paper's value.", "",
        "| id | quantity | where | u (m/s) | paper | ours | unit | within | depends on | matching exposure (s) | basis |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for _, r in table.iterrows():
        w = {True: "yes", False: "no", None: "n/a"}.get(r["within"], "n/a")
        lines.append(f"| {r['id']} | {r['quantity']} | {r['where']} | {r['inlet_velocity']} | {r['paper']} | "
                     f"{fmt(r['ours'])} | {r['unit']} | {w} | {r['depends_on']} | {fmt(r['matching_exposure_s'])} | "
                     f"{r['basis']} |")
    judged = table["within"].dropna()
    lines += ["", f"{int(judged.sum())} of {len(judged)} judged claims within; "
              f"{int(table['within'].isna().sum())} not judged (n/a)."]
    if metrics is not None and not metrics.empty:
        lines += ["", "## Error metrics against the measured profile", "",
                  "| quantity | group | points | RMSE (um) | MAE (um) | bias (um) | max abs (um) | mean rel. err. (%) | r |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for _, m in metrics.iterrows():
            lines.append(f"| {m['quantity']} | {m['group']} | {m['n_points']} | {m['rmse_um']:.4g} | {m['mae_um']:.4g} | "
                         f"{m['bias_um']:.4g} | {m['max_abs_um']:.4g} | {m['mean_rel_err_pct']:.4g} | {m['pearson_r']:.3g} |")
    return "\n".join(lines) + "\n"


def _measured_group(groups: list[RunGroup], fluid: str | None, velocity: float | None) -> RunGroup:
    chosen = [g for g in groups if (fluid is None or g.fluid == fluid) and (velocity is None or np.isclose(g.velocity, velocity))]
    if len(chosen) != 1:
        listed = "; ".join(g.label for g in groups)
        raise InputError(
            f"--measured: {len(chosen)} run groups match; choose one with --measured-fluid and --measured-velocity "
            f"(groups: {listed})"
        )
    return chosen[0]


def compare_outputs(
    run_dirs: Sequence[Path], out: Path, *, measured: Path | None = None, measured_fluid: str | None = None,
    measured_velocity: float | None = None, quiet: bool = False,
) -> OutputBatch:
    runs = [load_analysed(d) for d in tqdm(run_dirs, desc="load", unit="run", disable=quiet or len(run_dirs) < 2)]
    groups = group_runs(runs)
    ctx: dict = {}
    metrics = None
    if measured is not None:
        profile = read_measured_profile(measured)
        group = _measured_group(groups, measured_fluid, measured_velocity)
        metrics = profile_metrics(group, profile)
        ctx.update(metrics=metrics, measured_group=group.label)
    table = claims_table(groups, ctx)
    batch = OutputBatch()
    batch.add_csv(out / "claims.csv", table)
    batch.add_text(out / "claims.md", claims_markdown(table, metrics))
    if metrics is not None:
        batch.add_csv(out / "metrics.csv", metrics)
    return batch
