"""Liquid through a fixed bed of 5,832 frozen spheres (two-way, `divided` void fraction, Gidaspow/Ergun drag):
pressure drop within 10 % of Ergun at the measured voidage, and the exchange's conservation laws."""

from __future__ import annotations

import numpy as np
import pytest
from contraction.validation.packed_bed import PackedBedSpec, run_packed_bed

pytestmark = pytest.mark.openfoam


@pytest.fixture(scope="module")
def bed(tmp_path_factory):
    return run_packed_bed(PackedBedSpec(), tmp_path_factory.mktemp("bed") / "run")


def test_bed_is_a_few_thousand_spheres(bed):
    assert bed["n_particles"] == 18**3
    assert bed["voidage"] == pytest.approx(1 - np.pi / 6 * (0.5 / 0.55) ** 3)


def test_pressure_drop_within_ten_percent_of_ergun(bed):
    assert bed["dp_Pa"] > 0
    assert abs(bed["error"]) < 0.10, bed


def test_drag_on_particles_balances_source_on_liquid_every_step(bed):
    d = bed["diagnostics"]
    drag = d[["dragX", "dragY", "dragZ"]].to_numpy()
    source = d[["sourceX", "sourceY", "sourceZ"]].to_numpy()
    moving = np.linalg.norm(drag, axis=1) > 0
    assert moving.sum() >= len(d) - 1
    rel = np.linalg.norm(drag + source, axis=1)[moving] / np.linalg.norm(drag, axis=1)[moving]
    assert rel.max() < 1e-10
    assert np.allclose(d["balanceRelErr"].to_numpy()[moving], rel, atol=1e-12)   # the diagnostics say the same


def test_particle_volume_summed_over_cells_is_exact(bed):
    d = bed["diagnostics"]
    total, in_cells = d["particleVolume"].to_numpy(), d["particleVolumeInCells"].to_numpy()
    assert np.all(total > 0)
    assert np.max(np.abs(in_cells - total) / total) < 1e-10


def test_void_fraction_in_the_bed_is_the_voidage(bed):
    from foamlib import FoamFieldFile
    cfd = bed["run_dir"] / "CFD"
    last = max((p for p in cfd.iterdir() if p.is_dir() and p.name.replace(".", "").isdigit() and p.name != "0"),
               key=lambda p: float(p.name))
    alpha = np.asarray(FoamFieldFile(last / "voidfraction").internal_field)
    assert alpha.min() == pytest.approx(bed["voidage"], rel=1e-9)
    assert np.isclose(alpha, bed["voidage"], rtol=1e-9).sum() == 9 * 9 * 9   # the bed's cells, all full
