"""Cohesive impacts as scenes: ``cohesion_wall`` (a sphere on the plane ``z = 0``) and ``cohesion_pair`` (two
spheres head on), run until the bodies are apart or trapped, the liquid-bridge models until their bridge ruptured.

A row (a plan row of these scenes) names the normal law (``model``: ``hooke``, ``hertz``, ...) and the cohesion
model (``cohesion``: a key of the cohesion slot) with their keys, the sphere (``rho``, ``diameter``; a pair also
``rho_j``, ``diameter_j``), ``impact_speed`` (towards the contact), ``gap0`` (the start gap; NaN or absent:
:data:`START_STEPS` steps of the approach outside the reach), ``gravity`` (wall;
0 for a pair) and ``limit_force``, and either ``dt`` or ``steps_per_contact`` (``dt`` = the normal law's contact
time ``t_contact`` over it).  :func:`plan_rows` completes them (``mass``, ``radius`` = ``m*``, ``R*``, the law's
columns, ``dt``, ``t_run``, ``n_steps``) through the scene's ``start``.

The run length (``start``): the approach ``gap0 / v`` plus :data:`RUN_FACTOR` times the end of the impact in the
DP5 reference (:func:`mastercurve.physics.cohesion_reference.impact`: the exit from contact, the rupture of the
bridge, or the turn back of a trapped body), at least :data:`MIN_CONTACT_TIMES` contact times: the body is past
its reach (``reach_m``: 0 for the dry models, the rupture distance for the bridges) well before the run ends.

The state (LIGGGHTS' final frame, or the replica's): ``z, vz`` (wall), ``x_i, vx_i, x_j, vx_j`` (pair), and each
body's ``surfaceLiquidContent`` after the run (``liquid_i``, ``liquid_j``; NaN for sjkr, sjkr2), LIGGGHTS' from
its per-atom property (``io.cohesion_run.liquid_of``), the replica's from
:func:`mastercurve.physics.liquid.liquid_left` on the bridges that ruptured.  The replicas are
:func:`mastercurve.models.cohesion_cases.wall_replica` (1-D) and ``pair_replica`` (3-D), bit for bit.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..physics import cohesion as C
from ..physics.liquid import MODELS as LIQUID_MODELS
from ..physics.liquid import liquid_left
from .base import LawInputError, Scene, column

RUN_FACTOR = 2.0  # the run lasts the approach plus this many times the reference's end of the impact
MIN_CONTACT_TIMES = 3.0  # and at least this many contact times (t_contact of the normal law) after the approach
START_STEPS = 2.0  # without a gap0, a row starts this many steps of its approach outside its reach
WALL_STATE = ("z", "vz", "liquid_i")
PAIR_STATE = ("x_i", "vx_i", "x_j", "vx_j", "liquid_i", "liquid_j")


def _one_group(rows):
    """Rows of one ``(model, cohesion)`` at a time (the replicas and ``prepared`` take one of each)."""
    return rows.groupby(["model", "cohesion"], sort=False).groups.items()


def is_pair(rows):
    return "diameter_j" in rows and rows["diameter_j"].notna().all()


def radii_m(rows):
    """``(R_i, R_j)`` of the rows (``R_j`` NaN on a wall)."""
    ri = 0.5 * column(rows, "diameter")
    rj = 0.5 * column(rows, "diameter_j") if is_pair(rows) else np.full(len(rows), np.nan)
    return ri, rj


def reach_m(rows):
    """The gap beyond which nothing pulls any more: 0 for sjkr, sjkr2 (touching only) and for a bridge on a
    primitive wall (the binary has no close path there, docs/cohesion.md); on a pair the bridge's rupture gap
    ``min((1 + theta/2) V_b^(1/3), (maxSep - 1)(R_i + R_j))`` (easo ``:310-322``, washino ``:369-381``; ``theta``
    the binary's effective angle, :func:`mastercurve.physics.cohesion.contact_angle_eff_rad`)."""
    from .cohesion_cases import cohesion_law

    out = np.zeros(len(rows))
    if not is_pair(rows):
        return out
    for (_, name), idx in _one_group(rows):
        if name not in LIQUID_MODELS:
            continue
        part = rows.loc[idx]
        k = rows.index.get_indexer(idx)
        p = cohesion_law(part).params(part)
        ri, rj = radii_m(part)
        vi, vj = C.liquid_volume_1000(ri, p.liquid_i), C.liquid_volume_1000(rj, p.liquid_j)
        if name == LIQUID_MODELS[0]:
            vb = C.easo_bond_volumes_1000(ri, rj, ri + rj, vi, vj)[2]
        else:
            vb = C.washino_bond_volume_1000(vi, vj, p.bond_fraction)
        theta = C.contact_angle_eff_rad(p.contact_angle_i_rad, p.contact_angle_j_rad)
        out[k] = np.minimum(C.lian_rupture_distance_m(vb, theta), C.break_distance_m(p.max_separation_ratio, ri, rj))
    return out


def reference_outcomes(rows, rtol=1e-10):
    """The DP5 reference :class:`~mastercurve.physics.cohesion_reference.Outcome` of each prepared row (no gravity
    on pairs; a wall row's ``gravity`` enters)."""
    from ..physics.cohesion_reference import CohesiveImpact, impact
    from .cohesion_cases import LAWS, cohesion_law

    out = []
    pair = is_pair(rows)
    for k in range(len(rows)):
        one = rows.iloc[[k]]
        law, cl = LAWS[one["model"].iat[0]], cohesion_law(one)
        p1, p2 = (float(one[c].iat[0]) for c in law.force_columns)
        ri = 0.5 * float(one["diameter"].iat[0])
        rj = 0.5 * float(one["diameter_j"].iat[0]) if pair else None
        g = 0.0 if pair else float(one["gravity"].iat[0])
        imp = CohesiveImpact(float(one["mass"].iat[0]), ri, rj, law.liggghts_force, p1, p2,
                             float(one["radius"].iat[0]), bool(one["limit_force"].iat[0]), cl.kernel, cl.params(one),
                             gravity=g)
        out.append(impact(imp, float(one["impact_speed"].iat[0]), rtol=rtol))
    return out


def start(rows, rebound=None, gravity=None):
    """``dt`` (given, or ``t_contact / steps_per_contact``), ``t_run`` and ``n_steps`` of prepared rows (see the
    module docstring for the run length)."""
    if "dt" in rows and rows["dt"].notna().all():
        dt = column(rows, "dt")
    elif "steps_per_contact" in rows:
        dt = column(rows, "t_contact") / column(rows, "steps_per_contact")
    else:
        raise LawInputError("cohesion scenes: give dt or steps_per_contact per row")
    v = column(rows, "impact_speed")
    if not np.all(v > 0):
        raise LawInputError(f"impact_speed = {float(v[~(v > 0)][0])!r}: must be > 0 (towards the contact)")
    gap0 = column(rows, "gap0") if "gap0" in rows else np.full(len(rows), np.nan)
    gap0 = np.where(np.isnan(gap0), reach_m(rows) + START_STEPS * v * dt, gap0)
    ends = np.array([o.t_end_s for o in reference_outcomes(rows, rtol=1e-8)], dtype=float)
    ends = np.where(np.isfinite(ends), ends, 0.0)
    t_run = gap0 / v + np.maximum(RUN_FACTOR * ends, MIN_CONTACT_TIMES * column(rows, "t_contact"))
    n_steps = np.ceil(t_run / dt).astype(np.int64)
    return {"gap0": gap0, "dt": dt, "t_run": n_steps * dt, "n_steps": n_steps}


def plan_rows(rows):
    """Complete scene rows (see the module docstring) into plan rows, in their order: the normal law's columns,
    ``dt``, ``t_run``, ``n_steps`` and a ``case_id`` (kept if given)."""
    from .cohesion_cases import prepared

    rows = pd.DataFrame(rows).reset_index(drop=True)
    pair = is_pair(rows)
    parts = []
    for _, idx in _one_group(rows):
        part = prepared(rows.loc[idx], pair=pair)
        part.index = idx
        part = part.assign(**start(part))
        parts.append(part)
    out = pd.concat(parts).loc[rows.index]
    if "case_id" not in out:
        out["case_id"] = np.arange(len(out), dtype=np.int64)
    return out.reset_index(drop=True)


def _initial_liquid(rows):
    """Each body's content at the start (``surfaceLiquidContentInitial`` as ``%e`` prints it), NaN for dry models."""
    out = np.full(len(rows), np.nan)
    wet = rows["cohesion"].isin(LIQUID_MODELS).to_numpy()
    if wet.any():
        out[wet] = C.liggghts_initial_liquid_content(column(rows[wet], "liquid_content"))
    return out


def _bond_fraction(rows):
    from .cohesion_cases import cohesion_law

    out = np.zeros(len(rows))
    for _, idx in _one_group(rows):
        part = rows.loc[idx]
        out[rows.index.get_indexer(idx)] = cohesion_law(part).params(part).bond_fraction
    return out


def left_pair(rows, state):
    """Whether a pair's bodies are apart beyond their reach and separating at the end of the run."""
    ri, rj = radii_m(rows)
    gap = np.asarray(state["x_j"], float) - np.asarray(state["x_i"], float) - ri - rj
    return (gap > reach_m(rows)) & (np.asarray(state["vx_j"], float) > np.asarray(state["vx_i"], float))


def wall_replica(rows):
    """The 1-D replica's final ``z, vz`` (bit for bit) and the liquid (a wall's bridge moves none), in row order."""
    from .cohesion_cases import wall_replica as replica_1d

    rows = rows.reset_index(drop=True)
    out = pd.DataFrame(index=rows.index, columns=("case_id",) + WALL_STATE, dtype=float)
    for _, idx in _one_group(rows):
        st = replica_1d(rows.loc[idx].reset_index(drop=True))
        out.loc[idx, "z"], out.loc[idx, "vz"] = st["z"].to_numpy(), st["vz"].to_numpy()
    out["liquid_i"] = _initial_liquid(rows)
    out["case_id"] = rows["case_id"].to_numpy()
    return out.astype({"case_id": np.int64})


def pair_replica(rows):
    """The 3-D replica's final ``x, vx`` of both spheres (bit for bit) and the liquid left on each
    (:func:`mastercurve.physics.liquid.liquid_left` where the bridge ruptured), in row order."""
    from .cohesion_cases import pair_replica as replica_3d

    rows = rows.reset_index(drop=True)
    out = pd.DataFrame(index=rows.index, columns=("case_id",) + PAIR_STATE, dtype=float)
    for _, idx in _one_group(rows):
        st = replica_3d(rows.loc[idx].reset_index(drop=True))
        for c in ("x_i", "vx_i", "x_j", "vx_j"):
            out.loc[idx, c] = st[c].to_numpy()
    c0 = _initial_liquid(rows)
    out["liquid_i"], out["liquid_j"] = c0, c0
    ruptured = left_pair(rows, out)
    ri, rj = radii_m(rows)
    for (_, name), idx in _one_group(rows):
        if name not in LIQUID_MODELS:
            continue
        k = rows.index.get_indexer(idx)
        li, lj = liquid_left(name, ri[k], rj[k], c0[k], c0[k], column(rows.loc[idx], "dt"), ruptured[k],
                             _bond_fraction(rows.loc[idx]))
        out.loc[idx, "liquid_i"], out.loc[idx, "liquid_j"] = li, lj
    out["case_id"] = rows["case_id"].to_numpy()
    return out.astype({"case_id": np.int64})


def wall_observables(rows, state):
    """``e`` (``vz / v`` if the sphere is off the wall at the end, else 0), ``left`` (off the wall and moving
    away; no gravity), ``in_contact``, ``trapped`` (not left) and ``liquid_i``."""
    r = 0.5 * column(rows, "diameter")
    z, vz = np.asarray(state["z"], float), np.asarray(state["vz"], float)
    apart = z > r
    left = apart & (vz > 0.0)
    return {"e": np.where(apart, vz / column(rows, "impact_speed"), 0.0), "left": left, "in_contact": ~apart,
            "trapped": ~left, "liquid_i": np.asarray(state["liquid_i"], float)}


def pair_observables(rows, state):
    """``e`` (relative normal speed after over before), ``left`` (apart beyond the reach and separating),
    ``in_contact``, ``trapped`` (not left), ``ruptured`` (a bridge model's pair that left), the final gap and
    ``liquid_i``, ``liquid_j``."""
    ri, rj = radii_m(rows)
    gap = np.asarray(state["x_j"], float) - np.asarray(state["x_i"], float) - ri - rj
    left = left_pair(rows, state)
    wet = rows["cohesion"].isin(LIQUID_MODELS).to_numpy()
    e = (np.asarray(state["vx_j"], float) - np.asarray(state["vx_i"], float)) / column(rows, "impact_speed")
    return {"e": np.where(left, e, 0.0), "left": left, "in_contact": gap <= 0.0, "trapped": ~left,
            "ruptured": left & wet, "gap_end_m": gap, "liquid_i": np.asarray(state["liquid_i"], float),
            "liquid_j": np.asarray(state["liquid_j"], float)}


def theory(rows, observed=None):
    """The DP5 reference of each row: ``e_reference`` (0 if trapped), ``trapped_reference``, ``t_end_s_reference``
    (from first touch to the exit, the rupture or the turn back) and ``reach_m`` (the rupture gap)."""
    outs = reference_outcomes(rows)
    return {"e_reference": np.array([o.e for o in outs], float),
            "trapped_reference": np.array([o.trapped for o in outs], bool),
            "t_end_s_reference": np.array([o.t_end_s for o in outs], float), "reach_m": reach_m(rows)}


def reduce_wall(cases):
    """A sphere on a wall is its own reference problem."""
    return {"mass": column(cases, "mass"), "radius": column(cases, "radius")}


def reduce_pair(cases):
    """A head-on pair is the sphere ``m* = m_i m_j / (m_i + m_j)``, ``R* = R_i R_j / (R_i + R_j)`` on a wall for
    the normal law (the cohesion model sees both radii)."""
    from ..physics.effective import effective_mass_kg, effective_radius_m
    from ..physics.linear import sphere_mass_kg

    mi = sphere_mass_kg(column(cases, "rho"), column(cases, "diameter"))
    mj = sphere_mass_kg(column(cases, "rho_j"), column(cases, "diameter_j"))
    return {"mass": effective_mass_kg(mi, mj),
            "radius": effective_radius_m(0.5 * column(cases, "diameter"), 0.5 * column(cases, "diameter_j"))}


COHESION_WALL = Scene(name="cohesion_wall", summary="sphere onto a plane with a cohesion model, until apart or trapped",
                      template="cohesion_wall.in", dump_columns=("id", "type", "z", "vz", "fz"), start=start,
                      reduce=reduce_wall, replica=wall_replica, observables=wall_observables, theory=theory,
                      own_segment=True, slots=("cohesion",), state_names=WALL_STATE, plannable=False, serves=())
COHESION_PAIR = Scene(name="cohesion_pair",
                      summary="two spheres head on with a cohesion model, until apart (bridge ruptured) or trapped",
                      template="cohesion_pair.in", dump_columns=("id", "type", "x", "vx", "fx"), start=start,
                      reduce=reduce_pair, replica=pair_replica, observables=pair_observables, theory=theory,
                      own_segment=True, slots=("cohesion",), atoms_per_case=2, state_names=PAIR_STATE,
                      plannable=False, serves=())
SCENES = (COHESION_WALL, COHESION_PAIR)


def scene_of(rows):
    """The scene of the rows: ``cohesion_pair`` if they have a partner sphere (``diameter_j``), else the wall."""
    return COHESION_PAIR if is_pair(rows) else COHESION_WALL
