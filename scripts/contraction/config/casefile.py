"""The primitives of a case file that every section parser shares: the one-line :class:`CaseError`, typed and
range-checked access to one TOML table (:class:`Section`), and the contraction's :class:`Geometry`, which the
mesh and DEM sections both depend on. ``caseconfig`` (the case) and ``demconfig`` (its DEM sections) import them
from here, so neither imports the other's internals."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping


class CaseError(ValueError):
    """A case parameter is missing, malformed or out of range (one-line message)."""


@dataclass(frozen=True)
class Geometry:
    """Sudden contraction: upstream pipe D1 x L1, reducing wall at z = L1, downstream pipe D2 x L2 (m)."""

    D1: float = 0.050
    D2: float = 0.025
    L1: float = 0.400
    L2: float = 0.200

    @property
    def z_step(self) -> float:
        return self.L1

    @property
    def length(self) -> float:
        return self.L1 + self.L2


class Section:
    """Typed access to one table of the case file with range checks and unknown-key detection."""

    def __init__(self, source: str, name: str, table: Mapping[str, Any], allowed: set[str]):
        self.source, self.name, self.table = source, name, table
        unknown = sorted(set(table) - allowed)
        if unknown:
            raise CaseError(f"{source}: unknown parameter {name}.{unknown[0]}; allowed: {', '.join(sorted(allowed))}")

    def _where(self, key: str) -> str:
        return f"{self.source}: {self.name}.{key}"

    def number(self, key: str, default: float | None, *, lo: float | None = None, hi: float | None = None,
               lo_open: bool = True, hi_open: bool = False) -> float:
        value = self.table.get(key, default)
        if value is None:
            raise CaseError(f"{self._where(key)} is missing")
        if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 1e300:
            raise CaseError(f"{self._where(key)} = {str(value)[:12]}... ({len(str(value))} digits) is not a finite "
                            "number")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise CaseError(f"{self._where(key)} = {value!r} is not a finite number")
        bad_lo = lo is not None and (value <= lo if lo_open else value < lo)
        bad_hi = hi is not None and (value >= hi if hi_open else value > hi)
        if bad_lo or bad_hi:
            left = "(" if lo_open else "["
            right = ")" if hi_open else "]"
            rng = f"{left}{lo if lo is not None else '-inf'}, {hi if hi is not None else 'inf'}{right}"
            raise CaseError(f"{self._where(key)} = {value!r} is out of range; allowed: {rng}")
        return float(value)

    def integer(self, key: str, default: int | None, *, lo: int, hi: int) -> int:
        value = self.table.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise CaseError(f"{self._where(key)} = {value!r} is not an integer; allowed: {lo} to {hi}")
        if not lo <= value <= hi:
            shown = value if len(str(value)) <= 20 else f"{str(value)[:12]}... ({len(str(value))} digits)"
            raise CaseError(f"{self._where(key)} = {shown} is out of range; allowed: {lo} to {hi}")
        return value

    def switch(self, key: str, default: bool) -> bool:
        value = self.table.get(key, default)
        if not isinstance(value, bool):
            raise CaseError(f"{self._where(key)} = {value!r} is not a switch; allowed: true, false")
        return value

    def choice(self, key: str, default: str | None, allowed: tuple[str, ...] | list[str]) -> str:
        value = self.table.get(key, default)
        if value not in allowed:
            raise CaseError(f"{self._where(key)} = {value!r} is not known; allowed: {', '.join(allowed)}")
        return str(value)


def table_of(raw: Mapping[str, Any], name: str, source: str) -> Mapping[str, Any]:
    t = raw.get(name, {})
    if not isinstance(t, Mapping):
        raise CaseError(f"{source}: [{name}] must be a table")
    return t
