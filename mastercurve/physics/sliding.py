"""Closed forms of an oblique impact with Coulomb friction: the rigid-body limits and LIGGGHTS' sliding threshold.

Set-up (a sphere on a rigid plane).  Mass ``m``, radius ``R``, moment of
inertia ``I = kappa m R^2`` (``kappa = 2/5`` for a solid sphere).  The plane is
``z = 0``, its normal ``n = e_z``; the sphere arrives with normal speed
``v_n0 > 0`` (towards the plane), centre velocity ``v_t0`` along ``e_x`` and
spin ``omega_0`` about ``e_y``.  The contact point sits at ``-R n``, so its
velocity relative to the plane (the *slip*) is

    u = v_t - R omega.                                                    (1)

During the contact the plane exerts the normal impulse ``J_n`` and the
tangential impulse ``J_t`` (along ``-e_x`` for ``u > 0``).  Newton-Euler:

    m dv_n = -dJ_n,     m dv_t = -dJ_t,     I domega = R dJ_t,
    du = dv_t - R domega = -(1 + 1/kappa) dJ_t / m.                        (2)

The normal problem fixes ``J_n = m (1 + e) v_n0`` with the normal
restitution ``e`` (whatever the normal law; for a DEM code the ``e`` it
really gives).

**Gross sliding** (Coulomb's law ``dJ_t = mu dJ_n`` at every instant, which
holds while ``u`` keeps its sign): integrating (2) over the whole contact,

    v_t' = v_t0 - mu (1 + e) v_n0,
    omega' = omega_0 + mu (1 + e) v_n0 / (kappa R),
    u' = u_0 - (1 + 1/kappa) mu (1 + e) v_n0.                               (3)

It holds throughout iff ``u'`` has not changed sign:

    u_0 / v_n0 >= (1 + 1/kappa) mu (1 + e)       (= 7/2 mu (1 + e) for kappa = 2/5).   (4)

With no initial spin ``u_0 = v_t0 = v tan(theta)`` (``theta``: incidence
angle from the normal), so the contact slides throughout above

    theta_c = arctan((1 + 1/kappa) mu (1 + e)),                               (5)

and there the tangential restitution of the centre, the rebound spin and the
rebound angle of the contact point are (Chung & Ooi 2011, their eqs for test 4;
Maw, Barber & Fawcett 1976/1981 in the rigid limit; Thornton, Cummins & Cleary 2013)

    e_t = v_t' / v_t0 = 1 - mu (1 + e) / tan(theta),
    omega' R / v_n0 = mu (1 + e) / kappa,
    tan(theta_r) = u' / (e v_n0) = (tan(theta) - (1 + 1/kappa) mu (1 + e)) / e.   (6)

**Below the threshold** the slip stops inside the contact.  For a rigid
contact without tangential compliance it then stays zero (rolling): ``J_t =
m u_0 kappa / (1 + kappa)``, so ``v_t' = v_t0 - kappa u_0 / (1 + kappa)``,
``omega' = omega_0 + u_0 / ((1 + kappa) R)``, ``u' = 0``; without spin
``e_t = 1 / (1 + kappa) = 5/7``.  An elastic tangential spring (Maw et al.,
LIGGGHTS' ``tangential history``) makes ``u'`` reverse instead; that regime
has no closed form here and is left to the replica.

**LIGGGHTS' own sliding threshold.**  ``tangential_model_history.h:147-211``
integrates a spring ``s += u dt`` and caps it (``|s| = mu |Fn| / kt``, a *slip
step*) whenever ``kt |s| > mu |Fn|``.  If every step of a contact is a slip step,
the tangential impulse is ``mu`` times the normal one and LIGGGHTS gives the
``v_t'`` and ``omega'`` of (3) exactly (see "Discrete form").  When is that?  Take
``dt -> 0`` and an undamped normal force (``e = 1``).  For both laws ``kt / kn``
is a constant ``lambda`` (``kn`` the secant ``Fn / delta``): Hooke ``lambda = 1``
or ``0.285714286`` (``ktToKnUser``); Hertz ``8 G* / (4/3 Y*)`` =
``3 (1 - nu) / (2 - nu)`` for a sphere of Poisson's ratio ``nu`` on a rigid plane
(``normal_model_hertz.h:231-235``).  At the first touch the trial force is
``kt s / (kn delta) = lambda u / v_n`` times ``Fn``; after a slip step the spring
is ``mu Fn / kt`` and the next step is a slip step again iff the spring force
outgrows ``mu Fn``, i.e. ``kt u > mu dFn/dt = mu kn v_n`` (for Hertz
``kt ~ delta^(1/2)`` rescales the stored spring and ``Fn ~ delta^(3/2)``: the
same condition to first order in ``dt``), where ``v_n = d delta / dt`` runs from
``v_n0`` (approach) to ``-e v_n0`` (separation).  So every step slips iff

    u(t) > (mu / lambda) v_n(t)      for the whole contact.

Note that this holds in the unloading phase (``v_n < 0``) even for a slightly
*negative* slip ``u``: a falling ``mu Fn`` keeps the spring at its cap and the
friction still acts against the original slip while the contact point already
moves backwards.  While every step slips, (2) gives ``du / dv_n = (1 + 1/kappa) mu``,
so ``u - (mu / lambda) v_n`` is linear in ``v_n`` and the condition need only hold
at ``v_n = v_n0`` and ``v_n = -e v_n0``:

    u_0 / v_n0 > mu max(1 / lambda, (1 + 1/kappa)(1 + e) - e / lambda).      (7)

This is *below* the rigid-body threshold (4) by ``mu e / lambda``: for ``mu = 0.3``,
``e = 1``, Hooke (``lambda = 1``) 60.95 deg instead of 64.54 deg, ``ktToKnUser``
46.40 deg, Hertz with ``nu = 0.33`` 61.62 deg.  Between (7) and (4) LIGGGHTS gives
the gross-sliding ``v_t'`` of (3) with a contact point that rebounds backwards
(``u' < 0``), where a rigid contact would roll (``e_t = 5/7``).
With a normal dashpot (``e < 1``) ``Fn`` jumps to ``gamma_n v_n0`` at the first
touch while the spring starts from zero, so every LIGGGHTS contact begins with a
stick phase of finite duration (Hooke: ``t* = mu gamma_n v_n0 / (kt u_0 - mu kn v_n0)``,
independent of ``dt``) in which the tangential force is ``kt s + gamma_t u`` (with
``tangential_damping on`` this exceeds ``mu Fn``); then (3) does not hold exactly
(quantified in ``tests/e2e/behaviours.py``).

**Discrete form.**  In LIGGGHTS' slide steps ``|Ft| = mu |Fn|`` exactly, along
the fixed slip direction of a 2-D impact, so with ``e = 1`` and gross sliding
the velocity Verlet kicks give ``Delta v_t = mu Delta v_n`` to round-off: the
first line of (3) holds with LIGGGHTS' own normal restitution to 1e-15, and
with the ideal ``e = 1`` to its O(dt^2) normal error.  The spin differs: the
torque uses the lever arm ``cr = R - delta/2`` (``surface_model_default.h:176``),
so ``omega' - omega_0`` falls short of (3) by the force-weighted mean of
``delta / (2R)``, a few times 1e-4 for hard spheres.

Everything here is pure NumPy and broadcasts over cases.

References
----------
Chung, Y. C., Ooi, J. Y. (2011). Benchmark tests for verifying discrete element
    modelling codes at particle impact level. Granular Matter 13, 643-656.
Maw, N., Barber, J. R., Fawcett, J. N. (1976). The oblique impact of elastic
    spheres. Wear 38, 101-114; (1981) The role of elastic tangential compliance in
    oblique impact. J. Lubr. Technol. 103, 74-80.
Thornton, C., Cummins, S. J., Cleary, P. W. (2013). An investigation of the
    comparative behaviour of alternative contact force models during inelastic
    collisions. Powder Technol. 233, 30-46.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .effective import effective_shear_modulus_Pa, effective_youngs_modulus_Pa

SOLID_SPHERE_INERTIA = 0.4  # kappa = I / (m R^2)


class Rebound(NamedTuple):
    """Rebound of the rigid-body limit, one element per case (SI units, angles in rad).

    ``v_t``: tangential velocity of the centre; ``omega``: spin about ``e_y``;
    ``slip``: contact-point velocity ``u'`` (eq 1); ``v_n``: normal rebound
    speed ``e v_n0``; ``sliding``: True where the contact slides throughout
    (eq 4); ``e_t``: ``v_t' / v_t0``; ``rebound_angle``: ``arctan(u' / v_n')``
    (contact point, eq 6); ``rebound_angle_centre``: ``arctan(v_t' / v_n')``.
    """

    v_t: np.ndarray
    omega: np.ndarray
    slip: np.ndarray
    v_n: np.ndarray
    sliding: np.ndarray
    e_t: np.ndarray
    rebound_angle: np.ndarray
    rebound_angle_centre: np.ndarray


def sliding_threshold_ratio(friction, restitution, inertia_factor=SOLID_SPHERE_INERTIA):
    """``u_0 / v_n0`` above which a rigid contact slides throughout: ``(1 + 1/kappa) mu (1 + e)`` (eq 4)."""
    mu, e, k = (np.asarray(a, dtype=float) for a in (friction, restitution, inertia_factor))
    return (1.0 + 1.0 / k) * mu * (1.0 + e)


def sliding_threshold_angle(friction, restitution, inertia_factor=SOLID_SPHERE_INERTIA):
    """Incidence angle ``theta_c`` (rad, from the normal) above which a spin-free impact slides throughout (eq 5)."""
    return np.arctan(sliding_threshold_ratio(friction, restitution, inertia_factor))


def liggghts_sliding_threshold_ratio(friction, kt_over_kn, restitution=1.0, inertia_factor=SOLID_SPHERE_INERTIA):
    """``u_0 / v_n0`` above which LIGGGHTS' ``tangential history`` slips at every step (eq 7, dt -> 0).

    ``mu max(1/lambda, (1 + 1/kappa)(1 + e) - e/lambda)``; ``kt_over_kn`` is
    ``lambda``: 1 or 0.285714286 for ``model hooke``, :func:`hertz_kt_over_kn`
    for ``model hertz``.  Derived for an undamped normal force (``e = 1``); with a
    dashpot every contact starts with a stick phase (module docstring).
    """
    mu, lam, e, k = (np.asarray(a, dtype=float) for a in (friction, kt_over_kn, restitution, inertia_factor))
    return mu * np.maximum(1.0 / lam, (1.0 + 1.0 / k) * (1.0 + e) - e / lam)


def liggghts_sliding_threshold_angle(friction, kt_over_kn, restitution=1.0, inertia_factor=SOLID_SPHERE_INERTIA):
    """Incidence angle (rad) of :func:`liggghts_sliding_threshold_ratio` for a spin-free impact."""
    return np.arctan(liggghts_sliding_threshold_ratio(friction, kt_over_kn, restitution, inertia_factor))


def hertz_kt_over_kn(poisson, poisson_wall=None, youngs=None, youngs_wall=None):
    """``kt / kn = 8 G* / (4/3 Y*)`` of ``model hertz``; for a rigid plane ``3 (1 - nu) / (2 - nu)``.

    With both materials given, ``Y*`` and ``G*`` as ``global_properties.cpp:432, 463``.
    """
    nu = np.asarray(poisson, dtype=float)
    if poisson_wall is None:
        return 3.0 * (1.0 - nu) / (2.0 - nu)
    y_eff = effective_youngs_modulus_Pa(youngs, nu, youngs_wall, poisson_wall)
    g_eff = effective_shear_modulus_Pa(youngs, nu, youngs_wall, poisson_wall)
    return 8.0 * g_eff / (4.0 / 3.0 * y_eff)


def rigid_rebound(normal_speed, tangential_speed, omega, radius, friction, restitution,
                  inertia_factor=SOLID_SPHERE_INERTIA):
    """Rigid-body rebound of a sphere on a plane with Coulomb friction (eqs 1-6 and the rolling limit).

    Parameters
    ----------
    normal_speed : array_like
        ``v_n0 > 0``, speed towards the plane.
    tangential_speed, omega : array_like
        ``v_t0`` of the centre along ``e_x`` and the spin about ``e_y`` (rad/s);
        the slip is ``u_0 = v_t0 - R omega_0``.
    radius, friction, restitution : array_like
        ``R``, ``mu`` and the normal restitution ``e`` (use the one the normal law gives).

    Returns
    -------
    Rebound
        Sliding cases follow eq 3; the others the rolling limit (``u' = 0``).
        ``e_t`` is NaN where ``v_t0 = 0``.
    """
    vn0, vt0, w0, r, mu, e, k = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        normal_speed, tangential_speed, omega, radius, friction, restitution, inertia_factor)))
    u0 = vt0 - r * w0
    sign = np.sign(u0)
    jt_slide = mu * (1.0 + e) * vn0  # J_t / m while sliding, along -sign(u0)
    jt_roll = np.abs(u0) * k / (1.0 + k)  # J_t / m that stops the slip
    sliding = np.abs(u0) >= sliding_threshold_ratio(mu, e, k) * vn0
    jt = np.where(sliding, jt_slide, jt_roll)
    vt = vt0 - sign * jt
    w = w0 + sign * jt / (k * r)
    slip = vt - r * w
    vn = e * vn0
    with np.errstate(invalid="ignore", divide="ignore"):
        e_t = np.where(vt0 != 0.0, vt / vt0, np.nan)
    return Rebound(vt, w, slip, vn, sliding, e_t, np.arctan2(slip, vn), np.arctan2(vt, vn))


class PairRebound(NamedTuple):
    """Rigid-body rebound of sphere ``i`` against sphere ``j`` (eq 8), one element per case (SI units).

    ``dv_t_i``, ``domega_i``: change of ``i``'s tangential centre velocity and spin;
    ``dv_t_j``, ``domega_j`` the same of ``j``; ``slip``: relative contact-point
    velocity ``u'``; ``v_n``: relative normal rebound speed ``e v_n0``; ``sliding``.
    """

    dv_t_i: np.ndarray
    domega_i: np.ndarray
    dv_t_j: np.ndarray
    domega_j: np.ndarray
    slip: np.ndarray
    v_n: np.ndarray
    sliding: np.ndarray


def rigid_pair_rebound(normal_speed, slip, mass_i, mass_j, radius_i, radius_j, friction, restitution,
                       inertia_factor=SOLID_SPHERE_INERTIA):
    """Rigid-body rebound of two spheres with Coulomb friction (Chung & Ooi's tests 7 and 8).

    Sphere ``i`` approaches ``j`` along the line of centres ``n`` (from ``j`` to
    ``i``) at the relative speed ``v_n0``; the relative contact-point slip is
    ``u = (v_i - R_i omega_i x n) - (v_j + R_j omega_j x n)`` (tangential part;
    along ``t`` with the spin axis ``b = n x t``: ``u = v_ti - R_i omega_i - v_tj -
    R_j omega_j``).  A tangential impulse ``J_t`` on ``i`` (``-J_t`` on ``j``) along
    ``-sign(u) t`` (torque ``(-R_i n) x F`` on ``i``, ``(R_j n) x (-F)`` on ``j``) changes, for ``u > 0``,

        v_ti by -J_t / m_i,  omega_i by +J_t / (kappa m_i R_i),
        v_tj by +J_t / m_j,  omega_j by +J_t / (kappa m_j R_j),
        u by -(1/m_i + 1/m_j)(1 + 1/kappa) J_t = -(1 + 1/kappa) J_t / m*,          (8)

    so in terms of ``J_t / m*`` the relative problem is the one of a sphere on a
    plane (eqs 2-4) with ``m -> m*``: ``J_n = m* (1 + e) v_n0``, gross sliding
    (``J_t = mu J_n``) iff ``|u_0| >= (1 + 1/kappa) mu (1 + e) v_n0``, else the slip
    stops (``J_t = m* |u_0| kappa / (1 + kappa)``, ``u' = 0``).  With ``u_0 = 0``
    (equal and opposite spins of identical spheres, test 7) no tangential impulse
    acts: spins and tangential velocities are unchanged.
    """
    vn0, u0, mi, mj, ri, rj, mu, e, k = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        normal_speed, slip, mass_i, mass_j, radius_i, radius_j, friction, restitution, inertia_factor)))
    meff = mi * mj / (mi + mj)
    sign = np.sign(u0)
    sliding = (np.abs(u0) >= sliding_threshold_ratio(mu, e, k) * vn0) & (u0 != 0.0)
    jt = meff * np.where(sliding, mu * (1.0 + e) * vn0, np.abs(u0) * k / (1.0 + k))  # J_t, along -sign(u0) t on i
    dv_i, dv_j = -sign * jt / mi, sign * jt / mj
    dw_i, dw_j = sign * jt / (k * mi * ri), sign * jt / (k * mj * rj)
    return PairRebound(dv_i, dw_i, dv_j, dw_j, u0 + dv_i - ri * dw_i - dv_j - rj * dw_j, e * vn0, sliding)


def initial_stick_time_hooke(friction, gamma_n, kn, kt, normal_speed, slip_speed):
    """Duration of the stick phase that starts every damped LIGGGHTS Hooke contact (dt -> 0).

    The spring ``kt u t`` must outgrow ``mu Fn = mu (gamma_n v_n + kn v_n t)``:
    ``t* = mu gamma_n v_n0 / (kt u_0 - mu kn v_n0)`` (inf if it never does), with
    ``u`` and ``v_n`` frozen at their start values (first order in ``t*``).
    """
    mu, g, kn, kt, vn, u = (np.asarray(a, dtype=float) for a in (friction, gamma_n, kn, kt, normal_speed,
                                                                 slip_speed))
    denom = kt * u - mu * kn * vn
    with np.errstate(divide="ignore"):
        return np.where(denom > 0.0, mu * g * vn / denom, np.inf)


def normalised_rebound(psi_in, restitution, inertia_factor=SOLID_SPHERE_INERTIA):
    """Chung & Ooi's normalised test-5/6 axes in the rigid limit, from ``psi_in = u_0 / (mu v_n0)``.

    Returns ``(psi_out, spin)``: ``psi_out = u' / (mu v_n')`` (contact-point recoil,
    ``v_n' = e v_n0``) and ``spin = R (omega' - omega_0) / (mu v_n0)``.  Gross sliding
    (``psi_in >= (1 + 1/kappa)(1 + e)``, eq 4): ``psi_out = (psi_in - (1 + 1/kappa)(1 + e)) / e``,
    ``spin = (1 + e) / kappa`` (eq 3); below it the rolling limit ``psi_out = 0``,
    ``spin = psi_in / (1 + kappa)``.  Signs for ``u_0 > 0``.
    """
    psi, e, k = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (psi_in, restitution, inertia_factor)))
    limit = (1.0 + 1.0 / k) * (1.0 + e)
    sliding = psi >= limit
    psi_out = np.where(sliding, (psi - limit) / e, 0.0)
    spin = np.where(sliding, (1.0 + e) / k, psi / (1.0 + k))
    return psi_out, spin
