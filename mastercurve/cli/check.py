"""``mastercurve check``: what e a user's LIGGGHTS deck will really give, per contact.

The deck is read by :func:`mastercurve.io.deckread.read_deck` (never run).
For every particle species against every wall and every pair of species, the
contact's law is looked up in :data:`mastercurve.models.LAWS` by the deck's
model name, and the law turns the deck's tables into its parameters exactly as
LIGGGHTS does (``law.from_deck``).  Then, the same way for every law:

* the reference e (``law.reference``: closed form or accurate RK4) with
  gravity during contact at the impact speed for particle-wall contacts, and
  without gravity for particle-particle contacts, reduced to one sphere with
  ``m* = m_i m_j / (m_i + m_j)`` and ``R* = R_i R_j / (R_i + R_j)`` (a pair in
  free flight feels no net gravity in its relative motion);
* LIGGGHTS' own e at the deck's dt and impact speed, all contacts in one
  LIGGGHTS process: a particle-wall contact on the registry's scene
  ``contact`` (one sphere on a plane) or, for a mesh wall, ``mesh_contact``
  (on an STL mesh face), a particle-particle contact on ``head_on`` (the two
  spheres meeting head-on, no gravity);
* steps per contact, the expected error ``C / N`` of the law, its stability
  limit, peak overlap over radius, and warnings.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import asdict, dataclass, field

import numpy as np
import pandas as pd

from ..io.batch import simulate_plans
from ..io.deckmodel import IssueKind
from ..io.deckread import read_deck
from ..models import LAWS, LawInputError
from ..models.base import ERROR_TARGET, DeckLookup
from ..physics.effective import effective_mass_kg, effective_radius_m, effective_youngs_modulus_Pa
from ..physics.linear import sphere_mass_kg
from ..physics.timestep_criteria import hertz_time_s, rayleigh_time_s, relative_speed_max_m_per_s
from .measure import SceneCase, plan_restitution, restitution_results

DEFAULT_ERROR_TARGET = ERROR_TARGET  # |e - e_ref| a deck's dt should reach
OVERLAP_WARNING = 0.1  # peak overlap / radius beyond which the contact is suspect
DEFAULT_IMPACT_SPEED_M_PER_S = 1.0  # when the deck states no characteristicVelocity and none is given
EQ11_PI_RANGE = (0.0, 1.0)  # eq 11 was fitted on 0 <= Pi <= 1 (collapsed Pi for other laws)
MAX_IMPACT_SPEED_M_PER_S = 1e4  # faster is not a granular impact (and an RK4 reference would not end)


class CheckInputError(ValueError):
    """An option of ``check`` that cannot be used (e.g. the impact speed); the message names it."""


@dataclass
class Particle:
    """One particle size of a species (a range gives two: its smallest and largest radius)."""

    label: str
    atom_type: int
    radius_m: float
    density_kg_per_m3: float
    line: int

    @property
    def mass_kg(self):
        return float(sphere_mass_kg(self.density_kg_per_m3, 2.0 * self.radius_m))


@dataclass
class ContactReport:
    """One contact of the deck (SI units); NaN where not computable (``warnings`` say why).

    ``keys`` are the law's parameters as read from the deck (its config keys);
    ``stiffness``, ``damping`` and ``pi`` are the law's own stiffness, dashpot
    and Pi group (units in ``stiffness_label``, ``damping_label``).
    """

    kind: str  # "wall" or "pair"
    contact: str
    types: tuple
    source: str  # the deck lines it stands for: "pair_style gran", or the wall fixes' ids ("zwalls1, zwalls2")
    source_line: int
    model: str
    settings: dict
    limit_force: bool
    radius_m: tuple
    density_kg_per_m3: tuple
    keys: dict = field(default_factory=dict)
    mass_eff_kg: float = math.nan
    radius_eff_m: float = math.nan
    stiffness: float = math.nan
    damping: float = math.nan
    stiffness_label: str = ""
    damping_label: str = ""
    pi: float = math.nan
    impact_speed_m_per_s: float = math.nan
    gravity_normal_m_per_s2: float = 0.0
    e_requested: float = math.nan
    e_exact: float = math.nan
    e_exact_no_gravity: float = math.nan
    e_liggghts: float = math.nan
    liggghts_status: str = "not run"
    liggghts_reason: str = ""
    liggghts_scene: str = ""  # the registry's scene LIGGGHTS measured it on (contact, mesh_contact, head_on)
    contact_time_s: float = math.nan
    steps_per_contact: float = math.nan
    expected_error: float = math.nan
    dt_stability_limit_s: float = math.nan
    dt_fraction_rayleigh: float = math.nan  # dt / t_R, as fix check/timestep/gran computes it (needs youngsModulus)
    dt_fraction_hertz: float = math.nan  # dt / t_H at a relative speed of twice the impact speed, as that fix
    overlap_max_over_radius: float = math.nan
    walls: list = field(default_factory=list)  # wall contacts: the wall/gran fixes (and meshes) of this row
    warnings: list = field(default_factory=list)


@dataclass
class CheckReport:
    """The whole report of one deck."""

    deck: str
    units: str | None
    timestep_s: float | None
    gravity_m_per_s2: float | None
    impact_speed_m_per_s: float
    impact_speed_source: str
    error_target: float
    contacts: list
    issues: list
    notes: list
    tangential: list = field(default_factory=list)  # a table over incidence angles per contact with friction

    def n_warnings(self):
        """Warnings and uninterpretable items (what ``--strict`` fails on)."""
        return (sum(len(c.warnings) for c in self.contacts) + sum(len(t.warnings) for t in self.tangential)
                + sum(1 for i in self.issues if i.kind in (IssueKind.WARNING, IssueKind.UNSUPPORTED)))

    def as_dict(self):
        return asdict(self)


def particles_of(deck):
    """The particle sizes to analyse: every species, at both ends of a radius range."""
    out = []
    for s in deck.species:
        if s.radius_min_m == s.radius_max_m:
            out.append(Particle(s.label, s.atom_type, s.radius_min_m, s.density_kg_per_m3, s.line))
        else:
            out.append(Particle(f"{s.label} r_min", s.atom_type, s.radius_min_m, s.density_kg_per_m3, s.line))
            out.append(Particle(f"{s.label} r_max", s.atom_type, s.radius_max_m, s.density_kg_per_m3, s.line))
    return out


def deck_lookup(deck, model, i_type, j_type):
    """A :class:`~mastercurve.models.base.DeckLookup` of the deck's tables for atom types ``(i, j)``."""
    what = f"model {model.model} ({model.source}, line {model.line})"

    def prop(name, style):
        p = deck.properties.get(name)
        if p is None:
            raise LawInputError(f"{what} needs 'fix property/global {name}', which the deck does not define "
                                "(LIGGGHTS would stop)")
        if p.style != style:
            raise LawInputError(f"property/global {name} (line {p.line}) is {p.style}; {what} needs {style}")
        if style != "scalar" and max(i_type, j_type) > p.n:
            raise LawInputError(f"property/global {name} (line {p.line}) has {p.n} atom types; type "
                                f"{max(i_type, j_type)} is not in it")
        return p

    def finite(name, value):
        value = float(value)
        if not math.isfinite(value):
            raise LawInputError(f"property/global {name} = {value!r} for types ({i_type}, {j_type}) is not finite")
        return value

    return DeckLookup(
        pair=lambda name: finite(name, prop(name, "peratomtypepair").pair(i_type, j_type)),
        per_type=lambda name: tuple(finite(name, prop(name, "peratomtype").per_type(t)) for t in (i_type, j_type)),
        scalar=lambda name: finite(name, prop(name, "scalar").values[0]),
        has=lambda name: name in deck.properties,
        setting=lambda name: bool(model.settings.get(name, False)),
        what=what, units=deck.units, hard_particles=deck.hard_particles, soft_particles=deck.soft_particles)


