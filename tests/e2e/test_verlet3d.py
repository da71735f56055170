"""End to end: the 3-D NumPy replica against the real LIGGGHTS, bit for bit.

Oblique impacts of spheres on the plane z = 0 (``fix wall/gran ... zplane``) and of
two free spheres (``pair_style gran``), ``model hooke`` and ``model hertz`` with
``tangential history``, over the ``tangential_damping``, ``limitForce`` and
``ktToKnUser`` switches, from sticking (5 deg) to gross sliding (85 deg), with and
without initial spin.  Each parameter set is one LIGGGHTS process with all its
cases.  The replica runs the same steps from the positions LIGGGHTS holds and
must give the same doubles for v, omega and x: tolerance 0 (the same IEEE
operations in the same order; Debian's amd64 build has no FMA contraction).
"""

import numpy as np
import pytest

from mastercurve.studies.impact3d import LawSpec, run_spheres, run_wall
from mastercurve.physics import verlet3d as V
from mastercurve.models import replica_kernel
from mastercurve.physics.hooke import hooke_coefficients_3d
from mastercurve.physics.linear import sphere_mass_kg

pytestmark = [pytest.mark.liggghts, pytest.mark.usefixtures("liggghts")]

# Chung & Ooi (2011) test-4 style material (alumina-like): E = 3.8e11 Pa would need
# hard_particles as well; any E > 1e9 exercises it.  Aluminium-like here.
YOUNGS, POISSON, DENSITY, DIAMETER = 7.0e10, 0.33, 2700.0, 0.01
ANGLES_DEG = np.array([5.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0])
SPEED = 3.9  # m/s, Chung & Ooi's test-4 impact speed
STEPS_PER_CONTACT = 120
SETTINGS = [  # (model, restitution, tangential_damping, limit_force, kt_to_kn)
    ("hooke", 0.5, True, False, False),
    ("hooke", 0.5, False, True, True),
    ("hooke", 1.0, True, False, True),
    ("hertz", 0.5, True, False, False),
    ("hertz", 0.5, False, True, False),
    ("hertz", 1.0, True, True, False),
]


def _law(spec, youngs_j, poisson_j):
    return V.material_coefficients(replica_kernel(spec.model), spec.youngs, spec.poisson, youngs_j, poisson_j, spec.restitution,
                         spec.friction, char_vel_m_per_s=spec.char_vel, tangential_damping=spec.tangential_damping,
                         limit_force=spec.limit_force, kt_to_kn=spec.kt_to_kn)


def _dt(spec, radius, mass, normal_speed_min):
    """``(dt, steps)``: ~STEPS_PER_CONTACT steps per contact at the full speed (Hooke: ``pi sqrt(m/kn)``;
    Hertz: Johnson's ``2.87 (m^2 / (R Y*^2 v))^(1/5)``) and a run 2.5 times the longest contact (Hertz: the
    slowest normal speed)."""
    law = _law(spec, V.RIGID_WALL_YOUNGS_PA, spec.poisson)
    if spec.model == "hooke":
        kn = hooke_coefficients_3d(law, radius, mass)[0][0]
        tc = tc_max = np.pi * np.sqrt(mass / kn)
    else:
        k_h = 4.0 / 3.0 * law.youngs_eff_Pa[0] * np.sqrt(radius)
        tc = 2.87 * (mass * mass / (k_h * k_h * SPEED)) ** 0.2 * (4.0 / 3.0) ** 0.4
        tc_max = tc * (SPEED / normal_speed_min) ** 0.2
    dt = float(tc / STEPS_PER_CONTACT)
    return dt, int(2.5 * tc_max / dt)


def _wall_cases():
    ang = np.radians(ANGLES_DEG)
    v = np.column_stack([np.sin(ang), 0.0 * ang, -np.cos(ang)]) * SPEED
    w = np.zeros_like(v)
    # the same angles again with backspin and with a spin about the normal and x
    w2 = np.zeros_like(v)
    w2[:, 1] = -2.0 * SPEED / (0.5 * DIAMETER)
    w2[:, 2] = 300.0
    v3 = v.copy()
    v3[:, 1] = 0.3 * SPEED
    return np.vstack([v, v, v3]), np.vstack([w, w2, w2[:, ::-1]])


@pytest.mark.parametrize("model,e,td,lf,kt", SETTINGS)
def test_wall_bit_for_bit(tmp_path, model, e, td, lf, kt):
    spec = LawSpec(model, YOUNGS, POISSON, V.RIGID_WALL_YOUNGS_PA, POISSON, e, 0.3, char_vel=SPEED,
                   tangential_damping=td, limit_force=lf, kt_to_kn=kt)
    v0, w0 = _wall_cases()
    n = v0.shape[0]
    r, m = 0.5 * DIAMETER, sphere_mass_kg(DENSITY, DIAMETER)
    dt, steps = _dt(spec, r, m, -v0[:, 2].max())
    z0 = np.full(n, r * (1.0 + 1e-4))
    x0, fin = run_wall(spec, np.full(n, DIAMETER), DENSITY, z0, v0, w0, dt, steps, tmp_path)
    s = V.wall_impact(_law(spec, V.RIGID_WALL_YOUNGS_PA, POISSON), r, m, x0, v0, w0, dt, steps)
    assert (s.contact_steps > 0.5 * STEPS_PER_CONTACT).all()  # every case had its contact ...
    assert (fin.v[:, 2] > 0.0).all() and (fin.x[:, 2] > r).all()  # ... and left the wall
    np.testing.assert_array_equal(s.v_m_per_s, fin.v)  # tolerance 0
    np.testing.assert_array_equal(s.omega_rad_per_s, fin.omega)
    np.testing.assert_array_equal(s.x_m, fin.x)
    assert (s.slip_steps[:7] > 0).sum() >= 3 and (s.slip_steps < s.contact_steps).any()  # both regimes seen


