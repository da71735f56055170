"""Inverses (exact, Tsuji, eq 11, eq 14), the model hooke derivation and `calibrate` without LIGGGHTS.

Tolerances are stated inline; flags, statuses and messages are compared exactly.
"""

import math

import numpy as np
import pytest
import yaml

from mastercurve.check.calibrate import CalibrationError, Material, calibrate
from mastercurve.cli.main import InputError, materials_from_csv
from mastercurve.physics.effective import effective_mass_kg, effective_radius_m, effective_youngs_modulus_Pa
from mastercurve.physics.hooke import (hooke_gamman_N_s_per_m, hooke_kn_N_per_m, hooke_stiffness_gamman_N_s_per_m)
from mastercurve.physics.inverse import (critical_eta_N_s_per_m, eq11_is_monotone, eta_exact, eta_no_gravity, pi_eq11,
                                         pi_eq14)
from mastercurve.physics.linear import (exact_rebound, impact_speed_m_per_s, pi_group, restitution_no_gravity,
                                        sphere_mass_kg)
from mastercurve.physics.paper import restitution_eq11, restitution_eq14_of_pi
from mastercurve.models import LAWS
from mastercurve.pipeline.plan import DEFAULT_STEPS_PER_CONTACT

from conftest import REPO

TARGETS = np.array([0.999, 0.99, 0.9, 0.7, 0.5, 0.3, 0.1, 0.03, 0.01, 1e-3])


@pytest.mark.parametrize("rho, kappa, d, h0", [(2500.0, 1e4, 1e-3, 1.0), (500.0, 1e3, 1e-2, 0.05),
                                               (5000.0, 1e5, 1e-4, 2.0)])
def test_exact_inverse_round_trips(rho, kappa, d, h0):
    m = sphere_mass_kg(rho, d)
    v = impact_speed_m_per_s(h0)
    inv = eta_exact(m, kappa, TARGETS, v)
    assert inv.reachable.all()
    # the brief's round-trip requirement: exact e of the returned eta within 1e-10 of the target
    e_back = exact_rebound(m, kappa, inv.eta_N_s_per_m, v).e
    np.testing.assert_allclose(e_back, TARGETS, rtol=0, atol=1e-10)
    # monotone: more damping, less rebound (strict order of the returned eta)
    assert np.all(np.diff(inv.eta_N_s_per_m) > 0)
    assert np.all(inv.eta_N_s_per_m < critical_eta_N_s_per_m(m, kappa))


def test_exact_inverse_with_limit_force_round_trips():
    m, kappa, v = sphere_mass_kg(2500.0, 1e-3), 1e4, impact_speed_m_per_s(1.0)
    targets = TARGETS[:8]  # down to e = 0.03: with limitForce that needs eta past critical damping
    inv = eta_exact(m, kappa, targets, v, limit_force=True)
    assert inv.eta_N_s_per_m[-1] > critical_eta_N_s_per_m(m, kappa)
    e_back = exact_rebound(m, kappa, inv.eta_N_s_per_m, v, limit_force=True).e
    np.testing.assert_allclose(e_back, targets, rtol=0, atol=1e-10)  # same 1e-10 round trip


def test_exact_inverse_flags_the_stuck_region():
    # a slow, soft, heavy sphere: gravity holds it on the wall before any eta reaches e = 1e-9
    m, kappa, v = sphere_mass_kg(5000.0, 1e-2), 1e3, 1e-3
    inv = eta_exact(m, kappa, [0.5, 1e-9], v)
    assert inv.reachable.tolist() == [True, False]
    assert np.isnan(inv.eta_N_s_per_m[1])


def test_no_gravity_inverse_is_tsuji_inverted():
    m, kappa = sphere_mass_kg(2500.0, 1e-3), 1e4
    eta = eta_no_gravity(m, kappa, TARGETS)
    # closed form through closed form: round-off only (1e-13)
    np.testing.assert_allclose(restitution_no_gravity(m, kappa, eta), TARGETS, rtol=1e-13)
    # and the exact rebound without gravity agrees (bisected contact end: 1e-11)
    np.testing.assert_allclose(exact_rebound(m, kappa, eta, 1.0, gravity_m_per_s2=0.0).e, TARGETS, rtol=1e-11)


