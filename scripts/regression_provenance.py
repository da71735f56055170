"""Snakemake entry point: the regression's LIGGGHTS (binary and version) -> results/regression/liggghts.json.

Its params (that record and the sources' digest) make the job, and after it the
regression, run again when either changes.
"""
import json
import sys

from mastercurve.io.files import write_text

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    print(f"LIGGGHTS: {sm.params.liggghts['version']} ({sm.params.liggghts['binary']})", file=log)
    print(f"sources: sha256 {sm.params.sources}", file=log)
    write_text(json.dumps(sm.params.liggghts, indent=2, sort_keys=True) + "\n", sm.output.liggghts)
