"""Decks of every law in `check`, and `calibrate` of every law (no LIGGGHTS).

Tolerances: values parsed from deck text are compared exactly (the same text
gives the same double, as in LIGGGHTS); the law k_H, c is computed by the same
pure functions, so it is compared to round-off (1e-12 relative); reference e
values carry the converged reference's error < 5e-9 (mastercurve/physics/
hertz_reference.py, DEFAULT_E_ERROR); inversions of the reference round-trip to
1e-9 (measured 5.4e-10 over e 0.1-0.97, gravity groups 0-1e-2, both criteria).
"""

import math
from dataclasses import FrozenInstanceError, fields

import pytest

from mastercurve.check.calibrate import CalibrationError, Material, calibrate
from mastercurve.check.contacts import Contact
from mastercurve.check.deck import analyse_contacts
from mastercurve.check.evaluate import Evaluation
from mastercurve.check.measure import SceneCase
from mastercurve.check.report import COLUMNS, LiggghtsOutcome, not_measured, with_outcome
from mastercurve.check.tangential import tangential_scene
from mastercurve.cli.main import main
from mastercurve.io.deckread import read_deck
from mastercurve.models import LawInputError, scene_serving
from mastercurve.models.base import MESH_WALL, PAIR, PRIMITIVE_WALL
from mastercurve.physics.hertz import (TSUJI_EXPONENT, beta_from_restitution, coefficient_restitution_for,
                                       hertz_contact_time_s, hertz_parameters_from_material,
                                       hertz_rebound, hertz_stiffness_parameters, restitution_hertz)
from mastercurve.physics.linear import sphere_mass_kg

from conftest import DECKS

REFERENCE_ERROR = 5e-9  # hertz_reference.DEFAULT_E_ERROR
ROUND_TRIP = 1e-9


def issues_at(deck, line):
    return [i for i in deck.issues if i.line == line]


def test_read_hertz_walls_deck():
    deck = read_deck(DECKS / "hertz_walls.in")
    assert deck.pair.model == "hertz" and deck.pair.line == 24 and not deck.pair.limit_force
    (wall,) = deck.walls
    assert (wall.model, wall.line, wall.wall_type, wall.wall_style) == ("hertz", 31, 2, "zplane")
    y, nu, e = (deck.properties[n] for n in ("youngsModulus", "poissonsRatio", "coefficientRestitution"))
    assert (y.style, y.values, y.line) == ("peratomtype", [5.0e6, 7.0e10], 20)
    assert (nu.values, nu.line) == ([0.25, 0.3], 21)
    assert (e.pair(1, 1), e.pair(1, 2), e.pair(2, 2), e.line) == (0.5, 0.7, 0.9, 22)
    assert deck.timestep_s == 2.5e-7 and deck.gravity_m_per_s2 == 9.81
    assert not [i for i in deck.issues if i.kind in ("warning", "unsupported")]


def test_read_hertz_limitforce_deck():
    deck = read_deck(DECKS / "hertz_limitforce.in")
    assert deck.pair.model == "hertz" and deck.pair.limit_force and deck.pair.line == 29
    zwall, xwall = deck.walls
    assert (zwall.model, zwall.line, zwall.wall_type, zwall.limit_force) == ("hertz", 35, 3, True)
    assert (xwall.model, xwall.line, xwall.wall_style, xwall.limit_force) == ("hertz/stiffness", 36, "xplane", False)
    e = deck.properties["coefficientRestitution"]
    assert e.line == 19 and e.n == 3 and (e.pair(1, 2), e.pair(2, 3), e.pair(3, 3)) == (0.4, 0.7, 0.8)  # & joined
    assert deck.properties["kn"].pair(1, 3) == 5.0e7 and deck.properties["gamman"].line == 25
    assert [(s.atom_type, s.radius_min_m, s.density_kg_per_m3, s.line) for s in deck.species] == [
        (1, 0.0015, 2500.0, 39), (2, 0.0025, 8000.0, 40)]
    assert not [i for i in deck.issues if i.kind == "unsupported"]


