"""``mastercurve check``'s cohesion table: what a deck's ``cohesion`` model does to the impact of each contact.

For each contact (particle-wall and particle-particle) whose wall fix or ``pair_style gran`` names a model of
the ``cohesion`` slot (:data:`mastercurve.models.cohesion.MODELS`), with the deck's materials, cohesion
properties, time step and impact speed:

* e **with** cohesion at the impact speed from LIGGGHTS (a cohesion deck per contact,
  :mod:`mastercurve.io.cohesion_run`: a sphere on the primitive plane under the contact's gravity, or the two
  spheres head-on without gravity; all in one LIGGGHTS process, run again one by one if it fails, so a crash
  is that row's result and the other contacts are still measured), from the replica (:mod:`mastercurve.models.cohesion_cases`, compared bit for bit) and from the
  reference (:func:`mastercurve.physics.cohesion_reference.impact`, DP5 with events);
* the sticking speed: the reference's by bisection, and LIGGGHTS' at the deck's dt (by bisection on its
  bit-identical replica, all trial speeds in one vectorised run);
* the resting overlap (static balance of the normal law, the cohesion force and the gravity into the wall;
  the closed form of hertz + sjkr2 without gravity beside it), and the rupture distance of the capillary
  models (the code's rule, ``physics.cohesion``);
* warnings: a sticking impact speed, a neighbour skin or close window shorter than the rupture distance, a
  pair-only model on a wall (docs/cohesion.md: LIGGGHTS' primitive walls give no force across a gap), a
  linear spring softened (past zero) by sjkr/sjkr2, and the documentation-against-code departures of
  docs/cohesion.md that the deck's settings meet.

Calls for :mod:`mastercurve.check.deck`: :func:`cohesion_tables`, :func:`measure_cohesion`.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd

from ..io.cohesion_run import run_batched
from ..io.deckcompat import absent_message
from ..models import LAWS
from ..models.base import LawInputError
from ..models.cohesion import MODELS as COHESION_MODELS
from ..models.cohesion_cases import pair_replica, prepared, wall_replica
from ..physics import cohesion as C
from ..physics.cohesion_reference import (CohesiveImpact, Outcome, bracket_round, impacts, resting_overlaps_m,
                                          rupture_gap_m)
from .contacts import WALL, deck_lookup
from .report import timed
from .tangential import _wall_model

CAPILLARY = ("easo/capillary/viscous", "washino/capillary/viscous")
LINEAR_SPRINGS = ("hooke", "hooke/stiffness")
REFERENCE_RTOL = 1e-9  # DP5 tolerance of the reference e (e moves by < 1e-8 from 1e-10: docs/cohesion.md)
# DP5 tolerance in the bisection; against 1e-9 the sticking speed moves by 0 (in.cohesion), 5e-6 (sjkr wall of
# box_cohesion.in), 2e-4 (easo wall of cohesion_easo_hooke.in)
STICK_REFERENCE_RTOL = 1e-7
STICK_SPEED_RTOL = 1e-4  # relative bisection width of the reference's sticking speed (its rtol error: 2e-4)
STICK_BRACKET = 1e-4, 1e3  # the sticking speed is sought in [1e-4, 1e3] times the impact speed
STICK_BRACKET_STEP = 8.0  # the bracket's search steps the speed by this factor (then two rounds of trials)
# DP5 tolerance of rounds 1 and 2 of the search, which only place the threshold for round 3 (at
# STICK_REFERENCE_RTOL): 18-45 DP5 steps an impact 1 % from the threshold instead of 39-95 on the test decks, and
# the threshold within 2.4e-4 of rtol 1e-9's on their 15 contacts that stick, 1.6e-3 on 10 washino pairs (1e-4
# gives up to 2.2e-2 there; docs/check.md, scripts/sticking_search_agreement.py --rtols)
STICK_LOOSE_RTOL = 1e-5
STICK_LOOSE_PAD = 5e-3  # round 3 searches round 2's bracket widened by this on each side (3.1 times that 1.6e-3)
NEAR_STICK = 1.05  # the replica's search runs last RUN_MARGIN times the reference's time to exit at this times
# the bracket's upper end after its second round (within 1.5 % of v_stick, about 2 % at STICK_LOOSE_RTOL)
REPLICA_TRIALS = 36  # trial speeds per round of the replica's vectorised bisection
REPLICA_ROUNDS = 3  # the rounds the step budget counts: the bracket's log width shrinks by REPLICA_TRIALS + 1 each
REPLICA_SPEED_RTOL = 1e-4  # rounds go on until the bracket's log width is this (2 from the first bracket, 3 else)
# times the reference's sticking speed: the first that holds the replica's threshold (LIGGGHTS' scheme error at
# 25-3200 steps per contact is 0.01-2 %, docs/cohesion.md, so the first nearly always does)
REPLICA_BRACKETS = ((0.95, 1.05), (0.5, 2.0), (0.05, 20.0))
REPLICA_STEP_BUDGET = 3_000  # steps of the vectorised replica runs of one contact's search (~1 s for a pair)
RUN_MARGIN = 2.0  # LIGGGHTS runs RUN_MARGIN times the reference's time from touch to exit (or rupture)
MIN_RUN_STEPS = 50
MAX_RUN_STEPS = 5_000_000
WASHINO_START_GAP = 1.05  # a washino pair starts at this times its rupture distance: the bridge forms on approach


@dataclass(frozen=True)
class CohesionTable:
    """The cohesive impact of one contact of the deck (SI units; NaN where not computed, ``warnings`` say why).

    ``e_*``: e with cohesion at ``impact_speed_m_per_s`` (0: the bodies are trapped), from LIGGGHTS, the
    replica and the reference; ``sticking_speed_reference_m_per_s`` by bisection on the reference (0: the
    contact never traps), ``sticking_speed_dt_m_per_s`` LIGGGHTS' at the deck's dt (its replica's, bit for bit);
    ``resting_overlap_m`` the static balance (``resting_overlap_closed_form_m`` for hertz + sjkr2 without
    gravity); ``rupture_distance_m`` the gap at which a capillary bridge breaks (NaN for sjkr, sjkr2).
    """

    kind: str
    contact: str
    source: str
    source_line: int
    model: str
    cohesion: str
    properties: dict
    impact_speed_m_per_s: float
    timestep_s: float
    e_liggghts: float = math.nan
    e_replica: float = math.nan
    e_reference: float = math.nan
    liggghts_status: str = "not run"  # ok, stuck, not ended, crashed, not measured, not run
    liggghts_reason: str = ""
    replica_identical: bool | None = None
    trapped_reference: bool | None = None
    sticking_speed_reference_m_per_s: float = math.nan
    sticking_speed_dt_m_per_s: float = math.nan
    resting_overlap_m: float = math.nan
    resting_overlap_closed_form_m: float = math.nan
    rupture_distance_m: float = math.nan
    n_steps: int = 0
    status: str = "not run"  # ok, not measured, not interpreted, not run
    warnings: tuple = ()


# ---------------------------------------------------------------------------------------------- pure helpers
def rebound(kind, state, v0, radius_i, radius_j=0.0, gravity=0.0, rupture=0.0):
    """``(e, status)`` from a final state: wall ``state = (z, vz)`` (plane ``z = 0``), pair
    ``(x_i, vx_i, x_j, vx_j)`` (sphere i launched at ``v0`` towards j).

    Wall: above the plane (``z > R``) the sphere has left; its exit speed is ``sqrt(vz^2 + 2 g (z - R))`` (free
    flight under ``gravity`` since the exit), ``e`` that over ``v0``; touching at the end: ``stuck`` (e = 0).
    Pair: apart by more than ``rupture`` (0 without a bridge) and separating: ``e = (vx_j - vx_i) / v0``;
    within the bridge's reach and separating: ``not ended``; else ``stuck`` (e = 0).  Not finite: ``not finite``.
    """
    if not np.all(np.isfinite(state)):
        return math.nan, "not finite"
    if kind == WALL:
        z, vz = state
        if z > radius_i:
            return math.sqrt(vz * vz + 2.0 * gravity * (z - radius_i)) / v0, "ok"
        return 0.0, "stuck"
    x_i, vx_i, x_j, vx_j = state
    gap, v_sep = x_j - x_i - radius_i - radius_j, vx_j - vx_i
    if v_sep > 0.0 and gap > rupture:
        return v_sep / v0, "ok"
    if v_sep > 0.0 and gap > 0.0:
        return math.nan, "not ended"
    return 0.0, "stuck"


def softening_ratio(cohesion, kind, kn_N_per_m, energy_density_J_per_m3, radius_i_m, radius_j_m=None):
    """``kc / kn``: the stiffness sjkr2 (sjkr to first order in ``delta / R``) takes from a linear spring ``kn``
    (docs/cohesion.md, ``cohesion_model_sjkr2.h:96-100``); >= 1: the net spring is attractive."""
    if cohesion not in ("sjkr", "sjkr2"):
        return math.nan
    kc = (C.sjkr2_wall_stiffness_N_per_m(energy_density_J_per_m3, radius_i_m) if kind == WALL
          else C.sjkr2_pair_stiffness_N_per_m(energy_density_J_per_m3, radius_i_m, radius_j_m))
    return float(kc / kn_N_per_m)


def effective_contact_distance_factor(deck_factor, cohesion_factor):
    """LIGGGHTS' contact distance factor: the largest of 1, the deck's ``neigh_modify contact_distance_factor``
    and the one the model registers (``neighbor.h:141-142``, ``neighbor.cpp:122, 1917-1920``)."""
    return max(1.0, deck_factor or 1.0, cohesion_factor or 1.0)


# --------------------------------------------------------------------------------------------- the deck side
def _cohesion_keys(law, look, settings):
    """The cohesion model's config keys from the deck's property tables (``docs/cohesion.md``)."""
    keys = {"tangential_reduce": bool(settings.get("tangential_reduce", False))}
    if law.name in ("sjkr", "sjkr2"):
        return keys | {"cohesion_energy_density": look.pair("cohesionEnergyDensity")}
    angle_i, angle_j = look.per_type("contactAngle")
    return keys | {"surface_tension": look.scalar("surfaceTension"), "contact_angle": angle_i,
                   "contact_angle_j": angle_j, "liquid_content": look.scalar("surfaceLiquidContentInitial"),
                   "fluid_viscosity": look.scalar("fluidViscosity"),
                   "min_separation_ratio": look.scalar("minSeparationDistanceRatio"),
                   "max_separation_ratio": look.scalar("maxSeparationDistanceRatio")}


_ROWS_MEMO = {}  # (id(report), keys, speed, dt) -> (report, rows): a check asks for a contact's row three times
ROWS_MEMO_SIZE = 64


def _rows(rep, cohesion_keys, speed, dt, n_steps=1, gap0=0.0):
    """The prepared plan row(s) of one contact (``speed`` may be an array: one row per speed).  The row of one
    speed is built once per report, keys, speed and dt (``prepared`` costs about 2.5 ms); the run's ``n_steps``
    and ``gap0``, which nothing prepared reads, are set on a copy."""
    speeds = np.atleast_1d(np.asarray(speed, dtype=float))
    key = _memo_key(rep, cohesion_keys, speeds, dt)
    hit = None if key is None else _ROWS_MEMO.get(key)
    if hit is not None and hit[0] is rep:
        return hit[1].assign(n_steps=int(n_steps), gap0=gap0)
    rows = _rows_built(rep, cohesion_keys, speeds, dt, n_steps, gap0)
    _remember(key, rep, rows)
    return rows


def _rows_built(rep, cohesion_keys, speeds, dt, n_steps, gap0):
    """The prepared rows of one contact at ``speeds``, built anew (:func:`_rows` without its memo)."""
    return prepared(pd.DataFrame([dict(_row_values(rep, cohesion_keys, dt, n_steps, gap0), impact_speed=v)
                                  for v in speeds]), pair=rep.kind != WALL)


def _memo_key(rep, cohesion_keys, speeds, dt):
    """The key of :func:`_rows`' memo for one speed (None: several speeds, or keys that are not hashable)."""
    if speeds.size != 1:
        return None
    try:
        key = (id(rep), tuple(sorted(cohesion_keys.items())), float(speeds[0]), dt)
        hash(key)
    except TypeError:  # a key that is not hashable: built every time
        return None
    return key


def _remember(key, rep, rows):
    if key is not None:
        if len(_ROWS_MEMO) >= ROWS_MEMO_SIZE:
            _ROWS_MEMO.clear()
        _ROWS_MEMO[key] = (rep, rows.copy())  # the report kept alive: its id is not reused


def _row_values(rep, cohesion_keys, dt, n_steps, gap0):
    """The plan row of one contact before :func:`~mastercurve.models.cohesion_cases.prepared`, but its speed."""
    law = LAWS[rep.model]
    base = dict(model=rep.model, cohesion=cohesion_keys["cohesion"], rho=rep.density_kg_per_m3[0],
                diameter=2.0 * rep.radius_m[0], gap0=gap0, dt=dt, n_steps=int(n_steps),
                limit_force=bool(rep.limit_force),
                **{law.column_of(k): v for k, v in rep.keys.items()},
                **{k: v for k, v in cohesion_keys.items() if k != "cohesion"})
    if rep.kind != WALL:
        base |= dict(rho_j=rep.density_kg_per_m3[1], diameter_j=2.0 * rep.radius_m[1], gravity=0.0)
    else:
        base |= dict(gravity=float(rep.gravity_normal_m_per_s2 or 0.0))
    return base


def _rows_together(contacts, dt):
    """Put the prepared row of each contact ``(report, cohesion keys, speed)`` into :func:`_rows`' memo, the
    contacts of one normal law, cohesion model, kind and set of columns in one
    :func:`~mastercurve.models.cohesion_cases.prepared` call: it is elementwise per row, so each row's values are
    those of a call of its own, and a call costs about 2.5 ms.  A group whose call raises is left to
    :func:`_rows`, contact by contact (its message then names the contact's own values)."""
    groups = {}
    for rep, keys, speed in contacts:
        speeds = np.atleast_1d(float(speed))
        key = _memo_key(rep, keys, speeds, dt)
        if key is None:
            continue
        values = _row_values(rep, keys, dt, 1, 0.0)
        group = (rep.kind != WALL, values["model"], values["cohesion"], tuple((k, type(v)) for k, v in values.items()))
        groups.setdefault(group, []).append((key, rep, dict(values, impact_speed=float(speeds[0]))))
    for (pair, *_), members in groups.items():
        if len(members) < 2:
            continue
        try:
            rows = prepared(pd.DataFrame([row for _, _, row in members]), pair=pair)
        except LawInputError:
            continue
        for i, (key, rep, _) in enumerate(members):
            _remember(key, rep, rows.iloc[[i]].reset_index(drop=True))


def reference_problem(rows, kind):
    """The :class:`~mastercurve.physics.cohesion_reference.CohesiveImpact` of the first prepared row."""
    law, cl = LAWS[rows["model"].iat[0]], COHESION_MODELS[rows["cohesion"].iat[0]]
    first = rows.iloc[[0]]
    p1, p2 = (float(first[c].iat[0]) for c in law.force_columns)
    r_i = 0.5 * float(first["diameter"].iat[0])
    r_j = None if kind == WALL else 0.5 * float(first["diameter_j"].iat[0])
    return CohesiveImpact(float(first["mass"].iat[0]), r_i, r_j, law.liggghts_force, p1, p2,
                          float(first["radius"].iat[0]), bool(first["limit_force"].iat[0]), cl.kernel,
                          cl.params(first), gravity=float(first["gravity"].iat[0]))


def cohesion_tables(deck, reports):
    """``(tables, inputs)``: a :class:`CohesionTable` per contact with a cohesion model (not yet measured) and
    ``inputs[k]`` = ``(report, cohesion keys)`` of the measurable ones (None for the others)."""
    tables, inputs, pending = [], [], []
    for rep in reports:
        model = deck.pair if rep.kind != WALL else _wall_model(deck, rep)
        if model is None or not model.cohesion:
            continue
        base = dict(kind=rep.kind, contact=rep.contact, source=rep.source, source_line=rep.source_line,
                    model=rep.model, cohesion=model.cohesion, properties={},
                    impact_speed_m_per_s=rep.impact_speed_m_per_s, timestep_s=deck.timestep_s or math.nan)
        law = COHESION_MODELS.get(model.cohesion)
        if law is None:
            tables.append(CohesionTable(**base, status="not interpreted", warnings=(
                absent_message("cohesion", model.cohesion),)))
            inputs.append(None)
            continue
        why = ""
        if not rep.keys:
            why = "the normal contact was not evaluated (see its row's warnings)"
        elif deck.timestep_s is None:
            why = "the deck's time step is not known"
        elif law.name == "washino/capillary/viscous" and any(
                model.settings.get(s) for s in ("limitLiquidContent", "modifyLbVolume")):
            why = "washino with limitLiquidContent or modifyLbVolume on is not interpreted"
        keys = {}
        if not why:
            try:
                keys = _cohesion_keys(law, deck_lookup(deck, model, *rep.types), model.settings)
            except LawInputError as err:
                why = str(err)
        if why:
            tables.append(CohesionTable(**base, status="not measured", warnings=(why,)))
            inputs.append(None)
            continue
        tables.append(None)  # its plan row first, with the others' (_rows_together)
        inputs.append(None)
        pending.append((len(tables) - 1, base, rep, dict(keys, cohesion=law.name), keys))
    _rows_together([(rep, coh_keys, rep.impact_speed_m_per_s) for _, _, rep, coh_keys, _ in pending],
                   deck.timestep_s)
    for k, base, rep, coh_keys, keys in pending:
        try:
            rows = _rows(rep, coh_keys, rep.impact_speed_m_per_s, deck.timestep_s)
            why = _sinks(rep, coh_keys["cohesion"], rows)
        except LawInputError as err:
            why = str(err)
        if why:
            tables[k] = CohesionTable(**base, status="not measured", warnings=(why,))
            continue
        tables[k] = CohesionTable(**{**base, "properties": keys})
        inputs[k] = (rep, coh_keys)
    return tables, inputs


def _sinks(rep, name, rows):
    """The warning of a linear spring that sjkr/sjkr2 soften past zero stiffness (nothing to measure), or ""."""
    normal = LAWS[rep.model]
    if name not in ("sjkr", "sjkr2") or normal.name not in LINEAR_SPRINGS:
        return ""
    kn = float(rows[normal.force_columns[0]].iat[0])
    ratio = softening_ratio(name, rep.kind, kn, float(rows["cohesion_energy_density"].iat[0]), rep.radius_m[0],
                            None if rep.kind == WALL else rep.radius_m[1])
    if ratio < 1.0:
        return ""
    return (f"model {normal.name} softened past zero stiffness by {name}: kc = {ratio:.3g} kn, the net spring is "
            "attractive and the sphere sinks without bound (docs/cohesion.md, cohesion_model_sjkr2.h:98-100): "
            "no e, no sticking speed, no resting overlap")


# ---------------------------------------------------------------------------------------------- measuring
def _sticking_references(imps, v0s):
    """The reference's sticking speed of every problem ``imps[k]`` (its impact speed ``v0s[k]``) and an impact just
    above it, with the impact at ``v0s[k]`` itself, all contacts' impacts integrated together in three
    rounds (:func:`~mastercurve.physics.cohesion_reference.impacts`).

    Returns ``(at_v0, v_stick, near)``: the outcomes at ``v0`` (REFERENCE_RTOL), the sticking speeds (0 if nothing
    traps down to ``STICK_BRACKET[0] v0``, inf if everything does up to ``STICK_BRACKET[1] v0``) and the outcomes
    at NEAR_STICK times the upper end of the bracket after round 2 (1 to about 1.02 times ``v_stick``, at
    STICK_REFERENCE_RTOL: their time to exit only sizes runs; None where the speed is 0 or inf), which size the
    replica's search (:func:`sticking_speed_at_dt`).

    Rounds 1 and 2 place the threshold at STICK_LOOSE_RTOL (:func:`_ladder`, then 144 trial speeds in each
    factor-8 bracket, :func:`~mastercurve.physics.cohesion_reference.bracket_round`), round 3 finds it at
    STICK_REFERENCE_RTOL inside round 2's bracket widened by STICK_LOOSE_PAD on each side (within
    STICK_BRACKET), with enough trial speeds to bring it to STICK_SPEED_RTOL in one round, and runs the impacts
    near the sticking speed.  The sticking speed is the middle of a bracket whose ends are round 3's impacts
    (the lower trapped, the upper leaving, at STICK_REFERENCE_RTOL); a 0 or inf is confirmed by the ladder's
    last rung at STICK_REFERENCE_RTOL in round 3.  A contact whose threshold round 3 does not hold (or whose
    last rung it contradicts) is searched again at STICK_REFERENCE_RTOL in all three rounds
    (:func:`_tight_search`).  The impacts at ``v0`` at REFERENCE_RTOL ride in the background of rounds 1 and 2,
    beside the lanes of their normal law and cohesion model, paused where those end (the same doubles as one run:
    :class:`~mastercurve.physics.cohesion_reference.Paused`), and end in round 3: they take no round's time of
    their own (in round 1, where the other lanes take 35-80 DP5 steps, one at 1e-9 took up to 190 and set the
    round's cost)."""
    n = len(imps)
    riders = [(imps[k], v0s[k], REFERENCE_RTOL, None, True) for k in range(n)]
    lo, hi, v_stick, ends, at_v0 = _ladder(imps, v0s, STICK_LOOSE_RTOL, riders)
    open_ = sorted(lo)
    running = [k for k in range(n) if not isinstance(at_v0[k], Outcome)]
    new_lo, new_hi, extra_out = bracket_round([imps[k] for k in open_], [lo[k] for k in open_],
                                              [hi[k] for k in open_], rtol=STICK_LOOSE_RTOL,
                                              extra=[(imps[k], v0s[k], REFERENCE_RTOL, at_v0[k], True)
                                                     for k in running])
    for k, o in zip(running, extra_out):
        at_v0[k] = o
    # widened, but not past the ladder's range: a threshold beyond it is searched again (0 or inf, as the ladder)
    low = {k: max(a / (1.0 + STICK_LOOSE_PAD), STICK_BRACKET[0] * v0s[k]) for k, a in zip(open_, new_lo)}
    high = {k: min(b * (1.0 + STICK_LOOSE_PAD), STICK_BRACKET[1] * v0s[k]) for k, b in zip(open_, new_hi)}
    widest = max((math.log(high[k] / low[k]) for k in open_), default=0.0)
    trials = max(1, math.ceil(widest / -math.log1p(-STICK_SPEED_RTOL)) - 1)
    running = [k for k in range(n) if not isinstance(at_v0[k], Outcome)]
    confirm = sorted(ends)
    extra = ([(imps[k], NEAR_STICK * b, STICK_REFERENCE_RTOL) for k, b in zip(open_, new_hi)]
             + [(imps[k], ends[k][0], STICK_REFERENCE_RTOL) for k in confirm]
             + [(imps[k], v0s[k], REFERENCE_RTOL, at_v0[k], False) for k in running])
    lo3, hi3, extra_out = bracket_round([imps[k] for k in open_], [low[k] for k in open_], [high[k] for k in open_],
                                        rtol=STICK_REFERENCE_RTOL, trials=trials, extra=extra)
    near = [None] * n
    for k, o in zip(open_, extra_out):
        near[k] = o
    for k, o in zip(running, extra_out[len(open_) + len(confirm):]):
        at_v0[k] = o
    again = [k for k, o in zip(confirm, extra_out[len(open_):]) if o.trapped != ends[k][1]]
    for k, a, b in zip(open_, lo3, hi3):
        if a == low[k] or b == high[k] or (b - a) > STICK_SPEED_RTOL * b:  # not held inside round 3's trials
            again.append(k)
        else:
            v_stick[k] = 0.5 * (a + b)
    if again:
        again.sort()
        v_again, near_again = _tight_search([imps[k] for k in again], [v0s[k] for k in again])
        for k, v, o in zip(again, v_again, near_again):
            v_stick[k], near[k] = v, o
    return at_v0, v_stick, near


def _ladder(imps, v0s, rtol, riders=()):
    """Round 1 of the sticking-speed search (:func:`_sticking_references`): the impacts at ``v0`` and at ``v0
    8^(+-j)`` (clipped to STICK_BRACKET) at ``rtol``, the first of which that changes the outcome of ``v0``, in the
    direction that leads to the threshold, closes a factor-STICK_BRACKET_STEP bracket; the rungs it will not read
    stop early (:class:`_LadderPruning`).  ``riders``: impacts run in the same call (``bracket_round``'s
    ``extra``: ``(imp, speed, rtol, resume, background)``).  Returns ``(lo, hi, v_stick, ends, outcomes)``: the
    brackets (dicts by problem), the sticking speeds (0 or inf where no rung flips, else NaN), ``ends[k] =
    (speed, trapped)`` the last rung of a problem with no bracket, and the riders' outcomes."""
    ladders = [_rungs(v0) for v0 in v0s]
    lanes = [(k, v) for k, ladder in enumerate(ladders) for v in [v0s[k], *ladder[0], *ladder[1]]]
    riders = list(riders)
    outs = impacts([imps[k] for k, _ in lanes] + [r[0] for r in riders], [v for _, v in lanes] + [r[1] for r in riders],
                   rtol=[rtol] * len(lanes) + [r[2] for r in riders], prune=_LadderPruning(ladders),
                   background=[len(lanes) + j for j, r in enumerate(riders) if r[4]],
                   resume=[None] * len(lanes) + [r[3] for r in riders])
    rest = iter(outs[:len(lanes)])
    v_stick, lo, hi, ends = [math.nan] * len(imps), {}, {}, {}
    for k, (down, up) in enumerate(ladders):
        out_v0 = next(rest)
        steps = [(v, next(rest)) for v in down], [(v, next(rest)) for v in up]
        trapped = out_v0.trapped
        prev = v0s[k]
        for w, out_w in steps[1] if trapped else steps[0]:
            if out_w.trapped != trapped:
                lo[k], hi[k] = (prev, w) if trapped else (w, prev)
                break
            prev = w
        else:
            v_stick[k] = math.inf if trapped else 0.0
            ends[k] = (prev, trapped)
    return lo, hi, v_stick, ends, outs[len(lanes):]


def _rungs(v0):
    """The ladder's speeds below and above ``v0`` (:func:`_ladder`): ``(down, up)``, ``v0 8^(-+j)`` clipped to
    STICK_BRACKET, nearest first."""
    lowest, highest = STICK_BRACKET[0] * v0, STICK_BRACKET[1] * v0
    down, up, v = [], [], v0
    while v > lowest:
        v = max(v / STICK_BRACKET_STEP, lowest)
        down.append(v)
    v = v0
    while v < highest:
        v = min(v * STICK_BRACKET_STEP, highest)
        up.append(v)
    return down, up


def _tight_search(imps, v0s):
    """The sticking speeds of ``imps`` with every round at STICK_REFERENCE_RTOL: :func:`_ladder`, then
    :func:`~mastercurve.physics.cohesion_reference.bracket_round` of 144 trials until the brackets are
    STICK_SPEED_RTOL wide, the last round with the impacts near the sticking speed.  Returns ``(v_stick, near)``
    (:func:`_sticking_references`, for the contacts whose threshold its round 3 did not hold)."""
    lo, hi, v_stick, _, _ = _ladder(imps, v0s, STICK_REFERENCE_RTOL)
    open_ = sorted(lo)
    near = [None] * len(imps)
    for last in (False, True):
        keys = [k for k in open_ if (hi[k] - lo[k]) > STICK_SPEED_RTOL * hi[k]]
        extra = [(imps[k], NEAR_STICK * hi[k], STICK_REFERENCE_RTOL) for k in open_] if last else []
        new_lo, new_hi, extra_out = bracket_round([imps[k] for k in keys], [lo[k] for k in keys],
                                                  [hi[k] for k in keys], rtol=STICK_REFERENCE_RTOL, extra=extra)
        for k, o in zip(open_ if last else (), extra_out):
            near[k] = o
        for k, a, b in zip(keys, new_lo, new_hi):
            lo[k], hi[k] = a, b
    for k in open_:
        v_stick[k] = 0.5 * (lo[k] + hi[k])
    return v_stick, near


class _LadderPruning:
    """The ``prune`` of round 1 of :func:`_sticking_references` (:func:`~mastercurve.physics.cohesion_reference.
    impacts`): the lanes of problem ``k`` are ``v0``, its ``down`` rungs, then its ``up`` rungs (``ladders[k]``),
    and the bracket comes from the rungs on one side only, up to the first whose outcome is not ``v0``'s.  Once
    ``v0``'s outcome is known, the rungs of the other side are not needed, nor, once a rung of its side has the
    other outcome, the rungs beyond it: those lanes stop (in ``box_cohesion.in`` the rungs at 500 and 1000 times
    ``v0``, above a ``v0`` that leaves, took 170-200 DP5 steps, the others at most 85).  The bracket is the same:
    every rung it reads runs to its end."""

    def __init__(self, ladders):
        self.sides, self.problem, self.known = [], [], {}
        start = 0
        for k, (down, up) in enumerate(ladders):
            first_down, first_up = start + 1, start + 1 + len(down)
            self.sides.append((start, list(range(first_down, first_up)),
                               list(range(first_up, first_up + len(up)))))
            self.problem += [k] * (1 + len(down) + len(up))
            start = first_up + len(up)

    def __call__(self, lane, outcome):
        if lane >= len(self.problem):  # not a rung (an impact that rides along)
            return []
        self.known[lane] = outcome
        v0_lane, down, up = self.sides[self.problem[lane]]
        at_v0 = self.known.get(v0_lane)
        if at_v0 is None:
            return []
        side, other = (up, down) if at_v0.trapped else (down, up)
        for pos, rung in enumerate(side):
            found = self.known.get(rung)
            if found is not None and found.trapped != at_v0.trapped:
                return other + side[pos + 1:]
        return other


def _run_steps(speed, dt, gap0, outcome):
    """Steps that cover the approach over ``gap0`` and RUN_MARGIN times the reference's time to exit/rupture
    (``outcome``: the reference's impact at ``speed``)."""
    t = gap0 / speed + RUN_MARGIN * outcome.t_end_s
    return int(min(MAX_RUN_STEPS, max(MIN_RUN_STEPS, math.ceil(t / dt) + 10)))


def _replica_state(rows, kind):
    if kind == WALL:
        rep = wall_replica(rows)
        return rep[["z", "vz"]].to_numpy()
    rep = pair_replica(rows)
    return rep[["x_i", "vx_i", "x_j", "vx_j"]].to_numpy()


def _replica_states(kinds, rows_list):
    """The replica's final state of each contact's run (None where the normal law has no replica on it): the
    contacts of one kind, normal law, cohesion model, gravity and limitForce in one vectorised call (the
    replicas are elementwise per row: the same doubles as one call per contact; their runs end row by row)."""
    groups = {}
    for i, (kind, rows) in enumerate(zip(kinds, rows_list)):
        key = (kind, rows["model"].iat[0], rows["cohesion"].iat[0], float(rows["gravity"].iat[0]),
               bool(rows["limit_force"].iat[0]))
        groups.setdefault(key, []).append(i)
    states = [None] * len(rows_list)
    for (kind, *_), members in groups.items():
        try:
            batch = _replica_state(pd.concat([rows_list[i] for i in members], ignore_index=True), kind)
        except LawInputError:
            continue
        for j, i in enumerate(members):
            states[i] = batch[j]
    return states


class SearchTooCostly(Exception):
    """The replica's sticking-speed search would take more than REPLICA_STEP_BUDGET steps; the message says so."""


def sticking_speed_at_dt(rep, keys, dt, v_ref, outcome, gap0, rupture, run_rows=None):
    """LIGGGHTS' sticking speed at the deck's ``dt``, by bisection on its bit-identical replica: in each round
    REPLICA_TRIALS + 2 geometric trial speeds across the bracket run together, from the first of REPLICA_BRACKETS
    that holds the threshold until the bracket is REPLICA_SPEED_RTOL wide in log; each run lasts RUN_MARGIN times
    the reference's time to exit just above ``v_ref`` (``outcome``: the reference's impact near the sticking
    speed, :func:`_sticking_references`).  A sphere on
    a wall left if its first contact ended at some step (under gravity a slow one lands again within the run: it
    left all the same, as the reference's exit says); a pair left if it is apart beyond the bridge's reach and
    separating at the end.  At a
    coarse dt the discrete outcome is not monotone in the speed at the 1e-4 level (in.cohesion, 33 steps per
    contact: brackets from two reference values 2e-5 apart end 7e-5 apart), so the value holds to about that.

    ``run_rows`` (the contact's run at the deck's speed, :func:`_rows`, or None): run in the search's first replica
    call (the replicas are elementwise per row: the doubles of a call of its own, one call fewer).  Returns
    ``(v, state)``: ``state`` that run's final state (:func:`_replica_state`; None if no replica ran it)."""
    run_state = []  # the state of run_rows, from the first call
    result = lambda v: (v, run_state[0] if run_state else None)
    if not (0.0 < v_ref < math.inf):
        return result(v_ref)
    r_i = rep.radius_m[0]
    r_j = rep.radius_m[1] if rep.kind != WALL else 0.0
    g = 0.0 if rep.kind != WALL else float(rep.gravity_normal_m_per_s2 or 0.0)
    n = _run_steps(NEAR_STICK * v_ref, dt, gap0, outcome)
    if n * REPLICA_ROUNDS > REPLICA_STEP_BUDGET:
        raise SearchTooCostly(f"LIGGGHTS' sticking speed at the deck's dt not searched: {REPLICA_ROUNDS} rounds of "
                              f"{n} steps near the sticking speed (> {REPLICA_STEP_BUDGET} steps; the reference's "
                              "is given)")

    def first_leaving(trial):
        rows = _rows(rep, keys, trial, dt, n, gap0)
        if run_rows is not None and not run_state:
            rows = pd.concat([rows, run_rows], ignore_index=True)
        if rep.kind == WALL:  # the first contact ended, as the reference's exit: a hop that lands again still left
            out = wall_replica(rows, track_separation=True)
            left, state = out["left_wall"].to_numpy(dtype=bool)[:trial.size], out[["z", "vz"]].to_numpy()
        else:
            state = _replica_state(rows, rep.kind)
            left = np.array([rebound(rep.kind, s, v, r_i, r_j, g, rupture)[0] > 0.0 for s, v in zip(state, trial)])
        if len(rows) > trial.size:
            run_state.append(state[trial.size])
        return None if left.all() or not left.any() else int(np.argmax(left))

    for low, high in REPLICA_BRACKETS:
        trial = np.geomspace(low * v_ref, high * v_ref, REPLICA_TRIALS + 2)
        k = first_leaving(trial)
        if k is not None and k > 0:
            break
    else:
        return result(math.nan)  # no bracket holds the replica's threshold
    lo, hi = trial[k - 1], trial[k]
    while math.log(hi / lo) > REPLICA_SPEED_RTOL:
        trial = np.geomspace(lo, hi, REPLICA_TRIALS + 2)
        k = first_leaving(trial)
        if k is None or k == 0:
            return result(math.nan)
        lo, hi = trial[k - 1], trial[k]
    return result(float(math.sqrt(lo * hi)))


def _warnings(table, rep, rows, deck, imp, rupture_rule, v_stick_ref):
    """The table's warnings (docs/cohesion.md for each)."""
    out = []
    v0, name, law = table.impact_speed_m_per_s, table.cohesion, LAWS[table.model]
    if table.trapped_reference:
        out.append(f"particles stick at this impact speed: {v0:g} m/s is below the sticking speed "
                   f"{v_stick_ref:.4g} m/s (reference)")
    elif 0.0 < v_stick_ref < math.inf and v0 < 2.0 * v_stick_ref:
        out.append(f"the impact speed {v0:g} m/s is within a factor 2 of the sticking speed {v_stick_ref:.4g} m/s: "
                   "slower particles stick")
    wall = rep.kind == WALL
    if wall and name in CAPILLARY:
        if name.startswith("easo"):
            out.append("easo/capillary/viscous on a wall: documented as pair only (doc/gran_cohesion_easo_capillary_"
                       "viscous.txt:142); LIGGGHTS runs it ('only supports dry walls', :107-108), half the sphere's "
                       "liquid in the bridge (:202-204), and on a primitive wall the bridge pulls only while "
                       "touching: no force across the gap (measured on Debian's binary)")
        else:
            out.append("washino/capillary/viscous on a wall: a touching wall contact gets no force (sidata.radj = 0, "
                       "contact_interface.h:105) and a primitive wall none across the gap: cohesion has no effect "
                       "here")
    if wall and any(w.get("style") == "mesh" for w in rep.walls):
        out.append("mesh wall: measured on a primitive plane of the same material (a mesh face's area_ratio and a "
                   "bridge across the gap on a mesh are not covered)")
    if name in CAPILLARY:
        p = COHESION_MODELS[name].params(rows.iloc[[0]])
        cdf = effective_contact_distance_factor(deck.contact_distance_factor,
                                                float(C.capillary_contact_distance_factor(p.max_separation_ratio)[0]))
        r_i = rep.radius_m[0]
        window = float(C.close_window_gap_m(cdf, r_i, None if wall else rep.radius_m[1]))
        if np.isfinite(rupture_rule) and window < rupture_rule:
            out.append(f"the close window (contact distance factor {cdf:.4g}: gap < {window:.3g} m) is shorter than "
                       f"the bridge's rupture distance {rupture_rule:.3g} m: LIGGGHTS cuts the bridge at the window "
                       "(fix_wall_gran.cpp:1031, pair_gran_base.h:224)")
        skin = deck.neighbor_skin_m
        if wall and skin is not None and skin < rupture_rule:
            out.append(f"neighbor skin {skin:g} m < the bridge's rupture distance {rupture_rule:.3g} m: a wall's "
                       "neighbour list holds the spheres within the skin (fix_wall_gran.cpp:726), a bridge reaching "
                       "farther is lost at the next rebuild without a break event")
        vb = _bond_volume_1000(name, p, rep)
        if vb < 1e-14:
            out.append(f"the bridge volume {vb / 1000:.3g} m^3 is below 1e-17 m^3: LIGGGHTS silently skips the "
                       "bridge force (easo :207, washino :269)")
        if float(rows["liquid_content"].iat[0]) > 0.5:
            out.append(f"surfaceLiquidContentInitial = {float(rows['liquid_content'].iat[0]):g}: LIGGGHTS reads it "
                       "as a fraction of the solid volume, not in % as documented (easo :200, :218)")
        out.append("contact angle: Debian's binary averages it as 0.5 theta_i theta_j (radians), not the source's "
                   "0.5 (theta_i + theta_j) (docs/cohesion.md); the replica and the reference follow the binary")
    if name in ("sjkr", "sjkr2") and law.name in LINEAR_SPRINGS:
        kn = float(rows[law.force_columns[0]].iat[0])
        ratio = softening_ratio(name, rep.kind, kn, float(rows["cohesion_energy_density"].iat[0]), rep.radius_m[0],
                                None if wall else rep.radius_m[1])
        if ratio >= 1.0:
            out.append(f"model {law.name} softened past zero stiffness by {name}: kc = {ratio:.3g} kn, the net spring "
                       "is attractive and the sphere sinks without bound (cohesion_model_sjkr2.h:98-100)")
        else:
            out.append(f"model {law.name} with {name} (documented for hertz): cohesion only lowers the spring to "
                       f"{1.0 - ratio:.4g} kn{' (to first order in delta/R)' if name == 'sjkr' else ''}; "
                       "particles never stick")
    if table.properties.get("tangential_reduce"):
        out.append("tangential_reduce on: the Coulomb cap sees the cohesive force (the documentation says the "
                   "opposite; cohesion_model_sjkr.h:100, tangential_model_history.h:175)")
    return out


def _bond_volume_1000(name, p, rep):
    r_i = np.array([rep.radius_m[0]])
    r_j = r_i if rep.kind == WALL else np.array([rep.radius_m[1]])
    v_i = C.liquid_volume_1000(r_i, p.liquid_i)
    v_j = np.zeros(1) if rep.kind == WALL else C.liquid_volume_1000(r_j, p.liquid_j)
    if name.startswith("easo"):
        radsum = r_i if rep.kind == WALL else r_i + r_j
        return float(C.easo_bond_volumes_1000(r_i, r_j, radsum, v_i, v_j)[2][0])
    return float(C.washino_bond_volume_1000(v_i, v_j, p.bond_fraction)[0])


def _closed_form_rest(rows, rep, name, law_name):
    if law_name != "hertz" or name != "sjkr2" or (rep.kind == WALL and rep.gravity_normal_m_per_s2):
        return math.nan
    k = float(rows["cohesion_energy_density"].iat[0])
    kc = (C.sjkr2_wall_stiffness_N_per_m(k, rep.radius_m[0]) if rep.kind == WALL
          else C.sjkr2_pair_stiffness_N_per_m(k, rep.radius_m[0], rep.radius_m[1]))
    return float(C.hertz_sjkr2_resting_overlap_m(float(rows["youngs_effective"].iat[0]),
                                                 float(rows["radius"].iat[0]), kc))


class _Reference(NamedTuple):
    """What the reference gives one contact (:func:`_references`)."""

    imp: CohesiveImpact
    rupture: float | None  # None: no force across a gap (sjkr, sjkr2, primitive walls)
    rupture_rule: float | None  # a wall's by the code's rule as if its close path acted
    gap0: float
    outcome: object  # the impact at the deck's speed (REFERENCE_RTOL)
    sticking_speed: float
    resting_overlap: float
    outcome_near_stick: object  # the impact just above the sticking speed that sizes the replica's search
    # (_sticking_references: NEAR_STICK times the bracket's upper end; None where the sticking speed is 0 or inf)


def _references(items, deck):
    """The reference of every measurable contact ``items[k] = (table, (report, keys))``, all contacts' impacts
    integrated together in a few rounds (:func:`~mastercurve.physics.cohesion_reference.impacts`): the impact at
    the deck's speed, the sticking-speed search (:func:`_sticking_references`) and the impact near the sticking
    speed that sizes the replica's search; the resting overlaps together
    (:func:`~mastercurve.physics.cohesion_reference.resting_overlaps_m`), the rupture distance contact by contact."""
    problems = []
    for table, (rep, keys) in items:
        imp = reference_problem(_rows(rep, keys, table.impact_speed_m_per_s, deck.timestep_s), rep.kind)
        rupture = rupture_gap_m(imp)
        rupture_rule = rupture_gap_m(imp._replace(close_on_wall=True)) if rep.kind == WALL else rupture
        # the bodies start touching (gap 0), as the reference does; a washino pair before its bridge forms
        gap0 = WASHINO_START_GAP * rupture if rep.kind != WALL and keys["cohesion"].startswith("washino") else 0.0
        problems.append((imp, rupture, rupture_rule, gap0))
    at_v0, v_sticks, near = _sticking_references([p[0] for p in problems],
                                                 [table.impact_speed_m_per_s for table, _ in items])
    rests = resting_overlaps_m([p[0] for p in problems])
    return [_Reference(*p, at_v0[k], v_sticks[k], rests[k], near[k]) for k, p in enumerate(problems)]


def _prepare(table, item, deck, ref):
    """Everything but LIGGGHTS, the reference (``ref``, :func:`_references`) and the replica: the run's rows,
    the table with the reference's figures, the warnings."""
    rep, keys = item
    dt, v0 = deck.timestep_s, table.impact_speed_m_per_s
    n_steps = _run_steps(v0, dt, ref.gap0, ref.outcome)
    rows = _rows(rep, keys, v0, dt, n_steps, ref.gap0)
    table = replace(table, e_reference=float(ref.outcome.e), trapped_reference=bool(ref.outcome.trapped),
                    sticking_speed_reference_m_per_s=float(ref.sticking_speed),
                    resting_overlap_m=float(ref.resting_overlap),
                    resting_overlap_closed_form_m=_closed_form_rest(rows, rep, keys["cohesion"], table.model),
                    rupture_distance_m=float(ref.rupture) if ref.rupture is not None else math.nan, n_steps=n_steps)
    warnings = _warnings(table, rep, rows, deck, ref.imp,
                         ref.rupture_rule if ref.rupture_rule is not None else math.nan, ref.sticking_speed)
    return replace(table, warnings=tuple(warnings)), rows


def _replica_search(table, item, deck, ref, rows):
    """The replica's sticking speed at the deck's dt (:func:`sticking_speed_at_dt`) and its run at the deck's
    speed if the search ran it (else None): ``(table, state)``."""
    rep, keys = item
    warnings = list(table.warnings)
    state = None
    try:
        v_dt, state = sticking_speed_at_dt(rep, keys, deck.timestep_s, ref.sticking_speed, ref.outcome_near_stick,
                                           ref.gap0, ref.rupture or 0.0, run_rows=rows)
    except LawInputError as err:  # no replica for this normal law on this contact
        v_dt = math.nan
        warnings.append(f"no replica: {err}")
    except SearchTooCostly as err:
        v_dt = math.nan
        warnings.append(str(err))
    return replace(table, sticking_speed_dt_m_per_s=float(v_dt), warnings=tuple(warnings)), state


def cohesion_references(tables, inputs, deck, clock=None):
    """The reference of every measurable contact of ``cohesion_tables``' ``(tables, inputs)`` (:func:`_references`),
    counted as ``references_s``; ``check`` computes them while LIGGGHTS runs the deck's other contacts."""
    measurable = [k for k, item in enumerate(inputs) if item is not None]
    with timed(clock, "references_s"):
        return _references([(tables[k], inputs[k]) for k in measurable], deck) if measurable else []


def measure_cohesion(tables, inputs, deck, binary=None, workdir=None, clock=None, run_liggghts=True, refs=None):
    """``tables`` measured: each contact's reference and replica figures, and LIGGGHTS' run of its cohesion deck,
    all contacts in one LIGGGHTS process (:func:`mastercurve.io.cohesion_run.run_batched`, in
    ``workdir/cohesion``; if that process fails, each contact runs alone and a crash stays in its row).
    ``refs``: :func:`cohesion_references` of the same tables if already computed.  The replicas need no
    LIGGGHTS result: they run while LIGGGHTS runs, on another core (``Stopwatch.add_concurrent``)."""
    out = list(tables)
    measurable = [k for k, item in enumerate(inputs) if item is not None]
    if refs is None:
        refs = cohesion_references(tables, inputs, deck, clock)
    parts, done, kept = [], [], []
    for k, ref in zip(measurable, refs):
        rep = inputs[k][0]
        out[k], rows = _prepare(tables[k], inputs[k], deck, ref)
        parts.append(("wall" if rep.kind == WALL else "pair", rows))
        done.append((k, rep, None, ref.rupture or 0.0, float(rows["gravity"].iat[0])))
        kept.append(ref)
    replicated = {}

    def replicas():  # the replica's sticking speed and its run at the deck's speed, of every contact
        states = []
        with timed(clock, "replicas_s"):
            for i, ((k, rep, _, _, _), ref) in enumerate(zip(done, kept)):
                out[k], state = _replica_search(out[k], inputs[k], deck, ref, parts[i][1])
                states.append(state)
            rest = [i for i, state in enumerate(states) if state is None]  # the runs that no search ran, grouped
            for i, state in zip(rest, _replica_states([done[i][1].kind for i in rest], [parts[i][1] for i in rest])):
                states[i] = state
        for i, ((k, rep, _, rupture, g), replica) in enumerate(zip(done, states)):
            r_j = rep.radius_m[1] if rep.kind != WALL else 0.0
            e_rep = (math.nan if replica is None else
                     rebound(rep.kind, replica, out[k].impact_speed_m_per_s, rep.radius_m[0], r_j, g, rupture)[0])
            out[k] = replace(out[k], e_replica=float(e_rep), status="ok")
            done[i] = (k, rep, replica, rupture, g)
        replicated["done"] = True

    if not run_liggghts or not parts:
        replicas()
        return out
    timings = {}
    with tempfile.TemporaryDirectory(prefix="mastercurve-cohesion-") as tmp:
        results = run_batched(parts, Path(workdir or tmp) / "cohesion", binary=binary, while_running=replicas,
                              timings=timings)
    if clock is not None:
        clock.add("liggghts_s", timings["process"])
        clock.add_concurrent(timings["overlap"])
    if not replicated:  # LIGGGHTS' batch did not start (its parts ran alone)
        replicas()
    for (k, rep, replica, rupture, g), lig in zip(done, results):
        out[k] = _with_liggghts(out[k], rep, replica, rupture, g, lig)
    return out


def _with_liggghts(table, rep, replica, rupture, g, lig):
    """``table`` with LIGGGHTS' final state ``lig`` (one row of run_wall_rows / run_pair_rows), compared with the
    replica's ``replica``."""
    error = str(lig["error"].iat[0])
    if error:
        return replace(table, liggghts_status="crashed", liggghts_reason=error.strip().splitlines()[-1][:300])
    cols = ["z", "vz"] if rep.kind == WALL else ["x_i", "vx_i", "x_j", "vx_j"]
    state = lig[cols].to_numpy()[0]
    r_j = rep.radius_m[1] if rep.kind != WALL else 0.0
    e_lig, status = rebound(rep.kind, state, table.impact_speed_m_per_s, rep.radius_m[0], r_j, g, rupture)
    same = None if replica is None else bool(np.array_equal(state, replica))
    reason = {"not ended": "the bodies are apart but within the bridge's reach at the end of the run",
              "stuck": "still in contact at the end of the run",
              "not finite": "LIGGGHTS' final state is not finite"}.get(status, "")
    warnings = list(table.warnings)
    if same is False:
        warnings.append("the replica differs from LIGGGHTS (report this deck)")
    return replace(table, e_liggghts=float(e_lig), liggghts_status=status, liggghts_reason=reason,
                   replica_identical=same, warnings=tuple(warnings))
