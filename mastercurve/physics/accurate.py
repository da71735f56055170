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

import contextlib
import math
from typing import NamedTuple

import numpy as np

from .laws import HertzDamped
from .linear import STANDARD_GRAVITY_M_PER_S2

_EVENT_ITERATIONS = 12  # secant/bisection steps to locate the contact end within a step
_MAX_CONTACT_TIMES = 40  # give up (stuck, e = 0) after this many time scales t_c
# up to this many Hertz cases: one at a time in Python floats (_hertz_lanes); scripts/lanes_threshold.py on the
# test decks: 1.3 times faster than the NumPy lanes at 38 cases, 4.0 at 11 (a case costs ~11 ms, the batch ~0.5 s)
LANES_MAX_CASES = 40
_CACHE_ROWS = 4096  # rows kept by rebound_cache (about 0.5 MB)
_SHARED = None  # {row's parameters: (e, t_end, overlap_max, leaves)} inside rebound_cache, else None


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


def _rk4(law, m, g, x, v, h, f1=None, half=None, sixth=None):
    """One RK4 step of ``x' = v, v' = g - F(x, v)/m`` of length ``h`` (arrays).

    ``f1``: ``F(x, v)`` if already known; ``half``, ``sixth``: ``0.5 * h`` and
    ``h / 6.0`` if already known (the same doubles either way).
    """
    def accel(xx, vv):
        return g - law.force(xx, vv) / m

    half = 0.5 * h if half is None else half
    sixth = h / 6.0 if sixth is None else sixth
    a1 = accel(x, v) if f1 is None else g - f1 / m
    x2, v2 = x + half * v, v + half * a1
    a2 = accel(x2, v2)
    x3, v3 = x + half * v2, v + half * a2
    a3 = accel(x3, v3)
    x4, v4 = x + h * v3, v + h * a3
    a4 = accel(x4, v4)
    return (x + sixth * (v + 2.0 * v2 + 2.0 * v3 + v4),
            v + sixth * (a1 + 2.0 * a2 + 2.0 * a3 + a4))


def _event_value(law, x, v, limit_force):
    """Quantity whose zero ends the contact: overlap, or force with ``limitForce`` (a bool, or one per case)."""
    return _event_and_force(law, x, v, limit_force)[0]


def _event_and_force(law, x, v, limit_force):
    """``(event value, F(x, v) or None)``: :func:`_event_value` and the force where it was computed."""
    if np.ndim(limit_force):
        f = law.force(x, v)
        return np.where(limit_force, f, x), f
    if limit_force:
        f = law.force(x, v)
        return f, f
    return x, None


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


