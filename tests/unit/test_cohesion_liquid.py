"""The liquid left on each sphere after a bridge ruptures (physics.liquid) and the cohesion scenes' pure parts.

The formulas are LIGGGHTS' own (cohesion_model_*_capillary_viscous.h, fix_scalar_transport_equation.cpp); the
end-to-end file tests/e2e/test_cohesion_scenes.py shows they give LIGGGHTS' doubles.  Here: the properties the
code implies, each with its tolerance.
"""

import numpy as np
import pandas as pd
import pytest

from mastercurve.models import SCENES
from mastercurve.models.cohesion_scenes import COHESION_PAIR, COHESION_WALL, plan_rows, reach_m
from mastercurve.physics.cohesion import liquid_volume_1000
from mastercurve.physics.liquid import liquid_left, pair_liquid_after_rupture, split_factor

EASO, WASHINO = "easo/capillary/viscous", "washino/capillary/viscous"
R = 5.0e-4


def test_split_factor_is_the_cube_share():
    # 1 / (1 + (rj/ri)^3) = ri^3 / (ri^3 + rj^3): equal to 1e-15 relative (two roundings each way)
    ri, rj = np.array([1.0, 1.0, 2.0]), np.array([1.0, 0.5, 1.0])
    np.testing.assert_allclose(split_factor(ri, rj), ri ** 3 / (ri ** 3 + rj ** 3), rtol=1e-15)
    assert split_factor(1.0, 1.0) == 0.5  # exact


@pytest.mark.parametrize("model", [EASO, WASHINO])
def test_equal_spheres_keep_their_liquid_exactly(model):
    # 0.5 * (b + b) - b is 0 in floating point: the content is unchanged to the last bit
    ci, cj = pair_liquid_after_rupture(model, R, R, 0.01, 0.01, 1e-7, 0.05)
    assert ci == 0.01 and cj == 0.01


def test_easo_moves_liquid_to_the_larger_sphere_and_conserves_it():
    c0 = 0.01
    ci, cj = pair_liquid_after_rupture(EASO, R, 0.7 * R, c0, c0, 1e-7)
    assert ci > c0 > cj  # the bridge is shared by R^3: the larger sphere i gains
    before = liquid_volume_1000(R, c0) + liquid_volume_1000(0.7 * R, c0)
    after = liquid_volume_1000(R, ci) + liquid_volume_1000(0.7 * R, cj)
    # the liquid volume is conserved up to the roundings of flux * dt / dt: 1e-14 relative
    assert abs(after / before - 1.0) < 1e-14
    # the share each sphere ends with: its own liquid minus what it lent plus its R^3 share of the bridge
    ri, rj = R, 0.7 * R
    vi, vj = liquid_volume_1000(ri, c0), liquid_volume_1000(rj, c0)
    lent_i = 0.5 * vi * (1 - np.sqrt(1 - rj ** 2 / (ri + rj) ** 2))
    lent_j = 0.5 * vj * (1 - np.sqrt(1 - ri ** 2 / (ri + rj) ** 2))
    expected_i = (vi - lent_i + ri ** 3 / (ri ** 3 + rj ** 3) * (lent_i + lent_j)) / liquid_volume_1000(ri, 1.0)
    assert abs(ci / expected_i - 1.0) < 1e-12  # the closed form of the share, to roundings


def test_washino_returns_each_sphere_its_share_when_contents_are_equal():
    # split * f (V_i + V_j) - f V_i = 0 when c_i = c_j (V ~ R^3 c): only roundings remain, 1e-15 relative
    ci, cj = pair_liquid_after_rupture(WASHINO, R, 0.7 * R, 0.01, 0.01, 1e-7, 0.05)
    assert abs(ci / 0.01 - 1) < 1e-15 and abs(cj / 0.01 - 1) < 1e-15
    # unequal contents even out towards the R^3 split of the lent liquid
    ci, cj = pair_liquid_after_rupture(WASHINO, R, R, 0.02, 0.0, 1e-7, 0.05)
    assert ci == pytest.approx(0.02 - 0.05 * 0.01, rel=1e-12) and cj == pytest.approx(0.05 * 0.01, rel=1e-12)


def test_liquid_left_only_where_a_pair_bridge_ruptured():
    c = np.array([0.01, 0.01, 0.01])
    rj = np.array([0.7 * R, 0.7 * R, np.nan])  # the last one a wall
    li, lj = liquid_left(EASO, np.full(3, R), rj, c, c, 1e-7, np.array([True, False, True]))
    assert li[0] != 0.01 and li[1] == 0.01 and li[2] == 0.01  # a holding bridge and a wall move none
    with pytest.raises(ValueError, match="keeps no liquid"):
        pair_liquid_after_rupture("sjkr", R, R, 0.01, 0.01, 1e-7)


CAPILLARY = dict(surface_tension=0.072, contact_angle=20.0, contact_angle_j=40.0, liquid_content=0.01,
                 fluid_viscosity=1e-4, min_separation_ratio=0.01, max_separation_ratio=1.1, tangential_reduce=False)
HERTZ = dict(model="hertz", youngs_modulus=5e7, poisson_ratio=0.3, youngs_modulus_wall=5e7, poisson_ratio_wall=0.3,
             e_requested=0.5, rho=2500.0, diameter=2 * R, limit_force=False, gravity=0.0)


def test_the_cohesion_scenes_are_registered_with_the_contract():
    assert SCENES["cohesion_wall"] is COHESION_WALL and SCENES["cohesion_pair"] is COHESION_PAIR
    assert COHESION_PAIR.state_columns[-2:] == ("liquid_i", "liquid_j") and COHESION_PAIR.slots == ("cohesion",)
    assert not COHESION_WALL.plannable and COHESION_WALL.serves == ()  # check's contacts are served elsewhere


def test_pair_plan_starts_outside_the_bridge_and_runs_past_its_end():
    rows = pd.DataFrame([dict(HERTZ, rho_j=2500.0, diameter_j=1.4 * R, impact_speed=v, steps_per_contact=50,
                              cohesion=WASHINO, **CAPILLARY) for v in (0.2, 1.0)])
    plan = plan_rows(rows)
    reach = reach_m(plan)
    assert np.all(reach > 0) and np.all(plan["gap0"] > reach)  # washino's bridge forms on the approach
    # gap0 = reach + 2 steps of approach, exactly as written
    np.testing.assert_array_equal(plan["gap0"], reach + 2.0 * plan["impact_speed"] * plan["dt"])
    assert np.all(plan["t_run"] >= 3.0 * plan["t_contact"])  # at least MIN_CONTACT_TIMES contact times
    np.testing.assert_allclose(plan["t_contact"] / plan["dt"], 50.0, rtol=1e-12)  # dt from steps_per_contact
