"""Join the plan, LIGGGHTS' final states and the references into ``results/cases.csv``."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..models import SCENES, law_columns, scene_columns

# Columns of results/cases.csv (a contract: docs/method.md, tests and other rules rely on them).
CONTRACT_COLUMNS = [
    "case_id", "group", "scene", "kappa", "rho", "diameter", "eta", "h0", "Pi", "limit_force",
    "dt", "steps_per_contact", "n_steps", "t_contact", "t_end_exact",
    "e_liggghts", "e_numpy", "e_exact", "e_exact_no_gravity",
    "status", "reason", "overlap_max_over_radius", "z_liggghts", "vz_liggghts", "batch",
    # the Hertz laws' columns (docs/hertz.md), appended so the columns above keep their places
    "model", "impact_speed", "youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall",
    "e_requested", "kn_hertz", "gamman_hertz", "k_hertz", "damping_hertz", "damping_exponent", "Pi_hertz",
]


def case_columns():
    """``CONTRACT_COLUMNS``, then every other column a law or a plannable scene of the registry owns.

    A new law or scene only appends (the scene ``head_on`` appends its partner's ``rho_j``, ``diameter_j``).
    """
    return CONTRACT_COLUMNS + [c for c in law_columns() + scene_columns() if c not in CONTRACT_COLUMNS]


CASE_COLUMNS = case_columns()  # with the laws of the registry as shipped
OVERLAP_LIMIT = 1.0  # peak overlap / radius beyond which the plane wall flips its normal


def classify(e_liggghts, z_liggghts, in_contact, overlap_max_over_radius, exact_leaves, t_end_exact):
    """Status (``ok``, ``stuck``, ``invalid``) and reason of each case.

    * ``invalid``: the exact peak overlap exceeds the radius (LIGGGHTS' plane
      wall measures the gap from the centre, so once the centre crosses the
      plane the normal flips and the sphere is pushed through), or LIGGGHTS
      left the sphere below the plane.
    * ``stuck``: LIGGGHTS still has the sphere in contact at the end of the
      run; ``e = 0``.  The reason says when the exact solution disagrees.
    * ``ok``: the sphere left the wall.
    """
    n = len(e_liggghts)
    status = np.full(n, "ok", dtype=object)
    reason = np.full(n, "", dtype=object)
    stuck = np.asarray(in_contact)
    status[stuck] = "stuck"
    for i in np.flatnonzero(stuck & np.asarray(exact_leaves)):
        reason[i] = f"still in contact at the end of the run; the exact contact ends at {t_end_exact[i]:.4g} s"
    for i in np.flatnonzero(~stuck & ~np.asarray(exact_leaves)):
        reason[i] = "left the wall; the exact solution stays in contact (stuck)"
    deep = np.asarray(overlap_max_over_radius) > OVERLAP_LIMIT
    for i in np.flatnonzero(deep):
        status[i] = "invalid"
        reason[i] = (f"peak overlap {overlap_max_over_radius[i]:.3g} radii > 1: the centre crosses the wall plane, "
                     "where LIGGGHTS' zplane wall flips its normal")
    below = np.asarray(z_liggghts) < 0.0
    for i in np.flatnonzero(below & ~deep):
        status[i] = "invalid"
        reason[i] = "LIGGGHTS left the sphere's centre below the wall plane (through the wall)"
    return status, reason


def assemble_cases(plan, states, references):
    """The rows of ``results/cases.csv``: one per case, ``CASE_COLUMNS``, sorted by ``case_id``.

    Raises ValueError if a planned case has no LIGGGHTS state or reference.
    """
    for name, table in (("LIGGGHTS states", states), ("references", references)):
        missing = np.setdiff1d(plan["case_id"], table["case_id"])
        if missing.size:
            raise ValueError(f"{name} lack {missing.size} planned case(s), first case_id {int(missing[0])}")
    cases = plan.merge(states, on="case_id", validate="one_to_one").merge(references, on="case_id",
                                                                         validate="one_to_one")
    e = np.full(len(cases), np.nan)
    in_contact = np.zeros(len(cases), dtype=bool)
    for name, rows in cases.groupby("scene", sort=False):
        sel = (cases["scene"] == name).to_numpy()
        obs = SCENES[name].observables(rows, rows)  # the merged rows hold LIGGGHTS' final state (z, vz)
        e[sel], in_contact[sel] = obs["e"], obs["in_contact"]
    cases["e_liggghts"] = e
    cases["z_liggghts"] = cases["z"]
    cases["vz_liggghts"] = cases["vz"]
    cases["status"], cases["reason"] = classify(e, cases["z"].to_numpy(), in_contact,
                                                cases["overlap_max_over_radius"].to_numpy(),
                                                cases["exact_leaves"].to_numpy(), cases["t_end_exact"].to_numpy())
    return cases.sort_values("case_id", ignore_index=True)[case_columns()]


def read_cases(path):
    """``results/cases.csv`` as a DataFrame (reason as empty strings, not NaN)."""
    cases = pd.read_csv(path)
    cases["reason"] = cases["reason"].astype(object).fillna("")
    return cases
