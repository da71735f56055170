"""``calibrate --cohesion`` verified on the real LIGGGHTS: the calibrated cohesionEnergyDensity gives the target
sticking speed, the calibrated coefficientRestitution the target e, within the stated tolerance C/N (LIGGGHTS'
first-order scheme at N steps per contact, C = 2: the largest |error| N measured here is 1.7,
``mastercurve.check.calibrate_cohesion.SCHEME_COEFFICIENT_COHESION``)."""

import json

import pytest

from mastercurve.check import calibrate_cohesion as cc
from mastercurve.cli.main import main

pytestmark = [pytest.mark.liggghts, pytest.mark.usefixtures("liggghts")]

HERTZ = dict(youngs_modulus=5.0e7, poisson_ratio=0.3, youngs_modulus_wall=7.0e10, poisson_ratio_wall=0.3)
HOOKE = dict(HERTZ, characteristic_velocity=1.0)
CAPILLARY = dict(surface_tension=0.072, contact_angle=20.0, contact_angle_j=40.0, liquid_content=0.01,
                 fluid_viscosity=1.0e-3, min_separation_ratio=0.01, max_separation_ratio=1.1)


@pytest.mark.parametrize("model, cohesion, g, v, e_set", [
    ("hertz", "sjkr2", 0.0, 0.05, 0.5),   # measured error 2.1e-4 at N = 3072 (|error| N = 0.66)
    ("hertz", "sjkr", 0.0, 0.05, 0.5),    # 2.1e-4 (0.66)
    ("hooke", "sjkr2", 9.81, 0.01, 0.5),  # 2.8e-4 at N = 6144 (1.7): the sticking speed of hooke needs gravity
])
def test_sticking_speed_calibration_holds_in_liggghts(model, cohesion, g, v, e_set, tmp_path):
    mat = cc.CohesiveMaterial(model, HERTZ if model == "hertz" else HOOKE, 2500.0, 1.0e-3, cohesion, {},
                              gravity_m_per_s2=g)
    res = cc.calibrate_energy_density(mat, v, e_set, workdir=tmp_path)
    # the reference round trip: k to 1e-9 (K_RTOL) moves the speed by 2.5e-9, up to 3e-6 for hooke near its
    # overdamping k (the sticking speed is steep in k there)
    assert res.v_stick_reference_error == pytest.approx(0.0, abs=3e-6)
    assert res.liggghts_status == "ok"
    assert abs(res.v_stick_liggghts_error) <= res.tolerance == pytest.approx(cc.SCHEME_COEFFICIENT_COHESION
                                                                             / res.steps_per_contact)
    assert f"cohesionEnergyDensity peratomtypepair 2 {res.cohesion_energy_density_J_per_m3!r}" in res.snippet


@pytest.mark.parametrize("model, cohesion, keys, g, v, e", [
    ("hertz", "sjkr2", {"cohesion_energy_density": 3.0e5}, 0.0, 0.05, 0.3),  # measured -4.9e-5 (N = 3072)
    ("hooke", "sjkr", {"cohesion_energy_density": 3.0e5}, 9.81, 0.05, 0.4),  # -6.7e-5 (N = 6144)
    ("hertz", "easo/capillary/viscous", CAPILLARY, 9.81, 0.1, 0.5),         # -3.7e-5 (N = 3072)
])
def test_damping_calibration_holds_in_liggghts(model, cohesion, keys, g, v, e, tmp_path):
    mat = cc.CohesiveMaterial(model, HERTZ if model == "hertz" else HOOKE, 2500.0, 1.0e-3, cohesion, keys,
                              gravity_m_per_s2=g)
    res = cc.calibrate_damping(mat, e, v, workdir=tmp_path)
    # the secant stops at |e - target| < 1e-12 or a bracket 1e-12 wide; the reference's e (DP5, rtol 1e-10) is not
    # smooth below its error: for hooke + sjkr with gravity it varies by +-3e-10 between coefficients 1e-12 apart
    # (measured with the one-lane and the earlier integrator alike), so the target is met within 5e-10
    assert res.e_reference == pytest.approx(e, abs=5e-10)
    assert res.liggghts_status == "ok"
    assert abs(res.e_liggghts_error) <= res.tolerance


def test_cli_json_carries_the_calibration_and_its_check(tmp_path, capsys):
    code = main(["calibrate", "--model", "hertz", "--youngs-modulus", "5e7", "--poisson-ratio", "0.3",
                 "--youngs-modulus-wall", "7e10", "--poisson-ratio-wall", "0.3", "--rho", "2500", "--diameter", "1e-3",
                 "--cohesion", "sjkr2", "--cohesion-energy-density", "3e5", "--e", "0.3", "--impact-velocity", "0.05",
                 "--json", "--workdir", str(tmp_path)])
    assert code == 0
    (res,) = json.loads(capsys.readouterr().out)
    assert res["e_requested"] == pytest.approx(0.5117470143587491, abs=1e-9)  # the secant's tolerance in e
    assert res["liggghts_status"] == "ok" and abs(res["e_liggghts_error"]) <= res["tolerance"]
    assert (tmp_path / "rebound" / "row_0" / "liggghts.log").exists()  # the verification deck and log are kept
