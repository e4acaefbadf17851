"""Reference data shipped with the package and the user's measured-profile CSV.

* ``data/reference_values.csv``: the values the paper states in its text (source section and
  figure, inlet velocity, fluid, value_min/value_max, unit, kind, rel_tol). kind: value (a stated
  number, within when inside value x (1 +- rel_tol)), approx (a "~" number, same rule with a wider
  rel_tol), range (within value_min..value_max), greater (ours > value_min), trend (a Spearman rho
  whose sign must be the sign of value_min + value_max), input (a parameter of the analysis).
* ``data/figure_axes.csv``: axis ranges printed on the paper's figures (a sanity envelope).
* Measured profile: CSV with header ``L_mm,depth_um`` (distance from the inner edge in mm, erosion
  depth in micrometres), one row per measured point; extra columns are ignored.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
import pandas as pd

from erosion_post.errors import InputError
from erosion_post.readers import MEASURED_PROFILE, read_table

KINDS = ("value", "approx", "range", "greater", "trend", "input")


def _data(name: str) -> pd.DataFrame:
    with resources.files("erosion_post").joinpath("data", name).open("r", encoding="utf-8") as fh:
        return pd.read_csv(fh, dtype={"inlet_velocity": str, "fluid": str})


def reference_values() -> pd.DataFrame:
    return _data("reference_values.csv")


def figure_axes() -> pd.DataFrame:
    return _data("figure_axes.csv")


def read_measured_profile(path: Path | str) -> pd.DataFrame:
    """The user's measured profile (L_mm, depth_um), sorted by L_mm; at least two points, L_mm >= 0."""
    frame = read_table(path, MEASURED_PROFILE, require_final_newline=False)
    if len(frame) < 2:
        raise InputError(f"{path}: a measured profile needs at least two rows, found {len(frame)}")
    bad = np.flatnonzero(frame["L_mm"].to_numpy() < 0)
    if bad.size:
        raise InputError(f"{path}: line {bad[0] + 2}, column 'L_mm': negative distance {frame['L_mm'].iloc[bad[0]]}")
    # the units: L in mm across a sample of a few mm, the depth in um. A profile in metres (L <= 0.05, depths of
    # 1e-5) would compare with nothing: refused with the units it needs
    L, depth = frame["L_mm"].to_numpy(), frame["depth_um"].to_numpy()
    if L.max() <= MEASURED_L_MIN_SPAN_MM:
        raise InputError(f"{path}: column 'L_mm' spans only 0 to {L.max():g}: the distance from the inner edge in "
                         f"mm is needed (a sample spans millimetres; allowed: a largest L_mm above "
                         f"{MEASURED_L_MIN_SPAN_MM:g}); a profile in metres? multiply by 1000")
    deepest = float(np.abs(depth).max())
    if 0 < deepest < MEASURED_DEPTH_MIN_UM or deepest > MEASURED_DEPTH_MAX_UM:
        raise InputError(f"{path}: column 'depth_um' reaches {deepest:g}: the erosion depth in um is "
                         f"needed (allowed: a largest depth from {MEASURED_DEPTH_MIN_UM:g} to "
                         f"{MEASURED_DEPTH_MAX_UM:g} um); a profile in metres or mm?")
    return frame.sort_values("L_mm", kind="stable").reset_index(drop=True)


#: the units check of a measured profile: its largest L above this (mm: a profile in metres stays below 0.05)
MEASURED_L_MIN_SPAN_MM = 0.05
#: ... and its largest depth within these (um: the paper's samples lose 1 - 30 um; 1e-3 um is below any
#: measurement, 1e5 um = 10 cm through any wall)
MEASURED_DEPTH_MIN_UM = 1e-3
MEASURED_DEPTH_MAX_UM = 1e5


def within(kind: str, ours: float | None, lo: float, hi: float, rel_tol: float) -> bool | None:
    """Whether ``ours`` satisfies a reference row; None when there is no value to judge."""
    if ours is None or not np.isfinite(ours):
        return None
    if kind in ("value", "approx"):
        return bool(lo * (1 - rel_tol) <= ours <= hi * (1 + rel_tol)) if lo >= 0 else bool(
            lo * (1 + rel_tol) <= ours <= hi * (1 - rel_tol))
    if kind == "trend":
        return bool(np.sign(ours) == np.sign(lo + hi) and ours != 0)
    if kind == "range":
        return bool(lo <= ours <= hi)
    if kind == "greater":
        return bool(ours > lo)
    if kind == "input":
        return bool(np.isclose(ours, lo, rtol=1e-9))
    raise InputError(f"reference kind {kind!r} unknown; allowed: {', '.join(KINDS)}")
