"""Snakemake entry point: plan + LIGGGHTS states + references -> results/cases.csv."""
import sys

import pandas as pd

from mastercurve.pipeline.cases import assemble_cases
from mastercurve.io.files import write_csv

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    states = pd.concat([pd.read_csv(p) for p in sm.input.states], ignore_index=True)
    cases = assemble_cases(pd.read_csv(sm.input.plan), states, pd.read_csv(sm.input.references))
    write_csv(cases, sm.output[0])
    print(cases["status"].value_counts().to_string(), file=log)
