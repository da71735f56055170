"""Planning: expansion, derived columns, segments, batches and refusals."""

import numpy as np
import pytest

from mastercurve.pipeline.config import coerce_numbers
from mastercurve.physics.linear import contact_time_s
from mastercurve.pipeline.plan import MAX_SPHERES_PER_SEGMENT, ConfigError, expand_values, plan_cases


def config(**group):
    base = {"name": "g", "kappa": 1000.0, "rho": 2500.0, "diameter": 0.001, "Pi": [0.0, 0.5]}
    base.update(group)
    return {"groups": [base], "timestep": {"steps_per_contact": 64}}


def test_expand_values():
    np.testing.assert_allclose(expand_values({"start": 1e3, "stop": 1e5, "num": 3, "spacing": "log"}, "k"),
                               [1e3, 1e4, 1e5], rtol=1e-15)
    assert expand_values(2.0, "k").tolist() == [2.0]
    with pytest.raises(ConfigError, match=r"k: start = 5.0, stop = 1.0: a range must increase"):
        expand_values({"start": 5.0, "stop": 1.0, "num": 3}, "k")
    with pytest.raises(ConfigError, match=r"k = \[\]"):
        expand_values([], "k")


def test_columns_and_dt():
    plan = plan_cases(config())
    assert len(plan) == 2
    tc = contact_time_s(plan["mass"], plan["kappa"])
    np.testing.assert_allclose(plan["dt"], tc / 64, rtol=1e-15)
    np.testing.assert_allclose(plan["steps_per_contact"], 64, rtol=1e-12)
    assert (plan["vz0"] < 0).all() and (plan["z0"] == plan["radius"]).all()
    assert plan["Pi"].tolist() == [0.0, 0.5]


def test_fixed_dt_and_eta():
    plan = plan_cases({"groups": [{"name": "g", "kappa": 1000.0, "rho": 2500.0, "diameter": 0.001,
                                   "eta": [0.0, 0.01]}], "timestep": {"dt_s": 1e-7}})
    assert (plan["dt"] == 1e-7).all() and plan["eta"].tolist() == [0.0, 0.01]


def test_segments_capped_and_full_drops_alone():
    plan = plan_cases(config(Pi={"start": 0.0, "stop": 1.0, "num": 100}))
    assert plan.groupby("segment").size().max() <= MAX_SPHERES_PER_SEGMENT
    assert plan["batch"].nunique() == 2  # min_batches keeps both cores busy
    drops = plan_cases(config(full_drop=True))
    full = drops[drops["scene"] == "full_drop"]
    assert full["segment"].is_unique and len(full) == 2
    assert (full["z0"] == full["radius"] + 1.0).all() and (full["vz0"] == 0.0).all()


@pytest.mark.parametrize("group, match", [
    ({"kappa": -1.0}, r"kappa = -1.0: must be > 0"),
    ({"diameter": [0.001, 0.0]}, r"diameter = 0.0: must be > 0"),
    ({"Pi": [-0.1]}, r"Pi = -0.1: must be >= 0"),
    ({"h0": 0.0}, r"h0 = 0.0: must be > 0 m \(the drop height\)"),
    ({"timestep": {"steps_per_contact": 4}}, r"4 steps per contact \(minimum 8\).*largest safe dt"),
    ({"timestep": {"dt_s": 1.0}}, r"largest safe dt"),
])
def test_refusals_name_the_key(group, match):
    with pytest.raises(ConfigError, match=match):
        plan_cases(config(**group))


def test_yaml11_number_strings():
    assert coerce_numbers({"h0": "1e-4", "groups": [{"name": "1e3", "kappa": ["1.0e3"]}]}) == {
        "h0": 1e-4, "groups": [{"name": "1e3", "kappa": [1000.0]}]}
