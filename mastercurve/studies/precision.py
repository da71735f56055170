"""Work-precision study: error in e against cost, per method and time step.

Methods, all run on the same representative cases at the same time steps:

* ``liggghts``: the real LIGGGHTS (one process per setting, all cases in it);
* ``numpy_replica``: :func:`~mastercurve.physics.integrator.liggghts_verlet`,
  LIGGGHTS' scheme replayed in NumPy;
* ``numpy_rk4_event``: :func:`~mastercurve.physics.accurate.accurate_rebound`.

Error is ``|e - e_exact|`` against the exact solution with gravity; cost is
seconds per case: one warm-up, then the
minimum of ``repeats`` timed runs (one run where a run takes longer than
``LONG_RUN_S``); the warm-up runs the method on the cheapest case.  A failed run is recorded with NaN, never dropped.

Per contact law (:func:`law_work_precision`, ``results/hertz_precision.{csv,json}``):
LIGGGHTS' scheme, through its NumPy replica (bit for bit LIGGGHTS,
``e_liggghts == e_numpy`` in ``results/cases.csv``), on each law's
``representative`` cases (:mod:`mastercurve.models.base`, item 12) at a ladder
of steps per contact ``N = t_contact / dt``, against the law's reference
(closed form, or the accurate RK4 at ``LAW_REFERENCE_STEPS``); the constant
``C = max N |e - e_ref|`` and the steps for the error target follow.

What is timed is ``COST_BASIS``: for LIGGGHTS its own loop time (the ``Loop time
of ... for N steps`` lines of its log, `mastercurve.io.liggghts_log`), the time
stepping net of the process start-up, deck reading and run set-up, which one
process of 23 cases shares and which would otherwise be the whole cost; the wall
time of the process is kept beside it (``seconds_per_case_wall``).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from ..io.batch import simulate_batch
from ..io.liggghts_log import stepping_seconds
from ..physics.accurate import accurate_rebound
from ..physics.integrator import liggghts_verlet, restitution_from_frame
from ..physics.laws import LinearSpringDashpot
from ..physics.linear import exact_rebound
from ..models import DEFAULT_LAW, LAWS
from ..models.base import ERROR_TARGET
from ..physics.paper import PAPER_DT_S
from ..pipeline.config import coerce_numbers
from ..pipeline.plan import DEFAULT_STEPS_PER_CONTACT, plan_cases
from ..pipeline.references import replica_rebound

LADDER = tuple(8 * 2 ** k for k in range(11))  # 8 .. 8192 steps per contact
# Representative cases of the paper's law (models/normal/hooke_stiffness.py): soft/stiff, light/heavy, small/large,
# low/mid/high damping
REPRESENTATIVE = dict(LAWS[DEFAULT_LAW].representative, name="representative")
LONG_RUN_S = 5.0  # a setting whose first timed run is longer than this is not repeated
METHODS = ("liggghts", "numpy_replica", "numpy_rk4_event")
RECORD_COLUMNS = ["method", "setting", "steps_per_contact", "dt_s", "n_cases", "err_max", "err_rms",
                  "time_steps", "seconds_per_case", "failed", "seconds_per_case_wall", "cost_basis"]
# What seconds_per_case measures, per method.
COST_BASIS = {"liggghts": "LIGGGHTS loop time (its log's 'Loop time of ... for N steps'): stepping net of start-up",
              "numpy_replica": "wall time of the NumPy call",
              "numpy_rk4_event": "wall time of the NumPy call"}
# Rungs of the ladder the cost slope is fitted on: from here up the stepping dominates
# LIGGGHTS' per-run loop overhead (measured: see docs/accuracy.md, "Speed against error").
COST_SLOPE_MIN_STEPS = 256
# Candidate defaults: powers of two and 1.5 times powers of two.
DEFAULT_CANDIDATES = (1024, 1536, 2048, 3072, 4096, 5120, 6144, 8192)


def representative_plan(timestep, group=REPRESENTATIVE):
    """Plan of the representative cases at one ``timestep`` (each case at exactly its own dt)."""
    return plan_cases({"groups": [dict(group)], "timestep": dict(timestep), "dt_bin_ratio": 1.0,
                       "min_batches": 1, "batch_size": 10 ** 9})


def _timed(run, warm_up, repeats, seconds_of=None):
    """``(result, cost, wall)``: warm up, then the minimum of ``repeats`` runs (one if a run is long).

    ``cost`` is the minimum of ``seconds_of(result)`` (default: the wall time of
    the run) and ``wall`` the minimum wall time, both over the repeats.
    """
    warm_up()
    best, best_wall, result = np.inf, np.inf, None
    for k in range(repeats):
        start = time.perf_counter()
        result = run()
        wall = time.perf_counter() - start
        best_wall = min(best_wall, wall)
        best = min(best, wall if seconds_of is None else seconds_of(result))
        if best_wall > LONG_RUN_S:
            break
    return result, best, best_wall


def _valid(plan):
    """Cases every method is scored on: the exact contact leaves and the overlap stays below the radius."""
    exact = exact_rebound(plan["mass"], plan["kappa"], plan["eta"], plan["impact_speed"],
                          float(plan["gravity"].iloc[0]))
    return exact, exact.leaves & (exact.overlap_max_m < plan["radius"].to_numpy())


def _cheapest(plan):
    """The case with the fewest steps, as a one-row plan (for warm-up runs)."""
    return plan.loc[[plan["n_steps"].idxmin()]]


def run_method(method, plan, workdir, repeats=3, wall=None):
    """``(e per case, seconds per case, time steps in total)`` of one method on ``plan``.

    Seconds per case are measured as ``COST_BASIS[method]`` says; if ``wall`` is
    a dict, ``wall["seconds_per_case"]`` receives the wall time per case.
    """
    g = float(plan["gravity"].iloc[0])
    seconds_of = None
    if method == "liggghts":
        def run(rows=plan):
            states = simulate_batch(rows, Path(workdir) / method)
            e, _ = restitution_from_frame(states["z"], states["vz"], rows["radius"].to_numpy(),
                                          rows["h0"].to_numpy(), g)
            return e, int(rows["n_steps"].sum()), stepping_seconds(Path(workdir) / method / "liggghts.log")
        warm = lambda: run(_cheapest(plan).assign(sphere=1))  # noqa: E731
        seconds_of = lambda result: result[2]  # noqa: E731
    elif method == "numpy_replica":
        def run(rows=plan):
            f = liggghts_verlet(rows["mass"], rows["radius"], rows["kappa"], rows["eta"], rows["z0"], rows["vz0"],
                                rows["dt"], rows["n_steps"], gravity_m_per_s2=g, replay=True)
            e, _ = restitution_from_frame(f.z_m, f.vz_m_per_s, rows["radius"].to_numpy(), rows["h0"].to_numpy(), g)
            return e, int(rows["n_steps"].sum())
        warm = lambda: run(_cheapest(plan))  # noqa: E731
    elif method == "numpy_rk4_event":
        def run(rows=plan):
            n = len(rows)
            r = accurate_rebound(rows["mass"], LinearSpringDashpot.of(rows["kappa"], rows["eta"], n),
                                 rows["impact_speed"], rows["dt"], contact_time_s=rows["t_contact"],
                                 gravity_m_per_s2=g)
            return r.e, int(r.steps.sum())
        warm = lambda: run(_cheapest(plan))  # noqa: E731
    else:
        raise ValueError(f"method {method!r}: valid are {METHODS}")
    result, seconds, wall_seconds = _timed(run, warm, repeats, seconds_of)
    if wall is not None:
        wall["seconds_per_case"] = wall_seconds / len(plan)
    return result[0], seconds / len(plan), result[1]


def work_precision(workdir, repeats=3, ladder=LADDER, paper_dt_s=PAPER_DT_S, log=None):
    """Records of every method at every rung of ``ladder`` and at the paper's dt (DataFrame)."""
    settings = [({"steps_per_contact": n}, f"N={n}") for n in ladder] + [({"dt_s": paper_dt_s}, "paper dt")]
    records = []
    for timestep, label in settings:
        plan = representative_plan(timestep)
        exact, valid = _valid(plan)
        for method in METHODS:
            if method == "numpy_rk4_event" and "dt_s" in timestep:
                continue  # a fourth-order scheme at 1e-8 s is pointless: it is exact to round-off by N = 512
            start = time.perf_counter()
            wall = {"seconds_per_case": np.nan}
            try:
                e, seconds, steps = run_method(method, plan, Path(workdir) / label.replace("=", "").replace(" ", "_"),
                                               repeats, wall)
                err = np.abs(np.asarray(e) - exact.e)[valid]
                err_max, err_rms, failed = float(err.max()), float(np.sqrt(np.mean(err ** 2))), ""
            except Exception as exc:  # recorded as NaN, never dropped
                err_max = err_rms = seconds = np.nan
                steps, failed = 0, f"{type(exc).__name__}: {exc}"
            records.append(dict(method=method, setting=label, steps_per_contact=timestep.get("steps_per_contact", np.nan),
                                dt_s=timestep.get("dt_s", np.nan), n_cases=int(valid.sum()), err_max=err_max,
                                err_rms=err_rms, time_steps=steps, seconds_per_case=seconds, failed=failed,
                                seconds_per_case_wall=wall["seconds_per_case"], cost_basis=COST_BASIS[method]))
            if log is not None:
                print(f"{method:16s} {label:10s} max err {err_max:.3e}  {seconds:.3e} s/case  "
                      f"({time.perf_counter() - start:.1f} s)", file=log, flush=True)
    return pd.DataFrame(records, columns=RECORD_COLUMNS)


