"""Snakemake entry point: config -> results/plan.csv."""
import sys

from mastercurve.io.files import write_csv
from mastercurve.pipeline.plan import plan_cases

with open(snakemake.log[0], "w") as log:  # noqa: F821 (snakemake is injected)
    sys.stderr = log
    plan = plan_cases(snakemake.params.config)  # noqa: F821
    write_csv(plan, snakemake.output[0])  # noqa: F821
    print(f"{len(plan)} cases, {plan['segment'].nunique()} segments, {plan['batch'].nunique()} batches", file=log)
