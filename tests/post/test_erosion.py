"""Erosion models against hand-computed values, the paper's f(alpha) discontinuity, the registry."""

import numpy as np
import pytest

from erosion_post.erosion import MODEL_NAMES, ErosionContext, WallMaterial, get_model
from erosion_post.erosion.ecrc import EcrcModel
from erosion_post.erosion.paper import PaperModel
from erosion_post.errors import InputError
from erosion_post.params import AnalysisParams

CTX = ErosionContext(particle_diameter=0.65e-3, wall=WallMaterial())
deg = np.radians


def test_paper_model_values_and_discontinuity():
    m = PaperModel()
    # f(30 deg) = 5.9e-5 * 900 - 7.2e-5 * 30 = 0.05094 (alpha in degrees in the polynomial)
    assert m.angle_function(deg(30.0)) == pytest.approx(0.05094)
    # f(80 deg) = 0.75 cos^2(80) sin(-96 deg) - 0.21 sin^2(80) + 0.83 = -0.0224914 - 0.203668 + 0.83 = 0.603841
    assert m.angle_function(deg(80.0)) == pytest.approx(0.603841, rel=1e-5)
    # ER = 7.8e-8 * 0.35 * 2^1.57 * 0.05094 = 2.73e-8 * 2.96905 * 0.05094 = 4.12895e-9 kg/kg
    assert m.mass_loss(2.0, deg(30.0)) == pytest.approx(4.12895e-9, rel=1e-5)
    below, above = m.discontinuity()
    # below: 0.2891 - 0.00504 = 0.28406 ; above: 0.83 - 0.087253 - 0.185435 = 0.557312
    assert below == pytest.approx(0.28406) and above == pytest.approx(0.557312, rel=1e-5)
    assert m.angle_function(deg(69.999)) == pytest.approx(below, rel=1e-4)
    assert m.angle_function(deg(70.001)) == pytest.approx(above, rel=1e-4)
    # below -b/a = 1.22 deg the polynomial is negative: clipped to zero erosion
    assert m.angle_function(deg(1.0)) == 0.0 and m.angle_function(0.0) == 0.0


def test_finnie():
    m = get_model("finnie", CTX)
    # c rho v^2 / (p psi K) = 0.5 * 7750 * 9 / (2.9e9 * 4) = 3.00647e-6 for v = 3 m/s
    # 10 deg (tan < 1/3): f = sin 20 - 3 sin^2 10 = 0.342020 - 0.090461 = 0.251559 -> 7.5631e-7
    assert m.mass_loss(3.0, deg(10.0)) == pytest.approx(7.5631e-7, rel=1e-4)
    # 45 deg: f = cos^2(45) / 3 = 1/6 -> 5.01078e-7 ; normal incidence: 0
    assert m.mass_loss(3.0, deg(45.0)) == pytest.approx(5.01078e-7, rel=1e-5)
    assert m.mass_loss(3.0, deg(90.0)) == pytest.approx(0.0, abs=1e-20)
    # continuous at tan(a) = 1/3
    a0 = np.arctan(1 / 3)
    assert m.angle_function(a0 - 1e-9) == pytest.approx(m.angle_function(a0 + 1e-9), rel=1e-6)


def test_dnv():
    m = get_model("dnv", CTX)
    # F(30) = 0.6 * (0.5 + 7.2 * 0.25)^0.6 * (1 - exp(-10.472)) = 0.6 * 1.648301 * 0.9999717 = 0.988953
    assert m.angle_function(deg(30.0)) == pytest.approx(0.988953, rel=1e-5)
    # E = 2e-9 * 3^2.6 * F = 2e-9 * 17.3986 * 0.988953 = 3.44128e-8 kg/kg
    assert m.mass_loss(3.0, deg(30.0)) == pytest.approx(3.44128e-8, rel=1e-4)
    assert m.angle_function(deg(90.0)) == pytest.approx(0.6)


