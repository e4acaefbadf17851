"""The validation cases' common set-up: a blockMesh box of liquid (foam-templates/coupledBox) and a LIGGGHTS input
from liggghts-input/<name>, rendered into <run_dir>/CFD and <run_dir>/DEM."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Mapping, Sequence

from ..casegen.render import FOAM_TEMPLATES, LIGGGHTS_TEMPLATES, render_tree
from ..config.demconfig import MAX_RAYLEIGH_FRACTION
from ..steps.foamrun import run_foam


def require_choice(case: str, name: str, value: str, allowed: Sequence[str]) -> None:
    """The validation specs' one check of a named choice: ``<case>: <name> = 'x' is not known; allowed: ...``."""
    if value not in allowed:
        raise ValueError(f"{case}: {name} = {value!r} is not known; allowed: {', '.join(allowed)}")


#: the turbulentDispersion coefficients of a box that does not list the model (couplingProperties holds them)
NO_DISPERSION = {"dispersion_fluctuation": "isotropic", "dispersion_walk": "eddyInteraction",
                 "dispersion_crossing": "magnitude", "dispersion_seed": 1, "dem_density": 1000.0}
#: the Langevin walk's crossing of trajectories (turbulentDispersionCoeffs crossing, docs/model.md)
CROSSINGS = ("magnitude", "directional")
#: the walk each fluctuation takes by default (the C++ model's defaults, docs/model.md): the validations name it
WALK_OF = {"isotropic": "eddyInteraction", "anisotropic": "langevin"}
#: the box's patches the flux and pressure records read, and no event recorders (the deposition pipe sets its own)
BOX_PATCHES = {"inlet_patch": "bottom", "outlet_patch": "top", "recorders_entry": ""}


def prepare_box_case(dem_input: str, values: Mapping[str, object], run_dir: str | Path, np: int = 1,
                     overlays: Sequence[str] = ()) -> Path:
    """Render the box case (with the template folders ``overlays`` over it, e.g. ``dispersionBox``: a RAS
    liquid) and the DEM input ``liggghts-input/<dem_input>``, mesh (and decompose) it; returns CFD/."""
    run_dir = Path(run_dir)
    if run_dir.exists():
        shutil.rmtree(run_dir)
    cfd, dem = run_dir / "CFD", run_dir / "DEM"
    # the DEM step limit of the Rayleigh check is the case files' one (demconfig.MAX_RAYLEIGH_FRACTION)
    render_tree([FOAM_TEMPLATES / "coupledBox", *(FOAM_TEMPLATES / o for o in overlays)], cfd,
                {**NO_DISPERSION, **BOX_PATCHES, **values, "max_rayleigh_fraction": MAX_RAYLEIGH_FRACTION})
    render_tree([LIGGGHTS_TEMPLATES / dem_input], dem, values)
    (dem / "post").mkdir(parents=True, exist_ok=True)
    run_foam("blockMesh", cfd)
    if np > 1:
        run_foam("decomposePar", cfd, ["-force"])
    return cfd
