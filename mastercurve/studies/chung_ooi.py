"""Chung & Ooi's (2011) impact-level benchmark tests 1-8 on LIGGGHTS, its replica and the theory.

The flow, one function per arrow (``workflow/rules/oblique.smk``):

    config/chung_ooi_2011.yaml -> plan_impacts -> plan (one row per case, segments, batches)
    plan -> io.batch.simulate_batch per batch (LIGGGHTS) -> states
    plan -> replicate (the scene's NumPy replica, bit for bit) -> replica states
    plan + states + replica -> impact_table -> results/oblique.csv

Every case is a row of one of the registry's scenes (:mod:`mastercurve.models.oblique`):
``oblique_wall`` (a sphere on the rigid plane: tests 2-6) or ``oblique_spheres``
(two free spheres: tests 1, 7, 8), with the normal law ``run.model`` and the
tangential law ``run.tangential``; nothing here names a law or a scene's
physics.  The tests (values and sources in the config):

* test 1: elastic normal impact of two identical spheres; test 2: of a sphere on
  the plane.  Contact duration, peak overlap and peak force from a time series
  dumped every ``run.series_every`` steps (the scenes' ``series``), against the
  Hertz closed forms (:func:`mastercurve.physics.hertz.hertz_elastic_impact`);
* test 3: normal impact on the plane, restitution varied: ``e_n`` against the
  requested e and against LIGGGHTS' own law converged
  (:func:`mastercurve.physics.hertz.restitution_model_hertz`: with ``limitForce
  on`` it gives less than requested);
* test 4: constant speed, incidence 5-85 deg, no spin (``e_t``, rebound spin and
  rebound angle against the incidence angle);
* test 5: constant normal speed, tangential speed varied (normalised axes
  ``psi_in = u_0 / (mu v_n0)`` against ``psi_out = u' / (mu v_n')`` and
  ``R (omega' - omega_0) / (mu v_n0)``);
* test 6: spin only (no centre tangential speed; ``omega_0 = v_n0 tan(theta) / R``,
  so the contact point slips at ``u_0 = -v_n0 tan(theta)``), the same axes;
* test 7: two identical spheres, each at ``v_n0`` towards the other, with equal
  and opposite spins ``+-(v_n0 / R) tan(theta)`` (the contact points move
  together: no slip, so spins and tangential velocities must not change);
* test 8: a small sphere at ``v_n0`` with spin only (``u_0 = -v_n0 tan(theta)``, as
  test 6) onto a large, heavy sphere at rest, the same axes.

Each runs under each ``run.settings`` entry (LIGGGHTS' switches; a test may
restrict them with ``run.tests.<n>.settings``).  The theory of the oblique
tests is the rigid-body limit with Coulomb friction at the run's own ``e_n``
(the scenes' ``theory``); the sliding threshold angles are the rigid one (eq 5
of :mod:`mastercurve.physics.sliding`) and LIGGGHTS' own (eq 7).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import yaml

from ..models import SCENES, law_named, scene_serving, tangential_named
from ..models.base import PAIR, PRIMITIVE_WALL
from ..models.oblique import pair_start
from ..physics.hertz import hertz_elastic_impact, restitution_model_hertz
from ..physics.linear import sphere_mass_kg
from ..physics.sliding import liggghts_sliding_threshold_angle, sliding_threshold_angle
from ..physics.effective import effective_youngs_modulus_Pa
from ..physics.verlet3d import RIGID_WALL_YOUNGS_PA
from ..pipeline.plan import RUN_EXTRA_STEPS, _batches
from .. import models

SCENE = scene_serving(PRIMITIVE_WALL, tangential=True).name  # tests 2-6: a sphere on a plane, with friction
PAIR_SCENE = scene_serving(PAIR, tangential=True).name  # tests 1, 7, 8: two spheres, with friction
PAIR_TESTS = (1, 7, 8)
QUANTITIES = ("e_t", "spin", "rebound_angle", "rebound_angle_centre", "psi_out", "spin_change", "v_t")
PEAKS = ("contact_time_s", "contact_time_interp_s", "overlap_max_m", "force_max_N")  # tests 1, 2 (time series)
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


def _pair(radius_i, radius_j, rho_i, rho_j, v_i, v_j, w_i, w_j):
    """Start columns of an ``oblique_spheres`` case: j below i (``n = e_z``), touching within half a step's travel
    is left to the plan (``xrel_z`` is set there from dt); velocities and spins ``(3,)``."""
    row = dict(radius_i=float(radius_i), radius_j=float(radius_j), rho_i=float(rho_i), rho_j=float(rho_j))
    for name, vec in (("v", v_i), ("w", w_i)):
        row.update({f"{name}{a}0_i": float(c) for a, c in zip("xyz", vec)})
    for name, vec in (("v", v_j), ("w", w_j)):
        row.update({f"{name}{a}0_j": float(c) for a, c in zip("xyz", vec)})
    return row


def test_cases(config, tests=None):
    """Rows ``(test, scene, material, incidence_deg, radius, normal_speed, ..., e_requested, friction, ...)``.

    ``tests``: the test numbers to include (default: all eight).
    """
    tests_cfg, run = config["tests"], config["run"]
    wanted = set(tests_cfg) if tests is None else set(tests)
    rows = []

    def wall(test, name, incidence, r, vn, vt, spin, e, mu, material_test=None):
        return dict(test=test, scene=SCENE, material=name, incidence_deg=incidence, radius=float(r),
                    normal_speed=float(vn), tangential_speed=float(vt), spin=float(spin), e_requested=float(e),
                    friction=float(mu), **_material(config, material_test or test, name))

    for test in (2, 3):
        if test in wanted:
            t = tests_cfg[test]
            restitutions = t["restitution"] if isinstance(t["restitution"], list) else [t["restitution"]]
            for name in t["materials"]:
                for e in restitutions:
                    rows.append(wall(test, name, 0.0, t["radius_m"], t["speed_m_per_s"], 0.0, 0.0, e, t["friction"]))
    if 4 in wanted:
        t4 = tests_cfg[4]
        for name in t4["materials"]:
            for a in _angles(run["test4"]["incidence_deg"]):
                rad = np.radians(a)
                rows.append(wall(4, name, a, t4["radius_m"], t4["speed_m_per_s"] * np.cos(rad),
                                 t4["speed_m_per_s"] * np.sin(rad), 0.0, t4["restitution"], t4["friction"]))
    if 5 in wanted:
        t5 = tests_cfg[5]
        for name in t5["materials"]:
            for vt in t5["tangential_speed_m_per_s"]:
                vn = float(t5["normal_speed_m_per_s"])
                rows.append(wall(5, name, np.degrees(np.arctan2(vt, vn)), t5["radius_m"], vn, vt, 0.0,
                                 t5["restitution"], t5["friction"]))
    if 6 in wanted:
        t6, r6 = tests_cfg[6], run["test6"]
        for a in _angles(r6["incidence_deg"]):
            vn, r = float(t6["normal_speed_m_per_s"]), float(t6["radius_m"])
            rows.append(wall(6, r6["material"], a, r, vn, 0.0, vn * np.tan(np.radians(a)) / r, t6["restitution"],
                             t6["friction"], material_test=r6["material_from_test"]))
    if 1 in wanted:
        t1 = tests_cfg[1]
        v, r = float(t1["speed_m_per_s"]), float(t1["radius_m"])
        for name in t1["materials"]:
            mat = _material(config, 1, name)
            rows.append(dict(test=1, scene=PAIR_SCENE, material=name, incidence_deg=0.0, e_requested=float(
                t1["restitution"]), friction=float(t1["friction"]), **mat,
                **_pair(r, r, mat["rho"], mat["rho"], (0, 0, -v), (0, 0, v), (0, 0, 0), (0, 0, 0))))
    if 7 in wanted:
        t7 = tests_cfg[7]
        v, r = float(t7["normal_speed_m_per_s"]), float(t7["radius_m"])
        for name in t7["materials"]:
            mat = _material(config, 7, name)
            for a in _angles(run["test7"]["incidence_deg"]):
                w = v / r * np.tan(np.radians(a))
                rows.append(dict(test=7, scene=PAIR_SCENE, material=name, incidence_deg=a, e_requested=float(
                    t7["restitution"]), friction=float(t7["friction"]), **mat,
                    **_pair(r, r, mat["rho"], mat["rho"], (0, 0, -v), (0, 0, v), (0, w, 0), (0, -w, 0))))
    if 8 in wanted:
        t8 = tests_cfg[8]
        v, r, big = float(t8["normal_speed_m_per_s"]), float(t8["radius_m"]), float(t8["large_radius_m"])
        for name in t8["materials"]:
            mat = _material(config, 8, name)
            for a in _angles(run["test8"]["incidence_deg"]):
                rows.append(dict(test=8, scene=PAIR_SCENE, material=name, incidence_deg=a, e_requested=float(
                    t8["restitution"]), friction=float(t8["friction"]), **mat,
                    **_pair(r, big, mat["rho"], mat["rho"] * float(t8["large_density_factor"]), (0, 0, -v), (0, 0, 0),
                            (0, v * np.tan(np.radians(a)) / r, 0), (0, 0, 0))))
    return pd.DataFrame(rows)


def _settings_of(run, test):
    names = run.get("tests", {}).get(test, {}).get("settings")
    return list(run["settings"]) if names is None else list(names)


def plan_impacts(config, steps_per_contact=None, tests=None):
    """The plan: one row per (test case, setting), one segment per (test, material, setting), batches.

    ``dt`` of a segment is the normal law's ``t_contact`` at its fastest normal
    speed over ``steps_per_contact``; it runs ``RUN_FACTOR`` contact times of its
    slowest case (the scene's ``t_run``) plus ``RUN_EXTRA_STEPS``.  Tests 1 and 2
    dump a time series every ``run.series_every`` steps.  ``tests``: the test
    numbers to plan (default: all).
    """
    run = config["run"]
    law, tangential = law_named(run["model"], "run.model"), tangential_named(run["tangential"])
    n_per_contact = float(steps_per_contact or run["steps_per_contact"])
    base = test_cases(config, tests)
    parts = []
    for setting, switches in run["settings"].items():
        part = base[[setting in _settings_of(run, t) for t in base["test"]]]
        parts.append(part.assign(setting=setting, tangential_damping=bool(switches["tangential_damping"]),
                                 limit_force=bool(switches["limit_force"]), kt_to_kn=False))
    cases = pd.concat(parts, ignore_index=True)
    cases["model"], cases["tangential"] = law.name, tangential.name
    cases["series_every"] = np.where(cases["test"].isin([1, 2]), int(run.get("series_every", 1)), 0)
    pair = (cases["scene"] == PAIR_SCENE).to_numpy()
    wall = ~pair
    # the wall scene: the sphere itself on the rigid plane
    cases.loc[wall, "diameter"] = 2.0 * cases.loc[wall, "radius"]
    cases.loc[wall, "mass"] = sphere_mass_kg(cases.loc[wall, "rho"].to_numpy(), cases.loc[wall, "diameter"].to_numpy())
    cases.loc[wall, "poisson_ratio_wall"] = cases.loc[wall, "poisson_ratio"]
    cases.loc[wall, "youngs_modulus_wall"] = RIGID_WALL_YOUNGS_PA
    if pair.any():  # the pair scene: m*, R* and the partner's material (the same as i's in tests 1, 7, 8)
        p = cases[pair]
        mi = sphere_mass_kg(p["rho_i"].to_numpy(), 2.0 * p["radius_i"].to_numpy())
        mj = sphere_mass_kg(p["rho_j"].to_numpy(), 2.0 * p["radius_j"].to_numpy())
        cases.loc[pair, "mass_i"], cases.loc[pair, "mass_j"], cases.loc[pair, "mass"] = mi, mj, mi * mj / (mi + mj)
        ri, rj = p["radius_i"].to_numpy(), p["radius_j"].to_numpy()
        cases.loc[pair, "radius"] = ri * rj / (ri + rj)
        cases.loc[pair, "diameter"] = 2.0 * cases.loc[pair, "radius"]  # R*: only for the law's Pi_hertz
        cases.loc[pair, "rho"] = p["rho_i"]
        cases.loc[pair, "poisson_ratio_wall"] = p["poisson_ratio"]
        cases.loc[pair, "youngs_modulus_wall"] = p["youngs_modulus"]
        cases.loc[pair, "normal_speed"] = pair_start(cases[pair].assign(xrel_x=0.0, xrel_y=0.0, xrel_z=-1.0))[
            "normal_speed"]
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
    if pair.any():  # j below i, the gap closed in half a step at the approach speed (as the wall scene)
        pair = (cases["scene"] == PAIR_SCENE).to_numpy()
        p = cases[pair]
        cases.loc[pair, "xrel_x"], cases.loc[pair, "xrel_y"] = 0.0, 0.0
        cases.loc[pair, "xrel_z"] = -(p["radius_i"] + p["radius_j"] + 0.5 * p["normal_speed"] * p["dt"])
    for name, rows in cases.groupby("scene"):
        for column, values in SCENES[name].start(rows, None, 0.0).items():
            cases.loc[rows.index, column] = values
    steps = np.ceil(cases["t_run"] / cases["dt"]).astype(np.int64) + RUN_EXTRA_STEPS
    cases["n_steps"] = steps.groupby(cases["segment"]).transform("max")
    cases["batch"] = _batches(cases, batch_size=10 ** 9, min_batches=int(run.get("batches", 2)))
    return cases


def replicate(plan):
    """The scene's replica of every case: final state and diagnostics, by ``case_id``."""
    parts = []
    for scene_name, rows in plan.groupby("scene", sort=False):
        parts.append(SCENES[scene_name].replica(rows))
    return pd.concat(parts, ignore_index=True).sort_values("case_id", ignore_index=True)


def _theory_of_normal(plan):
    """Test 1, 2: the Hertz peaks; every row: LIGGGHTS' own restitution converged (dt -> 0, its limitForce)."""
    y_eff = effective_youngs_modulus_Pa(plan["youngs_modulus"], plan["poisson_ratio"], plan["youngs_modulus_wall"],
                          plan["poisson_ratio_wall"])
    peaks = hertz_elastic_impact(plan["mass"], plan["radius"], y_eff, plan["normal_speed"])
    e_law = np.empty(len(plan))
    keys = plan[["e_requested", "limit_force"]].astype({"limit_force": bool})
    for (e, lf), rows in keys.groupby(["e_requested", "limit_force"]):
        e_law[keys.index.get_indexer(rows.index)] = float(restitution_model_hertz(np.array([e]), limit_force=lf)[0])
    return {"contact_time_s": peaks.contact_time_s, "contact_time_interp_s": peaks.contact_time_s,
            "overlap_max_m": peaks.overlap_max_m,
            "force_max_N": peaks.force_max_N, "e_n": e_law}


def _scene_table(plan, lig, rep, scene):
    """The table rows of one scene's cases (``plan``, ``lig``, ``rep`` aligned by ``case_id``)."""
    tangential = models.TANGENTIAL_LAWS[plan["tangential"].iloc[0]]
    obs_l, obs_r = scene.observables(plan, lig), scene.observables(plan, rep)
    theo = scene.theory(plan, obs_l)
    identical = np.all([lig[c].to_numpy() == rep[c].to_numpy() for c in scene.state_columns], axis=0)
    if scene.name == PAIR_SCENE:
        st = pair_start(plan)
        vn0, vt0, w0, u0 = st["normal_speed"], st["v_t"], st["spin"], st["slip"]
    else:
        vn0, vt0, w0 = -plan["vz0"].to_numpy(), plan["vx0"].to_numpy(), plan["wy0"].to_numpy()
        u0 = vt0 - plan["radius"].to_numpy() * w0
    normal = _theory_of_normal(plan.assign(normal_speed=vn0))
    table = pd.DataFrame({
        "case_id": plan["case_id"], "test": plan["test"], "scene": plan["scene"], "material": plan["material"],
        "setting": plan["setting"], "tangential_damping": plan["tangential_damping"],
        "limit_force": plan["limit_force"], "incidence_deg": plan["incidence_deg"], "normal_speed": vn0,
        "tangential_speed": vt0, "spin0": w0, "psi_in": u0 / (plan["friction"] * vn0), "radius": plan["radius"],
        "friction": plan["friction"], "e_requested": plan["e_requested"], "dt": plan["dt"],
        "steps_per_contact": plan["steps_per_contact"], "n_steps": plan["n_steps"],
        "e_n_liggghts": obs_l["e_n"], "e_n_replica": obs_r["e_n"], "e_n_theory": normal["e_n"]})
    for q in QUANTITIES:
        nan = np.full(len(plan), np.nan)
        table[f"{q}_liggghts"] = obs_l.get(q, nan)
        table[f"{q}_replica"] = obs_r.get(q, nan)
        table[f"{q}_theory"] = theo.get(q, nan)
    series = plan["series_every"].to_numpy() > 0 if "series_every" in plan else np.zeros(len(plan), bool)
    for q in PEAKS:
        table[f"{q}_liggghts"] = lig[q].to_numpy() if q in lig else np.nan
        table[f"{q}_replica"] = rep[q].to_numpy() if q in rep else np.nan
        table[f"{q}_theory"] = np.where(series, normal[q], np.nan)
    table["time_resolution_s"] = np.where(series, plan["dt"] * plan.get("series_every", 0), np.nan)
    table["sliding_theory"] = theo["sliding"]
    table["slides_throughout"] = (rep["slip_steps"] == rep["contact_steps"]).to_numpy()
    table["contact_steps"] = rep["contact_steps"].to_numpy()
    table["threshold_rigid_deg"] = np.degrees(sliding_threshold_angle(plan["friction"], plan["e_requested"]))
    table["threshold_liggghts_deg"] = np.degrees(liggghts_sliding_threshold_angle(
        plan["friction"], tangential.kt_over_kn(plan), plan["e_requested"]))
    peaks_equal = [(np.asarray(lig[q]) == np.asarray(rep[q])) | ~series for q in PEAKS if q in lig and q in rep]
    table["replica_identical"] = identical & np.all(peaks_equal, axis=0) if peaks_equal else identical
    status = np.where(table["replica_identical"], "ok", "replica differs")
    table["status"] = np.where(obs_l["left"], status, "in contact at the end")
    return table


def impact_table(plan, states, replica):
    """One row per case: the test, its start, LIGGGHTS', the replica's and the theory's rebound, status.

    ``status``: ``ok`` (left the contact; replica equal to LIGGGHTS bit for bit
    in every dumped column and every time-series peak), ``replica differs``, or
    ``in contact at the end``.  Columns of a quantity a test does not measure are NaN.
    """
    plan = plan.sort_values("case_id", ignore_index=True)
    parts = []
    for name, rows in plan.groupby("scene", sort=False):
        rows = rows.reset_index(drop=True)
        lig = states.set_index("case_id").loc[rows["case_id"]].reset_index()
        rep = replica.set_index("case_id").loc[rows["case_id"]].reset_index()
        parts.append(_scene_table(rows, lig, rep, SCENES[name]))
    return pd.concat(parts, ignore_index=True).sort_values("case_id", ignore_index=True)
