"""Run the pipeline on another config in a directory of its own (regression, Hertz studies)."""

from __future__ import annotations

import os
import subprocess
import sys
import time


def run_nested_pipeline(snakefile, directory, configfile, cores, targets, log, what, extra=()):
    """``snakemake --directory DIR --configfile CONFIG --cores N TARGETS``, its output into ``log``.

    The nested run has its own ``results/`` and ``.snakemake/``, so it never
    shares a file with the default run.  Exits (``SystemExit``) naming ``what``
    and the log if it fails.
    """
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", os.path.abspath(snakefile),
           "--directory", os.path.abspath(directory), "--configfile", os.path.abspath(configfile),
           "--cores", str(cores), *extra, *targets]
    print("$ " + " ".join(cmd), file=log, flush=True)
    start = time.perf_counter()
    proc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT)
    print(f"nested snakemake: exit code {proc.returncode} after {time.perf_counter() - start:.1f} s", file=log)
    if proc.returncode != 0:
        sys.exit(f"the {what} failed (exit code {proc.returncode}); see {log.name}")