def test_oka():
    m = get_model("oka", ErosionContext(particle_diameter=326e-6, wall=WallMaterial()))
    # Hv = 2.9 GPa: n1 = 0.71 * 2.9^0.14 = 0.824124 ; n2 = 2.4 * 2.9^-0.94 = 0.882180 ; k2 = 2.3 * 2.9^0.038 = 2.394965
    assert (m.n1, m.n2, m.k2) == pytest.approx((0.824124, 0.882180, 2.394965), rel=1e-5)
    # at the reference speed and size, normal incidence: E90 = 65 * 2.9^-0.12 = 57.2037 mm3/kg
    # mass loss = 57.2037e-9 m3/kg * 7750 kg/m3 = 4.43329e-4 kg/kg
    assert m.mass_loss(104.0, deg(90.0)) == pytest.approx(4.43329e-4, rel=1e-5)
    # 30 deg: g = 0.5^0.824124 * (1 + 2.9 * 0.5)^0.882180 = 0.564825 * 2.204561 = 1.24517 (ln 2.45 = 0.896088)
    assert m.angle_function(deg(30.0)) == pytest.approx(1.24517, rel=5e-5)


def test_ecrc():
    m = get_model("ecrc", CTX)
    assert isinstance(m, EcrcModel) and m.name == "ecrc"
    assert (m.C, m.n, m.Fs, m.brinell) == (2.17e-7, 2.41, 0.2, 285.0)
    # F(0.5 rad) = 2.7 - 2.5275 + 1.36625 - 0.395625 + 0.044375 = 1.1875
    assert m.angle_function(0.5) == pytest.approx(1.1875)
    # ER = 2.17e-7 * 285^-0.59 * 0.2 * 3^2.41 * 1.1875 = 2.17e-7 * 0.035617 * 0.2 * 14.1210 * 1.1875 = 2.59206e-8
    assert m.mass_loss(3.0, 0.5) == pytest.approx(2.59206e-8, rel=1e-4)
    # Zhang et al. 2007: F = 5.40 t - 10.11 t^2 + 10.93 t^3 - 6.33 t^4 + 1.42 t^5 ;
    # F(pi/2) = 8.48230 - 24.94543 + 42.36233 - 38.53747 + 13.57962 = 0.94135
    t = np.linspace(0.0, np.pi / 2, 31)
    assert m.angle_function(t) == pytest.approx(5.40 * t - 10.11 * t**2 + 10.93 * t**3 - 6.33 * t**4 + 1.42 * t**5)
    assert m.angle_function(np.pi / 2) == pytest.approx(0.94135, rel=1e-5)
    # the sharpness factor of the context replaces the default 0.2
    sharp = get_model("ecrc", ErosionContext(particle_diameter=0.65e-3, sharpness=1.0))
    assert sharp.mass_loss(3.0, 0.5) == pytest.approx(5 * m.mass_loss(3.0, 0.5))


def test_old_name_ahlert_says_ecrc():
    assert "ahlert" not in MODEL_NAMES
    with pytest.raises(InputError) as exc:
        get_model("ahlert", CTX)
    message = str(exc.value)
    assert message.startswith("unknown erosion model 'ahlert'; allowed: paper, finnie, oka, dnv, ecrc")
    assert "E/CRC" in message and "now named 'ecrc'" in message and "\n" not in message
    # the analysis parameters (the library entry point behind the CLI) say the same
    with pytest.raises(InputError, match=r"unknown erosion model 'ahlert'.*now named 'ecrc'"):
        AnalysisParams(models=("paper", "ahlert"))
    assert AnalysisParams().models == MODEL_NAMES and "ecrc" in MODEL_NAMES


def test_every_model_is_non_negative_and_vectorised():
    alpha = np.radians(np.linspace(0, 90, 181))
    for name in MODEL_NAMES:
        er = get_model(name, CTX).mass_loss(np.full(alpha.size, 2.0), alpha)
        assert er.shape == alpha.shape and np.all(er >= -1e-18), name


def test_registry_unknown_name():
    with pytest.raises(InputError, match=r"unknown erosion model 'bitter'; allowed: paper, finnie, oka, dnv, ecrc$"):
        get_model("bitter", CTX)
