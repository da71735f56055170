"""Console script ``mastercurve``: ``calibrate`` a material, ``check`` a LIGGGHTS deck, for every law of the registry.

Wiring only: arguments in, :mod:`mastercurve.check.calibrate` / :mod:`mastercurve.check.deck`
called, a table (or ``--json``) out.  The laws, their keys and their bounds come
from :data:`mastercurve.models.LAWS`.  Exit codes: 0 fine; 1 ``--strict`` and
warnings were found; 2 bad input (the message names the value); 3 LIGGGHTS failed.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

from ..check.calibrate import DEFAULT_H0_M, CalibrationError, Material, calibrate, default_steps_per_contact
from . import calibrate_cohesion
from ..check.deck import DEFAULT_ERROR_TARGET, CheckInputError, check_deck
from ..check.many import (SUMMARY_COLUMNS, deck_names, failure_record, report_json, report_record, summary_row,
                          to_json)
from ..check.report import MEASURED
from ..io.deckread import DeckReadError
from ..io.runner import LiggghtsError
from ..models import DEFAULT_LAW, LAWS, OLD_SPELLINGS, LawInputError
from ..physics.linear import STANDARD_GRAVITY_M_PER_S2, impact_speed_m_per_s
from ..pipeline.plan import MIN_STEPS_PER_CONTACT
from .tables import format_number as _g
from .tables import table as _table
from .tables import finite_number as _finite

EXIT_OK, EXIT_WARNINGS, EXIT_INPUT, EXIT_LIGGGHTS = 0, 1, 2, 3
SPHERE_COLUMNS = ("rho", "diameter", "e")  # every --csv needs these; optional: h0 or impact_velocity, limit_force, label


class InputError(ValueError):
    """Bad command-line or CSV input; the message names the value and what is valid."""


def material_keys(law):
    """The keys a calibration of ``law`` takes from the user: all but the calibrated one (and one_of keys)."""
    return [k for k in law.keys if k != law.calibrated_key and k not in law.one_of]


def _all_material_keys():
    keys = {}
    for law in LAWS.values():
        for k in material_keys(law):
            keys.setdefault(k, []).append(law)
    return keys


def _option(key):
    return "--" + key.replace("_", "-")


def _model(text):
    if text in LAWS:
        return text
    if text in OLD_SPELLINGS:
        raise argparse.ArgumentTypeError(f"{text!r} is the old spelling: use {OLD_SPELLINGS[text]!r}")
    raise argparse.ArgumentTypeError(f"{text!r}: valid are {', '.join(LAWS)}")


def build_parser():
    parser = argparse.ArgumentParser(prog="mastercurve", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    cal = sub.add_parser("calibrate", help="the damping setting for a material and a target e (SI units)",
                         description="The damping setting of a LIGGGHTS contact law for a target e: every route "
                                     "the law has, the e each really gives, verified by one LIGGGHTS run.")
    cal.add_argument("--model", type=_model, default=DEFAULT_LAW, metavar="{" + ",".join(LAWS) + "}",
                     help="; ".join(f"{law.name}: calibrates {law.calibrated_key}, needs "
                                    f"{', '.join(_option(k) for k in material_keys(law))}" for law in LAWS.values())
                     + f" (default {DEFAULT_LAW})")
    for key, laws in _all_material_keys().items():
        bounds = {law.keys[key].text for law in laws}
        cal.add_argument(_option(key), type=_finite, dest=key,
                         help=f"model {', '.join(law.name for law in laws)}: {key} ({'; '.join(sorted(bounds))})")
    cal.add_argument("--rho", type=_finite, help="particle density, kg/m^3")
    cal.add_argument("--diameter", type=_finite, help="particle diameter D, m")
    cal.add_argument("--e", type=_finite, help="target coefficient of restitution, 0 < e < 1")
    speed = cal.add_mutually_exclusive_group()
    speed.add_argument("--h0", type=_finite, help=f"drop height, m (impact speed sqrt(2 g h0); default {DEFAULT_H0_M})")
    speed.add_argument("--impact-velocity", type=_finite, help="impact speed, m/s")
    cal.add_argument("--limit-force", action="store_true", help="limitForce on: no attractive normal force")
    cal.add_argument("--csv", help="materials, one per row: columns rho, diameter, e and the model's keys (as "
                                   "above, with underscores); optional h0 or impact_velocity, limit_force, label")
    _common(cal)
    cal.add_argument("--gravity", type=_finite, default=None,
                     help=f"gravity into the wall, m/s^2 (default {STANDARD_GRAVITY_M_PER_S2})")
    cal.add_argument("--steps-per-contact", type=_finite, default=None,
                     help="recommended dt = t_c / this (default: the law's C / 1e-4, " + ", ".join(
                         f"{law.name} {default_steps_per_contact(law):g}" for law in LAWS.values()) + ")")
    calibrate_cohesion.add_arguments(cal)

    chk = sub.add_parser("check", help="read (never run) a LIGGGHTS deck and report the e of every contact",
                         description="Reads a LIGGGHTS input script without running it and reports, per contact, "
                                     "the e it will really give, steps per contact, overlap and warnings.")
    chk.add_argument("deck", nargs="+", help="LIGGGHTS input script(s); several give one report each and a summary")
    chk.add_argument("--strict", action="store_true", help="exit 1 on any warning or uninterpreted item")
    chk.add_argument("--impact-velocity", type=_finite,
                     help="impact speed, m/s (default: what the deck's particle velocities give, else its "
                          "characteristicVelocity)")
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
    law = LAWS[args.model]
    needed = material_keys(law)
    foreign = [k for k in _all_material_keys() if k not in needed and getattr(args, k) is not None]
    if foreign:
        users = [m.name for m in LAWS.values() if foreign[0] in material_keys(m)]
        raise InputError(f"{_option(foreign[0])} is for --model {' or '.join(users)}; --model {law.name} takes "
                         f"{', '.join(_option(k) for k in needed)}")
    if args.csv:
        given = [n for n in ("rho", "diameter", "e", "h0", "impact_velocity", *needed) if getattr(args, n) is not None]
        if given:
            raise InputError(f"--csv and {_option(given[0])} exclude each other: give materials either "
                             "on the command line or in the CSV file")
        return materials_from_csv(args.csv, law, g, args.limit_force)
    missing = [_option(n) for n in ("rho", "diameter", *needed, "e") if getattr(args, n) is None]
    if missing:
        raise InputError(f"calibrate --model {law.name} needs {', '.join(missing)} (or --csv FILE)")
    return [Material(law.name, {k: getattr(args, k) for k in needed}, args.rho, args.diameter, args.e,
                     _speed(args.h0, args.impact_velocity, g, ""), args.limit_force, label="material")]


def materials_from_csv(path, law, g, limit_force_default=False):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as err:
        raise InputError(f"--csv {path}: cannot read ({err.strerror})") from None
    except (UnicodeDecodeError, csv.Error) as err:
        raise InputError(f"--csv {path}: not a CSV text file ({err})") from None
    columns = SPHERE_COLUMNS + tuple(material_keys(law))
    if not rows:
        raise InputError(f"--csv {path}: no material rows (header {', '.join(columns)} and one row per material)")
    missing = [c for c in columns if c not in rows[0]]
    if missing:
        raise InputError(f"--csv {path}: missing column(s) {', '.join(missing)}; model {law.name} needs "
                         f"{', '.join(columns)}")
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

        values = {k: num(k) for k in columns}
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
        out.append(Material(law.name, {k: values[k] for k in material_keys(law)}, values["rho"], values["diameter"],
                            values["e"], _speed(h0, v, g, where), limit,
                            label=(row.get("label") or f"row {n - 1}").strip()))
    return out


def print_calibration(results, out):
    for res in results:
        mat = res.material
        law = LAWS[res.model]
        keys = ", ".join(f"{k} = {v:g}" for k, v in mat["keys"].items())
        print(f"{mat['label']}: model {law.name}; {keys}; rho = {mat['rho_kg_per_m3']:g} kg/m^3, "
              f"D = {mat['diameter_m']:g} m; target e = {mat['e_target']:g}; impact speed "
              f"{mat['impact_speed_m_per_s']:.6g} m/s (h0 = {res.h0_m:.6g} m, g = {res.gravity_m_per_s2:g} m/s^2); "
              f"limitForce {'on' if mat['limit_force'] else 'off'}", file=out)
        rows = [[r.name + ("" if r.available else " (out of range)"), _g(r.value, 8), _g(r.pi, 4), _g(r.e, 8),
                 _g(r.e - mat["e_target"], 3), _g(r.e_no_gravity, 8)] for r in res.routes]
        print(_table(["route", res.calibrated_key, res.pi_column, "e it gives (reference, gravity)", "e - target",
                      "e without gravity"], rows), file=out)
        if res.liggghts_status in MEASURED:
            print(f"LIGGGHTS (single sphere, recommended {res.calibrated_key}, dt = {res.dt_recommended_s:.6g} s, "
                  f"{res.liggghts_n_steps} steps): e = {res.e_liggghts:.8g}, e - target = "
                  f"{res.e_liggghts - mat['e_target']:.3g} (expected about {res.expected_error:.2g} = "
                  f"{law.scheme_error_coefficient:g}/N)", file=out)
        else:
            print(f"LIGGGHTS: {res.liggghts_status} {res.liggghts_reason}".rstrip(), file=out)
        print(f"contact time t_c = {res.contact_time_s:.6g} s; recommended dt = t_c / {res.steps_per_contact:g} = "
              f"{res.dt_recommended_s:.6g} s (stability limit {res.dt_stability_limit_s:.3g} s); peak overlap "
              f"{res.overlap_max_over_radius:.3g} radii", file=out)
        print(f"two such particles meeting (m* = m/2, R* = r/2, no gravity): e = {_g(res.e_pair)}", file=out)
        for flag in res.flags:
            print(f"FLAG: {flag}", file=out)
        print("LIGGGHTS snippet:", file=out)
        print(res.snippet, file=out)
        print(file=out)


def run_calibrate(args, out):
    if args.cohesion is not None:  # cohesion: cli/calibrate_cohesion.py (gravity 0 unless given)
        try:
            return calibrate_cohesion.run(args, out)
        except (CalibrationError, LawInputError, ValueError) as err:
            raise InputError(str(err)) from None
    g = STANDARD_GRAVITY_M_PER_S2 if args.gravity is None else args.gravity
    if not g > 0:
        raise InputError(f"--gravity = {g!r}: must be > 0 m/s^2")
    if args.steps_per_contact is not None and not args.steps_per_contact >= MIN_STEPS_PER_CONTACT:
        raise InputError(f"--steps-per-contact = {args.steps_per_contact!r}: must be >= {MIN_STEPS_PER_CONTACT}")
    materials = materials_from_args(args, g)
    try:
        results = calibrate(materials, g, args.steps_per_contact, run_liggghts=not args.no_liggghts,
                            binary=args.liggghts, workdir=args.workdir)
    except (CalibrationError, LawInputError, ValueError) as err:
        raise InputError(str(err)) from None
    if args.json:
        out.write(to_json([r.as_dict() for r in results]))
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
        for name in dict.fromkeys(c.model for c in report.contacts):
            law = LAWS[name]
            print(f"note: {law.name} rows: stiffness is {law.stiffness_label}, damping {law.damping_label}, Pi is "
                  f"{law.pi_column}; e ref is the {'exact solution' if law.closed_form else 'converged reference'}",
                  file=out)
        rows = []
        for k, c in enumerate(report.contacts, start=1):
            switches = "".join(f" {s}" for s, on in c.settings.items() if on)
            rows.append([str(k), c.contact, f"{c.model}{switches}", _g(c.stiffness, 5), _g(c.damping, 5),
                         _g(c.pi, 4), _g(c.e_requested, 4), _g(c.e_exact, 6), _g(c.e_liggghts, 6),
                         _g(c.steps_per_contact, 4), _g(100.0 * c.dt_fraction_rayleigh, 3),
                         _g(c.expected_error, 2), _g(c.overlap_max_over_radius, 3), str(len(c.warnings))])
        print(_table(["#", "contact", "model", "stiffness", "damping", "Pi", "e asked", "e ref", "e LIGGGHTS",
                      "steps/contact", "dt % Rayleigh", "error C/N", "overlap/r", "warnings"], rows), file=out)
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
    if report.tangential:
        print(format_tangential(report.tangential), file=out)
    if report.rolling:
        print(format_rolling(report.rolling), file=out)
    cohesive = [c.cohesion for c in report.contacts if c.cohesion is not None]
    if cohesive:
        print(format_cohesion(cohesive), file=out)
    print(f"{report.n_warnings()} warning(s)", file=out)


def format_tangential(tables):
    """Text of the tangential tables (one block per contact)."""
    lines = []
    for t in tables:
        on = ", ".join(f"{k} {'on' if v else 'off'}" for k, v in t.settings.items())
        lines.append(f"tangential: {t.contact}: model {t.model} tangential {t.tangential} ({t.source}, line "
                     f"{t.source_line}){'; ' + on if on else ''}")
        if t.status in ("not interpreted", "not measured"):
            lines += [f"  {t.status}: {w}" for w in t.warnings]
            continue
        lines.append(f"  mu = {t.friction:g}, {t.impact_speed_m_per_s:g} m/s, dt = {t.timestep_s:.3g} s "
                     f"({t.steps_per_contact:.3g} steps per contact); sliding throughout above "
                     f"{t.threshold_rigid_deg:.2f} deg (rigid) / {t.threshold_liggghts_deg:.2f} deg (LIGGGHTS' spring)"
                     f"; LIGGGHTS {t.status}, replica {_replica_verdict(t)}")
        if not t.rows:  # a header over nothing would read as an empty result
            lines.append("  no rows: each row is LIGGGHTS' run of one impact angle, against its replica")
        else:
            lines.append(f"  {'angle':>6}  {'e_n':>8}  {'e_t':>8}  {'e_t limit':>9}  {'spin [rad/s]':>12}  "
                         f"{'limit':>10}  {'rebound [deg]':>13}  {'limit':>7}  regime")
        for r in t.rows:
            lines.append(f"  {r.incidence_deg:6.1f}  {r.e_n:8.5f}  {r.e_t:8.5f}  {r.e_t_theory:9.5f}  "
                         f"{r.spin_rad_per_s:12.5g}  {r.spin_theory_rad_per_s:10.5g}  {r.rebound_angle_deg:13.3f}  "
                         f"{r.rebound_angle_theory_deg:7.3f}  {'sliding' if r.sliding_theory else 'rolling (rigid)'}")
        lines += [f"  WARNING: {w}" for w in t.warnings]
    return "\n".join(lines)


def format_rolling(tables):
    """Text of the rolling tables (one block per contact)."""
    lines = []
    for t in tables:
        props = ", ".join(f"{k} {v:g}" for k, v in t.properties.items())
        lines.append(f"rolling: {t.contact}: model {t.model} rolling_friction {t.rolling_friction} ({t.source}, line "
                     f"{t.source_line}){'; ' + props if props else ''}")
        if t.status != "ok":
            lines += [f"  {t.status}: {w}" for w in t.warnings]
            continue
        period = "" if math.isnan(t.rolling_period_s) else (
            f"; rocking at rest: period {t.rolling_period_s:.3g} s, damping ratio {t.rocking_damping_ratio:.3g}")
        lines.append(f"  v0 = {t.launch_speed_m_per_s:g} m/s, dt = {t.timestep_s:.3g} s; critical slope "
                     f"{t.critical_slope_deg:.3f} deg (LIGGGHTS' lever arm) / {t.critical_slope_rigid_deg:.3f} deg "
                     f"(rigid){period}")
        if t.launch_note:
            lines.append(f"  note: {t.launch_note}")
        lines.append(f"  {'launch':>6}  {'slope':>7}  {'stop [s]':>10}  {'theory':>10}  {'distance [m]':>12}  "
                     f"{'theory':>10}  {'rigid':>10}  {'after the stop':<14}  replica")
        for r in t.rows:
            lines.append(f"  {r.launch:>6}  {r.slope_deg:7.3f}  {r.stop_time_s:10.4g}  {r.stop_time_theory_s:10.4g}  "
                         f"{r.stop_distance_m:12.4g}  {r.stop_distance_theory_m:10.4g}  {r.stop_distance_rigid_m:10.4g}"
                         f"  {r.after_stop:<14}  {'bit-identical' if r.replica_identical else 'DIFFERS'}")
        lines += [f"  WARNING: {w}" for w in t.warnings]
    return "\n".join(lines)


def format_cohesion(tables):
    """Text of the cohesion tables (one block per contact with a cohesion model)."""
    lines = []
    for t in tables:
        props = ", ".join(f"{k} {v:g}" for k, v in t.properties.items() if not isinstance(v, bool))
        on = [k for k, v in t.properties.items() if v is True]
        lines.append(f"cohesion: {t.contact}: model {t.model} cohesion {t.cohesion} ({t.source}, line "
                     f"{t.source_line}){'; ' + props if props else ''}{''.join(f', {k} on' for k in on)}")
        if t.status != "ok":
            lines += [f"  {t.status}: {w}" for w in t.warnings]
            continue
        verdict = ("not compared" if t.replica_identical is None else
                   "bit-identical" if t.replica_identical else "DIFFERS")
        lig = _g(t.e_liggghts, 6) if t.liggghts_status in ("ok", "stuck") else t.liggghts_status
        lines.append(f"  v0 = {t.impact_speed_m_per_s:g} m/s, dt = {t.timestep_s:.3g} s ({t.n_steps} steps); "
                     f"LIGGGHTS {t.liggghts_status}, replica {verdict}")
        lines.append(f"  {'':<26}{'LIGGGHTS':>12}  {'replica':>12}  {'reference':>12}")
        lines.append(f"  {'e with cohesion':<26}{lig:>12}  {_g(t.e_replica, 6):>12}  {_g(t.e_reference, 6):>12}")
        lines.append(f"  {'sticking speed [m/s]':<26}{'':>12}  {_g(t.sticking_speed_dt_m_per_s, 6):>12}  "
                     f"{_g(t.sticking_speed_reference_m_per_s, 6):>12}  (replica: at the deck's dt, as LIGGGHTS)")
        closed = ("" if math.isnan(t.resting_overlap_closed_form_m) else
                  f"  (closed form {_g(t.resting_overlap_closed_form_m, 6)})")
        lines.append(f"  {'resting overlap [m]':<26}{'':>12}  {'':>12}  {_g(t.resting_overlap_m, 6):>12}{closed}")
        if not math.isnan(t.rupture_distance_m):
            lines.append(f"  {'rupture distance [m]':<26}{'':>12}  {'':>12}  {_g(t.rupture_distance_m, 6):>12}")
        if t.liggghts_reason:
            lines.append(f"  LIGGGHTS: {t.liggghts_status}: {t.liggghts_reason}")
        lines += [f"  WARNING: {w}" for w in t.warnings]
    return "\n".join(lines)


def _replica_verdict(table):
    if table.status == "not run":
        return "not compared"
    return "bit-identical" if table.replica_identical else "DIFFERS"


def _check_one(args, deck, workdir):
    try:
        return check_deck(deck, args.impact_velocity, args.error_target, run_liggghts=not args.no_liggghts,
                          binary=args.liggghts, workdir=workdir)
    except (DeckReadError, CheckInputError) as err:
        raise InputError(str(err)) from None


def run_check(args, out):
    if len(args.deck) == 1:
        report = _check_one(args, args.deck[0], args.workdir)
        if args.json:
            out.write(report_json(report))
        else:
            print_check(report, out)
        return EXIT_WARNINGS if args.strict and report.n_warnings() else EXIT_OK
    return run_check_many(args, out)


def run_check_many(args, out):
    """Every deck of ``args.deck``, each on its own (a failing deck is named in the summary; the others go on),
    then the summary table; the exit code is the worst of the decks'."""
    names = deck_names(args.deck)
    records, codes = {}, []
    for k, (name, deck) in enumerate(names.items()):
        workdir = None if args.workdir is None else str(Path(args.workdir) / name)
        try:
            report = _check_one(args, str(deck), workdir)
        except (InputError, LiggghtsError) as err:
            kind = "LIGGGHTS error" if isinstance(err, LiggghtsError) else "error"
            print(f"mastercurve check: {deck}: {kind}: {err}", file=sys.stderr)
            records[name] = failure_record(deck, err)
            codes.append(EXIT_LIGGGHTS if isinstance(err, LiggghtsError) else EXIT_INPUT)
            continue
        records[name] = report_record(report)
        codes.append(EXIT_WARNINGS if args.strict and report.n_warnings() else EXIT_OK)
        if not args.json:
            print_check(report, out)
            print(file=out)
    rows = [summary_row(name, record) for name, record in records.items()]
    if args.json:
        out.write(to_json({"reports": list(records.values()), "summary": rows}))
    else:
        print(f"summary of {len(rows)} decks:", file=out)
        print(_table(list(SUMMARY_COLUMNS), [[str(r[c]) for c in SUMMARY_COLUMNS] for r in rows]), file=out)
    return max(codes, key=lambda c: (c != EXIT_OK, c))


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
