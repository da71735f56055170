"""Two spheres meeting head-on without gravity: the scene ``head_on`` (particle-particle contacts).

The deck skeleton is ``liggghts_templates/head_on.in`` (``pair_style gran``
with the normal law's fragment, ``tangential no_history``, no wall, no
gravity).  Case k is sphere i (atom type k, id ``2k-1``, the plan's ``rho`` and
``diameter``) and sphere j (the partner type, the last, id ``2k``: ``rho_j``
and ``diameter_j``).  The contact (k, last) carries case k's parameters in the
law's tables exactly as a sphere against the wall does, so every law's
fragment serves this scene unchanged; the j spheres of a segment share the
partner's material where a law has one (``youngs_modulus_wall``,
``poisson_ratio_wall``: the law's ``segment_columns``), and each has its own
diameter and density.

Start: the pairs lie along x, one pair per row along y (``PAIR_SPACING_PER_DIAMETER``
apart, never meeting); sphere i at ``x = 0`` moving towards sphere j at the
impact speed ``v0`` (the relative speed of the pair), sphere j at rest half a
step away, at ``x = R_i + R_j + v0 dt / 2`` (:func:`start` says why).

The reference problem is the exact reduced one (:func:`reduce`): one sphere of
mass ``m* = m_i m_j / (m_i + m_j)`` and radius ``R* = R_i R_j / (R_i + R_j)``
(``pair_gran_base.h``, :mod:`mastercurve.physics.effective`) on a wall, with no
gravity (a free pair feels none in its relative motion).  Its plan rows hold
``mass = m*`` and ``radius = R*``, so the law's ``derive``, ``reference``,
stability and dt work on the reduced problem unchanged, and the start state
(``z0 = R* + v0 dt / 2``, ``vz0 = -v0``) is the reduced problem's.

A law's Pi column of a ``head_on`` row (and ``eta`` from a given ``Pi``) is the
law's group of sphere i (its ``rho`` and ``diameter``), not of the reduced
problem; the master-curve fit and its figures take the ``contact`` scene only.

State of a final frame (:func:`state_of_frame`): the reduced coordinates
``z = R* + gap`` (m; ``gap = x_j - x_i - R_i - R_j``, the surface gap) and
``vz = vx_j - vx_i`` (m/s, the rate of separation), so the observable is the
wall scene's without gravity, ``e = vz / v0`` (:func:`mastercurve.models.wall.observe`),
and the scene's replica is the wall scene's, on the reduced problem.  That replica updates one relative velocity with ``F / m*``
where LIGGGHTS updates two with ``F / m_i`` and ``F / m_j``, so the two agree
to round-off, not bit for bit (measured: 4e-13 at most; ``tests/e2e/test_every_law.py``).
"""

from __future__ import annotations

import numpy as np

from .deckvalues import FileName, Table
from ..physics.effective import effective_mass_kg, effective_radius_m
from ..physics.linear import sphere_mass_kg
from .base import PAIR, POSITIVE, Scene, column, pair_rows_checked
from .wall import contact_run_s, observables, replica_every_step

TEMPLATE = "head_on.in"
DUMP_COLUMNS = ("id", "type", "x", "vx")
PAIR_SPACING_PER_DIAMETER = 4.0  # rows of pairs this many (largest) diameters apart along y
SKIN_PER_DIAMETER = 0.5  # neighbour-list skin, of the smallest diameter
KEYS = {"rho_j": POSITIVE, "diameter_j": POSITIVE}
SEGMENT_SHARED = ("dt", "n_steps", "impact_speed", "limit_force")  # the pairs of a segment share these  # the partner sphere j (config keys = plan columns)


def reduce(cases):
    """``{mass: m*, radius: R*}`` of the pair: the reduced problem of LIGGGHTS' pair contact."""
    m_i = sphere_mass_kg(column(cases, "rho"), column(cases, "diameter"))
    m_j = sphere_mass_kg(column(cases, "rho_j"), column(cases, "diameter_j"))
    return {"mass": effective_mass_kg(m_i, m_j),
            "radius": effective_radius_m(0.5 * column(cases, "diameter"), 0.5 * column(cases, "diameter_j"))}


