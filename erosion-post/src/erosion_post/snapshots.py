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

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from erosion_post import readers
from erosion_post.readers import SNAPSHOTS, check_keys, iter_table, read_table, row_locator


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

    def chunks(self) -> Iterator[pd.DataFrame]:
        """The table in time order, in chunks of whole frames."""
        return self._chunks()

    def frame(self) -> pd.DataFrame:
        """The whole table in memory (small tables, tests and figures)."""
        parts = list(self.chunks())
        return pd.concat(parts) if parts else pd.DataFrame(columns=list(SNAPSHOTS.columns))


def snapshots_in_memory(frame: pd.DataFrame) -> Snapshots:
    """A frame already read (and checked) as Snapshots: one chunk, in time order."""
    ordered = frame.sort_values("t", kind="stable")
    return Snapshots(times=np.unique(ordered["t"].to_numpy(dtype=float)), ids=np.unique(ordered["id"].to_numpy()),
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
        times.append(np.unique(t))
        ids.append(np.unique(part["id"].to_numpy()))
        rows += len(part)
    if not ordered:
        return snapshots_in_memory(read_table(path, SNAPSHOTS))
    return Snapshots(times=np.unique(np.concatenate(times)) if times else np.zeros(0),
                     ids=np.unique(np.concatenate(ids)) if ids else np.zeros(0, dtype=np.int64), rows=rows,
                     _chunks=lambda: whole_frames(path, chunk_rows))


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
