"""The converged rebound of a Hertz contact with a power-law dashpot, by RK4 in variables in which it is smooth.

The law is ``F = k x^(3/2) + c x^a x'`` (:class:`~mastercurve.physics.laws.HertzDamped`), the motion
``m x'' = m g - F`` from the touch (``x = 0``, ``x' = v0``), as in :mod:`mastercurve.physics.accurate`.  Near
the touch ``x(t)`` is a power series in ``t^(1/4)`` (``x^a`` with ``a = 1/4`` in the dashpot, ``x^(3/2)`` in
the spring), and near the exit one in ``(t_end - t)^(1/4)``, so RK4 in ``t`` loses its order at both ends: at
``t_c / 8000`` its ``e`` is off by ~1e-6 (the error falls as ``dt^1.25``).  Here the contact is cut in three
phases, each integrated by the classical RK4 in a variable in which the solution is smooth (for ``4 a`` an
integer: ``model hertz``, ``a = 1/4``, and ``model hertz/stiffness``, ``a = 1/2``):

1. ``t = tau^4``, from the touch to ``t_c / 16`` in TAU_STEPS equal steps of ``tau``:
   ``dx/dtau = 4 tau^3 x'``, ``dx'/dtau = 4 tau^3 (g - F/m)``; ``x`` and ``x'`` are power series in ``tau``.
2. ``t`` itself, in steps of ``t_c / TIME_STEPS_PER_CONTACT``, until the sphere has passed its deepest overlap
   and is back at half of it (``x`` away from 0: the force is smooth).
3. ``w = x^(1/4)`` as the independent variable, from there down to ``w = 0`` in W_STEPS equal steps:
   ``dt/dw = 4 w^3 / x'``, ``dx'/dw = 4 w^3 (g - F/m) / x'`` with ``F = k w^6 + c w^(4a) x'``, smooth while the
   sphere moves out (``x' < 0``).  The exit (``x = 0``, the overlap criterion) is ``w = 0``: no event to locate.

With ``limitForce`` the contact ends where ``F`` first falls to zero (phase 2 or 3), located inside its step
by secant iteration on the sub-step (:mod:`mastercurve.physics.accurate`'s way), then the sphere flies freely:
``e = sqrt(x'^2 - 2 g x_f) / v0``.  A sphere whose energy ``m x'^2/2 + 2/5 k x^(5/2) - m g x`` turns negative
is stuck (``e = 0``).  Each phase is of order 4: ``e`` and ``t_end`` fall 16-fold per doubling of all three
step counts (``tests/unit/test_hertz_reference.py``); at the defaults the error in ``e`` is below
DEFAULT_E_ERROR over the tests' grid of damping, gravity, both exponents and both criteria, at ~330 RK4 steps
a contact instead of 8000.  Rows the phases do not take (``4 a`` not an integer; a sphere that turns back in
phase 3 or ends its contact within phase 1) are integrated by :func:`~mastercurve.physics.accurate.
accurate_rebound` at ``t_c / REFERENCE_STEPS_PER_CONTACT`` instead.

All rows step together in NumPy (phase 2 in lockstep, the rows leaving it one by one), so a call costs about
the same for one row and for a thousand.  The arithmetic is elementwise: a row's doubles do not depend on the
other rows of the call.

References
----------
Hairer, E., Norsett, S. P., Wanner, G. (1993). Solving Ordinary Differential Equations I, 2nd ed., Springer;
    sec. II.1 (RK4), II.3 (order and smoothness).
"""

from __future__ import annotations

import numpy as np

from .accurate import AccurateRebound, _contact_end, _rk4, accurate_rebound
from .laws import HertzDamped

TAU_STEPS = 80  # phase 1: steps of tau = t^(1/4) from the touch to T1_FRACTION t_c
T1_FRACTION = 1.0 / 16.0  # phase 1 ends at this fraction of the contact time scale t_c
TIME_STEPS_PER_CONTACT = 200  # phase 2: steps of t_c / this
W_STEPS = 100  # phase 3: steps of w = x^(1/4) from half the deepest overlap to the exit
SWITCH_FRACTION = 0.5  # phase 3 starts at this fraction of the deepest overlap, moving out
REFERENCE_STEPS_PER_CONTACT = 8000  # the RK4 in t of the rows the phases do not take (error < 3e-6)
MAX_CONTACT_TIMES = 40  # phase 2 gives up (stuck, e = 0) after this many t_c
LOCATE_ITERATIONS = 40  # at most this many secant/bisection steps to locate an event inside a step
LOCATE_RTOL = 1e-13  # ... stopping once no secant point moves by more than this fraction of the step
DEFAULT_E_ERROR = 5e-9  # |e - e_converged| at the default steps: 3.4e-9 measured on the tests' grid


