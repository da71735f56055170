"""The 3-D wall replica of :mod:`mastercurve.physics.verlet3d` for a few cases: one case at a time, in Python floats.

For a handful of cases a NumPy step costs its ~200 calls, not its arithmetic
(0.3 ms per step for seven cases).  This module runs the same operations of
:func:`mastercurve.physics.verlet3d.wall_impact` (a sphere on the primitive
plane ``zplane 0.0``, ``tangential history``, ``limitForce``,
``tangential_damping``, ``fix gravity``) case by case on Python floats: IEEE
``+ - * /``, ``abs`` and ``math.sqrt`` (correctly rounded, as ``np.sqrt``) give
the doubles of the NumPy lanes, and every expression below keeps the order
and grouping of its NumPy counterpart (named there), so the final state is
the same to the last bit (``tests/unit/test_verlet3d_lanes.py`` compares the
two; ``tests/e2e/test_verlet3d.py`` compares with LIGGGHTS).  NumPy's
``np.where`` lanes that the case does not take are not computed.

The rolling models of :mod:`mastercurve.physics.rolling` (:func:`rolling_torque`)
and the recorded series are covered.  Not covered on a wall (the caller keeps the
NumPy path): cohesion models, textbook options, and normal models whose per-step
coefficients have no entry in :data:`SCALAR_AT_OVERLAP`.

Head-on sphere pairs on a line (:func:`pair_on_line_case`, the cohesion table's pair
runs of :func:`mastercurve.physics.verlet3d.head_on_impact`) are covered with or
without a cohesion model: its formulas are the functions of
:mod:`mastercurve.physics.cohesion` on floats, composed as its kernels compose them
(:func:`mastercurve.physics.cohesion.scalar_cohesion`); ``tests/unit/test_verlet3d_lanes.py``
compares both paths on every model.
"""

from __future__ import annotations

import math

from .hertz import SQRT_FIVE_OVER_SIX, hertz_coefficients_3d
from .rolling import (EPSD_STIFFNESS_FACTOR, ROLLING_INERTIA_FACTOR, cdt_torque, epsd2_torque, epsd3_torque,
                      epsd_torque)

# more cases than this: one NumPy step costs less than the Python steps of all cases (scripts/lanes_threshold.py
# on the test decks: the lanes 2.3 times faster at 42 cases, 4.4-7.2 at 14-21, the same at 168)
LANES_MAX_CASES = 128
# head-on pairs (pair_on_line_case; scripts/lanes_threshold.py: 1.5-1.7 times faster at 140 cases, 0.8-1.0 at 420)
PAIR_LANES_MAX_CASES = 128


def hertz_coefficients_scalar(youngs_eff, shear_eff, beta, tangential_damping, reff, meff, deltan):
    """:func:`mastercurve.physics.hertz.hertz_coefficients_3d` of one case (``normal_model_hertz.h:221-238``),
    the same operations in the same order (``hertz_kn_gamman``, ``hertz_damping``)."""
    sqrtval = math.sqrt(reff * deltan)
    sn = 2.0 * youngs_eff * sqrtval
    kn = 4.0 / 3.0 * youngs_eff * sqrtval
    gamman = -2.0 * SQRT_FIVE_OVER_SIX * beta * math.sqrt(sn * meff)
    st = 8.0 * shear_eff * sqrtval
    gammat = -2.0 * SQRT_FIVE_OVER_SIX * beta * math.sqrt(st * meff) if tangential_damping else 0.0
    return kn, st, gamman, gammat


SCALAR_AT_OVERLAP = {hertz_coefficients_3d: hertz_coefficients_scalar}  # a kernel's at_overlap -> its scalar twin
ROLLING_KERNELS = {cdt_torque: "cdt", epsd_torque: "epsd", epsd2_torque: "epsd2", epsd3_torque: "epsd3"}


def _without_normal(a0, a1, a2, en0, en1, en2):
    """``a - en (a . en)`` (``physics.rolling._without_normal``)."""
    d = a0 * en0 + a1 * en1 + a2 * en2
    return a0 - en0 * d, a1 - en1 * d, a2 - en2 * d


