"""The Rayleigh and Hertz time-step criteria exactly as LIGGGHTS' ``fix check/timestep/gran`` computes them.

Source: LIGGGHTS-PUBLIC ``src/fix_check_timestep_gran.cpp`` (3.8; the lines
cited are of that file) and ``src/global_properties.cpp`` (``createYeff``).

Per particle ``i`` of the fix's group (``calc_rayleigh_hertz_estims``):

* lines 261-262, with ``Y``, ``nu`` the ``youngsModulus`` and ``poissonsRatio``
  of the particle's own type::

      G   = Y / (2 (nu + 1))
      t_R = M_PI r sqrt(rho / G) / (0.1631 nu + 0.8766)

  and the fix keeps the smallest ``t_R`` over the particles (line 263);
* line 318: the largest relative speed
  ``v_rel = max(2 v_max, v_max + v_mesh_max)``, ``v_max`` the largest particle
  speed, raised to the fix's ``vmax`` keyword if that is larger (lines
  278-279), ``v_mesh_max`` the largest node speed of a moving mesh of the
  (last) mesh ``wall/gran``;
* lines 329-351, only if ``v_rel != 0`` (``compDouble``, line 328): for every
  type ``ti`` and every particle of that type -- the test
  ``type[i] != ti || type[i] != tj`` (line 339) keeps only ``tj == ti``, so
  only like-type pairs enter -- ::

      meff = 4 r^3 M_PI / 3 rho              (line 340: the particle's whole mass, not m/2)
      reff = r / 2                            (line 341)
      t_H  = 2.87 pow(meff^2 / (reff Yeff^2 v_rel), 0.2)   (line 348)

  with ``Yeff[ti][ti] = 1 / ((1 - pow(nu, 2)) / Y + (1 - pow(nu, 2)) / Y)``
  (``global_properties.cpp`` line 432); the fix keeps the smallest, starting
  from 1e6 s (line 325), so ``t_H = 1e6`` s when ``v_rel`` is 0;
* lines 186-187: ``fraction_rayleigh = dt / t_R``, ``fraction_hertz = dt / t_H``
  (``f_ID[1]``, ``f_ID[2]``; the warning prints them times 100 with ``%f``).

The functions below evaluate these expressions operation for operation (the
same C ``pow``, ``sqrt`` and ``M_PI``), so for the same particles they return
LIGGGHTS' numbers bit for bit (``tests/e2e/test_timestep_criteria.py`` checks
this against the fix's ``f_ID[1]`` and ``f_ID[2]``).  Note what the fix does
*not* do: wall contacts, unlike-type pairs and the pair's ``m*``, ``R*`` are
not considered, and ``t_H`` uses the particle mass with ``r/2`` (the
like-sphere pair's ``R*``).  Arrays broadcast.
"""

from __future__ import annotations

import math

import numpy as np

from .effective import effective_youngs_modulus_Pa

RAYLEIGH_NU_SLOPE = 0.1631  # fix_check_timestep_gran.cpp line 262
RAYLEIGH_NU_OFFSET = 0.8766  # line 262
HERTZ_PREFACTOR = 2.87  # line 348
HERTZ_TIME_START_S = 1000000.0  # line 325: the minimum starts here (and stays if v_rel == 0)


def rayleigh_time_s(radius_m, density_kg_per_m3, youngs_modulus_Pa, poisson_ratio):
    """``t_R = M_PI r sqrt(rho / G) / (0.1631 nu + 0.8766)``, ``G = Y / (2 (nu + 1))`` (lines 261-262)."""
    r, rho, y, nu = (np.asarray(a, dtype=float) for a in (radius_m, density_kg_per_m3, youngs_modulus_Pa,
                                                          poisson_ratio))
    shear_mod = y / (2. * (nu + 1.))
    return math.pi * r * np.sqrt(rho / shear_mod) / (RAYLEIGH_NU_SLOPE * nu + RAYLEIGH_NU_OFFSET)


