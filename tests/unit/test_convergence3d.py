"""Convergence of the oblique impact in LIGGGHTS' scheme: e_t and rebound spin against steps per contact.

The replica is LIGGGHTS bit for bit (tests/e2e/test_verlet3d.py), so its errors are LIGGGHTS'
errors.  Scene: Chung & Ooi's test 4 style, sphere on a rigid plane at 3.9 m/s, no spin, starting
in touch (as the pipeline's contact scene), incidence 10, 30, 45, 75 deg; mu = 0.3.
Reference: the same scheme at REFERENCE_STEPS (8x the finest compared), so the reference error is
below 1/8 of the smallest one measured.  Metric: max over the angles of |e_t - e_t_ref| and of
|omega R / v - (omega R / v)_ref|.  Run ``python tests/unit/test_convergence3d.py`` for the table.
"""

import numpy as np
import pytest

from mastercurve.physics import verlet3d as V
from mastercurve.models import replica_kernel
from mastercurve.physics.hooke import hooke_coefficients_3d
from mastercurve.physics.linear import sphere_mass_kg

R, M, SPEED, MU = 0.005, sphere_mass_kg(2700.0, 0.01), 3.9, 0.3
ANGLES_DEG = np.array([10.0, 30.0, 45.0, 75.0])
STEPS = np.array([50, 100, 200, 400, 800, 1600])
REFERENCE_STEPS = 12800
FIT_FROM = 100  # the order is fitted over N >= FIT_FROM
SETTINGS = {  # name: (model, e, tangential_damping, limit_force)
    "hooke e=0.5 td on lf off": ("hooke", 0.5, True, False),
    "hooke e=0.5 td off lf on": ("hooke", 0.5, False, True),
    "hertz e=0.5 td off lf on": ("hertz", 0.5, False, True),
    "hertz e=1": ("hertz", 1.0, True, False),
}


def contact_time_s(model, law, normal_speed):
    if model == "hooke":
        return np.pi * np.sqrt(M / hooke_coefficients_3d(law.take([0]), R, M)[0][0]) * np.ones_like(normal_speed)
    k_h = 4.0 / 3.0 * law.youngs_eff_Pa[0] * np.sqrt(R)
    return 2.868 * (4.0 / 3.0 * M / k_h) ** 0.4 * normal_speed ** -0.2  # Johnson (1985) sec. 11.4


def study(model, e, td, lf, steps=STEPS, reference_steps=REFERENCE_STEPS):
    """``(err_e_t, err_spin)`` of shape ``(len(steps),)``: max over ANGLES_DEG against the reference."""
    law = V.material_coefficients(replica_kernel(model), 7e10, 0.33, V.RIGID_WALL_YOUNGS_PA, 0.33, e, MU, char_vel_m_per_s=SPEED,
                        tangential_damping=td, limit_force=lf)
    ns = np.append(steps, reference_steps)
    a, n = (g.ravel() for g in np.meshgrid(np.radians(ANGLES_DEG), ns, indexing="ij"))
    v0 = np.column_stack([np.sin(a), 0 * a, -np.cos(a)]) * SPEED
    dt = contact_time_s(model, law, np.array([SPEED]))[0] / n  # N steps per contact at the full speed
    run = (1.6 * contact_time_s(model, law, -v0[:, 2]) / dt).astype(int)
    x0 = np.column_stack([0 * a, 0 * a, np.full(a.size, R)])
    s = V.wall_impact(law.take(np.zeros(a.size, dtype=int)), R, M, x0, v0, 0.0, dt, run)
    assert (s.x_m[:, 2] > R).all()  # every case has left the wall
    e_t = (s.v_m_per_s[:, 0] / v0[:, 0]).reshape(ANGLES_DEG.size, ns.size)
    spin = (s.omega_rad_per_s[:, 1] * R / SPEED).reshape(ANGLES_DEG.size, ns.size)
    return tuple(np.abs(q[:, :-1] - q[:, -1:]).max(axis=0) for q in (e_t, spin))


def observed_order(steps, err):
    sel = steps >= FIT_FROM
    return -np.polyfit(np.log(steps[sel]), np.log(err[sel]), 1)[0]


@pytest.mark.parametrize("name", ["hooke e=0.5 td off lf on", "hertz e=0.5 td off lf on", "hertz e=1"])
def test_observed_order(name):
    model, e, td, lf = SETTINGS[name]
    err_et, err_w = study(model, e, td, lf)
    p_et, p_w = observed_order(STEPS, err_et), observed_order(STEPS, err_w)
    if e < 1.0:
        # damped: first order, as the normal direction (README): measured 1.03-1.05
        assert 0.8 <= p_et <= 1.3 and 0.8 <= p_w <= 1.3
        # e_t error ~ C / N with C = 0.38 (hooke) / 0.43 (hertz) at N = 1600 (measured): 1e-4 needs N ~ 4300
        assert 0.2 / STEPS[-1] < err_et[-1] < 0.8 / STEPS[-1]
    else:
        # elastic normal force: faster, measured 1.71 (e_t) and 1.81 (spin); e_t within 1e-4 from N = 200
        assert p_et >= 1.2 and p_w >= 1.2
        assert err_et[STEPS == 200][0] < 1e-4


if __name__ == "__main__":
    print(f"max over {ANGLES_DEG.tolist()} deg of |x - x_ref|, reference N = {REFERENCE_STEPS}")
    print(f"{'setting':28s} {'quantity':10s} " + " ".join(f"{n:>8d}" for n in STEPS) + "   order")
    for name, (model, e, td, lf) in SETTINGS.items():
        for label, err in zip(("e_t", "omega R/v"), study(model, e, td, lf)):
            print(f"{name:28s} {label:10s} " + " ".join(f"{x:8.1e}" for x in err)
                  + f"   {observed_order(STEPS, err):.2f}")
