"""LIGGGHTS 1.x's positional form, and the impact speed a deck's own particle velocities give (no LIGGGHTS).

Tolerances: words and flags parsed from deck text are compared exactly; speeds from closed forms are compared
with rel = 1e-12 (a handful of float operations on values of order 1, so round-off is ~1e-15; 1e-12 leaves
room for the order of operations and nothing else).
"""

import math

import pytest

from mastercurve.check.deck import impact_speed
from mastercurve.check.impact import deck_impact_speed
from mastercurve.io import deckcompat as compat
from mastercurve.io.deckmodel import IssueKind
from mastercurve.io.deckread import read_deck
from mastercurve.physics.approach import pair_impact_speed_m_per_s, plane_impact_speed_m_per_s

from conftest import DECKS

REL = 1e-12  # see the module docstring
HEAD = """units si
atom_style granular
region domain block -0.05 0.05 -0.05 0.05 -0.01 0.05 units box
create_box 2 domain
fix m1 all property/global youngsModulus peratomtype 5.0e6 7.0e10
fix m2 all property/global poissonsRatio peratomtype 0.25 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.6 0.7 0.7 0.8
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global characteristicVelocity scalar 1.0
timestep 1e-7
"""
N_HEAD = HEAD.count("\n")


def deck_of(tmp_path, body):
    path = tmp_path / "deck.in"
    path.write_text(HEAD + body)
    return read_deck(path)


def messages(deck, kind=None):
    return [i.message for i in deck.issues if kind is None or i.kind == kind]


# ---- the 1.x flags ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("args, flags", [
    (["1", "0"], (True, False, False)),  # 1.1.7: dampflag 1
    (["0", "1"], (False, False, True)),  # cohesionflag 1
    (["3", "0"], (True, True, False)),  # 1.2.9: dampflag & 2 = rolling friction
    (["2", "1"], (False, True, True)),
])
def test_1x_flags(args, flags):
    assert compat.legacy_1x_flags(args) == flags


@pytest.mark.parametrize("args", [["4", "0"], ["1", "2"], ["-1", "0"], ["1.5", "0"], ["1"], ["nan", "0"]])
def test_1x_flags_refused_as_1x_refused_them(args):
    """settings() of 1.2.9 stops on dampflag outside 0..3 or cohesionflag outside 0..1 ('Illegal pair_style')."""
    assert compat.legacy_1x_flags(args) is None


def test_1x_model_words_cohesion_is_sjkr_with_tangential_reduce():
    """1.x subtracts the cohesion force before the Coulomb cap: 3.x's sjkr does so with tangential_reduce on."""
    words, settings = compat.legacy_1x_model_words("hertz", "history", (False, True, True))
    assert words == ["model", "hertz", "tangential", "history", "cohesion", "sjkr", "rolling_friction", "cdt"]
    assert settings == ["tangential_damping", "off", "tangential_reduce", "on"]


def test_1x_pair_style_read(tmp_path):
    deck = deck_of(tmp_path, "pair_style gran/hooke/history 0 1\n")
    pair = deck.pair
    assert (pair.model, pair.tangential, pair.cohesion) == ("hooke", "history", "sjkr")
    assert pair.settings == {"tangential_damping": False, "tangential_reduce": True}
    (info,) = [m for m in messages(deck, IssueKind.INFO) if "positional form" in m]
    assert "LIGGGHTS 1.x positional form, dampflag 0 = tangential damping off; cohesionflag 1" in info
    assert "pair_gran_hooke_history.cpp settings()" in info


def test_1x_pair_without_history_is_no_history(tmp_path):
    deck = deck_of(tmp_path, "pair_style gran/hooke 1 0\n")
    assert (deck.pair.model, deck.pair.tangential) == ("hooke", "no_history")


def test_1x_pair_rolling_names_the_pair_torque_difference(tmp_path):
    deck = deck_of(tmp_path, "pair_style gran/hertz/history 3 0\n")
    assert deck.pair.rolling_friction == "cdt"
    assert any("1.2's pair rolling torque" in m for m in messages(deck, IssueKind.INFO))


