"""LIGGGHTS 3.8.0's cohesion models as pure functions: ``sjkr``, ``sjkr2``, ``easo/capillary/viscous``,
``washino/capillary/viscous``.

Each function is one formula of ``src/cohesion_model_*.h`` (LIGGGHTS-PUBLIC 3.8.0), operation for operation
in the source's order, so that the replicas (:mod:`mastercurve.physics.integrator`,
:mod:`mastercurve.physics.verlet3d`) that call them give LIGGGHTS' doubles; the replicas of a few cases call
the same formulas on Python floats, composed as the kernels compose them (:func:`scalar_cohesion`).
Transcendental functions go through the C library (:func:`mastercurve.physics.libm.libm`), as LIGGGHTS calls
them.  What each model does, the close-but-apart path and the disagreements with the documentation:
``docs/cohesion.md``.

Signs: a force is the signed normal force along ``en`` on sphere i (``en`` from j, or from the wall, to i);
negative is attractive.  ``r_m`` is the distance of the centres (pair) or of the centre from the wall
(wall: ``r = R_i - overlap``, ``fix_wall_gran_base.h:181``).  SI units.

The composition of a contact (``contact_models.h:228-253``): the normal model's ``Fn`` (clipped at 0 with
``limitForce``) is added to the contact's force first, the cohesion force second; the Coulomb cap of the
tangential model uses ``sidata.Fn``, which holds the cohesion force only with ``tangential_reduce on``
(:func:`coulomb_normal_force`).
"""

from __future__ import annotations

import math
from typing import Callable, NamedTuple

import numpy as np

from .libm import libm, using_numpy_ufuncs

M_PI = math.pi  # <cmath> M_PI, the double nearest pi
# Debian's LIGGGHTS 3.8.0 applies no surfacesClose force on a primitive wall (measured: a capillary bridge on
# a wall acts while touching only, tests/e2e/test_cohesion_liggghts.py), although fix_wall_gran.cpp:1066 calls
# it for gaps below (cdf - 1) R; the replicas follow the binary unless told close_on_wall=True.
CLOSE_ON_PRIMITIVE_WALL = False
SKIP_BOND_VOLUME_1000 = 1e-14  # easo :207, washino :269: 1000 V_b below this (deck units) gives no force
VISCOUS_TANGENTIAL_SLOPE = 0.5333333  # the literal of easo :227, washino :283 (8/15 written to 7 digits)
VISCOUS_TANGENTIAL_OFFSET = 0.9588  # easo :227
FOUR_THIRDS_1000 = 1333.333333  # the literal of easo :200 (4/3 * 1000, 10 digits)
WASHINO_DEFAULT_BOND_FRACTION = 0.05  # washino :114 (lbVolumeFraction without modifyLbVolume)


# ----------------------------------------------------------------------------------------------- sjkr, sjkr2


def sjkr_area_wall_m2(radius_m, r_m):
    """``Acont = (ri*ri - r*r) * M_PI * area_ratio`` (``cohesion_model_sjkr.h:96``, area_ratio 1)."""
    return (radius_m * radius_m - r_m * r_m) * M_PI * 1.0


def sjkr_area_pair_m2(r_m, radius_i_m, radius_j_m):
    """``Acont = -M_PI/4 * ((r-ri-rj)(r+ri-rj)(r-ri+rj)(r+ri+rj)) / (r*r)`` (``cohesion_model_sjkr.h:98``):
    the area of the circle where the two spheres cut each other."""
    ri, rj, r = radius_i_m, radius_j_m, r_m
    prod = (r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)
    return (-M_PI) / 4 * prod / (r * r)


def sjkr2_area_wall_m2(radius_m, r_m):
    """``Acont = M_PI * 2. * ri * (ri - r) * area_ratio`` (``cohesion_model_sjkr2.h:96``): ``2 pi R delta``."""
    return M_PI * 2.0 * radius_m * (radius_m - r_m) * 1.0


def sjkr2_area_pair_m2(r_m, radius_i_m, radius_j_m):
    """``Acont = M_PI * 2. * (2.*ri*rj/(ri+rj)) * (ri + rj - r)`` (``cohesion_model_sjkr2.h:98``): ``2 pi (2R*) delta``."""
    ri, rj = radius_i_m, radius_j_m
    return M_PI * 2.0 * (2.0 * ri * rj / (ri + rj)) * (ri + rj - r_m)


def sjkr_force_N(energy_density_J_per_m3, area_m2):
    """``Fn_coh = -cohEnergyDens * Acont`` (``cohesion_model_sjkr.h:99``, ``sjkr2.h:100``)."""
    return -energy_density_J_per_m3 * area_m2


def sjkr_textbook_area_wall_m2(radius_m, overlap_m):
    """The exact cut of a sphere by a plane, ``pi (2 R delta - delta^2)`` (what ``sjkr`` computes, in closed form)."""
    return np.pi * (2.0 * radius_m * overlap_m - overlap_m * overlap_m)


# ------------------------------------------------------------------------------------------- capillary shared


def contact_angle_rad(contact_angle_deg):
    """``vi * M_PI / 180.`` (``global_properties.cpp:727``): LIGGGHTS reads ``contactAngle`` in degrees."""
    return np.asarray(contact_angle_deg, dtype=float) * M_PI / 180.0


def liquid_volume_1000(radius_m, liquid_content):
    """``1333.333333*M_PI*r*r*r*c`` (easo ``:200``, washino ``:262``): 1000 times the liquid volume of a sphere
    (``c`` is the liquid volume over the solid volume, a fraction)."""
    return FOUR_THIRDS_1000 * M_PI * radius_m * radius_m * radius_m * liquid_content


def viscous_normal_N(fluid_viscosity_Pa_s, reff_m, vn_m_per_s, separation_ratio):
    """``stokesPreFactor*vn/ratio``, ``stokesPreFactor = -6.*M_PI*fluidViscosity*rEff`` (easo ``:225-226``,
    ``:397-398``; washino ``:281-282``, ``:449-450``).  ``separation_ratio``: ``minSeparationDistanceRatio``
    while touching, ``max(minSep, dist / rEff)`` when apart."""
    return viscous_normal_of_N(stokes_prefactor_N_s_per_m(fluid_viscosity_Pa_s, reff_m), vn_m_per_s, separation_ratio)


def viscous_normal_of_N(stokes_N_s_per_m, vn_m_per_s, separation_ratio):
    """:func:`viscous_normal_N` from ``stokesPreFactor`` (:func:`stokes_prefactor_N_s_per_m`)."""
    return stokes_N_s_per_m * vn_m_per_s / separation_ratio


def stokes_prefactor_N_s_per_m(fluid_viscosity_Pa_s, reff_m):
    """``stokesPreFactor = -6.*M_PI*fluidViscosity*rEff`` (easo ``:225``, ``:397``; washino ``:281``, ``:449``)."""
    return -6.0 * M_PI * fluid_viscosity_Pa_s * reff_m