def rolling_torque(model, wr, en, kn, kt, fn, deltan, reff, mass, radius, dt, shearupdate, history):
    """The torque ``M`` of a touching wall contact and the new history: the functions of
    :mod:`mastercurve.physics.rolling` (``cdt_torque``, ``_spring_torque`` of ``epsd``, ``epsd2``, ``epsd3``)
    for one case.  ``model``: ``(name, mu_r, eta_r, rollingStiffness, torsionTorque)``."""
    name, mu, eta, stiffness, torsion = model
    wr0, wr1, wr2 = wr
    en0, en1, en2 = en
    if name == "cdt":
        wrmag = math.sqrt(wr0 * wr0 + wr1 * wr1 + wr2 * wr2)
        if wrmag > 0.0:
            fnc = deltan * kn
            mf = mu * fnc
            m = (mf * wr0) / wrmag * reff, (mf * wr1) / wrmag * reff, (mf * wr2) / wrmag * reff
        else:
            m = 0.0, 0.0, 0.0
        return (m if torsion else _without_normal(*m, en0, en1, en2)), history
    wt = wr if torsion else _without_normal(wr0, wr1, wr2, en0, en1, en2)
    if name == "epsd2":
        kr = kt * reff * reff
    elif name == "epsd":
        kr = EPSD_STIFFNESS_FACTOR * kn * mu * mu * reff * reff
    else:
        kr = stiffness * kn * mu * mu * reff * reff
    step = dt * kr
    m0, m1, m2 = history[0] + wt[0] * step, history[1] + wt[1] * step, history[2] + wt[2] * step
    mag = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
    cap = abs(fn) * reff * mu
    capped = mag > cap
    if capped:
        scale = cap / mag
        m0, m1, m2 = m0 * scale, m1 * scale, m2 * scale
    if shearupdate:
        history = (m0, m1, m2)
    if name != "epsd2" and not capped:  # the dashpot of epsd and epsd3 below the cap
        inertia = ROLLING_INERTIA_FACTOR * mass * radius * radius
        coef = eta * 2 * math.sqrt(inertia * kr)
        m0, m1, m2 = m0 + coef * wt[0], m1 + coef * wt[1], m2 + coef * wt[2]
    return (m0, m1, m2), history


