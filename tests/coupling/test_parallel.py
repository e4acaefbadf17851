"""Serial and 2 MPI ranks (CFD decomposed along z, LIGGGHTS split the same way) give the same coupled
trajectory after 100 coupling steps, two-way, with the particle migrating across the processor boundary; on the
same runs, Model A's continuity source conserves the liquid volume and moves with the particle."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from contraction.steps.coupling_output import read_diagnostics
from contraction.validation.settling import SettlingSpec, approach_curve, run_settling

pytestmark = [pytest.mark.openfoam, pytest.mark.mpi]


def _spec(np_: int) -> SettlingSpec:
    # the box spans z = 0..20 mm: both decompositions cut at z = 10 mm; the particle starts 0.15 mm above it
    return SettlingSpec(d=1e-3, rho_p=2500.0, rho_f=1000.0, mu=0.01, dem_dt=1e-5, dem_steps_per_cfd=10,
                        end_time=0.01, coupling_mode="twoWay", release_height=0.01015, np=np_)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return {n: run_settling(_spec(n), tmp_path_factory.mktemp(f"np{n}") / "run") for n in (1, 2)}


def test_particle_crosses_the_processor_boundary(runs):
    z = runs[2]["z"]
    assert z[0] > 0.010 > z[-1]


def test_two_ranks_match_serial_after_100_coupling_steps(runs):
    a, b = runs[1], runs[2]
    assert len(a["t"]) == len(b["t"]) == 1000      # DEM steps
    np.testing.assert_allclose(b["z"], a["z"], rtol=1e-6)
    np.testing.assert_allclose(b["v"], a["v"], rtol=1e-6, atol=1e-6 * abs(a["v"]).max())


def test_two_way_exchange_balances_with_interpolated_liquid_velocity(runs):
    for r in runs.values():
        d = read_diagnostics(r["run_dir"] / "CFD")
        drag, source = d[["dragX", "dragY", "dragZ"]].to_numpy(), d[["sourceX", "sourceY", "sourceZ"]].to_numpy()
        moving = np.linalg.norm(drag, axis=1) > 0
        rel = np.linalg.norm(drag + source, axis=1)[moving] / np.linalg.norm(drag, axis=1)[moving]
        assert moving.sum() > 90 and rel.max() < 1e-10


@pytest.fixture(scope="module")
def divided_runs(tmp_path_factory):
    """The same on 1 and 2 ranks with the particle's volume and flux divided over 28 satellite points (the shares
    found on the other rank, and the remainder handed to the owner's cell)."""
    spec = dataclasses.replace(_spec(1), void_fraction="divided")
    return {n: run_settling(dataclasses.replace(spec, np=n), tmp_path_factory.mktemp(f"divided{n}") / "run")
            for n in (1, 2)}


@pytest.mark.parametrize("model", ["centre", "divided"])
def test_continuity_source_conserves_liquid_volume_and_moves_with_the_particle(request, model):
    """Model A's continuity source (Eq. 28) in its default form d(alpha)/dt = div(alpha_p u_p): every step it sums
    to zero over the cells (the liquid volume is conserved) and its first moment is minus the particle volume flux,
    sum_c x_c V_c d(alpha)/dt = -V_p v_p (exact on this uniform box away from its walls; across the processor
    boundary as well)."""
    h = 2.5e-3                                    # the box's cell size
    runs = request.getfixturevalue("runs" if model == "centre" else "divided_runs")
    for r in runs.values():
        d = read_diagnostics(r["run_dir"] / "CFD")
        liquid_volume_source = d["liquidVolumeSource"].to_numpy()
        moment = d[["ddtAlphaMomentX", "ddtAlphaMomentY", "ddtAlphaMomentZ"]].to_numpy()
        flux = d[["particleVolumeFluxX", "particleVolumeFluxY", "particleVolumeFluxZ"]].to_numpy()
        scale = np.linalg.norm(flux, axis=1)
        assert scale[0] == 0 and np.all(scale[1:] > 0)      # released from rest
        assert np.all(np.abs(liquid_volume_source) <= 1e-12 * scale.max() / h)
        np.testing.assert_allclose(moment, -flux, rtol=1e-9, atol=1e-12 * scale.max())