def _contact_end(law, m, g, x0, v0, h, limit_force, impact_speed, t0):
    """``(e, leaves, t_end)`` of the cases whose contact ends in the step from ``(x0, v0)`` at time ``t0``."""
    tau, x_f, v_f = _locate(law, m, g, x0, v0, h, limit_force)
    by_force = np.asarray(limit_force, dtype=bool)
    # limitForce: free flight from overlap x_f at outward speed -v_f
    climb = v_f * v_f - 2.0 * g * np.maximum(x_f, 0.0)
    out_force = (v_f < 0.0) & (climb > 0.0)
    e_force = np.where(out_force, np.sqrt(np.where(out_force, climb, 0.0)), 0.0) / impact_speed
    out_overlap = v_f < 0.0
    e_overlap = np.where(out_overlap, -v_f, 0.0) / impact_speed
    out = np.where(by_force, out_force, out_overlap)
    return np.where(by_force, e_force, e_overlap), out, np.where(out, t0 + tau, np.inf)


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
    limit_force : bool or array_like of bool, shape (n,)
        Force criterion (``limitForce on``) instead of the overlap criterion
        (one for all cases, or one per case: each case gets the doubles it
        gets in a call of its own criterion, the arithmetic being elementwise).

    Returns
    -------
    AccurateRebound
    """
    m, v0, dt, tc = (a.ravel().copy() for a in np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        mass_kg, impact_speed_m_per_s, dt_s, contact_time_s))))
    n = m.size
    g_all = np.broadcast_to(np.asarray(gravity_m_per_s2, dtype=float), (n,)).copy()
    per_case = np.ndim(limit_force) > 0
    lf_all = np.broadcast_to(np.asarray(limit_force, dtype=bool), (n,)).copy()
    e = np.zeros(n)
    t_end = np.full(n, np.inf)
    leaves = np.zeros(n, dtype=bool)
    steps = np.zeros(n, dtype=np.int64)
    overlap_max = np.zeros(n)
    max_steps = np.ceil(_MAX_CONTACT_TIMES * tc / dt).astype(np.int64)
    if n <= LANES_MAX_CASES and type(law) is HertzDamped:
        return _hertz_lanes(m, law, v0, dt, g_all, lf_all if per_case else limit_force, max_steps)
    if type(law) is HertzDamped:
        return _hertz_batch(m, law, v0, dt, g_all, lf_all if per_case else limit_force, max_steps)
    alive = np.arange(n)
    x, v, t = np.zeros(n), v0.copy(), np.zeros(n)
    om = np.zeros(n)  # the largest overlap of the alive cases so far
    f1 = None  # F(x, v) where the last event test computed it (the next step's first stage)
    evaluations = 0
    step = 0  # steps taken by every alive case (they all start together)
    taken = False
    while alive.size:
        if not taken:  # the alive cases' parameters, taken again only when cases finish
            lw = law.take(alive)
            mm, hh, g, ms = m[alive], dt[alive], g_all[alive], max_steps[alive]
            half, sixth, half_m, mg = 0.5 * hh, hh / 6.0, 0.5 * mm, mm * g
            lf = lf_all[alive] if per_case else limit_force
            taken = True
        x_new, v_new = _rk4(lw, mm, g, x, v, hh, f1, half, sixth)
        evaluations += 4 * alive.size
        step += 1
        om = np.maximum(om, x_new)
        event, f1 = _event_and_force(lw, x_new, v_new, lf)
        ended = event <= 0.0
        energy = half_m * v_new * v_new + lw.elastic_potential(x_new) - mg * x_new
        stuck = ~ended & ((energy < 0.0) | (step >= ms))
        if ended.any():
            idx = np.flatnonzero(ended)
            lf_end = lf[idx] if per_case else lf
            cases = alive[idx]
            e[cases], leaves[cases], t_end[cases] = _contact_end(lw.take(idx), mm[idx], g[idx], x[idx], v[idx],
                                                                 hh[idx], lf_end, v0[cases], t[idx])
            evaluations += 4 * (_EVENT_ITERATIONS + 2) * idx.size
        done = ended | stuck
        t = t + hh
        if done.any():
            steps[alive[done]] = step
            overlap_max[alive[done]] = om[done]
            keep = ~done
            alive, x, v, t, om = alive[keep], x_new[keep], v_new[keep], t[keep], om[keep]
            f1 = None if f1 is None else f1[keep]
            taken = False
        else:
            x, v = x_new, v_new
    return AccurateRebound(e=e, t_end_s=t_end, leaves=leaves, steps=steps, force_evaluations=evaluations,
                          overlap_max_m=overlap_max)


@contextlib.contextmanager
def rebound_cache():
    """Within it (also as a decorator: ``@rebound_cache()``), :func:`accurate_rebound_rows` computes a row
    it has met before only once.

    ``mastercurve check`` evaluates each contact's reference, then plans its LIGGGHTS run, whose derivation
    asks for the same rows again.  A row's rebound is a function of its own parameters: the RK4 runs all rows
    in one array, but its arithmetic is elementwise (each row gets the doubles it gets alone), so a row met
    again is the same doubles; the cache is keyed by the parameters, bit for bit.  Nested calls share the
    outermost cache; it is dropped on leaving it.
    """
    global _SHARED
    outer = _SHARED
    if outer is None:
        _SHARED = {}
    try:
        yield
    finally:
        _SHARED = outer


def accurate_rebound_rows(mass_kg, law, impact_speed_m_per_s, contact_time_s, steps_per_contact, gravity_m_per_s2,
                          limit_force, converged=None):
    """:func:`accurate_rebound` of every row at ``dt = contact_time_s / steps_per_contact`` (all arrays of
    shape ``(n,)`` but ``steps_per_contact``, which may be one number), rows met before inside
    :func:`rebound_cache` taken from it.  ``converged``: instead of RK4 (``steps_per_contact`` then None), the
    rebound ``converged(mass, law, impact_speed, contact_time, gravity, limit_force)`` of the rows (e.g.
    :func:`mastercurve.physics.hertz_reference.hertz_rebound_converged`), cached under its name.
    ``steps`` and ``force_evaluations`` of the result are None."""
    if (converged is None) == (steps_per_contact is None):
        raise ValueError("give steps_per_contact (RK4) or converged (a rebound function), not both or neither")
    m, v0, tc, steps, g = (np.broadcast_to(np.asarray(a, dtype=float), np.shape(mass_kg)) for a in (
        mass_kg, impact_speed_m_per_s, contact_time_s, -1.0 if converged is not None else steps_per_contact,
        gravity_m_per_s2))  # -1: a converged rebound's steps in the key (a NaN key would never be found)
    lf = np.broadcast_to(np.asarray(limit_force, dtype=bool), m.shape)
    cache = {} if _SHARED is None else _SHARED
    method = type(law).__name__ if converged is None else f"{type(law).__name__} {converged.__qualname__}"
    keys = list(zip(*(np.asarray(a, dtype=float).tolist() for a in (m, v0, tc, steps, g, *law)), lf.tolist(),
                    [method] * m.size))
    values = {key: cache[key] for key in keys if key in cache}
    todo = list({key: k for k, key in enumerate(keys) if key not in values}.values())
    if todo:
        sel = np.asarray(todo, dtype=np.int64)
        if converged is not None:
            rb = converged(m[sel], law.take(sel), v0[sel], tc[sel], g[sel], lf[sel])
        else:
            rb = accurate_rebound(m[sel], law.take(sel), v0[sel], tc[sel] / steps[sel], contact_time_s=tc[sel],
                                  gravity_m_per_s2=g[sel], limit_force=lf[sel])
        new = {keys[k]: (rb.e[j], rb.t_end_s[j], rb.overlap_max_m[j], rb.leaves[j]) for j, k in enumerate(todo)}
        if len(cache) + len(new) > _CACHE_ROWS:
            cache.clear()
        cache.update(new)
        values.update(new)
    found = [values[key] for key in keys]
    e, t_end, overlap, leaves = (np.array([f[i] for f in found], dtype=t) for i, t in enumerate(
        (float, float, float, bool)))
    return AccurateRebound(e=e, t_end_s=t_end, leaves=leaves, steps=None, force_evaluations=None,
                           overlap_max_m=overlap)


def _hertz_lane(k, c, a, m, g, v0, h, max_steps, by_force):
    """The step loop of :func:`accurate_rebound` for one case of a :class:`~mastercurve.physics.laws.HertzDamped`
    law in Python floats: ``(steps, x, v, t, overlap_max, ended)``, ``x, v, t`` at the start of the last step.

    The same operations in the same order as the NumPy lanes (``_rk4``, ``HertzDamped.force`` and
    ``elastic_potential``; ``np.maximum(x, 0.0)`` is ``0.0`` at ``x = -0.0`` and NaN at NaN), so the same doubles:
    IEEE ``+ - * /`` and ``sqrt`` are correctly rounded, and ``**`` is the C library's ``pow``, as ``np.power``
    without SIMD kernels (``tests/unit/test_accurate_lanes.py`` compares both paths).
    """
    half, sixth, half_m, mg, k04 = 0.5 * h, h / 6.0, 0.5 * m, m * g, 0.4 * k
    sqrt = math.sqrt
    # F(x, v) = k xp sqrt(xp) + c xp^a v, xp = max(x, 0), written out at each stage (no call per evaluation)
    x, v, t, om = 0.0, v0, 0.0, 0.0
    f1 = k * 0.0 * sqrt(0.0) + c * 0.0 ** a * v
    step = 0
    while True:
        a1 = g - f1 / m
        x2, v2 = x + half * v, v + half * a1
        xp = x2 if (x2 > 0.0 or x2 != x2) else 0.0
        a2 = g - (k * xp * sqrt(xp) + c * xp ** a * v2) / m
        x3, v3 = x + half * v2, v + half * a2
        xp = x3 if (x3 > 0.0 or x3 != x3) else 0.0
        a3 = g - (k * xp * sqrt(xp) + c * xp ** a * v3) / m
        x4, v4 = x + h * v3, v + h * a3
        xp = x4 if (x4 > 0.0 or x4 != x4) else 0.0
        a4 = g - (k * xp * sqrt(xp) + c * xp ** a * v4) / m
        x_new = x + sixth * (v + 2.0 * v2 + 2.0 * v3 + v4)
        v_new = v + sixth * (a1 + 2.0 * a2 + 2.0 * a3 + a4)
        step += 1
        om = om if (om > x_new or om != om) else x_new  # np.maximum(om, x_new)
        xp = x_new if (x_new > 0.0 or x_new != x_new) else 0.0
        root = sqrt(xp)
        f1 = k * xp * root + c * xp ** a * v_new
        ended = (f1 if by_force else x_new) <= 0.0
        energy = half_m * v_new * v_new + k04 * xp * xp * root - mg * x_new
        if ended or energy < 0.0 or step >= max_steps:
            return step, x, v, t, om, ended
        t = t + h
        x, v = x_new, v_new


def _hertz_lanes(m, law, v0, dt, g, limit_force, max_steps):
    """:func:`accurate_rebound` of a few Hertz cases, one at a time (:func:`_hertz_lane`), the contact ends
    located by the NumPy code of the batch (:func:`_contact_end`), all in one call."""
    n = m.size
    lf = np.broadcast_to(np.asarray(limit_force, dtype=bool), (n,))
    e, t_end, leaves = np.zeros(n), np.full(n, np.inf), np.zeros(n, dtype=bool)
    steps, overlap_max = np.zeros(n, dtype=np.int64), np.zeros(n)
    evaluations = 0
    params = zip(law.k_N_per_m1_5.tolist(), law.c.tolist(), law.a.tolist(), m.tolist(), g.tolist(), v0.tolist(),
                 dt.tolist(), max_steps.tolist(), lf.tolist())
    ends = []  # (case, x, v, t) at the start of the step in which its contact ends
    for i, p in enumerate(params):
        step, x, v, t, om, ended = _hertz_lane(*p)
        steps[i], overlap_max[i] = step, om
        evaluations += 4 * step
        if ended:
            ends.append((i, x, v, t))
            evaluations += 4 * (_EVENT_ITERATIONS + 2)
    if ends:  # all contact ends in one call of the batch's code (elementwise: each case's doubles are its own)
        sel, xs, vs, ts = (np.array(part) for part in zip(*ends))
        lf_end = limit_force[sel] if np.ndim(limit_force) else limit_force
        e[sel], leaves[sel], t_end[sel] = _contact_end(law.take(sel), m[sel], g[sel], xs, vs, dt[sel], lf_end,
                                                       v0[sel], ts)
    return AccurateRebound(e=e, t_end_s=t_end, leaves=leaves, steps=steps, force_evaluations=evaluations,
                           overlap_max_m=overlap_max)


def _hertz_batch(m, law, v0, dt, g_all, limit_force, max_steps):
    """:func:`accurate_rebound` of many :class:`~mastercurve.physics.laws.HertzDamped` cases in NumPy lanes: the
    step loop of the generic law with the Hertz force written out, so fewer array operations per step.

    The same operations in the same order on every element as the generic loop (``_rk4``, ``HertzDamped.force``
    and ``elastic_potential``), so the same doubles: a Python float in an operation is replaced by an array of it
    (the same elementwise function), ``F(x, v)`` of a step's end is computed once and serves the contact-end test,
    the energy (its ``max(x, 0)`` and ``sqrt``) and the next step's first stage, where the generic loop computes
    the same values again; the contact ends (:func:`_contact_end`, elementwise) are located in one call after the
    loop (``tests/unit/test_accurate_lanes.py`` compares both loops, tolerance 0).
    """
    n = m.size
    per_case = np.ndim(limit_force) > 0
    lf_all = np.broadcast_to(np.asarray(limit_force, dtype=bool), (n,))
    e, t_end, leaves = np.zeros(n), np.full(n, np.inf), np.zeros(n, dtype=bool)
    steps, overlap_max = np.zeros(n, dtype=np.int64), np.zeros(n)
    k_all, c_all, a_all = law
    alive = np.arange(n)
    x, v, t, om = np.zeros(n), v0.copy(), np.zeros(n), np.zeros(n)
    evaluations = 0
    step = 0
    taken = False
    f1 = None
    ends = []  # (cases, x, v, t) at the start of the step in which their contact ends
    while alive.size:
        if not taken:  # the alive cases' parameters, taken again only when cases finish
            k, c, a = k_all[alive], c_all[alive], a_all[alive]
            mm, hh, g, ms = m[alive], dt[alive], g_all[alive], max_steps[alive]
            half, sixth, half_m, mg, k04 = 0.5 * hh, hh / 6.0, 0.5 * mm, mm * g, 0.4 * k
            zero, two = np.zeros(alive.size), np.full(alive.size, 2.0)
            lf = lf_all[alive]
            ms_min = int(ms.min())
            taken = True
            if f1 is None:
                xp = np.maximum(x, zero)
                f1 = k * xp * np.sqrt(xp) + c * xp ** a * v
        # one RK4 step (_rk4): a = g - F / m at each stage
        a1 = g - f1 / mm
        x2, v2 = x + half * v, v + half * a1
        xp = np.maximum(x2, zero)
        a2 = g - (k * xp * np.sqrt(xp) + c * xp ** a * v2) / mm
        x3, v3 = x + half * v2, v + half * a2
        xp = np.maximum(x3, zero)
        a3 = g - (k * xp * np.sqrt(xp) + c * xp ** a * v3) / mm
        x4, v4 = x + hh * v3, v + hh * a3
        xp = np.maximum(x4, zero)
        a4 = g - (k * xp * np.sqrt(xp) + c * xp ** a * v4) / mm
        x_new = x + sixth * (v + two * v2 + two * v3 + v4)
        v_new = v + sixth * (a1 + two * a2 + two * a3 + a4)
        evaluations += 4 * alive.size
        step += 1
        om = np.maximum(om, x_new)
        xp = np.maximum(x_new, zero)
        root = np.sqrt(xp)
        f1 = k * xp * root + c * xp ** a * v_new
        ended = np.less_equal(np.where(lf, f1, x_new) if per_case else (f1 if limit_force else x_new), zero)
        energy = half_m * v_new * v_new + k04 * xp * xp * root - mg * x_new
        low = np.less(energy, zero)
        if step >= ms_min:
            low |= step >= ms
        done = ended | low  # ended, or stuck (not ended, energy < 0 or out of steps)
        if done.any():
            if ended.any():  # the step's start state, its contact end located after the loop
                idx = np.flatnonzero(ended)
                ends.append((alive[idx], x[idx], v[idx], t[idx]))
                evaluations += 4 * (_EVENT_ITERATIONS + 2) * idx.size
            t = t + hh
            steps[alive[done]] = step
            overlap_max[alive[done]] = om[done]
            keep = ~done
            alive, x, v, t, om, f1 = alive[keep], x_new[keep], v_new[keep], t[keep], om[keep], f1[keep]
            taken = False
        else:
            x, v, t = x_new, v_new, t + hh
    if ends:  # all contact ends in one call: its arithmetic is elementwise, so each case's doubles are its own
        cases, xs, vs, ts = (np.concatenate(part) for part in zip(*ends))
        e[cases], leaves[cases], t_end[cases] = _contact_end(
            HertzDamped(k_all[cases], c_all[cases], a_all[cases]), m[cases], g_all[cases], xs, vs, dt[cases],
            lf_all[cases] if per_case else limit_force, v0[cases], ts)
    return AccurateRebound(e=e, t_end_s=t_end, leaves=leaves, steps=steps, force_evaluations=evaluations,
                          overlap_max_m=overlap_max)
