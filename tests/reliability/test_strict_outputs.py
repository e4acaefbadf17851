"""Strict outputs and strict readers of erosion-post (issue 30, class 5): strict JSON, particle ids a double holds,
cut analysis outputs refused by compare and figures, a run given twice refused; one line, exit 2, nothing
written."""

import json

import numpy as np
import pytest

from erosion_post.cli import main
from erosion_post.outputs import strict_json_text
from ..fixtures import eventgen as eg


def _strict(text):
    def refuse(name):
        raise ValueError(f"not strict JSON: {name}")
    return json.loads(text, parse_constant=refuse)


def _run(tmp_path, name="run", n_pairs=40, seed=3, **cfg):
    impacts, snaps = eg.random_layers_run(n_pairs, np.random.default_rng(seed), t_span=0.02)
    return eg.write_run(tmp_path / name, impacts=impacts, snapshots=snaps, stl=True,
                        cfg=eg.config(**{"release.n_particles": 2 * n_pairs, **cfg}))


def test_strict_json_text_writes_null_for_non_finite_numbers():
    text = strict_json_text({"a": float("nan"), "b": [np.float64("inf"), 1.5, np.int64(3)], "c": {"d": -np.inf}})
    assert _strict(text) == {"a": None, "b": [None, 1.5, 3], "c": {"d": None}}


def test_a_summary_without_pairs_is_strict_json(tmp_path):
    # no snapshots: no pairs, so the shares and medians of the pairs have no value
    impacts, _ = eg.random_layers_run(20, np.random.default_rng(1), t_span=0.02)
    run = eg.write_run(tmp_path / "run", impacts=impacts, snapshots=None, cfg=eg.config(**{"release.n_particles": 40}))
    assert main(["analyze", str(run), "--quiet"]) == 0
    summary = _strict((run / "analysis" / "summary.json").read_text())
    assert summary["clustered_share"] is None


def test_particle_ids_above_what_a_double_holds_are_refused(tmp_path, capsys):
    run = _run(tmp_path)
    path = run / "DEM" / "post" / "impacts.csv"
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[5].split(",")
    cells[header.index("id")] = str(2**53 + 1)      # 9007199254740993: a double reads it as ...992
    lines[5] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    assert main(["analyze", str(run), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "line 6, column 'id': particle id 9007199254740992 is out of range" in err
    assert "allowed: 0 to 2^53 - 1" in err
    assert not (run / "analysis").exists()


@pytest.mark.parametrize("cut", ["mid-line", "line-end"])
def test_a_cut_profile_is_refused_by_compare_and_figures(tmp_path, capsys, cut):
    run = _run(tmp_path)
    assert main(["analyze", str(run), "--quiet"]) == 0
    profile = run / "analysis" / "profile.csv"
    data = profile.read_bytes()
    lines = data.split(b"\n")
    profile.write_bytes(data[:-40] if cut == "mid-line" else b"\n".join(lines[:-3]) + b"\n")
    for command in ("compare", "figures"):
        out = tmp_path / command
        assert main([command, str(run), "--out", str(out), "--quiet"]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "profile.csv" in err, err
        assert ("truncated last line" in err) if cut == "mid-line" else ("rows, its summary.json says 22" in err)
        assert not out.exists() or not any(out.iterdir())


def test_a_run_given_twice_is_refused(tmp_path, capsys):
    run = _run(tmp_path)
    assert main(["analyze", str(run), str(run / ".." / "run"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert "given twice" in err and len(err.splitlines()) == 1
    assert not (run / "analysis").exists()


@pytest.mark.parametrize("value", ["nan", "inf", "-1e308"])
def test_a_velocity_file_with_a_non_finite_or_absurd_velocity_is_refused(tmp_path, value):
    from contraction.config.casefile import CaseError
    from contraction.steps.dem import Particle, read_velocity_file

    path = tmp_path / "v.txt"
    path.write_text(f"# id vx vy vz\n1 0 0 1.5\n2 0 {value} 1.5\n")
    particles = [Particle(1, "I", (0.0, 0.0, 0.1), (0.0, 0.0, 1.0)), Particle(2, "I", (0.0, 0.0, 0.1), (0.0, 0.0, 1.0))]
    with pytest.raises(CaseError, match=r"v.txt: line 3: velocity .* m/s is out of range; allowed: finite components"):
        read_velocity_file(path, particles)


@pytest.mark.parametrize("text, what", [
    ("L_mm,depth_um\n0.0005,3\n0.002,5\n0.005,7\n", "column 'L_mm' spans only 0 to 0.005"),      # L in metres
    ("L_mm,depth_um\n0.5,3e-6\n2.0,5e-6\n5.0,7e-6\n", "column 'depth_um' reaches 7e-06"),     # depth in metres
])
def test_a_measured_profile_in_the_wrong_units_is_refused(tmp_path, capsys, text, what):
    run = _run(tmp_path)
    assert main(["analyze", str(run), "--quiet"]) == 0
    measured = tmp_path / "measured.csv"
    measured.write_text(text)
    out = tmp_path / "claims"
    assert main(["compare", str(run), "--out", str(out), "--measured", str(measured), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and what in err, err
    assert not out.exists() or not any(out.iterdir())


def test_a_re_analysis_without_the_stl_leaves_no_stale_erosion_map(tmp_path):
    run = _run(tmp_path)
    assert main(["analyze", str(run), "--quiet"]) == 0
    vtk = run / "analysis" / "erosion_map.vtk"
    assert vtk.is_file()
    (run / "DEM" / "meshes" / "reducingWall.stl").unlink()
    decoy = run / "analysis" / "my-notes.txt"            # the user's own file beside the outputs stays
    decoy.write_text("mine\n")
    assert main(["analyze", str(run), "--quiet"]) == 0
    assert not vtk.exists()
    assert decoy.read_text() == "mine\n"
    summary = json.loads((run / "analysis" / "summary.json").read_text())
    assert "erosion_map.vtk" not in summary["outputs"]