def _gravity_normal(deck, wall):
    """Gravity into the wall: planes, cylinders (across the axis) and meshes (their face normal)."""
    return wall.gravity_normal_m_per_s2(deck.gravity_m_per_s2, deck.gravity_vector) or 0.0


def _wall_name(wall):
    name = wall.fix_id or wall.source
    return f"{name} (mesh {wall.mesh_id})" if wall.mesh_id else name


def distinct_walls(deck):
    """The deck's walls grouped into distinct contacts: same law, settings, wall material and gravity into it.

    Returns ``[(representative wall, [walls])]`` in deck order; six plane walls of
    one material under the same gravity are one contact, named by all six fixes.
    """
    groups = {}
    for wall in deck.walls:
        key = (wall.model, tuple(sorted(wall.settings.items())), wall.wall_type, _gravity_normal(deck, wall))
        groups.setdefault(key, []).append(wall)
    return [(walls[0], walls) for walls in groups.values()]


def _contacts(deck):
    """``(kind, contact model, walls, particle p, particle q or None)`` of every distinct contact of the deck.

    Particle-wall: every particle size (both ends of a radius range) against every
    distinct wall contact; particle-particle: every pair of particle sizes.
    """
    particles = particles_of(deck)
    for wall, walls in distinct_walls(deck):
        for p in particles:
            yield "wall", wall, walls, p, None
    if deck.pair is not None:
        for a in range(len(particles)):
            for b in range(a, len(particles)):
                yield "pair", deck.pair, [], particles[a], particles[b]


