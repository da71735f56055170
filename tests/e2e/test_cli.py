"""End to end: the `mastercurve` console script (calibrate, check) with the real LIGGGHTS binary.

Tolerances follow from the steps per contact N: LIGGGHTS' scheme is first
order, |e - e_exact| is about 0.6 / N (docs/accuracy.md), so 1 / N is used.
Where two LIGGGHTS runs simulate the same contact with the same doubles (the
test deck itself, and our single-sphere scene built from what `check` read)
they agree to round-off: 1e-12 (measured: 3e-14; the scene's drop height
v^2 / (2 g) is rounded once more than the deck's start velocity).
"""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from mastercurve.io.dump import read_last_frame
from mastercurve.models import LAWS
from mastercurve.physics.hertz_reference import DEFAULT_E_ERROR
from mastercurve.physics.integrator import restitution_from_frame

from conftest import DECKS

pytestmark = pytest.mark.liggghts

MASTERCURVE = Path(sys.executable).with_name("mastercurve")
SAME_RUN_TOLERANCE = 1e-12  # two LIGGGHTS runs of the same contact and dt (module docstring)
G = 9.81


@pytest.fixture(scope="module", autouse=True)
def need_liggghts(liggghts):
    assert MASTERCURVE.exists(), f"console script not installed at {MASTERCURVE} (pip install -e .)"


def mastercurve(*args, cwd=None):
    return subprocess.run([str(MASTERCURVE), *map(str, args)], capture_output=True, text=True, cwd=cwd)


def run_json(*args):
    proc = mastercurve(*args, "--json")
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def run_deck_itself(deck, tmp_path, radius_m, impact_speed_m_per_s):
    """Reference for the test: run the test deck in LIGGGHTS and take e = sqrt(h / h0) of its last frame."""
    work = tmp_path / deck
    work.mkdir()
    shutil.copy(DECKS / deck, work / deck)
    proc = subprocess.run(["liggghts", "-in", deck, "-log", "log.liggghts", "-screen", "none", "-nocite"], cwd=work,
                          capture_output=True, text=True)
    assert proc.returncode == 0, (work / "log.liggghts").read_text()[-2000:]
    frame = read_last_frame(work / "rebound.dump", required=("id", "z", "vz"), n_atoms=1)
    e, in_contact = restitution_from_frame(frame.columns["z"], frame.columns["vz"], radius_m,
                                           impact_speed_m_per_s ** 2 / (2 * G), G)
    assert not in_contact[0], "the deck's run must end after the rebound"
    return float(e[0])


def test_calibrate_json_against_liggghts_and_exact():
    n = 512
    (res,) = run_json("calibrate", "--rho", 2500, "--diameter", 1e-3, "--kappa", 1e4, "--e", 0.5, "--h0", 1.0,
                      "--steps-per-contact", n)
    assert res["reachable"] and res["liggghts_status"] == "ok" and res["calibrated_key"] == "eta"
    routes = {r["name"]: r for r in res["routes"]}
    # the exact inverse round-trips (1e-10, as required)
    assert abs(routes["exact, gravity (recommended)"]["e"] - 0.5) <= 1e-10
    # LIGGGHTS with that eta at t_c / 512: within 1 / N of the exact (and target) e
    assert abs(res["e_liggghts"] - 0.5) <= 1.0 / n
    # eq 11 and eq 14 are correlations: their eta miss the target by more than the LIGGGHTS error here
    assert abs(routes["paper eq 11"]["e"] - 0.5) > abs(res["e_liggghts"] - 0.5)
    assert res["dt_recommended_s"] == pytest.approx(res["contact_time_s"] / n, rel=1e-12)  # round-off


