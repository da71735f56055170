"""``mastercurve calibrate --cohesion MODEL``: the flags and the printout of the calibrations with cohesion
(:mod:`mastercurve.check.calibrate_cohesion`).  Wiring only; :func:`add_arguments` extends the ``calibrate``
parser, :func:`run` is called by ``run_calibrate`` when ``--cohesion`` is given.

Two calibrations, chosen by the target:

* ``--sticking-speed V`` (sjkr, sjkr2): the ``cohesionEnergyDensity`` whose sticking speed on the wall is V, at
  ``--restitution-setting E`` (the contact's ``coefficientRestitution``);
* ``--e E --impact-velocity V`` (any cohesion model, its keys given): the ``coefficientRestitution`` that gives
  e = E at V with that cohesion.
"""

from __future__ import annotations

import argparse
import math

from ..check.calibrate import CalibrationError
from ..check.calibrate_cohesion import (CohesiveMaterial, ENERGY_DENSITY_MODELS, calibrate_damping,
                                        calibrate_energy_density)
from ..check.many import to_json
from ..models import LAWS
from ..models.cohesion import MODELS as COHESION_MODELS
from ..physics.linear import STANDARD_GRAVITY_M_PER_S2, impact_speed_m_per_s
from .tables import finite_number as _finite

# flag -> (config key of the cohesion slot, help)
COHESION_FLAGS = {
    "cohesion_energy_density": ("cohesion_energy_density", "sjkr, sjkr2: cohesionEnergyDensity, J/m^3 (for --e)"),
    "surface_tension": ("surface_tension", "capillary models: surfaceTension, N/m"),
    "contact_angle": ("contact_angle", "capillary models: contactAngle of the particles, degrees"),
    "contact_angle_wall": ("contact_angle_j", "capillary models: contactAngle of the wall, degrees"),
    "liquid_content": ("liquid_content", "capillary models: surfaceLiquidContentInitial, liquid volume over solid "
                                         "volume (a fraction: 0.01 is 1 %%)"),
    "fluid_viscosity": ("fluid_viscosity", "capillary models: fluidViscosity, Pa s"),
    "min_separation_ratio": ("min_separation_ratio", "capillary models: minSeparationDistanceRatio"),
    "max_separation_ratio": ("max_separation_ratio", "capillary models: maxSeparationDistanceRatio (>= 1)"),
}


def add_arguments(cal):
    """The cohesion flags of ``mastercurve calibrate``."""
    grp = cal.add_argument_group("cohesion (sphere on a wall; gravity 0 unless --gravity)")
    grp.add_argument("--cohesion", choices=list(COHESION_MODELS), default=None,
                     help="calibrate with this cohesion model of the wall contact (models hooke, hertz)")
    grp.add_argument("--sticking-speed", type=_finite, default=None,
                     help="sjkr, sjkr2: target sticking speed, m/s: calibrates cohesionEnergyDensity")
    grp.add_argument("--restitution-setting", type=_finite, default=None,
                     help="with --sticking-speed: the coefficientRestitution of the contact, in (0.05, 1]")
    for flag, (_, text) in COHESION_FLAGS.items():
        grp.add_argument("--" + flag.replace("_", "-"), type=_finite, dest=flag, default=None, help=text)


def _material(args, law, g, calibrated):
    keys = [k for k in law.keys if k != law.calibrated_key and k not in law.one_of]
    missing = ["--" + k.replace("_", "-") for k in ("rho", "diameter", *keys) if getattr(args, k, None) is None]
    if missing:
        raise CalibrationError(f"calibrate --model {law.name} --cohesion {args.cohesion} needs {', '.join(missing)}")
    coh = COHESION_MODELS[args.cohesion]
    wanted = {k for k in coh.columns if k != "tangential_reduce" and k != calibrated}
    given = {key: getattr(args, flag) for flag, (key, _) in COHESION_FLAGS.items() if getattr(args, flag) is not None}
    missing = [f"--{flag.replace('_', '-')}" for flag, (key, _) in COHESION_FLAGS.items()
               if key in wanted and key not in given]
    extra = [f"--{flag.replace('_', '-')}" for flag, (key, _) in COHESION_FLAGS.items()
             if key in given and key not in wanted]
    if missing or extra:
        raise CalibrationError(f"cohesion {coh.name}" + (f" needs {', '.join(missing)}" if missing else "")
                               + ("; " if missing and extra else "")
                               + (f" does not take {', '.join(extra)} here" if extra else ""))
    return CohesiveMaterial(law.name, {k: getattr(args, k) for k in keys}, args.rho, args.diameter, coh.name, given,
                            gravity_m_per_s2=g, limit_force=args.limit_force)


