"""Snakemake entry point: results/cases.csv + fit.json -> results/master_curve.png."""
import json
import sys

from mastercurve.pipeline.cases import read_cases
from mastercurve.plots.master_curve import master_curve_figure
from mastercurve.studies.master_curve import COEFFICIENT_NAMES

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    with open(sm.input.fit) as f:
        fitted = json.load(f)["fit"]["coefficients"]
    master_curve_figure(read_cases(sm.input.cases), [fitted[k] for k in COEFFICIENT_NAMES], sm.output[0])
