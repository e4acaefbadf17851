"""The references the wet-contact model (issue 15) will be held to, checked against what they were published
with: Brenner's (1961) table of the wall correction, the near-contact expansion of Cox & Brenner (1967), the far
field of Lorentz, the Legendre et al. (2006) restitution fit at its defining points, and the rigid rough sphere's
impact theory against its thin-gap limit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from contraction.validation.wet_contacts import (
    added_mass_stokes_number,
    approach_velocity,
    brenner_correction,
    film_resistance_integral,
    impact_stokes_number,
    legendre_restitution,
    lubrication_correction,
    rough_sphere_restitution,
)

#: Brenner 1961, Table 1: alpha = arccosh(h/a) -> lambda
BRENNER_TABLE = {0.5: 9.2518, 1.0: 3.0361, 1.5: 1.8375, 2.0: 1.4129, 2.5: 1.2220, 3.0: 1.1253}


@pytest.mark.parametrize("alpha, table", sorted(BRENNER_TABLE.items()))
def test_brenner_series_reproduces_his_table(alpha, table):
    assert brenner_correction(math.cosh(alpha)) == pytest.approx(table, abs=1e-4)


@pytest.mark.parametrize("gap", [1e-1, 1e-2, 1e-3, 1e-4])
def test_near_the_wall_it_joins_the_lubrication_expansion(gap):
    # Cox & Brenner 1967: lambda = a/delta + (1/5) ln(a/delta) + 0.971 + O(delta ln delta)
    lam = brenner_correction(1.0 + gap)
    assert lam == pytest.approx(1 / gap + 0.2 * math.log(1 / gap) + 0.971, rel=3e-3)
    near, _ = lubrication_correction(1.0 + gap)
    assert lam / near == pytest.approx(1.0, abs=0.3 * gap * math.log(1 / gap) + 1.1 * gap)


def test_far_from_the_wall_it_joins_lorentz():
    h = np.array([10.0, 20.0, 50.0])
    _, far = lubrication_correction(h)
    # the next term of the far-field series is (9/8 a/h)^2
    assert np.all(np.abs(brenner_correction(h) / far - 1) <= 1.05 * (9 / (8 * h)) ** 2)
    assert np.all(np.diff(brenner_correction(np.linspace(1.05, 5, 40))) < 0)      # monotone in the gap


def test_approach_velocity_is_stokes_far_away_and_vanishes_at_contact():
    F, mu, a = 1e-6, 0.375, 3.25e-4
    stokes = F / (6 * math.pi * mu * a)
    assert approach_velocity(F, mu, a, 1000 * a) == pytest.approx(stokes, rel=2e-3)
    assert approach_velocity(F, mu, a, 1.0001 * a) < 2e-4 * stokes


def test_stokes_numbers_of_the_paper_case():
    # the figures: 0.65 mm ceramsite, 1850 kg/m3 at 1 m/s: St ~ 0.4 crosslinked (0.375 Pa s), ~5 base
    assert impact_stokes_number(1850.0, 1.0, 0.65e-3, 0.375) == pytest.approx(0.356, rel=1e-2)
    assert impact_stokes_number(1850.0, 1.0, 0.65e-3, 0.026) == pytest.approx(5.14, rel=1e-2)


def test_added_mass_stokes_number():
    # Legendre et al.'s St*: the sphere's inertia with half its volume of liquid; no liquid inertia gives St
    st = impact_stokes_number(1850.0, 1.0, 0.65e-3, 0.026)
    assert added_mass_stokes_number(1850.0, 1020.0, 1.0, 0.65e-3, 0.026) == pytest.approx(st * (1850 + 510) / 1850)
    assert added_mass_stokes_number(1850.0, 0.0, 1.0, 0.65e-3, 0.026) == pytest.approx(st)
    assert added_mass_stokes_number(1850.0, 1020.0, 1.0, 0.65e-3, 0.026, 1.0) == pytest.approx(st * 2870 / 1850)


def test_legendre_fit():
    assert legendre_restitution(35.0, 0.9) == pytest.approx(0.9 / math.e)
    assert legendre_restitution(1e6, 0.9) == pytest.approx(0.9, rel=1e-4)
    assert legendre_restitution(5.0, 0.9) < 0.9e-3                       # no rebound below St ~ 10
    with pytest.raises(ValueError):
        legendre_restitution(0.0, 0.9)
    with pytest.raises(ValueError):
        brenner_correction(1.0)


@pytest.mark.parametrize("r", [1e-3, 1e-2])
def test_film_resistance_joins_the_thin_gap_limit(r):
    """Over a thin gap g (g, r << a) Cox & Brenner's expansion lambda = 1/x + (1/5) ln(1/x) + 0.971 (x the film
    thickness over a) integrates in closed form: [ln x + (1/5) x (1 - ln x) + 0.971 x] from x = r to g + r."""
    g = 5 * r
    def antiderivative(x):
        return math.log(x) + 0.2 * x * (1 - math.log(x)) + 0.971 * x
    expected = antiderivative(g + r) - antiderivative(r)
    assert film_resistance_integral(r, g) == pytest.approx(expected, rel=0.3 * g * math.log(1 / r) + 1e-3)
    # lambda > 1 everywhere (Stokes' drag at least), and the film grows as ln(1/r) when the roughness shrinks
    assert film_resistance_integral(r, 2.0) > film_resistance_integral(r, 1.0) + 1.0
    assert film_resistance_integral(r / 10, 2.0) - film_resistance_integral(r, 2.0) == pytest.approx(
        math.log(10), rel=0.05)


def test_rough_sphere_restitution_threshold_and_limit():
    # the defaults' Lambda (3 um on a 0.325 mm radius, measured at 2 radii), from the same quadrature done
    # by the trapezoid rule on a graded grid
    r = 3e-6 / 3.25e-4
    x = np.concatenate([[0.0], np.geomspace(1e-5, 0.1, 500), np.linspace(0.1, 2.0, 200)[1:]])
    lam = brenner_correction(1 + x + r)
    trapezoid = float(np.sum(np.diff(x) * 0.5 * (lam[1:] + lam[:-1])))
    assert film_resistance_integral(r, 2.0) == pytest.approx(trapezoid, rel=1e-3)
    assert film_resistance_integral(r, 2.0) == pytest.approx(7.727, abs=2e-3)
    lam = film_resistance_integral(0.01, 2.0)
    for e_dry in (0.36, 0.97):
        st_c = (1 + e_dry) * lam / e_dry
        assert rough_sphere_restitution(st_c * 0.999, e_dry, roughness_over_a=0.01, measured_at=2.0) == 0.0
        assert rough_sphere_restitution(st_c * 1.01, e_dry, roughness_over_a=0.01, measured_at=2.0) > 0.0
        assert rough_sphere_restitution(1e7, e_dry, roughness_over_a=0.01, measured_at=2.0) == pytest.approx(
            e_dry, abs=1e-5)
    with pytest.raises(ValueError):
        film_resistance_integral(0.0, 2.0)
