"""Snakemake entry point: work-precision of LIGGGHTS' scheme for every contact law
-> results/hertz_precision.csv and results/hertz_precision.json."""
import json
import sys

from mastercurve.io.files import write_csv, write_text
from mastercurve.studies.precision import law_steps_for_target, law_work_precision

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    records = law_work_precision(log=log)
    write_csv(records, sm.output.records)
    write_text(json.dumps(law_steps_for_target(records), indent=2, sort_keys=True) + "\n", sm.output.summary)
