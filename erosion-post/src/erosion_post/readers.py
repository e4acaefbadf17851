"""Schema-checked readers for the event tables (impacts, collisions, snapshots) and run.json.

The contract is ``docs/event-tables.md`` of the repository: CSV with one header line, SI units, one row per
event; extra columns are allowed. Every defect is reported as one :class:`InputError` line naming
the file, the line (the header is line 1) and the column.
"""

from __future__ import annotations

import io
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from erosion_post.errors import InputError

LAYERS = ("I", "J", "F")


#: the largest speed (m/s) an event table may hold: far above any liquid-driven particle (the paper's jets are
#: < 10 m/s), far below the 1e300 of a corrupted value
MAX_SPEED = 1.0e3


@dataclass(frozen=True)
class TableSchema:
    """Required columns of one event table, by kind, and the checks of their values."""

    name: str
    floats: tuple[str, ...]
    ints: tuple[str, ...] = ()
    layers: tuple[str, ...] = ()
    strings: tuple[str, ...] = ()
    times: tuple[str, ...] = ()                  # >= 0 s
    speeds: tuple[str, ...] = ()                 # velocity components, |v| <= MAX_SPEED
    interval: tuple[str, str] | None = None      # (start, end): end >= start
    key: tuple[str, ...] = ()                    # one row per key: a repeated key is the same event twice
    #: the events of one group (e.g. a particle and a wall) cannot overlap in time (needs ``interval``)
    disjoint: tuple[str, ...] = ()
    #: every column of the table in the order the DEM writes it (the required ones above and the rest)
    written: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        extra = set(self.columns) - set(self.written)
        if self.written and extra:
            raise AssertionError(f"{self.name}: required columns not in the written table: {sorted(extra)}")

    @property
    def columns(self) -> tuple[str, ...]:
        return self.ints + self.layers + self.strings + self.floats


def _xyz(prefix: str, suffix: str = "") -> tuple[str, ...]:
    return tuple(f"{prefix}{axis}{suffix}" for axis in "xyz")


#: the contact-phase columns of impacts.csv (docs/event-tables.md): the state at the end of the first normal
#: bounce, the position at the end, the liquid's impulse until the bounce end and over the contact, the slide path
CONTACT_PHASE_COLUMNS = (("t_b",) + _xyz("v", "_b") + _xyz("w", "_b") + ("x_off", "y_off", "z_off")
                         + tuple(f"J{a}_b" for a in "xyz") + tuple(f"J{a}" for a in "xyz") + ("path", "complete"))

#: The event tables' columns in the order the DEM's recorders write them (coupling/src/demCore/impactRecorder.C,
#: collisionRecorder.C, snapshotWriter): the one declaration of the tables' layout (docs/event-tables.md). The
#: readers require the typed subset of each schema; tests/fixtures/eventgen.py writes exactly these columns; and
#: tests/dem/test_event_columns.py checks the C++ writers' headers against them.
IMPACT_COLUMNS = (("id", "layer", "wall", "tri", "t_on", "t_off", "x", "y", "z") + _xyz("v", "_in") + _xyz("v", "_out")
                  + _xyz("w", "_in") + _xyz("w", "_out") + ("nx", "ny", "nz", "step_on", "step_off", "complete",
                                                            "step_b", "t_b") + _xyz("v", "_b") + _xyz("w", "_b")
                  + ("x_off", "y_off", "z_off") + tuple(f"J{a}_b" for a in "xyz") + tuple(f"J{a}" for a in "xyz")
                  + ("path",))
COLLISION_COLUMNS = (("id_i", "id_j", "layer_i", "layer_j", "t_on", "t_off", "xi", "yi", "zi", "xj", "yj", "zj")
                     + tuple(f"{q}{a}{p}_{s}" for q in ("v", "w") for s in ("in", "out") for p in ("i", "j")
                             for a in "xyz")
                     + ("nx", "ny", "nz", "vn_in", "vn_out", "step_on", "step_off", "complete"))
SNAPSHOT_COLUMNS = ("t", "id", "layer", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "step")

IMPACTS = TableSchema(
    name="impacts",
    ints=("id", "tri"),
    layers=("layer",),
    strings=("wall",),
    floats=("t_on", "t_off", "x", "y", "z")
    + _xyz("v", "_in") + _xyz("v", "_out") + _xyz("w", "_in") + _xyz("w", "_out")
    + ("nx", "ny", "nz") + CONTACT_PHASE_COLUMNS,
    times=("t_on", "t_off", "t_b"), speeds=_xyz("v", "_in") + _xyz("v", "_out") + _xyz("v", "_b"),
    interval=("t_on", "t_off"), key=("id", "wall", "t_on"), disjoint=("id", "wall"), written=IMPACT_COLUMNS,
)

