"""Snakemake entry point: results/oblique/plan.csv -> results/oblique/replica.csv (the scene's NumPy replica)."""
import sys

import pandas as pd

from mastercurve.io.files import write_csv
from mastercurve.studies.chung_ooi import replicate

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    write_csv(replicate(pd.read_csv(sm.input.plan)), sm.output.replica)
