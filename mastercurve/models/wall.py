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
import pandas as pd

from ..physics.integrator import liggghts_verlet, restitution_from_frame
from ..physics.linear import sphere_mass_kg
from .base import MESH_WALL, PRIMITIVE_WALL, Scene, column
from .slots import model_of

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


def observables(rows, state):
    """``{"e", "in_contact"}`` of final states (``state["z"]``, ``state["vz"]``, LIGGGHTS' or the replica's) of
    ``rows`` (same order): :func:`observe` at each row's gravity."""
    e, in_contact = observe(np.asarray(state["z"], dtype=float), np.asarray(state["vz"], dtype=float), rows,
                            column(rows, "gravity"))
    return {"e": e, "in_contact": in_contact}


def _replica(every_step):
    """The 1-D replica of a scene on the wall (:func:`~mastercurve.physics.integrator.liggghts_verlet`): each
    row's sphere (or reduced problem) from ``z0``, ``vz0`` for ``n_steps`` steps of ``dt`` with its normal law's
    force, bit for bit LIGGGHTS' final frame when ``every_step``, else jumping the free flight exactly."""

    def replica(rows):
        """Final ``z``, ``vz`` of every row (a DataFrame in the rows' order)."""
        z, vz = np.empty(len(rows)), np.empty(len(rows))
        for (_, gravity, limit_force), index in rows.groupby(["model", "gravity", "limit_force"],
                                                             sort=False).indices.items():
            part = rows.iloc[index]
            law = model_of(part, "normal")
            p1, p2 = (part[c] for c in law.force_columns)
            final = liggghts_verlet(part["mass"], part["radius"], p1, p2, part["z0"], part["vz0"], part["dt"],
                                    part["n_steps"], gravity_m_per_s2=float(gravity), limit_force=bool(limit_force),
                                    replay=every_step, normal_force=law.liggghts_force)
            z[index], vz[index] = final.z_m, final.vz_m_per_s
        return pd.DataFrame({"z": z, "vz": vz})

    return replica


replica_every_step = _replica(True)  # the wall scenes that start on the wall: every step, bit for bit
replica_jumping_flight = _replica(False)  # full_drop: the free fall is exact, only the contact is stepped


def reduce_to_wall(cases):
    """The reference problem of a sphere on a wall: the sphere itself (``m = rho pi D^3 / 6``, ``R = D / 2``)."""
    return {"mass": sphere_mass_kg(column(cases, "rho"), column(cases, "diameter")),
            "radius": 0.5 * column(cases, "diameter")}


CONTACT = Scene(name="contact", summary="sphere starting on the wall at the impact speed", template=TEMPLATE,
                dump_columns=DUMP_COLUMNS, start=start_contact, reduce=reduce_to_wall, replica=replica_every_step,
                observables=observables, serves=(PRIMITIVE_WALL,), fitted=True)
FULL_DROP = Scene(name="full_drop", summary="sphere falling from rest through h0, to the apex of the rebound",
                  template=TEMPLATE, dump_columns=DUMP_COLUMNS, start=start_full_drop, reduce=reduce_to_wall,
                  replica=replica_jumping_flight, observables=observables, own_segment=True,
                  companion_key="full_drop")
MESH_CONTACT = Scene(name="mesh_contact", summary="sphere starting on an STL mesh wall at the impact speed",
                     template=MESH_TEMPLATE, dump_columns=DUMP_COLUMNS, start=start_contact, reduce=reduce_to_wall,
                     replica=replica_every_step, observables=observables,
                     included_decks=("place_spheres.in", MESH_FILE), serves=(MESH_WALL,))
SCENES = (CONTACT, FULL_DROP, MESH_CONTACT)
