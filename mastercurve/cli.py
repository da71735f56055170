"""Console script ``mastercurve``: ``calibrate`` a material, ``check`` a LIGGGHTS deck.

Wiring only: arguments in, :mod:`mastercurve.calibrate` / :mod:`mastercurve.check`
called, a table (or ``--json``) out.  Exit codes: 0 fine; 1 ``--strict`` and
warnings were found; 2 bad input (the message names the value); 3 LIGGGHTS failed.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys

from .calibrate import DEFAULT_H0_M, CalibrationError, Material, calibrate
from .calibrate_hertz import HERTZ_DEFAULT_STEPS_PER_CONTACT, HertzCalibrationError, HertzMaterial, calibrate_hertz
from .check import DEFAULT_ERROR_TARGET, CheckInputError, check_deck
from .io.deckread import DeckReadError
from .io.runner import LiggghtsError
from .physics.linear import STANDARD_GRAVITY_M_PER_S2, impact_speed_m_per_s
from .plan import DEFAULT_STEPS_PER_CONTACT

EXIT_OK, EXIT_WARNINGS, EXIT_INPUT, EXIT_LIGGGHTS = 0, 1, 2, 3
CSV_COLUMNS = ("rho", "diameter", "kappa", "e")  # required; optional: h0 or impact_velocity, limit_force, label


class InputError(ValueError):
    """Bad command-line or CSV input; the message names the value and what is valid."""


def _finite(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def build_parser():
    parser = argparse.ArgumentParser(prog="mastercurve", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    cal = sub.add_parser("calibrate", help="eta for a material and a target e (SI units)",
                         description="Damping eta (N s/m) of the linear spring-dashpot for a target e: exact with "
                                     "and without gravity, paper eq 11 and eq 14, verified by one LIGGGHTS run.")
    cal.add_argument("--model", choices=("hooke", "hertz"), default="hooke",
                     help="hooke (default): eta of the linear spring-dashpot; hertz: the coefficientRestitution of "
                          "LIGGGHTS' model hertz for a sphere on a wall of another material")
    cal.add_argument("--youngs-modulus", type=_finite, help="hertz: particle Young's modulus, Pa")
    cal.add_argument("--poisson-ratio", type=_finite, help="hertz: particle Poisson's ratio")
    cal.add_argument("--youngs-modulus-wall", type=_finite, help="hertz: wall Young's modulus, Pa")
    cal.add_argument("--poisson-ratio-wall", type=_finite, help="hertz: wall Poisson's ratio")
    cal.add_argument("--rho", type=_finite, help="particle density, kg/m^3")
    cal.add_argument("--diameter", type=_finite, help="particle diameter D, m")
    cal.add_argument("--kappa", type=_finite, help="spring stiffness (LIGGGHTS kn), N/m")
    cal.add_argument("--e", type=_finite, help="target coefficient of restitution, 0 < e < 1")
    speed = cal.add_mutually_exclusive_group()
    speed.add_argument("--h0", type=_finite, help=f"drop height, m (impact speed sqrt(2 g h0); default {DEFAULT_H0_M})")
    speed.add_argument("--impact-velocity", type=_finite, help="impact speed, m/s")
    cal.add_argument("--limit-force", action="store_true", help="limitForce on: no attractive normal force")
    cal.add_argument("--csv", help="materials, one per row: columns rho, diameter, kappa, e; optional h0 or "
                                   "impact_velocity, limit_force, label")
    _common(cal)
    cal.add_argument("--gravity", type=_finite, default=None,
                     help=f"gravity into the wall, m/s^2 (default {STANDARD_GRAVITY_M_PER_S2})")
    cal.add_argument("--steps-per-contact", type=_finite, default=None,
                     help=f"recommended dt = t_c / this (default {DEFAULT_STEPS_PER_CONTACT} for hooke, as "
                          f"config/config.yaml; {HERTZ_DEFAULT_STEPS_PER_CONTACT} for hertz, as config/hertz.yaml)")

    chk = sub.add_parser("check", help="read (never run) a LIGGGHTS deck and report the e of every contact",
                         description="Reads a LIGGGHTS input script without running it and reports, per contact, "
                                     "the e it will really give, steps per contact, overlap and warnings.")
    chk.add_argument("deck", help="LIGGGHTS input script")
    chk.add_argument("--strict", action="store_true", help="exit 1 on any warning or uninterpreted item")
    chk.add_argument("--impact-velocity", type=_finite,
                     help="impact speed, m/s (default: the deck's characteristicVelocity)")
    chk.add_argument("--error-target", type=_finite, default=DEFAULT_ERROR_TARGET,
                     help=f"|e error| the deck's dt should reach (default {DEFAULT_ERROR_TARGET:g})")
    _common(chk)
    return parser


def _common(p):
    p.add_argument("--json", action="store_true", help="JSON on stdout instead of a table")
    p.add_argument("--no-liggghts", action="store_true", help="skip the LIGGGHTS verification run")
    p.add_argument("--liggghts", default=None, help="LIGGGHTS executable (default: $MASTERCURVE_LIGGGHTS or "
                                                    "'liggghts' on PATH)")
    p.add_argument("--workdir", default=None, help="keep the verification decks, dump and log here")


# ---- calibrate ------------------------------------------------------------------------------------------
def _speed(h0, impact_velocity, g, where):
    if impact_velocity is not None:
        if not impact_velocity > 0:
            raise InputError(f"{where}impact velocity = {impact_velocity!r}: must be > 0 m/s")
        return float(impact_velocity)
    h0 = DEFAULT_H0_M if h0 is None else h0
    if not h0 > 0:
        raise InputError(f"{where}h0 = {h0!r}: the drop height must be > 0 m")
    return float(impact_speed_m_per_s(h0, g))


def materials_from_args(args, g):
    if args.csv:
        given = [n for n in ("rho", "diameter", "kappa", "e", "h0", "impact_velocity") if getattr(args, n) is not None]
        if given:
            raise InputError(f"--csv and --{given[0].replace('_', '-')} exclude each other: give materials either "
                             "on the command line or in the CSV file")
        return materials_from_csv(args.csv, g, args.limit_force)
    missing = [f"--{n}" for n in ("rho", "diameter", "kappa", "e") if getattr(args, n) is None]
    if missing:
        raise InputError(f"calibrate needs {', '.join(missing)} (or --csv FILE)")
    return [Material(args.rho, args.diameter, args.kappa, args.e, _speed(args.h0, args.impact_velocity, g, ""),
                     args.limit_force, label="material")]


def materials_from_csv(path, g, limit_force_default=False):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as err:
        raise InputError(f"--csv {path}: cannot read ({err.strerror})") from None
    if not rows:
        raise InputError(f"--csv {path}: no material rows (header {', '.join(CSV_COLUMNS)} and one row per material)")
    missing = [c for c in CSV_COLUMNS if c not in rows[0]]
    if missing:
        raise InputError(f"--csv {path}: missing column(s) {', '.join(missing)}; needed: {', '.join(CSV_COLUMNS)}")
    out = []
    for n, row in enumerate(rows, start=2):
        where = f"{path} line {n}: "

        def num(key, row=row, where=where):
            text = (row.get(key) or "").strip()
            if not text:
                return None
            try:
                value = float(text)
            except ValueError:
                raise InputError(f"{where}{key} = {text!r} is not a number") from None
            if not math.isfinite(value):
                raise InputError(f"{where}{key} = {text!r} is not a finite number")
            return value

        values = {k: num(k) for k in CSV_COLUMNS}
        empty = [k for k, v in values.items() if v is None]
        if empty:
            raise InputError(f"{where}empty {', '.join(empty)}")
        h0, v = num("h0"), num("impact_velocity")
        if h0 is not None and v is not None:
            raise InputError(f"{where}give h0 or impact_velocity, not both")
        lf_text = (row.get("limit_force") or "").strip().lower()
        if lf_text not in ("", "true", "false", "1", "0", "on", "off", "yes", "no"):
            raise InputError(f"{where}limit_force = {lf_text!r}: use true/false")
        limit = limit_force_default if not lf_text else lf_text in ("true", "1", "on", "yes")
        out.append(Material(values["rho"], values["diameter"], values["kappa"], values["e"],
                            _speed(h0, v, g, where), limit, label=(row.get("label") or f"row {n - 1}").strip()))
    return out


def _g(x, digits=6):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.{digits}g}"


def _table(headers, rows):
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(headers)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(headers, widths)), "  ".join("-" * w for w in widths)]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(lines)


def print_calibration(results, out):
    for res in results:
        mat = res.material
        print(f"{mat['label']}: rho = {mat['rho_kg_per_m3']:g} kg/m^3, D = {mat['diameter_m']:g} m, "
              f"kappa = {mat['kappa_N_per_m']:g} N/m, target e = {mat['e_target']:g}, impact speed "
              f"{mat['impact_speed_m_per_s']:.6g} m/s (h0 = {res.h0_m:.6g} m, g = {res.gravity_m_per_s2:g} m/s^2), "
              f"limitForce {'on' if mat['limit_force'] else 'off'}", file=out)
        rows = [
            ["exact, gravity (recommended)", _g(res.eta_exact_N_s_per_m, 8), _g(res.pi_exact), _g(res.e_of_exact, 8),
             _g(res.e_of_exact - mat["e_target"], 3)],
            ["exact, no gravity" + ("" if mat["limit_force"] else " (Tsuji)"), _g(res.eta_no_gravity_N_s_per_m, 8), _g(res.pi_no_gravity),
             _g(res.e_of_no_gravity, 8), _g(res.e_of_no_gravity - mat["e_target"], 3)],
            ["paper eq 11" + ("" if res.eq11_in_range else " (out of range)"), _g(res.eta_eq11_N_s_per_m, 8),
             _g(res.pi_eq11), _g(res.e_of_eq11, 8), _g(res.e_of_eq11 - mat["e_target"], 3)],
            ["paper eq 14", _g(res.eta_eq14_N_s_per_m, 8), _g(res.pi_eq14), _g(res.e_of_eq14, 8),
             _g(res.e_of_eq14 - mat["e_target"], 3)],
        ]
        print(_table(["route", "eta [N s/m]", "Pi", "e it gives (exact)", "e - target"], rows), file=out)
        if res.liggghts_status in ("ok", "stuck"):
            print(f"LIGGGHTS (single sphere, recommended eta, dt = {res.dt_recommended_s:.6g} s, "
                  f"{res.liggghts_n_steps} steps): e = {res.e_liggghts:.8g}, e - target = "
                  f"{res.e_liggghts - mat['e_target']:.3g} (expected about {res.expected_error:.2g} = 0.6/N)",
                  file=out)
        else:
            print(f"LIGGGHTS: {res.liggghts_status} {res.liggghts_reason}".rstrip(), file=out)
        print(f"contact time t_c = {res.contact_time_s:.6g} s; recommended dt = t_c / {res.steps_per_contact:g} = "
              f"{res.dt_recommended_s:.6g} s (stability limit {res.dt_stability_limit_s:.3g} s); peak overlap "
              f"{res.overlap_max_over_radius:.3g} radii", file=out)
        print(f"particle-particle with the same eta (m* = m/2, no gravity): e = {res.e_pair_of_exact:.6g}", file=out)
        for flag in res.flags:
            print(f"FLAG: {flag}", file=out)
        print("LIGGGHTS snippet:", file=out)
        print(res.snippet, file=out)
        print(file=out)


_HERTZ_ONLY = ("youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall")


def print_hertz_calibration(res, out):
    mat = res.material
    print(f"{mat['label']}: model hertz; particle Y = {mat['youngs_modulus_Pa']:g} Pa, nu = {mat['poisson_ratio']:g}; "
          f"wall Y = {mat['youngs_modulus_wall_Pa']:g} Pa, nu = {mat['poisson_ratio_wall']:g} (Y* = "
          f"{res.youngs_effective_Pa:.6g} Pa); rho = {mat['rho_kg_per_m3']:g} kg/m^3, D = {mat['diameter_m']:g} m; "
          f"target e = {mat['e_target']:g}; impact speed {mat['impact_speed_m_per_s']:.6g} m/s (h0 = {res.h0_m:.6g} m, "
          f"g = {res.gravity_m_per_s2:g} m/s^2); limitForce {'on' if mat['limit_force'] else 'off'}", file=out)
    rows = [["calibrated (recommended)", _g(res.e_set, 8), _g(res.e_of_set, 8),
             _g(res.e_of_set - mat["e_target"], 3), _g(res.e_of_set_no_gravity, 8)],
            ["naive (= target)", _g(mat["e_target"], 8), _g(res.e_of_naive, 8),
             _g(res.e_of_naive - mat["e_target"], 3), "-"]]
    print(_table(["particle-wall coefficientRestitution", "value", "e it gives (reference, gravity)", "e - target",
                  "e without gravity"], rows), file=out)
    if res.liggghts_status in ("ok", "stuck"):
        print(f"LIGGGHTS (single sphere, model hertz, coefficientRestitution {res.e_set:.8g}, dt = "
              f"{res.dt_recommended_s:.6g} s, {res.liggghts_n_steps} steps): e = {res.e_liggghts:.8g}, e - target = "
              f"{res.e_liggghts - mat['e_target']:.3g} (expected about {res.expected_error:.2g} = 0.24/N)", file=out)
    else:
        print(f"LIGGGHTS: {res.liggghts_status} {res.liggghts_reason}".rstrip(), file=out)
    print(f"Hertz contact time t_c = {res.contact_time_s:.6g} s (undamped, at the impact speed); recommended dt = t_c / "
          f"{res.steps_per_contact:g} = {res.dt_recommended_s:.6g} s; k_H = {res.k_hertz_N_per_m1_5:.6g} N/m^1.5; "
          f"Pi_H = {res.pi_hertz:.4g}; gravity group g X / v0^2 = {res.gravity_group:.3g}; peak overlap "
          f"{res.overlap_max_over_radius:.3g} radii", file=out)
    print(f"particle-particle (no gravity): coefficientRestitution {res.e_set_pair:.8g} gives e = {mat['e_target']:g}",
          file=out)
    for flag in res.flags:
        print(f"FLAG: {flag}", file=out)
    print("LIGGGHTS snippet:", file=out)
    print(res.snippet, file=out)
    print(file=out)


def run_calibrate_hertz(args, out, g):
    if args.csv:
        raise InputError("--csv is for --model hooke only; give one material on the command line for --model hertz")
    if args.kappa is not None:
        raise InputError("--kappa is for --model hooke; --model hertz takes --youngs-modulus, --poisson-ratio, "
                         "--youngs-modulus-wall, --poisson-ratio-wall")
    needed = ("youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall", "rho", "diameter", "e")
    missing = [f"--{n.replace('_', '-')}" for n in needed if getattr(args, n) is None]
    if missing:
        raise InputError(f"calibrate --model hertz needs {', '.join(missing)}")
    steps = HERTZ_DEFAULT_STEPS_PER_CONTACT if args.steps_per_contact is None else args.steps_per_contact
    if not steps >= 8:
        raise InputError(f"--steps-per-contact = {steps!r}: must be >= 8")
    material = HertzMaterial(args.youngs_modulus, args.poisson_ratio, args.youngs_modulus_wall, args.poisson_ratio_wall,
                             args.rho, args.diameter, args.e, _speed(args.h0, args.impact_velocity, g, ""),
                             args.limit_force)
    try:
        res = calibrate_hertz(material, g, steps, run_liggghts=not args.no_liggghts, binary=args.liggghts,
                              workdir=args.workdir)
    except (HertzCalibrationError, ValueError) as err:
        raise InputError(str(err)) from None
    if args.json:
        json.dump(_nan_to_null([res.as_dict()]), out, indent=2, allow_nan=False, default=_json_default)
        out.write("\n")
    else:
        print_hertz_calibration(res, out)
    return EXIT_OK


def run_calibrate(args, out):
    g = STANDARD_GRAVITY_M_PER_S2 if args.gravity is None else args.gravity
    if not g > 0:
        raise InputError(f"--gravity = {g!r}: must be > 0 m/s^2")
    if args.model == "hertz":
        return run_calibrate_hertz(args, out, g)
    given = [f"--{n.replace('_', '-')}" for n in _HERTZ_ONLY if getattr(args, n) is not None]
    if given:
        raise InputError(f"{given[0]} is for --model hertz")
    if args.steps_per_contact is None:
        args.steps_per_contact = DEFAULT_STEPS_PER_CONTACT
    if not args.steps_per_contact >= 8:
        raise InputError(f"--steps-per-contact = {args.steps_per_contact!r}: must be >= 8")
    materials = materials_from_args(args, g)
    try:
        results = calibrate(materials, g, args.steps_per_contact, run_liggghts=not args.no_liggghts,
                            binary=args.liggghts, workdir=args.workdir)
    except (CalibrationError, ValueError) as err:
        raise InputError(str(err)) from None
    if args.json:
        json.dump(_nan_to_null([r.as_dict() for r in results]), out, indent=2, allow_nan=False, default=_json_default)
        out.write("\n")
    else:
        print_calibration(results, out)
    return EXIT_OK


# ---- check ----------------------------------------------------------------------------------------------
def print_check(report, out):
    print(f"deck: {report.deck}", file=out)
    print(f"units {report.units}; timestep {_g(report.timestep_s)} s; gravity {_g(report.gravity_m_per_s2)} m/s^2; "
          f"impact speed {report.impact_speed_m_per_s:g} m/s from {report.impact_speed_source}; error target "
          f"{report.error_target:g}", file=out)
    for note in report.notes:
        print(f"note: {note}", file=out)
    if report.contacts:
        rows = []
        hertz = any(c.model.startswith("hertz") for c in report.contacts)
        if hertz:
            print("note: hertz rows: the kn column is k_H (N/m^1.5), eta is c (N s/m^(1+a)) of F = k_H x^(3/2) + "
                  "c x^a x', Pi is Pi_H; e exact is the RK4 reference; steps per undamped Hertz contact time",
                  file=out)
        for k, c in enumerate(report.contacts, start=1):
            damping = "" if c.absolute_damping is None else (" abs" if c.absolute_damping else " mass-scaled")
            if c.model.startswith("hertz"):
                damping = " limitForce" if c.limit_force else ""
                stiff, damp, pi = c.k_hertz_N_per_m1_5, c.c_hertz, c.pi_hertz
            else:
                stiff, damp, pi = c.kn_N_per_m, c.eta_N_s_per_m, c.pi
            rows.append([str(k), c.contact, f"{c.model}{damping}", _g(stiff, 5), _g(damp, 5),
                         _g(pi, 4), _g(c.e_requested, 4), _g(c.e_exact, 6), _g(c.e_liggghts, 6),
                         _g(c.steps_per_contact, 4), _g(c.overlap_max_over_radius, 3), str(len(c.warnings))])
        print(_table(["#", "contact", "model", "kn [N/m]", "eta [N s/m]", "Pi", "e asked", "e exact",
                      "e LIGGGHTS", "steps/contact", "overlap/r", "warnings"], rows), file=out)
        for k, c in enumerate(report.contacts, start=1):
            for w in c.warnings:
                print(f"  [{k}] WARNING: {w}", file=out)
            if c.liggghts_status not in ("ok", "not run") and c.kind == "wall":
                print(f"  [{k}] LIGGGHTS: {c.liggghts_status} {c.liggghts_reason}".rstrip(), file=out)
    else:
        print("no contact could be analysed", file=out)
    if report.issues:
        print("deck lines:", file=out)
        for issue in report.issues:
            where = f"line {issue.line}" if issue.line else "deck"
            shown_file = "" if issue.file == report.deck else f" ({issue.file})"
            print(f"  {where}{shown_file}: {issue.kind.upper()}: {issue.message}", file=out)
    print(f"{report.n_warnings()} warning(s)", file=out)


def run_check(args, out):
    try:
        report = check_deck(args.deck, args.impact_velocity, args.error_target, run_liggghts=not args.no_liggghts,
                            binary=args.liggghts, workdir=args.workdir)
    except (DeckReadError, CheckInputError) as err:
        raise InputError(str(err)) from None
    if args.json:
        json.dump(_nan_to_null(report.as_dict() | {"n_warnings": report.n_warnings()}), out, indent=2, allow_nan=False,
                  default=_json_default)
        out.write("\n")
    else:
        print_check(report, out)
    return EXIT_WARNINGS if args.strict and report.n_warnings() else EXIT_OK


def _json_default(obj):
    if hasattr(obj, "item"):
        return obj.item()
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def _nan_to_null(obj):
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _nan_to_null(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_nan_to_null(v) for v in obj]
    return obj


def main(argv=None):
    args = build_parser().parse_args(argv)
    out = sys.stdout
    try:
        if args.command == "calibrate":
            return run_calibrate(args, out)
        return run_check(args, out)
    except InputError as err:
        print(f"mastercurve {args.command}: error: {err}", file=sys.stderr)
        return EXIT_INPUT
    except LiggghtsError as err:
        print(f"mastercurve {args.command}: LIGGGHTS error: {err}", file=sys.stderr)
        return EXIT_LIGGGHTS
    except BrokenPipeError:  # e.g. piped into head: stop quietly
        sys.stderr.close()
        return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