@pytest.mark.parametrize("line, words", [
    ("pair_style gran/hertz/history 1", "LIGGGHTS 1.x takes 'dampflag cohesionflag'"),
    ("pair_style gran/hertz/history 1 0 1", "LIGGGHTS 1.x takes 'dampflag cohesionflag'"),
    ("pair_style gran/hertz/history 5 0", "LIGGGHTS 1.x takes 'dampflag cohesionflag'"),
    ("pair_style gran/hooke/history 2e5 NULL 50 NULL 0.5 1", "LAMMPS' positional form"),
])
def test_1x_malformed_and_lammps_forms_are_named_not_read(tmp_path, line, words):
    deck = deck_of(tmp_path, line + "\n")
    assert deck.pair is None
    assert any(words in m for m in messages(deck))


@pytest.mark.parametrize("line", ["fix w all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL",
                                  "fix w all wall/gran 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL",
                                  "fix w all wall/gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL"])
def test_lammps_wall_forms_are_named_not_read(tmp_path, line):
    deck = deck_of(tmp_path, line + "\n")
    assert deck.walls == []
    assert any("LAMMPS' " in m and "form" in m for m in messages(deck, IssueKind.UNSUPPORTED)), messages(deck)


def test_1x_plane_lo_hi_is_two_walls(tmp_path):
    deck = deck_of(tmp_path, "fix zw all wall/gran/hertz/history 1 0 zplane 0.0 0.04 2\n"
                             "fix xw all wall/gran/hertz/history 1 0 xplane NULL 0.05 2\n")
    planes = [(w.fix_id, w.wall_style, w.primitive_args, w.wall_type) for w in deck.walls]
    assert planes == [("zw", "zplane", (0.0,), 2), ("zw", "zplane", (0.04,), 2), ("xw", "xplane", (0.05,), 2)]
    assert all(w.settings == {"tangential_damping": True} for w in deck.walls)


def test_1x_cylinder_axis_at_the_origin(tmp_path):
    deck = deck_of(tmp_path, "fix cw all wall/gran/hooke/history 0 0 zcylinder 0.04 2\n")
    (wall,) = deck.walls
    assert (wall.wall_style, wall.primitive_args, wall.settings) == ("zcylinder", (0.04, 0.0, 0.0),
                                                                     {"tangential_damping": False})


def test_1x_wall_trailing_keywords(tmp_path):
    deck = deck_of(tmp_path, "fix zw all wall/gran/hertz/history 1 0 zplane 0.0 NULL 2 wiggle z 0.001 0.01\n")
    assert len(deck.walls) == 1
    assert any("wiggle z 0.001 0.01 (a moving wall)" in m for m in messages(deck, IssueKind.INFO))


def test_1x_mesh_gran_positional_transforms():
    """1.1.7 stl_input.cpp: (v + offset) * scale, then rotations about x, y, z in degrees."""
    words, notes = compat.legacy_1x_mesh(["m.stl", "3", "2.0", "0.1", "0", "0", "90", "0", "45", "conveyor", "1",
                                          "0", "0"])
    assert words == ["file", "m.stl", "type", "3", "move", "0.1", "0", "0", "scale", "2.0", "rotate", "axis", "1",
                     "0", "0", "angle", "90", "rotate", "axis", "0", "0", "1", "angle", "45"]
    assert notes == [("info", "conveyor 1 0 0 (a moving belt) is not used by the contact analysis")]
    assert compat.legacy_1x_mesh(["m.stl", "3", "1.0"])[0] is None


def test_the_1x_fixture_deck():
    deck = read_deck(DECKS / "legacy_1x.in")
    assert (deck.pair.model, deck.pair.settings) == ("hertz", {"tangential_damping": True})
    walls = [(w.fix_id, w.wall_style, w.cohesion, w.rolling_friction, w.settings) for w in deck.walls]
    assert walls == [
        ("zwalls", "zplane", "sjkr", "", {"tangential_damping": True, "tangential_reduce": True}),
        ("zwalls", "zplane", "sjkr", "", {"tangential_damping": True, "tangential_reduce": True}),
        ("cylwall", "zcylinder", "", "", {"tangential_damping": False}),
        ("meshwall", "mesh", "", "", {"tangential_damping": True}),
    ]
    assert deck.meshes["cad"].transforms == [("move", (0.0, 0.0, -0.05))]
    assert not [i for i in deck.issues if i.kind == IssueKind.WARNING]


