"""Snakemake entry point: results/plan.csv -> results/references.csv (NumPy replica and exact)."""
import sys
import time

import pandas as pd

from mastercurve.io.files import write_csv
from mastercurve.pipeline.references import compute_references

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    start = time.perf_counter()
    plan = pd.read_csv(sm.input.plan)
    write_csv(compute_references(plan), sm.output[0])
    print(f"{len(plan)} cases in {time.perf_counter() - start:.2f} s", file=log)
