"""What the deck reader returns on production-style decks: STL mesh walls, every primitive wall,
several materials, templates in a distribution, no gravity, cohesion, a read_data file, and values
that are not finite or absurd.  No LIGGGHTS.  Values parsed from deck text are compared exactly;
geometry computed from them states its tolerance.
"""

import math
import re

import pytest

from mastercurve.check.deck import check_deck
from mastercurve.io.deckmodel import IssueKind
from mastercurve.io.deckread import PRIMITIVE_WALL_ARGS, read_deck

from conftest import DECKS


def issues_at(deck, line):
    return [i.message for i in deck.issues if i.line == line]


def no_problems(deck):
    return [(i.line, i.message) for i in deck.issues if i.kind in (IssueKind.WARNING, IssueKind.UNSUPPORTED)]


def test_mesh_chute_deck():
    deck = read_deck(DECKS / "mesh_chute.in")
    assert not no_problems(deck)
    floor, chute, bin_ = deck.walls
    # one wall per mesh of 'meshes floor chute', each with the mesh's type and the wall fix's id
    assert [(w.fix_id, w.mesh_id, w.wall_style, w.wall_type) for w in deck.walls] == [
        ("meshwalls", "floor", "mesh", 3), ("meshwalls", "chute", "mesh", 4), ("bin", "", "zcylinder", 3)]
    assert floor.source == "fix meshwalls wall/gran mesh floor" and floor.model == "hooke"
    assert floor.mesh.transforms == [("move", (0.0, 0.0, -0.05))]
    assert floor.mesh.triangles[:, :, 2].tolist() == [[-0.05] * 3] * 2  # moved down by 0.05 m (exact)
    assert floor.normal == (0.0, 0.0, 1.0)
    assert chute.mesh.transforms == [("scale", (1.0,)), ("rotate", (0.0, 0.0, 1.0, 90.0)), ("move", (0.0, 0.0, 0.02))]
    # the 30-degree chute turned 90 degrees about z: normal (0, sin 30, cos 30); LIGGGHTS' rotation uses
    # pi = 3.14159265 (fix_mesh.cpp), so x keeps 1e-9 (tolerance 1e-8)
    assert chute.normal == pytest.approx((0.0, 0.5, math.sqrt(3) / 2), abs=1e-8)
    assert (bin_.cylinder_radius_m, bin_.cylinder_centre[:2], bin_.axis) == (0.08, (0.0, 0.0), 2)
    assert math.isnan(bin_.cylinder_centre[2]) and bin_.normal is None
    # gravity along -z: full on the floor, cos 30 on the chute (1e-8 from the rotation), none on the bin's wall
    assert floor.gravity_normal_m_per_s2(9.81, deck.gravity_vector) == 9.81
    assert chute.gravity_normal_m_per_s2(9.81, deck.gravity_vector) == pytest.approx(9.81 * math.sqrt(3) / 2,
                                                                                      rel=1e-8)
    assert bin_.gravity_normal_m_per_s2(9.81, deck.gravity_vector) == 0.0
    assert sorted(s.label for s in deck.species) == ["pts1", "pts2"]
    assert deck.properties["coefficientRestitution"].pair(2, 4) == 0.65  # 4x4 table over continuation lines
    (ctg,) = deck.timestep_checks
    assert (ctg.fix_id, ctg.line, ctg.every, ctg.fraction_rayleigh_limit, ctg.fraction_hertz_limit) == (
        "ctg", 52, 1000, 0.2, 0.2)
    assert any("curvature 1e-5 is not used" in m for m in issues_at(deck, 40))


def test_box_with_six_plane_walls_no_gravity_cohesion():
    deck = read_deck(DECKS / "box_cohesion.in")
    assert deck.gravity_m_per_s2 is None
    assert [w.fix_id for w in deck.walls] == ["xwalls1", "xwalls2", "ywalls1", "ywalls2", "zwalls1", "zwalls2"]
    assert [w.primitive_args for w in deck.walls] == [(-0.01,), (0.01,)] * 3
    assert {(w.wall_type, w.model, w.cohesion) for w in deck.walls} == {(3, "hertz", "sjkr")}
    assert deck.pair.cohesion == "sjkr"
    assert not any("cohesion" in m for m in issues_at(deck, 23))  # check measures the cohesion slot
    assert deck.properties["cohesionEnergyDensity"].pair(1, 3) == 2e4
    assert [(s.label, s.atom_type, s.radius_min_m) for s in deck.species] == [
        ("pts1", 1, 0.0002), ("pts2", 1, 0.00025), ("pts3", 2, 0.0003)]
    assert deck.timestep_checks[0].vmax_m_per_s == 0.5
    assert not no_problems(deck)  # the cohesion lines are measured by check (check.cohesion)


