"""LIGGGHTS ``tangential history``: Coulomb friction with an incremental tangential spring.

``tangential_model_history.h:147-262`` (LIGGGHTS-PUBLIC 3.8.0): every step the
spring ``s += vtr dt`` is projected onto the tangent plane, ``Ft = -kt s``; if
``kt |s| > mu |Fn|`` the force is scaled to ``mu |Fn|`` and the spring reset to
``-Ft / kt`` (slip), else the dashpot ``-gammat vtr`` is added (stick, *after*
the Coulomb check); the history is zeroed when the contact ends.  ``kt`` and
``gammat`` come from the normal model (its ``Replica3D`` kernel): ``model
hooke`` ``kt = kn``, or ``0.285714286 kn`` with ``ktToKnUser on``
(``normal_model_hooke.h:271``); ``model hertz`` ``kt = 8 G* sqrt(R* delta)``
(``normal_model_hertz.h:232``); ``gammat = gamman`` or 0 with
``tangential_damping off``.  The replica of all
of it, operation for operation, is :mod:`mastercurve.physics.verlet3d`.

Config keys (plan columns of the same names):

* ``friction``: ``coefficientFriction`` of the type pair (sphere, wall);
* ``tangential_damping``: LIGGGHTS' ``tangential_damping`` (default on);
* ``kt_to_kn``: ``ktToKnUser`` (``model hooke`` only; it is a setting of the
  normal model, so it goes on the normal fragment's ``contact_settings``);
* ``limitForce`` is the normal law's ``limit_force`` (it also decides whether
  friction acts while ``Fn < 0``, behaviour (b) of ``docs/friction3d.md``).
"""

from __future__ import annotations

import numpy as np

from ...physics import verlet3d
from ..base import NON_NEGATIVE, SWITCH, LawInputError, TangentialLaw, column
from ..deckvalues import pair_table
from ..normal import MODELS as NORMAL_LAWS

# the normal laws the 3-D replica follows (those that declare a Replica3D)
NORMAL_MODELS = tuple(name for name, law in NORMAL_LAWS.items() if law.replica_3d is not None)
COLUMNS = ("friction", "tangential_damping", "kt_to_kn")


def _switch(rows, name, default):
    if name not in rows:
        return np.full(len(rows), default)
    return rows[name].fillna(default).astype(bool).to_numpy()


def deck_values(rows, n_types):
    """The friction table (sphere k - wall) and ``tangential_damping`` of a segment (shared by its spheres)."""
    td = np.unique(_switch(rows, "tangential_damping", True))
    if td.size != 1:
        raise LawInputError("spheres of a segment must share tangential_damping (one setting of the wall line)")
    return {"friction_table": pair_table(n_types, column(rows, "friction")), "tangential_damping": bool(td[0])}


def validate(rows):
    """Refuse normal models the replica does not follow, ``kt_to_kn`` on a normal model without
    ``ktToKnUser``, bad friction."""
    bad = sorted(set(rows["model"]) - set(NORMAL_MODELS))
    if bad:
        raise LawInputError(f"tangential history is verified on model {', '.join(NORMAL_MODELS)}, not {bad}")
    with_setting = [name for name in NORMAL_MODELS if "kt_to_kn" in NORMAL_LAWS[name].replica_3d.settings]
    kt = _switch(rows, "kt_to_kn", False) & ~rows["model"].isin(with_setting).to_numpy()
    if kt.any():
        raise LawInputError(f"kt_to_kn (ktToKnUser) is a setting of model {', '.join(with_setting)} only")
    first = NON_NEGATIVE.first_bad(column(rows, "friction"))
    if first is not None:
        raise LawInputError(f"friction = {first!r}: must be {NON_NEGATIVE.text}")


def replica_law(rows):
    """The replica's :class:`~mastercurve.physics.verlet3d.MaterialCoefficients` of the rows (one normal model)."""
    models = rows["model"].unique()
    if models.size != 1:
        raise LawInputError(f"one normal model per replica call, got {models.tolist()}")
    cv = rows["characteristic_velocity"].fillna(1.0) if "characteristic_velocity" in rows else 1.0
    law = NORMAL_LAWS[str(models[0])]
    if law.replica_3d is None:
        raise LawInputError(f"tangential history is verified on model {', '.join(NORMAL_MODELS)}, not {law.name!r}")
    return verlet3d.material_coefficients(law.replica_3d.kernel, column(rows, "youngs_modulus"),
                                          column(rows, "poisson_ratio"), column(rows, "youngs_modulus_wall"),
                                          column(rows, "poisson_ratio_wall"), column(rows, "e_requested"),
                                          column(rows, "friction"), char_vel_m_per_s=np.asarray(cv, dtype=float),
                                          kt_to_kn=_switch(rows, "kt_to_kn", False),
                                          tangential_damping=_switch(rows, "tangential_damping", True),
                                          limit_force=rows["limit_force"].astype(bool).to_numpy())


def kt_over_kn(rows):
    """``lambda = kt / kn`` of each row, from its normal law (``Replica3D.kt_over_kn``)."""
    out = np.full(len(rows), np.nan)
    model = rows["model"].to_numpy()
    for name in np.unique(model):
        law = NORMAL_LAWS.get(str(name))
        if law is None or law.replica_3d is None:
            raise LawInputError(f"tangential history is verified on model {', '.join(NORMAL_MODELS)}, not {name!r}")
        sel = model == name
        out[sel] = law.replica_3d.kt_over_kn(rows[sel])
    return out


LAW = TangentialLaw(
    name="history",
    summary="incremental spring capped at mu |Fn| (reset on slip), dashpot added in stick steps",
    template="contact_tangential_history.in",
    keys={"friction": NON_NEGATIVE, "tangential_damping": SWITCH, "kt_to_kn": SWITCH},
    columns=COLUMNS,
    normal_models=NORMAL_MODELS,
    deck_values=deck_values,
    validate=validate,
    replica_law=replica_law,
    kt_over_kn=kt_over_kn,
)