def _report(kind, model, walls, p, q, deck, v):
    if kind == "wall":
        names = ", ".join(_wall_name(w) for w in walls)
        label = f"{p.label} (type {p.atom_type}) / wall type {model.wall_type}: {names}"
        types, radii, dens = (p.atom_type, model.wall_type), (p.radius_m,), (p.density_kg_per_m3,)
        m_eff, r_eff, g = p.mass_kg, p.radius_m, _gravity_normal(deck, model)
    else:
        label = f"{p.label} (type {p.atom_type}) / {q.label} (type {q.atom_type})"
        types, radii = (p.atom_type, q.atom_type), (p.radius_m, q.radius_m)
        dens = (p.density_kg_per_m3, q.density_kg_per_m3)
        m_eff = float(effective_mass_kg(p.mass_kg, q.mass_kg))
        r_eff, g = float(effective_radius_m(p.radius_m, q.radius_m)), 0.0
    law = LAWS[model.model]
    settings = {k: bool(model.settings[k]) for k in law.settings_used if k in model.settings}
    source = ", ".join(_wall_name(w) for w in walls) if kind == "wall" else model.source
    return ContactReport(kind=kind, contact=label, types=types, source=source, source_line=model.line,
                         model=model.model, settings=settings, limit_force=model.limit_force, radius_m=radii,
                         density_kg_per_m3=dens, mass_eff_kg=m_eff, radius_eff_m=r_eff, impact_speed_m_per_s=v,
                         gravity_normal_m_per_s2=g, stiffness_label=law.stiffness_label,
                         damping_label=law.damping_label,
                         walls=[{"fix": w.fix_id, "mesh": w.mesh_id, "style": w.wall_style, "line": w.line}
                                for w in walls])


def _timestep_fractions(deck, rep, particles):
    """``dt / t_R`` and ``dt / t_H`` of the contact's particles as ``fix check/timestep/gran`` computes them.

    Needs the deck's ``youngsModulus`` and ``poissonsRatio`` tables (peratomtype);
    for a pair the smaller time of its two particles; ``t_H`` at the relative
    speed the fix would see with the impact speed as the largest particle speed.
    """
    y, nu = deck.properties.get("youngsModulus"), deck.properties.get("poissonsRatio")
    dt = deck.timestep_s
    if dt is None or y is None or nu is None or y.style != "peratomtype" or nu.style != "peratomtype":
        return
    try:
        t_r, t_h = [], []
        for p in particles:
            y_t, nu_t = float(y.per_type(p.atom_type)), float(nu.per_type(p.atom_type))
            t_r.append(float(rayleigh_time_s(p.radius_m, p.density_kg_per_m3, y_t, nu_t)))
            v_rel = relative_speed_max_m_per_s(rep.impact_speed_m_per_s)
            t_h.append(float(hertz_time_s(p.radius_m, p.density_kg_per_m3, effective_youngs_modulus_Pa(y_t, nu_t, y_t, nu_t),
                                          v_rel)))
    except (IndexError, ValueError, ZeroDivisionError):
        return
    rep.dt_fraction_rayleigh, rep.dt_fraction_hertz = dt / min(t_r), dt / min(t_h)


