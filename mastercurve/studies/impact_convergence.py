"""Speed against error of the oblique scene: e_t and rebound spin against steps per contact, on LIGGGHTS.

Scene ``oblique_wall`` (:mod:`mastercurve.models.oblique`): an aluminium-like
sphere (E = 70 GPa, nu = 0.33, 2700 kg/m^3, D = 10 mm) on the rigid plane at
3.9 m/s (Chung & Ooi's test-4 speed), no spin, ``mu = 0.3``, incidence
``ANGLES_DEG`` (sticking, microslip, sliding), under the ``SETTINGS`` of
LIGGGHTS' switches.  At each ``N`` of ``STEPS`` (steps per contact time at the
full speed) LIGGGHTS runs every angle of a setting in one process; the replica
runs the same cases and must be identical (recorded per row).  Reference: the
same scheme (the replica) at ``REFERENCE_STEPS``, 8 times the finest ``N``, so
its own error is below 1/8 of the smallest one measured (first order).

Records (one per setting, ``N`` and quantity): ``error_max`` = max over the
angles of ``|e_t - e_t_ref|`` or ``|omega R / v - (omega R / v)_ref|``; the
LIGGGHTS time-stepping seconds per case (``Loop time`` of its log).  Summary:
the observed order (log-log least squares over ``N >= FIT_FROM``), the
constant ``C = error N^p`` of that fit, and the steps per contact for
``ERROR_TARGET`` (``(C / target)^(1/p)``), per setting and as the default (the
largest over the settings with a dashpot).
"""

from __future__ import annotations

import json
import math
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from ..io.batch import simulate_batch
from ..io.files import write_text
from ..models import law_named, scene_serving
from ..models.base import ERROR_TARGET, PRIMITIVE_WALL
from ..physics.linear import sphere_mass_kg
from ..physics.verlet3d import RIGID_WALL_YOUNGS_PA
from ..pipeline.plan import RUN_EXTRA_STEPS

YOUNGS_PA, POISSON, DENSITY, DIAMETER, SPEED, FRICTION = 7.0e10, 0.33, 2700.0, 0.01, 3.9, 0.3
ANGLES_DEG = (10.0, 30.0, 45.0, 75.0)
STEPS = (50, 100, 200, 400, 800, 1600, 3200, 6400)
REFERENCE_STEPS = 51200
SCENE = scene_serving(PRIMITIVE_WALL, tangential=True)  # a sphere hitting a plane with friction
TANGENTIAL = "history"  # the tangential model the study measures
FIT_FROM = 100  # the order is fitted over N >= FIT_FROM (below it the error is not yet asymptotic)
SETTINGS = {  # name: (model, e, tangential_damping, limit_force)
    "hooke e=0.5 defaults": ("hooke", 0.5, True, False),
    "hooke e=0.5 textbook": ("hooke", 0.5, False, True),
    "hertz e=0.5 defaults": ("hertz", 0.5, True, False),
    "hertz e=0.5 textbook": ("hertz", 0.5, False, True),
    "hertz e=1": ("hertz", 1.0, True, False),
}
ASYMPTOTIC = (0.8, 1.3)  # fitted orders taken as LIGGGHTS' first order; others are reported as not asymptotic
QUANTITIES = ("e_t", "spin")  # spin as omega_y R / v (dimensionless)


def impact_rows(model, e, td, lf, steps_per_contact, angles_deg=ANGLES_DEG, segment=0):
    """Plan rows of the scene for one setting at ``steps_per_contact`` per contact time at the full speed."""
    scene, law = SCENE, law_named(model)
    a = np.radians(np.asarray(angles_deg, dtype=float))
    rows = pd.DataFrame({
        "case_id": np.arange(a.size) + segment * a.size, "scene": scene.name, "model": law.name,
        "tangential": TANGENTIAL, "rho": DENSITY, "diameter": DIAMETER, "radius": 0.5 * DIAMETER,
        "mass": sphere_mass_kg(DENSITY, DIAMETER), "limit_force": lf, "youngs_modulus": YOUNGS_PA,
        "poisson_ratio": POISSON, "youngs_modulus_wall": RIGID_WALL_YOUNGS_PA, "poisson_ratio_wall": POISSON,
        "e_requested": e, "characteristic_velocity": SPEED, "friction": FRICTION, "tangential_damping": td,
        "kt_to_kn": False, "normal_speed": SPEED * np.cos(a), "tangential_speed": SPEED * np.sin(a), "spin": 0.0,
        "impact_speed": SPEED * np.cos(a), "gravity": 0.0, "segment": segment, "sphere": np.arange(1, a.size + 1),
        "batch": 0, "angle_deg": np.degrees(a)})
    rows = law.derive(rows)
    t_full = float(law.derive(rows.iloc[:1].assign(impact_speed=SPEED))["t_contact"].iloc[0])
    rows["dt"] = t_full / steps_per_contact
    rows["steps_per_contact"] = steps_per_contact
    for column, values in scene.start(rows, None, 0.0).items():
        rows[column] = values
    rows["n_steps"] = int(np.ceil((rows["t_run"] / rows["dt"]).max())) + RUN_EXTRA_STEPS
    return rows


