"""Deck rendering: only validated values reach a deck."""

import pytest

from mastercurve.io.deck import (DeckError, FileName, Table, contact_values, format_value, pair_table, read_template,
                                 render, render_batch, segment_values)
from mastercurve.models import LAWS
from mastercurve.pipeline.plan import plan_cases

CONFIG = {"groups": [{"name": "g", "kappa": 1000.0, "rho": 2500.0, "diameter": 0.001, "Pi": [0.0, 0.5]}],
          "timestep": {"steps_per_contact": 64}}


def test_format_values():
    assert format_value("x", 0.1) == "0.1"
    assert float(format_value("x", 1 / 3)) == 1 / 3  # 17 significant digits round-trip
    assert format_value("n", 5) == "5"
    assert format_value("f", True) == "on" and format_value("f", False) == "off"
    assert format_value("t", Table([1.0, 2.5])) == "1.0 2.5"


@pytest.mark.parametrize("bad", ["1.0\nshell rm -rf /", "shell echo", "include x.in", "${kappa}", float("nan"),
                                 float("inf"), None, [1.0]])
def test_refuses_anything_but_numbers(bad):
    with pytest.raises(DeckError, match="deck"):
        format_value("kappa", bad)


@pytest.mark.parametrize("name", ["a.dump\nshell ls", "../x.dump", "${x}.dump", "a b.dump"])
def test_refuses_odd_file_names(name):
    with pytest.raises(DeckError, match="file name"):
        format_value("dump_file", FileName(name))


def test_template_and_values_must_agree():
    with pytest.raises(DeckError, match="missing \\['b'\\]"):
        render("variable a string {{a}}\nvariable b string {{b}}\n", {"a": 1.0})
    with pytest.raises(DeckError, match="unused \\['c'\\]"):
        render("variable a string {{a}}\n", {"a": 1.0, "c": 2.0})


def test_pair_table_puts_damping_on_the_wall_pair():
    t = pair_table(3, [0.1, 0.2]).values.reshape(3, 3)
    assert t[0, 2] == t[2, 0] == 0.1 and t[1, 2] == t[2, 1] == 0.2
    assert (t == t.T).all() and t[0, 1] == 0.0 and t[2, 2] == 0.0


def test_segment_deck_renders_every_value():
    plan = plan_cases(CONFIG)
    deck = render(read_template("drop.in"), segment_values(plan, "segment_1.dump", "segment_1_contact.in"))
    contact = render(read_template(LAWS["hooke/stiffness"].template), contact_values(plan))
    assert "{{" not in deck + contact and "shell" not in deck + contact
    assert "include         segment_1_contact.in" in deck
    assert f"{float(plan['kappa'].iloc[0])!r}" in contact
    assert f"variable dt               string {float(plan['dt'].iloc[0])!r}" in deck
    assert "units           si" in deck


@pytest.mark.parametrize("column, value, whole, message", [
    ("eta", float("nan"), False, r"segment 1: plan column eta must hold finite numbers, got \[.*nan"),
    ("eta", "shell", False, r"segment 1: plan column eta must hold finite numbers, got \[.*'shell'"),
    ("dt", 1e-9, False, "segment 1: spheres of a segment must share dt"),
    ("limit_force", float("nan"), False, "segment 1: spheres of a segment must share limit_force"),
    ("limit_force", "yes", True, "limit_force = 'yes': must be true or false"),
    ("model", "hooke_stiffness", True, "segment 1: model 'hooke_stiffness': valid are"),
])
def test_a_bad_segment_of_a_batch_is_refused_before_any_deck_is_written(tmp_path, column, value, whole, message):
    config = dict(CONFIG, groups=[CONFIG["groups"][0], dict(CONFIG["groups"][0], name="h", kappa=2000.0)])
    plan = plan_cases(config)
    assert sorted(plan["segment"].unique()) == [0, 1]  # two segments: g's and h's
    if isinstance(value, str) or plan[column].dtype == bool:
        plan[column] = plan[column].astype(object)
    second = plan.index[plan["segment"] == 1]
    plan.loc[second if whole else second[:1], column] = value  # the second segment, or its first sphere
    with pytest.raises(DeckError, match=message):
        render_batch(plan, tmp_path)
    assert not list(tmp_path.glob("*.in"))  # not even the first segment's decks