def convergence_order(records, method, floor=1e-12):
    """Observed order ``p`` of ``err_max ~ N^-p`` on the ladder, from a log-log least-squares fit.

    Points at or below ``floor`` (round-off) are left out.
    """
    rows = records[(records["method"] == method) & records["steps_per_contact"].notna()
                   & (records["err_max"] > floor)]
    if len(rows) < 3:
        return float("nan")
    slope = np.polyfit(np.log(rows["steps_per_contact"]), np.log(rows["err_max"]), 1)[0]
    return float(-slope)


def cost_slope(records, method, min_steps=COST_SLOPE_MIN_STEPS):
    """Slope ``q`` of ``seconds_per_case ~ N^q`` on the ladder from ``min_steps`` up (log-log least squares).

    Time stepping costs in proportion to the steps, so ``q`` is near 1 once the
    per-run overhead inside the loop is small; NaN with fewer than 2 rungs.
    """
    rows = records[(records["method"] == method) & (records["steps_per_contact"] >= min_steps)
                   & (records["seconds_per_case"] > 0.0)]
    if len(rows) < 2:
        return float("nan")
    return float(np.polyfit(np.log(rows["steps_per_contact"]), np.log(rows["seconds_per_case"]), 1)[0])


def replica_errors_over_grid(plan):
    """``|e - e_exact|`` of LIGGGHTS' scheme (the NumPy replica) for every valid case of ``plan``."""
    g = float(plan["gravity"].iloc[0])
    f = liggghts_verlet(plan["mass"], plan["radius"], plan["kappa"], plan["eta"], plan["z0"], plan["vz0"],
                        plan["dt"], plan["n_steps"], gravity_m_per_s2=g)
    e, _ = restitution_from_frame(f.z_m, f.vz_m_per_s, plan["radius"].to_numpy(), plan["h0"].to_numpy(), g)
    exact, valid = _valid(plan)
    return np.abs(e - exact.e)[valid]


