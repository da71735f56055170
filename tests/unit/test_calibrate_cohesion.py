"""The inversions of ``calibrate --cohesion`` on the DP5 reference (no LIGGGHTS): the cohesionEnergyDensity of a
target sticking speed, the coefficientRestitution of a target e with cohesion, and the refusals."""

import io

import pytest

from mastercurve.check.calibrate import CalibrationError
from mastercurve.check import calibrate_cohesion as cc
from mastercurve.cli.main import EXIT_INPUT, main

HERTZ = dict(youngs_modulus=5.0e7, poisson_ratio=0.3, youngs_modulus_wall=7.0e10, poisson_ratio_wall=0.3)
HOOKE = dict(HERTZ, characteristic_velocity=1.0)
CAPILLARY = dict(surface_tension=0.072, contact_angle=20.0, contact_angle_j=40.0, liquid_content=0.01,
                 fluid_viscosity=1.0e-3, min_separation_ratio=0.01, max_separation_ratio=1.1)


def material(model="hertz", cohesion="sjkr2", keys=None, g=0.0):
    return cc.CohesiveMaterial(model, HERTZ if model == "hertz" else HOOKE, 2500.0, 1.0e-3, cohesion,
                               {} if keys is None else keys, gravity_m_per_s2=g)


def test_energy_density_of_the_studys_sticking_speed_is_its_energy_density():
    # docs/cohesion.md: hertz + sjkr2, k = 3e5 J/m^3, e 0.5, D 1 mm sticks below 0.02129011 m/s (reference)
    mat = material()
    v = cc.reference_sticking_speed(mat, 0.5, 3.0e5, 0.02)
    k, _, _, _ = cc.invert_sticking_speed(mat, v, 0.5)
    # the bisection stops at K_RTOL = 1e-9 wide; the sticking speed's own bisection is 1e-10: k to 1e-8
    assert k == pytest.approx(3.0e5, rel=1e-8)


def test_energy_density_scales_as_the_self_similar_law():
    # hertz + sjkr2 without gravity: v_stick = v*(k) f(e), v* ~ k^(5/2), so doubling the target multiplies k by
    # 2^(2/5) exactly; both inversions are good to 1e-9 (K_RTOL): ratio to 3e-9
    mat = material()
    k1, s1, _, _ = cc.invert_sticking_speed(mat, 0.01, 0.5)
    k2, s2, _, _ = cc.invert_sticking_speed(mat, 0.02, 0.5)
    assert k2 / k1 == pytest.approx(2.0 ** 0.4, rel=3e-9)
    assert s2 / s1 == pytest.approx(2.0 ** 0.4, rel=1e-12)  # the closed-form start has the same scaling


def test_energy_density_round_trip_through_the_reference_sticking_speed():
    mat = material(cohesion="sjkr")
    k, _, _, _ = cc.invert_sticking_speed(mat, 0.03, 0.7)
    # sjkr's sticking speed rises as k^2.5 near the target: k to 1e-9 gives the speed to 2.5e-9, plus the
    # speed bisection's 1e-10
    assert cc.reference_sticking_speed(mat, 0.7, k, 0.03) == pytest.approx(0.03, rel=3e-9)


def test_hooke_without_gravity_has_no_sticking_speed():
    mat = material("hooke")
    with pytest.raises(CalibrationError, match=r"no sticking speed.*every speed leaves for cohesionEnergyDensity "
                                               r"< 1\.58\d+e\+06 J/m\^3"):
        cc.invert_sticking_speed(mat, 0.01, 0.5)
    rows = cc.rows_of(mat, 0.5, 0.01, {"cohesion_energy_density": 0.0})
    k_c = cc.hooke_overdamped_energy_density_J_per_m3(rows)
    # below the overdamping k the softened spring rebounds at any speed, with the same e at two speeds (linear)
    e = [cc.reference_e(cc.impact(cc.impact_of(cc.rows_of(mat, 0.5, v, {"cohesion_energy_density": 0.9 * k_c})), v))
         for v in (0.01, 0.1)]
    assert e[0] > 0.0 and e[0] == pytest.approx(e[1], rel=1e-7)  # reference rtol 1e-10 per impact


def test_restitution_with_cohesion_reaches_the_target():
    mat = material(keys={"cohesion_energy_density": 3.0e5})
    x, start, (e_min, e_max), _ = cc.invert_restitution(mat, 0.3, 0.05)
    assert e_min == 0.0 and e_max == pytest.approx(1.0, abs=1e-7)  # sticks at 0.05; no damping: conservative
    assert start == pytest.approx(0.3, rel=1e-4)  # hertz without cohesion gives the requested e back
    # the secant stops at |e - target| < 1e-12 or at a bracket 1e-12 wide; the reference's e (DP5, rtol 1e-10) moves
    # in steps of its local error as the coefficient changes its step choices, so e is within 1e-10 (3.4e-11 here)
    assert cc.e_at(mat, x, 0.05) == pytest.approx(0.3, abs=1e-10)
    assert x > 0.5  # cohesion takes energy: more requested e for the same rebound


