"""The 3-D replica (no LIGGGHTS): reductions, symmetries and conservation laws, and the sliding closed forms."""

import numpy as np
import pytest

from mastercurve.physics import verlet3d as V
from mastercurve.models import REPLICA_3D_LAWS, replica_kernel
from mastercurve.physics.hooke import hooke_coefficients_3d
from mastercurve.physics.effective import effective_shear_modulus_Pa, effective_youngs_modulus_Pa
from mastercurve.physics.integrator import liggghts_verlet
from mastercurve.physics.linear import sphere_mass_kg
from mastercurve.physics.sliding import (SOLID_SPHERE_INERTIA, hertz_kt_over_kn, liggghts_sliding_threshold_ratio,
                                         rigid_rebound, sliding_threshold_angle, sliding_threshold_ratio)

Y, NU, RHO, D, SPEED = 7.0e10, 0.33, 2700.0, 0.01, 3.9
R, M = 0.5 * D, sphere_mass_kg(RHO, D)


def _law(model, e=0.5, mu=0.3, **kw):
    return V.material_coefficients(replica_kernel(model), Y, NU, V.RIGID_WALL_YOUNGS_PA, NU, e, mu, char_vel_m_per_s=SPEED, **kw)


def _oblique(angles_deg, speed=SPEED):
    a = np.radians(angles_deg)
    return np.column_stack([np.sin(a), 0 * a, -np.cos(a)]) * speed


def test_rigid_wall_modulus_is_exact():
    """1e30 Pa gives the Y* and G* of a rigid plane to the last bit (tolerance 0)."""
    assert effective_youngs_modulus_Pa(Y, NU, V.RIGID_WALL_YOUNGS_PA, NU) == Y / (1.0 - NU * NU)
    assert effective_shear_modulus_Pa(Y, NU, V.RIGID_WALL_YOUNGS_PA, NU) == 1.0 / (2.0 * (2.0 - NU) * (1.0 + NU) / Y)


def test_head_on_reduces_to_the_normal_replica_bit_for_bit():
    """mu = 0, v_t = 0: model hooke's z motion is integrator.liggghts_verlet with kappa = kn, eta = gamman."""
    law = _law("hooke", e=np.array([0.3, 0.7, 1.0]), mu=0.0)
    kn, _, gamman, _ = hooke_coefficients_3d(law, R, M)
    dt = np.pi * np.sqrt(M / kn[0]) / 300
    n = 3
    x0 = np.column_stack([np.zeros(n), np.zeros(n), np.full(n, R)])
    v0 = np.column_stack([np.zeros(n), np.zeros(n), np.full(n, -SPEED)])
    s = V.wall_impact(law, R, M, x0, v0, 0.0, dt, 450, gravity_m_per_s2=9.81)
    ref = liggghts_verlet(M, R, kn, gamman, R, -SPEED, dt, 450, gravity_m_per_s2=9.81, replay=True)
    np.testing.assert_array_equal(s.v_m_per_s[:, 2], ref.vz_m_per_s)  # tolerance 0
    np.testing.assert_array_equal(s.x_m[:, 2], ref.z_m)
    assert (s.v_m_per_s[:, :2] == 0).all() and (s.omega_rad_per_s == 0).all()


@pytest.mark.parametrize("model", REPLICA_3D_LAWS)
def test_frictionless_keeps_tangential_velocity_and_spin(model):
    """mu = 0: every contact step slips with a zero cap, so no tangential force acts at all (tolerance 0).

    Started just above the wall: a contact that already exists at the run's setup (zero spring, so
    ``kt |s| > mu |Fn|`` is false) gets one stick evaluation, ``Ft = -gammat vtr``, even with mu = 0
    (tangential_model_history.h:178, 212-217) -- a LIGGGHTS quirk asserted below.
    """
    law = _law(model, mu=0.0)
    v0 = _oblique([20.0, 60.0])
    w0 = np.array([[10.0, -30.0, 5.0]] * 2)
    x0 = np.array([[0.0, 0.0, R * (1 + 1e-4)]] * 2)
    s = V.wall_impact(law, R, M, x0, v0, w0, 1e-7, 600)
    assert (s.contact_steps > 50).all()
    np.testing.assert_array_equal(s.v_m_per_s[:, :2], v0[:, :2])  # no tangential force at all
    np.testing.assert_array_equal(s.omega_rad_per_s, w0)
    x0[:, 2] = R  # touching at setup: the one damping half-kick (Hooke; Hertz's gammat ~ sqrt(delta) is 0 there)
    s = V.wall_impact(law, R, M, x0, v0, w0, 1e-7, 600)
    assert (s.v_m_per_s[:, 0] != v0[:, 0]).all() == (model == "hooke")


