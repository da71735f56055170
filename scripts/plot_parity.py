"""Snakemake entry point: results/cases.csv + fit.json -> results/parity.png, results/parity.json."""
import json
import sys

from mastercurve.pipeline.cases import read_cases
from mastercurve.io.files import write_text
from mastercurve.studies.parity import parity_summary, parity_table
from mastercurve.plots.parity import parity_figure
from mastercurve.studies.master_curve import COEFFICIENT_NAMES

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    with open(sm.input.fit) as f:
        fitted = json.load(f)["fit"]["coefficients"]
    table = parity_table(read_cases(sm.input.cases), [fitted[k] for k in COEFFICIENT_NAMES])
    summary = parity_summary(table)
    write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n", sm.output.summary)
    parity_figure(table, summary, sm.output.figure)
