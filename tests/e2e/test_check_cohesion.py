"""``mastercurve check`` on cohesive decks with the real LIGGGHTS: the cohesion table of every contact with a
cohesion model (check.cohesion): e with cohesion from LIGGGHTS, its replica (bit for bit) and the DP5 reference,
the sticking speed, the resting overlap, the rupture distance and the warnings."""

from __future__ import annotations

import json
import math
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from mastercurve.check.deck import check_deck
from mastercurve.cli.main import main
from mastercurve.physics import cohesion as C

pytestmark = pytest.mark.skipif(shutil.which("liggghts") is None, reason="LIGGGHTS is not installed (make install)")

DECKS = Path(__file__).parents[1] / "fixtures" / "decks"
TUTORIAL = Path("/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public/cohesion/in.cohesion")


def _tutorial():
    if not TUTORIAL.is_file():
        if os.environ.get("CI") == "true":
            pytest.fail(f"{TUTORIAL} is missing in CI: `make liggghts` installs Debian's liggghts-doc")
        pytest.skip(f"{TUTORIAL} is absent (Debian's liggghts-doc; `make liggghts` installs it)")
    return TUTORIAL


def _table(report, kind):
    (table,) = [c.cohesion for c in report.contacts if c.cohesion is not None and c.kind == kind]
    return table


def test_debian_tutorial_in_cohesion_sticks_at_its_insertion_speed(tmp_path, capsys):
    """At the deck's own impact speed (the insertion velocity, 0.2 m/s) the tutorial's particles stick."""
    deck = _tutorial()
    report = check_deck(deck, workdir=tmp_path)
    assert report.impact_speed_m_per_s == 0.2
    t = _table(report, "pair")
    assert (t.liggghts_status, t.e_liggghts, t.e_replica, t.e_reference, t.trapped_reference) == (
        "stuck", 0.0, 0.0, 0.0, True)
    assert t.replica_identical is True  # tolerance 0
    assert any("particles stick at this impact speed: 0.2 m/s" in w for w in t.warnings)
    assert main(["check", str(deck)]) == 0
    text = capsys.readouterr().out
    assert "cohesion: pts1 (type 1) / pts1 (type 1): model hertz cohesion sjkr" in text
    assert "replica bit-identical" in text and "sticking speed [m/s]" in text
    assert "changes the normal force" not in text


