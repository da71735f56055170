"""The work-precision study's LIGGGHTS cost is time stepping, net of start-up, and grows with the steps.

Cost per case is LIGGGHTS' own loop time from its log (`mastercurve.precision.COST_BASIS`).
Checked on three rungs of the ladder, 256, 1024 and 4096 steps per contact, on the
study's representative cases, for LIGGGHTS and its NumPy replica.  What is asserted
on times is robust to a loaded machine: a minimum of 3 repeats, a 16-fold range of
steps, and log-log slopes compared with a generous tolerance (below); step counts are
asserted exactly.
"""

import numpy as np
import pytest

from mastercurve.studies.precision import cost_slope, representative_plan, run_method

LADDER = (256, 1024, 4096)
REPEATS = 3
# Stepping costs in proportion to the steps: slope 1 for both (measured 0.99 for LIGGGHTS and
# 0.95 for the replica, 256-8192).  Over a 16-fold range a slope off by 0.4 needs a minimum of
# 3 runs to be off by 16**0.4 = 3x against the other rungs: a stall, not noise.
SLOPE_TOLERANCE = 0.4

pytestmark = pytest.mark.liggghts


@pytest.fixture(scope="module")
def records(tmp_path_factory, liggghts):
    import pandas as pd
    rows = []
    for n in LADDER:
        plan = representative_plan({"steps_per_contact": n})
        for method in ("liggghts", "numpy_replica"):
            wall = {}
            _, seconds, steps = run_method(method, plan, tmp_path_factory.mktemp(f"{method}{n}"), REPEATS, wall)
            rows.append({"method": method, "steps_per_contact": n, "seconds_per_case": seconds, "time_steps": steps,
                         "seconds_per_case_wall": wall["seconds_per_case"], "n_steps_sum": int(plan["n_steps"].sum())})
    return pd.DataFrame(rows)


def test_time_steps_grow_with_steps_per_contact(records):
    for method, rows in records.groupby("method"):
        steps = rows.sort_values("steps_per_contact")["time_steps"].to_numpy()
        assert (steps == rows.sort_values("steps_per_contact")["n_steps_sum"].to_numpy()).all()
        # n_steps = ceil(1.02 t_end / dt) + 4 per case: 4-fold dt, 4-fold steps within the 4 extra steps
        # and the ceiling (under 2 % from 256 steps per contact on)
        np.testing.assert_allclose(steps[1:] / steps[:-1], 4.0, rtol=0.02)


def test_liggghts_cost_is_stepping_and_rises(records):
    liggghts = records[records["method"] == "liggghts"].sort_values("steps_per_contact")
    cost = liggghts["seconds_per_case"].to_numpy()
    # 4 times the steps per rung: a minimum of 3 loop times cannot fail to rise
    assert (np.diff(cost) > 0.0).all(), cost
    # the loop time is part of the process's wall time, which also holds the start-up
    assert (cost < liggghts["seconds_per_case_wall"].to_numpy()).all()


def test_liggghts_cost_slope_matches_the_replica(records):
    slopes = {m: cost_slope(records, m, min_steps=LADDER[0]) for m in ("liggghts", "numpy_replica")}
    assert abs(slopes["liggghts"] - 1.0) <= SLOPE_TOLERANCE, slopes
    assert abs(slopes["liggghts"] - slopes["numpy_replica"]) <= SLOPE_TOLERANCE, slopes
