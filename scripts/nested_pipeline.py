"""Snakemake entry point: run the pipeline on another config in its own directory (params.directory),
making params.targets there (the Hertz config: results/hertz/results/cases.csv)."""
import contextlib

from mastercurve.pipeline.nested import run_nested_pipeline

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    run_nested_pipeline(sm.params.snakefile, sm.params.directory, sm.input.config, sm.threads,
                        list(sm.params.targets), log, sm.params.what)