def test_debian_tutorial_in_cohesion(tmp_path, capsys):
    """The tutorial's only cohesive contact is the pair (its walls have none): hertz + sjkr 3e5 J/m^3 at 2 m/s
    (its characteristicVelocity)."""
    deck = _tutorial()
    report = check_deck(deck, impact_speed_m_per_s=2.0, workdir=tmp_path)
    assert [c.cohesion is not None for c in report.contacts] == [False, False, True]  # the walls have no cohesion
    t = _table(report, "pair")
    assert (t.model, t.cohesion, t.status, t.liggghts_status) == ("hertz", "sjkr", "ok", "ok")
    assert t.replica_identical is True and t.e_replica == t.e_liggghts  # bit for bit: tolerance 0
    # LIGGGHTS' first-order scheme at 33 steps per contact: |e - e_ref| ~ C/N = 0.24/33 = 7e-3 (evaluate's C/N)
    assert abs(t.e_liggghts - t.e_reference) < 0.24 / 33
    # cohesion takes energy: e with cohesion below e without (the contact row's 0.899, no cohesion)
    pair = report.contacts[2]
    assert t.e_reference < pair.e_exact - 0.05
    # the reference's sticking speed below 2 m/s (the particles leave); LIGGGHTS' at dt 1e-5 s within the same
    # first-order error (7e-3 relative) of it
    assert 0.0 < t.sticking_speed_reference_m_per_s < 2.0
    assert abs(t.sticking_speed_dt_m_per_s / t.sticking_speed_reference_m_per_s - 1.0) < 0.24 / 33
    # at the resting overlap Hertz's 4/3 Y* sqrt(R*) d^1.5 equals sjkr's k A(d) (A: the pair's lens cut,
    # cohesion_model_sjkr.h:98): Y* = Y / (2 (1 - nu^2)); the bisection stops at 1e-15 relative (1e-9 here)
    d, r = t.resting_overlap_m, 0.0015
    y_eff = 5e6 / (2.0 * (1.0 - 0.45 ** 2))
    hertz = 4.0 / 3.0 * y_eff * math.sqrt(pair.radius_eff_m) * d ** 1.5
    sjkr = 3e5 * float(C.sjkr_area_pair_m2(np.array([2 * r - d]), np.array([r]), np.array([r]))[0])
    assert abs(hertz / sjkr - 1.0) < 1e-9
    assert not [i for i in report.issues if "cohesion" in i.message and i.kind == "unsupported"]
    assert main(["check", "--json", "--impact-velocity", "2", str(deck)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["contacts"][2]["cohesion"]["e_liggghts"] == t.e_liggghts  # same deck, same dt: the same bits
    assert out["contacts"][0]["cohesion"] is None


def test_sjkr2_wall_and_pair(tmp_path):
    """hertz + sjkr2: the wall leaves at 0.05 m/s with gravity, the pair (no gravity) sticks."""
    report = check_deck(DECKS / "cohesion_sjkr2_hertz.in", workdir=tmp_path)
    wall, pair = _table(report, "wall"), _table(report, "pair")
    for t in (wall, pair):
        assert t.replica_identical is True  # tolerance 0: the replica is LIGGGHTS' arithmetic
    # 85 steps per contact: C/N = 0.24/85 = 2.8e-3 of first-order error against the reference
    assert wall.liggghts_status == "ok" and abs(wall.e_liggghts - wall.e_reference) < 0.24 / 85
    assert wall.sticking_speed_reference_m_per_s < 0.05 < pair.sticking_speed_reference_m_per_s
    assert (pair.liggghts_status, pair.e_liggghts, pair.e_reference, pair.trapped_reference) == ("stuck", 0.0, 0.0,
                                                                                               True)
    assert any("particles stick at this impact speed" in w for w in pair.warnings)
    # the pair's rest without gravity is the closed form of hertz + sjkr2 (bisection to 1e-15 relative; 1e-12)
    assert abs(pair.resting_overlap_m / pair.resting_overlap_closed_form_m - 1.0) < 1e-12
    # LIGGGHTS' sticking speed at the deck's dt within 3 % of the reference (98 steps per contact, near
    # sticking the contact is longer and the bracket resolves 1e-4)
    for t in (wall, pair):
        assert abs(t.sticking_speed_dt_m_per_s / t.sticking_speed_reference_m_per_s - 1.0) < 0.03


def test_capillary_rows_and_their_warnings(tmp_path):
    """easo on the floor and between particles, washino on a side wall, a 10 um neighbour skin."""
    report = check_deck(DECKS / "cohesion_easo_hooke.in", workdir=tmp_path)
    tables = [c.cohesion for c in report.contacts if c.cohesion is not None]
    assert len(tables) == 3
    floor, side, pair = tables
    for t in tables:
        assert t.liggghts_status == "ok" and t.replica_identical is True  # tolerance 0
    assert any("documented as pair only" in w for w in floor.warnings)
    assert any("neighbor skin 1e-05 m" in w for w in floor.warnings)
    assert any("cohesion has no effect here" in w for w in side.warnings)
    # washino on a primitive wall: no force at all, so e is the normal law's (hooke's exact e = 0.5 to 1e-7, DP5)
    assert abs(side.e_reference - 0.5) < 1e-6 and side.sticking_speed_reference_m_per_s == 0.0
    # the pair's bridge breaks at min((1 + theta/2) V_b^(1/3), (maxSep - 1)(R_i + R_j)) = 9.156e-5 m here
    # (bisection on the kernel's own rule down to adjacent doubles: 1e-12 relative)
    assert abs(pair.rupture_distance_m - 9.156e-5) < 1e-8
    # hooke at 114 steps per contact: C/N = 0.6/114 = 5e-3 between LIGGGHTS and the reference
    assert abs(pair.e_liggghts - pair.e_reference) < 0.6 / 114


NEVER_STICKS = """# A pair with hooke and a weak sjkr: the net spring stays repulsive, no impact speed traps the pair.
units si
atom_style granular
atom_modify map array
boundary f f f
newton off
region box block -0.004 0.004 -0.004 0.004 0.0 0.008 units box
create_box 1 box
neighbor 0.0001 bin
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.0
fix m5 all property/global characteristicVelocity scalar 0.1
fix m6 all property/global cohesionEnergyDensity peratomtypepair 1 1000
pair_style gran model hooke tangential history cohesion sjkr
pair_coeff * *
create_atoms 1 single 0.0 0.0 0.002
create_atoms 1 single 0.0 0.0 0.004
set group all diameter 0.001 density 2500
timestep 1e-7
fix integr all nve/sphere
run 1
"""


def test_a_pair_that_never_sticks_has_sticking_speed_zero(tmp_path):
    """No contact of the deck traps: the search's later rounds have no bracket to narrow (a traceback before)."""
    deck = tmp_path / "never_sticks.in"
    deck.write_text(NEVER_STICKS)
    t = _table(check_deck(deck, workdir=tmp_path), "pair")
    assert t.sticking_speed_reference_m_per_s == 0.0  # nothing traps down to 1e-4 times the impact speed
    assert t.liggghts_status == "ok" and t.replica_identical is True  # tolerance 0
    assert 0.0 < t.e_reference < 0.5  # sjkr takes energy from hooke's e = 0.5, never all of it


def test_hooke_softened_past_zero_is_named_not_run(tmp_path):
    report = check_deck(DECKS / "cohesion_hooke_sjkr2_soft.in", workdir=tmp_path)
    t = _table(report, "wall")
    assert t.status == "not measured"
    assert "softened past zero stiffness" in t.warnings[0]


def test_a_crash_on_one_contact_keeps_the_others(tmp_path, monkeypatch):
    """LIGGGHTS fails on the wall contact's cohesion deck (an unknown command appended by the wrapper): that row
    says so, the pair's row is measured as without the fault (the same bits)."""
    clean = check_deck(DECKS / "cohesion_sjkr2_hertz.in", workdir=tmp_path / "clean")
    monkeypatch.setenv("FAULT_CONTACT", "0")
    faulty = check_deck(DECKS / "cohesion_sjkr2_hertz.in", workdir=tmp_path / "fault",
                        binary=str(Path(__file__).parent / "liggghts_cohesion_fault.sh"))
    wall, pair = _table(faulty, "wall"), _table(faulty, "pair")
    assert wall.liggghts_status == "crashed" and "this_is_not_a_command" in wall.liggghts_reason
    assert math.isnan(wall.e_liggghts) and wall.e_reference == _table(clean, "wall").e_reference
    assert pair.liggghts_status == "stuck" and pair.replica_identical is True
    assert (pair.e_liggghts, pair.sticking_speed_dt_m_per_s) == (_table(clean, "pair").e_liggghts,
                                                                _table(clean, "pair").sticking_speed_dt_m_per_s)
    # the contact rows are measured as without the fault (bit for bit: tolerance 0)
    assert [c.e_liggghts for c in faulty.contacts] == [c.e_liggghts for c in clean.contacts]
