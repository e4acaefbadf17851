"""Pictures of one member run: the liquid, the particle tracks, the wall contacts and the erosion map, rendered by
ParaView's ``pvbatch`` (headless, on a private Xvfb X server) into ``RUN_DIR/render/``.

    RUN_DIR/render/flow.png        1. axial slice through the contraction coloured by |U|, particle tracks by speed
    RUN_DIR/render/wall.png        2. zoom on the reducing wall and its inner edge: mesh edges, tracks, first contacts
    RUN_DIR/render/erosion.png     3. the reducing wall seen from upstream coloured by erosion depth, sample region
    RUN_DIR/render/views.py        the same views as a ParaView Python script (open it in ParaView: View > Python
                                   Shell > Run Script, or ``pvpython views.py``; ``pvbatch views.py --save DIR``)
    RUN_DIR/render/views.json      the cameras (world -> pixel mapping) and the inputs of each picture
    RUN_DIR/render/tracks.vtu      particle tracks folded onto the meridional plane (r, z): line segments,
                                   point data ``speed`` (m/s), ``layer`` (2 = I, 3 = J, 4 = feed), ``id``
    RUN_DIR/render/contacts.vtu    first contact of each particle with the reducing wall (3D position), ``layer``
    RUN_DIR/render/contacts_rz.vtu the same folded onto (r, z)
    RUN_DIR/render/sample.vtu      the sample region's edges on the reducing wall (two circles)
    RUN_DIR/log.render             pvbatch's and Xvfb's output (``--out DIR``: log.<DIR's name> next to DIR)

The tracks join the particle VTK frames (every ``dem.vtk_every`` DEM steps over the whole pipe) and the near-wall
snapshots (every ``recorders.snapshot_every`` steps within ``recorders.snapshot_distance`` of the reducing wall),
so they are coarse upstream and resolved where the particles meet the wall. Pictures 1 and 2 are parallel
projections of the plane y = 0 seen from +y (axial position z to the right, x up); each particle is drawn at its
radius r = sqrt(x^2 + y^2) above the axis (the flow is axisymmetric, so the (r, z) position is what the wall sees).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import select
import shutil
import socket
import subprocess
import tempfile
import time
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import IO, Any, Iterator, Mapping, Sequence

import meshio
import numpy as np
import pandas as pd

from .. import ROOT
from ..casegen.render import render_text
from ..steps.events import first_contact_rows
from ..steps.foamrun import time_dirs
from ..steps.rundir import member_lock
from ..steps.vtk_series import particle_frames
from . import VIEWS

VIEWS_TEMPLATE = ROOT / "paraview" / "contraction_views.py"
#: picture size (pixels) and font size (points): readable at a report width of ~900 px
IMAGE_SIZE = (1400, 800)
FONT_SIZE = 22
#: particle layer codes (LIGGGHTS atom type) and their names
LAYER_CODES = {"I": 2, "J": 3, "F": 4}
LAYER_NAMES = {2: "layer I", 3: "layer J", 4: "feed"}
#: the tracks drawn at most (evenly over the particle ids; every particle of layers I and J is kept first)
MAX_TRACKS = 600
#: the folded tracks lie this far in front of the slice (towards the camera at +y), m
FRONT_OFFSET = 1e-4
RENDER_TIMEOUT_S = 900


class RenderError(RuntimeError):
    """A run directory that cannot be rendered (missing inputs or tools, pvbatch failed)."""


@dataclass(frozen=True)
class Camera:
    """A parallel projection: the screen centre at ``focal``, ``parallel_scale`` = half the picture height (m);
    ``right`` and ``up`` are the world directions of the picture's x and y axes."""

    focal: tuple[float, float, float]
    right: tuple[float, float, float]
    up: tuple[float, float, float]
    parallel_scale: float
    size: tuple[int, int] = IMAGE_SIZE

    @property
    def view_direction(self) -> tuple[float, float, float]:
        """Direction of projection (from the camera into the scene): up x right."""
        return tuple(np.cross(self.up, self.right).tolist())  # type: ignore[return-value]

    @property
    def position(self) -> tuple[float, float, float]:
        """Camera position: 1 m behind the focal point along the view direction."""
        return tuple((np.asarray(self.focal) - np.asarray(self.view_direction)).tolist())  # type: ignore


