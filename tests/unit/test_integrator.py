"""The NumPy replica of LIGGGHTS' scheme and the stability limit."""

import numpy as np
import pytest

from mastercurve.physics.integrator import liggghts_verlet, restitution_from_frame
from mastercurve.physics.linear import contact_time_s, exact_rebound, impact_speed_m_per_s, sphere_mass_kg
from mastercurve.physics.stability import largest_stable_dt_s, spectral_radius

M = sphere_mass_kg(1000.0, 0.01)
R = 0.005
KAPPA = 1000.0
V0 = impact_speed_m_per_s(1.0)
TC = contact_time_s(M, KAPPA)


def test_fast_mode_matches_replay():
    """Skipping free flight and stopping after separation changes e only by round-off (1e-12)."""
    eta = np.array([0.0, 0.05, 0.2, 0.5])
    dt = TC / 512
    n = np.full(4, int(1.2 * TC / dt) + int(np.sqrt(2.0 / 9.81) / dt) + 10)
    args = (M, R, KAPPA, eta, R + 1.0, 0.0, dt, n)
    replay = liggghts_verlet(*args, replay=True)
    fast = liggghts_verlet(*args)
    e_replay, _ = restitution_from_frame(replay.z_m, replay.vz_m_per_s, R, 1.0)
    e_fast, _ = restitution_from_frame(fast.z_m, fast.vz_m_per_s, R, 1.0)
    np.testing.assert_allclose(e_fast, e_replay, atol=1e-12)


def test_cases_are_independent():
    """A case gives the same bits alone or beside others with other step counts."""
    eta = np.array([0.0, 0.1, 0.3])
    dt = np.array([TC / 100, TC / 300, TC / 1000])
    n = np.array([150, 460, 1500])
    together = liggghts_verlet(M, R, KAPPA, eta, R, -V0, dt, n, replay=True)
    for i in range(3):
        alone = liggghts_verlet(M, R, KAPPA, eta[i], R, -V0, dt[i], n[i], replay=True)
        assert alone.z_m == together.z_m[i] and alone.vz_m_per_s == together.vz_m_per_s[i]


def test_first_order_convergence():
    """e converges as dt^1 (the dashpot sees the half-step velocity; the force jumps at contact end)."""
    eta = 0.3 * 2.0 * np.sqrt(KAPPA * M)
    exact = exact_rebound(M, KAPPA, eta, V0).e
    errors = []
    for n_per in (256, 512, 1024, 2048):
        dt = TC / n_per
        final = liggghts_verlet(M, R, KAPPA, eta, R, -V0, dt, int(1.3 * TC / dt), replay=True)
        errors.append(abs(restitution_from_frame(final.z_m, final.vz_m_per_s, R, 1.0)[0] - exact))
    order = np.polyfit(np.log([256, 512, 1024, 2048]), np.log(errors), 1)[0]
    assert -order == pytest.approx(1.0, abs=0.25)  # observed order within 0.25 of 1


def test_stability_limit():
    # undamped velocity Verlet: stable for omega0 dt < 2 (radius 1), unstable beyond
    assert spectral_radius(1.99, 0.0) == pytest.approx(1.0, abs=1e-9)
    assert spectral_radius(2.01, 0.0) > 1.0
    omega0 = np.sqrt(KAPPA / M)
    assert largest_stable_dt_s(M, KAPPA, 0.0) == pytest.approx(2.0 / omega0, rel=1e-9)
    # damping lowers the limit
    assert largest_stable_dt_s(M, KAPPA, 5.0) < 2.0 / omega0
