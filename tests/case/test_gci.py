"""The grid convergence index against the worked example of Celik et al. (2008), Table 1 (phi = 6.063, 5.972,
5.863 on r21 = 1.5, r32 = 1.333: p = 1.53, phi_ext = 6.1685, e_a = 1.5 %, e_ext = 1.7 %, GCI_fine = 2.2 %)."""

from __future__ import annotations

import math

import pytest

from contraction.studies.gci import grid_convergence


def test_celik_table_1():
    g = grid_convergence(6.063, 5.972, 5.863, 1.0, 1.5, 1.5 * 1.333)
    assert g.behaviour == "monotone"
    assert g.order == pytest.approx(1.53, abs=0.01)
    assert g.phi_ext == pytest.approx(6.1685, abs=1e-3)
    assert g.e_a21 == pytest.approx(0.015, abs=5e-4)
    assert g.e_ext21 == pytest.approx(0.017, abs=5e-4)
    assert g.gci_fine21 == pytest.approx(0.022, abs=5e-4)


def test_second_order_data_give_order_two():
    h = (1.0, 1.5, 2.25)
    phi = [3.0 + 0.1 * x**2 for x in h]
    g = grid_convergence(*phi, *h)
    assert g.order == pytest.approx(2.0, rel=1e-9)
    assert g.phi_ext == pytest.approx(3.0, rel=1e-9)


def test_oscillatory_equal_and_bad_input():
    assert grid_convergence(1.0, 1.1, 0.95, 1, 2, 4).behaviour == "oscillatory"
    g = grid_convergence(2.0, 2.0, 2.1, 1, 2, 4)
    assert g.behaviour == "converged" and g.gci_fine21 == 0
    assert math.isnan(grid_convergence(1.0, 2.0, 2.0, 1, 2, 4).order)
    with pytest.raises(ValueError, match="cell sizes must grow"):
        grid_convergence(1, 2, 3, 2, 1, 4)
