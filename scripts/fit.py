"""Snakemake entry point: results/cases.csv -> results/fit.json."""
import json
import sys

from mastercurve.analysis import read_cases
from mastercurve.summary import fit_summary

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    summary = fit_summary(read_cases(sm.input.cases))
    with open(sm.output[0], "w") as out:
        json.dump(summary, out, indent=2, sort_keys=True)
        out.write("\n")
