"""The accurate reference of the normal impact with cohesion: the replicas' force law solved with Dormand-Prince
5(4), the contact exit, the bridge rupture and the trapped state located as events on the dense output, and the
sticking speed by bisection on it.

The problem (one sphere on a wall, or a pair reduced to ``m*``, ``R*``): the overlap ``delta`` (> 0 in contact,
``-delta`` the gap) and its rate ``u = d delta / dt`` (> 0 approaching) obey

    m delta'' = -(Fn(delta, vn) + F_coh(delta, vn)) + m g,        vn = -u

with ``Fn`` the normal law's force as LIGGGHTS computes it (a law's ``liggghts_force``, clipped at 0 with
``limitForce``), ``F_coh`` the cohesion model's (:class:`mastercurve.physics.cohesion.CohesionKernel`: its
touching force while ``delta >= 0``, its close-path force while a bridge exists across the gap) and ``g``
gravity (0 for a pair).  The force is discontinuous at ``delta = 0`` (easo's touching capillary force is
constant, its bridge force another) and at the rupture, so the integration stops at each of these events and
restarts from them: no step straddles a discontinuity.  Phases: ``contact`` (``delta >= 0``), ``bridge``
(apart, bridge intact), ``free`` (apart, no force but gravity).  The impact ends when the body leaves for good
(exit from contact or rupture of the bridge: ``e = u_out / u_in`` without gravity) or is *trapped*: its
velocity turns back towards the contact (``u`` crossing 0 upwards) before it left; with a dissipative force
the energy only falls, so the interval it can reach only shrinks, and it never leaves.

Dormand & Prince (1980) 5(4) with the 4th-order continuous extension of Hairer, Norsett & Wanner (1993, II.6)
(the same tableau and dense-output matrix as scipy's ``RK45``, written here in NumPy); error control on the
5th-order solution with the usual ``rtol``, ``atol`` norm.  ``tests/unit/test_cohesion_reference.py`` shows the
order on closed forms, the convergence of ``e`` and of the sticking speed as ``rtol`` falls, and the sticking
speed's scaling with the cohesion energy density.

References
----------
Dormand, J. R., Prince, P. J. (1980). A family of embedded Runge-Kutta formulae. J. Comp. Appl. Math. 6, 19-26.
Hairer, E., Norsett, S. P., Wanner, G. (1993). Solving Ordinary Differential Equations I, 2nd ed., Springer.
"""

from __future__ import annotations

import math
from typing import Callable, NamedTuple

import numpy as np

from .cohesion import Contact

# Dormand-Prince 5(4) tableau
C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
A = [np.array([]), np.array([1 / 5]), np.array([3 / 40, 9 / 40]), np.array([44 / 45, -56 / 15, 32 / 9]),
     np.array([19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729]),
     np.array([9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]),
     np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])]