@pytest.mark.parametrize("model,e,td,lf,kt", SETTINGS)
def test_spheres_bit_for_bit(tmp_path, model, e, td, lf, kt):
    spec = LawSpec(model, YOUNGS, POISSON, 2.0e11, 0.29, e, 0.3, char_vel=SPEED, tangential_damping=td,
                   limit_force=lf, kt_to_kn=kt)
    rng = np.random.default_rng(14)
    n = 12
    di, dj = DIAMETER, 0.6 * DIAMETER
    normal = rng.normal(size=(n, 3))
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    xrel = normal * (0.5 * (di + dj) * (1.0 + 1e-4))
    ang = np.radians(np.linspace(5.0, 85.0, n))  # incidence of the relative velocity on the line of centres
    side = np.cross(normal, rng.normal(size=(n, 3)))
    side /= np.linalg.norm(side, axis=1)[:, None]
    vrel = SPEED * (-np.cos(ang)[:, None] * normal + np.sin(ang)[:, None] * side)  # v_j - v_i
    vi = 0.3 * rng.normal(size=(n, 3))
    vj = vi + vrel
    wi = 200.0 * rng.normal(size=(n, 3))
    wj = np.where(np.arange(n)[:, None] % 2 == 0, -wi, 200.0 * rng.normal(size=(n, 3)))  # equal and opposite spins
    mi, mj = sphere_mass_kg(DENSITY, di), sphere_mass_kg(DENSITY, dj)
    meff, reff = mi * mj / (mi + mj), 0.5 * di * 0.5 * dj / (0.5 * di + 0.5 * dj)
    dt, steps = _dt(spec, reff, meff, SPEED * np.cos(ang).min())
    x0i, x0j, fi, fj = run_spheres(spec, np.full(n, di), DENSITY, np.full(n, dj), DENSITY, xrel, vi, wi, vj, wj,
                                   dt, steps, tmp_path)
    law = _law(spec, spec.youngs, spec.poisson)  # both spheres are atom type 1
    si, sj = V.sphere_impact(law, 0.5 * di, mi, x0i, vi, wi, 0.5 * dj, mj, x0j, vj, wj, dt, steps)
    assert (si.contact_steps > 0.5 * STEPS_PER_CONTACT).all()
    gap = np.linalg.norm(fi.x - fj.x, axis=1) - 0.5 * (di + dj)
    assert (gap > 0.0).all()  # separated at the end
    for rep, lig in ((si, fi), (sj, fj)):
        np.testing.assert_array_equal(rep.v_m_per_s, lig.v)  # tolerance 0
        np.testing.assert_array_equal(rep.omega_rad_per_s, lig.omega)
        np.testing.assert_array_equal(rep.x_m, lig.x)


def test_setup_damping_kick_with_zero_friction(tmp_path):
    """A contact that exists when ``run`` starts gets one tangential dashpot half-kick even with mu = 0.

    At setup the spring is zero and not updated (shearupdate = 0), so ``kt |s| > mu |Fn|`` is false
    and the stick branch adds ``-gammat vtr`` (tangential_model_history.h:178, 212-217); every later
    step slips with a zero cap.  Measured on LIGGGHTS and reproduced bit for bit by the replica.
    """
    spec = LawSpec("hooke", YOUNGS, POISSON, V.RIGID_WALL_YOUNGS_PA, POISSON, 0.5, 0.0, char_vel=SPEED)
    r, m = 0.5 * DIAMETER, sphere_mass_kg(DENSITY, DIAMETER)
    ang = np.radians([20.0, 60.0])
    v0 = np.column_stack([np.sin(ang), 0 * ang, -np.cos(ang)]) * SPEED
    w0 = np.array([[10.0, -30.0, 5.0]] * 2)
    x0, fin = run_wall(spec, np.full(2, DIAMETER), DENSITY, np.full(2, r), v0, w0, 1e-7, 600, tmp_path)
    s = V.wall_impact(_law(spec, V.RIGID_WALL_YOUNGS_PA, POISSON), r, m, x0, v0, w0, 1e-7, 600)
    np.testing.assert_array_equal(s.v_m_per_s, fin.v)  # tolerance 0
    np.testing.assert_array_equal(s.omega_rad_per_s, fin.omega)
    assert (np.abs(fin.v[:, 0] - v0[:, 0]) > 1e-3).all()  # measured -0.0047 and -0.0112 m/s with mu = 0
