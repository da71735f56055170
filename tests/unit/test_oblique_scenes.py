"""The oblique scenes and the tangential law of the registry, without LIGGGHTS: decks, contract, refusals."""

import re

import numpy as np
import pytest

from mastercurve.io.deck import PLACEHOLDER, DeckError, read_template, render_batch
from mastercurve.studies.impact3d import LawSpec, sphere_rows, wall_rows
from mastercurve.models import SCENES, TANGENTIAL_LAWS, LawInputError
from mastercurve.models.oblique import pair_positions, positions
from mastercurve.physics import verlet3d as V
from mastercurve.physics.hooke import KT_TO_KN_USER

SPEC = LawSpec("hertz", 7.0e10, 0.33, V.RIGID_WALL_YOUNGS_PA, 0.33, 0.5, 0.3)


def _wall(spec=SPEC, n=3):
    a = np.radians(np.linspace(10.0, 80.0, n))
    v0 = np.column_stack([np.sin(a), 0 * a, -np.cos(a)]) * 3.9
    return wall_rows(spec, np.full(n, 0.01), 2700.0, np.full(n, 0.005), v0, 0.0, 1e-7, 100)


def test_wall_segment_renders_every_placeholder_with_numbers(tmp_path):
    driver, dumps = render_batch(_wall(), tmp_path)
    files = {p.name for p in tmp_path.iterdir()}
    assert {"segment_1.in", "segment_1_contact.in", "segment_1_tangential.in", "place_spheres_moving.in",
            "batch.in"} <= files
    for name in ("segment_1.in", "segment_1_contact.in", "segment_1_tangential.in"):
        assert not PLACEHOLDER.search((tmp_path / name).read_text()), name
    deck = (tmp_path / "segment_1.in").read_text()
    assert "include         segment_1_contact.in\ninclude         segment_1_tangential.in" in deck
    tangential = (tmp_path / "segment_1_tangential.in").read_text()
    assert 'tangential_settings string "tangential_damping on"' in tangential
    # friction at (sphere k, wall) of a 4 x 4 table, zero elsewhere
    table = re.search(r'friction_table +string "([^"]*)"', tangential).group(1).split()
    assert "fix friction    all property/global coefficientFriction" in tangential  # replaces the normal one
    assert np.array(table, dtype=float).reshape(4, 4)[:3, 3].tolist() == [0.3, 0.3, 0.3]


def test_hooke_contact_carries_kt_to_kn(tmp_path):
    rows = _wall(SPEC._replace(model="hooke", kt_to_kn=True))
    render_batch(rows, tmp_path)
    assert "limitForce off ktToKnUser on" in (tmp_path / "segment_1_contact.in").read_text()


def test_kt_to_kn_refused_off_hooke_and_unverified_normal_models(tmp_path):
    with pytest.raises(LawInputError, match="ktToKnUser"):
        render_batch(_wall(SPEC._replace(kt_to_kn=True)), tmp_path / "a")
    with pytest.raises(LawInputError, match="verified on model hooke, hertz"):
        render_batch(_wall().assign(model="hertz/stiffness"), tmp_path / "b")
    with pytest.raises(DeckError, match=r"one tangential model of \['history'\], got \['rolling'\]"):
        render_batch(_wall().assign(tangential="rolling"), tmp_path / "c")


def test_positions_and_pair_layout(tmp_path):
    rows = _wall()
    x = positions(rows)
    np.testing.assert_array_equal(x[:, 0], [0.0, 0.08, 0.16])  # 8 diameters apart, exact
    pairs = sphere_rows(SPEC, 0.01, 2700.0, 0.006, 2700.0, [0.0, 0.0, -0.0080008], [1.0, 0, -2.0], 0.0,
                        [0.0, 0.0, 0.0], 0.0, 1e-7, 100).iloc[[0]]
    xi, xj = pair_positions(pairs)
    np.testing.assert_array_equal(xj - xi, [[0.0, 0.0, -0.0080008]])
    render_batch(pairs, tmp_path)
    deck = (tmp_path / "segment_1.in").read_text()
    assert "pair_style      gran model ${contact_model} tangential ${tangential_model}" in deck
    assert SCENES["oblique_spheres"].state_columns[:2] == ("vx_i", "vy_i") and SCENES["oblique_spheres"].atoms_per_case == 2


def test_contract_fields():
    law = TANGENTIAL_LAWS["history"]
    assert law.template == "contact_tangential_history.in" and read_template(law.template)
    for scene in ("oblique_wall", "oblique_spheres"):
        s = SCENES[scene]
        assert s.tangential and s.deck_values and s.replica and s.observables
    assert SCENES["contact"].state_columns == ("z", "vz") and SCENES["contact"].deck_values is None


def test_kt_over_kn_of_each_normal_model():
    rows = _wall().iloc[:1]
    hertz = TANGENTIAL_LAWS["history"].kt_over_kn(rows)[0]
    # rigid plane: 3 (1 - nu) / (2 - nu) (sliding.hertz_kt_over_kn), to round-off
    assert abs(hertz - 3.0 * (1.0 - 0.33) / (2.0 - 0.33)) < 1e-12
    hooke = _wall(SPEC._replace(model="hooke")).iloc[:1]
    assert TANGENTIAL_LAWS["history"].kt_over_kn(hooke)[0] == 1.0
    assert TANGENTIAL_LAWS["history"].kt_over_kn(hooke.assign(kt_to_kn=True))[0] == KT_TO_KN_USER


def test_convergence_summary_on_a_known_power_law():
    import pandas as pd

    from mastercurve.studies.impact_convergence import observed_order, summarise

    steps = np.array([50, 100, 200, 400, 800])
    p, c = observed_order(steps, 0.4 / steps)
    assert abs(p - 1.0) < 1e-12 and abs(c - 0.4) < 1e-12  # exact on an exact power law
    rows = [{"setting": s, "quantity": q, "steps_per_contact": n, "error_max": k / n ** order, "restitution": e,
             "replica_identical": True}
            for s, e, k, order in (("damped", 0.5, 0.4, 1.0), ("erratic", 0.5, 0.1, 0.5), ("elastic", 1.0, 9.0, 1.0))
            for q in ("e_t", "spin") for n in steps]
    summary = summarise(pd.DataFrame(rows))
    assert summary["settings"]["damped"]["e_t"]["steps_for_target"] in (4000, 4001)  # 0.4 / 1e-4, rounded up
    assert summary["default_steps_per_contact"] == 4000  # elastic (e = 1) and order 0.5 left out
    assert summary["not_asymptotic"] == ["erratic: e_t", "erratic: spin"]
