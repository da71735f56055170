"""What LIGGGHTS' ``tangential history`` does differently from the textbook model, measured on LIGGGHTS.

Run ``python tests/e2e/behaviours.py [steps_per_contact]`` for the table; ``test_behaviours.py``
asserts it.  Every LIGGGHTS number is a real LIGGGHTS run (one process per
setting, all angles in it); the replica (bit-identical, asserted) supplies the
per-step diagnostics and, with one behaviour switched to the textbook one
(``verlet3d.TEXTBOOK_OPTIONS``), the textbook model at the same dt, so a
difference is the behaviour and not the discretisation.

Scene: Chung & Ooi's test 4 (a sphere on a rigid plane at 3.9 m/s, no spin),
here with an aluminium-like sphere (E = 70 GPa, nu = 0.33, 2700 kg/m^3, D = 10 mm),
mu = 0.3 and requested e = 0.5 (Hooke: charVel = 3.9 m/s).  Theory in the sliding
regime (theta > arctan(3.5 mu (1 + e)) = 57.6 deg): the rigid-body gross-sliding
limit of ``mastercurve.physics.sliding.rigid_rebound`` with LIGGGHTS' own normal
restitution of the same run (so the normal scheme's own error cancels).

Behaviours:
(a) the tangential dashpot is added after the Coulomb check (tangential_model_history.h:212-217):
    ``|Ft| = |kt s + gammat vtr|`` exceeds ``mu |Fn|`` in stick steps.  Removed by
    ``tangential_damping off``.
(b) with ``limitForce off`` the Coulomb limit ``mu |Fn|`` (line 175) acts while ``Fn < 0`` at the end
    of the contact.  Removed by ``limitForce on``.
(c) ``model hertz``: ``Ft = -kt(delta) s`` (lines 162-166 with normal_model_hertz.h:232-235) scales the
    stored spring with the overlap, where the incremental textbook spring keeps it.  No switch removes
    it in ``tangential history``; ``model hooke`` (constant kt) does not have it.
(d) the lever arm ``R - delta/2`` (surface_model_default.h:176) instead of ``R``: the spin falls short by
    about the mean ``delta/(2R)``.  No switch.
(e) with a dashpot the normal force jumps to ``gamman vn`` at the first touch while the spring starts at 0:
    a stick phase of finite duration begins every contact (sliding.py), so even (a) and (b) removed the
    sliding limit is not met exactly.  Absent for e = 1.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

from mastercurve.studies.impact3d import LawSpec, run_wall
from mastercurve.physics import verlet3d as V
from mastercurve.models import replica_kernel
from mastercurve.physics.hooke import hooke_coefficients_3d
from mastercurve.physics.linear import sphere_mass_kg
from mastercurve.physics.sliding import rigid_rebound

YOUNGS, POISSON, DENSITY, DIAMETER, MU, SPEED, E_SET = 7.0e10, 0.33, 2700.0, 0.01, 0.3, 3.9, 0.5
ANGLES_DEG = np.array([5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 75.0, 85.0])
RADIUS = 0.5 * DIAMETER
MASS = sphere_mass_kg(DENSITY, DIAMETER)


def _law(model, e, td, lf):
    return V.material_coefficients(replica_kernel(model), YOUNGS, POISSON, V.RIGID_WALL_YOUNGS_PA, POISSON, e, MU, char_vel_m_per_s=SPEED,
                         tangential_damping=td, limit_force=lf)


def contact_time_s(model, law, normal_speed):
    """Undamped contact time: Hooke ``pi sqrt(m / kn)``; Hertz Johnson's ``2.868 (4 m / (3 k_H))^(2/5) v^(-1/5)``."""
    if model == "hooke":
        return np.pi * np.sqrt(MASS / hooke_coefficients_3d(law, RADIUS, MASS)[0][0])
    k_h = 4.0 / 3.0 * law.youngs_eff_Pa[0] * np.sqrt(RADIUS)
    return 2.868 * (4.0 / 3.0 * MASS / k_h) ** 0.4 * normal_speed ** -0.2


def impacts(model, e, td, lf, angles_deg, steps_per_contact, workdir, textbook_runs=()):
    """LIGGGHTS (and the replica, asserted equal) for one setting at all angles; the replica with each of
    ``textbook_runs`` (tuples of options).  Returns a dict of per-angle arrays."""
    law = _law(model, e, td, lf)
    ang = np.radians(angles_deg)
    v0 = np.column_stack([np.sin(ang), 0.0 * ang, -np.cos(ang)]) * SPEED
    vn0 = -v0[:, 2]
    dt = float(contact_time_s(model, law, SPEED) / steps_per_contact)
    steps = int(1.6 * contact_time_s(model, law, vn0.min()) / dt)
    spec = LawSpec(model, YOUNGS, POISSON, V.RIGID_WALL_YOUNGS_PA, POISSON, e, MU, char_vel=SPEED,
                   tangential_damping=td, limit_force=lf)
    x0, fin = run_wall(spec, np.full(ang.size, DIAMETER), DENSITY, np.full(ang.size, RADIUS), v0, 0.0 * v0, dt,
                       steps, workdir)
    rep = V.wall_impact(law, RADIUS, MASS, x0, v0, 0.0 * v0, dt, steps)
    if not (np.array_equal(rep.v_m_per_s, fin.v) and np.array_equal(rep.omega_rad_per_s, fin.omega)):
        raise AssertionError(f"replica and LIGGGHTS differ for {model} e={e} td={td} lf={lf}")
    out = {"v0": v0, "liggghts": (fin.v, fin.omega), "diag": rep, "dt": dt, "steps": steps}
    for opts in textbook_runs:
        t = V.wall_impact(law, RADIUS, MASS, x0, v0, 0.0 * v0, dt, steps, textbook=opts)
        out[opts] = (t.v_m_per_s, t.omega_rad_per_s)
    return out


