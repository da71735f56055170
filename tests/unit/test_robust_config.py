"""Every bad input of tests/fixtures/bad_configs.yaml is refused before planning ends, naming the key.

These call what ``workflow/rules/common.smk`` calls (``validated_config`` then
``plan_cases``) on the config Snakemake would build (the bad file merged over
``config/config.yaml``); tests/e2e/test_robust_snakemake_config.py runs the same inputs
through ``snakemake --dry-run``.
"""

import copy
import re

import pytest
import yaml
from snakemake.utils import update_config

from mastercurve.pipeline.config import coerce_numbers, config_errors, key_path, load_schema, validated_config
from mastercurve.pipeline.plan import ConfigError, plan_cases

from conftest import REPO

SCHEMA = load_schema(REPO / "workflow" / "schemas" / "config.schema.yaml")
DEFAULT = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
BAD = yaml.safe_load((REPO / "tests" / "fixtures" / "bad_configs.yaml").read_text())


def merged(overrides):
    """The config Snakemake builds from ``--configfile`` over the Snakefile's ``configfile:``."""
    config = copy.deepcopy(DEFAULT)
    update_config(config, copy.deepcopy(overrides))
    return config


def check(config):
    """What common.smk does before any job runs."""
    return plan_cases(validated_config(config, SCHEMA))


def test_the_list_of_bad_inputs():
    ids = [b["id"] for b in BAD]
    assert len(ids) == len(set(ids)) == 47  # docs/robustness.md counts them


@pytest.mark.parametrize("bad", BAD, ids=[b["id"] for b in BAD])
def test_bad_input_refused_naming_the_key(bad):
    with pytest.raises(ConfigError) as err:
        check(merged(bad["config"]))
    assert re.search(bad["message"], str(err.value)), str(err.value)


@pytest.mark.parametrize("name", ["config/config.yaml", "config/paper.yaml", "tests/e2e/tiny.yaml"])
def test_shipped_configs_pass(name):
    config = merged(yaml.safe_load((REPO / name).read_text()))
    assert config_errors(coerce_numbers(config), SCHEMA) == []
    assert len(check(config)) > 0


def test_every_problem_is_listed_once():
    config = merged({"gravity": -1, "batch_size": 0, "groups": [{"name": "g", "kappa": -1, "rho": 0,
                                                                 "diameter": 0.001, "Pi": 0.5}]})
    lines = config_errors(config, SCHEMA)
    assert lines == ["config key batch_size: 0 is not >= 1 (valid: cases per LIGGGHTS process (Snakemake job), at most)",
                     "config key gravity: -1 is not >= 0 (valid: gravity along -z in m/s^2 (0: no gravity; the "
                     "groups then give impact_speed))",
                     "config key groups[0].kappa: -1 is not > 0 (valid: a number, a list of numbers, or a range "
                     "{start, stop, num, spacing})",
                     "config key groups[0].rho: 0 is not > 0 (valid: a number, a list of numbers, or a range "
                     "{start, stop, num, spacing})"]
    with pytest.raises(ConfigError, match=r"^4 problem\(s\):\n  config key batch_size"):
        validated_config(config, SCHEMA)


def test_key_path():
    assert key_path(["groups", 0, "kappa", 1]) == "groups[0].kappa[1]"
    assert key_path([]) == "(top level)"


def test_yaml11_number_strings_still_numbers():
    # PyYAML reads 1e4 as the string '1e4'; it is a number to the schema and the planner
    config = merged({"groups": [{"name": "g", "kappa": "1e4", "rho": "2.5e3", "diameter": "1e-3", "Pi": 0.5}]})
    assert check(config)["kappa"].tolist() == [1e4]
