"""Analytic and published references of particle-wall contacts in a viscous liquid (issue 15's validation, written
before the wet-contact model they are to check).

    brenner_correction(h_over_a)      Brenner (1961, Chem. Eng. Sci. 16, 242): the drag of a sphere moving slowly
                                      towards a plane wall, as a factor on Stokes' 6 pi mu a v
    approach_velocity(F, mu, a, h)    the sphere's quasi-steady approach speed under a constant force
    lubrication_correction(h_over_a)  the gap's lubrication limit a / delta (delta = h - a, the surface gap) and
                                      the far field 1 + 9/8 a / h (Lorentz / Faxen) it must join
    impact_stokes_number(...)         St = rho_p v d / (9 mu) (Joseph et al. 2001; Gondret et al. 2002)
    legendre_restitution(St, e_dry)   e / e_dry = exp(-35 / St), the fit of Legendre et al. (2006, Chem. Eng. Sci.
                                      61, 3543) to immersed normal impacts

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


def legendre_restitution(stokes: float | np.ndarray, e_dry: float) -> np.ndarray:
    """Effective restitution of an immersed normal impact, e = e_dry exp(-35 / St) (Legendre et al. 2006)."""
    st = np.asarray(stokes, dtype=float)
    if np.any(st <= 0):
        raise ValueError("the Stokes number must be positive")
    return e_dry * np.exp(-35.0 / st)
