"""The deck reader, its safe formula evaluator and the contact analysis of `check` (no LIGGGHTS).

Tolerances: values parsed from deck text are compared exactly (the same text
gives the same double, as in LIGGGHTS); computed values state theirs inline.
"""

import math
from pathlib import Path

import pytest

from mastercurve.check.deck import analyse_contacts, check_deck
from mastercurve.io.deckexpr import ExpressionError, evaluate
from mastercurve.io.deckmodel import IssueKind
from mastercurve.io.deckread import FIX_STYLE_PREFIXES, FIX_STYLES, NEUTRAL_FIXES, DeckReadError, read_deck
from mastercurve.physics.hooke import hooke_gamman_N_s_per_m, hooke_kn_N_per_m
from mastercurve.physics.linear import exact_rebound, restitution_no_gravity, sphere_mass_kg

from conftest import DECKS


def no_vars(name, depth):
    raise ExpressionError(f"v_{name} is not defined")


def issues_at(deck, line):
    return [i for i in deck.issues if i.line == line]


# ---- formulas -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("formula, value", [
    ("1+2*3", 7.0), ("(1+2)*3", 9.0), ("2^3^2", 512.0), ("-2^2", -4.0), ("10/4", 2.5), ("sqrt(16)+ln(exp(2))", 6.0),
    ("2*PI", 2 * math.pi), ("1.5e-3*2", 3e-3), ("log(1000)", 3.0), ("abs(-3)", 3.0),
])
def test_formulas(formula, value):
    # arithmetic of doubles: 1e-15 relative
    assert evaluate(formula, no_vars) == pytest.approx(value, rel=1e-15)


def test_formula_variables():
    values = {"a": 2.0, "b": 3.0}
    assert evaluate("v_a*v_b^2", lambda n, d: values[n]) == 18.0  # exact in binary


@pytest.mark.parametrize("formula, message", [
    ("__import__('os')", r"cannot read"),
    ("1/0", r"division by zero"),
    ("10^400", r"math range error"),
    ("1e400", r"not a finite number"),
    ("sqrt(-1)", r"sqrt\(-1\.0\)"),
    ("step*2", r"'step' is not understood"),
    ("(1+2", r"ends early"),
    ("1 2", r"unexpected '2'"),
    ("(" * 100 + "1" + ")" * 100, r"nested more than 64 deep"),
    ("1+" * 6000 + "1", r"longer than 10000"),
    ("v_x", r"v_x is not defined"),
])
def test_formula_errors(formula, message):
    with pytest.raises(ExpressionError, match=message):
        evaluate(formula, no_vars)


# ---- decks ----------------------------------------------------------------------------------------------
def test_hooke_stiffness_absolute_deck():
    deck = read_deck(DECKS / "hooke_stiffness_abs.in")
    assert deck.units == "si" and deck.timestep_s == 1e-7 and deck.n_atom_types == 2
    assert deck.gravity_m_per_s2 == 9.81 and deck.gravity_vector == (0.0, 0.0, -1.0)
    # the kn table is written over three continuation lines
    assert deck.properties["kn"].values == [1e4] * 4 and deck.properties["kn"].line == 26
    # eta = 2 zeta sqrt(kn m), evaluated as LIGGGHTS prints equal-style values (15 digits)
    eta = float(f"{2 * 0.2 * math.sqrt(1e4 * 4.0 / 3.0 * math.pi * 0.001 ** 3 * 2500.0):.15g}")
    assert deck.properties["gamman_abs"].pair(1, 2) == eta  # same text, same double
    assert deck.pair.model == "hooke/stiffness" and deck.pair.absolute_damping
    (wall,) = deck.walls
    assert (wall.model, wall.wall_type, wall.wall_style, wall.absolute_damping, wall.limit_force) == (
        "hooke/stiffness", 2, "zplane", True, False)
    (sp,) = deck.species
    assert (sp.atom_type, sp.radius_min_m, sp.radius_max_m, sp.density_kg_per_m3) == (1, 0.001, 0.001, 2500.0)
    assert not [i for i in deck.issues if i.kind in (IssueKind.WARNING, IssueKind.UNSUPPORTED)]


