"""Snakemake entry point: results/precision.csv -> results/work_precision.png."""
import sys

import pandas as pd

from mastercurve.plots.master_curve import work_precision_figure

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    work_precision_figure(pd.read_csv(sm.input[0]), sm.output[0])
