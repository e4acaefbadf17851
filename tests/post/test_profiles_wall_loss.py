"""Per-bin statistics, over-repeats aggregation (Student t) and the wall-loss scaling."""

import numpy as np
import pandas as pd
import pytest

from erosion_post.errors import InputError
from erosion_post.profiles import aggregate_repeats, bin_count, bin_mean, bin_sum, student_interval
from erosion_post.wall_loss import particle_mass_flow, pipe_flow_rate, thickness_loss, triangle_areas


def test_bin_statistics_skip_nan_and_outside():
    bins = np.array([0, 0, 1, -1, 1, 2])
    values = np.array([1.0, 3.0, np.nan, 100.0, 5.0, np.inf])
    assert bin_count(bins, 3).tolist() == [2, 2, 1]
    assert bin_sum(bins, values, 3).tolist() == [4.0, 5.0, 0.0]
    m = bin_mean(bins, values, 3)
    assert m[0] == 2.0 and m[1] == 5.0 and np.isnan(m[2])


def test_student_interval_by_hand():
    samples = np.array([[1.0, 7.0], [2.0, np.nan], [3.0, np.nan], [4.0, np.nan], [5.0, np.nan]])
    n, mean, std, half = student_interval(samples)
    # column 0: mean 3, s = sqrt(10 / 4) = 1.581139, t(0.975, 4) = 2.776445, half = 2.776445 * 1.581139 / sqrt(5) = 1.963243
    assert n.tolist() == [5, 1] and mean[0] == 3.0
    assert std[0] == pytest.approx(1.581139, rel=1e-6) and half[0] == pytest.approx(1.963243, rel=1e-6)
    assert mean[1] == 7.0 and np.isnan(std[1]) and np.isnan(half[1])  # one repeat: no spread


def test_aggregate_repeats():
    a = pd.DataFrame({"L_mm": [0.125, 0.375], "q": [1.0, 2.0]})
    b = pd.DataFrame({"L_mm": [0.125, 0.375], "q": [3.0, 2.0]})
    agg = aggregate_repeats([a, b])
    # bin 0: mean 2, s = sqrt(2) = 1.414214, t(0.975, 1) = 12.706205, half = 12.706205 * 1.414214 / sqrt(2) = 12.706205
    assert agg["q_mean"].tolist() == [2.0, 2.0]
    assert agg["q_ci_hi"][0] == pytest.approx(2.0 + 12.706205, rel=1e-6)
    assert agg["q_std"][1] == 0.0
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
