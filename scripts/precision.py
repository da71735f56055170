"""Snakemake entry point: the work-precision study -> results/precision.csv and precision.json."""
import json
import sys
from pathlib import Path

import yaml

from mastercurve.pipeline.config import coerce_numbers
from mastercurve.io.files import write_csv, write_text
from mastercurve.pipeline.plan import DEFAULT_STEPS_PER_CONTACT
from mastercurve.studies.precision import (COST_BASIS, COST_SLOPE_MIN_STEPS, METHODS, choose_default,
                                           convergence_order, cost_slope, overlap_shares, paper_dt_over_grid,
                                           work_precision)

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    workdir = Path(sm.output.records).with_name("precision")  # LIGGGHTS decks and dumps of the study
    records = work_precision(workdir, repeats=sm.params.repeats, log=log)
    write_csv(records, sm.output.records)
    with open(sm.input.grid) as f:
        grid = coerce_numbers(yaml.safe_load(f))
    grid = dict(grid, groups=[g for g in grid["groups"] if g["name"] == "grid"])
    chosen, scan = choose_default(grid, log=log)
    summary = {
        "convergence_order": {m: convergence_order(records, m) for m in METHODS},
        "cost_basis": COST_BASIS,
        "cost_slope": {"min_steps_per_contact": COST_SLOPE_MIN_STEPS,
                       **{m: cost_slope(records, m) for m in METHODS}},
        "default_steps_per_contact": {"chosen": chosen, "in_use": DEFAULT_STEPS_PER_CONTACT,
                                      "target_max_error": 1e-4, "scan_over_paper_grid": scan},
        "paper_dt_over_grid": paper_dt_over_grid(grid, DEFAULT_STEPS_PER_CONTACT),
        "overlap_over_paper_grid": overlap_shares(grid),
    }
    write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n", sm.output.summary)
