"""What LIGGGHTS' linear normal models put into the contact: ``kn`` (N/m) and ``gamman`` (N s/m).

Derived from the LIGGGHTS 3.8 source (read, not copied):

* ``model hooke`` (``normal_model_hooke.h``, ``surfacesIntersect``) computes
  the spring and the dashpot per contact from material properties,

      kn     = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5),
      gamman = sqrt(4 m* kn ln(e)^2 / (ln(e)^2 + pi^2)),

  with ``V`` the ``characteristicVelocity``, ``e`` the
  ``coefficientRestitution`` of the type pair, ``Y*`` of
  :func:`~mastercurve.physics.effective.effective_youngs_modulus_Pa` (``global_properties.cpp``,
  ``createYeff``) and ``m*``, ``R*`` of :mod:`mastercurve.physics.effective` (``pair_gran_base.h`` for two spheres,
  ``fix_wall_gran_base.h`` for a wall: the sphere's own mass and radius).
  ``gamman`` is Tsuji's inverse: it gives exactly ``e`` *without* gravity.
* ``model hooke/stiffness`` (``normal_model_hooke_stiffness.h``) takes ``kn``
  from the ``kn`` table and the dashpot from ``gamman_abs`` (N s/m) with
  ``absolute_damping on``, or from ``gamman`` (1/s) times ``m*`` with
  ``absolute_damping off``: :func:`hooke_stiffness_gamman_N_s_per_m`.

In SI units LIGGGHTS' ``force->nktv2p`` is 1, so no conversion enters.
"""

from __future__ import annotations

import math

import numpy as np

from .effective import log_restitution
from .libm import libm

KT_TO_KN_USER = 0.285714286  # normal_model_hooke.h:271, the literal of ktToKnUser on ("2/7"), not the double nearest 2/7


def hooke_kn_N_per_m(youngs_eff_Pa, radius_eff_m, mass_eff_kg, characteristic_velocity_m_per_s):
    """Spring ``kn`` of ``model hooke`` (``normal_model_hooke.h``).

    ``kn = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^0.2``: the
    linear spring whose peak overlap at impact speed ``V`` equals Hertz's.
    """
    y, r, m, v = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        youngs_eff_Pa, radius_eff_m, mass_eff_kg, characteristic_velocity_m_per_s)))
    sqrt_r = np.sqrt(r)
    # pow of the C library, as LIGGGHTS (numpy's may be a SIMD kernel that differs in the last bit)
    return 16.0 / 15.0 * sqrt_r * y * libm(math.pow, 15.0 * m * v * v / (16.0 * sqrt_r * y), 0.2)


def hooke_gamman_N_s_per_m(mass_eff_kg, kn_N_per_m, restitution):
    """Dashpot ``gamman`` of ``model hooke`` (``normal_model_hooke.h``).

    ``gamman = sqrt(4 m* kn ln(e)^2 / (ln(e)^2 + pi^2))``, an absolute
    dashpot in N s/m.  Raises ``ValueError`` unless ``0 < e <= 1`` (LIGGGHTS
    takes ``log(e)``: ``e = 0`` gives NaN there).
    """
    e = np.asarray(restitution, dtype=float)
    if np.any(~((e > 0.0) & (e <= 1.0))):
        bad = float(np.atleast_1d(e)[~((np.atleast_1d(e) > 0.0) & (np.atleast_1d(e) <= 1.0))][0])
        raise ValueError(f"coefficientRestitution = {bad!r}: model hooke needs 0 < e <= 1 (it takes log(e))")
    return hooke_gamman_of_log(mass_eff_kg, kn_N_per_m, log_restitution(e))


def hooke_gamman_of_log(mass_eff_kg, kn_N_per_m, log_e):
    """``gamman = sqrt(4 m* kn ln(e)^2 / (ln(e)^2 + pi^2))`` from ``ln e`` (``normal_model_hooke.h:276``)."""
    log_sq = np.asarray(log_e, dtype=float) * log_e
    return np.sqrt(4.0 * np.asarray(mass_eff_kg, dtype=float) * np.asarray(kn_N_per_m, dtype=float) * log_sq
                   / (log_sq + np.pi * np.pi))


def hooke_coefficients_3d(material, radius_eff_m, mass_eff_kg):
    """``(kn, kt, gamman, gammat)`` of ``model hooke`` for the 3-D replica (``normal_model_hooke.h:244, 269-279``).

    Constant over a contact (they depend on ``R*``, ``m*`` and the materials only).  ``material`` holds
    ``youngs_eff_Pa``, ``char_vel_m_per_s``, ``log_restitution``, ``kt_to_kn`` and ``tangential_damping`` per
    case (:class:`mastercurve.physics.verlet3d.MaterialCoefficients`): ``kt = kn``, or
    :data:`KT_TO_KN_USER` ``kn`` with ``ktToKnUser on``; ``gammat = gamman``, or 0 with
    ``tangential_damping off``.  ``kn /= nktv2p``: ``nktv2p = 1`` in SI.
    """
    kn = hooke_kn_N_per_m(material.youngs_eff_Pa, radius_eff_m, mass_eff_kg, material.char_vel_m_per_s)
    kt = np.where(material.kt_to_kn, kn * KT_TO_KN_USER, kn)
    gamman = hooke_gamman_of_log(mass_eff_kg, kn, material.log_restitution)
    gammat = np.where(material.tangential_damping, gamman, 0.0)
    return kn, kt, gamman, gammat


def hooke_stiffness_gamman_N_s_per_m(gamman_table_value, mass_eff_kg, absolute_damping):
    """Dashpot of ``model hooke/stiffness`` in N s/m (``normal_model_hooke_stiffness.h``).

    ``absolute_damping on``: the ``gamman_abs`` table value as is (N s/m).
    ``absolute_damping off`` (the default): the ``gamman`` table value (1/s)
    times ``m*``, so the same table gives different dashpots to different masses.
    """
    value = np.asarray(gamman_table_value, dtype=float)
    return value if absolute_damping else value * np.asarray(mass_eff_kg, dtype=float)
