"""End to end: Chung & Ooi's test 4 with its materials (config/chung_ooi_2011.yaml) on LIGGGHTS.

model hertz, tangential history, 3.9 m/s at 5-85 deg, no spin, R = 2.5 mm, mu = 0.092, e = 0.98,
aluminium oxide (E = 380 GPa: needs hard_particles yes) and aluminium alloy, on LIGGGHTS' rigid
plane (wall type with 1e30 Pa).  The replica must match LIGGGHTS bit for bit; in the sliding
regime (theta > arctan(3.5 mu (1 + e)) = 32.7 deg) LIGGGHTS is compared with the gross-sliding
limit, with LIGGGHTS' own normal restitution, for the settings that remove behaviours (a) and (b)
(tangential_damping off, limitForce on; tests/e2e/behaviours.py) to round-off, and for the
default settings within 1e-4 (the light dashpot of e = 0.98 makes (a), (b) and the start-up stick
phase (e) small here; measured 1.9e-5).
"""

import numpy as np
import pytest
import yaml

from mastercurve.studies.impact3d import LawSpec, run_wall
from mastercurve.physics import verlet3d as V
from mastercurve.models import replica_kernel
from mastercurve.physics.linear import sphere_mass_kg
from mastercurve.physics.sliding import rigid_rebound, sliding_threshold_angle

from conftest import REPO

pytestmark = [pytest.mark.liggghts, pytest.mark.usefixtures("liggghts")]

DATA = yaml.safe_load((REPO / "config" / "chung_ooi_2011.yaml").read_text())["tests"][4]
N = 200  # steps per contact at the full speed


@pytest.mark.parametrize("material", ["aluminium_oxide", "aluminium_alloy"])
@pytest.mark.parametrize("td,lf", [(True, False), (False, True)])
def test_chung_ooi_test4(tmp_path, material, td, lf):
    mat = DATA["materials"][material]
    y, nu, rho = mat["youngs_Pa"], mat["poisson"], mat["density_kg_per_m3"]
    r, speed, mu, e = DATA["radius_m"], DATA["speed_m_per_s"], DATA["friction"], DATA["restitution"]
    m = sphere_mass_kg(rho, 2 * r)
    angles = np.arange(5.0, 86.0, 5.0)
    a = np.radians(angles)
    v0 = np.column_stack([np.sin(a), 0 * a, -np.cos(a)]) * speed
    spec = LawSpec("hertz", y, nu, V.RIGID_WALL_YOUNGS_PA, nu, e, mu, tangential_damping=td, limit_force=lf)
    law = V.material_coefficients(replica_kernel("hertz"), y, nu, V.RIGID_WALL_YOUNGS_PA, nu, e, mu, tangential_damping=td, limit_force=lf)
    k_h = 4.0 / 3.0 * law.youngs_eff_Pa[0] * np.sqrt(r)
    tc = 2.868 * (4.0 / 3.0 * m / k_h) ** 0.4 * speed ** -0.2  # Johnson (1985) sec. 11.4
    dt = tc / N
    steps = int(1.6 * tc * (1.0 / np.cos(a).min()) ** 0.2 / dt)
    x0, fin = run_wall(spec, np.full(a.size, 2 * r), rho, np.full(a.size, r), v0, 0.0 * v0, dt, steps, tmp_path)
    rep = V.wall_impact(law, r, m, x0, v0, 0.0 * v0, dt, steps)
    np.testing.assert_array_equal(rep.v_m_per_s, fin.v)  # tolerance 0
    np.testing.assert_array_equal(rep.omega_rad_per_s, fin.omega)
    e_n = fin.v[:, 2] / -v0[:, 2]
    ref = rigid_rebound(-v0[:, 2], v0[:, 0], 0.0, r, mu, e_n)
    e_t = fin.v[:, 0] / v0[:, 0]
    sliding = angles > np.degrees(sliding_threshold_angle(mu, e)) + 5.0
    assert ref.sliding[sliding].all()
    d = np.abs(e_t - ref.e_t)[sliding]
    if not td and lf:
        assert d.max() < 1e-12  # round-off: measured 1.7e-15 (oxide), 3.4e-15 (alloy)
    else:
        assert d.max() < 1e-4  # behaviours (a), (b): measured 1.9e-5 for both materials
    print(f"\n{material} td={td} lf={lf}: max |e_t - limit| over {angles[sliding].min():.0f}-85 deg = {d.max():.2e}; "
          f"e_n = {e_n.min():.5f}..{e_n.max():.5f}")