def test_check_hertz_wall_law_reference_and_warnings():
    deck = read_deck(DECKS / "hertz_walls.in")
    wall, pair = analyse_contacts(deck, 1.0)
    m, r = float(sphere_mass_kg(2500.0, 0.003)), 0.0015
    p = hertz_parameters_from_material(5.0e6, 0.25, 7.0e10, 0.3, 0.7, m, r)
    assert wall.stiffness == pytest.approx(float(p.k_N_per_m1_5), rel=1e-12)
    assert wall.damping == pytest.approx(float(p.c), rel=1e-12)
    assert (wall.e_requested, wall.gravity_normal_m_per_s2) == (0.7, 9.81)
    ref = hertz_rebound(m, p.k_N_per_m1_5, p.c, TSUJI_EXPONENT, 1.0, 9.81)
    assert wall.e_exact == pytest.approx(float(ref.e[0]), abs=1e-12)
    assert abs(wall.e_exact_no_gravity - 0.7) <= REFERENCE_ERROR  # the requested e is exact without gravity
    assert wall.e_exact < 0.7 - 1e-4  # gravity during contact: beyond the error target, so warned
    assert wall.steps_per_contact == pytest.approx(float(hertz_contact_time_s(m, p.k_N_per_m1_5, 1.0)) / 2.5e-7,
                                                   rel=1e-12)
    assert wall.expected_error == pytest.approx(0.24 / wall.steps_per_contact, rel=1e-12)
    assert any("0.24/N" in w for w in wall.warnings) and any("asks for e = 0.7" in w for w in wall.warnings)
    assert wall.keys == {"youngs_modulus": 5.0e6, "poisson_ratio": 0.25, "youngs_modulus_wall": 7.0e10,
                         "poisson_ratio_wall": 0.3, "e": 0.7}
    assert pair.kind == "pair" and pair.e_requested == 0.5 and abs(pair.e_exact - 0.5) <= REFERENCE_ERROR


def test_check_hertz_limit_force_and_stiffness_walls():
    deck = read_deck(DECKS / "hertz_limitforce.in")
    reports = analyse_contacts(deck, 1.0)
    walls = [c for c in reports if c.kind == "wall"]
    z1 = walls[0]
    assert z1.model == "hertz" and z1.limit_force and z1.e_requested == 0.5
    assert z1.e_exact > 0.5 + 0.04  # limitForce on: the zero-force end raises e (docs/hertz.md: 0.5 -> 0.5503)
    assert abs(z1.e_exact_no_gravity - 0.5503) <= 1e-4
    x1 = [c for c in walls if c.model == "hertz/stiffness"][0]
    m, r = float(sphere_mass_kg(2500.0, 0.003)), 0.0015
    k, c = hertz_stiffness_parameters(5.0e7, 2.0e7, m, r)
    assert x1.stiffness == pytest.approx(float(k), rel=1e-12) and x1.damping == pytest.approx(float(c), rel=1e-12)
    assert math.isnan(x1.e_requested) and x1.gravity_normal_m_per_s2 == 0.0
    assert x1.expected_error == pytest.approx(0.15 / x1.steps_per_contact, rel=1e-12)
    pairs = [c for c in reports if c.kind == "pair"]
    assert len(pairs) == 3 and all(p.e_exact > p.e_requested for p in pairs)  # limitForce, no gravity


@pytest.mark.parametrize("e_target, g_group, limit_force", [(0.5, 0.0, False), (0.3, 0.01, False),
                                                            (0.8, 0.002, True), (0.1, 0.01, False),
                                                            (0.97, 0.0, True), (0.7, 1e-4, True)])
def test_coefficient_restitution_for_round_trip(e_target, g_group, limit_force):
    e_set, ok = coefficient_restitution_for(e_target, g_group, limit_force=limit_force)
    assert ok
    alpha = math.sqrt(5.0) * abs(float(beta_from_restitution(e_set)))
    back = float(restitution_hertz(alpha, TSUJI_EXPONENT, gravity_group=g_group, limit_force=limit_force))
    assert abs(back - e_target) <= ROUND_TRIP
    if g_group == 0.0 and not limit_force:
        assert abs(e_set - e_target) <= REFERENCE_ERROR


def test_coefficient_restitution_for_unreachable():
    e_set, ok = coefficient_restitution_for(0.02, 0.0)  # below what coefficientRestitution > 0.05 can give
    assert not ok and math.isnan(e_set)


def test_calibrate_hertz_without_liggghts():
    mat = Material("hertz", {"youngs_modulus": 5.0e6, "poisson_ratio": 0.25, "youngs_modulus_wall": 7.0e10,
                             "poisson_ratio_wall": 0.3}, 2500.0, 3e-3, 0.5, 1.0)
    (res,) = calibrate([mat], run_liggghts=False, steps_per_contact=4096)
    best = res.routes[0]
    assert res.reachable and abs(best.e - 0.5) <= ROUND_TRIP and res.value > 0.5  # gravity lowers e: ask for more
    naive = res.routes[1]
    assert naive.value == 0.5 and abs(naive.e_no_gravity - 0.5) <= REFERENCE_ERROR  # exact without gravity
    assert res.dt_recommended_s == pytest.approx(res.contact_time_s / 4096, rel=1e-15)
    assert f"coefficientRestitution peratomtypepair 2 0.5 {res.value!r} {res.value!r} {res.value!r}" in res.snippet
    assert "hard_particles  yes" in res.snippet and "pair_style gran model hertz tangential no_history" in res.snippet
    assert "youngsModulus peratomtype 5000000.0 70000000000.0" in res.snippet
    # nu = 0.5 is LIGGGHTS' upper bound (0 <= nu <= 0.5): accepted by calibrate and by the planner alike
    half = Material("hertz", dict(mat.keys, poisson_ratio_wall=0.5), 2500.0, 3e-3, 0.5, 1.0)
    assert calibrate([half], run_liggghts=False)[0].reachable
    with pytest.raises(CalibrationError, match=r"poisson_ratio_wall = 0\.7: must be in \[0, 0\.5\]"):
        calibrate([Material("hertz", dict(mat.keys, poisson_ratio_wall=0.7), 2500.0, 3e-3, 0.5, 1.0)],
                  run_liggghts=False)


