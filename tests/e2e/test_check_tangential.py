"""End to end: the tangential table of ``mastercurve check`` (mastercurve.check.tangential) on real LIGGGHTS."""

import math

import numpy as np
import pytest

from mastercurve.check.deck import analyse_contacts
from mastercurve.check.tangential import tangential_check
from mastercurve.cli.main import format_tangential
from mastercurve.io.deckread import read_deck

from conftest import DECKS

pytestmark = [pytest.mark.liggghts, pytest.mark.usefixtures("liggghts")]


def _tables(name, speed, tmp_path):
    deck = read_deck(DECKS / name)
    return tangential_check(deck, analyse_contacts(deck, speed), workdir=tmp_path)


def test_hertz_wall_table(tmp_path):
    (t,) = _tables("hertz_walls.in", 1.0, tmp_path)
    assert t.status == "ok" and t.replica_identical  # LIGGGHTS = replica, tolerance 0
    assert t.friction == 0.5 and t.settings == {}  # LIGGGHTS' defaults: tangential_damping on, limitForce off
    # rigid threshold arctan(3.5 mu (1 + e)) with the requested e = 0.7 (exact formula, 1e-12)
    assert math.isclose(t.threshold_rigid_deg, math.degrees(math.atan(3.5 * 0.5 * 1.7)), abs_tol=1e-12)
    assert t.threshold_liggghts_deg < t.threshold_rigid_deg  # eq 7 lies below the rigid threshold (69.7 < 71.4)
    sliding = [r for r in t.rows if r.sliding_theory]
    assert [r.incidence_deg for r in sliding] == [75.0, 85.0]
    # the defaults move e_t from the limit by behaviours (a), (b) and the start-up stick phase: measured 1.1e-2
    # at 75 deg (1.6 deg above eq 7: close to the threshold), 3.4e-3 at 85 deg
    d = np.array([abs(r.e_t - r.e_t_theory) for r in sliding])
    assert (d < 2e-2).all() and d.max() > 1e-4
    assert any("tangential_damping on" in w for w in t.warnings)  # and the check says so
    assert all(abs(r.e_n - 0.7) < 1e-3 for r in t.rows)  # Hertz without gravity gives the requested e (7e-5 off)
    assert "sliding throughout above 71.42 deg (rigid)" in format_tangential([t])


def test_other_normal_models_are_named_with_their_line(tmp_path):
    tables = _tables("hertz_limitforce.in", 2.0, tmp_path)
    measured = [t for t in tables if t.status == "ok"]
    refused = [t for t in tables if t.status == "not interpreted"]
    assert len(measured) == 2 and all(t.replica_identical for t in measured)
    assert len(refused) == 2 and all("hertz/stiffness" in w and "line 36" in w for t in refused for w in t.warnings)
