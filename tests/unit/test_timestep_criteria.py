"""The Rayleigh and Hertz time fractions of fix check/timestep/gran (no LIGGGHTS; the e2e test
compares with LIGGGHTS bit for bit).  Tolerances: 1e-15 relative where the same formula is
written differently (round-off of a few operations), exact where the code path is the same.
"""

import math

import pytest

from mastercurve.physics.effective import effective_youngs_modulus_Pa as youngs_modulus_eff_Pa
from mastercurve.physics.timestep_criteria import (HERTZ_TIME_START_S, hertz_time_s, rayleigh_time_s,
                                                   relative_speed_max_m_per_s, timestep_fractions)


def test_rayleigh_time_by_hand():
    r, rho, y, nu = 1e-3, 2500.0, 5e6, 0.25
    shear = y / (2 * (1 + nu))
    expected = math.pi * r * math.sqrt(rho / shear) / (0.1631 * nu + 0.8766)
    assert float(rayleigh_time_s(r, rho, y, nu)) == pytest.approx(expected, rel=1e-15)
    # proportional to r and to sqrt(rho / Y) (1e-15: round-off)
    assert float(rayleigh_time_s(2 * r, 4 * rho, y, nu)) == pytest.approx(4 * expected, rel=1e-15)


def test_hertz_time_by_hand_uses_the_whole_mass_and_half_the_radius():
    r, rho, y, nu, v = 1e-3, 2500.0, 5e6, 0.25, 2.0
    y_eff = 1.0 / (2 * (1 - nu ** 2) / y)  # like types: Y / (2 (1 - nu^2))
    assert float(youngs_modulus_eff_Pa(y, nu, y, nu)) == pytest.approx(y_eff, rel=1e-15)
    m = 4.0 / 3.0 * math.pi * r ** 3 * rho  # not m / 2
    expected = 2.87 * (m ** 2 / ((r / 2) * y_eff ** 2 * v)) ** 0.2
    assert float(hertz_time_s(r, rho, y_eff, v)) == pytest.approx(expected, rel=1e-15)
    # t_H ~ v^(-1/5) (1e-14: round-off of pow)
    assert float(hertz_time_s(r, rho, y_eff, 32 * v)) == pytest.approx(expected / 2, rel=1e-14)


def test_relative_speed():
    assert relative_speed_max_m_per_s(0.3) == 0.6  # 2 v_max
    assert relative_speed_max_m_per_s(0.3, vmax_keyword=0.5) == 1.0  # the keyword raises v_max
    assert relative_speed_max_m_per_s(0.3, vmax_keyword=0.1) == 0.6  # but never lowers it
    assert relative_speed_max_m_per_s(0.3, mesh_speed_max=0.5) == 0.8  # v_max + v_mesh when larger


def test_fractions_take_the_minimum_over_particles_and_like_types_only():
    y, nu = (5e6, 7e10), (0.25, 0.3)
    dt = 1e-6
    fr, fh = timestep_fractions(dt, [1e-3, 2e-3], [2500.0, 2500.0], [1, 1], y, nu, 1.0)
    assert fr == dt / float(rayleigh_time_s(1e-3, 2500.0, 5e6, 0.25))  # the smaller particle; same code path
    y_eff = float(youngs_modulus_eff_Pa(5e6, 0.25, 5e6, 0.25))  # type 1 with itself; the stiff type 2 unused
    assert fh == dt / float(hertz_time_s(1e-3, 2500.0, y_eff, 2.0))


def test_no_motion_leaves_the_hertz_time_at_its_start_value():
    fr, fh = timestep_fractions(1e-6, [1e-3], [2500.0], [1], [5e6], [0.25], 0.0)
    assert fh == 1e-6 / HERTZ_TIME_START_S and fr > 0