@pytest.mark.parametrize("model", REPLICA_3D_LAWS)
def test_angular_momentum_about_the_contact_point(model):
    """The wall's force passes through the contact point: m R v_x + I w_y is conserved up to the lever arm.

    LIGGGHTS' torque arm is R - delta/2, so dL/dt = (delta/2) F_x and |dL| <= delta_max/2 int |F_x| dt,
    which is delta_max |J| / 2 where F_x keeps its sign (gross sliding: the angles here).
    """
    law = _law(model, e=1.0)
    v0 = _oblique([66.0, 70.0, 75.0, 85.0])
    x0 = np.column_stack([np.zeros(4), np.zeros(4), np.full(4, R * (1 + 1e-4))])
    s = V.wall_impact(law, R, M, x0, v0, 0.0, 5e-8, 2500)
    inertia = SOLID_SPHERE_INERTIA * M * R * R
    l0 = M * R * v0[:, 0]
    l1 = M * R * s.v_m_per_s[:, 0] + inertia * s.omega_rad_per_s[:, 1]
    impulse = M * np.abs(s.v_m_per_s[:, 0] - v0[:, 0])
    vn0 = -v0[:, 2]
    if model == "hooke":  # undamped peak overlaps (e = 1)
        delta_max = vn0 * np.sqrt(M / hooke_coefficients_3d(law, R, M)[0])
    else:
        delta_max = (5.0 * M * vn0 ** 2 / (4.0 * 4.0 / 3.0 * law.youngs_eff_Pa * np.sqrt(R))) ** 0.4
    dl = np.abs(l1 - l0)
    assert (dl <= impulse * delta_max / 2).all()
    assert (dl >= 0.1 * impulse * delta_max / 2).all()  # and of that order: it is the lever arm


@pytest.mark.parametrize("model", REPLICA_3D_LAWS)
def test_pair_momentum_and_symmetry(model):
    """Two spheres: linear momentum conserved to round-off; swapping i and j mirrors the result exactly."""
    law = V.material_coefficients(replica_kernel(model), Y, NU, Y, NU, 0.6, 0.4, char_vel_m_per_s=SPEED)
    rng = np.random.default_rng(3)
    n = 6
    ri, rj = 0.005, 0.003
    mi, mj = sphere_mass_kg(RHO, 2 * ri), sphere_mass_kg(RHO, 2 * rj)
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1)[:, None]
    xi = np.zeros((n, 3))
    xj = nrm * (ri + rj) * 1.0001
    vi, wi, wj = rng.normal(size=(n, 3)), 300 * rng.normal(size=(n, 3)), 300 * rng.normal(size=(n, 3))
    vj = vi - 3.0 * nrm + rng.normal(size=(n, 3))
    a_i, a_j = V.sphere_impact(law, ri, mi, xi, vi, wi, rj, mj, xj, vj, wj, 5e-8, 1500)
    assert (a_i.contact_steps > 20).all()
    p0 = mi * vi + mj * vj
    p1 = mi * a_i.v_m_per_s + mj * a_j.v_m_per_s
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-13 * np.abs(p0).max())  # round-off of ~1e3 steps
    b_j, b_i = V.sphere_impact(law, rj, mj, xj, vj, wj, ri, mi, xi, vi, wi, 5e-8, 1500)
    np.testing.assert_array_equal(b_i.v_m_per_s, a_i.v_m_per_s)  # i <-> j: the formulas are odd, exactly
    np.testing.assert_array_equal(b_j.omega_rad_per_s, a_j.omega_rad_per_s)