def _rk4_tau(law, g, jac, x, v, h):
    """One RK4 step in ``tau`` (phase 1) of ``dx/dtau = 4 tau^3 v``, ``dv/dtau = 4 tau^3 (g - F/m)``; ``law``:
    the :class:`HertzDamped` of ``F/m`` (``k/m``, ``c/m``, ``a``); ``jac``: ``4 tau^3`` at the step's start, middle
    and end."""
    j0, j1, j2 = jac
    half = 0.5 * h
    dx1, dv1 = j0 * v, j0 * (g - law.force(x, v))
    x2, v2 = x + half * dx1, v + half * dv1
    dx2, dv2 = j1 * v2, j1 * (g - law.force(x2, v2))
    x3, v3 = x + half * dx2, v + half * dv2
    dx3, dv3 = j1 * v3, j1 * (g - law.force(x3, v3))
    x4, v4 = x + h * dx3, v + h * dv3
    dx4, dv4 = j2 * v4, j2 * (g - law.force(x4, v4))
    sixth = h / 6.0
    return x + sixth * (dx1 + 2.0 * (dx2 + dx3) + dx4), v + sixth * (dv1 + 2.0 * (dv2 + dv3) + dv4)


def _rk4_w(law, g, w, t, v, h):
    """One RK4 step in ``w = x^(1/4)`` (phase 3) of ``dt/dw = 4 w^3 / v``, ``dv/dw = 4 w^3 (g - F/m) / v``
    (``law`` as in :func:`_rk4_tau`)."""
    def rhs(s, vv):
        s2 = s * s
        jac = 4.0 * s2 * s / vv
        return jac, jac * (g - law.force(s2 * s2, vv))

    half = 0.5 * h
    mid = w + half
    dt1, dv1 = rhs(w, v)
    dt2, dv2 = rhs(mid, v + half * dv1)
    dt3, dv3 = rhs(mid, v + half * dv2)
    dt4, dv4 = rhs(w + h, v + h * dv3)
    sixth = h / 6.0
    return t + sixth * (dt1 + 2.0 * (dt2 + dt3) + dt4), v + sixth * (dv1 + 2.0 * (dv2 + dv3) + dv4)


def _root_in_step(value_at, f_lo, h):
    """The sub-step ``s`` in ``[0, h]`` where ``value_at(s)`` (> 0 at ``s = 0``: ``f_lo``; elementwise) falls
    through zero, by secant iteration kept in the bracket (bisection every third iteration), each row until its
    secant point moves by no more than LOCATE_RTOL of its step (or LOCATE_ITERATIONS): the end of its bracket
    nearer to zero.  A row's bracket is frozen once it has converged, so its doubles are those of the row located
    alone, whatever the other rows of the call need."""
    lo, hi = np.zeros_like(h), np.array(h, dtype=float)
    f_hi = value_at(hi)
    s_old = np.full_like(hi, np.inf)
    done = np.zeros(hi.shape, dtype=bool)
    for it in range(LOCATE_ITERATIONS):
        with np.errstate(invalid="ignore", divide="ignore"):
            guess = lo - f_lo * (hi - lo) / (f_hi - f_lo)
        bad = ~np.isfinite(guess) | (guess <= lo) | (guess >= hi) | (it % 3 == 2)
        done = done | (~bad & (np.abs(guess - s_old) <= LOCATE_RTOL * np.abs(h)))
        if done.all():
            break
        s = np.where(bad, 0.5 * (lo + hi), guess)
        s_old = np.where(bad | done, s_old, s)
        f_s = value_at(s)
        to_lo, to_hi = (f_s > 0.0) & ~done, ~(f_s > 0.0) & ~done
        lo, f_lo = np.where(to_lo, s, lo), np.where(to_lo, f_s, f_lo)
        hi, f_hi = np.where(to_hi, s, hi), np.where(to_hi, f_s, f_hi)
    return np.where(np.abs(f_lo) < np.abs(f_hi), lo, hi)


