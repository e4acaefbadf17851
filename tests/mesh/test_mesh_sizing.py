"""The cell-size distributions of the O-grid (mesh_sizing): they span their line exactly, start and end no
coarser than asked, grow by at most the stated ratio and use the fewest cells that can."""

from __future__ import annotations

import numpy as np
import pytest

from contraction.mesh_sizing import geometric_cells, graded_cells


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


def test_geometric_cells_end_at_the_wall_size():
    s = geometric_cells(8.125e-3, 3.25e-4, 1.2)
    assert s[-1] == pytest.approx(3.25e-4, rel=1e-6) and s.sum() == pytest.approx(8.125e-3, rel=1e-12)
    q = s[:-1] / s[1:]
    assert np.allclose(q, q[0]) and 1 < q[0] <= 1.2


def test_runaway_line_is_refused():
    with pytest.raises(ValueError, match="more than"):
        graded_cells(1.0, 1e-9, 1e-9, 1.0, 1.0)
