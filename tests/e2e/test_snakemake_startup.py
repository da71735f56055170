"""No snakemake call of the test environment asks Slurm anything.

Snakemake imports every installed executor plugin at start-up; the Slurm plugin
runs ``scontrol show config`` while it is imported, and on a machine with Slurm's
client but no controller ``scontrol`` waits about 9 s for an answer.  The Slurm
plugin therefore lives only in ``.venv-slurm`` (``make slurm``).  The checks here
count calls, not seconds: a stand-in ``scontrol`` (and ``sinfo``, ``squeue``,
``sacct``) first on ``PATH`` records every call, and a dry run of the paper grid
must make none.
"""

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

from conftest import REPO

SLURM_CLIENTS = ("scontrol", "sinfo", "squeue", "sacct", "sacctmgr")
RECORDER = """#!/bin/sh
echo "$0 $*" >> "{calls}"
exit 1
"""


def test_no_slurm_plugin_in_test_environment():
    assert importlib.util.find_spec("snakemake_executor_plugin_slurm") is None, (
        "the Slurm executor plugin is in this environment: every snakemake call would run "
        "scontrol at start-up; it belongs in .venv-slurm (make slurm)")


def test_dry_run_calls_no_slurm_client(tmp_path):
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    calls = tmp_path / "calls.txt"
    for name in SLURM_CLIENTS:
        path = bin_dir / name
        path.write_text(RECORDER.format(calls=calls))
        path.chmod(0o755)
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ['PATH']}")
    exe = Path(sys.executable).with_name("snakemake")
    proc = subprocess.run([str(exe), "-n", "--snakefile", str(REPO / "Snakefile"), "--directory", str(tmp_path),
                           "--configfile", str(REPO / "config" / "paper.yaml")],
                          capture_output=True, text=True, env=env, cwd=REPO)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert not calls.exists(), f"snakemake -n called Slurm's client: {calls.read_text()}"
