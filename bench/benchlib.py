"""What the benchmarks share: timing of child processes, the pressure iterations of a run, the 10,000-particle
lattice, and interleaved repeats."""

from __future__ import annotations

import math
import resource
import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from contraction.steps.dem import Particle
from contraction.steps.foamrun import solver_iterations
from contraction.casegen.inlet_profile import laminar_newtonian


def lattice_particles(n: int, D1: float, d: float, z0: float, U: float) -> list[Particle]:
    """n particles on a square lattice (spacing 1.6 d) in cross-sections of the upstream pipe from z0 on, each
    with the laminar inlet profile's axial velocity at its radius."""
    a = 1.6 * d
    R = D1 / 2 - d
    ring = [(x, y) for x in np.arange(-R, R, a) for y in np.arange(-R, R, a) if math.hypot(x, y) < R]
    out: list[Particle] = []
    z = z0
    while len(out) < n:
        for x, y in ring:
            if len(out) == n:
                break
            u = float(laminar_newtonian(np.array([math.hypot(x, y)]), D1 / 2, U)[0])
            out.append(Particle(len(out) + 1, "I", (float(x), float(y), float(z)), (0.0, 0.0, u)))
        z += a
    return out


def pressure_iterations(cfd: Path) -> int:
    """Linear-solver iterations for p over the run (from the solver's log)."""
    return solver_iterations(next(cfd.glob("log.*Foam")), "p")


def timed(fn: Callable[[], object]) -> tuple[float, float]:
    """Wall time and CPU time (user + system of the child processes) of fn()."""
    t0 = time.perf_counter()
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    fn()
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.perf_counter() - t0, (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)


def rotated(items: Sequence, repeat: int) -> list:
    """The items in the order of one repeat, rotated by one per repeat, so that a slow spell of the machine lands
    neither on one variant nor on one position."""
    k = repeat % len(items)
    return list(items[k:]) + list(items[:k])


def median(values: Sequence[float]) -> float | None:
    return statistics.median(values) if values else None
