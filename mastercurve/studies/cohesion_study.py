"""The cohesion study of ``config/cohesion.yaml`` (``snakemake --cores 2 cohesion``; docs/cohesion.md).

Through the scenes ``cohesion_wall`` and ``cohesion_pair`` (:mod:`mastercurve.models.cohesion_scenes`):

* :func:`impacts_table` (``results/cohesion_impacts.csv``): e against the impact speed for each cohesion model
  on walls and head-on pairs, LIGGGHTS against its replica (``bit_identical``: the final state and the liquid
  left on each body to the last bit) and the DP5 reference;
* :func:`sticking_table` (``results/cohesion_sticking.csv``): the sticking speed against the cohesion energy
  density and e (hertz on a wall): the reference's (bisection on DP5), the closed-form scale ``v*`` of hertz +
  sjkr2 and LIGGGHTS' own (bisection on its runs);
* :func:`convergence_table` (``results/cohesion_convergence.csv``) and :func:`convergence_orders`: steps per
  contact against the relative error of LIGGGHTS' sticking speed, per model, and the measured order;
* :func:`master_table` (``results/cohesion_master.csv``) and :func:`collapse_table`
  (``results/cohesion_collapse.csv``): the cohesive master curve, e against ``v / v_stick`` of several
  materials, and how well it collapses (the spread of e at a fixed ``v / v_stick``).

LIGGGHTS' sticking speed at a time step (:func:`liggghts_sticking_speed`): bisection in ``log v`` on real runs of
one deck each (``dt`` fixed: the contact time at the reference's sticking speed over the steps per contact; a run
lasts :data:`STICK_RUN_CONTACTS` contact times after the approach, and :data:`STICK_RUN_REACHES` times
``reach / v`` more for a bridge), a run counting as *left* when the scene's
observables say so at its end (off the wall and moving away; a pair apart beyond its bridge's reach and
separating).  Its result is the bracket ``[stuck, left]`` of speeds LIGGGHTS was run at, relative width
``speed_rtol``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from ..io.cohesion_run import run_scene_rows
from ..models import LAWS
from ..models.cohesion import MODELS as COHESION_MODELS
from ..models.cohesion_cases import cohesion_law, prepared
from ..models.cohesion_scenes import is_pair, plan_rows, scene_of
from ..physics import cohesion as C
from ..physics.cohesion_reference import CohesiveImpact, sticking_speed
from ..physics.effective import effective_youngs_modulus_Pa

REQUIRED = ("sphere", "wall", "partner_diameter_ratio", "energy_density_J_per_m3", "capillary", "impacts", "sticking",
            "convergence", "master")
STICK_RUN_CONTACTS = 20.0  # a sticking run lasts the approach plus this many contact times
STICK_RUN_REACHES = 50.0  # plus this many times the bridge's reach over the impact speed (pairs with a bridge)
REFERENCE_RTOL = 1e-8  # DP5 tolerance of the references (e moves by 4.9e-7 from rtol 1e-8 to 1e-12, docs/cohesion.md)
REFERENCE_SPEED_RTOL = 1e-7  # relative width of the reference's bisection bracket
REFERENCE_BRACKET_M_PER_S = (1e-4, 5.0)  # the reference's bisection starts from this bracket
LIGGGHTS_SPEED_RTOL = 1e-5  # relative width of LIGGGHTS' bisection bracket (below the smallest error measured)
PARALLEL_RUNS = 4  # LIGGGHTS runs at once in the sticking-speed search
IMPACT_COLUMNS = ("case_id", "scene", "model", "cohesion", "impact_speed", "dt", "steps_per_contact", "n_steps",
                  "e_liggghts", "e_replica", "e_reference", "left_liggghts", "trapped_reference", "reach_m",
                  "gap_end_m", "liquid_i_liggghts", "liquid_j_liggghts", "liquid_i_replica", "liquid_j_replica",
                  "liquid_initial", "bit_identical", "status", "reason")


def load_config(path):
    """The study's config (``config/cohesion.yaml``), checked for its keys and model names."""
    with open(path) as f:
        config = yaml.safe_load(f) or {}
    missing = [k for k in REQUIRED if k not in config]
    if missing:
        raise ValueError(f"{path}: missing keys {missing} (see config/cohesion.yaml)")
    names = set(config["sticking"]["models"]) | set(config["master"]["models"])
    names |= {c["cohesion"] for c in config["convergence"]["cases"]}
    bad = sorted(names - set(COHESION_MODELS))
    if bad:
        raise ValueError(f"{path}: cohesion models {bad}: valid are {list(COHESION_MODELS)}")
    normals = set(config["impacts"]["wall"]["normal_models"]) | set(config["impacts"]["pair"]["normal_models"])
    bad = sorted(normals - set(LAWS))
    if bad:
        raise ValueError(f"{path}: normal models {bad}: valid are {list(LAWS)}")
    return config


