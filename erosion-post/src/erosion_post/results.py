"""Analysed runs (the outputs of ``analyze``) loaded back, grouped by fluid and inlet velocity,
and aggregated over repeats."""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from erosion_post.errors import InputError
from erosion_post.geometry import RadialBins
from erosion_post.profiles import aggregate_repeats
from erosion_post.run_config import RunConfig, read_run_config


@dataclass(frozen=True)
class AnalysedRun:
    run_dir: Path
    config: RunConfig
    impacts: pd.DataFrame
    profile: pd.DataFrame
    profile_annulus: pd.DataFrame
    summary: dict

    @property
    def group(self) -> tuple[str, float]:
        return self.config.fluid.name, self.config.inlet_velocity


@dataclass(frozen=True)
class RunGroup:
    """Repeats of one case point (same fluid, same inlet velocity)."""

    fluid: str
    velocity: float
    runs: tuple[AnalysedRun, ...]

    @property
    def label(self) -> str:
        return f"{self.fluid} u={self.velocity:g} m/s"

    @property
    def slug(self) -> str:
        return f"{self.fluid}_u{self.velocity:g}"

    def profile(self) -> pd.DataFrame:
        return aggregate_repeats([r.profile for r in self.runs])

    def profile_annulus(self) -> pd.DataFrame:
        return aggregate_repeats([r.profile_annulus for r in self.runs])

    def impacts(self) -> pd.DataFrame:
        return pd.concat([r.impacts.assign(run=str(r.run_dir)) for r in self.runs], ignore_index=True)


def _read_csv(path: Path, rows: int | None = None) -> pd.DataFrame:
    """An output of analyze, whole: a header, every line with its fields, a final newline and, when the summary
    says how many, that many rows (a file cut at a line's end is no shorter table of the same run)."""
    if not path.is_file():
        raise InputError(f"{path}: not found (run 'erosion-post analyze' on this run first)")
    data = path.read_bytes()
    if not data.endswith(b"\n"):
        last = data.count(b"\n") + 1
        raise InputError(f"{path}: line {last}: truncated last line (file does not end with a newline; run "
                         "'erosion-post analyze' again)")
    lines = data.split(b"\n")[:-1]
    width = lines[0].count(b",") if lines else 0
    short = next((i for i, line in enumerate(lines) if line.count(b",") != width and b'"' not in line), None)
    if short is not None:
        raise InputError(f"{path}: line {short + 1}: {lines[short].count(b',') + 1} fields, the header has {width + 1} "
                         "(run 'erosion-post analyze' again)")
    try:
        frame = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read ({exc.__class__.__name__})") from None
    if rows is not None and len(frame) != rows:
        raise InputError(f"{path}: {len(frame)} rows, its summary.json says {rows} (a cut or stale file: run "
                         "'erosion-post analyze' again)")
    return frame


def _expected_rows(summary: dict) -> tuple[int | None, int | None]:
    """The rows of analysis/impacts.csv and profile.csv that summary.json implies (None where it does not say)."""
    counts = summary.get("counts") if isinstance(summary.get("counts"), dict) else {}
    impacts = counts.get("impacts_reducing_wall")
    params = summary.get("parameters") if isinstance(summary.get("parameters"), dict) else {}
    width, length = params.get("bin_width"), params.get("sample_length")
    profile = None
    if isinstance(width, (int, float)) and isinstance(length, (int, float)) and 0 < width <= length:
        profile = RadialBins.uniform(width, length).count
    return (impacts if isinstance(impacts, int) else None), profile


def load_analysed(run_dir: Path | str) -> AnalysedRun:
    run_dir = Path(run_dir)
    out = run_dir / "analysis"
    summary_path = out / "summary.json"
    if not summary_path.is_file():
        raise InputError(f"{summary_path}: not found (run 'erosion-post analyze' on this run first)")
    try:
        summary = json.loads(summary_path.read_text())
    except json.JSONDecodeError as exc:
        raise InputError(f"{summary_path}: line {exc.lineno}: invalid JSON") from None
    if not isinstance(summary, dict):
        raise InputError(f"{summary_path}: not a JSON object (run 'erosion-post analyze' again)")
    n_impacts, n_bins = _expected_rows(summary)
    return AnalysedRun(
        run_dir=run_dir, config=read_run_config(run_dir / "run.json"),
        impacts=_read_csv(out / "impacts.csv", n_impacts), profile=_read_csv(out / "profile.csv", n_bins),
        profile_annulus=_read_csv(out / "profile_annulus.csv"), summary=summary,
    )


def group_runs(runs: Iterable[AnalysedRun]) -> list[RunGroup]:
    """Runs grouped by (fluid, inlet velocity), sorted by fluid then velocity."""
    groups: dict[tuple[str, float], list[AnalysedRun]] = {}
    for run in runs:
        groups.setdefault(run.group, []).append(run)
    return [RunGroup(f, u, tuple(rs)) for (f, u), rs in sorted(groups.items())]
