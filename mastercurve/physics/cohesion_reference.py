"""The accurate reference of the normal impact with cohesion: the replicas' force law solved with Dormand-Prince
5(4), the contact exit, the bridge rupture and the trapped state located as events on the dense output, and the
sticking speed by rounds of trial speeds on it.  Many impacts (problems and speeds) are integrated together
(:func:`impacts`): each lane its own step size, phase and events, the force evaluated for all lanes of a
normal law and cohesion model at once, so that a check's references cost a few integrations, not one per
impact.  Inside the reference ``libm`` uses NumPy's ufuncs (:func:`mastercurve.physics.libm.numpy_ufuncs`):
the models' formulas, not LIGGGHTS' last bits.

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
5th-order solution with the usual ``rtol``, ``atol`` norm; an event's time by Newton's method on the quartic
dense output (kept in its bracket, to 1e-14 of the step).  ``tests/unit/test_cohesion_reference.py`` shows the
order on closed forms, the convergence of ``e`` and of the sticking speed as ``rtol`` falls, and the sticking
speed's scaling with the cohesion energy density.

References
----------
Dormand, J. R., Prince, P. J. (1980). A family of embedded Runge-Kutta formulae. J. Comp. Appl. Math. 6, 19-26.
Hairer, E., Norsett, S. P., Wanner, G. (1993). Solving Ordinary Differential Equations I, 2nd ed., Springer.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

from .cohesion import Contact
from .libm import numpy_ufuncs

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
EVENT_TOLERANCE = 1e-14  # relative width of an event's time bracket on the dense output (:func:`_locate`)
MAX_STEPS = 2_000_000  # accepted and rejected steps of one phase
H_COLLAPSE = 1e-12  # a lane whose step falls below this times its t_char ends without an outcome (NaN)
BRIDGE_MIN_GAP_PER_RADIUS = 1e-12  # the bridge force is evaluated at no smaller gap (past contact within a step)


def _combination(coefficients, k):
    """``sum_j coefficients[j] k[j]`` for each element of ``k[j]``, by :func:`numpy.einsum`'s own loop: it sums over
    ``j`` in order for each element, so a lane's doubles depend on its own values alone, not on how many lanes are
    computed with it or where it sits among them (a matrix product through BLAS blocks the sums by the array's
    size and alignment: a lane then rounds differently alone and in a batch)."""
    return np.einsum("j,j...->...", coefficients, k)


def dopri_step(fun, t, y, f, h):
    """One Dormand-Prince step: ``(y_new, f_new, error_estimate, K)`` (``K``: the 7 stages, shape ``(7, *y.shape)``).

    ``y`` of any shape: one problem ``(n,)``, or lanes ``(lanes, n)`` with ``h`` of shape ``(lanes, 1)`` and ``t``
    of shape ``(lanes,)`` (each lane its own step).  The stages are combined lane by lane (:func:`_combination`):
    a lane integrated with others gets the doubles it gets alone."""
    k = np.empty((7,) + y.shape)
    k[0] = f
    h_t = np.reshape(h, np.shape(t)) if np.ndim(h) else h
    for s in range(1, 7):
        k[s] = fun(t + C[s] * h_t, y + h * _combination(A[s], k[:s]))
    y_new = y + h * _combination(B, k)
    return y_new, k[6], h * _combination(E, k), k


def _patterns(nonzero):
    """The rows of a boolean matrix grouped by their pattern of True columns: ``[(rows, columns), ...]``."""
    groups = {}
    for row, mask in enumerate(nonzero):
        groups.setdefault(tuple(np.flatnonzero(mask)), []).append(row)
    return [(np.array(rows), np.array(cols)) for cols, rows in groups.items() if cols]


# P's stages with a weight (all but the second), the groups of stages by the powers their weight has, and the
# groups of powers by the stages that weigh in them: :func:`dense` and :func:`_dense_coefficients` compute each
# weight and sum term by term in that order, the terms of one group at once
_WEIGHTED = np.flatnonzero(P.any(axis=1))
_STAGE_POWERS = _patterns(P != 0.0)
_POWER_STAGES = _patterns((P != 0.0).T)


def dense(y, h, k, theta):
    """The continuous extension at ``t + theta h`` of a step from ``y`` with stages ``k`` (``theta`` a number, or one
    per lane), elementwise: the weights ``P [theta, theta^2, theta^3, theta^4]`` and their sum over the stages
    term by term (an ``einsum`` over lanes of per-lane weights rounds by the arrays' layout); each stage's weight
    sums its nonzero terms in order of the power, and the stages' terms are summed in order of the stage."""
    theta = np.asarray(theta, dtype=float)
    powers = (theta, theta ** 2, theta ** 3, theta ** 4)
    weights = np.empty((P.shape[0],) + theta.shape)
    shape = (-1,) + (1,) * theta.ndim  # a stage's coefficient against each theta
    for stages, cols in _STAGE_POWERS:
        w = P[stages, cols[0]].reshape(shape) * powers[cols[0]]
        for j in cols[1:]:
            w = w + P[stages, j].reshape(shape) * powers[j]
        weights[stages] = w
    column = weights[_WEIGHTED].reshape(weights[_WEIGHTED].shape + (1,) * (k.ndim - 1 - theta.ndim))
    terms = column * k[_WEIGHTED]
    total = terms[0]
    for term in terms[1:]:
        total = total + term
    return y + h * total


def _dense_coefficients(k):
    """The coefficients of ``theta^1 .. theta^4`` in :func:`dense` of one component, before the factor ``h``:
    ``sum_s k[s] P[s, j]`` term by term, in order of the stage (``k``: (7, lanes)); shape (4, lanes)."""
    out = np.empty((P.shape[1],) + k.shape[1:])
    for powers, stages in _POWER_STAGES:
        total = P[stages[0], powers][:, None] * k[stages[0]][None, :]
        for s in stages[1:]:
            total = total + P[s, powers][:, None] * k[s][None, :]
        out[powers] = total
    return out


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


class Paused(NamedTuple):
    """An impact stopped before its end (:func:`impacts`' ``background``): its integration's whole state, from
    which a later call continues it (``resume``) with the same doubles as if it had not stopped."""

    t: float
    y: np.ndarray
    f: np.ndarray
    g_old: np.ndarray
    h: float
    phase: int
    steps: int
    phase_steps: int
    peak: float


PAUSED_FIELDS = ("t", "y", "f", "g_old", "h", "phase", "steps", "phase_steps", "peak")  # of the state dict, as Paused


def _contact(imp, delta, vn):
    one = np.ones(1)
    if imp.radius_j is None:
        return Contact(True, imp.radius_i * one, 0.0 * one, imp.radius_i * one, (imp.radius_i - delta) * one,
                       vn * one)
    radsum = imp.radius_i + imp.radius_j
    return Contact(False, imp.radius_i * one, imp.radius_j * one, radsum * one, (radsum - delta) * one, vn * one)


CONTACT, BRIDGE, FREE = 0, 1, 2  # the phases of an impact (module docstring)


def _quiet():
    """The floating-point state around the lanes' force (:meth:`_Lanes.force`): no warning of 0/0 or x/0."""
    return np.errstate(invalid="ignore", divide="ignore")


def _group_key(imp):
    """What the lanes of one vectorised run share: the functions and the switches; walls and pairs together where
    the cohesion kernel takes a wall flag per case (``walls_and_pairs``: sjkr, sjkr2, which act only touching)."""
    wall = None if imp.kernel.walls_and_pairs else imp.radius_j is None
    return (imp.normal_force, imp.kernel, bool(imp.limit_force), wall, bool(imp.close_on_wall))


class _Lanes:
    """The force of many impact problems of one :func:`_group_key` at once, one problem per lane (arrays ``(n,)``;
    a single problem broadcasts against any number of overlaps)."""

    # the per-lane arrays _Groups concatenates (a block also keeps its lanes' "wall" flags, for its own force)
    FIELDS = ("mass", "ri", "rj", "radsum", "p1", "p2", "radius", "gravity", "rupture", "bridge_min")

    def __init__(self, imps):
        distinct = list({id(i): i for i in imps}.values())  # each distinct problem once (a search gives each
        slot = {id(i): k for k, i in enumerate(distinct)}  # many lanes), then per lane
        lane_of = np.array([slot[id(i)] for i in imps], dtype=np.int64)
        col = lambda get: np.array([float(get(i)) for i in distinct])[lane_of]
        wall = np.array([i.radius_j is None for i in distinct], dtype=bool)[lane_of]
        ri = col(lambda i: i.radius_i)
        rj = col(lambda i: 0.0 if i.radius_j is None else i.radius_j)  # a wall's: 0 (LIGGGHTS' sidata.radj)
        arrays = dict(mass=col(lambda i: i.mass), ri=ri, rj=rj, radsum=np.where(wall, ri, ri + rj),
                      p1=col(lambda i: i.p1), p2=col(lambda i: i.p2), radius=col(lambda i: i.radius),
                      gravity=col(lambda i: i.gravity), rupture=col(lambda i: _rupture_gap(i) or 0.0),
                      bridge_min=-BRIDGE_MIN_GAP_PER_RADIUS * ri, wall=wall)
        params = type(imps[0].params)(*(np.concatenate([np.atleast_1d(getattr(i.params, f)) for i in distinct])
                                        for f in imps[0].params._fields)).take(lane_of)
        self._set(imps[0], arrays, params)

    def _set(self, first, arrays, params):
        self.first, self.size = first, arrays["ri"].size  # the first problem: the group's functions and switches
        self.normal_force, self.kernel, self.limit_force, wall, _ = _group_key(first)
        for v in arrays.values():  # read-only: the cohesion kernel's per-case memo finds them by identity
            v.flags.writeable = False
        if wall is None:  # walls and pairs together: one flag per lane where both are here
            walls = arrays["wall"]
            wall = bool(walls[0]) if walls.size and (walls.all() or not walls.any()) else walls
        self.wall = wall
        self.a, self.params = arrays, params
        self.one = np.ones(self.size)

    def take(self, index):
        """The lanes ``index`` (a new object)."""
        out = object.__new__(_Lanes)
        out._set(self.first, {k: v[index] for k, v in self.a.items()}, self.params.take(index))
        return out

    def force(self, phase, delta, u):
        """The total force along the normal (repulsive > 0) of each lane in its ``phase``: the contact phase
        continued past ``delta = 0`` as at ``delta = 0`` (the exit step stays finite), the bridge continued past
        contact as at a gap of 1e-12 R (washino is 0 * inf at gap 0), nothing in free flight.  A phase no lane is
        in is not evaluated (each lane's force is its phase's alone, so the doubles are the same).  Called inside
        ``np.errstate(invalid="ignore", divide="ignore")`` (:func:`_quiet`, once per integration, not per call)."""
        a, vn = self.a, -u
        r0 = a["radsum"]
        in_contact = phase == CONTACT
        if in_contact.any():
            dc = np.maximum(delta, 0.0)
            fn = self.normal_force(dc, vn, a["p1"], a["p2"], a["radius"], a["mass"])
            if self.limit_force:
                fn = np.maximum(fn, 0.0)
            touching = self.kernel.touching(self.params, Contact(self.wall, a["ri"], a["rj"], r0, r0 - dc, vn),
                                            self.one)
            total = np.where(in_contact, fn + touching.fn, 0.0)
        else:
            total = np.zeros(delta.shape)
        if self.kernel.close is not None:
            in_bridge = phase == BRIDGE
            if in_bridge.any():
                db = np.minimum(delta, a["bridge_min"])
                close = self.kernel.close(self.params, Contact(self.wall, a["ri"], a["rj"], r0, r0 - db, vn),
                                          None)  # a bridge exists: its normal force alone
                total = np.where(in_bridge, np.where(close.acting, close.fn, 0.0), total)
        return total


class _Groups:
    """Lanes of several :func:`_group_key` groups in one integration: the lanes of each group contiguous, in the
    order given; :meth:`force` evaluates each group on its block (:class:`_Lanes`), :meth:`take` keeps the order."""

    def __init__(self, blocks):
        self.blocks = list(blocks)
        self.sizes = [b.size for b in self.blocks]
        edges = np.cumsum([0] + self.sizes)
        self.slices = [slice(lo, hi) for lo, hi in zip(edges[:-1], edges[1:])]
        self.a = {k: np.concatenate([b.a[k] for b in self.blocks]) for k in _Lanes.FIELDS}
        self.forms_apart = np.concatenate([np.full(n, bool(b.kernel.forms_apart)) for b, n in
                                           zip(self.blocks, self.sizes)])

    def take(self, index):
        """The lanes ``index`` (increasing; a new object; a block that keeps all its lanes is kept as it is, so
        its cohesion model's per-case memo still finds its arrays by identity)."""
        picks = [(b, index[(index >= cut.start) & (index < cut.stop)] - cut.start)
                 for b, cut in zip(self.blocks, self.slices)]
        return _Groups([b if i.size == b.size else b.take(i) for b, i in picks if i.size])

    def force(self, phase, delta, u):
        """:meth:`_Lanes.force` of every lane."""
        if len(self.blocks) == 1:
            return self.blocks[0].force(phase, delta, u)
        out = np.empty(delta.shape)
        for b, cut in zip(self.blocks, self.slices):
            out[cut] = b.force(phase[cut], delta[cut], u[cut])
        return out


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
        if not lo < mid < hi:  # lo and hi adjacent doubles: further halvings change neither
            break
        if state(mid):
            lo = mid
        else:
            hi = mid
    return hi


def _bridge_acting(imp, gap):
    with np.errstate(invalid="ignore", divide="ignore"):
        c = imp.kernel.close(imp.params, _contact(imp, -gap, 0.0), np.ones(1))
    return bool(c.acting[0])


# the events of a phase, in the order that breaks ties (alphabetical, as the names sort): (name, component of y,
# direction, phases where it acts); the rupture's g is y0 + rupture gap, the others a component of y
EVENTS = (("exit", 0, -1, (CONTACT,)), ("peak", 1, -1, (CONTACT,)), ("rupture", 0, -1, (BRIDGE,)),
          ("touch", 0, +1, (BRIDGE, FREE)), ("turn_back", 1, +1, (CONTACT, BRIDGE)))
EVENT_ITERATIONS = 200  # the most Newton steps of one event location (it ends at EVENT_TOLERANCE in ~6)


def _event_values(y, rupture):
    """``g`` of every event at the states ``y`` (lanes, 2): shape (events, lanes)."""
    out = np.empty((len(EVENTS), y.shape[0]))
    for e, (name, c, _, _) in enumerate(EVENTS):
        out[e] = y[:, c] + rupture if name == "rupture" else y[:, c]
    return out


ACTS = np.array([[p in phases for p in (CONTACT, BRIDGE, FREE)] for *_, phases in EVENTS])  # (event, phase)
DIRECTIONS = np.array([d for _, _, d, _ in EVENTS])[:, None]
RISING = DIRECTIONS > 0  # the events whose g crosses 0 upwards
EVENT_COMPONENTS = np.array([c for _, c, _, _ in EVENTS])
RUPTURE = [name for name, *_ in EVENTS].index("rupture")


def _locate(g0, q, direction):
    """The ``theta`` in (0, 1] where the quartic ``g(theta) = g0 + q1 theta + ... + q4 theta^4`` (the event's ``g``
    on the dense output; ``q``: (4, m)) crosses 0 in ``direction`` (+-1, or one per lane): the end past the
    crossing of a bracket of width <= EVENT_TOLERANCE, by Newton's method kept inside the bracket (bisection
    where it would leave it; a step of half the tolerance across the root once it has converged on one side)."""
    poly = lambda th: g0 + th * (q[0] + th * (q[1] + th * (q[2] + th * q[3])))
    d1, d2, d3 = 2.0 * q[1], 3.0 * q[2], 4.0 * q[3]  # th * (4 q3) is (th * 4) q3: a factor 4 is exact
    slope = lambda th: q[0] + th * (d1 + th * (d2 + th * d3))
    s = np.asarray(direction, dtype=float)  # s * g < 0 before the crossing
    lo, hi = np.zeros_like(g0), np.ones_like(g0)
    f_lo, f_hi = s * g0, s * poly(hi)
    with np.errstate(invalid="ignore", divide="ignore"):
        x = np.clip(lo - f_lo * (hi - lo) / (f_hi - f_lo), 0.0, 1.0)  # regula falsi to start
    x = np.where(np.isfinite(x), x, 0.5)
    done = np.zeros(np.shape(g0), dtype=bool)  # a lane's bracket is frozen once it has converged: its own
    for _ in range(EVENT_ITERATIONS):          # iterations, whatever the other lanes of the call need
        g = poly(x)
        before = s * g < 0.0
        lo, hi = np.where(before & ~done, x, lo), np.where(before | done, hi, x)
        with np.errstate(invalid="ignore", divide="ignore"):
            x_new = x - g / slope(x)
        # done: the bracket is narrow, or Newton puts the root within half the tolerance of its far end
        done = done | (hi - lo <= EVENT_TOLERANCE) | (np.abs(x_new - hi) <= 0.5 * EVENT_TOLERANCE)
        if np.all(done):
            break
        x_new = np.where(np.isfinite(x_new) & (x_new > lo) & (x_new < hi), x_new, 0.5 * (lo + hi))
        stalled = np.abs(x_new - x) <= 0.25 * EVENT_TOLERANCE
        x = np.where(stalled, np.where(before, np.minimum(x + 0.5 * EVENT_TOLERANCE, hi),
                                       np.maximum(x - 0.5 * EVENT_TOLERANCE, lo)), x_new)
    return hi


def impacts(imps, speeds_m_per_s, *, rtol=1e-10, atol_scale=1e-12, t_max_s=None, prune=None, background=(),
            resume=None):
    """The :class:`Outcome` of each impact ``imps[k]`` at ``speeds_m_per_s[k]`` (``rtol`` a number or one per
    impact), all integrated together: one DP5(4) step of every lane at a time, each lane with its own step size,
    phase and events (the impacts of one :func:`_group_key` share the force evaluations; the groups' lanes step
    together).  Every operation is elementwise, so each outcome is bit for bit that of the impact integrated alone.
    The impact starts at first touch (``delta = 0``); a washino bridge, which forms on approach, starts just
    inside its rupture gap.

    ``prune(k, outcome)``, if given, is called as each impact ``k`` ends and returns the impacts whose outcomes are
    no longer needed (indices into ``imps``): those still running stop, and their outcome is None.
    ``background``: impacts (indices) that run only while an impact of their :func:`_group_key` that is not in
    the background runs (so they cost no force call of their own) and stop, unfinished, when none does; the
    outcome of one stopped is its :class:`Paused` state (at its start if it never ran).  ``resume``: None, or one
    entry per impact, None or the :class:`Paused` state of the same impact at the same speed and rtol, which it
    continues from."""
    if not len(imps):  # e.g. a search round with no bracket open (no contact traps)
        return []
    speeds = np.broadcast_to(np.asarray(speeds_m_per_s, dtype=float), (len(imps),))
    rtols = np.broadcast_to(np.asarray(rtol, dtype=float), (len(imps),))
    groups = {}
    for k, imp in enumerate(imps):
        groups.setdefault(_group_key(imp), []).append(k)
    order = [k for members in groups.values() for k in members]
    inner = np.empty(len(imps), dtype=np.int64)
    inner[order] = np.arange(len(imps))
    inner_prune = None if prune is None else lambda j, o: inner[np.asarray(list(prune(order[j], o)), dtype=np.int64)]
    in_background = np.zeros(len(imps), dtype=bool)
    in_background[list(background)] = True
    starts = None if resume is None else [resume[k] for k in order]
    out = [None] * len(imps)
    with numpy_ufuncs(), _quiet():
        lanes = _Groups([_Lanes([imps[k] for k in members]) for members in groups.values()])
        for k, o in zip(order, _impacts_of(lanes, speeds[order], rtols[order], atol_scale, t_max_s, inner_prune,
                                           in_background[order], starts)):
            out[k] = o
    return out


def impact(imp, speed_m_per_s, *, rtol=1e-10, atol_scale=1e-12, t_max_s=None):
    """The :class:`Outcome` of an impact at ``speed_m_per_s``, starting at first touch (``delta = 0``)."""
    return impacts([imp], [speed_m_per_s], rtol=rtol, atol_scale=atol_scale, t_max_s=t_max_s)[0]


def _impacts_of(lanes, speed, rtol, atol_scale, t_max_s, prune=None, background=None, starts=None):
    """:func:`impacts` of the lanes ``lanes`` (:class:`_Groups`); the state of the running lanes is kept compacted
    (``s["idx"]``, increasing: the lanes' indices); ``prune(i, outcome)``: the lanes to stop when lane ``i`` ends;
    ``background`` (one bool per lane): the lanes that pause once no other lane of their block runs; ``starts`` (one
    :class:`Paused` or None per lane): the states the lanes continue from."""
    n = speed.size
    a = lanes.a
    ri = a["ri"]
    f_char = lanes.force(np.full(n, CONTACT), 1e-3 * ri, np.zeros(n))
    t_char = np.sqrt(a["mass"] * ri / np.maximum(np.abs(f_char), 1e-300)) * 1e-3
    y = np.stack([np.zeros(n), speed], axis=1)
    phase = np.full(n, CONTACT)
    rupture = a["rupture"]
    if lanes.forms_apart.any():  # washino: the bridge forms on approach
        apart = lanes.forms_apart & (rupture > 0.0)
        y[apart, 0] = -rupture[apart] * (1.0 - 1e-12)
        phase[apart] = BRIDGE
    s = dict(idx=np.arange(n), speed=speed, m=a["mass"], grav=a["gravity"], rupture=rupture,
             atol=np.stack([atol_scale * ri, atol_scale * np.maximum(speed, 1e-12)], axis=1), rtol=rtol[:, None],
             t_char=t_char, t_max=1e6 * t_char if t_max_s is None else np.full(n, float(t_max_s)), t=np.zeros(n),
             y=y, h=t_char.copy(), phase=phase, steps=np.zeros(n, dtype=np.int64),
             phase_steps=np.zeros(n, dtype=np.int64), peak=np.zeros(n))
    sub = lanes
    results = [None] * n

    def rhs(ln, ph, mass, mg):
        def fun(_t, yy):
            out = np.empty_like(yy)
            out[:, 0] = yy[:, 1]
            out[:, 1] = (mg - ln.force(ph, yy[:, 0], yy[:, 1])) / mass
            return out
        return fun

    s["f"] = rhs(sub, s["phase"], s["m"], s["m"] * s["grav"])(s["t"], s["y"])
    s["g_old"] = _event_values(s["y"], s["rupture"])
    for j, start in enumerate(starts or ()):
        if start is not None:  # the whole state of the step loop where the lane paused
            for key in PAUSED_FIELDS:
                if key == "g_old":
                    s[key][:, j] = start.g_old
                else:
                    s[key][j] = getattr(start, key)
    s["bg"] = np.zeros(n, dtype=bool) if background is None else np.asarray(background, dtype=bool)
    while s["idx"].size:
        if s["bg"].any():  # a background lane rides only with a running lane of its group (no force call of its own)
            idle = np.zeros(s["idx"].size, dtype=bool)
            for cut in sub.slices:
                idle[cut] = s["bg"][cut].all()
            if idle.any():
                for j in np.flatnonzero(idle):
                    results[s["idx"][j]] = _paused(s, j)
                keep = np.flatnonzero(~idle)
                s = {key: (v[:, keep] if key == "g_old" else v[keep]) for key, v in s.items()}
                if not keep.size:
                    break
                sub = sub.take(keep)
        t, y, f, ph = s["t"], s["y"], s["f"], s["phase"]
        hl = np.minimum(s["h"], s["t_max"] - t)
        y_new, f_new, err, k = dopri_step(rhs(sub, ph, s["m"], s["m"] * s["grav"]), t, y, f, hl[:, None])
        scale = s["atol"] + s["rtol"] * np.maximum(np.abs(y), np.abs(y_new))
        e = err / scale  # the RMS of the two components: np.mean's (e0^2 + e1^2) / 2, written out
        err_norm = np.sqrt((e[:, 0] * e[:, 0] + e[:, 1] * e[:, 1]) / 2.0)
        ok = err_norm <= 1.0  # NaN too
        s["steps"] += 1
        s["phase_steps"] += 1
        if s["phase_steps"].max() > MAX_STEPS:
            raise RuntimeError(f"no event after {MAX_STEPS} steps")
        g_new = _event_values(y_new, s["rupture"])
        go = s["g_old"]
        cross = ok & ACTS[:, ph] & np.where(RISING, (go < 0.0) & (g_new >= 0.0), (go > 0.0) & (g_new <= 0.0))
        s["g_old"] = np.where(ok, g_new, go)
        hit = cross.any(axis=0)
        moved = ok & ~hit
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            # one power for both branches: a rejected step's err_norm is > 1 (or not finite: MIN_FACTOR), so the
            # floor 1e-10 does not touch it
            grow = SAFETY * np.maximum(err_norm, 1e-10) ** -0.2
            factor = np.where(ok, np.minimum(MAX_FACTOR, grow),
                              np.where(np.isfinite(err_norm), np.maximum(MIN_FACTOR, grow), MIN_FACTOR))
        s["h"] = np.where(hit, hl, hl * factor)
        s["t"] = np.where(moved, t + hl, t)
        s["y"] = np.where(moved[:, None], y_new, y)
        s["f"] = np.where(moved[:, None], f_new, f)
        done = np.zeros(s["idx"].size, dtype=bool)
        # the end of the time allowed, or a step size collapsed (a force that is not finite): no outcome (NaN)
        for j in np.flatnonzero((moved & (s["t"] >= s["t_max"])) | ~(s["h"] >= H_COLLAPSE * s["t_char"])):
            results[s["idx"][j]] = Outcome(np.nan, False, s["peak"][j], s["t"][j], int(s["steps"][j]), np.nan)
            done[j] = True
        restart = np.zeros_like(done)
        if hit.any():
            _events_hit(s, cross, hit, hl, k, y, results, done, restart)
        if prune is not None and done.any():
            _prune(s["idx"], np.flatnonzero(done), results, done, restart, prune)
        if restart.any():  # a new phase (or the same after a peak) starts as a new integration: h0, f and g afresh
            r = np.flatnonzero(restart)
            s["h"][r] = s["t_char"][r]
            s["phase_steps"][r] = 0
            # the force of every lane, kept where it restarts (elementwise: the doubles of those lanes alone;
            # the lanes' arrays stay those of the cohesion model's per-case memo)
            s["f"][r] = rhs(sub, s["phase"], s["m"], s["m"] * s["grav"])(s["t"], s["y"])[r]
            s["g_old"][:, r] = _event_values(s["y"][r], s["rupture"][r])
        if done.any():
            keep = np.flatnonzero(~done)
            s = {key: (v[:, keep] if key == "g_old" else v[keep]) for key, v in s.items()}
            if keep.size:
                sub = sub.take(keep)
    return results


def _paused(s, j):
    """The :class:`Paused` state of the running lane at position ``j`` of the step loop's state ``s``."""
    return Paused(*(s[key][:, j].copy() if key == "g_old" else s[key][j].copy() if key in ("y", "f")
                    else s[key][j].item() for key in PAUSED_FIELDS))


def _prune(idx, ended, results, done, restart, prune):
    """Stop the running lanes that ``prune`` says are no longer needed now that the lanes at positions ``ended``
    (of the running lanes ``idx``) have ended (:func:`impacts`); their outcome stays None."""
    for j in ended:
        drop = prune(int(idx[j]), results[idx[j]])
        pos = np.searchsorted(idx, drop)
        pos = pos[(pos < idx.size) & (idx[np.minimum(pos, idx.size - 1)] == drop)]
        done[pos] = True
        restart[pos] = False


def _events_hit(s, cross, hit, hl, k, y, results, done, restart):
    """The lanes of state ``s`` whose accepted step crossed an event: locate the first event of each on the dense
    output and act on it (module docstring: the phase changes, the end of the impact)."""
    jh = np.flatnonzero(hit)
    theta = np.full((len(EVENTS), jh.size), np.inf)
    events, rows = np.nonzero(cross[:, jh])  # every event crossed, of every lane, located in one call
    js, comps = jh[rows], EVENT_COMPONENTS[events]
    # the coefficients of theta^1..theta^4 of the event's component on the dense output (see dense)
    q = hl[js][None, :] * _dense_coefficients(k[:, js, comps])
    g0 = y[js, comps] + np.where(events == RUPTURE, s["rupture"][js], 0.0)
    theta[events, rows] = _locate(g0, q, DIRECTIONS[events, 0])
    first = np.argmin(theta, axis=0)  # ties: the first event in EVENTS' order
    th = theta[first, np.arange(jh.size)]
    y_hit = dense(y[jh], hl[jh, None], k[:, jh], th)
    t_hit = s["t"][jh] + th * hl[jh]
    ended = np.zeros(jh.size, dtype=bool)
    rupture, grav = s["rupture"][jh], s["grav"][jh]
    for e_idx, (name, *_) in enumerate(EVENTS):
        at = first == e_idx
        if not at.any():
            continue
        j = jh[at]
        if name == "peak":  # the largest overlap; the integration starts afresh from it
            s["peak"][j] = np.where(y_hit[at, 0] > s["peak"][j], y_hit[at, 0], s["peak"][j])
            s["y"][j], s["t"][j], restart[j] = y_hit[at], t_hit[at], True
            continue
        # the end of the impact: trapped (turn back), or left (an exit with no bridge, a rupture without gravity)
        if name == "turn_back":
            ends = np.ones(j.size, dtype=bool)
        elif name == "exit":
            ends = rupture[at] == 0.0
        elif name == "rupture":
            ends = grav[at] == 0.0
        else:  # a touch
            ends = np.zeros(j.size, dtype=bool)
        ended[np.flatnonzero(at)[ends]] = True
        go = j[~ends]  # exit into the bridge, rupture into free flight under gravity, touch into contact
        if go.size:
            s["phase"][go] = {"exit": BRIDGE, "rupture": FREE, "touch": CONTACT}[name]
            s["t"][go], restart[go] = t_hit[at][~ends], True
            yh = y_hit[at][~ends]
            if name != "rupture":
                yh = np.stack([np.zeros(go.size), yh[:, 1]], axis=1)
            s["y"][go] = yh
    pos = np.flatnonzero(ended)
    if not pos.size:
        return
    j = jh[pos]  # the ended lanes' outcomes, their numbers converted in whole arrays (the same doubles)
    columns = (s["idx"][j], first[pos], -y_hit[pos, 1] / s["speed"][j], s["peak"][j], t_hit[pos], s["steps"][j],
               s["rupture"][j], y_hit[pos, 0])
    for lane, event, e, peak, t_end, steps, gap, overlap in zip(*(c.tolist() for c in columns)):
        name = EVENTS[event][0]
        trapped = name == "turn_back"
        results[lane] = Outcome(0.0 if trapped else e, trapped, peak, t_end, steps,
                                np.nan if trapped else 0.0 if name == "exit" else gap, overlap if trapped else np.nan)
    done[j] = True


STICK_TRIALS = 144  # trial speeds per problem and round of the sticking-speed search: a factor-8 bracket to 1e-4 in 2


def bracket_round(imps, lo, hi, *, rtol, trials=STICK_TRIALS, extra=()):
    """One round of the sticking-speed search: ``trials`` geometric trial speeds inside each bracket
    ``[lo[k], hi[k]]`` of ``imps[k]`` (``lo`` trapped, ``hi`` leaving), all problems' trials integrated together
    (:func:`impacts`); returns the new brackets (the two trials around the first that leaves; the log width falls
    by ``trials + 1``) and the outcomes of the ``extra`` impacts ``(imp, speed, rtol)`` run in the same call, or
    ``(imp, speed, rtol, resume, background)``: continued from a :class:`Paused` state (None: from the start), and
    with ``background`` paused where no trial of its normal law and cohesion model runs (:func:`impacts`)."""
    grid = np.array([np.geomspace(a, b, trials + 2)[1:-1] for a, b in zip(lo, hi)]).reshape(len(imps), trials)
    speeds = np.concatenate([grid.ravel(), [x[1] for x in extra]])
    rtols = np.concatenate([np.full(grid.size, float(rtol)), [x[2] for x in extra]])
    more = [(x[3], x[4]) if len(x) > 3 else (None, False) for x in extra]  # (resume, background) of each extra
    outs = impacts([imp for imp in imps for _ in range(trials)] + [x[0] for x in extra], speeds, rtol=rtols,
                   background=[grid.size + j for j, (_, bg) in enumerate(more) if bg],
                   resume=[None] * grid.size + [r for r, _ in more])
    leaves = ~np.array([o.trapped for o in outs[:grid.size]], dtype=bool).reshape(grid.shape)
    new_lo, new_hi = np.array(lo, dtype=float), np.array(hi, dtype=float)
    for k in range(len(imps)):
        first = int(np.argmax(leaves[k])) if leaves[k].any() else trials
        new_lo[k] = grid[k, first - 1] if first > 0 else new_lo[k]
        new_hi[k] = grid[k, first] if first < trials else new_hi[k]
    return new_lo, new_hi, outs[grid.size:]


def sticking_speeds(imps, v_low, v_high, *, rtol=1e-10, speed_rtol=1e-9, trials=STICK_TRIALS, out_low=None,
                    out_high=None):
    """The impact speed below which each body of ``imps`` is trapped: the middle of a bracket ``[lo, hi]`` (``lo``
    trapped, ``hi`` leaving, ``hi - lo <= speed_rtol hi``), from ``[v_low[k], v_high[k]]`` (``v_low`` must be
    trapped, ``v_high`` must leave; ValueError otherwise), by :func:`bracket_round` until every bracket is that
    narrow.  ``out_low``, ``out_high``: the outcomes at the ends if already computed (at the same ``rtol``).
    Returns ``(v_stick, impacts_run)``."""
    lo, hi = (np.array(np.broadcast_to(np.asarray(v, dtype=float), (len(imps),))) for v in (v_low, v_high))
    run = 0
    if out_low is None or out_high is None:
        outs = impacts(list(imps) * 2, np.concatenate([lo, hi]), rtol=rtol)
        out_low, out_high, run = outs[:len(imps)], outs[len(imps):], len(outs)
    for k, (ol, oh) in enumerate(zip(out_low, out_high)):
        if not ol.trapped or oh.trapped:
            raise ValueError(f"sticking speed not bracketed: {lo[k]} m/s trapped={ol.trapped}, "
                             f"{hi[k]} m/s trapped={oh.trapped}")
    while True:
        open_ = np.flatnonzero((hi - lo) > speed_rtol * hi)
        if not open_.size:
            return 0.5 * (lo + hi), run
        lo[open_], hi[open_], _ = bracket_round([imps[k] for k in open_], lo[open_], hi[open_], rtol=rtol,
                                                trials=trials)
        run += open_.size * trials


def sticking_speed(imp, v_low, v_high, *, rtol=1e-10, speed_rtol=1e-9, trials=STICK_TRIALS):
    """:func:`sticking_speeds` of one problem: ``(v_stick, impacts_run)``."""
    v, run = sticking_speeds([imp], [v_low], [v_high], rtol=rtol, speed_rtol=speed_rtol, trials=trials)
    return float(v[0]), run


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
    it is attractive up to ``R_i`` (the body sinks: a linear spring softened past zero).  The last sign change
    of a geometric scan of RESTING_SCAN_POINTS overlaps from ``1e-12 R_i``, then bisection to ``1e-15``."""
    return resting_overlaps_m([imp])[0]


def resting_overlaps_m(imps):
    """:func:`resting_overlap_m` of every problem of ``imps``: the scan problem by problem (one force call each,
    the problem broadcast against its overlaps), then the bisections of the problems of one
    :func:`_group_key` step by step together (each problem's lane frozen once its own bracket is narrow; the
    force is elementwise, so each value is the one of its problem alone)."""
    points = RESTING_SCAN_POINTS
    out = [np.nan] * len(imps)
    groups = {}
    for k, imp in enumerate(imps):
        groups.setdefault(_group_key(imp), []).append(k)
    with _quiet():
        for members in groups.values():
            brackets = []
            for k in members:
                imp = imps[k]
                alone = _Lanes([imp])
                deltas = np.geomspace(1e-12 * imp.radius_i, imp.radius_i, points)
                values = alone.force(np.full(points, CONTACT), deltas, np.zeros(points)) - imp.mass * imp.gravity
                if values[-1] <= 0.0:
                    continue  # NaN: attractive up to R_i
                below = np.flatnonzero(values <= 0.0)
                if below.size == 0:
                    out[k] = 0.0
                    continue
                brackets.append((k, deltas[below[-1]], deltas[below[-1] + 1]))
            if not brackets:
                continue
            # one problem: its scan's lanes (the cohesion model's per-case memo finds their arrays)
            lanes = alone if len(members) == 1 else _Lanes([imps[k] for k, _, _ in brackets])
            weight = lanes.a["mass"] * lanes.a["gravity"]
            lo, hi = np.array([b[1] for b in brackets]), np.array([b[2] for b in brackets])
            m = lo.size
            active = np.ones(m, dtype=bool)
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                repulsive = ~(lanes.force(np.full(m, CONTACT), mid, np.zeros(m)) - weight <= 0.0)
                lo = np.where(active & ~repulsive, mid, lo)
                hi = np.where(active & repulsive, mid, hi)
                active &= ~(hi - lo <= 1e-15 * hi)
                if not active.any():
                    break
            for (k, _, _), a, b in zip(brackets, lo, hi):
                out[k] = float(0.5 * (a + b))
    return out