def _quantities(rows, state):
    obs = SCENE.observables(rows, state)
    return {"e_t": obs["e_t"], "spin": obs["spin"] * rows["radius"].to_numpy() / SPEED}


def convergence_study(settings=SETTINGS, steps=STEPS, reference_steps=REFERENCE_STEPS, binary=None, workdir=None):
    """The records (DataFrame) of the study: LIGGGHTS and the replica at each ``N``, against the reference."""
    scene = SCENE
    workdir = Path(workdir or tempfile.mkdtemp(prefix="impact_convergence_"))
    records = []
    for name, (model, e, td, lf) in settings.items():
        ref_rows = impact_rows(model, e, td, lf, reference_steps)
        ref = _quantities(ref_rows, scene.replica(ref_rows))
        for n in steps:
            rows = impact_rows(model, e, td, lf, n)
            timings = {}
            label = f"{name} N={n}".replace(" ", "_").replace("=", "").replace(".", "")
            lig = simulate_batch(rows, workdir / label, binary=binary, label=label, timings=timings)
            rep = scene.replica(rows)
            identical = all(np.array_equal(lig[c].to_numpy(), rep[c].to_numpy()) for c in scene.state_columns)
            got = _quantities(rows, lig)
            for q in QUANTITIES:
                records.append({"setting": name, "model": model, "restitution": e, "tangential_damping": td,
                                "limit_force": lf, "steps_per_contact": n, "quantity": q,
                                "error_max": float(np.max(np.abs(got[q] - ref[q]))),
                                "liggghts_stepping_s_per_case": timings["stepping"] / len(rows),
                                "time_steps": int(rows["n_steps"].iloc[0]), "replica_identical": identical,
                                "reference_steps": reference_steps})
    return pd.DataFrame(records)


def observed_order(steps, errors, fit_from=FIT_FROM):
    """``(p, C)`` of the least-squares fit ``error = C N^-p`` over ``N >= fit_from``."""
    steps, errors = np.asarray(steps, dtype=float), np.asarray(errors, dtype=float)
    sel = steps >= fit_from
    slope, intercept = np.polyfit(np.log(steps[sel]), np.log(errors[sel]), 1)
    return -slope, math.exp(intercept)


def summarise(records, error_target=ERROR_TARGET):
    """Per setting and quantity: order, constant, steps for ``error_target``; the default for the damped settings."""
    out = {"error_target": error_target, "fit_from": FIT_FROM, "settings": {}}
    for (name, q), part in records.groupby(["setting", "quantity"], sort=False):
        p, c = observed_order(part["steps_per_contact"], part["error_max"])
        need = (c / error_target) ** (1.0 / p)
        out["settings"].setdefault(name, {})[q] = {
            "order": p, "constant": c, "steps_for_target": int(math.ceil(need)),
            "all_replica_identical": bool(part["replica_identical"].all())}
    damped = [s for s, part in records.groupby("setting") if (part["restitution"] < 1.0).all()]
    asymptotic = [(s, q) for s in damped for q, v in out["settings"][s].items() if ASYMPTOTIC[0] <= v["order"] <= ASYMPTOTIC[1]]
    need = max(out["settings"][s][q]["steps_for_target"] for s, q in asymptotic)
    out["default_steps_per_contact"] = int(math.ceil(need / 100.0) * 100)
    out["not_asymptotic"] = [f"{s}: {q}" for s in damped for q in out["settings"][s] if (s, q) not in asymptotic]
    out["default_rule"] = (f"largest steps for |error| <= {error_target:g} in e_t and spin over the damped settings "
                           f"whose fitted order lies in {ASYMPTOTIC} (first order, asymptotic), rounded up to a hundred")
    return out


def write_summary(summary, path):
    """The summary as JSON, atomically."""
    write_text(json.dumps(summary, indent=2) + "\n", path)
