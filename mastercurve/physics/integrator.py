"""In-house NumPy integrators of the single-sphere drop, vectorised over cases.

``liggghts_verlet`` replays, operation for operation, what LIGGGHTS 3.8 does
for our scene, read from its source:

* ``fix nve/sphere`` (``fix_nve_sphere.cpp``): velocity Verlet,
  ``v += dt/(2m) f; z += dt v`` then forces, then ``v += dt/(2m) f``.
  The forces of a step therefore see the *half-step* velocity.
* ``fix wall/gran ... primitive zplane 0`` (``primitive_wall_definitions.h``,
  ``fix_wall_gran.cpp``, ``fix_wall_gran_base.h``): gap ``|z| - r``; contact
  while ``gap <= 0``; overlap ``-gap``; normal ``z / (r - overlap)``, which
  is ``-1`` once the centre is below the plane: LIGGGHTS then pushes the
  sphere on through the wall (the ``invalid`` cases, overlap > radius).
* ``model hooke/stiffness absolute_damping on``
  (``normal_model_hooke_stiffness.h``): ``Fn = -gamman vn + kn overlap``,
  clipped at 0 with ``limitForce on``.
* ``fix gravity`` adds ``m * (-g)`` after the wall (fix order of the deck).
* ``run`` starts with a force evaluation at the initial state (``setup``).

Because the same doubles go through the same IEEE operations, the replica
in ``replay`` mode reproduces LIGGGHTS' final frame bit for bit; any gap is a
finding, not a tolerance.  Up to ``LANES_MAX_CASES`` cases with a cohesion model
run one at a time on Python floats (``_float_case``: the same operations, where
a NumPy call per operation costs more than the arithmetic of so few cases;
``tests/unit/test_integrator.py`` compares both paths).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .cohesion import float_maximum, scalar_cohesion
from .hertz import hertz_stiffness_wall_force, hertz_wall_force
from .linear import STANDARD_GRAVITY_M_PER_S2
from .normal_force import spring_dashpot_force

_CHUNK_STEPS = 64  # steps between checks for finished cases (then the arrays are compacted)
_FLIGHT_BUDGET = 500_000  # doubles per array of a free-flight jump (_fly_replay)


class FinalState(NamedTuple):
    """State after the last step, one element per case (SI units).

    ``z_m`` is the height of the centre, ``vz_m_per_s`` the vertical velocity
    and ``overlap_max_m`` the largest overlap seen at any step; ``left_wall``
    (with ``track_separation``, else None) whether the sphere was off the wall
    at some step after it had touched it: its first contact ended, whether or
    not it landed again before the last step.
    """

    z_m: np.ndarray
    vz_m_per_s: np.ndarray
    overlap_max_m: np.ndarray
    left_wall: np.ndarray | None = None


def hooke_stiffness_wall_force(overlap, vn, kappa, eta, radius, mass):
    """``Fn`` of ``normal_model_hooke_stiffness.h`` with ``absolute_damping on`` (before ``limitForce``):
    the constant spring ``kappa`` and dashpot ``eta`` (:func:`~mastercurve.physics.normal_force.spring_dashpot_force`)."""
    return spring_dashpot_force(kappa, eta, overlap, vn)


# the normal forces whose operations (arithmetic, np.sqrt) give the same double on a float as on each element
FLOAT_NORMAL_FORCES = (hooke_stiffness_wall_force, hertz_wall_force, hertz_stiffness_wall_force)


def _wall_force_z(z, vz, radius, p1, p2, limit_force, mass=None, normal_force=hooke_stiffness_wall_force,
                  cohesion=None):
    """Normal wall force on the sphere as LIGGGHTS evaluates it (0 out of contact), and the overlap.

    ``p1`` and ``p2`` are the two per-case parameters of ``normal_force``, the
    law's ``force_columns`` (``kappa, eta`` for the linear laws, ``Y*, beta``
    for ``hertz``, ``kn, gamman`` for ``hertz/stiffness``).
    The gap ``|z| - r`` is bit for bit LIGGGHTS' two branches (``z - 0 - r``
    above the plane, ``0 - z - r`` below) and the overlap ``r - |z|`` its negation.
    """
    overlap = radius - np.abs(z)
    contact = overlap >= 0.0
    en_z = z * (1.0 / (radius - overlap))
    vn = vz * en_z
    with np.errstate(invalid="ignore"):  # Hertz: sqrt of negative overlaps out of contact, masked below
        fn = normal_force(overlap, vn, p1, p2, radius, mass)
    if limit_force:
        np.maximum(fn, 0.0, out=fn)
    fn *= en_z
    if cohesion is not None:  # the cohesion model's force after the normal model's (contact_models.h:231-233)
        coh, acting = cohesion.force_z(radius, z, vz, en_z, vn, overlap)
        return np.where(contact, fn + coh, np.where(acting, 0.0 + coh, 0.0)), np.where(contact, overlap, 0.0)
    return np.where(contact, fn, 0.0), np.where(contact, overlap, 0.0)


def _flight_jump(m, r, z, vz, dt, steps, g, reach=0.0):
    """Advance cases that start above the wall to the last step before they touch it.

    Under a constant force velocity Verlet is exact: after ``k`` steps
    ``vz_k = vz_0 - g k dt`` and ``z_k = z_0 + vz_0 k dt - g (k dt)^2 / 2``.
    The first step with ``z_k - r <= 0`` is found from that parabola; the
    cases are moved to the step before it.  Returns the steps skipped.
    """
    gap0 = z - r - reach  # reach: the gap at which a cohesion model starts to act (0: at contact)
    flying = gap0 > 0.0
    # z_k - r = gap0 + vz k dt - g dt^2 k^2 / 2 = 0, positive root in k
    a = 0.5 * g * dt * dt
    b = -vz * dt
    with np.errstate(invalid="ignore", divide="ignore"):
        k_touch = np.ceil((-b + np.sqrt(b * b + 4.0 * a * gap0)) / (2.0 * a))
    k_skip = np.where(flying & np.isfinite(k_touch), np.clip(k_touch - 2, 0, steps), 0).astype(np.int64)
    t = k_skip * dt
    z += vz * t - 0.5 * g * t * t
    vz -= g * t
    return k_skip


def _fly_replay(z, vz, f, dt, dtf_m, r, left, cohesion=None, budget=_FLIGHT_BUDGET):
    """Advance the cases that are off the wall to the step before they touch it (or to their last step), in
    place on ``z``, ``vz``, ``left`` (and the bridge history of ``cohesion``), with the doubles of the step loop
    (:func:`_step`); returns the steps each case advanced.  ``f`` is the force of the last step (or of setup),
    taken at the present positions.

    Off the wall ``f`` is ``0 + F_g`` at every step (:func:`_step`), unless a cohesion model acts across the gap
    (``WallCohesion1D.force_z``: only with ``close_on_wall``, inside its close window ``gap < (cdf - 1) R``; those
    steps are left to the loop).  With a constant ``f`` the half kick ``dtf/m f`` is the same double at each
    step, so ``vz`` after each half kick is ``vz0 + c + c + ...`` and ``z`` after each drift ``z0 + dt vz_1/2 +
    dt vz_3/2 + ...``: ``np.add.accumulate`` adds in that order, one addition at a time, as the loop.  Off the
    wall the overlap is negative, so ``overlap_max`` keeps its value.  The bridge history: kept inside the close
    window, zeroed on a step outside it (``force_z``); so it is zeroed where a jumped step is outside.  The jump
    ends before the first step whose drift brings a contact (``r - |z| >= 0``, or not a number), or with
    ``close_on_wall`` the close window (the same tests on the same doubles).
    """
    advanced = np.zeros(left.size, dtype=np.int64)
    close_acts = cohesion is not None and cohesion.close_on_wall and cohesion.kernel.close is not None

    def apart(overlap, radius, cdf):  # (free to jump, outside the close window) at overlaps of any leading shape
        free = overlap < 0.0  # off the wall (a NaN is left to the loop)
        if cdf is None:
            return free, free
        outside = ~(-overlap < (cdf - 1.0) * radius)  # force_z: close = ~touching & (gap < (cdf - 1) R)
        return (free & outside if close_acts else free), outside  # in the window the close path may act

    cdf = None if cohesion is None else cohesion.cdf
    free, _ = apart(r - np.abs(z), r, cdf)
    flying = np.flatnonzero(free & (left > 0))
    if not flying.size:
        return advanced
    r_f, cdf_f = r[flying], None if cdf is None else cdf[flying]
    ahead = int(min(left[flying].max(), max(16, budget // flying.size)))
    v = np.empty((2 * ahead + 1, flying.size))
    v[0] = vz[flying]
    v[1:] = dtf_m[flying] * f[flying]  # the half kick (initial and final), formed from the same f each step
    np.add.accumulate(v, axis=0, out=v)  # vz after every half kick: [vz0, vz_1/2, vz_1, vz_3/2, ...]
    x = np.empty((ahead + 1, flying.size))
    x[0] = z[flying]
    np.multiply(dt[flying], v[1::2], out=x[1:])  # dt * vz of each drift
    np.add.accumulate(x, axis=0, out=x)
    free_ahead, outside_ahead = apart(r_f - np.abs(x[1:]), r_f, cdf_f)  # (ahead, flying): steps 1, 2, ... ahead
    stop = ~free_ahead
    first = np.where(stop.any(axis=0), stop.argmax(axis=0), ahead)  # steps before the first that needs the loop
    jump = np.minimum(first, left[flying])
    cols = np.arange(flying.size)
    z[flying] = x[jump, cols]
    vz[flying] = v[2 * jump, cols]
    left[flying] -= jump
    advanced[flying] = jump
    if cohesion is not None:  # a jumped step outside the close window zeroes the history
        zeroed = (outside_ahead & (np.arange(ahead)[:, None] < jump)).any(axis=0)
        cohesion.bridge[flying] = np.where(zeroed, 0.0, cohesion.bridge[flying])
    return advanced


class _StepBuffers:
    """Scratch arrays of :func:`_step` for ``n`` cases, so that a step allocates only in the law's force.

    ``kick`` is ``dtf/m * f`` of the last force: the half kick that ends a step
    and the one that starts the next use the same force, so the product is
    formed once for both (the same double either way).
    """

    def __init__(self, dtf_m, f, gravity_force):
        n = f.size
        self.tmp, self.overlap, self.en_z = np.empty(n), np.empty(n), np.empty(n)
        self.off_wall = np.empty(n, dtype=bool)
        self.kick = dtf_m * f
        self.gravity_off_wall = gravity_force + 0.0  # what 0 + F_g gives: F_g, but +0 for F_g = -0 (g = 0)


def _step(z, vz, f, overlap_max, m, r, p1, p2, dt, dtf_m, gravity_force, limit_force, normal_force, work,
          cohesion=None):
    """One step of ``fix nve/sphere`` with the wall force and gravity, in place on ``z, vz, f, overlap_max``.

    The same IEEE operations on the same doubles as :func:`_wall_force_z` and the
    updates around it (each written into a scratch array of ``work`` instead of a
    new one), so the replica stays LIGGGHTS' bits.  Off the wall the wall force is
    0 and ``f`` is what ``0 + F_g`` gives (``F_g``; +0 where ``F_g`` is -0, g = 0),
    put in place of ``Fn + F_g``; the overlap there is negative, so ``overlap_max``
    (>= 0) keeps its value without masking.
    """
    tmp, overlap, en_z, off_wall, kick = work.tmp, work.overlap, work.en_z, work.off_wall, work.kick
    vz += kick  # v += dtf/m f (initial_integrate)
    np.multiply(dt, vz, out=tmp)
    z += tmp
    np.abs(z, out=tmp)
    np.subtract(r, tmp, out=overlap)
    np.greater_equal(overlap, 0.0, out=off_wall)  # in contact (LIGGGHTS: gap <= 0), then
    np.logical_not(off_wall, out=off_wall)  # off the wall: the others, NaN included, as before
    np.subtract(r, overlap, out=tmp)
    np.divide(1.0, tmp, out=tmp)
    np.multiply(z, tmp, out=en_z)
    np.multiply(vz, en_z, out=tmp)  # vn
    fn = normal_force(overlap, tmp, p1, p2, r, m)
    if limit_force:
        np.maximum(fn, 0.0, out=fn)
    fn *= en_z
    if cohesion is None:
        np.add(fn, gravity_force, out=f)
        np.putmask(f, off_wall, work.gravity_off_wall)  # off the wall: no wall force, gravity alone
    else:  # delta_F = 0 + Fn en_z + F_coh (contact_models.h:231-233), or 0 + F_coh across a gap (surfacesClose)
        coh, acting = cohesion.force_z(r, z, vz, en_z, tmp, overlap)
        np.add(np.where(off_wall, 0.0 + coh, fn + coh), gravity_force, out=f)
        np.putmask(f, off_wall & ~acting, work.gravity_off_wall)
    np.multiply(dtf_m, f, out=kick)
    vz += kick  # v += dtf/m f (final_integrate)
    np.maximum(overlap_max, overlap, out=overlap_max)


def liggghts_verlet(mass_kg, radius_m, p1, p2, z0_m, vz0_m_per_s,
                    dt_s, n_steps, *, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2, limit_force=False,
                    replay=False, normal_force=hooke_stiffness_wall_force, cohesion=None, track_separation=False):
    """Run LIGGGHTS' velocity-Verlet scheme for every case at once.

    Parameters
    ----------
    mass_kg, radius_m, p1, p2, z0_m, vz0_m_per_s, dt_s : array_like, shape (n,)
        Per-case sphere, the two force parameters of ``normal_force`` (a
        law's ``force_columns``; kappa in N/m and eta in N s/m for the
        default), initial height of the centre, initial vertical velocity
        (negative downwards) and time step.
    n_steps : array_like of int, shape (n,)
        Steps of each case, as in its LIGGGHTS run.
    gravity_m_per_s2 : float
        Magnitude of gravity along -z.
    limit_force : bool
        Clip attractive normal forces to zero (``limitForce on``).
    track_separation : bool
        Also return ``left_wall`` (:class:`FinalState`): checked after every step, it reads the state only (the
        doubles are the same).
    replay : bool
        True: every one of the ``n_steps`` steps, so the final state is
        LIGGGHTS' final frame to the last bit (flights off the wall are jumped
        with the step loop's doubles, :func:`_fly_replay`).  False (default): step only
        what the physics needs; the free fall before the first touch is
        jumped over exactly, and a case stops once it has left the wall
        moving up (its rebound height is then fixed, see
        :func:`rebound_height_m`), so its returned frame is the first one
        after separation.  The rebound e agrees with the replay to round-off.
    normal_force : callable
        ``Fn(overlap, vn, p1, p2, radius, mass)`` of the contact law, operation
        for operation as LIGGGHTS (a law's ``liggghts_force``); the default is
        ``hooke/stiffness``.
    cohesion : mastercurve.physics.cohesion.WallCohesion1D, optional
        The cohesion model of the contact, added after the normal force (``contact_models.h:228-238``; across
        a gap too for the models that act there).  Its bridge history is updated in place.  Without
        ``replay`` a case stops once it is beyond the model's reach moving up.

    Returns
    -------
    FinalState
        Arrays of shape ``(n,)``.
    """
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        mass_kg, radius_m, p1, p2, z0_m, vz0_m_per_s, dt_s)))
    m, r, p1, p2, z, vz, dt = (a.copy().ravel() for a in arrays)
    steps_left = np.broadcast_to(np.asarray(n_steps, dtype=np.int64), arrays[0].shape).copy().ravel()
    g = float(gravity_m_per_s2)
    shape = arrays[0].shape
    if (replay and cohesion is not None and m.size <= LANES_MAX_CASES and normal_force in FLOAT_NORMAL_FORCES
            and not (cohesion.close_on_wall and cohesion.kernel.close is not None)):
        twins = [scalar_cohesion(cohesion, i, r[i]) for i in range(m.size)]
        if all(t is not None for t in twins):
            return _float_cases(m, r, p1, p2, z, vz, dt, steps_left, g, limit_force, normal_force, cohesion, twins,
                                track_separation, shape)
    return _arrays(m, r, p1, p2, z, vz, dt, steps_left, g, limit_force, replay, normal_force, cohesion,
                   track_separation, shape)


def _arrays(m, r, p1, p2, z, vz, dt, steps_left, g, limit_force, replay, normal_force, cohesion, track_separation,
            shape):
    """:func:`liggghts_verlet` of the cases (flat arrays, ``shape`` the output's) in NumPy, all at once."""
    dtf_m = (0.5 * dt) / m  # dtfm of fix_nve_sphere: dtf / rmass
    gravity_force = m * (-g)
    coh_all = cohesion
    reach = np.zeros_like(r) if cohesion is None else cohesion.reach_m(r)
    if not replay:
        steps_left -= _flight_jump(m, r, z, vz, dt, steps_left, g, reach)

    f_wall, overlap = _wall_force_z(z, vz, r, p1, p2, limit_force, m, normal_force, cohesion)
    f = f_wall + gravity_force
    overlap_max = overlap.copy()
    touched = overlap > 0.0
    out_z, out_vz, out_overlap = z.copy(), vz.copy(), overlap_max.copy()
    separated = np.zeros(z.shape, dtype=bool)  # off the wall after a touch (track_separation)
    out_separated = separated.copy()
    alive = np.flatnonzero(steps_left > 0)
    state = [a[alive] for a in (m, r, p1, p2, z, vz, dt, dtf_m, gravity_force, f, overlap_max, touched,
                                steps_left, reach, separated)]
    coh = None if cohesion is None else cohesion.take(alive)
    with np.errstate(invalid="ignore"):  # Hertz: sqrt of negative overlaps out of contact, masked in _step
        while alive.size:
            m_, r_, p1_, p2_, z_, vz_, dt_, dtf_m_, fg_, f_, ovmax_, touched_, left_, reach_, sep_ = state
            if replay:  # flights are jumped with the loop's doubles (f_: the force at the present positions)
                _fly_replay(z_, vz_, f_, dt_, dtf_m_, r_, left_, coh)
            chunk = int(min(left_.min(), _CHUNK_STEPS))
            work = _StepBuffers(dtf_m_, f_, fg_)
            for _ in range(chunk):
                _step(z_, vz_, f_, ovmax_, m_, r_, p1_, p2_, dt_, dtf_m_, fg_, limit_force, normal_force, work, coh)
                if track_separation:  # off the wall now, touched at an earlier step (overlap_max > 0)
                    sep_ |= work.off_wall & (ovmax_ > 0.0)
            left_ -= chunk
            touched_ |= ovmax_ > 0.0
            done = left_ <= 0
            if not replay:
                done |= touched_ & (np.abs(z_) - r_ > reach_) & (vz_ > 0.0)
            finished = alive[done]
            out_z[finished], out_vz[finished], out_overlap[finished] = z_[done], vz_[done], ovmax_[done]
            out_separated[finished] = sep_[done]
            keep = ~done
            if coh is not None:
                coh_all.bridge[finished] = coh.bridge[done]
                coh = coh.take(keep)
            alive = alive[keep]
            state = [a[keep] for a in (m_, r_, p1_, p2_, z_, vz_, dt_, dtf_m_, fg_, f_, ovmax_, touched_, left_,
                                       reach_, sep_)]
    return FinalState(z_m=out_z.reshape(shape), vz_m_per_s=out_vz.reshape(shape),
                      overlap_max_m=out_overlap.reshape(shape),
                      left_wall=out_separated.reshape(shape) if track_separation else None)


# cases with a cohesion model, one at a time in Python floats (scripts/lanes_threshold.py: 4-6 times faster at 9 cases,
# 0.7-1.4 at the test decks' 38-39, 1.4-1.6 at 40 random ones, 0.4-0.6 at 128)
LANES_MAX_CASES = 24


def _float_cases(m, r, p1, p2, z, vz, dt, steps_left, g, limit_force, normal_force, cohesion, twins,
                 track_separation, shape):
    """:func:`liggghts_verlet` (``replay``, a cohesion model without a close path on the wall) case by case in
    Python floats (:func:`_float_case`: the same doubles); a case whose float operation raises (a division by
    zero, where NumPy gives an inf) runs in the NumPy loop (:func:`_arrays`, elementwise: the doubles of a call
    of its own)."""
    n = m.size
    out = np.empty((5, n))
    left = []
    gravity_force = m * (-g)
    dtf_m = (0.5 * dt) / m  # dtfm of fix_nve_sphere: dtf / rmass
    with np.errstate(all="ignore"):  # hertz takes np.sqrt of floats: NumPy's scalars, no warning
        for i in range(n):
            try:
                out[:, i] = _float_case(m[i].item(), r[i].item(), p1[i].item(), p2[i].item(), z[i].item(),
                                        vz[i].item(), dt[i].item(), int(steps_left[i]), gravity_force[i].item(),
                                        dtf_m[i].item(), limit_force, normal_force, twins[i])
            except (ZeroDivisionError, ValueError, OverflowError):
                left.append(i)
    if left:  # from the bridge history they started with
        k = np.array(left)
        coh = cohesion.take(k)
        st = _arrays(m[k], r[k], p1[k], p2[k], z[k], vz[k], dt[k], steps_left[k], g, limit_force, True, normal_force,
                     coh, True, (k.size,))
        out[:, k] = st.z_m, st.vz_m_per_s, st.overlap_max_m, st.left_wall, coh.bridge
    cohesion.bridge[:] = out[4]  # in place, as the NumPy loop leaves it
    return FinalState(z_m=out[0].reshape(shape), vz_m_per_s=out[1].reshape(shape),
                      overlap_max_m=out[2].reshape(shape),
                      left_wall=out[3].astype(bool).reshape(shape) if track_separation else None)


def _float_case(m, r, p1, p2, z, vz, dt, n_steps, gravity_force, dtf_m, limit_force, normal_force, coh):
    """One case of :func:`_arrays` in ``replay`` (every step) in Python floats: :func:`_wall_force_z` at setup,
    then :func:`_step` (with ``WallCohesion1D.force_z``'s touching path, ``coh`` a
    :class:`~mastercurve.physics.cohesion.ScalarCohesion`), the same operations in the same order; the normal
    force (a :data:`FLOAT_NORMAL_FORCES` function, the same function on floats) only where it is not masked.
    Returns ``(z, vz, overlap_max, left_wall, bridge)`` (``left_wall``: off the wall after a touch, 1.0 or 0.0)."""
    touching, window, bridge = coh.touching, (coh.cdf - 1.0) * r, coh.bridge

    def wall_force(z, vz, bridge):  # (fn en_z + F_coh or None off the wall, overlap, bridge): _step / force_z
        overlap = r - abs(z)
        en_z = z * (1.0 / (r - overlap))
        vn = vz * en_z
        if not overlap >= 0.0:  # off the wall (NaN too): no force; the history kept inside the window only
            return None, overlap, (bridge if -overlap < window else 0.0)
        fn = float(normal_force(overlap, vn, p1, p2, r, m))
        if limit_force:
            fn = float_maximum(fn, 0.0)
        fn = fn * en_z
        fn_coh, ft_per_vtr, after = touching(r - overlap, vn, bridge)
        coh_z = fn_coh * en_z if ft_per_vtr is None else fn_coh * en_z + ft_per_vtr * (vz - vn * en_z)
        return fn + coh_z, overlap, (1.0 if after is None else after)

    f_wall, overlap, bridge = wall_force(z, vz, bridge)  # setup (_wall_force_z): 0 + F_g off the wall
    f = (0.0 if f_wall is None else f_wall) + gravity_force
    overlap_max = overlap if overlap >= 0.0 else 0.0
    gravity_off_wall = gravity_force + 0.0
    kick = dtf_m * f
    separated = False
    for _ in range(n_steps):
        vz += kick  # initial_integrate
        z += dt * vz
        f_wall, overlap, bridge = wall_force(z, vz, bridge)
        f = gravity_off_wall if f_wall is None else f_wall + gravity_force
        kick = dtf_m * f
        vz += kick  # final_integrate
        overlap_max = float_maximum(overlap_max, overlap)
        if f_wall is None and overlap_max > 0.0:
            separated = True
    return z, vz, overlap_max, float(separated), bridge


def rebound_height_m(z_m, vz_m_per_s, radius_m, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2):
    """Apex height of the sphere's bottom after separation: ``h = (z - r) + vz^2 / (2 g)``.

    Exact for any frame taken during the free flight after the contact.
    """
    vz = np.asarray(vz_m_per_s, dtype=float)
    return (np.asarray(z_m, dtype=float) - radius_m) + vz * vz / (2.0 * gravity_m_per_s2)


def restitution_from_frame(z_m, vz_m_per_s, radius_m, h0_m, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2):
    """The paper's ``e = sqrt(h / h0)`` from a frame, and whether the sphere is still on the wall.

    Returns ``(e, in_contact)``; ``e`` is 0 where the sphere is still in
    contact (gap ``|z| - r <= 0``, the LIGGGHTS contact test) and NaN where
    its centre is below the wall plane (it went through).
    """
    z = np.asarray(z_m, dtype=float)
    in_contact = (np.abs(z) - radius_m) <= 0.0
    h = rebound_height_m(z, vz_m_per_s, radius_m, gravity_m_per_s2)
    e = np.sqrt(np.clip(h, 0.0, None) / h0_m)
    return np.where(z < 0.0, np.nan, np.where(in_contact, 0.0, e)), in_contact
