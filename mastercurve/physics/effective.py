"""Effective quantities of a contact as LIGGGHTS forms them: ``Y*``, ``G*``, ``m*``, ``R*``, ``ln e``, ``beta``.

One home for each formula; the contact laws of :mod:`mastercurve.models` and
the physics modules import them from here.
"""

from __future__ import annotations

import math

import numpy as np

from .libm import libm


def effective_youngs_modulus_Pa(youngs_Pa, poisson, youngs_wall_Pa, poisson_wall):
    """``Y* = 1 / ((1 - nu^2)/Y + (1 - nu_w^2)/Y_w)``, operation for operation as ``createYeff``.

    ``global_properties.cpp`` writes ``1./((1.-pow(vi,2.))/Yi+(1.-pow(vj,2.))/Yj)``;
    ``pow(v, 2.)`` is the correctly rounded square, as ``v * v`` is.
    """
    y1, n1, y2, n2 = (np.asarray(v, dtype=float) for v in (youngs_Pa, poisson, youngs_wall_Pa, poisson_wall))
    return 1.0 / ((1.0 - n1 * n1) / y1 + (1.0 - n2 * n2) / y2)


def effective_shear_modulus_Pa(youngs_Pa, poisson, youngs_wall_Pa, poisson_wall):
    """``G* = 1 / (2 (2 - nu)(1 + nu)/Y + 2 (2 - nu_w)(1 + nu_w)/Y_w)`` as ``createGeff``
    (``global_properties.cpp:463``)."""
    y1, n1, y2, n2 = (np.asarray(v, dtype=float) for v in (youngs_Pa, poisson, youngs_wall_Pa, poisson_wall))
    return 1.0 / (2.0 * (2.0 - n1) * (1.0 + n1) / y1 + 2.0 * (2.0 - n2) * (1.0 + n2) / y2)


def log_restitution(restitution):
    """``ln e`` of the C library, as ``createCoeffRestLog`` (``global_properties.cpp:516``)."""
    return libm(math.log, restitution)


def beta_of_log_restitution(log_e):
    """``beta = ln e / sqrt(ln^2 e + pi^2)``, as ``createBetaEff`` (``global_properties.cpp:539``;
    ``pow(x, 2.)`` there is the correctly rounded ``x*x``)."""
    log_e = np.asarray(log_e, dtype=float)
    return log_e / np.sqrt(log_e * log_e + math.pi * math.pi)


def _reduced(a, b):
    """``a b / (a + b)``, or ``a`` when ``b`` is None (a wall: infinite mass and radius)."""
    a = np.asarray(a, dtype=float)
    if b is None:
        return a
    b = np.asarray(b, dtype=float)
    return a * b / (a + b)


def effective_mass_kg(mass_i_kg, mass_j_kg=None):
    """``m* = m_i m_j / (m_i + m_j)`` for two spheres (``pair_gran_base.h``); ``m_i`` against a wall."""
    return _reduced(mass_i_kg, mass_j_kg)


def effective_radius_m(radius_i_m, radius_j_m=None):
    """``R* = R_i R_j / (R_i + R_j)`` for two spheres; ``R_i`` against a wall (``normal_model_hooke.h``)."""
    return _reduced(radius_i_m, radius_j_m)