def project(camera: Camera, points: np.ndarray) -> np.ndarray:
    """Pixel (column, row from the top) of world points (n x 3) in a picture taken with ``camera``."""
    width, height = camera.size
    rel = np.asarray(points, float) - np.asarray(camera.focal)
    half = height / 2.0 / camera.parallel_scale
    col = width / 2.0 + rel @ np.asarray(camera.right) * half
    row = height / 2.0 - rel @ np.asarray(camera.up) * half
    return np.column_stack([col, row])


def view_cameras(D1: float, D2: float, L1: float, sample_length: float,
                 size: tuple[int, int] = IMAGE_SIZE) -> dict[str, Camera]:
    """The cameras of the three pictures for a contraction D1 -> D2 with its reducing wall at z = L1."""
    R1, R2 = D1 / 2.0, D2 / 2.0
    aspect = size[0] / size[1]
    # 1: the whole cross-section (x from -R1 to R1 with a margin), 1.4 upstream diameters before the step
    s1 = 1.15 * R1
    flow = Camera((0.0, 0.0, L1 - 0.35 * aspect * s1), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), s1, size)
    # 2: r from R2 - 0.4 sample lengths to R2 + 1.2 sample lengths (the whole sample), the edge left of centre
    s2 = 0.8 * sample_length
    wall = Camera((R2 + 0.4 * sample_length, 0.0, L1 - 0.25 * aspect * s2), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), s2,
                  size)
    # 3: the reducing wall from upstream (looking downstream, +z): y to the right, x up
    s3 = 1.1 * R1
    erosion = Camera((0.0, 0.0, L1), (0.0, 1.0, 0.0), (1.0, 0.0, 0.0), s3, size)
    return {"flow": flow, "wall": wall, "erosion": erosion}


def fold_meridional(points: np.ndarray, offset: float = FRONT_OFFSET) -> np.ndarray:
    """(x, y, z) -> (r, offset, z): a point's radius above the axis in the plane y = offset."""
    p = np.asarray(points, float)
    r = np.hypot(p[:, 0], p[:, 1])
    return np.column_stack([r, np.full(len(p), offset), p[:, 2]])


def track_samples(frames: Sequence[tuple[float, meshio.Mesh]], snapshots: pd.DataFrame | None) -> pd.DataFrame:
    """Particle states (id, t, x, y, z, speed, layer code) from the VTK frames (t, mesh) and the near-wall
    snapshots (columns t, id, layer, x, y, z, vx, vy, vz), one row per particle and time, by (id, t)."""
    parts = []
    for t, mesh in frames:
        pd_ = mesh.point_data
        parts.append(pd.DataFrame({"id": pd_["id"], "t": t, "x": mesh.points[:, 0], "y": mesh.points[:, 1],
                                   "z": mesh.points[:, 2], "speed": pd_["speed"], "layer": pd_["type"]}))
    if snapshots is not None and len(snapshots):
        s = snapshots
        parts.append(pd.DataFrame({
            "id": s["id"].to_numpy(np.int64), "t": s["t"].to_numpy(float), "x": s["x"], "y": s["y"], "z": s["z"],
            "speed": np.sqrt(s["vx"] ** 2 + s["vy"] ** 2 + s["vz"] ** 2),
            "layer": s["layer"].map(LAYER_CODES).fillna(0).to_numpy(np.int64)}))
    if not parts:
        return pd.DataFrame(columns=["id", "t", "x", "y", "z", "speed", "layer"])
    out = pd.concat(parts, ignore_index=True)
    out["t"] = out["t"].round(12)
    return out.drop_duplicates(["id", "t"]).sort_values(["id", "t"], kind="stable").reset_index(drop=True)


