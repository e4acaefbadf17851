"""PNG equivalents of the paper's Fig. 8, 10-18 and 20 (and the contact classes) from analysed runs
(matplotlib, Agg).

Every profile figure shows, for each group of repeats (fluid, inlet velocity), the per-bin mean
over the repeats with its 95 % bootstrap percentile band (profiles.bootstrap_interval: it stays
within the quantity's range), against the distance L from the inner edge (0-5.5 mm as in the paper).
Absolute erosion depths carry the exposure time they are scaled to in the axis label.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from tqdm import tqdm  # noqa: E402

from erosion_post.outputs import OutputBatch  # noqa: E402
from erosion_post.reference import read_measured_profile  # noqa: E402
from erosion_post.results import RunGroup, group_runs, load_analysed  # noqa: E402

XLABEL = "distance from the inner edge L (mm)"


def _band(ax: plt.Axes, agg: pd.DataFrame, column: str, label: str, scale: float = 1.0, style: str = "-") -> bool:
    if f"{column}_mean" not in agg:
        return False
    x = agg["L_mm"].to_numpy()
    m = agg[f"{column}_mean"].to_numpy(dtype=float) * scale
    if not np.isfinite(m).any():
        return False
    lo = agg[f"{column}_ci_lo"].to_numpy(dtype=float) * scale
    hi = agg[f"{column}_ci_hi"].to_numpy(dtype=float) * scale
    (line,) = ax.plot(x, m, style, marker="o", ms=3, label=label)
    ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.2, linewidth=0)
    return True


def _radial_axes(axes: Sequence[plt.Axes], legend_size: int = 7) -> None:
    """The x-axis of every profile (L, 0-5.5 mm), a grid, and a legend where there is something to name."""
    for axis in axes:
        axis.set_xlabel(XLABEL)
        axis.set_xlim(0, 5.5)
        axis.grid(alpha=0.3)
        if axis.get_legend_handles_labels()[0]:
            axis.legend(fontsize=legend_size)


def profile_figure(
    groups: Sequence[RunGroup], series: Sequence[tuple[str, str, float]], ylabel: str, title: str,
    measured: pd.DataFrame | None = None,
) -> plt.Figure:
    """One axes; for every group and every (column, label, scale) of ``series`` a mean line + CI band."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120)
    styles = ("-", "--", ":", "-.")
    for g in groups:
        agg = g.profile()
        for k, (column, label, scale) in enumerate(series):
            text = f"{g.label}" if len(series) == 1 else f"{label}, {g.label}"
            _band(ax, agg, column, text, scale, styles[k % len(styles)])
    if measured is not None:
        ax.plot(measured["L_mm"], measured["depth_um"], "ks", ms=4, label="measured")
    ax.set_xlabel(XLABEL)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.set_xlim(0, 5.5)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def velocity_and_loss_figure(groups: Sequence[RunGroup], component: str) -> plt.Figure:
    """Fig. 10: impact velocity component (left) and its loss rate (right axis) along the radius."""
    name = {"n": "normal", "t": "tangential"}[component]
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120)
    ax2 = ax.twinx()
    for g in groups:
        agg = g.profile()
        _band(ax, agg, f"v{component}_in", f"v_{component}, {g.label}")
        _band(ax2, agg, f"kappa_{component}", f"kappa_{component} (bounces), {g.label}", style="--")
        _band(ax2, agg, f"kappa_{component}_wall", f"kappa_{component} wall only, {g.label}", style=":")
    ax.set_xlabel(XLABEL)
    ax.set_ylabel(f"{name} impact velocity (m/s)")
    ax2.set_ylabel(f"{name} velocity loss rate (%)")
    ax.set_xlim(0, 5.5)
    ax.set_title(f"Fig. 10{'a' if component == 'n' else 'b'}: {name} impact velocity and loss rate (Eq. 27)", fontsize=10)
    handles = ax.get_legend_handles_labels()[0] + ax2.get_legend_handles_labels()[0]
    labels = ax.get_legend_handles_labels()[1] + ax2.get_legend_handles_labels()[1]
    if handles:
        ax.legend(handles, labels, fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def contact_classes_figure(groups: Sequence[RunGroup]) -> plt.Figure:
    """Bounces, slides and landings per radial bin (share of the contacts, left) and how long slides last and how
    far they go (right), per group: which contacts the loss rates and release times rest on."""
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4.2), dpi=120)
    styles = {"bounce": "-", "slide": "--", "landing": ":"}
    for g in groups:
        agg = g.profile()
        for c, style in styles.items():
            _band(ax, agg, f"share_{c}", f"{c}, {g.label}", 100.0, style)
        _band(ax2, agg, "duration_slide_s", f"slide duration (ms), {g.label}", 1e3, "-")
        _band(ax2, agg, "slide_path_m", f"slide length (mm), {g.label}", 1e3, "--")
    ax.set_ylabel("share of the contacts (%)")
    ax2.set_ylabel("slide duration (ms) / slide length (mm)")
    _radial_axes((ax, ax2), legend_size=6)
    fig.suptitle("Wall contacts: bounce, slide, landing (loss rates and release times use the bounces)", fontsize=10)
    fig.tight_layout()
    return fig