def start(cases, rebound, gravity_m_per_s2):
    """The reduced problem's ``z0 = R* + v0 dt / 2``, ``vz0 = -v0``, and the run to the reference contact end.

    Half a step apart: LIGGGHTS' pair test ``rsq < radsum^2`` does not count
    touching spheres as a contact at the run's setup, where its wall test
    does (and gives the wall scene a dashpot half-kick ``eta v0`` at setup).
    Started half a step apart, both the pair and the reduced problem make
    contact inside the first step, the generic case, and agree to round-off.
    """
    v0, dt = column(cases, "impact_speed"), column(cases, "dt")
    return {"z0": column(cases, "radius") + 0.5 * v0 * dt, "vz0": -v0,
            "t_run": contact_run_s(cases, rebound) + 0.5 * dt}


def deck_values(rows, dump_file, contact_deck, fragments):
    """Values of ``head_on.in`` for one segment's rows (they share ``dt``, ``n_steps`` and the impact speed)."""
    rows = rows.sort_values("sphere")  # checked by io.deck.check_segments (SEGMENT_SHARED)
    n = len(rows)
    d_i, d_j = column(rows, "diameter"), column(rows, "diameter_j")
    d_max = float(max(d_i.max(), d_j.max()))
    v0 = float(rows["impact_speed"].iloc[0])
    dt, n_steps = float(rows["dt"].iloc[0]), int(rows["n_steps"].iloc[0])
    travel = 2.0 * v0 * dt * n_steps  # neither sphere moves faster than 2 v0 (j after an elastic hit by a heavy i)
    zeros = Table(np.zeros(n))
    y = (rows["sphere"].to_numpy(dtype=float) - 1.0) * (PAIR_SPACING_PER_DIAMETER * d_max)
    values = {"n_spheres": n, "n_types": n + 1, "diameters_i": Table(d_i), "diameters_j": Table(d_j),
              "densities_i": Table(column(rows, "rho")), "densities_j": Table(column(rows, "rho_j")),
              "xi0s": zeros, "yi0s": Table(y), "zi0s": zeros,
              "xj0s": Table(0.5 * d_i + 0.5 * d_j + (column(rows, "z0") - column(rows, "radius"))),
              "yj0s": Table(y), "zj0s": zeros,
              "vxi0s": Table(np.full(n, v0)), "vyi0s": zeros, "vzi0s": zeros,
              "vxj0s": zeros, "vyj0s": zeros, "vzj0s": zeros,
              "wxi0s": zeros, "wyi0s": zeros, "wzi0s": zeros, "wxj0s": zeros, "wyj0s": zeros, "wzj0s": zeros,
              "dt": dt, "n_steps": n_steps,
              "box_xlo": -2.0 * d_max - travel, "box_xhi": 2.0 * d_max + travel,
              "box_ylo": -2.0 * d_max, "box_yhi": float(y.max()) + 2.0 * d_max, "box_z": 2.0 * d_max,
              "skin": SKIN_PER_DIAMETER * float(min(d_i.min(), d_j.min())),
              "zero_table": Table(np.zeros((n + 1) ** 2)),
              "dump_file": FileName(dump_file), "contact_deck": FileName(contact_deck)}
    return values


def state_of_frame(rows, columns):
    """The reduced state ``z = R* + gap``, ``vz = vx_j - vx_i`` of each pair (atoms ``2k-1``, type k, and ``2k``)."""
    rows = pair_rows_checked(rows, columns)
    x, vx = np.asarray(columns["x"], dtype=float), np.asarray(columns["vx"], dtype=float)
    gap = x[1::2] - x[0::2] - (0.5 * column(rows, "diameter") + 0.5 * column(rows, "diameter_j"))
    return {"z": column(rows, "radius") + gap, "vz": vx[1::2] - vx[0::2]}


HEAD_ON = Scene(name="head_on", summary="two spheres meeting head-on without gravity (a particle-particle contact)",
                template=TEMPLATE, dump_columns=DUMP_COLUMNS, start=start, reduce=reduce,
                replica=replica_every_step, observables=observables, deck_values=deck_values, included_decks=("place_pairs.in",), atoms_per_case=2,
                state_of_frame=state_of_frame, state_names=("z", "vz"), keys=KEYS, gravity_free=True,
                segment_shared=SEGMENT_SHARED, serves=(PAIR,))
SCENES = (HEAD_ON,)
