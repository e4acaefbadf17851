"""Markdown text of the study reports: numbers formatted for a table cell, and tables."""

from __future__ import annotations

import math
from typing import Any, Iterable, Sequence


def finite_number(text: Any) -> float | None:
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def fmt(v: Any, digits: int = 4) -> str:
    if v is None or v == "":
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    x = finite_number(v)
    if x is None:
        return str(v) if not (isinstance(v, float) and math.isnan(v)) else "n/a"
    return f"{x:.{digits}g}"


def _cell(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def md_table(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return lines