@pytest.fixture(scope="module")
def time_derivative_run(tmp_path_factory):
    spec = dataclasses.replace(_spec(1), ddt_alpha="timeDerivative")
    return run_settling(spec, tmp_path_factory.mktemp("timeDerivative") / "run")


def test_the_flux_form_of_the_continuity_source_keeps_the_particle_on_the_drag_law(runs, time_derivative_run):
    """Two-way, the liquid displaced by the particle must not kick it: with d(alpha)/dt = div(alpha_p u_p) the
    settling speed stays within 0.25 % of the drag law's approach curve (0.08 % measured). Differenced in time, the
    void fraction jumps when the particle changes cell (at z = 10 mm here), the one-step source pushes the liquid
    around the particle, and it leaves the curve by 1.7 % (still within the 2 % of the settling validation)."""
    flux_form, time_form = runs[1], time_derivative_run
    d = read_diagnostics(time_form["run_dir"] / "CFD")
    # the time-differenced source did act (the cell change)
    assert np.count_nonzero(d[["ddtAlphaMomentX", "ddtAlphaMomentY", "ddtAlphaMomentZ"]].to_numpy()) > 0

    def deviation(r: dict) -> float:
        spec = SettlingSpec(**r["spec"])
        return float(np.max(np.abs(r["v"] - approach_curve(spec, r["t"], r["alpha"]))) / r["v_terminal"])

    assert deviation(flux_form) < 2.5e-3
    assert deviation(flux_form) < deviation(time_form) < 2e-2


@pytest.fixture(scope="module")
def gaussian_runs(tmp_path_factory):
    """The same on 1 and 2 ranks with the particle's volume spread by the Gaussian kernel (bandwidth 3 mm over the
    2.5 mm cells): the kernel straddles the processor boundary, where each rank weighs its own cells."""
    spec = dataclasses.replace(_spec(1), void_fraction="gaussian", averaging_width=3.0)
    return {n: run_settling(dataclasses.replace(spec, np=n), tmp_path_factory.mktemp(f"gaussian{n}") / "run")
            for n in (1, 2)}


def test_gaussian_kernel_two_ranks_match_serial_and_conserve_volume(gaussian_runs):
    a, b = gaussian_runs[1], gaussian_runs[2]
    np.testing.assert_allclose(b["z"], a["z"], rtol=1e-6)
    np.testing.assert_allclose(b["v"], a["v"], rtol=1e-6, atol=1e-6 * abs(a["v"]).max())
    for r in gaussian_runs.values():
        d = read_diagnostics(r["run_dir"] / "CFD")
        assert np.max(np.abs(d["particleVolumeInCells"] - d["particleVolume"]) / d["particleVolume"]) < 1e-10
        assert d["alphaMin"].min() < 1 - 1e-4          # the particle's volume is in the void fraction


def test_diffused_deposit_runs_two_way_and_conserves_volume(tmp_path):
    """Two-way, the diffused model spreads the volume and the volume flux (two solves of one step): the run
    completes, the particle volume in the cells equals the particle's and the liquid volume source sums to 0."""
    spec = dataclasses.replace(_spec(1), void_fraction="diffused", averaging_width=3.0, end_time=0.002)
    r = run_settling(spec, tmp_path / "run")
    d = read_diagnostics(r["run_dir"] / "CFD")
    assert len(d) == 20
    assert np.max(np.abs(d["particleVolumeInCells"] - d["particleVolume"]) / d["particleVolume"]) < 1e-10
    flux = d[["particleVolumeFluxX", "particleVolumeFluxY", "particleVolumeFluxZ"]].to_numpy()
    scale = np.linalg.norm(flux, axis=1).max()
    assert np.all(np.abs(d["liquidVolumeSource"]) <= 1e-9 * scale / 2.5e-3)
