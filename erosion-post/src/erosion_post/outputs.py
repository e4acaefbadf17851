"""Atomic output: every file is written to a temporary file in its target directory and only
moved into place (os.replace) after all files of the batch were produced successfully."""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from erosion_post.errors import InputError

Writer = Callable[[Path], None]


@dataclass
class OutputBatch:
    """A set of output files that appear together or not at all."""

    writers: dict[Path, Writer] = field(default_factory=dict)
    #: outputs of an earlier run of the command that this one does not produce: removed once the batch is in
    #: place, so that no stale file passes for this run's (e.g. an erosion map without the STL now)
    removals: list[Path] = field(default_factory=list)

    def add(self, path: Path, writer: Writer) -> None:
        self.writers[Path(path)] = writer

    def remove(self, path: Path) -> None:
        self.removals.append(Path(path))

    def add_csv(self, path: Path, frame: pd.DataFrame) -> None:
        self.add(path, lambda tmp: frame.to_csv(tmp, index=False, float_format="%.9g", lineterminator="\n"))

    def add_text(self, path: Path, text: str) -> None:
        self.add(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))

    def add_json(self, path: Path, payload: object) -> None:
        self.add_text(path, strict_json_text(payload))

    def paths(self) -> list[Path]:
        return list(self.writers)

    def commit(self) -> list[Path]:
        """Write all temporaries, then move them into place; on any failure remove them all. The files get the
        mode the umask gives a new file (mkstemp's own 0600 is not kept)."""
        for target in self.writers:
            _check_target(target)
        temps: list[tuple[Path, Path]] = []
        created_dirs: list[Path] = []
        mode = 0o666 & ~_umask()
        try:
            for target, writer in self.writers.items():
                created_dirs.extend(_make_parents(target.parent))
                fd, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
                os.close(fd)
                tmp = Path(name)
                temps.append((tmp, target))
                writer(tmp)
                os.chmod(tmp, mode)
        except BaseException as exc:
            for tmp, _ in temps:
                tmp.unlink(missing_ok=True)
            for directory in reversed(created_dirs):
                _remove_if_empty(directory)
            if isinstance(exc, OSError):
                where = temps[-1][1] if temps else next(iter(self.writers), "output")
                raise InputError(f"{where}: cannot write ({exc.strerror or exc})") from None
            raise
        for tmp, target in temps:
            os.replace(tmp, target)
        for stale in self.removals:
            if stale not in self.writers:
                stale.unlink(missing_ok=True)
        return [target for _, target in temps]


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


def check_writable(targets: Iterable[Path]) -> None:
    """Before any work: every output path is usable (see _check_target); raises InputError naming the first
    that is not, so that a command fails in one line without having computed anything."""
    for target in targets:
        _check_target(Path(target))


def _check_target(target: Path) -> None:
    """An output's path is usable: no file where a folder or the output goes, the nearest folder writable."""
    if target.is_dir():
        raise InputError(f"{target}: is a directory, where an output file goes")
    probe = target.parent
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir():
        raise InputError(f"{probe}: exists and is not a directory (needed for {target})")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise InputError(f"{probe}: not writable (needed for {target})")


def _make_parents(directory: Path) -> list[Path]:
    missing: list[Path] = []
    probe = directory
    while not probe.exists():
        missing.append(probe)
        probe = probe.parent
    directory.mkdir(parents=True, exist_ok=True)
    return list(reversed(missing))


def _remove_if_empty(directory: Path) -> None:
    try:
        directory.rmdir()
    except OSError:
        pass


def strict_values(value: object) -> object:
    """``value`` with every number a JSON number: NaN and infinities (not JSON: strict parsers refuse the
    ``NaN`` / ``Infinity`` Python writes) become null, numpy scalars and arrays plain Python."""
    if isinstance(value, dict):
        return {k: strict_values(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict_values(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return strict_values(value.tolist())          # numpy scalar or array
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return value


def strict_json_text(payload: object) -> str:
    """Strict JSON text of ``payload`` (strict_values), indented, keys sorted, with a final newline."""
    return json.dumps(strict_values(payload), indent=2, sort_keys=True, default=_json_default, allow_nan=False) + "\n"


def _json_default(value: object) -> object:
    if hasattr(value, "item"):
        return value.item()  # numpy scalar
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, Iterable):
        return list(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")
