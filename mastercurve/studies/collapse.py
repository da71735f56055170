"""Laws with a Pi group of their own against the paper's master curve: ``results/hertz.csv`` and ``hertz.json``.

Every law of :data:`mastercurve.models.LAWS` names its Pi group
(``pi_column``).  The paper's group ``Pi = eta / sqrt(rho kappa D^3)``
(``PAPER_PI``) is the master curve itself; a law with a group of its own (the
Hertz laws' ``Pi_hertz``) is asked whether one constant ``lambda`` puts its
points on the linear master curve without gravity,
``e = e_lin(lambda Pi_law)`` with ``e_lin(Pi) = exp(-pi zeta / sqrt(1 - zeta^2))``,
``zeta = Pi / PI_CRITICAL`` (:mod:`mastercurve.physics.linear`).
:func:`fit_collapse` measures ``lambda`` from the points; the law states the
constant its formulas give (``collapse_constant``, ``None``: it does not
collapse), e.g. ``2 / sqrt(5)`` for ``model hertz`` (Antypov & Elliott 2011,
docs/hertz.md).

Nothing here knows a law by name: the rows, their Pi group and the theory
constant come from the registry.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..models import LAWS
from ..physics.linear import PI_CRITICAL, restitution_limit_force_of_damping_ratio, restitution_of_damping_ratio

PAPER_PI = "Pi"  # the paper's group (Lim 2008, eq 10): its laws are the master curve, not compared with it
# A Pi group has rho D^3 where its damping group (alpha, eta / sqrt(m kappa) for the linear law) has the
# mass m = pi rho D^3 / 6, so Pi = sqrt(pi / 6) alpha for every law (physics/hertz.py, eq 3)
SQRT_PI_OVER_6 = PI_CRITICAL / 2.0
# Columns of results/hertz.csv (a contract: docs/hertz.md and tests read them), then the columns of any other law
# with a group of its own (table_columns)
TABLE_COLUMNS = [
    "case_id", "group", "model", "limit_force", "youngs_modulus", "poisson_ratio", "youngs_modulus_wall",
    "poisson_ratio_wall", "rho", "diameter", "h0", "impact_speed", "e_requested", "kn_hertz", "gamman_hertz",
    "k_hertz", "damping_hertz", "damping_exponent", "Pi_hertz", "alpha", "t_contact", "dt", "steps_per_contact",
    "e_liggghts", "e_numpy", "e_exact", "e_exact_no_gravity", "err_liggghts_exact", "err_liggghts_requested",
    "status", "overlap_max_over_radius",
]


def own_group_laws():
    """The laws whose Pi group is not the paper's, in registry order."""
    return [law for law in LAWS.values() if law.pi_column != PAPER_PI]


def paper_group_rows(cases):
    """The rows of ``cases`` whose law has the paper's Pi group (the linear master curve itself)."""
    return cases[cases["model"].map(lambda m: LAWS[m].pi_column == PAPER_PI).to_numpy(dtype=bool)]


def table_columns():
    """``TABLE_COLUMNS``, then each law's own columns not in it (its force parameters are the replica's inputs)."""
    extra = [c for law in own_group_laws() for c in law.columns + (law.pi_column,)
             if c not in TABLE_COLUMNS and c not in law.force_columns]
    return TABLE_COLUMNS + list(dict.fromkeys(extra))


def linear_curve(pi, limit_force=False):
    """Linear master curve without gravity, ``e_lin(Pi)`` (overlap or force criterion)."""
    zeta = np.asarray(pi, dtype=float) / PI_CRITICAL
    if limit_force:  # the force-criterion solver takes a flat array
        return restitution_limit_force_of_damping_ratio(zeta.ravel()).reshape(zeta.shape)
    return restitution_of_damping_ratio(zeta)


def pi_of_rows(rows):
    """Each row's own Pi group (its law's ``pi_column``), as a float array."""
    out = np.full(len(rows), np.nan)
    models = rows["model"].to_numpy()
    for model in np.unique(models):
        sel = models == model
        out[sel] = rows.loc[sel, LAWS[model].pi_column].to_numpy(dtype=float)
    return out