def choose_default(grid_config, candidates=DEFAULT_CANDIDATES, target=ERROR_TARGET, log=None):
    """Smallest candidate steps per contact with max error <= ``target`` over the grid; and the scan."""
    scan = []
    for n in candidates:
        cfg = dict(grid_config, timestep={"steps_per_contact": n}, dt_bin_ratio=1.0)
        err = replica_errors_over_grid(plan_cases(cfg))
        scan.append({"steps_per_contact": n, "err_max": float(err.max()), "err_rms": float(np.sqrt(np.mean(err ** 2))),
                     "n_cases": int(err.size)})
        if log is not None:
            print(f"grid scan N={n}: max err {err.max():.3e}", file=log, flush=True)
    chosen = next((s["steps_per_contact"] for s in scan if s["err_max"] <= target), None)
    return chosen, scan


def paper_dt_over_grid(grid_config, default_steps, paper_dt_s=PAPER_DT_S, max_replayed_steps=4096):
    """The paper's fixed dt over the grid: steps per contact, worst error and total steps against ours.

    The worst error is measured with the replica on the cases the paper's dt
    resolves with at most ``max_replayed_steps`` steps per contact (its error
    falls as ``1/N``, so the rest cannot hold the worst case; their bound is
    reported too).
    """
    paper = plan_cases(dict(grid_config, timestep={"dt_s": paper_dt_s}, dt_bin_ratio=1.0))
    ours = plan_cases(dict(grid_config, timestep={"steps_per_contact": default_steps}))
    coarse = paper[paper["steps_per_contact"] <= max_replayed_steps]
    err = replica_errors_over_grid(coarse)
    exact, valid = _valid(coarse)
    worst = int(np.argmax(err))
    worst_case = coarse[valid].iloc[worst]
    return {
        "dt_s": paper_dt_s,
        "steps_per_contact_min": float(paper["steps_per_contact"].min()),
        "steps_per_contact_max": float(paper["steps_per_contact"].max()),
        "worst_error": float(err.max()),
        "worst_case": {k: float(worst_case[k]) for k in ("kappa", "rho", "diameter", "Pi", "steps_per_contact")},
        "cases_replayed": int(len(coarse)),
        "time_steps_total_paper_dt": int(paper["n_steps"].sum()),
        "time_steps_total_default": int(ours["n_steps"].sum()),
        "time_steps_ratio": float(paper["n_steps"].sum() / ours["n_steps"].sum()),
    }