def relative_speed_max_m_per_s(particle_speed_max, mesh_speed_max=0.0, vmax_keyword=0.0):
    """``max(2 v, v + v_mesh)`` with ``v = max(v_max, vmax keyword)`` (lines 278-279 and 318)."""
    vmax_sqr = float(particle_speed_max) ** 2
    if float(vmax_keyword) ** 2 > vmax_sqr:
        vmax_sqr = float(vmax_keyword) ** 2
    return max(2. * math.sqrt(vmax_sqr), math.sqrt(vmax_sqr) + math.sqrt(float(mesh_speed_max) ** 2))


def hertz_time_s(radius_m, density_kg_per_m3, youngs_eff_Pa, relative_speed_m_per_s):
    """``t_H = 2.87 pow(meff^2 / (reff Yeff^2 v_rel), 0.2)``, ``meff = 4 r^3 M_PI / 3 rho``, ``reff = r / 2``.

    Lines 340-348.  ``youngs_eff_Pa`` is ``Yeff`` of the particle's type with itself
    (:func:`~mastercurve.physics.effective.effective_youngs_modulus_Pa`).  Returns ``inf`` where ``v_rel`` is 0 (the fix then
    keeps its start value 1e6 s; :func:`timestep_fractions` does that).
    """
    r, rho, y_eff, v = (np.asarray(a, dtype=float) for a in (radius_m, density_kg_per_m3, youngs_eff_Pa,
                                                             relative_speed_m_per_s))
    meff = 4. * r * r * r * math.pi / 3. * rho
    reff = r / 2.
    with np.errstate(divide="ignore"):
        return HERTZ_PREFACTOR * np.power(meff * meff / (reff * y_eff * y_eff * v), 0.2)


def timestep_fractions(dt_s, radius_m, density_kg_per_m3, atom_type, youngs_modulus_Pa, poisson_ratio,
                       particle_speed_max_m_per_s, mesh_speed_max_m_per_s=0.0, vmax_keyword_m_per_s=0.0):
    """``(fraction_rayleigh, fraction_hertz)`` of ``fix check/timestep/gran`` for a set of particles.

    Parameters
    ----------
    dt_s : float
        The time step.
    radius_m, density_kg_per_m3 : array_like, shape (n,)
        The particles of the fix's group.
    atom_type : array_like of int, shape (n,)
        Their atom types (1-based).
    youngs_modulus_Pa, poisson_ratio : sequence
        The ``peratomtype`` tables (entry ``t - 1`` for type ``t``).
    particle_speed_max_m_per_s : float
        The largest particle speed at that step.
    mesh_speed_max_m_per_s, vmax_keyword_m_per_s : float
        The largest node speed of a moving mesh; the fix's ``vmax`` keyword.

    Returns
    -------
    (float, float)
        ``dt / min t_R`` and ``dt / min t_H`` (lines 186-187).
    """
    r = np.atleast_1d(np.asarray(radius_m, dtype=float))
    rho = np.atleast_1d(np.asarray(density_kg_per_m3, dtype=float))
    t = np.atleast_1d(np.asarray(atom_type, dtype=int))
    y = np.asarray(youngs_modulus_Pa, dtype=float)[t - 1]
    nu = np.asarray(poisson_ratio, dtype=float)[t - 1]
    t_r = float(np.min(rayleigh_time_s(r, rho, y, nu)))
    v_rel = relative_speed_max_m_per_s(particle_speed_max_m_per_s, mesh_speed_max_m_per_s, vmax_keyword_m_per_s)
    t_h = HERTZ_TIME_START_S
    if v_rel != 0.0:  # compDouble(v_rel, 0.0) with LIGGGHTS' small tolerance; a zero speed is the case that matters
        t_h = min(t_h, float(np.min(hertz_time_s(r, rho, effective_youngs_modulus_Pa(y, nu, y, nu), v_rel))))
    return dt_s / t_r, dt_s / t_h
