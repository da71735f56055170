"""``mastercurve check`` with the real LIGGGHTS on the test decks written the way decks are written: LIGGGHTS 2.x
styles, /omp variants, ``set atom`` sizes, ``fix pour``, a fork model, multisphere particles, and a CFDEM-style
init/run pair whose restart the Debian LIGGGHTS writes here (no binary restart is stored in the repository).

Asserted per deck: the contacts found (their number follows from the deck: particle sizes x walls + the pairs of
sizes), each measured by LIGGGHTS (status ok) within its law's error law C / N of the reference (plus the
converged Hertz reference's own error, DEFAULT_E_ERROR), and the one line naming each new construct.
"""

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from mastercurve.io.runner import run_liggghts
from mastercurve.models import LAWS
from mastercurve.physics.hertz_reference import DEFAULT_E_ERROR

from conftest import DECKS

pytestmark = pytest.mark.liggghts

EXE = Path(sys.executable).with_name("mastercurve")
# deck -> (contacts found, a line the report must hold)
DECKS_AS_WRITTEN = {
    "legacy_1x.in": (9, "pair_style gran/hertz/history (LIGGGHTS 1.x positional form, dampflag 1 = tangential "
                        "damping on; cohesionflag 0) read as 3.x 'gran model hertz tangential history "
                        "tangential_damping on'"),
    "legacy_2x.in": (3, "pair_style gran/hertz/history (LIGGGHTS 2.x) read as 3.x 'model hertz tangential history'"),
    "omp.in": (2, "pair_style gran/omp read as pair_style gran"),
    "set_atom_pair.in": (3, "set atom 2 vz: the particle velocity is read"),
    "pour.in": (5, "fix fill pour/legacy: not in LIGGGHTS-PUBLIC 3.8.0"),
    "fork_model.in": (1, "model jkr is not in LIGGGHTS-PUBLIC 3.8.0 (it comes from LIGGGHTS-PFM)"),
    "multisphere.in": (2, "fix clump particletemplate/multisphere: multisphere (clumped-sphere) particles are outside "
                          "what check analyses"),
}


def check_json(deck, cwd):
    proc = subprocess.run([str(EXE), "check", str(deck), "--json"], cwd=cwd, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode in (0, 1), proc.stderr[-2000:]  # 1: warnings (dt, e asked), still a report
    return json.loads(proc.stdout)


def assert_measured(report, n_contacts):
    contacts = report["contacts"]
    assert len(contacts) == n_contacts, [c["contact"] for c in contacts]
    for c in contacts:
        assert c["liggghts_status"] == "ok", (c["contact"], c.get("liggghts_status"))
        law = LAWS[c["model"]]
        reference_error = 0.0 if law.closed_form else DEFAULT_E_ERROR  # the Hertz reference's own error
        assert abs(c["e_liggghts"] - c["e_exact"]) <= law.expected_error(c["steps_per_contact"]) + reference_error, \
            c["contact"]


def messages(report):
    return [i["message"] for i in report["issues"]]


@pytest.mark.parametrize("name", sorted(DECKS_AS_WRITTEN))
def test_check_measures_the_decks_as_written(liggghts, tmp_path, name):
    n_contacts, line = DECKS_AS_WRITTEN[name]
    report = check_json(DECKS / name, tmp_path)
    assert_measured(report, n_contacts)
    assert any(line in m for m in messages(report)), messages(report)


# deck -> (the impact speed its particle velocities give, the start of the header's source); closed forms of
# free flight from the deck's numbers, compared with rel = 1e-12 (a few float operations of order-1 values)
DECK_SPEEDS = {
    # atom 2: thrown down at 2 m/s from a gap of 10 mm - 1 mm = 9 mm above the floor at z = 0 under 9.81 m/s^2
    "legacy_1x.in": (math.sqrt(2.0 ** 2 + 2 * 9.81 * 0.009), "atom 2 onto the zplane of fix zwalls (set atom, line "),
    # atom 1 at +0.5 m/s, atom 2 at -0.5 m/s along their line of centres, no gravity
    "set_atom_pair.in": (1.0, "atom 1 and atom 2 heading for each other (set group, line "),
    # 'velocity all set 0 0 -v' on a sphere started touching the floor: |v| (tests/e2e/test_cli.py runs these decks
    # themselves at that speed and finds check's e to round-off)
    "hooke.in": (1.0, "atom 1 onto the zplane of fix wall (velocity, line 29)"),
    "hooke_stiffness_mass.in": (2.0, "atom 1 onto the zplane of fix wall (velocity, line 32)"),
    "hooke_stiffness_abs.in": (1.0, "atom 1 onto the zplane of fix wall (velocity, line 38)"),
}


@pytest.mark.parametrize("name", sorted(DECK_SPEEDS))
def test_check_runs_at_the_speed_the_decks_velocities_give(liggghts, tmp_path, name):
    speed, source = DECK_SPEEDS[name]
    report = check_json(DECKS / name, tmp_path)
    assert report["impact_speed_m_per_s"] == pytest.approx(speed, rel=1e-12)
    assert report["impact_speed_source"].startswith(source), report["impact_speed_source"]
    assert all(c["impact_speed_m_per_s"] == report["impact_speed_m_per_s"] for c in report["contacts"])
    assert all(c["liggghts_status"] == "ok" for c in report["contacts"])


def test_cfdem_init_and_run_pair_with_its_restart(liggghts, tmp_path):
    work = tmp_path / "DEM"
    shutil.copytree(DECKS / "cfdem", work)
    (work / "post" / "restart").mkdir(parents=True)
    run_liggghts(work / "in.liggghts_init", work, work / "log.init", label="in.liggghts_init")
    restart = work / "post" / "restart" / "liggghts.restart"
    assert restart.stat().st_size > 0
    report = check_json(work / "in.liggghts_run", tmp_path)
    # the two particles of the restart (d 3 and 2 mm, one type): 2 sizes x 1 wall + 3 pairs
    assert_measured(report, 5)
    assert "read_restart liggghts.restart: 2 particles read by LIGGGHTS" in messages(report)
    radii = sorted({c["radius_m"][0] for c in report["contacts"]})
    assert radii == [0.001, 0.0015]  # as set by 'set atom' in the init deck, through the restart (exact: %.17g)

    # a restart LIGGGHTS cannot read (another version, or not a restart): one line, the rest is analysed
    restart.write_bytes(b"not a LIGGGHTS restart\n" * 40)
    report = check_json(work / "in.liggghts_run", tmp_path)
    (line,) = [m for m in messages(report) if m.startswith("read_restart")]
    assert "LIGGGHTS could not read it" in line and "another LIGGGHTS version" in line
    assert report["contacts"] == []  # no particles; the walls and the pair style are still read
    assert not any("pair_style" in m or "wall/gran" in m for m in messages(report))
