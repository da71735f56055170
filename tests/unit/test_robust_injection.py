"""No injection: nothing from a config or a CSV reaches a deck except validated numbers.

LIGGGHTS runs ``shell`` commands and reads ``include`` files, and expands
``${...}``.  Each payload below is put in every config field that could reach a
deck; the config is either refused, or its rendered decks are the templates
with numbers (and the generated dump names) in the placeholders, and nothing else.
"""

import copy
import io
import re

import pandas as pd
import pytest

from mastercurve.pipeline.config import key_path, load_schema, validated_config
from mastercurve.io.deck import BATCH_TEMPLATE, PLACEHOLDER, DeckError, read_template, render_batch
from mastercurve.models import LAWS, SCENES
from mastercurve.pipeline.plan import ConfigError, plan_cases

from conftest import REPO

SCHEMA = load_schema(REPO / "workflow" / "schemas" / "config.schema.yaml")
GROUP = {"name": "g", "kappa": 1.0e4, "rho": 2500.0, "diameter": 0.001, "Pi": [0.0, 0.5]}
BASE = {"timestep": {"steps_per_contact": 64}, "min_batches": 1, "groups": [GROUP]}
MARK = "pwned"  # in every payload: it must not appear in any rendered file
PAYLOADS = [f"1.0\nshell touch {MARK}", f"shell touch {MARK}", f"include {MARK}.in", "${" + MARK + "}",
            f"0.001 # include {MARK}", f"1e3\ninclude {MARK}", MARK]
# (path in the config, as a list of keys) for every field that could reach a deck
FIELDS = [(k,) for k in ("h0", "gravity", "limit_force", "batch_size", "dt_bin_ratio", "min_batches", "liggghts")] + [
    ("timestep", "steps_per_contact"), ("sweep_groups", 0)] + [
    ("groups", 0, k) for k in ("name", "kappa", "rho", "diameter", "Pi", "h0", "limit_force", "full_drop")] + [
    ("groups", 0, "kappa", 1), ("groups", 0, "timestep", "dt_s"), ("groups", 0, "Pi", "start"),
    ("groups", 0, "Pi", "num"), ("groups", 0, "Pi", "spacing")]
# a number, a list of numbers, on/off, or a generated dump or contact-deck file name
NUMBERS = r"(?:-?[0-9][0-9.e+-]*(?: -?[0-9][0-9.e+-]*)*|on|off|segment_[0-9]+\.dump|segment_[0-9]+_contact\.in)"


def with_value(path, value):
    config = copy.deepcopy(BASE)
    if path[:3] == ("groups", 0, "Pi") and len(path) == 4 and isinstance(path[3], str):
        config["groups"][0]["Pi"] = {"start": 0.0, "stop": 1.0, "num": 3}
    if path == ("sweep_groups", 0):
        config["sweep_groups"] = ["g"]
    if path == ("groups", 0, "kappa", 1):
        config["groups"][0]["kappa"] = [1.0e4, 2.0e4]
    node = config
    for key in path[:-1]:
        node = node[key] if isinstance(node, list) else node.setdefault(key, {})
    node[path[-1]] = value
    return config


def template_pattern(name):
    """A regex matching the template ``name`` with only numbers where its placeholders are."""
    parts = PLACEHOLDER.split(read_template(name))  # text, name, text, name, ...
    return re.compile("".join(re.escape(p) if i % 2 == 0 else NUMBERS for i, p in enumerate(parts)))


def assert_decks_clean(workdir):
    scenes = [template_pattern(t) for t in {s.template for s in SCENES.values()}]
    contacts = [template_pattern(law.template) for law in LAWS.values()]
    batch = template_pattern(BATCH_TEMPLATE)
    files = sorted(workdir.iterdir())
    assert files
    for path in files:
        text = path.read_text()
        assert MARK not in text, path
        if path.name.endswith("_contact.in"):
            assert any(p.fullmatch(text) for p in contacts), path
        elif path.name.startswith("segment_"):
            assert any(p.fullmatch(text) for p in scenes), path
        elif path.name == "batch.in":
            assert batch.fullmatch(text), path
        else:
            included = {d for scene in SCENES.values() for d in scene.included_decks}
            assert path.name in included and text == read_template(path.name), path


@pytest.mark.parametrize("path", FIELDS, ids=[".".join(map(str, f)) for f in FIELDS])
def test_payload_in_any_config_field_never_reaches_a_deck(tmp_path, path):
    refused = 0
    for k, payload in enumerate(PAYLOADS):
        config = with_value(path, payload)
        try:
            plan = plan_cases(validated_config(config, SCHEMA))
        except ConfigError as err:
            refused += 1
            assert f"config key {key_path(path)}: " in str(err), str(err)  # names the field
            continue
        # accepted (a plain word as a group name or as the executable's name): decks hold numbers only
        workdir = tmp_path / f"payload{k}"
        render_batch(plan, workdir)
        assert_decks_clean(workdir)
    text_field = path[-1] in ("name", "liggghts") or path[0] == "sweep_groups"
    # numbers, flags and spacing names refuse every payload; text fields all but the plain words
    assert refused == (len(PAYLOADS) - 1 if text_field else len(PAYLOADS))


def test_clean_plan_renders_template_shaped_decks(tmp_path):
    config = copy.deepcopy(BASE)
    config["groups"] = [dict(GROUP, full_drop=True), dict(GROUP, name="h", eta=0.01, Pi=None)]
    del config["groups"][1]["Pi"]
    render_batch(plan_cases(validated_config(config, SCHEMA)), tmp_path)
    assert_decks_clean(tmp_path)
    # the two full drops of g alone; the three contact cases (same material, same dt) share one
    assert len(list(tmp_path.glob("segment_*[0-9].in"))) == 3


# plan.csv columns that become deck values (through segment_values)
DECK_COLUMNS = ["kappa", "rho", "diameter", "eta", "impact_speed", "gravity", "limit_force", "dt", "z0", "vz0", "n_steps",
                "sphere"]


@pytest.mark.parametrize("column", DECK_COLUMNS)
def test_payload_in_plan_csv_never_reaches_a_deck(tmp_path, column):
    csv = io.StringIO()
    plan_cases(validated_config(BASE, SCHEMA)).to_csv(csv, index=False)
    for k, payload in enumerate(PAYLOADS + ["nan", "inf", "True" if column != "limit_force" else "shell"]):
        plan = pd.read_csv(io.StringIO(csv.getvalue()))
        plan[column] = plan[column].astype(object)
        plan.loc[0, column] = payload
        tampered = tmp_path / f"plan{k}.csv"
        plan.to_csv(tampered, index=False)
        workdir = tmp_path / f"payload{k}"
        with pytest.raises((DeckError, ValueError)):
            render_batch(pd.read_csv(tampered), workdir)
        for path in workdir.glob("*") if workdir.exists() else []:
            assert MARK not in path.read_text(), path
