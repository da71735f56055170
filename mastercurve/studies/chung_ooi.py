"""Chung & Ooi's (2011) impact-level benchmark tests 4, 5 and 6 on LIGGGHTS, its replica and the theory.

The flow, one function per arrow (``workflow/rules/oblique.smk``):

    config/chung_ooi_2011.yaml -> plan_impacts -> plan (one row per case, segments, batches)
    plan -> io.batch.simulate_batch per batch (LIGGGHTS) -> states
    plan -> replicate (the scene's NumPy replica, bit for bit) -> replica states
    plan + states + replica -> impact_table -> results/oblique.csv

Every case is a row of the registry's scene ``oblique_wall``
(:mod:`mastercurve.models.oblique`) with the normal law ``run.model`` and the
tangential law ``run.tangential``; nothing here names a law or a scene's
physics.  The tests (values and sources in the config):

* test 4: constant speed, incidence 5-85 deg, no spin (``e_t``, rebound spin and
  rebound angle against the incidence angle);
* test 5: constant normal speed, tangential speed varied (normalised axes
  ``psi_in = u_0 / (mu v_n0)`` against ``psi_out = u' / (mu v_n')`` and
  ``R (omega' - omega_0) / (mu v_n0)``);
* test 6: spin only (no centre tangential speed; ``omega_0 = v_n0 tan(theta) / R``,
  so the contact point slips at ``u_0 = -v_n0 tan(theta)``), the same axes.

Each runs under each ``run.settings`` entry (LIGGGHTS' switches).  The theory
is the rigid-body limit with Coulomb friction at the run's own ``e_n``
(:func:`mastercurve.models.oblique.theory`); the sliding threshold angles are
the rigid one (eq 5 of :mod:`mastercurve.physics.sliding`) and LIGGGHTS' own (eq 7).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import yaml

from ..models import SCENES, law_named, tangential_named
from ..physics.linear import sphere_mass_kg
from ..physics.sliding import liggghts_sliding_threshold_angle, sliding_threshold_angle
from ..physics.verlet3d import RIGID_WALL_YOUNGS_PA
from ..pipeline.plan import RUN_EXTRA_STEPS, _batches
from .. import models

SCENE = "oblique_wall"
QUANTITIES = ("e_t", "spin", "rebound_angle", "rebound_angle_centre", "psi_out", "spin_change")
STATE_COLUMNS = SCENES[SCENE].state_columns


def load_config(path):
    """The Chung & Ooi config (``config/chung_ooi_2011.yaml``) as a dict."""
    with open(path) as f:
        return yaml.safe_load(f)


def _angles(spec):
    return np.arange(spec["start"], spec["stop"] + 0.5 * spec["step"], spec["step"], dtype=float)


def _material(config, test, name):
    mat = config["tests"][test]["materials"][name]
    return {"youngs_modulus": float(mat["youngs_Pa"]), "poisson_ratio": float(mat["poisson"]),
            "rho": float(mat["density_kg_per_m3"])}


def test_cases(config):
    """Rows ``(test, material, incidence_deg, radius, normal_speed, tangential_speed, spin, e, friction, ...)``."""
    tests, run = config["tests"], config["run"]
    rows = []
    t4 = tests[4]
    for name in t4["materials"]:
        for a in _angles(run["test4"]["incidence_deg"]):
            rad = np.radians(a)
            rows.append(dict(test=4, material=name, incidence_deg=a, radius=float(t4["radius_m"]),
                             normal_speed=t4["speed_m_per_s"] * np.cos(rad),
                             tangential_speed=t4["speed_m_per_s"] * np.sin(rad), spin=0.0,
                             e_requested=float(t4["restitution"]), friction=float(t4["friction"]),
                             **_material(config, 4, name)))
    t5 = tests[5]
    for name in t5["materials"]:
        for vt in t5["tangential_speed_m_per_s"]:
            vn = float(t5["normal_speed_m_per_s"])
            rows.append(dict(test=5, material=name, incidence_deg=np.degrees(np.arctan2(vt, vn)),
                             radius=float(t5["radius_m"]), normal_speed=vn, tangential_speed=float(vt), spin=0.0,
                             e_requested=float(t5["restitution"]), friction=float(t5["friction"]),
                             **_material(config, 5, name)))
    t6, r6 = tests[6], run["test6"]
    for a in _angles(r6["incidence_deg"]):
        vn, r = float(t6["normal_speed_m_per_s"]), float(t6["radius_m"])
        rows.append(dict(test=6, material=r6["material"], incidence_deg=a, radius=r, normal_speed=vn,
                         tangential_speed=0.0, spin=vn * np.tan(np.radians(a)) / r,
                         e_requested=float(t6["restitution"]), friction=float(t6["friction"]),
                         **_material(config, r6["material_from_test"], r6["material"])))
    return pd.DataFrame(rows)


def plan_impacts(config, steps_per_contact=None):
    """The plan: one row per (test case, setting), one segment per (test, material, setting), batches.

    ``dt`` of a segment is the normal law's ``t_contact`` at its fastest normal
    speed over ``steps_per_contact``; it runs ``RUN_FACTOR`` contact times of its
    slowest case (the scene's ``t_run``) plus ``RUN_EXTRA_STEPS``.
    """
    run = config["run"]
    law, tangential, scene = law_named(run["model"], "run.model"), tangential_named(run["tangential"]), SCENES[SCENE]
    n_per_contact = float(steps_per_contact or run["steps_per_contact"])
    base = test_cases(config)
    parts = []
    for setting, switches in run["settings"].items():
        part = base.assign(setting=setting, tangential_damping=bool(switches["tangential_damping"]),
                           limit_force=bool(switches["limit_force"]), kt_to_kn=False)
        parts.append(part)
    cases = pd.concat(parts, ignore_index=True)
    cases["scene"], cases["model"], cases["tangential"] = SCENE, law.name, tangential.name
    cases["diameter"] = 2.0 * cases["radius"]
    cases["mass"] = sphere_mass_kg(cases["rho"].to_numpy(), cases["diameter"].to_numpy())
    cases["poisson_ratio_wall"] = cases["poisson_ratio"]
    cases["youngs_modulus_wall"] = RIGID_WALL_YOUNGS_PA
    cases["characteristic_velocity"] = cases["normal_speed"]  # used by model hooke only
    cases["impact_speed"] = cases["normal_speed"]  # the normal problem's speed (the law's t_contact)
    cases["gravity"] = 0.0
    cases = law.derive(cases)
    tangential.validate(cases)
    cases["group"] = ("test" + cases["test"].astype(str) + "/" + cases["material"] + "/" + cases["setting"])
    cases["case_id"] = np.arange(len(cases), dtype=np.int64)
    cases["segment"] = pd.factorize(cases["group"])[0]
    cases["sphere"] = cases.groupby("segment").cumcount() + 1
    if cases["sphere"].max() > 64:
        raise ValueError("a group of more than 64 cases: split it (peratomtypepair tables grow as n^2)")
    cases["dt"] = cases.groupby("segment")["t_contact"].transform("min") / n_per_contact
    cases["steps_per_contact"] = cases["t_contact"] / cases["dt"]
    for column, values in scene.start(cases, None, 0.0).items():
        cases[column] = values
    steps = np.ceil(cases["t_run"] / cases["dt"]).astype(np.int64) + RUN_EXTRA_STEPS
    cases["n_steps"] = steps.groupby(cases["segment"]).transform("max")
    cases["batch"] = _batches(cases, batch_size=10 ** 9, min_batches=int(run.get("batches", 2)))
    return cases


def replicate(plan):
    """The scene's replica of every case: final state and diagnostics, by ``case_id``."""
    parts = []
    for (scene_name, name), rows in plan.groupby(["scene", "tangential"], sort=False):
        parts.append(SCENES[scene_name].replica(rows, models.TANGENTIAL_LAWS[name]))
    return pd.concat(parts, ignore_index=True).sort_values("case_id", ignore_index=True)


def impact_table(plan, states, replica):
    """One row per case: the test, its start, LIGGGHTS', the replica's and the theory's rebound, status.

    ``status``: ``ok`` (left the plane; replica equal to LIGGGHTS bit for bit
    in every dumped column), ``replica differs``, or ``in contact at the end``.
    """
    scene = SCENES[SCENE]
    tangential = models.TANGENTIAL_LAWS[plan["tangential"].iloc[0]]
    plan = plan.sort_values("case_id", ignore_index=True)
    lig = states.set_index("case_id").loc[plan["case_id"]].reset_index()
    rep = replica.set_index("case_id").loc[plan["case_id"]].reset_index()
    obs_l, obs_r = scene.observables(plan, lig), scene.observables(plan, rep)
    theo = scene.theory(plan, obs_l)
    identical = np.all([lig[c].to_numpy() == rep[c].to_numpy() for c in STATE_COLUMNS], axis=0)
    u0 = plan["vx0"] - plan["radius"] * plan["wy0"]
    table = pd.DataFrame({
        "case_id": plan["case_id"], "test": plan["test"], "material": plan["material"], "setting": plan["setting"],
        "tangential_damping": plan["tangential_damping"], "limit_force": plan["limit_force"],
        "incidence_deg": plan["incidence_deg"], "normal_speed": -plan["vz0"], "tangential_speed": plan["vx0"],
        "spin0": plan["wy0"], "psi_in": u0 / (plan["friction"] * -plan["vz0"]), "radius": plan["radius"],
        "friction": plan["friction"], "e_requested": plan["e_requested"], "dt": plan["dt"],
        "steps_per_contact": plan["steps_per_contact"], "n_steps": plan["n_steps"],
        "e_n_liggghts": obs_l["e_n"], "e_n_replica": obs_r["e_n"]})
    for q in QUANTITIES:
        table[f"{q}_liggghts"], table[f"{q}_replica"], table[f"{q}_theory"] = obs_l[q], obs_r[q], theo[q]
    table["sliding_theory"] = theo["sliding"]
    table["slides_throughout"] = (rep["slip_steps"] == rep["contact_steps"]).to_numpy()
    table["contact_steps"] = rep["contact_steps"].to_numpy()
    table["threshold_rigid_deg"] = np.degrees(sliding_threshold_angle(plan["friction"], plan["e_requested"]))
    table["threshold_liggghts_deg"] = np.degrees(liggghts_sliding_threshold_angle(
        plan["friction"], tangential.kt_over_kn(plan), plan["e_requested"]))
    table["replica_identical"] = identical
    status = np.where(identical, "ok", "replica differs")
    table["status"] = np.where(obs_l["left"], status, "in contact at the end")
    return table
