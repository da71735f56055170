"""End to end: the four ways LIGGGHTS' tangential history departs from the textbook model, measured on LIGGGHTS.

The table is built by ``tests/e2e/behaviours.py`` (run it for the printout);
tolerances are stated per assertion, with the figure measured at 200 steps per
contact next to each (d e_t: LIGGGHTS minus the gross-sliding limit with its own
normal restitution, at the test angle 75 deg, mu = 0.3, e = 0.5).
"""

import numpy as np
import pytest

from mastercurve.physics import verlet3d as V
from mastercurve.models import replica_kernel

from e2e import behaviours  # tests/e2e/behaviours.py (tests/ is on sys.path: pyproject.toml)

pytestmark = pytest.mark.liggghts


@pytest.fixture(scope="module")
def rows(tmp_path_factory, liggghts):
    rows = behaviours.table(200, tmp_path_factory.mktemp("behaviours"))
    print("\n" + behaviours.format_table(rows))
    return rows


def _row(rows, label, model, settings, angle=75.0):
    found = [r for r in rows if r[0].startswith(label) and r[1] == model and r[2] == settings and r[3] == angle]
    assert len(found) == 1, (label, model, settings, angle)
    return found[0]


@pytest.mark.parametrize("model", ["hooke", "hertz"])
def test_a_damping_after_the_coulomb_check(rows, model):
    on = _row(rows, "LIGGGHTS", model, "tangential_damping on, limitForce on")
    off = _row(rows, "LIGGGHTS", model, "tangential_damping off, limitForce on")
    capped = _row(rows, "(a) removed", model, "tangential_damping on, limitForce on")
    assert on[4] < -5e-3  # measured -1.59e-2 (hooke), -1.06e-2 (hertz): more friction than mu Fn allows
    assert float(on[7].split("= ")[1].split(",")[0]) > 5.0  # |Ft| / (mu |Fn|) up to 12.3 in stick steps
    assert abs(off[4]) < 2e-3  # tangential_damping off removes it (left: the start-up stick phase (e), 6.7e-4)
    assert abs(capped[4]) < 1e-12  # capping after the damping gives the sliding limit to round-off (measured 9e-16)


@pytest.mark.parametrize("model", ["hooke", "hertz"])
def test_b_friction_while_attractive(rows, model):
    lf_off = _row(rows, "LIGGGHTS", model, "tangential_damping off, limitForce off")
    lf_on = _row(rows, "LIGGGHTS", model, "tangential_damping off, limitForce on")
    assert lf_off[4] < -5e-3  # measured -7.4e-3 (hooke), -7.6e-3 (hertz)
    assert abs(lf_on[4]) < 2e-3  # limitForce on removes it (left: (e), +6.7e-4 / +4.8e-4)
    impulse = float(lf_off[7].split("Fn<0 = ")[1].split(" ")[0])
    assert 0.02 < impulse < 0.1  # friction impulse during the attractive tail: 0.05 mu m v_n0 (measured)
    assert float(lf_on[7].split("Fn<0 = ")[1].split(" ")[0]) == 0.0


def test_c_hertz_total_spring(rows):
    r10 = _row(rows, "(c)", "hertz", "e = 1", 10.0)
    assert abs(r10[4]) > 0.02  # e_t moves by +0.072 at 10 deg against the incremental spring (same dt)
    assert abs(r10[6]) > 0.3  # and the rebound spin by -70 %


def test_c_absent_for_constant_kt():
    """Hooke's kt is constant: the incremental option must change nothing, bit for bit."""
    law = V.material_coefficients(replica_kernel("hooke"), 7e10, 0.33, V.RIGID_WALL_YOUNGS_PA, 0.33, 1.0, 0.3, char_vel_m_per_s=3.9)
    r, m = 0.005, 2700.0 * np.pi / 6.0 * 0.01 ** 3
    ang = np.radians([5.0, 10.0, 30.0])
    v0 = np.column_stack([np.sin(ang), 0 * ang, -np.cos(ang)]) * 3.9
    x0 = np.column_stack([0 * ang, 0 * ang, np.full(ang.size, r)])
    a = V.wall_impact(law, r, m, x0, v0, 0.0, 2e-7, 300)
    b = V.wall_impact(law, r, m, x0, v0, 0.0, 2e-7, 300, textbook=("incremental_stiffness",))
    np.testing.assert_array_equal(a.v_m_per_s, b.v_m_per_s)
    np.testing.assert_array_equal(a.omega_rad_per_s, b.omega_rad_per_s)
