"""The study report: all finished members of ``runs/<study>/`` aggregated into ``runs/<study>/report/``.

    report/report.md, report.html     the report (Markdown, and HTML from it)
    report/profiles/                  repeats_<fluid>_u<U>.csv (+ _annulus): mean, std, 95 % bootstrap interval per bin over the
                                      repeats of each velocity x fluid group (erosion-post aggregate_repeats,
                                      the same function as ``erosion-post analyze --profiles``, applied to the
                                      members' own analysis/ without re-analysing them), repeats.json
    report/claims/                    claims.csv, claims.md (``erosion-post compare``)
    report/figures/                   fig08 ... fig20 PNGs with confidence bands (``erosion-post figures``)
    report/members.csv                status, parameters and wall times of every member

A member counts when its pipeline finished (``.done/member``) and its ``analysis/summary.json`` exists; all
others are listed as skipped with the reason and the log to read. The report directory is replaced only
when the new report is complete.
"""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Mapping, Sequence

from erosion_post.outputs import strict_json_text

from ..config.caseconfig import same_mesh
from ..files import read_json_dict
from ..steps.rundir import STEPS, marker_wall_time, member_state, read_status
from .markdown import finite_number, fmt, md_table
from .study import Member, StudyError, read_study, require_study, study_members
from .templates import render

#: the figure files of ``erosion-post figures`` and the paper's figure each stands for
FIGURES: dict[str, str] = {
    "fig08_depth_difference.png": "Fig. 8: erosion-depth difference base minus crosslinked, absolute and normalised "
                                  "by its maximum",
    "fig09_contact_classes.png": "Wall contacts per bin: bounces, slides, landings; slide duration and length",
    "fig10a_normal_velocity_loss.png": "Fig. 10a: normal impact velocity and its loss rate (Eq. 27) at the end of "
                                       "the first bounce, total and wall only",
    "fig10b_tangential_velocity_loss.png": "Fig. 10b: tangential impact velocity and its loss rate (Eq. 27), total "
                                           "and wall only",
    "fig11a_crater_depth.png": "Fig. 11a: crater depth of single impacts (Eq. 21), independent and cluster-updated",
    "fig11b_erosion_depth.png": "Fig. 11b: erosion depth, independent vs cluster impacts (Eq. 30-33)",
    "fig12_release_time.png": "Fig. 12: release time of layer-I particles",
    "fig13_critical_distance.png": "Fig. 13: critical inter-particle distance L_p (Eq. 26)",
    "fig14_clustered_share.png": "Fig. 14: clustered share of the impacting particles",
    "fig15_decay.png": "Fig. 15: velocity decay coefficient of layer-J particles (Eq. 14-17)",
    "fig16_critical_distance_vs_u.png": "Fig. 16: critical distance at each inlet velocity",
    "fig17_decay_vs_u.png": "Fig. 17: decay coefficient at each inlet velocity",
    "fig18_depth_vs_u.png": "Fig. 18: erosion depth at each inlet velocity",
    "fig20_second_impact.png": "Fig. 20: second-impact velocity, IPE vs SPE",
}


@dataclass(frozen=True)
class MemberInfo:
    member: Member
    dir: Path
    state: str                        # finished | failed | unfinished | not started
    reason: str = ""                  # why skipped
    log: str = ""                     # the log to read when skipped
    run: Mapping[str, Any] = field(default_factory=dict)
    summary: Mapping[str, Any] = field(default_factory=dict)
    wall_times: Mapping[str, float] = field(default_factory=dict)   # step -> s, and 'sweep' (last sweep run)

    @property
    def finished(self) -> bool:
        return self.state == "finished"


# ------------------------------------------------------------------------------------------- reading
def step_wall_times(member_dir: Path) -> dict[str, float]:
    """Wall time of each done step, as its marker records it (rundir.marker_wall_time)."""
    return {step: t for step in STEPS if (t := marker_wall_time(member_dir, step)) is not None}


def member_info(study_dir: Path, member: Member) -> MemberInfo:
    d = study_dir / member.name
    walls = step_wall_times(d)
    status = read_status(d)
    if isinstance(status.get("wall_time_s"), (int, float)):
        walls["sweep"] = float(status["wall_time_s"])
    state = member_state(d)
    run = read_json_dict(d / "run.json")
    summary = read_json_dict(d / "analysis" / "summary.json") if state.state == "finished" else {}
    return MemberInfo(member, d, state.state, state.reason, state.log, run, summary, walls)


