"""Planning a config that mixes every law of the registry (config switch `model`)."""

import re

import numpy as np
import pytest

from mastercurve.models import LAWS, OLD_SPELLINGS
from mastercurve.pipeline.plan import ConfigError, plan_cases
from mastercurve.studies.precision import law_representative_config

STEPS = 512


def mixed():
    return law_representative_config(STEPS)


def test_each_law_plans_alone_as_in_a_mixed_config():
    """A law's rows do not depend on the other laws of the config (every planned column, exactly)."""
    together = plan_cases(mixed())
    assert list(dict.fromkeys(together["model"])) == list(LAWS)
    for law in LAWS.values():
        alone = plan_cases(law_representative_config(STEPS, [law]))
        rows = together[together["model"] == law.name]
        skip = ["case_id", "segment", "batch"]  # numbering and packing follow the whole config
        for column in alone.columns.drop(skip):
            np.testing.assert_array_equal(rows[column].to_numpy(), alone[column].to_numpy(), err_msg=column)


def test_columns_time_step_and_segments():
    p = plan_cases(mixed())
    for law in LAWS.values():
        rows = p[p["model"] == law.name]
        owned = list(law.columns + law.force_columns + (law.pi_column,))
        assert rows[owned].notna().all().all(), law.name
        others = [c for other in LAWS.values() for c in other.force_columns if c not in owned]
        assert rows[others].isna().all().all(), law.name
        # dt_bin_ratio 1: every case at exactly its own steps per contact (to round-off)
        np.testing.assert_allclose(rows["t_contact"] / rows["dt"], STEPS, rtol=1e-12)
    assert (p.groupby("segment")["model"].nunique() == 1).all()  # a segment holds one law


@pytest.mark.parametrize("old, new", sorted(OLD_SPELLINGS.items()))
def test_old_spelling_names_the_new_one(old, new):
    config = mixed()
    config["groups"][0]["model"] = old
    with pytest.raises(ConfigError, match=f"old spelling: write '{new}'"):
        plan_cases(config)


@pytest.mark.parametrize("law_name", list(LAWS))
def test_every_bound_of_a_law_refuses_with_its_words(law_name):
    """A value outside a key's bound is refused naming the key and the bound's own text."""
    law = LAWS[law_name]
    for key, bound in law.keys.items():
        if key not in law.representative:
            continue
        bad = next(v for v in (-1.0, 0.0, 0.05, 0.6, 1.5, 1e-3) if not bound.test(np.asarray(v)))
        group = dict(law.representative, name="g", model=law.name, **{key: bad})
        with pytest.raises(ConfigError, match=rf"\.{key} = {bad!r}: must be {re.escape(bound.text)}"):
            plan_cases({"timestep": {"steps_per_contact": STEPS}, "groups": [group]})
