"""Snakemake entry point: run the pipeline on config/hertz.yaml in its own directory (results/hertz)."""
import contextlib

from mastercurve.pipeline.nested import run_nested_pipeline

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    run_nested_pipeline(sm.params.snakefile, sm.params.directory, sm.input.config, sm.threads,
                        ["results/cases.csv"], log, "Hertz pipeline")