# ------------------------------------------------------------------------------------------- erosion-post
def erosion_post_exe() -> str:
    exe = Path(sys.executable).with_name("erosion-post")
    return str(exe) if exe.exists() else "erosion-post"


def run_erosion_post(args: Sequence[str]) -> None:
    proc = subprocess.run([erosion_post_exe(), *args], capture_output=True, text=True, stdin=subprocess.DEVNULL)
    if proc.returncode != 0:
        lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
        raise StudyError(f"erosion-post {args[0]} failed: {lines[-1] if lines else f'exit {proc.returncode}'}")


def write_profiles(run_dirs: Sequence[Path], out: Path) -> list[dict[str, Any]]:
    """Over-repeats profiles per (fluid, velocity) group, like ``erosion-post analyze --profiles``."""
    from erosion_post.errors import InputError
    from erosion_post.profiles import REPEATS_INTERVAL
    from erosion_post.results import group_runs, load_analysed

    try:
        groups = group_runs(load_analysed(d) for d in run_dirs)
        out.mkdir(parents=True, exist_ok=True)
        index = []
        for g in groups:
            for suffix, agg in (("", g.profile()), ("_annulus", g.profile_annulus())):
                agg.to_csv(out / f"repeats_{g.slug}{suffix}.csv", index=False, float_format="%.9g", lineterminator="\n")
            index.append({"fluid": g.fluid, "inlet_velocity": g.velocity, "runs": [str(r.run_dir) for r in g.runs],
                          "files": [f"repeats_{g.slug}.csv", f"repeats_{g.slug}_annulus.csv"]})
    except InputError as exc:
        raise StudyError(f"profiles: {exc}") from None
    (out / "repeats.json").write_text(strict_json_text({"groups": index, "confidence": 0.95,
                                                        "interval": REPEATS_INTERVAL}))
    return index