def bridge_viscous_work_J(fluid_viscosity_Pa_s, reff_m, speed_m_per_s, min_separation_ratio, rupture_gap_m):
    """The work of a liquid bridge's normal viscous force (:func:`viscous_normal_N` with ``ratio = max(minSep,
    s/R*)``, easo ``:397-398``, washino ``:449-450``) on two bodies separating at a constant speed ``v`` from gap 0
    to the rupture gap ``s_r``:

        W = 6 pi eta R* v  int_0^s_r ds / max(m, s/R*)
          = 6 pi eta R* v s_r / m                        (s_r <= m R*)
          = 6 pi eta R*^2 v (1 + ln(s_r / (m R*)))       (s_r >  m R*)

    The bridge's viscous loss to first order in ``W / (m* v^2 / 2)`` (the speed barely changes across the gap)."""
    eta, reff, v, m, s_r = (np.asarray(x, dtype=float) for x in (fluid_viscosity_Pa_s, reff_m, speed_m_per_s,
                                                                   min_separation_ratio, rupture_gap_m))
    floor = m * reff
    with np.errstate(divide="ignore", invalid="ignore"):
        integral = np.where(s_r <= floor, s_r / m, reff * (1.0 + np.log(s_r / floor)))
    return 6.0 * M_PI * eta * reff * v * integral


def touching_viscous_work_linear_J(fluid_viscosity_Pa_s, reff_m, min_separation_ratio, speed_m_per_s,
                                   omega_rad_per_s):
    """The work of the touching viscous force ``c |vn|``, ``c = 6 pi eta R* / minSep`` (easo ``:225-226``, washino
    ``:281-282``), over one contact of an undamped linear spring (``delta = (v/omega) sin(omega t)``): a force
    proportional to the speed does the work ``c int vn^2 dt = c v^2 pi / (2 omega)``, to first order in it."""
    c = 6.0 * M_PI * np.asarray(fluid_viscosity_Pa_s, float) * np.asarray(reff_m, float) / np.asarray(
        min_separation_ratio, float)
    v = np.asarray(speed_m_per_s, float)
    return c * v * v * M_PI / (2.0 * np.asarray(omega_rad_per_s, float))


def viscous_tangential_coefficient(fluid_viscosity_Pa_s, reff_m, log_inverse_ratio):
    """``FviscT_over_vt = (0.5333333*ln(1/ratio) + 0.9588) * stokesPreFactor`` (easo ``:227``, ``:399``):
    the tangential viscous force is this times ``vtr``.  ``log_inverse_ratio``: ``log(1./ratio)``."""
    return viscous_tangential_of(stokes_prefactor_N_s_per_m(fluid_viscosity_Pa_s, reff_m), log_inverse_ratio)


def viscous_tangential_of(stokes_N_s_per_m, log_inverse_ratio):
    """:func:`viscous_tangential_coefficient` from ``stokesPreFactor`` (:func:`stokes_prefactor_N_s_per_m`)."""
    return (VISCOUS_TANGENTIAL_SLOPE * log_inverse_ratio + VISCOUS_TANGENTIAL_OFFSET) * stokes_N_s_per_m


def lian_rupture_distance_m(bond_volume_1000, contact_angle_eff_rad):
    """``distMax = (1. + 0.5*theta) * cbrt(volBond1000) * 0.1`` (easo ``:310``, washino ``:369``;
    Lian et al. 1993): ``(1 + theta/2) V_b^(1/3)``."""
    return (1.0 + 0.5 * contact_angle_eff_rad) * libm(math.cbrt, bond_volume_1000) * 0.1


def break_distance_m(max_separation_ratio, radius_i_m, radius_j_m):
    """``(maxSeparationDistanceRatio-1.0)*(radi+radj)`` (easo ``:315``, washino ``:374``); walls: ``radj = radi``."""
    return (max_separation_ratio - 1.0) * (radius_i_m + radius_j_m)


def close_window_gap_m(contact_distance_factor, radius_i_m, radius_j_m=None):
    """The largest gap of the close-but-apart path: pair ``(cdf - 1)(R_i + R_j)`` (``pair_gran_base.h:224, 414``:
    ``rsq < cdf^2 radsum^2``), primitive wall ``(cdf - 1) R_i`` (``fix_wall_gran.cpp:1031, 1066``)."""
    if radius_j_m is None:
        return (contact_distance_factor - 1.0) * radius_i_m
    return (contact_distance_factor - 1.0) * (radius_i_m + radius_j_m)


def capillary_contact_distance_factor(max_separation_ratio):
    """``neighbor->register_contact_dist_factor(maxSeparationDistanceRatio*1.1)`` (easo ``:174``, washino ``:224``)."""
    return max_separation_ratio * 1.1


# ------------------------------------------------------------------------------------------------------ easo


def easo_bond_volumes_1000(radius_i_m, radius_j_m, radsum_m, volume_i_1000, volume_j_1000):
    """``(volLiBond1000, volLjBond1000, volBond1000)`` (easo ``:202-204``):
    ``0.5*V_i*(1 - sqrt(1 - radj^2/radsum^2))`` and the same of j.  On a wall ``radj = radsum = radi`` (``:191``,
    ``fix_wall_gran_base.h:252``), so half of the sphere's liquid."""
    ri, rj, rs = radius_i_m, radius_j_m, radsum_m
    bi = 0.5 * volume_i_1000 * (1.0 - np.sqrt(1.0 - rj * rj / (rs * rs)))
    bj = 0.5 * volume_j_1000 * (1.0 - np.sqrt(1.0 - ri * ri / (rs * rs)))
    return bi, bj, bi + bj


def easo_scaled_volume(bond_volume_1000, radius_i_m, radius_j_m):
    """``volBondScaled = volBond1000*R2inv*0.001*R2inv*R2inv``, ``R2 = max(radi, radj)`` (easo ``:216-218``)."""
    r2inv = 1.0 / larger_radius_m(radius_i_m, radius_j_m)
    return bond_volume_1000 * r2inv * 0.001 * r2inv * r2inv


def easo_capillary_parameters(scaled_volume, contact_angle_eff_rad):
    """``(A, B, C)`` of Soulie et al. 2006 eq 13-14 as easo writes them (``:345-347``, ``:219-220``)."""
    lv = libm(math.log, scaled_volume)
    a = -1.1 * libm(math.pow, scaled_volume, -0.53)
    b = (-0.148 * lv - 0.96) * contact_angle_eff_rad * contact_angle_eff_rad - 0.0082 * lv + 0.48
    c = 0.0018 * lv + 0.078
    return a, b, c


def easo_capillary_prefactor_N(surface_tension_N_per_m, radius_i_m, radius_j_m):
    """``-M_PI*surfaceTension*sqrt(radi*radj)``, the factor of easo's capillary forces (``:221``, ``:348``; the
    products are taken left to right, so the forces below are this times their bracket)."""
    return -M_PI * surface_tension_N_per_m * np.sqrt(radius_i_m * radius_j_m)


def easo_capillary_touching_N(surface_tension_N_per_m, radius_i_m, radius_j_m, b, c):
    """``-M_PI*surfaceTension*sqrt(radi*radj)*(exp(B)+C)`` (easo ``:221``): the ``dist = 0`` force of a touching
    contact (no dependence on the overlap)."""
    return easo_capillary_prefactor_N(surface_tension_N_per_m, radius_i_m, radius_j_m) * (libm(math.exp, b) + c)


def larger_radius_m(radius_i_m, radius_j_m):
    """``R2 = max(radi, radj)`` (easo ``:216``, ``:348``)."""
    return np.where(radius_i_m >= radius_j_m, radius_i_m, radius_j_m)


def easo_capillary_close_of_N(prefactor_N, r2_m, dist_m, a, b, c):
    """:func:`easo_capillary_close_N` from its prefactor (:func:`easo_capillary_prefactor_N`) and ``R2``."""
    arg = a * dist_m / r2_m + b
    return prefactor_N * (libm(math.exp, arg) + c)


