"""The deck reader on decks as people write them: LIGGGHTS 2.x styles, /omp variants, ``set atom``/``set group``,
``fix pour``, ``read_restart``, fork models and non-spherical particles (no LIGGGHTS: restarts go through a
stand-in reader here; tests/e2e/test_check_decks_as_written.py reads real ones).

Tolerances: values parsed from deck text are compared exactly (the same text gives the same double); a radius
is half a diameter, exact in binary floating point.
"""

import numpy as np
import pytest

from mastercurve.io import deckcompat as compat
from mastercurve.io.deckmodel import IssueKind
from mastercurve.io.deckread import read_deck
from mastercurve.io.restart import RestartError, RestartParticles, restart_deck

from conftest import DECKS

HEAD = """units si
atom_style granular
region domain block -0.01 0.01 -0.01 0.01 -0.01 0.02 units box
create_box 2 domain
fix m1 all property/global youngsModulus peratomtype 5.0e6 7.0e10
fix m2 all property/global poissonsRatio peratomtype 0.25 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.6 0.7 0.7 0.8
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global characteristicVelocity scalar 1.0
timestep 1e-7
"""
N_HEAD = HEAD.count("\n")


def deck_of(tmp_path, body, name="deck.in"):
    path = tmp_path / name
    path.write_text(HEAD + body)
    return path


def lines_at(deck, line):
    return [(i.kind, i.message) for i in deck.issues if i.line == line]


def not_info(deck):
    """The warnings and unsupported lines of the deck's own lines (not the deck-wide ones, line 0)."""
    return [(i.line, i.kind, i.message) for i in deck.issues if i.kind != IssueKind.INFO and i.line]


# ---- LIGGGHTS 2.x styles ------------------------------------------------------------------------------
def test_legacy_2x_deck():
    deck = read_deck(DECKS / "legacy_2x.in")
    assert (deck.pair.model, deck.pair.tangential, deck.pair.settings) == ("hertz", "history",
                                                                           {"tangential_damping": True})
    plane, mesh = deck.walls
    assert (plane.model, plane.tangential, plane.wall_style, plane.wall_type, plane.primitive_args) == (
        "hertz", "history", "zplane", 2, (0.0,))
    assert plane.settings == {"tangential_damping": True}
    assert (mesh.model, mesh.wall_style, mesh.mesh_id, mesh.wall_type) == ("hertz", "mesh", "floor", 3)
    assert deck.meshes["floor"].style == "mesh/surface" and deck.meshes["floor"].n_triangles == 2
    assert lines_at(deck, 26) == [(IssueKind.INFO, "pair_style gran/hertz/history (LIGGGHTS 2.x) read as 3.x 'model "
                                                   "hertz tangential history'")]
    assert lines_at(deck, 32) == [(IssueKind.INFO, "fix plane wall/gran/hertz/history (LIGGGHTS 2.x) read as 3.x "
                                                   "'model hertz tangential history'")]
    assert lines_at(deck, 33) == [(IssueKind.INFO, "fix floor mesh/gran (LIGGGHTS 1.x/2.0) read as mesh/surface")]
    assert not not_info(deck)


@pytest.mark.parametrize("style", sorted(compat.LEGACY_PAIR_STYLES))
def test_every_legacy_pair_style_maps_to_its_3x_model(tmp_path, style):
    model, tangential = compat.LEGACY_PAIR_STYLES[style]
    deck = read_deck(deck_of(tmp_path, f"pair_style {style}\n"))
    expected = [(IssueKind.INFO, f"pair_style {style} (LIGGGHTS 2.x) read as 3.x 'model {model} tangential "
                                 f"{tangential}'")]
    if model == "hooke/hysteresis":  # a 3.8.0 model that check does not interpret: the usual line follows
        assert deck.pair is None and lines_at(deck, N_HEAD + 1)[0] == expected[0]
    else:
        assert (deck.pair.model, deck.pair.tangential) == (model, tangential)
        assert lines_at(deck, N_HEAD + 1) == expected