def second_impact_figure(groups: Sequence[RunGroup]) -> plt.Figure:
    """Fig. 20: second-impact velocity of IPE and SPE pairs against the new impact angle."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120)
    for g in groups:
        imp = g.impacts()
        if "pattern" not in imp:
            continue
        for pattern, marker in (("IPE", "o"), ("SPE", "^")):
            sel = imp[imp["pattern"] == pattern]
            if len(sel):
                ax.scatter(sel["second_angle_deg"], sel["second_speed"], s=10, marker=marker, label=f"{pattern}, {g.label}")
    ax.set_xlabel("new impact angle (deg)")
    ax.set_ylabel("second-impact velocity (m/s)")
    ax.set_title("Fig. 20: second-impact velocity, IPE vs SPE (recorded collisions)", fontsize=10)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no recorded IPE/SPE collisions", ha="center", transform=ax.transAxes)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def _exposure_label(groups: Sequence[RunGroup]) -> str:
    values = sorted({r.summary.get("wall_loss", {}).get("exposure_time_s") for g in groups for r in g.runs} - {None})
    return ", ".join(f"{v:g}" for v in values) or "?"


def depth_difference_figure(groups: Sequence[RunGroup]) -> plt.Figure:
    """Fig. 8 equivalent: base-minus-crosslinked erosion depth per velocity, absolute (left; scaled to the
    assumed exposure time) and normalised by its maximum (right; free of the exposure and concentration)."""
    fig, (ax, axn) = plt.subplots(1, 2, figsize=(10, 4.2), dpi=120)
    for u in sorted({g.velocity for g in groups}):
        base = next((g for g in groups if np.isclose(g.velocity, u) and "base" in g.fluid.lower()), None)
        cross = next((g for g in groups if np.isclose(g.velocity, u) and "crosslink" in g.fluid.lower()), None)
        if base is None or cross is None:
            continue
        a, b = base.profile(), cross.profile()
        diff = a["depth_paper_um_mean"].to_numpy(dtype=float) - b["depth_paper_um_mean"].to_numpy(dtype=float)
        (line,) = ax.plot(a["L_mm"], diff, marker="o", ms=3, label=f"u={u:g} m/s")
        top = np.nanmax(diff) if np.isfinite(diff).any() else np.nan
        if top > 0:
            axn.plot(a["L_mm"], diff / top, marker="o", ms=3, color=line.get_color(), label=f"u={u:g} m/s")
    ax.set_ylabel(f"depth difference base - crosslinked (um), exposure {_exposure_label(groups)} s")
    axn.set_ylabel("depth difference / its maximum")
    _radial_axes((ax, axn))
    if not ax.get_legend_handles_labels()[0]:
        ax.text(0.5, 0.5, "needs base and crosslinked runs at one velocity", ha="center", transform=ax.transAxes)
    fig.suptitle("Fig. 8: erosion-depth difference, base minus crosslinked fluid (paper model, cluster-aware)",
                 fontsize=10)
    fig.tight_layout()
    return fig


def all_figures(groups: Sequence[RunGroup], measured: pd.DataFrame | None = None) -> dict[str, plt.Figure]:
    exposure = _exposure_label(groups)
    return {
        "fig08_depth_difference.png": depth_difference_figure(groups),
        "fig09_contact_classes.png": contact_classes_figure(groups),
        "fig10a_normal_velocity_loss.png": velocity_and_loss_figure(groups, "n"),
        "fig10b_tangential_velocity_loss.png": velocity_and_loss_figure(groups, "t"),
        "fig11a_crater_depth.png": profile_figure(
            groups, [("crater_indep_um", "independent", 1.0), ("crater_cluster_um", "cluster-updated", 1.0)],
            "crater depth H (um)", "Fig. 11: crater depth, Eq. 21"),
        "fig11b_erosion_depth.png": profile_figure(
            groups, [("depth_paper_indep_um", "independent", 1.0), ("depth_paper_um", "cluster", 1.0)],
            f"erosion depth (um), exposure {exposure} s", "Fig. 11b: erosion depth, independent vs cluster impacts "
            "(Eq. 30-33)", measured),
        "fig12_release_time.png": profile_figure(groups, [("tr_s", "t_r", 1.0)], "release time t_r (s)", "Fig. 12: release time"),
        "fig13_critical_distance.png": profile_figure(
            groups, [("Lp_m", "L_p", 1e3)], "critical distance L_p (mm)", "Fig. 13: critical inter-particle distance, Eq. 26"),
        "fig14_clustered_share.png": profile_figure(
            groups, [("clustered_share", "clustered", 100.0)], "clustered particles (%)", "Fig. 14: clustered share"),
        "fig15_decay.png": profile_figure(
            groups, [("lambda", "lambda", 1.0)], "decay coefficient lambda", "Fig. 15: decay coefficient of layer J, Eq. 14-17"),
        "fig16_critical_distance_vs_u.png": profile_figure(
            groups, [("Lp_m", "L_p", 1e3)], "critical distance L_p (mm)", "Fig. 16: critical distance at each inlet velocity"),
        "fig17_decay_vs_u.png": profile_figure(
            groups, [("lambda", "lambda", 1.0)], "decay coefficient lambda", "Fig. 17: decay coefficient at each inlet velocity"),
        "fig18_depth_vs_u.png": profile_figure(
            groups, [("depth_paper_um", "cluster", 1.0)], f"erosion depth (um), exposure {exposure} s",
            "Fig. 18: erosion depth at each inlet velocity"),
        "fig20_second_impact.png": second_impact_figure(groups),
    }


def figure_batch(run_dirs: Sequence[Path], out: Path, *, measured: Path | None = None, quiet: bool = False,
                 warn: Callable[[str], None] | None = None) -> OutputBatch:
    runs = [load_analysed(d) for d in run_dirs]
    groups = group_runs(runs)
    impacts = sum(int(r.profile["n_impacts"].sum()) for r in runs if "n_impacts" in r.profile)
    if impacts == 0 and warn is not None:
        warn(f"no reducing-wall impact in any of the {len(runs)} run(s): the figures have axes and no data")
    profile = read_measured_profile(measured) if measured is not None else None
    figs = all_figures(groups, profile)
    batch = OutputBatch()
    for name, fig in tqdm(figs.items(), desc="figures", unit="fig", disable=quiet):
        path = out / name
        batch.add(path, lambda tmp, f=fig: _save(f, tmp))
    return batch


def _save(fig: plt.Figure, path: Path) -> None:
    fig.savefig(path, format="png")
    plt.close(fig)
