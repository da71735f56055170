"""Work-precision of LIGGGHTS' scheme for the Hertz models: steps per Hertz contact time for 1e-4.

LIGGGHTS' velocity Verlet is run through its NumPy replica
(:func:`~mastercurve.physics.integrator.liggghts_verlet` with the Hertz force),
which reproduces LIGGGHTS' final frames bit for bit (``tests/e2e/test_hertz.py``,
``results/hertz.csv``: ``e_liggghts == e_numpy``), on representative cases at
a ladder of steps per contact ``N = t_c / dt`` (``t_c``: undamped Hertz contact
time at the impact speed).  The error is ``max |e - e_ref|`` against the RK4
reference at ``REFERENCE_STEPS`` steps per contact (its own error < 1.5e-6).
"""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from .plan import plan_cases
from .references import hertz_exact, hertz_replica

LADDER = (256, 512, 1024, 2048, 4096, 8192)
ERROR_TARGET = 1e-4
REFERENCE_STEPS = 16000  # RK4 steps per contact of the reference (error ~0.018 / N < 1.5e-6)
RECORD_COLUMNS = ["model", "steps_per_contact", "n_cases", "err_max", "err_rms", "err_max_times_n",
                  "seconds_per_case"]


def representative_config(steps_per_contact):
    """Hertz cases spanning e, speed, size and the two models, at ``steps_per_contact``."""
    material = dict(model="hertz", youngs_modulus=[5.0e6, 5.0e8], poisson_ratio=0.3, youngs_modulus_wall=7.0e10,
                    poisson_ratio_wall=0.3, rho=[1000, 5000], diameter=[1.0e-3, 1.0e-2])
    return {"timestep": {"steps_per_contact": steps_per_contact}, "dt_bin_ratio": 1.0, "groups": [
        dict(material, name="hertz", e=[0.1, 0.3, 0.5, 0.7, 0.9, 1.0], h0=[0.05, 1.0]),
        dict(name="hertz_stiffness", model="hertz_stiffness", kn=5.0e7, gamman=[2.0e8, 6.0e8, 1.2e9], rho=2500,
             diameter=1.0e-3, h0=[0.01, 1.0, 10.0]),
    ]}


def hertz_work_precision(ladder=LADDER, log=None):
    """Records (DataFrame, ``RECORD_COLUMNS``) per model and rung of ``ladder``."""
    records = []
    reference = None
    for n in ladder:
        plan = plan_cases(representative_config(n))
        if reference is None:
            exact = hertz_exact(plan, float(plan["gravity"].iloc[0]), REFERENCE_STEPS)
            reference = plan[["case_id"]].merge(exact, on="case_id")["e_exact"].to_numpy()
        start = time.perf_counter()
        refs = plan[["case_id"]].merge(hertz_replica(plan, float(plan["gravity"].iloc[0])), on="case_id")
        seconds = time.perf_counter() - start
        err = np.abs(refs["e_numpy"].to_numpy() - reference)
        for model in ("hertz", "hertz_stiffness"):
            sel = (plan["model"] == model).to_numpy()
            records.append(dict(model=model, steps_per_contact=n, n_cases=int(sel.sum()), err_max=float(err[sel].max()),
                                err_rms=float(np.sqrt(np.mean(err[sel] ** 2))), err_max_times_n=float(n * err[sel].max()),
                                seconds_per_case=seconds / len(plan)))
            if log is not None:
                print(f"{model:16s} N={n:5d} max err {err[sel].max():.3e}", file=log, flush=True)
    return pd.DataFrame(records, columns=RECORD_COLUMNS)


def steps_for_target(records, target=ERROR_TARGET):
    """Per model: smallest rung with ``err_max <= target``, and ``N = C / target`` from the largest ``C = N err``."""
    out = {}
    for model, rows in records.groupby("model"):
        ok = rows[rows["err_max"] <= target]
        constant = float(rows["err_max_times_n"].max())
        out[model] = {"smallest_rung": int(ok["steps_per_contact"].min()) if len(ok) else None,
                      "error_constant_C": constant, "steps_for_target": float(constant / target),
                      "target": target}
    return out
