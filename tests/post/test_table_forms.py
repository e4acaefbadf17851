"""The event tables in Parquet and in CSV: the same values both ways, the same analysis from either form and from
the snapshots read a few frames at a time, the same strict checks (docs/event-tables.md)."""

import json
import shutil

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from erosion_post import readers
from erosion_post.cli import main
from erosion_post.errors import InputError
from erosion_post.readers import COLLISIONS, IMPACTS, SNAPSHOTS, event_table_path, read_table
from erosion_post.snapshots import open_snapshots
from erosion_post.table_forms import to_csv, to_parquet
from fixtures import eventgen as eg

TABLES = {"impacts": IMPACTS, "snapshots": SNAPSHOTS, "collisions": COLLISIONS}


def _run(tmp_path, name="run", n_pairs=150, seed=7):
    impacts, snaps = eg.random_layers_run(n_pairs, np.random.default_rng(seed), t_span=0.05)
    # the DEM's snapshot writer: frames in time order
    snaps = snaps.sort_values(["t", "id"], kind="stable")
    return eg.write_run(tmp_path / name, impacts=impacts, snapshots=snaps, stl=True,
                        cfg=eg.config(**{"release.n_particles": 2 * n_pairs}))


def _analysis(run_dir):
    out = run_dir / "analysis"
    frames = {p.name: pd.read_csv(p) for p in sorted(out.glob("*.csv"))}
    summary = json.loads((out / "summary.json").read_text())
    return frames, summary


def _same_analysis(a, b):
    frames_a, summary_a = a
    frames_b, summary_b = b
    assert frames_a.keys() == frames_b.keys()
    for name in frames_a:
        pd.testing.assert_frame_equal(frames_a[name], frames_b[name], check_exact=False, rtol=1e-12, obj=name)
    for key in ("counts", "clustered_share"):
        assert summary_a[key] == summary_b[key], key


def test_parquet_and_back_keeps_every_value(tmp_path):
    run = _run(tmp_path)
    post = run / "DEM" / "post"
    before = {n: read_table(post / f"{n}.csv", s) for n, s in TABLES.items() if (post / f"{n}.csv").exists()}
    done = to_parquet(post, chunk_rows=50)
    assert {d.name for d in done} == set(before)
    assert not list(post.glob("*.csv")) and not list(post.glob("*.part"))
    back = to_csv(post, tmp_path / "text", chunk_rows=33)
    for name, frame in before.items():
        parquet = read_table(post / f"{name}.parquet", TABLES[name])
        text = read_table(tmp_path / "text" / f"{name}.csv", TABLES[name])
        cols = list(parquet.columns)
        assert set(readers.written_columns(post / f"{name}.parquet", TABLES[name])) <= set(frame.columns)
        pd.testing.assert_frame_equal(frame[cols], parquet, check_exact=True)
        pd.testing.assert_frame_equal(frame[cols], text[cols], check_exact=True)
    assert {d.name for d in back} == set(before)


def test_the_same_analysis_from_parquet_and_from_csv(tmp_path):
    run_csv = _run(tmp_path, "csv")
    run_pq = tmp_path / "parquet"
    shutil.copytree(run_csv, run_pq)
    assert main(["convert", str(run_pq), "--quiet"]) == 0
    assert sorted(p.name for p in (run_pq / "DEM" / "post").glob("*.parquet")) == ["impacts.parquet",
                                                                                  "snapshots.parquet"]
    assert main(["analyze", str(run_csv), "--quiet"]) == 0
    assert main(["analyze", str(run_pq), "--quiet"]) == 0
    a, b = _analysis(run_csv), _analysis(run_pq)
    assert a[1]["counts"]["pairs"] > 50          # the criterion had leaders and followers to pair
    _same_analysis(a, b)


