"""Schema checks of the event-table and run.json readers: one clear line naming file/line/column."""

import json

import numpy as np
import pytest

from erosion_post.errors import InputError
from erosion_post.readers import COLLISIONS, IMPACTS, SNAPSHOTS, read_optional_table, read_table
from erosion_post.run_config import read_run_config
from fixtures import eventgen as eg


def _impacts_csv(tmp_path, n=3):
    rows = [dict(id=k + 1, layer="I", t_on=1e-3 * (k + 1), x=0.013, y=0.0, z=eg.Z_CONTACT,
                 vx_in=-1.0, vy_in=0.0, vz_in=1.0, vx_out=-0.7, vy_out=0.0, vz_out=-0.3) for k in range(n)]
    path = tmp_path / "impacts.csv"
    eg.impact_frame(rows).to_csv(path, index=False, lineterminator="\n")
    return path


def test_reads_valid_table_with_types(tmp_path):
    frame = read_table(_impacts_csv(tmp_path), IMPACTS)
    assert len(frame) == 3
    assert frame["id"].dtype == np.int64 and frame["tri"].dtype == np.int64
    assert frame["vz_in"].tolist() == [1.0, 1.0, 1.0]
    assert set(frame["layer"]) == {"I"}


def test_extra_columns_are_allowed(tmp_path):
    path = _impacts_csv(tmp_path)
    text = path.read_text().splitlines()
    text = [text[0] + ",extra"] + [line + ",foo" for line in text[1:]]
    path.write_text("\n".join(text) + "\n")
    assert "extra" in read_table(path, IMPACTS).columns


def test_missing_column_names_it(tmp_path):
    path = _impacts_csv(tmp_path)
    frame = read_table(path, IMPACTS).drop(columns=["vz_in"])
    frame.to_csv(path, index=False, lineterminator="\n")
    with pytest.raises(InputError, match=r"impacts.csv: line 1: missing column\(s\) 'vz_in'"):
        read_table(path, IMPACTS)


def test_text_in_number_column_names_line_and_column(tmp_path):
    path = _impacts_csv(tmp_path)
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[2].split(",")
    cells[header.index("vx_out")] = "fast"
    lines[2] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"line 3, column 'vx_out': 'fast' is not a number"):
        read_table(path, IMPACTS)


def test_truncated_last_line(tmp_path):
    path = _impacts_csv(tmp_path)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) - 40])  # cut inside the last row, no final newline
    with pytest.raises(InputError, match=r"line 4: truncated last line"):
        read_table(path, IMPACTS)


def test_short_line_inside_file(tmp_path):
    path = _impacts_csv(tmp_path)
    lines = path.read_text().splitlines()
    lines[2] = ",".join(lines[2].split(",")[:10])
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"line 3: 10 fields, the header has 45"):
        read_table(path, IMPACTS)


def test_long_line_inside_file(tmp_path):
    path = _impacts_csv(tmp_path)
    lines = path.read_text().splitlines()
    lines[3] = lines[3] + ",1,2"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"line 4: 47 fields, the header has 45"):
        read_table(path, IMPACTS)


def test_empty_and_missing_file(tmp_path):
    empty = tmp_path / "impacts.csv"
    empty.write_text("")
    with pytest.raises(InputError, match="empty file"):
        read_table(empty, IMPACTS)
    with pytest.raises(InputError, match="file not found"):
        read_table(tmp_path / "nope.csv", IMPACTS)


def test_nan_value_and_bad_layer(tmp_path):
    path = _impacts_csv(tmp_path)
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[1].split(",")
    cells[header.index("t_on")] = "nan"
    lines[1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"line 2, column 't_on': missing or NaN value"):
        read_table(path, IMPACTS)
    path = _impacts_csv(tmp_path)
    path.write_text(path.read_text().replace(",I,", ",K,", 1))
    with pytest.raises(InputError, match=r"line 2, column 'layer': unknown layer 'K'"):
        read_table(path, IMPACTS)