def hertz_rebound_converged(mass_kg, law, impact_speed_m_per_s, contact_time_s, gravity_m_per_s2=0.0,
                            limit_force=False):
    """The rebound of every case (arrays of shape ``(n,)``; ``law`` a :class:`HertzDamped` of ``n`` cases;
    ``gravity_m_per_s2`` and ``limit_force`` one for all or one per case) by the three phases of the module
    docstring: ``e`` (0 if stuck), ``t_end_s`` (inf if stuck), ``leaves``, ``steps`` (RK4 steps of each case),
    ``force_evaluations`` and ``overlap_max_m`` (the deepest overlap, located inside its step).  ``contact_time_s``
    is the contact's time scale ``t_c`` (the undamped Hertz contact time), which sets the steps."""
    m, v0, tc = (np.array(np.broadcast_to(np.asarray(x, dtype=float), np.shape(mass_kg))).ravel()
                 for x in (mass_kg, impact_speed_m_per_s, contact_time_s))
    n = m.size
    g = np.broadcast_to(np.asarray(gravity_m_per_s2, dtype=float), (n,)).copy()
    lf = np.broadcast_to(np.asarray(limit_force, dtype=bool), (n,)).copy()
    k, c, a = (np.broadcast_to(np.asarray(p, dtype=float), (n,)).copy() for p in law)
    per_mass = HertzDamped(k / m, c / m, a)  # F/m by the law's own formula
    e, t_end, leaves = np.zeros(n), np.full(n, np.inf), np.zeros(n, dtype=bool)
    steps, overlap_max = np.zeros(n, dtype=np.int64), np.zeros(n)
    fallback = 4.0 * a != np.round(4.0 * a)  # x^a is not a power series in tau, nor in w
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        x, v, t = _phase_tau(per_mass, g, v0, tc)
        steps += TAU_STEPS
        fallback |= ~(x > 0.0) | ~(v > 0.0) | ~np.isfinite(x) | ~np.isfinite(v)  # it left, or turned, already
        par, out = (per_mass, g, lf), (e, leaves, t_end)
        switch = _phase_t(np.flatnonzero(~fallback), (x, v, t), par, tc, steps, overlap_max, out, (law, m, v0))
        if switch is not None:
            fallback[_phase_w(*switch, par, v0, steps, out)] = True  # the rows that turned back in phase 3
    if fallback.any():  # rows the phases do not take: RK4 in t, as accurate.py integrates any law
        j = np.flatnonzero(fallback)
        rb = accurate_rebound(m[j], HertzDamped(k[j], c[j], a[j]), v0[j], tc[j] / REFERENCE_STEPS_PER_CONTACT,
                              contact_time_s=tc[j], gravity_m_per_s2=g[j], limit_force=lf[j])
        e[j], t_end[j], leaves[j], overlap_max[j] = rb.e, rb.t_end_s, rb.leaves, rb.overlap_max_m
        steps[j] += rb.steps
    return AccurateRebound(e=e, t_end_s=t_end, leaves=leaves, steps=steps, force_evaluations=int(4 * steps.sum()),
                           overlap_max_m=overlap_max)


def _phase_tau(law, g, v0, tc):
    """Phase 1 of every row: ``(x, v, t)`` at ``t_1 = T1_FRACTION t_c``, TAU_STEPS steps of ``tau`` from the touch."""
    t1 = T1_FRACTION * tc
    h = t1 ** 0.25 / TAU_STEPS
    x, v = np.zeros_like(v0), v0.copy()
    for i in range(TAU_STEPS):
        jac = [4.0 * s * s * s for s in (i * h, (i + 0.5) * h, (i + 1) * h)]
        x, v = _rk4_tau(law, g, jac, x, v, h)
    return x, v, t1


def _phase_t(rows, start, par, tc, steps, overlap_max, out, problem):
    """Phase 2 of ``rows`` from ``start = (x, v, t)`` (``par = (the law of F/m, g, limitForce)``, ``problem =
    (law, m, v0)``: of all rows): RK4 steps (:func:`mastercurve.physics.accurate._rk4`) of
    ``t_c / TIME_STEPS_PER_CONTACT`` until each row has passed its deepest overlap and is back at
    SWITCH_FRACTION of it moving out (returned: ``(rows, x, v, t)`` there, None if no row is), its contact ended
    (``F``, with limitForce, or ``x`` fell to 0: located and written into ``out = (e, leaves, t_end)``), or it is
    stuck (energy below 0, or MAX_CONTACT_TIMES).  ``steps`` and ``overlap_max`` are updated in place."""
    (x, v, t), (per_mass, g, lf), (e, leaves, t_end), (law, m, v0) = start, par, out, problem
    dt = tc / TIME_STEPS_PER_CONTACT
    max_steps = int(np.ceil(MAX_CONTACT_TIMES * TIME_STEPS_PER_CONTACT))
    alive, x, v, t = rows, x[rows], v[rows], t[rows]
    om = x.copy()
    ends, switch = [], []  # (rows, x, v, t) at the start of the step where the contact ended; where phase 3 starts
    p = [per_mass.take(alive)] + [q[alive] for q in (g, lf, dt)]
    for step in range(1, max_steps + 1):
        if not alive.size:
            break
        law_a, gg, ll, hh = p
        x_new, v_new = _rk4(law_a, 1.0, gg, x, v, hh)
        om = np.maximum(om, x_new)
        turn = (v > 0.0) & ~(v_new > 0.0)  # the deepest overlap is inside this step
        if turn.any():
            j = np.flatnonzero(turn)
            at = lambda s: _rk4(law_a.take(j), 1.0, gg[j], x[j], v[j], s)
            om[j] = np.maximum(om[j], at(_root_in_step(lambda s: at(s)[1], v[j], hh[j]))[0])
        ended = x_new <= 0.0
        if ll.any():  # F <= 0
            ended |= ll & (law_a.force(x_new, v_new) <= 0.0)
        stuck = np.zeros_like(ended) if step < max_steps else ~ended
        if (gg > 0.0).any():  # the energy per unit mass below 0 (without gravity it cannot be)
            stuck |= ~ended & (0.5 * v_new * v_new + law_a.elastic_potential(x_new) - gg * x_new < 0.0)
        moved_out = ~ended & ~stuck & (v_new < 0.0) & (x_new <= SWITCH_FRACTION * om)
        done = ended | stuck | moved_out
        t_new = t + hh
        if done.any():
            if ended.any():
                ends.append((alive[ended], x[ended], v[ended], t[ended]))
            if moved_out.any():
                switch.append((alive[moved_out], x_new[moved_out], v_new[moved_out], t_new[moved_out]))
            overlap_max[alive[done]] = om[done]
            steps[alive[done]] += step
            keep = ~done
            alive, x, v, t, om = alive[keep], x_new[keep], v_new[keep], t_new[keep], om[keep]
            p = [p[0].take(keep)] + [q[keep] for q in p[1:]]
        else:
            x, v, t = x_new, v_new, t_new
    if ends:  # located in t as accurate.py does, and e from there (free flight after F = 0 with limitForce)
        j, xs, vs, ts = (np.concatenate(q) for q in zip(*ends))
        e[j], leaves[j], t_end[j] = _contact_end(law.take(j), m[j], g[j], xs, vs, dt[j], lf[j], v0[j], ts)
    return tuple(np.concatenate(q) for q in zip(*switch)) if switch else None


