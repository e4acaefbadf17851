"""The text a study writes that is not an OpenFOAM or LIGGGHTS input: the SLURM scripts and the report's HTML
page, rendered with Jinja2 from study-templates/ (undefined names are errors; ``q`` quotes for the shell)."""

from __future__ import annotations

import shlex
from functools import lru_cache
from typing import Any

import jinja2

from .. import ROOT

STUDY_TEMPLATES = ROOT / "study-templates"


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(STUDY_TEMPLATES), undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, autoescape=jinja2.select_autoescape(["html"]))
    env.filters["q"] = lambda value: shlex.quote(str(value))
    return env


def render(name: str, **values: Any) -> str:
    """study-templates/<name> with ``values``."""
    return environment().get_template(name).render(**values)
