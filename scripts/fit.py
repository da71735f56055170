"""Snakemake entry point: results/cases.csv -> results/fit.json."""
import json
import sys

from mastercurve.pipeline.cases import read_cases
from mastercurve.io.files import write_text
from mastercurve.studies.master_curve import fit_summary

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    summary = fit_summary(read_cases(sm.input.cases))
    write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n", sm.output[0])
