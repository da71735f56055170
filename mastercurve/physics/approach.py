"""Impact speeds of particles in free flight: onto a plane, and of two spheres onto each other.

A deck that gives its particles positions and velocities (``create_atoms ...
single``, ``set atom N vx ...``) says how fast they hit.  These are the
kinematics of free flight under a uniform gravity, before any contact:

* a sphere onto a plane: the normal speed at touch-down,
  ``v = sqrt(w^2 + 2 a h)`` with ``w`` the velocity towards the plane, ``a``
  gravity's component towards it and ``h`` the gap (centre distance minus
  radius), if the sphere reaches the plane (``w^2 + 2 a h >= 0`` and it moves
  or falls towards it);
* two spheres: gravity accelerates both alike, so their relative motion is
  straight: ``d(t) = d0 + u t`` (``d0 = x_j - x_i``, ``u = v_j - v_i``); they
  touch at the first ``t > 0`` with ``|d(t)| = R_i + R_j``, and the impact speed
  is the normal approach speed ``-u . d(t) / |d(t)|`` there.

Pure functions of floats (SI); the deck-level choice is
:func:`mastercurve.check.impact.deck_impact_speed`.
"""

from __future__ import annotations

import math


def plane_impact_speed_m_per_s(centre_m, velocity_m_per_s, gravity_m_per_s2, radius_m, axis, offset_m):
    """Normal speed at which a sphere in free flight reaches the plane ``x[axis] = offset_m``, or None.

    Parameters
    ----------
    centre_m, velocity_m_per_s, gravity_m_per_s2 : sequence of 3 float
        The sphere's centre, velocity and the gravity acceleration vector.
    radius_m : float
    axis : int
        The plane's normal axis (0, 1, 2: ``xplane``, ``yplane``, ``zplane``).
    offset_m : float

    Returns ``sqrt(w^2 + 2 a h)`` (``w``, ``a``: velocity and gravity towards
    the plane; ``h >= 0``: the gap), or None if the sphere never reaches it.
    A sphere already touching (``h <= 0``) hits at ``max(w, 0)``, None if 0.
    """
    side = 1.0 if centre_m[axis] >= offset_m else -1.0
    gap = abs(centre_m[axis] - offset_m) - radius_m
    towards = -side * velocity_m_per_s[axis]
    accel = -side * gravity_m_per_s2[axis]
    if gap <= 0.0:
        return towards if towards > 0.0 else None
    if towards <= 0.0 and accel <= 0.0:
        return None
    v_sq = towards * towards + 2.0 * accel * gap
    if v_sq <= 0.0:
        return None  # it turns back before the plane
    return math.sqrt(v_sq)


def pair_impact_speed_m_per_s(x_i_m, v_i_m_per_s, radius_i_m, x_j_m, v_j_m_per_s, radius_j_m):
    """Normal approach speed at which two spheres in free flight (same gravity) touch, or None if they never do.

    Solves ``|d0 + u t|^2 = (R_i + R_j)^2`` for its first root ``t > 0``
    (``d0 = x_j - x_i``, ``u = v_j - v_i``) and returns ``-u . n`` with
    ``n = (d0 + u t) / (R_i + R_j)``.  Spheres already overlapping give their
    current approach speed ``-u . d0 / |d0|`` if positive.
    """
    d0 = [b - a for a, b in zip(x_i_m, x_j_m)]
    u = [b - a for a, b in zip(v_i_m_per_s, v_j_m_per_s)]
    r_sum = radius_i_m + radius_j_m
    dd = sum(c * c for c in d0)
    du = sum(a * b for a, b in zip(d0, u))
    uu = sum(c * c for c in u)
    if dd <= r_sum * r_sum:
        dist = math.sqrt(dd)
        speed = -du / dist if dist > 0.0 else math.sqrt(uu)
        return speed if speed > 0.0 else None
    if du >= 0.0 or uu == 0.0:
        return None  # moving apart, or at rest relative to each other
    disc = du * du - uu * (dd - r_sum * r_sum)
    if disc < 0.0:
        return None  # they pass each other
    t = (-du - math.sqrt(disc)) / uu
    n = [(a + b * t) / r_sum for a, b in zip(d0, u)]
    speed = -sum(a * b for a, b in zip(u, n))
    return speed if speed > 0.0 else None
