"""Radial profiles: per-bin statistics of one run and mean / standard deviation / Student-t
confidence interval per bin over repeated runs."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from scipy import stats

from erosion_post.errors import InputError
from erosion_post.impact import loss_rate


def _select(bins: np.ndarray, values: np.ndarray | None, mask: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    keep = bins >= 0
    if mask is not None:
        keep &= np.asarray(mask, dtype=bool)
    if values is None:
        return bins[keep], np.ones(int(keep.sum()))
    values = np.asarray(values, dtype=float)
    keep &= np.isfinite(values)
    return bins[keep], values[keep]


def bin_count(bins: np.ndarray, n_bins: int, mask: np.ndarray | None = None) -> np.ndarray:
    """Number of rows per bin (bins < 0 ignored)."""
    b, _ = _select(bins, None, mask)
    return np.bincount(b, minlength=n_bins)[:n_bins]


def bin_sum(bins: np.ndarray, values: np.ndarray, n_bins: int, mask: np.ndarray | None = None) -> np.ndarray:
    """Sum of the finite values per bin."""
    b, v = _select(bins, values, mask)
    return np.bincount(b, weights=v, minlength=n_bins)[:n_bins]


def bin_mean(bins: np.ndarray, values: np.ndarray, n_bins: int, mask: np.ndarray | None = None) -> np.ndarray:
    """Mean of the finite values per bin, NaN for a bin without any."""
    b, v = _select(bins, values, mask)
    total = np.bincount(b, weights=v, minlength=n_bins)[:n_bins]
    count = np.bincount(b, minlength=n_bins)[:n_bins]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def bin_loss_rate(bins: np.ndarray, speed_in: np.ndarray, speed_out: np.ndarray, n_bins: int) -> np.ndarray:
    """Per-bin velocity loss rate, Eq. 27 of the bin's mean speeds: (1 - mean|v'| / mean|v|) x 100 %.

    A mean of the impacts' own ratios is swamped by grazing impacts (v_n -> 0 gives -1000s of %); here an
    impact weighs with its speed. NaN for an empty bin."""
    return loss_rate(bin_mean(bins, np.abs(np.asarray(speed_in, dtype=float)), n_bins),
                     bin_mean(bins, np.abs(np.asarray(speed_out, dtype=float)), n_bins))


def student_interval(samples: np.ndarray, confidence: float = 0.95) -> tuple[np.ndarray, ...]:
    """Per column of ``samples`` (repeats x bins, NaN = missing): n, mean, sample std (ddof 1) and the
    half-width t_{(1+c)/2, n-1} s / sqrt(n) of the confidence interval (NaN when n < 2)."""
    if not 0 < confidence < 1:
        raise InputError(f"parameter confidence={confidence!r} is out of range; allowed: (0, 1)")
    samples = np.asarray(samples, dtype=float)
    finite = np.isfinite(samples)
    n = finite.sum(axis=0)
    filled = np.where(finite, samples, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(n > 0, filled.sum(axis=0) / np.maximum(n, 1), np.nan)
        dev = np.where(finite, samples - mean, 0.0)
        std = np.where(n > 1, np.sqrt((dev**2).sum(axis=0) / np.maximum(n - 1, 1)), np.nan)
        t = stats.t.ppf(0.5 + confidence / 2.0, np.maximum(n - 1, 1))
        half = np.where(n > 1, t * std / np.sqrt(np.maximum(n, 1)), np.nan)
    return n, mean, std, half


def aggregate_repeats(
    profiles: Sequence[pd.DataFrame], *, key: str = "L_mm", confidence: float = 0.95
) -> pd.DataFrame:
    """Over-repeats profile: for every numeric quantity q of the per-run profiles, columns
    q_n, q_mean, q_std, q_ci_lo, q_ci_hi per bin. All runs must share the same bins."""
    if not profiles:
        raise InputError("no profiles to aggregate")
    ref = profiles[0][key].to_numpy()
    for k, prof in enumerate(profiles[1:], start=1):
        if len(prof) != len(ref) or not np.allclose(prof[key].to_numpy(), ref):
            raise InputError(f"profile {k}: radial bins differ from the first run's; use the same --bin-width")
    quantities = [c for c in profiles[0].columns if c != key and pd.api.types.is_numeric_dtype(profiles[0][c])]
    columns: dict[str, np.ndarray] = {key: ref}
    for q in quantities:
        samples = np.vstack([p[q].to_numpy(dtype=float) if q in p else np.full(len(ref), np.nan) for p in profiles])
        n, mean, std, half = student_interval(samples, confidence)
        columns[f"{q}_n"] = n
        columns[f"{q}_mean"] = mean
        columns[f"{q}_std"] = std
        columns[f"{q}_ci_lo"] = mean - half
        columns[f"{q}_ci_hi"] = mean + half
    return pd.DataFrame(columns)