def wall_case(radius, mass, x, v, w, dt, n_steps, consts, at_overlap, material, friction, limit_force, gravity,
              rolling=None, every=None):
    """One case of ``wall_impact`` (see :func:`mastercurve.physics.verlet3d.wall_impact` for the sources).

    ``x``, ``v``, ``w``: lists of 3 floats (start state); ``consts``: ``(kn, kt, gamman, gammat)`` floats of a
    normal model constant over the contact, or None with ``at_overlap`` (a :data:`SCALAR_AT_OVERLAP` value) and
    ``material`` (its ``youngs_eff, shear_eff, beta, tangential_damping``); ``gravity``: the three components of
    ``fix gravity``'s acceleration, or None; ``rolling``: the rolling model (see :func:`rolling_torque`) or None;
    ``every``: record the series every that many steps (None: no series).  Returns ``(x, v, w, shear, contact,
    slip, over, ratio, attractive, series)``, ``series`` a list of ``(x, f, v, omega)`` of steps 0, every, ...
    (or None).

    The force of a step (``_wall_forces`` + ``_contact``) is written out in the step loop, not called: the setup's
    force (``shearupdate = 0``) is the loop's pass at step 0, which integrates nothing.  A call per step, its
    arguments and results, cost a sixth of the lanes' time (``pour.in``'s tables: 0.34 s, now 0.29 s).
    """
    x0, x1, x2 = x
    v0, v1, v2 = v
    w0, w1, w2 = w
    s0 = s1 = s2 = 0.0
    hist = (0.0, 0.0, 0.0)  # the rolling model's torque history
    contact = slip_steps = over = 0
    ratio_max = 0.0
    attractive = 0.0
    dtf = 0.5 * dt  # fix_nve.cpp:86
    dtfm = dtf / mass  # fix_nve_sphere.cpp:167
    dtirot = (dtf / 0.4) / (radius * radius * mass)  # :158, :178 (INERTIA)
    reff = meff = None
    hertz = None
    if consts is not None:
        kn, kt, gamman, gammat = consts
    else:
        reff, meff = radius, mass
        if at_overlap is hertz_coefficients_scalar:
            # the left-hand factors of its products, in its order: 2.0 * Y, 4.0 / 3.0 * Y, -2.0 * S * beta, 8.0 * G
            youngs_eff, shear_eff, beta, tangential_damping = material
            hertz = True
            sn2, kn43 = 2.0 * youngs_eff, 4.0 / 3.0 * youngs_eff
            gn_factor = gt_factor = -2.0 * SQRT_FIVE_OVER_SIX * beta
            st8 = 8.0 * shear_eff
    mgx = mgy = mgz = None
    if gravity is not None:
        mgx, mgy, mgz = mass * gravity[0], mass * gravity[1], mass * gravity[2]  # fix_gravity.cpp:344-346
    reff_r = radius  # the rolling models' reff on a wall
    epsd2 = rolling is not None and rolling[0] == "epsd2"
    if epsd2:
        roll_mu, roll_torsion = rolling[1], rolling[4]
    sqrt, copysign, inf = math.sqrt, math.copysign, math.inf
    series = None
    flying = above = False
    shearupdate = False  # the setup's pass (step 0)
    step = 0
    while True:
        if not flying:  # _wall_forces + _contact of the case
            pz = x2
            gap = pz - 0.0 - radius if pz > 0.0 else 0.0 - pz - radius  # primitive_wall_definitions.h:135-140
            touch = gap <= 0.0
            deltan = -gap
            dz = -(0.0 - pz)
            r = radius - deltan
            rinv = 1.0 / r if r != 0.0 else (inf if not copysign(1.0, r) < 0 else -inf)
            en0 = en1 = -0.0 * rinv
            en2 = dz * rinv
            cr = radius - 0.5 * deltan
            if touch:
                deltan_n = radius - r
                vr0, vr1, vr2 = v0 - 0.0, v1 - 0.0, v2 - 0.0
                vn = vr0 * en0 + vr1 * en1 + vr2 * en2  # _dot
                vt0, vt1, vt2 = vr0 - vn * en0, vr1 - vn * en1, vr2 - vn * en2
                wr0, wr1, wr2 = (cr * w0) * rinv, (cr * w1) * rinv, (cr * w2) * rinv
                vtr0 = vt0 - (dz * wr1 - -0.0 * wr2)  # _cross_sub with d = (-0.0, -0.0, dz)
                vtr1 = vt1 - (-0.0 * wr2 - dz * wr0)
                vtr2 = vt2 - (-0.0 * wr0 - -0.0 * wr1)
                if hertz is not None:  # hertz_coefficients_scalar written out, its constant factors taken once
                    sqrtval = sqrt(reff * deltan_n)
                    kn_ = kn43 * sqrtval
                    gamman_ = gn_factor * sqrt((sn2 * sqrtval) * meff)
                    st = st8 * sqrtval
                    kt_ = st
                    gammat_ = gt_factor * sqrt(st * meff) if tangential_damping else 0.0
                elif consts is None:
                    kn_, kt_, gamman_, gammat_ = at_overlap(*material, reff, meff, deltan_n)
                else:
                    kn_, kt_, gamman_, gammat_ = kn, kt, gamman, gammat
                fn = kn_ * deltan_n - gamman_ * vn  # normal_force.spring_dashpot_force
                if limit_force and fn < 0.0:
                    fn = 0.0
                fn_roll = fn
                if shearupdate:
                    s0, s1, s2 = s0 + vtr0 * dt, s1 + vtr1 * dt, s2 + vtr2 * dt
                    rsht = s0 * en0 + s1 * en1 + s2 * en2
                    s0, s1, s2 = s0 - rsht * en0, s1 - rsht * en1, s2 - rsht * en2
                shrmag = sqrt(s0 * s0 + s1 * s1 + s2 * s2)
                ft0, ft1, ft2 = -(kt_ * s0), -(kt_ * s1), -(kt_ * s2)
                ft_shear = kt_ * shrmag
                limit = friction * abs(fn)
                slip = ft_shear > limit
                if slip:  # then ft_shear > 0: shrmag != 0 and kt != 0
                    ratio = limit / ft_shear
                    ft0, ft1, ft2 = ft0 * ratio, ft1 * ratio, ft2 * ratio
                    if shearupdate:
                        s0, s1, s2 = -ft0 / kt_, -ft1 / kt_, -ft2 / kt_
                else:
                    ft0, ft1, ft2 = ft0 - gammat_ * vtr0, ft1 - gammat_ * vtr1, ft2 - gammat_ * vtr2
                if shearupdate:  # the diagnostics of a step in contact
                    ftmag = sqrt(ft0 * ft0 + ft1 * ft1 + ft2 * ft2)
                    if limit > 0.0:
                        rr = ftmag / limit
                    else:
                        rr = inf if ftmag > 0.0 else 0.0
                    contact += 1
                    slip_steps += slip
                    over += (not slip) and ftmag > limit
                    # np.maximum(ratio_max, rr): NaN if either is NaN, else the second of two equal values
                    ratio_max = math.nan if (ratio_max != ratio_max or rr != rr) else (
                        ratio_max if ratio_max > rr else rr)
                    attractive += ftmag * dt if fn < 0.0 else 0.0
            else:
                fn = 0.0
                ft0 = ft1 = ft2 = 0.0
            tor0 = en1 * ft2 - en2 * ft1
            tor1 = en2 * ft0 - en0 * ft2
            tor2 = en0 * ft1 - en1 * ft0
            ncr = -cr
            t0, t1, t2 = ncr * tor0, ncr * tor1, ncr * tor2
            if epsd2 and touch:  # rolling_torque of epsd2 written out (the same operations in the same order)
                if roll_torsion:
                    q0, q1, q2 = wr0, wr1, wr2
                else:
                    d = wr0 * en0 + wr1 * en1 + wr2 * en2
                    q0, q1, q2 = wr0 - en0 * d, wr1 - en1 * d, wr2 - en2 * d
                step_r = dt * (kt_ * reff_r * reff_r)
                m0, m1, m2 = hist[0] + q0 * step_r, hist[1] + q1 * step_r, hist[2] + q2 * step_r
                mag = sqrt(m0 * m0 + m1 * m1 + m2 * m2)
                cap = abs(fn_roll) * reff_r * roll_mu
                if mag > cap:
                    scale = cap / mag
                    m0, m1, m2 = m0 * scale, m1 * scale, m2 * scale
                if shearupdate:
                    hist = (m0, m1, m2)
                t0, t1, t2 = t0 - m0, t1 - m1, t2 - m2
            elif rolling is not None and touch:  # after the tangential model; out of contact M = 0 (t - 0.0 = t)
                m, hist = rolling_torque(rolling, (wr0, wr1, wr2), (en0, en1, en2), kn_, kt_, fn_roll, deltan_n,
                                         reff_r, mass, radius, dt, shearupdate, hist)
                t0, t1, t2 = t0 - m[0], t1 - m[1], t2 - m[2]
            f0, f1, f2 = (0.0 + fn * en0) + ft0, (0.0 + fn * en1) + ft1, (0.0 + fn * en2) + ft2
            if mgx is not None:
                f0, f1, f2 = f0 + mgx, f1 + mgy, f2 + mgz
            if shearupdate and not touch:
                # out of contact the force is 0.0 (+ m g) and the torque zeros whose signs follow en, i.e. the
                # side of the plane; spring, rolling history and diagnostics stay: nothing to recompute until the
                # sphere touches or crosses z = 0
                flying, above = True, x2 > 0.0
        if shearupdate:
            v0 += dtfm * f0  # final_integrate
            v1 += dtfm * f1
            v2 += dtfm * f2
            w0 += dtirot * t0
            w1 += dtirot * t1
            w2 += dtirot * t2
            if series is not None and step % every == 0:
                series.append(((x0, x1, x2), (f0, f1, f2), (v0, v1, v2), (w0, w1, w2)))
        elif every is not None:  # step 0: the setup's force at the start state
            series = [((x0, x1, x2), (f0, f1, f2), (v0, v1, v2), (w0, w1, w2))]
        if step >= n_steps:
            break
        step += 1
        shearupdate = True
        v0 += dtfm * f0  # initial_integrate
        v1 += dtfm * f1
        v2 += dtfm * f2
        x0 += dt * v0
        x1 += dt * v1
        x2 += dt * v2
        w0 += dtirot * t0
        w1 += dtirot * t1
        w2 += dtirot * t2
        if flying:  # still out of contact, on the same side of the plane: the same f and t (see above)
            gap = x2 - 0.0 - radius if x2 > 0.0 else 0.0 - x2 - radius
            flying = gap > 0.0 and (x2 > 0.0) == above
    return ((x0, x1, x2), (v0, v1, v2), (w0, w1, w2), (s0, s1, s2), contact, slip_steps, over, ratio_max,
            attractive, series)