@pytest.mark.parametrize("style", sorted(compat.LEGACY_WALL_STYLES))
def test_every_legacy_wall_style_maps_to_its_3x_model(tmp_path, style):
    model, tangential = compat.LEGACY_WALL_STYLES[style]
    deck = read_deck(deck_of(tmp_path, f"fix w all {style} primitive type 2 zplane 0.0\n"))
    (wall,) = deck.walls
    assert (wall.model, wall.tangential, wall.wall_style, wall.wall_type) == (model, tangential, "zplane", 2)
    assert [m for _, m in lines_at(deck, N_HEAD + 1)] == [f"fix w {style} (LIGGGHTS 2.x) read as 3.x 'model {model} "
                                                          f"tangential {tangential}'"]


def test_legacy_keywords():
    # 2.x keywords go to 3.x slots and settings, in the order 3.x wants (wall keywords before on/off settings)
    words, notes = compat.legacy_arguments("fix w wall/gran/hooke/history", "hooke", "history",
                                           ["tangential_damping", "off", "primitive", "type", "2", "zplane", "0",
                                            "cohesion", "sjkr"], wall=True)
    assert words == ["model", "hooke", "tangential", "history", "cohesion", "sjkr", "primitive", "type", "2",
                     "zplane", "0", "tangential_damping", "off"]
    assert notes == []
    _, notes = compat.legacy_arguments("p", "hooke", "history", ["viscous", "stokes", "sanity_checks", "on"])
    assert notes == [("unsupported", "viscous stokes (2.x): 'viscous stokes' makes the restitution depend on a Stokes "
                                     "number; not interpreted"),
                     ("info", "sanity_checks on (2.x) is not used by the contact analysis")]


def test_legacy_cohesion_uses_the_slot(tmp_path):
    """check measures the cohesion slot (check.cohesion): the reader keeps the model and names nothing unsupported."""
    deck = read_deck(deck_of(tmp_path, "pair_style gran/hertz/history cohesion sjkr\n"))
    assert (deck.pair.model, deck.pair.cohesion) == ("hertz", "sjkr")
    assert not [m for kind, m in lines_at(deck, N_HEAD + 1) if kind == IssueKind.UNSUPPORTED]


def test_legacy_refusals(tmp_path):
    deck = read_deck(deck_of(tmp_path, "pair_style gran/hooke/history viscous stokes\n"
                                       "pair_style gran/hertz/history 200000.0 NULL 50.0 NULL 0.5 1\n"))
    assert deck.pair is None
    assert (IssueKind.UNSUPPORTED, "pair_style gran/hooke/history: viscous stokes (2.x): 'viscous stokes' makes the "
                                   "restitution depend on a Stokes number; not interpreted") in lines_at(deck,
                                                                                                          N_HEAD + 1)
    (line,) = lines_at(deck, N_HEAD + 2)
    assert line[0] == IssueKind.UNSUPPORTED and "LAMMPS' positional form 'Kn Kt gamma_n gamma_t xmu" in line[1]


# ---- OpenMP variants ----------------------------------------------------------------------------------
def test_omp_deck():
    deck = read_deck(DECKS / "omp.in")
    assert (deck.pair.model, deck.pair.tangential) == ("hooke", "history")
    (wall,) = deck.walls
    assert (wall.model, wall.wall_style, wall.wall_type) == ("hooke", "zplane", 2)
    assert deck.gravity_m_per_s2 == 9.81 and deck.gravity_vector == (0.0, 0.0, -1.0)
    infos = [(i.line, i.message) for i in deck.issues if i.kind == IssueKind.INFO]
    assert [line for line, _ in infos] == [24, 30, 31, 32]
    assert infos[0][1] == ("pair_style gran/omp read as pair_style gran: the OpenMP variant (LIGGGHTS 2.x USER-OMP, "
                           "not in LIGGGHTS-PUBLIC 3.8.0) computes the same contact")
    assert not not_info(deck)