def overlap_shares(grid_config):
    """Share of grid cases whose exact peak overlap exceeds 0.1 radius and the radius."""
    plan = plan_cases(grid_config)
    exact = exact_rebound(plan["mass"], plan["kappa"], plan["eta"], plan["impact_speed"],
                          float(plan["gravity"].iloc[0]))
    ratio = exact.overlap_max_m / plan["radius"].to_numpy()
    return {"n_cases": int(ratio.size), "share_overlap_above_0.1_radius": float(np.mean(ratio > 0.1)),
            "share_overlap_above_radius": float(np.mean(ratio > 1.0))}


# Work-precision of LIGGGHTS' scheme per contact law --------------------------------------------------------------
LAW_LADDER = (256, 512, 1024, 2048, 4096, 8192)
# RK4 steps per contact of the reference of a law without closed form: its error is ~0.018 / N for the Hertz
# laws (tests/unit/test_laws.py), so < 1.5e-6 here; a closed form ignores it
LAW_REFERENCE_STEPS = 16000
LAW_RECORD_COLUMNS = ["model", "steps_per_contact", "n_cases", "err_max", "err_rms", "err_max_times_n",
                      "seconds_per_case"]


def paper_grid(path):
    """The paper grid's group (``name: grid``) of a config file (``config/paper.yaml``), numbers as the pipeline reads them."""
    with open(path) as f:
        grid = coerce_numbers(yaml.safe_load(f))
    return dict(grid, groups=[g for g in grid["groups"] if g["name"] == "grid"])


def summarise(records, grid_config, target=ERROR_TARGET, log=None):
    """The study's summary (``results/precision.json``) of its ``records`` and the paper grid.

    Convergence order and cost slope per method, the default steps per contact the
    error ``target`` asks for over ``grid_config`` (:func:`choose_default`) beside the
    one in use, and the paper's dt and overlaps over the grid.
    """
    chosen, scan = choose_default(grid_config, target=target, log=log)
    return {
        "convergence_order": {m: convergence_order(records, m) for m in METHODS},
        "cost_basis": COST_BASIS,
        "cost_slope": {"min_steps_per_contact": COST_SLOPE_MIN_STEPS,
                       **{m: cost_slope(records, m) for m in METHODS}},
        "default_steps_per_contact": {"chosen": chosen, "in_use": DEFAULT_STEPS_PER_CONTACT,
                                      "target_max_error": target, "scan_over_paper_grid": scan},
        "paper_dt_over_grid": paper_dt_over_grid(grid_config, DEFAULT_STEPS_PER_CONTACT),
        "overlap_over_paper_grid": overlap_shares(grid_config),
    }