B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0.0])
E = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])  # B5 - B4
P = np.array([  # dense output: y(t + th h) = y + h K^T P [th, th^2, th^3, th^4]
    [1, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0, 0, 0, 0],
    [0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
    [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]])
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0  # step-size controller (Hairer II.4)
EVENT_TOLERANCE = 1e-14  # relative width of an event's time bracket after bisection on the dense output
MAX_STEPS = 2_000_000  # accepted and rejected steps of one phase
BRIDGE_MIN_GAP_PER_RADIUS = 1e-12  # the bridge force is evaluated at no smaller gap (past contact within a step)


def dopri_step(fun, t, y, f, h):
    """One Dormand-Prince step: ``(y_new, f_new, error_estimate, K)`` (``K``: the 7 stages, shape (7, n))."""
    k = np.empty((7, y.size))
    k[0] = f
    for s in range(1, 7):
        k[s] = fun(t + C[s] * h, y + h * (A[s] @ k[:s]))
    y_new = y + h * (B @ k)
    return y_new, k[6], h * (E @ k), k


def dense(y, h, k, theta):
    """The continuous extension at ``t + theta h`` of a step from ``y`` with stages ``k``."""
    q = k.T @ P
    return y + h * (q @ np.array([theta, theta ** 2, theta ** 3, theta ** 4]))


class EventHit(NamedTuple):
    """Where an event stopped the integration: its name, the time and the state there."""

    name: str
    t: float
    y: np.ndarray


def solve_until(fun, y0, t0, events, *, rtol, atol, h0, t_max):
    """Integrate ``y' = fun(t, y)`` from ``(t0, y0)`` until the first event, DP5(4) with dense output.

    ``events``: ``{name: (g, direction)}``, ``g(y) -> float``, the event where ``g`` crosses 0 in ``direction``
    (+1 upwards, -1 downwards), located by bisection on the dense output.  Returns an :class:`EventHit`
    (``"t_max"`` if none came before ``t_max``) and the number of steps.
    """
    t, y = t0, np.asarray(y0, dtype=float)
    f = fun(t, y)
    h = h0
    g_old = {name: g(y) for name, (g, _) in events.items()}
    for n in range(MAX_STEPS):
        if t + h > t_max:
            h = t_max - t
        y_new, f_new, err, k = dopri_step(fun, t, y, f, h)
        scale = atol + rtol * np.maximum(np.abs(y), np.abs(y_new))
        err_norm = float(np.sqrt(np.mean((err / scale) ** 2)))
        if not err_norm <= 1.0:  # NaN too
            h *= max(MIN_FACTOR, SAFETY * err_norm ** -0.2) if np.isfinite(err_norm) else MIN_FACTOR
            continue
        hits = []
        for name, (g, direction) in events.items():
            g_new = g(y_new)
            if (direction > 0 and g_old[name] < 0.0 <= g_new) or (direction < 0 and g_old[name] > 0.0 >= g_new):
                lo, hi = 0.0, 1.0
                while (hi - lo) > EVENT_TOLERANCE:
                    mid = 0.5 * (lo + hi)
                    gm = g(dense(y, h, k, mid))
                    if (direction > 0 and gm < 0.0) or (direction < 0 and gm > 0.0):
                        lo = mid
                    else:
                        hi = mid
                hits.append((hi, name))
            g_old[name] = g_new
        if hits:
            theta, name = min(hits)
            return EventHit(name, t + theta * h, dense(y, h, k, theta)), n + 1
        t, y, f = t + h, y_new, f_new
        if t >= t_max:
            return EventHit("t_max", t, y), n + 1
        h *= min(MAX_FACTOR, SAFETY * max(err_norm, 1e-10) ** -0.2)
    raise RuntimeError(f"no event after {MAX_STEPS} steps")


class CohesiveImpact(NamedTuple):
    """One impact with cohesion (SI): ``mass`` (``m*``), ``radius_i``, ``radius_j`` (``None``: a wall; the
    contact geometry the cohesion model sees), the normal law's ``normal_force(overlap, vn, p1, p2, radius,
    mass)`` with ``p1``, ``p2`` and its ``radius`` (``R*``), ``limit_force``, the cohesion ``kernel`` and its
    one-case ``params``, ``gravity``."""

    mass: float
    radius_i: float
    radius_j: float | None
    normal_force: Callable
    p1: float
    p2: float
    radius: float
    limit_force: bool
    kernel: object
    params: object
    gravity: float = 0.0
    close_on_wall: bool = False


class Outcome(NamedTuple):
    """How an impact ends: ``e = u_out / u_in`` (0 if trapped), ``trapped``, ``overlap_max_m``, the time of the
    end event ``t_end_s`` and the steps taken; ``exit_gap_m`` the gap at which the last force ended (rupture);
    ``turn_overlap_m`` the overlap where a trapped body turned back (``-gap`` in a bridge; NaN if it left)."""

    e: float
    trapped: bool
    overlap_max_m: float
    t_end_s: float
    steps: int
    exit_gap_m: float
    turn_overlap_m: float = np.nan


def _contact(imp, delta, vn):
    one = np.ones(1)
    if imp.radius_j is None:
        return Contact(True, imp.radius_i * one, 0.0 * one, imp.radius_i * one, (imp.radius_i - delta) * one,
                       vn * one)
    radsum = imp.radius_i + imp.radius_j
    return Contact(False, imp.radius_i * one, imp.radius_j * one, radsum * one, (radsum - delta) * one, vn * one)


class _Forces:
    """``_force`` of one impact problem with its constant one-element arrays made once (the same doubles as
    building them at each call: an impact evaluates the force some 10^3-10^4 times)."""

    def __init__(self, imp):
        self.imp = imp
        self.p1, self.p2, self.radius, self.mass = (np.array([x]) for x in (imp.p1, imp.p2, imp.radius, imp.mass))
        one = np.ones(1)
        if imp.radius_j is None:
            self.wall, self.ri, self.rj, self.radsum = True, imp.radius_i * one, 0.0 * one, imp.radius_i * one
            self.r0 = imp.radius_i
        else:
            radsum = imp.radius_i + imp.radius_j
            self.wall, self.ri, self.rj, self.radsum = False, imp.radius_i * one, imp.radius_j * one, radsum * one
            self.r0 = radsum
        self.bridge_min = -BRIDGE_MIN_GAP_PER_RADIUS * imp.radius_i

    def contact(self, delta, vn):
        return Contact(self.wall, self.ri, self.rj, self.radsum, np.array([self.r0 - delta]), np.array([vn]))

    def __call__(self, phase, delta, u):
        """The total force along the normal (repulsive > 0) in ``phase``."""
        imp, vn = self.imp, -u
        if phase == "contact":  # continued past delta = 0 as at delta = 0 (the exit step stays finite)
            delta = max(delta, 0.0)
            fn = float(imp.normal_force(np.array([delta]), np.array([vn]), self.p1, self.p2, self.radius,
                                        self.mass)[0])
            if imp.limit_force:
                fn = max(fn, 0.0)
            with np.errstate(invalid="ignore", divide="ignore"):
                fc = imp.kernel.touching(imp.params, self.contact(delta, vn), np.ones(1)).fn
            return fn + float(fc[0])
        if phase == "bridge":  # continued past contact as at a gap of 1e-12 R (washino is 0 * inf at gap 0)
            delta = min(delta, self.bridge_min)
            with np.errstate(invalid="ignore", divide="ignore"):
                c = imp.kernel.close(imp.params, self.contact(delta, vn), np.ones(1))
            return float(c.fn[0]) if c.acting[0] else 0.0
        return 0.0


def _force(imp, phase, delta, u):
    """The total force along the normal (repulsive > 0) in ``phase``."""
    return _Forces(imp)(phase, delta, u)


_RUPTURE_CACHE = {}  # id(imp) -> (imp, gap): the rupture gap of the problems in use (a bisection of 200 steps)


def _rupture_gap(imp):
    """The gap at which the bridge breaks in the close path (``physics.cohesion`` break rules), or None."""
    if imp.kernel.close is None or (imp.radius_j is None and not imp.close_on_wall):
        return None
    hit = _RUPTURE_CACHE.get(id(imp))
    if hit is not None and hit[0] is imp:
        return hit[1]
    if len(_RUPTURE_CACHE) > 64:
        _RUPTURE_CACHE.clear()
    gap = _rupture_gap_bisection(imp)
    _RUPTURE_CACHE[id(imp)] = (imp, gap)
    return gap


def _rupture_gap_bisection(imp):
    lo, hi = 0.0, 10.0 * imp.radius_i
    state = lambda gap: _bridge_acting(imp, gap)
    if not state(1e-15 * imp.radius_i):
        return 0.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if state(mid):
            lo = mid
        else:
            hi = mid
    return hi


def _bridge_acting(imp, gap):
    c = imp.kernel.close(imp.params, _contact(imp, -gap, 0.0), np.ones(1))
    return bool(c.acting[0])


def impact(imp, speed_m_per_s, *, rtol=1e-10, atol_scale=1e-12, t_max_s=None):
    """The :class:`Outcome` of an impact at ``speed_m_per_s``, starting at first touch (``delta = 0``)."""
    m, g = imp.mass, imp.gravity
    scale_len = imp.radius_i
    atol = np.array([atol_scale * scale_len, atol_scale * max(speed_m_per_s, 1e-12)])
    t_char = np.sqrt(m * scale_len / max(abs(_force(imp, "contact", 1e-3 * scale_len, 0.0)), 1e-300)) * 1e-3
    t_max = 1e6 * t_char if t_max_s is None else t_max_s
    rupture = _rupture_gap(imp)

    force = _Forces(imp)

    def rhs(phase):
        return lambda t, y: np.array([y[1], (-force(phase, y[0], y[1]) + m * g) / m])

    y = np.array([0.0, float(speed_m_per_s)])
    t, steps, peak, phase = 0.0, 0, 0.0, "contact"
    if getattr(imp.kernel, "forms_apart", False) and rupture:  # washino: the bridge forms on approach
        y, phase = np.array([-rupture * (1.0 - 1e-12), float(speed_m_per_s)]), "bridge"
    h0 = t_char
    while True:
        events = {"turn_back": (lambda y: y[1], +1)}
        if phase == "contact":
            events["exit"] = (lambda y: y[0], -1)
            events["peak"] = (lambda y: y[1], -1)
        if phase == "bridge":
            events["rupture"] = (lambda y: y[0] + rupture, -1)
            events["touch"] = (lambda y: y[0], +1)
        if phase == "free":
            events = {"touch": (lambda y: y[0], +1)}
        hit, n = solve_until(rhs(phase), y, t, events, rtol=rtol, atol=atol, h0=h0, t_max=t_max)
        steps += n
        t, y = hit.t, hit.y
        if hit.name == "peak":
            peak = max(peak, float(y[0]))
            continue
        if hit.name == "t_max":
            return Outcome(np.nan, False, peak, t, steps, np.nan)
        if hit.name == "turn_back":
            return Outcome(0.0, True, peak, t, steps, np.nan, float(y[0]))
        if hit.name == "exit":
            if rupture:
                phase, y = "bridge", np.array([0.0, y[1]])
                continue
            return Outcome(-y[1] / speed_m_per_s, False, peak, t, steps, 0.0)
        if hit.name == "rupture":
            if g == 0.0:
                return Outcome(-y[1] / speed_m_per_s, False, peak, t, steps, rupture)
            phase = "free"
            continue
        if hit.name == "touch":
            phase, y = "contact", np.array([0.0, y[1]])
            continue


def sticking_speed(imp, v_low, v_high, *, rtol=1e-10, speed_rtol=1e-9):
    """The impact speed below which the body is trapped, by bisection on :func:`impact` in ``[v_low, v_high]``
    (``v_low`` must be trapped, ``v_high`` must leave; ValueError otherwise).  Returns ``(v_stick, steps)``."""
    lo, hi = float(v_low), float(v_high)
    out_lo, out_hi = impact(imp, lo, rtol=rtol), impact(imp, hi, rtol=rtol)
    if not out_lo.trapped or out_hi.trapped:
        raise ValueError(f"sticking speed not bracketed: {lo} m/s trapped={out_lo.trapped}, "
                         f"{hi} m/s trapped={out_hi.trapped}")
    steps = out_lo.steps + out_hi.steps
    while (hi - lo) > speed_rtol * hi:
        mid = np.sqrt(lo * hi)
        out = impact(imp, mid, rtol=rtol)
        steps += out.steps
        if out.trapped:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi), steps


