"""Snakemake entry point: results/cases.csv -> results/sweeps.png (paper Fig. 1)."""
import sys

from mastercurve.pipeline.cases import read_cases
from mastercurve.plots.master_curve import sweep_figure

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    sweep_figure(read_cases(sm.input.cases), sm.params.groups, sm.output[0])
