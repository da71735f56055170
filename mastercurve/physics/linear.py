"""Closed-form rebound of a sphere on a linear spring-dashpot wall contact.

The sphere (mass ``m``) meets the wall with speed ``v0``; while the overlap
``x`` is positive the contact obeys

    m x'' = -kappa x - eta x' + m g,        x(0) = 0, x'(0) = v0,        (1)

(``g`` acts into the wall).  Written as ``y = x - x_eq`` with the static
overlap ``x_eq = m g / kappa``, ``gamma = eta / (2 m)`` and
``omega0 = sqrt(kappa / m)``, the solution is that of a damped oscillator,

    y(t)  = exp(-gamma t) [ A C(t) + (v0 + gamma A) S(t) ],      A = -x_eq,
    y'(t) = exp(-gamma t) [ v0 C(t) - (omega0^2 A + gamma v0) S(t) ],

with ``C = cos(wd t)``, ``S = sin(wd t) / wd`` when under-damped
(``wd = sqrt(omega0^2 - gamma^2)``), ``C = cosh``, ``S = sinh(w t) / w`` when
over-damped and ``C = 1``, ``S = t`` at critical damping.  Note
``omega0^2 A = -g``.

Contact ends at the first zero of the overlap (``criterion="overlap"``, what
LIGGGHTS does with ``limitForce off``); the rebound coefficient is
``e = -x'(t_end) / v0``, which equals ``sqrt(h / h0)`` of the paper because the
flight before and after contact is exact free fall.

Every function is pure and broadcasts over NumPy arrays (one element per case).

References
----------
Lim, E. W. C. (2008). Master curve for the discrete-element method.
    Ind. Eng. Chem. Res. 47, 481-485.
Tsuji, Y., Tanaka, T., Ishida, T. (1992). Lagrangian numerical simulation of
    plug flow of cohesionless particles in a horizontal pipe. Powder Technol.
    71, 239-250.
Schwager, T., Poeschel, T. (2007). Coefficient of restitution and linear-dashpot
    model revisited. Granular Matter 9, 465-469.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

STANDARD_GRAVITY_M_PER_S2 = 9.81  # the paper's and the decks' gravity
# Bisection halvings for the contact end: the bracket is < one period, so 80
# halvings reach the spacing of doubles for any t_c in the paper's range.
_BISECTION_STEPS = 80


def sphere_mass_kg(density_kg_per_m3, diameter_m):
    """Mass ``m = rho pi D^3 / 6`` of a sphere, in the operation order LIGGGHTS uses.

    LIGGGHTS' ``set density`` computes ``4 pi / 3 r^3 rho`` with ``r = D / 2``
    (``set.cpp``); using the same floating-point operations lets the NumPy
    replica of its integrator agree with it to the last bit.
    """
    radius = 0.5 * np.asarray(diameter_m, dtype=float)
    return 4.0 * np.pi / 3.0 * radius * radius * radius * density_kg_per_m3


def sphere_diameter_m(density_kg_per_m3, mass_kg):
    """Diameter ``D = (6 m / (pi rho))^(1/3)`` of the sphere of mass ``m`` and density ``rho``.

    The inverse of :func:`sphere_mass_kg` (up to rounding: that one follows
    LIGGGHTS' operation order, this one the closed form); e.g. the sphere of
    the reference problem with the effective mass ``m*`` of a pair.  Floats in,
    a float out; arrays broadcast.
    """
    return (6.0 * mass_kg / (np.pi * density_kg_per_m3)) ** (1.0 / 3.0)


def impact_speed_m_per_s(h0_m, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2):
    """Speed after a free fall from rest through ``h0``: ``v0 = sqrt(2 g h0)``."""
    return np.sqrt(2.0 * gravity_m_per_s2 * np.asarray(h0_m, dtype=float))


def contact_time_s(mass_kg, kappa_N_per_m):
    """Undamped contact duration ``t_c = pi sqrt(m / kappa)`` (half a period).

    This is the time scale the time step is chosen from: ``dt = t_c / N``.
    """
    return np.pi * np.sqrt(np.asarray(mass_kg, dtype=float) / kappa_N_per_m)


def damping_ratio(mass_kg, kappa_N_per_m, eta_N_s_per_m):
    """Damping ratio ``zeta = eta / (2 sqrt(kappa m))``; 1 is critical damping."""
    return np.asarray(eta_N_s_per_m, dtype=float) / (2.0 * np.sqrt(kappa_N_per_m * np.asarray(mass_kg)))


def pi_group(eta_N_s_per_m, density_kg_per_m3, kappa_N_per_m, diameter_m):
    """The paper's dimensionless damping ``Pi = eta / sqrt(rho kappa D^3)`` (Lim 2008, eq 10)."""
    d = np.asarray(diameter_m, dtype=float)
    return np.asarray(eta_N_s_per_m, dtype=float) / np.sqrt(density_kg_per_m3 * kappa_N_per_m * d * d * d)


def eta_from_pi(pi, density_kg_per_m3, kappa_N_per_m, diameter_m):
    """Inverse of :func:`pi_group`: ``eta = Pi sqrt(rho kappa D^3)`` in N s/m."""
    d = np.asarray(diameter_m, dtype=float)
    return np.asarray(pi, dtype=float) * np.sqrt(density_kg_per_m3 * kappa_N_per_m * d * d * d)


SQRT_PI_OVER_6 = np.sqrt(np.pi / 6.0)
"""``Pi = sqrt(pi/6) eta / sqrt(m kappa)`` for a sphere (``m = rho pi D^3 / 6``): the prefactor of every Pi group."""
PI_CRITICAL = 2.0 * SQRT_PI_OVER_6
"""Pi at critical damping: ``zeta = Pi / (2 sqrt(pi/6))`` for a sphere on a wall."""


def restitution_of_damping_ratio(zeta):
    """Exact e without gravity: ``exp(-pi zeta / sqrt(1 - zeta^2))``, 0 from critical damping on.

    This is Tsuji et al. (1992)'s relation (the paper's eq 9); eq 14 of Lim
    (2008) is the same formula with ``pi / sqrt(2 pi / 3)`` rounded to 2.2 and
    ``3 / (2 pi)`` to 0.5.  For a sphere on a wall ``zeta = Pi / PI_CRITICAL``.
    """
    zeta = np.asarray(zeta, dtype=float)
    under = zeta < 1.0
    safe = np.where(under, zeta, 0.0)
    return np.where(under, np.exp(-np.pi * safe / np.sqrt(1.0 - safe * safe)), 0.0)


def restitution_no_gravity(mass_kg, kappa_N_per_m, eta_N_s_per_m):
    """Exact e without gravity (Tsuji 1992) of a mass, spring and dashpot; see :func:`restitution_of_damping_ratio`."""
    return restitution_of_damping_ratio(damping_ratio(mass_kg, kappa_N_per_m, eta_N_s_per_m))


class Rebound(NamedTuple):
    """Exact outcome of one contact; arrays with one element per case.

    Attributes
    ----------
    e : restitution ``-x'(t_end) / v0``; 0 where the sphere never leaves.
    t_end_s : contact duration; ``inf`` where the sphere never leaves.
    overlap_max_m : largest overlap during the contact.
    leaves : False where the sphere stays on the wall for ever (``stuck``).
    t_separation_s : when the overlap is back to zero: ``t_end_s``, or later
        with the force criterion (the sphere still has to fly out of the overlap).
    """

    e: np.ndarray
    t_end_s: np.ndarray
    overlap_max_m: np.ndarray
    leaves: np.ndarray
    t_separation_s: np.ndarray


def _oscillator_basis(t, gamma, omega0_sq):
    """``C(t)`` and ``S(t)`` of the module docstring, for all damping regimes.

    ``S`` is written as ``t * sinc``-like products so that it stays accurate
    as the damping approaches critical (``wd -> 0``).
    """
    disc = omega0_sq - gamma * gamma  # wd^2, negative when over-damped
    w = np.sqrt(np.abs(disc))
    wt = w * t
    under = disc > 0.0
    with np.errstate(invalid="ignore", over="ignore"):
        c = np.where(under, np.cos(wt), np.cosh(wt))
        # sin(wt)/w = t sinc(wt/pi);  sinh(wt)/w = t * sinh(wt)/wt
        small = wt < 1e-8
        s_under = t * np.sinc(wt / np.pi)
        s_over = np.where(small, t, np.sinh(wt) / np.where(small, 1.0, w))
        s = np.where(under, s_under, s_over)
    return c, s


def _overlap_and_rate(t, v0, gamma, omega0_sq, x_eq):
    """Overlap ``x(t)`` and its rate ``x'(t)`` of equation (1)."""
    c, s = _oscillator_basis(t, gamma, omega0_sq)
    a = -x_eq
    decay = np.exp(-gamma * t)
    x = x_eq + decay * (a * c + (v0 + gamma * a) * s)
    xdot = decay * (v0 * c - (omega0_sq * a + gamma * v0) * s)
    return x, xdot


def exact_rebound(mass_kg, kappa_N_per_m, eta_N_s_per_m, impact_speed_m_per_s,
                  gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2, limit_force=False):
    """Exact rebound of equation (1) with gravity during the contact.

    Parameters
    ----------
    mass_kg, kappa_N_per_m, eta_N_s_per_m, impact_speed_m_per_s : array_like
        Sphere mass, spring stiffness, dashpot coefficient (absolute) and the
        speed at first touch; broadcast together, shape ``(n,)``.
    gravity_m_per_s2 : float
        Gravity acting into the wall during contact (0 gives Tsuji's case).
    limit_force : bool
        End the contact where the force ``kappa x + eta x'`` first vanishes
        (``limitForce on``: no attractive force; Schwager & Poeschel 2007)
        instead of where the overlap does.  The sphere then flies freely from
        overlap ``x_f`` at speed ``u`` and ``e = sqrt(u^2 - 2 g x_f) / v0``;
        it is stuck if it cannot climb out (``u^2 < 2 g x_f``).

    Returns
    -------
    Rebound
        ``e``, ``t_end_s``, ``overlap_max_m``, ``leaves``, each of shape ``(n,)``.

    Notes
    -----
    The overlap peaks at the first zero of ``x'``; when under-damped the
    contact can only end in the following half period, where ``x`` decreases
    monotonically, so the end is bracketed and found by bisection.  If ``x``
    is still positive at the following trough the sphere never leaves (later
    troughs are shallower).  Critically and over-damped contacts with gravity
    never leave: ``x - x_eq`` changes sign at most once (Schwager & Poeschel
    2007 discuss the gravity-free case, where the contact ends only as
    ``t -> inf``).
    """
    m, kappa, eta, v0 = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        mass_kg, kappa_N_per_m, eta_N_s_per_m, impact_speed_m_per_s)))
    g = float(gravity_m_per_s2)
    gamma = eta / (2.0 * m)
    omega0_sq = kappa / m
    x_eq = m * g / kappa
    disc = omega0_sq - gamma * gamma
    under = disc > 0.0
    wd = np.sqrt(np.where(under, disc, 1.0))
    w_over = np.sqrt(np.where(under, 1.0, -disc))

    # time of peak overlap: v0 C = (gamma v0 - g) S
    q = gamma * v0 - g
    t_peak_under = np.arctan2(v0 * wd, q) / wd
    with np.errstate(divide="ignore", invalid="ignore"):
        # over-damped: tanh(w t) = v0 w / q has a root only for 0 < v0 w / q < 1
        ratio = np.where(q > 0.0, v0 * w_over / q, np.inf)
        has_root = ratio < 1.0
        t_peak_over = np.where(has_root, np.arctanh(np.where(has_root, ratio, 0.0)) / w_over, np.inf)
        # critical damping (w -> 0): S = t, C = 1, so v0 = q t at the peak
        t_peak_over = np.where(has_root & (w_over == 0.0), v0 / np.where(q > 0.0, q, 1.0), t_peak_over)
    t_peak = np.where(under, t_peak_under, t_peak_over)
    finite_peak = np.isfinite(t_peak)
    x_peak, _ = _overlap_and_rate(np.where(finite_peak, t_peak, 0.0), v0, gamma, omega0_sq, x_eq)
    # without a finite peak the overlap rises monotonically towards x_eq
    overlap_max = np.where(finite_peak, x_peak, x_eq)

    t_trough = t_peak_under + np.pi / wd
    x_trough, _ = _overlap_and_rate(np.where(under, t_trough, 0.0), v0, gamma, omega0_sq, x_eq)
    leaves = under & (x_trough < 0.0)

    lo = np.where(leaves, t_peak_under, 0.0)
    hi = np.where(leaves, t_trough, 0.0)
    for _ in range(_BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        x_mid, _ = _overlap_and_rate(mid, v0, gamma, omega0_sq, x_eq)
        positive = x_mid > 0.0
        lo = np.where(positive, mid, lo)
        hi = np.where(positive, hi, mid)
    t_end = 0.5 * (lo + hi)
    _, xdot_end = _overlap_and_rate(t_end, v0, gamma, omega0_sq, x_eq)
    e = np.where(leaves, -xdot_end / v0, 0.0)
    if limit_force:
        # search the force zero from the peak over the next half period, or,
        # when over-damped, over ten time constants of the slow mode
        slow_rate = gamma - w_over
        horizon = np.where(under, t_trough - t_peak_under, 10.0 / np.where(under, 1.0, slow_rate))
        return _force_zero_rebound(v0, gamma, omega0_sq, x_eq, kappa, eta, g, t_peak, horizon, overlap_max)
    t_end = np.where(leaves, t_end, np.inf)
    return Rebound(e=e, t_end_s=t_end, overlap_max_m=overlap_max, leaves=leaves, t_separation_s=t_end)


# Samples of the force after the peak overlap, to find its first sign change
# before bisecting (the force need not be monotone there); spaced
# geometrically from 1e-6 of the horizon so fast over-damped dips are seen.
_FORCE_SAMPLES = 513


def _force_zero_rebound(v0, gamma, omega0_sq, x_eq, kappa, eta, g, t_peak, horizon, overlap_max):
    """Contact end where ``kappa x + eta x'`` first reaches zero (``limitForce on``).

    The force is positive at the peak overlap (``kappa x_max``); its first
    zero after the peak is bracketed on samples over ``horizon`` and bisected.
    Without a finite peak the overlap rises monotonically and so does not end.
    """
    def force(t):
        x, xdot = _overlap_and_rate(t, v0, gamma, omega0_sq, x_eq)
        return kappa * x + eta * xdot

    finite = np.isfinite(t_peak)
    t0 = np.where(finite, t_peak, 0.0)
    span = np.where(finite, horizon, 0.0)
    frac = np.concatenate([[0.0], np.geomspace(1e-6, 1.0, _FORCE_SAMPLES - 1)])
    samples = force(t0 + frac[:, None] * span)  # (samples, n)
    negative = samples <= 0.0
    has_zero = finite & negative.any(axis=0)
    k = np.maximum(np.argmax(negative, axis=0), 1)  # first non-positive sample
    lo = t0 + frac[k - 1] * span
    hi = t0 + frac[k] * span
    for _ in range(_BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        positive = force(mid) > 0.0
        lo = np.where(positive, mid, lo)
        hi = np.where(positive, hi, mid)
    t_end = np.where(has_zero, 0.5 * (lo + hi), 0.0)
    x_f, xdot_f = _overlap_and_rate(t_end, v0, gamma, omega0_sq, x_eq)
    climb = xdot_f * xdot_f - 2.0 * g * np.maximum(x_f, 0.0)
    leaves = has_zero & (xdot_f < 0.0) & (climb > 0.0)
    e = np.where(leaves, np.sqrt(np.where(leaves, climb, 0.0)) / v0, 0.0)
    # free flight out of the remaining overlap: x_f - u tau + g tau^2 / 2 = 0, u = -x'_f
    u = -xdot_f
    with np.errstate(invalid="ignore", divide="ignore"):
        tau = np.where(g > 0.0, (u - np.sqrt(np.where(leaves, climb, 0.0))) / g, np.maximum(x_f, 0.0) / u)
    t_end = np.where(leaves, t_end, np.inf)
    return Rebound(e=e, t_end_s=t_end, overlap_max_m=overlap_max, leaves=leaves,
                   t_separation_s=np.where(leaves, t_end + tau, np.inf))


def restitution_limit_force_of_damping_ratio(zeta):
    """Exact gravity-free e with the force criterion (``limitForce on``) as a function of ``zeta``.

    The contact ends where ``kappa x + eta x'`` vanishes (Schwager & Poeschel
    2007); e depends on the damping ratio alone, so a unit oscillator
    (``m = kappa = v0 = 1``) gives it.
    """
    zeta = np.asarray(zeta, dtype=float)
    return exact_rebound(1.0, 1.0, 2.0 * zeta, 1.0, gravity_m_per_s2=0.0, limit_force=True).e
