"""A particle held next to a wall (surface gap d/2) in a prescribed uniform flow along the wall, frozen liquid,
DiFelice drag (voidage factor alpha^(2 - chi)): with the ``gaussian`` kernel or the ``diffused`` deposit (both
of bandwidth 3 d) the void fraction the drag sees and the drag stay within 1 % while the wall-normal cell size goes from 3 d to 0.15 d; the particle volume
in the cells equals the particle's to 1e-10 and the drag on the particle equals minus the source on the liquid.
The cell-bound ``divided`` deposit, on the same meshes, changes the drag several-fold."""

from __future__ import annotations

import pytest

from contraction.validation.fixed_particle import FixedParticleSpec, run_fixed_particle, with_cell

pytestmark = pytest.mark.openfoam

WALL_NORMAL_CELLS = (3.0, 1.5, 0.6, 0.3, 0.15)   # / d


@pytest.fixture(scope="module", params=["gaussian", "diffused"])
def diffused(request, tmp_path_factory):
    base = FixedParticleSpec(void_fraction=request.param)
    root = tmp_path_factory.mktemp(request.param)
    return {h: run_fixed_particle(with_cell(base, h), root / f"h{h}") for h in WALL_NORMAL_CELLS}


def test_void_fraction_and_drag_do_not_change_with_the_cell_size(diffused):
    finest = diffused[min(WALL_NORMAL_CELLS)]
    for h, r in diffused.items():
        assert r["located"] == 1
        assert r["alpha"] == pytest.approx(finest["alpha"], rel=1e-2), h
        assert r["drag_x"] == pytest.approx(finest["drag_x"], rel=1e-2), h
    # the voidage factor is felt: the particle's own volume lowers alpha below 1 by the kernel's share
    assert 0.98 < finest["alpha"] < 0.999


def test_particle_volume_and_exchange_are_conserved(diffused):
    for h, r in diffused.items():
        assert r["volume_error"] < 1e-10, h
        assert r["balance"] < 1e-10, h


def test_cell_bound_deposit_changes_the_drag_with_the_mesh(tmp_path):
    base = FixedParticleSpec(void_fraction="divided")
    coarse = run_fixed_particle(with_cell(base, 3.0), tmp_path / "coarse")
    fine = run_fixed_particle(with_cell(base, 0.15), tmp_path / "fine")
    assert fine["alpha"] < 0.6 < 0.9 < coarse["alpha"]
    assert fine["drag_x"] > 3 * coarse["drag_x"]


@pytest.mark.parametrize("model", ["gaussian", "diffused"])
def test_bad_bandwidth_stops_before_the_first_step(tmp_path, model):
    from contraction.steps.foamrun import FoamError
    with pytest.raises(FoamError, match="bandwidth"):
        run_fixed_particle(FixedParticleSpec(void_fraction=model, averaging_width=0.0), tmp_path / "zero")
