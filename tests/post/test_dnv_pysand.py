"""erosion-post's DNV model against pysand (Equinor's implementation of DNVGL-RP-O501, test dependency).

erosion-post's ``dnv`` model gives the erosion ratio of one impact, E_m = K U^n F(alpha) in kg of wall per kg of
particles (U impact speed in m/s, alpha impact angle against the wall in rad; RP-O501 2015, Eq. 3.1-3.3).
pysand has no per-impact function of its own; its RP-O501 geometry models are built from the same pieces:
``pysand.erosion.F(a_rad, 'ductile')`` (Eq. 3.3, radians), the material constants of Table 3-1
(``get_material_properties``: K in (m/s)^-n and n, same K = 2e-9, n = 2.6 for every steel grade) and, e.g. in
``pysand.erosion.bend``, E_rel = K F(a) U^n / (rho_t A_t) G C1 GF 1e6 in mm of wall per tonne of sand.
Both are compared: the assembled E_m, and the whole bend model with erosion-post's E_m in place of K F U^n.
"""

import numpy as np
import pysand.erosion as pe  # pinned in the root pyproject.toml [test] extra, installed by make setup
import pytest

from erosion_post.erosion import ErosionContext, get_model

RTOL = 1e-12  # both evaluate the same closed form in float64: they agree to rounding (the brief asked for 1e-6)
SPEEDS = np.array([1.0, 2.0, 5.0, 10.0, 20.0])  # m/s
ANGLES_DEG = np.array([1.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 45.0, 60.0, 75.0, 89.0, 90.0])
STEELS = ("carbon_steel", "duplex", "ss316", "inconel")


@pytest.fixture(scope="module")
def dnv():
    return get_model("dnv", ErosionContext(particle_diameter=0.65e-3))


@pytest.mark.parametrize("material", STEELS)
def test_constants_are_rp_o501_steel(dnv, material):
    _rho_t, K, n, angle_dependency = pe.get_material_properties(material)
    assert (dnv.K, dnv.n) == (K, n) == (2e-9, 2.6)
    assert angle_dependency == "ductile"


def test_angle_function_matches_pysand(dnv):
    alpha = np.radians(np.linspace(0.0, 90.0, 181))
    ours = dnv.angle_function(alpha)
    theirs = np.array([pe.F(float(a), "ductile") for a in alpha])
    np.testing.assert_allclose(ours, theirs, rtol=RTOL, atol=0.0)
    # RP-O501: maximum ~1 near 30 deg, 0.6 at normal incidence, 0 at grazing
    assert ours[-1] == pytest.approx(0.6) and ours[0] == 0.0 and 0.98 < ours.max() < 1.0


@pytest.mark.parametrize("material", STEELS)
def test_erosion_ratio_grid_matches_pysand(dnv, material):
    _rho_t, K, n, angle_dependency = pe.get_material_properties(material)
    u, a = np.meshgrid(SPEEDS, np.radians(ANGLES_DEG))
    ours = dnv.mass_loss(u, a)  # kg/kg
    theirs = np.array([[K * uu**n * pe.F(float(aa), angle_dependency) for uu, aa in zip(ur, ar)]
                       for ur, ar in zip(u, a)])
    assert ours.shape == theirs.shape == (ANGLES_DEG.size, SPEEDS.size)
    np.testing.assert_allclose(ours, theirs, rtol=RTOL, atol=0.0)
    # a hand value for scale: 2e-9 * 10^2.6 * F(30 deg) = 2e-9 * 398.107 * 0.988953 = 7.87418e-7 kg/kg
    assert float(dnv.mass_loss(10.0, np.radians(30.0))) == pytest.approx(7.87418e-7, rel=1e-5)


@pytest.mark.parametrize("R", [0.5, 1.0, 2.0, 5.0, 10.0, 50.0])
def test_bend_model_rebuilt_from_erosion_ratio(dnv, R):
    # pysand.bend (RP-O501 4.3.3): impact angle a = atan(1 / sqrt(2R)) (4.28), A_t = (pi/4) D^2 / sin a (4.23),
    # C1 = 2.5, G = 1 for gamma = d_p / D >= 0.1 >= gamma_c (gamma_c is capped at 0.1), GF = 1
    D, d_p_mm, GF, C1 = 0.04, 5.0, 1.0, 2.5
    rho_t = pe.get_material_properties("duplex")[0]
    a = np.arctan(1.0 / np.sqrt(2.0 * R))
    area = np.pi / 4.0 * D**2 / np.sin(a)
    for u in SPEEDS:
        theirs = pe.bend(float(u), 1000.0, 1e-3, R, GF, D, d_p_mm, material="duplex")  # mm per tonne of sand
        ours = float(dnv.mass_loss(u, a)) / (rho_t * area) * C1 * GF * 1e6
        assert ours == pytest.approx(theirs, rel=RTOL, abs=0.0), (R, u)
