"""An accurate in-house integrator of one contact: RK4 with the contact end located exactly.

This is the reference for contact laws without a closed form (Hertz).  The
contact is integrated in the overlap ``x`` (into the wall) from ``x = 0``,
``x' = v0``:

    m x'' = m g - F(x, x'),

with the classical fourth-order Runge-Kutta step (RK4).  The contact ends in
the step where ``x`` (overlap criterion) or ``F`` (``limitForce``, the force
criterion) first drops to zero; the end is then located inside that step by
safeguarded secant iteration on the length ``tau`` of one RK4 sub-step from
the step's start, so the event costs no accuracy: the rebound ``e`` converges
as ``dt^4`` (LIGGGHTS' scheme: as ``dt``).  After a force-criterion end the
sphere flies freely (exact), leaving with ``e = sqrt(u^2 - 2 g x_f) / v0``.

A sphere is *stuck* once its mechanical energy ``m x'^2 / 2 + U(x) - m g x``
is negative: reaching ``x = 0`` needs an energy of at least zero and the
dashpot only removes energy.

References
----------
Hairer, E., Norsett, S. P., Wanner, G. (1993). Solving Ordinary Differential
    Equations I, 2nd ed., Springer; sec. II.1 (RK4) and II.6 (dense output, events).
Schwager, T., Poeschel, T. (2007). Granular Matter 9, 465-469 (force criterion).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .linear import STANDARD_GRAVITY_M_PER_S2

_EVENT_ITERATIONS = 12  # secant/bisection steps to locate the contact end within a step
_MAX_CONTACT_TIMES = 40  # give up (stuck, e = 0) after this many time scales t_c


class AccurateRebound(NamedTuple):
    """Rebound per case: ``e``, contact duration ``t_end_s`` (inf if stuck),
    ``leaves``, ``steps`` taken, ``force_evaluations`` and the largest overlap
    ``overlap_max_m`` at any step end."""

    e: np.ndarray
    t_end_s: np.ndarray
    leaves: np.ndarray
    steps: np.ndarray
    force_evaluations: int
    overlap_max_m: np.ndarray


def _rk4(law, m, g, x, v, h):
    """One RK4 step of ``x' = v, v' = g - F(x, v)/m`` of length ``h`` (arrays)."""
    def accel(xx, vv):
        return g - law.force(xx, vv) / m

    a1 = accel(x, v)
    x2, v2 = x + 0.5 * h * v, v + 0.5 * h * a1
    a2 = accel(x2, v2)
    x3, v3 = x + 0.5 * h * v2, v + 0.5 * h * a2
    a3 = accel(x3, v3)
    x4, v4 = x + h * v3, v + h * a3
    a4 = accel(x4, v4)
    return (x + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4),
            v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4))


def _event_value(law, x, v, limit_force):
    """Quantity whose zero ends the contact: overlap, or force with ``limitForce``."""
    return law.force(x, v) if limit_force else x


def _locate(law, m, g, x0, v0, h, limit_force):
    """Sub-step ``tau`` in ``(0, h]`` where the event value crosses zero, and the state there."""
    lo = np.zeros_like(h)
    hi = h.copy()
    f_lo = _event_value(law, x0, v0, limit_force)
    x_hi, v_hi = _rk4(law, m, g, x0, v0, hi)
    f_hi = _event_value(law, x_hi, v_hi, limit_force)
    for k in range(_EVENT_ITERATIONS):
        # secant guess, kept inside the bracket (bisection every third step)
        with np.errstate(invalid="ignore", divide="ignore"):
            guess = lo - f_lo * (hi - lo) / (f_hi - f_lo)
        bad = ~np.isfinite(guess) | (guess <= lo) | (guess >= hi) | (k % 3 == 2)
        tau = np.where(bad, 0.5 * (lo + hi), guess)
        x_t, v_t = _rk4(law, m, g, x0, v0, tau)
        f_t = _event_value(law, x_t, v_t, limit_force)
        above = f_t > 0.0
        lo, f_lo = np.where(above, tau, lo), np.where(above, f_t, f_lo)
        hi, f_hi = np.where(above, hi, tau), np.where(above, f_hi, f_t)
    tau = np.where(np.abs(f_lo) < np.abs(f_hi), lo, hi)
    x_t, v_t = _rk4(law, m, g, x0, v0, tau)
    return tau, x_t, v_t


def accurate_rebound(mass_kg, law, impact_speed_m_per_s, dt_s, *, contact_time_s,
                     gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2, limit_force=False):
    """Rebound of every case by RK4 at step ``dt_s`` with the contact end located exactly.

    Parameters
    ----------
    mass_kg, impact_speed_m_per_s, dt_s, contact_time_s : array_like, shape (n,)
        Sphere mass, speed at first touch, time step and the contact's time
        scale (cases still in contact after ``_MAX_CONTACT_TIMES`` of it are
        stuck).
    law : contact law (see :mod:`mastercurve.physics.laws`) with ``n`` cases.
    gravity_m_per_s2 : float or array_like, shape (n,)
    limit_force : bool
        Force criterion (``limitForce on``) instead of the overlap criterion.

    Returns
    -------
    AccurateRebound
    """
    m, v0, dt, tc = (a.ravel().copy() for a in np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        mass_kg, impact_speed_m_per_s, dt_s, contact_time_s))))
    n = m.size
    g_all = np.broadcast_to(np.asarray(gravity_m_per_s2, dtype=float), (n,)).copy()
    e = np.zeros(n)
    t_end = np.full(n, np.inf)
    leaves = np.zeros(n, dtype=bool)
    steps = np.zeros(n, dtype=np.int64)
    overlap_max = np.zeros(n)
    max_steps = np.ceil(_MAX_CONTACT_TIMES * tc / dt).astype(np.int64)
    alive = np.arange(n)
    x, v, t = np.zeros(n), v0.copy(), np.zeros(n)
    evaluations = 0
    while alive.size:
        lw = law.take(alive)
        mm, hh, g = m[alive], dt[alive], g_all[alive]
        x_new, v_new = _rk4(lw, mm, g, x, v, hh)
        evaluations += 4 * alive.size
        steps[alive] += 1
        overlap_max[alive] = np.maximum(overlap_max[alive], x_new)
        ended = _event_value(lw, x_new, v_new, limit_force) <= 0.0
        energy = 0.5 * mm * v_new * v_new + lw.elastic_potential(x_new) - mm * g * x_new
        stuck = ~ended & ((energy < 0.0) | (steps[alive] >= max_steps[alive]))
        if ended.any():
            idx = np.flatnonzero(ended)
            tau, x_f, v_f = _locate(lw.take(idx), mm[idx], g[idx], x[idx], v[idx], hh[idx], limit_force)
            evaluations += 4 * (_EVENT_ITERATIONS + 2) * idx.size
            if limit_force:  # free flight from overlap x_f at outward speed -v_f
                climb = v_f * v_f - 2.0 * g[idx] * np.maximum(x_f, 0.0)
                out = (v_f < 0.0) & (climb > 0.0)
                e_case = np.where(out, np.sqrt(np.where(out, climb, 0.0)), 0.0) / v0[alive[idx]]
            else:
                out = v_f < 0.0
                e_case = np.where(out, -v_f, 0.0) / v0[alive[idx]]
            cases = alive[idx]
            e[cases] = e_case
            leaves[cases] = out
            t_end[cases] = np.where(out, t[idx] + tau, np.inf)
        done = ended | stuck
        keep = ~done
        alive, x, v, t = alive[keep], x_new[keep], v_new[keep], (t + hh)[keep]
    return AccurateRebound(e=e, t_end_s=t_end, leaves=leaves, steps=steps, force_evaluations=evaluations,
                          overlap_max_m=overlap_max)
