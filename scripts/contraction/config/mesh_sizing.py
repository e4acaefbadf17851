"""Cell sizes of the contraction mesh from the physical scales they must resolve.

Every length here is chosen from a physical scale, not from a cell count:

* the cells on both faces of the step (the reducing wall, z = L1-, and the downstream pipe's first layer,
  z = L1+) are ``wall_cell`` particle diameters long axially: the liquid turns into a radial wall jet a few
  particle diameters thick over the reducing wall, and the particle's approach and bounce happen within one
  diameter of it;
* the cells at r = D2/2 (the inner edge of the reducing wall and the downstream pipe wall) are ``edge_cell``
  particle diameters thick radially;
* the cells at the upstream pipe wall are ``pipe_wall_cell`` x D1 thick (the laminar Poiseuille profile);
* away from the walls the cells grow by at most ``growth`` from one to the next, up to ``largest_cell`` x D2
  axially and up to the azimuthal spacing radially (cells no flatter than the O-grid's own).

The number of cells along each line follows from these sizes (:func:`graded_cells`); refining the wall sizes
adds layers where they are needed only, so a converged wall layer stays affordable.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: the longest line a mesh may have in cells (a guard against a case file that asks for a runaway mesh)
MAX_CELLS_PER_LINE = 20_000


@dataclass(frozen=True)
class Spacing:
    """How cells grow away from one end of a line: ``size`` at the end, by ``layer_growth`` per cell within
    ``layer`` of it (the near-wall layer), by ``growth`` beyond."""

    size: float
    growth: float
    layer: float = 0.0
    layer_growth: float | None = None

    def sequence(self, n: int, cap: float) -> np.ndarray:
        """The first ``n`` cell sizes from this end, capped at ``cap``."""
        q_in = self.growth if self.layer_growth is None else self.layer_growth
        out = np.empty(n)
        h, y = min(self.size, cap), 0.0
        for i in range(n):
            out[i] = h
            y += h
            if h >= cap:
                out[i:] = cap
                break
            h = min(h * (q_in if y < self.layer else self.growth), cap)
        return out


def _capped_sizes(n: int, start: np.ndarray, end: np.ndarray, cap: float) -> np.ndarray:
    return np.minimum(np.minimum(start[:n], end[:n][::-1]), cap)


def graded_cells(length: float, first: float | Spacing, last: float | Spacing, growth: float,
                 largest: float) -> np.ndarray:
    """Cell sizes along a line of ``length``: ``first`` at its start, ``last`` at its end (a size, growing by
    ``growth``, or a :class:`Spacing` with a near-wall layer of its own growth) towards the middle and never above
    ``largest``.

    The fewest cells that can span the line this way are used, and the cap is lowered until they sum to
    ``length`` exactly, so no cell is larger than asked for (the end cells may come out smaller).
    """
    start = first if isinstance(first, Spacing) else Spacing(first, growth)
    end = last if isinstance(last, Spacing) else Spacing(last, growth)
    if length <= 0 or start.size <= 0 or end.size <= 0 or largest <= 0 or min(start.growth, end.growth) < 1:
        raise ValueError(f"graded_cells: bad sizes length={length} first={start} last={end} largest={largest}")
    if min(start.size, end.size) * MAX_CELLS_PER_LINE < length:
        raise ValueError(f"graded_cells: more than {MAX_CELLS_PER_LINE} cells along a {length} m line")
    # the span with n cells: start[:n] against end[:n] reversed; it grows with n, so bisect for the fewest
    n_max = MAX_CELLS_PER_LINE
    a_full, b_full = start.sequence(n_max, largest), end.sequence(n_max, largest)

    def span(n: int, cap: float) -> float:
        return float(_capped_sizes(n, a_full, b_full, cap).sum())

    if span(n_max, largest) < length:
        raise ValueError(f"graded_cells: more than {MAX_CELLS_PER_LINE} cells along a {length} m line")
    lo_n, n = 0, n_max
    while n - lo_n > 1:
        mid_n = (lo_n + n) // 2
        lo_n, n = (lo_n, mid_n) if span(mid_n, largest) >= length else (mid_n, n)
    lo, hi = 0.0, largest
    for _ in range(200):                          # bisection on the cap: the sum is continuous and monotone
        mid = 0.5 * (lo + hi)
        if span(n, mid) < length:
            lo = mid
        else:
            hi = mid
    sizes = _capped_sizes(n, a_full, b_full, hi)
    return sizes * (length / sizes.sum())


@dataclass(frozen=True)
class MeshSizing:
    """Physical sizing parameters of the O-grid (see the module docstring); lengths in metres."""

    n_theta: int                 # cells per quarter circumference
    wall_cell: float             # axial cell at both faces of the step (m)
    edge_cell: float             # radial cell at r = D2/2 (m)
    pipe_wall_cell: float        # radial cell at r = D1/2 (m)
    growth: float                # largest size ratio of neighbouring cells
    largest_cell: float          # largest axial cell (m)
    core_fraction: float         # half-side of the butterfly core square / (D2/2)
    wall_layer: float = 0.0      # the near-wall layer at the step and the inner edge (m) ...
    wall_growth: float | None = None   # ... in which the cells grow by this (default: growth)

    def _step_wall(self, size: float) -> Spacing:
        return Spacing(size, self.growth, self.wall_layer, self.wall_growth)

    def axial_upstream(self, L1: float) -> np.ndarray:
        """Upstream pipe, inlet -> step: large at the inlet, ``wall_cell`` at the reducing wall."""
        return graded_cells(L1, self.largest_cell, self._step_wall(self.wall_cell), self.growth, self.largest_cell)

    def axial_downstream(self, L2: float) -> np.ndarray:
        """Downstream pipe, step -> outlet: ``wall_cell`` at the step."""
        return graded_cells(L2, self._step_wall(self.wall_cell), self.largest_cell, self.growth, self.largest_cell)

    def radial_annulus(self, D1: float, D2: float) -> np.ndarray:
        """Annulus r = D2/2 -> D1/2 (the reducing wall's radial cells): ``edge_cell`` at its inner edge,
        ``pipe_wall_cell`` at the upstream wall, at most the azimuthal spacing at mid-radius in between."""
        r_mid = (D1 + D2) / 4
        cap = 2 * math.pi * r_mid / (4 * self.n_theta)
        return graded_cells((D1 - D2) / 2, self._step_wall(self.edge_cell), self.pipe_wall_cell, self.growth, cap)

    def radial_inner(self, D2: float) -> np.ndarray:
        """Inner blocks, core square -> r = D2/2, measured on a block's mid-line (its longest radial line):
        the core square's spacing at the core, ``edge_cell`` at the downstream pipe wall, at most the azimuthal
        spacing at r = D2/2 in between."""
        R2 = D2 / 2
        s = self.core_fraction * R2
        core = 2 * s / self.n_theta
        cap = max(2 * math.pi * R2 / (4 * self.n_theta), core)
        return graded_cells(R2 - s, core, self._step_wall(self.edge_cell), self.growth, cap)

    def counts(self, D1: float, D2: float, L1: float, L2: float) -> dict[str, int]:
        return {"n_z_up": len(self.axial_upstream(L1)), "n_z_down": len(self.axial_downstream(L2)),
                "n_r_outer": len(self.radial_annulus(D1, D2)), "n_r_inner": len(self.radial_inner(D2))}

    def cells(self, D1: float, D2: float, L1: float, L2: float) -> int:
        c = self.counts(D1, D2, L1, L2)
        nt = 4 * self.n_theta
        inner = self.n_theta**2 + nt * c["n_r_inner"]
        return (inner + nt * c["n_r_outer"]) * c["n_z_up"] + inner * c["n_z_down"]
