"""Snakemake entry point: run the pipeline on the regression config in its own directory.

A nested ``snakemake`` (same Snakefile, ``--configfile`` the regression config,
``--directory results/regression``, every job forced) so the regression never
shares files with the default run; its output goes to the log.
"""
import contextlib
import json
import os
import subprocess
import sys
import time

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    directory = os.path.abspath(sm.params.directory)
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", os.path.abspath(sm.params.snakefile),
           "--directory", directory, "--configfile", os.path.abspath(sm.input.config), "--cores", str(sm.threads),
           "--forceall", "results/cases.csv", "results/fit.json"]
    print(f"LIGGGHTS: {sm.params.liggghts['version']} ({sm.params.liggghts['binary']})", file=log)
    print("$ " + " ".join(cmd), file=log, flush=True)
    start = time.perf_counter()
    proc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT)
    print(f"nested snakemake: exit code {proc.returncode} after {time.perf_counter() - start:.1f} s", file=log)
    if proc.returncode != 0:
        sys.exit(f"the regression pipeline failed (exit code {proc.returncode}); see {sm.log[0]}")
    with open(sm.output.liggghts, "w") as out:
        json.dump(sm.params.liggghts, out, indent=2, sort_keys=True)
        out.write("\n")
