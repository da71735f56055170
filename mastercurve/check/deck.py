"""``mastercurve check``: what e a user's LIGGGHTS deck will really give, per contact.

The deck is read by :func:`mastercurve.io.deckread.read_deck` (never run).
Its distinct contacts (:mod:`mastercurve.check.contacts`) are evaluated by
their laws (:mod:`mastercurve.check.evaluate`), then measured by LIGGGHTS at
the deck's dt and impact speed, all contacts in one LIGGGHTS process: each on
the registry's scene that serves its kind of contact
(:func:`mastercurve.models.scene_serving`: a sphere on a primitive plane, on
the face of an STL mesh, or two spheres meeting head-on without gravity), and
the particle-wall contacts with friction over incidence angles
(:mod:`mastercurve.check.tangential`).  The result is a
:class:`~mastercurve.check.report.CheckReport`.
"""

from __future__ import annotations

import functools
import math
import tempfile
from dataclasses import replace

from ..io.batch import simulate_plans
from ..io.deckread import read_deck
from ..io.restart import read_restart_particles
from ..physics.accurate import rebound_cache
from ..pipeline.plan import MIN_STEPS_PER_CONTACT
from .cohesion import cohesion_references, cohesion_tables, measure_cohesion
from .contacts import WALL, contacts_of
from .evaluate import DEFAULT_ERROR_TARGET, evaluate_contacts
from .impact import deck_impact_speed
from .measure import SceneCase, plan_restitution, restitution_results
from .report import (MEASURED, CheckReport, Stopwatch, contact_report, not_measured, outcome_of, timed,
                     with_outcome)
from .rolling import fill_rolling, rolling_plan, rolling_replicas, rolling_tables
from .tangential import fill_tangential, tangential_plan, tangential_replicas, tangential_tables

# LIGGGHTS' time step where a deck gives none: Update::set_units (src/update.cpp:241, units si: dt = 1.0e-8 s)
LIGGGHTS_DEFAULT_TIMESTEP_S = {"si": 1.0e-8}
DEFAULT_IMPACT_SPEED_M_PER_S = 1.0  # when the deck states no characteristicVelocity and none is given
MAX_IMPACT_SPEED_M_PER_S = 1e4  # faster is not a granular impact (and an RK4 reference would not end)


class CheckInputError(ValueError):
    """An option of ``check`` that cannot be used (e.g. the impact speed); the message names it."""


def analyse_contacts(deck, impact_speed_m_per_s, error_target=DEFAULT_ERROR_TARGET, clock=None):
    """All :class:`~mastercurve.check.report.ContactReport` of a :class:`~mastercurve.io.deckread.DeckModel`
    (no LIGGGHTS: their outcome is "not run")."""
    contacts = contacts_of(deck, impact_speed_m_per_s)
    return [contact_report(c, ev) for c, ev in zip(contacts, evaluate_contacts(deck, contacts, error_target, clock))]


def why_not_measured(report, timestep_s):
    """Why LIGGGHTS cannot measure the contact of ``report`` (``""``: it can)."""
    if not report.keys:
        return "the contact was not evaluated (see its warning)"
    if timestep_s is None:
        return "the deck's time step is not known"
    if report.overlap_max_over_radius > 1.0:
        return ("peak overlap > radius: LIGGGHTS' plane wall pushes the sphere through" if report.kind == WALL
                else "peak overlap > the smaller radius")
    return ""


