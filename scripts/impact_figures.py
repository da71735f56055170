"""Snakemake entry point: results/oblique.csv -> the test-4 and test-5/6 figures (mastercurve.plots.impact)."""
import sys

import pandas as pd

from mastercurve.plots.impact import test4_figure, tests56_figure

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    table = pd.read_csv(sm.input.table)
    test4_figure(table, sm.output.test4)
    tests56_figure(table, sm.output.tests56)
