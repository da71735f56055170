"""End to end: LIGGGHTS in the gross-sliding regime against the rigid-body limit (mastercurve.physics.sliding).

Elastic normal contact (e = 1: no dashpot, so no initial stick phase and no
attractive force), mu = 0.3, no initial spin: the rigid limit slides
throughout above theta_c = arctan(3.5 mu (1 + e)) = 64.54 deg; LIGGGHTS' spring
is capped in every step above the lower angle of eq 7 of sliding.py
(Hooke 60.95, ktToKnUser 46.40, Hertz 61.62 deg).
"""

import numpy as np
import pytest

from mastercurve.studies.impact3d import LawSpec, run_wall
from mastercurve.physics import verlet3d as V
from mastercurve.models import replica_kernel
from mastercurve.physics.hooke import KT_TO_KN_USER, hooke_coefficients_3d
from mastercurve.physics.linear import sphere_mass_kg
from mastercurve.physics.sliding import (hertz_kt_over_kn, liggghts_sliding_threshold_angle, rigid_rebound,
                                         sliding_threshold_angle)

pytestmark = [pytest.mark.liggghts, pytest.mark.usefixtures("liggghts")]

YOUNGS, POISSON, DENSITY, DIAMETER, MU, SPEED = 7.0e10, 0.33, 2700.0, 0.01, 0.3, 3.9
N = 200  # steps per contact at the full speed


def _setup(model, kt_to_kn=False, restitution=1.0):
    spec = LawSpec(model, YOUNGS, POISSON, V.RIGID_WALL_YOUNGS_PA, POISSON, restitution, MU, char_vel=SPEED,
                   tangential_damping=True, limit_force=False, kt_to_kn=kt_to_kn)
    law = V.material_coefficients(replica_kernel(model), YOUNGS, POISSON, V.RIGID_WALL_YOUNGS_PA, POISSON, restitution, MU,
                        char_vel_m_per_s=SPEED, kt_to_kn=kt_to_kn)
    return spec, law


def _run(tmp_path, model, angles_deg, kt_to_kn=False):
    spec, law = _setup(model, kt_to_kn)
    r, m = 0.5 * DIAMETER, sphere_mass_kg(DENSITY, DIAMETER)
    ang = np.radians(angles_deg)
    v0 = np.column_stack([np.sin(ang), 0.0 * ang, -np.cos(ang)]) * SPEED
    vn0 = -v0[:, 2]
    if model == "hooke":
        kn = hooke_coefficients_3d(law, r, m)[0][0]
        tc = np.pi * np.sqrt(m / kn)
        tc_max = tc
        overlap_max = vn0 * np.sqrt(m / kn)  # undamped linear spring
    else:
        k_h = 4.0 / 3.0 * law.youngs_eff_Pa[0] * np.sqrt(r)
        tc = 2.868 * (4.0 / 3.0 * m / k_h) ** 0.4 * SPEED ** -0.2  # Johnson (1985) sec. 11.4
        tc_max = tc * (SPEED / vn0.min()) ** 0.2
        overlap_max = (5.0 * m * vn0 ** 2 / (4.0 * k_h)) ** 0.4
    dt = tc / N
    steps = int(1.5 * tc_max / dt)
    x0, fin = run_wall(spec, np.full(ang.size, DIAMETER), DENSITY, np.full(ang.size, r), v0, 0.0 * v0, dt, steps,
                       tmp_path)
    rep = V.wall_impact(law, r, m, x0, v0, 0.0 * v0, dt, steps)
    np.testing.assert_array_equal(rep.v_m_per_s, fin.v)  # the replica's diagnostics are LIGGGHTS' (tolerance 0)
    np.testing.assert_array_equal(rep.omega_rad_per_s, fin.omega)
    return v0, fin, rep, overlap_max