def test_calibrate_csv_table_and_snippet_round_trip(tmp_path):
    csv = tmp_path / "materials.csv"
    csv.write_text("label,rho,diameter,kappa,e,impact_velocity\nglass,2500,0.002,2e4,0.7,1.5\n"
                   "steel,7800,0.004,1e5,0.3,0.5\n")
    n = 256
    results = run_json("calibrate", "--csv", csv, "--steps-per-contact", n)
    assert [r["material"]["label"] for r in results] == ["glass", "steel"]
    for res in results:
        target = res["material"]["e_target"]
        assert abs(res["routes"][0]["e"] - target) <= 1e-10  # exact round trip
        assert abs(res["e_liggghts"] - target) <= 1.0 / n  # LIGGGHTS within 1/N
    # the snippet pasted into a deck (plus gravity) and read back by `check`: same contact, same dt
    glass = results[0]
    deck = tmp_path / "snippet.in"
    deck.write_text("units si\n" + glass["snippet"] + "\nfix gravity all gravity 9.81 vector 0.0 0.0 -1.0\n")
    report = run_json("check", deck, "--impact-velocity", repr(glass["material"]["impact_speed_m_per_s"]))
    wall = [c for c in report["contacts"] if c["kind"] == "wall"][0]
    assert wall["damping"] == glass["value"]  # 17 digits through the deck text: the same double
    assert abs(wall["e_exact"] - glass["material"]["e_target"]) <= 1e-10  # exact round trip
    assert abs(wall["e_liggghts"] - glass["e_liggghts"]) <= SAME_RUN_TOLERANCE
    assert wall["steps_per_contact"] == pytest.approx(n, rel=1e-12)  # dt = t_c / n, printed with 17 digits
    # the terminal table of the same calibration (no LIGGGHTS: format only)
    proc = mastercurve("calibrate", "--csv", csv, "--no-liggghts")
    assert proc.returncode == 0, proc.stderr
    assert "exact, gravity (recommended)" in proc.stdout and "LIGGGHTS snippet:" in proc.stdout
    assert "fix m2 all property/global gamman_abs peratomtypepair 1 " in proc.stdout


def run_pair_deck_itself(deck, tmp_path, radius_m, impact_speed_m_per_s, dt_s):
    """Reference for the test: the test deck with two of its particles meeting head-on instead of the drop.

    Its wall and gravity go; particle 1 moves at the impact speed towards particle 2, at rest half a step
    away (as the scene ``head_on`` starts); e = (vx_2 - vx_1) / v0 of the last frame.
    """
    work = tmp_path / f"pair_{deck}"
    work.mkdir()
    out, skip = [], False
    for line in (DECKS / deck).read_text().splitlines():
        command = line.split("#")[0].split()
        if skip or command[:2] in (["fix", "wall"], ["fix", "gravity"]):
            skip = line.split("#")[0].rstrip().endswith("&")  # a continued line goes with its command
            continue
        if command[:1] == ["create_atoms"]:
            gap = 0.5 * impact_speed_m_per_s * dt_s
            line = (f"create_atoms 1 single 0.0 0.0 0.0 units box\n"
                    f"create_atoms 1 single {2.0 * radius_m + gap!r} 0.0 0.0 units box")
        elif command[:1] == ["velocity"]:
            line = f"velocity all set 0.0 0.0 0.0 units box\nset atom 1 vx {impact_speed_m_per_s!r}"
        elif command[:1] == ["write_dump"]:
            line = 'write_dump all custom rebound.dump id type x vx modify format "%d %d %.17g %.17g"'
        out.append(line)
    (work / deck).write_text("\n".join(out) + "\n")
    proc = subprocess.run(["liggghts", "-in", deck, "-log", "log.liggghts", "-screen", "none", "-nocite"], cwd=work,
                          capture_output=True, text=True)
    assert proc.returncode == 0, (work / "log.liggghts").read_text()[-2000:]
    frame = read_last_frame(work / "rebound.dump", required=("id", "x", "vx"), n_atoms=2)
    x, vx = frame.columns["x"], frame.columns["vx"]
    assert x[1] - x[0] > 2.0 * radius_m, "the deck's run must end after the spheres separate"
    return float((vx[1] - vx[0]) / impact_speed_m_per_s)


