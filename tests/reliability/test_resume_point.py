"""Which write an interrupted coupled run resumes from: the latest complete one. The cloud writes forces.<t> last
(after the fields, the LIGGGHTS restart, its per-atom forces and the force models' state), so a write without it
was cut short by the kill and is skipped (real files, the resume rule of the coupled step)."""

from __future__ import annotations

from pathlib import Path

from contraction.config.caseconfig import load_case
from contraction.steps.coupled import resume_time

from ..conftest import ROOT

CASE = ROOT / "cases" / "contraction" / "case.toml"


def _write(run_dir: Path, t: str, *, fields: bool = True, restart: bool = True, forces: bool = True) -> None:
    (run_dir / "CFD" / t).mkdir(parents=True, exist_ok=True)
    rst = run_dir / "DEM" / "restart"
    rst.mkdir(parents=True, exist_ok=True)
    if fields:
        (run_dir / "CFD" / t / "U").write_text("U\n")
    if restart:
        (rst / f"liggghts.restart.{t}").write_bytes(b"restart")
    if forces:
        (rst / f"forces.{t}").write_bytes(b"forces")


def test_the_latest_complete_write_is_the_resume_point(tmp_path):
    case = load_case(CASE)
    _write(tmp_path, "0")
    _write(tmp_path, "0.005")
    _write(tmp_path, "0.01")
    assert resume_time(case, tmp_path) == "0.01"


def test_a_write_cut_short_before_its_forces_is_skipped(tmp_path):
    case = load_case(CASE)
    _write(tmp_path, "0.005")
    _write(tmp_path, "0.01", forces=False)       # killed after the LIGGGHTS restart, before forces.0.01
    assert resume_time(case, tmp_path) == "0.005"
    _write(tmp_path, "0.015", restart=False, forces=False)   # killed while OpenFOAM wrote its fields
    assert resume_time(case, tmp_path) == "0.005"


def test_no_complete_write_starts_over(tmp_path):
    case = load_case(CASE)
    _write(tmp_path, "0.005", forces=False)
    assert resume_time(case, tmp_path) is None
    (tmp_path / "CFD" / "0.005" / "U").unlink()
    assert resume_time(case, tmp_path) is None


def test_file_exchange_runs_start_over(tmp_path):
    case = load_case(CASE, ["coupling.exchange=twoWayFiles"])
    _write(tmp_path, "0.005")
    assert resume_time(case, tmp_path) is None