def _phase_w(rows, x, v, t, par, v0, steps, out):
    """Phase 3 of ``rows`` from ``(x, v, t)`` (moving out; ``par`` as in :func:`_phase_t`): W_STEPS RK4 steps of
    ``w = x^(1/4)`` down to 0, the exit; with limitForce the contact ends where ``F`` falls to 0, located in its
    step, then free flight.  Writes ``out = (e, leaves, t_end)`` and ``steps``; returns the rows that turned back
    (``x' >= 0``: not taken here)."""
    e, leaves, t_end = out
    per_mass, g, lf = par
    law, gg, ll = per_mass.take(rows), g[rows], lf[rows]
    w0 = x ** 0.25
    h = -w0 / W_STEPS
    vv, tt = v.copy(), t.copy()
    live = np.arange(rows.size)  # the rows still stepping
    ended = np.zeros(rows.size, dtype=bool)
    turned = np.zeros(rows.size, dtype=bool)
    x_f, v_f, t_f = np.zeros(rows.size), np.zeros(rows.size), np.zeros(rows.size)
    for i in range(W_STEPS):
        if not live.size:
            break
        law_l, g_, w0_, h_ = law.take(live), gg[live], w0[live], h[live]
        w_i = w0_ + i * h_
        w_next = np.zeros_like(w_i) if i + 1 == W_STEPS else w0_ + (i + 1) * h_
        t_new, v_new = _rk4_w(law_l, g_, w_i, tt[live], vv[live], w_next - w_i)
        steps[rows[live]] += 1
        bad = ~(v_new < 0.0)  # turned back, or not finite: phase 3 cannot go on
        cross = ~bad & ll[live] & (law_l.force(w_next ** 4, v_new) <= 0.0)
        if cross.any():  # limitForce: F fell to 0 in this step
            j, r = np.flatnonzero(cross), live[cross]
            law_j = law_l.take(j)
            at = lambda s: _rk4_w(law_j, g_[j], w_i[j], tt[r], vv[r], -s)
            s = _root_in_step(lambda s: law_j.force((w_i[j] - s) ** 4, at(s)[1]),
                              law_j.force(w_i[j] ** 4, vv[r]), w_i[j] - w_next[j])
            t_f[r], v_f[r] = at(s)
            x_f[r] = (w_i[j] - s) ** 4
            ended[r] = True
        turned[live[bad]] = True
        go = ~bad & ~cross
        tt[live[go]], vv[live[go]] = t_new[go], v_new[go]
        live = live[go]
    exit_ = ~ended & ~turned  # reached w = 0: the overlap criterion's exit
    climb = v_f * v_f - 2.0 * gg * x_f
    out_force = ended & (v_f < 0.0) & (climb > 0.0)
    e[rows] = np.where(exit_, -vv, np.where(out_force, np.sqrt(np.where(out_force, climb, 0.0)), 0.0)) / v0[rows]
    leaves[rows] = exit_ | out_force
    t_end[rows] = np.where(exit_, tt, np.where(out_force, t_f, np.inf))
    return rows[turned]