@pytest.mark.parametrize("model", ["hooke", "hertz"])
def test_gross_sliding_limit(tmp_path, model):
    angles = np.array([66.0, 70.0, 75.0, 80.0, 85.0])
    v0, fin, rep, overlap_max = _run(tmp_path, model, angles)
    r = 0.5 * DIAMETER
    vn0 = -v0[:, 2]
    e_n = fin.v[:, 2] / vn0
    assert (rep.slip_steps == rep.contact_steps).all()  # LIGGGHTS slid in every contact step
    own = rigid_rebound(vn0, v0[:, 0], 0.0, r, MU, e_n)  # the limit with LIGGGHTS' own normal restitution
    ideal = rigid_rebound(vn0, v0[:, 0], 0.0, r, MU, 1.0)
    assert own.sliding.all() and ideal.sliding.all()
    e_t = fin.v[:, 0] / v0[:, 0]
    # |Ft| = mu |Fn| in every step along a fixed direction: Delta v_t = mu Delta v_n to round-off (measured <= 2e-15)
    np.testing.assert_allclose(e_t, own.e_t, rtol=0, atol=1e-13)
    # against e = 1 exactly: the normal scheme's O(dt^2) error |1 - e_n| <= (pi/N)^2, times mu / tan(theta)
    assert (np.abs(1.0 - e_n) <= (np.pi / N) ** 2).all()
    np.testing.assert_array_less(np.abs(e_t - ideal.e_t), 2.0 * MU * (np.pi / N) ** 2 / np.tan(np.radians(angles)))
    # spin: the lever arm R - delta/2 makes it short of the limit by the mean delta/(2R), at most delta_max/(2R)
    deficit = 1.0 - fin.omega[:, 1] / own.omega
    assert (deficit > 0.0).all()
    np.testing.assert_array_less(deficit, overlap_max / (2.0 * r))
    np.testing.assert_array_less(0.3 * overlap_max / (2.0 * r), deficit)  # and it is of that order (measured ~0.6)
    # contact-point rebound angle (eq 6) from the same impulses
    theta_r = np.arctan2(fin.v[:, 0] - r * fin.omega[:, 1], fin.v[:, 2])
    np.testing.assert_allclose(theta_r, own.rebound_angle, rtol=0, atol=overlap_max.max() / r)


@pytest.mark.parametrize("model,kt_to_kn", [("hooke", False), ("hooke", True), ("hertz", False)])
def test_sliding_threshold_angle(tmp_path, model, kt_to_kn):
    lam = {("hooke", False): 1.0, ("hooke", True): KT_TO_KN_USER}.get((model, kt_to_kn), None)
    lam = hertz_kt_over_kn(POISSON) if lam is None else lam
    theta_l = np.degrees(liggghts_sliding_threshold_angle(MU, lam))
    assert theta_l < np.degrees(sliding_threshold_angle(MU, 1.0)) - 2.5  # below the rigid threshold (64.54 deg)
    # at N = 200 the discrete threshold lies within 0.5 deg of eq 7 (measured)
    angles = theta_l + np.array([-3.0, -1.0, 1.0, 3.0])
    v0, fin, rep, _ = _run(tmp_path, model, angles, kt_to_kn)
    slides_throughout = rep.slip_steps == rep.contact_steps
    assert slides_throughout.tolist() == [False, False, True, True]
    # where every step slipped LIGGGHTS gives the gross-sliding e_t of eq 3 (own e_n) although the rigid
    # contact would roll there: the contact point leaves backwards
    e_n = fin.v[:, 2] / -v0[:, 2]
    own = rigid_rebound(-v0[:, 2], v0[:, 0], 0.0, 0.5 * DIAMETER, MU, e_n)
    assert not own.sliding[:3].any()  # theta_l + 1 deg is below the rigid threshold for every law here
    sliding_e_t = 1.0 - MU * (1.0 + e_n) / np.tan(np.radians(angles))
    np.testing.assert_allclose((fin.v[:, 0] / v0[:, 0])[2:], sliding_e_t[2:], rtol=0, atol=1e-13)
    slip_after = fin.v[:, 0] - 0.5 * DIAMETER * fin.omega[:, 1]
    assert (slip_after[2:3] < 0.0).all()