def analyse_contacts(deck, impact_speed_m_per_s, error_target=DEFAULT_ERROR_TARGET):
    """All :class:`ContactReport` of a :class:`~mastercurve.io.deckread.DeckModel` (no LIGGGHTS)."""
    v = float(impact_speed_m_per_s)
    reports, rows = [], []
    for kind, model, walls, p, q in _contacts(deck):
        rep = _report(kind, model, walls, p, q, deck, v)
        reports.append(rep)
        _timestep_fractions(deck, rep, [p] if q is None else [p, q])
        law = LAWS[model.model]
        try:
            lookup = deck_lookup(deck, model, *rep.types)
            keys, notes = law.from_deck(lookup)
            keys, more = law.complete_from_deck(keys, rep.mass_eff_kg)
            notes = notes + more + law.deck_notes(lookup, keys)
            for key, value in keys.items():
                bound = law.keys.get(key)
                if bound is not None and bound.first_bad([value]) is not None:
                    raise LawInputError(f"{key} = {value!r} for types {rep.types}: must be {bound.text}")
        except LawInputError as err:
            rep.warnings.append(f"not evaluated: {err}")
            continue
        rep.keys = keys
        rep.warnings.extend(notes)
        density = p.density_kg_per_m3
        # the reference problem: one sphere of mass m* and radius R*; Pi from the sphere of mass m* and this density
        d_eq = (6.0 * rep.mass_eff_kg / (math.pi * density)) ** (1.0 / 3.0)
        row = {"index": len(reports) - 1, "model": law.name, "mass": rep.mass_eff_kg, "radius": rep.radius_eff_m,
               "rho": density, "diameter": d_eq, "impact_speed": v, "limit_force": rep.limit_force,
               "gravity_normal": rep.gravity_normal_m_per_s2}
        rows.append(row | {law.column_of(k): value for k, value in keys.items()})
    if rows:
        table = pd.DataFrame(rows)
        for (model, g), part in table.groupby(["model", "gravity_normal"], sort=False):
            _evaluate(LAWS[model], part, float(g), deck.timestep_s, reports, error_target)
    return reports


def _evaluate(law, rows, g, dt, reports, error_target):
    """Reference, steps per contact, stability, overlap and warnings of one law's contacts (in place)."""
    rows = law.derive(rows)
    ref = law.reference(rows, g)
    ref_ng = law.reference(rows, 0.0) if g else ref
    stable = law.stable(rows, dt) if dt is not None else np.ones(len(rows), dtype=bool)
    safe = law.largest_stable_dt(rows)
    for k, (_, row) in enumerate(rows.iterrows()):
        rep = reports[int(row["index"])]
        rep.stiffness, rep.damping = float(row[law.stiffness_column]), float(row[law.damping_column])
        rep.pi = float(row[law.pi_column])
        rep.e_requested = float(row["e_requested"]) if "e_requested" in row and pd.notna(row["e_requested"]) \
            else math.nan
        rep.e_exact, rep.e_exact_no_gravity = float(ref.e[k]), float(ref_ng.e[k])
        rep.contact_time_s = float(row["t_contact"])
        rep.dt_stability_limit_s = float(safe[k])
        smaller_radius = min(rep.radius_m)
        rep.overlap_max_over_radius = float(ref.overlap_max_m[k] / smaller_radius)
        w = rep.warnings
        if not bool(ref.leaves[k]):
            w.append("the particle never leaves the contact (e = 0: stuck)" + (" with gravity" if g else ""))
        if dt is not None:
            rep.steps_per_contact = rep.contact_time_s / dt
            rep.expected_error = float(law.expected_error(rep.steps_per_contact))
            if rep.expected_error > error_target:
                w.append(f"dt = {dt:.3g} s gives {rep.steps_per_contact:.3g} steps per contact: expected error in e "
                         f"about {rep.expected_error:.2g} ({law.scheme_error_coefficient:g}/N for {law.name}) > "
                         f"target {error_target:g}; dt <= {rep.contact_time_s / law.steps_for_error(error_target):.3g}"
                         " s would reach it")
            if not stable[k]:
                w.append(f"dt = {dt:.3g} s is past the stability limit {rep.dt_stability_limit_s:.3g} s of this "
                         "contact: LIGGGHTS blows up")
        if rep.overlap_max_over_radius > OVERLAP_WARNING:
            w.append(f"peak overlap {rep.overlap_max_over_radius:.3g} radii > {OVERLAP_WARNING:g}: the contact is "
                     "soft for this impact speed")
        if law.collapse_constant is not None and law.collapse_constant * rep.pi > EQ11_PI_RANGE[1]:
            w.append(f"{law.pi_column} = {rep.pi:.3g}: outside eq 11's range (0 <= Pi <= 1"
                     f"{'' if law.collapse_constant == 1.0 else f' at Pi = {law.collapse_constant:.4g} ' + law.pi_column})")
        if not math.isnan(rep.e_requested) and abs(rep.e_exact - rep.e_requested) > error_target:
            why = [r for r, on in (("gravity", g), ("limitForce on", rep.limit_force)) if on]
            w.append(f"the deck asks for e = {rep.e_requested:g} but the contact gives {rep.e_exact:.6g} "
                     f"({'exact' if law.closed_form else 'reference'}{', with ' + ' and '.join(why) if why else ''}) "
                     f"at {rep.impact_speed_m_per_s:g} m/s")


