"""The point particle's pressure force against the force on its finite volume (validation/finite_size.py): the
sphere average of grad p against Faxen's expansion for a field with a known Laplacian, and the check on a real
member's flow (OpenFOAM's cellPoint sampling of the tiny study's finished member)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from contraction.validation.finite_size import finite_size_part, main, sphere_quadrature, surface_average_gradient

from ..tiny_study import GOOD, STUDY


def cubic_pressure(q: np.ndarray) -> np.ndarray:
    """p = z^3 + 2 x^2 y: grad p = (4 x y, 2 x^2, 3 z^2), lap(grad p) = grad(lap p) = (0, 4, 6)."""
    x, y, z = q[..., 0], q[..., 1], q[..., 2]
    return z**3 + 2 * x**2 * y


def test_sphere_average_follows_faxen_for_a_cubic_pressure():
    centre, a = np.array([0.3, -0.2, 0.5]), 0.1
    grad = np.array([4 * 0.3 * -0.2, 2 * 0.3**2, 3 * 0.5**2])
    n, w = sphere_quadrature()
    assert np.linalg.norm(n, axis=1) == pytest.approx(np.ones(len(n)))
    assert w.sum() == pytest.approx(4 * np.pi)
    averages = {}
    for r in (0.95 * a, 0.5 * a):
        averages[r] = surface_average_gradient(cubic_pressure(centre + r * n), n, w, r)
        # <grad p>_r = grad p + r^2 / 10 lap(grad p), exact for a cubic p (and the quadrature exact for it)
        assert averages[r] == pytest.approx(grad + r**2 / 10 * np.array([0.0, 4.0, 6.0]), rel=1e-12, abs=1e-14)
    part = finite_size_part(averages[0.95 * a], averages[0.5 * a], a, 0.95 * a, 0.5 * a)
    assert part == pytest.approx(a**2 / 10 * np.array([0.0, 4.0, 6.0]), rel=1e-10)


@pytest.mark.openfoam
def test_member_check_reads_the_flow_at_the_contacts(tiny_study, tmp_path, capsys):
    member = tiny_study.runs / STUDY / GOOD
    out = tmp_path / "finite-size.csv"
    assert main([str(member), "--out", str(out)]) == 0
    table = pd.read_csv(out)
    impacts = pd.read_csv(member / "analysis" / "impacts.csv")
    assert len(table) == int((impacts["first_contact"].astype(bool) & (impacts["L_mm"] >= 0)).sum()) > 0
    sampled = table.dropna()
    assert len(sampled) >= 0.9 * len(table)
    assert (sampled["grad_p"] > 0).all()
    # the finite-size part is a correction: small against the gradient itself on the preset's cells
    assert (sampled["finite_size"] < 0.5).all() and (sampled["resolution"] < 0.5).all()
    assert (sampled["finite_size_along"].abs() <= sampled["finite_size"] + 1e-12).all()
    assert "finite_size_median" in capsys.readouterr().out


def test_member_check_refuses_a_folder_that_is_not_a_member(tmp_path, capsys):
    with pytest.raises(SystemExit) as err:
        main([str(tmp_path)])
    assert err.value.code == 2
    assert "not a finished member (needs flow/ and analysis/impacts.csv)" in capsys.readouterr().err
