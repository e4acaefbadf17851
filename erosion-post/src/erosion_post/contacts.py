"""Wall contacts told apart: a ballistic bounce, a slide, a landing after a short hop.

In a viscous liquid one contact event of ``impacts.csv`` can be a bounce of a few Hertz contact times, a slide of
milliseconds during which the liquid drives the particle along the wall, or a landing: the particle comes back
after a hop too short (or too weak) to be an impact of its own. The paper's loss rates (Eq. 27), release times
(Eq. 24-26) and Walton inputs assume ballistic impacts, so the analysis classifies every contact first:

* ``landing``: a contact of a particle with a wall it touched before, after a free flight shorter than
  ``LANDING_FLIGHT_RELAXATION`` particle relaxation times (it had no time to leave the wall's liquid layer), or
  with a normal impact velocity below ``LANDING_VN_FRACTION`` of its first contact's on that wall;
* ``bounce``: otherwise, when it separates within ``BOUNCE_HERTZ_FACTOR`` Hertz contact times of its impact;
* ``slide``: otherwise (it stays in contact, pressed by the liquid).

A contact that is not a landing is an *impact* (a first contact, or a contact after a real flight): the erosion
and crater models use all impacts; the loss rates and the release time use the bounces among them, at the end of
their first normal bounce (the recorder's ``_b`` state), with the liquid's impulse removed for the wall's own loss.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

#: a bounce separates within this many Hertz contact times of its normal impact velocity
BOUNCE_HERTZ_FACTOR = 3.0
#: a re-contact after a flight shorter than this many particle relaxation times is a landing ...
LANDING_FLIGHT_RELAXATION = 5.0
#: ... and so is one whose normal impact velocity is below this fraction of the particle's first on that wall (a
#: hop comes back at most at the restitution coefficient of the first impact: e_pw = 0.36 dry)
LANDING_VN_FRACTION = 0.5
CLASSES = ("bounce", "slide", "landing")


@dataclass(frozen=True)
class ContactScales:
    """What the classification compares with: the Hertz contact time's prefactor and the relaxation time."""

    hertz_prefactor: float      # t_H = hertz_prefactor x v_n^(-1/5), s (m/s)^(1/5)
    relaxation_time: float | None   # tau_p = rho_p d^2 / (18 mu), s; None for a fluid without one viscosity

    def hertz_time(self, vn: np.ndarray) -> np.ndarray:
        """Hertz contact time of a sphere on a flat wall at normal impact speed v_n (elastic, Johnson 1985)."""
        with np.errstate(divide="ignore"):
            return self.hertz_prefactor * np.abs(np.asarray(vn, dtype=float)) ** -0.2

    @property
    def landing_flight(self) -> float:
        return LANDING_FLIGHT_RELAXATION * self.relaxation_time if self.relaxation_time else 0.0


def contact_scales(d: float, rho_p: float, E_p: float, nu_p: float, E_w: float, nu_w: float,
                   mu: float | None) -> ContactScales:
    """t_H = 2.868 (m^2 / (R E*^2 v_n))^(1/5) with 1/E* = (1 - nu_p^2)/E_p + (1 - nu_w^2)/E_w, R = d/2."""
    m = rho_p * np.pi * d**3 / 6.0
    e_star = 1.0 / ((1.0 - nu_p**2) / E_p + (1.0 - nu_w**2) / E_w)
    prefactor = 2.868 * (m**2 / ((d / 2.0) * e_star**2)) ** 0.2
    tau = rho_p * d**2 / (18.0 * mu) if mu else None
    return ContactScales(float(prefactor), tau)


def classify_contacts(contacts: pd.DataFrame, normals: np.ndarray, scales: ContactScales) -> pd.DataFrame:
    """Per contact row (same order): ``contact_class``, ``duration_s``, ``flight_s`` (since the particle's
    previous contact with the same wall, NaN for its first), ``first_contact`` and ``hertz_time_s``.

    ``contacts`` holds the event-table columns id, wall, t_on, t_off, vx_in..vz_in, complete; ``normals`` the unit
    wall normals into the liquid (rows x 3)."""
    v_in = contacts[["vx_in", "vy_in", "vz_in"]].to_numpy(dtype=float)
    vn_in = -np.einsum("ij,ij->i", v_in, np.asarray(normals, dtype=float))
    order = np.lexsort((contacts["t_on"].to_numpy(), contacts["wall"].astype(str).to_numpy(),
                        contacts["id"].to_numpy()))
    ids = contacts["id"].to_numpy()[order]
    walls = contacts["wall"].astype(str).to_numpy()[order]
    t_on = contacts["t_on"].to_numpy(dtype=float)[order]
    t_off = contacts["t_off"].to_numpy(dtype=float)[order]
    vn = vn_in[order]
    same = np.zeros(len(order), dtype=bool)
    same[1:] = (ids[1:] == ids[:-1]) & (walls[1:] == walls[:-1])
    flight = np.full(len(order), np.nan)
    flight[1:] = np.where(same[1:], t_on[1:] - t_off[:-1], np.nan)
    # the normal impact velocity of each particle's first contact with the wall, carried down its later ones
    group_start = np.flatnonzero(~same)
    first_vn = np.repeat(vn[group_start], np.diff(np.append(group_start, len(order))))
    landing = same & ((flight < scales.landing_flight) | (vn < LANDING_VN_FRACTION * first_vn))
    duration = t_off - t_on
    hertz = scales.hertz_time(vn)
    complete = contacts["complete"].to_numpy()[order] > 0 if "complete" in contacts else np.ones(len(order), bool)
    bounce = complete & (duration <= BOUNCE_HERTZ_FACTOR * hertz)
    cls = np.where(landing, "landing", np.where(bounce, "bounce", "slide"))
    out = pd.DataFrame({"contact_class": cls, "duration_s": duration, "flight_s": flight, "first_contact": ~same,
                        "hertz_time_s": hertz}, index=order)
    return out.sort_index().reset_index(drop=True)


def wall_only_velocity(v_state: np.ndarray, impulse: np.ndarray, mass: float, gravity: np.ndarray,
                       elapsed: np.ndarray) -> np.ndarray:
    """The velocity the wall alone would have left: v - J / m - g t (J the liquid's impulse over the elapsed
    contact time t)."""
    return (np.asarray(v_state, dtype=float) - np.asarray(impulse, dtype=float) / mass
            - np.outer(np.asarray(elapsed, dtype=float), np.asarray(gravity, dtype=float)))
