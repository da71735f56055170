"""Measure e with the real LIGGGHTS on the single-sphere scene, for contacts given one by one.

A thin bridge from a list of contacts (a user's material, or the contacts
read from a user's deck) to the pipeline's own planner
(:func:`mastercurve.pipeline.plan.plan_cases`) and batch runner
(:func:`mastercurve.io.batch.simulate_batch`): one config group per contact,
all of them in one LIGGGHTS process.  No deck or runner code lives here.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass

import numpy as np

from ..io.batch import simulate_batch
from ..physics.integrator import restitution_from_frame
from ..physics.linear import STANDARD_GRAVITY_M_PER_S2
from ..pipeline.plan import ConfigError, plan_cases

ONE_BATCH = 10 ** 9  # batch_size: every contact goes into the same LIGGGHTS process


@dataclass
class SceneCase:
    """One sphere-on-wall contact to measure (SI units).

    Give the time step either as ``dt_s`` or as ``steps_per_contact``.  The
    contact law is ``model`` (a planner group's ``model``): ``hooke_stiffness``
    uses ``kappa_N_per_m`` and ``eta_N_s_per_m``; ``hertz`` and
    ``hertz_stiffness`` take their planner keys from ``law`` (``youngs_modulus``,
    ``poisson_ratio``, ``youngs_modulus_wall``, ``poisson_ratio_wall``, ``e``;
    or ``kn``, ``gamman``) and leave ``kappa``/``eta`` NaN.
    """

    kappa_N_per_m: float
    rho_kg_per_m3: float
    diameter_m: float
    eta_N_s_per_m: float
    h0_m: float
    dt_s: float | None = None
    steps_per_contact: float | None = None
    limit_force: bool = False
    model: str = "hooke_stiffness"
    law: dict | None = None


@dataclass
class Measurement:
    """LIGGGHTS' e for one :class:`SceneCase`; ``e`` is NaN and ``reason`` says why when not measured."""

    e: float
    dt_s: float
    steps_per_contact: float
    n_steps: int
    status: str  # "ok", "stuck" (still on the wall at the end) or "not measured"
    reason: str = ""


def _group(case, index):
    timestep = {"dt_s": float(case.dt_s)} if case.dt_s is not None else {
        "steps_per_contact": float(case.steps_per_contact)}
    group = {"name": f"contact{index}", "rho": float(case.rho_kg_per_m3), "diameter": float(case.diameter_m),
             "h0": float(case.h0_m), "timestep": timestep, "limit_force": bool(case.limit_force)}
    if case.model == "hooke_stiffness":
        return group | {"kappa": float(case.kappa_N_per_m), "eta": float(case.eta_N_s_per_m)}
    return group | {"model": case.model} | {k: float(v) for k, v in (case.law or {}).items()}


def measure_restitution(cases, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2, binary=None, workdir=None):
    """Run LIGGGHTS once on all ``cases`` and return one :class:`Measurement` per case.

    Each case is first planned alone, so a case the planner refuses (too few
    steps per contact, unstable dt) is reported with the planner's message
    instead of stopping the others.  ``workdir`` keeps the decks, dump and
    log (a temporary directory otherwise).

    Raises
    ------
    mastercurve.io.runner.LiggghtsError
        If LIGGGHTS is missing or fails.
    """
    results = [None] * len(cases)
    groups, index_of_group = [], []
    for k, case in enumerate(cases):
        config = {"gravity": gravity_m_per_s2, "groups": [_group(case, k)], "batch_size": ONE_BATCH,
                  "min_batches": 1}
        try:
            plan_cases(config)
        except (ConfigError, ValueError) as err:
            results[k] = Measurement(np.nan, np.nan, np.nan, 0, "not measured", str(err))
            continue
        groups.append(_group(case, k))
        index_of_group.append(k)
    if not groups:
        return results
    plan = plan_cases({"gravity": gravity_m_per_s2, "groups": groups, "batch_size": ONE_BATCH, "min_batches": 1})
    if workdir is None:
        with tempfile.TemporaryDirectory(prefix="mastercurve-") as tmp:
            states = simulate_batch(plan, tmp, binary=binary, label="mastercurve verify")
    else:
        states = simulate_batch(plan, workdir, binary=binary, label="mastercurve verify")
    merged = plan.merge(states, on="case_id", validate="one_to_one").sort_values("case_id")
    e, in_contact = restitution_from_frame(merged["z"].to_numpy(), merged["vz"].to_numpy(),
                                           merged["radius"].to_numpy(), merged["h0"].to_numpy(), gravity_m_per_s2)
    for row, k, e_k, stuck in zip(merged.itertuples(), index_of_group, e, in_contact):
        status = "stuck" if stuck else "ok"
        reason = "still on the wall at the end of the run" if stuck else ""
        if not np.isfinite(e_k):
            status, reason = "not measured", "LIGGGHTS left the sphere's centre below the wall plane"
        results[k] = Measurement(float(e_k), float(row.dt), float(row.steps_per_contact), int(row.n_steps),
                                 status, reason)
    return results
