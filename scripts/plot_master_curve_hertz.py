"""Snakemake entry point: results/hertz.csv + hertz.json -> results/master_curve_hertz.png."""
import json
import sys

from mastercurve.pipeline.cases import read_cases
from mastercurve.hertz_summary import read_hertz_table
from mastercurve.plots_hertz import master_curve_hertz_figure

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    with open(sm.input.summary) as f:
        summary = json.load(f)
    cases = read_cases(sm.input.cases)
    linear = cases[cases["model"] == "hooke_stiffness"]
    master_curve_hertz_figure(read_hertz_table(sm.input.table), linear, summary, sm.output[0])