def test_inverse_rejects_bad_restitution():
    with pytest.raises(ValueError, match=r"restitution e = 1\.5: must satisfy 0 < e <= 1"):
        eta_no_gravity(1.0, 1.0, 1.5)
    with pytest.raises(ValueError, match=r"restitution e = 0\.0"):
        pi_eq14(0.0)


def test_eq11_inverse():
    assert eq11_is_monotone()
    inv = pi_eq11(TARGETS)
    assert inv.in_range.all()
    # the root of a cubic from numpy.roots: 1e-12 in e
    np.testing.assert_allclose(restitution_eq11(inv.pi), TARGETS, rtol=0, atol=1e-12)
    assert np.all((inv.pi >= 0) & (inv.pi <= 1))
    # eq 11 factors as (1 - Pi)(0.8 Pi^2 - 1.1 Pi + 1): e = 0 at exactly Pi = 1 (1e-12: root finding)
    assert pi_eq11(0.0).pi == pytest.approx(1.0, abs=1e-12)
    # a refitted cubic that rises on [0, 1] is flagged, not inverted
    rising = pi_eq11(0.5, coefficients=(0.0, 3.0, -2.0, 1.0))
    assert not eq11_is_monotone((0.0, 3.0, -2.0, 1.0)) and not bool(rising.in_range)


def test_eq14_inverse():
    pi = pi_eq14(TARGETS)
    # closed form: round-off (1e-13)
    np.testing.assert_allclose(restitution_eq14_of_pi(pi), TARGETS, rtol=1e-13)
    assert pi_eq14(1e-300) < math.sqrt(2.0)


def test_hooke_kn_and_gamman_against_hand_computation():
    # 3 mm sphere, rho 2500, type 1: Y = 5e6 Pa, nu = 0.25; wall type 2: Y = 7e10 Pa, nu = 0.3; V = 1 m/s; e = 0.7
    # by hand: Y* = 1 / (0.9375 / 5e6 + 0.91 / 7e10) = 1 / (1.875e-7 + 1.3e-11) = 5332963.58 Pa
    #          m  = 4/3 pi (1.5e-3)^3 2500 = 3.5342917e-5 kg
    #          kn = 16/15 sqrt(1.5e-3) Y* (15 m / (16 sqrt(1.5e-3) Y*))^0.2 = 2421.5579 N/m
    #          gamman = sqrt(4 m kn ln(0.7)^2 / (ln(0.7)^2 + pi^2)) = 0.0660040 N s/m
    y_eff = effective_youngs_modulus_Pa(5e6, 0.25, 7e10, 0.3)
    assert y_eff == pytest.approx(5332963.58, rel=1e-9)  # 9 digits written above
    m = sphere_mass_kg(2500.0, 3e-3)
    assert m == pytest.approx(3.5342917e-5, rel=1e-8)
    kn = hooke_kn_N_per_m(y_eff, effective_radius_m(1.5e-3), effective_mass_kg(m), 1.0)
    assert kn == pytest.approx(2421.5579, rel=1e-8)
    gamman = hooke_gamman_N_s_per_m(m, kn, 0.7)
    assert gamman == pytest.approx(0.0660040, rel=1e-6)
    # gamman is Tsuji's inverse: without gravity it gives exactly the e asked for (round-off, 1e-13)
    assert restitution_no_gravity(m, kn, gamman) == pytest.approx(0.7, rel=1e-13)


def test_hooke_pair_effective_values_and_errors():
    # two equal spheres: m* = m / 2, R* = R / 2 (exact in binary)
    assert effective_mass_kg(2.0, 2.0) == 1.0
    assert effective_radius_m(1e-3, 1e-3) == 5e-4
    with pytest.raises(ValueError, match=r"coefficientRestitution = 0\.0: model hooke needs 0 < e <= 1"):
        hooke_gamman_N_s_per_m(1.0, 1.0, 0.0)


def test_hooke_stiffness_damping_scaling():
    # absolute: the table value; mass-scaled: times m* (exact products)
    assert hooke_stiffness_gamman_N_s_per_m(0.25, 2.0, absolute_damping=True) == 0.25
    assert hooke_stiffness_gamman_N_s_per_m(0.25, 2.0, absolute_damping=False) == 0.5


