"""Effective quantities of a contact as LIGGGHTS forms them: ``Y*``, ``m*``, ``R*``.

One home for each formula; the contact laws of :mod:`mastercurve.models` and
the physics modules import them from here.
"""

from __future__ import annotations

import numpy as np


def effective_youngs_modulus_Pa(youngs_Pa, poisson, youngs_wall_Pa, poisson_wall):
    """``Y* = 1 / ((1 - nu^2)/Y + (1 - nu_w^2)/Y_w)``, operation for operation as ``createYeff``.

    ``global_properties.cpp`` writes ``1./((1.-pow(vi,2.))/Yi+(1.-pow(vj,2.))/Yj)``;
    ``pow(v, 2.)`` is the correctly rounded square, as ``v * v`` is.
    """
    y1, n1, y2, n2 = (np.asarray(v, dtype=float) for v in (youngs_Pa, poisson, youngs_wall_Pa, poisson_wall))
    return 1.0 / ((1.0 - n1 * n1) / y1 + (1.0 - n2 * n2) / y2)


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