MARGIN_NODES, MARGIN_WEIGHTS = np.polynomial.legendre.leggauss(8)  # quadrature of the work still needed


def _work_to_leave(imp, delta_turn):
    """The static work (J) from the turning overlap ``delta_turn`` (``-gap`` in a bridge) to where the last force
    ends: ``int (m g - F(delta, 0)) d delta`` over the contact (from ``delta_turn`` to 0) and the bridge (to the
    rupture), 8-point Gauss-Legendre on each part (a guide for the root-find only, damping left out)."""
    rupture = _rupture_gap(imp) or 0.0
    mg, force = imp.mass * imp.gravity, _Forces(imp)

    def part(phase, a, b):  # int_a^b (m g - F) d delta, b > a
        if b <= a:
            return 0.0
        x = 0.5 * (b - a) * MARGIN_NODES + 0.5 * (a + b)
        return 0.5 * (b - a) * sum(w * (mg - force(phase, d, 0.0)) for w, d in zip(MARGIN_WEIGHTS, x))

    work = part("contact", 0.0, delta_turn) if delta_turn > 0.0 else 0.0
    if rupture:
        work += part("bridge", -rupture, min(delta_turn, 0.0))
    return work


def stick_margin(imp, outcome, speed_m_per_s):
    """A signed energy margin (J) of an :class:`Outcome` at ``speed_m_per_s``, continuous across the sticking
    threshold: the exit kinetic energy ``m (e v)^2 / 2`` (> 0) if the body left, minus the static work still
    needed from the turning point to the end of the last force (< 0) if it was trapped; both tend to 0 at the
    threshold (the body reaches the end with zero speed), and near it both are about linear in ``v^2``.  Only its
    sign says trapped or not (the outcome's own flag); its size guides :func:`sticking_speed_root`."""
    if outcome.trapped:
        return -max(_work_to_leave(imp, float(outcome.turn_overlap_m)), 0.0)
    return 0.5 * imp.mass * (float(outcome.e) * speed_m_per_s) ** 2