def test_omp_of_a_2x_style_and_of_an_unknown_style(tmp_path):
    deck = read_deck(deck_of(tmp_path, "pair_style gran/hertz/history/omp\nfix x all nosuch/omp 1\n"))
    assert deck.pair.model == "hertz"
    assert len(lines_at(deck, N_HEAD + 1)) == 2  # the /omp line and the 2.x line
    assert lines_at(deck, N_HEAD + 2) == [(IssueKind.UNSUPPORTED, "fix x nosuch/omp: fix style not interpreted")]


# ---- set atom / set group -----------------------------------------------------------------------------
def test_set_atom_pair_deck():
    deck = read_deck(DECKS / "set_atom_pair.in")
    a1, a2 = deck.species
    assert (a1.label, a1.atom_type, a1.radius_min_m, a1.density_kg_per_m3, a1.count) == ("atom 1", 1, 0.002, 2500.0, 1)
    assert (a2.label, a2.radius_min_m, a2.radius_max_m, a2.source) == ("atom 2", 0.001, 0.001, "set atom")
    assert (a1.speed_max_m_per_s, a2.speed_max_m_per_s) == (0.5, 0.5)
    assert not not_info(deck)
    assert [i.line for i in deck.issues] == [31, 32]  # the two velocity lines


def test_set_atom_rules(tmp_path):
    body = ("create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 0 0 0.004 units box\n"
            "create_atoms 2 single 0 0 0.008 units box\n"
            "set type 1 diameter 0.002 density 2000\n"  # all of type 1
            "set atom 2 diameter 0.003\n"  # atom 2 its own diameter, the type's density
            "group top type 2\n"
            "set group top diameter 0.001 density 7800\n"
            "set atom 9 diameter 0.001\n"  # no such atom
            "group reg region domain\nset group reg density 1\n")  # a region group: not known here
    deck = read_deck(deck_of(tmp_path, body))
    by_label = {s.label: s for s in deck.species}
    assert set(by_label) == {"create_atoms", "atom 2", "atom 3"}
    assert (by_label["create_atoms"].atom_type, by_label["create_atoms"].radius_min_m) == (1, 0.001)
    assert (by_label["atom 2"].radius_min_m, by_label["atom 2"].density_kg_per_m3) == (0.0015, 2000.0)
    assert (by_label["atom 3"].atom_type, by_label["atom 3"].density_kg_per_m3) == (2, 7800.0)
    assert lines_at(deck, N_HEAD + 8)[0][0] == IssueKind.WARNING and "no such atom" in lines_at(deck, N_HEAD + 8)[0][1]
    assert "group reg are not known here" in lines_at(deck, N_HEAD + 10)[0][1]


def test_set_type_after_set_atom_overrides_it(tmp_path):
    body = ("create_atoms 1 single 0 0 0 units box\nset atom 1 diameter 0.003 density 2500\n"
            "set type 1 diameter 0.002 density 2000\n")
    (sp,) = read_deck(deck_of(tmp_path, body)).species
    assert (sp.label, sp.radius_min_m, sp.density_kg_per_m3) == ("create_atoms", 0.001, 2000.0)


def test_set_atom_after_region_atoms_is_named(tmp_path):
    body = "create_atoms 1 region domain\nset atom 1 diameter 0.003 density 2500\n"
    deck = read_deck(deck_of(tmp_path, body))
    (line,) = lines_at(deck, N_HEAD + 2)
    assert line[0] == IssueKind.UNSUPPORTED and "atom ids are not known here" in line[1]