def cohesion_columns(config, name):
    """The plan columns of cohesion model ``name`` from the config (energy density or the capillary block)."""
    if name in ("sjkr", "sjkr2"):
        return dict(cohesion=name, cohesion_energy_density=float(config["energy_density_J_per_m3"]),
                    tangential_reduce=False)
    return dict(cohesion=name, tangential_reduce=False, **{k: float(v) for k, v in config["capillary"].items()})


def base_row(config, model, pair):
    """A scene row's sphere, walls and normal law (no cohesion, no speed)."""
    s, w = config["sphere"], config["wall"]
    d = float(s["diameter_m"])
    row = dict(model=model, rho=float(s["density_kg_per_m3"]), diameter=d, youngs_modulus=float(s["youngs_Pa"]),
               poisson_ratio=float(s["poisson"]), youngs_modulus_wall=float(w["youngs_Pa"]),
               poisson_ratio_wall=float(w["poisson"]), e_requested=float(s["restitution"]), limit_force=False,
               characteristic_velocity=float(s["characteristic_velocity_m_per_s"]), gravity=0.0)
    if pair:  # two spheres of the same material: the contact's Y* is the pair's
        row.update(rho_j=row["rho"], diameter_j=float(config["partner_diameter_ratio"]) * d,
                   youngs_modulus_wall=row["youngs_modulus"], poisson_ratio_wall=row["poisson_ratio"])
    return row


# ---- e against the impact speed ------------------------------------------------------------------------------
def impact_rows(config):
    """The rows of :func:`impacts_table`: every cohesion model, on the wall's and the pair's normal laws and speeds."""
    spc = float(config["impacts"]["steps_per_contact"])
    out = {"wall": [], "pair": []}
    for scene in ("wall", "pair"):
        block = config["impacts"][scene]
        for model in block["normal_models"]:
            for name in COHESION_MODELS:
                for v in block["speeds_m_per_s"]:
                    out[scene].append(dict(base_row(config, model, scene == "pair"), **cohesion_columns(config, name),
                                           impact_speed=float(v), steps_per_contact=spc))
    return out


def _status(bit_identical, left_lig, trapped_ref, error):
    if error:
        return "invalid", error.splitlines()[0][:200]
    if not bit_identical:
        return "invalid", "replica differs from LIGGGHTS"
    if left_lig == trapped_ref:
        return "disagrees", "LIGGGHTS and the reference disagree on sticking (near the sticking speed)"
    return ("stuck" if trapped_ref else "ok"), ""