def scene_case(report, timestep_s):
    """The :class:`~mastercurve.check.measure.SceneCase` that measures the contact of ``report``.

    Particle-wall contacts run at the deck's dt and impact speed with the
    gravity they feel into their wall (none: started at the impact speed,
    e = vz / v0): a contact that stands for a mesh wall on the scene serving
    mesh walls (a sphere on the face of an STL mesh the project writes, of the
    wall's material type), any other on the one serving primitive walls (a
    sphere on a primitive plane).  A cylinder uses the particle's radius and no
    wall curvature in LIGGGHTS (``fix_wall_gran_base.h``), so the plane scene
    is the same contact; edge and corner contacts of a mesh are not covered.
    Particle-particle contacts run on the scene serving pairs
    (:mod:`mastercurve.models.pair`): the two spheres, their sizes, densities
    and material types, meeting head-on at the impact speed without gravity.
    """
    partner = None if report.kind == WALL else (report.density_kg_per_m3[1], 2.0 * report.radius_m[1])
    return SceneCase(model=report.model, keys=report.keys, rho_kg_per_m3=report.density_kg_per_m3[0],
                     diameter_m=2.0 * report.radius_m[0], impact_speed_m_per_s=report.impact_speed_m_per_s,
                     gravity_m_per_s2=report.gravity_normal_m_per_s2, dt_s=timestep_s,
                     limit_force=report.limit_force, partner=partner, kind=report.contact_kind)


def measure_deck(deck, reports, tangential, binary=None, workdir=None, error_target=DEFAULT_ERROR_TARGET,
                 clock=None, rolling=((), ()), while_running=None):
    """``(reports, tables, rolling tables)`` with every LIGGGHTS measurement of the deck, in one LIGGGHTS process.

    The normal contacts (:func:`scene_case` of each measurable report) and the
    tangential tables (``tangential``: the ``(tables, plans)`` of
    :func:`mastercurve.check.tangential.tangential_tables`) and the rolling tables (``rolling``: the
    ``(tables, plans)`` of :func:`mastercurve.check.rolling.rolling_tables`) are planned apart
    and run together (:func:`mastercurve.io.batch.simulate_plans`), so a deck
    with 30 distinct contacts costs one LIGGGHTS start-up, not 30.  Every
    contact runs at the deck's dt, also where it is coarse or past the
    stability limit (``any_timestep``): what LIGGGHTS gives there is what the
    deck gives, and the row says so (:func:`timestep_warning`).  ``clock`` (a
    :class:`~mastercurve.check.report.Stopwatch`) counts planning, LIGGGHTS'
    process and the replicas.  The replicas of the tables, which need no
    LIGGGHTS result, and ``while_running`` (the caller's work of that kind)
    run while LIGGGHTS runs, on another core (``Stopwatch.add_concurrent``).
    """
    reasons = [why_not_measured(rep, deck.timestep_s) for rep in reports]
    items = [(k, scene_case(rep, deck.timestep_s)) for k, (rep, why) in enumerate(zip(reports, reasons)) if not why]
    with timed(clock, "planning_s"):
        plan, results, index_of_group = plan_restitution([c for _, c in items], any_timestep=True)
    tables, tangential_plans = tangential
    rolling_tabs, rolling_plans = rolling
    rows = tangential_plan(tangential_plans)
    roll_rows = rolling_plan(rolling_plans)
    plans = [p for p in (plan, rows, roll_rows) if p is not None]
    done = {}

    def alongside():  # what needs no LIGGGHTS result: while LIGGGHTS runs (on another core)
        if rows is not None:
            with timed(clock, "replicas_s"):
                done["tangential"] = tangential_replicas(tangential_plans)
        if roll_rows is not None:
            with timed(clock, "replicas_s"):
                done["rolling"] = rolling_replicas(rolling_plans)
        if while_running is not None:
            while_running()

    if plans:
        timings = {}
        with tempfile.TemporaryDirectory(prefix="mastercurve-check-") as tmp:
            states = simulate_plans(plans, workdir or tmp, binary=binary, label="mastercurve check", timings=timings,
                                    while_running=alongside)
        if clock is not None:
            clock.add("liggghts_s", timings["liggghts"])
            clock.add_concurrent(timings["overlap"])
        if plan is not None:
            results = restitution_results(plan, states.pop(0), results, index_of_group)
        if rows is not None:
            tables = fill_tangential(tables, tangential_plans, states.pop(0), error_target, done["tangential"])
        if roll_rows is not None:
            rolling_tabs = fill_rolling(rolling_tabs, rolling_plans, states.pop(0), replicas=done["rolling"])
    else:
        alongside()
    outcomes = [not_measured(why) if why else None for why in reasons]
    for (k, case), meas in zip(items, results):
        outcomes[k] = outcome_of(meas, case.scene)
    out = [with_outcome(rep, outcome) for rep, outcome in zip(reports, outcomes)]
    return ([replace(rep, warnings=rep.warnings + timestep_warning(rep, deck.timestep_s)) for rep in out], tables,
            rolling_tabs)


