"""The particles and walls of a DEM or coupled run as VTK that ParaView opens as one time series (and meshio reads).

LIGGGHTS dumps the particles every ``dem.vtk_every`` DEM steps as text, ``DEM/post/vtk/particles_<step>.dump``
(liggghts-input/contraction/output.in: id, type, position, velocity, radius, the force of the wall meshes); after
the run each frame becomes ``particles_<step>.vtu`` (one vertex per particle; point data ``id``, ``type`` (2 = layer
I, 3 = layer J, 4 = feed F), ``radius``, ``velocity``, ``speed``, ``wall_force``, ``wall_contact`` (1 while the
particle touches a wall mesh)), ``particles.pvd`` lists the frames with their times (step x dem.dt), and
``walls.vtu`` holds the wall meshes once (cell data ``wall``: 0 upstream, 1 reducing, 2 downstream wall)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np
import pandas as pd
from erosion_post.wall_loss import read_wall_mesh

from ..casegen.mesh import WALLS
from ..files import atomic_path

DUMP = re.compile(r"particles_(\d+)\.dump")
FRAME = re.compile(r"particles_(\d+)\.vtu")


def read_dump(path: Path) -> tuple[int, pd.DataFrame]:
    """(step, atoms by column name) of one LIGGGHTS text dump frame."""
    with open(path) as fh:
        head = [fh.readline() for _ in range(9)]
    if not head[0].startswith("ITEM: TIMESTEP") or not head[8].startswith("ITEM: ATOMS"):
        raise ValueError(f"{path}: not a LIGGGHTS custom dump frame")
    names = head[8].split()[2:]
    atoms = pd.read_csv(path, sep=r"\s+", skiprows=9, header=None, names=names)
    return int(head[1]), atoms


def particle_mesh(atoms: pd.DataFrame) -> meshio.Mesh:
    """One vertex per particle with its data (see the module docstring)."""
    n = len(atoms)
    velocity = atoms[["vx", "vy", "vz"]].to_numpy(float)
    force = atoms[["f_force_walls[1]", "f_force_walls[2]", "f_force_walls[3]"]].to_numpy(float)
    return meshio.Mesh(
        atoms[["x", "y", "z"]].to_numpy(float), [("vertex", np.arange(n).reshape(-1, 1))],
        point_data={"id": atoms["id"].to_numpy(np.int64), "type": atoms["type"].to_numpy(np.int64),
                    "radius": atoms["radius"].to_numpy(float), "velocity": velocity,
                    "speed": np.linalg.norm(velocity, axis=1), "wall_force": force,
                    "wall_contact": (np.linalg.norm(force, axis=1) > 0).astype(np.int64)})


def convert_particle_dumps(vtk_dir: Path) -> list[Path]:
    """Each particles_<step>.dump -> particles_<step>.vtu (the dump removed once converted); returns the new
    frames."""
    written = []
    for dump in sorted(Path(vtk_dir).glob("particles_*.dump")):
        if not DUMP.fullmatch(dump.name):
            continue
        step, atoms = read_dump(dump)
        out = dump.with_name(f"particles_{step}.vtu")
        with atomic_path(out, suffix=".vtu") as tmp:
            meshio.write(tmp, particle_mesh(atoms), binary=True)
        dump.unlink()
        written.append(out)
    return written


def particle_frames(vtk_dir: Path) -> list[tuple[int, Path]]:
    """(DEM step, file) of every particle frame in vtk_dir, by step."""
    found = [(int(m.group(1)), p) for p in Path(vtk_dir).glob("particles_*.vtu") if (m := FRAME.fullmatch(p.name))]
    return sorted(found)


def write_particle_series(vtk_dir: Path, dt: float) -> Path | None:
    """vtk_dir/particles.pvd over the frames present (None when there is none)."""
    frames = particle_frames(vtk_dir)
    if not frames:
        return None
    root = ET.Element("VTKFile", type="Collection", version="0.1")
    collection = ET.SubElement(root, "Collection")
    for step, path in frames:
        ET.SubElement(collection, "DataSet", timestep=repr(step * dt), part="0", file=path.name)
    out = Path(vtk_dir) / "particles.pvd"
    with atomic_path(out) as tmp:
        ET.ElementTree(root).write(tmp, xml_declaration=True, encoding="utf-8")
    return out


def write_walls(meshes_dir: Path, vtk_dir: Path) -> Path:
    """The DEM's wall meshes (the STLs LIGGGHTS reads) as one vtk_dir/walls.vtu."""
    points, cells, wall = [], [], []
    offset = 0
    for k, name in enumerate(WALLS):
        # erosion-post's STL reader: meshio's binary test warns (harmlessly) on every ASCII STL, which it silences
        pts, tri = read_wall_mesh(str(Path(meshes_dir) / f"{name}.stl"))
        points.append(pts)
        cells.append(tri + offset)
        wall.append(np.full(len(tri), k, dtype=np.int64))
        offset += len(pts)
    mesh = meshio.Mesh(np.vstack(points), [("triangle", np.vstack(cells))],
                       cell_data={"wall": [np.concatenate(wall)]})
    out = Path(vtk_dir) / "walls.vtu"
    with atomic_path(out, suffix=".vtu") as tmp:
        meshio.write(tmp, mesh, binary=True)
    return out


def finish_vtk(dem_dir: Path, dt: float) -> Path | None:
    """After a run: frames converted, the series file and the walls written; returns the series file."""
    vtk_dir = Path(dem_dir) / "post" / "vtk"
    vtk_dir.mkdir(parents=True, exist_ok=True)
    convert_particle_dumps(vtk_dir)
    write_walls(Path(dem_dir) / "meshes", vtk_dir)
    return write_particle_series(vtk_dir, dt)
