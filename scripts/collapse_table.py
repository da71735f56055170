"""Snakemake entry point: a run's cases.csv -> the per-case table and summary of the laws with a Pi group of their
own (results/hertz.csv and results/hertz.json)."""
import json
import sys

from mastercurve.io.files import write_csv, write_text
from mastercurve.pipeline.cases import read_cases
from mastercurve.studies.collapse import collapse_summary, collapse_table

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    table = collapse_table(read_cases(sm.input.cases))
    write_csv(table, sm.output.table)
    summary = collapse_summary(table)
    write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n", sm.output.summary)
    print(json.dumps(summary, indent=2), file=log)
