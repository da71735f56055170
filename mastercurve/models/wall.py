"""The sphere dropped onto a flat wall (Lim 2008): the scenes ``contact``, ``full_drop`` and ``mesh_contact``.

Both run in ``liggghts_templates/drop.in``: spheres in a row along x, far
enough apart never to meet, above a primitive ``zplane`` wall of the last atom
type; only the final frame is dumped (``id type z vz``, 17 digits).

* ``contact`` starts each sphere touching the wall at the impact speed
  ``sqrt(2 g h0)`` (free fall is exact) and runs until shortly after the
  reference contact end (``RUN_MARGIN``); any frame after separation gives the
  rebound height.
* ``full_drop`` also falls the whole ``h0`` from rest and rises to the apex,
  so the shortcut is shown equal, not assumed; each case runs in a segment
  of its own (a shared segment could let an early bouncer fall back).

* ``mesh_contact`` is ``contact`` on an STL mesh wall (``drop_mesh.in``:
  ``fix mesh/surface file plane.stl`` of the wall's type and ``fix wall/gran
  ... mesh``), the wall a user's deck builds from CAD.  A sphere on a face
  gets LIGGGHTS' plane contact with its own radius (``tri_mesh_I.h``
  ``resolveFaceContactBary``, ``fix_wall_gran_base.h``), so the rebound is the
  zplane's to the last bit (``tests/e2e/test_mesh_wall.py``); edge and corner
  contacts are not covered (the spheres land inside the one face).

The observable is the paper's ``e = sqrt(h / h0)`` with
``h = z - r + vz^2 / (2 g)`` (:func:`~mastercurve.physics.integrator.restitution_from_frame`);
without gravity (a group's ``gravity: 0`` with its ``impact_speed``) it is ``vz / v0``.
The reference problem is the sphere itself on the wall: ``m* = m``,
``R* = r`` (:func:`reduce_to_wall`), gravity into the wall (``fix_wall_gran_base.h``).
"""

from __future__ import annotations

import numpy as np

from ..physics.integrator import restitution_from_frame
from ..physics.linear import sphere_mass_kg
from .base import MESH_WALL, PRIMITIVE_WALL, Scene, column

RUN_MARGIN = 0.02  # run past the reference contact end by this fraction of it (the planner adds a few steps)
TEMPLATE = "drop.in"
MESH_TEMPLATE = "drop_mesh.in"  # drop.in with an STL mesh wall instead of the primitive zplane
MESH_FILE = "plane.stl"  # one triangle in z = 0 (ASCII STL, liggghts_templates/), scaled by the segment's box_x
DUMP_COLUMNS = ("id", "type", "z", "vz")


def contact_run_s(cases, rebound):
    """Run length of the contact itself: to the reference separation (or t_contact if stuck), plus the margin."""
    return np.where(rebound.leaves, rebound.t_separation_s, column(cases, "t_contact")) * (1.0 + RUN_MARGIN)


def start_contact(cases, rebound, gravity_m_per_s2):
    """``z0``, ``vz0``, ``t_run``: touching the wall at the impact speed."""
    return {"z0": column(cases, "radius"), "vz0": -column(cases, "impact_speed"),
            "t_run": contact_run_s(cases, rebound)}


def start_full_drop(cases, rebound, gravity_m_per_s2):
    """``z0``, ``vz0``, ``t_run``: at rest ``h0`` above the wall; the run ends at the rebound's apex."""
    h0 = column(cases, "h0")
    t_fall = np.sqrt(2.0 * h0 / gravity_m_per_s2)
    t_rise = rebound.e * column(cases, "impact_speed") / gravity_m_per_s2  # to the apex of the rebound
    t_run = t_fall + contact_run_s(cases, rebound) + np.where(rebound.leaves, t_rise, 0.0)
    return {"z0": column(cases, "radius") + h0, "vz0": np.zeros(len(cases)), "t_run": t_run}


def observe(z_m, vz_m_per_s, cases, gravity_m_per_s2):
    """``(e, in_contact)`` from a final frame: the paper's ``sqrt(h / h0)``, or ``vz / v0`` without gravity."""
    radius, h0, v0 = column(cases, "radius"), column(cases, "h0"), column(cases, "impact_speed")
    g = np.broadcast_to(np.asarray(gravity_m_per_s2, dtype=float), radius.shape)
    if (g > 0).all():  # every case of the shipped configs: the paper's observable, untouched
        return restitution_from_frame(z_m, vz_m_per_s, radius, h0, g)
    with np.errstate(divide="ignore", invalid="ignore"):
        e, in_contact = restitution_from_frame(z_m, vz_m_per_s, radius, np.where(g > 0, h0, 1.0),
                                               np.where(g > 0, g, 1.0))
    # no gravity: the rebound speed is kept for ever, e = vz / v0 once off the wall
    e_free = np.where(np.asarray(z_m) < 0.0, np.nan, np.where(in_contact, 0.0, np.asarray(vz_m_per_s) / v0))
    return np.where(g > 0, e, e_free), in_contact


def reduce_to_wall(cases):
    """The reference problem of a sphere on a wall: the sphere itself (``m = rho pi D^3 / 6``, ``R = D / 2``)."""
    return {"mass": sphere_mass_kg(column(cases, "rho"), column(cases, "diameter")),
            "radius": 0.5 * column(cases, "diameter")}


CONTACT = Scene(name="contact", summary="sphere starting on the wall at the impact speed", template=TEMPLATE,
                dump_columns=DUMP_COLUMNS, start=start_contact, observe=observe,
                reduce=reduce_to_wall, replay=True, serves=(PRIMITIVE_WALL,))
FULL_DROP = Scene(name="full_drop", summary="sphere falling from rest through h0, to the apex of the rebound",
                  template=TEMPLATE, dump_columns=DUMP_COLUMNS, start=start_full_drop, observe=observe,
                  reduce=reduce_to_wall, own_segment=True, replay=False)
MESH_CONTACT = Scene(name="mesh_contact", summary="sphere starting on an STL mesh wall at the impact speed",
                     template=MESH_TEMPLATE, dump_columns=DUMP_COLUMNS, start=start_contact, observe=observe,
                     reduce=reduce_to_wall, replay=True, included_decks=("place_spheres.in", MESH_FILE), serves=(MESH_WALL,))
SCENES = (CONTACT, FULL_DROP, MESH_CONTACT)