def sticking_speed_root(imp, v_low, v_high, *, rtol=1e-10, speed_rtol=1e-9, out_low=None, out_high=None):
    """The sticking speed as :func:`sticking_speed` gives it (the middle of a bracket ``[lo, hi]``, ``lo`` trapped,
    ``hi`` leaving, ``hi - lo <= speed_rtol hi``), found by regula falsi in ``v^2`` on :func:`stick_margin`
    (and, once one end has moved twice in a row, the secant of that end's last two points aimed a little past
    the root, so that the other end moves too) instead of bisection: the same outcome of :func:`impact` decides
    each side, so the bracket is as sure as bisection's; it only needs fewer impacts (the 17 cohesion contacts of
    the test decks and in.cohesion, with check's factor-8 bracket search, to 1e-4: 150 impacts against the
    bisection's 347, 5-13 per contact).  A trial within ``0.45 speed_rtol hi`` of an end is moved to that
    distance, and a bisection step follows three trials that did not halve the bracket.  ``out_low``, ``out_high``: the
    impacts at ``v_low``, ``v_high`` if already computed (at the same ``rtol``).  Returns ``(v_stick, steps)``."""
    lo, hi = float(v_low), float(v_high)
    out_lo = impact(imp, lo, rtol=rtol) if out_low is None else out_low
    out_hi = impact(imp, hi, rtol=rtol) if out_high is None else out_high
    if not out_lo.trapped or out_hi.trapped:
        raise ValueError(f"sticking speed not bracketed: {lo} m/s trapped={out_lo.trapped}, "
                         f"{hi} m/s trapped={out_hi.trapped}")
    steps = out_lo.steps + out_hi.steps
    f_lo, f_hi = stick_margin(imp, out_lo, lo), stick_margin(imp, out_hi, hi)
    side, width_ref, tries, prev = 0, hi - lo, 0, None  # prev: the moving end's last (v, f) before it moved
    while (hi - lo) > speed_rtol * hi:
        tol = 0.45 * speed_rtol * hi
        # regula falsi in v^2 across the bracket (the margin is about linear in the impact energy near it)
        mid = math.sqrt((lo * lo * f_hi - hi * hi * f_lo) / (f_hi - f_lo)) if f_hi > f_lo else math.nan
        if prev is not None:  # one end moved twice in a row: the secant of its last two points, aimed past
            (v_a, f_a), (v_b, f_b) = prev, ((lo, f_lo) if side < 0 else (hi, f_hi))
            if f_b != f_a:
                root2 = v_b * v_b - f_b * (v_b * v_b - v_a * v_a) / (f_b - f_a)
                mid = math.sqrt(root2) if root2 > 0.0 else math.nan
                mid = mid - side * max(tol, 0.2 * abs(mid - v_b))  # aim past it, onto the other side
        if tries >= 3 or not math.isfinite(mid):  # three trials without halving the bracket: bisect
            mid = 0.5 * (lo + hi)
        mid = min(max(mid, lo + tol), hi - tol)
        out = impact(imp, mid, rtol=rtol)
        steps += out.steps
        f_mid = stick_margin(imp, out, mid)
        tries += 1
        if out.trapped:
            prev = (lo, f_lo) if side < 0 else None
            lo, f_lo, side = mid, min(f_mid, -1e-300), -1
        else:
            prev = (hi, f_hi) if side > 0 else None
            hi, f_hi, side = mid, max(f_mid, 1e-300), +1
        if (hi - lo) <= 0.5 * width_ref:
            tries, width_ref = 0, hi - lo
    return 0.5 * (lo + hi), steps