def test_read_data_deck():
    deck = read_deck(DECKS / "read_data.in")
    assert deck.atom_style == "granular" and deck.n_atom_types == 3
    (data,) = deck.data_files
    assert data.n_atoms == 6
    assert [(s.atom_type, s.radius_min_m, s.radius_max_m, s.density_kg_per_m3, s.count, s.source)
            for s in deck.species] == [(1, 0.001, 0.001, 2500.0, 3, "read_data"),
                                       (2, 0.0015, 0.002, 2500.0, 2, "read_data"),
                                       (3, 0.0005, 0.0005, 7800.0, 1, "read_data")]
    drum, floor = deck.walls
    # ycylinder R c1 c2: c1 is z and c2 is x for a y axis (primitive_wall_definitions.h, Dim<1>)
    assert drum.wall_style == "ycylinder" and drum.primitive_args == (0.045, 0.05, 0.0)
    assert drum.cylinder_centre[0] == 0.0 and drum.cylinder_centre[2] == 0.05
    assert floor.mesh.format == "binary" and floor.mesh.style == "mesh/surface/stress"
    assert any("not in Debian's LIGGGHTS 3.8.0" in m for m in issues_at(deck, 25))
    assert not no_problems(deck)
    report = check_deck(DECKS / "read_data.in", run_liggghts=False)
    # drum and floor: one material type, one law and settings, the same gravity into them: one distinct contact
    walls = [r for r in report.contacts if r.kind == "wall"]
    assert len(walls) == 1 * 4  # 1 distinct wall contact x (1 + 2 radii + 1) sizes
    assert all(r.source == "drum, walls (mesh floor)" for r in walls)


def test_broken_mesh_files_are_named_and_the_rest_is_read():
    deck = read_deck(DECKS / "broken_meshes.in")
    assert any("does_not_exist.stl: no such file" in m for m in issues_at(deck, 10))
    assert any("neither an ASCII STL" in m for m in issues_at(deck, 11))
    assert any("binary STL of 2 facets needs 184 bytes, the file has 154" in m for m in issues_at(deck, 12))
    assert any("'nowhere' is not a fix mesh/surface" in m for m in issues_at(deck, 14))
    assert [(w.mesh_id, w.mesh.error == "") for w in deck.walls] == [
        ("gone", False), ("text", False), ("cut", False), ("good", True)]
    assert deck.walls[0].normal is None and deck.walls[3].normal == (0.0, 0.0, 1.0)
    assert deck.timestep_s == 1e-6 and deck.species  # read on after the bad meshes


@pytest.mark.parametrize("style", sorted(PRIMITIVE_WALL_ARGS))
def test_every_primitive_and_its_arguments(tmp_path, style):
    args = "0.5" if PRIMITIVE_WALL_ARGS[style] == 1 else "0.05 0.1 0.2"
    path = tmp_path / "w.in"
    path.write_text("units si\ncreate_box 2 r\n"
                    f"fix w all wall/gran model hooke/stiffness tangential no_history primitive type 2 {style} "
                    f"{args} store_force yes absolute_damping on limitForce on\n")
    deck = read_deck(path)
    (wall,) = deck.walls
    assert wall.wall_style == style and wall.primitive_args == tuple(float(a) for a in args.split())
    assert wall.absolute_damping and wall.limit_force and wall.fix_id == "w"
    assert not [m for m in issues_at(deck, 3) if "not interpreted" in m]  # no argument read as a keyword


