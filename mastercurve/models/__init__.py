"""The registries: LIGGGHTS' contact model slots and the scenes, one module each.

A contact is one model per slot (:mod:`mastercurve.models.slots`: ``normal``,
``tangential``, ``cohesion``, ``rolling_friction``, each a package of this one
with a module per model).  ``LAWS`` is the normal slot: LIGGGHTS' own model
name -> :class:`~mastercurve.models.base.ContactLaw`; ``TANGENTIAL_LAWS`` the
tangential slot (``history`` -> :class:`~mastercurve.models.base.TangentialLaw`);
``SCENES`` maps a scene name to its :class:`~mastercurve.models.base.Scene`.
The contracts are written out in :mod:`mastercurve.models.base`.  Adding a
model is one module in its slot's package, one entry in that package's
``MODELS``, one deck fragment in ``liggghts_templates/`` and one branch of
the config schema.
"""

from __future__ import annotations

from . import cohesion_scenes, oblique, pair, rolling, wall
from .base import ContactLaw, LawInputError, Scene, TangentialLaw  # noqa: F401 (the contracts)
from .slots import SLOTS, Slot, slot_of_keyword  # noqa: F401 (the slots)

LAWS = SLOTS["normal"].models
TANGENTIAL_LAWS = SLOTS["tangential"].models  # LIGGGHTS' `tangential <name>`
SCENES = {scene.name: scene for scene in wall.SCENES + pair.SCENES + oblique.SCENES + rolling.SCENES
          + cohesion_scenes.SCENES}
ROLLING_LAWS = SLOTS["rolling_friction"].models  # LIGGGHTS' `rolling_friction <name>`
REPLICA_3D_LAWS = tuple(name for name, law in LAWS.items() if law.replica_3d is not None)  # 3-D replica's laws
DEFAULT_LAW = "hooke/stiffness"  # a config group without `model`
DEFAULT_SCENE = "contact"  # a config group without `scene`
FITTED_SCENES = tuple(name for name, scene in SCENES.items() if scene.fitted)  # the scenes of the master-curve fit
# config key of a group -> the scene it adds (full_drop: the whole drop beside the contact)
COMPANION_SCENES = {scene.companion_key: scene for scene in SCENES.values() if scene.companion_key}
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


def replica_kernel(name, where="model"):
    """The 3-D replica's :class:`~mastercurve.physics.verlet3d.NormalKernel` of the normal law ``name``;
    :class:`LawInputError` naming the laws the replica follows otherwise."""
    law = law_named(name, where)
    if law.replica_3d is None:
        raise LawInputError(f"{where} = {name!r}: the 3-D replica follows {', '.join(REPLICA_3D_LAWS)}")
    return law.replica_3d.kernel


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
