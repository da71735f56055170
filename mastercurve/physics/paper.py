"""The paper's two correlations (Lim 2008): the master equation and Tsuji's form.

References
----------
Lim, E. W. C. (2008). Master curve for the discrete-element method.
    Ind. Eng. Chem. Res. 47, 481-485; eq 11 and eq 14.
"""

from __future__ import annotations

import numpy as np

PAPER_DT_S = 1e-8  # the paper's fixed time step (19,145 points at dt = 1e-8 s)
EQ11_COEFFICIENTS = (-0.8, 1.9, -2.1, 1.0)
"""Coefficients of eq 11, highest power of Pi first (``numpy.polyval`` order)."""


def restitution_eq11(pi, coefficients=EQ11_COEFFICIENTS):
    """Master calibration equation (eq 11): ``e = -0.8 Pi^3 + 1.9 Pi^2 - 2.1 Pi + 1``.

    ``coefficients`` (highest power first) lets the same function evaluate a
    refitted cubic of eq 11's form.  The cubic is returned as is, including
    where it is negative or rising (Pi past its first root, about 0.93).
    """
    return np.polyval(np.asarray(coefficients, dtype=float), np.asarray(pi, dtype=float))


def restitution_eq14(eta_N_s_per_m, density_kg_per_m3, kappa_N_per_m, diameter_m):
    """Tsuji-type relation as printed in the paper (eq 14).

    ``e = exp(-2.2 eta / sqrt(rho kappa D^3 - 0.5 eta^2))``; NaN where the
    root's argument is negative (``Pi > sqrt(2)``, beyond the relation's range).
    """
    eta = np.asarray(eta_N_s_per_m, dtype=float)
    d = np.asarray(diameter_m, dtype=float)
    radicand = density_kg_per_m3 * kappa_N_per_m * d * d * d - 0.5 * eta * eta
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(radicand > 0.0, np.exp(-2.2 * eta / np.sqrt(np.where(radicand > 0.0, radicand, 1.0))), np.nan)


def restitution_eq14_of_pi(pi):
    """Eq 14 written in Pi alone: ``exp(-2.2 Pi / sqrt(1 - 0.5 Pi^2))`` (same formula, divided through)."""
    pi = np.asarray(pi, dtype=float)
    radicand = 1.0 - 0.5 * pi * pi
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(radicand > 0.0, np.exp(-2.2 * pi / np.sqrt(np.where(radicand > 0.0, radicand, 1.0))), np.nan)