@pytest.mark.parametrize("deck, radius_m, impact_speed", [
    ("hooke_stiffness_abs.in", 0.001, 1.0),
    ("hooke_stiffness_mass.in", 0.002, 2.0),
    ("hooke.in", 0.0015, 1.0),
])
def test_check_against_the_deck_run_and_exact(deck, radius_m, impact_speed, tmp_path):
    report = run_json("check", DECKS / deck, "--impact-velocity", impact_speed)
    wall = [c for c in report["contacts"] if c["kind"] == "wall"]
    assert len(wall) == 1 and wall[0]["liggghts_status"] == "ok"
    wall = wall[0]
    n = wall["steps_per_contact"]
    # our single-sphere scene, built from what `check` read, against the exact e: within 1 / N
    assert abs(wall["e_liggghts"] - wall["e_exact"]) <= 1.0 / n
    # ... and against LIGGGHTS running the deck itself: the same contact to round-off
    e_deck = run_deck_itself(deck, tmp_path, radius_m, impact_speed)
    assert abs(wall["e_liggghts"] - e_deck) <= SAME_RUN_TOLERANCE
    # the particle-particle contact: our head-on scene against the exact reduced problem, within 1 / N,
    # and against LIGGGHTS running the deck's own pair contact (two of its particles meeting head-on)
    pairs = [c for c in report["contacts"] if c["kind"] == "pair"]
    assert len(pairs) == 1 and pairs[0]["liggghts_status"] == "ok"
    pair = pairs[0]
    assert abs(pair["e_liggghts"] - pair["e_exact"]) <= 1.0 / pair["steps_per_contact"]
    e_pair_deck = run_pair_deck_itself(deck, tmp_path, radius_m, impact_speed, report["timestep_s"])
    assert abs(pair["e_liggghts"] - e_pair_deck) <= SAME_RUN_TOLERANCE  # measured: 0 (the same doubles)


def test_check_polydisperse_table():
    report = run_json("check", DECKS / "polydisperse.in")
    assert report["impact_speed_m_per_s"] == 2.0  # the deck's characteristicVelocity
    walls = [c for c in report["contacts"] if c["kind"] == "wall"]
    assert len(walls) == 3
    for c in walls:
        # 25 to 132 steps per contact at the deck's dt = 1e-6 s: within 1 / N of the exact e
        assert c["liggghts_status"] == "ok"
        assert abs(c["e_liggghts"] - c["e_exact"]) <= 1.0 / c["steps_per_contact"]
    proc = mastercurve("check", DECKS / "polydisperse.in", "--no-liggghts")
    assert proc.returncode == 0
    assert "pts3 (type 1) / wall type 2: " in proc.stdout and "steps per contact" in proc.stdout


def test_strict_exit_codes_and_bad_input(tmp_path):
    hostile = mastercurve("check", DECKS / "hostile.in", "--strict", cwd=tmp_path)
    assert hostile.returncode == 1
    assert "line 4: WARNING: 'shell' command not executed" in hostile.stdout
    # a coarse target: the only warnings (dt too coarse for 1e-4) go away, strict passes
    clean = mastercurve("check", DECKS / "hooke_stiffness_abs.in", "--strict", "--error-target", 1e-2, "--no-liggghts")
    assert clean.returncode == 0, clean.stdout
    missing = mastercurve("check", tmp_path / "nope.in")
    assert missing.returncode == 2 and "no such deck file" in missing.stderr
    bad = mastercurve("calibrate", "--rho", 2500, "--diameter", 1e-3, "--kappa", 1e4, "--e", 1.2, "--no-liggghts")
    assert bad.returncode == 2 and "e = 1.2" in bad.stderr and "0 < e < 1" in bad.stderr
    incomplete = mastercurve("calibrate", "--rho", 2500)
    assert incomplete.returncode == 2 and "--diameter, --kappa, --e" in incomplete.stderr


# ---- Hertz ----------------------------------------------------------------------------------------------
# LIGGGHTS' scheme has max |e - e_ref| = 0.24 / N for model hertz (docs/hertz.md); the converged reference errs
# by < DEFAULT_E_ERROR (5e-9).  So LIGGGHTS (the deck itself or our scene) and the reference agree within
# 0.3 / N + DEFAULT_E_ERROR.
def hertz_tolerance(steps_per_contact):
    return 0.3 / steps_per_contact + DEFAULT_E_ERROR


