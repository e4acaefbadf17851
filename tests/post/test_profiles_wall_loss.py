"""Per-bin statistics, over-repeats aggregation (bootstrap percentile intervals) and the wall-loss scaling."""

import numpy as np
import pandas as pd
import pytest

from erosion_post.errors import InputError
from scipy import stats

from erosion_post.profiles import aggregate_repeats, bin_count, bin_mean, bin_sum, bootstrap_interval
from erosion_post.wall_loss import particle_mass_flow, pipe_flow_rate, thickness_loss, triangle_areas


def test_bin_statistics_skip_nan_and_outside():
    bins = np.array([0, 0, 1, -1, 1, 2])
    values = np.array([1.0, 3.0, np.nan, 100.0, 5.0, np.inf])
    assert bin_count(bins, 3).tolist() == [2, 2, 1]
    assert bin_sum(bins, values, 3).tolist() == [4.0, 5.0, 0.0]
    m = bin_mean(bins, values, 3)
    assert m[0] == 2.0 and m[1] == 5.0 and np.isnan(m[2])


def test_bootstrap_interval_by_hand():
    samples = np.array([[1.0, 7.0, 4.0], [2.0, np.nan, 6.0], [3.0, np.nan, np.nan], [4.0, np.nan, np.nan],
                        [5.0, np.nan, np.nan]])
    n, mean, std, lo, hi = bootstrap_interval(samples)
    # column 0: mean 3, s = sqrt(10 / 4) = 1.581139
    assert n.tolist() == [5, 1, 2] and mean[0] == 3.0 and std[0] == pytest.approx(1.581139, rel=1e-6)
    assert 1.0 < lo[0] < 3.0 < hi[0] < 5.0
    assert mean[1] == 7.0 and np.isnan(std[1]) and np.isnan(lo[1]) and np.isnan(hi[1])  # one repeat: no spread
    # two repeats: the resampled means are 4, 5, 6 (p = 1/4, 1/2, 1/4): the 2.5 / 97.5 % quantiles are 4 and 6
    assert (lo[2], hi[2]) == (4.0, 6.0)
    again = bootstrap_interval(samples)
    assert np.array_equal(again[3], lo, equal_nan=True) and np.array_equal(again[4], hi, equal_nan=True)


def test_bootstrap_interval_stays_in_the_quantity_range():
    # three repeats of an erosion depth near zero: Student t gives 0.0333 -+ 4.303 * 0.0577 / sqrt(3) < 0
    depth = np.array([[0.0], [0.0], [0.1]])
    _, mean, std, lo, hi = bootstrap_interval(depth)
    assert mean[0] - stats.t.ppf(0.975, 2) * std[0] / np.sqrt(3) < 0
    assert lo[0] >= 0.0 and hi[0] <= 0.1 and lo[0] <= mean[0] <= hi[0]
    # shares at their bounds, loss rates at 100 %
    shares = np.array([[1.0, 0.0, 100.0], [1.0, 0.0, 100.0], [0.8, 0.1, 96.0], [1.0, 0.0, 99.0]])
    _, _, _, lo, hi = bootstrap_interval(shares)
    assert lo[0] >= 0.8 and hi[0] <= 1.0 and lo[1] >= 0.0 and hi[2] <= 100.0


def test_bootstrap_interval_near_student_t_for_many_normal_repeats():
    rng = np.random.default_rng(3)
    samples = rng.normal(10.0, 2.0, size=(30, 40))
    _, mean, std, lo, hi = bootstrap_interval(samples)
    half_t = stats.t.ppf(0.975, 29) * std / np.sqrt(30)
    # percentile bootstrap of a mean: about z / t of the Student-t width (0.96 at n = 30), and centred
    assert np.median((hi - lo) / (2 * half_t)) == pytest.approx(0.96, abs=0.05)
    assert np.all(lo < mean) and np.all(mean < hi)


def test_aggregate_repeats():
    a = pd.DataFrame({"L_mm": [0.125, 0.375], "q": [1.0, 2.0]})
    b = pd.DataFrame({"L_mm": [0.125, 0.375], "q": [3.0, 2.0]})
    agg = aggregate_repeats([a, b])
    assert agg["q_mean"].tolist() == [2.0, 2.0]
    assert (agg["q_ci_lo"][0], agg["q_ci_hi"][0]) == (1.0, 3.0)
    assert agg["q_std"][1] == 0.0 and (agg["q_ci_lo"][1], agg["q_ci_hi"][1]) == (2.0, 2.0)
    with pytest.raises(InputError, match="radial bins differ"):
        aggregate_repeats([a, pd.DataFrame({"L_mm": [0.1, 0.3], "q": [1.0, 2.0]})])


def test_thickness_loss_by_hand():
    # Q = 2.5 * pi * 0.05^2 / 4 = 4.908739e-3 m3/s; mdot = 50 * Q = 0.2454369 kg/s
    q = pipe_flow_rate(2.5, 0.05)
    mdot = particle_mass_flow(50.0, q)
    assert mdot == pytest.approx(0.2454369, rel=1e-6)
    # h = 0.2454369 * 3600 * 1e-6 / (1000 * 7750 * 1e-4) = 1.14009e-6 m
    h = thickness_loss(np.array([1e-6, 1e-6]), mdot, 1000, 3600.0, 7750.0, np.array([1e-4, 0.0]))
    assert h[0] == pytest.approx(1.14009e-6, rel=1e-5) and np.isnan(h[1])


def test_triangle_areas():
    pts = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 3.0, 0.0]])
    assert triangle_areas(pts, np.array([[0, 1, 2]]))[0] == 3.0


def test_bin_loss_rate_weighs_impacts_by_speed():
    from erosion_post.profiles import bin_loss_rate
    # bin 0: a normal impact 1 -> 0.4 m/s and a grazing one 1e-4 -> 0.05 m/s (its own ratio: -49,900 %):
    # 1 - (0.4 + 0.05) / (1 + 1e-4) = 55.0045 %; bin 1: one impact 2 -> 0.5 m/s, 75 %; bin 2: empty
    bins = np.array([0, 0, 1])
    kappa = bin_loss_rate(bins, np.array([-1.0, -1e-4, -2.0]), np.array([0.4, 0.05, 0.5]), 3)
    assert kappa[0] == pytest.approx(100 * (1 - 0.45 / 1.0001), rel=1e-12)
    assert kappa[1] == pytest.approx(75.0, rel=1e-12) and np.isnan(kappa[2])