def test_cli_calibrate_hertz_input_errors(capsys):
    assert main(["calibrate", "--model", "hertz", "--rho", "2500", "--diameter", "1e-3", "--e", "0.5"]) == 2
    assert "--youngs-modulus" in capsys.readouterr().err
    assert main(["calibrate", "--model", "hertz", "--kappa", "1e4", "--rho", "2500", "--diameter", "1e-3",
                 "--e", "0.5"]) == 2
    assert "--kappa is for --model hooke/stiffness" in capsys.readouterr().err
    assert main(["calibrate", "--youngs-modulus", "1e7", "--rho", "2500", "--diameter", "1e-3", "--kappa", "1e4",
                 "--e", "0.5", "--no-liggghts"]) == 2
    assert "--youngs-modulus is for --model hooke or hertz" in capsys.readouterr().err
    # --model hooke is LIGGGHTS' material-based model hooke, not hooke/stiffness; old spellings are named
    assert main(["calibrate", "--model", "hooke", "--kappa", "1e4", "--rho", "2500", "--diameter", "1e-3",
                 "--e", "0.5", "--no-liggghts"]) == 2
    assert "--kappa is for --model hooke/stiffness" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["calibrate", "--model", "hertz_stiffness", "--kn", "5e7", "--rho", "2500", "--diameter", "1e-3",
              "--e", "0.5"])
    assert "'hertz_stiffness' is the old spelling: use 'hertz/stiffness'" in capsys.readouterr().err


def test_a_report_row_is_its_contact_evaluation_and_outcome_each_column_from_one():
    """Every column of the report comes from exactly one of the three values; a row is frozen."""
    parts = [{f.name for f in fields(cls)} & set(COLUMNS) for cls in (Contact, Evaluation, LiggghtsOutcome)]
    # each column once; cohesion (the contact's check.cohesion table) is filled after all contacts are measured
    assert sorted([n for part in parts for n in part] + ["cohesion"]) == sorted(COLUMNS)
    wall, pair = analyse_contacts(read_deck(DECKS / "hertz_walls.in"), 1.0)
    assert (wall.liggghts_status, wall.liggghts_scene) == ("not run", "")
    refused = with_outcome(wall, not_measured("contact or timestep not known"))
    assert (refused.liggghts_status, refused.liggghts_reason) == ("not measured", "contact or timestep not known")
    assert refused.e_exact == wall.e_exact and wall.liggghts_status == "not run"  # a new row, the old one kept
    with pytest.raises(FrozenInstanceError):
        wall.e_liggghts = 0.5


def test_a_contact_runs_on_the_scene_serving_its_kind():
    """The scenes come from the contract (models.scene_serving), never from their names."""
    wall, pair = analyse_contacts(read_deck(DECKS / "hertz_walls.in"), 1.0)
    assert (wall.contact_kind, pair.contact_kind) == (PRIMITIVE_WALL, PAIR)
    case = SceneCase("hertz", wall.keys, 2500.0, 1e-3, 1.0)
    assert case.scene is scene_serving(PRIMITIVE_WALL) and not case.scene.pair
    paired = SceneCase("hertz", pair.keys, 2500.0, 1e-3, 1.0, partner=(2500.0, 1e-3), kind=PAIR)
    assert paired.scene is scene_serving(PAIR) and paired.scene.pair
    with pytest.raises(ValueError, match="names its partner"):
        SceneCase("hertz", pair.keys, 2500.0, 1e-3, 1.0, kind=PAIR)
    with pytest.raises(ValueError, match="names its partner"):
        SceneCase("hertz", wall.keys, 2500.0, 1e-3, 1.0, partner=(2500.0, 1e-3))
    # a mesh wall's tangential table: the scene with friction that serves it is the plane's (oblique_wall)
    assert tangential_scene(MESH_WALL) is tangential_scene(PRIMITIVE_WALL) is scene_serving(PRIMITIVE_WALL, True)
    with pytest.raises(LawInputError, match="no scene serves a cone contact"):
        tangential_scene("cone")