def choose_tracks(samples: pd.DataFrame, max_tracks: int = MAX_TRACKS) -> np.ndarray:
    """The particle ids to draw: every particle of layers I and J, then feed particles evenly over their ids, at
    most ``max_tracks`` in all."""
    layer_of = samples.groupby("id")["layer"].first()
    study = layer_of.index[layer_of.isin([2, 3])].to_numpy()
    others = layer_of.index[~layer_of.isin([2, 3])].to_numpy()
    room = max(max_tracks - len(study), 0)
    if len(study) > max_tracks:
        study = study[np.linspace(0, len(study) - 1, max_tracks).astype(int)]
    if len(others) > room:
        others = others[np.linspace(0, len(others) - 1, room).astype(int)] if room else others[:0]
    return np.sort(np.concatenate([study, others]))


def track_mesh(samples: pd.DataFrame, ids: np.ndarray) -> meshio.Mesh:
    """Folded (r, z) polylines of the chosen particles as line segments (point data speed, layer, id)."""
    s = samples[samples["id"].isin(ids)].reset_index(drop=True)
    points = fold_meridional(s[["x", "y", "z"]].to_numpy(float))
    same = s["id"].to_numpy()[1:] == s["id"].to_numpy()[:-1]
    first = np.flatnonzero(same)
    lines = np.column_stack([first, first + 1]) if len(first) else np.zeros((0, 2), dtype=np.int64)
    return meshio.Mesh(points, [("line", lines.astype(np.int64))],
                       point_data={"speed": s["speed"].to_numpy(float), "layer": s["layer"].to_numpy(np.int64),
                                   "id": s["id"].to_numpy(np.int64)})


def contact_meshes(contacts: pd.DataFrame) -> tuple[meshio.Mesh, meshio.Mesh]:
    """(3D, folded (r, z)) vertex meshes of the contact points, point data ``layer`` and ``speed`` (impact speed)."""
    xyz = contacts[["x", "y", "z"]].to_numpy(float)
    speed = np.sqrt(contacts["vx_in"] ** 2 + contacts["vy_in"] ** 2 + contacts["vz_in"] ** 2).to_numpy(float)
    data = {"layer": contacts["layer"].map(LAYER_CODES).fillna(0).to_numpy(np.int64), "speed": speed}
    cells = [("vertex", np.arange(len(xyz), dtype=np.int64).reshape(-1, 1))]
    return (meshio.Mesh(xyz, cells, point_data=data),
            meshio.Mesh(fold_meridional(xyz, 2 * FRONT_OFFSET), cells, point_data=dict(data)))


def sample_mesh(R2: float, sample_length: float, L1: float, upstream: float = 1e-5, n: int = 256) -> meshio.Mesh:
    """The sample region's edges on the reducing wall: circles r = R2 and r = R2 + sample_length, a hair upstream."""
    phi = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    rings = [np.column_stack([r * np.cos(phi), r * np.sin(phi), np.full(n, L1 - upstream)])
             for r in (R2, R2 + sample_length)]
    k = np.arange(n)
    lines = np.vstack([np.column_stack([k, (k + 1) % n]), n + np.column_stack([k, (k + 1) % n])])
    return meshio.Mesh(np.vstack(rings), [("line", lines.astype(np.int64))])


# ----------------------------------------------------------------------------------------------- run directory
@dataclass(frozen=True)
class MemberInputs:
    """What the pictures of one member are made of (paths relative to the run directory)."""

    foam_case: str            # controlDict of the case whose latest U is drawn (CFD/ of a coupled run, else flow/)
    frames: list[str]
    snapshots: str | None
    impacts: str
    erosion_map: str | None
    title: str
    D1: float
    D2: float
    L1: float
    dt: float
    sample_length: float
    depth_field: str
    exposure_h: float | None