def easo_capillary_close_N(surface_tension_N_per_m, radius_i_m, radius_j_m, dist_m, a, b, c):
    """``-M_PI*surfaceTension*sqrt(radi*radj)*(exp(A*dist/R2+B)+C)`` (easo ``:348``), ``R2 = max(radi, radj)``."""
    return easo_capillary_close_of_N(easo_capillary_prefactor_N(surface_tension_N_per_m, radius_i_m, radius_j_m),
                                     larger_radius_m(radius_i_m, radius_j_m), dist_m, a, b, c)


# --------------------------------------------------------------------------------------------------- washino


def washino_bond_volume_1000(volume_i_1000, volume_j_1000, bond_fraction=WASHINO_DEFAULT_BOND_FRACTION):
    """``volBond1000 = (volLi1000+volLj1000)*volumeFraction`` (washino ``:266``)."""
    return (volume_i_1000 + volume_j_1000) * bond_fraction


def washino_capillary_touching_N(surface_tension_N_per_m, reff_m, contact_angle_eff_rad, dist_m,
                                 bond_volume_1000):
    """``-2.*M_PI*rEff*surfaceTension*cos(theta)*(1.-dist*sqrt(1000.*M_PI*rEff/(2.*volBond1000)))``
    (washino ``:277``; Rabinovich et al. 2005 eq A11), ``dist <= 0`` while touching.  On a primitive wall
    LIGGGHTS' ``rEff`` is 0 here (``sidata.radj`` is never set, ``contact_interface.h:105``)."""
    return washino_touching_of_N(washino_touching_prefactor_N(surface_tension_N_per_m, reff_m,
                                                              contact_angle_eff_rad),
                                 washino_touching_root_per_m(reff_m, bond_volume_1000), dist_m)


def washino_touching_prefactor_N(surface_tension_N_per_m, reff_m, contact_angle_eff_rad):
    """``-2.*M_PI*rEff*surfaceTension*cos(theta)`` of washino ``:277`` (the products left to right)."""
    return washino_prefactor_N(surface_tension_N_per_m, reff_m) * libm(math.cos, contact_angle_eff_rad)


def washino_touching_root_per_m(reff_m, bond_volume_1000):
    """``sqrt(1000.*M_PI*rEff/(2.*volBond1000))`` of washino ``:277``."""
    return np.sqrt(1000.0 * M_PI * reff_m / (2.0 * bond_volume_1000))


def washino_touching_of_N(prefactor_N, root_per_m, dist_m):
    """:func:`washino_capillary_touching_N` from its prefactor and root: ``prefactor*(1.-dist*root)``."""
    return prefactor_N * (1.0 - dist_m * root_per_m)


def washino_prefactor_N(surface_tension_N_per_m, reff_m):
    """``-2.*M_PI*rEff*surfaceTension``, the factor of washino's capillary forces (``:277``, ``:401``)."""
    return -2.0 * M_PI * reff_m * surface_tension_N_per_m


def washino_capillary_close_N(surface_tension_N_per_m, reff_m, contact_angle_eff_rad, dist_m, bond_volume_1000):
    """Rabinovich et al. 2005 eq 19, 20, A3 as washino writes them (``:398-401``): with
    ``p = -1 + sqrt(1 + 2 V_b/(pi R* dist^2))``, ``dSpSp = dist p / 2``, ``alpha = sqrt(dist p / R*)``,
    ``F = -2 pi R* gamma (cos(theta)/(1 + dist/(2 dSpSp)) + sin(alpha) sin(alpha + theta))``."""
    return washino_close_of_N(washino_prefactor_N(surface_tension_N_per_m, reff_m),
                              libm(math.cos, contact_angle_eff_rad), reff_m, contact_angle_eff_rad, dist_m,
                              bond_volume_1000)


def washino_close_of_N(prefactor_N, cos_theta, reff_m, contact_angle_eff_rad, dist_m, bond_volume_1000):
    """:func:`washino_capillary_close_N` from its prefactor (:func:`washino_prefactor_N`) and ``cos(theta)``."""
    d = dist_m
    prefactor = -1.0 + np.sqrt(1.0 + 2.0 * bond_volume_1000 / (M_PI * reff_m * 1000.0 * d * d))
    d_sp = 0.5 * d * prefactor
    alpha = np.sqrt(d / reff_m * prefactor)
    sin_a = libm(math.sin, alpha)
    sin_at = libm(math.sin, alpha + contact_angle_eff_rad)
    return prefactor_N * (cos_theta / (1.0 + d / (2.0 * d_sp)) + sin_a * sin_at)


# ------------------------------------------------------------------------------- the kernel the replicas call


class CohesionParams(NamedTuple):
    """The per-case properties of a cohesion model as LIGGGHTS reads them (SI; arrays of shape ``(n,)``).

    ``energy_density`` (``cohesionEnergyDensity``, sjkr/sjkr2); ``surface_tension``, ``contact_angle_i_rad``,
    ``contact_angle_j_rad`` (``contactAngle`` of the two types, converted), ``fluid_viscosity``,
    ``min_separation_ratio``, ``max_separation_ratio``, ``liquid_i``, ``liquid_j`` (``surfaceLiquidContent``,
    fractions), ``bond_fraction`` (washino's ``lbVolumeFraction``) for the capillary models; unused ones 0.
    ``tangential_reduce``: whether the Coulomb cap sees the cohesion force.
    """

    energy_density: np.ndarray
    surface_tension: np.ndarray
    contact_angle_i_rad: np.ndarray
    contact_angle_j_rad: np.ndarray
    fluid_viscosity: np.ndarray
    min_separation_ratio: np.ndarray
    max_separation_ratio: np.ndarray
    liquid_i: np.ndarray
    liquid_j: np.ndarray
    bond_fraction: np.ndarray
    tangential_reduce: np.ndarray

    def take(self, index):
        """The parameters of the cases ``index``."""
        return CohesionParams(*(a[index] for a in self))


def cohesion_params(n, **values):
    """:class:`CohesionParams` of ``n`` cases from keyword arrays (missing ones 0, ``tangential_reduce`` False)."""
    fields = CohesionParams._fields
    bad = sorted(set(values) - set(fields))
    if bad:
        raise ValueError(f"unknown cohesion parameters {bad}; valid: {list(fields)}")
    out = []
    for name in fields:
        default = False if name == "tangential_reduce" else 0.0
        dtype = bool if name == "tangential_reduce" else float
        out.append(np.broadcast_to(np.asarray(values.get(name, default), dtype=dtype), (n,)).copy())
    return CohesionParams(*out)


class Contact(NamedTuple):
    """What a cohesion model sees of a contact (arrays ``(n,)``): ``wall`` (bool, one value for all cases),
    ``radius_i``, ``radius_j`` (LIGGGHTS' ``sidata.radj``: 0 for a wall's touching contact), ``radsum``
    (``radi`` on a wall), ``r`` (centre distance, wall: ``radi - overlap``), ``vn``."""

    wall: bool
    radius_i: np.ndarray
    radius_j: np.ndarray
    radsum: np.ndarray
    r: np.ndarray
    vn: np.ndarray


