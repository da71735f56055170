"""Snakemake entry point: the work-precision study -> results/precision.csv and precision.json."""
import json
import sys
from pathlib import Path

from mastercurve.io.files import write_csv, write_text
from mastercurve.studies.precision import paper_grid, summarise, work_precision

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    workdir = Path(sm.output.records).with_name("precision")  # LIGGGHTS decks and dumps of the study
    records = work_precision(workdir, repeats=sm.params.repeats, log=log)
    write_csv(records, sm.output.records)
    summary = summarise(records, paper_grid(sm.input.grid), log=log)
    write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n", sm.output.summary)
