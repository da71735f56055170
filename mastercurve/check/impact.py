"""The impact speed a deck's own particle velocities give (``set atom ... vx``, ``velocity G set``, ``vel ...``).

:func:`deck_impact_speed` is the rule ``check`` uses when no
``--impact-velocity`` is given (:func:`mastercurve.check.deck.impact_speed`):

1. atoms whose position and size are known (``create_atoms T single x y z
   units box`` with ``set``) and whose velocity the deck sets: each pair of
   them heading for each other gives its normal approach speed at touch
   (:func:`~mastercurve.physics.approach.pair_impact_speed_m_per_s`, with a
   ``pair_style gran``), each one heading for (or falling onto) a primitive
   plane wall its normal speed there, the deck's gravity over the gap
   included (:func:`~mastercurve.physics.approach.plane_impact_speed_m_per_s`);
2. else, particles whose velocity is known without a position (inserted by
   ``fix insert/*`` or ``fix pour`` with ``vel``, or atoms placed otherwise):
   the magnitude of that velocity (the fall between insertion and the wall is not added);
3. else none: the caller keeps ``characteristicVelocity``.

The fastest of the candidates of the first rule that gives any is the deck's
impact speed (one speed per deck: the report's header names it and where it
comes from).  Other walls (cylinders, meshes) are not aimed at.
"""

from __future__ import annotations

import math

from ..physics.approach import pair_impact_speed_m_per_s, plane_impact_speed_m_per_s
from ..physics.wall_geometry import PLANE_STYLES


def _gravity_vector(deck):
    g, vec = deck.gravity_m_per_s2, deck.gravity_vector
    if not g or not vec:
        return (0.0, 0.0, 0.0)
    norm = math.sqrt(sum(c * c for c in vec))
    return tuple(g * c / norm for c in vec) if norm > 0 else (0.0, 0.0, 0.0)


def _where(m):
    return f"{m.source}, line {m.line}"


def aimed_candidates(deck):
    """``[(speed, source)]`` of rule 1: the atoms with a known position heading for each other or a plane wall."""
    gravity = _gravity_vector(deck)
    placed = [m for m in deck.motions if m.position_m is not None and m.radius_m is not None]
    out = []
    if deck.pair is not None:
        for a, p in enumerate(placed):
            for q in placed[a + 1:]:
                v = pair_impact_speed_m_per_s(p.position_m, p.velocity_m_per_s, p.radius_m, q.position_m,
                                              q.velocity_m_per_s, q.radius_m)
                if v is not None:
                    out.append((v, f"{p.label} and {q.label} heading for each other ({_where(p)}; {_where(q)}): "
                                   "their normal approach speed at touch in free flight"))
    planes = [w for w in deck.walls if w.wall_style in PLANE_STYLES and w.primitive_args]
    for m in placed:
        for w in planes:
            v = plane_impact_speed_m_per_s(m.position_m, m.velocity_m_per_s, gravity, m.radius_m, w.axis,
                                           w.primitive_args[0])
            if v is not None:
                gap = abs(m.position_m[w.axis] - w.primitive_args[0]) - m.radius_m
                fall = f", gravity over its {gap:.3g} m gap added" if any(gravity) and gap > 0 else ""
                out.append((v, f"{m.label} onto the {w.wall_style} of fix {w.fix_id} ({_where(m)}): its normal "
                               f"speed at touch{fall}"))
    return out


def deck_impact_speed(deck):
    """``(speed, source, notes)`` from the deck's particle velocities, ``speed`` None if they give none.

    ``notes`` say why velocities the deck gives were not used.
    """
    aimed = [c for c in aimed_candidates(deck) if c[0] > 0]
    if aimed:
        return (*max(aimed, key=lambda c: c[0]), [])
    loose = [m for m in deck.motions if m.position_m is None or m.radius_m is None]
    speeds = [(math.sqrt(sum(c * c for c in m.velocity_m_per_s)), m) for m in loose]
    speeds = [(v, m) for v, m in speeds if v > 0]
    if speeds:
        v, m = max(speeds, key=lambda c: c[0])
        return v, (f"the velocity of {m.label} ({_where(m)}): its magnitude (the position is not known here, the "
                   "fall before the contact is not added)"), []
    if deck.motions:
        return None, "", ["the deck's particle velocities head for no plane wall and no other particle: the impact "
                          "speed is not taken from them"]
    return None, "", []