def timestep_warning(report, timestep_s):
    """The row's warning when LIGGGHTS measured it at a dt the planner would refuse (coarse or unstable)."""
    if report.liggghts_status not in (*MEASURED, "not measured") or timestep_s is None:
        return ()
    steps, limit = report.steps_per_contact, report.dt_stability_limit_s
    coarse, unstable = steps < MIN_STEPS_PER_CONTACT, timestep_s >= limit
    if not (coarse or unstable):
        return ()
    why = [f"{steps:.3g} steps per contact (< {MIN_STEPS_PER_CONTACT})"] if coarse else []
    why += [f"past the stability limit {limit:.3g} s"] if unstable else []
    gives = (f"e = {report.e_liggghts:.6g} is what the deck gives, not the contact's e"
             if report.liggghts_status in MEASURED else f"LIGGGHTS gives no e ({report.liggghts_reason})")
    return (f"measured at the deck's dt = {timestep_s:.3g} s anyway ({' and '.join(why)}): {gives}",)


def impact_speed(deck, given_m_per_s=None):
    """``(speed, source, notes)``: ``given_m_per_s`` if given, else the speed the deck's particle velocities give
    (:func:`mastercurve.check.impact.deck_impact_speed`), else the deck's ``characteristicVelocity``, else
    ``DEFAULT_IMPACT_SPEED_M_PER_S`` (said so in ``notes``).

    The deck's velocities come before ``characteristicVelocity``: they are how
    fast its particles move, where ``characteristicVelocity`` is a parameter of
    the hooke law's stiffness (``normal_model_hooke.h`` line 269) that decks
    without hooke often leave at 1.
    """
    cv = deck.properties.get("characteristicVelocity")
    cv_value = cv.values[0] if cv is not None and cv.style == "scalar" and cv.values else None
    if given_m_per_s is not None:
        return float(given_m_per_s), "given (--impact-velocity)", []
    from_deck, source, notes = deck_impact_speed(deck)
    if from_deck is not None and not from_deck <= MAX_IMPACT_SPEED_M_PER_S:
        notes = [f"the deck's particle velocities give {from_deck:.6g} m/s ({source}), faster than "
                 f"{MAX_IMPACT_SPEED_M_PER_S:g} m/s: not used"]
    elif from_deck is not None:
        return from_deck, source, notes
    if cv_value is not None and math.isfinite(cv_value) and cv_value > 0:
        return float(cv_value), f"characteristicVelocity (line {cv.line})", notes
    v = DEFAULT_IMPACT_SPEED_M_PER_S
    return v, "default (the deck states no characteristicVelocity)", notes + [
        f"impact speed {v:g} m/s assumed: the deck states no characteristicVelocity (give --impact-velocity)"]


