"""References for every planned case: the NumPy replica of LIGGGHTS and the exact solution."""

from __future__ import annotations


import pandas as pd

from .physics.integrator import liggghts_verlet, restitution_from_frame
from .physics.linear import exact_rebound, restitution_no_gravity

REFERENCE_COLUMNS = ["case_id", "e_numpy", "z_numpy", "vz_numpy", "e_exact", "e_exact_no_gravity",
                     "exact_leaves", "t_end_exact", "overlap_max_over_radius"]


def compute_references(plan):
    """Reference values of every case of ``plan``, all cases at once.

    Returns a DataFrame with ``REFERENCE_COLUMNS``, sorted by ``case_id``: the
    NumPy replica's final state and e (same scheme, dt and steps as the
    LIGGGHTS run; for full drops the frame just after separation), the exact e with gravity during contact (contact-end
    criterion of the case's ``limit_force``), its contact end and peak overlap
    over the radius, and the exact e without gravity (Tsuji).
    """
    gravity = plan["gravity"].unique()
    if gravity.size != 1:
        raise ValueError(f"one gravity per plan, got {gravity.tolist()}")
    g = float(gravity[0])
    parts = []
    for (limit_force, scene), part in plan.groupby(["limit_force", "scene"], sort=True):
        # contact scenes: every step, the final frame is LIGGGHTS' to the last bit;
        # full drops: the long free fall is jumped over exactly, stop after separation
        final = liggghts_verlet(part["mass"], part["radius"], part["kappa"], part["eta"], part["z0"], part["vz0"],
                                part["dt"], part["n_steps"], gravity_m_per_s2=g, limit_force=bool(limit_force),
                                replay=scene == "contact")
        e_numpy, _ = restitution_from_frame(final.z_m, final.vz_m_per_s, part["radius"].to_numpy(),
                                            part["h0"].to_numpy(), g)
        exact = exact_rebound(part["mass"], part["kappa"], part["eta"], part["impact_speed"], g,
                              limit_force=bool(limit_force))
        parts.append(pd.DataFrame({
            "case_id": part["case_id"].to_numpy(),
            "e_numpy": e_numpy,
            "z_numpy": final.z_m,
            "vz_numpy": final.vz_m_per_s,
            "e_exact": exact.e,
            "e_exact_no_gravity": restitution_no_gravity(part["mass"], part["kappa"], part["eta"]),
            "exact_leaves": exact.leaves,
            "t_end_exact": exact.t_end_s,
            "overlap_max_over_radius": exact.overlap_max_m / part["radius"].to_numpy(),
        }))
    refs = pd.concat(parts, ignore_index=True).sort_values("case_id", ignore_index=True)
    return refs[REFERENCE_COLUMNS]


