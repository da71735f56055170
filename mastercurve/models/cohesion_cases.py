"""Cohesive contacts as plan rows, and their NumPy replicas: one sphere on the plane ``z = 0`` (1-D replica,
:func:`wall_replica`) and two spheres head-on (3-D replica, :func:`pair_replica`).

A row names the normal law (``model``, a key of ``LAWS``) and the cohesion model (``cohesion``, a key of the
cohesion slot) with their keys (plan columns), the sphere (``rho``, ``diameter``; a pair also ``rho_j``,
``diameter_j``), the start (``impact_speed`` towards the contact, ``gap0`` the start gap), ``gravity`` (wall
only), ``dt``, ``n_steps`` and ``limit_force``.  :func:`prepared` adds ``mass``, ``radius`` (the sphere's, or the
pair's ``m*``, ``R*`` for the normal law) and the normal law's derived columns.  The decks of the same rows are
rendered by :mod:`mastercurve.io.cohesion_run`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..physics import verlet3d
from ..physics.cohesion import Cohesion3D, WallCohesion1D
from ..physics.effective import effective_mass_kg, effective_radius_m
from ..physics.integrator import liggghts_verlet
from ..physics.linear import sphere_mass_kg
from .slots import SLOTS
from .base import LawInputError, column
from .cohesion import MODELS as COHESION_MODELS

LAWS = SLOTS["normal"].models  # the normal slot (models.LAWS), read from the slots: no import cycle with models


def prepared(rows, pair=False):
    """The rows with ``mass`` and ``radius`` (pair: ``m*``, ``R*``) and their normal law's derived columns."""
    rows = pd.DataFrame(rows).reset_index(drop=True).copy()
    for name in ("model", "cohesion"):
        values = rows[name].unique()
        if len(values) != 1:
            raise LawInputError(f"{name}: one per call, got {values.tolist()}")
    law = LAWS[rows["model"].iat[0]]
    COHESION_MODELS[rows["cohesion"].iat[0]].validate(rows)
    m_i = sphere_mass_kg(column(rows, "rho"), column(rows, "diameter"))
    if pair:
        m_j = sphere_mass_kg(column(rows, "rho_j"), column(rows, "diameter_j"))
        rows["mass"] = effective_mass_kg(m_i, m_j)
        rows["radius"] = effective_radius_m(0.5 * column(rows, "diameter"), 0.5 * column(rows, "diameter_j"))
    else:
        rows["mass"], rows["radius"] = m_i, 0.5 * column(rows, "diameter")
    return law.derive(rows)


def cohesion_law(rows):
    """The cohesion model of the rows (one)."""
    return COHESION_MODELS[rows["cohesion"].iat[0]]


def wall_replica(rows, replay=True, track_separation=False):
    """Final ``(z, vz, bridge)`` of each wall row from the 1-D replica (``liggghts_verlet`` with the cohesion
    model's composition point), and ``left_wall`` with ``track_separation`` (the first contact ended at some
    step, :class:`~mastercurve.physics.integrator.FinalState`).  ``rows``: :func:`prepared` rows."""
    law, coh_law = LAWS[rows["model"].iat[0]], cohesion_law(rows)
    p1, p2 = (column(rows, c) for c in law.force_columns)
    coh = WallCohesion1D(coh_law.kernel, coh_law.params(rows))
    r = column(rows, "radius")
    st = liggghts_verlet(column(rows, "mass"), r, p1, p2, r + column(rows, "gap0"), -column(rows, "impact_speed"),
                         column(rows, "dt"), rows["n_steps"].to_numpy(dtype=np.int64),
                         gravity_m_per_s2=float(rows["gravity"].iat[0]), limit_force=bool(rows["limit_force"].iat[0]),
                         replay=replay, normal_force=law.liggghts_force, cohesion=coh,
                         track_separation=track_separation)
    out = pd.DataFrame({"z": st.z_m, "vz": st.vz_m_per_s, "bridge": coh.bridge})
    return out.assign(left_wall=st.left_wall) if track_separation else out


def material_3d(rows, wall=False):
    """The 3-D replica's ``MaterialCoefficients`` of the rows (normal laws with a ``Replica3D``: hooke, hertz),
    with their ``friction`` (0 without the column) and the cohesion model riding on it."""
    law = LAWS[rows["model"].iat[0]]
    if law.replica_3d is None:
        raise LawInputError(f"model {law.name}: the 3-D replica follows "
                            f"{[n for n, l in LAWS.items() if l.replica_3d is not None]} only")
    cv = column(rows, "characteristic_velocity") if "characteristic_velocity" in rows else 1.0
    mat = verlet3d.material_coefficients(law.replica_3d.kernel, column(rows, "youngs_modulus"),
                                         column(rows, "poisson_ratio"), column(rows, "youngs_modulus_wall"),
                                         column(rows, "poisson_ratio_wall"), column(rows, "e_requested"),
                                         column(rows, "friction") if "friction" in rows else np.zeros(len(rows)),
                                         char_vel_m_per_s=cv,
                                         limit_force=rows["limit_force"].astype(bool).to_numpy())
    coh_law = cohesion_law(rows)
    return mat._replace(cohesion=Cohesion3D(coh_law.kernel, coh_law.params(rows)))


def pair_replica(rows):
    """Final ``(x_i, vx_i, x_j, vx_j)`` of each head-on pair from the 3-D replica.  Sphere i at ``x = 0``
    moves at ``impact_speed`` towards sphere j at rest at ``x = R_i + R_j + gap0``."""
    mat = material_3d(rows)
    ri, rj = 0.5 * column(rows, "diameter"), 0.5 * column(rows, "diameter_j")
    mi = sphere_mass_kg(column(rows, "rho"), column(rows, "diameter"))
    mj = sphere_mass_kg(column(rows, "rho_j"), column(rows, "diameter_j"))
    # sphere_impact's x components on the line of centres (the same doubles, about two thirds of its cost)
    xi, vxi, xj, vxj = verlet3d.head_on_impact(mat, ri, mi, 0.0, column(rows, "impact_speed"), rj, mj,
                                               ri + rj + column(rows, "gap0"), 0.0, column(rows, "dt"),
                                               rows["n_steps"].to_numpy(dtype=np.int64))
    return pd.DataFrame({"x_i": xi, "vx_i": vxi, "x_j": xj, "vx_j": vxj})


def wall_friction_replica(rows):
    """Final ``(x, z, vx, vz, omegay)`` of oblique wall rows (``tangential_speed``, ``friction``) from the 3-D
    replica: ``tangential history`` with the cohesion force in ``Fn`` of the Coulomb cap only with
    ``tangential_reduce on``."""
    mat = material_3d(rows)
    n = len(rows)
    r = 0.5 * column(rows, "diameter")
    m = sphere_mass_kg(column(rows, "rho"), column(rows, "diameter"))
    x0 = np.zeros((n, 3))
    x0[:, 2] = r + column(rows, "gap0")
    v0 = np.zeros((n, 3))
    v0[:, 0], v0[:, 2] = column(rows, "tangential_speed"), -column(rows, "impact_speed")
    st = verlet3d.wall_impact(mat, r, m, x0, v0, np.zeros((n, 3)), column(rows, "dt"),
                              rows["n_steps"].to_numpy(dtype=np.int64), gravity_m_per_s2=float(rows["gravity"].iat[0]))
    return pd.DataFrame({"x": st.x_m[:, 0], "z": st.x_m[:, 2], "vx": st.v_m_per_s[:, 0], "vz": st.v_m_per_s[:, 2],
                         "omegay": st.omega_rad_per_s[:, 1]})