# ---- impact speeds of free flight ------------------------------------------------------------------------
def test_plane_impact_speed_closed_form():
    # thrown down at 0.8 m/s from a gap of 2.5 mm under 9.81 m/s^2: sqrt(0.8^2 + 2 * 9.81 * 0.0025)
    v = plane_impact_speed_m_per_s((0.0, 0.0, 0.004), (0.0, 0.0, -0.8), (0.0, 0.0, -9.81), 0.0015, 2, 0.0)
    assert v == pytest.approx(math.sqrt(0.8 ** 2 + 2 * 9.81 * 0.0025), rel=REL)
    # thrown up at 1 m/s: it turns and falls; the speed at the plane is the same closed form
    v = plane_impact_speed_m_per_s((0.0, 0.0, 0.004), (0.0, 0.0, 1.0), (0.0, 0.0, -9.81), 0.0015, 2, 0.0)
    assert v == pytest.approx(math.sqrt(1.0 + 2 * 9.81 * 0.0025), rel=REL)
    # moving away from a lid with gravity pulling away too: never reaches it
    assert plane_impact_speed_m_per_s((0.0, 0.0, 0.004), (0.0, 0.0, -0.8), (0.0, 0.0, -9.81), 0.0015, 2, 0.03) is None
    # thrown up at a lid 2.5 mm away at 0.1 m/s: gravity stops it first (0.01 < 2 * 9.81 * 0.0025)
    assert plane_impact_speed_m_per_s((0.0, 0.0, 0.0), (0.0, 0.0, 0.1), (0.0, 0.0, -9.81), 0.0015, 2, 0.004) is None


def test_pair_impact_speed_head_on_and_oblique():
    # head on: the relative speed
    assert pair_impact_speed_m_per_s((0, 0, 0), (0, 0, 0.5), 0.002, (0, 0, 0.004), (0, 0, -0.5), 0.001) == \
        pytest.approx(1.0, rel=REL)
    # offset b across the line of flight: normal speed u sqrt(1 - (b / (Ri + Rj))^2)
    b, r_sum = 0.0015, 0.003
    v = pair_impact_speed_m_per_s((0, 0, 0), (0, 0, 0), 0.0015, (b, 0, 0.01), (0, 0, -2.0), 0.0015)
    assert v == pytest.approx(2.0 * math.sqrt(1.0 - (b / r_sum) ** 2), rel=REL)
    # passing each other, or moving apart
    assert pair_impact_speed_m_per_s((0, 0, 0), (0, 0, 0), 0.001, (0.005, 0, 0.01), (0, 0, -2.0), 0.001) is None
    assert pair_impact_speed_m_per_s((0, 0, 0), (0, 0, -1), 0.001, (0, 0, 0.01), (0, 0, 1), 0.001) is None


ATOMS = """pair_style gran model hooke tangential history
fix zw all wall/gran model hooke tangential history primitive type 2 zplane 0.0
fix gravity all gravity 9.81 vector 0.0 0.0 -1.0
create_atoms 1 single 0.0 0.0 0.004 units box
create_atoms 1 single 0.02 0.0 0.010 units box
set atom 1 diameter 0.003 density 2500.0
set atom 2 diameter 0.002 density 2500.0
"""


def test_deck_speed_from_set_atom_onto_the_floor(tmp_path):
    deck = deck_of(tmp_path, ATOMS + "set atom 1 vz -0.8\n")
    v, source, notes = impact_speed(deck)
    assert v == pytest.approx(math.sqrt(0.8 ** 2 + 2 * 9.81 * 0.0025), rel=REL)
    assert source.startswith("atom 1 onto the zplane of fix zw (set atom, line ") and "gravity over its" in source
    assert notes == []


