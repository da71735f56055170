"""Linear stability of LIGGGHTS' velocity-Verlet step inside a spring-dashpot contact.

With the force evaluated at the new position and the half-step velocity,
one step maps the state ``(x, v, f)`` linearly (gravity is a constant and
does not enter):

    v_h = v + dt/(2m) f,   x' = x + dt v_h,   f' = -kappa x' - eta v_h,
    v'  = v_h + dt/(2m) f'.

The step is stable when the spectral radius of that 3x3 map is at most one.
Without damping this is the familiar ``omega0 dt < 2``; the dashpot, seen at
the half-step velocity, lowers the limit (an explicit step of ``-eta v``).
"""

from __future__ import annotations

import numpy as np

# Bisection halvings for the largest stable dt (relative precision 2^-50).
_BISECTION_STEPS = 50
# Eigenvalues of the undamped map lie on the unit circle; allow their round-off.
_RADIUS_TOLERANCE = 1e-12
def step_matrix(omega0_dt, damping_dt):
    """One-step map of ``(x, v dt, f dt^2 / m)`` for arrays of ``omega0 dt`` and ``(eta/m) dt``.

    Returns an array of shape ``(..., 3, 3)``.  The scaling makes the map
    depend on the two dimensionless numbers only.
    """
    a = np.asarray(omega0_dt, dtype=float) ** 2
    b = np.asarray(damping_dt, dtype=float)
    a, b = np.broadcast_arrays(a, b)
    # state u = (x, w = v dt, p = f dt^2/m);  w_h = w + p/2;  x' = x + w_h
    # p' = -a x' - b w_h;  w' = w_h + p'/2
    m = np.zeros(a.shape + (3, 3))
    # w_h = [0, 1, 1/2] u
    wh = np.stack([np.zeros_like(a), np.ones_like(a), 0.5 * np.ones_like(a)], axis=-1)
    xn = wh + np.stack([np.ones_like(a), np.zeros_like(a), np.zeros_like(a)], axis=-1)
    pn = -a[..., None] * xn - b[..., None] * wh
    wn = wh + 0.5 * pn
    m[..., 0, :] = xn
    m[..., 1, :] = wn
    m[..., 2, :] = pn
    return m


def spectral_radius(omega0_dt, damping_dt):
    """Largest eigenvalue modulus of :func:`step_matrix`; the step is stable if it is <= 1."""
    return np.max(np.abs(np.linalg.eigvals(step_matrix(omega0_dt, damping_dt))), axis=-1)


def is_stable(mass_kg, kappa_N_per_m, eta_N_s_per_m, dt_s):
    """Whether the contact step at ``dt_s`` is stable (spectral radius <= 1, up to 1e-12)."""
    m = np.asarray(mass_kg, dtype=float)
    omega0 = np.sqrt(np.asarray(kappa_N_per_m, dtype=float) / m)
    rate = np.asarray(eta_N_s_per_m, dtype=float) / m
    return spectral_radius(omega0 * dt_s, rate * dt_s) <= 1.0 + _RADIUS_TOLERANCE


def largest_stable_dt_s(mass_kg, kappa_N_per_m, eta_N_s_per_m):
    """Largest time step for which the contact step stays stable, per case (seconds).

    Found by bisection on ``dt`` between 0 and ``2 / omega0`` (the undamped limit).
    """
    m = np.asarray(mass_kg, dtype=float)
    omega0 = np.sqrt(np.asarray(kappa_N_per_m, dtype=float) / m)
    rate = np.asarray(eta_N_s_per_m, dtype=float) / m
    omega0, rate = np.broadcast_arrays(omega0, rate)
    lo = np.zeros(omega0.shape)
    hi = 2.0 / omega0
    for _ in range(_BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        stable = spectral_radius(omega0 * mid, rate * mid) <= 1.0 + _RADIUS_TOLERANCE
        lo = np.where(stable, mid, lo)
        hi = np.where(stable, hi, mid)
    return lo
