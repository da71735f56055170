"""Snakemake entry point: the regression run's fit -> compare with the golden, or rewrite the golden.

``mode`` ``compare``: print the comparison table and the paper check, exit 1 on drift.
``mode`` ``update``: print old and new values, write the new golden.
(mastercurve.studies.regression.check_run)
"""
import datetime
import sys

from mastercurve.io.files import write_text
from mastercurve.studies.regression import check_run

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    golden = sm.params.golden if sm.params.mode == "update" else sm.input.golden  # compare: the golden is an input
    report, passed = check_run(sm.input.cases, sm.input.fit, sm.input.liggghts, sm.input.config, golden,
                               sm.params.mode, datetime.date.today().isoformat())
    print(report)
    print(report, file=log)
    write_text(report + "\n", sm.params.report)
    if not passed:
        sys.exit(1)