def observables(v0, v, omega):
    """``e_n``, ``e_t = v_t'/v_t0``, contact-point rebound angle (deg), spin ``omega_y`` (rad/s)."""
    e_n = v[:, 2] / -v0[:, 2]
    e_t = v[:, 0] / v0[:, 0]
    theta_r = np.degrees(np.arctan2(v[:, 0] - RADIUS * omega[:, 1], v[:, 2]))
    return e_n, e_t, theta_r, omega[:, 1]


def against_theory(v0, v, omega):
    """``(d e_t, d theta_r [deg], d omega / omega)`` against the gross-sliding limit with the run's own e_n."""
    e_n, e_t, theta_r, w = observables(v0, v, omega)
    ref = rigid_rebound(-v0[:, 2], v0[:, 0], 0.0, RADIUS, MU, e_n)
    return e_t - ref.e_t, theta_r - np.degrees(ref.rebound_angle), w / ref.omega - 1.0, ref.sliding


def table(steps_per_contact=200, workdir=None):
    """Rows ``(behaviour, model, setting, angle, d_e_t, d_theta_r_deg, d_omega_rel, note)`` measured on LIGGGHTS."""
    workdir = Path(workdir or tempfile.mkdtemp(prefix="behaviours_"))
    rows = []
    k = [0]

    def run(*args, **kw):
        k[0] += 1
        return impacts(*args, workdir=workdir / f"run{k[0]}", **kw)

    test_angle = 75.0
    i75 = int(np.flatnonzero(ANGLES_DEG == test_angle)[0])
    for model in ("hooke", "hertz"):
        for td, lf in ((True, False), (True, True), (False, False), (False, True)):
            r = run(model, E_SET, td, lf, ANGLES_DEG, steps_per_contact,
                    textbook_runs=(("cap_after_damping",), ("no_friction_when_attractive",)))
            de, dth, dw, sliding = against_theory(r["v0"], *r["liggghts"])
            assert sliding[i75]
            d = r["diag"]
            note = (f"max|Ft|/(mu|Fn|) = {d.ratio_max[i75]:.2f}, stick steps over the limit "
                    f"{d.stick_over_limit_steps[i75]}/{d.contact_steps[i75]}, "
                    f"friction impulse while Fn<0 = {d.attractive_impulse_N_s[i75] / (MASS * MU * -r['v0'][i75, 2]):.4f}"
                    f" mu m v_n0")
            rows.append(("LIGGGHTS", model, f"tangential_damping {'on' if td else 'off'}, limitForce "
                                            f"{'on' if lf else 'off'}", test_angle, de[i75], dth[i75], dw[i75], note))
            if td:
                de2, dth2, dw2, _ = against_theory(r["v0"], *r[("cap_after_damping",)])
                rows.append(("(a) removed in the replica: |Ft| capped after the damping", model,
                             f"tangential_damping on, limitForce {'on' if lf else 'off'}", test_angle, de2[i75],
                             dth2[i75], dw2[i75], ""))
            if not lf:
                de3, dth3, dw3, _ = against_theory(r["v0"], *r[("no_friction_when_attractive",)])
                rows.append(("(b) friction part removed in the replica: limit mu max(Fn, 0)", model,
                             f"tangential_damping {'on' if td else 'off'}, limitForce off", test_angle, de3[i75],
                             dth3[i75], dw3[i75], ""))
    # (c): Hertz, elastic normal force (no (a), (b), (e)), sticking/microslip angles
    r = run("hertz", 1.0, True, False, ANGLES_DEG, steps_per_contact, textbook_runs=(("incremental_stiffness",),))
    _, e_t, th, w = observables(r["v0"], *r["liggghts"])
    _, e_t_inc, th_inc, w_inc = observables(r["v0"], *r[("incremental_stiffness",)])
    for i, a in enumerate(ANGLES_DEG):
        if a <= 45.0:
            rows.append(("(c) Hertz kt(delta) s against the incremental spring (same dt)", "hertz", "e = 1", a,
                         e_t[i] - e_t_inc[i], th[i] - th_inc[i], w[i] / w_inc[i] - 1.0,
                         f"LIGGGHTS e_t = {e_t[i]:.5f}, rebound angle {th[i]:.3f} deg"))
    # (d): lever arm, e = 1 sliding (no (a), (b), (e)): spin deficit
    for model in ("hooke", "hertz"):
        r = run(model, 1.0, True, False, ANGLES_DEG, steps_per_contact)
        de, dth, dw, _ = against_theory(r["v0"], *r["liggghts"])
        rows.append(("(d) lever arm R - delta/2", model, "e = 1", test_angle, de[i75], dth[i75], dw[i75],
                     "d e_t is round-off: the sliding limit holds exactly with e = 1"))
    return rows


def format_table(rows):
    head = f"{'behaviour / run':62s} {'model':6s} {'settings':44s} {'theta':>5s} {'d e_t':>10s} " \
           f"{'d theta_r':>10s} {'d w/w':>10s}  note"
    lines = [head, "-" * len(head)]
    for b, m, s, a, de, dth, dw, note in rows:
        lines.append(f"{b[:62]:62s} {m:6s} {s[:44]:44s} {a:5.0f} {de:+10.2e} {dth:+10.3f} {dw:+10.2e}  {note}")
    return "\n".join(lines)


if __name__ == "__main__":
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    print(f"steps per contact: {n}; d = LIGGGHTS (or replica variant) minus the theory of its row")
    print(format_table(table(n)))