def test_mass_scaled_deck_and_single_letter_variables():
    deck = read_deck(DECKS / "hooke_stiffness_mass.in")
    assert deck.properties["kn"].values == [5000.0] * 4  # from $k
    assert deck.properties["gamman"].values == [3000.0] * 4  # from $g
    (wall,) = deck.walls
    assert not wall.absolute_damping and wall.limit_force  # settings on a continuation line
    (sp,) = deck.species
    assert sp.radius_min_m == 0.002 and sp.density_kg_per_m3 == 1000.0  # set type 1 diameter $D
    reports = analyse_contacts(deck, 2.0)
    wall_report = reports[0]
    m = sphere_mass_kg(1000.0, 0.004)
    # absolute_damping off: eta = gamman * m*, exactly one product
    assert wall_report.damping == 3000.0 * m
    assert any("absolute_damping off" in w and "mass-scaled" in w for w in wall_report.warnings)
    pair = reports[1]
    assert pair.kind == "pair" and pair.damping == 3000.0 * (m * m / (m + m))


def test_hooke_deck_contacts_follow_liggghts_formulas():
    deck = read_deck(DECKS / "hooke.in")
    assert deck.hard_particles
    reports = analyse_contacts(deck, 1.0)
    wall, pair = reports
    m = sphere_mass_kg(2500.0, 0.003)
    # the same functions, tested against a hand computation in test_calibrate; here the deck wiring:
    # types (1, 2) take Y = 5e6/7e10, nu = 0.25/0.3 and e = 0.7; the pair (1, 1) takes e = 0.6, m* = m/2, R* = R/2
    y12 = 1.0 / ((1 - 0.25 ** 2) / 5e6 + (1 - 0.3 ** 2) / 7e10)
    assert wall.stiffness == pytest.approx(float(hooke_kn_N_per_m(y12, 0.0015, m, 1.0)), rel=1e-15)
    assert wall.damping == pytest.approx(float(hooke_gamman_N_s_per_m(m, wall.stiffness, 0.7)), rel=1e-15)
    assert wall.e_requested == 0.7 and pair.e_requested == 0.6
    # hooke's gamman is Tsuji's inverse: the pair (no gravity) gives exactly what it asks for (1e-12)
    assert pair.e_exact == pytest.approx(0.6, abs=1e-12)
    # the wall contact with gravity at 1 m/s misses 0.7 slightly; that is reported (exact value: 1e-12)
    e_wall = float(exact_rebound(m, wall.stiffness, wall.damping, 1.0).e)
    assert wall.e_exact == pytest.approx(e_wall, abs=1e-12)
    assert abs(e_wall - 0.7) > 1e-4
    assert any("asks for e = 0.7" in w for w in wall.warnings)
    assert wall.e_exact_no_gravity == pytest.approx(float(restitution_no_gravity(m, wall.stiffness,
                                                                                 wall.damping)), rel=1e-15)


def test_polydisperse_template_deck():
    deck = read_deck(DECKS / "polydisperse.in")
    radii = sorted(s.radius_min_m for s in deck.species)
    assert radii == [0.0005, 0.001, 0.0015]
    assert deck.properties["characteristicVelocity"].values == [2.0]
    reports = check_deck(DECKS / "polydisperse.in", run_liggghts=False).contacts
    # 3 sizes on the wall, and 3 * 4 / 2 = 6 pairs
    assert [r.kind for r in reports].count("wall") == 3 and [r.kind for r in reports].count("pair") == 6
    # dt = 1e-6 s is coarse for these contacts: every one warns
    assert all(any("steps per contact" in w for w in r.warnings) for r in reports)


def test_radius_ranges_and_include():
    deck = read_deck(DECKS / "ranges.in")
    assert deck.properties["gamman_abs"].values == [0.05] * 9  # from the included file, over continuations
    by_label = {s.label: s for s in deck.species}
    assert (by_label["ptsU"].radius_min_m, by_label["ptsU"].radius_max_m) == (0.001, 0.002)
    # gaussian: mu +- 3 sigma (round-off of 1e-3 - 3e-4: 1e-15)
    assert by_label["ptsG"].radius_min_m == pytest.approx(7e-4, rel=1e-12)
    assert by_label["ptsG"].radius_max_m == pytest.approx(1.3e-3, rel=1e-12)
    assert any("refused by LIGGGHTS 3.8" in i.message for i in issues_at(deck, 8))
    reports = analyse_contacts(deck, 1.0)
    labels = [r.contact for r in reports if r.kind == "wall"]
    assert labels[0].startswith("ptsU r_min") and labels[1].startswith("ptsU r_max")