class CohesionForce(NamedTuple):
    """A cohesion model's contribution: ``fn`` the normal force (N, along ``en``), ``ft_per_vtr`` the
    coefficient of ``vtr`` of its tangential viscous force (N s/m; None: no tangential part), ``acting``
    (bool: a force update happens, ``has_force_update``), ``bridge`` (the ``contflag`` history after the step)."""

    fn: np.ndarray
    ft_per_vtr: np.ndarray | None
    acting: np.ndarray
    bridge: np.ndarray | None = None


class CohesionKernel(NamedTuple):
    """One cohesion model for the replicas: ``touching(p, contact, bridge)`` and, for the models that act across
    a gap, ``close(p, contact, bridge)`` (both give a :class:`CohesionForce`); ``contact_distance_factor(p)``:
    the factor it registers (1 for sjkr)."""

    name: str
    touching: Callable
    close: Callable | None = None
    contact_distance_factor: Callable = lambda p: np.ones_like(p.energy_density)
    forms_apart: bool = False  # the bridge forms on approach at its rupture distance (washino), not at contact
    formation_m: Callable | None = None  # forms_apart: (p, c) -> (distMax, break distance), the dists it forms below
    walls_and_pairs: bool = False  # its touching takes a Contact whose ``wall`` is one bool per case


def _sjkr_touching(area_wall, area_pair):
    def touching(p, c, bridge=None):
        if isinstance(c.wall, np.ndarray):  # walls and pairs in one call (the reference's lanes): each its area
            area = np.where(c.wall, area_wall(c.radius_i, c.r), area_pair(c.r, c.radius_i, c.radius_j))
        else:
            area = area_wall(c.radius_i, c.r) if c.wall else area_pair(c.r, c.radius_i, c.radius_j)
        fn = sjkr_force_N(p.energy_density, area)
        return CohesionForce(fn, None, np.ones(fn.shape, dtype=bool), bridge)
    return touching


SJKR = CohesionKernel("sjkr", _sjkr_touching(sjkr_area_wall_m2, sjkr_area_pair_m2), walls_and_pairs=True)
SJKR2 = CohesionKernel("sjkr2", _sjkr_touching(sjkr2_area_wall_m2, sjkr2_area_pair_m2), walls_and_pairs=True)


def contact_angle_eff_rad(contact_angle_i_rad, contact_angle_j_rad):
    """The effective contact angle the capillary models use, as LIGGGHTS 3.8.0 (Debian's binary) computes it.

    The source reads ``contactAngleEff = 0.5 * (contactAngle[itype] + contactAngle[jtype])`` (easo ``:210``,
    ``:309``; washino ``:272``, ``:368``).  Debian's ``/usr/bin/liggghts`` gives the forces of
    ``0.5 * theta_i * theta_j`` instead, to the last bit (measured on contact angles 0/0, 20/20, 40/40 and
    20/40 degrees, pairs and walls: ``tests/e2e/test_cohesion_liggghts.py``; docs/cohesion.md).  For 20 degrees
    that is 3.5 degrees.  The replicas follow the binary.
    """
    return 0.5 * (contact_angle_i_rad * contact_angle_j_rad)


def contact_angle_eff_source_rad(contact_angle_i_rad, contact_angle_j_rad):
    """``0.5 * (contactAngle[itype] + contactAngle[jtype])``: what the source says (see :func:`contact_angle_eff_rad`)."""
    return 0.5 * (contact_angle_i_rad + contact_angle_j_rad)


def _theta(p):
    return contact_angle_eff_rad(p.contact_angle_i_rad, p.contact_angle_j_rad)


def per_case(constants):
    """``constants(p, c) -> dict`` of a capillary model's per-case values (its volumes, coefficients, forces at
    contact: everything not of the contact's distance or speed), memoized: a replica or a reference calls its
    model thousands of times on the same cases.  An entry serves a call whose parameters are the same object
    (kept alive by the entry, so its ``id`` is not reused), whose radii have the same bytes and whose ``libm``
    mode (:func:`~mastercurve.physics.libm.using_numpy_ufuncs`) is the same: the same operations on the same
    doubles, so the same values.  Radii that are the same arrays as an entry's, and cannot change
    (:func:`_unchangeable`), are found by identity, without comparing their bytes (the reference's lanes,
    thousands of calls a round); a call with the same objects as the last one found so takes its entry without a
    lookup (a replica's steps, one call after another on the same case).  Its arrays are read-only, so a caller
    that changed one in place would fail, not change the next call's force."""
    cache, same_arrays = {}, {}
    last = [None, None, None, None, None, None, None]  # the last entry found by identity: mode, p, wall, radii, values

    def cached(p, c):
        mode = using_numpy_ufuncs()
        if (last[1] is p and last[3] is c.radius_i and last[4] is c.radius_j and last[5] is c.radsum
                and last[0] == mode and last[2] == c.wall):  # the same call as the last: its entry, without a lookup
            return last[6]
        radii = (c.radius_i, c.radius_j, c.radsum)
        ident = (mode, id(p), c.wall, *map(id, radii))
        hit = same_arrays.get(ident)
        if hit is not None and hit[0] is p and all(a is b for a, b in zip(hit[1], radii)):
            last[:] = [mode, p, c.wall, *radii, hit[2]]
            return hit[2]
        key = (mode, id(p), c.wall, *(_bytes_of(x) for x in radii))
        hit = cache.get(key)
        if hit is not None and hit[0] is p:
            values = hit[1]
        else:
            if len(cache) >= PER_CASE_CACHE_SIZE:
                cache.clear()
            values = {k: np.asarray(v) for k, v in constants(p, c).items()}
            for v in values.values():
                v.flags.writeable = False
            cache[key] = (p, values)
        if all(map(_unchangeable, radii)):  # the entry keeps the arrays alive: their ids are not reused
            if len(same_arrays) >= PER_CASE_CACHE_SIZE:
                same_arrays.clear()
            same_arrays[ident] = (p, radii, values)
            last[:] = [mode, p, c.wall, *radii, values]
        return values
    return cached


def _unchangeable(x):
    """Whether ``x`` is an array whose values cannot change: read-only and owning its data (not a view of
    another array, which could be written through)."""
    return isinstance(x, np.ndarray) and not x.flags.writeable and x.base is None


def _bytes_of(x):
    """``(shape, bytes)`` of ``x`` as doubles: equal exactly where the arrays are bit for bit the same."""
    arr = np.asarray(x, dtype=float)
    return arr.shape, arr.tobytes()


PER_CASE_CACHE_SIZE = 32  # entries of one model's per-case memo (:func:`per_case`): a check's contacts and lanes


def _easo_volumes(p, c, radj):
    vi = liquid_volume_1000(c.radius_i, p.liquid_i)
    vj = 0.0 * vi if c.wall else liquid_volume_1000(radj, p.liquid_j)
    return easo_bond_volumes_1000(c.radius_i, radj, c.radsum, vi, vj)


@per_case
def _easo_touching_constants(p, c):
    radj = c.radius_i if c.wall else c.radius_j  # easo :191
    _, _, vb = _easo_volumes(p, c, radj)
    reff = c.radius_i * radj / (c.radius_i + radj)
    vs = easo_scaled_volume(vb, c.radius_i, radj)
    _, b, cc = easo_capillary_parameters(vs, _theta(p))
    acting = vb >= SKIP_BOND_VOLUME_1000
    ft = viscous_tangential_coefficient(p.fluid_viscosity, reff, libm(math.log, 1.0 / p.min_separation_ratio))
    return dict(fcap=easo_capillary_touching_N(p.surface_tension, c.radius_i, radj, b, cc),
                stokes=stokes_prefactor_N_s_per_m(p.fluid_viscosity, reff), acting=acting,
                ft=np.where(acting, ft, 0.0), ones=np.ones_like(acting), bridge=np.ones_like(vb))


