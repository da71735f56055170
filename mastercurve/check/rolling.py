"""``mastercurve check``'s rolling table: what a deck's ``rolling_friction`` does to a sphere on its wall.

For each particle-wall contact whose wall line reads ``rolling_friction <name>``
of :data:`mastercurve.models.ROLLING_LAWS` (with ``tangential history`` on a
normal law the 3-D replica follows), LIGGGHTS runs the scene ``rolling_wall``
of :mod:`mastercurve.models.rolling` with the deck's materials, friction,
rolling properties and time step, in the same LIGGGHTS process as the deck's
other measurements: the sphere at rest on the plane under the deck's gravity,
launched rolling at the check's speed ``v0`` (``characteristicVelocity`` or
``--impact-velocity``), launched sliding (``omega0 = 0``), and at rest on slopes
of 0.8 and 1.2 times LIGGGHTS' critical angle.  The table gives the stopping
time and distance of LIGGGHTS, the replica (bit for bit) and the closed forms
(:mod:`mastercurve.physics.rolling_closed_forms`, LIGGGHTS' geometry and the
rigid sphere's), the state after the stop, the critical angle and whether the
slopes hold, and warnings.  A pair contact with a rolling model is named in one
line (the pair scene is in the rolling study).  Calls for
:mod:`mastercurve.check.deck`: :func:`rolling_tables`, :func:`rolling_plan`,
:func:`fill_rolling`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from ..io.deckcompat import absent_message
from ..models import LAWS, ROLLING_LAWS, SCENES
from ..models.base import LawInputError
from ..models.rolling import ROLLING_WALL, rocking_theory
from ..studies.rolling import plan_cases
from .contacts import WALL, deck_lookup
from .tangential import _wall_model

SLOPES_OF_CRITICAL = (0.8, 1.2)
SERIES_EVERY = 10
RUN_FACTOR = 1.6  # rigid stopping times
MIN_STEPS_PER_ROLLING_PERIOD = 10  # below this the rolling spring's period is not resolved
MAX_ROLLING_STEPS = 20_000  # per launch at the deck's dt; a slower launch keeps the replica's cost near LIGGGHTS'


@dataclass(frozen=True)
class RollingRow:
    """One launch of one contact (SI units): LIGGGHTS, the replica and the closed forms."""

    launch: str
    slope_deg: float
    stop_time_s: float
    stop_distance_m: float
    stop_time_theory_s: float
    stop_distance_theory_m: float
    stop_distance_rigid_m: float
    after_stop: str
    replica_identical: bool


@dataclass(frozen=True)
class RollingTable:
    """The rolling behaviour of one particle-wall contact of the deck (``rows`` empty until measured)."""

    contact: str
    source: str
    source_line: int
    model: str
    rolling_friction: str
    rolling_coefficient: float
    properties: dict
    launch_speed_m_per_s: float
    timestep_s: float
    launch_note: str = ""  # why the launch is slower than the deck's impact speed (empty if it is not)
    critical_slope_deg: float = math.nan
    critical_slope_rigid_deg: float = math.nan
    rolling_period_s: float = math.nan  # the slow rocking mode at rest (rolling_theory.rocking_modes)
    rocking_damping_ratio: float = math.nan
    status: str = "not run"
    rows: tuple = ()
    warnings: tuple = ()


def _rows(index, rep, wall, law, props, v0, gravity, dt):
    """The plan rows of one contact (segment ``index``)."""
    normal = LAWS[rep.model]
    keys = {normal.column_of(k): value for k, value in rep.keys.items()}
    r, rho = rep.radius_m[0], rep.density_kg_per_m3[0]
    common = dict(scene=ROLLING_WALL.name, model=normal.name, tangential="history", rolling_friction=law.name,
                  rho=rho, diameter=2.0 * r, radius=r, limit_force=bool(rep.limit_force),
                  tangential_damping=bool(wall.settings.get("tangential_damping", True)),
                  kt_to_kn=bool(wall.settings.get("ktToKnUser", False)),
                  torsion_torque=bool(wall.settings.get("torsionTorque", False)), spc=np.nan,
                  launch_speed=v0, **props, **keys)
    cases = [dict(common, group=f"{index}/level", launch=launch, slope_of_critical=0.0, kind=launch)
             for launch in ("roll", "slide")]
    cases += [dict(common, group=f"{index}/slope{f:g}", launch="rest", slope_of_critical=f, kind="slope")
              for f in SLOPES_OF_CRITICAL]
    rows = plan_cases(pd.DataFrame(cases), gravity, dt_s=dt, run_factor=RUN_FACTOR, series_every=SERIES_EVERY)
    rows["group"] = [f"check/{g}" for g in rows["group"]]
    return rows


def launch_speed(impact_speed_m_per_s, gravity_m_per_s2, rolling_coefficient, timestep_s,
                 max_steps=MAX_ROLLING_STEPS):
    """``(v0, note)``: the rolling launch speed [m/s] of a check and why it is not the deck's impact speed.

    A rigid sphere rolling against a constant torque ``mu_r m g R`` decelerates at ``a = (5/7) mu_r g``
    (``rolling_theory.rolling_stop``), so a launch at ``v`` is run ``RUN_FACTOR v / a`` seconds.  Where that
    is more than ``max_steps`` steps of the deck's dt, the launch is slowed to the speed that stops within
    them: the stopping time scales as ``v0`` and the distance as ``v0^2`` (constant torque), and the rest,
    the critical slope and rocking do not depend on ``v0``.  ``note`` names both speeds and the step count
    a launch at the impact speed would take (empty when no slowing is needed)."""
    v, g, mu_r, dt = (float(x) for x in (impact_speed_m_per_s, gravity_m_per_s2, rolling_coefficient, timestep_s))
    if not (v > 0.0 and g > 0.0 and mu_r > 0.0 and dt > 0.0):
        return v, ""
    steps = RUN_FACTOR * v / (5.0 / 7.0 * mu_r * g) / dt
    if steps <= max_steps:
        return v, ""
    v0 = v * max_steps / steps
    note = (f"launched at {v0:.4g} m/s, not the impact speed {v:.4g} m/s: a roll from {v:.4g} m/s lasts "
            f"{steps:.3g} steps at this dt (the check runs at most {max_steps}); the stop time grows as v0 and "
            f"the distance as v0^2")
    return v0, note


def rolling_tables(deck, reports):
    """``(tables, plans)``: every :class:`RollingTable` (not yet measured) and ``(table index, plan rows)``."""
    tables, plans = [], []
    for rep in reports:
        if rep.kind != WALL:
            if deck.pair is not None and deck.pair.rolling_friction:
                tables.append(RollingTable(rep.contact, rep.source, rep.source_line, rep.model,
                                           deck.pair.rolling_friction, math.nan, {}, rep.impact_speed_m_per_s,
                                           deck.timestep_s or math.nan, status="not measured", warnings=(
                    "particle-particle rolling friction: measured by the rolling study's pair scene "
                    "(snakemake rolling), not by check",)))
            continue
        wall = _wall_model(deck, rep)
        if wall is None or not wall.rolling_friction:
            continue
        base = dict(contact=rep.contact, source=rep.source, source_line=rep.source_line, model=rep.model,
                    rolling_friction=wall.rolling_friction, rolling_coefficient=math.nan, properties={},
                    launch_speed_m_per_s=rep.impact_speed_m_per_s, timestep_s=deck.timestep_s or math.nan)
        law = ROLLING_LAWS.get(wall.rolling_friction)
        if law is None:
            tables.append(RollingTable(**base, status="not interpreted", warnings=(
                absent_message("rolling_friction", wall.rolling_friction),)))
            continue
        why = ""
        if LAWS[rep.model].replica_3d is None:
            why = f"rolling friction is verified on model {', '.join(n for n, x in LAWS.items() if x.replica_3d)}"
        elif wall.tangential != "history":
            why = "the rolling models keep their history with tangential history only"
        elif not rep.keys or deck.timestep_s is None:
            why = "the normal contact or the timestep is not known"
        elif not rep.gravity_normal_m_per_s2:
            why = "no gravity presses the sphere on this wall: nothing rolls on it"
        if why:
            tables.append(RollingTable(**base, status="not measured", warnings=(why,)))
            continue
        try:
            look = deck_lookup(deck, wall, *rep.types)
            props = {"rolling_coefficient": look.pair("coefficientRollingFriction"),
                     "friction": look.pair("coefficientFriction")}
            if "coefficientRollingViscousDamping" in law.properties:
                props["rolling_damping"] = look.pair("coefficientRollingViscousDamping")
            if "rollingStiffness" in law.properties:
                props["rolling_stiffness"] = look.scalar("rollingStiffness")
            v0, note = launch_speed(rep.impact_speed_m_per_s, rep.gravity_normal_m_per_s2,
                                    float(props["rolling_coefficient"]), deck.timestep_s)
            rows = _rows(len(plans), rep, wall, law, props, v0, rep.gravity_normal_m_per_s2, deck.timestep_s)
            law.validate(rows)
        except LawInputError as err:
            tables.append(RollingTable(**base, status="not measured", warnings=(str(err),)))
            continue
        shown = {k: v for k, v in props.items() if k != "friction"}
        tables.append(RollingTable(**{**base, "rolling_coefficient": float(props["rolling_coefficient"]),
                                      "properties": shown, "launch_speed_m_per_s": v0, "launch_note": note}))
        plans.append((len(tables) - 1, rows))
    return tables, plans


def rolling_plan(plans):
    """The plan rows of all tables of :func:`rolling_tables`, case ids and segments made distinct."""
    if not plans:
        return None
    parts, n_case, n_seg = [], 0, 0
    for _, rows in plans:
        rows = rows.copy()
        rows["case_id"] += n_case
        rows["segment"] += n_seg
        n_case, n_seg = int(rows["case_id"].max()) + 1, int(rows["segment"].max()) + 1
        parts.append(rows)
    return pd.concat(parts, ignore_index=True).assign(batch=0)


def _parts(plans):
    """``(k, rows)`` of each table ``k`` of ``plans``: its rows of :func:`rolling_plan`."""
    rows_all, start, out = rolling_plan(plans), 0, []
    for k, part in plans:
        out.append((k, rows_all.iloc[start:start + len(part)]))
        start += len(part)
    return out


def rolling_replicas(plans):
    """The replica's final states of the rows of every table of ``plans`` (in its order): they need no
    LIGGGHTS result, so ``check`` runs them while LIGGGHTS runs."""
    return [SCENES[ROLLING_WALL.name].replica(mine) for _, mine in _parts(plans)]


def fill_rolling(tables, plans, states, offsets=None, replicas=None):
    """``tables`` measured from LIGGGHTS' ``states`` of the rows of :func:`rolling_plan` (in its order);
    ``replicas``: :func:`rolling_replicas` of ``plans`` if already run."""
    tables = list(tables)
    states = states.set_index("case_id")
    parts = _parts(plans)
    for (k, mine), rep in zip(parts, replicas if replicas is not None else [None] * len(parts)):
        tables[k] = measured_table(tables[k], mine, states.loc[mine["case_id"]].reset_index(), rep)
    return tables


def measured_table(table, part, lig, rep=None):
    """``table`` with LIGGGHTS' states ``lig`` of its plan rows ``part``, the replica's verdict and warnings
    (``rep``: the replica's states of ``part``, run here if None)."""
    scene = SCENES[ROLLING_WALL.name]
    rep = scene.replica(part) if rep is None else rep
    obs = scene.observables(part, lig)
    theo = scene.theory(part, obs)
    same = np.all([lig[c].to_numpy() == rep[c].to_numpy() for c in scene.state_columns], axis=0)
    rows = tuple(RollingRow(str(part["launch"].iloc[i]), float(part["slope_deg"].iloc[i]),
                            float(obs["stop_time_s"][i]), float(obs["stop_distance_m"][i]),
                            float(theo["stop_time_s_theory"][i]), float(theo["stop_distance_m_theory"][i]),
                            float(theo["stop_distance_m_rigid"][i]), str(obs["after_stop"][i]), bool(same[i]))
                 for i in range(len(part)))
    warnings = list(table.warnings)
    rock = rocking_theory(part.iloc[:1])  # the springs' slow rocking mode at rest (checked on LIGGGHTS in the study)
    period, zeta = float(rock["rocking_period_s_theory"][0]), float(rock["rocking_damping_ratio_theory"][0])
    if np.isfinite(period) and period / table.timestep_s < MIN_STEPS_PER_ROLLING_PERIOD:
        warnings.append(f"the time step resolves the rolling spring's rocking period {period:.3g} s in "
                        f"{period / table.timestep_s:.3g} steps (< {MIN_STEPS_PER_ROLLING_PERIOD})")
    for row in rows:
        if row.launch in ("roll", "slide") and row.after_stop == "never stops":
            warnings.append(f"{row.launch} launch: the sphere never stops at this dt")
    held, moved = rows[2].after_stop != "moves", rows[3].after_stop == "moves"
    if not (held and moved):
        warnings.append(f"the slopes at 0.8 and 1.2 times the critical angle: {rows[2].after_stop}, "
                        f"{rows[3].after_stop} (expected held, moves)")
    if table.model == "hooke":
        warnings.append("model hooke: kn (and so the rolling torque's spring models) is set by "
                        "characteristicVelocity, not by this rolling speed")
    if not same.all():
        warnings.append("the replica differs from LIGGGHTS (report this deck)")
    theo_first = theo["critical_slope_deg_theory"][0], theo["critical_slope_deg_rigid"][0]
    return replace(table, status="ok", rows=rows, warnings=tuple(warnings), rolling_period_s=period,
                   rocking_damping_ratio=zeta,
                   critical_slope_deg=float(theo_first[0]), critical_slope_rigid_deg=float(theo_first[1]))
