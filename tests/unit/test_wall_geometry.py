"""The wall geometry of mastercurve.physics.wall_geometry against closed forms (no deck, no LIGGGHTS).

Values built from exact binary fractions are compared exactly; those through a square root or a
rotation state their tolerance.
"""

import math

import numpy as np
import pytest

from mastercurve.physics import wall_geometry as wg

G = 9.81


@pytest.mark.parametrize("axis, normal", [(0, (1.0, 0.0, 0.0)), (1, (0.0, 1.0, 0.0)), (2, (0.0, 0.0, 1.0))])
def test_plane_normal(axis, normal):
    assert wg.plane_normal(axis) == normal


def test_cylinder_centre_follows_liggghts_dim():
    # Dim<1> (ycylinder): c1 on z, c2 on x -- (z, x), not (x, z)
    x, y, z = wg.cylinder_centre(1, 0.2, 0.3)
    assert (x, z) == (0.3, 0.2) and math.isnan(y)
    x, y, z = wg.cylinder_centre(2, 0.2, 0.3)  # zcylinder: c1 on x, c2 on y
    assert (x, y) == (0.2, 0.3) and math.isnan(z)


def test_common_normal():
    up, down = [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]
    assert wg.common_normal(np.array([up, down])) == (0.0, 0.0, 1.0)  # up to sign, the first face's sign
    tilted = [1e-11, 0.0, 1.0]  # differs by 1e-11 > PARALLEL_TOLERANCE = 1e-12
    assert wg.common_normal(np.array([up, tilted])) is None
    assert wg.common_normal(np.array([up, [np.nan] * 3])) is None  # a facet without area
    assert wg.common_normal(np.zeros((0, 3))) is None


def test_transforms_apply_in_deck_order():
    tri = np.array([[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]])
    moved_then_scaled = wg.transform_triangles(tri, [("move", (1.0, 0.0, 0.0)), ("scale", (2.0,))])
    assert moved_then_scaled.tolist() == [[[4.0, 0.0, 0.0], [2.0, 2.0, 0.0], [2.0, 0.0, 2.0]]]
    scaled_then_moved = wg.transform_triangles(tri, [("scale", (2.0,)), ("move", (1.0, 0.0, 0.0))])
    assert scaled_then_moved.tolist() == [[[3.0, 0.0, 0.0], [1.0, 2.0, 0.0], [1.0, 0.0, 2.0]]]
    assert tri.tolist() == [[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]]  # the input is not changed


def test_rotation_uses_liggghts_pi():
    tri = np.array([[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]])
    turned = wg.transform_triangles(tri, [("rotate", (0.0, 0.0, 2.0, 90.0))])  # the axis need not be unit
    phi = 90.0 * wg.ROTATE_PI / 180.0  # fix_mesh.cpp: 3.14159265, so cos(phi) is 1.8e-9, not 0
    # (1, 0, 0) turns to (cos phi, sin phi, 0); round-off of the rotation matrix: tolerance 1e-15
    assert turned[0, 0] == pytest.approx([math.cos(phi), math.sin(phi), 0.0], abs=1e-15)
    assert turned[0, 2] == pytest.approx([0.0, 0.0, 1.0], abs=1e-15)  # the axis point stays
    assert turned[0, 0, 0] > 1e-9  # LIGGGHTS' pi, not math.pi


@pytest.mark.parametrize("style", ["xplane", "yplane", "zplane"])
def test_gravity_into_a_plane(style):
    vector = [0.0, 0.0, 0.0]
    vector[wg.PRIMITIVE_AXIS[style]] = -4.0
    vector[(wg.PRIMITIVE_AXIS[style] + 1) % 3] = 3.0  # |v| = 5: the normal part is 4/5 of g
    assert wg.gravity_normal_m_per_s2(G, vector, style) == pytest.approx(G * 0.8, rel=1e-15)
    straight = [0.0, 0.0, 0.0]
    straight[wg.PRIMITIVE_AXIS[style]] = -1.0
    assert wg.gravity_normal_m_per_s2(G, straight, style) == G  # exact


def test_gravity_into_a_cylinder_is_the_part_across_its_axis():
    # zcylinder, gravity (3, 0, -4)/5: across the axis 3/5 of g (through a square root: rel 1e-15)
    assert wg.gravity_normal_m_per_s2(G, (3.0, 0.0, -4.0), "zcylinder") == pytest.approx(G * 0.6, rel=1e-15)
    assert wg.gravity_normal_m_per_s2(G, (0.0, 0.0, -1.0), "zcylinder") == 0.0  # along the axis: none
    assert wg.gravity_normal_m_per_s2(G, (0.0, 0.0, -1.0), "xcylinder") == G


def test_gravity_into_a_mesh():
    flat = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
    assert wg.gravity_normal_m_per_s2(G, (0.0, 0.0, -1.0), "mesh", normal=(0.0, 0.0, 1.0),
                                      face_normals=flat) == G
    # faces of two orientations (and one without area): the largest component over the faces
    mixed = np.array([[0.6, 0.0, 0.8], [np.nan] * 3, [1.0, 0.0, 0.0]])
    assert wg.gravity_normal_m_per_s2(G, (0.0, 0.0, -1.0), "mesh", face_normals=mixed) == pytest.approx(
        G * 0.8, rel=1e-15)
    assert wg.gravity_normal_m_per_s2(G, (0.0, 0.0, -1.0), "mesh", face_normals=np.zeros((0, 3))) is None
    assert wg.gravity_normal_m_per_s2(G, (0.0, 0.0, -1.0), "mesh", face_normals=np.full((1, 3), np.nan)) is None
    assert wg.gravity_normal_m_per_s2(G, (0.0, 0.0, -1.0), "mesh") is None


@pytest.mark.parametrize("g, vector", [(0.0, (0.0, 0.0, -1.0)), (None, (0.0, 0.0, -1.0)), (G, None),
                                       (G, (0.0, 0.0, 0.0)), (G, (math.inf, 0.0, -1.0))])
def test_no_gravity_or_no_direction_gives_none(g, vector):
    assert wg.gravity_normal_m_per_s2(g, vector, "zplane") is None