# ---- fix pour -----------------------------------------------------------------------------------------
def test_pour_deck():
    deck = read_deck(DECKS / "pour.in")
    (sp,) = deck.species
    assert (sp.label, sp.atom_type, sp.radius_min_m, sp.radius_max_m, sp.density_kg_per_m3, sp.source) == (
        "fill", 1, 0.001, 0.0015, 2500.0, "pour/legacy")
    assert lines_at(deck, 26) == [(IssueKind.INFO, "fix fill pour/legacy: not in LIGGGHTS-PUBLIC 3.8.0 (LIGGGHTS "
                                                   "1.x/2.x to 3.1, and LAMMPS); read as a particle source (its "
                                                   "'diam' and 'dens')")]
    assert not not_info(deck)


@pytest.mark.parametrize("keywords, radii, densities", [
    ("diam one 0.002 dens 2000 2000", (0.001, 0.001), [2000.0]),
    ("diam range 0.002 0.004 dens 2000 3000", (0.001, 0.002), [2000.0, 3000.0]),
    ("diam poly 2 0.002 0.3 0.006 0.7 dens 1000 1000", (0.001, 0.003), [1000.0]),
])
def test_pour_diameter_forms(tmp_path, keywords, radii, densities):
    deck = read_deck(deck_of(tmp_path, f"fix p all pour 10 1 4767657 region domain {keywords} vel 0 0 0 0 -1\n"))
    assert [(s.radius_min_m, s.radius_max_m) for s in deck.species] == [radii] * len(densities)
    assert [s.density_kg_per_m3 for s in deck.species] == densities
    assert not not_info(deck)


def test_pour_defaults_are_named(tmp_path):
    deck = read_deck(deck_of(tmp_path, "fix p all pour 10 1 4767657\n"))
    (sp,) = deck.species
    assert (sp.radius_min_m, sp.density_kg_per_m3) == (0.5, 1.0)  # LIGGGHTS' defaults, fix_pour.cpp lines 73-74
    assert [k for k, _ in lines_at(deck, N_HEAD + 1)] == [IssueKind.INFO, IssueKind.WARNING, IssueKind.WARNING]


# ---- fork models, non-spherical and bonded particles ----------------------------------------------------
def test_fork_model_deck():
    deck = read_deck(DECKS / "fork_model.in")
    assert deck.pair is None
    (wall,) = deck.walls
    assert wall.model == "hertz"
    assert lines_at(deck, 24) == [
        (IssueKind.UNSUPPORTED, "pair_style gran: model jkr is not in LIGGGHTS-PUBLIC 3.8.0 (it comes from "
                                "LIGGGHTS-PFM); not analysed"),
        (IssueKind.UNSUPPORTED, "pair_style gran: tangential jkr_tan is not in LIGGGHTS-PUBLIC 3.8.0 (it comes from "
                                "PICI-LIGGGHTS and LIGGGHTS_Flexible_Fibers); not analysed")]
    assert [s.label for s in deck.species] == ["pts"]


@pytest.mark.parametrize("keyword, model", sorted(compat.FORK_MODELS))
def test_every_fork_model_is_named_in_one_line(tmp_path, keyword, model):
    words = {"model": f"model {model} tangential history", "tangential": f"model hertz tangential {model}"}.get(
        keyword, f"model hertz tangential history {keyword} {model}")
    deck = read_deck(deck_of(tmp_path, f"pair_style gran {words}\n"))
    assert deck.pair is None
    assert lines_at(deck, N_HEAD + 1) == [(IssueKind.UNSUPPORTED, f"pair_style gran: {keyword} {model} is not in "
                                                                  f"LIGGGHTS-PUBLIC 3.8.0 (it comes from "
                                                                  f"{compat.FORK_MODELS[(keyword, model)]}); not "
                                                                  "analysed")]


def test_multisphere_deck():
    deck = read_deck(DECKS / "multisphere.in")
    assert [s.label for s in deck.species] == ["ball"]
    outside = "multisphere (clumped-sphere) particles are outside what check analyses (spheres); not analysed, the " \
              "rest of the deck is"
    assert lines_at(deck, 27) == [(IssueKind.UNSUPPORTED, f"fix clump particletemplate/multisphere: {outside}")]
    assert lines_at(deck, 38) == [(IssueKind.UNSUPPORTED, f"fix ms multisphere: {outside}")]
    assert [i.line for i in deck.issues] == [27, 38]  # the distribution naming 'clump' gives no second line
    assert deck.pair.model == "hertz" and deck.walls[0].model == "hertz"


