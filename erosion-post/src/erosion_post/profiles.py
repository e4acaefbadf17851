"""Radial profiles: per-bin statistics of one run and mean / standard deviation / bootstrap percentile
confidence interval per bin over repeated runs."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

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


#: bootstrap resamples of the repeats per interval, and the seed that makes a report reproducible
BOOTSTRAP_RESAMPLES = 4000
BOOTSTRAP_SEED = 20181858
#: how the q_ci_lo / q_ci_hi columns are made (written into repeats.json)
REPEATS_INTERVAL = (f"bootstrap percentile interval of the mean over the repeats, {BOOTSTRAP_RESAMPLES} resamples, "
                    f"seed {BOOTSTRAP_SEED}")


def bootstrap_interval(samples: np.ndarray, confidence: float = 0.95, *, resamples: int = BOOTSTRAP_RESAMPLES,
                       seed: int = BOOTSTRAP_SEED) -> tuple[np.ndarray, ...]:
    """Per column of ``samples`` (repeats x bins, NaN = missing): n, mean, sample std (ddof 1) and the
    bootstrap percentile interval (lo, hi) of the mean over the repeats (Efron & Tibshirani 1993, ch. 13).

    The repeats of a column are drawn with replacement ``resamples`` times; the interval is the
    (1 -+ c)/2 quantiles of the resampled means. Every resampled mean lies between the smallest and the
    largest repeat, so the interval never leaves the range the quantity itself has (a depth stays >= 0, a
    share within [0, 1], a loss rate <= 100 %), unlike a Student-t interval mean -+ t s / sqrt(n). With few
    repeats it is narrower than the Student-t interval (for n = 3 it covers less than the nominal 95 %):
    read it as the spread of the repeats' mean, not as a guarantee. NaN when n < 2."""
    if not 0 < confidence < 1:
        raise InputError(f"parameter confidence={confidence!r} is out of range; allowed: (0, 1)")
    samples = np.asarray(samples, dtype=float)
    if samples.ndim == 1:
        samples = samples[:, None]
    finite = np.isfinite(samples)
    n = finite.sum(axis=0)
    filled = np.where(finite, samples, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(n > 0, filled.sum(axis=0) / np.maximum(n, 1), np.nan)
        dev = np.where(finite, samples - mean, 0.0)
        std = np.where(n > 1, np.sqrt((dev**2).sum(axis=0) / np.maximum(n - 1, 1)), np.nan)
    lo, hi = np.full(n.shape, np.nan), np.full(n.shape, np.nan)
    rng = np.random.default_rng(seed)
    q = [0.5 - confidence / 2.0, 0.5 + confidence / 2.0]
    for k in np.unique(n[n > 1]):
        cols = np.flatnonzero(n == k)
        # the finite repeats of each column, in repeat order (a column with missing repeats is compacted)
        values = np.stack([samples[finite[:, c], c] for c in cols])              # columns x k
        draws = rng.integers(0, k, size=(resamples, k))
        means = values[:, draws].mean(axis=2)                                   # columns x resamples
        lo[cols], hi[cols] = np.quantile(means, q, axis=1)
    # a mean of finite repeats can leave [min, max] by rounding only: clip to it
    smallest = np.where(finite, samples, np.inf).min(axis=0, initial=np.inf)
    largest = np.where(finite, samples, -np.inf).max(axis=0, initial=-np.inf)
    lo, hi = np.maximum(lo, smallest), np.minimum(hi, largest)
    return n, mean, std, lo, hi


def aggregate_repeats(
    profiles: Sequence[pd.DataFrame], *, key: str = "L_mm", confidence: float = 0.95
) -> pd.DataFrame:
    """Over-repeats profile: for every numeric quantity q of the per-run profiles, columns
    q_n, q_mean, q_std, q_ci_lo, q_ci_hi per bin (the interval: :func:`bootstrap_interval`). All runs must
    share the same bins."""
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
        n, mean, std, lo, hi = bootstrap_interval(samples, confidence)
        columns[f"{q}_n"] = n
        columns[f"{q}_mean"] = mean
        columns[f"{q}_std"] = std
        columns[f"{q}_ci_lo"] = lo
        columns[f"{q}_ci_hi"] = hi
    return pd.DataFrame(columns)
