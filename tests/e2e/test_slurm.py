"""End to end on a real Slurm: the default config through Snakemake's Slurm executor.

A throwaway single-node Slurm (tests/slurm/cluster.py: munged, slurmctld, slurmd
from Debian's packages) runs the workflow with the committed profile
workflow/profiles/slurm; a local ``--cores 2`` run of the same config is the
reference.  Skipped, with the reason, where Slurm cannot be started; set
MASTERCURVE_REQUIRE_SLURM=1 (CI as root does) to fail instead.
"""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

from mastercurve.pipeline.plan import batch_names
from slurm.cluster import SlurmCluster, SlurmUnavailable

REPO = Path(__file__).resolve().parents[2]
CONFIG = REPO / "config" / "config.yaml"
PROFILE = REPO / "workflow" / "profiles" / "slurm"
# This cluster keeps no accounts (sacct and sacctmgr fail): status through squeue,
# no account; the first status check after 2 s instead of 40 s keeps the test short.
SLURM_TEST_ARGS = ["--slurm-status-command", "squeue", "--slurm-no-account",
                   "--slurm-init-seconds-before-status-checks", "2", "--slurm-keep-successful-logs"]

pytestmark = [pytest.mark.liggghts, pytest.mark.slurm]


def snakemake(workdir, *args, env=None):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
           "--configfile", str(CONFIG), *args]
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr[-4000:]
    return time.perf_counter() - start


def profile_partition():
    """The partition the committed profile asks for: the test cluster is given that name."""
    profile = yaml.safe_load((PROFILE / "config.yaml").read_text())
    return profile["default-resources"]["slurm_partition"]


@pytest.fixture(scope="module")
def cluster():
    if shutil.which("liggghts") is None:
        pytest.fail("LIGGGHTS is not installed: end-to-end tests need the real binary (make install)")
    cluster = SlurmCluster(partition=profile_partition())
    try:
        cluster.start()
    except SlurmUnavailable as err:
        if os.environ.get("MASTERCURVE_REQUIRE_SLURM") == "1":
            pytest.fail(f"Slurm cannot be started here: {err}")
        pytest.skip(f"Slurm cannot be started here: {err}")
    try:
        yield cluster
    finally:
        cluster.stop()


@pytest.fixture(scope="module")
def runs(cluster, tmp_path_factory):
    """The default config once locally and once through Slurm: (local dir, slurm dir)."""
    local = tmp_path_factory.mktemp("local")
    seconds_local = snakemake(local, "--cores", "2")
    remote = tmp_path_factory.mktemp("slurm")
    seconds_slurm = snakemake(remote, "--executor", "slurm", "--workflow-profile", str(PROFILE), *SLURM_TEST_ARGS,
                              env=cluster.env)
    print(f"default config: local {seconds_local:.1f} s, slurm {seconds_slurm:.1f} s")
    return local, remote


def test_batches_ran_as_slurm_jobs(cluster, runs):
    _, remote = runs
    batches = batch_names(pd.read_csv(remote / "results" / "plan.csv"))
    assert len(batches) >= 2
    jobs = cluster.jobs()
    # exactly one Slurm job per LIGGGHTS batch; every other rule ran locally
    assert sorted(job["comment"] for job in jobs) == [f"rule_simulate_batch_wildcards_{b}" for b in batches]
    assert len({job["name"] for job in jobs}) == 1  # one Snakemake run (its uuid is the job name)
    for job in jobs:
        assert job["state"] == "COMPLETED", job
        assert job["nodes"] == cluster.host, job
        batch = job["comment"].rsplit("_", 1)[1]
        # the job's own output: Snakemake's job step ran the batch inside the Slurm job
        log = (remote / ".snakemake" / "slurm_logs" / "rule_simulate_batch" / batch / f"{job['id']}.log").read_text()
        # the rule's message names the batch (it replaces the "wildcards: ..." block)
        assert f"LIGGGHTS batch {batch}" in log and "1 of 1 steps (100%) done" in log
        assert (remote / "results" / "batches" / batch / "states.csv").stat().st_size > 0


def test_cases_identical_to_local_run(runs):
    local, remote = runs
    assert (remote / "results" / "cases.csv").read_bytes() == (local / "results" / "cases.csv").read_bytes()