def _read_json(path: Path, what: str) -> dict:
    if not path.is_file():
        raise RenderError(f"{path}: not found ({what})")
    try:
        return json.loads(path.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise RenderError(f"{path}: not a JSON file ({exc})") from None


def _has_velocity(case: Path) -> bool:
    """A case with a solved velocity: U in a time directory after 0."""
    return (case / "system" / "controlDict").is_file() and any(
        (d / "U").is_file() for d in time_dirs(case) if d.name != "0")


def member_inputs(run_dir: Path, depth_model: str = "paper") -> MemberInputs:
    """The inputs of a finished member run (``contraction member`` up to ``analyze``); RenderError naming the
    first missing one."""
    run_dir = Path(run_dir)
    run = _read_json(run_dir / "run.json", "not a member run directory: run `contraction member` first")
    geometry = run.get("geometry") or {}
    case = next((c for c in ("CFD", "flow") if _has_velocity(run_dir / c)), None)
    if case is None:
        raise RenderError(f"{run_dir}: neither CFD/ nor flow/ holds a solved velocity field U (run the flow step)")
    from erosion_post.readers import event_table_path

    impacts = event_table_path(run_dir / "DEM" / "post", "impacts")
    if not impacts.is_file():
        raise RenderError(f"{impacts}: not found (run the dem or coupled step)")
    frames = [str(p.relative_to(run_dir)) for _, p in particle_frames(run_dir / "DEM" / "post" / "vtk")]
    snapshots = event_table_path(run_dir / "DEM" / "post", "snapshots")
    erosion = run_dir / "analysis" / "erosion_map.vtk"
    summary_path = run_dir / "analysis" / "summary.json"
    summary = _read_json(summary_path, "run the analyze step") if summary_path.is_file() else {}
    params = summary.get("parameters") or {}
    models = params.get("models") or [depth_model]
    if depth_model not in models:
        raise RenderError(f"--depth-model: '{depth_model}' is not one of this run's models: {', '.join(models)}")
    fluid = run.get("fluid") or {}
    title = (f"{run.get('member', run_dir.name)}: u = {run.get('inlet_velocity', float('nan')):g} m/s, "
             f"{fluid.get('name', '?')} fluid")
    exposure = params.get("exposure_time")
    return MemberInputs(
        foam_case=f"{case}/system/controlDict", frames=frames,
        snapshots=str(snapshots.relative_to(run_dir)) if snapshots.is_file() else None,
        impacts=str(impacts.relative_to(run_dir)), erosion_map="analysis/erosion_map.vtk" if erosion.is_file() else None,
        title=title, D1=float(geometry.get("D1", 0.05)), D2=float(geometry.get("D2", 0.025)),
        L1=float(geometry.get("L1", 0.4)), dt=float((run.get("dem") or {}).get("dt", 0.0)),
        sample_length=float(params.get("sample_length", 0.0055)), depth_field=f"depth_{depth_model}_um",
        exposure_h=None if exposure is None else float(exposure) / 3600.0)


def _event_table(path: Path) -> pd.DataFrame:
    """An event table in either form (docs/event-tables.md)."""
    return pd.read_parquet(path) if path.suffix == ".parquet" else pd.read_csv(path)


def check_views(views: Sequence[str], inputs: MemberInputs, run_dir: Path) -> None:
    """Every input the chosen views need is there."""
    if "erosion" in views and inputs.erosion_map is None:
        raise RenderError(f"{Path(run_dir) / 'analysis/erosion_map.vtk'}: not found (run the analyze step, or "
                          f"leave out the erosion view: --views flow,wall)")


def write_inputs(run_dir: Path, inputs: MemberInputs, out: Path) -> dict[str, int]:
    """The folded tracks, the contact points and the sample edges into ``out``; returns their counts."""
    run_dir = Path(run_dir)
    frames = []
    for rel in inputs.frames:
        step = int(Path(rel).stem.split("_")[-1])
        frames.append((step * inputs.dt, meshio.read(run_dir / rel)))
    snapshots = _event_table(run_dir / inputs.snapshots) if inputs.snapshots else None
    samples = track_samples(frames, snapshots)
    ids = choose_tracks(samples)
    meshio.write(out / "tracks.vtu", track_mesh(samples, ids), binary=True)
    contacts = first_contact_rows(_event_table(run_dir / inputs.impacts))
    xyz, rz = contact_meshes(contacts)
    meshio.write(out / "contacts.vtu", xyz, binary=True)
    meshio.write(out / "contacts_rz.vtu", rz, binary=True)
    meshio.write(out / "sample.vtu", sample_mesh(inputs.D2 / 2, inputs.sample_length, inputs.L1), binary=True)
    return {"tracks": int(len(ids)), "contacts": int(len(contacts)), "frames": len(frames)}


def views_config(run_dir: Path, inputs: MemberInputs, views: Sequence[str], with_particles: bool = True
                 ) -> dict:
    """Everything contraction_views.py needs, as JSON-able values (paths relative to the run directory)."""
    cams = view_cameras(inputs.D1, inputs.D2, inputs.L1, inputs.sample_length)
    return {"run_dir": str(Path(run_dir).resolve()), "views": list(views), "particles": with_particles,
            "inputs": asdict(inputs), "image_size": list(IMAGE_SIZE), "font_size": FONT_SIZE,
            "layers": {str(k): v for k, v in LAYER_NAMES.items()},
            "cameras": {k: {**asdict(c), "position": c.position} for k, c in cams.items() if k in views}}


def views_script(config: Mapping) -> str:
    """contraction_views.py with the configuration written into it."""
    text = VIEWS_TEMPLATE.read_text()
    return render_text(text, {"config_json": json.dumps(config, indent=1, sort_keys=True)}, str(VIEWS_TEMPLATE))


def _tools() -> None:
    missing = [t for t in ("pvbatch", "Xvfb") if shutil.which(t) is None]
    if missing:
        raise RenderError(f"{' and '.join(missing)} not found on PATH (ParaView and Xvfb: run `make setup`)")


#: pvbatch attempts when it could not open the X server (a new Xvfb each time)
X_ATTEMPTS = 3


def _accepting(number: int, proc: subprocess.Popen, timeout_s: float = 10.0) -> bool:
    """Whether the X server of display ``number`` accepts a connection on its socket within ``timeout_s``."""
    path = f"/tmp/.X11-unix/X{number}"
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and proc.poll() is None:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as probe:
            try:
                probe.connect(path)
                return True
            except OSError:
                time.sleep(0.05)
    return False


@contextmanager
def virtual_display(log: IO[str], timeout_s: float = 30.0) -> Iterator[str]:
    """A private Xvfb X server for pvbatch; yields its DISPLAY once it accepts connections. Xvfb chooses a free
    display number itself and reports it (``-displayfd``), so renders that start at the same time never race
    for one (``xvfb-run -a`` does); the server is stopped when the block ends."""
    read_fd, write_fd = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1920x1080x24", "-nolisten",
                             "tcp"], pass_fds=(write_fd,), stdout=log, stderr=log, stdin=subprocess.DEVNULL,
                            start_new_session=True)
    os.close(write_fd)
    try:
        number = b""
        deadline = time.monotonic() + timeout_s
        while not number.endswith(b"\n"):
            ready, _, _ = select.select([read_fd], [], [], max(deadline - time.monotonic(), 0.0))
            chunk = os.read(read_fd, 16) if ready else b""
            if not chunk:
                raise RenderError(f"Xvfb did not start (exit {proc.poll()}); see {log.name}")
            number += chunk
        if not _accepting(int(number), proc):
            raise RenderError(f"Xvfb on display :{int(number)} accepts no connection (exit {proc.poll()}); "
                              f"see {log.name}")
        yield f":{int(number)}"
    finally:
        os.close(read_fd)
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def run_views(script: Path, out: Path, log: Path) -> None:
    """pvbatch the views script on a private X server, saving the PNGs into ``out``; RenderError with the log's
    last line on failure. pvbatch that could not open its X server ("bad X server connection", seen once in the
    project's CI runs, on a server that had reported its display) is tried again on a new one, X_ATTEMPTS times
    in all."""
    _tools()
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    with open(log, "w") as fh:
        for attempt in range(1, X_ATTEMPTS + 1):
            start = fh.tell()
            with virtual_display(fh) as display:
                fh.flush()
                try:
                    proc = subprocess.run(["pvbatch", str(script), "--save", str(out)], stdout=fh,
                                          stderr=subprocess.STDOUT, env={**env, "DISPLAY": display},
                                          timeout=RENDER_TIMEOUT_S, stdin=subprocess.DEVNULL)
                except subprocess.TimeoutExpired:
                    raise RenderError(f"pvbatch did not finish within {RENDER_TIMEOUT_S} s (log: {log})") from None
            fh.flush()
            no_display = "bad X server connection" in log.read_text(errors="replace")[start:]
            if proc.returncode == 0 or not no_display or attempt == X_ATTEMPTS:
                break
            fh.write(f"render: pvbatch could not open display {display}; again on a new X server "
                     f"(attempt {attempt + 1} of {X_ATTEMPTS})\n")
    if proc.returncode != 0:
        tail = [ln for ln in log.read_text(errors="replace").splitlines() if ln.strip()][-1:] or ["(no output)"]
        raise RenderError(f"pvbatch failed (exit {proc.returncode}): {tail[0].strip()} (log: {log})")


