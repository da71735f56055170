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

Not covered (the caller keeps the NumPy path): rolling and cohesion models,
textbook options, recorded series, sphere pairs, and normal models whose
per-step coefficients have no entry in :data:`SCALAR_AT_OVERLAP`.
"""

from __future__ import annotations

import math

from .hertz import SQRT_FIVE_OVER_SIX, hertz_coefficients_3d

LANES_MAX_CASES = 16  # more cases than this: one NumPy step costs less than the Python steps of all cases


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


def _maximum(a, b):
    """``np.maximum`` of two floats (NaN if either is NaN)."""
    if a != a or b != b:
        return math.nan
    return a if a > b else b  # np.maximum: the second of two equal values (0.0, -0.0)


def wall_case(radius, mass, x, v, w, dt, n_steps, consts, at_overlap, material, friction, limit_force, gravity):
    """One case of ``wall_impact`` (see :func:`mastercurve.physics.verlet3d.wall_impact` for the sources).

    ``x``, ``v``, ``w``: lists of 3 floats (start state); ``consts``: ``(kn, kt, gamman, gammat)`` floats of a
    normal model constant over the contact, or None with ``at_overlap`` (a :data:`SCALAR_AT_OVERLAP` value) and
    ``material`` (its ``youngs_eff, shear_eff, beta, tangential_damping``); ``gravity``: the three components of
    ``fix gravity``'s acceleration, or None.  Returns ``(x, v, w, shear, contact, slip, over, ratio,
    attractive)``.
    """
    x0, x1, x2 = x
    v0, v1, v2 = v
    w0, w1, w2 = w
    s0 = s1 = s2 = 0.0
    contact = slip_steps = over = 0
    ratio_max = 0.0
    attractive = 0.0
    dtf = 0.5 * dt  # fix_nve.cpp:86
    dtfm = dtf / mass  # fix_nve_sphere.cpp:167
    dtirot = (dtf / 0.4) / (radius * radius * mass)  # :158, :178 (INERTIA)
    reff = meff = None
    if consts is not None:
        kn, kt, gamman, gammat = consts
    else:
        reff, meff = radius, mass
    mgx = mgy = mgz = None
    if gravity is not None:
        mgx, mgy, mgz = mass * gravity[0], mass * gravity[1], mass * gravity[2]  # fix_gravity.cpp:344-346

    def forces(x2, v0, v1, v2, w0, w1, w2, s0, s1, s2, shearupdate):
        """``_wall_forces`` + ``_contact`` of one case: ``(f, t, shear, diag increments)``."""
        pz = x2
        gap = pz - 0.0 - radius if pz > 0.0 else 0.0 - pz - radius  # primitive_wall_definitions.h:135-140
        touch = gap <= 0.0
        deltan = -gap
        dz = -(0.0 - pz)
        r = radius - deltan
        rinv = 1.0 / r if r != 0.0 else (math.inf if not math.copysign(1.0, r) < 0 else -math.inf)
        en0, en1, en2 = -0.0 * rinv, -0.0 * rinv, dz * rinv
        cr = radius - 0.5 * deltan
        diag = None
        if touch:
            deltan_n = radius - r
            vr0, vr1, vr2 = v0 - 0.0, v1 - 0.0, v2 - 0.0
            vn = vr0 * en0 + vr1 * en1 + vr2 * en2  # _dot
            vt0, vt1, vt2 = vr0 - vn * en0, vr1 - vn * en1, vr2 - vn * en2
            wr0, wr1, wr2 = (cr * w0) * rinv, (cr * w1) * rinv, (cr * w2) * rinv
            vtr0 = vt0 - (dz * wr1 - -0.0 * wr2)  # _cross_sub with d = (-0.0, -0.0, dz)
            vtr1 = vt1 - (-0.0 * wr2 - dz * wr0)
            vtr2 = vt2 - (-0.0 * wr0 - -0.0 * wr1)
            if consts is None:
                kn_, kt_, gamman_, gammat_ = at_overlap(*material, reff, meff, deltan_n)
            else:
                kn_, kt_, gamman_, gammat_ = kn, kt, gamman, gammat
            fn = kn_ * deltan_n - gamman_ * vn  # normal_force.spring_dashpot_force
            if limit_force and fn < 0.0:
                fn = 0.0
            if shearupdate:
                s0, s1, s2 = s0 + vtr0 * dt, s1 + vtr1 * dt, s2 + vtr2 * dt
                rsht = s0 * en0 + s1 * en1 + s2 * en2
                s0, s1, s2 = s0 - rsht * en0, s1 - rsht * en1, s2 - rsht * en2
            shrmag = math.sqrt(s0 * s0 + s1 * s1 + s2 * s2)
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
            if shearupdate:
                ftmag = math.sqrt(ft0 * ft0 + ft1 * ft1 + ft2 * ft2)
                if limit > 0.0:
                    rr = ftmag / limit
                else:
                    rr = math.inf if ftmag > 0.0 else 0.0
                diag = (slip, (not slip) and ftmag > limit, rr, ftmag * dt if fn < 0.0 else 0.0)
        else:
            fn = 0.0
            ft0 = ft1 = ft2 = 0.0
        tor0 = en1 * ft2 - en2 * ft1
        tor1 = en2 * ft0 - en0 * ft2
        tor2 = en0 * ft1 - en1 * ft0
        ncr = -cr
        t0, t1, t2 = ncr * tor0, ncr * tor1, ncr * tor2
        f0, f1, f2 = (0.0 + fn * en0) + ft0, (0.0 + fn * en1) + ft1, (0.0 + fn * en2) + ft2
        if mgx is not None:
            f0, f1, f2 = f0 + mgx, f1 + mgy, f2 + mgz
        return f0, f1, f2, t0, t1, t2, s0, s1, s2, diag

    f0, f1, f2, t0, t1, t2, s0, s1, s2, _ = forces(x2, v0, v1, v2, w0, w1, w2, s0, s1, s2, False)  # setup
    for _ in range(n_steps):
        v0 += dtfm * f0  # initial_integrate
        v1 += dtfm * f1
        v2 += dtfm * f2
        x0 += dt * v0
        x1 += dt * v1
        x2 += dt * v2
        w0 += dtirot * t0
        w1 += dtirot * t1
        w2 += dtirot * t2
        f0, f1, f2, t0, t1, t2, s0, s1, s2, diag = forces(x2, v0, v1, v2, w0, w1, w2, s0, s1, s2, True)
        if diag is not None:
            contact += 1
            slip_steps += diag[0]
            over += diag[1]
            ratio_max = _maximum(ratio_max, diag[2])
            attractive += diag[3]
        v0 += dtfm * f0  # final_integrate
        v1 += dtfm * f1
        v2 += dtfm * f2
        w0 += dtirot * t0
        w1 += dtirot * t1
        w2 += dtirot * t2
    return ((x0, x1, x2), (v0, v1, v2), (w0, w1, w2), (s0, s1, s2), contact, slip_steps, over, ratio_max,
            attractive)
