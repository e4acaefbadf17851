"""contraction render's geometry without ParaView: the cameras put the contraction where the pictures need it, the
projection is the parallel projection pvbatch applies, the tracks join the VTK frames and the near-wall snapshots;
and bad input is refused with one line before anything is written."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import meshio
import numpy as np
import pandas as pd
import pytest

from contraction.views.pictures import (IMAGE_SIZE, Camera, choose_tracks, fold_meridional, project, track_mesh,
                                  track_samples, view_cameras)

FIXTURE = Path(__file__).resolve().parents[1] / "fixtures" / "run_small"
D1, D2, L1, LS = 0.05, 0.025, 0.4, 0.0055


def test_projection_maps_the_focal_point_to_the_centre_and_keeps_lengths():
    cam = Camera((0.0, 0.0, 0.4), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), 0.01, (1400, 800))
    px = project(cam, np.array([[0.0, 0.0, 0.4], [0.01, 0.0, 0.4], [0.0, 0.0, 0.41], [0.0, 0.3, 0.4]]))
    assert px[0] == pytest.approx([700, 400])
    assert px[1] == pytest.approx([700, 0])          # + x is up: one parallel scale is half the height
    assert px[2] == pytest.approx([1100, 400])       # + z is to the right, at the same pixels per metre
    assert px[3] == pytest.approx([700, 400])        # depth (along the view direction) does not move a point
    assert cam.view_direction == pytest.approx((0.0, -1.0, 0.0))   # seen from +y
    assert cam.position == pytest.approx((0.0, 1.0, 0.4))


def test_cameras_frame_the_contraction_the_wall_edge_and_the_sample():
    w, h = IMAGE_SIZE
    cams = view_cameras(D1, D2, L1, LS)
    inside = lambda p: (0 < p[:, 0]).all() and (p[:, 0] < w).all() and (0 < p[:, 1]).all() and (p[:, 1] < h).all()
    # 1: the whole diameter and the step
    assert inside(project(cams["flow"], np.array([[D1 / 2, 0, L1], [-D1 / 2, 0, L1], [D2 / 2, 0, L1 + 0.01]])))
    # 2: the inner edge and the whole sample along the reducing wall, one particle diameter of liquid above it
    edge = project(cams["wall"], np.array([[D2 / 2, 0, L1], [D2 / 2 + LS, 0, L1], [D2 / 2, 0, L1 - 0.00065]]))
    assert inside(edge)
    assert edge[1, 1] < edge[0, 1]                   # larger radius is higher up
    # 3: the whole reducing wall from upstream, a circle (equal pixels per metre in both directions)
    ring = project(cams["erosion"], np.array([[D1 / 2, 0, L1], [0, D1 / 2, L1], [-D1 / 2, 0, L1]]))
    assert inside(ring)
    centre = project(cams["erosion"], np.array([[0.0, 0.0, L1]]))[0]
    assert np.hypot(*(ring[0] - centre)) == pytest.approx(np.hypot(*(ring[1] - centre)))


def test_folding_keeps_the_radius_and_the_axial_position():
    p = np.array([[0.003, -0.004, 0.39], [-0.012, 0.0, 0.41]])
    f = fold_meridional(p, 1e-4)
    assert f[:, 0] == pytest.approx([0.005, 0.012])
    assert f[:, 1] == pytest.approx([1e-4, 1e-4])
    assert f[:, 2] == pytest.approx(p[:, 2])


def _frame(ids, types, z):
    n = len(ids)
    pts = np.column_stack([np.full(n, 0.01), np.zeros(n), np.full(n, z)])
    return meshio.Mesh(pts, [("vertex", np.arange(n).reshape(-1, 1))],
                       point_data={"id": np.asarray(ids), "type": np.asarray(types), "speed": np.full(n, 2.0)})


def test_tracks_join_frames_and_snapshots_by_particle_and_time():
    frames = [(0.0, _frame([1, 2], [2, 4], 0.30)), (0.002, _frame([2, 1], [4, 2], 0.35))]
    snaps = pd.DataFrame({"t": [0.001, 0.002], "id": [1, 1], "layer": ["I", "I"], "x": [0.01, 0.01],
                          "y": [0.0, 0.0], "z": [0.32, 0.35], "vx": [0.0, 0.0], "vy": [0.0, 0.0], "vz": [3.0, 4.0]})
    s = track_samples(frames, snaps)
    one = s[s.id == 1]
    assert one["t"].tolist() == pytest.approx([0.0, 0.001, 0.002])      # the duplicate at 0.002 s is dropped
    assert one["z"].tolist() == pytest.approx([0.30, 0.32, 0.35])
    assert one["speed"].tolist() == pytest.approx([2.0, 3.0, 2.0])
    mesh = track_mesh(s, np.array([1, 2]))
    lines = mesh.cells_dict["line"]
    assert len(lines) == 3                                             # 2 segments of particle 1, 1 of 2
    ids = mesh.point_data["id"]
    assert (ids[lines[:, 0]] == ids[lines[:, 1]]).all()                # no segment joins two particles


def test_every_study_particle_is_drawn_before_the_feed():
    layer = np.r_[np.full(50, 2), np.full(50, 3), np.full(1000, 4)]
    samples = pd.DataFrame({"id": np.arange(1100), "layer": layer})
    ids = choose_tracks(samples, max_tracks=300)
    assert len(ids) == 300 and set(range(100)) <= set(ids.tolist())
    assert len(choose_tracks(samples, max_tracks=60)) == 60


def _render(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "contraction.cli", "render", *args], capture_output=True,
                          text=True, stdin=subprocess.DEVNULL)


@pytest.mark.parametrize("args, message", [
    (["{run}", "--views", "flow,side"], "--views: unknown view(s) side; allowed: flow, wall, erosion"),
    (["{run}", "--views", ","], "--views: unknown view(s) (none given); allowed: flow, wall, erosion"),
    (["{missing}"], "not a directory"),
    (["{empty}"], "run.json: not found (not a member run directory"),
    (["{run}"], "neither CFD/ nor flow/ holds a solved velocity field U"),
    (["{binary}"], "run.json: not a JSON file"),
])
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, args, message):
    run = tmp_path / "run"
    shutil.copytree(FIXTURE, run)
    (tmp_path / "empty").mkdir()
    (tmp_path / "binary").mkdir()
    (tmp_path / "binary" / "run.json").write_bytes(b"\x00\xff\x00")
    before = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))
    names = {"run": run, "missing": tmp_path / "missing", "empty": tmp_path / "empty", "binary": tmp_path / "binary"}
    r = _render(*[a.format(**names) for a in args])
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("contraction: error: ") and message in lines[0], r.stderr
    assert sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*")) == before


def test_an_unknown_depth_model_is_refused(tmp_path):
    run = tmp_path / "run"
    shutil.copytree(FIXTURE, run)
    (run / "flow" / "system").mkdir(parents=True)
    (run / "flow" / "system" / "controlDict").write_text("")
    (run / "flow" / "10").mkdir()
    (run / "flow" / "10" / "U").write_text("")
    (run / "analysis").mkdir()
    (run / "analysis" / "summary.json").write_text(json.dumps({"parameters": {"models": ["paper", "dnv"]}}))
    r = _render(str(run), "--depth-model", "grant")
    assert r.returncode == 1
    assert "--depth-model: 'grant' is not one of this run's models: paper, dnv" in r.stderr
    assert not (run / "render").exists()
    r = _render(str(run))
    assert r.returncode == 1
    assert "erosion_map.vtk: not found (run the analyze step, or leave out the erosion view" in r.stderr
    assert not (run / "render").exists() and not list(run.glob(".render-*"))


def test_private_x_server_accepts_connections_and_is_stopped(tmp_path):
    # the X server contraction render gives pvbatch: its own display, accepting connections when handed over,
    # gone (socket and lock) when the render ends; two at once get two displays
    import socket as so

    from contraction.views.pictures import virtual_display

    with open(tmp_path / "log", "w") as log, virtual_display(log) as first, virtual_display(log) as second:
        assert first != second and first.startswith(":") and second.startswith(":")
        for display in (first, second):
            with so.socket(so.AF_UNIX, so.SOCK_STREAM) as probe:
                probe.connect(f"/tmp/.X11-unix/X{display[1:]}")
    for display in (first, second):
        assert not Path(f"/tmp/.X11-unix/X{display[1:]}").exists()
        assert not Path(f"/tmp/.X{display[1:]}-lock").exists()