def render_member(run_dir: Path, views: Sequence[str] = VIEWS, out: Path | None = None,
                  depth_model: str = "paper", with_particles: bool = True, final_dir: Path | None = None) -> dict:
    """Render the pictures of one member into ``out`` (default RUN_DIR/render/); written only when every picture
    rendered (a failure leaves what was there before). ``final_dir``: where ``out`` will end up when it is moved
    later (a report's temporary folder), for views.py to find its data. Returns a summary (files, counts, wall
    time)."""
    start = time.monotonic()
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise RenderError(f"{run_dir}: not a directory")
    views = list(dict.fromkeys(views))
    unknown = [v for v in views if v not in VIEWS]
    if unknown or not views:
        raise RenderError(f"--views: unknown view(s) {', '.join(unknown) or '(none given)'}; allowed: "
                          f"{', '.join(VIEWS)}")
    inputs = member_inputs(run_dir, depth_model)
    check_views(views, inputs, run_dir)
    _tools()
    out = Path(out) if out is not None else run_dir / "render"
    # pictures written into the member are a write of the member: one writer at a time (rundir.member_lock);
    # pictures elsewhere only read it
    inside = out.resolve().is_relative_to(run_dir.resolve())
    with member_lock(run_dir, f"contraction render {run_dir}") if inside else contextlib.nullcontext():
        return _render_into(run_dir, views, out, inputs, with_particles, final_dir, start)


