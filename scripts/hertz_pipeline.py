"""Snakemake entry point: run the pipeline on config/hertz.yaml in its own directory (results/hertz)."""
import contextlib
import os
import subprocess
import sys
import time

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", os.path.abspath(sm.params.snakefile),
           "--directory", os.path.abspath(sm.params.directory), "--configfile", os.path.abspath(sm.input.config),
           "--cores", str(sm.threads), "results/cases.csv"]
    print("$ " + " ".join(cmd), file=log, flush=True)
    start = time.perf_counter()
    proc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT)
    print(f"nested snakemake: exit code {proc.returncode} after {time.perf_counter() - start:.1f} s", file=log)
    if proc.returncode != 0:
        sys.exit(f"the Hertz pipeline failed (exit code {proc.returncode}); see {sm.log[0]}")
