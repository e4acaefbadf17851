"""The analysis's assumptions that the paper does not fix, and which reported quantities each one decides.

A reader must see, next to a number, whether it is a prediction or follows from a choice made here:

* ``exposure_time``: the erosion depth is the summed erosion of the simulated impacts scaled to a wall-thickness
  loss over an exposure time (``wall_loss.thickness_loss``); the paper does not give the duration of its erosion
  test, so every absolute depth is proportional to this choice (3600 s by default).
* ``concentration``: the particle mass flow of the same scaling (concentration x flow rate); the absolute
  depths are proportional to it, and a comparison between velocities assumes it is the same at every velocity.
* ``crater_pressure``: the mean crater pressure P_n of Eq. 21, a calibration for the wall material (the paper's
  2.1e6 Pa for super 13Cr); crater depths scale with 1/sqrt(P_n), and through the contact time it enters the
  critical distance and so the interference classification.
* ``release_height``: the height h of the release time t_r = h / v_z' (Eq. 24-25), by default one particle
  diameter (the paper does not state it); release times scale with it, and so do the critical distance and the
  interference classification.
* ``contact_force``: the contact-force model that turns the crater depth into a contact time (``pressure`` or
  ``hooke``, Eq. 20); it decides t_e, t_e / t_r, and through the critical distance the classification.

The cluster-aware erosion depth (Eq. 30-33) applies the Walton decay to the impacts the criterion classifies as
clustered, so it depends on the three criterion inputs as well. Velocities, angles and loss rates of the impacts
come from the DEM and depend on none of these.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Assumption:
    key: str
    label: str
    unit: str
    why: str


ASSUMPTIONS: dict[str, Assumption] = {a.key: a for a in (
    Assumption("exposure_time", "exposure time", "s",
               "the paper does not give the duration of its erosion test; absolute depths are proportional to it"),
    Assumption("concentration", "particle concentration", "kg/m3",
               "scales the particle mass flow; absolute depths are proportional to it"),
    Assumption("crater_pressure", "crater pressure P_n (Eq. 21)", "Pa",
               "a calibration for the wall material; crater depth ~ 1/sqrt(P_n), contact time and L_p follow"),
    Assumption("release_height", "release height h (t_r = h / v_z')", "m",
               "not stated by the paper (default one particle diameter); t_r, L_p and the classification follow"),
    Assumption("contact_force", "contact-force model (t_e)", "",
               "pressure (F = P_n pi d H) or hooke (Eq. 20); t_e, t_e / t_r, L_p and the classification follow"),
)}

#: the interference criterion's inputs (Eq. 23-26): the critical distance, the clustered shares, the decay of
#: the clustered pairs and the cluster-aware depth depend on them
CRITERION = ("release_height", "contact_force", "crater_pressure")
#: the scaling of an erosion sum to a wall-thickness loss
DEPTH_SCALE = ("exposure_time", "concentration")

#: per reported quantity (a profile column of analysis/profile.csv, or a family of them), the assumptions it
#: depends on; written into summary.json
QUANTITY_DEPENDS_ON: dict[str, tuple[str, ...]] = {
    "depth_<model>_um (cluster-aware erosion depth)": (*DEPTH_SCALE, *CRITERION),
    "depth_<model>_indep_um (independent-impact erosion depth)": DEPTH_SCALE,
    "erosion_map.vtk depth_*": (*DEPTH_SCALE, *CRITERION),
    "er_<model> (erosion per impact, cluster-aware)": CRITERION,
    "crater_indep_um, crater_radius_um": ("crater_pressure",),
    "crater_cluster_um": ("crater_pressure", "release_height", "contact_force"),
    "te_s, force_N": ("crater_pressure", "contact_force"),
    "tr_s": ("release_height",),
    "te_tr, Lpr_m, Lpe_m, Lp_m, clustered_share, lambda*": CRITERION,
    "speed_*, vn_*, vt_*, angle_deg, kappa_* (DEM impacts)": (),
}


def _value(summary: Mapping[str, Any], key: str) -> tuple[Any, str]:
    """The value one analysed run used for an assumption and where it came from."""
    params = summary.get("parameters", {}) or {}
    loss = summary.get("wall_loss", {}) or {}
    if key == "exposure_time":
        return loss.get("exposure_time_s", params.get("exposure_time")), "--exposure-time"
    if key == "concentration":
        return loss.get("concentration_kg_m3"), str(loss.get("concentration_source", ""))
    if key == "release_height":
        h = params.get("release_height")
        return (h, "--release-height") if h is not None else ("one particle diameter", "default")
    if key == "crater_pressure":
        return params.get("crater_pressure"), "--pn"
    if key == "contact_force":
        return params.get("contact_force"), "--contact-force"
    raise KeyError(key)


def run_assumptions(summary: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """summary.json's ``assumptions``: for each, its value in this run, its source, unit and why it matters."""
    out: dict[str, dict[str, Any]] = {}
    for key, a in ASSUMPTIONS.items():
        value, source = _value(summary, key)
        out[key] = {"label": a.label, "value": value, "unit": a.unit, "source": source, "why": a.why}
    return out


def depends_on_table() -> dict[str, list[str]]:
    return {q: list(keys) for q, keys in QUANTITY_DEPENDS_ON.items()}


def format_value(value: Any, unit: str) -> str:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    return f"{value:.4g} {unit}".strip()


def describe(keys: Iterable[str], summaries: Iterable[Mapping[str, Any]]) -> str:
    """``exposure time = 3600 s; concentration = 50 kg/m3`` over the runs (``varies: a, b`` when they differ);
    ``none`` for an assumption-free quantity."""
    summaries = list(summaries)
    parts = []
    for key in keys:
        a = ASSUMPTIONS[key]
        values = sorted({format_value(_value(s, key)[0], a.unit) for s in summaries}) if summaries else ["?"]
        parts.append(f"{a.label} = {values[0]}" if len(values) == 1 else f"{a.label} varies: {', '.join(values)}")
    return "; ".join(parts) if parts else "none"