def test_non_integer_id(tmp_path):
    path = _impacts_csv(tmp_path)
    lines = path.read_text().splitlines()
    lines[1] = "1.5" + lines[1][1:]
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"line 2, column 'id': 1.5 is not an integer"):
        read_table(path, IMPACTS)


def test_optional_tables(tmp_path):
    assert read_optional_table(tmp_path / "snapshots.csv", SNAPSHOTS) == (None, "snapshots.csv absent")
    (tmp_path / "snapshots.csv").write_text("")
    assert read_optional_table(tmp_path / "snapshots.csv", SNAPSHOTS)[1] == "snapshots.csv empty"
    (tmp_path / "collisions.csv").write_text(",".join(eg.COLLISION_COLUMNS) + "\n")
    assert read_optional_table(tmp_path / "collisions.csv", COLLISIONS)[1] == "collisions.csv has no rows"
    (tmp_path / "snapshots.csv").write_text("t,id,layer\n0,1,I\n")
    with pytest.raises(InputError, match="missing column"):  # present and malformed -> error
        read_optional_table(tmp_path / "snapshots.csv", SNAPSHOTS)


def test_run_json_valid_and_errors(tmp_path):
    path = tmp_path / "run.json"
    path.write_text(json.dumps(eg.config()))
    cfg = read_run_config(path)
    assert cfg.geometry.D2 == 0.025 and cfg.release.mode == "layers" and cfg.snapshot_interval == pytest.approx(1e-5)
    # mass of the paper's particle: 1850 * pi * 0.00065^3 / 6 = 2.6602e-7 kg (0.266 mg; the paper states 0.26 mg)
    assert cfg.particles.mass == pytest.approx(2.6602e-7, rel=1e-4)
    # without the liquid's added mass the DEM's mass is the particle's; with it, dem_rho's
    assert cfg.particles.dem_mass == cfg.particles.mass
    path.write_text(json.dumps(eg.config(**{"particles.dem_rho": 2360.0})))
    assert read_run_config(path).particles.dem_mass == pytest.approx(2.6602e-7 * 2360 / 1850, rel=1e-4)
    for overrides, message in [
        ({"particles.d": None}, "required key 'particles.d' is missing"),
        ({"particles.d": -1.0}, r"particles.d'=-1 is out of range"),
        ({"particles.dem_rho": 0.0}, r"particles.dem_rho'=0 is out of range"),
        ({"materials.e_pp": 1.5}, r"materials.e_pp'=1.5 is out of range; allowed: \[0, 1\]"),
        ({"release.mode": "burst"}, r"release.mode'='burst' is not allowed; allowed: layers, feed"),
        ({"inlet_velocity": "fast"}, "inlet_velocity' must be a finite number"),
        ({"geometry.D2": 0.06}, "must be smaller than geometry.D1"),
    ]:
        path.write_text(json.dumps(eg.config(**overrides)))
        with pytest.raises(InputError, match=message):
            read_run_config(path)
    path.write_text('{"case": "x",\n "member": }')
    with pytest.raises(InputError, match=r"line 2, column \d+: invalid JSON"):
        read_run_config(path)


def test_committed_fixture_run_reads_and_analyses(tmp_path):
    """tests/fixtures/run_small is the shared example of the contract (regenerate with make_fixtures.py)."""
    import shutil
    from pathlib import Path

    from erosion_post.analyze import analyze_run
    from erosion_post.params import AnalysisParams

    src = Path(__file__).resolve().parents[1] / "fixtures" / "run_small"
    for name, schema in (("impacts", IMPACTS), ("snapshots", SNAPSHOTS), ("collisions", COLLISIONS)):
        assert len(read_table(src / "DEM" / "post" / f"{name}.csv", schema)) > 0
    run = shutil.copytree(src, tmp_path / "run_small")
    result = analyze_run(run, AnalysisParams())
    assert result.impacts["clustered"].dropna().tolist() == [True, False, True, False]
    assert result.impacts["recorded_collision"].dropna().tolist() == [True, False, False, False]
