"""Least-squares fit of the master curve in the form of the paper's eq 11."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .paper import restitution_eq11


class CubicFit(NamedTuple):
    """Coefficients (highest power of Pi first) and residuals of the fit."""

    coefficients: tuple[float, float, float, float]
    pi_min: float
    pi_max: float
    n_points: int
    residual_rms: float
    residual_max: float


def fit_cubic(pi, e, pi_max=None):
    """Fit ``e = a3 Pi^3 + a2 Pi^2 + a1 Pi + a0`` (eq 11's form) by ordinary least squares.

    Parameters
    ----------
    pi, e : array_like, shape (n,)
        Points of the master curve (the caller passes only valid, rebounding
        cases).  Every point has the same weight; the grid is even in Pi.
    pi_max : float, optional
        Use only points with ``Pi <= pi_max``.

    Returns
    -------
    CubicFit
    """
    pi = np.asarray(pi, dtype=float)
    e = np.asarray(e, dtype=float)
    keep = np.isfinite(pi) & np.isfinite(e)
    if pi_max is not None:
        keep &= pi <= pi_max
    pi, e = pi[keep], e[keep]
    if pi.size < 4:
        raise ValueError(f"a cubic needs at least 4 points, got {pi.size}")
    coefficients = np.polyfit(pi, e, 3)
    residual = e - restitution_eq11(pi, coefficients)
    return CubicFit(coefficients=tuple(float(c) for c in coefficients), pi_min=float(pi.min()),
                    pi_max=float(pi.max()), n_points=int(pi.size),
                    residual_rms=float(np.sqrt(np.mean(residual ** 2))),
                    residual_max=float(np.max(np.abs(residual))))


def residuals(e_model, e_reference):
    """RMS and max of ``|e_model - e_reference|`` over finite pairs."""
    d = np.asarray(e_model, dtype=float) - np.asarray(e_reference, dtype=float)
    d = d[np.isfinite(d)]
    if d.size == 0:
        return float("nan"), float("nan")
    return float(np.sqrt(np.mean(d * d))), float(np.max(np.abs(d)))