def _same(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return (a == b) | (np.isnan(a) & np.isnan(b))


def scene_table(plan, states, replica):
    """One row per case of a scene's plan: LIGGGHTS' state ``states`` against the replica's and the reference."""
    scene = scene_of(plan)
    same = np.all([_same(states[c], replica[c]) for c in scene.state_columns], axis=0)
    ol, orp = scene.observables(plan, states), scene.observables(plan, replica)
    th = scene.theory(plan, ol)
    pair = is_pair(plan)
    t = pd.DataFrame({"case_id": plan["case_id"].to_numpy(), "scene": scene.name, "model": plan["model"].to_numpy(),
                      "cohesion": plan["cohesion"].to_numpy(), "impact_speed": plan["impact_speed"].to_numpy(),
                      "dt": plan["dt"].to_numpy(), "steps_per_contact": (plan["t_contact"] / plan["dt"]).to_numpy(),
                      "n_steps": plan["n_steps"].to_numpy(), "e_liggghts": ol["e"], "e_replica": orp["e"],
                      "e_reference": th["e_reference"], "left_liggghts": ol["left"],
                      "trapped_reference": th["trapped_reference"], "reach_m": th["reach_m"],
                      "gap_end_m": ol["gap_end_m"] if pair else np.asarray(states["z"], float)
                      - 0.5 * plan["diameter"].to_numpy(),
                      "liquid_i_liggghts": ol["liquid_i"], "liquid_j_liggghts": ol["liquid_j"] if pair else np.nan,
                      "liquid_i_replica": orp["liquid_i"], "liquid_j_replica": orp["liquid_j"] if pair else np.nan,
                      "liquid_initial": np.where(plan["cohesion"].isin(("sjkr", "sjkr2")), np.nan,
                                                 C.liggghts_initial_liquid_content(plan["liquid_content"].fillna(0.0)
                                                                                   .to_numpy()) if "liquid_content"
                                                 in plan else np.nan),
                      "bit_identical": same})
    errors = states["error"].fillna("").to_numpy() if "error" in states else np.full(len(t), "")
    st = [_status(b, left, trap, err) for b, left, trap, err in zip(same, ol["left"], th["trapped_reference"], errors)]
    t["status"], t["reason"] = [s for s, _ in st], [r for _, r in st]
    return t


def impacts_table(config, workdir, binary=None):
    """``results/cohesion_impacts.csv``: every case of :func:`impact_rows` on LIGGGHTS, its replica, the reference."""
    parts = []
    offset = 0
    for scene, rows in impact_rows(config).items():
        plan = plan_rows(pd.DataFrame(rows))
        plan["case_id"] += offset
        offset += len(plan)
        states = run_scene_rows(plan, Path(workdir) / scene, binary=binary)
        replica = scene_of(plan).replica(plan)
        parts.append(scene_table(plan, states, replica))
    return pd.concat(parts, ignore_index=True)[list(IMPACT_COLUMNS)]


# ---- sticking speeds -------------------------------------------------------------------------------------------
def impact_problem(row):
    """The DP5 reference problem of one prepared scene row (a one-row DataFrame)."""
    law, cl = LAWS[row["model"].iat[0]], cohesion_law(row)
    p1, p2 = (float(row[c].iat[0]) for c in law.force_columns)
    pair = "diameter_j" in row and not np.isnan(float(row["diameter_j"].iat[0]))
    return CohesiveImpact(float(row["mass"].iat[0]), 0.5 * float(row["diameter"].iat[0]),
                          0.5 * float(row["diameter_j"].iat[0]) if pair else None, law.liggghts_force, p1, p2,
                          float(row["radius"].iat[0]), bool(row["limit_force"].iat[0]), cl.kernel, cl.params(row))


def reference_sticking_speed(row):
    """The reference sticking speed (m/s) of one scene row (any ``impact_speed``): bisection on DP5."""
    one = prepared(pd.DataFrame(row if isinstance(row, pd.DataFrame) else [row]), pair="diameter_j" in row)
    v, _ = sticking_speed(impact_problem(one), *REFERENCE_BRACKET_M_PER_S, rtol=REFERENCE_RTOL,
                          speed_rtol=REFERENCE_SPEED_RTOL)
    return float(v)


def _sticking_runs(row, dt, speeds, workdir, binary):
    """Whether each of ``speeds`` left in LIGGGHTS (one deck each, :data:`PARALLEL_RUNS` at a time: a run of a few
    thousand steps of one or two spheres spends most of its wall time starting up, not on a core) for the scene
    row ``row`` at ``dt``."""
    from concurrent.futures import ThreadPoolExecutor

    rows = pd.DataFrame([dict(row, impact_speed=float(v), dt=dt) for v in speeds])
    rows = rows.drop(columns=["steps_per_contact"], errors="ignore")
    plan = plan_rows_fixed(rows)
    with ThreadPoolExecutor(max_workers=PARALLEL_RUNS) as pool:
        parts = list(pool.map(lambda k: run_scene_rows(plan.iloc[[k]], workdir, binary=binary), range(len(plan))))
    states = pd.concat(parts, ignore_index=True)
    if states["error"].astype(bool).any():
        raise RuntimeError(states["error"][states["error"].astype(bool)].iloc[0])
    return scene_of(plan).observables(plan, states)["left"]


def plan_rows_fixed(rows):
    """Plan rows of a sticking search: the scene's start but a run of :data:`STICK_RUN_CONTACTS` contact times
    and :data:`STICK_RUN_REACHES` bridge crossings at the impact speed after the approach (near the sticking
    speed the body leaves ever more slowly: a run that ends with it still inside its reach counts it stuck)."""
    rows = pd.DataFrame(rows).reset_index(drop=True)
    pair = "diameter_j" in rows
    plan = prepared(rows, pair=pair)
    from ..models.cohesion_scenes import START_STEPS, reach_m

    v, dt = plan["impact_speed"].to_numpy(float), plan["dt"].to_numpy(float)
    plan["gap0"] = reach_m(plan) + START_STEPS * v * dt
    # the bridge: near the sticking speed a pair crawls through it; the run allows that many crossings at v
    reach = reach_m(plan)
    t_run = plan["gap0"] / v + STICK_RUN_CONTACTS * plan["t_contact"] + STICK_RUN_REACHES * reach / v
    n = np.ceil(t_run / dt).to_numpy().astype(np.int64)
    plan["n_steps"], plan["t_run"] = n, n * dt
    plan["case_id"] = np.arange(len(plan), dtype=np.int64)
    return plan


def liggghts_sticking_speed(row, dt, guess, workdir, binary=None, speed_rtol=LIGGGHTS_SPEED_RTOL):
    """LIGGGHTS' sticking speed of the scene row ``row`` at ``dt``: ``(v_stuck, v_left, runs)``, the speeds it
    was last stuck at and left at.  A search in ``log v`` from ``[guess / 1.5, guess * 1.5]`` (widened until
    LIGGGHTS brackets it): each round runs :data:`PARALLEL_RUNS` speeds spread evenly in ``log v`` inside the
    bracket and keeps the interval between the last one stuck and the first one that left."""
    workdir = Path(workdir)
    lo, hi = guess / 1.5, guess * 1.5
    runs = 0
    for widen in range(6):
        left = _sticking_runs(row, dt, (lo, hi), workdir / f"bracket_{widen}", binary)
        runs += 2
        if not left[0] and left[1]:
            break
        lo, hi = (lo / 2.0, hi) if left[0] else (lo, hi * 2.0)
    else:
        raise RuntimeError(f"LIGGGHTS' sticking speed not bracketed in [{lo}, {hi}] m/s")
    k = 0
    while hi - lo > speed_rtol * hi:
        speeds = search_speeds(lo, hi, PARALLEL_RUNS)
        left = _sticking_runs(row, dt, speeds, workdir / f"round_{k}", binary)
        lo, hi = narrowed(lo, hi, speeds, left)
        runs += len(speeds)
        k += 1
    return lo, hi, runs


def search_speeds(lo, hi, n):
    """``n`` speeds spread evenly in ``log v`` strictly inside ``(lo, hi)``."""
    return tuple(lo * (hi / lo) ** (i / (n + 1.0)) for i in range(1, n + 1))


def narrowed(lo, hi, speeds, left):
    """The bracket after runs at ``speeds`` (ascending) that ``left`` or stuck: from the last speed stuck below the
    first that left, to that first one (``lo``, ``hi`` where none did)."""
    left = np.asarray(left, bool)
    first = int(np.argmax(left)) if left.any() else len(speeds)
    new_hi = speeds[first] if first < len(speeds) else hi
    new_lo = speeds[first - 1] if first > 0 else lo
    return new_lo, new_hi


def dt_at(row, speed, steps_per_contact):
    """``dt``: the normal law's contact time at ``speed`` over ``steps_per_contact``."""
    one = prepared(pd.DataFrame([dict(row, impact_speed=float(speed))]), pair="diameter_j" in row)
    return float(one["t_contact"].iat[0]) / float(steps_per_contact)


def velocity_scale(row):
    """``v* = sqrt(kc d^2 / m)`` of hertz + sjkr2
    (:func:`mastercurve.physics.cohesion.hertz_sjkr2_velocity_scale_m_per_s`) of a wall row: ``v_stick = v* f(e)``, ``v*`` scaling as ``k^(5/2) / (Y*^2 sqrt(rho))``."""
    r = 0.5 * float(row["diameter"])
    y = effective_youngs_modulus_Pa(row["youngs_modulus"], row["poisson_ratio"], row["youngs_modulus_wall"],
                                    row["poisson_ratio_wall"])
    m = float(row["rho"]) * 4.0 / 3.0 * np.pi * r ** 3
    kc = C.sjkr2_wall_stiffness_N_per_m(float(row["cohesion_energy_density"]), r)
    return float(C.hertz_sjkr2_velocity_scale_m_per_s(y, r, kc, m))


def sticking_table(config, workdir, binary=None):
    """``results/cohesion_sticking.csv``: hertz on a wall, per model, energy density and e: the reference's
    sticking speed, ``v*`` and their ratio, LIGGGHTS' bracket at ``steps_per_contact`` and its relative error."""
    block = config["sticking"]
    spc = float(block["steps_per_contact"])
    out = []
    for name in block["models"]:
        for k in map(float, block["energy_densities_J_per_m3"]):
            for e in map(float, block["restitutions"]):
                row = dict(base_row(config, "hertz", False), **cohesion_columns(config, name))
                row.update(cohesion_energy_density=float(k), e_requested=float(e), impact_speed=1.0)
                v_ref = reference_sticking_speed(row)
                dt = dt_at(row, v_ref, spc)
                lo, hi, runs = liggghts_sticking_speed(row, dt, v_ref, Path(workdir) / f"{name}_k{k:g}_e{e:g}", binary,
                                                       speed_rtol=float(block.get("speed_rtol", LIGGGHTS_SPEED_RTOL)))
                v_lig = math.sqrt(lo * hi)
                v_star = velocity_scale(row)
                out.append(dict(scene="cohesion_wall", model="hertz", cohesion=name, cohesion_energy_density=float(k),
                                e_requested=float(e), v_stick_reference=v_ref, v_star=v_star,
                                v_stick_over_v_star=v_ref / v_star, steps_per_contact=spc, dt=dt,
                                v_stick_liggghts_stuck=lo, v_stick_liggghts_left=hi, v_stick_liggghts=v_lig,
                                relative_error=v_lig / v_ref - 1.0, liggghts_runs=runs))
    return pd.DataFrame(out)


def energy_density_exponents(table):
    """The slope of ``log v_stick`` (reference) against ``log k`` per model and e (a least-squares line through the
    energy densities of :func:`sticking_table`): 2.5 for hertz + sjkr2 (``v*`` scaling)."""
    out = []
    for (name, e), part in table.groupby(["cohesion", "e_requested"]):
        slope = np.polyfit(np.log(part["cohesion_energy_density"]), np.log(part["v_stick_reference"]), 1)[0]
        out.append(dict(cohesion=name, e_requested=e, exponent=float(slope)))
    return pd.DataFrame(out)


# ---- convergence -----------------------------------------------------------------------------------------------
def convergence_row(config, case):
    """The scene row of one convergence case (``scene``, ``model``, ``cohesion``)."""
    return dict(base_row(config, case["model"], case["scene"] == "pair"), **cohesion_columns(config, case["cohesion"]),
                impact_speed=1.0)


def convergence_table(config, workdir, binary=None):
    """``results/cohesion_convergence.csv``: per case and steps per contact (the case's own ``steps_per_contact``
    or the block's), LIGGGHTS' sticking speed (bracket), the reference's and the relative error."""
    out = []
    for case in config["convergence"]["cases"]:
        row = convergence_row(config, case)
        v_ref = reference_sticking_speed(row)
        label = f"{case['scene']}_{case['model']}_{case['cohesion'].split('/')[0]}"
        for spc in case.get("steps_per_contact", config["convergence"]["steps_per_contact"]):
            dt = dt_at(row, v_ref, spc)
            lo, hi, runs = liggghts_sticking_speed(row, dt, v_ref, Path(workdir) / label / f"spc{spc:g}", binary)
            v = math.sqrt(lo * hi)
            out.append(dict(scene=f"cohesion_{case['scene']}", model=case["model"], cohesion=case["cohesion"],
                            steps_per_contact=float(spc), dt=dt, v_stick_reference=v_ref, v_stick_liggghts_stuck=lo,
                            v_stick_liggghts_left=hi, v_stick_liggghts=v, relative_error=v / v_ref - 1.0,
                            liggghts_runs=runs))
    return pd.DataFrame(out)


def convergence_order(steps_per_contact, relative_error):
    """The measured order ``p`` of ``|error| ~ C N^-p``: minus the least-squares slope of ``log |error|`` against
    ``log N``, and ``C`` (NaN with fewer than two finite, non-zero errors)."""
    n, err = np.asarray(steps_per_contact, float), np.abs(np.asarray(relative_error, float))
    keep = np.isfinite(err) & (err > 0)
    if keep.sum() < 2:
        return np.nan, np.nan
    slope, icpt = np.polyfit(np.log(n[keep]), np.log(err[keep]), 1)
    return float(-slope), float(np.exp(icpt))


def convergence_orders(table):
    """Per case of :func:`convergence_table`: the measured order and coefficient, and whether the error keeps one
    sign (``one_sign``: LIGGGHTS' scheme biases the sticking speed one way)."""
    out = []
    for (scene, model, name), part in table.groupby(["scene", "model", "cohesion"], sort=False):
        p, c = convergence_order(part["steps_per_contact"], part["relative_error"])
        err = part["relative_error"].to_numpy()
        out.append(dict(scene=scene, model=model, cohesion=name, order=p, coefficient=c,
                        one_sign=bool(np.all(err > 0) or np.all(err < 0)),
                        error_at_max_steps=float(err[np.argmax(part["steps_per_contact"].to_numpy())])))
    return pd.DataFrame(out)


# ---- the cohesive master curve ---------------------------------------------------------------------------------
def master_table(config):
    """``results/cohesion_master.csv``: the reference's e (DP5) of hertz on a wall against ``v / v_stick`` for each
    material, model and e of ``master``; also ``v / v*`` (the closed-form scale of sjkr2)."""
    from ..physics.cohesion_reference import impact

    block = config["master"]
    out = []
    for k_mat, (y, rho, d, k) in enumerate(block["materials"]):
        for name in block["models"]:
            for e in map(float, block["restitutions"]):
                row = dict(base_row(config, "hertz", False), **cohesion_columns(config, name))
                row.update(youngs_modulus=float(y), rho=float(rho), diameter=float(d), cohesion_energy_density=float(k),
                           e_requested=float(e), impact_speed=1.0)
                v_stick = reference_sticking_speed(row)
                v_star = velocity_scale(row)
                imp = impact_problem(prepared(pd.DataFrame([row])))
                delta_eq = float(C.hertz_sjkr2_resting_overlap_m(
                    effective_youngs_modulus_Pa(row["youngs_modulus"], row["poisson_ratio"],
                                                row["youngs_modulus_wall"], row["poisson_ratio_wall"]),
                    0.5 * float(d), C.sjkr2_wall_stiffness_N_per_m(float(k), 0.5 * float(d))))
                for u in block["speeds_over_sticking"]:
                    o = impact(imp, float(u) * v_stick, rtol=REFERENCE_RTOL)
                    out.append(dict(material=k_mat, youngs_modulus=float(y), rho=float(rho), diameter=float(d),
                                    cohesion_energy_density=float(k), cohesion=name, e_requested=float(e),
                                    resting_overlap_over_radius=delta_eq / (0.5 * float(d)), v_stick_reference=v_stick,
                                    v_star=v_star, speed_over_sticking=float(u),
                                    speed_over_v_star=float(u) * v_stick / v_star, impact_speed=float(u) * v_stick,
                                    e_reference=float(o.e), e_over_e_requested=float(o.e) / float(e)))
    return pd.DataFrame(out)


def collapse_table(master):
    """``results/cohesion_collapse.csv``: per model and e, the spread (max - min) of the reference's e over the
    materials at each ``v / v_stick`` (its largest over the speeds: ``spread_materials``), and per model the spread
    of ``e / e_requested`` over materials and e (``spread_damping``: the curve does not collapse across damping)."""
    out = []
    for (name, e), part in master.groupby(["cohesion", "e_requested"]):
        spread = part.groupby("speed_over_sticking")["e_reference"].agg(lambda s: s.max() - s.min())
        out.append(dict(cohesion=name, e_requested=e, spread_materials=float(spread.max()),
                        at_speed_over_sticking=float(spread.idxmax()),
                        overlap_over_radius_max=float(part["resting_overlap_over_radius"].max())))
    table = pd.DataFrame(out)
    damp = master.groupby(["cohesion", "speed_over_sticking"])["e_over_e_requested"].agg(lambda s: s.max() - s.min())
    table["spread_damping"] = table["cohesion"].map(damp.groupby(level=0).max())
    return table