def read_claims(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


# ------------------------------------------------------------------------------------------- pure parts
def _int(v: float) -> str:
    return str(int(round(v)))


def _within(text: str) -> str:
    return {"True": "yes", "False": "no"}.get(str(text), "n/a")


def group_key(info: MemberInfo) -> tuple[str, float]:
    return info.member.fluid, info.member.velocity


def confusion(members: Sequence[MemberInfo]) -> dict[tuple[str, float], dict[str, float]]:
    """Summed criterion-vs-recorded counts per (fluid, velocity) group over the members with a check."""
    out: dict[tuple[str, float], dict[str, float]] = {}
    for m in members:
        scores = m.summary.get("criterion_vs_recorded")
        key = group_key(m)
        acc = out.setdefault(key, {"tp": 0.0, "fp": 0.0, "fn": 0.0, "tn": 0.0, "runs": 0.0, "checked": 0.0})
        acc["runs"] += 1
        if isinstance(scores, Mapping):
            acc["checked"] += 1
            for k in ("tp", "fp", "fn", "tn"):
                acc[k] += float(scores.get(k) or 0.0)
    return out


def scores(c: Mapping[str, float]) -> dict[str, float | None]:
    tp, fp, fn, tn = c["tp"], c["fp"], c["fn"], c["tn"]

    def ratio(a: float, b: float) -> float | None:
        return a / b if b > 0 else None

    return {"accuracy": ratio(tp + tn, tp + fp + fn + tn), "precision": ratio(tp, tp + fp), "recall": ratio(tp, tp + fn)}


def confusion_section(members: Sequence[MemberInfo]) -> list[str]:
    lines = ["## Interference criterion vs resolved collisions", "",
             "Each leader-follower pair: predicted *clustered* by the criterion (L < L_p, Eq. 26) against whether the "
             "DEM resolved an i-j collision (collisions.csv) after the leader's wall impact. Counts summed over the "
             "repeats (erosion-post summary.json `criterion_vs_recorded`).", ""]
    table = confusion(members)
    checked = {k: v for k, v in table.items() if v["checked"] > 0}
    if not checked:
        return lines + ["Not available: no finished member has pairs checked against recorded collisions.", ""]
    total = {k: sum(v[k] for v in checked.values()) for k in ("tp", "fp", "fn", "tn")}
    lines += ["All groups pooled:", ""]
    lines += md_table(["", "recorded collision", "no recorded collision"],
                      [["predicted clustered (L < L_p)", _int(total["tp"]), _int(total["fp"])],
                       ["predicted independent", _int(total["fn"]), _int(total["tn"])]])
    s = scores(total)
    lines += ["", f"accuracy {fmt(s['accuracy'], 3)}, precision {fmt(s['precision'], 3)}, recall {fmt(s['recall'], 3)}",
              "", "Per group:", ""]
    rows = []
    for (fluid, u), c in sorted(table.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        sc = scores(c) if c["checked"] else {"accuracy": None, "precision": None, "recall": None}
        rows.append([fluid, f"{u:g}", f"{int(c['checked'])}/{int(c['runs'])}", _int(c["tp"]), _int(c["fp"]),
                     _int(c["fn"]), _int(c["tn"]), fmt(sc["accuracy"], 3), fmt(sc["precision"], 3),
                     fmt(sc["recall"], 3)])
    lines += md_table(["fluid", "u (m/s)", "runs checked", "TP", "FP", "FN", "TN", "accuracy", "precision", "recall"],
                      rows)
    return lines + [""]


def _exposures(members: Sequence[MemberInfo]) -> str:
    values = sorted({float(v) for m in members
                     if isinstance(m.summary.get("wall_loss"), Mapping)
                     and isinstance(v := m.summary["wall_loss"].get("exposure_time_s"), (int, float))})
    return " / ".join(f"{v:g}" for v in values) + " s" if values else "unknown"


def assumptions_section(members: Sequence[MemberInfo]) -> list[str]:
    """The analysis's assumptions the paper does not fix (erosion-post summary.json ``assumptions``): the value
    the members used, and what each decides."""
    lines = ["## Assumptions behind the numbers", "",
             "The paper does not fix these; each decides some of the reported numbers (the claims table's `depends "
             "on` column names them per claim). Values as the members' analyses used them "
             "(`analysis/summary.json`, `assumptions`).", ""]
    from erosion_post.assumptions import run_assumptions

    rows: dict[str, list[Any]] = {}
    for m in members:
        # analyses made before summary.json recorded them: the same values from its parameters
        recorded = m.summary.get("assumptions") or (run_assumptions(m.summary) if m.summary else {})
        for key, a in recorded.items():
            if not isinstance(a, Mapping):
                continue
            value = a.get("value")
            text = f"{value:g} {a.get('unit', '')}".strip() if isinstance(value, (int, float)) else str(value)
            row = rows.setdefault(key, [a.get("label", key), set(), a.get("source", ""), a.get("why", "")])
            row[1].add(text)
    if not rows:
        return lines + ["Not available: no finished member has an analysis summary.", ""]
    lines += md_table(["assumption", "value", "source", "what it decides"],
                      [[r[0], ", ".join(sorted(r[1])), r[2], r[3]] for r in rows.values()])
    return lines + [""]


def contacts_section(members: Sequence[MemberInfo]) -> list[str]:
    """Reducing-wall contacts by class per group (erosion-post summary.json ``contacts``)."""
    lines = ["## Wall contacts: bounces, slides, landings", "",
             "Every contact with the reducing wall is classified (erosion-post `contacts.py`): a *bounce* separates "
             "within a few Hertz contact times, a *slide* stays in contact, a *landing* is a re-contact after a short "
             "hop. The loss rates (Eq. 27) and release times use the bounces at the end of their first normal bounce; "
             "erosion and craters use every impact (landings are no impacts of their own). Fig. 9 shows the classes "
             "per bin.", ""]
    groups: dict[tuple[str, float], dict[str, Any]] = {}
    for m in members:
        c = m.summary.get("contacts")
        if not isinstance(c, Mapping):
            continue
        g = groups.setdefault(group_key(m), {"bounce": 0, "slide": 0, "landing": 0, "no_rebound": 0,
                                             "tr": [], "runs": 0})
        g["runs"] += 1
        for k in ("bounce", "slide", "landing"):
            g[k] += int(c.get(k) or 0)
        g["no_rebound"] += int(c.get("leaders_without_rebound") or 0)
        if isinstance(c.get("release_time_range_s"), list):
            g["tr"] += c["release_time_range_s"]
    if not groups:
        return lines + ["Not available: the members' analyses predate the contact classes.", ""]
    rows = []
    for (fluid, u), g in sorted(groups.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        total = g["bounce"] + g["slide"] + g["landing"]
        share = (lambda n: f"{n} ({100 * n / total:.0f} %)") if total else (lambda n: str(n))
        tr = f"{min(g['tr']):.3g} - {max(g['tr']):.3g}" if g["tr"] else "n/a"
        rows.append([fluid, f"{u:g}", g["runs"], share(g["bounce"]), share(g["slide"]), share(g["landing"]),
                     g["no_rebound"], tr])
    lines += md_table(["fluid", "u (m/s)", "runs", "bounces", "slides", "landings", "leaders without rebound",
                       "release time range (s)"], rows)
    return lines + [""]


def depth_difference_section(claims: Sequence[Mapping[str, str]], members: Sequence[MemberInfo]) -> list[str]:
    exposure = _exposures(members)
    lines = ["## Base vs crosslinked fluid: erosion-depth difference", "",
             "Largest per-bin difference of the mean erosion depth (paper model, `depth_paper_um`) base fluid minus "
             "crosslinked fluid over 0-5.5 mm, next to the experiment's maximum measured difference "
             f"(Sec. 3.3, Fig. 8). **The absolute depths assume an exposure time of {exposure}** (and the particle "
             "concentration; see *Assumptions*): they are proportional to it, and the paper does not give the "
             "duration of its test. `matching exposure` is the exposure that would give the experiment's value: "
             "one exposure for all three velocities is what a calibrated model would need. The ratios between "
             "velocities and the shape along the radius do not depend on it.", ""]
    groups = {group_key(m) for m in members}
    both = sorted({u for f, u in groups if f == "base"} & {u for f, u in groups if f == "crosslinked"})
    if not both:
        have = ", ".join(f"{f} u={u:g} m/s" for f, u in sorted(groups)) or "none"
        lines += [f"Not available: needs finished base and crosslinked members at the same inlet velocity "
                  f"(finished groups: {have}). The experiment's values are listed for reference.", ""]
    by_id = {c.get("id", ""): c for c in claims}
    table = []
    for c in sorted((c for c in claims if c.get("id", "").startswith("exp-dmax-")),
                    key=lambda c: finite_number(c.get("inlet_velocity")) or 0.0):
        u = finite_number(c.get("inlet_velocity"))
        n_base = sum(1 for m in members if group_key(m) == ("base", u))
        n_cross = sum(1 for m in members if group_key(m) == ("crosslinked", u))
        ratio = by_id.get(f"exp-dratio-{c.get('inlet_velocity')}", {})
        table.append([fmt(u), c.get("paper") or fmt(c.get("paper_min")), fmt(c.get("ours")),
                      _within(c.get("within", "")), fmt(c.get("matching_exposure_s")),
                      ratio.get("paper", "1 (reference)" if u == 2.5 else ""),
                      fmt(ratio.get("ours")) if ratio else ("1" if u == 2.5 else ""),
                      _within(ratio.get("within", "")) if ratio else "", f"{n_base} / {n_cross}"])
    lines += md_table(["u (m/s)", "experiment (um)", f"ours (um, exposure {exposure})", "within",
                       "matching exposure (s)", "experiment ratio to 2.5 m/s", "our ratio", "ratio within",
                       "runs base / crosslinked"], table)
    shape = [by_id[k] for k in ("exp-trend", "exp-peak-inner") if k in by_id]
    if shape:
        lines += ["", "Shape along the radius (free of the exposure and the concentration): " + "; ".join(
            f"{c.get('quantity', '')}: ours {fmt(c.get('ours'))}, paper {c.get('paper', '')} "
            f"({'within' if c.get('within') == 'True' else 'not within' if c.get('within') == 'False' else 'n/a'})"
            for c in shape) + ". Fig. 8 below shows the difference profiles, absolute and normalised by their maximum."]
    return lines + [""]


def claims_section(claims: Sequence[Mapping[str, str]]) -> list[str]:
    lines = ["## Claims: the paper's stated values against this study", "",
             "Every stated value of the shipped reference table (`erosion-post compare`; inner edge = 0-1 mm, outer "
             "= 4.5-5.5 mm; stated numbers within at +-10 %, '~' numbers at +-25 %, trends by the sign of "
             "Spearman's rho). `n/a`: the study lacks the members the claim needs. `depends on`: the assumptions "
             "the paper does not fix that decide our value (see *Assumptions*); `none` marks a comparison free of "
             "them. An absolute depth is proportional to the exposure time: `matching exposure` is the one that "
             "would give the paper's value.", ""]
    rows = [[c.get("id", ""), c.get("quantity", ""), c.get("inlet_velocity", ""), c.get("paper", ""),
             fmt(c.get("ours")), c.get("unit", ""), _within(c.get("within", "")), c.get("depends_on", ""),
             fmt(c.get("matching_exposure_s")), c.get("basis", "")] for c in claims]
    lines += md_table(["id", "quantity", "u (m/s)", "paper", "ours", "unit", "within", "depends on",
                       "matching exposure (s)", "basis"], rows)
    judged = [c for c in claims if c.get("within") in ("True", "False")]
    free = [c for c in judged if c.get("depends_on") == "none"]
    lines += ["", f"{sum(c['within'] == 'True' for c in judged)} of {len(judged)} judged claims within; "
              f"{len(claims) - len(judged)} not judged (n/a). Of the judged claims free of the assumptions, "
              f"{sum(c['within'] == 'True' for c in free)} of {len(free)} are within."]
    return lines + [""]


#: the figures that show absolute erosion depths (scaled to the assumed exposure time)
DEPTH_FIGURES = ("fig08_depth_difference.png", "fig11b_erosion_depth.png", "fig18_depth_vs_u.png")


def figures_section(figure_files: Sequence[str], exposure: str = "unknown") -> list[str]:
    lines = ["## Figures (equivalents of the paper's Fig. 8, 10-18 and 20)", "",
             "Per-bin mean over the repeats of each fluid x velocity group with its 95 % bootstrap percentile band "
             "over the repeats (it stays within the quantity's range; no band for a group with a single repeat), "
             "against the distance L from the inner edge.", ""]
    for name in figure_files:
        caption = FIGURES.get(name, name)
        lines += [f"### {caption}", ""]
        if name in DEPTH_FIGURES:
            lines += [f"Absolute depths for an assumed exposure time of {exposure} (proportional to it).", ""]
        lines += [f"![{caption}](figures/{name})", ""]
    missing = [n for n in FIGURES if n not in figure_files]
    if missing:
        lines += [f"Not produced: {', '.join(missing)}.", ""]
    return lines


def write_pictures(finished: Sequence[MemberInfo], out: Path, final: Path) -> list[dict[str, Any]]:
    """The three views (contraction render) of the first finished member (lowest seed) of each group, into
    ``out/<member>/`` (moved to ``final/<member>/`` later); one entry per group: its label, member, the picture
    files relative to the report, or why they could not be made."""
    from ..views.pictures import VIEWS, try_render

    first: dict[tuple[str, float], MemberInfo] = {}
    for m in sorted(finished, key=lambda m: (group_key(m), m.member.seed)):
        first.setdefault(group_key(m), m)
    entries = []
    for (fluid, velocity), m in sorted(first.items()):
        summary, reason = try_render(m.dir, out / m.member.name, final_dir=final / m.member.name)
        files = [f"{out.name}/{m.member.name}/{v}.png" for v in VIEWS] if summary else []
        entries.append({"group": f"{fluid}, u = {velocity:g} m/s", "member": m.member.name, "files": files,
                        "reason": reason, "wall_time_s": summary["wall_time_s"] if summary else None})
    return entries


def pictures_section(entries: Sequence[Mapping[str, Any]]) -> list[str]:
    from ..views.pictures import CAPTIONS, VIEWS

    if not entries:
        return []
    lines = ["## Pictures", "",
             "One member per group (its lowest seed), rendered with `contraction render` (ParaView); "
             "`pictures/<member>/views.py` opens the same views in ParaView.", ""]
    for e in entries:
        lines += [f"### {e['group']}: {e['member']}", ""]
        if not e["files"]:
            lines += [f"Not rendered: {e['reason']}", ""]
            continue
        for view, path in zip(VIEWS, e["files"]):
            lines += [f"![{view}: {CAPTIONS[view]}]({path})", "", f"*{view}: {CAPTIONS[view]}*", ""]
    return lines


def _wall(m: MemberInfo, key: str) -> str:
    v = m.wall_times.get(key)
    return f"{v:.0f}" if v is not None else ""


def members_section(infos: Sequence[MemberInfo]) -> list[str]:
    lines = ["## Members, run metadata and wall times", "",
             "Wall times in seconds: each step from its log (`log.<step>`), `sweep` = the member's last run by the "
             "sweep (`sweep.json`; a resumed member counts only its last run).", ""]
    rows = []
    for m in infos:
        counts = m.summary.get("counts", {}) if isinstance(m.summary.get("counts"), Mapping) else {}
        rel = m.run.get("release", {}) if isinstance(m.run.get("release"), Mapping) else {}
        mesh = m.run.get("mesh", {}) if isinstance(m.run.get("mesh"), Mapping) else {}
        rows.append([m.member.name, fmt(m.member.velocity), m.member.fluid, m.member.seed, m.state,
                     fmt(mesh.get("cells"), 6) if mesh.get("cells") is not None else "",
                     m.run.get("np", ""), fmt(rel.get("n_particles")) if rel.get("n_particles") is not None else "",
                     counts.get("impacts_reducing_wall", ""), *(_wall(m, s) for s in (*STEPS, "sweep"))])
    lines += md_table(["member", "u (m/s)", "fluid", "seed", "status", "cells", "np", "particles",
                       "reducing-wall impacts", *STEPS, "sweep"], rows)
    finished = [m for m in infos if m.finished]
    total = sum(m.wall_times.get("sweep", sum(m.wall_times.get(s, 0.0) for s in STEPS)) for m in finished)
    lines += ["", f"Total wall time of the finished members: {total:.0f} s ({total / 3600:.2f} h of member time)."]
    return lines + [""]


def skipped_section(infos: Sequence[MemberInfo]) -> list[str]:
    skipped = [m for m in infos if not m.finished]
    lines = ["## Skipped members", ""]
    if not skipped:
        return lines + ["None: every member of the study finished and is in this report.", ""]
    lines += [f"{len(skipped)} member(s) are not in this report:", ""]
    lines += md_table(["member", "status", "reason", "log to read"],
                      [[m.member.name, m.state, m.reason, m.log] for m in skipped])
    return lines + [""]


def metadata_section(study: Mapping[str, Any], infos: Sequence[MemberInfo], generated: str) -> list[str]:
    p = study.get("parameters", {})
    first = next((m for m in infos if m.finished), None)
    versions = first.run.get("versions", {}) if first is not None else {}
    common = study.get("common", {})
    dem = common.get("dem", {}) if isinstance(common.get("dem"), Mapping) else {}
    rel = common.get("release", {}) if isinstance(common.get("release"), Mapping) else {}
    cpl = first.run.get("coupling", {}) if first is not None and isinstance(first.run.get("coupling"), Mapping) else {}
    rows = [
        ["study", study.get("study", "")], ["case file", study.get("case", "")],
        ["velocities (m/s)", ", ".join(f"{u:g}" for u in p.get("velocities", []))],
        ["fluids", ", ".join(p.get("fluids", []))], ["repeats (seeds)",
                                                     f"{p.get('repeats', '')} (from {p.get('seed0', '')})"],
        ["mesh preset", p.get("preset", "")], ["overrides (--set)", "; ".join(p.get("overrides", [])) or "none"],
        ["MPI ranks per member", p.get("np", "")],
        ["release distance (m)", rel.get("distance", "(case default)")],
        ["DEM end time (s)", dem.get("end_time", "(case default)")],
        ["coupling", ", ".join(f"{k} {v}" for k, v in cpl.items()) if cpl else "(as run.json)"],
        ["rendered / updated", f"{study.get('created', '')} / {study.get('updated', '')}"],
        ["report generated", f"{generated} on {os.uname().nodename}"],
        ["software", ", ".join(f"{k} {v}" for k, v in sorted(versions.items())) or "n/a"],
    ]
    return ["## Study parameters", ""] + md_table(["", ""], rows) + [""]


def convergence_section(convergence: Mapping[str, Any] | None, infos: Sequence[MemberInfo]) -> list[str]:
    """The mesh-convergence result (``contraction convergence``, written to <study>/convergence/) for the
    study's mesh: which level the study's mesh is, the level table and the acceptance checks."""
    first = next((m for m in infos if m.finished), None)
    mesh = first.run.get("mesh", {}) if first is not None and isinstance(first.run.get("mesh"), Mapping) else {}
    lines = ["## Mesh convergence", ""]
    if mesh:
        lines += [f"This study's mesh: preset `{mesh.get('preset', '')}`, {fmt(mesh.get('cells'), 6)} cells, "
                  f"axial cell at the step {fmt(mesh.get('wall_cell'))} d ({fmt(1e3 * mesh.get('wall_cell_m', 0))} "
                  f"mm), radial cell at the inner edge {fmt(mesh.get('edge_cell'))} d.", ""]
    if convergence is None:
        return lines + ["No mesh-convergence study for this study (`contraction convergence CASE --name STUDY` "
                        "writes one to `<study>/convergence/`; `make convergence` does it for the demo).", ""]
    levels = convergence.get("levels", [])
    same = [lv["level"] for lv in levels if mesh and lv.get("mesh") and same_mesh(lv["mesh"], mesh)]
    where = (f"level L{same[0]} of the convergence study" if same else
             "none of the convergence study's levels (judge the study's mesh by the nearest level)")
    lines += [f"Convergence study `{convergence.get('name', '')}` ({convergence.get('seeds', '')} seed(s), "
              f"ratio {convergence.get('ratio', '')}): this study's mesh is {where}. "
              "The levels (first-contact means over the seeds, at the reducing wall):", ""]
    cols = ["level", "wall_cell_d", "cells", "n_touching", "speed", "vn", "vt", "angle_deg", "crater_max_um",
            "depth_peak_um"]
    lines += md_table(cols, [[f"{int(lv['cells']):,}" if c == "cells" and lv.get(c) is not None else fmt(lv.get(c))
                              for c in cols] for lv in levels])
    lines += ["", f"`depth_peak_um` is an absolute erosion depth for the assumed exposure time of "
              f"{_exposures(infos)} (see *Assumptions*); the velocities and crater depths depend on no assumption "
              "but the crater pressure (crater depth).", ""]
    acc = convergence.get("acceptance", {})
    lines += md_table(["check", "relative difference", "tolerance", "within"],
                      [[k, fmt(v.get("difference")), fmt(v.get("tolerance")), "yes" if v.get("within") else "no"]
                       for k, v in acc.items()]) + [""]
    gci = {g["quantity"]: g for g in convergence.get("gci", [])}
    if gci:
        lines += md_table(["quantity", "observed order p", "extrapolated", "GCI_fine21"],
                          [[q, fmt(g.get("order")), fmt(g.get("phi_ext")), fmt(g.get("gci_fine21"))]
                           for q, g in gci.items()]) + [""]
    return lines


def report_markdown(study: Mapping[str, Any], infos: Sequence[MemberInfo], claims: Sequence[Mapping[str, str]],
                    figure_files: Sequence[str], profile_index: Sequence[Mapping[str, Any]], generated: str,
                    convergence: Mapping[str, Any] | None = None,
                    pictures: Sequence[Mapping[str, Any]] = (), comparison: Sequence[str] = ()) -> str:
    finished = [m for m in infos if m.finished]
    groups = ", ".join(f"{g['fluid']} u={g['inlet_velocity']:g} m/s ({len(g['runs'])} repeat(s))" for g in profile_index)
    sections = [metadata_section(study, infos, generated), convergence_section(convergence, finished),
                assumptions_section(finished), contacts_section(finished), list(comparison), claims_section(claims),
                depth_difference_section(claims, finished), confusion_section(finished),
                figures_section(figure_files, _exposures(finished)), pictures_section(pictures),
                members_section(infos), skipped_section(infos)]
    return render("report/report.md", study=study.get("study", ""), n_finished=len(finished), n_members=len(infos),
                  groups=groups, sections=["\n".join(lines) for lines in sections if lines])


def report_html(markdown_text: str, title: str) -> str:
    import markdown

    body = markdown.markdown(markdown_text, extensions=["tables"], output_format="html")
    return render("report/report.html", title=title, body=body)


def members_csv(infos: Sequence[MemberInfo]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["member", "velocity", "fluid", "seed", "status", "reason", "log",
                *(f"wall_{s}_s" for s in (*STEPS, "sweep"))])
    for m in infos:
        w.writerow([m.member.name, m.member.velocity, m.member.fluid, m.member.seed, m.state, m.reason, m.log,
                    *(m.wall_times.get(s, "") for s in (*STEPS, "sweep"))])
    return buf.getvalue()


# ------------------------------------------------------------------------------------------- the command
def comparison_lines(runs_dir: Path, baseline: str, run_dirs: Sequence[Path], figures: Path) -> list[str]:
    """The section comparing this study with a baseline study of the other contact model (wet_comparison.py);
    its figure goes to figures/."""
    from . import wet_comparison as wc

    base_dir = require_study(runs_dir, baseline, "--baseline")
    base_dirs = [m.dir for m in (member_info(base_dir, m) for m in study_members(base_dir)) if m.finished]
    if not base_dirs:
        raise StudyError(f"baseline study {baseline}: no finished member to compare with")
    name = "wet_vs_dry_profiles.png"
    wc.profile_figure(base_dirs, run_dirs, figures / name)
    return wc.comparison_section(wc.group_stats(base_dirs), wc.group_stats(run_dirs), wc.depth_differences(base_dirs),
                                 wc.depth_differences(wc.with_baseline_fluids(run_dirs, base_dirs)), baseline,
                                 wc.wet_settings_of(run_dirs),
                                 wc.wet_settings_of(base_dirs), f"figures/{name}")


def write_report(runs_dir: Path, study: str, baseline: str | None = None) -> Path:
    """Build runs/<study>/report/ from the finished members (with the comparison against a baseline study of the
    other contact model when given); returns the path of report.md."""
    study_dir = require_study(runs_dir, study)
    if baseline is not None:
        require_study(runs_dir, baseline, "--baseline")
    data = read_study(study_dir) or {}
    infos = [member_info(study_dir, m) for m in study_members(study_dir)]
    finished = [m for m in infos if m.finished]
    if not finished:
        states = ", ".join(f"{m.member.name} {m.state}" for m in infos) or "no members"
        raise StudyError(f"study {study}: no finished member to report ({states}); run contraction sweep first")
    run_dirs = [m.dir for m in finished]
    generated = datetime.now(timezone.utc).isoformat(timespec="seconds")
    tmp = Path(tempfile.mkdtemp(prefix=".report.", dir=study_dir))
    try:
        index = write_profiles(run_dirs, tmp / "profiles")
        run_erosion_post(["compare", *map(str, run_dirs), "--out", str(tmp / "claims"), "--quiet"])
        run_erosion_post(["figures", *map(str, run_dirs), "--out", str(tmp / "figures"), "--quiet"])
        claims = read_claims(tmp / "claims" / "claims.csv")
        figure_files = sorted(p.name for p in (tmp / "figures").glob("*.png"))
        conv_file = study_dir / "convergence" / "convergence.json"
        convergence = json.loads(conv_file.read_text()) if conv_file.is_file() else None
        pictures = write_pictures(finished, tmp / "pictures", study_dir / "report" / "pictures")
        comparison = comparison_lines(runs_dir, baseline, run_dirs, tmp / "figures") if baseline else []
        text = report_markdown(data, infos, claims, figure_files, index, generated, convergence, pictures,
                               comparison)
        (tmp / "report.md").write_text(text)
        (tmp / "report.html").write_text(report_html(text, f"Study {study}"))
        (tmp / "members.csv").write_text(members_csv(infos))
        os.chmod(tmp, 0o755)
        final = study_dir / "report"
        old = study_dir / f".report.old.{os.getpid()}"
        if final.exists():
            final.rename(old)
        tmp.rename(final)
        shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final / "report.md"

