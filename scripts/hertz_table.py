"""Snakemake entry point: the Hertz run's cases.csv -> results/hertz.csv and results/hertz.json."""
import json
import sys

from mastercurve.pipeline.cases import read_cases
from mastercurve.hertz_summary import hertz_summary, hertz_table

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    table = hertz_table(read_cases(sm.input.cases))
    table.to_csv(sm.output.table, index=False)
    summary = hertz_summary(table)
    with open(sm.output.summary, "w") as out:
        json.dump(summary, out, indent=2, sort_keys=True)
        out.write("\n")
    print(json.dumps(summary, indent=2), file=log)
