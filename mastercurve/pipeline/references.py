"""References for every planned case: the NumPy replica of LIGGGHTS and the law's reference rebound.

Per contact law (:data:`mastercurve.models.LAWS`) and scene: the scene's
replica runs LIGGGHTS' scheme with the law's own force, operation for
operation (:func:`~mastercurve.physics.integrator.liggghts_verlet`), and the "exact"
columns hold the law's reference: the closed form where there is one, else the
accurate RK4 (converged to < 1e-6 in e, ``tests/unit/test_laws.py``);
``e_exact_no_gravity`` is the law's e without gravity.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..models import LAWS, SCENES

REFERENCE_COLUMNS = ["case_id", "e_numpy", "z_numpy", "vz_numpy", "e_exact", "e_exact_no_gravity",
                     "exact_leaves", "t_end_exact", "overlap_max_over_radius"]


def compute_references(plan):
    """Reference values of every case of ``plan``, all cases of a law and scene at once.

    Returns a DataFrame with ``REFERENCE_COLUMNS``, sorted by ``case_id``: the
    NumPy replica's final state and e (same scheme, dt and steps as the
    LIGGGHTS run; for scenes that jump the free flight the frame just after
    separation), the reference e with gravity during contact (contact-end
    criterion of the case's ``limit_force``), its contact end and peak overlap
    over the radius, and the reference e without gravity.
    """
    parts = []
    for (model, g, limit_force, scene_name), part in plan.groupby(["model", "gravity", "limit_force", "scene"],
                                                                   sort=True):
        law, g = LAWS[model], float(g)
        e_numpy, final = replica_rebound(part)
        ref = law.reference(part, g)
        parts.append(pd.DataFrame({
            "case_id": part["case_id"].to_numpy(),
            "e_numpy": e_numpy,
            "z_numpy": final["z"].to_numpy(),
            "vz_numpy": final["vz"].to_numpy(),
            "e_exact": ref.e,
            "e_exact_no_gravity": np.asarray(law.e_no_gravity(part), dtype=float),
            "exact_leaves": ref.leaves,
            "t_end_exact": ref.t_end_s,
            "overlap_max_over_radius": ref.overlap_max_m / part["radius"].to_numpy(),
        }))
    refs = pd.concat(parts, ignore_index=True).sort_values("case_id", ignore_index=True)
    return refs[REFERENCE_COLUMNS]


def replica_rebound(part):
    """``(e, final state)`` of LIGGGHTS' scheme, replayed by the scene's NumPy replica, for plan rows of one
    scene (the law's force, the scene's start state and observable)."""
    scenes = part["scene"].unique()
    if len(scenes) != 1:
        raise ValueError("replica_rebound takes the rows of one scene")
    scene = SCENES[scenes[0]]
    final = scene.replica(part)
    return scene.observables(part, final)["e"], final
