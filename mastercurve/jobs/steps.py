"""The pipeline's jobs, run inside the Snakemake process (``run:``, docs/performance.md).

The plan, the LIGGGHTS batches of every study, the references, the case table, the
fit and the figures (the three drawn by one job, with Fig. 3's offsets).  Each small
job was a script job of its own: a Python start-up (about 0.5 s with pandas) and, for
the plan, a second planning of the config the Snakefile had planned.  Here they are
the same library calls on the same files, so every output is the same bytes as before.
"""

from __future__ import annotations

import json
import time
import traceback
from pathlib import Path

import pandas as pd

from ..io.batch import simulate_batch_logged, write_states
from ..io.files import write_csv, write_text
from ..pipeline.cases import assemble_cases, read_cases
from ..pipeline.plan import batch_name
from ..pipeline.references import compute_references
from ..plots import warm as warm_plotting
from ..studies.master_curve import COEFFICIENT_NAMES, fit_summary
from ..studies.parity import parity_summary, parity_table


def _json_text(record):
    return json.dumps(record, indent=2, sort_keys=True) + "\n"


def write_plan(plan, path, log_path):
    """A study's ``plan.csv`` (``results/plan.csv`` for the run's config) from the plan the Snakefile made."""
    write_csv(plan, path)
    with open(log_path, "w") as log:
        print(f"{len(plan)} cases, {plan['segment'].nunique()} segments, {plan['batch'].nunique()} batches", file=log)


def simulate_batch_job(plan_path, batch, template_paths, states_path, log_path, binary=None):
    """One batch of a plan file (``batch``: its name, ``b000``) -> LIGGGHTS -> its states CSV.

    Progress and where the time went go to ``log_path``; an error is written
    there too (with its traceback) and raised again, so Snakemake reports it.
    """
    with open(log_path, "w") as log:
        try:
            plan = pd.read_csv(plan_path)
            rows = plan[plan["batch"].map(batch_name) == batch]
            states = simulate_batch_logged(rows, Path(states_path).parent, log, binary=binary,
                                           template_dir=Path(template_paths[0]).parent, label=f"batch {batch}")
            write_states(states, states_path)
            warm_plotting.start_if_requested()  # the other batches still run: load matplotlib beside them
        except Exception as err:
            traceback.print_exc(file=log)
            print(f"ERROR: {err}", file=log)
            raise


def write_references(plan_path, path, log_path):
    """A study's ``references.csv``: the NumPy replica and the exact solution of every planned case."""
    with open(log_path, "w") as log:
        start = time.perf_counter()
        plan = pd.read_csv(plan_path)
        write_csv(compute_references(plan), path)
        print(f"{len(plan)} cases in {time.perf_counter() - start:.2f} s", file=log)


def write_case_table(plan_path, state_paths, references_path, path, log_path):
    """plan + LIGGGHTS' final states + references -> a study's ``cases.csv``."""
    with open(log_path, "w") as log:
        states = pd.concat([pd.read_csv(p) for p in state_paths], ignore_index=True)
        cases = assemble_cases(pd.read_csv(plan_path), states, pd.read_csv(references_path))
        write_csv(cases, path)
        print(cases["status"].value_counts().to_string(), file=log)


def write_fit(cases_path, path, log_path):
    """A study's ``fit.json``: the cubic fitted to LIGGGHTS and the errors of eq 11, eq 14 and the fit."""
    with open(log_path, "w") as log:
        summary = fit_summary(read_cases(cases_path))
        write_text(_json_text(summary), path)
        print(f"fit to {summary['fit']['n_points']} points", file=log)


def _fitted(fit_path):
    with open(fit_path) as f:
        fitted = json.load(f)["fit"]["coefficients"]
    return [fitted[k] for k in COEFFICIENT_NAMES]


def draw_figures(cases_path, fit_path, sweep_groups, out, log_path):
    """Fig. 2 (``out.master_curve``), Fig. 1 (``out.sweeps``), Fig. 3 (``out.parity``) and its
    offsets (``out.parity_summary``), one after another (pyplot is not thread-safe)."""
    warm_plotting.wait()  # matplotlib, loading in the background beside the batches: let it finish first
    from ..plots.master_curve import master_curve_figure, sweep_figure  # matplotlib only where drawn
    from ..plots.parity import parity_figure

    with open(log_path, "w") as log:
        clock = [time.perf_counter()]

        def lap():
            clock.append(time.perf_counter())
            return f"{clock[-1] - clock[-2]:.2f} s"

        cases, coefficients = read_cases(cases_path), _fitted(fit_path)
        table = parity_table(cases, coefficients)
        summary = parity_summary(table)
        write_text(_json_text(summary), out.parity_summary)
        laps = [f"tables {lap()}"]
        master_curve_figure(cases, coefficients, out.master_curve)
        laps.append(f"Fig. 2 {lap()}")
        sweep_figure(cases, sweep_groups, out.sweeps)
        laps.append(f"Fig. 1 {lap()}")
        parity_figure(table, summary, out.parity)
        laps.append(f"Fig. 3 {lap()}")
        print(f"three figures in {clock[-1] - clock[0]:.2f} s ({', '.join(laps)})", file=log)
