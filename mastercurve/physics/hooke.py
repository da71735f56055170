"""What LIGGGHTS' linear normal models put into the contact: ``kn`` (N/m) and ``gamman`` (N s/m).

Derived from the LIGGGHTS 3.8 source (read, not copied):

* ``model hooke`` (``normal_model_hooke.h``, ``surfacesIntersect``) computes
  the spring and the dashpot per contact from material properties,

      kn     = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5),
      gamman = sqrt(4 m* kn ln(e)^2 / (ln(e)^2 + pi^2)),

  with ``V`` the ``characteristicVelocity``, ``e`` the
  ``coefficientRestitution`` of the type pair, ``Y*`` of
  :func:`effective_youngs_modulus_Pa` (``global_properties.cpp``,
  ``createYeff``) and ``m*``, ``R*`` of :func:`effective_mass_kg`,
  :func:`effective_radius_m` (``pair_gran_base.h`` for two spheres,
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

from .effective import effective_mass_kg, effective_radius_m, effective_youngs_modulus_Pa  # noqa: F401 (re-exported)


def hooke_kn_N_per_m(youngs_eff_Pa, radius_eff_m, mass_eff_kg, characteristic_velocity_m_per_s):
    """Spring ``kn`` of ``model hooke`` (``normal_model_hooke.h``).

    ``kn = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^0.2``: the
    linear spring whose peak overlap at impact speed ``V`` equals Hertz's.
    """
    y, r, m, v = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (
        youngs_eff_Pa, radius_eff_m, mass_eff_kg, characteristic_velocity_m_per_s)))
    sqrt_r = np.sqrt(r)
    # pow of the C library, as LIGGGHTS (numpy's may be a SIMD kernel that differs in the last bit)
    return 16.0 / 15.0 * sqrt_r * y * _libm_pow(15.0 * m * v * v / (16.0 * sqrt_r * y), 0.2)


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
    log_e = _libm(math.log, e)  # createCoeffRestLog: log of the C library
    log_sq = log_e * log_e
    return np.sqrt(4.0 * np.asarray(mass_eff_kg, dtype=float) * np.asarray(kn_N_per_m, dtype=float) * log_sq
                   / (log_sq + np.pi * np.pi))


def hooke_stiffness_gamman_N_s_per_m(gamman_table_value, mass_eff_kg, absolute_damping):
    """Dashpot of ``model hooke/stiffness`` in N s/m (``normal_model_hooke_stiffness.h``).

    ``absolute_damping on``: the ``gamman_abs`` table value as is (N s/m).
    ``absolute_damping off`` (the default): the ``gamman`` table value (1/s)
    times ``m*``, so the same table gives different dashpots to different masses.
    """
    value = np.asarray(gamman_table_value, dtype=float)
    return value if absolute_damping else value * np.asarray(mass_eff_kg, dtype=float)


def _libm(fn, values):
    """``fn`` (a :mod:`math` function, i.e. the C library's) element by element."""
    arr = np.asarray(values, dtype=float)
    return np.array([fn(float(v)) for v in arr.ravel()]).reshape(arr.shape)


def _libm_pow(base, exponent):
    return _libm(lambda x: math.pow(x, exponent), base)
