"""Bad coupled-case input stops couplingFoam before the first time step with one line naming the input and the
allowed values (the OpenFOAM error box around it is OpenFOAM's)."""

from __future__ import annotations

from pathlib import Path

import pytest

from contraction.steps.foamrun import FoamError, run_foam
from contraction.validation.settling import SettlingSpec, prepare_settling

pytestmark = pytest.mark.openfoam

SPEC = SettlingSpec(end_time=1e-4)


def _set(cfd: Path, dict_file: str, entry: str, value: str) -> None:
    run_foam("foamDictionary", cfd, [dict_file, "-entry", entry, "-set", value], log_name="foamDictionary")


def _expect_stop(cfd: Path, *words: str) -> str:
    with pytest.raises(FoamError) as err:
        run_foam("couplingFoam", cfd)
    message = str(err.value)
    for w in words:
        assert w in message, message
    log = (cfd / "log.couplingFoam").read_text()
    assert "\nTime = " not in log, "stopped after the first step"
    assert sorted(p.name for p in cfd.iterdir() if p.is_dir() and p.name[0].isdigit()) == ["0"]
    return message


def test_non_integer_time_step_ratio(tmp_path):
    cfd = prepare_settling(SPEC, tmp_path / "run")
    _set(cfd, "system/controlDict", "deltaT", "1.5e-05")
    _expect_stop(cfd, "not an integer multiple of the DEM time step", "ratio 7.5", "allowed")


def test_dem_time_step_above_30_percent_of_rayleigh(tmp_path):
    cfd = prepare_settling(SPEC, tmp_path / "run")
    _set(cfd, "constant/couplingProperties", "rayleighCheck/youngsModulus", "1e10")
    _expect_stop(cfd, "of the Rayleigh time", "allowed: <= 30 %")


@pytest.mark.parametrize("entry,value,family", [
    ("dragModel", "Stokesian", "dragModel"),
    ("voidFractionModel", "bigCell", "voidFractionModel"),
    ("couplingMode", "threeWay", "couplingMode"),
    ("dataExchangeModel", "carrierPigeon", "dataExchangeModel"),
    ("cellSearch", "octopus", "cellSearch"),
    ("ddtAlpha", "lagged", "ddtAlpha"),
])
def test_unknown_model_name(tmp_path, entry, value, family):
    cfd = prepare_settling(SPEC, tmp_path / "run")
    _set(cfd, "constant/couplingProperties", entry, value)
    msg = _expect_stop(cfd, f"unknown {family} {value}", "allowed")
    if family == "dragModel":
        for law in ("DallaValle", "SchillerNaumann", "DiFelice", "GidaspowErgunWenYu"):
            assert law in msg


def test_missing_dem_input(tmp_path):
    cfd = prepare_settling(SPEC, tmp_path / "run")
    (cfd.parent / "DEM" / "in.liggghts").unlink()
    _expect_stop(cfd, "DEM input", "not found")


@pytest.mark.parametrize("value, words", [
    ("(drag Magnus)", ("unknown force model Magnus in forceModels", "allowed", "Archimedes", "pressureGradient")),
    ("(drag drag)", ("force model drag listed twice in forceModels",)),
    ("()", ("forceModels is empty", "allowed")),
])
def test_bad_force_model_list(tmp_path, value, words):
    cfd = prepare_settling(SPEC, tmp_path / "run")
    _set(cfd, "constant/couplingProperties", "forceModels", value)
    _expect_stop(cfd, *words)


def test_the_old_force_switches_are_refused_with_the_new_key(tmp_path):
    cfd = prepare_settling(SPEC, tmp_path / "run")
    _set(cfd, "constant/couplingProperties", "buoyancy", "true")
    _expect_stop(cfd, "buoyancy is replaced by the list forceModels")


@pytest.mark.parametrize("mode, coefficient, words", [
    ("twoWay", "0.5", ("forceModels virtualMass needs couplingMode frozenFlow or oneWay",)),
    ("frozenFlow", "1.5", ("virtualMassCoeffs.coefficient = 1.5 is out of range", "allowed: [0, 1]")),
])
def test_virtual_mass_needs_a_one_way_liquid_and_a_coefficient_in_range(tmp_path, mode, coefficient, words):
    """A hand-written couplingProperties the case file would refuse: the virtual-mass force is not returned to
    the liquid, so twoWay stops; C_M outside [0, 1] stops."""
    cfd = prepare_settling(SPEC, tmp_path / "run")
    _set(cfd, "constant/couplingProperties", "forceModels", "(drag Archimedes virtualMass)")
    _set(cfd, "constant/couplingProperties", "couplingMode", mode)
    _set(cfd, "constant/couplingProperties", "virtualMassCoeffs/coefficient", coefficient)
    _expect_stop(cfd, *words)
