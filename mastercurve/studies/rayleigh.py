"""What error in e does a time step of 10 %, 20 % or 40 % of the Rayleigh time give?

DEM users choose ``dt`` as a fraction of the Rayleigh time step
``t_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766)`` (as LIGGGHTS'
``fix check/timestep/gran`` computes it, :mod:`mastercurve.physics.timestep_criteria`).
``t_R`` is a wave-speed time of the particle; the contact lasts ``t_c``, which
grows as the impact slows and as the material softens, so a fixed fraction of
``t_R`` resolves contacts very differently.  This study runs, on the real
LIGGGHTS, every law of the registry whose deck states a Young's modulus (the
Rayleigh criterion needs one) over materials and impact speeds at those
fractions, and compares each rebound with the law's reference.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..io.batch import simulate_batch
from ..models import LAWS
from ..physics.timestep_criteria import rayleigh_time_s
from ..pipeline.cases import assemble_cases
from ..pipeline.errors import ConfigError
from ..pipeline.plan import plan_cases
from ..pipeline.references import compute_references

FRACTIONS = (0.1, 0.2, 0.4)  # of the Rayleigh time: the range DEM users commonly pick
YOUNGS_MODULI_PA = (5.0e6, 5.0e7, 5.0e8)  # soft to stiff particles; the wall is steel
IMPACT_SPEEDS_M_PER_S = (0.5, 2.0, 8.0)
MATERIAL = {"poisson_ratio": 0.3, "youngs_modulus_wall": 2.0e11, "poisson_ratio_wall": 0.3, "e": 0.5}
RHO_KG_PER_M3, DIAMETER_M = 2500.0, 2.0e-3
RECORD_COLUMNS = ["model", "fraction_rayleigh", "youngs_modulus", "impact_speed", "dt", "steps_per_contact",
                  "e_liggghts", "e_exact", "error", "expected_error", "status"]


def laws_with_youngs_modulus():
    """The laws of the registry whose deck states a Young's modulus (so the Rayleigh time is defined)."""
    return [law for law in LAWS.values() if "youngs_modulus" in law.keys]


def rayleigh_config():
    """One group per law, Young's modulus, fraction (dt fixed per group) and impact speed."""
    groups = []
    for law in laws_with_youngs_modulus():
        for y in YOUNGS_MODULI_PA:
            t_r = float(rayleigh_time_s(0.5 * DIAMETER_M, RHO_KG_PER_M3, y, MATERIAL["poisson_ratio"]))
            for f in FRACTIONS:
                for v in IMPACT_SPEEDS_M_PER_S:
                    group = dict(MATERIAL, name=f"g{len(groups)}", model=law.name, youngs_modulus=y,
                                 rho=RHO_KG_PER_M3, diameter=DIAMETER_M, impact_speed=v, timestep={"dt_s": f * t_r})
                    if "characteristic_velocity" in law.keys:  # model hooke: kn set for the speed of the impact
                        group["characteristic_velocity"] = v
                    groups.append(group)
    return {"groups": groups, "dt_bin_ratio": 1.0, "min_batches": 1, "batch_size": 10 ** 9}


def _refused(group):
    """Records of a group the planner refuses (its dt gives fewer than 8 steps per contact, or is unstable)."""
    plan = plan_cases({"groups": [dict(group, timestep={"steps_per_contact": 8})], "dt_bin_ratio": 1.0})
    dt = group["timestep"]["dt_s"]
    t_r = rayleigh_time_s(plan["radius"], plan["rho"], plan["youngs_modulus"], plan["poisson_ratio"])
    return pd.DataFrame({"model": plan["model"], "fraction_rayleigh": dt / t_r, "youngs_modulus": plan["youngs_modulus"],
                         "impact_speed": plan["impact_speed"], "dt": dt, "steps_per_contact": plan["t_contact"] / dt,
                         "e_liggghts": np.nan, "e_exact": np.nan, "error": np.nan, "expected_error": np.nan,
                         "status": "refused: dt too large (< 8 steps per contact or unstable)"})


def rayleigh_study(workdir, binary=None):
    """Records (``RECORD_COLUMNS``) of every case; all that can run, in one LIGGGHTS process."""
    config = rayleigh_config()
    runnable, refused = [], []
    for group in config["groups"]:
        try:
            plan_cases(dict(config, groups=[group]))
            runnable.append(group)
        except ConfigError:
            refused.append(_refused(group))
    plan = plan_cases(dict(config, groups=runnable))
    states = simulate_batch(plan, workdir, binary=binary, label="rayleigh study")
    cases = assemble_cases(plan, states, compute_references(plan))
    t_r = rayleigh_time_s(0.5 * cases["diameter"], cases["rho"], cases["youngs_modulus"], cases["poisson_ratio"])
    out = pd.DataFrame({
        "model": cases["model"], "fraction_rayleigh": cases["dt"] / t_r, "youngs_modulus": cases["youngs_modulus"],
        "impact_speed": cases["impact_speed"], "dt": cases["dt"], "steps_per_contact": cases["steps_per_contact"],
        "e_liggghts": cases["e_liggghts"], "e_exact": cases["e_exact"],
        "error": (cases["e_liggghts"] - cases["e_exact"]).abs(),
        "expected_error": [LAWS[m].expected_error(n) for m, n in zip(cases["model"], cases["steps_per_contact"])],
        "status": cases["status"]})
    return pd.concat([out] + refused, ignore_index=True)[RECORD_COLUMNS]


def rayleigh_summary(records):
    """Per law and fraction: the range of steps per contact and the largest error over materials and speeds."""
    out = {}
    for (model, f), rows in records.groupby(["model", records["fraction_rayleigh"].round(6)], sort=False):
        ok = rows[rows["status"] == "ok"]
        out.setdefault(model, {})[f"{100 * f:g} %"] = {
            "steps_per_contact": [float(rows["steps_per_contact"].min()), float(rows["steps_per_contact"].max())],
            "error_max": float(ok["error"].max()) if len(ok) else None,
            "error_median": float(ok["error"].median()) if len(ok) else None,
            "worst_case": ({k: float(v) for k, v in ok.loc[ok["error"].idxmax(), ["youngs_modulus", "impact_speed"]]
                            .items()} if len(ok) else None),
            "n_cases": int(len(rows)), "n_ok": int(len(ok)),
            "n_refused": int(rows["status"].str.startswith("refused").sum())}
    return out
