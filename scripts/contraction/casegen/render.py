"""Render template trees (foam-templates/, liggghts-input/) into a run directory.

Placeholders are ``@{name}`` (``@`` is not used by OpenFOAM or LIGGGHTS syntax, so their own ``$`` macros
survive). Every placeholder must have a value (else TemplateError); files are rendered in memory, written to a
temporary directory first and moved into place only when all of them rendered.
"""

from __future__ import annotations

import shutil
import string
import tempfile
from pathlib import Path
from typing import Mapping

from .. import ROOT

FOAM_TEMPLATES = ROOT / "foam-templates"
LIGGGHTS_TEMPLATES = ROOT / "liggghts-input"


class TemplateError(KeyError):
    """A template names a placeholder that has no value."""


class _AtTemplate(string.Template):
    delimiter = "@"


def format_value(value: object) -> str:
    """OpenFOAM/LIGGGHTS text of a scalar: floats with full precision."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def placeholders(text: str) -> set[str]:
    return {m.group("named") or m.group("braced") for m in _AtTemplate.pattern.finditer(text)
            if m.group("named") or m.group("braced")}


def render_text(text: str, values: Mapping[str, object], where: str) -> str:
    missing = placeholders(text) - set(values)
    if missing:
        raise TemplateError(f"{where}: no value for placeholder(s) {', '.join(sorted(missing))}")
    return _AtTemplate(text).substitute({k: format_value(v) for k, v in values.items()})


def render_tree(template_dirs: list[Path], target: Path, values: Mapping[str, object],
                rename: Mapping[str, str] | None = None, skip: set[str] | frozenset[str] = frozenset()
                ) -> list[Path]:
    """Render every file of ``template_dirs`` (later ones add to / override earlier ones) into ``target``.

    ``rename`` maps a template's top folder to the one it lands in (``0.RAS`` -> ``0``); top folders in
    ``skip`` are left out (optional parts such as the turbulence fields of a laminar case).
    """
    rename = dict(rename or {})
    rendered: dict[Path, str] = {}
    for tdir in template_dirs:
        if not tdir.is_dir():
            raise TemplateError(f"template folder {tdir} not found")
        for src in sorted(p for p in tdir.rglob("*") if p.is_file()):
            rel = src.relative_to(tdir)
            top = rel.parts[0]
            if top in skip:
                continue
            if top in rename:
                rel = Path(rename[top], *rel.parts[1:])
            text = src.read_text()
            rendered[rel] = render_text(text, values, str(src))
    target.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=target, prefix=".render-") as tmp:
        for rel, text in rendered.items():
            (Path(tmp) / rel).parent.mkdir(parents=True, exist_ok=True)
            (Path(tmp) / rel).write_text(text)
        out = []
        for rel in rendered:
            dest = target / rel
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.move(str(Path(tmp) / rel), dest)
            out.append(dest)
    return out
