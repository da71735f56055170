"""The registries: every contact law and every scene the project supports, one module each.

``LAWS`` maps LIGGGHTS' own model name to its :class:`~mastercurve.models.base.ContactLaw`;
``SCENES`` maps a scene name to its :class:`~mastercurve.models.base.Scene`;
``TANGENTIAL_LAWS`` maps LIGGGHTS' tangential model name (``history``) to its
:class:`~mastercurve.models.base.TangentialLaw`.
The contracts are written out in :mod:`mastercurve.models.base`.  Adding a law
is one module here, one entry below, one deck fragment in
``liggghts_templates/`` and one branch of the config schema.
"""

from __future__ import annotations

from . import hertz, hertz_stiffness, hooke, hooke_stiffness, oblique, pair, tangential_history, wall
from .base import ContactLaw, LawInputError, Scene, TangentialLaw  # noqa: F401 (the contracts)

LAWS = {law.name: law for law in (hooke_stiffness.LAW, hooke.LAW, hertz.LAW, hertz_stiffness.LAW)}
SCENES = {scene.name: scene for scene in wall.SCENES + pair.SCENES + oblique.SCENES}
TANGENTIAL_LAWS = {law.name: law for law in (tangential_history.LAW,)}  # LIGGGHTS' `tangential <name>`
DEFAULT_LAW = "hooke/stiffness"  # a config group without `model`
# spellings of earlier versions (config `model`, plan and cases.csv `model` values)
OLD_SPELLINGS = {"hooke_stiffness": "hooke/stiffness", "hertz_stiffness": "hertz/stiffness"}


def law_named(name, where="model"):
    """The law called ``name``; :class:`LawInputError` naming the valid names (and the new spelling of an old one)."""
    if name in LAWS:
        return LAWS[name]
    if name in OLD_SPELLINGS:
        raise LawInputError(f"{where} = {name!r} is the old spelling: write {OLD_SPELLINGS[name]!r} "
                            "(LIGGGHTS' own model name)")
    raise LawInputError(f"{where} = {name!r}: valid are {', '.join(LAWS)}")


def scene_named(name, where="scene"):
    if name in SCENES:
        return SCENES[name]
    raise LawInputError(f"{where} = {name!r}: valid are {', '.join(SCENES)}")


def scene_serving(kind, tangential=False):
    """The scene that stands for a deck's contact of ``kind`` (one of ``base.CONTACT_KINDS``), with friction
    (``tangential``) or its normal part only; :class:`LawInputError` if no scene serves it."""
    for scene in SCENES.values():
        if kind in scene.serves and scene.tangential == bool(tangential):
            return scene
    what = "with friction" if tangential else "normal"
    raise LawInputError(f"no scene serves a {kind} contact ({what}); kinds served: "
                        f"{sorted({k for s in SCENES.values() for k in s.serves})}")


def scene_columns():
    """Every plannable scene's own plan columns (its config keys), in registry order, each once."""
    return list(dict.fromkeys(k for scene in SCENES.values() if scene.plannable for k in scene.keys))


def law_columns():
    """Every law's plan columns, in registry order, each once."""
    return list(dict.fromkeys(c for law in LAWS.values() for c in law.columns + law.force_columns))


def tangential_named(name, where="tangential"):
    """The tangential law called ``name``; :class:`LawInputError` naming the valid names."""
    if name in TANGENTIAL_LAWS:
        return TANGENTIAL_LAWS[name]
    raise LawInputError(f"{where} = {name!r}: valid are {', '.join(TANGENTIAL_LAWS)}")