def test_calibrate_without_liggghts():
    mat = Material("hooke/stiffness", {"kappa": 1e4}, 2500.0, 1e-3, 0.5, float(impact_speed_m_per_s(1.0)),
                   label="glass")
    (res,) = calibrate([mat], run_liggghts=False)
    routes = {r.name: r for r in res.routes}
    assert routes["exact, gravity (recommended)"].e == pytest.approx(0.5, abs=1e-10)  # the round-trip requirement
    # each route's e is the exact e of its eta (recomputed here independently: same function, 1e-15)
    m = sphere_mass_kg(2500.0, 1e-3)
    for name in ("paper eq 11", "paper eq 14"):
        r = routes[name]
        assert exact_rebound(m, 1e4, r.value, mat.impact_speed_m_per_s).e == pytest.approx(r.e, abs=1e-15)
    # Pi of the recommended eta, and dt = t_c / steps per contact (round-off, 1e-12)
    assert res.pi == pytest.approx(pi_group(res.value, 2500.0, 1e4, 1e-3), rel=1e-12)
    assert res.dt_recommended_s == pytest.approx(res.contact_time_s / DEFAULT_STEPS_PER_CONTACT, rel=1e-12)
    assert res.steps_per_contact == DEFAULT_STEPS_PER_CONTACT  # 0.6 / 1e-4 = 6000, rounded up to 6144
    assert "gamman_abs peratomtypepair 1 " + repr(res.value) in res.snippet
    assert "absolute_damping on" in res.snippet
    assert res.liggghts_status == "not run"


def test_calibrate_rejects_bad_material():
    with pytest.raises(CalibrationError, match=r"e = 1\.0: the target restitution must satisfy 0 < e < 1"):
        calibrate([Material("hooke/stiffness", {"kappa": 1e4}, 2500.0, 1e-3, 1.0, 1.0)], run_liggghts=False)
    with pytest.raises(CalibrationError, match=r"diameter = -0\.001: must be a finite number > 0"):
        calibrate([Material("hooke/stiffness", {"kappa": 1e4}, 2500.0, -1e-3, 0.5, 1.0)], run_liggghts=False)
    with pytest.raises(CalibrationError, match=r"model hooke needs youngs_modulus, poisson_ratio"):
        calibrate([Material("hooke", {"kappa": 1e4}, 2500.0, 1e-3, 0.5, 1.0)], run_liggghts=False)


def test_csv_errors_name_line_and_value(tmp_path):
    law = LAWS["hooke/stiffness"]
    bad = tmp_path / "bad.csv"
    bad.write_text("rho,diameter,kappa,e\n2500,1e-3,1e4,0.5\n2500,abc,1e4,0.5\n")
    with pytest.raises(InputError, match=r"bad\.csv line 3: diameter = 'abc' is not a number"):
        materials_from_csv(bad, law, 9.81)
    missing = tmp_path / "missing.csv"
    missing.write_text("rho,diameter,e\n2500,1e-3,0.5\n")
    with pytest.raises(InputError, match=r"missing column\(s\) kappa"):
        materials_from_csv(missing, law, 9.81)
    both = tmp_path / "both.csv"
    both.write_text("rho,diameter,kappa,e,h0,impact_velocity\n2500,1e-3,1e4,0.5,1,2\n")
    with pytest.raises(InputError, match=r"line 2: give h0 or impact_velocity, not both"):
        materials_from_csv(both, law, 9.81)
    hertz = tmp_path / "hertz.csv"
    hertz.write_text("rho,diameter,e,kn\n2500,1e-3,0.5,5e7\n")
    with pytest.raises(InputError, match=r"model hertz needs rho, diameter, e, youngs_modulus"):
        materials_from_csv(hertz, LAWS["hertz"], 9.81)


def test_default_steps_per_contact_is_the_configs():
    text = (REPO / "config" / "config.yaml").read_text()
    # the default config leaves the time step to the planner and says which it is
    assert "timestep" not in yaml.safe_load(text)
    assert f"timestep: {{steps_per_contact: {DEFAULT_STEPS_PER_CONTACT}}} is the default" in text
