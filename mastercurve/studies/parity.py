"""The paper's Fig. 3 as numbers: e predicted by eq 11, eq 14 and our fit against LIGGGHTS' e.

Lim (2008) compares, for every simulated case, e from the simulation with e
predicted by eq 11 and by eq 14, in two ranges of e (0-0.2 and 0.2-1.0), and
finds that both correlations under-predict below e = 0.2.  `parity_table` puts
the predictions of every fitted case side by side (the points of
``results/parity.png``); `parity_summary` measures, per range and predictor, how
far the prediction is off (``results/parity.json``).  Every formula comes from
`mastercurve.physics`: eq 11 and eq 14 from ``paper``, the cubic fitted to
LIGGGHTS evaluated by ``paper.restitution_eq11`` with its coefficients.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..physics.paper import restitution_eq11, restitution_eq14
from .master_curve import FIT_PI_RANGE, fit_points

# The paper's two panels (Fig. 3a, b): ranges of the simulated e, [low, high).
E_RANGES = {"0-0.2": (0.0, 0.2), "0.2-1.0": (0.2, 1.0)}
# Predictors of e compared with LIGGGHTS' e, by column of `parity_table`.
PREDICTORS = {
    "e_eq11": "paper eq 11",
    "e_eq14": "paper eq 14 (Tsuji)",
    "e_fit": "cubic fitted to LIGGGHTS",
    "e_exact": "exact, with gravity",
}


def parity_table(cases, fit_coefficients):
    """One row per fitted case: LIGGGHTS' e and each predictor's e.

    Parameters
    ----------
    cases : DataFrame
        ``results/cases.csv``.  The rows used are those the master curve is
        fitted to (`mastercurve.summary.fit_points`: contact scene, ``ok``,
        limitForce off, ``FIT_PI_RANGE``), the range of eq 11 (its root is Pi = 1).
    fit_coefficients : sequence of 4 float
        The cubic fitted to LIGGGHTS (``results/fit.json``), highest power first.

    Returns
    -------
    DataFrame
        ``case_id``, ``Pi``, ``e_liggghts`` and the columns of `PREDICTORS`.
    """
    pts = fit_points(cases)
    return pd.DataFrame({
        "case_id": pts["case_id"].to_numpy(),
        "Pi": pts["Pi"].to_numpy(),
        "e_liggghts": pts["e_liggghts"].to_numpy(),
        "e_eq11": restitution_eq11(pts["Pi"]),
        "e_eq14": restitution_eq14(pts["eta"], pts["rho"], pts["kappa"], pts["diameter"]),
        "e_fit": restitution_eq11(pts["Pi"], fit_coefficients),
        "e_exact": pts["e_exact"].to_numpy(),
    })


def offsets(predicted, measured):
    """How far ``predicted`` is off ``measured`` (finite pairs only).

    Returns
    -------
    dict
        ``n``; ``mean`` and ``min`` of ``predicted - measured`` (negative:
        under-predicts; ``min`` is the worst under-prediction); ``max_abs``;
        ``worst``: the signed offset of largest magnitude;
        ``mean_relative`` of ``predicted / measured - 1``; ``fraction_below``:
        the share of points the predictor under-predicts.
    """
    predicted = np.asarray(predicted, dtype=float)
    measured = np.asarray(measured, dtype=float)
    keep = np.isfinite(predicted) & np.isfinite(measured)
    d = predicted[keep] - measured[keep]
    if d.size == 0:
        return {"n": 0, "mean": np.nan, "min": np.nan, "max_abs": np.nan, "worst": np.nan, "mean_relative": np.nan,
                "fraction_below": np.nan}
    return {"n": int(d.size), "mean": float(d.mean()), "min": float(d.min()), "max_abs": float(np.abs(d).max()),
            "worst": float(d[np.argmax(np.abs(d))]),
            "mean_relative": float(np.mean(d / measured[keep])), "fraction_below": float(np.mean(d < 0.0))}


def parity_summary(table):
    """Offsets of each predictor from LIGGGHTS' e, per range of e (``results/parity.json``)."""
    ranges = {}
    for name, (low, high) in E_RANGES.items():
        # the top of the last range is closed: e = 1 (no damping) belongs to it
        inside = (table["e_liggghts"] >= low) & ((table["e_liggghts"] < high) | (high == 1.0))
        rows = table[inside]
        ranges[name] = {"e_range": [low, high], "n_cases": int(len(rows)),
                        **{col: offsets(rows[col], rows["e_liggghts"]) for col in PREDICTORS}}
    return {"reference": "e_liggghts (LIGGGHTS, contact scene, limitForce off)",
            "offset": "predicted - e_liggghts; negative: the predictor under-predicts",
            "pi_range": list(FIT_PI_RANGE), "predictors": PREDICTORS, "ranges": ranges}
