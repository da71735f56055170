"""From a target restitution ``e`` back to the dashpot ``eta``: exact and the paper's correlations.

Four inverses, all pure and vectorised over cases:

* :func:`eta_exact` inverts the exact rebound with gravity during the contact
  (:func:`mastercurve.physics.linear.exact_rebound`) by bisection on ``eta``;
* :func:`eta_no_gravity` inverts Tsuji's closed form (the same oscillator
  without gravity), which is also what LIGGGHTS' ``model hooke`` assumes;
* :func:`pi_eq11` inverts the paper's master equation (eq 11) on its range;
* :func:`pi_eq14` inverts the paper's eq 14 in closed form.

References
----------
Lim, E. W. C. (2008). Master curve for the discrete-element method.
    Ind. Eng. Chem. Res. 47, 481-485; eq 10, 11, 14.
Tsuji, Y., Tanaka, T., Ishida, T. (1992). Powder Technol. 71, 239-250.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .linear import STANDARD_GRAVITY_M_PER_S2, exact_rebound
from .paper import EQ11_COEFFICIENTS

# Bisection halvings on eta: the bracket [0, eta_critical] shrinks to the
# spacing of doubles after ~60; 100 leave a margin and cost nothing.
_BISECTION_STEPS = 100
# With limitForce on an over-damped contact still ends (where the force
# vanishes), so e(eta) only reaches 0 (stuck, with gravity) well past critical
# damping: bracket up to this many times eta_c.  Not a power of two, so that
# no midpoint lands exactly on eta_c.
LIMIT_FORCE_BRACKET = 50.0
# Samples of eq 11's derivative on [0, 1] to decide monotonicity.
_MONOTONE_SAMPLES = 1001


def critical_eta_N_s_per_m(mass_kg, kappa_N_per_m):
    """Critical damping ``eta_c = 2 sqrt(kappa m)`` (damping ratio 1) in N s/m."""
    return 2.0 * np.sqrt(np.asarray(kappa_N_per_m, dtype=float) * np.asarray(mass_kg, dtype=float))


def damping_ratio_of_restitution(e):
    """Damping ratio of Tsuji's relation solved for ``zeta``: ``-ln e / sqrt(pi^2 + ln^2 e)``.

    ``e = 1`` gives 0; ``e -> 0`` gives 1 (critical damping).  This is the
    relation LIGGGHTS' ``model hooke`` uses for ``gamman``
    (``normal_model_hooke.h``).  Raises ``ValueError`` outside ``0 < e <= 1``.
    """
    e = _check_restitution(e, allow_zero=False)
    log_e = np.log(e)
    return -log_e / np.sqrt(np.pi * np.pi + log_e * log_e)


def eta_no_gravity(mass_kg, kappa_N_per_m, e):
    """``eta`` (N s/m) giving restitution ``e`` without gravity (Tsuji 1992, inverted).

    ``eta = 2 zeta sqrt(kappa m)`` with ``zeta`` of :func:`damping_ratio_of_restitution`;
    exact inverse of :func:`mastercurve.physics.linear.restitution_no_gravity`.
    """
    return damping_ratio_of_restitution(e) * critical_eta_N_s_per_m(mass_kg, kappa_N_per_m)


class ExactInverse(NamedTuple):
    """Result of :func:`eta_exact`, arrays of shape ``(n,)``.

    Attributes
    ----------
    eta_N_s_per_m : the dashpot; NaN where ``reachable`` is False.
    e_achieved : exact ``e`` of that ``eta`` (the round trip).
    reachable : False where no ``eta`` below critical damping gives ``e``:
        with gravity the sphere sticks to the wall (``e = 0``) before critical
        damping, so targets closer to 0 than the bracket resolves are not met.
    """

    eta_N_s_per_m: np.ndarray
    e_achieved: np.ndarray
    reachable: np.ndarray


def eta_exact(mass_kg, kappa_N_per_m, e, impact_speed_m_per_s, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2,
              limit_force=False, tolerance=1e-10):
    """``eta`` (N s/m) whose exact rebound with gravity gives ``e``, by bisection.

    Parameters
    ----------
    mass_kg, kappa_N_per_m, e, impact_speed_m_per_s : array_like
        Sphere mass, spring stiffness, target restitution (``0 < e <= 1``)
        and the speed at first touch; broadcast together, shape ``(n,)``.
    gravity_m_per_s2 : float
        Gravity into the wall during contact (0: Tsuji's case).
    limit_force : bool
        Contact ends where the force vanishes (``limitForce on``).
    tolerance : float
        A target counts as reachable if the round trip ``|e(eta) - e|`` is
        at most this.

    Returns
    -------
    ExactInverse

    Notes
    -----
    ``e(eta)`` of :func:`~mastercurve.physics.linear.exact_rebound` decreases
    monotonically from 1 at ``eta = 0`` to 0 (stuck) before or at critical
    damping ``2 sqrt(kappa m)``, so bisection on that bracket converges to
    the unique root.  With ``limit_force`` the contact also ends when
    over-damped, and the bracket extends to ``LIMIT_FORCE_BRACKET`` times
    critical damping.  Near the sticking boundary ``e(eta)`` is steep (its
    slope diverges), so the doubles closest to the root may miss a tiny
    target by more than ``tolerance``; those are reported unreachable.
    """
    m, kappa, target, v0 = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        mass_kg, kappa_N_per_m, _check_restitution(e, allow_zero=False), impact_speed_m_per_s)))
    lo = np.zeros(m.shape)
    hi = critical_eta_N_s_per_m(m, kappa) * (LIMIT_FORCE_BRACKET if limit_force else 1.0)

    def e_of(eta):
        with np.errstate(invalid="ignore", over="ignore"):
            return exact_rebound(m, kappa, eta, v0, gravity_m_per_s2, limit_force=limit_force).e

    for _ in range(_BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        above = e_of(mid) > target  # too little damping
        lo = np.where(above, mid, lo)
        hi = np.where(above, hi, mid)
    # the closer of the two bracket ends
    e_lo, e_hi = e_of(lo), e_of(hi)
    use_lo = np.abs(e_lo - target) <= np.abs(e_hi - target)
    eta = np.where(use_lo, lo, hi)
    achieved = np.where(use_lo, e_lo, e_hi)
    reachable = np.abs(achieved - target) <= tolerance
    return ExactInverse(eta_N_s_per_m=np.where(reachable, eta, np.nan), e_achieved=achieved, reachable=reachable)


def eq11_is_monotone(coefficients=EQ11_COEFFICIENTS):
    """True if the cubic of eq 11's form strictly decreases on ``0 <= Pi <= 1``.

    For the paper's coefficients the derivative ``-2.4 Pi^2 + 3.8 Pi - 2.1``
    has no real root (discriminant ``3.8^2 - 4 * 2.4 * 2.1 < 0``) and is
    negative everywhere; a refitted cubic may not be.
    """
    derivative = np.polyder(np.asarray(coefficients, dtype=float))
    return bool(np.all(np.polyval(derivative, np.linspace(0.0, 1.0, _MONOTONE_SAMPLES)) < 0.0))


class Eq11Inverse(NamedTuple):
    """Result of :func:`pi_eq11`: ``Pi`` (NaN where out of range) and whether eq 11 covers ``e``."""

    pi: np.ndarray
    in_range: np.ndarray


def pi_eq11(e, coefficients=EQ11_COEFFICIENTS):
    """``Pi`` whose eq 11 value is ``e``, restricted to the paper's range ``0 <= Pi <= 1``.

    Eq 11 (``e = -0.8 Pi^3 + 1.9 Pi^2 - 2.1 Pi + 1``) was fitted on
    ``0 <= Pi <= 1``.  Its only real root is ``Pi = 1`` (it factors as
    ``(1 - Pi)(0.8 Pi^2 - 1.1 Pi + 1)``), so it never predicts ``e < 0`` there.
    The inverse is the real root of ``cubic(Pi) - e`` in ``[0, 1]``; it is
    unique where the cubic is monotone (:func:`eq11_is_monotone`).
    ``in_range`` is False where ``e`` lies outside ``[cubic(1), cubic(0)]``
    or the cubic is not monotone on ``[0, 1]`` (then the root is ambiguous).
    """
    e = np.asarray(e, dtype=float)
    coeffs = np.asarray(coefficients, dtype=float)
    flat = np.atleast_1d(e).ravel()
    out = np.full(flat.shape, np.nan)
    monotone = eq11_is_monotone(coeffs)
    lo_e, hi_e = np.polyval(coeffs, 1.0), np.polyval(coeffs, 0.0)
    for i, target in enumerate(flat):
        if not (monotone and lo_e <= target <= hi_e):
            continue
        shifted = coeffs.copy()
        shifted[-1] -= target
        roots = np.roots(shifted)
        real = roots[np.abs(roots.imag) <= 1e-12].real
        real = real[(real >= -1e-12) & (real <= 1.0 + 1e-12)]
        if real.size:
            out[i] = float(np.clip(real.min(), 0.0, 1.0))
    out = out.reshape(np.shape(e))
    return Eq11Inverse(pi=out, in_range=np.isfinite(out))


def pi_eq14(e):
    """``Pi`` whose eq 14 value is ``e``, in closed form.

    Eq 14 reads ``e = exp(-2.2 Pi / sqrt(1 - 0.5 Pi^2))``.  With
    ``L = -ln(e) / 2.2`` this is ``L^2 (1 - Pi^2 / 2) = Pi^2``, so
    ``Pi = L / sqrt(1 + L^2 / 2)``; ``e -> 0`` gives ``Pi -> sqrt(2)``.
    """
    e = _check_restitution(e, allow_zero=False)
    ell = -np.log(e) / 2.2
    return ell / np.sqrt(1.0 + 0.5 * ell * ell)


def _check_restitution(e, allow_zero):
    """``e`` as a float array; ``ValueError`` naming the value unless ``0 < e <= 1`` (or ``0 <= e``)."""
    arr = np.asarray(e, dtype=float)
    low_ok = arr >= 0.0 if allow_zero else arr > 0.0
    bad = ~(low_ok & (arr <= 1.0))
    if np.any(bad):
        first = float(np.atleast_1d(arr)[np.atleast_1d(bad)][0])
        valid = "0 <= e <= 1" if allow_zero else "0 < e <= 1"
        raise ValueError(f"restitution e = {first!r}: must satisfy {valid}")
    return arr


_KSECTION_POINTS = 33  # candidates per round of :func:`invert_decreasing`
_KSECTION_ROUNDS = 5  # each round shrinks the bracket by 32


def invert_decreasing(e_of, target, *, coarse_steps, fine_steps=None, scale=1.0, decades=3.0):
    """A damping parameter ``p >= 0`` with ``e_of(p) = target``, for ``e`` decreasing in ``p``.

    ``e_of(p_array, steps)`` evaluates the reference at several ``p`` at once
    (accuracy ``steps``).  The first bracket is ``0`` and ``scale 10^(-decades)``
    to ``scale 10^decades`` (log spaced); k-section rounds at ``coarse_steps``
    then shrink it, and three points at ``fine_steps`` (the reference's own
    accuracy when ``None``) give the value by linear interpolation.

    Returns ``(p, reachable)``; ``p`` is NaN when no bracketed ``p`` gives the target.
    """
    grid = np.concatenate([[0.0], scale * np.logspace(-decades, decades, _KSECTION_POINTS - 1)])
    values = e_of(grid, coarse_steps)
    if not values[-1] <= target <= values[0]:
        return float("nan"), False
    for _ in range(_KSECTION_ROUNDS):
        k = int(np.clip(np.argmax(values <= target), 1, grid.size - 1))
        grid = np.linspace(grid[k - 1], grid[k], _KSECTION_POINTS)
        values = e_of(grid, coarse_steps)
    k = int(np.clip(np.argmax(values <= target), 1, grid.size - 1))
    lo, hi = grid[k - 1], grid[k]
    width = hi - lo
    fine = np.array([max(lo - 4.0 * width, 0.0), 0.5 * (lo + hi), hi + 4.0 * width])
    e_fine = e_of(fine, fine_steps)
    if not e_fine[-1] <= target <= e_fine[0]:
        return float(0.5 * (lo + hi)), True
    return float(np.interp(target, e_fine[::-1], fine[::-1])), True
