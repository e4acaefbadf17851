"""Turbulent deposition in a vertical pipe (contraction.validation.deposition): the numbers chosen from the scales,
the rate estimator on a known process, the fits, and a short real run (one size, both fluctuations; the full
check against the fits: `make validate-dispersion`)."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from contraction.validation import deposition as D


def test_the_grading_fills_the_block_from_the_wall_cell():
    r = D.geometric_ratio(1.0, 0.001, 40)
    assert 0.001 * (r**40 - 1) / (r - 1) == pytest.approx(1.0, rel=1e-9)
    assert D.geometric_ratio(1.0, 0.1, 20) == 1.0        # uniform cells already fill it


def test_each_size_takes_its_numbers_from_its_scales():
    spec = D.DepositionSpec()
    u_star = 0.74
    t_wall = spec.pipe.nu / u_star**2
    for tau_plus in spec.tau_plus:
        run = D.size_run(spec, tau_plus, u_star)
        assert run.tau_p == pytest.approx(tau_plus * t_wall)
        # Stokes: tau_p = rho_p d^2 / (18 mu)
        assert spec.rho_p * run.d**2 / (18 * spec.pipe.rho_f * spec.pipe.nu) == pytest.approx(run.tau_p)
        assert run.cfd_dt <= run.tau_p / 3 and run.cfd_dt <= t_wall * (1 + 1e-12)
        assert (run.cfd_dt / run.dem_dt) == pytest.approx(round(run.cfd_dt / run.dem_dt))
        assert 2 * u_star * run.dem_dt <= 0.5 * run.d * (1 + 1e-9)       # a contact cannot be stepped over
        G = run.youngs_modulus / (2 * (1 + D.POISSON))
        t_r = math.pi * 0.5 * run.d * math.sqrt(spec.rho_p / G) / (0.1631 * D.POISSON + 0.8766)
        assert run.dem_dt / t_r == pytest.approx(D.RAYLEIGH_SHARE)
        assert run.end_time >= max(spec.duration_plus, 20 * tau_plus) * t_wall


def test_the_rate_of_a_known_constant_hazard_process():
    rng = np.random.default_rng(3)
    lam = 40.0
    t = rng.exponential(1 / lam, 200_000)
    est, n, exposure = D.deposition_rate(t, 0.01, 0.03)
    assert est == pytest.approx(lam, rel=0.02)
    assert n == int(((t >= 0.01) & (t < 0.03)).sum()) and exposure > 0
    never = np.full(10, np.inf)
    assert D.deposition_rate(never, 0.0, 1.0) == (0.0, 0, 10.0)


def test_the_fits():
    t = np.array([1.0, 10.0, 20.0, 50.0])
    assert D.wood_1981(t) == pytest.approx([4.5e-4, 0.045, 0.13, 0.13])
    assert D.papavergos_hedley_1984(t) == pytest.approx([3.5e-4, 0.035, 0.14, 0.18])
    assert D.within_fits(0.3, 1.0) is None
    assert D.within_fits(5.0, 4e-3 * 2) is True
    assert D.within_fits(5.0, 4e-3 * 10) is False
    assert D.within_fits(50.0, 0.15 * 2.5) is False


def test_first_contacts_by_id(tmp_path):
    f = tmp_path / "impacts.csv"
    f.write_text("id,wall,t_on\n3,pipeWall,0.2\n3,pipeWall,0.1\n1,pipeWall,0.5\n")
    t = D.first_contacts(f, 4)
    assert t.tolist() == [0.5, math.inf, 0.1, math.inf]
    f.write_text("id,wall,t_on\n9,pipeWall,0.2\n")
    with pytest.raises(ValueError, match="outside 1 - 4"):
        D.first_contacts(f, 4)


def test_bad_specs_are_refused():
    with pytest.raises(ValueError, match="fluctuations"):
        D.DepositionSpec(fluctuations=("nope",))
    with pytest.raises(ValueError, match="tau_plus"):
        D.DepositionSpec(tau_plus=(0.0,))


@pytest.mark.openfoam
def test_a_short_deposition_run(tmp_path):
    spec = D.short_spec()
    r = D.write_deposition_validation(tmp_path, spec)
    flow = r["flow"]
    # the RANS pipe: y+ of the wall cell below 1, friction factor near Blasius' (kOmegaSST at Re 10,000)
    assert flow["wall_cell_y_plus"] < 1
    assert flow["friction_factor"] == pytest.approx(flow["friction_factor_blasius"], rel=0.1)
    rows = {(x["fluctuation"], x["tau_plus"]): x for x in r["rows"]}
    # both walks bring particles to the wall (tens of first contacts); the anisotropic one (the Langevin walk
    # with the DNS's inner layer) brings more: the discrete walk's particles collect in the buffer layer, where
    # its eddies die within a wall time unit (docs/validation.md, "Turbulent deposition": both against the fits)
    iso, aniso = rows[("isotropic", 20.0)], rows[("anisotropic", 20.0)]
    assert iso["n_deposited"] >= 5 and iso["v_plus"] > 0
    assert aniso["n_deposited"] > iso["n_deposited"]
    assert sum(iso["n_deposited_quarters"]) == iso["n_deposited_total"]
    assert aniso["near_wall_t_plus"] and 3 < aniso["near_wall_t_plus"][0] < 10 and iso["near_wall_t_plus"] is None
    with open(tmp_path / "deposition.csv") as f:
        head = next(csv.reader(f))
    assert head[:5] == ["tau_plus", "v_plus", "v_plus_isotropic", "n_particles", "n_deposited"]
    assert (tmp_path / "deposition.png").stat().st_size > 10_000


@pytest.mark.openfoam
def test_tracers_stay_well_mixed(tmp_path):
    # the well-mixed condition the Langevin walk's drift is built on (Thomson 1987): tracers released uniform over
    # the pipe stay uniform, in the buffer layer too, where the walk's spread falls as y^2 (a walk without the
    # drift collects them there: the discrete walk's deposition runs end with 8 - 16x the mean at y+ = 2 - 10)
    spec = D.short_spec()
    flow_dir = tmp_path / "flow"
    flow = D.solve_pipe_flow(spec.pipe, flow_dir)
    D.export_wall(flow_dir)
    r = D.run_well_mixed(spec, flow_dir, flow, tmp_path / "well-mixed", particles=1000)
    bands = {b["band"]: b for b in r["bands"]}
    assert r["passed"], r["bands"]
    # the near-wall band itself, within 3 of its standard deviations (~0.13 for 1,000 tracers)
    assert abs(bands["0-10"]["concentration"] - 1) <= 3 * bands["0-10"]["sigma"]
    assert bands["0-10"]["expected_count"] > 50


@pytest.mark.parametrize("args, message", [
    (["--particles", "5"], "--particles 5 is out of range; allowed: 10 to 100000"),
    (["--duration-plus", "50"], "--duration-plus 50 is out of range; allowed: 100 to 100000"),
    (["--tau-plus", "1,x"], "--tau-plus '1,x' is not a comma-separated list of numbers from 0.05 to 1000"),
    (["--tau-plus", "0.01"], "--tau-plus '0.01' is not a comma-separated list of numbers from 0.05 to 1000"),
    (["--np", "0"], "--np 0 is out of range; allowed: 1 to 64"),
])
def test_bad_options_are_one_line_and_write_nothing(tmp_path, args, message):
    import subprocess
    import sys

    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "contraction.cli", "deposition-validation", "--out", str(out), *args],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.strip() == f"contraction: error: {message}"
    assert not out.exists()