COLLISIONS = TableSchema(
    name="collisions",
    ints=("id_i", "id_j"),
    layers=("layer_i", "layer_j"),
    floats=("t_on", "t_off", "xi", "yi", "zi", "xj", "yj", "zj")
    + tuple(f"{q}{a}{p}_{s}" for q in ("v", "w") for s in ("in", "out") for p in ("i", "j") for a in "xyz")
    + ("nx", "ny", "nz"),
    times=("t_on", "t_off"), interval=("t_on", "t_off"), key=("id_i", "id_j", "t_on"),
    speeds=tuple(f"v{a}{p}_{s}" for s in ("in", "out") for p in ("i", "j") for a in "xyz"),
    written=COLLISION_COLUMNS,
)

SNAPSHOTS = TableSchema(
    name="snapshots",
    ints=("id",),
    layers=("layer",),
    floats=("t", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"),
    times=("t",), speeds=("vx", "vy", "vz"), key=("id", "t"), written=SNAPSHOT_COLUMNS,
)

MEASURED_PROFILE = TableSchema(name="measured profile", floats=("L_mm", "depth_um"), key=("L_mm",))

_FIELDS_MSG = re.compile(r"Expected (\d+) fields in line (\d+), saw (\d+)")


def read_table(path: Path | str, schema: TableSchema, *, require_final_newline: bool = True) -> pd.DataFrame:
    """Read one CSV table and check it against ``schema``.

    Raises InputError for a missing or empty file, a missing column, a line with the wrong number
    of fields, a truncated last line (no end-of-line when ``require_final_newline``), a
    non-numeric or missing value in a numeric column, a non-integer id, an unknown layer name.
    """
    path = Path(path)
    data = _read_bytes(path)
    header = _check_header(path, data, schema)
    if require_final_newline and not data.endswith(b"\n"):
        last = data.count(b"\n") + 1
        raise InputError(f"{path}: line {last}: truncated last line (file does not end with a newline)")
    dtypes: dict[str, object] = {c: np.float64 for c in schema.floats + schema.ints}
    dtypes.update({c: str for c in schema.layers + schema.strings})
    try:
        frame = _parse(data, dtypes)
    except pd.errors.ParserError as exc:
        raise _field_count_error(path, header, str(exc)) from None
    except (ValueError, TypeError):
        frame = _diagnose_non_numeric(path, data, schema)
    if frame.empty:
        return frame.astype({c: np.int64 for c in schema.ints})
    _check_missing(path, data, frame, schema, len(header))
    for col in schema.ints:
        values = frame[col].to_numpy()
        bad = np.flatnonzero(values != np.round(values))
        if bad.size:
            raise InputError(f"{path}: line {bad[0] + 2}, column '{col}': {values[bad[0]]:g} is not an integer")
        frame[col] = values.astype(np.int64)
    for col in schema.layers:
        ok = frame[col].isin(LAYERS).to_numpy()
        if not ok.all():
            row = int(np.flatnonzero(~ok)[0])
            raise InputError(
                f"{path}: line {row + 2}, column '{col}': unknown layer {frame[col].iloc[row]!r}; allowed: I, J, F"
            )
    _check_values(path, frame, schema)
    return frame


def _first(mask: np.ndarray) -> int | None:
    hits = np.flatnonzero(mask)
    return int(hits[0]) if hits.size else None


def _check_values(path: Path, frame: pd.DataFrame, schema: TableSchema) -> None:
    """Finite numbers, times >= 0, an end not before its start, speeds below MAX_SPEED, one row per event."""
    for col in schema.floats:
        row = _first(~np.isfinite(frame[col].to_numpy()))
        if row is not None:
            raise InputError(f"{path}: line {row + 2}, column '{col}': {frame[col].iloc[row]} is not a finite number")
    for col in schema.times:
        row = _first(frame[col].to_numpy() < 0)
        if row is not None:
            raise InputError(f"{path}: line {row + 2}, column '{col}': negative time {frame[col].iloc[row]:g} s; "
                             "allowed: >= 0")
    for col in schema.speeds:
        row = _first(np.abs(frame[col].to_numpy()) > MAX_SPEED)
        if row is not None:
            raise InputError(f"{path}: line {row + 2}, column '{col}': {frame[col].iloc[row]:g} m/s is not a "
                             f"physical velocity; allowed: |v| <= {MAX_SPEED:g} m/s")
    if schema.interval is not None:
        start, end = schema.interval
        row = _first(frame[end].to_numpy() < frame[start].to_numpy())
        if row is not None:
            raise InputError(f"{path}: line {row + 2}: '{end}' {frame[end].iloc[row]:g} s is before '{start}' "
                             f"{frame[start].iloc[row]:g} s")
    if schema.key:
        dup = frame.duplicated(list(schema.key), keep=False).to_numpy()
        if dup.any():
            rows = np.flatnonzero(dup)
            first = frame.iloc[rows[0]]
            same = [int(r) + 2 for r in rows if (frame.iloc[r][list(schema.key)] == first[list(schema.key)]).all()]
            what = ", ".join(f"{k} {first[k]}" for k in schema.key)
            raise InputError(f"{path}: lines {same[0]} and {same[1]}: the same {schema.name} row twice ({what})")
    if schema.disjoint and schema.interval is not None and len(frame) > 1:
        start, end = schema.interval
        order = frame.sort_values([*schema.disjoint, start], kind="stable")
        same_group = np.ones(len(order) - 1, dtype=bool)
        for col in schema.disjoint:
            values = order[col].to_numpy()
            same_group &= values[1:] == values[:-1]
        overlap = same_group & (order[start].to_numpy()[1:] < order[end].to_numpy()[:-1])
        k = _first(overlap)
        if k is not None:
            a, b = order.iloc[k], order.iloc[k + 1]
            who = ", ".join(f"{c} {a[c]}" for c in schema.disjoint)
            raise InputError(f"{path}: lines {order.index[k] + 2} and {order.index[k + 1] + 2}: overlapping contacts "
                             f"of {who} ({start} {b[start]:g} s before the {end} {a[end]:g} s of the contact from "
                             f"{a[start]:g} s)")


def read_optional_table(path: Path | str, schema: TableSchema) -> tuple[pd.DataFrame | None, str | None]:
    """Read a table that may legitimately be absent or empty.

    Returns ``(frame, None)`` when there are rows, ``(None, reason)`` when the file is absent, has
    zero bytes or only a header line. A file that is present and malformed raises InputError.
    """
    path = Path(path)
    if not path.exists():
        return None, f"{path.name} absent"
    if path.stat().st_size == 0:
        return None, f"{path.name} empty"
    frame = read_table(path, schema)
    if frame.empty:
        return None, f"{path.name} has no rows"
    return frame, None


def _read_bytes(path: Path) -> bytes:
    if not path.exists():
        raise InputError(f"{path}: file not found")
    if not path.is_file():
        raise InputError(f"{path}: not a regular file")
    data = path.read_bytes()
    if not data.strip():
        raise InputError(f"{path}: empty file (no header line)")
    return data


def _check_header(path: Path, data: bytes, schema: TableSchema) -> list[str]:
    first = data.split(b"\n", 1)[0].decode("utf-8", errors="replace").strip().lstrip("\ufeff")
    header = [name.strip() for name in first.split(",")]
    missing = [c for c in schema.columns if c not in header]
    if missing:
        listed = ", ".join(f"'{c}'" for c in missing[:6]) + (f" and {len(missing) - 6} more" if len(missing) > 6 else "")
        hint = ""
        if schema is IMPACTS and set(missing) <= set(CONTACT_PHASE_COLUMNS):
            hint = (" (a table recorded before the contact phases were: run the member's coupled step again, e.g. "
                    "delete DEM/post/impacts.csv and rerun contraction member)")
        raise InputError(f"{path}: line 1: missing column(s) {listed} in the {schema.name} header{hint}")
    dupes = sorted({c for c in header if header.count(c) > 1})
    if dupes:
        raise InputError(f"{path}: line 1: duplicate column(s) {', '.join(dupes)}")
    return header


def _parse(data: bytes, dtypes: dict[str, object]) -> pd.DataFrame:
    return pd.read_csv(
        io.BytesIO(data), dtype=dtypes, skip_blank_lines=False, skipinitialspace=True, engine="c"
    )


def _field_count_error(path: Path, header: list[str], message: str) -> InputError:
    match = _FIELDS_MSG.search(message)
    if match:
        expected, line, seen = match.groups()
        return InputError(f"{path}: line {line}: {seen} fields, the header has {expected}")
    return InputError(f"{path}: cannot parse CSV: {message.strip().splitlines()[-1]}")


def _diagnose_non_numeric(path: Path, data: bytes, schema: TableSchema) -> pd.DataFrame:
    """Slow path after a fast parse failed: find the first cell that is not a number."""
    text_types = {c: str for c in schema.columns}
    raw = _parse(data, text_types)
    for col in schema.floats + schema.ints:
        values = pd.to_numeric(raw[col], errors="coerce")
        bad = values.isna().to_numpy() & raw[col].notna().to_numpy()
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise InputError(f"{path}: line {row + 2}, column '{col}': {raw[col].iloc[row]!r} is not a number")
        raw[col] = values.astype(np.float64)
    return raw


def _check_missing(path: Path, data: bytes, frame: pd.DataFrame, schema: TableSchema, n_header: int) -> None:
    required = list(schema.columns)
    missing = frame[required].isna().to_numpy()
    if not missing.any():
        return
    rows, cols = np.nonzero(missing)
    row, col = int(rows[0]), required[int(cols[0])]
    line_no = row + 2
    line = _line_text(data, line_no)
    if not line.strip():
        raise InputError(f"{path}: line {line_no}: empty line")
    n_fields = len(line.split(","))
    if n_fields < n_header:
        raise InputError(f"{path}: line {line_no}: {n_fields} fields, the header has {n_header} (truncated line?)")
    raise InputError(f"{path}: line {line_no}, column '{col}': missing or NaN value")


def _line_text(data: bytes, line_no: int) -> str:
    lines = data.split(b"\n", line_no)
    return lines[line_no - 1].decode("utf-8", errors="replace") if len(lines) >= line_no else ""