def test_unreachable_restitution_names_the_range_before_any_run():
    mat = material(cohesion="easo/capillary/viscous", keys=CAPILLARY, g=9.81)
    with pytest.raises(CalibrationError, match=r"e = 0\.99 at 0\.1 m/s with cohesion easo/capillary/viscous cannot "
                                               r"be reached: coefficientRestitution in \(0\.05, 1\] gives e in "
                                               r"\[0, 0\.98\d+\]"):
        cc.calibrate_damping(mat, 0.99, 0.1, run_liggghts=False)


@pytest.mark.parametrize("change, message", [
    (dict(cohesion="velcro"), "cohesion 'velcro': valid are sjkr, sjkr2"),
    (dict(model="hooke/stiffness"), "model 'hooke/stiffness' with cohesion: valid are hooke, hertz"),
    (dict(cohesion_keys={"surface_tension": 0.07}), "cohesion sjkr2 needs nothing; surface_tension not used here"),
    (dict(gravity_m_per_s2=-1.0), "gravity = -1.0: must be >= 0"),
])
def test_bad_materials_are_refused(change, message):
    from dataclasses import replace
    mat = replace(material(), **change)
    with pytest.raises(CalibrationError, match=message.replace("(", r"\(").replace(")", r"\)")):
        cc.calibrate_energy_density(mat, 0.01, 0.5, run_liggghts=False)


def test_bad_targets_are_refused():
    with pytest.raises(CalibrationError, match=r"sticking speed = -1\.0: must be a finite number > 0"):
        cc.calibrate_energy_density(material(), -1.0, 0.5, run_liggghts=False)
    with pytest.raises(CalibrationError, match=r"coefficientRestitution = 0\.01: must be in \(0\.05, 1\]"):
        cc.calibrate_energy_density(material(), 0.01, 0.01, run_liggghts=False)
    with pytest.raises(CalibrationError, match="cohesion must be sjkr or sjkr2"):
        cc.calibrate_energy_density(material(cohesion="washino/capillary/viscous"), 0.01, 0.5, run_liggghts=False)


MAT_ARGS = ["--model", "hertz", "--youngs-modulus", "5e7", "--poisson-ratio", "0.3", "--youngs-modulus-wall", "7e10",
            "--poisson-ratio-wall", "0.3", "--rho", "2500", "--diameter", "1e-3", "--no-liggghts"]


@pytest.mark.parametrize("extra, message", [
    (["--cohesion", "easo/capillary/viscous", "--sticking-speed", "0.01", "--restitution-setting", "0.5"],
     "--cohesion must be sjkr or sjkr2"),
    (["--cohesion", "sjkr2", "--sticking-speed", "0.01"], "--sticking-speed needs --restitution-setting"),
    (["--cohesion", "sjkr2", "--e", "0.5", "--impact-velocity", "0.1"],
     "cohesion sjkr2 needs --cohesion-energy-density"),
    (["--cohesion", "sjkr2", "--e", "0.5", "--cohesion-energy-density", "1e5"], "needs the impact speed"),
    (["--cohesion", "sjkr2", "--sticking-speed", "0.01", "--restitution-setting", "0.5", "--e", "0.5"],
     "--e, --impact-velocity and --h0 are for the damping calibration"),
])
def test_cli_refuses_incomplete_cohesion_requests(extra, message, capsys):
    assert main(["calibrate", *MAT_ARGS, *extra]) == EXIT_INPUT
    assert message in capsys.readouterr().err


def test_cli_damping_without_liggghts_prints_the_calibration(capsys):
    code = main(["calibrate", *MAT_ARGS, "--cohesion", "sjkr2", "--cohesion-energy-density", "3e5", "--e", "0.3",
                 "--impact-velocity", "0.05"])
    out = capsys.readouterr().out
    assert code == 0
    assert "coefficientRestitution = 0.51174701" in out  # the reference value (test above: to 1e-12 in e)
    assert "pair_style gran model hertz tangential no_history cohesion sjkr2 limitForce off" in out
    assert "fix c1 all property/global cohesionEnergyDensity peratomtypepair 2 300000.0" in out


@pytest.mark.parametrize("wall", [False, True])
def test_bridge_threshold_radius_is_where_the_easo_kernel_skips(wall):
    # studies.cohesion_behaviours.bridge_threshold_radius_m against physics.cohesion's skip (1000 V_b < 1e-14):
    # 0.1 % either side of the radius the force switches on (the radius is exact to rounding)
    import numpy as np
    from mastercurve.physics import cohesion as C
    from mastercurve.studies.cohesion_behaviours import bridge_threshold_radius_m
    r0 = bridge_threshold_radius_m(0.01, 0.5 if wall else 1.0 - np.sqrt(3.0) / 2.0)
    forces = []
    for r in (0.999 * r0, 1.001 * r0):
        one = np.array([r])
        p = C.cohesion_params(1, surface_tension=0.072, liquid_i=0.01, liquid_j=0.01, min_separation_ratio=0.01,
                              max_separation_ratio=1.1)
        contact = C.Contact(wall, one, 0.0 * one if wall else one, one if wall else 2 * one,
                            one if wall else 2 * one, 0.0 * one)
        forces.append(float(C.EASO.touching(p, contact, np.ones(1)).fn[0]))
    assert forces[0] == 0.0 and forces[1] < 0.0
