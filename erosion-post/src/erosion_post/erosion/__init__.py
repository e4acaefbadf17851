"""Erosion models, one module each, chosen by name through :func:`get_model`."""

from __future__ import annotations

from collections.abc import Callable

from erosion_post.errors import InputError
from erosion_post.erosion import dnv, ecrc, finnie, oka, paper
from erosion_post.erosion.base import ErosionContext, ErosionModel, WallMaterial

REGISTRY: dict[str, Callable[[ErosionContext], ErosionModel]] = {
    "paper": paper.build,
    "finnie": finnie.build,
    "oka": oka.build,
    "dnv": dnv.build,
    "ecrc": ecrc.build,
}

MODEL_NAMES: tuple[str, ...] = tuple(REGISTRY)

#: names no longer registered -> (what the model is, its name now)
RENAMED: dict[str, tuple[str, str]] = {"ahlert": ("the E/CRC model (Zhang et al. 2007)", "ecrc")}


def unknown_model_message(name: str) -> str:
    """One line for a name not in the registry: the allowed names, and the new name of a renamed model."""
    message = f"unknown erosion model {name!r}; allowed: {', '.join(MODEL_NAMES)}"
    if name in RENAMED:
        what, new = RENAMED[name]
        message += f"; {what} formerly named {name!r} is now named {new!r}"
    return message


def get_model(name: str, context: ErosionContext) -> ErosionModel:
    """The erosion model registered under ``name``; an unknown name lists the allowed ones."""
    try:
        factory = REGISTRY[name]
    except KeyError:
        raise InputError(unknown_model_message(name)) from None
    return factory(context)


__all__ = ["MODEL_NAMES", "REGISTRY", "RENAMED", "ErosionContext", "ErosionModel", "WallMaterial", "get_model",
           "unknown_model_message"]
