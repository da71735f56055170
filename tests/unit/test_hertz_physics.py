"""Hertz contact physics (mastercurve.physics.hertz): LIGGGHTS' parameters, scaling, contact time, RK4.

What every law must satisfy (replica force, reference, collapse, scheme error, deck) is in test_laws.py.
"""

import math

import numpy as np
import pytest

from mastercurve.physics.accurate import accurate_rebound
from mastercurve.physics.hertz import (HERTZ_CONTACT_CONSTANT, beta_from_restitution,
                                       damping_group, effective_youngs_modulus_Pa, hertz_contact_time_s,
                                       hertz_parameters_from_material, hertz_stiffness_parameters,
                                       hertz_stiffness_wall_force, hertz_wall_force, overlap_scale_m, pi_hertz,
                                       restitution_hertz, restitution_model_hertz)
from mastercurve.physics.laws import HertzDamped
from mastercurve.physics.linear import sphere_mass_kg

RHO, D = 2500.0, 1.0e-3
M, R = sphere_mass_kg(RHO, D), 0.5 * D
Y, NU, Y_WALL, NU_WALL = 5.0e7, 0.3, 1.0e9, 0.25
E_REQUESTED = np.array([0.06, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.0])
# RK4 with the x^(1/4) dashpot is first order: |e - e_requested| <= C / N with C = 0.018 measured
RK4_CONSTANT = 0.025


def test_effective_modulus_and_beta_closed_forms():
    assert effective_youngs_modulus_Pa(Y, NU, Y, NU) == pytest.approx(Y / (2.0 * (1.0 - NU ** 2)), rel=1e-15)
    assert beta_from_restitution(1.0) == 0.0
    e = 0.5
    assert beta_from_restitution(e) == pytest.approx(math.log(e) / math.hypot(math.log(e), math.pi), rel=1e-15)


def test_parameters_as_liggghts_assembles_them():
    """kn = 4/3 Y* sqrt(R d), gamman = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R d) m): k_H = kn / sqrt(d), c = gamman / d^(1/4)."""
    p = hertz_parameters_from_material(Y, NU, Y_WALL, NU_WALL, 0.5, M, R)
    delta = 1.0e-6
    y_eff = 1.0 / ((1 - NU ** 2) / Y + (1 - NU_WALL ** 2) / Y_WALL)
    kn = 4.0 / 3.0 * y_eff * math.sqrt(R * delta)
    gamman = -2.0 * math.sqrt(5.0 / 6.0) * p.beta * math.sqrt(2.0 * y_eff * math.sqrt(R * delta) * M)
    assert p.k_N_per_m1_5 * math.sqrt(delta) == pytest.approx(kn, rel=1e-14)
    assert p.c * delta ** 0.25 == pytest.approx(gamman, rel=1e-14)
    # LIGGGHTS' Fn = kn d - gamman vn with vn = -v (approach), as the law's F(x, v)
    law = HertzDamped.of(p.k_N_per_m1_5, p.c, 0.25, 1)
    v = 0.3
    assert law.force(delta, v)[0] == pytest.approx(kn * delta + gamman * v, rel=1e-14)
    assert hertz_wall_force(delta, -v, y_eff, p.beta, R, M) == pytest.approx(kn * delta + gamman * v, rel=1e-14)


def test_hertz_stiffness_parameters():
    kn, gamman, delta, v = 2.0e7, 3.0e8, 2.0e-6, 0.4
    k, c = hertz_stiffness_parameters(kn, gamman, M, R)
    expected = math.sqrt(R * delta) * kn * delta + math.sqrt(R * delta) * M * gamman * v
    assert HertzDamped.of(k, c, 0.5, 1).force(delta, v)[0] == pytest.approx(expected, rel=1e-14)
    assert hertz_stiffness_wall_force(delta, -v, kn, gamman, R, M) == pytest.approx(expected, rel=1e-14)


def test_contact_time_constant_and_textbook_form():
    """2 B(2/5, 1/2) (2/5) (15/16)^(2/5) = 2.8683 (Johnson 1985: 2.87); and t_c = 2.868 (m^2 / (R Y*^2 v0))^(1/5)."""
    assert HERTZ_CONTACT_CONSTANT == pytest.approx(2.8683, abs=1e-4)
    p = hertz_parameters_from_material(Y, NU, Y_WALL, NU_WALL, 1.0, M, R)
    v0 = 2.0
    textbook = HERTZ_CONTACT_CONSTANT * (M ** 2 / (R * p.youngs_effective_Pa ** 2 * v0)) ** 0.2
    assert hertz_contact_time_s(M, p.k_N_per_m1_5, v0) == pytest.approx(textbook, rel=1e-14)


