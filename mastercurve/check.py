"""``mastercurve check``: what e a user's LIGGGHTS deck will really give, per contact.

The deck is read by :func:`mastercurve.io.deckread.read_deck` (never run).
For every particle species against every wall and every pair of species, the
contact law the deck sets up is turned into a spring ``kn`` and an absolute
dashpot ``eta`` exactly as LIGGGHTS does (:mod:`mastercurve.physics.hooke`),
and then into:

* the exact e: with gravity during contact at the impact speed for
  particle-wall contacts (:func:`~mastercurve.physics.linear.exact_rebound`),
  without gravity for particle-particle contacts (the same oscillator with
  ``m* = m_i m_j / (m_i + m_j)``; a pair in free flight feels no net gravity
  in its relative motion);
* LIGGGHTS' own e on the single-sphere scene at the deck's dt and impact
  speed (particle-wall only: the scene is a sphere on a wall);
* steps per contact, peak overlap over radius, and warnings.

``model hertz`` and ``model hertz/stiffness`` contacts go through the pure
functions of :mod:`mastercurve.physics.hertz` instead: the law
``F = k_H x^(3/2) + c x^a x'`` as LIGGGHTS builds it from the deck, the
reference e by accurate RK4 (with gravity towards the wall, and the force-zero
contact end with ``limitForce on``), steps per undamped Hertz contact time at
the impact speed, the expected error ``C / N`` (``C`` = 0.24 hertz, 0.15
hertz/stiffness; ``docs/hertz.md``), and LIGGGHTS' e on the same single-sphere
scene through the planner's Hertz groups.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from .io.deckread import read_deck
from .physics.hertz import (TSUJI_EXPONENT, VISCOELASTIC_EXPONENT, expected_restitution_error_hertz, hertz_contact_time_s,
                             hertz_parameters_from_material, hertz_rebound, hertz_stiffness_parameters, pi_hertz,
                             steps_for_restitution_error_hertz)
from .physics.hooke import (effective_mass_kg, effective_radius_m, effective_youngs_modulus_Pa,
                            hooke_gamman_N_s_per_m, hooke_kn_N_per_m, hooke_stiffness_gamman_N_s_per_m)
from .physics.linear import (PI_CRITICAL, contact_time_s, damping_ratio, exact_rebound, restitution_no_gravity,
                             sphere_mass_kg)
from .physics.stability import expected_restitution_error, largest_stable_dt_s, steps_for_restitution_error
from .verify import SceneCase, measure_restitution

HERTZ_MODELS = ("hertz", "hertz/stiffness")
SCENE_MODEL = {"hooke": "hooke_stiffness", "hooke/stiffness": "hooke_stiffness", "hertz": "hertz",
               "hertz/stiffness": "hertz_stiffness"}  # deck model -> the planner's group model
DEFAULT_ERROR_TARGET = 1e-4  # |e - e_exact| a deck's dt should reach (LIGGGHTS' error is about 0.6 / N)
OVERLAP_WARNING = 0.1  # peak overlap / radius beyond which the linear contact is suspect
DEFAULT_IMPACT_SPEED_M_PER_S = 1.0  # when the deck states no characteristicVelocity and none is given
MAX_IMPACT_SPEED_M_PER_S = 1e4  # faster is not a granular impact (and the Hertz reference would not end)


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
    """One contact of the deck (SI units); NaN where not computable (``warnings`` say why)."""

    kind: str  # "wall" or "pair"
    contact: str
    types: tuple
    source: str
    source_line: int
    model: str
    absolute_damping: bool | None
    limit_force: bool
    radius_m: tuple
    density_kg_per_m3: tuple
    mass_eff_kg: float = math.nan
    kn_N_per_m: float = math.nan
    eta_N_s_per_m: float = math.nan
    pi: float = math.nan
    damping_ratio: float = math.nan
    impact_speed_m_per_s: float = math.nan
    gravity_normal_m_per_s2: float = 0.0
    e_requested: float = math.nan
    e_exact: float = math.nan
    e_exact_no_gravity: float = math.nan
    e_liggghts: float = math.nan
    liggghts_status: str = "not run"
    liggghts_reason: str = ""
    steps_per_contact: float = math.nan
    expected_error: float = math.nan
    overlap_max_over_radius: float = math.nan
    # Hertz models: F = k_H x^(3/2) + c x^a x' (kn_N_per_m, eta_N_s_per_m, pi stay NaN)
    k_hertz_N_per_m1_5: float = math.nan
    c_hertz: float = math.nan
    damping_exponent: float = math.nan
    pi_hertz: float = math.nan
    scene_law: dict = field(default_factory=dict)  # the planner keys of the LIGGGHTS scene (Hertz models)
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

    def n_warnings(self):
        """Warnings and uninterpretable items (what ``--strict`` fails on)."""
        return (sum(len(c.warnings) for c in self.contacts)
                + sum(1 for i in self.issues if i.kind in ("warning", "unsupported")))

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


class _Missing(Exception):
    pass


def _prop(deck, name, style, *types, why):
    prop = deck.properties.get(name)
    if prop is None:
        raise _Missing(f"{why} needs 'fix property/global {name}', which the deck does not define "
                       "(LIGGGHTS would stop)")
    if prop.style != style:
        raise _Missing(f"property/global {name} (line {prop.line}) is {prop.style}; {why} needs {style}")
    if style == "scalar":
        return prop.values[0]
    if max(types) > prop.n:
        raise _Missing(f"property/global {name} (line {prop.line}) has {prop.n} atom types; type {max(types)} is "
                       "not in it")
    return prop.pair(*types) if style == "peratomtypepair" else [prop.per_type(t) for t in types]


def contact_law(deck, model, i_type, j_type, mass_eff, radius_eff):
    """``(kn, eta, e_requested, notes)`` of one contact as LIGGGHTS computes them."""
    notes = []
    e_req = math.nan
    if "coefficientRestitution" in deck.properties:
        try:
            e_req = _prop(deck, "coefficientRestitution", "peratomtypepair", i_type, j_type, why="e")
        except _Missing:
            e_req = math.nan
    if model.model == "hooke/stiffness":
        why = f"model hooke/stiffness ({model.source}, line {model.line})"
        kn = _prop(deck, "kn", "peratomtypepair", i_type, j_type, why=why)
        table, switch = ("gamman_abs", "on") if model.absolute_damping else ("gamman", "off")
        gamma = _prop(deck, table, "peratomtypepair", i_type, j_type, why=f"{why} with absolute_damping {switch}")
        eta = float(hooke_stiffness_gamman_N_s_per_m(gamma, mass_eff, model.absolute_damping))
        if not model.absolute_damping:
            notes.append(f"absolute_damping off: gamman = {gamma:g} (1/s) is multiplied by m* = {mass_eff:.4g} kg, "
                         f"so eta = {eta:.4g} N s/m (mass-scaled; set absolute_damping on and gamman_abs if "
                         "gamman was meant in N s/m)")
        if not math.isnan(e_req):
            notes.append(f"coefficientRestitution = {e_req:g} is stated, but model hooke/stiffness does not use it")
        return kn, eta, e_req, notes
    why = f"model hooke ({model.source}, line {model.line})"
    y = _prop(deck, "youngsModulus", "peratomtype", i_type, j_type, why=why)
    nu = _prop(deck, "poissonsRatio", "peratomtype", i_type, j_type, why=why)
    e_req = _prop(deck, "coefficientRestitution", "peratomtypepair", i_type, j_type, why=why)
    v_char = _prop(deck, "characteristicVelocity", "scalar", why=why)
    if deck.units == "si" and v_char < 1e-2:
        raise _Missing(f"characteristicVelocity = {v_char!r}: LIGGGHTS requires >= 1e-2 in SI units")
    if not (0.0 < e_req <= 1.0):
        raise _Missing(f"coefficientRestitution = {e_req!r} for types ({i_type}, {j_type}): model hooke needs "
                       "0 < e <= 1 (it takes log(e))")
    notes.extend(_material_notes(deck, (i_type, j_type), y, nu))
    y_eff = float(effective_youngs_modulus_Pa(y[0], nu[0], y[1], nu[1]))
    kn = float(hooke_kn_N_per_m(y_eff, radius_eff, mass_eff, v_char))
    eta = float(hooke_gamman_N_s_per_m(mass_eff, kn, e_req))
    return kn, eta, e_req, notes


def _material_notes(deck, types, y, nu):
    """What LIGGGHTS refuses about youngsModulus and poissonsRatio (the deck would stop)."""
    notes = []
    for t, y_t, nu_t in zip(types, y, nu):
        if deck.units == "si" and y_t > 1e9 and not deck.hard_particles:
            notes.append(f"youngsModulus = {y_t:g} Pa for type {t}: LIGGGHTS refuses > 1e9 in SI units without "
                         "'hard_particles yes'")
        if deck.units == "si" and y_t < 5e6 and not deck.soft_particles:
            notes.append(f"youngsModulus = {y_t:g} Pa for type {t}: LIGGGHTS refuses < 5e6 in SI units without "
                         "'soft_particles yes'")
        if not 0.0 <= nu_t <= 0.5:
            notes.append(f"poissonsRatio = {nu_t:g} for type {t}: LIGGGHTS requires 0 <= nu <= 0.5")
    return notes


def hertz_contact_law(deck, model, i_type, j_type, mass_eff, radius_eff):
    """``(k_H, c, a, e_requested, scene_law, notes)`` of a Hertz contact as LIGGGHTS computes them.

    ``scene_law`` holds the planner keys of a ``model: hertz`` / ``hertz_stiffness``
    group (the LIGGGHTS scene of :mod:`mastercurve.verify`).
    """
    notes = []
    if model.model == "hertz/stiffness":
        why = f"model hertz/stiffness ({model.source}, line {model.line})"
        kn = _prop(deck, "kn", "peratomtypepair", i_type, j_type, why=why)
        gamman = _prop(deck, "gamman", "peratomtypepair", i_type, j_type, why=why)
        k_h, c = hertz_stiffness_parameters(kn, gamman, mass_eff, radius_eff)
        if "coefficientRestitution" in deck.properties:
            notes.append("coefficientRestitution is stated, but model hertz/stiffness does not use it")
        return float(k_h), float(c), VISCOELASTIC_EXPONENT, math.nan, {"kn": kn, "gamman": gamman}, notes
    why = f"model hertz ({model.source}, line {model.line})"
    y = _prop(deck, "youngsModulus", "peratomtype", i_type, j_type, why=why)
    nu = _prop(deck, "poissonsRatio", "peratomtype", i_type, j_type, why=why)
    e_req = _prop(deck, "coefficientRestitution", "peratomtypepair", i_type, j_type, why=why)
    if not (0.05 < e_req <= 1.0):
        raise _Missing(f"coefficientRestitution = {e_req!r} for types ({i_type}, {j_type}): LIGGGHTS needs "
                       "0.05 < e <= 1")
    notes.extend(_material_notes(deck, (i_type, j_type), y, nu))
    p = hertz_parameters_from_material(y[0], nu[0], y[1], nu[1], e_req, mass_eff, radius_eff)
    law = {"youngs_modulus": y[0], "poisson_ratio": nu[0], "youngs_modulus_wall": y[1], "poisson_ratio_wall": nu[1],
           "e": e_req}
    return float(p.k_N_per_m1_5), float(p.c), TSUJI_EXPONENT, e_req, law, notes


def _physics_hertz(pending, error_target):
    """Reference e, steps per Hertz contact time, overlap and warnings of Hertz contacts (in place).

    ``pending``: ``(report, m*, k_H, c, a, v0, g, dt, radius for the overlap, density)`` per contact; all
    contacts of one contact-end criterion go into one RK4 call (with and without gravity).
    """
    for flag in (False, True):
        items = [p for p in pending if p[0].limit_force == flag]
        if not items:
            continue
        cols = [np.array([p[k] for p in items], dtype=float) for k in range(1, 7)]
        m, k, c, a, v, g = (np.concatenate([x, x]) for x in cols)
        g[len(items):] = 0.0
        ref = hertz_rebound(m, k, c, a, v, g, limit_force=flag)
        for n, item in enumerate(items):
            _hertz_report(*item, ref.e[n], ref.e[n + len(items)], ref.overlap_max_m[n], bool(ref.leaves[n]),
                          error_target)


def _hertz_report(report, mass_eff, k_h, c, a, v, g, dt, radius_for_overlap, density, e_ref, e_ref_no_gravity,
                  overlap_max_m, leaves, error_target):
    report.mass_eff_kg, report.k_hertz_N_per_m1_5, report.c_hertz, report.damping_exponent = mass_eff, k_h, c, a
    report.impact_speed_m_per_s, report.gravity_normal_m_per_s2 = v, g
    d_eq = (6.0 * mass_eff / (math.pi * density)) ** (1.0 / 3.0)  # diameter of a sphere of mass m* and this density
    report.pi_hertz = float(pi_hertz(c, density, d_eq, k_h, a, v))
    report.e_exact, report.e_exact_no_gravity = float(e_ref), float(e_ref_no_gravity)
    report.overlap_max_over_radius = float(overlap_max_m / radius_for_overlap)
    w = report.warnings
    if not leaves:
        w.append("the particle never leaves the contact (e = 0: stuck)" + (" with gravity" if g else ""))
    if dt is not None:
        t_c = float(hertz_contact_time_s(mass_eff, k_h, v))
        report.steps_per_contact = t_c / dt
        report.expected_error = float(expected_restitution_error_hertz(report.model, report.steps_per_contact))
        if report.expected_error > error_target:
            coefficient = expected_restitution_error_hertz(report.model, 1.0)
            w.append(f"dt = {dt:.3g} s gives {report.steps_per_contact:.3g} steps per Hertz contact time: expected "
                     f"error in e about {report.expected_error:.2g} ({coefficient:g}/N) > target {error_target:g}; "
                     f"dt <= {t_c / steps_for_restitution_error_hertz(report.model, error_target):.3g} s would "
                     "reach it")
    if report.overlap_max_over_radius > OVERLAP_WARNING:
        w.append(f"peak overlap {report.overlap_max_over_radius:.3g} radii > {OVERLAP_WARNING:g}: the contact is soft "
                 "for this impact speed")
    if not math.isnan(report.e_requested) and abs(report.e_exact - report.e_requested) > error_target:
        why = [r for r, on in (("gravity", g), ("limitForce on", report.limit_force)) if on]
        w.append(f"the deck asks for e = {report.e_requested:g} but the contact gives {report.e_exact:.6g} "
                 f"(reference{', with ' + ' and '.join(why) if why else ''}) at {v:g} m/s")


def _gravity_normal(deck, wall):
    return wall.gravity_normal_m_per_s2(deck.gravity_m_per_s2, deck.gravity_vector) or 0.0  # planes, cylinders, meshes


def _physics(report, mass_eff, kn, eta, v, g, dt, radius_for_overlap, error_target):
    report.mass_eff_kg, report.kn_N_per_m, report.eta_N_s_per_m = mass_eff, kn, eta
    report.damping_ratio = float(damping_ratio(mass_eff, kn, eta))
    report.pi = PI_CRITICAL * report.damping_ratio  # = eta / sqrt(rho kappa D^3) for a sphere on a wall
    report.impact_speed_m_per_s, report.gravity_normal_m_per_s2 = v, g
    exact = exact_rebound([mass_eff], [kn], [eta], [v], g, limit_force=report.limit_force)
    report.e_exact = float(exact.e[0])
    if report.limit_force:  # the contact ends where the force vanishes: not Tsuji's closed form
        report.e_exact_no_gravity = float(exact_rebound([mass_eff], [kn], [eta], [v], 0.0, limit_force=True).e[0])
    else:
        report.e_exact_no_gravity = float(restitution_no_gravity(mass_eff, kn, eta))
    report.overlap_max_over_radius = float(exact.overlap_max_m[0] / radius_for_overlap)
    w = report.warnings
    if not bool(exact.leaves[0]):
        w.append("the particle never leaves the contact (e = 0: stuck)" + (" with gravity" if g else ""))
    if dt is not None:
        t_c = float(contact_time_s(mass_eff, kn))
        report.steps_per_contact = t_c / dt
        report.expected_error = float(expected_restitution_error(report.steps_per_contact))
        if report.expected_error > error_target:
            w.append(f"dt = {dt:.3g} s gives {report.steps_per_contact:.3g} steps per contact: expected error in e "
                     f"about {report.expected_error:.2g} (0.6/N) > target {error_target:g}; dt <= "
                     f"{t_c / steps_for_restitution_error(error_target):.3g} s would reach it")
        safe = float(largest_stable_dt_s(mass_eff, kn, eta))
        if dt > safe:
            w.append(f"dt = {dt:.3g} s is past the stability limit {safe:.3g} s of this contact: LIGGGHTS blows up")
    if report.overlap_max_over_radius > OVERLAP_WARNING:
        w.append(f"peak overlap {report.overlap_max_over_radius:.3g} radii > {OVERLAP_WARNING:g}: the spring is soft "
                 "for this impact speed")
    if report.pi > 1.0:
        w.append(f"Pi = {report.pi:.3g} > 1: outside eq 11's range (0 <= Pi <= 1)")
    if not math.isnan(report.e_requested) and abs(report.e_exact - report.e_requested) > error_target:
        w.append(f"the deck asks for e = {report.e_requested:g} but the contact gives {report.e_exact:.6g} "
                 f"(exact{', with gravity' if g else ''}) at {v:g} m/s")


def analyse_contacts(deck, impact_speed_m_per_s, error_target=DEFAULT_ERROR_TARGET):
    """All :class:`ContactReport` of a :class:`~mastercurve.io.deckread.DeckModel` (no LIGGGHTS)."""
    particles = particles_of(deck)
    dt = deck.timestep_s
    v = float(impact_speed_m_per_s)
    reports, pending = [], []  # pending: Hertz contacts, computed together below
    for wall in deck.walls:
        g = _gravity_normal(deck, wall)
        for p in particles:
            rep = ContactReport(kind="wall", contact=f"{p.label} (type {p.atom_type}) / wall (type {wall.wall_type})",
                                types=(p.atom_type, wall.wall_type), source=wall.source, source_line=wall.line,
                                model=wall.model, absolute_damping=_abs(wall), limit_force=wall.limit_force,
                                radius_m=(p.radius_m,), density_kg_per_m3=(p.density_kg_per_m3,))
            try:
                if wall.model in HERTZ_MODELS:
                    k_h, c, expo, rep.e_requested, rep.scene_law, notes = hertz_contact_law(
                        deck, wall, p.atom_type, wall.wall_type, p.mass_kg, p.radius_m)
                else:
                    kn, eta, rep.e_requested, notes = contact_law(deck, wall, p.atom_type, wall.wall_type, p.mass_kg,
                                                                  p.radius_m)
            except _Missing as err:
                rep.warnings.append(f"not evaluated: {err}")
                reports.append(rep)
                continue
            rep.warnings.extend(notes)
            if wall.model in HERTZ_MODELS:
                pending.append((rep, p.mass_kg, k_h, c, expo, v, g, dt, p.radius_m, p.density_kg_per_m3))
            else:
                _physics(rep, p.mass_kg, kn, eta, v, g, dt, p.radius_m, error_target)
            reports.append(rep)
    if deck.pair is not None:
        for a in range(len(particles)):
            for b in range(a, len(particles)):
                p, q = particles[a], particles[b]
                rep = ContactReport(kind="pair", contact=f"{p.label} (type {p.atom_type}) / {q.label} (type "
                                                         f"{q.atom_type})",
                                    types=(p.atom_type, q.atom_type), source=deck.pair.source,
                                    source_line=deck.pair.line, model=deck.pair.model,
                                    absolute_damping=_abs(deck.pair), limit_force=deck.pair.limit_force,
                                    radius_m=(p.radius_m, q.radius_m),
                                    density_kg_per_m3=(p.density_kg_per_m3, q.density_kg_per_m3))
                m_eff = float(effective_mass_kg(p.mass_kg, q.mass_kg))
                r_eff = float(effective_radius_m(p.radius_m, q.radius_m))
                hertz = deck.pair.model in HERTZ_MODELS
                try:
                    if hertz:
                        k_h, c, expo, rep.e_requested, _, notes = hertz_contact_law(deck, deck.pair, p.atom_type,
                                                                                    q.atom_type, m_eff, r_eff)
                    else:
                        kn, eta, rep.e_requested, notes = contact_law(deck, deck.pair, p.atom_type, q.atom_type,
                                                                      m_eff, r_eff)
                except _Missing as err:
                    rep.warnings.append(f"not evaluated: {err}")
                    reports.append(rep)
                    continue
                rep.warnings.extend(notes)
                if hertz:
                    pending.append((rep, m_eff, k_h, c, expo, v, 0.0, dt, min(p.radius_m, q.radius_m),
                                    p.density_kg_per_m3))
                else:
                    _physics(rep, m_eff, kn, eta, v, 0.0, dt, min(p.radius_m, q.radius_m), error_target)
                rep.liggghts_status = "not measured"
                rep.liggghts_reason = "the LIGGGHTS scene is a sphere on a wall; pairs: exact e only"
                reports.append(rep)
    _physics_hertz(pending, error_target)
    return reports


def _abs(model):
    return model.absolute_damping if model.model == "hooke/stiffness" else None


def measure_walls(deck, reports, binary=None, workdir=None):
    """LIGGGHTS' e on the single-sphere scene for every evaluated particle-wall contact (in place)."""
    cases, where = [], []
    for k, rep in enumerate(reports):
        if rep.kind != "wall":
            continue
        hertz = rep.model in HERTZ_MODELS
        known = math.isfinite(rep.k_hertz_N_per_m1_5 if hertz else rep.kn_N_per_m)
        if not known or deck.timestep_s is None:
            rep.liggghts_status, rep.liggghts_reason = "not measured", "contact or timestep not known"
            continue
        if rep.gravity_normal_m_per_s2 <= 0.0:
            rep.liggghts_status = "not measured"
            rep.liggghts_reason = "the deck has no gravity towards this wall; the scene sets the impact speed by a drop"
            continue
        if rep.overlap_max_over_radius > 1.0:
            rep.liggghts_status = "not measured"
            rep.liggghts_reason = "peak overlap > radius: LIGGGHTS' plane wall pushes the sphere through"
            continue
        g = rep.gravity_normal_m_per_s2
        cases.append(SceneCase(kappa_N_per_m=rep.kn_N_per_m, rho_kg_per_m3=rep.density_kg_per_m3[0],
                               diameter_m=2.0 * rep.radius_m[0], eta_N_s_per_m=rep.eta_N_s_per_m,
                               h0_m=rep.impact_speed_m_per_s ** 2 / (2.0 * g), dt_s=deck.timestep_s,
                               limit_force=rep.limit_force, model=SCENE_MODEL[rep.model],
                               law=rep.scene_law if hertz else None))
        where.append(k)
    by_gravity = {}
    for k, case in zip(where, cases):
        by_gravity.setdefault(reports[k].gravity_normal_m_per_s2, []).append((k, case))
    for n, (g, items) in enumerate(sorted(by_gravity.items())):
        sub = None if workdir is None else f"{workdir}/g{n}"
        for (k, _), meas in zip(items, measure_restitution([c for _, c in items], g, binary=binary, workdir=sub)):
            reports[k].e_liggghts, reports[k].liggghts_status = meas.e, meas.status
            reports[k].liggghts_reason = meas.reason


