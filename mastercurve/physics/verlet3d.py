"""NumPy replica of LIGGGHTS 3.8's 3-D granular contact with friction, vectorised over cases.

Two scenes, each an array of independent cases:

* a sphere on the primitive plane wall ``fix wall/gran ... primitive type W zplane 0.0``
  (:func:`wall_impact`), with any velocity and spin;
* two free spheres under ``pair_style gran`` (:func:`sphere_impact`).

Contact laws: any normal model that declares a :class:`NormalKernel` (its
``(kn, kt, gamman, gammat)`` once per contact or at every step from the
overlap; the registry's ``model hooke`` and ``model hertz``, material based:
Young's modulus, Poisson's ratio, coefficient of restitution per type pair,
their kernels in :mod:`mastercurve.physics.hooke` and
:mod:`mastercurve.physics.hertz`), with ``tangential history`` and
``coefficientFriction``, the switches ``tangential_damping``, ``limitForce``
and (``hooke`` only) ``ktToKnUser``.  This module has no table of models: the
caller passes the kernel the law declares (``ContactLaw.replica_3d.kernel`` in
:mod:`mastercurve.models`).
Every operation below is the one of the LIGGGHTS source, in its order, so the
same doubles go through the same IEEE operations and the final velocities and
spins agree with LIGGGHTS to the last bit (``tests/e2e/test_verlet3d.py``).

Sources (LIGGGHTS-PUBLIC tag ``3.8.0``, which Debian's 3.8.0 is built from; the
files below are unchanged up to the repository's HEAD 3d5c00f of 2024):

* ``fix_nve_sphere.cpp:163-182`` (initial_integrate): ``v += dtfm f``,
  ``x += dtv v``, ``omega += dtirotate torque`` with ``dtfm = dtf / m``,
  ``dtf = 0.5 dt`` (``fix_nve.cpp:85-86``), ``dtirotate = (dtf / 0.4) / (r r m)``
  (``INERTIA 0.4``, line 68); ``:231-245`` (final_integrate) the same kicks
  without the drift.  Forces of a step therefore see the half-step v and omega.
* ``setup`` evaluates the forces once before the first step with
  ``shearupdate = 0`` (``fix_wall_gran.cpp:740``, ``pair_gran.cpp:667``): no
  history increment then.
* plane wall: ``primitive_wall_definitions.h:133-141`` (gap ``z - 0 - r`` above,
  ``0 - z - r`` below the plane, ``delta = 0 - z``), ``fix_wall_gran.cpp:1062-1151``
  (contact while ``gap <= 0``), ``fix_wall_gran_base.h:177-291`` (``r = radi - deltan``,
  ``rinv = 1/r``, ``en = delta rinv``, ``meff = m``).  The source zeroes the
  contact history on every step out of contact (``fix_wall_gran.cpp:1145-1151``),
  but the Debian binary does not: a sphere that leaves the plane and lands again
  starts its second contact from the spring (and the rolling torque) its first
  one ended with.  Measured on a sphere that hops once (a flight of 2146 steps,
  gap below 6 um): a replica that zeroes the history differs from LIGGGHTS from
  the first step of the second contact (``fx`` 1.13e-6 against 3.17e-6 N); one
  that keeps it is bit-identical over 20,000 steps
  (``tests/e2e/test_rolling_liggghts.py``).  The replica keeps it.
* sphere pair: ``pair_gran_base.h:279-429`` (``delta = x_i - x_j``, contact while
  ``rsq < radsum^2``, ``r = sqrt(rsq)``, ``en = delta / r``,
  ``meff = mi mj / (mi + mj)``; ``f += 1.0 dF``).  With the default
  ``contact_distance_factor`` 1 the branch that calls ``surfacesClose``
  (``:414``) is never taken, so a pair's shear history is *not* zeroed when the
  contact ends; it goes only when the neighbour list is rebuilt
  (``fix_contact_history.cpp:348-351`` keeps flagged pairs).  For one impact this
  changes nothing (no force acts after separation); on a second contact of the
  same pair before a rebuild LIGGGHTS would start from the stale spring.
  The replica zeroes it at separation (documented difference; it never enters
  the single-impact cases it is verified on).
* relative velocity at the contact: ``surface_model_default.h:150-203``
  (``vn = vr.en``, ``vt = vr - vn en``, lever arm ``cr = r_i - deltan/2``,
  ``wr = (cr_i w_i + cr_j w_j) / r``, ``vtr = vt - delta x wr``); for the wall
  ``cr`` uses the overlap as passed in and the normal model the overlap
  recomputed as ``radi - r`` (line 167 vs 176).
* ``model hooke``: ``normal_model_hooke.h:269-298``:
  ``kn = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5)`` (``V`` is
  ``characteristicVelocity``), ``kt = kn`` or ``kt = 0.285714286 kn`` with
  ``ktToKnUser on`` (the literal of line 271, not the double nearest 2/7),
  ``gamman = sqrt(4 m* kn ln^2 e / (ln^2 e + pi^2))``, ``gammat = gamman`` or
  0 (``tangential_damping off``), ``Fn = kn deltan - gamman vn``, clipped at 0
  with ``limitForce on``.
* ``model hertz``: ``normal_model_hertz.h:221-263``: with ``s = sqrt(R* deltan)``,
  ``kn = 4/3 Y* s``, ``kt = 8 G* s``, ``gamman = -2 sqrt(5/6) beta sqrt(2 Y* s m*)``,
  ``gammat = -2 sqrt(5/6) beta sqrt(8 G* s m*)`` (or 0), ``beta = ln e / sqrt(ln^2 e + pi^2)``.
* ``1/Y* = (1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j``,
  ``1/G* = 2 (2 - nu_i)(1 + nu_i)/Y_i + 2 (2 - nu_j)(1 + nu_j)/Y_j``
  (``global_properties.cpp:432, 463``), ``ln e`` (``:516``), ``beta`` (``:539``).
* ``tangential history``: ``tangential_model_history.h:147-262``: the spring
  ``s += vtr dt`` and ``s -= (s.en) en`` (only when ``shearupdate``);
  ``Ft = -kt s``; if ``kt |s| > mu |Fn|`` the force is scaled to ``mu |Fn|``
  and the spring reset to ``s = -Ft / kt`` (slip), else ``Ft -= gammat vtr``
  (stick: the damping is added *after* the Coulomb check); torque
  ``-cr_i (en x Ft)`` on i, ``-cr_j (en x Ft)`` on j; ``Ft`` on i, ``-Ft`` on j.
* cohesion (``MaterialCoefficients.cohesion``, a :class:`mastercurve.physics.cohesion.Cohesion3D`): its
  force is added after the normal model's and before the tangential one's (``contact_models.h:228-238``);
  the Coulomb cap sees it only with ``tangential_reduce on``; the models acting across a gap add their
  ``surfacesClose`` force in the pair's ``rsq < cdf^2 radsum^2`` window (``pair_gran_base.h:414``); on a
  primitive wall Debian's binary applies none (docs/cohesion.md).
* ``force_update`` sums the normal and then the tangential force into
  ``delta_F`` (zeroed per contact) and adds it to ``f`` (zeroed per step); a
  ``fix gravity`` after the wall adds ``m (-g)`` to ``f_z``.

The rigid plane: LIGGGHTS has no infinite modulus; the wall is an atom type
with its own ``youngsModulus`` and ``poissonsRatio``.  A wall modulus of 1e30
Pa makes ``(1 - nu_w^2)/Y_w`` smaller than half an ulp of the sphere's term for
any sphere below 1e13 Pa, so ``Y*`` and ``G*`` are those of a rigid plane to the
last bit (:data:`RIGID_WALL_YOUNGS_PA`); such moduli need ``hard_particles yes``
(``global_properties.cpp:368-371``: 1e9 Pa is the SI limit otherwise).

Diagnostics returned per case (:class:`ImpactState`): contact steps, slip
steps, stick steps with ``|Ft| > mu |Fn|`` (damping beyond the Coulomb
limit, behaviour (a) of issue 14), the tangential impulse of steps with an
attractive ``Fn`` (behaviour (b)) and the largest ``|Ft| / (mu |Fn|)``.

Options that switch one LIGGGHTS behaviour to the textbook one (for
measuring what each behaviour does, never to model LIGGGHTS):
``"cap_after_damping"`` caps ``|Ft|`` at ``mu |Fn|`` after the damping,
``"no_friction_when_attractive"`` uses ``mu max(Fn, 0)`` as the Coulomb limit,
``"incremental_stiffness"`` integrates ``dFt = -kt(deltan) ds`` instead of
``Ft = -kt(deltan) s`` (Mindlin-Deresiewicz style, as Thornton's and Di Renzo
& Di Maio's incremental Hertz-Mindlin schemes).

References
----------
Chung, Y. C., Ooi, J. Y. (2011). Benchmark tests for verifying discrete element
    modelling codes at particle impact level. Granular Matter 13, 643-656.
Di Renzo, A., Di Maio, F. P. (2004). Comparison of contact-force models for the
    simulation of collisions in DEM-based granular flow codes. Chem. Eng. Sci. 59, 525-541.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import verlet3d_lanes as lanes
from .cohesion import scalar_cohesion
from .rolling import RollingCoefficients, RollingContact
from .effective import beta_of_log_restitution, effective_shear_modulus_Pa, effective_youngs_modulus_Pa, log_restitution
from .normal_force import spring_dashpot_force

INERTIA = 0.4  # fix_nve_sphere.cpp:68, moment of inertia prefactor of a sphere
RIGID_WALL_YOUNGS_PA = 1.0e30  # wall modulus that leaves Y* and G* of spheres below 1e13 Pa bit-identical to rigid
TEXTBOOK_OPTIONS = frozenset({"cap_after_damping", "no_friction_when_attractive", "incremental_stiffness"})
_CHUNK_STEPS = 256  # steps between compactions of finished cases
_FLIGHT_BUDGET = 500_000  # doubles per array of a free-flight jump (_fly)


class NormalKernel(NamedTuple):
    """How a normal model forms ``(kn, kt, gamman, gammat)``: once per contact (``constant(material, reff,
    meff)``) or at every step from the overlap (``at_overlap(material, reff, meff, deltan)``), shape ``(n,)``.

    ``name`` is LIGGGHTS' model name.  The force is then ``Fn = kn deltan - gamman vn``
    (:func:`~mastercurve.physics.normal_force.spring_dashpot_force`).
    """

    name: str
    constant: object = None
    at_overlap: object = None

    def __str__(self):
        return self.name


class MaterialCoefficients(NamedTuple):
    """Per-case coefficients LIGGGHTS derives from the materials (SI units, shape ``(n,)``).

    ``youngs_eff_Pa`` is ``Y*``, ``shear_eff_Pa`` is ``G*``, ``log_restitution``
    is ``ln e`` (``coeffRestLog``), ``beta`` is ``betaeff``, ``friction`` is
    ``mu``, ``char_vel_m_per_s`` is ``characteristicVelocity`` (``hooke`` only);
    ``kt_to_kn``, ``tangential_damping``, ``limit_force`` are booleans.
    ``kernel`` is the :class:`NormalKernel` of the normal model of all cases.
    """

    kernel: NormalKernel
    youngs_eff_Pa: np.ndarray
    shear_eff_Pa: np.ndarray
    log_restitution: np.ndarray
    beta: np.ndarray
    friction: np.ndarray
    char_vel_m_per_s: np.ndarray
    kt_to_kn: np.ndarray
    tangential_damping: np.ndarray
    limit_force: np.ndarray
    cohesion: object = None  # a physics.cohesion.Cohesion3D (its kernel, parameters, bridge history), or None

    def take(self, index):
        """The coefficients of the cases ``index``."""
        coh = None if self.cohesion is None else self.cohesion.take(index)
        return MaterialCoefficients(self.kernel, *(a[index] for a in self[1:-1]), coh)


class ImpactState(NamedTuple):
    """State of one sphere after the last step, plus contact diagnostics (shapes ``(n, 3)`` and ``(n,)``).

    ``x_m``, ``v_m_per_s``, ``omega_rad_per_s``: position, velocity, angular
    velocity.  ``shear_m``: the spring of the contact (zero after it ended).
    ``contact_steps``, ``slip_steps``: steps with a contact force and steps in
    which the Coulomb cap acted.  ``stick_over_limit_steps``: stick steps with
    ``|Ft| > mu |Fn|`` (the damping added after the check).  ``ratio_max``:
    largest ``|Ft| / (mu |Fn|)`` in any contact step.
    ``attractive_impulse_N_s``: ``sum dt |Ft|`` over steps with ``Fn < 0``.
    ``series_x_m``, ``series_f_N``, ``series_v_m_per_s``, ``series_omega_rad_per_s``
    (``record=True`` only): what ``dump ... every record_every steps`` shows at the end of
    step k = 0 (setup), every, 2 every, ... n: ``x`` after the drift, the force ``f`` computed
    there, ``v`` and ``omega`` after the final kick (NaN after a case's last step).
    ``bridge``: the cohesion model's bridge history (``contflag``) after the last step (None without one).
    """

    x_m: np.ndarray
    v_m_per_s: np.ndarray
    omega_rad_per_s: np.ndarray
    shear_m: np.ndarray
    contact_steps: np.ndarray
    slip_steps: np.ndarray
    stick_over_limit_steps: np.ndarray
    ratio_max: np.ndarray
    attractive_impulse_N_s: np.ndarray
    series_x_m: np.ndarray | None = None  # with record=True: position after the drift of steps 0..n, (n+1, cases, 3)
    series_f_N: np.ndarray | None = None  # and the force of those steps (step 0: setup), as a dump at every step
    series_v_m_per_s: np.ndarray | None = None  # and the velocity and spin at the end of those steps
    series_omega_rad_per_s: np.ndarray | None = None
    bridge: np.ndarray | None = None  # with a cohesion model: its bridge history after the last step, (cases,)


def _arr(value, n):
    """``value`` as a float array of shape ``(n,)``."""
    return np.broadcast_to(np.asarray(value, dtype=float), (n,)).astype(float)


def material_coefficients(kernel, youngs_i, poisson_i, youngs_j, poisson_j, restitution, friction, *,
                          char_vel_m_per_s=1.0, kt_to_kn=False, tangential_damping=True, limit_force=False):
    """The :class:`MaterialCoefficients` LIGGGHTS builds from a deck's materials, one element per case.

    Parameters
    ----------
    kernel : NormalKernel
        The normal model's kernel (``ContactLaw.replica_3d.kernel`` of the registry: ``model hooke``, ``model hertz``).
    youngs_i, poisson_i, youngs_j, poisson_j : array_like, shape (n,)
        ``youngsModulus`` (Pa) and ``poissonsRatio`` of the two atom types
        (for a wall: the wall's type, e.g. :data:`RIGID_WALL_YOUNGS_PA`).
    restitution, friction : array_like, shape (n,)
        ``coefficientRestitution`` (0.05 < e <= 1) and ``coefficientFriction`` of the type pair.
    char_vel_m_per_s : array_like
        ``characteristicVelocity`` (``hooke`` only; LIGGGHTS needs >= 1e-2 m/s in SI).
    kt_to_kn, tangential_damping, limit_force : bool or array_like of bool
        The model switches ``ktToKnUser`` (``hooke`` only), ``tangential_damping``, ``limitForce``.
    """
    if not isinstance(kernel, NormalKernel):
        raise TypeError(f"kernel {kernel!r}: a NormalKernel (the ContactLaw.replica_3d.kernel of a normal law)")
    y = effective_youngs_modulus_Pa(youngs_i, poisson_i, youngs_j, poisson_j)
    n = np.broadcast_shapes(y.shape, np.shape(restitution), np.shape(friction), np.shape(char_vel_m_per_s),
                            np.shape(kt_to_kn), np.shape(tangential_damping), np.shape(limit_force))
    shape = n if n else (1,)
    log_e = log_restitution(np.broadcast_to(restitution, shape))
    beta = beta_of_log_restitution(log_e)
    g = effective_shear_modulus_Pa(youngs_i, poisson_i, youngs_j, poisson_j)
    return MaterialCoefficients(kernel, np.broadcast_to(y, shape).astype(float),
                                np.broadcast_to(g, shape).astype(float), log_e, beta,
                                np.broadcast_to(np.asarray(friction, float), shape).astype(float),
                                np.broadcast_to(np.asarray(char_vel_m_per_s, float), shape).astype(float),
                                np.broadcast_to(np.asarray(kt_to_kn, bool), shape).copy(),
                                np.broadcast_to(np.asarray(tangential_damping, bool), shape).copy(),
                                np.broadcast_to(np.asarray(limit_force, bool), shape).copy())


def _cross_sub(vt, d, wr):
    """``vt - (d x wr)`` written as ``surface_model_default.h:192-194``."""
    out = np.empty_like(vt)
    out[:, 0] = vt[:, 0] - (d[:, 2] * wr[:, 1] - d[:, 1] * wr[:, 2])
    out[:, 1] = vt[:, 1] - (d[:, 0] * wr[:, 2] - d[:, 2] * wr[:, 0])
    out[:, 2] = vt[:, 2] - (d[:, 1] * wr[:, 0] - d[:, 0] * wr[:, 1])
    return out


def _dot(a, b):
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


class _Diag:
    """Running diagnostics of the alive cases."""

    def __init__(self, n):
        self.contact = np.zeros(n, dtype=np.int64)
        self.slip = np.zeros(n, dtype=np.int64)
        self.over = np.zeros(n, dtype=np.int64)
        self.ratio = np.zeros(n)
        self.attractive = np.zeros(n)
        self.kt_prev = np.zeros(n)  # only for the "incremental_stiffness" option

    def take(self, keep):
        d = _Diag(0)
        d.contact, d.slip, d.over, d.ratio, d.attractive, d.kt_prev = (a[keep] for a in (
            self.contact, self.slip, self.over, self.ratio, self.attractive, self.kt_prev))
        return d


class _Rolling:
    """The rolling model of the alive cases: its coefficients, the torque history, the bodies' masses and radii."""

    def __init__(self, coeffs, is_wall, mass_i, radius_i, mass_j=None, radius_j=None, history=None):
        if not isinstance(coeffs, RollingCoefficients):
            raise TypeError(f"rolling {coeffs!r}: a RollingCoefficients (a rolling_friction model's replica_law)")
        self.coeffs, self.is_wall = coeffs, is_wall
        self.mass_i, self.radius_i, self.mass_j, self.radius_j = mass_i, radius_i, mass_j, radius_j
        self.history = np.zeros((mass_i.size, 3)) if history is None else history

    def take(self, keep):
        pick = (lambda a: None if a is None else a[keep])
        return _Rolling(self.coeffs.take(keep), self.is_wall, pick(self.mass_i), pick(self.radius_i),
                        pick(self.mass_j), pick(self.radius_j), self.history[keep])

    def torque(self, touch, wr, wi, wj, en, kn, kt, fn, deltan, reff, dt, shearupdate):
        """The model's torque ``M`` of the touching cases (zero elsewhere; out of contact a wall keeps its history,
        a pair's is zeroed)."""
        wr_roll = wr if self.is_wall else wi - wj  # surface wr on a wall; omega_i - omega_j for a pair
        ctx = RollingContact(self.is_wall, wr_roll, en, kn, kt, fn, deltan, reff, self.mass_i, self.radius_i,
                             self.mass_j, self.radius_j, dt, shearupdate)
        keep = self.history.copy()
        m = self.coeffs.kernel(self.coeffs, ctx, self.history)
        # out of contact: a wall keeps its history (as the tangential spring, see the module docstring), a pair's
        # is zeroed
        self.history[...] = np.where(touch[:, None], self.history, keep if self.is_wall else 0.0)
        return np.where(touch[:, None], m, 0.0)


def _constants(law, reff, meff):
    """The per-contact coefficients of a normal model that has them (None: formed at every step)."""
    return None if law.kernel.constant is None else law.kernel.constant(law, reff, meff)


def _normal_model(law, consts, reff, meff, deltan_n, vn):
    """``(kn, kt, gammat, Fn)`` of the normal model at the overlap ``deltan_n`` (its constant coefficients
    ``consts``, or those at the overlap), ``Fn`` with ``limitForce``."""
    if consts is not None:
        kn, kt, gamman, gammat = consts
    else:
        kn, kt, gamman, gammat = law.kernel.at_overlap(law, reff, meff, deltan_n)
    fn = spring_dashpot_force(kn, gamman, deltan_n, vn)
    return kn, kt, gammat, np.where(law.limit_force & (fn < 0.0), 0.0, fn)


def _contact(law, consts, touch, deltan_n, cri, crj, en, d, rinv, vr, wi, wj, shear, reff, meff, shearupdate,
             dt, textbook, diag, geometry=None, rolling=None):
    """Normal and tangential force of the touching cases (``surface_model_default.h``, normal model, the
    cohesion model if the law has one, ``tangential_model_history.h``), then the rolling model's torque if
    ``rolling`` is a :class:`_Rolling` (LIGGGHTS' slot order, ``contact_models.h:228-237``).
    Returns ``(Fvec, torque_i, torque_j)`` of shape ``(n, 3)`` and updates ``shear`` (and the rolling history)
    in place.  ``crj`` is None for the wall.  ``deltan_n`` is the overlap the normal model sees."""
    if APART_SHORTCUT and rolling is None and not textbook and not touch.any():
        return _contact_apart(cri, crj, en, shear, shearupdate, diag)
    shear_in = shear.copy() if crj is None else None  # a wall keeps its history out of contact
    vn = _dot(vr, en)
    vt = vr - vn[:, None] * en
    if crj is None:
        wr = (cri[:, None] * wi) * rinv[:, None]
    else:
        wr = (cri[:, None] * wi + crj[:, None] * wj) * rinv[:, None]
    vtr = _cross_sub(vt, d, wr)
    kn, kt, gammat, fn = _normal_model(law, consts, reff, meff, deltan_n, vn)
    fn_cap, coh = fn, None
    if law.cohesion is not None:  # cohesion after the normal model (contact_models.h:233): physics.cohesion
        fn_cap, *coh = law.cohesion.touching(geometry._replace(vn=vn), fn, en, vtr, touch, cri, crj)
    mu = law.friction
    if shearupdate and "incremental_stiffness" in textbook and diag is not None:
        # textbook: dFt = -kt(deltan) ds, so the stored force kt_prev s is kept as kt s before the increment
        with np.errstate(invalid="ignore", divide="ignore"):
            scale = np.where((diag.kt_prev > 0.0) & (kt > 0.0), diag.kt_prev / kt, 1.0)
        shear *= scale[:, None]
        diag.kt_prev = np.where(touch, kt, 0.0)
    limit = mu * np.abs(fn_cap)
    if "no_friction_when_attractive" in textbook:
        limit = mu * np.maximum(fn, 0.0)
    spring, ft, ft_slip, slip = _history_spring(shear, vtr, en, kt, limit, touch, dt, shearupdate, _dot,
                                                lambda a: a[:, None])
    ft_stick = ft - gammat[:, None] * vtr
    if "cap_after_damping" in textbook:
        mag = np.sqrt(_dot(ft_stick, ft_stick))
        with np.errstate(invalid="ignore", divide="ignore"):
            scale = np.where(mag > limit, limit / mag, 1.0)
        ft_stick = ft_stick * scale[:, None]
    ft = np.where(slip[:, None], ft_slip, ft_stick)
    ft = np.where(touch[:, None], ft, 0.0)
    fn = np.where(touch, fn, 0.0)
    torque_i, torque_j = _tangential_torques(en, ft, cri, crj)
    force = (0.0 + fn[:, None] * en) + ft  # delta_F: memset 0, += Fn en (normal model), += Ft (tangential)
    if coh is not None:  # delta_F: memset 0, += Fn en, += the cohesion force, += Ft; its torque before Ft's
        force = ((0.0 + fn[:, None] * en) + np.where(touch[:, None], coh[0], 0.0)) + ft
        torque_i, torque_j = _with_torque(torque_i, coh[1], touch), _with_torque(torque_j, coh[2], touch)
    if rolling is not None:  # contact_models.h:236, after the tangential model; delta_torque -= M on i, += M on j
        # the cap reads sidata.Fn: the normal force as the cohesion model left it (tangential_reduce)
        fn_roll = np.where(touch, fn_cap, 0.0)
        m = rolling.torque(touch, wr, wi, wj, en, kn, kt, fn_roll, deltan_n, reff, dt, shearupdate)
        torque_i = torque_i - m
        torque_j = None if crj is None else torque_j + m
    if shearupdate and diag is not None:
        ftmag = np.sqrt(_dot(ft, ft))
        diag.contact += touch
        diag.slip += slip
        with np.errstate(invalid="ignore", divide="ignore"):
            r = np.where(touch & (limit > 0.0), ftmag / limit, np.where(touch & (ftmag > 0.0), np.inf, 0.0))
        diag.over += touch & ~slip & (ftmag > limit)
        np.maximum(diag.ratio, r, out=diag.ratio)
        diag.attractive += np.where(touch & (fn < 0.0), ftmag * dt, 0.0)
    # out of contact: a wall's history is kept as it was, a pair's zeroed (LIGGGHTS keeps it until a rebuild)
    shear[...] = np.where(touch[:, None], spring, 0.0 if shear_in is None else shear_in)
    return force, torque_i, torque_j


def _history_spring(shear, vtr, en, kt, limit, touch, dt, shearupdate, dot, col):
    """``tangential_model_history.h`` on the history ``shear``: ``(shear after the step, the spring's force
    -kt s, that force capped at the Coulomb ``limit``, slip)``.  The vectors are ``(n, 3)`` arrays (``dot`` the
    row-wise dot product, ``col`` a per-case factor as a column: :func:`_contact`) or their ``x`` components
    alone on a line (``dot`` a product, ``col`` the factor itself: :func:`_pair_forces_on_line`)."""
    if shearupdate:
        shear = shear + vtr * col(dt)
        rsht = dot(shear, en)
        shear = shear - col(rsht) * en
    shrmag = np.sqrt(dot(shear, shear))
    ft = -(col(kt) * shear)
    ft_shear = kt * shrmag
    slip = (ft_shear > limit) & touch
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(shrmag != 0.0, limit / ft_shear, 0.0)
    ft_slip = np.where(col(shrmag != 0.0), ft * col(ratio), 0.0)
    if shearupdate:
        with np.errstate(invalid="ignore", divide="ignore"):
            reset = -ft_slip / col(kt)
        shear = np.where(col(slip), reset, shear)
    return shear, ft, ft_slip, slip


APART_SHORTCUT = True  # _contact with no case touching: its outputs without its operations (_contact_apart)


def _contact_apart(cri, crj, en, shear, shearupdate, diag):
    """What :func:`_contact` gives and does when no case touches (no rolling model, no textbook option): a
    capillary bridge's stretch is hundreds of such steps.  Every force, torque and history there passes through
    ``np.where(touch, ..., 0.0)``: ``fn = ft = +0.0``, so the force is ``(0.0 + 0.0 en) + 0.0`` (the cohesion
    model's term is a third ``+ 0.0``), the torques ``-cr (en x 0.0)`` (their zeros' signs follow ``en``), a
    pair's spring is zeroed and a wall's kept; the cohesion model leaves the bridge history as it is
    (``Cohesion3D.touching``), and the diagnostics take a ``+ 0`` (``ratio`` the maximum with 0.0)."""
    force = (0.0 + 0.0 * en) + 0.0
    torque_i, torque_j = _tangential_torques(en, np.zeros_like(en), cri, crj)
    if crj is not None:
        shear[...] = 0.0
    if shearupdate and diag is not None:
        np.maximum(diag.ratio, 0.0, out=diag.ratio)
        diag.attractive += 0.0
    return force, torque_i, torque_j


def _tangential_torques(en, ft, cri, crj):
    """``(torque_i, torque_j)`` of the tangential force ``ft``: ``-cr (en x ft)`` on each sphere (``crj`` None: a
    wall, no ``torque_j``)."""
    tor = np.empty_like(ft)
    tor[:, 0] = en[:, 1] * ft[:, 2] - en[:, 2] * ft[:, 1]
    tor[:, 1] = en[:, 2] * ft[:, 0] - en[:, 0] * ft[:, 2]
    tor[:, 2] = en[:, 0] * ft[:, 1] - en[:, 1] * ft[:, 0]
    return -cri[:, None] * tor, None if crj is None else -crj[:, None] * tor


def _with_torque(torque, coh_torque, touch):
    """``delta_torque``: the cohesion model's torque (None: none) first, then the tangential model's."""
    if torque is None or coh_torque is None:
        return torque
    return np.where(touch[:, None], (0.0 + coh_torque) + torque, torque)


def _wall_forces(law, consts, x, v, w, shear, radius, mass, shearupdate, dt, textbook, diag, rolling=None):
    """Force and torque of the plane ``z = 0`` on each sphere (``fix_wall_gran.cpp:1062-1151``)."""
    pz = x[:, 2]
    above = pz > 0.0
    gap = np.where(above, pz - 0.0 - radius, 0.0 - pz - radius)  # primitive_wall_definitions.h:135-140
    touch = gap <= 0.0
    deltan = -gap  # fix_wall_gran.cpp:1131
    d = np.zeros_like(x)
    d[:, 0] = -0.0
    d[:, 1] = -0.0
    d[:, 2] = -(0.0 - pz)  # :1132-1134, delta = param - pos negated
    r = radius - deltan  # fix_wall_gran_base.h:181
    with np.errstate(divide="ignore"):
        rinv = 1.0 / r
    en = d * rinv[:, None]
    deltan_n = radius - r  # surface_model_default.h:167 (radsum = radi), what the normal model sees
    cr = radius - 0.5 * deltan  # :176, with the overlap as passed in
    vr = v - 0.0  # v_wall = 0
    geometry = _cohesion_geometry(law, True, radius, np.zeros_like(radius), radius, r)
    force, torque, _ = _contact(law, consts, touch, np.where(touch, deltan_n, 0.0), cr, None, en, d, rinv, vr, w,
                                None, shear, radius, mass, shearupdate, dt, textbook, diag, geometry,
                                rolling)
    if law.cohesion is not None:  # surfacesClose: gap inside (cdf - 1) R (fix_wall_gran.cpp:1066)
        window = law.cohesion.close_window(gap, radius)
        f_close, t_close, _ = law.cohesion.close(geometry, en, d, rinv, vr, w, None, window, touch, True)
        force = np.where(window[:, None], 0.0 + f_close, force)
        torque = np.where(window[:, None], 0.0 + t_close, torque)
    return force, torque


def _cohesion_geometry(law, wall, radius_i, radius_j, radsum, r):
    """What the cohesion model sees of the contacts (``physics.cohesion.Contact``; vn is set where used)."""
    if law.cohesion is None:
        return None
    from .cohesion import Contact
    return Contact(wall, radius_i, radius_j, radsum, r, np.zeros_like(r))


def _every(record_every):
    every = int(record_every)
    if every < 1 or every != record_every:
        raise ValueError(f"record_every = {record_every!r}: must be an integer >= 1")
    return every


def _cases_of(rolling, n):
    """``rolling``'s coefficients for ``n`` cases (one set broadcast, or one per case)."""
    size = np.asarray(rolling.friction).size
    if size == n:
        return rolling.take(np.arange(n))
    if size == 1:
        return rolling.take(np.zeros(n, dtype=int))
    raise ValueError(f"rolling coefficients for {size} cases, the run has {n}")


def _cases(n_steps, n):
    steps = np.broadcast_to(np.asarray(n_steps, dtype=np.int64), (n,)).copy()
    if (steps < 0).any():
        raise ValueError("n_steps must be >= 0")
    return steps


def _textbook_options(textbook):
    """``textbook`` as a frozenset, checked against ``TEXTBOOK_OPTIONS``."""
    textbook = frozenset(textbook)
    if not textbook <= TEXTBOOK_OPTIONS:
        raise ValueError(f"unknown textbook options {sorted(textbook - TEXTBOOK_OPTIONS)}")
    return textbook


def wall_impact(law, radius_m, mass_kg, x0_m, v0_m_per_s, omega0_rad_per_s, dt_s, n_steps, *,
                gravity_m_per_s2=0.0, gravity_direction=(0.0, 0.0, -1.0), rolling=None, textbook=(), record=False,
                record_every=1):
    """Run ``fix nve/sphere`` with ``fix wall/gran ... primitive zplane 0.0`` for every case at once.

    Parameters
    ----------
    law : MaterialCoefficients
        From :func:`material_coefficients` with the sphere's and the wall's materials, shape ``(n,)``.
    radius_m, mass_kg : array_like, shape (n,)
        Sphere radius and mass (``set density``: :func:`mastercurve.physics.linear.sphere_mass_kg`).
    x0_m, v0_m_per_s, omega0_rad_per_s : array_like, shape (n, 3)
        Start position (``z > 0``: above the plane), velocity and angular velocity.
    dt_s : float or array_like, shape (n,)
    n_steps : int or array_like of int, shape (n,)
        Steps of each case, as its LIGGGHTS ``run``.
    gravity_m_per_s2 : float or array_like, shape (n,)
        ``fix gravity g vector ...`` after the wall (0: none).
    gravity_direction : 3 floats, or shape (n, 3)
        Its ``vector`` (default ``0 0 -1``; tilted for a slope), normalised as LIGGGHTS does.
    rolling : RollingCoefficients or None
        The ``rolling_friction`` model of the wall contact (a rolling model's ``replica_law``), or none.
    textbook : iterable of str
        Options of :data:`TEXTBOOK_OPTIONS` (default none: LIGGGHTS as it is).
    record : bool
        Also return the time series of position, force, velocity and spin (``ImpactState.series_*``),
    record_every : int
        every that many steps (step 0 included).

    Returns
    -------
    ImpactState
    """
    textbook = _textbook_options(textbook)
    x = np.array(x0_m, dtype=float, ndmin=2)
    n = x.shape[0]
    v = np.array(np.broadcast_to(v0_m_per_s, (n, 3)), dtype=float)
    w = np.array(np.broadcast_to(omega0_rad_per_s, (n, 3)), dtype=float)
    r = _arr(radius_m, n).copy()
    m = _arr(mass_kg, n).copy()
    dt = _arr(dt_s, n).copy()
    steps = _cases(n_steps, n)
    lw = law.take(np.arange(n)) if law.youngs_eff_Pa.shape[0] == n else law.take(np.zeros(n, dtype=int))
    consts = _constants(lw, r, m)
    g = gravity_acceleration(gravity_m_per_s2, gravity_direction)
    every = _every(record_every)
    roll_cases = None if rolling is None else _cases_of(rolling, n)
    if (not textbook and lw.cohesion is None and n <= lanes.LANES_MAX_CASES
            and (consts is not None or lw.kernel.at_overlap in lanes.SCALAR_AT_OVERLAP)
            and (rolling is None or roll_cases.kernel in lanes.ROLLING_KERNELS)):
        return _wall_lanes(lw, consts, x, v, w, r, m, dt, steps, g, roll_cases, every if record else None)
    roll = None if rolling is None else _Rolling(roll_cases, True, m, r)
    return _run([x], [v], [w], [r], [m], dt, steps, lw, consts, g, textbook, pair=False, record=record,
                rolling=roll, every=_every(record_every))


def _wall_lanes(law, consts, x, v, w, r, m, dt, steps, g, rolling=None, every=None):
    """:func:`wall_impact` of a few cases without cohesion or textbook options, case by case in Python floats
    (:mod:`mastercurve.physics.verlet3d_lanes`: the same doubles as :func:`_run`); ``rolling``: the cases'
    :class:`~mastercurve.physics.rolling.RollingCoefficients` or None; ``every``: record the series (None: not)."""
    n = steps.size
    models = [None] * n
    if rolling is not None:
        name = lanes.ROLLING_KERNELS[rolling.kernel]
        models = list(zip([name] * n, *(np.broadcast_to(np.asarray(a, dtype=float if k < 3 else bool), (n,)).tolist()
                                        for k, a in enumerate((rolling.friction, rolling.viscous_damping,
                                                               rolling.stiffness, rolling.torsion_torque)))))
    gravity = None if g is None else [np.broadcast_to(np.asarray(c, dtype=float), (n,)).tolist() for c in g]
    consts_l = None if consts is None else [np.broadcast_to(c, (n,)).tolist() for c in consts]
    at_overlap = None if consts is not None else lanes.SCALAR_AT_OVERLAP[law.kernel.at_overlap]
    material = list(zip(law.youngs_eff_Pa.tolist(), law.shear_eff_Pa.tolist(), law.beta.tolist(),
                        law.tangential_damping.tolist()))
    cases = [lanes.wall_case(r[i].item(), m[i].item(), x[i].tolist(), v[i].tolist(), w[i].tolist(), dt[i].item(),
                             int(steps[i]), None if consts_l is None else tuple(c[i] for c in consts_l),
                             at_overlap, material[i], law.friction[i].item(), bool(law.limit_force[i]),
                             None if gravity is None else tuple(c[i] for c in gravity), models[i], every)
             for i in range(n)]
    vec = [np.array([c[k] for c in cases], dtype=float).reshape(n, 3) for k in range(4)]
    diag = [np.array([c[k] for c in cases], dtype=np.int64) for k in (4, 5, 6)]
    series = ()
    if every is not None:  # (steps // every + 1, n, 3) per quantity, NaN after a case's last step (as _run)
        series = [np.full((int(steps.max(initial=0)) // every + 1, n, 3), np.nan) for _ in range(4)]
        for i, c in enumerate(cases):
            frames = np.array(c[9], dtype=float)  # (k, 4, 3)
            for q in range(4):
                series[q][:len(frames), i] = frames[:, q]
    return ImpactState(*vec, *diag, np.array([c[7] for c in cases], dtype=float),
                       np.array([c[8] for c in cases], dtype=float), *series)


def sphere_impact(law, radius_i_m, mass_i_kg, x0_i_m, v0_i_m_per_s, omega0_i_rad_per_s,
                  radius_j_m, mass_j_kg, x0_j_m, v0_j_m_per_s, omega0_j_rad_per_s, dt_s, n_steps, *, rolling=None,
                  textbook=(), record=False, record_every=1):
    """Run ``fix nve/sphere`` with ``pair_style gran`` for every two-sphere case at once (no gravity).

    Sphere ``i`` is the one LIGGGHTS visits first (the lower atom id; the
    result is the same either way, the formulas being odd in ``i <-> j``).  ``rolling``: the
    ``rolling_friction`` model of the pair contact (:class:`~mastercurve.physics.rolling.RollingCoefficients`).
    Shapes as in :func:`wall_impact`; returns ``(ImpactState_i, ImpactState_j)``
    (the diagnostics are those of the contact, the same in both).
    """
    textbook = _textbook_options(textbook)
    xi = np.array(x0_i_m, dtype=float, ndmin=2)
    n = xi.shape[0]
    xj = np.array(np.broadcast_to(x0_j_m, (n, 3)), dtype=float)
    vi, vj, wi, wj = (np.array(np.broadcast_to(a, (n, 3)), dtype=float) for a in (
        v0_i_m_per_s, v0_j_m_per_s, omega0_i_rad_per_s, omega0_j_rad_per_s))
    ri, rj, mi, mj = (_arr(a, n).copy() for a in (radius_i_m, radius_j_m, mass_i_kg, mass_j_kg))
    dt = _arr(dt_s, n).copy()
    steps = _cases(n_steps, n)
    lw = law.take(np.arange(n)) if law.youngs_eff_Pa.shape[0] == n else law.take(np.zeros(n, dtype=int))
    reff = ri * rj / (ri + rj)  # normal_model_hooke.h:236
    meff = mi * mj / (mi + mj)  # pair_gran_base.h:384
    consts = _constants(lw, reff, meff)
    roll = None if rolling is None else _Rolling(_cases_of(rolling, n), False, mi, ri, mj, rj)
    return _run([xi, xj], [vi, vj], [wi, wj], [ri, rj], [mi, mj], dt, steps, lw, consts, None, textbook, pair=True,
                record=record, rolling=roll, every=_every(record_every))


def _pair_forces(law, consts, xs, vs, ws, shear, rs, ms, shearupdate, dt, textbook, diag, rolling=None):
    """Force and torque on both spheres (``pair_gran_base.h:279-429``)."""
    (xi, xj), (vi, vj), (wi, wj), (ri, rj), (mi, mj) = xs, vs, ws, rs, ms
    d = xi - xj
    rsq = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]
    radsum = ri + rj
    touch = rsq < radsum * radsum
    r = np.sqrt(rsq)
    rinv = 1.0 / r
    en = d * rinv[:, None]
    meff = mi * mj / (mi + mj)
    reff = ri * rj / (ri + rj)
    deltan = radsum - r  # surface_model_default.h:167
    cri = ri - 0.5 * deltan
    crj = rj - 0.5 * deltan
    vr = vi - vj
    geometry = _cohesion_geometry(law, False, ri, rj, radsum, r)
    force, ti, tj = _contact(law, consts, touch, np.where(touch, deltan, 0.0), cri, crj, en, d, rinv, vr, wi, wj,
                             shear, reff, meff, shearupdate, dt, textbook, diag, geometry,
                             rolling)
    force_j = -force
    if law.cohesion is not None:
        cdf = law.cohesion.cdf
        window = ~touch & (rsq < cdf * cdf * radsum * radsum) & (law.cohesion.kernel.close is not None)  # :224, 414
        f_close, ti_c, tj_c = law.cohesion.close(geometry, en, d, rinv, vr, wi, wj, window, touch, False)
        force = np.where(window[:, None], 0.0 + f_close, force)
        force_j = np.where(window[:, None], 0.0 - f_close, force_j)
        ti = np.where(window[:, None], 0.0 + ti_c, ti)
        tj = np.where(window[:, None], 0.0 + tj_c, tj)
    return (force, force_j), (ti, tj)


def head_on_impact(law, radius_i_m, mass_i_kg, x0_i_m, v0_i_m_per_s, radius_j_m, mass_j_kg, x0_j_m,
                   v0_j_m_per_s, dt_s, n_steps):
    """:func:`sphere_impact` of head-on pairs on the ``x`` axis, without spin, rolling model or textbook option:
    the final ``(x_i, vx_i, x_j, vx_j)`` of each case (arrays of shape ``(n,)``; the start positions and
    velocities are the ``x`` components, the others zero).

    The same step loop (:func:`_run`, its flights and chunks) with the force of :func:`_pair_forces_on_line`:
    the ``x`` components of :func:`_pair_forces` alone, the others and the torques left at zero.  On the line
    of centres every ``y`` and ``z`` component of ``sphere_impact`` (the offsets, velocities, spins, shear and
    forces) stays a zero, and what it adds to an ``x`` component is a zero too, so the ``x`` components are the
    same doubles (``tests/unit/test_verlet3d_flight.py`` compares both on pairs with and without cohesion, the
    e2e tests compare with LIGGGHTS).  A step costs about two thirds of ``sphere_impact``'s on the cohesion
    table's pairs (the cost of its NumPy calls, not of their arithmetic; most of the rest is the cohesion
    model's).  Up to ``PAIR_LANES_MAX_CASES`` cases run one at a time on Python floats instead
    (:func:`_pair_lanes`, the same doubles: ``tests/unit/test_verlet3d_lanes.py``).
    """
    n = int(np.prod(np.broadcast_shapes(*(np.shape(a) for a in (
        radius_i_m, mass_i_kg, x0_i_m, v0_i_m_per_s, radius_j_m, mass_j_kg, x0_j_m, v0_j_m_per_s, dt_s, n_steps)))))
    ri, rj, mi, mj, dt = (_arr(a, n).copy() for a in (radius_i_m, radius_j_m, mass_i_kg, mass_j_kg, dt_s))
    xs, vs = [], []
    for x0, v0 in ((x0_i_m, v0_i_m_per_s), (x0_j_m, v0_j_m_per_s)):
        x, v = np.zeros((n, 3)), np.zeros((n, 3))
        x[:, 0], v[:, 0] = _arr(x0, n), _arr(v0, n)
        xs.append(x)
        vs.append(v)
    steps = _cases(n_steps, n)
    lw = law.take(np.arange(n)) if law.youngs_eff_Pa.shape[0] == n else law.take(np.zeros(n, dtype=int))
    consts = _constants(lw, ri * rj / (ri + rj), mi * mj / (mi + mj))  # as sphere_impact
    out, run = None, np.arange(n)  # run: the cases of the NumPy loop (elementwise: the doubles of a call alone)
    if n <= lanes.PAIR_LANES_MAX_CASES and (consts is not None or lw.kernel.at_overlap in lanes.SCALAR_AT_OVERLAP):
        out, run = _pair_lanes(lw, consts, ri, rj, mi, mj, xs, vs, dt, steps)
        if not run.size:
            return tuple(out)
    if run.size < n:
        xs, vs, ri, rj, mi, mj, dt, steps = ([a[run] for a in xs], [a[run] for a in vs], ri[run], rj[run], mi[run],
                                             mj[run], dt[run], steps[run])
        lw = lw.take(run)
        consts = None if consts is None else tuple(np.broadcast_to(c, (n,))[run] for c in consts)
    k = run.size
    si, sj = _run(xs, vs, [np.zeros((k, 3)), np.zeros((k, 3))], [ri, rj], [mi, mj], dt, steps, lw, consts, None,
                  frozenset(), pair=True, pair_forces=_pair_forces_on_line)
    final = si.x_m[:, 0], si.v_m_per_s[:, 0], sj.x_m[:, 0], sj.v_m_per_s[:, 0]
    if out is None:
        return final
    out[:, run] = final
    return tuple(out)


def _pair_lanes(law, consts, ri, rj, mi, mj, xs, vs, dt, steps):
    """:func:`head_on_impact` of a few cases, case by case in Python floats
    (:func:`mastercurve.physics.verlet3d_lanes.pair_on_line_case`: the same doubles as :func:`_run`): ``(out,
    left)``, ``out[:, i]`` the final ``(x_i, vx_i, x_j, vx_j)`` of case ``i``, ``left`` the cases it leaves to the
    NumPy loop: all of them where the cohesion kernel has no float twin, else those where a float operation
    raised (a division by zero, where NumPy gives an inf)."""
    n = steps.size
    out = np.empty((4, n))
    cohesion = [None] * n
    if law.cohesion is not None:
        cohesion = [scalar_cohesion(law.cohesion, i, ri[i], rj[i]) for i in range(n)]
        if any(c is None for c in cohesion):
            return out, np.arange(n)
    consts_l = None if consts is None else [np.broadcast_to(c, (n,)).tolist() for c in consts]
    at_overlap = None if consts is not None else lanes.SCALAR_AT_OVERLAP[law.kernel.at_overlap]
    material = list(zip(law.youngs_eff_Pa.tolist(), law.shear_eff_Pa.tolist(), law.beta.tolist(),
                        law.tangential_damping.tolist()))
    left = []
    with np.errstate(all="ignore"):  # washino's formula takes np.sqrt of floats: NumPy's scalars, no warning
        for i in range(n):
            try:
                out[:, i] = lanes.pair_on_line_case(
                    ri[i].item(), rj[i].item(), mi[i].item(), mj[i].item(), xs[0][i, 0].item(), vs[0][i, 0].item(),
                    xs[1][i, 0].item(), vs[1][i, 0].item(), dt[i].item(), int(steps[i]),
                    None if consts_l is None else tuple(c[i] for c in consts_l), at_overlap, material[i],
                    law.friction[i].item(), bool(law.limit_force[i]), cohesion[i])
            except (ZeroDivisionError, ValueError, OverflowError):  # where NumPy gives an inf or a NaN: its loop
                left.append(i)
    return out, np.array(left, dtype=np.int64)


def _on_line(x):
    """The 3-vectors ``(x, 0.0, 0.0)`` of the components ``x`` (shape ``(n,)``)."""
    out = np.zeros((x.shape[0], 3))
    out[:, 0] = x
    return out


def _pair_forces_on_line(law, consts, xs, vs, ws, shear, rs, ms, shearupdate, dt, textbook, diag, rolling=None):
    """The ``x`` components of :func:`_pair_forces` (and :func:`_contact`) for pairs on the ``x`` axis without
    spin (:func:`head_on_impact`), the same operations on them; the cohesion model's touching call
    (``Cohesion3D.touching``) gets the 3-vectors with zero ``y`` and ``z``, its close path is
    ``Cohesion3D.close_on_line``.  Where ``_pair_forces`` adds a product with a ``y`` or ``z`` component (a
    zero) to an ``x`` term, the term is taken alone: ``a + 0`` is ``a``.  Returns the forces with zero ``y``,
    ``z`` and zero torques; the diagnostics are not kept."""
    (xi, xj), (vi, vj), (ri, rj), (mi, mj) = xs, vs, rs, ms
    dx = xi[:, 0] - xj[:, 0]
    rsq = dx * dx
    radsum = ri + rj
    touch = rsq < radsum * radsum
    r = np.sqrt(rsq)
    rinv = 1.0 / r
    en = dx * rinv
    meff = mi * mj / (mi + mj)
    reff = ri * rj / (ri + rj)
    deltan = radsum - r  # surface_model_default.h:167
    cri = ri - 0.5 * deltan
    crj = rj - 0.5 * deltan
    vr = vi[:, 0] - vj[:, 0]
    geometry = _cohesion_geometry(law, False, ri, rj, radsum, r)
    s = shear[:, 0]
    if APART_SHORTCUT and not touch.any():  # _contact_apart
        force = (0.0 + 0.0 * en) + 0.0
        shear[:, 0] = 0.0
    else:  # _contact
        deltan_n = np.where(touch, deltan, 0.0)
        vn = vr * en
        vtr = vr - vn * en  # vt, and vtr = vt - (d x wr) with d and wr zero but in x
        _, kt, gammat, fn = _normal_model(law, consts, reff, meff, deltan_n, vn)
        fn_cap, coh = fn, None
        if law.cohesion is not None:
            fn_cap, *coh = law.cohesion.touching(geometry._replace(vn=vn), fn, _on_line(en), _on_line(vtr), touch,
                                                 cri, crj)
        s, ft, ft_slip, slip = _history_spring(s, vtr, en, kt, law.friction * np.abs(fn_cap), touch, dt,
                                               shearupdate, np.multiply, lambda a: a)
        ft_stick = ft - gammat * vtr
        ft = np.where(slip, ft_slip, ft_stick)
        ft = np.where(touch, ft, 0.0)
        fn = np.where(touch, fn, 0.0)
        force = (0.0 + fn * en) + ft
        if coh is not None:
            force = ((0.0 + fn * en) + np.where(touch, coh[0][:, 0], 0.0)) + ft
        shear[:, 0] = np.where(touch, s, 0.0)
    force_j = -force
    if law.cohesion is not None:
        cdf = law.cohesion.cdf
        window = ~touch & (rsq < cdf * cdf * radsum * radsum) & (law.cohesion.kernel.close is not None)  # :224, 414
        f_close = law.cohesion.close_on_line(geometry, en, vr, window)
        force = np.where(window, 0.0 + f_close, force)
        force_j = np.where(window, 0.0 - f_close, force_j)
    zero = np.zeros((dx.size, 3))
    return (_on_line(force), _on_line(force_j)), (zero, zero)


def gravity_acceleration(magnitude_m_per_s2, direction=(0.0, 0.0, -1.0)):
    """``fix gravity g vector x y z``'s acceleration (``fix_gravity.cpp:377-397``: ``g * dir / |dir|``), or None.

    ``magnitude_m_per_s2``: a float or one per case ``(n,)``; ``direction``: ``(3,)`` or one per case ``(n, 3)``.
    Returns the three components (floats or ``(n,)`` arrays), None without gravity.
    """
    g = np.asarray(magnitude_m_per_s2, dtype=float)
    if not np.any(g != 0.0):
        return None
    d = np.asarray(direction, dtype=float)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    length = np.sqrt(x * x + y * y + z * z)
    if not np.all(length > 0.0):
        raise ValueError(f"gravity direction {direction!r}: must not be zero")
    return tuple(g * (c / length) for c in (x, y, z))


FREE, IDLE, STEPPED = 0, 1, 2  # what a step does at a position (_regime)


def _regime(xs, rs, pair, cohesion=None):
    """What a step at the positions ``xs`` (any leading shape: ``xs[a]`` ``(..., n, 3)``, ``rs[a]`` ``(n,)``) does
    in the force functions (:func:`_wall_forces`, :func:`_pair_forces`, their tests on the same doubles), and the
    signs of ``delta`` (the contact normal's).

    :data:`STEPPED` where the bodies touch, or are inside the window of a cohesion model's ``surfacesClose`` path
    (``cohesion``: the :class:`~mastercurve.physics.cohesion.Cohesion3D` of these ``n`` cases; a pair's
    ``rsq < cdf^2 radsum^2``, ``pair_gran_base.h:224, 414``, for the models that act across a gap; a wall's
    :meth:`~mastercurve.physics.cohesion.Cohesion3D.close_window`) and it may act there; :data:`IDLE` inside that
    window where its step changes nothing (:meth:`~mastercurve.physics.cohesion.Cohesion3D.idle_apart`, on the
    ``dist`` of ``_close_common``); :data:`FREE` elsewhere.
    """
    if pair:
        d = xs[0] - xs[1]
        rsq = d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1] + d[..., 2] * d[..., 2]
        radsum = rs[0] + rs[1]
        touch = rsq < radsum * radsum
        signs = np.signbit(d)
        if cohesion is None or cohesion.kernel.close is None:
            return np.where(touch, STEPPED, FREE), signs
        cdf = cohesion.cdf
        window = ~touch & (rsq < cdf * cdf * radsum * radsum)  # as _pair_forces
        r = np.sqrt(rsq)  # the geometry's r (_pair_forces), then _close_common's sqrt(r r) - (ri + rj)
        idle = cohesion.idle_apart(np.sqrt(r * r) - (rs[0] + rs[1]), rs[0], rs[1])
    else:
        pz = xs[0][..., 2]
        gap = np.where(pz > 0.0, pz - 0.0 - rs[0], 0.0 - pz - rs[0])  # primitive_wall_definitions.h:135-140
        touch = gap <= 0.0
        signs = np.signbit(pz)[..., None]
        if cohesion is None:
            return np.where(touch, STEPPED, FREE), signs
        window = cohesion.close_window(gap, rs[0])  # as _wall_forces (empty unless close_on_wall)
        if not window.any():
            return np.where(touch, STEPPED, FREE), signs
        deltan = -gap
        r = rs[0] - deltan  # fix_wall_gran_base.h:181, then _close_common's sqrt(r r) - ri
        idle = cohesion.idle_apart(np.sqrt(r * r) - rs[0], rs[0])
    return np.where(touch | (window & ~idle), STEPPED, np.where(window, IDLE, FREE)), signs


def _fly(s, pair, budget=_FLIGHT_BUDGET):
    """Advance the cases of state ``s`` (of :func:`_run`) that are in free flight to the step before their next
    contact (or to their last step), as the step loop would; returns the steps each case advanced.

    Free flight is exact without time steps.  Out of contact (no textbook option) a step's force is the same
    doubles at every step: ``+0.0`` from the contact and ``m g`` from ``fix gravity`` (``0.0 + m g``), its
    torque a zero whose sign follows the signs of ``delta``; the spring, the rolling history and the
    diagnostics are left as they are (a pair's zeroed), once the flight's first step has been taken.  A cohesion
    model (``law.cohesion``) adds nothing there outside the window of its ``surfacesClose`` path (:data:`FREE`
    of :func:`_regime`): the touching call adds ``+0.0`` and keeps the bridge history (``Cohesion3D.touching``),
    the close call is masked out and keeps a pair's history as it is and zeroes a wall's (``Cohesion3D.close``:
    already zero after the flight's first step).  Inside the window where the model cannot act (:data:`IDLE`:
    no bridge, none to form) the close call keeps the history, and its force and torques are the same zeros
    at every step, ``0.0 + 0.0`` (``+0.0`` on both bodies, where a free step gives ``-0.0`` on j).  A case
    flies while every step stays in the regime of the step before the flight (the loop takes the first step
    of each regime, :func:`_run`).  So ``v`` after each half kick is ``v0 + c + c + ...`` with ``c = dtfm f``,
    and ``x`` after each drift ``x0 + dt v_1/2 + dt v_3/2 + ...``: ``np.add.accumulate`` adds in that order,
    one addition at a time (it is not the pairwise sum of ``np.add.reduce``), so it gives the doubles of the
    step loop.  The spin adds zeros: unchanged while the signs of ``delta`` are those of the last step
    (checked at every step ahead; a change ends the jump like a contact).  The jump ends before the first
    step whose drift brings a contact or another regime (:func:`_regime`, on the same doubles), so the step
    loop takes that step.
    """
    n = s["steps"].size
    cohesion = s["law"].cohesion
    regime, signs = _regime(s["xs"], s["rs"], pair, cohesion)
    flying = np.flatnonzero((regime != STEPPED) & (s["steps"] > 0))
    advanced = np.zeros(n, dtype=np.int64)
    if not flying.size:
        return advanced
    k_spheres = len(s["xs"])
    ahead = int(min(s["steps"][flying].max(), max(16, budget // (flying.size * 3 * k_spheres))))
    xs, vs = [], []
    for a in range(k_spheres):
        c = s["dtfm"][a][flying, None] * s["f"][a][flying]  # the half kick's increment (initial and final)
        v = np.empty((2 * ahead + 1, flying.size, 3))
        v[0] = s["vs"][a][flying]
        v[1:] = c
        np.add.accumulate(v, axis=0, out=v)  # v after every half kick: [v0, v_1/2, v_1, v_3/2, ...]
        x = np.empty((ahead + 1, flying.size, 3))
        x[0] = s["xs"][a][flying]
        np.multiply(s["dt"][flying, None], v[1::2], out=x[1:])  # dtv * v of each drift
        np.add.accumulate(x, axis=0, out=x)
        xs.append(x)
        vs.append(v)
    regime_ahead, signs_ahead = _regime(xs, [r[flying] for r in s["rs"]], pair,
                                        None if cohesion is None else cohesion.take(flying))
    stop = (regime_ahead[1:] != regime[flying]) | (signs_ahead[1:] != signs[flying]).any(axis=-1)  # (ahead, flying)
    first = np.where(stop.any(axis=0), stop.argmax(axis=0), ahead)  # steps before the first that needs the loop
    jump = np.minimum(first, s["steps"][flying])
    s["blocked"] = bool((first == 0).any())  # a case whose next step brings another regime: the loop's, then fly
    for a in range(k_spheres):
        s["xs"][a][flying] = xs[a][jump, np.arange(flying.size)]
        s["vs"][a][flying] = vs[a][2 * jump, np.arange(flying.size)]
    s["steps"][flying] -= jump
    advanced[flying] = jump
    return advanced


def _run(xs, vs, ws, rs, ms, dt, steps, law, consts, g, textbook, pair, record=False, rolling=None, every=1,
         pair_forces=None):
    n = steps.size
    k_spheres = len(xs)
    series = None
    if record:  # [sphere][x or f]: (steps + 1, n, 3), filled as the steps go
        series = [[np.full((int(steps.max(initial=0)) // every + 1, n, 3), np.nan) for _ in range(4)]
                  for _ in range(k_spheres)]
    shear = np.zeros((n, 3))
    diag = _Diag(n)
    k = len(xs)
    out = [[np.empty((n, 3)) for _ in range(4)] for _ in range(k)]
    out_diag = _Diag(n)
    out_bridge = None if law.cohesion is None else np.zeros(n)
    dtf = 0.5 * dt  # fix_nve.cpp:86 (ftm2v = 1 in SI)
    dtfm = [dtf / m for m in ms]  # fix_nve_sphere.cpp:167 (onePlusCAddRhoFluid = 1)
    dtirot = [(dtf / INERTIA) / (r * r * m) for r, m in zip(rs, ms)]  # :158, :178

    def forces(xs_, vs_, ws_, shear_, rs_, ms_, law_, consts_, dt_, shearupdate, diag_, rolling_, g_=None):
        if pair:
            f, t = (pair_forces or _pair_forces)(law_, consts_, xs_, vs_, ws_, shear_, rs_, ms_, shearupdate, dt_,
                                                 textbook, diag_, rolling_)
            return list(f), list(t)
        f, t = _wall_forces(law_, consts_, xs_[0], vs_[0], ws_[0], shear_, rs_[0], ms_[0], shearupdate, dt_,
                            textbook, diag_, rolling_)
        if g is not None:  # fix_gravity.cpp:344-346, after the wall: f += m * acc
            for a in range(3):
                f[:, a] += ms_[0] * g_[a]
        return [f], [t]

    idx = np.arange(n)
    # flights jump (_fly) where a step out of contact (and out of a cohesion model's window) changes nothing but
    # v and x: no series asked for, no textbook option
    may_fly = series is None and not textbook
    if g is not None:  # one acceleration per case, compacted with the cases
        g = tuple(np.broadcast_to(np.asarray(c, dtype=float), (n,)).copy() for c in g)
    f, t = forces(xs, vs, ws, shear, rs, ms, law, consts, dt, False, None, rolling, g)  # setup: shearupdate = 0
    step = 0  # steps taken by every alive case (they all start together)
    wait = 0  # steps of the next chunk while a case waits for a step into its next regime (0: none waits)

    def keep_series(idx_, xs_, f_):
        if series is not None and step % every == 0:
            for a in range(k_spheres):
                series[a][0][step // every, idx_] = xs_[a]
                series[a][1][step // every, idx_] = f_[a]

    def keep_velocities(idx_, vs_, ws_):
        if series is not None and step % every == 0:
            for a in range(k_spheres):
                series[a][2][step // every, idx_] = vs_[a]
                series[a][3][step // every, idx_] = ws_[a]

    keep_series(idx, xs, f)
    keep_velocities(idx, vs, ws)
    state = dict(xs=xs, vs=vs, ws=ws, rs=rs, ms=ms, dt=dt, dtfm=dtfm, dtirot=dtirot, steps=steps, shear=shear,
                 law=law, consts=consts, f=f, t=t, diag=diag, rolling=rolling, g=g)
    while idx.size:
        s = state
        finished = s["steps"] <= 0
        if finished.any():
            for a in range(k):
                for slot, arr in enumerate((s["xs"][a], s["vs"][a], s["ws"][a], s["shear"])):
                    out[a][slot][idx[finished]] = arr[finished]
            for name in ("contact", "slip", "over", "ratio", "attractive"):
                getattr(out_diag, name)[idx[finished]] = getattr(s["diag"], name)[finished]
            if out_bridge is not None:
                out_bridge[idx[finished]] = s["law"].cohesion.bridge[finished]
            keep = ~finished
            idx = idx[keep]
            state = s = dict(
                xs=[a[keep] for a in s["xs"]], vs=[a[keep] for a in s["vs"]], ws=[a[keep] for a in s["ws"]],
                rs=[a[keep] for a in s["rs"]], ms=[a[keep] for a in s["ms"]], dt=s["dt"][keep],
                dtfm=[a[keep] for a in s["dtfm"]], dtirot=[a[keep] for a in s["dtirot"]], steps=s["steps"][keep],
                shear=s["shear"][keep], law=s["law"].take(keep),
                consts=None if s["consts"] is None else tuple(c[keep] for c in s["consts"]),
                f=[a[keep] for a in s["f"]], t=[a[keep] for a in s["t"]], diag=s["diag"].take(keep),
                rolling=None if s["rolling"] is None else s["rolling"].take(keep),
                g=None if s["g"] is None else tuple(c[keep] for c in s["g"]))
            if not idx.size:
                break
        if may_fly and step > 0 and _fly(s, pair).any() and (s["steps"] <= 0).any():
            continue  # cases that flew to their last step: out first
        chunk = int(min(s["steps"].min(), _CHUNK_STEPS))
        if may_fly:  # a flight starts after a step of the loop: the first one, or one into a new regime
            wait = (1 if not wait else min(2 * wait, _CHUNK_STEPS)) if step == 0 or s.pop("blocked", False) else 0
            chunk = min(chunk, wait or chunk)
        xs_, vs_, ws_, f, t = s["xs"], s["vs"], s["ws"], s["f"], s["t"]
        dtv = s["dt"][:, None]
        for _ in range(chunk):
            for a in range(k):  # initial_integrate: v, x, omega
                vs_[a] += s["dtfm"][a][:, None] * f[a]
                xs_[a] += dtv * vs_[a]
                ws_[a] += s["dtirot"][a][:, None] * t[a]
            f, t = forces(xs_, vs_, ws_, s["shear"], s["rs"], s["ms"], s["law"], s["consts"], s["dt"], True,
                          s["diag"], s["rolling"], s["g"])
            step += 1
            keep_series(idx, xs_, f)
            for a in range(k):  # final_integrate
                vs_[a] += s["dtfm"][a][:, None] * f[a]
                ws_[a] += s["dtirot"][a][:, None] * t[a]
            keep_velocities(idx, vs_, ws_)
        s["f"], s["t"] = f, t
        s["steps"] = s["steps"] - chunk
    states = []
    for a in range(k):
        states.append(ImpactState(out[a][0], out[a][1], out[a][2], out[a][3], out_diag.contact.copy(),
                                  out_diag.slip.copy(), out_diag.over.copy(), out_diag.ratio.copy(),
                                  out_diag.attractive.copy(),
                                  *((None,) * 4 if series is None else tuple(series[a])),
                                  None if out_bridge is None else out_bridge.copy()))
    return states[0] if not pair else tuple(states)
