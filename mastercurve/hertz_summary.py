"""The Hertz rows of ``results/cases.csv``: per-case table, collapse onto the linear curve, summary.

Collapse.  The linear master curve without gravity is ``e_lin(Pi) =
exp(-pi zeta / sqrt(1 - zeta^2))`` with ``zeta = Pi / PI_CRITICAL``
(:mod:`mastercurve.physics.linear`).  A Hertz case has the Hertzian
``Pi_H`` (:func:`mastercurve.physics.hertz.pi_hertz`); the question is whether
one constant ``lambda`` makes ``e_H = e_lin(lambda Pi_H)``.  For ``model hertz``
the answer follows from the formulas if LIGGGHTS' coefficient is exact
(Antypov & Elliott 2011): ``Pi_H = sqrt(pi/6) sqrt(5) |beta|`` and the linear
case with the same e has ``Pi = sqrt(pi/6) 2 |beta|``, so ``lambda = 2 / sqrt(5)``
for every e.  :func:`fit_collapse` measures ``lambda`` from the points.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .physics.linear import PI_CRITICAL, restitution_limit_force_of_damping_ratio, restitution_of_damping_ratio

LAMBDA_HERTZ_THEORY = 2.0 / math.sqrt(5.0)  # exact collapse constant of model hertz (module docstring)
HERTZ_TABLE_COLUMNS = [
    "case_id", "group", "model", "limit_force", "youngs_modulus", "poisson_ratio", "youngs_modulus_wall",
    "poisson_ratio_wall", "rho", "diameter", "h0", "impact_speed", "e_requested", "kn_hertz", "gamman_hertz",
    "k_hertz", "damping_hertz", "damping_exponent", "Pi_hertz", "alpha", "t_contact", "dt", "steps_per_contact",
    "e_liggghts", "e_numpy", "e_exact", "e_exact_no_gravity", "err_liggghts_exact", "err_liggghts_requested",
    "status", "overlap_max_over_radius",
]


def linear_curve(pi, limit_force=False):
    """Linear master curve without gravity, ``e_lin(Pi)`` (overlap or force criterion)."""
    zeta = np.asarray(pi, dtype=float) / PI_CRITICAL
    if limit_force:  # the force-criterion solver takes a flat array
        return restitution_limit_force_of_damping_ratio(zeta.ravel()).reshape(zeta.shape)
    return restitution_of_damping_ratio(zeta)


def hertz_table(cases):
    """The per-case table of the Hertz rows (``HERTZ_TABLE_COLUMNS``), sorted by ``case_id``."""
    rows = cases[cases["model"].isin(["hertz", "hertz_stiffness"])].copy()
    rows["alpha"] = rows["Pi_hertz"] / math.sqrt(math.pi / 6.0)
    rows["err_liggghts_exact"] = rows["e_liggghts"] - rows["e_exact"]
    rows["err_liggghts_requested"] = rows["e_liggghts"] - rows["e_requested"]
    return rows.sort_values("case_id")[HERTZ_TABLE_COLUMNS].reset_index(drop=True)


def fit_collapse(pi_hertz, e, limit_force=False, bounds=(0.3, 3.0)):
    """``lambda`` minimising the RMS of ``e - e_lin(lambda Pi_H)``; returns ``(lambda, rms, max)``.

    A grid search refined twice (each pass 2001 points over the last pass's
    two grid cells), so ``lambda`` is resolved to about 1e-9 of the range.
    """
    pi_hertz, e = np.asarray(pi_hertz, dtype=float), np.asarray(e, dtype=float)
    lo, hi = bounds
    for _ in range(3):
        grid = np.linspace(lo, hi, 2001)
        rms = np.sqrt(np.mean((e[None, :] - linear_curve(grid[:, None] * pi_hertz[None, :], limit_force)) ** 2, axis=1))
        best = int(np.argmin(rms))
        step = grid[1] - grid[0]
        lo, hi = grid[best] - step, grid[best] + step
    lam = float(grid[best])
    resid = e - linear_curve(lam * pi_hertz, limit_force)
    return lam, float(np.sqrt(np.mean(resid ** 2))), float(np.abs(resid).max())


def _stats(values):
    values = np.abs(np.asarray(values, dtype=float))
    return {"max": float(values.max()), "rms": float(np.sqrt(np.mean(values ** 2)))} if values.size else None


def hertz_summary(table):
    """Measured figures per model and criterion: errors against references and the collapse constant."""
    out = {"lambda_hertz_theory": LAMBDA_HERTZ_THEORY}
    for (model, lf), rows in table.groupby(["model", "limit_force"], sort=True):
        ok = rows[rows["status"] == "ok"]
        key = f"{model}{'_limit_force' if lf else ''}"
        entry = {
            "n_cases": int(len(rows)), "n_ok": int(len(ok)),
            "status_counts": {str(k): int(v) for k, v in rows["status"].value_counts().items()},
            "steps_per_contact_min": float(rows["steps_per_contact"].min()),
            "liggghts_vs_exact": _stats(ok["e_liggghts"] - ok["e_exact"]),
            "liggghts_vs_numpy_replica": _stats(ok["e_liggghts"] - ok["e_numpy"]),
            "liggghts_equals_replica_bitwise": bool((ok["e_liggghts"] == ok["e_numpy"]).all()),
        }
        if model == "hertz":
            entry["liggghts_vs_requested"] = _stats(ok["e_liggghts"] - ok["e_requested"])
            entry["exact_no_gravity_vs_requested"] = _stats(ok["e_exact_no_gravity"] - ok["e_requested"])
        pts = ok[ok["e_liggghts"] > 0]
        if len(pts):
            lam, rms, mx = fit_collapse(pts["Pi_hertz"], pts["e_liggghts"], bool(lf))
            entry["collapse"] = {"lambda_fitted": lam, "residual_rms": rms, "residual_max": mx,
                                 "impact_speeds_m_per_s": sorted({round(float(v), 6) for v in pts["impact_speed"]})}
            if model == "hertz":
                resid = pts["e_liggghts"] - linear_curve(LAMBDA_HERTZ_THEORY * pts["Pi_hertz"], bool(lf))
                entry["collapse"]["theory_residual"] = _stats(resid)
            # the same without gravity and time step: the RK4 reference's e_exact_no_gravity
            ref = ok[ok["e_exact_no_gravity"] > 0]
            lam, rms, mx = fit_collapse(ref["Pi_hertz"], ref["e_exact_no_gravity"], bool(lf))
            entry["collapse_no_gravity"] = {"lambda_fitted": lam, "residual_rms": rms, "residual_max": mx}
        out[key] = entry
    return out


def read_hertz_table(path):
    """``results/hertz.csv`` as a DataFrame."""
    return pd.read_csv(path)