def test_rigid_rebound_limits():
    # gross sliding (eq 3 and 6) and the rolling limit e_t = 5/7
    vn, mu, e = 2.0, 0.3, 0.8
    slide = rigid_rebound(vn, 10.0, 0.0, R, mu, e)
    assert slide.sliding and slide.v_t == pytest.approx(10.0 - mu * (1 + e) * vn, rel=1e-15)
    assert slide.omega * R / vn == pytest.approx(mu * (1 + e) / 0.4, rel=1e-15)
    assert np.tan(slide.rebound_angle) == pytest.approx((10.0 / vn - 3.5 * mu * (1 + e)) / e, rel=1e-14)
    roll = rigid_rebound(vn, 0.5, 0.0, R, mu, e)
    assert not roll.sliding and roll.e_t == pytest.approx(5.0 / 7.0, rel=1e-15) and abs(roll.slip) < 1e-15
    # continuous at the threshold, and angular momentum about the contact point conserved
    u_c = sliding_threshold_ratio(mu, e) * vn
    a, b = rigid_rebound(vn, u_c * (1 + 1e-12), 0.0, R, mu, e), rigid_rebound(vn, u_c * (1 - 1e-12), 0.0, R, mu, e)
    assert a.v_t == pytest.approx(b.v_t, rel=1e-10)
    for r in (slide, roll):
        assert M * R * r.v_t + 0.4 * M * R * R * r.omega == pytest.approx(M * R * (10.0 if r is slide else 0.5))
    assert np.degrees(sliding_threshold_angle(0.3, 1.0)) == pytest.approx(64.5366549381284, abs=1e-10)


def test_liggghts_threshold_formula():
    assert hertz_kt_over_kn(NU) == pytest.approx(float(effective_shear_modulus_Pa(Y, NU, 1e30, NU) * 8
                                                       / (4 / 3 * effective_youngs_modulus_Pa(Y, NU, 1e30, NU))), rel=1e-14)
    assert hertz_kt_over_kn(NU, NU, Y, Y) == pytest.approx(hertz_kt_over_kn(NU), rel=1e-14)  # scale-free
    # with e = 1: mu max(1/lambda, 7 - 1/lambda)
    assert liggghts_sliding_threshold_ratio(0.3, 1.0) == pytest.approx(0.3 * 6.0, rel=1e-15)
    assert liggghts_sliding_threshold_ratio(0.3, 0.1) == pytest.approx(0.3 * 10.0, rel=1e-15)  # start-up limits


def test_replica_threshold_converges_to_eq7():
    """At 2000 steps per contact the replica's last all-slip angle is within 0.1 deg of eq 7 (Hooke, e = 1)."""
    law = _law("hooke", e=1.0)
    theta = np.degrees(np.arctan(liggghts_sliding_threshold_ratio(0.3, 1.0)))
    angles = theta + np.array([-0.1, 0.1])
    kn = hooke_coefficients_3d(law.take([0]), R, M)[0][0]
    dt = np.pi * np.sqrt(M / kn) / 2000
    x0 = np.array([[0.0, 0.0, R]] * 2)
    s = V.wall_impact(law, R, M, x0, _oblique(angles), 0.0, dt, 2200)
    assert (s.slip_steps == s.contact_steps).tolist() == [False, True]


def test_normalised_rebound_matches_rigid_rebound():
    from mastercurve.physics.sliding import normalised_rebound

    vn, mu, e = 5.0, 0.3, 0.9
    vt = np.array([0.1, 0.5, 1.0, 5.0, 10.0, 30.0, 70.0])
    ref = rigid_rebound(vn, vt, 0.0, R, mu, e)
    psi_out, spin = normalised_rebound(vt / (mu * vn), e)
    np.testing.assert_allclose(psi_out, ref.slip / (mu * ref.v_n), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(spin, R * ref.omega / (mu * vn), rtol=1e-12)


def test_initial_stick_phase_duration():
    """Damped Hooke contact: the start-up stick steps are t*/dt of sliding.initial_stick_time_hooke.

    Measured at N = 3200 steps per contact: 88 and 37 stick steps against t*/dt = 91.9 and 38.4
    (60, 75 deg); the formula freezes u and v_n at their start values, so it overestimates by a few %.
    """
    from mastercurve.physics.sliding import initial_stick_time_hooke

    law = _law("hooke", e=0.5, tangential_damping=False, limit_force=True)
    kn, kt, gamman, _ = (a[0] for a in hooke_coefficients_3d(law, R, M))
    n = 3200
    dt = np.pi * np.sqrt(M / kn) / n
    v0 = _oblique([60.0, 75.0])
    s = V.wall_impact(law, R, M, np.array([[0.0, 0.0, R]] * 2), v0, 0.0, dt, int(1.3 * n))
    predicted = initial_stick_time_hooke(0.3, gamman, kn, kt, -v0[:, 2], v0[:, 0]) / dt
    stick = s.contact_steps - s.slip_steps
    np.testing.assert_allclose(stick, predicted, rtol=0.06)