def contacts_to_measure(deck, reports):
    """``[(report index, SceneCase)]`` of every contact LIGGGHTS can measure; the others get their reason (in place).

    Particle-wall contacts run at the deck's dt and impact speed with the
    gravity they feel into their wall (none: started at the impact speed,
    e = vz / v0): a contact that stands for a mesh wall on the registry's scene
    ``mesh_contact`` (a sphere on the face of an STL mesh the project writes,
    of the wall's material type), any other on ``contact`` (a sphere on a
    primitive plane).  A cylinder uses the particle's radius and no wall
    curvature in LIGGGHTS (``fix_wall_gran_base.h``), so the plane scene is
    the same contact; edge and corner contacts of a mesh are not covered.
    Particle-particle contacts run on the scene ``head_on``
    (:mod:`mastercurve.models.pair`): the two spheres, their sizes, densities
    and material types, meeting head-on at the impact speed without gravity.
    """
    items = []
    for k, rep in enumerate(reports):
        if not rep.keys or deck.timestep_s is None:
            rep.liggghts_status, rep.liggghts_reason = "not measured", "contact or timestep not known"
            continue
        if rep.overlap_max_over_radius > 1.0:
            rep.liggghts_status = "not measured"
            rep.liggghts_reason = ("peak overlap > radius: LIGGGHTS' plane wall pushes the sphere through"
                                   if rep.kind == "wall" else "peak overlap > the smaller radius")
            continue
        partner = None if rep.kind == "wall" else (rep.density_kg_per_m3[1], 2.0 * rep.radius_m[1])
        scene = "mesh_contact" if any(w["style"] == "mesh" for w in rep.walls) else "contact"
        items.append((k, SceneCase(model=rep.model, keys=rep.keys, rho_kg_per_m3=rep.density_kg_per_m3[0],
                                   diameter_m=2.0 * rep.radius_m[0], impact_speed_m_per_s=rep.impact_speed_m_per_s,
                                   gravity_m_per_s2=rep.gravity_normal_m_per_s2, dt_s=deck.timestep_s,
                                   limit_force=rep.limit_force, partner=partner, scene=scene)))
    return items


def _record(reports, items, measurements):
    for (k, case), meas in zip(items, measurements):
        reports[k].e_liggghts, reports[k].liggghts_status = meas.e, meas.status
        reports[k].liggghts_reason = meas.reason
        if meas.status in ("ok", "stuck"):
            reports[k].liggghts_scene = "head_on" if case.partner is not None else case.scene


