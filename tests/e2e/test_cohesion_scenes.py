"""The cohesion scenes (models.cohesion_scenes) on the real LIGGGHTS: the final state and the liquid left on
each body after the bridge ruptured, LIGGGHTS (its ``surfaceLiquidContent`` per atom, 17 digits) against the
replica and physics.liquid.  Tolerance 0: the same IEEE operations on the same doubles.

Small runs: one deck per case, 50 steps per contact.
"""

import numpy as np
import pandas as pd
import pytest

from mastercurve.io.cohesion_run import run_scene_rows
from mastercurve.models.cohesion_scenes import COHESION_PAIR, COHESION_WALL, plan_rows
from mastercurve.physics.cohesion import liggghts_initial_liquid_content
from mastercurve.studies import cohesion_study as S

pytestmark = [pytest.mark.liggghts, pytest.mark.usefixtures("liggghts")]

R = 5.0e-4
HERTZ = dict(model="hertz", youngs_modulus=5e7, poisson_ratio=0.3, youngs_modulus_wall=5e7, poisson_ratio_wall=0.3,
             e_requested=0.5, rho=2500.0, diameter=2 * R, limit_force=False, gravity=0.0, steps_per_contact=50)
CAPILLARY = dict(surface_tension=0.072, contact_angle=20.0, contact_angle_j=40.0, liquid_content=0.01,
                 fluid_viscosity=1e-4, min_separation_ratio=0.01, max_separation_ratio=1.1, tangential_reduce=False)
EASO, WASHINO = "easo/capillary/viscous", "washino/capillary/viscous"


def _same(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.all((a == b) | (np.isnan(a) & np.isnan(b)))


@pytest.mark.parametrize("model", [EASO, WASHINO])
def test_pair_bridge_ruptures_and_the_liquid_left_is_liggghts_bit_for_bit(tmp_path, model):
    rows = pd.DataFrame([dict(HERTZ, rho_j=2500.0, diameter_j=1.4 * R, impact_speed=v, cohesion=model, **CAPILLARY)
                         for v in (0.1, 1.0)])  # 0.1 m/s: trapped in the bridge; 1 m/s: the bridge ruptures
    plan = plan_rows(rows)
    lig = run_scene_rows(plan, tmp_path)
    assert not lig["error"].astype(bool).any(), lig["error"].tolist()
    rep = COHESION_PAIR.replica(plan)
    for c in COHESION_PAIR.state_columns:  # tolerance 0, the liquid included
        assert _same(lig[c], rep[c]), (c, lig[c].tolist(), rep[c].tolist())
    obs = COHESION_PAIR.observables(plan, lig)
    theory = COHESION_PAIR.theory(plan, obs)
    np.testing.assert_array_equal(obs["trapped"], theory["trapped_reference"])  # as the DP5 reference says
    assert obs["trapped"].tolist() == [True, False] and obs["ruptured"].tolist() == [False, True]
    assert obs["gap_end_m"][1] > theory["reach_m"][1] > 0  # the run went on past the rupture
    c0 = float(liggghts_initial_liquid_content(0.01))
    assert lig["liquid_i"].iat[0] == c0 and lig["liquid_j"].iat[0] == c0  # a bridge that holds moves no liquid
    if model == EASO:  # the R^3 split gives the larger sphere i more than it lent
        assert lig["liquid_i"].iat[1] > c0 > lig["liquid_j"].iat[1]
    else:  # washino gives each its own share back when the contents are equal: no change beyond roundings
        assert abs(lig["liquid_i"].iat[1] / c0 - 1.0) < 1e-15 and abs(lig["liquid_j"].iat[1] / c0 - 1.0) < 1e-15


def test_wall_scene_with_a_bridge_keeps_its_liquid(tmp_path):
    rows = pd.DataFrame([dict(HERTZ, youngs_modulus_wall=7e10, impact_speed=v, cohesion=EASO, **CAPILLARY)
                         for v in (0.005, 0.1)])
    plan = plan_rows(rows)
    lig = run_scene_rows(plan, tmp_path)
    rep = COHESION_WALL.replica(plan)
    for c in COHESION_WALL.state_columns:
        assert _same(lig[c], rep[c]), c
    assert (lig["liquid_i"] == float(liggghts_initial_liquid_content(0.01))).all()  # a wall moves no liquid
    obs = COHESION_WALL.observables(plan, lig)
    np.testing.assert_array_equal(obs["trapped"], COHESION_WALL.theory(plan, obs)["trapped_reference"])


def test_liggghts_sticking_speed_bracket(tmp_path):
    """The search's bracket: LIGGGHTS stuck at its lower end and left at its upper end (and so does the replica,
    bit-identical), within the relative width asked."""
    row = dict(HERTZ, youngs_modulus_wall=7e10, cohesion="sjkr2", cohesion_energy_density=3e5,
               tangential_reduce=False, impact_speed=1.0)
    row.pop("steps_per_contact")
    v_ref = S.reference_sticking_speed(row)
    dt = S.dt_at(row, v_ref, 25)
    lo, hi, runs = S.liggghts_sticking_speed(row, dt, v_ref, tmp_path, speed_rtol=1e-2)
    assert lo < hi and hi - lo <= 1e-2 * hi and runs >= 2
    plan = S.plan_rows_fixed(pd.DataFrame([dict(row, impact_speed=v, dt=dt) for v in (lo, hi)]))
    left = COHESION_WALL.observables(plan, COHESION_WALL.replica(plan))["left"]
    assert left.tolist() == [False, True]
    # first order at 25 steps per contact: LIGGGHTS' sticking speed is within 5 % of the reference's (measured
    # 1.9 %, results/cohesion_convergence.csv; the bound says which side of the order of magnitude it is)
    assert abs(np.sqrt(lo * hi) / v_ref - 1.0) < 0.05
