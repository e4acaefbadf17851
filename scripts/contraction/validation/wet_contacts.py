"""Analytic and published references of particle-wall contacts in a viscous liquid (issue 15's validation, written
before the wet-contact model they are to check).

    brenner_correction(h_over_a)      Brenner (1961, Chem. Eng. Sci. 16, 242): the drag of a sphere moving slowly
                                      towards a plane wall, as a factor on Stokes' 6 pi mu a v
    approach_velocity(F, mu, a, h)    the sphere's quasi-steady approach speed under a constant force
    lubrication_correction(h_over_a)  the gap's lubrication limit a / delta (delta = h - a, the surface gap) and
                                      the far field 1 + 9/8 a / h (Lorentz / Faxen) it must join
    impact_stokes_number(...)         St = rho_p v d / (9 mu) (Joseph et al. 2001; Gondret et al. 2002)
    added_mass_stokes_number(...)     St* = (rho_p + C_M rho_f) v d / (9 mu), the particle's inertia with the
                                      liquid's added mass (C_M = 1/2), the variable of Legendre et al.'s fit
    legendre_restitution(St*, e_dry)  e / e_dry = exp(-35 / St*), the fit of Legendre et al. (2006, Chem. Eng. Sci.
                                      61, 3543) to immersed normal impacts of spheres and drops
    rough_sphere_restitution(...)     the creeping-flow theory of a rigid rough sphere's immersed impact
                                      (Davis, Serayssol & Hinch 1986, their rigid limit; Barnocky & Davis 1988):
                                      e = e_dry - (1 + e_dry) Lambda / St, with Brenner's exact resistance

h is the distance from the sphere's centre to the wall, a its radius.
"""

from __future__ import annotations

import math

import numpy as np


def brenner_correction(h_over_a: float | np.ndarray, terms: int | None = None) -> np.ndarray:
    """lambda(h/a) >= 1: the drag on a sphere approaching a plane wall (no slip, creeping flow) over 6 pi mu a v
    (Brenner 1961, Eq. 2.19), alpha = arccosh(h/a):

        lambda = 4/3 sinh(alpha) sum_{n>=1} n (n+1) / ((2n-1)(2n+3)) *
                 [ (2 sinh((2n+1) alpha) + (2n+1) sinh(2 alpha)) / (4 sinh^2((n+1/2) alpha) - (2n+1)^2 sinh^2(alpha)) - 1 ]

    summed until the terms fall below 1e-12 of the sum (terms ~ 1/(alpha) grow as the gap closes)."""
    ratio = np.asarray(h_over_a, dtype=float)
    if np.any(ratio <= 1.0):
        raise ValueError(f"h/a = {ratio.min():g}: the sphere must be off the wall (h/a > 1)")
    out = np.empty_like(ratio, dtype=float)
    for idx, r in np.ndenumerate(ratio):
        alpha = math.acosh(float(r))
        total, n = 0.0, 1
        limit = terms or max(50, int(40.0 / alpha))
        while n <= limit:
            k = 2 * n + 1
            denom = 4.0 * math.sinh(k * alpha / 2.0) ** 2 - k * k * math.sinh(alpha) ** 2
            term = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * (
                (2.0 * math.sinh(k * alpha) + k * math.sinh(2.0 * alpha)) / denom - 1.0)
            total += term
            if terms is None and abs(term) < 1e-12 * abs(total):
                break
            n += 1
        out[idx] = 4.0 / 3.0 * math.sinh(alpha) * total
    return out if out.ndim else out[()]


