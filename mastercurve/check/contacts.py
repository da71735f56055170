"""The contacts of a deck that ``check`` reports on, one per distinct contact, before any evaluation.

For every particle species (both ends of a radius range) against every
distinct wall contact (:func:`distinct_walls`), and every pair of particle
sizes of ``pair_style gran``, one :class:`Contact`: its label and deck lines,
its law's name and switches, the sphere(s), the reference problem's sphere
(``m* = m_i m_j / (m_i + m_j)``, ``R* = R_i R_j / (R_i + R_j)`` for a pair;
the particle itself on a wall), the gravity into the wall, and its kind of
the scene contract (:data:`mastercurve.models.base.CONTACT_KINDS`): a sphere
on a primitive wall, on a mesh wall, or on another sphere.
:func:`deck_lookup` gives a law the deck's tables for one contact's atom types.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..models import LAWS, LawInputError
from ..models.base import MESH_WALL, PAIR, PRIMITIVE_WALL, DeckLookup
from ..physics.effective import effective_mass_kg, effective_radius_m
from ..physics.linear import sphere_mass_kg

WALL, PARTICLE_PAIR = "wall", "pair"  # the report's column ``kind``


@dataclass(frozen=True)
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


def contact_kind(kind, walls):
    """The kind of the scene contract (``CONTACT_KINDS``) of a report row of ``kind`` ("wall" or "pair").

    ``walls`` are the row's wall records (``{"style": ...}``); a row that stands
    for at least one mesh wall is a mesh-wall contact.
    """
    if kind == PARTICLE_PAIR:
        return PAIR
    return MESH_WALL if any(w["style"] == "mesh" for w in walls) else PRIMITIVE_WALL


@dataclass(frozen=True)
class Contact:
    """One distinct contact of a deck (SI units), as the deck states it; nothing computed but m*, R* and gravity.

    ``deck_model`` is the deck's :class:`~mastercurve.io.deckread.ContactModel`
    (the wall fix or ``pair_style gran``) and ``particles`` the sphere(s): one on
    a wall, two for a pair.  The other fields are the report's columns of the same name.
    """

    kind: str  # "wall" or "pair"
    contact: str
    types: tuple
    source: str  # the deck lines it stands for: "pair_style gran", or the wall fixes' ids ("zwalls1, zwalls2")
    source_line: int
    model: str  # the law: a key of mastercurve.models.LAWS
    settings: dict
    limit_force: bool
    radius_m: tuple
    density_kg_per_m3: tuple
    mass_eff_kg: float
    radius_eff_m: float
    impact_speed_m_per_s: float
    gravity_normal_m_per_s2: float
    walls: tuple  # wall contacts: the wall/gran fixes (and meshes) of this row, as dicts
    deck_model: object  # the deck's io.deckread.ContactModel: the wall fix or pair_style gran
    particles: tuple

    @property
    def law(self):
        return LAWS[self.model]

    @property
    def contact_kind(self):
        """One of :data:`mastercurve.models.base.CONTACT_KINDS`: the scene contract's name for this contact."""
        return contact_kind(self.kind, self.walls)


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


def gravity_normal(deck, wall):
    """Gravity into the wall: planes, cylinders (across the axis) and meshes (their face normal)."""
    return wall.gravity_normal_m_per_s2(deck.gravity_m_per_s2, deck.gravity_vector) or 0.0


def wall_name(wall):
    name = wall.fix_id or wall.source
    return f"{name} (mesh {wall.mesh_id})" if wall.mesh_id else name


def distinct_walls(deck):
    """The deck's walls grouped into distinct contacts: same law, settings, wall material and gravity into it.

    Returns ``[(representative wall, [walls])]`` in deck order; six plane walls of
    one material under the same gravity are one contact, named by all six fixes.
    """
    groups = {}
    for wall in deck.walls:
        key = (wall.model, tuple(sorted(wall.settings.items())), wall.wall_type, gravity_normal(deck, wall))
        groups.setdefault(key, []).append(wall)
    return [(walls[0], walls) for walls in groups.values()]


def wall_contact(deck, model, walls, p, impact_speed_m_per_s):
    """The :class:`Contact` of particle ``p`` on the distinct wall contact ``(model, walls)``."""
    names = ", ".join(wall_name(w) for w in walls)
    return Contact(
        kind=WALL, contact=f"{p.label} (type {p.atom_type}) / wall type {model.wall_type}: {names}",
        types=(p.atom_type, model.wall_type), source=names, source_line=model.line,
        model=model.model, settings=_settings_used(model), limit_force=model.limit_force, radius_m=(p.radius_m,),
        density_kg_per_m3=(p.density_kg_per_m3,),
        mass_eff_kg=p.mass_kg, radius_eff_m=p.radius_m, impact_speed_m_per_s=impact_speed_m_per_s,
        gravity_normal_m_per_s2=gravity_normal(deck, model),
        walls=tuple({"fix": w.fix_id, "mesh": w.mesh_id, "style": w.wall_style, "line": w.line} for w in walls),
        deck_model=model, particles=(p,))


def pair_contact(model, p, q, impact_speed_m_per_s):
    """The :class:`Contact` of particles ``p`` and ``q`` under ``pair_style gran`` (no gravity: free flight)."""
    return Contact(
        kind=PARTICLE_PAIR, contact=f"{p.label} (type {p.atom_type}) / {q.label} (type {q.atom_type})",
        types=(p.atom_type, q.atom_type), source=model.source, source_line=model.line,
        model=model.model, settings=_settings_used(model), limit_force=model.limit_force,
        radius_m=(p.radius_m, q.radius_m),
        density_kg_per_m3=(p.density_kg_per_m3, q.density_kg_per_m3),
        mass_eff_kg=float(effective_mass_kg(p.mass_kg, q.mass_kg)),
        radius_eff_m=float(effective_radius_m(p.radius_m, q.radius_m)), impact_speed_m_per_s=impact_speed_m_per_s,
        gravity_normal_m_per_s2=0.0, walls=(), deck_model=model, particles=(p, q))


def _settings_used(model):
    """The deck's on/off switches of ``model`` that its law reads."""
    return {k: bool(model.settings[k]) for k in LAWS[model.model].settings_used if k in model.settings}


def contacts_of(deck, impact_speed_m_per_s):
    """Every distinct :class:`Contact` of a :class:`~mastercurve.io.deckread.DeckModel`, in deck order.

    Particle-wall: every particle size (both ends of a radius range) against every
    distinct wall contact; particle-particle: every pair of particle sizes.
    """
    v = float(impact_speed_m_per_s)
    particles = particles_of(deck)
    out = [wall_contact(deck, wall, walls, p, v) for wall, walls in distinct_walls(deck) for p in particles]
    if deck.pair is not None:
        out += [pair_contact(deck.pair, particles[a], particles[b], v)
                for a in range(len(particles)) for b in range(a, len(particles))]
    return out
