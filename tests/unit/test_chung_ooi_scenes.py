"""Chung & Ooi's tests 1-3, 7, 8 without LIGGGHTS: closed forms, the time-series peaks, the plan, the replica's series."""

import math

import numpy as np
import pytest

from mastercurve.models.deckvalues import series_file_name
from mastercurve.models.oblique import contact_peaks
from mastercurve.physics import verlet3d as V
from mastercurve.models import replica_kernel
from mastercurve.physics.hertz import HERTZ_CONTACT_CONSTANT, hertz_elastic_impact
from mastercurve.physics.sliding import rigid_pair_rebound, rigid_rebound
from mastercurve.studies.chung_ooi import load_config, plan_impacts

from conftest import REPO

CONFIG = REPO / "config" / "chung_ooi_2011.yaml"


def test_hertz_elastic_impact_consistent():
    m, r, y, v = 2.0, 0.01, 3e10, 3.0
    p = hertz_elastic_impact(m, r, y, v)
    k = 4.0 / 3.0 * y * math.sqrt(r)
    assert 0.4 * k * p.overlap_max_m ** 2.5 == pytest.approx(0.5 * m * v * v, rel=1e-14)  # energy at the peak
    assert p.force_max_N == pytest.approx(k * p.overlap_max_m ** 1.5, rel=1e-15)
    assert HERTZ_CONTACT_CONSTANT == pytest.approx(2.868, abs=5e-4)
    assert p.contact_time_s == pytest.approx(2.868 * (m * m / (r * y * y * v)) ** 0.2, rel=2e-4)
    # t_c = 2 (delta_max / v) (2/5) B(2/5, 1/2)
    half = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)
    assert p.contact_time_s == pytest.approx(2.0 * half * p.overlap_max_m / v, rel=1e-14)


def test_hertz_elastic_impact_matches_the_replica_at_fine_steps():
    law = V.material_coefficients(replica_kernel("hertz"), 7e10, 0.3, V.RIGID_WALL_YOUNGS_PA, 0.3, 1.0, 0.0)
    r, rho = 0.1, 2699.0
    m = rho * 4.0 / 3.0 * math.pi * r ** 3
    p = hertz_elastic_impact(m, r, law.youngs_eff_Pa[0], 0.2)
    n = 2000
    dt = float(p.contact_time_s) / n
    s = V.wall_impact(law, r, m, [[0, 0, r + 0.1 * dt]], [[0, 0, -0.2]], [[0, 0, 0]], dt, int(1.2 * n), record=True)
    peaks = contact_peaks(r - s.series_x_m[:, :, 2], np.linalg.norm(s.series_f_N, axis=2), dt)
    assert abs(peaks["contact_time_s"][0] - p.contact_time_s) <= dt * (1 + 1e-9)  # one step
    assert peaks["overlap_max_m"][0] == pytest.approx(p.overlap_max_m, rel=1.5 / n ** 2)
    assert peaks["force_max_N"][0] == pytest.approx(p.force_max_N, rel=2.25 / n ** 2)
    assert peaks["contact_time_interp_s"][0] == pytest.approx(p.contact_time_s, rel=1.0 / n ** 2)
    np.testing.assert_array_equal(s.series_x_m[-1], s.x_m)  # the series ends in the final state


def test_contact_peaks_of_a_sampled_half_sine():
    dt, t_c = 0.01, 1.0
    t = np.arange(0, 150) * dt - 0.2
    overlap = np.where((t > 0) & (t < t_c), np.sin(np.pi * t / t_c), np.where(t <= 0, t, t_c - t))
    force = np.maximum(overlap, 0.0) * 3.0
    p = contact_peaks(overlap[:, None], force[:, None], dt)
    assert abs(p["contact_time_s"][0] - t_c) <= dt * (1 + 1e-9)  # one frame
    assert p["contact_time_interp_s"][0] == pytest.approx(t_c, abs=1e-3)
    assert p["force_max_N"][0] == pytest.approx(3.0, rel=1e-3)


def test_rigid_pair_rebound_reduces_to_the_wall_and_conserves_momentum():
    vn, u0, m, r, mu, e = 0.2, -1.0, 3.0, 0.1, 0.4, 0.5
    for slip in (u0, -0.05):  # sliding and sticking
        wall = rigid_rebound(vn, 0.0, -slip / r, r, mu, e)
        pair = rigid_pair_rebound(vn, slip, m, m * 1e18, r, 5 * r, mu, e)
        assert pair.domega_i + (-slip / r) == pytest.approx(wall.omega, rel=1e-12)
        assert pair.dv_t_i == pytest.approx(wall.v_t, abs=1e-15)
        assert bool(pair.sliding) == bool(wall.sliding)
    p = rigid_pair_rebound(vn, -2.0, 2.0, 5.0, 0.1, 0.3, mu, e)
    assert 2.0 * p.dv_t_i + 5.0 * p.dv_t_j == pytest.approx(0.0, abs=1e-15)  # linear momentum
    zero = rigid_pair_rebound(vn, 0.0, 2.0, 2.0, 0.1, 0.1, mu, e)  # test 7: no slip, nothing changes
    assert (zero.dv_t_i, zero.domega_i, zero.slip) == (0.0, 0.0, 0.0)


def test_plan_has_every_test_and_series_only_for_tests_1_2():
    plan = plan_impacts(load_config(CONFIG), steps_per_contact=200)
    counts = plan.groupby("test").size().to_dict()
    assert counts == {1: 2, 2: 2, 3: 20, 4: 68, 5: 48, 6: 34, 7: 68, 8: 68}
    assert set(plan.loc[plan["series_every"] > 0, "test"]) == {1, 2}
    pair = plan[plan["scene"] == "oblique_spheres"]
    assert set(pair["test"]) == {1, 7, 8}
    gap = -pair["xrel_z"] - pair["radius_i"] - pair["radius_j"]
    np.testing.assert_allclose(gap, 0.5 * pair["normal_speed"] * pair["dt"], rtol=1e-9)  # touch within a step
    t8 = pair[pair["test"] == 8]
    assert (t8["radius_j"] == 5 * t8["radius_i"]).all() and (t8["rho_j"] == 1000 * t8["rho_i"]).all()
    np.testing.assert_allclose(plan.loc[plan["test"] == 1, "normal_speed"], 20.0)  # 10 m/s each


def test_series_file_name():
    assert series_file_name("segment_03.dump") == "segment_03_series.dump"
