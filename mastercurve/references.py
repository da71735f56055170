"""References for every planned case: the NumPy replica of LIGGGHTS and the exact solution.

For the Hertz models (plan column ``model``) the replica runs LIGGGHTS' scheme
with the Hertz force of :mod:`mastercurve.physics.hertz`, and the "exact"
columns hold the accurate RK4 solution (:mod:`mastercurve.physics.accurate`,
``REFERENCE_STEPS_PER_CONTACT`` steps per Hertz contact time: converged to
< 1e-6 in e, see ``tests/unit/test_hertz.py``); ``e_exact_no_gravity`` is the
same without gravity.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .physics.accurate import accurate_rebound
from .physics.hertz import REFERENCE_STEPS_PER_CONTACT, hertz_stiffness_wall_force, hertz_wall_force
from .physics.integrator import liggghts_verlet, restitution_from_frame
from .physics.laws import HertzDamped
from .physics.linear import exact_rebound, restitution_no_gravity

HERTZ_FORCES = {"hertz": hertz_wall_force, "hertz_stiffness": hertz_stiffness_wall_force}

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
    model = plan["model"].fillna("hooke_stiffness") if "model" in plan else pd.Series("hooke_stiffness", plan.index)
    hertz = model.isin(list(HERTZ_FORCES)).to_numpy()
    parts = [hertz_references(plan[hertz], g)] if hertz.any() else []
    for (limit_force, scene), part in plan[model == "hooke_stiffness"].groupby(["limit_force", "scene"], sort=True):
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


def hertz_references(part, g, steps_per_contact=REFERENCE_STEPS_PER_CONTACT):
    """References of the Hertz plan rows ``part`` (``REFERENCE_COLUMNS``).

    The replica runs each model's LIGGGHTS force; the RK4 reference runs every
    case twice in one vectorised call, with gravity ``g`` and without.
    """
    return hertz_replica(part, g).merge(hertz_exact(part, g, steps_per_contact), on="case_id",
                                        validate="one_to_one")[REFERENCE_COLUMNS]


def hertz_replica(part, g):
    """LIGGGHTS' scheme replayed on the Hertz plan rows ``part``: ``case_id, e_numpy, z_numpy, vz_numpy``."""
    out = []
    for (limit_force, model), rows in part.groupby(["limit_force", "model"], sort=True):
        final = liggghts_verlet(rows["mass"], rows["radius"], rows["p1"], rows["p2"], rows["z0"], rows["vz0"],
                                rows["dt"], rows["n_steps"], gravity_m_per_s2=g, limit_force=bool(limit_force),
                                replay=True, normal_force=HERTZ_FORCES[model])
        e_numpy, _ = restitution_from_frame(final.z_m, final.vz_m_per_s, rows["radius"].to_numpy(),
                                            rows["h0"].to_numpy(), g)
        out.append(pd.DataFrame({"case_id": rows["case_id"].to_numpy(), "e_numpy": e_numpy, "z_numpy": final.z_m,
                                 "vz_numpy": final.vz_m_per_s}))
    return pd.concat(out, ignore_index=True)


def hertz_exact(part, g, steps_per_contact=REFERENCE_STEPS_PER_CONTACT):
    """RK4 reference of the Hertz plan rows ``part``, with gravity ``g`` and without (one vectorised call)."""
    out = []
    for limit_force, rows in part.groupby("limit_force", sort=True):
        n = len(rows)
        law = HertzDamped.of(np.tile(rows["k_hertz"], 2), np.tile(rows["damping_hertz"], 2),
                             np.tile(rows["damping_exponent"], 2), 2 * n)
        m, v0, tc = (np.tile(rows[c].to_numpy(float), 2) for c in ("mass", "impact_speed", "t_contact"))
        gravity = np.repeat([g, 0.0], n)
        ref = accurate_rebound(m, law, v0, tc / steps_per_contact, contact_time_s=tc, gravity_m_per_s2=gravity,
                               limit_force=bool(limit_force))
        out.append(pd.DataFrame({
            "case_id": rows["case_id"].to_numpy(),
            "e_exact": ref.e[:n],
            "e_exact_no_gravity": ref.e[n:],
            "exact_leaves": ref.leaves[:n],
            "t_end_exact": ref.t_end_s[:n],
            "overlap_max_over_radius": ref.overlap_max_m[:n] / rows["radius"].to_numpy(),
        }))
    return pd.concat(out, ignore_index=True)