def measure_deck(deck, reports, tangential, binary=None, workdir=None, error_target=DEFAULT_ERROR_TARGET):
    """Every LIGGGHTS measurement of the deck in one LIGGGHTS process (in place).

    The normal contacts (:func:`contacts_to_measure`) and the tangential
    tables (``tangential``: the ``(tables, plans)`` of
    :func:`mastercurve.cli.friction.tangential_tables`) are planned apart and
    run together (:func:`mastercurve.io.batch.simulate_plans`), so a deck with
    30 distinct contacts costs one LIGGGHTS start-up, not 30.
    """
    from .friction import fill_tangential, tangential_plan

    items = contacts_to_measure(deck, reports)
    plan, results, index_of_group = plan_restitution([c for _, c in items])
    tables, tangential_plans = tangential
    rows = tangential_plan(tangential_plans)
    plans = [p for p in (plan, rows) if p is not None]
    if plans:
        with tempfile.TemporaryDirectory(prefix="mastercurve-check-") as tmp:
            states = simulate_plans(plans, workdir or tmp, binary=binary, label="mastercurve check")
        if plan is not None:
            results = restitution_results(plan, states.pop(0), results, index_of_group)
        if rows is not None:
            fill_tangential(tables, tangential_plans, states.pop(0), error_target)
    _record(reports, items, results)


def check_deck(path, impact_speed_m_per_s=None, error_target=DEFAULT_ERROR_TARGET, run_liggghts=True, binary=None,
               workdir=None):
    """Read the deck at ``path`` and report every contact; see :class:`CheckReport`.

    The impact speed is ``impact_speed_m_per_s`` if given, else the deck's
    ``characteristicVelocity``, else ``DEFAULT_IMPACT_SPEED_M_PER_S`` (said so in ``notes``).
    """
    if impact_speed_m_per_s is not None and not (
            math.isfinite(impact_speed_m_per_s) and 0 < impact_speed_m_per_s <= MAX_IMPACT_SPEED_M_PER_S):
        raise CheckInputError(f"--impact-velocity = {impact_speed_m_per_s!r}: must be a speed in (0, "
                              f"{MAX_IMPACT_SPEED_M_PER_S:g}] m/s")
    if not (math.isfinite(error_target) and error_target > 0):
        raise CheckInputError(f"--error-target = {error_target!r}: must be a finite number > 0")
    deck = read_deck(path)
    notes = []
    cv = deck.properties.get("characteristicVelocity")
    cv_value = cv.values[0] if cv is not None and cv.style == "scalar" and cv.values else None
    if impact_speed_m_per_s is not None:
        v, source = float(impact_speed_m_per_s), "given (--impact-velocity)"
    elif cv_value is not None and math.isfinite(cv_value) and cv_value > 0:
        v, source = float(cv_value), f"characteristicVelocity (line {cv.line})"
    else:
        v, source = DEFAULT_IMPACT_SPEED_M_PER_S, "default (the deck states no characteristicVelocity)"
        notes.append(f"impact speed {v:g} m/s assumed: the deck states no characteristicVelocity "
                     "(give --impact-velocity)")
    if not deck.gravity_m_per_s2:
        notes.append("the deck has no 'fix gravity ... vector': particle-wall e is computed without gravity")
    if deck.pair is not None:
        notes.append("particle-particle contacts: reference e without gravity with m* = m_i m_j / (m_i + m_j) and "
                     "R* = R_i R_j / (R_i + R_j); overlap over the smaller radius; measured by LIGGGHTS on the two "
                     "spheres meeting head-on")
    reports = analyse_contacts(deck, v, error_target)
    from .friction import tangential_tables  # it reads the deck through this module's deck_lookup

    tables, tangential_plans = tangential_tables(deck, reports)
    if run_liggghts:
        measure_deck(deck, reports, (tables, tangential_plans), binary=binary, workdir=workdir,
                     error_target=error_target)
    else:
        for rep in reports:
            rep.liggghts_status, rep.liggghts_reason = "not run", "--no-liggghts"
    tangential = tables
    return CheckReport(deck=str(path), units=deck.units, timestep_s=deck.timestep_s,
                       gravity_m_per_s2=deck.gravity_m_per_s2, impact_speed_m_per_s=v, impact_speed_source=source,
                       error_target=error_target, contacts=reports, issues=deck.issues, notes=notes,
                       tangential=tangential)