def _easo_touching(p, c, bridge):
    k = _easo_touching_constants(p, c)
    fvisc = viscous_normal_of_N(k["stokes"], c.vn, p.min_separation_ratio)
    # contflag = 1 (:198), also where the volume is skipped
    return CohesionForce(np.where(k["acting"], k["fcap"] + fvisc, 0.0), k["ft"], k["ones"], k["bridge"])


def _bridge_state(p, c, bridge, dist, dist_max, far, forms_apart):
    """Cases (i)-(iii) of easo ``:283-322`` / washino ``:374-381``: ``(active, breaks)``; ``far`` the break
    distance (:func:`break_distance_m`).  ``bridge`` None: a bridge exists (``contflag`` 1), ``breaks`` is None."""
    inside = (dist < dist_max) & (dist < far)
    if bridge is None:  # exists: breaks_far is dist > far, and exists | forms_apart holds
        return ~(dist > far) & inside, None
    exists = np.abs(bridge - 1.0) <= 1e-6  # MathExtraLiggghts::compDouble(contflag, 1.0, 1e-6)
    breaks_far = (dist > far) & exists
    active = ~breaks_far & inside & (exists | forms_apart)
    breaks = breaks_far | (~breaks_far & ~inside & exists)
    return active, breaks


def _close_constants(p, c, vb, radj):
    """The per-case values of the close path shared by easo and washino (:func:`_close_common`)."""
    reff = c.radius_i * radj / (c.radius_i + radj)
    theta = _theta(p)
    return dict(radj=radj, vb=vb, reff=reff, theta=theta, dist_max=lian_rupture_distance_m(vb, theta),
                far=break_distance_m(p.max_separation_ratio, c.radius_i, radj),
                stokes=stokes_prefactor_N_s_per_m(p.fluid_viscosity, reff), volume=vb >= SKIP_BOND_VOLUME_1000)


def _close_common(p, c, bridge, k, capillary, forms_apart):
    """The close path (easo ``:283-446``, washino ``:336-475``) from the model's per-case values ``k``
    (:func:`_close_constants` and the model's own) and its ``capillary(k, dist)``.  Its callers hold
    ``np.errstate(invalid="ignore", divide="ignore")`` (a NaN or inf where it acts not is masked).  ``bridge``
    None (the reference, in its bridge phase: one exists): the normal force alone, no tangential coefficient
    and no history (``ft_per_vtr``, ``bridge`` None)."""
    r = np.sqrt(c.r * c.r)  # :297, sqrt(scdata.rsq)
    dist = r - c.radius_i if c.wall else r - (c.radius_i + k["radj"])
    active, breaks = _bridge_state(p, c, bridge, dist, k["dist_max"], k["far"], forms_apart)
    ratio = np.maximum(p.min_separation_ratio, dist / k["reff"])
    fcap = capillary(k, dist)
    fvisc = viscous_normal_of_N(k["stokes"], c.vn, ratio)
    acting = active & k["volume"]
    if bridge is None:
        return CohesionForce(np.where(acting, fcap + fvisc, 0.0), None, acting)
    ft = viscous_tangential_of(k["stokes"], libm(math.log, 1.0 / ratio))
    new_bridge = np.where(active, 1.0, np.where(breaks, 0.0, bridge))
    return CohesionForce(np.where(acting, fcap + fvisc, 0.0), np.where(acting, ft, 0.0), acting, new_bridge)


@per_case
def _easo_close_constants(p, c):
    radj = c.radius_i if c.wall else c.radius_j  # easo :296
    vb = _easo_volumes(p, c, radj)[2]
    k = _close_constants(p, c, vb, radj)
    a, b, cc = easo_capillary_parameters(easo_scaled_volume(vb, c.radius_i, radj), k["theta"])
    return dict(k, a=a, b=b, c=cc, r2=larger_radius_m(c.radius_i, radj),
                prefactor=easo_capillary_prefactor_N(p.surface_tension, c.radius_i, radj))


def _easo_close(p, c, bridge):
    capillary = lambda k, dist: easo_capillary_close_of_N(k["prefactor"], k["r2"], dist, k["a"], k["b"], k["c"])
    return _close_common(p, c, bridge, _easo_close_constants(p, c), capillary, forms_apart=False)


def _washino_volume(p, c, radj):
    vi = liquid_volume_1000(c.radius_i, p.liquid_i)
    vj = 0.0 * vi if c.wall else liquid_volume_1000(radj, p.liquid_j)
    return washino_bond_volume_1000(vi, vj, p.bond_fraction)


@per_case
def _washino_touching_constants(p, c):
    radj = c.radius_j  # washino :239: sidata.radj, 0 on a wall
    vb = _washino_volume(p, c, radj)
    with np.errstate(invalid="ignore", divide="ignore"):
        reff = c.radius_i * radj / (c.radius_i + radj)
        ft = viscous_tangential_coefficient(p.fluid_viscosity, reff, libm(math.log, 1.0 / p.min_separation_ratio))
        acting = vb >= SKIP_BOND_VOLUME_1000
        prefactor = washino_touching_prefactor_N(p.surface_tension, reff, _theta(p))
        root = washino_touching_root_per_m(reff, vb)
        stokes = stokes_prefactor_N_s_per_m(p.fluid_viscosity, reff)
    return dict(radj=radj, acting=acting, prefactor=prefactor, root=root, stokes=stokes,
                ft=np.where(acting, ft, 0.0), ones=np.ones_like(acting), bridge=np.ones_like(vb))


def _washino_touching(p, c, bridge):
    k = _washino_touching_constants(p, c)
    dist = c.r - c.radius_i if c.wall else c.r - (c.radius_i + k["radj"])  # :241
    with np.errstate(invalid="ignore", divide="ignore"):
        fcap = washino_touching_of_N(k["prefactor"], k["root"], dist)
        fvisc = viscous_normal_of_N(k["stokes"], c.vn, p.min_separation_ratio)
    return CohesionForce(np.where(k["acting"], fcap + fvisc, 0.0), k["ft"], k["ones"], k["bridge"])


@per_case
def _washino_close_constants(p, c):
    radj = c.radius_i if c.wall else c.radius_j  # washino :343
    k = _close_constants(p, c, _washino_volume(p, c, radj), radj)
    return dict(k, prefactor=washino_prefactor_N(p.surface_tension, k["reff"]), cos=libm(math.cos, k["theta"]))


def _washino_close(p, c, bridge):
    capillary = lambda k, dist: washino_close_of_N(k["prefactor"], k["cos"], k["reff"], k["theta"], dist, k["vb"])
    return _close_common(p, c, bridge, _washino_close_constants(p, c), capillary, forms_apart=True)


def _washino_formation_m(p, c):
    """``(distMax, break distance)`` of :func:`_close_common` for washino (``:369, 374``): a bridge forms apart
    where ``dist`` is below both (case (ii) of :func:`_bridge_state`).  Per case: no ``dist`` in it."""
    k = _washino_close_constants(p, c)
    return k["dist_max"], k["far"]