@rebound_cache()  # a contact's reference rows, asked for again by its plan, are computed once
def check_deck(path, impact_speed_m_per_s=None, error_target=DEFAULT_ERROR_TARGET, run_liggghts=True, binary=None,
               workdir=None):
    """Read the deck at ``path`` and report every contact; see :class:`~mastercurve.check.report.CheckReport`.

    The impact speed is ``impact_speed_m_per_s`` if given, else what the deck's
    particle velocities give, else its ``characteristicVelocity``, else
    ``DEFAULT_IMPACT_SPEED_M_PER_S`` (:func:`impact_speed`).
    """
    if impact_speed_m_per_s is not None and not (
            math.isfinite(impact_speed_m_per_s) and 0 < impact_speed_m_per_s <= MAX_IMPACT_SPEED_M_PER_S):
        raise CheckInputError(f"--impact-velocity = {impact_speed_m_per_s!r}: must be a speed in (0, "
                              f"{MAX_IMPACT_SPEED_M_PER_S:g}] m/s")
    if not (math.isfinite(error_target) and error_target > 0):
        raise CheckInputError(f"--error-target = {error_target!r}: must be a finite number > 0")
    clock = Stopwatch()
    # a read_restart is read by LIGGGHTS itself (its particles only), unless LIGGGHTS is not to be run
    restart_reader = functools.partial(read_restart_particles, binary=binary) if run_liggghts else None
    deck = read_deck(path, restart_reader=restart_reader)
    v, source, notes = impact_speed(deck, impact_speed_m_per_s)
    if deck.timestep_s is None and deck.units in LIGGGHTS_DEFAULT_TIMESTEP_S:
        # LIGGGHTS runs such a deck at its default time step: that is the deck's dt
        deck = replace(deck, timestep_s=LIGGGHTS_DEFAULT_TIMESTEP_S[deck.units])
        notes.append(f"the deck has no 'timestep' command: LIGGGHTS runs it at its default for units {deck.units}, "
                     f"dt = {deck.timestep_s:g} s (src/update.cpp:241), and so does this check")
    if not deck.gravity_m_per_s2:
        notes.append("the deck has no 'fix gravity ... vector': particle-wall e is computed without gravity")
    if deck.pair is not None:
        notes.append("particle-particle contacts: reference e without gravity with m* = m_i m_j / (m_i + m_j) and "
                     "R* = R_i R_j / (R_i + R_j); overlap over the smaller radius; measured by LIGGGHTS on the two "
                     "spheres meeting head-on")
    reports = analyse_contacts(deck, v, error_target, clock)
    with timed(clock, "planning_s"):
        tables, tangential_plans = tangential_tables(deck, reports)
        rolling = rolling_tables(deck, reports)
    roll_tables = rolling[0]
    with timed(clock, "planning_s"):
        coh_tables, coh_inputs = cohesion_tables(deck, reports)
    if coh_tables:
        notes.append("cohesion: the contact table's e ref and e LIGGGHTS are without cohesion; each 'cohesion:' "
                     "table gives e with it (LIGGGHTS on a cohesion deck of the contact, its replica, the DP5 "
                     "reference), the sticking speed and the resting overlap")
    coh_refs = {}  # the cohesion references need no LIGGGHTS result: computed while it runs the other contacts

    def references():
        if coh_tables:
            coh_refs["refs"] = cohesion_references(coh_tables, coh_inputs, deck, clock)

    if run_liggghts:
        reports, tables, roll_tables = measure_deck(deck, reports, (tables, tangential_plans), binary=binary,
                                                    workdir=workdir, error_target=error_target, clock=clock,
                                                    rolling=rolling, while_running=references)
    else:
        reports = [with_outcome(rep, not_measured("--no-liggghts", status="not run")) for rep in reports]
    if coh_tables:
        measured = measure_cohesion(coh_tables, coh_inputs, deck, binary=binary, workdir=workdir, clock=clock,
                                    run_liggghts=run_liggghts, refs=coh_refs.get("refs"))
        by_contact = {(t.kind, t.contact): t for t in measured}
        reports = [replace(rep, cohesion=by_contact.get((rep.kind, rep.contact))) for rep in reports]
    return CheckReport(deck=str(path), units=deck.units, timestep_s=deck.timestep_s,
                       gravity_m_per_s2=deck.gravity_m_per_s2, impact_speed_m_per_s=v, impact_speed_source=source,
                       error_target=error_target, contacts=tuple(reports), issues=tuple(deck.issues),
                       notes=tuple(notes), tangential=tuple(tables), rolling=tuple(roll_tables),
                       timing=clock.timing())