def test_hostile_deck_is_read_safely(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the shell line would remove a path here: it must not be run
    deck = read_deck(DECKS / "hostile.in")
    assert not Path("/tmp/should_never_happen").exists()
    expect = {
        4: "'shell' command not executed",
        5: "include does_not_exist.in: file not found",
        6: "command 'this' is not interpreted",
        7: "not a finite number",
        8: "math range error",
        9: "refer to each other more than 64 deep",
        10: "cannot read",
        11: "variable 'huge'",
        13: "3 values, LIGGGHTS needs 2x2 = 4",
        14: "not symmetric",
        15: "model hooke/hysteresis is not interpreted",
        16: "mesh 'cad1' is not a fix mesh/surface defined above",
        17: "'undefined_name' is not defined",
        18: "unbalanced quote",
        19: "'python' command not executed",
        20: "ends with '&' but the file ends",
    }
    for line, text in expect.items():
        assert any(text in i.message for i in issues_at(deck, line)), (line, [i.message for i in deck.issues])
    assert deck.timestep_s == 1e-5  # the last timestep, read from the dangling continuation
    assert deck.pair is None and not deck.walls and not deck.species


def test_deck_read_errors(tmp_path):
    with pytest.raises(DeckReadError, match=r"no such deck file"):
        read_deck(tmp_path / "missing.in")
    big = tmp_path / "big.in"
    big.write_bytes(b"#" * 5_000_001)
    with pytest.raises(DeckReadError, match=r"larger than 5000000"):
        read_deck(big)


def test_substitution_is_bounded_and_include_cycles_stop(tmp_path):
    deck_path = tmp_path / "loop.in"
    deck_path.write_text('variable a string "$a$a"\nprint ${a}\ninclude loop.in\nunits si\n')
    deck = read_deck(deck_path)
    assert any("grows the line" in i.message for i in issues_at(deck, 2))
    assert any("includes itself" in i.message for i in issues_at(deck, 3))
    assert deck.units == "si"


def test_missing_property_and_bad_types_are_reported(tmp_path):
    path = tmp_path / "missing.in"
    path.write_text("\n".join([
        "units si", "timestep 1e-6", "create_box 2 d",
        "fix m1 all property/global kn peratomtypepair 2 1e4 1e4 1e4 1e4",
        "pair_style gran model hooke/stiffness tangential no_history absolute_damping on",
        "fix w all wall/gran model hooke/stiffness tangential no_history primitive type 3 zplane 0 absolute_damping on",
        "create_atoms 1 single 0 0 0.001", "set type 1 diameter 0.002 density 2500",
        "fix g all gravity 9.81 vector 0 0 -1", "fix x all unknown/style 1 2", ""]))
    report = check_deck(path, run_liggghts=False)
    wall, pair = report.contacts
    assert any("type 3 is not in it" in w for w in wall.warnings)
    assert any("needs 'fix property/global gamman_abs'" in w for w in pair.warnings)
    assert any(i.line == 10 and "fix x unknown/style: fix style not interpreted" in i.message
               for i in report.issues)
    assert report.n_warnings() >= 3


def test_continuation_joins_as_liggghts_does(tmp_path):
    # input.cpp: the next line replaces the '&' (no blank added); comments are stripped after joining
    path = tmp_path / "cont.in"
    path.write_text("timestep 1e-&   \n6\n# a comment ending in &\ntimestep 5\nunits si\n")
    deck = read_deck(path)
    assert deck.timestep_s == 1e-6  # '1e-' + '6'; 'timestep 5' was swallowed by the comment
    assert deck.units == "si"


def test_every_fix_style_of_the_table_reaches_its_handler(tmp_path):
    # each style of FIX_STYLES, and a suffixed style of each family, on a line of its own with no arguments
    styles = sorted(FIX_STYLES) + [prefix + "/suffix" for prefix in FIX_STYLE_PREFIXES]
    path = tmp_path / "fixes.in"
    path.write_text("".join(f"fix f{k} all {style}\n" for k, style in enumerate(styles)) + "fix u all no/such\n")
    deck = read_deck(path)
    refused = [i.line for i in deck.issues if "fix style not interpreted" in i.message]
    assert refused == [len(styles) + 1]  # only the unknown style
    named = {i.line for i in deck.issues}
    for line, style in enumerate(styles, start=1):
        # a neutral fix is silent; every other handler names what its missing arguments are
        assert (line in named) == (style not in NEUTRAL_FIXES), style
