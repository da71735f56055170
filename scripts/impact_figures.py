"""Snakemake entry point: results/oblique.csv -> the figures of tests 1-3, 4, 5/6 and 7/8 (mastercurve.plots.impact)."""
import sys

import pandas as pd

from mastercurve.plots.impact import test4_figure, tests56_figure, tests78_figure, tests123_figure

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    table = pd.read_csv(sm.input.table)
    test4_figure(table, sm.output.test4)
    tests56_figure(table, sm.output.tests56)
    tests123_figure(table, sm.output.tests123)
    tests78_figure(table, sm.output.tests78)