def collapse_table(cases):
    """The per-case table (:func:`table_columns`) of the rows whose law has a Pi group of its own, by ``case_id``.

    ``alpha`` is the law's damping group, ``Pi / sqrt(pi / 6)``; the errors are
    LIGGGHTS' against the reference and against the requested e (NaN where a
    law requests none).
    """
    names = [law.name for law in own_group_laws()]
    rows = cases[cases["model"].isin(names)].copy()
    rows["alpha"] = pi_of_rows(rows) / SQRT_PI_OVER_6
    rows["err_liggghts_exact"] = rows["e_liggghts"] - rows["e_exact"]
    rows["err_liggghts_requested"] = rows["e_liggghts"] - rows["e_requested"]
    return rows.sort_values("case_id")[table_columns()].reset_index(drop=True)


def fit_collapse(pi, e, limit_force=False, bounds=(0.3, 3.0)):
    """``lambda`` minimising the RMS of ``e - e_lin(lambda Pi)``; returns ``(lambda, rms, max)``.

    A grid search refined twice (each pass 2001 points over the last pass's
    two grid cells), so ``lambda`` is resolved to about 1e-9 of the range.
    """
    pi, e = np.asarray(pi, dtype=float), np.asarray(e, dtype=float)
    lo, hi = bounds
    for _ in range(3):
        grid = np.linspace(lo, hi, 2001)
        rms = np.sqrt(np.mean((e[None, :] - linear_curve(grid[:, None] * pi[None, :], limit_force)) ** 2, axis=1))
        best = int(np.argmin(rms))
        step = grid[1] - grid[0]
        lo, hi = grid[best] - step, grid[best] + step
    lam = float(grid[best])
    resid = e - linear_curve(lam * pi, limit_force)
    return lam, float(np.sqrt(np.mean(resid ** 2))), float(np.abs(resid).max())


def _stats(values):
    values = np.abs(np.asarray(values, dtype=float))
    return {"max": float(values.max()), "rms": float(np.sqrt(np.mean(values ** 2)))} if values.size else None


def summary_key(model, limit_force):
    """Key of one law and contact-end criterion in ``hertz.json``: ``hertz``, ``hertz_limit_force``, ..."""
    return f"{model}{'_limit_force' if limit_force else ''}"


def collapse_summary(table):
    """Measured figures per law and criterion: errors against the references and the collapse constant.

    ``liggghts_vs_requested`` where the law's rows request an e
    (``e_requested``); ``collapse.lambda_theory`` and ``theory_residual``
    where the law states a collapse constant.
    """
    out = {}
    for (model, lf), rows in table.groupby(["model", "limit_force"], sort=True):
        law = LAWS[model]
        ok = rows[rows["status"] == "ok"]
        entry = {
            "n_cases": int(len(rows)), "n_ok": int(len(ok)),
            "status_counts": {str(k): int(v) for k, v in rows["status"].value_counts().items()},
            "steps_per_contact_min": float(rows["steps_per_contact"].min()),
            "liggghts_vs_exact": _stats(ok["e_liggghts"] - ok["e_exact"]),
            "liggghts_vs_numpy_replica": _stats(ok["e_liggghts"] - ok["e_numpy"]),
            "liggghts_equals_replica_bitwise": bool((ok["e_liggghts"] == ok["e_numpy"]).all()),
        }
        if rows["e_requested"].notna().all():
            entry["liggghts_vs_requested"] = _stats(ok["e_liggghts"] - ok["e_requested"])
            entry["exact_no_gravity_vs_requested"] = _stats(ok["e_exact_no_gravity"] - ok["e_requested"])
        pts = ok[ok["e_liggghts"] > 0]
        if len(pts):
            lam, rms, mx = fit_collapse(pts[law.pi_column], pts["e_liggghts"], bool(lf))
            entry["collapse"] = {"lambda_fitted": lam, "residual_rms": rms, "residual_max": mx,
                                 "impact_speeds_m_per_s": sorted({round(float(v), 6) for v in pts["impact_speed"]})}
            if law.collapse_constant is not None:
                resid = pts["e_liggghts"] - linear_curve(law.collapse_constant * pts[law.pi_column], bool(lf))
                entry["collapse"]["lambda_theory"] = float(law.collapse_constant)
                entry["collapse"]["theory_residual"] = _stats(resid)
            # the same without gravity and time step: the reference's e_exact_no_gravity
            ref = ok[ok["e_exact_no_gravity"] > 0]
            lam, rms, mx = fit_collapse(ref[law.pi_column], ref["e_exact_no_gravity"], bool(lf))
            entry["collapse_no_gravity"] = {"lambda_fitted": lam, "residual_rms": rms, "residual_max": mx}
        out[summary_key(model, lf)] = entry
    return out


def read_table(path):
    """``results/hertz.csv`` as a DataFrame."""
    return pd.read_csv(path)
