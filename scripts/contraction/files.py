"""Files the toolkit writes so that a reader sees the old or the new version, never a part (a temporary file in
the same folder, renamed over the target), and JSON records read leniently. The lowest layer of the package:
it imports nothing of it."""

from __future__ import annotations

import json
import os
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``path`` so that a reader sees the old or the new file, never a part (a temporary file in the same
    folder, then renamed over it); creates the folder."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        tmp.write_text(text)
        tmp.replace(path)
    finally:
        if tmp.exists():
            tmp.unlink()


def atomic_write_json(path: Path, data: Any) -> None:
    """Strict JSON (non-finite numbers as null: erosion_post.outputs.strict_json_text), written whole."""
    from erosion_post.outputs import strict_json_text

    atomic_write_text(path, strict_json_text(data))


def read_json_dict(path: Path) -> dict[str, Any]:
    """A JSON object from ``path``; {} when it is missing or not one."""
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError):
        return {}
    return data if isinstance(data, dict) else {}


def save_figure(fig: Any, path: Path) -> Path:
    """Lay out a matplotlib figure, write it to ``path`` (the format from its extension) through a temporary
    file, and close it; returns ``path``."""
    import matplotlib.pyplot as plt

    path = Path(path)
    fig.tight_layout()
    try:
        with atomic_path(path, suffix=path.suffix) as tmp:
            fig.savefig(tmp)
    finally:
        plt.close(fig)
    return path


@contextmanager
def atomic_path(path: Path, suffix: str = "") -> Iterator[Path]:
    """A temporary path next to ``path`` for a writer that takes a file name (meshio, pandas); renamed over
    ``path`` when the block ends without an exception, removed otherwise. ``suffix`` keeps the extension a writer
    reads the format from (e.g. ``.vtu``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}{suffix}")
    try:
        yield tmp
        tmp.replace(path)
    finally:
        if tmp.exists():
            tmp.unlink()
