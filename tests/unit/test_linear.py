"""Closed-form rebound (mastercurve.physics.linear) against independent facts."""

import numpy as np
import pytest

from mastercurve.physics.integrator import liggghts_verlet, restitution_from_frame
from mastercurve.physics.linear import (PI_CRITICAL, contact_time_s, damping_ratio, eta_from_pi, exact_rebound,
                                        impact_speed_m_per_s, pi_group, restitution_no_gravity, sphere_diameter_m,
                                        sphere_mass_kg)

M = sphere_mass_kg(2500.0, 1e-3)
KAPPA = 1e4
V0 = impact_speed_m_per_s(1.0)


def test_mass_and_contact_time():
    # m = rho pi D^3 / 6; t_c = pi sqrt(m / kappa); rtol 1e-15 is round-off
    assert sphere_mass_kg(1000.0, 0.01) == pytest.approx(1000.0 * np.pi * 1e-6 / 6.0, rel=1e-15)
    assert contact_time_s(1.0, 1.0) == pytest.approx(np.pi, rel=1e-15)


def test_sphere_diameter_inverts_the_mass():
    # D = (6 m / (pi rho))^(1/3) of the mass of D: rtol 1e-15 is round-off (a few ulp through the cube root)
    d = np.array([1e-4, 1e-3, 2e-3, 0.05])
    assert sphere_diameter_m(2500.0, sphere_mass_kg(2500.0, d)) == pytest.approx(d, rel=1e-15)
    assert sphere_diameter_m(1000.0 * 6.0 / np.pi, 1.0) == pytest.approx(0.1, rel=1e-15)


def test_pi_roundtrip_and_critical():
    eta = eta_from_pi(0.37, 2500.0, KAPPA, 1e-3)
    assert pi_group(eta, 2500.0, KAPPA, 1e-3) == pytest.approx(0.37, rel=1e-14)
    # Pi_c makes zeta = 1 whatever the material (rtol 1e-14: round-off)
    for rho, kappa, d in [(500.0, 1e3, 1e-4), (5000.0, 1e5, 1e-2)]:
        m = sphere_mass_kg(rho, d)
        assert damping_ratio(m, kappa, eta_from_pi(PI_CRITICAL, rho, kappa, d)) == pytest.approx(1.0, rel=1e-14)


def test_without_gravity_matches_tsuji_and_half_period():
    eta = np.linspace(0.0, 0.9, 10) * 2.0 * np.sqrt(KAPPA * M)  # zeta 0 .. 0.9
    r = exact_rebound(M, KAPPA, eta, V0, gravity_m_per_s2=0.0)
    gamma = eta / (2 * M)
    wd = np.sqrt(KAPPA / M - gamma ** 2)
    # bisection to the spacing of doubles: rtol 1e-12 covers the root's conditioning
    np.testing.assert_allclose(r.t_end_s, np.pi / wd, rtol=1e-12)
    np.testing.assert_allclose(r.e, restitution_no_gravity(M, KAPPA, eta), rtol=1e-11, atol=1e-14)


def test_undamped_with_gravity_is_elastic():
    r = exact_rebound(M, KAPPA, 0.0, V0)
    assert r.leaves
    assert r.e == pytest.approx(1.0, abs=1e-12)  # energy is conserved exactly


def test_overdamped_with_gravity_is_stuck():
    eta = 1.5 * 2.0 * np.sqrt(KAPPA * M)
    r = exact_rebound(M, KAPPA, eta, V0)
    assert not r.leaves and r.e == 0.0 and np.isinf(r.t_end_s)


def test_gravity_lowers_e_and_stuck_boundary_below_critical():
    zeta = np.linspace(0.05, 0.999, 200)
    eta = zeta * 2.0 * np.sqrt(KAPPA * M)
    slow = impact_speed_m_per_s(1e-4)  # gravity matters at low impact speed
    with_g = exact_rebound(M, KAPPA, eta, slow)
    without = restitution_no_gravity(M, KAPPA, eta)
    assert np.all(with_g.e <= without + 1e-15)
    assert (~with_g.leaves).any() and with_g.leaves.any()  # some near-critical cases stick
    # once stuck, stuck for every larger damping
    first_stuck = np.argmax(~with_g.leaves)
    assert not with_g.leaves[first_stuck:].any()


@pytest.mark.parametrize("limit_force", [False, True])
def test_exact_matches_fine_integration(limit_force):
    """Both contact-end criteria against the replica at 2^16 steps per contact (error ~1e-5)."""
    zeta = np.array([0.0, 0.1, 0.3, 0.6, 0.85, 1.2, 2.0])
    eta = zeta * 2.0 * np.sqrt(KAPPA * M)
    tc = contact_time_s(M, KAPPA)
    dt = tc / 2 ** 16
    exact = exact_rebound(M, KAPPA, eta, V0, limit_force=limit_force)
    n = int(3 * tc / dt)
    final = liggghts_verlet(M, 5e-4, KAPPA, eta, 5e-4, -V0, dt, n, limit_force=limit_force)
    e, _ = restitution_from_frame(final.z_m, final.vz_m_per_s, 5e-4, 1.0)
    # first-order scheme: error about 0.6 / N = 1e-5 at N = 2^16; 5e-5 bounds it
    np.testing.assert_allclose(e, exact.e, atol=5e-5)
    np.testing.assert_allclose(final.overlap_max_m, exact.overlap_max_m, rtol=1e-3)