def run(args, out):
    """Calibrate with cohesion from the parsed ``args``; prints (or ``--json``) and returns 0.
    :class:`~mastercurve.check.calibrate.CalibrationError` on bad input (the caller maps it to exit code 2)."""
    if getattr(args, "csv", None):
        raise CalibrationError("--csv and --cohesion exclude each other: give one material on the command line")
    law = LAWS[args.model]
    g = 0.0 if args.gravity is None else float(args.gravity)
    common = dict(steps_per_contact=args.steps_per_contact, run_liggghts=not args.no_liggghts, binary=args.liggghts,
                  workdir=args.workdir)
    if args.sticking_speed is not None:
        if args.e is not None or args.impact_velocity is not None or args.h0 is not None:
            raise CalibrationError("--sticking-speed calibrates cohesionEnergyDensity at --restitution-setting: "
                                   "--e, --impact-velocity and --h0 are for the damping calibration")
        if args.cohesion not in ENERGY_DENSITY_MODELS:
            raise CalibrationError(f"--sticking-speed calibrates cohesionEnergyDensity: --cohesion must be "
                                   f"{' or '.join(ENERGY_DENSITY_MODELS)}, got {args.cohesion!r}")
        if args.restitution_setting is None:
            raise CalibrationError("--sticking-speed needs --restitution-setting (the contact's "
                                   "coefficientRestitution)")
        mat = _material(args, law, g, "cohesion_energy_density")
        res = calibrate_energy_density(mat, args.sticking_speed, args.restitution_setting, **common)
        printer = print_energy_density
    else:
        if args.e is None:
            raise CalibrationError("--cohesion needs a target: --sticking-speed V (sjkr, sjkr2) or --e E with "
                                   "--impact-velocity V (or --h0)")
        if args.restitution_setting is not None:
            raise CalibrationError("--restitution-setting is the given damping of --sticking-speed; with --e the "
                                   "damping is what is calibrated")
        if args.impact_velocity is not None:
            speed = args.impact_velocity
        elif args.h0 is not None:
            speed = float(impact_speed_m_per_s(args.h0, STANDARD_GRAVITY_M_PER_S2 if g == 0.0 else g))
        else:
            raise CalibrationError("--e with --cohesion needs the impact speed: --impact-velocity V or --h0 H")
        mat = _material(args, law, g, None)
        res = calibrate_damping(mat, args.e, speed, **common)
        printer = print_damping
    if args.json:
        out.write(to_json([res.as_dict()]))
    else:
        printer(res, out)
    return 0


def _head(res, out):
    mat = res.material
    keys = ", ".join(f"{k} = {v:g}" for k, v in mat["keys"].items())
    coh = ", ".join(f"{k} = {v:g}" for k, v in mat["cohesion_keys"].items())
    print(f"{mat['label']}: model {mat['model']}; {keys}; cohesion {mat['cohesion']}" + (f" ({coh})" if coh else "")
          + f"; rho = {mat['rho_kg_per_m3']:g} kg/m^3, D = {mat['diameter_m']:g} m; gravity "
          f"{mat['gravity_m_per_s2']:g} m/s^2; limitForce {'on' if mat['limit_force'] else 'off'}", file=out)


def print_energy_density(res, out):
    _head(res, out)
    print(f"target sticking speed {res.v_stick_target_m_per_s:.8g} m/s at coefficientRestitution "
          f"{res.e_requested:g}", file=out)
    print(f"cohesionEnergyDensity = {res.cohesion_energy_density_J_per_m3:.10g} J/m^3 (start {res.start_J_per_m3:.6g}"
          f" from {res.start_route}; bisection on {res.reference_impacts} reference impacts)", file=out)
    print(f"reference sticking speed at it: {res.v_stick_reference_m_per_s:.10g} m/s (error "
          f"{res.v_stick_reference_error:.2g}); resting overlap {res.resting_overlap_m:.6g} m; two such particles "
          + (f"meeting stick below {res.v_stick_pair_m_per_s:.6g} m/s" if math.isfinite(res.v_stick_pair_m_per_s)
             else "meeting: no sticking speed (model hooke without gravity)"), file=out)
    if res.liggghts_runs and math.isfinite(res.v_stick_liggghts_m_per_s):
        print(f"LIGGGHTS (dt = {res.dt_recommended_s:.6g} s = t_c / {res.steps_per_contact:g}, bisection of "
              f"{res.liggghts_runs} runs): sticking speed {res.v_stick_liggghts_m_per_s:.8g} m/s, error "
              f"{res.v_stick_liggghts_error:.3g} (tolerance {res.tolerance:.2g}): {res.liggghts_status}", file=out)
    else:
        print(f"LIGGGHTS: {res.liggghts_status}", file=out)
    print("LIGGGHTS snippet:", file=out)
    print(res.snippet, file=out)


def print_damping(res, out):
    _head(res, out)
    print(f"target e = {res.e_target:g} at {res.impact_speed_m_per_s:.6g} m/s (reachable with this cohesion: "
          f"{res.e_range[0]:.6g} to {res.e_range[1]:.6g})", file=out)
    print(f"coefficientRestitution = {res.e_requested:.10g} (start {res.start:.6g} from the law without cohesion; "
          f"{res.reference_impacts} reference impacts); reference e {res.e_reference:.10g}; without cohesion it "
          f"gives e = {res.e_without_cohesion:.6g}; two such particles meeting: e = {res.e_pair:.6g}", file=out)
    if math.isfinite(res.e_liggghts):
        print(f"LIGGGHTS (dt = {res.dt_recommended_s:.6g} s = t_c / {res.steps_per_contact:g}): e = "
              f"{res.e_liggghts:.8g}, e - target = {res.e_liggghts_error:.3g} (tolerance {res.tolerance:.2g}): "
              f"{res.liggghts_status}", file=out)
    else:
        print(f"LIGGGHTS: {res.liggghts_status}", file=out)
    print("LIGGGHTS snippet:", file=out)
    print(res.snippet, file=out)
