"""LIGGGHTS' contact model slots: a granular contact is one model per slot.

``pair_style gran`` and ``fix wall/gran`` compose a contact from independent
slots (``model`` (normal) x ``tangential`` x ``cohesion`` x ``rolling_friction``
x ``surface``; LIGGGHTS-PUBLIC 3.8.0 ``contact_models.h``, ``doc/pair_gran.txt``).
Each slot here is a registry of models, one module each, in the package of
the slot's name; :data:`SLOTS` lists them in LIGGGHTS' order.  Only the
``surface`` slot is not a registry: every scene and every deck ``check``
measures uses LIGGGHTS' ``surface default`` (spheres, :data:`SURFACE`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from . import cohesion, normal, rolling_friction, tangential
from .base import LawInputError


@dataclass(frozen=True)
class Slot:
    """One slot: its LIGGGHTS keyword, the plan column naming its model, its models, and what "none" is.

    ``off``: LIGGGHTS' model when a deck names none (``tangential no_history``,
    ``cohesion off``, ``rolling_friction off``); None for the normal slot, where
    a model is required.  ``unread``: what a model of the slot does that
    ``check`` leaves out while the slot holds no model (its message names it).
    """

    name: str
    keyword: str
    column: str
    models: Mapping
    off: str | None
    unread: str = ""


SURFACE = ("surface", "default")  # LIGGGHTS' surface keyword and the one model of it that is interpreted
SLOTS = {slot.name: slot for slot in (
    Slot("normal", "model", "model", normal.MODELS, None),
    Slot("tangential", "tangential", "tangential", tangential.MODELS, "no_history"),
    Slot("cohesion", "cohesion", "cohesion", cohesion.MODELS, "off"),  # check.cohesion measures it
    Slot("rolling_friction", "rolling_friction", "rolling_friction", rolling_friction.MODELS, "off"),
)}


def slot_of_keyword(keyword):
    """The slot of a ``pair_style gran`` keyword (``model``, ``tangential``, ...), or None."""
    return next((slot for slot in SLOTS.values() if slot.keyword == keyword), None)


def model_of(rows, slot_name):
    """The one model of slot ``slot_name`` that plan ``rows`` name (in the slot's column), from its registry.

    :class:`~mastercurve.models.base.LawInputError` names the values found if the rows name none, several, or
    one the slot does not hold.
    """
    slot = SLOTS[slot_name]
    names = rows[slot.column].unique() if slot.column in rows else []
    if len(names) != 1 or names[0] not in slot.models:
        raise LawInputError(f"{slot.column}: rows must name one {slot.name} model of {list(slot.models)}, "
                            f"got {list(names)}")
    return slot.models[names[0]]