@pytest.mark.parametrize("line, message", [
    ("primitive type 2 zcylinder 0.05 0.1", r"zcylinder needs 3 argument\(s\), got 2"),
    ("primitive type 2 sphere 0.05", r"'sphere' is not a LIGGGHTS 3.8 primitive"),
    ("primitive type 2 zcylinder -0.05 0 0", r"radius -0.05 must be > 0"),
    ("primitive type 2 zplane nan", r"zplane offset = 'nan': not a finite number"),
    ("primitive type 2 zplane 1e200", r"absurd"),
    ("mesh n_meshes 2 meshes a", r"n_meshes 2 but 1 mesh ids"),
    ("mesh meshes a", r"'meshes' needs 'mesh' and 'n_meshes N'"),
    ("mesh", r"mesh wall without 'n_meshes N meshes"),
])
def test_bad_wall_arguments(tmp_path, line, message):
    path = tmp_path / "w.in"
    path.write_text(f"units si\nfix w all wall/gran model hooke/stiffness tangential no_history {line}\n")
    deck = read_deck(path)
    assert not deck.walls
    assert any(re.search(message, m) for m in issues_at(deck, 2)), issues_at(deck, 2)


@pytest.mark.parametrize("text, line, message", [
    ("timestep nan", 1, r"timestep = 'nan': not a finite number"),
    ("timestep inf", 1, r"not a finite number"),
    ("timestep 1e50", 1, r"outside the sane range \[1e-15, 1000\]"),
    ("fix m all property/global kn peratomtypepair 1 1e40", 1, r"outside the sane range"),
    ("fix g all gravity 1e9 vector 0 0 -1", 1, r"gravity magnitude = '1e9': outside the sane range"),
    ("fix p all particletemplate/sphere 1 atom_type 1 density constant 2500 radius constant 1e5", 1,
     r"radius = '1e5': outside the sane range"),
    ("fix p all particletemplate/sphere 1 atom_type 1 density constant 2500 radius lognormal number 800 1", 1,
     r"radius range .* outside the sane range"),
    ("create_atoms 1 single 0 0 0\nset type 1 diameter 1e-300 density 2500", 2, r"diameter = '1e-300'"),
    ("variable v equal 1e308*10\ntimestep ${v}", 1, r"not a finite number"),
])
def test_non_finite_and_absurd_values_are_named(tmp_path, text, line, message):
    path = tmp_path / "v.in"
    path.write_text(text + "\n")
    deck = read_deck(path)
    assert any(re.search(message, m) for m in issues_at(deck, line)), deck.issues
    assert deck.timestep_s is None and not deck.species and not deck.properties


def test_nan_in_a_deck_value_gives_a_report_not_a_crash(tmp_path):
    # the reported crash: a NaN in one value reached numpy.linalg (LinAlgError)
    text = (DECKS / "hooke_stiffness_abs.in").read_text()
    for old, new in (("1.0e4", "nan"), ("2500.0", "inf"), ("1e-7", "1e300")):
        path = tmp_path / "nan.in"
        path.write_text(text.replace(old, new, 1))
        report = check_deck(path, run_liggghts=False)
        assert report.n_warnings() > 0


@pytest.mark.parametrize("old, new", [("kn peratomtypepair 2 2.0e4", "kn peratomtypepair 2 0"),
                                      ("kn peratomtypepair 2 2.0e4", "kn peratomtypepair 2 -2.0e4"),
                                      ("gamman_abs peratomtypepair 2 0.02", "gamman_abs peratomtypepair 2 -0.02")])
def test_zero_or_negative_spring_is_refused_at_the_reader(tmp_path, old, new):
    # found by the fuzz (seed 100242): kn = 0 in one pair reached numpy.linalg.eigvals as inf (LinAlgError)
    path = tmp_path / "p.in"
    path.write_text((DECKS / "polydisperse.in").read_text().replace(old, new, 1))
    deck = read_deck(path)
    line = 11 if old.startswith("kn") else 12
    assert any("outside the sane range" in m for m in issues_at(deck, line))
    report = check_deck(path, run_liggghts=False)
    assert all(any("not evaluated" in w for w in r.warnings) for r in report.contacts)


def test_wall_keywords_after_model_settings_are_named(tmp_path):
    # measured with Debian's LIGGGHTS 3.8.0: "Unknown argument or wrong keyword order: 'store_force'"
    path = tmp_path / "order.in"
    path.write_text("units si\nfix w all wall/gran model hooke/stiffness tangential no_history primitive type 2 "
                    "zplane 0 absolute_damping on store_force yes\n")
    deck = read_deck(path)
    assert any("'store_force' comes after the model setting 'absolute_damping'" in m for m in issues_at(deck, 2))
    assert deck.walls[0].absolute_damping  # still read as meant
    assert not any("comes after" in m for m in issues_at(read_deck(DECKS / "read_data.in"), 26))
