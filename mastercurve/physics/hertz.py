"""Hertzian contact of a sphere on a wall: LIGGGHTS' ``model hertz`` and ``model hertz/stiffness``.

Both models give a normal force of the form (overlap ``x >= 0``, rate ``v = x'``)

    F = k_H x^(3/2) + c x^a v,                                            (1)

assembled by LIGGGHTS as ``Fn = kn x - gamman vn`` with ``kn`` and ``gamman``
depending on the overlap (``vn = -v`` for a sphere above a wall; read from
``normal_model_hertz.h`` and ``normal_model_hertz_stiffness.h``):

* ``model hertz`` (``a = 1/4``): ``kn = 4/3 Y* sqrt(R* x)``,
  ``Sn = 2 Y* sqrt(R* x)``, ``gamman = -2 sqrt(5/6) beta sqrt(Sn m*)``,
  ``beta = ln e / sqrt(ln^2 e + pi^2)``; so ``k_H = 4/3 Y* sqrt(R*)`` and
  ``c = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R*) m*)`` (Tsuji et al. 1992).
  ``1/Y* = (1 - nu_1^2)/Y_1 + (1 - nu_2^2)/Y_2`` (``global_properties.cpp``,
  ``createYeff``); for a wall ``R* = r`` and ``m* = m`` of the sphere
  (``fix_wall_gran_base.h``).
* ``model hertz/stiffness`` (``a = 1/2``): ``kn = k_n sqrt(R* x)``,
  ``gamman = sqrt(R* x) m* gamma_n`` with the deck's ``kn`` (Pa) and
  ``gamman`` (1/(m s)); so ``k_H = k_n sqrt(R*)`` and ``c = gamma_n m* sqrt(R*)``
  (viscoelastic damping, Brilliantov et al. 1996).

Scaling.  With the overlap scale ``X = (m v0^2 / k_H)^(2/5)`` and time scale
``X / v0``, eq (1) without gravity becomes ``s'' = -s^(3/2) - alpha s^a s'``,
``s(0) = 0``, ``s'(0) = 1``, with the single group

    alpha = c X^(a - 1/4) / sqrt(m k_H).                                 (2)

So ``e`` is a function of ``alpha`` alone (and of ``g X / v0^2`` with gravity).
For ``model hertz`` (``a = 1/4``) ``alpha = sqrt(5) |beta|``: no impact speed,
no material, only the requested ``e``.  For ``hertz/stiffness`` (``a = 1/2``)
``alpha = gamma_n m^(3/5) R^(1/5) v0^(1/5) / k_n^(3/5)`` grows as ``v0^(1/5)``.
The Hertzian analogue of Lim's ``Pi = eta / sqrt(rho kappa D^3)`` is

    Pi_H = c X^(a - 1/4) / sqrt(rho D^3 k_H) = sqrt(pi / 6) alpha,       (3)

the same prefactor that links ``Pi`` to ``eta / sqrt(m kappa)``.

References
----------
Hertz, H. (1882). J. reine angew. Math. 92, 156-171; Johnson, K. L. (1985).
    Contact Mechanics, Cambridge University Press, sec. 11.4 (contact time).
Tsuji, Y., Tanaka, T., Ishida, T. (1992). Powder Technol. 71, 239-250.
Brilliantov, N. V., Spahn, F., Hertzsch, J.-M., Poeschel, T. (1996). Phys.
    Rev. E 53, 5382-5392.
Antypov, D., Elliott, J. A. (2011). On an analytical solution for the damped
    Hertzian spring. EPL 94, 50004.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .accurate import accurate_rebound
from .hertz_reference import hertz_rebound_converged
from .effective import beta_of_log_restitution, effective_youngs_modulus_Pa, log_restitution
from .linear import SQRT_PI_OVER_6
from .laws import HertzDamped
from .limits import MIN_COEFFICIENT_RESTITUTION
from .normal_force import spring_dashpot_force

# sqrtFiveOverSix of normal_model_hertz.h, as LIGGGHTS spells it (rounds to the same double)
SQRT_FIVE_OVER_SIX = 0.91287092917527685576161630466800355658790782499663875
TSUJI_EXPONENT = 0.25  # model hertz: gamman ~ delta^(1/4)
VISCOELASTIC_EXPONENT = 0.5  # model hertz/stiffness: gamman ~ delta^(1/2)
# int_0^1 (1 - u^(5/2))^(-1/2) du = (2/5) B(2/5, 1/2): half the undamped contact in units of x_max / v0
_HALF_CONTACT_INTEGRAL = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)
HERTZ_CONTACT_CONSTANT = 2.0 * _HALF_CONTACT_INTEGRAL * (15.0 / 16.0) ** 0.4  # 2.8683..., eq (t_c) below
# The reference e is converged (hertz_reference: RK4 in variables in which the contact is smooth, error < 5e-9).
# It falls back on RK4 in t at hertz_reference.REFERENCE_STEPS_PER_CONTACT (8000) per contact time where 4a is
# not an integer or a sphere turns back inside the contact: the x^(1/4) dashpot makes RK4 in t first order here,
# |e - e_exact| ~ 0.018 / N (tests/unit/test_hertz_physics.py, test_laws.py), so 8000 steps give < 3e-6


class HertzParameters(NamedTuple):
    """The Hertz law of eq (1) for each case, as LIGGGHTS computes it (SI units).

    ``youngs_effective_Pa`` is ``Y*``, ``beta`` the damping factor of the
    requested restitution, ``k_N_per_m1_5`` is ``k_H`` and ``c`` (N s/m^1.25)
    the dashpot prefactor: ``kn = k_H sqrt(delta)``, ``gamman = c delta^(1/4)``.
    """

    youngs_effective_Pa: np.ndarray
    beta: np.ndarray
    k_N_per_m1_5: np.ndarray
    c: np.ndarray


def beta_from_restitution(e):
    """``beta = ln e / sqrt(ln^2 e + pi^2)`` (``createBetaEff``; ``ln`` of the C library, as LIGGGHTS)."""
    return beta_of_log_restitution(log_restitution(e))


def hertz_damping(beta, stiffness, mass_eff_kg):
    """``-2 sqrt(5/6) beta sqrt(S m*)``: ``gamman`` (``S = Sn``) and ``gammat`` (``S = St``) of
    ``normal_model_hertz.h:236-238``."""
    return -2.0 * SQRT_FIVE_OVER_SIX * beta * np.sqrt(stiffness * mass_eff_kg)


def hertz_kn_gamman(youngs_effective_Pa, beta, radius_eff_m, mass_eff_kg, overlap_m):
    """``(kn, gamman, sqrt(R* delta))`` of ``model hertz`` at overlap ``delta`` (``normal_model_hertz.h:221-236``):
    ``kn = 4/3 Y* sqrt(R* delta)``, ``gamman = -2 sqrt(5/6) beta sqrt(Sn m*)`` with ``Sn = 2 Y* sqrt(R* delta)``."""
    sqrtval = np.sqrt(radius_eff_m * overlap_m)
    sn = 2.0 * youngs_effective_Pa * sqrtval
    kn = 4.0 / 3.0 * youngs_effective_Pa * sqrtval
    return kn, hertz_damping(beta, sn, mass_eff_kg), sqrtval


def hertz_coefficients_3d(material, radius_eff_m, mass_eff_kg, overlap_m):
    """``(kn, kt, gamman, gammat)`` of ``model hertz`` for the 3-D replica (``normal_model_hertz.h:221-238``).

    ``material`` holds ``youngs_eff_Pa``, ``shear_eff_Pa``, ``beta`` and ``tangential_damping`` per case
    (:class:`mastercurve.physics.verlet3d.MaterialCoefficients`); ``kt = St = 8 G* sqrt(R* delta)``,
    ``gammat = -2 sqrt(5/6) beta sqrt(St m*)`` or 0 with ``tangential_damping off``.
    """
    kn, gamman, sqrtval = hertz_kn_gamman(material.youngs_eff_Pa, material.beta, radius_eff_m, mass_eff_kg,
                                          overlap_m)
    st = 8.0 * material.shear_eff_Pa * sqrtval
    gammat = np.where(material.tangential_damping, hertz_damping(material.beta, st, mass_eff_kg), 0.0)
    return kn, st, gamman, gammat


def hertz_parameters_from_material(youngs_Pa, poisson, youngs_wall_Pa, poisson_wall, e, mass_kg, radius_m):
    """``k_H`` and the dashpot prefactor of LIGGGHTS' ``model hertz`` for a sphere on a wall.

    Parameters
    ----------
    youngs_Pa, poisson : array_like
        Sphere material (``youngsModulus``, ``poissonsRatio`` of its type).
    youngs_wall_Pa, poisson_wall : array_like
        Wall material (of the wall's type).
    e : array_like
        Requested ``coefficientRestitution`` of the pair (LIGGGHTS needs 0.05 < e <= 1).
    mass_kg, radius_m : array_like
        Sphere (``m* = m``, ``R* = r`` for a wall).

    Returns
    -------
    HertzParameters
        ``kn = k_H sqrt(delta) = 4/3 Y* sqrt(R* delta)`` and
        ``gamman = c delta^(1/4) = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* delta) m*)``.
    """
    y_eff = effective_youngs_modulus_Pa(youngs_Pa, poisson, youngs_wall_Pa, poisson_wall)
    beta = beta_from_restitution(e)
    sqrt_r = np.sqrt(np.asarray(radius_m, dtype=float))
    k = 4.0 / 3.0 * y_eff * sqrt_r
    c = hertz_damping(beta, 2.0 * y_eff * sqrt_r, mass_kg)
    return HertzParameters(youngs_effective_Pa=y_eff, beta=beta, k_N_per_m1_5=k, c=c)


def hertz_stiffness_parameters(kn_Pa, gamman_per_m_s, mass_kg, radius_m):
    """``(k_H, c)`` of LIGGGHTS' ``model hertz/stiffness`` from the deck's ``kn`` and ``gamman``.

    ``kn(delta) = kn sqrt(R* delta)`` and ``gamman(delta) = sqrt(R* delta) m* gamman``
    (``normal_model_hertz_stiffness.h``): ``k_H = kn sqrt(R*)``, ``c = gamman m* sqrt(R*)``.
    """
    sqrt_r = np.sqrt(np.asarray(radius_m, dtype=float))
    return np.asarray(kn_Pa, dtype=float) * sqrt_r, np.asarray(gamman_per_m_s, dtype=float) * mass_kg * sqrt_r


def hertz_contact_time_s(mass_kg, k_N_per_m1_5, impact_speed_m_per_s):
    """Undamped Hertz contact time ``t_c = 2.868 (4 m / (3 k_H))^(2/5) v0^(-1/5)`` (Johnson 1985, sec. 11.4).

    From ``t_c = 2 (x_max / v0) int_0^1 (1 - u^(5/2))^(-1/2) du`` with
    ``x_max = (5 m v0^2 / (4 k_H))^(2/5)``; with ``k_H = 4/3 Y* sqrt(R*)`` this is
    the textbook ``t_c = 2.868 (m*^2 / (R* Y*^2 v0))^(1/5)``.
    """
    m, k, v0 = (np.asarray(a, dtype=float) for a in (mass_kg, k_N_per_m1_5, impact_speed_m_per_s))
    # 2.868 (m^2 / (R Y*^2 v0))^(1/5) with Y* sqrt(R) = 3 k_H / 4
    return HERTZ_CONTACT_CONSTANT * (4.0 / 3.0 * m / k) ** 0.4 * v0 ** -0.2


class ElasticImpact(NamedTuple):
    """Peaks of an undamped Hertz impact (SI units, one element per case)."""

    contact_time_s: np.ndarray
    overlap_max_m: np.ndarray
    force_max_N: np.ndarray


def hertz_elastic_impact(mass_eff_kg, radius_eff_m, youngs_eff_Pa, impact_speed_m_per_s):
    """Contact duration, peak overlap and peak force of an elastic Hertz impact (Chung & Ooi's tests 1, 2).

    With ``F = k_H delta^(3/2)``, ``k_H = 4/3 Y* sqrt(R*)`` (Hertz 1882) and the
    relative approach speed ``v``, energy conservation
    ``m* v^2 / 2 = int_0^delta_max F = (2/5) k_H delta_max^(5/2)`` gives

        delta_max = (5 m* v^2 / (4 k_H))^(2/5) = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5),
        F_max = k_H delta_max^(3/2) = 4/3 Y* sqrt(R*) delta_max^(3/2),

    and ``dt = d delta / sqrt(v^2 - (4 k_H / (5 m*)) delta^(5/2))`` integrated over
    approach and restitution gives :func:`hertz_contact_time_s`,
    ``t_c = 2.868 (m*^2 / (R* Y*^2 v))^(1/5)`` (Johnson 1985, sec. 11.4).  For two
    spheres ``m* = m_i m_j / (m_i + m_j)``, ``R* = R_i R_j / (R_i + R_j)``,
    ``1/Y* = (1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j``; for a rigid plane ``m* = m``,
    ``R* = R``, ``Y* = Y / (1 - nu^2)``.
    """
    m, r, y, v = (np.asarray(a, dtype=float) for a in (mass_eff_kg, radius_eff_m, youngs_eff_Pa,
                                                        impact_speed_m_per_s))
    k = 4.0 / 3.0 * y * np.sqrt(r)
    overlap = (15.0 * m * v * v / (16.0 * y * np.sqrt(r))) ** 0.4
    return ElasticImpact(contact_time_s=hertz_contact_time_s(m, k, v), overlap_max_m=overlap,
                         force_max_N=k * overlap ** 1.5)


def overlap_scale_m(mass_kg, k_N_per_m1_5, impact_speed_m_per_s):
    """``X = (m v0^2 / k_H)^(2/5)``; the undamped peak overlap is ``(5/4)^(2/5) X``."""
    m, k, v0 = (np.asarray(a, dtype=float) for a in (mass_kg, k_N_per_m1_5, impact_speed_m_per_s))
    return (m * v0 * v0 / k) ** 0.4


def damping_group(mass_kg, k_N_per_m1_5, c, a, impact_speed_m_per_s):
    """The one group ``alpha = c X^(a - 1/4) / sqrt(m k_H)`` on which e depends (eq 2)."""
    m, k, c, a = (np.asarray(v, dtype=float) for v in (mass_kg, k_N_per_m1_5, c, a))
    x = overlap_scale_m(m, k, impact_speed_m_per_s)
    return c * x ** (a - 0.25) / np.sqrt(m * k)


def pi_hertz(c, density_kg_per_m3, diameter_m, k_N_per_m1_5, a, impact_speed_m_per_s):
    """Hertzian analogue of Lim's Pi (eq 3): ``c X^(a - 1/4) / sqrt(rho D^3 k_H)``.

    ``X`` is :func:`overlap_scale_m` with the sphere's mass ``rho pi D^3 / 6``;
    for ``model hertz`` (``a = 1/4``) it drops out and ``Pi_H = sqrt(pi/6) sqrt(5) |beta|``.
    """
    rho, d = np.asarray(density_kg_per_m3, dtype=float), np.asarray(diameter_m, dtype=float)
    m = rho * np.pi * d ** 3 / 6.0
    return damping_group(m, k_N_per_m1_5, c, a, impact_speed_m_per_s) * SQRT_PI_OVER_6


def restitution_hertz(alpha, a, *, gravity_group=0.0, limit_force=False, steps_per_contact=None):
    """Rebound e of eq (1) in scaled form, ``s'' = g' - s^(3/2) - alpha s^a s'``: converged
    (:mod:`mastercurve.physics.hertz_reference`), or by RK4 at ``steps_per_contact``.

    Parameters
    ----------
    alpha, a : array_like
        Damping group (eq 2) and its exponent (1/4 ``hertz``, 1/2 ``hertz/stiffness``).
    gravity_group : array_like
        ``g X / v0^2`` (0: no gravity during contact).
    limit_force : bool
        Contact ends where the force vanishes (``limitForce on``) instead of the overlap.
    steps_per_contact : float or None
        RK4 steps per undamped contact time; None (default): the converged rebound (error < 5e-9 in e).

    Returns
    -------
    numpy.ndarray
        e per case (0 if the sphere stays on the wall).
    """
    alpha, a, gg = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (alpha, a, gravity_group)))
    n = alpha.size
    tc = float(hertz_contact_time_s(1.0, 1.0, 1.0))
    law = HertzDamped.of(1.0, alpha.ravel(), a.ravel(), n)
    if steps_per_contact is None:
        r = hertz_rebound_converged(np.ones(n), law, 1.0, tc, gg.ravel(), limit_force)
        return r.e.reshape(alpha.shape)
    out = np.empty(n)
    for g in np.unique(gg):  # accurate_rebound takes one gravity
        sel = gg.ravel() == g
        r = accurate_rebound(np.ones(sel.sum()), law.take(sel), 1.0, tc / steps_per_contact, contact_time_s=tc,
                             gravity_m_per_s2=float(g), limit_force=limit_force)
        out[sel] = r.e
    return out.reshape(alpha.shape)


def restitution_model_hertz(e_requested, *, limit_force=False, steps_per_contact=None):
    """The e that LIGGGHTS' ``model hertz`` really gives (no gravity, dt -> 0) for a requested e.

    ``alpha = sqrt(5) |beta(e_requested)|`` in :func:`restitution_hertz`; no other
    parameter enters (eq 2).
    """
    alpha = math.sqrt(5.0) * np.abs(beta_from_restitution(e_requested))
    return restitution_hertz(alpha, TSUJI_EXPONENT, limit_force=limit_force, steps_per_contact=steps_per_contact)


def hertz_wall_force(overlap, vn, youngs_effective_Pa, beta, radius, mass):
    """``Fn`` of ``normal_model_hertz.h`` for a wall, operation for operation (before ``limitForce``).

    ``vn`` is LIGGGHTS' normal relative velocity (negative on approach).
    """
    kn, gamman, _ = hertz_kn_gamman(youngs_effective_Pa, beta, radius, mass, overlap)
    return spring_dashpot_force(kn, gamman, overlap, vn)


def hertz_stiffness_wall_force(overlap, vn, kn_Pa, gamman_per_m_s, radius, mass):
    """``Fn`` of ``normal_model_hertz_stiffness.h`` for a wall, operation for operation (before ``limitForce``)."""
    polyhertz = np.sqrt(radius * overlap)
    kn = polyhertz * kn_Pa
    gamman = polyhertz * mass * gamman_per_m_s
    return spring_dashpot_force(kn, gamman, overlap, vn)


_INVERSE_POINTS = 33  # candidates per k-section round of :func:`coefficient_restitution_for`
_INVERSE_ROUNDS = 3  # coarse bracket shrinks by 32^3 = 3e4
_INVERSE_COARSE_STEPS = 1000  # RK4 steps per contact of the coarse rounds when the reference is RK4 too (error
# ~0.018 / N = 2e-5); with the converged reference (the default) they take it as well: cheaper than RK4 at 1000
_INVERSE_REFINE_WIDTH = 2e-4  # half width in e_set of the final bracket at the reference steps (10x the coarse error)



def hertz_rebound(mass_kg, k_N_per_m1_5, c, a, impact_speed_m_per_s, gravity_m_per_s2=0.0, limit_force=False,
                  steps_per_contact=None):
    """Reference rebound of eq (1) in SI units (gravity towards the wall during contact): converged (None, the
    default: :mod:`mastercurve.physics.hertz_reference`, error in e < 5e-9), or by RK4 at ``steps_per_contact``.

    Returns the :class:`~mastercurve.physics.accurate.AccurateRebound` (``e``,
    ``overlap_max_m``, ``leaves``, ...) of every case.
    """
    m, k, c, a, v0 = (np.atleast_1d(np.asarray(x, dtype=float)) for x in (mass_kg, k_N_per_m1_5, c, a,
                                                                           impact_speed_m_per_s))
    m, k, c, a, v0 = np.broadcast_arrays(m, k, c, a, v0)
    tc = hertz_contact_time_s(m, k, v0)
    law = HertzDamped.of(k, c, a, m.size)
    if steps_per_contact is None:
        return hertz_rebound_converged(m, law, v0, tc, gravity_m_per_s2, limit_force)
    return accurate_rebound(m, law, v0, tc / steps_per_contact, contact_time_s=tc, gravity_m_per_s2=gravity_m_per_s2,
                            limit_force=limit_force)


def gravity_group(mass_kg, k_N_per_m1_5, impact_speed_m_per_s, gravity_m_per_s2):
    """``g X / v0^2``: the weight of gravity during a Hertz contact (0: none)."""
    v0 = np.asarray(impact_speed_m_per_s, dtype=float)
    return gravity_m_per_s2 * overlap_scale_m(mass_kg, k_N_per_m1_5, v0) / (v0 * v0)


def coefficient_restitution_for(e_target, gravity_group=0.0, *, limit_force=False, steps_per_contact=None):
    """The ``coefficientRestitution`` a ``model hertz`` deck must state so that the rebound is ``e_target``.

    Inverts the reference e of :func:`restitution_hertz` (``alpha = sqrt(5) |beta(e_set)|``,
    with gravity group ``g X / v0^2`` and the contact end of ``limitForce``) in
    ``e_set`` over LIGGGHTS' range ``(0.05, 1]``, by k-section (bisection with
    ``_INVERSE_POINTS - 1`` sub-intervals per round, the reference being increasing
    in ``e_set``), then three reference points around the result and linear
    interpolation: with the converged reference (``steps_per_contact`` None, the default)
    the round trip holds to 5.4e-10 (measured over e 0.1-0.97, gravity groups 0-1e-2, both
    criteria); with RK4 at ``steps_per_contact`` (coarse rounds at 1000 steps) to ~5e-7,
    below that reference's own 3e-6.

    Returns
    -------
    (e_set, reachable) : (float, bool)
        ``reachable`` False (``e_set`` NaN) if no ``e_set`` in range gives ``e_target``.
    """
    def e_of(e_set, steps):
        alpha = math.sqrt(5.0) * np.abs(beta_from_restitution(e_set))
        return restitution_hertz(alpha, TSUJI_EXPONENT, gravity_group=np.full(e_set.shape, float(gravity_group)),
                                 limit_force=limit_force, steps_per_contact=steps)

    lo, hi = MIN_COEFFICIENT_RESTITUTION * (1.0 + 1e-12), 1.0
    ends = e_of(np.array([lo, hi]), steps_per_contact)
    if not ends[0] <= e_target <= ends[1]:
        return math.nan, False
    for _ in range(_INVERSE_ROUNDS):  # coarse k-section
        grid = np.linspace(lo, hi, _INVERSE_POINTS)
        values = e_of(grid, None if steps_per_contact is None else _INVERSE_COARSE_STEPS)
        k = int(np.clip(np.searchsorted(values, e_target), 1, _INVERSE_POINTS - 1))
        lo, hi = grid[k - 1], grid[k]
    guess, width = 0.5 * (lo + hi), _INVERSE_REFINE_WIDTH
    while True:  # bracket at the reference steps, widened until it holds the target
        grid = np.clip(np.array([guess - width, guess, guess + width]), MIN_COEFFICIENT_RESTITUTION * (1.0 + 1e-12),
                       1.0)
        values = e_of(grid, steps_per_contact)
        if values[0] <= e_target <= values[-1] or width > 1.0:
            break
        width *= 10.0
    return float(np.interp(e_target, values, grid)), True


def linearised_at_peak(mass_kg, k_N_per_m1_5, c, a, impact_speed_m_per_s):
    """Stiffness ``dF/dx = 3/2 k_H sqrt(x)`` and dashpot ``c x^a`` of eq (1) at the undamped peak overlap.

    The peak overlap ``(5/4)^(2/5) X`` (:func:`overlap_scale_m`) is where the
    Hertz spring is stiffest, so the linear stability limit of LIGGGHTS' step
    (:mod:`mastercurve.physics.stability`) with these two values bounds the
    time step of the whole contact.
    """
    x = 1.25 ** 0.4 * overlap_scale_m(mass_kg, k_N_per_m1_5, impact_speed_m_per_s)
    k, c, a = (np.asarray(v, dtype=float) for v in (k_N_per_m1_5, c, a))
    return 1.5 * k * np.sqrt(x), c * x ** a
