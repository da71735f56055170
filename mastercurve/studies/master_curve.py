"""``results/fit.json``: the cubic of eq 11's form fitted to LIGGGHTS, and how each curve fares."""

from __future__ import annotations

import numpy as np

from ..models import FITTED_SCENES
from ..physics.fit import fit_cubic, residuals
from ..physics.linear import PI_CRITICAL, restitution_of_damping_ratio
from ..physics.paper import EQ11_COEFFICIENTS, restitution_eq11, restitution_eq14, restitution_eq14_of_pi

# eq 11 is a cubic with its only real root at Pi = 1 exactly (e = 0 there):
# the paper's curve covers 0 <= Pi <= 1, and so does our fit.
FIT_PI_RANGE = (0.0, 1.0)
COEFFICIENT_NAMES = ("a3", "a2", "a1", "a0")


def fit_points(cases):
    """Cases the master curve is fitted to: contact scene, status ``ok``, Pi in ``FIT_PI_RANGE``."""
    keep = (cases["scene"].isin(FITTED_SCENES) & (cases["status"] == "ok") & ~cases["limit_force"].astype(bool)
            & cases["Pi"].between(*FIT_PI_RANGE))
    return cases[keep]


def fit_summary(cases):
    """Dictionary written to ``results/fit.json``.

    Residuals are ``e_model - e_reference`` over the fitted points; "exact"
    is the exact solution with gravity at each point, "no_gravity_curve" the
    exact gravity-free curve ``e(Pi)`` on 1001 even points of the Pi range.
    """
    pts = fit_points(cases)
    fit = fit_cubic(pts["Pi"], pts["e_liggghts"])
    pi, e_l, e_x = pts["Pi"].to_numpy(), pts["e_liggghts"].to_numpy(), pts["e_exact"].to_numpy()
    eta, rho, kappa, d = (pts[c].to_numpy() for c in ("eta", "rho", "kappa", "diameter"))
    grid = np.linspace(*FIT_PI_RANGE, 1001)
    e_grid = restitution_of_damping_ratio(grid / PI_CRITICAL)

    def errors(model_points, model_grid):
        rms_x, max_x = residuals(model_points, e_x)
        rms_l, max_l = residuals(model_points, e_l)
        rms_g, max_g = residuals(model_grid, e_grid)
        return {"vs_exact": {"rms": rms_x, "max": max_x}, "vs_liggghts": {"rms": rms_l, "max": max_l},
                "vs_no_gravity_curve": {"rms": rms_g, "max": max_g}}

    return {
        "form": "e = a3 Pi^3 + a2 Pi^2 + a1 Pi + a0, Pi = eta / sqrt(rho kappa D^3)",
        "fit": {
            "data": "LIGGGHTS e of every ok case of the contact scene (limitForce off)",
            "pi_range": list(FIT_PI_RANGE),
            "weighting": "ordinary least squares, every point the same weight",
            "n_points": fit.n_points,
            "coefficients": dict(zip(COEFFICIENT_NAMES, fit.coefficients)),
            "residual_rms": fit.residual_rms,
            "residual_max": fit.residual_max,
            **errors(restitution_eq11(pi, fit.coefficients), restitution_eq11(grid, fit.coefficients)),
        },
        "paper_eq11": {"coefficients": dict(zip(COEFFICIENT_NAMES, EQ11_COEFFICIENTS)),
                       **errors(restitution_eq11(pi), restitution_eq11(grid))},
        "paper_eq14": errors(restitution_eq14(eta, rho, kappa, d), restitution_eq14_of_pi(grid)),
        "liggghts": {"vs_exact": dict(zip(("rms", "max"), residuals(e_l, e_x)))},
        "pi_critical": float(PI_CRITICAL),
    }