def check_deck(path, impact_speed_m_per_s=None, error_target=DEFAULT_ERROR_TARGET, run_liggghts=True, binary=None,
               workdir=None):
    """Read the deck at ``path`` and report every contact; see :class:`CheckReport`.

    The impact speed is ``impact_speed_m_per_s`` if given, else the deck's
    ``characteristicVelocity``, else ``DEFAULT_IMPACT_SPEED_M_PER_S`` (said so in ``notes``).
    """
    deck = read_deck(path)
    notes = []
    if impact_speed_m_per_s is not None:
        if not (math.isfinite(impact_speed_m_per_s) and 0 < impact_speed_m_per_s <= MAX_IMPACT_SPEED_M_PER_S):
            raise CheckInputError(f"--impact-velocity = {impact_speed_m_per_s!r}: must be a speed in (0, "
                                  f"{MAX_IMPACT_SPEED_M_PER_S:g}] m/s")
        v, source = float(impact_speed_m_per_s), "given (--impact-velocity)"
    elif "characteristicVelocity" in deck.properties and deck.properties["characteristicVelocity"].values[0] > 0:
        prop = deck.properties["characteristicVelocity"]
        v, source = float(prop.values[0]), f"characteristicVelocity (line {prop.line})"
    else:
        v, source = DEFAULT_IMPACT_SPEED_M_PER_S, "default (the deck states no characteristicVelocity)"
        notes.append(f"impact speed {v:g} m/s assumed: the deck states no characteristicVelocity "
                     "(give --impact-velocity)")
    if not deck.gravity_m_per_s2:
        notes.append("the deck has no 'fix gravity ... vector': particle-wall e is computed without gravity")
    if deck.pair is not None:
        notes.append("particle-particle contacts: exact e without gravity with m* = m_i m_j / (m_i + m_j) and "
                     "R* = R_i R_j / (R_i + R_j); overlap over the smaller radius; not measured by LIGGGHTS (its "
                     "scene is a sphere on a wall)")
    reports = analyse_contacts(deck, v, error_target)
    if run_liggghts:
        measure_walls(deck, reports, binary=binary, workdir=workdir)
    else:
        for rep in reports:
            if rep.kind == "wall":
                rep.liggghts_status, rep.liggghts_reason = "not run", "--no-liggghts"
    return CheckReport(deck=str(path), units=deck.units, timestep_s=deck.timestep_s,
                       gravity_m_per_s2=deck.gravity_m_per_s2, impact_speed_m_per_s=v, impact_speed_source=source,
                       error_target=error_target, contacts=reports, issues=deck.issues, notes=notes)
