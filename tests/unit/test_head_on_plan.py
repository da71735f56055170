"""The scene head_on (mastercurve.models.pair) in the planner and the deck renderer: no LIGGGHTS."""

import numpy as np
import pytest

from mastercurve.io.deck import render_batch
from mastercurve.models import SCENES, scene_columns
from mastercurve.physics.linear import sphere_mass_kg
from mastercurve.pipeline.cases import case_columns
from mastercurve.pipeline.plan import ConfigError, plan_cases

PAIR = {"name": "p", "scene": "head_on", "kappa": 1.0e4, "eta": 0.05, "rho": [1000.0, 2500.0], "diameter": 2.0e-3,
        "rho_j": 7800.0, "diameter_j": [1.0e-3, 4.0e-3], "impact_speed": 1.5}


def plan(**changes):
    return plan_cases({"groups": [dict(PAIR, **changes)], "timestep": {"steps_per_contact": 256}})


def test_the_plan_holds_the_reduced_problem():
    """mass = m*, radius = R* (to 1 ulp: the formulas of physics.effective), no gravity, half a step apart."""
    p = plan()
    assert len(p) == 4 and (p["scene"] == "head_on").all() and (p["gravity"] == 0.0).all()
    m_i, m_j = sphere_mass_kg(p["rho"], p["diameter"]), sphere_mass_kg(p["rho_j"], p["diameter_j"])
    np.testing.assert_allclose(p["mass"], m_i * m_j / (m_i + m_j), rtol=1e-15)
    r_i, r_j = p["diameter"] / 2, p["diameter_j"] / 2
    np.testing.assert_allclose(p["radius"], r_i * r_j / (r_i + r_j), rtol=1e-15)
    gap = p["z0"] - p["radius"]
    # out of contact at setup, into contact inside the first step (at the segment's dt, <= the case's own)
    assert (gap > 0).all() and (gap < p["impact_speed"] * p["dt"]).all()
    assert (p["vz0"] == -1.5).all()


def test_scene_columns_are_appended_to_plan_and_cases():
    assert scene_columns() == ["rho_j", "diameter_j"]
    assert case_columns()[-2:] == ["rho_j", "diameter_j"]
    wall = plan_cases({"groups": [{"name": "w", "kappa": 1.0e4, "eta": 0.05, "rho": 1000.0, "diameter": 2.0e-3}]})
    assert wall["rho_j"].isna().all() and wall["diameter_j"].isna().all()


@pytest.mark.parametrize("changes, message", [
    ({"gravity": 9.81}, r"scene head_on has no gravity .*gravity = 9.81 must be 0 or left out"),
    ({"impact_speed": None}, r"scene head_on needs impact_speed"),
    ({"rho_j": None}, r"model hooke/stiffness on scene head_on needs \['rho_j'\]"),
    ({"scene": None}, r"\['rho_j', 'diameter_j'\] are keys of scene head_on, not of scene contact"),
    ({"scene": "oblique_wall"},
     r"scene = 'oblique_wall' \(its study builds its cases\): valid are contact, mesh_contact, head_on"),
    ({"scene": "pairs"}, r"scene = 'pairs': valid are contact, mesh_contact, head_on"),
    ({"full_drop": True}, r"full_drop needs gravity > 0"),
])
def test_refusals_name_the_value_and_what_is_valid(changes, message):
    group = dict(PAIR, **changes)
    for key in [k for k, v in changes.items() if v is None]:
        del group[key]
    with pytest.raises(ConfigError, match=message):
        plan_cases({"groups": [group]})


def test_the_deck_is_a_pair_contact_of_the_law(tmp_path):
    """head_on.in: pair_style gran with the law's fragment, no wall, no gravity; sphere j half a step away."""
    p = plan()
    driver, dumps = render_batch(p, tmp_path)
    assert len(dumps) == p["segment"].nunique()
    deck = (tmp_path / "segment_1.in").read_text()
    assert "pair_style      gran model ${contact_model} tangential no_history ${contact_settings}" in deck
    assert "fix wall" not in deck and "fix gravity" not in deck
    assert (tmp_path / "place_pairs.in").exists()
    rows = p[p["segment"] == sorted(p["segment"].unique())[0]].sort_values("sphere")
    line = next(line for line in deck.splitlines() if line.startswith("variable xj0s"))
    xj = [float(v) for v in line.split('"')[1].split()]
    expected = rows["diameter"] / 2 + rows["diameter_j"] / 2 + (rows["z0"] - rows["radius"])
    assert xj == expected.tolist()  # 17 digits: the same doubles


def test_state_of_a_frame_is_the_reduced_coordinates():
    """z = R* + gap and vz = vx_j - vx_i, from atoms 2k-1 (type k) and 2k (the partner type)."""
    p = plan().iloc[:1].assign(sphere=1)
    r_i, r_j = 1.0e-3, float(p["diameter_j"].iloc[0]) / 2
    columns = {"type": np.array([1, 2]), "x": np.array([0.1e-3, 0.1e-3 + r_i + r_j + 2e-6]),
               "vx": np.array([-0.3, 0.45])}
    state = SCENES["head_on"].state_of_frame(p, columns)
    np.testing.assert_allclose(state["z"], p["radius"] + 2e-6, rtol=1e-9)
    assert state["vz"].tolist() == [0.75]
    with pytest.raises(ValueError, match="do not match the pairs"):
        SCENES["head_on"].state_of_frame(p, dict(columns, type=np.array([1, 1])))