def test_undamped_rk4_against_closed_form():
    """e = 1 and contact time t_c (closed form) for the undamped Hertz spring, without gravity."""
    p = hertz_parameters_from_material(Y, NU, Y_WALL, NU_WALL, 1.0, M, R)
    v0 = np.array([0.1, 1.0, 4.0])
    tc = hertz_contact_time_s(M, p.k_N_per_m1_5, v0)
    r = accurate_rebound(M, HertzDamped.of(p.k_N_per_m1_5, 0.0, 0.25, 3), v0, tc / 2000, contact_time_s=tc,
                         gravity_m_per_s2=0.0)
    np.testing.assert_allclose(r.e, 1.0, atol=1e-12)
    np.testing.assert_allclose(r.t_end_s / tc, 1.0, atol=1e-9)
    # peak overlap (5/4)^(2/5) X, to the step's resolution (x is flat at the peak: second order in dt)
    np.testing.assert_allclose(r.overlap_max_m / ((1.25) ** 0.4 * overlap_scale_m(M, p.k_N_per_m1_5, v0)), 1.0,
                               atol=1e-6)


def test_tsuji_damping_gives_requested_e_exactly():
    """Antypov & Elliott (2011): with LIGGGHTS' coefficient the Hertz rebound without gravity is the requested e.

    RK4 error here is first order (the dashpot x^(1/4) is not smooth at contact start and end):
    <= RK4_CONSTANT / N, and it falls as N grows (so the limit is e_requested itself).
    """
    errors = []
    for n in (1000, 4000):
        errors.append(np.abs(restitution_model_hertz(E_REQUESTED, steps_per_contact=n) - E_REQUESTED).max())
        assert errors[-1] <= RK4_CONSTANT / n
    assert errors[1] < errors[0] / 2.0


def test_hertz_e_independent_of_speed_and_material():
    """Scaling (eq 2): with alpha = sqrt(5)|beta| no speed or material enters (no gravity)."""
    e = 0.4
    cases = [(Y, NU, 1000.0, 1e-3, 0.1), (5e8, 0.45, 7000.0, 1e-2, 5.0), (1e6, 0.2, 500.0, 2e-3, 1.0)]
    out = []
    for y, nu, rho, d, v0 in cases:
        m, r = sphere_mass_kg(rho, d), 0.5 * d
        p = hertz_parameters_from_material(y, nu, Y_WALL, NU_WALL, e, m, r)
        assert damping_group(m, p.k_N_per_m1_5, p.c, 0.25, v0) == pytest.approx(math.sqrt(5) * abs(p.beta), rel=1e-12)
        assert pi_hertz(p.c, rho, d, p.k_N_per_m1_5, 0.25, v0) == pytest.approx(
            math.sqrt(math.pi / 6.0) * math.sqrt(5) * abs(p.beta), rel=1e-12)
        tc = hertz_contact_time_s(m, p.k_N_per_m1_5, v0)
        r_ = accurate_rebound(m, HertzDamped.of(p.k_N_per_m1_5, p.c, 0.25, 1), v0, tc / 4000, contact_time_s=tc,
                              gravity_m_per_s2=0.0)
        out.append(r_.e[0])
    np.testing.assert_allclose(out, out[0], atol=1e-9)  # same scaled problem: round-off apart
    assert out[0] == pytest.approx(e, abs=RK4_CONSTANT / 4000)


def test_hertz_stiffness_depends_on_speed_through_v0_to_one_fifth():
    """hertz/stiffness: alpha grows as v0^(1/5); equal alpha gives equal e at different speeds."""
    kn, gamman = 5.0e7, 3.0e8
    k, c = hertz_stiffness_parameters(kn, gamman, M, R)
    a1, a2 = damping_group(M, k, c, 0.5, 1.0), damping_group(M, k, c, 0.5, 32.0)
    assert a2 / a1 == pytest.approx(2.0, rel=1e-12)
    expected = gamman * M ** 0.6 * R ** 0.2 * 1.0 ** 0.2 / kn ** 0.6
    assert a1 == pytest.approx(expected, rel=1e-12)
    # the same alpha reached at two speeds (gamman scaled by 2 at the slower): same e
    tc = hertz_contact_time_s(M, np.array([k, k]), np.array([1.0, 32.0]))
    law = HertzDamped.of(k, np.array([2.0 * c, c]), 0.5, 2)
    r = accurate_rebound(np.array([M, M]), law, np.array([1.0, 32.0]), tc / 4000, contact_time_s=tc,
                         gravity_m_per_s2=0.0)
    assert r.e[0] == pytest.approx(r.e[1], abs=1e-9)
    assert r.e[0] == pytest.approx(float(restitution_hertz(2.0 * a1, 0.5)), abs=1e-6)
    assert 0.0 < r.e[0] < 1.0


def test_limit_force_raises_e():
    """limitForce on ends the contact where F = 0, before the overlap does: e above the requested."""
    e_lf = restitution_model_hertz(np.array([0.1, 0.5, 0.9]), limit_force=True, steps_per_contact=2000)
    assert np.all(e_lf > np.array([0.1, 0.5, 0.9]))

