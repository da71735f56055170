"""Snakemake entry point: results/hertz.csv + hertz.json (+ the run's cases.csv) -> results/master_curve_hertz.png."""
import json
import sys

from mastercurve.pipeline.cases import read_cases
from mastercurve.plots.collapse import collapse_figure
from mastercurve.studies.collapse import paper_group_rows, read_table

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    with open(sm.input.summary) as f:
        summary = json.load(f)
    linear = paper_group_rows(read_cases(sm.input.cases))
    collapse_figure(read_table(sm.input.table), linear, summary, sm.output[0])
