"""Snakemake entry point: run the pipeline on the regression config in its own directory.

A nested ``snakemake`` (same Snakefile, ``--configfile`` the regression config,
``--directory results/regression``, every job forced) so the regression never
shares files with the default run; its output goes to the log.
"""
import contextlib
import json

from mastercurve.io.files import write_text
from mastercurve.pipeline.nested import run_nested_pipeline

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    print(f"LIGGGHTS: {sm.params.liggghts['version']} ({sm.params.liggghts['binary']})", file=log)
    run_nested_pipeline(sm.params.snakefile, sm.params.directory, sm.input.config, sm.threads,
                        ["results/cases.csv", "results/fit.json"], log, "regression pipeline", extra=["--forceall"])
    write_text(json.dumps(sm.params.liggghts, indent=2, sort_keys=True) + "\n", sm.output.liggghts)