def test_deck_speed_from_velocity_set_takes_the_fastest(tmp_path):
    """Precedence and the max rule: atom 2 falls from higher and is thrown faster; --impact-velocity wins."""
    deck = deck_of(tmp_path, ATOMS + "set atom 1 vz -0.8\nvelocity all set NULL NULL -2.0 units box\n")
    v, source, _ = impact_speed(deck)
    assert v == pytest.approx(math.sqrt(2.0 ** 2 + 2 * 9.81 * 0.009), rel=REL)
    assert source.startswith("atom 2 onto the zplane")
    assert impact_speed(deck, 0.3)[:2] == (0.3, "given (--impact-velocity)")


def test_deck_speed_from_insertion_is_its_magnitude(tmp_path):
    deck = deck_of(tmp_path, "pair_style gran model hooke tangential history\n"
                             "fix pts all particletemplate/sphere 1 atom_type 1 density constant 2500 radius "
                             "constant 0.001\n"
                             "fix ins all insert/pack seed 1 distributiontemplate pdd vel constant 0.0 0.6 -0.8 "
                             "insert_every once overlapcheck yes all_in yes particles_in_region 1 region domain\n")
    v, source, notes = deck_impact_speed(deck)
    assert v == pytest.approx(1.0, rel=REL)  # |(0, 0.6, -0.8)|
    assert source.startswith("the velocity of fix ins (insert/pack, line ") and notes == []


def test_deck_speed_none_heading_anywhere_keeps_characteristic_velocity(tmp_path):
    no_gravity = ATOMS.replace("fix gravity all gravity 9.81 vector 0.0 0.0 -1.0\n", "")
    deck = deck_of(tmp_path, no_gravity + "set atom 1 vz 5.0\n")  # thrown up, no lid and no gravity to bring it back
    v, source, notes = impact_speed(deck)
    assert (v, source) == (1.0, f"characteristicVelocity (line {N_HEAD - 1})")
    assert notes == ["the deck's particle velocities head for no plane wall and no other particle: the impact "
                     "speed is not taken from them"]


def test_deck_speed_from_set_type_on_followed_and_unfollowed_atoms(tmp_path):
    deck = deck_of(tmp_path, "pair_style gran model hooke tangential history\n"
                             "fix zw all wall/gran model hooke tangential history primitive type 2 zplane 0.0\n"
                             "create_atoms 1 single 0.0 0.0 0.0015 units box\n"
                             "set type 1 diameter 0.003 density 2500.0 vz -0.7\n")
    v, source, _ = impact_speed(deck)
    assert v == pytest.approx(0.7, rel=REL)  # started touching the floor, no gravity: |vz|
    assert source.startswith("atom 1 onto the zplane of fix zw (set type, line ")
    # atoms of a region: positions not followed, the velocity's magnitude
    deck = deck_of(tmp_path, "pair_style gran model hooke tangential history\n"
                             "create_atoms 1 region domain\n"
                             "set type 1 diameter 0.003 density 2500.0 vx 0.3 vz -0.4\n")
    v, source, _ = impact_speed(deck)
    assert v == pytest.approx(0.5, rel=REL)
    assert source.startswith("the velocity of type 1 (set type 1, line ")


def test_velocity_all_set_on_atoms_not_followed_and_sum(tmp_path):
    deck = deck_of(tmp_path, "pair_style gran model hooke tangential history\n"
                             "create_atoms 1 region domain\n"
                             "set type 1 diameter 0.003 density 2500.0\n"
                             "velocity all set 0.0 0.0 -1.5 units box\n")
    v, source, _ = impact_speed(deck)
    assert v == pytest.approx(1.5, rel=REL)
    assert source.startswith("the velocity of all atoms (velocity, line ")
    deck = deck_of(tmp_path, ATOMS + "velocity all set 0.0 0.0 -0.5 units box\n"
                                     "velocity all set 0.0 0.0 -0.3 sum yes units box\n")
    (m1, m2) = deck.motions
    assert m1.velocity_m_per_s == (0.0, 0.0, -0.8) and m2.velocity_m_per_s == (0.0, 0.0, -0.8)