def rupture_gap_m(imp):
    """The gap at which the bridge of ``imp`` breaks by the cohesion kernel's own rule (``physics.cohesion``:
    ``min((1 + theta/2) V_b^(1/3), (maxSep - 1)(R_i + R_j))``, easo ``:310-322``); None where no force acts across
    a gap (sjkr, sjkr2; a primitive wall unless ``close_on_wall``)."""
    return _rupture_gap(imp)


RESTING_SCAN_POINTS = 400  # overlaps scanned, geometric from 1e-12 R to R, for the last sign change


def resting_overlap_m(imp):
    """The resting overlap: the largest ``delta`` in ``(0, R_i]`` where the static force balances,
    ``Fn(delta, 0) + F_coh(delta, 0) = m g`` (the normal law as LIGGGHTS computes it, the cohesion kernel's
    touching force, gravity into the wall), the force repulsive just above it (a stable rest).  0 when the
    force is repulsive at every overlap and there is no gravity (nothing holds the bodies together); NaN when
    it is attractive up to ``R_i`` (the body sinks: a linear spring softened past zero)."""
    r = imp.radius_i
    force = _Forces(imp)
    net = lambda d: force("contact", d, 0.0) - imp.mass * imp.gravity
    deltas = np.geomspace(1e-12 * r, r, RESTING_SCAN_POINTS)
    values = np.array([net(d) for d in deltas])
    if values[-1] <= 0.0:
        return np.nan
    below = np.flatnonzero(values <= 0.0)
    if below.size == 0:
        return 0.0
    lo, hi = deltas[below[-1]], deltas[below[-1] + 1]
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if net(mid) <= 0.0:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * hi:
            break
    return 0.5 * (lo + hi)