def law_representative_config(steps_per_contact, laws=None):
    """A config of every law's ``representative`` group (``laws``: default the registry) at ``steps_per_contact``.

    ``dt_bin_ratio`` 1: each case runs at exactly its own dt.
    """
    laws = list(LAWS.values()) if laws is None else list(laws)
    return {"timestep": {"steps_per_contact": steps_per_contact}, "dt_bin_ratio": 1.0,
            "groups": [dict(law.representative, name=law.name, model=law.name) for law in laws if law.representative]}


def _law_reference(plan, gravity_m_per_s2):
    """``(e_ref, valid)`` by ``case_id``: each law's reference, and whether it leaves with overlap below the radius."""
    e_ref, valid = {}, {}
    for model, part in plan.groupby("model", sort=False):
        ref = LAWS[model].reference(part, gravity_m_per_s2, LAW_REFERENCE_STEPS)
        ok = ref.leaves & (ref.overlap_max_m < part["radius"].to_numpy())
        e_ref.update(zip(part["case_id"], ref.e))
        valid.update(zip(part["case_id"], ok))
    return e_ref, valid


def law_work_precision(ladder=LAW_LADDER, laws=None, log=None):
    """Records (DataFrame, ``LAW_RECORD_COLUMNS``) per law and rung of ``ladder``.

    ``err_max`` and ``err_rms`` are ``|e_replica - e_ref|`` over the law's valid
    representative cases (the reference leaves the wall and its peak overlap stays
    below the radius); ``seconds_per_case`` the replica's wall time per case.
    """
    records = []
    e_ref = valid = None
    for n in ladder:
        plan = plan_cases(law_representative_config(n, laws))
        g = float(plan["gravity"].iloc[0])
        if e_ref is None:  # the same cases at every rung: only dt and the run length change
            e_ref, valid = _law_reference(plan, g)
        for model, rows in plan.groupby("model", sort=False):
            err, seconds = [], 0.0
            for _, part in rows.groupby(["limit_force", "scene"], sort=True):
                start = time.perf_counter()
                e, _ = replica_rebound(part)
                seconds += time.perf_counter() - start
                keep = np.array([valid[c] for c in part["case_id"]], dtype=bool)
                ref = np.array([e_ref[c] for c in part["case_id"]])
                err.append(np.abs(e - ref)[keep])
            err = np.concatenate(err)
            records.append(dict(model=model, steps_per_contact=n, n_cases=int(err.size), err_max=float(err.max()),
                                err_rms=float(np.sqrt(np.mean(err ** 2))), err_max_times_n=float(n * err.max()),
                                seconds_per_case=seconds / len(rows)))
            if log is not None:
                print(f"{model:16s} N={n:5d} max err {err.max():.3e} ({err.size} cases)", file=log, flush=True)
    return pd.DataFrame(records, columns=LAW_RECORD_COLUMNS)


def law_steps_for_target(records, target=ERROR_TARGET):
    """Per law: smallest rung with ``err_max <= target``, and ``N = C / target`` from the largest ``C = N err``.

    ``scheme_error_coefficient`` is the ``C`` the law states (its ``expected_error``), beside the measured one.
    """
    out = {}
    for model, rows in records.groupby("model"):
        ok = rows[rows["err_max"] <= target]
        constant = float(rows["err_max_times_n"].max())
        out[model] = {"smallest_rung": int(ok["steps_per_contact"].min()) if len(ok) else None,
                      "error_constant_C": constant, "steps_for_target": float(constant / target),
                      "target": target, "scheme_error_coefficient": float(LAWS[model].scheme_error_coefficient)}
    return out