def test_check_hertz_deck_requested_and_real_e(tmp_path):
    report = run_json("check", DECKS / "hertz_walls.in", "--impact-velocity", 1.0)
    wall = [c for c in report["contacts"] if c["kind"] == "wall"]
    assert len(wall) == 1 and wall[0]["liggghts_status"] == "ok"
    wall = wall[0]
    assert wall["model"] == "hertz" and wall["e_requested"] == 0.7  # coefficientRestitution 1-2 of the deck
    n = wall["steps_per_contact"]
    assert 1000 < n < 2000  # dt 2.5e-7 s against t_c = 3.6e-4 s
    # the real e: the reference with gravity, LIGGGHTS on our scene, LIGGGHTS on the deck itself
    assert abs(wall["e_liggghts"] - wall["e_exact"]) <= hertz_tolerance(n)
    e_deck = run_deck_itself("hertz_walls.in", tmp_path, 0.0015, 1.0)
    assert abs(wall["e_liggghts"] - e_deck) <= hertz_tolerance(n)
    assert wall["e_exact"] < wall["e_requested"]  # gravity during the contact lowers e
    pair = [c for c in report["contacts"] if c["kind"] == "pair"][0]
    assert pair["e_requested"] == 0.5 and abs(pair["e_exact"] - 0.5) <= DEFAULT_E_ERROR  # exact without gravity
    proc = mastercurve("check", DECKS / "hertz_walls.in", "--impact-velocity", 1.0, "--no-liggghts")
    assert proc.returncode == 0 and "hertz" in proc.stdout and "not interpreted" not in proc.stdout


def test_calibrate_hertz_limit_force_and_snippet_round_trip(tmp_path):
    args = ("--model", "hertz", "--youngs-modulus", 5e6, "--poisson-ratio", 0.25, "--youngs-modulus-wall", 7e10,
            "--poisson-ratio-wall", 0.3, "--rho", 2500, "--diameter", 3e-3, "--e", 0.5, "--impact-velocity", 1.0,
            "--limit-force")
    res = run_json("calibrate", *args)[0]
    n = res["steps_per_contact"]
    calibrated, naive = res["routes"]
    assert abs(calibrated["e"] - 0.5) <= 1e-6  # inversion of the reference
    assert res["value"] < 0.5 < naive["e"]  # limitForce raises e: ask for less
    assert res["liggghts_status"] == "ok" and abs(res["e_liggghts"] - 0.5) <= hertz_tolerance(n)
    deck = tmp_path / "snippet.in"
    deck.write_text("units si\n" + res["snippet"] + "\nfix gravity all gravity 9.81 vector 0.0 0.0 -1.0\n")
    report = run_json("check", deck, "--impact-velocity", 1.0)
    wall = [c for c in report["contacts"] if c["kind"] == "wall"][0]
    assert wall["e_requested"] == res["value"]  # 17 digits through the deck text
    assert abs(wall["e_exact"] - 0.5) <= 1e-6
    assert abs(wall["e_liggghts"] - res["e_liggghts"]) <= SAME_RUN_TOLERANCE  # the same run
    assert wall["steps_per_contact"] == pytest.approx(n, rel=1e-12)
    pair = [c for c in report["contacts"] if c["kind"] == "pair"][0]
    assert abs(pair["e_exact"] - 0.5) <= 1e-6  # particle-particle value of the snippet


def test_check_hertz_stiffness_wall_against_reference(tmp_path):
    # the limitForce deck with its hertz/stiffness wall turned into the floor (gravity towards it)
    text = (DECKS / "hertz_limitforce.in").read_text().splitlines()
    text = [line.replace("xplane -0.05", "zplane 0.0") for line in text if not line.startswith("fix zwall")]
    deck = tmp_path / "stiffness_floor.in"
    deck.write_text("\n".join(text) + "\n")
    report = run_json("check", deck, "--impact-velocity", 0.5)
    walls = [c for c in report["contacts"] if c["kind"] == "wall"]
    assert [w["model"] for w in walls] == ["hertz/stiffness"] * 2
    for wall in walls:  # e depends on the speed here; LIGGGHTS (C = 0.15) within the same stated tolerance
        assert wall["liggghts_status"] == "ok"
        assert abs(wall["e_liggghts"] - wall["e_exact"]) <= hertz_tolerance(wall["steps_per_contact"])


# ---- every law of the registry: calibrate, paste the snippet, check it, LIGGGHTS on both -------------------
# One material per law (SI units); a new law adds its line here and gets the whole round trip.
EXAMPLES = {
    "hooke/stiffness": ["--kappa", 1e4],
    "hooke": ["--youngs-modulus", 5e7, "--poisson-ratio", 0.3, "--youngs-modulus-wall", 7e10,
              "--poisson-ratio-wall", 0.3, "--characteristic-velocity", 2.0],
    "hertz": ["--youngs-modulus", 5e7, "--poisson-ratio", 0.3, "--youngs-modulus-wall", 7e10,
              "--poisson-ratio-wall", 0.3],
    "hertz/stiffness": ["--kn", 5e7],
}


