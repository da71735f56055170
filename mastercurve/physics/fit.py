"""Least-squares fit of the master curve in the form of the paper's eq 11."""

from __future__ import annotations

import math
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
    """Fit ``e = a3 Pi^3 + a2 Pi^2 + a1 Pi + a0`` (eq 11's form) by ordinary least squares
    (:func:`least_squares`: the same doubles on every machine).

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
    pi2 = pi * pi
    coefficients = least_squares([pi2 * pi, pi2, pi, np.ones_like(pi)], e)
    residual = e - restitution_eq11(pi, coefficients)
    return CubicFit(coefficients=tuple(coefficients), pi_min=float(pi.min()), pi_max=float(pi.max()),
                    n_points=int(pi.size), residual_rms=math.sqrt(math.fsum(residual * residual) / residual.size),
                    residual_max=float(np.max(np.abs(residual))))


def _dot(a, b):
    """``a . b`` with one rounding (:func:`math.fsum` of the exact products' doubles)."""
    return math.fsum(a * b)


def least_squares(columns, y):
    """Coefficients ``c`` minimising ``|sum_j c_j columns[j] - y|`` by Householder QR, the same doubles on
    every machine.

    LAPACK's least squares (``np.polyfit``, ``np.linalg.lstsq``) sums in an order that depends on the BLAS
    build and the processor, so its last bits differ between machines (measured: 4e-15 in the cubic's
    coefficients of ``config/regression.yaml`` between two NumPy builds).  Here every sum is exactly rounded
    (:func:`math.fsum`) and every other operation is one IEEE operation on arrays, so the result depends on
    the data alone; the coefficient regression can then hold a golden to the last bit.

    Parameters
    ----------
    columns : sequence of array_like, each shape (n,)
        The columns of the design matrix (n >= their number, full rank).
    y : array_like, shape (n,)

    Returns
    -------
    list of float, one per column

    References
    ----------
    Golub, G. H., Van Loan, C. F. (2013). Matrix Computations, 4th ed., sec. 5.3.3 (Householder QR).
    """
    a = [np.array(c, dtype=float) for c in columns]
    y = np.array(y, dtype=float)
    m = len(a)
    for k in range(m):
        x = a[k][k:]
        norm = math.sqrt(_dot(x, x))
        if norm == 0.0:
            raise ValueError(f"column {k} of the design is dependent on the others (rank < {m})")
        v = x.copy()
        v[0] += math.copysign(norm, x[0])  # the reflection that maps x to -sign(x0) |x| e_1, without cancellation
        vv = _dot(v, v)
        for j in range(k, m):
            a[j][k:] -= (2.0 * _dot(v, a[j][k:]) / vv) * v
        y[k:] -= (2.0 * _dot(v, y[k:]) / vv) * v
    c = [0.0] * m
    for i in reversed(range(m)):  # R c = Q^T y, R upper triangular: a[j][i] is R[i, j]
        c[i] = (float(y[i]) - math.fsum(float(a[j][i]) * c[j] for j in range(i + 1, m))) / float(a[i][i])
    return c


def residuals(e_model, e_reference):
    """RMS and max of ``|e_model - e_reference|`` over finite pairs."""
    d = np.asarray(e_model, dtype=float) - np.asarray(e_reference, dtype=float)
    d = d[np.isfinite(d)]
    if d.size == 0:
        return float("nan"), float("nan")
    return float(np.sqrt(np.mean(d * d))), float(np.max(np.abs(d)))