def lubrication_correction(h_over_a: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(near, far) limits of Brenner's factor: a / delta for a thin gap delta = h - a, and 1 + 9/8 a / h far from
    the wall."""
    r = np.asarray(h_over_a, dtype=float)
    return 1.0 / (r - 1.0), 1.0 + 9.0 / (8.0 * r)


def approach_velocity(force: float, mu: float, a: float, h: float | np.ndarray) -> np.ndarray:
    """Quasi-steady speed of a sphere pushed towards a wall by a constant force (inertia neglected):
    v = F / (6 pi mu a lambda(h/a))."""
    return force / (6.0 * math.pi * mu * a * brenner_correction(np.asarray(h, dtype=float) / a))


def impact_stokes_number(rho_p: float, v: float | np.ndarray, d: float, mu: float) -> np.ndarray:
    """St = rho_p v d / (9 mu): the particle's inertia against the liquid's viscous resistance at impact."""
    return rho_p * np.asarray(v, dtype=float) * d / (9.0 * mu)


#: the added-mass coefficient of a sphere in an unbounded liquid
ADDED_MASS_COEFFICIENT = 0.5


def added_mass_stokes_number(rho_p: float, rho_f: float, v: float | np.ndarray, d: float, mu: float,
                             added_mass_coefficient: float = ADDED_MASS_COEFFICIENT) -> np.ndarray:
    """St* = (rho_p + C_M rho_f) v d / (9 mu): the impact Stokes number with the inertia of the liquid the sphere
    carries along (Legendre et al. 2006, the variable that collapses solid spheres and drops, C_M = 1/2). For the
    paper's ceramsite in its 1020 kg/m3 liquids St* = 1.28 St."""
    return impact_stokes_number(rho_p + added_mass_coefficient * rho_f, v, d, mu)


def legendre_restitution(stokes_star: float | np.ndarray, e_dry: float) -> np.ndarray:
    """Effective restitution of an immersed normal impact, e = e_dry exp(-35 / St*) (Legendre et al. 2006), St*
    the Stokes number with the added mass (added_mass_stokes_number), not St."""
    st = np.asarray(stokes_star, dtype=float)
    if np.any(st <= 0):
        raise ValueError("the Stokes number must be positive")
    return e_dry * np.exp(-35.0 / st)


def film_resistance_integral(roughness_over_a: float, measured_at: float) -> float:
    """Lambda = integral of lambda((x + r)/a + 1) over the contact gap x/a from 0 to measured_at: the momentum
    (in units of 6 pi mu a^2) a rigid sphere of roughness r loses to the liquid at rest between the gap
    measured_at radii and the asperities' contact, where the gap between the mean surfaces is r. Brenner's
    lambda is the whole resistance: Stokes' drag plus the wall's."""
    from scipy.integrate import quad

    r = float(roughness_over_a)
    if not 0 < r < 1 or measured_at <= 0:
        raise ValueError(f"roughness/a = {r:g} must be in (0, 1) and measured_at = {measured_at:g} > 0")
    marks = [x for x in (10 * r, 0.1, 1.0) if x < measured_at]
    value, _ = quad(lambda x: float(brenner_correction(1.0 + x + r)), 0.0, measured_at, points=marks or None,
                    limit=400)
    return float(value)


def rough_sphere_restitution(stokes: float | np.ndarray, e_dry: float, *, roughness_over_a: float,
                             measured_at: float) -> np.ndarray:
    """Effective restitution of a rigid rough sphere's normal impact on a wall through a liquid at rest, in
    creeping flow, the speeds taken at the gap measured_at radii in and out, St that of the speed in.

    The resistance is linear in the speed, so m dv = -6 pi mu a lambda dx: the sphere loses the same speed
    v Lambda / St on the way in and on the way out (Lambda = film_resistance_integral; 1/St = 9 mu / (2 rho_p a
    v)); at contact the dry restitution acts. So e = e_dry - (1 + e_dry) Lambda / St, and no rebound below
    St_c = (1 + e_dry) Lambda / e_dry (Davis, Serayssol & Hinch 1986, J. Fluid Mech. 163, their rigid limit with
    the roughness cut-off; Barnocky & Davis 1988). St is that of the inertia the sphere moves with: St
    for a DEM particle without the liquid's added mass (coupling.added_mass = 0, the default); St*
    (added_mass_stokes_number) for one that carries it, C_M = 1/2, the picture of Legendre et al., in which the
    contact itself is instantaneous."""
    st = np.asarray(stokes, dtype=float)
    if np.any(st <= 0):
        raise ValueError("the Stokes number must be positive")
    lam = film_resistance_integral(roughness_over_a, measured_at)
    return np.maximum(0.0, e_dry - (1.0 + e_dry) * lam / st)
