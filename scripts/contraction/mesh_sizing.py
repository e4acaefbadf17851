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


def _capped_sizes(n: int, first: float, last: float, growth: float, cap: float) -> np.ndarray:
    i = np.arange(n, dtype=float)
    with np.errstate(over="ignore"):
        return np.minimum(np.minimum(first * growth**i, last * growth ** (n - 1 - i)), cap)


def graded_cells(length: float, first: float, last: float, growth: float, largest: float) -> np.ndarray:
    """Cell sizes along a line of ``length``: ``first`` at its start, ``last`` at its end, growing by at most
    ``growth`` from cell to cell towards the middle and never above ``largest``.

    The fewest cells that can span the line this way are used, and the cap is lowered until they sum to
    ``length`` exactly, so no cell is larger than asked for (the end cells may come out smaller).
    """
    if length <= 0 or first <= 0 or last <= 0 or largest <= 0 or growth < 1:
        raise ValueError(f"graded_cells: bad sizes length={length} first={first} last={last} "
                         f"growth={growth} largest={largest}")
    first, last = min(first, largest), min(last, largest)
    def spans(n: int) -> bool:
        return bool(_capped_sizes(n, first, last, growth, largest).sum() >= length)

    if not spans(MAX_CELLS_PER_LINE):
        raise ValueError(f"graded_cells: more than {MAX_CELLS_PER_LINE} cells along a {length} m line")
    lo_n, n = 0, MAX_CELLS_PER_LINE          # the span grows with n: bisect for the fewest cells
    while n - lo_n > 1:
        mid_n = (lo_n + n) // 2
        lo_n, n = (lo_n, mid_n) if spans(mid_n) else (mid_n, n)
    lo, hi = 0.0, largest
    for _ in range(200):                          # bisection on the cap: the sum is continuous and monotone
        mid = 0.5 * (lo + hi)
        if _capped_sizes(n, first, last, growth, mid).sum() < length:
            lo = mid
        else:
            hi = mid
    sizes = _capped_sizes(n, first, last, growth, hi)
    return sizes * (length / sizes.sum())


def geometric_cells(length: float, last: float, growth: float) -> np.ndarray:
    """Cell sizes in one geometric progression (the only grading a gmsh transfinite line of the O-grid's
    inner blocks can take) ending with ``last`` and growing backwards by at most ``growth``: the fewest cells
    that span ``length``; their common ratio is then solved so that the last cell is ``last`` exactly."""
    if length <= last:
        return np.array([length])

    def span(q: float, n: int) -> float:
        return last * n if q - 1 < 1e-12 else last * (q**n - 1) / (q - 1)

    n = 1
    while span(growth, n) < length:
        n += 1
        if n > MAX_CELLS_PER_LINE:
            raise ValueError(f"geometric_cells: more than {MAX_CELLS_PER_LINE} cells along a {length} m line")
    lo, hi = 1.0, growth
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if span(mid, n) < length:
            lo = mid
        else:
            hi = mid
    sizes = last * hi ** np.arange(n)[::-1]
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

    def axial_upstream(self, L1: float) -> np.ndarray:
        """Upstream pipe, inlet -> step: large at the inlet, ``wall_cell`` at the reducing wall."""
        return graded_cells(L1, self.largest_cell, self.wall_cell, self.growth, self.largest_cell)

    def axial_downstream(self, L2: float) -> np.ndarray:
        """Downstream pipe, step -> outlet: ``wall_cell`` at the step."""
        return graded_cells(L2, self.wall_cell, self.largest_cell, self.growth, self.largest_cell)

    def radial_annulus(self, D1: float, D2: float) -> np.ndarray:
        """Annulus r = D2/2 -> D1/2 (the reducing wall's radial cells): ``edge_cell`` at its inner edge,
        ``pipe_wall_cell`` at the upstream wall, at most the azimuthal spacing at mid-radius in between."""
        r_mid = (D1 + D2) / 4
        cap = 2 * math.pi * r_mid / (4 * self.n_theta)
        return graded_cells((D1 - D2) / 2, self.edge_cell, self.pipe_wall_cell, self.growth, cap)

    def radial_inner(self, D2: float) -> np.ndarray:
        """Inner blocks, core square -> r = D2/2, measured on a block's mid-line (its longest radial line):
        one geometric progression ending with ``edge_cell`` at the downstream pipe wall."""
        R2 = D2 / 2
        return geometric_cells(R2 - self.core_fraction * R2, self.edge_cell, self.growth)

    def counts(self, D1: float, D2: float, L1: float, L2: float) -> dict[str, int]:
        return {"n_z_up": len(self.axial_upstream(L1)), "n_z_down": len(self.axial_downstream(L2)),
                "n_r_outer": len(self.radial_annulus(D1, D2)), "n_r_inner": len(self.radial_inner(D2))}

    def cells(self, D1: float, D2: float, L1: float, L2: float) -> int:
        c = self.counts(D1, D2, L1, L2)
        nt = 4 * self.n_theta
        inner = self.n_theta**2 + nt * c["n_r_inner"]
        return (inner + nt * c["n_r_outer"]) * c["n_z_up"] + inner * c["n_z_down"]
