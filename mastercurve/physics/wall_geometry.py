"""Geometry of LIGGGHTS walls: primitive axes and normals, mesh transforms, gravity towards a wall.

Pure functions over numbers and arrays (no deck, no file): the deck reader
(:mod:`mastercurve.io.deckread`) gives them what it read, ``mastercurve check``
asks them how much of gravity pushes a sphere into a wall.  What LIGGGHTS
computes for a wall contact, and which file and line each rule comes from, is
in ``docs/walls.md``.
"""

from __future__ import annotations

import math

import numpy as np

# the normal axis of a plane, the axis of a cylinder (primitive_wall_definitions.h lines 75-93: x, y, z = 0, 1, 2)
PRIMITIVE_AXIS = {"xplane": 0, "yplane": 1, "zplane": 2, "xcylinder": 0, "ycylinder": 1, "zcylinder": 2}
PLANE_STYLES = ("xplane", "yplane", "zplane")
PARALLEL_TOLERANCE = 1e-12  # faces whose unit normals differ by less than this share one normal
ROTATE_PI = 3.14159265  # fix_mesh.cpp line 667: phi * 3.14159265 / 180


def is_cylinder(style):
    """True for ``xcylinder``, ``ycylinder``, ``zcylinder``."""
    return style.endswith("cylinder")


def plane_normal(axis):
    """Unit normal ``(x, y, z)`` of a primitive plane normal to ``axis`` (0, 1, 2)."""
    n = [0.0, 0.0, 0.0]
    n[axis] = 1.0
    return tuple(n)


def cylinder_centre(axis, c1, c2):
    """A cylinder's axis point ``(x, y, z)``, NaN along ``axis``.

    LIGGGHTS' ``Dim<dim>`` (``primitive_wall_definitions.h`` line 126) puts
    ``c1`` on axis ``(dim + 1) % 3`` and ``c2`` on ``(dim + 2) % 3``: for
    ``ycylinder`` that is ``(z, x)``, not ``(x, z)``.
    """
    out = [math.nan] * 3
    out[(axis + 1) % 3], out[(axis + 2) % 3] = c1, c2
    return tuple(out)


def common_normal(normals, tolerance=PARALLEL_TOLERANCE):
    """The unit normal that all rows of ``normals`` ``(n, 3)`` share up to sign, or None.

    The first row's sign is returned; None if there are no rows, a row is not
    finite (a facet without area), or two rows differ by ``tolerance`` or more
    (in every component, up to sign).
    """
    if not len(normals) or not np.isfinite(normals).all():
        return None
    ref = normals[0]
    same = np.minimum(np.abs(normals - ref).max(axis=1), np.abs(normals + ref).max(axis=1))
    return tuple(float(c) for c in ref) if (same < tolerance).all() else None


def transform_triangles(triangles, transforms):
    """``triangles`` ``(n, 3, 3)`` after ``move``/``rotate``/``scale`` in order, as ``FixMesh`` applies them.

    ``transforms`` is a list of ``("move", (dx, dy, dz))``, ``("rotate", (ax,
    ay, az, angle_deg))``, ``("scale", (s,))``.  ``move``: add ``(dx, dy, dz)``;
    ``rotate``: about the axis through the origin by ``angle * 3.14159265 /
    180`` (fix_mesh.cpp line 667; Rodrigues' formula here, LIGGGHTS uses
    quaternions: equal to round-off); ``scale``: multiply every coordinate.
    """
    tri = np.array(triangles, dtype=float)
    for kind, values in transforms:
        if kind == "move":
            tri = tri + np.asarray(values, dtype=float)
        elif kind == "scale":
            tri = tri * values[0]
        elif kind == "rotate":
            axis = np.asarray(values[:3], dtype=float)
            axis = axis / np.linalg.norm(axis)
            phi = values[3] * ROTATE_PI / 180.0
            c, s_ = math.cos(phi), math.sin(phi)
            kx = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
            rot = np.eye(3) + s_ * kx + (1.0 - c) * (kx @ kx)
            tri = tri @ rot.T
    return tri


def gravity_normal_m_per_s2(g, vector, style, normal=None, face_normals=None):
    """Gravity's component towards a wall where a falling sphere meets it (m/s^2), or None if unknown.

    Parameters
    ----------
    g : float or None
        Gravity's magnitude (m/s^2); None or 0 gives None.
    vector : sequence of 3 float or None
        Gravity's direction (any length > 0, finite).
    style : str
        The wall's style: a primitive (``xplane`` ... ``zcylinder``) or ``"mesh"``.
    normal : tuple of 3 float or None
        For a mesh: the unit normal all its faces share, if they do.
    face_normals : numpy.ndarray or None, shape (n, 3)
        For a mesh: the unit normal of each face (rows of NaN for facets without area).

    Returns
    -------
    float or None
        Plane, or mesh with one normal ``n``: ``g |v . n| / |v|``.  Cylinder:
        the component perpendicular to its axis (the sphere meets the wall
        head-on where the radial normal is along it).  Mesh with faces of
        several orientations: the largest over its faces.  None for a mesh
        without faces, or no gravity.
    """
    if not g or vector is None:
        return None
    v = np.asarray(vector, dtype=float)
    norm = float(np.linalg.norm(v))
    if not (norm > 0 and math.isfinite(norm)):
        return None
    if style in PLANE_STYLES:
        return float(g * abs(v[PRIMITIVE_AXIS[style]]) / norm)
    if is_cylinder(style):
        return float(g * math.sqrt(max(0.0, 1.0 - (v[PRIMITIVE_AXIS[style]] / norm) ** 2)))
    if normal is not None:
        return float(g * abs(float(np.dot(v, normal))) / norm)
    if face_normals is not None and len(face_normals):
        normals = face_normals[np.isfinite(face_normals).all(axis=1)]
        return float(g * np.abs(normals @ v).max() / norm) if len(normals) else None
    return None