def pair_on_line_case(ri, rj, mi, mj, xi, vi, xj, vj, dt, n_steps, consts, at_overlap, material, friction,
                      limit_force, cohesion=None):
    """One case of :func:`mastercurve.physics.verlet3d.head_on_impact` (a head-on pair on the ``x`` axis, no
    spin), in Python floats: its step loop (``_run``) with the force of ``_pair_forces_on_line``, the same
    operations in the same order on the ``x`` components.  Returns the final ``(x_i, vx_i, x_j, vx_j)``.

    ``consts``: ``(kn, kt, gamman, gammat)`` floats of a normal model constant over the contact, or None with
    ``at_overlap`` (a :data:`SCALAR_AT_OVERLAP` value) and ``material`` (its ``youngs_eff, shear_eff, beta,
    tangential_damping``); ``cohesion``: the case's
    :class:`~mastercurve.physics.cohesion.ScalarCohesion` (touching, then the close path in its window), or
    None.  Every step is taken: a flight's steps, which the NumPy loop jumps (``_fly``), are the same doubles
    either way.  A float operation that raises where NumPy gives an inf or a NaN (``ZeroDivisionError``,
    ``ValueError``, ``OverflowError``) propagates: the caller takes the NumPy path instead.
    """
    sqrt = math.sqrt
    radsum = ri + rj
    radsum_sq = radsum * radsum
    meff = mi * mj / (mi + mj)
    reff = ri * rj / (ri + rj)
    dtf = 0.5 * dt  # fix_nve.cpp:86
    dtfm_i, dtfm_j = dtf / mi, dtf / mj  # fix_nve_sphere.cpp:167
    if consts is not None:
        kn_, kt_, gamman_, gammat_ = consts
    touching = close = None
    if cohesion is not None:
        touching, close = cohesion.touching, cohesion.close
        cdf = cohesion.cdf
        window_sq = cdf * cdf * radsum * radsum  # pair_gran_base.h:224, 414 (rsq < cdf^2 radsum^2)
        reduce_, bridge = cohesion.tangential_reduce, cohesion.bridge
    s = 0.0  # the spring's x component
    shearupdate = False  # the setup's pass (step 0)
    step = 0
    while True:
        dx = xi - xj  # _pair_forces_on_line
        rsq = dx * dx
        touch = rsq < radsum_sq
        r = sqrt(rsq)
        rinv = 1.0 / r
        en = dx * rinv
        vr = vi - vj
        if not touch:  # _contact_apart
            force = (0.0 + 0.0 * en) + 0.0
            s = 0.0
        else:
            deltan_n = radsum - r  # surface_model_default.h:167
            vn = vr * en
            vtr = vr - vn * en
            if consts is None:
                kn_, kt_, gamman_, gammat_ = at_overlap(*material, reff, meff, deltan_n)
            fn = kn_ * deltan_n - gamman_ * vn  # normal_force.spring_dashpot_force
            if limit_force and fn < 0.0:
                fn = 0.0
            fn_cap = fn
            if touching is not None:  # Cohesion3D.touching on the line
                fn_coh, ft_per_vtr, after = touching(r, vn, bridge)
                if after is not None:
                    bridge = after
                coh = fn_coh * en
                if ft_per_vtr is not None:
                    coh = coh + ft_per_vtr * vtr
                fn_cap = fn + fn_coh if reduce_ else fn  # coulomb_normal_force
            if shearupdate:  # _history_spring on the line
                s = s + vtr * dt
                rsht = s * en
                s = s - rsht * en
            shrmag = sqrt(s * s)
            ft = -(kt_ * s)
            ft_shear = kt_ * shrmag
            limit = friction * abs(fn_cap)
            slip = ft_shear > limit
            ft_slip = ft * (limit / ft_shear) if shrmag != 0.0 else 0.0
            if shearupdate and slip:
                s = -ft_slip / kt_
            ft = ft_slip if slip else ft - gammat_ * vtr
            force = (0.0 + fn * en) + ft
            if touching is not None:
                force = ((0.0 + fn * en) + coh) + ft
        force_j = -force
        if close is not None and not touch and rsq < window_sq:  # Cohesion3D.close_on_line
            vn = vr * en
            vtr = vr - vn * en
            fn_c, ft_c, acting, bridge = close(r, vn, bridge)
            f_close = fn_c * en + ft_c * vtr if acting else 0.0
            force, force_j = 0.0 + f_close, 0.0 - f_close
        if shearupdate:
            vi += dtfm_i * force  # final_integrate
            vj += dtfm_j * force_j
        if step >= n_steps:
            break
        step += 1
        shearupdate = True
        vi += dtfm_i * force  # initial_integrate: v, then x, sphere by sphere
        xi += dt * vi
        vj += dtfm_j * force_j
        xj += dt * vj
    return xi, vi, xj, vj
