"""CI regression of the master-curve coefficients: records, tolerances, comparison, tables.

A *record* is what one run of the regression config produced: the cubic of
eq 11's form fitted to LIGGGHTS (``results/fit.json``), the settings that made
it and the LIGGGHTS version.  The golden file (``tests/golden/coefficients.json``)
is a record; :func:`compare` checks a new record against it within
:func:`fit_tolerances`, which propagate LIGGGHTS' discretisation error through
the least-squares fit (docs/regression.md has the derivation and the numbers).
Everything here is pure (no LIGGGHTS, no Snakemake) except the small file helpers
:func:`sources_digest`, :func:`read_yaml` and :func:`write_json`, and
:func:`check_run`, the ``regression`` and ``regression_update`` jobs on files.

References
----------
Lim, E. W. C. (2008). Master curve for the discrete-element method.
    Ind. Eng. Chem. Res. 47, 481-485; eq 11.
"""

from __future__ import annotations

import glob
import hashlib
import json
import os
from typing import NamedTuple

import numpy as np
import yaml

from ..io.files import write_text
from ..models import DEFAULT_LAW, LAWS
from ..pipeline.cases import read_cases
from ..physics.fit import fit_cubic
from ..physics.paper import EQ11_COEFFICIENTS, restitution_eq11
from ..studies.master_curve import COEFFICIENT_NAMES, FIT_PI_RANGE, fit_points

# the regression's law is the paper's (hooke/stiffness): its C, max |e_liggghts - e_exact| * N over the
# paper grid (0.579 at N = 1024, 0.580 at N = 2048), rounded up, stated once in its law module
E_ERROR_CONSTANT = LAWS[DEFAULT_LAW].scheme_error_coefficient
MACHINE_EPS = float(np.finfo(float).eps)
PAPER_ROUNDING = 0.05  # eq 11's coefficients are printed to one decimal: each is within +-0.05
PAPER_SCAN_MIN_PI = 0.3  # shortest fitting range [0, Pi_max] scanned against the paper
RECORD_VERSION = 1
NOT_DIGESTED = ("liggghts",)  # config keys that do not make a different regression
# Files whose change can move the coefficients (relative to the repository root).
SOURCE_PATTERNS = ("mastercurve/**/*.py", "scripts/*.py", "liggghts_templates/*", "workflow/rules/*.smk",
                   "workflow/schemas/*", "Snakefile", "config/config.yaml")


class Row(NamedTuple):
    """One line of the comparison table."""

    name: str
    golden: float
    now: float
    tolerance: float

    @property
    def difference(self):
        return self.now - self.golden

    @property
    def ok(self):
        return bool(abs(self.difference) <= self.tolerance)


class Comparison(NamedTuple):
    """Result of :func:`compare`: the table rows and the checks that are not numbers."""

    rows: list
    problems: list  # readable sentences; any problem fails the comparison

    @property
    def passed(self):
        return all(r.ok for r in self.rows) and not self.problems


