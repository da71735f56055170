"""Hard cases of the grid, each run through the real LIGGGHTS (issue: speed against error)."""

import numpy as np
import pytest

from mastercurve.pipeline.cases import assemble_cases
from mastercurve.io.batch import simulate_batch
from mastercurve.pipeline.plan import DEFAULT_STEPS_PER_CONTACT, ConfigError, plan_cases
from mastercurve.pipeline.references import compute_references

pytestmark = pytest.mark.liggghts

N = DEFAULT_STEPS_PER_CONTACT
# LIGGGHTS' scheme is first order: |e - e_exact| ~ 0.58 / N over the paper grid
# (precision study); 1 / N leaves a margin of about 1.7.
TOLERANCE = 1.0 / N

GROUPS = [
    # 1. stiffest, lightest, smallest: t_c = 1.6e-7 s
    {"name": "stiff_light", "kappa": 1e5, "rho": 500.0, "diameter": 1e-4, "Pi": [0.1, 0.5, 0.9]},
    # 2. softest, heaviest, largest: peak overlap beyond the radius
    {"name": "soft_heavy", "kappa": 1e3, "rho": 5000.0, "diameter": 1e-2, "Pi": [0.0, 0.2]},
    # 3. near- and over-critical damping with gravity felt (slow impact, soft contact)
    {"name": "critical", "kappa": 1e3, "rho": 2500.0, "diameter": 3e-3, "h0": 0.01,
     "Pi": [1.0, 1.1, 1.2, 1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 2.0, 4.0]},
    # 4. no damping
    {"name": "elastic", "kappa": [1e3, 1e5], "rho": [500.0, 5000.0], "diameter": [1e-4, 3e-3], "Pi": [0.0]},
    # 6. low impact speed: gravity during the contact matters
    {"name": "slow", "kappa": 1e3, "rho": 2500.0, "diameter": 3e-3, "h0": 1e-4, "Pi": [0.05, 0.2, 0.5]},
    # 7. limitForce on: the contact ends where the force vanishes
    {"name": "limit_force", "kappa": 1e4, "rho": 2500.0, "diameter": 1e-3, "limit_force": True,
     "Pi": [0.2, 0.6, 1.0, 1.4, 2.0, 3.0]},
]




@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    plan = plan_cases({"groups": GROUPS, "timestep": {"steps_per_contact": N}, "min_batches": 1,
                       "batch_size": 10 ** 6})
    states = simulate_batch(plan, tmp_path_factory.mktemp("hard"))
    return assemble_cases(plan, states, compute_references(plan)).set_index("group", drop=False)


def test_every_contact_scene_is_replayed_bit_for_bit(cases):
    # the replica of LIGGGHTS' scheme, including the normal flip and limitForce
    assert (cases["z_liggghts"].notna()).all()
    both = cases[cases["status"] != "invalid"]
    assert (both["e_liggghts"] == both["e_numpy"]).all()


def test_stiffest_lightest_paper_dt_against_default(cases, tmp_path):
    paper = plan_cases({"groups": GROUPS[:1], "timestep": {"dt_s": 1e-8}, "min_batches": 1})
    assert paper["steps_per_contact"].iloc[0] == pytest.approx(16.07, abs=0.01)  # t_c = 1.607e-7 s
    at_paper_dt = assemble_cases(paper, simulate_batch(paper, tmp_path), compute_references(paper))
    err_paper = np.abs(at_paper_dt["e_liggghts"] - at_paper_dt["e_exact"]).max()
    ours = cases.loc["stiff_light"]
    err_default = np.abs(ours["e_liggghts"] - ours["e_exact"]).max()
    assert err_default <= 1e-4  # the default's target
    assert err_paper > 0.01  # 16 steps per contact: first-order error 0.58 / 16 ~ 0.04
    assert err_paper > 100 * err_default


def test_softest_heaviest_goes_through_the_wall(cases):
    soft = cases.loc["soft_heavy"]
    assert (soft["overlap_max_over_radius"] > 1.0).all()
    assert (soft["status"] == "invalid").all()
    assert soft["reason"].str.contains("crosses the wall plane").all()
    # what LIGGGHTS does: the centre passes z = 0, the plane's normal flips and pushes it on down
    assert (soft["z_liggghts"] < 0.0).all() and (soft["vz_liggghts"] < 0.0).all()


def test_near_and_over_critical_damping(cases):
    crit = cases.loc["critical"]
    ok = crit["status"] == "ok"
    # the run was long enough and the contact end found: every case the exact solution sees leave, left
    assert (ok == crit["e_exact"].gt(0)).all(), crit[["Pi", "status", "e_exact", "e_liggghts"]]
    assert np.abs(crit.loc[ok, "e_liggghts"] - crit.loc[ok, "e_exact"]).max() <= TOLERANCE
    # critical damping and beyond stays on the wall for good, as the exact solution says
    assert (crit.loc[crit["Pi"] >= 1.45, "status"] == "stuck").all()
    assert (crit.loc[crit["Pi"] >= 1.45, "e_liggghts"] == 0.0).all()
    # with gravity the sphere already sticks below critical damping (Pi_c = 1.447)
    assert (crit.loc[crit["Pi"] < 1.447, "status"] == "stuck").any()


def test_no_damping_is_elastic(cases):
    elastic = cases.loc["elastic"]
    elastic = elastic[elastic["status"] == "ok"]
    assert len(elastic) >= 6
    # the force is continuous at contact end: Verlet's error is second order,
    # bounded by (pi / N)^2 (its energy error is of order (omega dt)^2)
    assert np.abs(elastic["e_liggghts"] - 1.0).max() <= (np.pi / N) ** 2
    assert np.abs(elastic["e_exact"] - 1.0).max() <= 1e-12  # exact: energy conserved


def test_too_large_dt_refused_before_any_run():
    with pytest.raises(ConfigError, match="largest safe dt") as err:
        plan_cases({"groups": GROUPS[:1], "timestep": {"dt_s": 1e-7}})
    largest = float(str(err.value).rsplit("largest safe dt = ", 1)[1].split(" s")[0])
    plan_cases({"groups": GROUPS[:1], "timestep": {"dt_s": 0.99 * largest}})  # the suggestion is accepted


def test_low_impact_speed_follows_gravity(cases):
    slow = cases.loc["slow"]
    assert (slow["status"] == "ok").all()
    gravity_effect = np.abs(slow["e_exact"] - slow["e_exact_no_gravity"])
    assert (gravity_effect > 20 * TOLERANCE).all()  # the two formulas differ well beyond the error
    assert np.abs(slow["e_liggghts"] - slow["e_exact"]).max() <= TOLERANCE


def test_limit_force_against_force_criterion(cases):
    lf = cases.loc["limit_force"]
    assert (lf["status"] == "ok").all()  # with no attraction even over-damped spheres leave
    assert np.abs(lf["e_liggghts"] - lf["e_exact"]).max() <= TOLERANCE
    assert (lf.loc[lf["Pi"] >= 2.0, "e_liggghts"] > 0.03).all()