EASO = CohesionKernel("easo/capillary/viscous", _easo_touching, _easo_close,
                      lambda p: capillary_contact_distance_factor(p.max_separation_ratio))
WASHINO = CohesionKernel("washino/capillary/viscous", _washino_touching, _washino_close,
                         lambda p: capillary_contact_distance_factor(p.max_separation_ratio), forms_apart=True,
                         formation_m=_washino_formation_m)


def coulomb_normal_force(fn_normal_N, cohesion_fn_N, tangential_reduce):
    """``sidata.Fn`` as the tangential model reads it (``tangential_model_history.h:175``): the normal model's
    force, plus the cohesion force only with ``tangential_reduce on`` (``cohesion_model_sjkr.h:100``)."""
    return np.where(tangential_reduce, fn_normal_N + cohesion_fn_N, fn_normal_N)


# ------------------------------------------------------------------------------- closed forms of the physics


def sjkr2_wall_stiffness_N_per_m(energy_density_J_per_m3, radius_m):
    """The stiffness sjkr2 subtracts on a wall: ``F_coh = -2 pi R k delta`` (``cohesion_model_sjkr2.h:96``)."""
    return 2.0 * np.pi * radius_m * energy_density_J_per_m3


def sjkr2_pair_stiffness_N_per_m(energy_density_J_per_m3, radius_i_m, radius_j_m):
    """The stiffness sjkr2 subtracts on a pair: ``2 pi (2 R*) k`` (``cohesion_model_sjkr2.h:98``)."""
    reff = radius_i_m * radius_j_m / (radius_i_m + radius_j_m)
    return 2.0 * np.pi * 2.0 * reff * energy_density_J_per_m3


# ------------------------------------------------------------------------ the 1-D wall replica's composition


class WallCohesion1D:
    """The cohesion of the 1-D wall replica (:func:`mastercurve.physics.integrator.liggghts_verlet`): a kernel,
    its per-case parameters and the per-case bridge history (``contflag``), compacted with the replica's cases.

    :meth:`force_z` gives the z-component LIGGGHTS adds to the contact's ``delta_F`` after the normal model's,
    for the touching cases (``surfacesIntersect``) and the close ones (``surfacesClose``: gap inside the wall's
    close window ``(cdf - 1) R``, ``fix_wall_gran.cpp:1066``); outside the window the history is zeroed
    (``:1145-1151``).  The sphere's tangential relative velocity is ``vz - vn en_z`` (``surface_model_default.h``
    with no spin and ``delta = (-0, -0, z)``), so the viscous models' tangential part enters too.
    """

    def __init__(self, kernel, params, bridge=None, contact_distance_factor=None,
                 close_on_wall=CLOSE_ON_PRIMITIVE_WALL):
        self.kernel = kernel
        self.close_on_wall = close_on_wall
        self.params = params
        n = params.energy_density.shape[0]
        self.bridge = np.zeros(n) if bridge is None else np.asarray(bridge, dtype=float).copy()
        cdf = kernel.contact_distance_factor(params) if contact_distance_factor is None else contact_distance_factor
        self.cdf = np.broadcast_to(np.asarray(cdf, dtype=float), (n,)).copy()

    def take(self, index):
        """The cases ``index`` (a new object)."""
        return WallCohesion1D(self.kernel, self.params.take(index), self.bridge[index], self.cdf[index],
                              self.close_on_wall)

    def reach_m(self, radius_m):
        """The largest gap at which a force can act: the close window ``(cdf - 1) R`` of models that act apart."""
        if self.kernel.close is None or not self.close_on_wall:
            return np.zeros_like(radius_m)
        return (self.cdf - 1.0) * radius_m

    def force_z(self, radius_m, z_m, vz_m_per_s, en_z, vn_m_per_s, overlap_m):
        """``(f_z, acting)``: what the cohesion model adds to ``delta_F_z`` and where a force update happens;
        updates the bridge history.  ``overlap = R - |z|`` (negative: the gap)."""
        touching = overlap_m >= 0.0  # fix_wall_gran.cpp:1066 (gap <= 0)
        gap = -overlap_m
        close = ~touching & (gap < (self.cdf - 1.0) * radius_m)  # fix_wall_gran.cpp:1031, 1066
        r_c = radius_m - overlap_m  # fix_wall_gran_base.h:181
        contact = Contact(True, radius_m, np.zeros_like(radius_m), radius_m, r_c, vn_m_per_s)
        vtr_z = vz_m_per_s - vn_m_per_s * en_z
        with np.errstate(invalid="ignore", divide="ignore"):
            t = self.kernel.touching(self.params, contact, self.bridge)
            fz = _assemble_z(t, en_z, vtr_z)
            acting = touching.copy()
            bridge = np.where(touching, 1.0 if t.bridge is None else t.bridge, self.bridge)
            if self.kernel.close is not None and self.close_on_wall:
                c = self.kernel.close(self.params, contact, self.bridge)
                fz = np.where(touching, fz, _assemble_z(c, en_z, vtr_z))
                acting |= close & c.acting
                bridge = np.where(close, c.bridge, bridge)
            bridge = np.where(touching | close, bridge, 0.0)  # out of the window: history zeroed
        self.bridge = bridge
        return np.where(acting, fz, 0.0), acting


def _assemble_z(force, en_z, vtr_z):
    """``fz = fn * en_z`` (sjkr ``:106-110``) or ``(Fcap + FviscN) * en_z + Ft3`` (easo ``:244-246``)."""
    if force.ft_per_vtr is None:
        return force.fn * en_z
    return force.fn * en_z + force.ft_per_vtr * vtr_z


def liggghts_initial_liquid_content(liquid_content):
    """The ``surfaceLiquidContent`` every atom starts with: ``surfaceLiquidContentInitial`` printed with ``%e``
    (7 significant digits) into the ``fix transportequation/scalar`` the model creates (easo ``:141-153``,
    washino ``:169-181``)."""
    arr = np.asarray(liquid_content, dtype=float)
    return np.vectorize(lambda c: float("%e" % c), otypes=[float])(arr) if arr.size else arr


# ------------------------------------------------------------------------------ the 3-D replica's composition


def _cross(a, b):
    """``a x b`` row by row as the cohesion models write it (easo ``:235-237``)."""
    out = np.empty_like(b)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


EMPTY_WINDOW_SHORTCUT = True  # Cohesion3D.close with no case in the window: its zeros without the model's call


