"""The coupling library's drag laws, written again in Python as the analytic reference of the validation cases.

Each law is f(Re_p, alpha) = Cd Re_p / 24 (finite at zero slip); the implicit drag coefficient of one particle is
K = 3 pi mu d f, so that F = K (u - v). Same definitions as coupling/src/cfdemCloud/subModels/drag/.
"""

from __future__ import annotations

import math

from ..config.caseconfig import DRAG_MODELS

#: the laws written here: every drag model a case file may choose (caseconfig.DRAG_MODELS)
DRAG_LAWS = DRAG_MODELS


def drag_coefficient_K(law: str, d: float, slip: float, rho: float, mu: float, alpha: float = 1.0) -> float:
    """Implicit drag coefficient K [kg/s] of one sphere (F = K (u - v))."""
    re = rho * slip * d / mu
    if law == "DallaValle":          # Cheng et al. 2018, Eq. 5-7
        f = 1.0 if re <= 1 else (0.63 * math.sqrt(re) + 4.8) ** 2 / 24
        return 3 * math.pi * mu * d * f
    if law == "SchillerNaumann":
        f = 1 + 0.15 * re**0.687 if re < 1000 else 0.44 * re / 24
        return 3 * math.pi * mu * d * f
    if law == "DiFelice":
        rea = max(alpha * re, 1e-300)
        chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(rea)) ** 2)
        return math.pi * mu * d * (0.63 * math.sqrt(rea) + 4.8) ** 2 / (8 * alpha) * alpha ** (2 - chi)
    if law == "GidaspowErgunWenYu":
        vp = math.pi * d**3 / 6
        if alpha < 0.8:
            return vp * (150 * (1 - alpha) * mu / (alpha * d * d) + 1.75 * rho * slip / d)
        rea = alpha * re
        f = 1 + 0.15 * rea**0.687 if rea < 1000 else 0.44 * rea / 24
        return 0.75 * 24 * f * mu / (alpha * d) * alpha / d * alpha**-2.65 * vp
    raise ValueError(f"unknown drag law {law!r}; allowed: {', '.join(DRAG_LAWS)}")