def _render_into(run_dir: Path, views: list[str], out: Path, inputs: Any, with_particles: bool,
                 final_dir: Path | None, start: float) -> dict:
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent, prefix=f".{out.name}-") as tmp_name:
        tmp = Path(tmp_name)
        counts = write_inputs(run_dir, inputs, tmp)
        config = views_config(run_dir, inputs, views, with_particles)
        config["data_dir"] = str(Path(final_dir or out).resolve())
        (tmp / "views.py").write_text(views_script(config))
        (tmp / "views.json").write_text(json.dumps(config, indent=1, sort_keys=True))
        log = out.parent / f"log.{out.name}"          # RUN_DIR/log.render by default
        run_views(tmp / "views.py", tmp, log)          # the script reads the data next to it
        missing = [v for v in views if not (tmp / f"{v}.png").is_file()]
        if missing:
            raise RenderError(f"pvbatch wrote no picture for {', '.join(missing)} (log: {log})")
        out.mkdir(exist_ok=True)
        for f in sorted(tmp.iterdir()):
            os.replace(f, out / f.name)
    return {"out": str(out), "views": views, "files": [str(out / f"{v}.png") for v in views], **counts,
            "wall_time_s": time.monotonic() - start}


def try_render(run_dir: Path, out: Path, views: Sequence[str] = VIEWS, final_dir: Path | None = None
               ) -> tuple[dict | None, str]:
    """render_member for a report: (summary, "") or (None, why the pictures could not be made)."""
    try:
        return render_member(run_dir, views, out, final_dir=final_dir), ""
    except (RenderError, OSError, ValueError, KeyError) as exc:
        return None, str(exc)


#: captions of the views in a report
CAPTIONS = {
    "flow": "liquid speed in the axial plane (latest time of the run) and the particle tracks, each drawn at its "
            "radius above the axis",
    "wall": "the reducing wall's inner edge: the mesh in the axial plane, the tracks and the particle centres at "
            "their first contact with the reducing wall (magenta layer I, cyan layer J)",
    "erosion": "the reducing wall seen from upstream, coloured by the erosion depth of the analysis; the green "
               "circles bound the sample region; dots: first contacts",
}
