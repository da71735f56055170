"""Snakemake entry point: the oblique scene's error against steps per contact (mastercurve.studies.impact_convergence)."""
import sys

from mastercurve.io.files import write_csv
from mastercurve.plots.impact import convergence_figure
from mastercurve.studies.impact_convergence import convergence_study, summarise, write_summary

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    records = convergence_study(binary=sm.config.get("liggghts"))
    summary = summarise(records)
    write_csv(records, sm.output.records)
    write_summary(summary, sm.output.summary)
    convergence_figure(records, summary, sm.output.figure)
    print(summary, file=log)