def settings_digest(settings):
    """SHA-256 of the settings as canonical JSON (sorted keys): comments and layout do not count.

    The ``liggghts`` key (which binary) is left out: another binary must be
    comparable with the same golden; the record names the binary and version.
    """
    kept = {k: v for k, v in settings.items() if k not in NOT_DIGESTED}
    text = json.dumps(kept, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def sources_digest(root, patterns=SOURCE_PATTERNS):
    """SHA-256 over the relative paths and contents of the files under ``root`` matching ``patterns``."""
    digest = hashlib.sha256()
    # files only: liggghts_templates/* also matches the __pycache__ of its __init__.py (pyproject.toml)
    paths = sorted({f for p in patterns for f in glob.glob(os.path.join(root, p), recursive=True) if os.path.isfile(f)})
    for path in paths:
        digest.update(os.path.relpath(path, root).encode() + b"\0")
        with open(path, "rb") as f:
            digest.update(f.read())
    return digest.hexdigest()


def read_yaml(path):
    """A YAML file as loaded by PyYAML."""
    with open(path) as f:
        return yaml.safe_load(f)


def steps_per_contact_of(points):
    """The one steps-per-contact value of the fit points (rounded; ValueError if there are several)."""
    values = np.unique(np.round(points["steps_per_contact"].to_numpy(), 6))
    if values.size != 1:
        raise ValueError(f"the regression needs one steps per contact, got {values.tolist()}")
    return float(values[0])


def fit_tolerances(pi, steps_per_contact, n_steps_max, coefficients, e_error_constant=E_ERROR_CONSTANT):
    """Tolerances of the fitted coefficients and residuals from the discretisation error.

    Every LIGGGHTS point carries a discretisation error ``|delta_e| <= c / N``
    (``c = e_error_constant``, ``N`` steps per contact, first order) plus its
    round-off, bounded by ``n_steps_max * eps`` (one rounding per step).  With
    ``A`` the cubic's design matrix (rows ``Pi^3, Pi^2, Pi, 1``) and
    ``P = pinv(A)``, a perturbation moves the coefficients by ``P delta_e``,
    so ``|delta a_k| <= ||P_k||_1 max|delta_e|``; the least-squares solve adds
    ``cond(A) eps max|a|``.  The residual ``r = (I - H) e`` (``H = A P``, a
    projector) moves by ``(I - H) delta_e``: its RMS by at most
    ``max|delta_e|`` (``||I - H||_2 = 1``), its max by at most
    ``||I - H||_inf max|delta_e|``.

    Parameters
    ----------
    pi : array_like, shape (n,)
        Pi of the fitted points.
    steps_per_contact, n_steps_max : float
        ``N`` and the longest run in steps.
    coefficients : sequence of 4 float
        Fitted coefficients, highest power first (for the solve's round-off).

    Returns
    -------
    dict
        ``tolerance`` per quantity (``a3 .. a0``, ``residual_rms``,
        ``residual_max``) and the figures of the derivation.
    """
    pi = np.asarray(pi, dtype=float)
    design = np.vander(pi, 4)
    pinv = np.linalg.pinv(design)
    row_l1 = np.abs(pinv).sum(axis=1)
    projector_inf = float(np.abs(np.eye(pi.size) - design @ pinv).sum(axis=1).max())
    condition = float(np.linalg.cond(design))
    e_discretisation = e_error_constant / float(steps_per_contact)
    e_roundoff = float(n_steps_max) * MACHINE_EPS
    e_bound = e_discretisation + e_roundoff
    solve_roundoff = condition * MACHINE_EPS * float(np.max(np.abs(coefficients)))
    tolerance = {name: float(l1 * e_bound + solve_roundoff) for name, l1 in zip(COEFFICIENT_NAMES, row_l1)}
    tolerance["residual_rms"] = float(e_bound)
    tolerance["residual_max"] = float(projector_inf * e_bound)
    return {
        "e_error_constant": float(e_error_constant),
        "steps_per_contact": float(steps_per_contact),
        "e_discretisation_bound": float(e_discretisation),
        "e_roundoff_bound": e_roundoff,
        "e_bound": float(e_bound),
        "n_points": int(pi.size),
        "pinv_row_l1": dict(zip(COEFFICIENT_NAMES, (float(v) for v in row_l1))),
        "residual_projector_inf_norm": projector_inf,
        "design_condition_number": condition,
        "solve_roundoff": solve_roundoff,
        "tolerance": tolerance,
    }


def make_record(fit, cases, settings, config_path, liggghts, created):
    """The record of one regression run.

    Parameters
    ----------
    fit : dict
        ``results/fit.json`` of the run (the pipeline's own fit).
    cases : pandas.DataFrame
        ``results/cases.csv`` of the run.
    settings : dict
        The regression config as loaded (what made the run).
    config_path : str
        Where the config lives, as given to the pipeline.
    liggghts : dict
        ``binary`` (resolved path) and ``version`` (LIGGGHTS' banner line).
    created : str
        ISO date of the run.
    """
    points = fit_points(cases)
    n = steps_per_contact_of(points)
    coefficients = fit["fit"]["coefficients"]
    liggghts_error = np.abs(points["e_liggghts"].to_numpy() - points["e_exact"].to_numpy())
    return {
        "record_version": RECORD_VERSION,
        "what": "cubic of eq 11's form fitted to LIGGGHTS e of the regression config (docs/regression.md)",
        "created": created,
        "liggghts": {"binary": liggghts["binary"], "version": liggghts["version"]},
        "config": {"path": config_path, "settings_sha256": settings_digest(settings), "settings": settings},
        "steps_per_contact": n,
        "fit": {
            "form": fit["form"],
            "pi_range": fit["fit"]["pi_range"],
            "n_points": int(fit["fit"]["n_points"]),
            "coefficients": {k: float(coefficients[k]) for k in COEFFICIENT_NAMES},
            "residual_rms": float(fit["fit"]["residual_rms"]),
            "residual_max": float(fit["fit"]["residual_max"]),
        },
        "liggghts_vs_exact_max": float(liggghts_error.max()),
        "tolerances": fit_tolerances(points["Pi"], n, points["n_steps"].max(),
                                     [coefficients[k] for k in COEFFICIENT_NAMES]),
    }


def compare(golden, now):
    """Compare a record with the golden record.

    The tolerances are the new record's (:func:`fit_tolerances` of its own
    points); the number of fitted points, the steps per contact and the
    settings must be equal, and the premise of the tolerances must hold:
    ``max |e_liggghts - e_exact| <= c / N`` on the new run.

    Returns
    -------
    Comparison
    """
    tol = now["tolerances"]["tolerance"]
    rows = [Row(k, golden["fit"]["coefficients"][k], now["fit"]["coefficients"][k], tol[k])
            for k in COEFFICIENT_NAMES]
    rows += [Row(k, golden["fit"][k], now["fit"][k], tol[k]) for k in ("residual_rms", "residual_max")]
    problems = []
    if now["config"]["settings_sha256"] != golden["config"]["settings_sha256"]:
        problems.append(f"the regression config differs from the one that made the golden "
                        f"(settings sha256 {now['config']['settings_sha256'][:12]} vs "
                        f"{golden['config']['settings_sha256'][:12]}): regenerate the golden on purpose")
    if now["steps_per_contact"] != golden["steps_per_contact"]:
        problems.append(f"steps per contact {now['steps_per_contact']:g} vs golden {golden['steps_per_contact']:g}")
    if now["fit"]["n_points"] != golden["fit"]["n_points"]:
        problems.append(f"{now['fit']['n_points']} fitted points vs golden {golden['fit']['n_points']}: "
                        "cases changed status (ok / stuck / invalid)")
    bound = now["tolerances"]["e_discretisation_bound"]
    if not now["liggghts_vs_exact_max"] <= bound:
        problems.append(f"max |e_liggghts - e_exact| = {now['liggghts_vs_exact_max']:.3e} exceeds the "
                        f"discretisation bound c / N = {bound:.3e} that the tolerances assume")
    return Comparison(rows, problems)


def format_comparison(comparison, golden, now):
    """The readable report of :func:`compare`: versions, the table, the verdict."""
    lines = [f"golden : {golden['liggghts']['version']} ({golden['liggghts']['binary']}), {golden['created']}",
             f"now    : {now['liggghts']['version']} ({now['liggghts']['binary']}), {now['created']}",
             f"config : {now['config']['path']}, {now['steps_per_contact']:g} steps per contact, "
             f"{now['fit']['n_points']} points, Pi in {now['fit']['pi_range']}",
             f"tolerance from max |delta e| = c / N + round-off = {now['tolerances']['e_error_constant']:g} / "
             f"{now['steps_per_contact']:g} + {now['tolerances']['e_roundoff_bound']:.1e} = "
             f"{now['tolerances']['e_bound']:.3e}; max |e_liggghts - e_exact| now {now['liggghts_vs_exact_max']:.3e}",
             ""]
    lines += table(["quantity", "golden", "now", "difference", "tolerance", ""],
                   [[r.name, f"{r.golden:.10f}", f"{r.now:.10f}", f"{r.difference:+.3e}", f"{r.tolerance:.3e}",
                     "ok" if r.ok else "DRIFT"] for r in comparison.rows])
    lines += [""] + [f"problem: {p}" for p in comparison.problems]
    lines.append("regression: PASSED" if comparison.passed else "regression: FAILED (coefficients drifted; if the "
                 "change is intended, regenerate the golden: snakemake --cores 2 regression_update)")
    return "\n".join(lines)


def paper_comparison(points, e_error_constant=E_ERROR_CONSTANT):
    """Eq 11's coefficients against cubics fitted to LIGGGHTS over ``[0, Pi_max]``.

    A coefficient agrees if ``|ours - paper| <= 0.05 + tol``: 0.05 from the
    paper's rounding to one decimal, ``tol`` our own discretisation bound
    (:func:`fit_tolerances`) on that range.  ``Pi_max`` runs over the
    distinct Pi of the fit points from ``PAPER_SCAN_MIN_PI`` to the end of
    ``FIT_PI_RANGE``.

    Parameters
    ----------
    points : pandas.DataFrame
        Fit points (:func:`mastercurve.studies.master_curve.fit_points`) with ``Pi``,
        ``e_liggghts``, ``steps_per_contact``, ``n_steps``.

    Returns
    -------
    dict
        ``ranges``: one entry per ``Pi_max`` (coefficients, differences,
        tolerances, ``agree``); ``full_range``: the entry for ``FIT_PI_RANGE``;
        ``agreeing_pi_max``: the ``Pi_max`` where all four agree;
        ``curve_max_deviation`` (at ``curve_max_deviation_pi``): max of
        ``|eq 11 - e_liggghts|`` over the points.
    """
    n = steps_per_contact_of(points)
    n_steps_max = points["n_steps"].max()
    paper = np.asarray(EQ11_COEFFICIENTS)
    ranges = []
    for pi_max in np.unique(points["Pi"].to_numpy()):
        if pi_max < PAPER_SCAN_MIN_PI - 1e-12:
            continue
        part = points[points["Pi"] <= pi_max]
        fit = fit_cubic(part["Pi"], part["e_liggghts"])
        ours = np.asarray(fit.coefficients)
        own = fit_tolerances(part["Pi"], n, n_steps_max, ours, e_error_constant)["tolerance"]
        tol = np.array([PAPER_ROUNDING + own[k] for k in COEFFICIENT_NAMES])
        diff = ours - paper
        ranges.append({"pi_max": float(pi_max), "n_points": fit.n_points,
                       "coefficients": dict(zip(COEFFICIENT_NAMES, ours.tolist())),
                       "difference": dict(zip(COEFFICIENT_NAMES, diff.tolist())),
                       "tolerance": dict(zip(COEFFICIENT_NAMES, tol.tolist())),
                       "agree": bool(np.all(np.abs(diff) <= tol))})
    full = [r for r in ranges if abs(r["pi_max"] - FIT_PI_RANGE[1]) < 1e-12]
    deviation = np.abs(restitution_eq11(points["Pi"].to_numpy()) - points["e_liggghts"].to_numpy())
    worst = int(np.argmax(deviation))
    return {"paper": dict(zip(COEFFICIENT_NAMES, paper.tolist())), "rounding": PAPER_ROUNDING,
            "ranges": ranges, "full_range": full[0] if full else None,
            "agreeing_pi_max": [r["pi_max"] for r in ranges if r["agree"]],
            "curve_max_deviation": float(deviation[worst]), "curve_max_deviation_pi": float(points["Pi"].iloc[worst])}


def format_paper_comparison(result):
    """Readable report of :func:`paper_comparison` with a plain verdict."""
    lines = ["paper eq 11 (Lim 2008) against cubics fitted to LIGGGHTS on 0 <= Pi <= Pi_max",
             f"tolerance per coefficient: {result['rounding']} (one-decimal rounding) + our discretisation bound", ""]
    full = result["full_range"]
    if full is not None:
        lines += table(["coefficient", "paper", "ours", "difference", "tolerance", ""],
                       [[k, f"{result['paper'][k]:+.2f}", f"{full['coefficients'][k]:+.4f}",
                         f"{full['difference'][k]:+.4f}", f"{full['tolerance'][k]:.4f}",
                         "agree" if abs(full["difference"][k]) <= full["tolerance"][k] else "DISAGREE"]
                        for k in COEFFICIENT_NAMES])
        lines.append("")
    lines += table(["Pi_max", "points"] + [f"{k} ours" for k in COEFFICIENT_NAMES] + ["all four agree"],
                   [[f"{r['pi_max']:.3g}", str(r["n_points"])] + [f"{r['coefficients'][k]:+.3f}"
                                                                  for k in COEFFICIENT_NAMES]
                    + ["yes" if r["agree"] else "no"] for r in result["ranges"]])
    agreeing = result["agreeing_pi_max"]
    lines.append("")
    if full is not None:
        lines.append(f"verdict: over the paper's range 0 <= Pi <= {full['pi_max']:g} the paper's coefficients "
                     + ("AGREE with ours." if full["agree"] else "do NOT agree with ours."))
    if agreeing:
        lines.append(f"they agree with cubics fitted over 0 <= Pi <= Pi_max for Pi_max in "
                     f"{', '.join(f'{p:.3g}' for p in agreeing)} (scanned {result['ranges'][0]['pi_max']:.3g} .. "
                     f"{result['ranges'][-1]['pi_max']:.3g}).")
    else:
        lines.append("they agree with no fitting range 0 <= Pi <= Pi_max scanned.")
    lines.append(f"as a curve, eq 11 is at most {result['curve_max_deviation']:.4f} from the LIGGGHTS points "
                 f"(largest at Pi = {result['curve_max_deviation_pi']:.3g}).")
    return "\n".join(lines)


def format_update(old, new):
    """Old and new golden values side by side (for ``regression_update``)."""
    names = list(COEFFICIENT_NAMES) + ["residual_rms", "residual_max", "n_points"]

    def value(record, name):
        if record is None:
            return "-"
        fit = record["fit"]
        return f"{fit['coefficients'][name]:.10f}" if name in fit["coefficients"] else f"{fit[name]:.10g}"

    lines = [f"old golden: {old['liggghts']['version']}, {old['created']}" if old else "old golden: none",
             f"new golden: {new['liggghts']['version']}, {new['created']}", ""]
    lines += table(["quantity", "old", "new", "tolerance"],
                   [[k, value(old, k), value(new, k), f"{new['tolerances']['tolerance'][k]:.3e}"
                     if k in new["tolerances"]["tolerance"] else "exact"] for k in names])
    return "\n".join(lines)


def check_run(cases_path, fit_path, liggghts_path, config_path, golden_path, mode, created):
    """The regression run's record against the golden (``mode="compare"``) or written as the golden (``"update"``).

    Parameters
    ----------
    cases_path, fit_path : str
        ``cases.csv`` and ``fit.json`` of the regression run.
    liggghts_path : str
        JSON of the binary and version that ran it (``binary``, ``version``: :func:`~mastercurve.io.runner.liggghts_version`).
    config_path : str
        The regression config, as recorded in the golden (``config/regression.yaml``).
    golden_path : str
        The golden record; read in ``compare`` mode, (re)written in ``update`` mode.
    mode : str
        ``"compare"`` or ``"update"``.
    created : str
        ISO date of the run.

    Returns
    -------
    (str, bool)
        The report (comparison or old/new table, then the paper check) and whether it passed
        (an update always passes).
    """
    if mode not in ("compare", "update"):
        raise ValueError(f"mode {mode!r}: valid are 'compare' and 'update'")
    cases = read_cases(cases_path)
    with open(fit_path) as f:
        fit = json.load(f)
    with open(liggghts_path) as f:
        liggghts = json.load(f)
    now = make_record(fit, cases, read_yaml(config_path), config_path, liggghts, created)
    paper = format_paper_comparison(paper_comparison(fit_points(cases)))
    if mode == "update":
        old = None
        if os.path.exists(golden_path):
            with open(golden_path) as f:
                old = json.load(f)
        os.makedirs(os.path.dirname(golden_path) or ".", exist_ok=True)
        write_json(now, golden_path)
        return format_update(old, now) + f"\n\nwrote {golden_path}\n\n" + paper, True
    with open(golden_path) as f:
        golden = json.load(f)
    comparison = compare(golden, now)
    return format_comparison(comparison, golden, now) + "\n\n" + paper, comparison.passed


def table(header, rows):
    """Plain-text table, columns padded to their widest cell."""
    widths = [max(len(str(c)) for c in col) for col in zip(header, *rows)]
    fmt = "  ".join(f"{{:<{w}}}" if i == 0 else f"{{:>{w}}}" for i, w in enumerate(widths))
    return [fmt.format(*header).rstrip(), fmt.format(*("-" * w for w in widths))] + \
           [fmt.format(*r).rstrip() for r in rows]


def write_json(data, path):
    """Write ``data`` as indented, key-sorted JSON with a final newline, atomically."""
    write_text(json.dumps(data, indent=2, sort_keys=True) + "\n", path)