@pytest.mark.parametrize("form", ["csv", "parquet"])
def test_snapshots_read_a_few_frames_at_a_time_give_the_same_analysis(tmp_path, monkeypatch, form):
    whole = _run(tmp_path, "whole")
    chunked = tmp_path / "chunked"
    shutil.copytree(whole, chunked)
    if form == "parquet":
        to_parquet(chunked / "DEM" / "post")
    assert main(["analyze", str(whole), "--quiet"]) == 0
    monkeypatch.setattr(readers, "CHUNK_ROWS", 7)       # frames of 2 - 3 rows: most chunks end inside a frame
    snaps = open_snapshots(event_table_path(chunked / "DEM" / "post", "snapshots"))
    assert len(list(snaps.chunks())) > 20
    assert main(["analyze", str(chunked), "--quiet"]) == 0
    _same_analysis(_analysis(whole), _analysis(chunked))


def test_snapshots_out_of_time_order_are_read_whole_with_the_same_result(tmp_path, monkeypatch):
    run = _run(tmp_path, "ordered")
    shuffled = tmp_path / "shuffled"
    shutil.copytree(run, shuffled)
    path = shuffled / "DEM" / "post" / "snapshots.csv"
    frame = pd.read_csv(path)
    frame.sample(frac=1.0, random_state=3).to_csv(path, index=False, float_format="%.12g", lineterminator="\n")
    monkeypatch.setattr(readers, "CHUNK_ROWS", 11)
    assert main(["analyze", str(run), "--quiet"]) == 0
    assert main(["analyze", str(shuffled), "--quiet"]) == 0
    _same_analysis(_analysis(run), _analysis(shuffled))


def test_a_repeated_snapshot_across_a_chunk_boundary_is_refused_with_both_lines(tmp_path, monkeypatch):
    run = _run(tmp_path)
    path = run / "DEM" / "post" / "snapshots.csv"
    lines = path.read_text().splitlines()
    # the first row again right after the first frame's rows: the same (id, t) within one frame
    t0 = lines[1].split(",")[0]
    n_first = sum(1 for line in lines[1:] if line.split(",")[0] == t0)
    lines.insert(1 + n_first, lines[1])
    path.write_text("\n".join(lines) + "\n")
    monkeypatch.setattr(readers, "CHUNK_ROWS", 1)
    with pytest.raises(InputError, match=rf"snapshots.csv: lines 2 and {n_first + 2}: the same snapshots row twice"):
        list(open_snapshots(path).chunks())
    to_parquet_err = run / "DEM" / "post"
    with pytest.raises(InputError, match="the same snapshots row twice"):
        to_parquet(to_parquet_err)
    assert path.exists() and not (to_parquet_err / "snapshots.parquet").exists()
    assert not list(to_parquet_err.glob("*.part"))


def _parquet_impacts(tmp_path, change):
    run = _run(tmp_path)
    post = run / "DEM" / "post"
    to_parquet(post)
    path = post / "impacts.parquet"
    table = change(pq.read_table(path))
    pq.write_table(table, path)
    return path


def test_parquet_missing_column_is_named(tmp_path):
    path = _parquet_impacts(tmp_path, lambda t: t.drop_columns(["vz_in"]))
    with pytest.raises(InputError, match=r"impacts.parquet: missing column\(s\) 'vz_in' in the impacts table"):
        read_table(path, IMPACTS)


def test_parquet_bad_values_name_row_and_column(tmp_path):
    def nan_in_row_3(t):
        values = t.column("vx_out").to_numpy().copy()
        values[2] = np.nan
        return t.set_column(t.schema.get_field_index("vx_out"), "vx_out", pa.array(values))
    with pytest.raises(InputError, match=r"impacts.parquet: row 3, column 'vx_out': missing or NaN value"):
        read_table(_parquet_impacts(tmp_path / "a", nan_in_row_3), IMPACTS)

    def bad_layer(t):
        values = t.column("layer").to_pylist()
        values[4] = "K"
        return t.set_column(t.schema.get_field_index("layer"), "layer", pa.array(values))
    with pytest.raises(InputError, match=r"row 5, column 'layer': unknown layer 'K'; allowed: I, J, F"):
        read_table(_parquet_impacts(tmp_path / "b", bad_layer), IMPACTS)

    def text_speed(t):
        return t.set_column(t.schema.get_field_index("vz_in"), "vz_in",
                            pa.array([str(v) for v in t.column("vz_in").to_pylist()]))
    with pytest.raises(InputError, match=r"column 'vz_in' holds string, not numbers"):
        read_table(_parquet_impacts(tmp_path / "c", text_speed), IMPACTS)


