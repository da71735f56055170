"""Snakemake entry point: work-precision of LIGGGHTS' scheme for Hertz -> results/hertz_precision.{csv,json}."""
import json
import sys

from mastercurve.precision_hertz import hertz_work_precision, steps_for_target

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    records = hertz_work_precision(log=log)
    records.to_csv(sm.output.records, index=False)
    with open(sm.output.summary, "w") as out:
        json.dump(steps_for_target(records), out, indent=2, sort_keys=True)
        out.write("\n")
