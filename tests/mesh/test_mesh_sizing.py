"""The cell-size distributions of the O-grid (mesh_sizing): they span their line exactly, start and end no
coarser than asked, grow by at most the stated ratio and use the fewest cells that can."""

from __future__ import annotations

import numpy as np
import pytest

from contraction.config.mesh_sizing import Spacing, graded_cells


@pytest.mark.parametrize("length,first,last,growth,largest", [
    (0.4, 0.016, 1.95e-4, 1.2, 0.016), (0.2, 1.95e-4, 0.016, 1.15, 0.01), (0.0125, 3.25e-4, 1e-3, 1.2, 2.45e-3),
    (1e-3, 1e-4, 1e-4, 1.1, 1.0)])
def test_graded_cells(length, first, last, growth, largest):
    s = graded_cells(length, first, last, growth, largest)
    assert s.sum() == pytest.approx(length, rel=1e-12)
    assert s[0] <= first * (1 + 1e-9) and s[-1] <= last * (1 + 1e-9) and s.max() <= largest * (1 + 1e-9)
    assert max(np.max(s[1:] / s[:-1]), np.max(s[:-1] / s[1:])) <= growth * (1 + 1e-9)
    # one cell fewer cannot span the line with these bounds
    n = len(s) - 1
    i = np.arange(n)
    fewer = np.minimum(np.minimum(first * growth**i, last * growth ** (n - 1 - i)), largest)
    assert fewer.sum() < length


def test_near_wall_layer_grows_slowly_then_faster():
    d = 0.65e-3
    s = graded_cells(0.4, 0.02, Spacing(0.133 * d, 1.22, layer=5 * d, layer_growth=1.1), 1.22, 0.02)[::-1]
    y = np.cumsum(s) - s                                  # distance of each cell's near face from the wall
    q = s[1:] / s[:-1]
    inside = y[:-1] + s[:-1] < 5 * d
    assert s[0] == pytest.approx(0.133 * d, rel=1e-6)
    assert np.all(q[inside] <= 1.1 * (1 + 1e-9)) and np.any(q[~inside] > 1.15)


def test_runaway_line_is_refused():
    with pytest.raises(ValueError, match="more than"):
        graded_cells(1.0, 1e-9, 1e-9, 1.0, 1.0)