@pytest.mark.parametrize("line, kind", [
    ("bond_style harmonic", "bonded particles"),
    ("atom_style superquadric", "superquadric particles"),
    ("fix t all particletemplate/superquadric 1 atom_type 1", "superquadric particles"),
    ("fix b all bond/create/gran 1 1 1 0.001 1 6", "bonded particles"),
    ("pair_style gran model hertz tangential history surface superquadric", "superquadric particles"),
])
def test_non_spherical_and_bonded_are_named_with_their_line(tmp_path, line, kind):
    deck = read_deck(deck_of(tmp_path, line + "\n"))
    (found,) = [m for k, m in lines_at(deck, N_HEAD + 1) if k == IssueKind.UNSUPPORTED]
    assert f"{kind} are outside what check analyses (spheres)" in found


# ---- read_restart -------------------------------------------------------------------------------------
def restart_stub(particles=None, error=None):
    calls = []

    def reader(path):
        calls.append(path)
        if error:
            raise RestartError(error)
        return particles
    return reader, calls


def test_read_restart_with_a_reader():
    atoms = RestartParticles(types=np.array([1, 1]), radii_m=np.array([0.0015, 0.001]),
                             densities_kg_per_m3=np.array([2500.0, 2500.0]), velocities_m_per_s=np.zeros((2, 3)))
    reader, calls = restart_stub(atoms)
    deck = read_deck(DECKS / "cfdem" / "in.liggghts_run", restart_reader=reader)
    assert calls == []  # the restart file does not exist in the fixtures: the reader is not asked
    (line,) = lines_at(deck, 12)
    assert line[0] == IssueKind.WARNING and "file not found" in line[1]


def test_read_restart_species_and_refusals(tmp_path):
    (tmp_path / "r.restart").write_bytes(b"\0")
    atoms = RestartParticles(types=np.array([1, 2, 1]), radii_m=np.array([0.0015, 0.002, 0.001]),
                             densities_kg_per_m3=np.array([2500.0, 7800.0, 2500.0]),
                             velocities_m_per_s=np.zeros((3, 3)), note="LIGGGHTS warns: x")
    reader, calls = restart_stub(atoms)
    deck = read_deck(deck_of(tmp_path, "read_restart r.restart\n"), restart_reader=reader)
    assert calls == [tmp_path / "r.restart"]
    s1, s2 = deck.species
    assert (s1.atom_type, s1.radius_min_m, s1.radius_max_m, s1.count, s1.source) == (1, 0.001, 0.0015, 2,
                                                                                     "read_restart")
    assert (s2.atom_type, s2.density_kg_per_m3) == (2, 7800.0)
    assert lines_at(deck, N_HEAD + 1) == [(IssueKind.INFO, "read_restart r.restart: 3 particles read by LIGGGHTS; "
                                                           "LIGGGHTS warns: x")]
    reader, _ = restart_stub(error="another version")
    deck = read_deck(deck_of(tmp_path, "read_restart r.restart\n"), restart_reader=reader)
    assert lines_at(deck, N_HEAD + 1) == [(IssueKind.WARNING, "read_restart r.restart: another version; its particles "
                                                              "are not analysed")]
    deck = read_deck(deck_of(tmp_path, "read_restart r.restart\n"))  # no reader: said so
    assert [k for k, _ in lines_at(deck, N_HEAD + 1)] == [IssueKind.UNSUPPORTED]


def test_restart_deck_dumps_full_precision(tmp_path):
    text = restart_deck(tmp_path / "r.restart")
    assert text.splitlines()[0] == f"read_restart {(tmp_path / 'r.restart').resolve()}"
    assert "id type radius density vx vy vz" in text and text.count("%.17g") == 5
