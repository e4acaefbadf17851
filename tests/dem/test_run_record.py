"""run.json is declared once, as a JSON Schema (erosion_post/data/run.schema.json) that both packages validate
against: the toolkit checks the record its DEM step leaves, erosion-post checks what it reads. A powerLaw
member (no single viscosity: fluid.mu is null) runs through the DEM step and erosion-post's analysis."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest

from erosion_post.errors import InputError
from erosion_post.run_config import SCHEMA_FILE, check_run_record

from .conftest import DEFAULT_CASE, RELEASE_SET

ERO = Path(sys.executable).with_name("erosion-post")


@pytest.fixture(scope="module")
def power_law_run(tmp_path_factory, dem_driver):
    run = tmp_path_factory.mktemp("powerlaw") / "member"
    proc = subprocess.run([sys.executable, "-m", "contraction.cli", "dem", str(DEFAULT_CASE), "--run-dir", str(run),
                           "--set", 'fluid.name="powerLaw"', *[a for s in RELEASE_SET for a in ("--set", s)]],
                          capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return run


def test_the_schema_is_a_valid_json_schema():
    jsonschema.Draft202012Validator.check_schema(json.loads(SCHEMA_FILE.read_text()))


def test_a_power_law_member_runs_through_analyze(power_law_run):
    record = json.loads((power_law_run / "run.json").read_text())
    assert record["fluid"]["model"] == "powerLaw" and record["fluid"]["mu"] is None
    jsonschema.validate(record, json.loads(SCHEMA_FILE.read_text()))
    proc = subprocess.run([str(ERO), "analyze", str(power_law_run)], capture_output=True, text=True,
                          stdin=subprocess.DEVNULL, timeout=600)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((power_law_run / "analysis" / "summary.json").read_text())
    assert summary["fluid"] == "powerLaw" and summary["counts"]["impacts_reducing_wall"] > 0


@pytest.mark.parametrize("change, message", [
    (lambda r: r["fluid"].update(model="bingham"), "key 'fluid.model'='bingham' is not allowed; allowed: newtonian, powerLaw"),
    (lambda r: r["particles"].pop("d"), "required key 'particles.d' is missing"),
    (lambda r: r["fluid"].update(model="newtonian"), "key 'fluid.mu' must be a finite number, got None"),
    (lambda r: r["release"].update(mode="burst"), "key 'release.mode'='burst' is not allowed; allowed: layers, feed"),
    (lambda r: r["materials"].update(e_pw=1.2), r"key 'materials.e_pw'=1.2 is out of range; allowed: [0, 1]"),
    (lambda r: r.update(inlet_velocity=float("nan")), "key 'inlet_velocity' must be a finite number, got nan"),
])
def test_both_packages_refuse_a_record_that_breaks_the_schema(power_law_run, change, message):
    record = json.loads((power_law_run / "run.json").read_text())
    change(record)
    with pytest.raises(InputError) as exc:
        check_run_record(record, "run.json")
    assert str(exc.value) == f"run.json: {message}"
    if "nan" not in message:      # JSON Schema numbers admit NaN: the reader's own finiteness check refuses it
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(record, json.loads(SCHEMA_FILE.read_text()))
