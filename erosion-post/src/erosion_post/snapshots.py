"""The snapshots table, read a few whole frames at a time.

The interference criterion needs, for each leader impact, one snapshot frame: the latest at or before its onset
(interference.py). A continuous feed writes millions of snapshot rows, so the table is not held in memory: a first
pass reads only its times and ids (the frame times the leaders choose from, the particles it names), then
:meth:`Snapshots.chunks` yields whole frames in time order, each chunk checked like the whole table (every row by
readers.iter_table, the one-row-per-(id, t) key within each frame: a frame is never split between chunks). The DEM
writes its snapshots in time order (docs/event-tables.md); a table that is not is read whole and sorted, with the
same checks.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from erosion_post import readers
from erosion_post.errors import InputError
from erosion_post.interference import (InterferenceParams, Leaders, analyse_pairs, nearest_in_frames,
                                       snapshot_at_or_before, snapshot_tolerance)
from erosion_post.readers import SNAPSHOTS, check_keys, iter_table, read_table, row_locator


def distinct(values: np.ndarray) -> np.ndarray:
    """The sorted distinct values (np.unique by sorting: numpy's hashing unique takes seconds for millions of ids)."""
    ordered = np.sort(np.asarray(values), kind="stable")
    if ordered.size == 0:
        return ordered
    return ordered[np.concatenate(([True], ordered[1:] != ordered[:-1]))]


@dataclass(frozen=True)
class Snapshots:
    """The snapshot frames of one run: their times and ids up front, their rows chunk by chunk."""

    #: the sorted unique snapshot times of the whole table (s)
    times: np.ndarray
    #: the sorted unique particle ids the table holds
    ids: np.ndarray
    #: the number of rows
    rows: int
    _chunks: Callable[[], Iterator[pd.DataFrame]]
    #: a table recorded near the impacts only (Selection), else None: the whole of what the recorder wrote
    selection: Selection | None = None

    def tolerance(self, declared_interval: float | None) -> float:
        """The default snapshot tolerance (interference.snapshot_tolerance) of the table as recorded."""
        if declared_interval is None and self.selection is not None:
            return self.selection.frame_spacing_s
        return snapshot_tolerance(self.times, declared_interval)

    def chunks(self) -> Iterator[pd.DataFrame]:
        """The table in time order, in chunks of whole frames."""
        return self._chunks()


@dataclass(frozen=True)
class Selection:
    """What a table kept near the impacts holds (docs/event-tables.md), in its Parquet metadata: of each
    reducing-wall impact's frame (the latest at or before its onset) the ``neighbours`` + 1 rows of each layer
    nearest to the impact point, which is all the interference criterion reads at up to ``neighbours`` candidates
    per leader; and the two figures of the whole table the analysis also reads."""

    neighbours: int
    #: rows the recorder wrote
    rows_recorded: int
    #: the median spacing of the recorded frame times (the default tolerance when run.json declares none)
    frame_spacing_s: float
    #: the particles the three tables name together (the released count when run.json has none)
    particles_named: int

    KEY = b"erosion_post.snapshots"

    def metadata(self) -> dict[bytes, bytes]:
        return {self.KEY: json.dumps(dataclasses.asdict(self)).encode()}

    @classmethod
    def of(cls, path: Path) -> Selection | None:
        """The selection a Parquet snapshot table records, None for a whole one (and for CSV)."""
        if path.suffix != ".parquet":
            return None
        import pyarrow.parquet as pq

        meta = pq.read_schema(path).metadata or {}
        if cls.KEY not in meta:
            return None
        return cls(**json.loads(meta[cls.KEY]))


def chosen_frames(times: np.ndarray, t_on: np.ndarray) -> np.ndarray:
    """The time of the latest frame at or before each onset (NaN before the first): the frame each impact would
    pair in at any tolerance (interference.snapshot_at_or_before with an unbounded tolerance)."""
    frame = snapshot_at_or_before(times, t_on, np.inf)
    return np.where(frame >= 0, times[np.maximum(frame, 0)], np.nan)


def near_impacts(chunk: pd.DataFrame, frame_time: np.ndarray, x: np.ndarray, neighbours: int) -> np.ndarray:
    """Which rows of ``chunk`` (whole frames) are among the ``neighbours`` + 1 nearest of their layer to an impact
    point ``x`` whose chosen frame (``frame_time``) is theirs."""
    t = chunk["t"].to_numpy(dtype=float)
    keep = np.zeros(len(chunk), dtype=bool)
    sel = np.flatnonzero((frame_time >= t[0]) & (frame_time <= t[-1]))
    if sel.size == 0:
        return keep
    times, frame_of_row = np.unique(t, return_inverse=True)
    frame_of_impact = np.searchsorted(times, frame_time[sel])
    present = frame_of_impact < times.size
    present[present] &= times[frame_of_impact[present]] == frame_time[sel][present]
    sel, frame_of_impact = sel[present], frame_of_impact[present]
    xyz = chunk[["x", "y", "z"]].to_numpy(dtype=float)
    layers = chunk["layer"].to_numpy()
    for layer in distinct(layers.astype(str)):
        rows = np.flatnonzero(layers == layer)
        pos = nearest_in_frames(xyz[rows], frame_of_row[rows], x[sel], frame_of_impact, neighbours + 1)
        keep[rows[pos[pos < rows.size]]] = True
    return keep


def snapshots_in_memory(frame: pd.DataFrame) -> Snapshots:
    """A frame already read (and checked) as Snapshots: one chunk, in time order."""
    ordered = frame.sort_values("t", kind="stable")
    return Snapshots(times=distinct(ordered["t"].to_numpy(dtype=float)), ids=distinct(ordered["id"].to_numpy()),
                     rows=len(ordered), _chunks=lambda: iter([ordered]))


def open_snapshots(path: Path | str, chunk_rows: int | None = None) -> Snapshots:
    """The snapshots of ``path`` (CSV or Parquet) in bounded memory: a first pass over t and id, then chunks."""
    path = Path(path)
    chunk_rows = chunk_rows or readers.CHUNK_ROWS
    times: list[np.ndarray] = []
    ids: list[np.ndarray] = []
    rows = 0
    previous = -np.inf
    ordered = True
    for part in iter_table(path, SNAPSHOTS, columns=("t", "id"), chunk_rows=chunk_rows):
        t = part["t"].to_numpy(dtype=float)
        if t.size:
            ordered &= bool(t[0] >= previous) and bool(np.all(np.diff(t) >= 0))
            previous = float(t[-1])
        times.append(distinct(t))
        ids.append(distinct(part["id"].to_numpy()))
        rows += len(part)
    selection = Selection.of(path)
    if not ordered:
        return dataclasses.replace(snapshots_in_memory(read_table(path, SNAPSHOTS)), selection=selection)
    return Snapshots(times=distinct(np.concatenate(times)) if times else np.zeros(0),
                     ids=distinct(np.concatenate(ids)) if ids else np.zeros(0, dtype=np.int64), rows=rows,
                     _chunks=lambda: whole_frames(path, chunk_rows), selection=selection)


class NotInTimeOrder(Exception):
    """The snapshot table's times decrease somewhere (whole_frames cannot stream it)."""


def whole_frames(path: Path, chunk_rows: int | None = None,
                 columns: tuple[str, ...] | None = None) -> Iterator[pd.DataFrame]:
    """The checked table in chunks of whole frames: the last frame of a chunk waits for the rest of it in the
    next, and each chunk's keys are checked (a repeated (id, t) lies within one frame). Raises NotInTimeOrder
    when a time is below the one before it."""
    where = row_locator(path)
    carry: pd.DataFrame | None = None
    previous = -np.inf
    for part in iter_table(path, SNAPSHOTS, columns=columns, chunk_rows=chunk_rows or readers.CHUNK_ROWS):
        t = part["t"].to_numpy(dtype=float)
        if t.size == 0:
            continue
        if t[0] < previous or np.any(np.diff(t) < 0):
            raise NotInTimeOrder(str(path))
        previous = float(t[-1])
        if carry is not None and len(carry):
            part = pd.concat([carry, part])
            t = part["t"].to_numpy(dtype=float)
        cut = int(np.searchsorted(t, t[-1], side="left"))
        ready, carry = part.iloc[:cut], part.iloc[cut:]
        if len(ready):
            check_keys(path, ready, SNAPSHOTS, lambda i, f=ready: where(int(f.index[i])))
            yield ready
    if carry is not None and len(carry):
        check_keys(path, carry, SNAPSHOTS, lambda i, f=carry: where(int(f.index[i])))
        yield carry


def read_optional_snapshots(path: Path | str, chunk_rows: int | None = None) -> tuple[Snapshots | None, str | None]:
    """Like readers.read_optional_table: ``(None, reason)`` for an absent, zero-byte or row-less table."""
    path = Path(path)
    if not path.exists():
        return None, f"{path.name} absent"
    if path.is_file() and path.stat().st_size == 0:
        return None, f"{path.name} empty"
    snaps = open_snapshots(path, chunk_rows)
    if snaps.rows == 0:
        return None, f"{path.name} has no rows"
    return snaps, None


def analyse_pairs_by_frames(
    leaders: Leaders, snapshots: Snapshots | None, follow_layer: str, params: InterferenceParams,
    declared_interval: float | None = None,
) -> tuple[pd.DataFrame, dict[str, float | int]]:
    """analyse_pairs over a snapshot table read a few frames at a time: each leader is paired in the chunk that
    holds its frame (the latest at or before its onset, within the tolerance, among all the table's times), so the
    result is the whole table's and the memory that of one chunk."""
    if snapshots is None:
        return analyse_pairs(leaders, None, None, params, declared_interval)
    if snapshots.selection is not None and params.neighbours > snapshots.selection.neighbours:
        raise InputError(f"parameter neighbours={params.neighbours} is out of range for a snapshot table kept near "
                         f"the impacts with {snapshots.selection.neighbours} neighbours; allowed: <= "
                         f"{snapshots.selection.neighbours} (or convert the recorded CSV again with more)")
    tol = params.snapshot_tolerance if params.snapshot_tolerance is not None else \
        snapshots.tolerance(declared_interval)
    params = dataclasses.replace(params, snapshot_tolerance=tol)
    frame = snapshot_at_or_before(snapshots.times, leaders.t_on, tol)
    frame_time = np.where(frame >= 0, snapshots.times[np.maximum(frame, 0)], np.nan)
    pairs, stats = analyse_pairs(leaders, None, None, params, declared_interval)   # every leader without a pair
    stats.update(with_snapshot=int((frame >= 0).sum()), with_partner=0, tolerance_s=tol)
    parts = []
    for chunk in snapshots.chunks():
        t = chunk["t"].to_numpy(dtype=float)
        sel = np.flatnonzero((frame_time >= t[0]) & (frame_time <= t[-1]))
        if sel.size == 0:
            continue
        part, found = analyse_pairs(leaders.subset(sel), chunk, chunk["layer"].to_numpy() == follow_layer, params,
                                    declared_interval)
        stats["with_partner"] += found["with_partner"]
        parts.append(part.set_axis(sel))
    if not parts:
        return pairs, stats
    done = np.concatenate([p.index.to_numpy() for p in parts])
    rest = pairs.drop(index=done)
    return pd.concat([*parts, rest]).sort_index(), stats