class Cohesion3D:
    """The cohesion of the 3-D replica (:mod:`mastercurve.physics.verlet3d`): a kernel, its per-case parameters
    and the per-case bridge history (``contflag``).  It rides on the replica's ``MaterialCoefficients.cohesion``,
    so it is compacted with the cases (:meth:`take`).

    :meth:`touching` is the call between the normal and the tangential model (``contact_models.h:231-235``);
    :meth:`close` the ``surfacesClose`` path of the models that act across a gap.
    """

    def __init__(self, kernel, params, bridge=None, close_on_wall=CLOSE_ON_PRIMITIVE_WALL):
        self.kernel = kernel
        self.close_on_wall = close_on_wall
        self.params = params
        n = params.energy_density.shape[0]
        self.bridge = np.zeros(n) if bridge is None else np.asarray(bridge, dtype=float).copy()
        self.cdf = np.asarray(kernel.contact_distance_factor(params), dtype=float)

    def take(self, index):
        """The cases ``index`` (a new object)."""
        return Cohesion3D(self.kernel, self.params.take(index), self.bridge[index], self.close_on_wall)

    def touching(self, contact, fn, en, vtr, touch, cri, crj):
        """``(fn_coulomb, force, torque_i, torque_j)`` of the touching cases: the ``Fn`` the Coulomb cap sees
        (:func:`coulomb_normal_force`), and what the model adds to ``delta_F`` and ``delta_torque``
        (``(Fcap + FviscN) en + Ft`` on i, minus on j; torque ``-cr (en x Ft)``; easo ``:244-271``)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            c = self.kernel.touching(self.params, contact, self.bridge)
        fn_coh = np.where(touch, c.fn, 0.0)
        if c.bridge is not None:
            self.bridge = np.where(touch, c.bridge, self.bridge)
        force = fn_coh[:, None] * en
        ti = tj = None
        if c.ft_per_vtr is not None:
            ft = np.where(touch, c.ft_per_vtr, 0.0)[:, None] * vtr
            force = force + ft
            tor = _cross(en, ft)
            ti = -cri[:, None] * tor
            tj = None if crj is None else -crj[:, None] * tor
        return coulomb_normal_force(fn, fn_coh, self.params.tangential_reduce), force, ti, tj

    def close_window(self, gap_m, radius_i_m, radius_j_m=None):
        """Cases in the close-but-apart window (``fix_wall_gran.cpp:1066``; pairs ``pair_gran_base.h:414`` is
        tested by the caller on ``rsq``)."""
        if self.kernel.close is None or (radius_j_m is None and not self.close_on_wall):
            return np.zeros(gap_m.shape, dtype=bool)
        return (gap_m > 0.0) & (gap_m < close_window_gap_m(self.cdf, radius_i_m, radius_j_m))

    def idle_apart(self, dist_m, radius_i_m, radius_j_m=None):
        """Where a step of the close path (:meth:`close`) at the surface distance ``dist_m`` (shape ``(..., n)``)
        changes nothing: no force and the bridge history as it is.  That is where no bridge exists (``contflag``
        not 1, :func:`_bridge_state`) and, for a model that forms one apart (washino), ``dist`` is not below both
        ``distMax`` and the break distance: case (ii) of :func:`_bridge_state` then neither forms nor breaks one.
        ``radius_j_m`` None: a wall."""
        idle = ~(np.abs(self.bridge - 1.0) <= 1e-6)  # not compDouble(contflag, 1.0, 1e-6)
        shape = np.broadcast_shapes(np.shape(dist_m), idle.shape)
        if self.kernel.close is None or not self.kernel.forms_apart:
            return np.broadcast_to(idle, shape)
        if self.kernel.formation_m is None:  # where it forms one is not known: never idle
            return np.zeros(shape, dtype=bool)
        wall = radius_j_m is None
        radj = radius_i_m if wall else radius_j_m
        zero = np.zeros_like(radius_i_m)
        with np.errstate(invalid="ignore", divide="ignore"):
            dist_max, far = self.kernel.formation_m(self.params, Contact(wall, radius_i_m, radj, zero, zero, zero))
        return idle & ~((dist_m < dist_max) & (dist_m < far))

    def close(self, contact, en, d, rinv, vr, wi, wj, window, touch, wall):
        """``(force, torque_i, torque_j)`` of the cases in the close window (zero elsewhere), easo ``:274-446``;
        updates the bridge history (a wall's is zeroed outside its window, ``fix_wall_gran.cpp:1145-1151``)."""
        n = en.shape[0]
        zero = np.zeros((n, 3))
        if self.kernel.close is None or (EMPTY_WINDOW_SHORTCUT and not window.any()):  # zeros, the history kept
            if wall:
                self.bridge = np.where(window | touch, self.bridge, 0.0)
            return zero, zero, zero
        vn = vr[:, 0] * en[:, 0] + vr[:, 1] * en[:, 1] + vr[:, 2] * en[:, 2]
        vt = vr - vn[:, None] * en
        ri = contact.radius_i
        rj = ri if wall else contact.radius_j
        if wall:
            wr = (ri[:, None] * wi) * rinv[:, None]
        else:
            wr = (ri[:, None] * wi + rj[:, None] * wj) * rinv[:, None]
        vtr = np.empty_like(vt)
        vtr[:, 0] = vt[:, 0] - (d[:, 2] * wr[:, 1] - d[:, 1] * wr[:, 2])
        vtr[:, 1] = vt[:, 1] - (d[:, 0] * wr[:, 2] - d[:, 2] * wr[:, 0])
        vtr[:, 2] = vt[:, 2] - (d[:, 1] * wr[:, 0] - d[:, 0] * wr[:, 1])
        with np.errstate(invalid="ignore", divide="ignore"):
            c = self.kernel.close(self.params, contact._replace(vn=vn), self.bridge)
        acting = window & c.acting
        ft = np.where(acting, c.ft_per_vtr, 0.0)[:, None] * vtr
        force = np.where(acting, c.fn, 0.0)[:, None] * en + ft
        tor = _cross(en, ft)
        ti = -ri[:, None] * tor
        tj = -rj[:, None] * tor
        bridge = np.where(window, c.bridge, self.bridge)
        if wall:
            bridge = np.where(window | touch, bridge, 0.0)
        self.bridge = bridge
        return np.where(acting[:, None], force, 0.0), np.where(acting[:, None], ti, 0.0), \
            np.where(acting[:, None], tj, 0.0)

    def close_on_line(self, contact, en, vr, window):
        """The ``x`` component of :meth:`close`'s force on sphere i for pairs on the ``x`` axis without spin
        (:func:`mastercurve.physics.verlet3d.head_on_impact`; ``en``, ``vr``: the ``x`` components): the same
        operations on it, the ``y`` and ``z`` terms (zeros) left out and no torque; updates the bridge history."""
        if self.kernel.close is None or (EMPTY_WINDOW_SHORTCUT and not window.any()):  # zeros, the history kept
            return np.zeros_like(en)
        vn = vr * en
        vtr = vr - vn * en  # vt, and vtr = vt - (d x wr) with d and wr zero but in x
        with np.errstate(invalid="ignore", divide="ignore"):
            c = self.kernel.close(self.params, contact._replace(vn=vn), self.bridge)
        acting = window & c.acting
        force = np.where(acting, c.fn, 0.0) * en + np.where(acting, c.ft_per_vtr, 0.0) * vtr
        self.bridge = np.where(window, c.bridge, self.bridge)
        return np.where(acting, force, 0.0)



# ------------------------------------------------------ one case of the 3-D composition on a line, in Python floats


class ScalarCohesion(NamedTuple):
    """One head-on pair of a :class:`Cohesion3D`, or one sphere of a :class:`WallCohesion1D`, in Python floats
    (:func:`scalar_cohesion`), for :func:`mastercurve.physics.verlet3d_lanes.pair_on_line_case`.

    ``touching(r, vn, bridge) -> (fn, ft_per_vtr, bridge)``: the kernel's :class:`CohesionForce` of a touching
    contact at the centre distance ``r`` (``ft_per_vtr`` None for sjkr, sjkr2; ``bridge`` the history after the
    step, the one given where the kernel keeps it).  ``close(r, vn, bridge) -> (fn, ft_per_vtr, acting,
    bridge)``: its close path (None for the models with none).  ``cdf``: its contact distance factor;
    ``tangential_reduce``; ``bridge``: the case's history at the start.  The 1-D wall replica's case
    (:func:`mastercurve.physics.integrator.liggghts_verlet`) reads its touching path, ``cdf`` and ``bridge``."""

    touching: Callable
    close: Callable | None
    cdf: float
    tangential_reduce: bool
    bridge: float


def float_maximum(a, b):
    """``np.maximum(a, b)`` of two floats: NaN if either is (the float twins' ``np.maximum``)."""
    if a != a or b != b:
        return math.nan
    return a if a >= b else b


def scalar_cohesion(cohesion, i, radius_i_m, radius_j_m=None):
    """Case ``i`` of ``cohesion`` (a :class:`Cohesion3D` of sphere pairs, radii ``radius_i_m``, ``radius_j_m``;
    or with ``radius_j_m`` None a :class:`WallCohesion1D`, whose close path it leaves out) as a
    :class:`ScalarCohesion`, or None for a kernel it has no twin of.

    Its per-case values are the kernel's own (the memoized constants of ``_easo_touching_constants`` and the
    others, on one-element arrays), its per-step formulas the same functions on floats (``libm`` calls the C
    library on floats, as on each element of an array), composed as the kernels compose them
    (:func:`_sjkr_touching`, :func:`_easo_touching`, :func:`_washino_touching`, :func:`_close_common` and
    :func:`_bridge_state`): the same operations in the same order, the branch a ``np.where`` takes computed
    alone.  An operation whose float form raises (a division by zero, the ``sqrt`` or ``log`` of a negative:
    NumPy gives inf or NaN there) stops the caller, which then takes the NumPy path
    (:func:`mastercurve.physics.verlet3d.head_on_impact`, :func:`mastercurve.physics.integrator.liggghts_verlet`)."""
    kernel = cohesion.kernel
    wall = radius_j_m is None
    p = cohesion.params.take(np.array([i]))
    ri = np.array([float(radius_i_m)])
    rj = np.zeros(1) if wall else np.array([float(radius_j_m)])
    radsum = ri if wall else ri + rj  # WallCohesion1D.force_z's contact, or the pair's geometry
    contact = Contact(wall, ri, rj, radsum, radsum, np.zeros(1))
    r_i = float(radius_i_m)
    r_j = 0.0 if wall else float(radius_j_m)
    item = lambda x: float(np.asarray(x).reshape(-1)[0])
    minsep = item(p.min_separation_ratio)
    if kernel is SJKR or kernel is SJKR2:
        if wall:
            area_wall = sjkr_area_wall_m2 if kernel is SJKR else sjkr2_area_wall_m2
            area = lambda r, ri_, rj_: area_wall(ri_, r)
        else:
            area = sjkr_area_pair_m2 if kernel is SJKR else sjkr2_area_pair_m2
        density = item(p.energy_density)

        def touching(r, vn, bridge):  # _sjkr_touching
            return sjkr_force_N(density, area(r, r_i, r_j)), None, bridge
    elif kernel is EASO:
        k = _easo_touching_constants(p, contact)
        fcap, stokes, acting, ft = item(k["fcap"]), item(k["stokes"]), bool(k["acting"][0]), item(k["ft"])
        bridge1 = item(k["bridge"])

        def touching(r, vn, bridge):  # _easo_touching
            fvisc = viscous_normal_of_N(stokes, vn, minsep)
            return (fcap + fvisc if acting else 0.0), ft, bridge1
    elif kernel is WASHINO:
        k = _washino_touching_constants(p, contact)
        radj, prefactor, root = item(k["radj"]), item(k["prefactor"]), item(k["root"])
        stokes, acting, ft, bridge1 = item(k["stokes"]), bool(k["acting"][0]), item(k["ft"]), item(k["bridge"])

        def touching(r, vn, bridge):  # _washino_touching
            dist = r - r_i if wall else r - (r_i + radj)
            fcap = washino_touching_of_N(prefactor, root, dist)
            fvisc = viscous_normal_of_N(stokes, vn, minsep)
            return (fcap + fvisc if acting else 0.0), ft, bridge1
    else:
        return None
    close = None
    if not wall and (kernel is EASO or kernel is WASHINO):
        if kernel is EASO:
            k = _easo_close_constants(p, contact)
            a, b, c, r2, pre = (item(k[n]) for n in ("a", "b", "c", "r2", "prefactor"))
            capillary = lambda dist: easo_capillary_close_of_N(pre, r2, dist, a, b, c)
        else:
            k = _washino_close_constants(p, contact)
            pre, cos, reff_, theta, vb = (item(k[n]) for n in ("prefactor", "cos", "reff", "theta", "vb"))
            capillary = lambda dist: float(washino_close_of_N(pre, cos, reff_, theta, dist, vb))
        radj, reff, dist_max, far, stokes = (item(k[n]) for n in ("radj", "reff", "dist_max", "far", "stokes"))
        volume, forms_apart = bool(k["volume"][0]), kernel.forms_apart

        def close(r, vn, bridge):  # _close_common with _bridge_state
            dist = math.sqrt(r * r) - (r_i + radj)
            exists = abs(bridge - 1.0) <= 1e-6
            breaks_far = dist > far and exists
            inside = dist < dist_max and dist < far
            active = not breaks_far and inside and (exists or forms_apart)
            breaks = breaks_far or (not breaks_far and not inside and exists)
            new_bridge = 1.0 if active else (0.0 if breaks else bridge)
            if not (active and volume):
                return 0.0, 0.0, False, new_bridge
            ratio = float_maximum(minsep, dist / reff)
            fvisc = viscous_normal_of_N(stokes, vn, ratio)
            ft = viscous_tangential_of(stokes, libm(math.log, 1.0 / ratio))
            return capillary(dist) + fvisc, ft, True, new_bridge
    return ScalarCohesion(touching, close, item(np.broadcast_to(cohesion.cdf, cohesion.bridge.shape)[i]),
                          bool(cohesion.params.tangential_reduce[i]), float(cohesion.bridge[i]))


def hertz_sjkr2_resting_overlap_m(youngs_eff_Pa, radius_eff_m, cohesion_stiffness_N_per_m):
    """The resting overlap of ``model hertz`` with ``sjkr2`` (no gravity): ``4/3 Y* sqrt(R) d^(3/2) = kc d``,
    ``d = (3 kc / (4 Y* sqrt(R)))^2`` with ``kc`` = :func:`sjkr2_wall_stiffness_N_per_m` (wall) or
    :func:`sjkr2_pair_stiffness_N_per_m` (pair, ``R = R*``)."""
    return (3.0 * cohesion_stiffness_N_per_m / (4.0 * youngs_eff_Pa * np.sqrt(radius_eff_m))) ** 2


def hertz_sjkr2_velocity_scale_m_per_s(youngs_eff_Pa, radius_eff_m, cohesion_stiffness_N_per_m, mass_kg):
    """``v* = sqrt(kc d^2 / m)`` with ``d`` the resting overlap: hertz + sjkr2 without gravity is self-similar in
    ``(d, v*)``, so its sticking speed is ``v* f(beta)`` and scales as ``k^(5/2) / (Y*^2 sqrt(rho))``."""
    d = hertz_sjkr2_resting_overlap_m(youngs_eff_Pa, radius_eff_m, cohesion_stiffness_N_per_m)
    return np.sqrt(cohesion_stiffness_N_per_m * d * d / mass_kg)