def test_a_damaged_parquet_file_is_one_line(tmp_path):
    path = _parquet_impacts(tmp_path, lambda t: t)
    path.write_bytes(path.read_bytes()[:200])
    with pytest.raises(InputError, match=r"impacts.parquet: not a readable Parquet table"):
        read_table(path, IMPACTS)


def test_both_forms_of_a_table_are_refused(tmp_path):
    run = _run(tmp_path)
    post = run / "DEM" / "post"
    shutil.copy(post / "impacts.csv", tmp_path / "impacts.csv")
    to_parquet(post)
    shutil.copy(tmp_path / "impacts.csv", post / "impacts.csv")
    with pytest.raises(InputError, match="both impacts.csv and impacts.parquet"):
        event_table_path(post, "impacts")
    # convert again: the CSV is the source, the Parquet is made anew, one form is left
    to_parquet(post)
    assert event_table_path(post, "impacts").name == "impacts.parquet"


def test_convert_and_export_refuse_bad_input_with_one_line(tmp_path, capsys):
    assert main(["convert", str(tmp_path / "nowhere")]) == 2
    assert "no DEM/post folder" in capsys.readouterr().err
    run = _run(tmp_path)
    assert main(["export", str(run)]) == 2                   # nothing in Parquet yet
    assert "no Parquet event table to export" in capsys.readouterr().err
    truncated = run / "DEM" / "post" / "impacts.csv"
    truncated.write_bytes(truncated.read_bytes()[:-5])
    assert main(["convert", str(run)]) == 2
    err = capsys.readouterr().err
    assert "truncated last line" in err and len(err.strip().splitlines()) == 1
    assert truncated.exists() and not (run / "DEM" / "post" / "impacts.parquet").exists()
    assert main(["export", str(run), "--out", str(run / "DEM" / "post")]) == 2


def test_snapshots_kept_near_the_impacts_give_the_same_analysis(tmp_path):
    impacts, snaps = eg.random_layers_run(150, np.random.default_rng(11), t_span=0.05)
    # other particles in the pairs' frames, farther from the impact points: what a feed fills the layer with
    rng = np.random.default_rng(5)
    extra = snaps.sample(n=3000, replace=True, random_state=2).reset_index(drop=True)
    extra["id"] = 50_000 + np.arange(len(extra))
    extra["layer"] = np.where(rng.random(len(extra)) < 0.5, "I", "J")
    extra["z"] = extra["z"] - rng.uniform(1e-3, 8e-3, len(extra))
    extra["x"] = extra["x"] + rng.normal(0, 2e-3, len(extra))
    snaps = pd.concat([snaps, extra], ignore_index=True).sort_values(["t", "id"], kind="stable")
    # no release.n_particles: the released count comes from the ids the recorded tables name
    run_csv = eg.write_run(tmp_path / "csv", impacts=impacts, snapshots=snaps, stl=True,
                           cfg=eg.config(**{"release.n_particles": None}))
    run_near = tmp_path / "near"
    shutil.copytree(run_csv, run_near)
    assert main(["convert", str(run_near), "--snapshots", "near-impacts", "--neighbours", "4", "--quiet"]) == 0
    kept = pq.read_metadata(run_near / "DEM" / "post" / "snapshots.parquet").num_rows
    assert kept < 0.6 * len(snaps)
    assert main(["analyze", str(run_csv), "--quiet", "--neighbours", "4"]) == 0
    assert main(["analyze", str(run_near), "--quiet", "--neighbours", "4"]) == 0
    a, b = _analysis(run_csv), _analysis(run_near)
    _same_analysis(a, b)
    # the released count is the recorded tables' distinct ids, not the kept rows'
    assert a[1]["wall_loss"]["n_released"] == b[1]["wall_loss"]["n_released"] == 3300
    assert a[1]["wall_loss"] == b[1]["wall_loss"]
    # more candidates than the table kept: refused with the limit
    assert main(["analyze", str(run_near), "--quiet", "--neighbours", "5"]) == 2
