"""The E/CRC erosion equation (Erosion/Corrosion Research Center, University of Tulsa).

Source: Y. Zhang, E.P. Reuterfors, B.S. McLaury, S.A. Shirazi, E.F. Rybicki, "Comparison of
computed and measured particle velocities and erosion in water and air flows", Wear 263 (2007)
330-338, Eq. (1)-(2):
    ER = C (BH)^-0.59 F_s V^n F(theta)   [kg of wall per kg of particles],
    F(theta) = 5.40 theta - 10.11 theta^2 + 10.93 theta^3 - 6.33 theta^4 + 1.42 theta^5,
with C = 2.17e-7, n = 2.41, BH the Brinell hardness of the wall, V the impact speed (m/s), theta
the impact angle against the wall (rad) and F_s the particle sharpness factor: 1 sharp, 0.53
semi-rounded, 0.2 fully rounded particles (default 0.2: round ceramsite).

Registered as ``ecrc``; it was called ``ahlert`` before (the piecewise Ahlert 1994 / McLaury 1996
angle function is the form of the ``paper`` model, not of this one).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from erosion_post.erosion.base import ErosionContext

_POLY = (5.40, -10.11, 10.93, -6.33, 1.42)  # coefficients of theta^1 .. theta^5 in F(theta)


@dataclass(frozen=True)
class EcrcModel:
    """E/CRC (Zhang et al. 2007): ER = C BH^-0.59 F_s V^n F(theta), kg/kg."""

    brinell: float
    name: str = "ecrc"
    C: float = 2.17e-7
    n: float = 2.41
    Fs: float = 0.2

    def angle_function(self, alpha: np.ndarray) -> np.ndarray:
        """F(theta) = 5.40 theta - 10.11 theta^2 + 10.93 theta^3 - 6.33 theta^4 + 1.42 theta^5, theta in rad."""
        a = np.asarray(alpha, dtype=float)
        return sum(c * a ** (k + 1) for k, c in enumerate(_POLY))

    def mass_loss(self, speed: np.ndarray, alpha: np.ndarray) -> np.ndarray:
        """C BH^-0.59 F_s |V|^n F(theta): kg of wall removed per kg of impacting particles."""
        v = np.abs(np.asarray(speed, dtype=float))
        return self.C * self.brinell**-0.59 * self.Fs * v**self.n * self.angle_function(alpha)


def build(context: ErosionContext) -> EcrcModel:
    fs = 0.2 if context.sharpness is None else context.sharpness
    return EcrcModel(brinell=context.wall.brinell, Fs=fs)