def test_every_law_has_an_example():
    from mastercurve.models import LAWS
    assert sorted(EXAMPLES) == sorted(LAWS)


@pytest.mark.parametrize("model", sorted(EXAMPLES))
def test_calibrate_snippet_check_round_trip_for_every_law(model, tmp_path):
    from mastercurve.models import LAWS
    law = LAWS[model]
    n = 512
    (res,) = run_json("calibrate", "--model", model, *EXAMPLES[model], "--rho", 2500, "--diameter", 2e-3, "--e", 0.6,
                      "--impact-velocity", 2.0, "--steps-per-contact", n)
    # the law's reference round trip: closed forms to 1e-10, the Hertz laws' to 1e-5 (hertz/stiffness: its
    # coarse rounds on RK4 at 1000 steps leave 1.8e-6)
    round_trip = 1e-10 if law.closed_form else 1e-5
    assert res["reachable"] and abs(res["routes"][0]["e"] - 0.6) <= round_trip
    # LIGGGHTS on our scene: within the law's error law C / N (+ the reference's own error)
    assert res["liggghts_status"] == "ok"
    assert abs(res["e_liggghts"] - 0.6) <= 1.5 * law.scheme_error_coefficient / n + round_trip
    deck = tmp_path / "snippet.in"
    deck.write_text("units si\n" + res["snippet"] + "\nfix gravity all gravity 9.81 vector 0.0 0.0 -1.0\n")
    report = run_json("check", deck, "--impact-velocity", 2.0)
    (wall,) = [c for c in report["contacts"] if c["kind"] == "wall"]
    assert wall["model"] == model and not any(i["kind"] == "unsupported" for i in report["issues"])
    assert abs(wall["e_exact"] - 0.6) <= round_trip  # check reads back the contact that was calibrated
    assert abs(wall["e_liggghts"] - res["e_liggghts"]) <= SAME_RUN_TOLERANCE  # the same LIGGGHTS run
    assert wall["steps_per_contact"] == pytest.approx(n, rel=1e-12)


def test_check_measures_every_contact_of_a_production_deck():
    """mesh_chute.in (two STL meshes, a cylinder, two templates, four materials): all 9 distinct contacts,
    6 particle-wall (4 on the mesh scene, 2 on the plane: the cylinder) and 3 particle-particle (head-on),
    measured by LIGGGHTS in one process, each within 1.5 C / N of the exact e (C = 0.6 for model hooke;
    N = 106 to 190 at the deck's dt)."""
    report = run_json("check", DECKS / "mesh_chute.in")
    contacts = report["contacts"]
    assert len(contacts) == 9 and sorted({c["kind"] for c in contacts}) == ["pair", "wall"]
    scenes = {c["contact"]: c["liggghts_scene"] for c in contacts}
    assert [scenes[c["contact"]] for c in contacts] == ["mesh_contact"] * 4 + ["contact"] * 2 + ["head_on"] * 3
    for c in contacts:
        assert c["liggghts_status"] == "ok", c["contact"]
        c_hooke = LAWS["hooke"].scheme_error_coefficient
        assert abs(c["e_liggghts"] - c["e_exact"]) <= 1.5 * c_hooke / c["steps_per_contact"], c["contact"]


def test_every_contact_of_the_test_decks_is_measured_within_its_error_law():
    """Issue 13's bar over every test deck: >= 95 % of the distinct contacts measured by LIGGGHTS (measured:
    72 of 72), each within its law's error law C / N of the reference (measured: 0.93 C / N at most), plus
    the converged Hertz reference's own error (DEFAULT_E_ERROR)."""
    from mastercurve.check.deck import check_deck

    total, measured = 0, 0
    for deck in sorted(DECKS.glob("*.in")):
        if deck.name in ("hostile.in", "ranges_materials.in"):  # no contact: a hostile deck, an included table file
            continue
        report = check_deck(deck)
        for c in report.contacts:
            total += 1
            if c.liggghts_status != "ok":
                continue
            measured += 1
            law = LAWS[c.model]
            reference_error = 0.0 if law.closed_form else DEFAULT_E_ERROR
            assert abs(c.e_liggghts - c.e_exact) <= law.expected_error(c.steps_per_contact) + reference_error, \
                (deck.name, c.contact)
    assert total >= 70 and measured >= 0.95 * total
