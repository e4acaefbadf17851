"""The point particle's pressure force against the force on its finite volume (validation/finite_size.py): the
sphere average of grad p against Faxen's expansion for a field with a known Laplacian, and the check on a real
member's flow (OpenFOAM's cellPoint sampling of the tiny study's finished member)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from contraction.validation import finite_size
from contraction.validation.finite_size import finite_size_part, main, sphere_quadrature, surface_average_gradient

from ..tiny_study import GOOD, STUDY


def cubic_pressure(q: np.ndarray) -> np.ndarray:
    """p = z^3 + 2 x^2 y - 5 z: grad p = (4 x y, 2 x^2, 3 z^2 - 5), lap(grad p) = grad(lap p) = (0, 4, 6)."""
    x, y, z = q[..., 0], q[..., 1], q[..., 2]
    return z**3 + 2 * x**2 * y - 5 * z


def cubic_gradient(q: np.ndarray) -> np.ndarray:
    x, y, z = q[..., 0], q[..., 1], q[..., 2]
    return np.stack([4 * x * y, 2 * x**2, 3 * z**2 - 5], axis=-1)


def test_sphere_average_follows_faxen_for_a_cubic_pressure():
    centre, a = np.array([0.3, -0.2, 0.5]), 0.1
    grad = cubic_gradient(centre)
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


def test_member_table_takes_the_spheres_apart_in_order(tmp_path, monkeypatch):
    """finite_size_table on a member whose 'flow' is the cubic pressure (the sampler replaced by the exact field):
    the finite-size part a^2 / 10 (0, 4, 6) with its sign, its component along grad p, no resolution error, the
    member's radius, and a contact whose spheres leave the liquid (NaN) kept as NaN."""
    member = tmp_path / "member"
    (member / "analysis").mkdir(parents=True)
    (member / "flow").mkdir()
    a = 0.1
    (member / "run.json").write_text(json.dumps({"particles": {"d": 2 * a}}))
    centres = np.array([[0.3, -0.2, 1.5], [1.0, 0.4, -0.3], [9.0, 9.0, 9.0]])
    pd.DataFrame({"id": [1, 2, 3], "x": centres[:, 0], "y": centres[:, 1], "z": centres[:, 2],
                  "L_mm": [0.2, 1.5, 0.7], "vn_in": [-1.0, -0.5, -0.2], "first_contact": [True, True, True]}
                 ).to_csv(member / "analysis" / "impacts.csv", index=False)

    def exact(flow, points):
        p, grad = cubic_pressure(points), cubic_gradient(points)
        outside = np.linalg.norm(points - centres[2], axis=1) <= a    # the third contact: not in the liquid
        p[outside], grad[outside] = np.nan, np.nan
        return p, grad

    monkeypatch.setattr(finite_size, "sample_flow", exact)
    table = finite_size.finite_size_table(member)
    assert list(table["id"]) == [1, 2, 3]
    lap = np.array([0.0, 4.0, 6.0])
    for row, centre in zip(table.itertuples(), centres[:2]):
        grad = cubic_gradient(centre)
        part = a**2 / 10 * lap
        assert row.grad_p == pytest.approx(np.linalg.norm(grad), rel=1e-12)
        assert row.finite_size == pytest.approx(np.linalg.norm(part) / np.linalg.norm(grad), rel=1e-9)
        assert row.finite_size_along == pytest.approx(part @ grad / (grad @ grad), rel=1e-9)
        assert row.resolution == pytest.approx(0.0, abs=1e-9)
    # the second contact's gradient points against the part: the volume's force is the weaker there
    assert table.at[0, "finite_size_along"] > 0 > table.at[1, "finite_size_along"]
    assert table.iloc[2][["finite_size", "finite_size_along", "resolution"]].isna().all()


@pytest.mark.openfoam
def test_member_check_reads_the_flow_at_the_contacts(tiny_study, tmp_path, capsys):
    member = tiny_study.runs / STUDY / GOOD
    out = tmp_path / "finite-size.csv"
    assert main([str(member), "--out", str(out)]) == 0
    table = pd.read_csv(out)
    impacts = pd.read_csv(member / "analysis" / "impacts.csv")
    assert len(table) == int((impacts["first_contact"].astype(bool) & (impacts["L_mm"] >= 0)).sum()) > 0
    sampled = table.dropna()
    assert len(sampled) == len(table)     # the spheres (0.95 a) stay in the liquid at a contact
    assert (sampled["grad_p"] > 0).all()
    # the finite-size part is a correction: small against the gradient itself on the preset's cells
    assert (sampled["finite_size"] < 0.5).all() and (sampled["resolution"] < 0.5).all()
    assert "finite_size_median" in capsys.readouterr().out


def test_member_check_refuses_a_folder_that_is_not_a_member(tmp_path, capsys):
    with pytest.raises(SystemExit) as err:
        main([str(tmp_path)])
    assert err.value.code == 2
    assert "not a finished member (needs flow/, analysis/impacts.csv and run.json)" in capsys.readouterr().err
