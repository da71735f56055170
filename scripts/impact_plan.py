"""Snakemake entry point: config/chung_ooi_2011.yaml -> results/oblique/plan.csv (mastercurve.studies.chung_ooi)."""
import sys

from mastercurve.io.files import write_csv
from mastercurve.studies.chung_ooi import load_config, plan_impacts

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    plan = plan_impacts(load_config(sm.input.config))
    print(f"{len(plan)} cases in {plan['segment'].nunique()} segments, {plan['batch'].nunique()} batches", file=log)
    write_csv(plan, sm.output.plan)
