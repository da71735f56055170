"""Interrupted runs lose nothing, and runs are deterministic (real LIGGGHTS, real kills).

* Determinism: two runs of tests/e2e/interrupt.yaml in fresh directories give
  byte-identical ``results/cases.csv`` and ``results/fit.json``.
* Interrupted: the whole Snakemake process group is killed with SIGKILL (no
  clean-up at all) while LIGGGHTS runs a batch and after another batch has
  finished; ``snakemake --unlock`` (SIGKILL leaves Snakemake's lock behind),
  then the same command completes only the missing batches and gives the same
  bytes as the uninterrupted run.
"""

import os
from base64 import urlsafe_b64encode
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import REPO

pytestmark = pytest.mark.liggghts

HERE = Path(__file__).resolve().parent
CONFIG = HERE / "interrupt.yaml"
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
TARGETS = ["results/cases.csv", "results/fit.json"]
N_BATCHES = 3


def command(workdir, *extra):
    """The command a user types (targets first: ``--configfile`` takes every word after it)."""
    return [str(SNAKEMAKE), *TARGETS, "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
            "--cores", "2", *extra, "--configfile", str(CONFIG)]


def run(workdir, *extra):
    proc = subprocess.run(command(workdir, *extra), capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout + proc.stderr


def outputs(workdir):
    return {name: (workdir / name).read_bytes() for name in TARGETS}


def recorded_done(workdir):
    """Batches whose states.csv exists and whose job Snakemake has recorded as finished.

    Between a batch writing its states.csv and Snakemake recording the job, the job's
    incomplete marker (``.snakemake/incomplete/<urlsafe base64 of the output path>``)
    is still there; a kill in that window rightly has the batch rerun
    (``rerun-incomplete``), so it does not count as finished.
    """
    markers = workdir / ".snakemake" / "incomplete"
    done = set()
    for path in (workdir / "results" / "batches").glob("*/states.csv"):
        key = urlsafe_b64encode(str(path.relative_to(workdir)).encode()).decode()
        if not (markers / key).exists():
            done.add(path.parent.name)
    return done


def liggghts_running(pgid):
    """True if a LIGGGHTS process of process group ``pgid`` is alive."""
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)
            comm, rest = fields[0].split("(", 1)[1], fields[1].split()
        except (OSError, IndexError):
            continue
        if comm.startswith("liggghts") and int(rest[2]) == pgid and rest[0] != "Z":
            return True
    return False


@pytest.fixture(scope="module")
def reference(tmp_path_factory, liggghts):
    workdir = tmp_path_factory.mktemp("uninterrupted")
    run(workdir)
    return workdir


def test_two_runs_byte_identical(reference, tmp_path):
    run(tmp_path)
    assert outputs(tmp_path) == outputs(reference)
    states = sorted((reference / "results" / "batches").glob("*/states.csv"))
    assert len(states) == N_BATCHES
    for path in states:
        assert (tmp_path / path.relative_to(reference)).read_bytes() == path.read_bytes()


def test_killed_run_resumes_to_identical_results(reference, tmp_path):
    batches = tmp_path / "results" / "batches"
    proc = subprocess.Popen(command(tmp_path), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            if recorded_done(tmp_path) and liggghts_running(proc.pid):
                break
            assert proc.poll() is None, "the run ended before it could be killed mid-batch"
            time.sleep(0.05)
        else:
            pytest.fail("no LIGGGHTS batch running after a finished one within 120 s")
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.wait()
    assert proc.returncode == -signal.SIGKILL
    done = {name: ((batches / name / "states.csv").stat().st_mtime_ns, (batches / name / "states.csv").read_bytes())
            for name in recorded_done(tmp_path)}
    missing = {p.name for p in batches.iterdir()} - set(done)
    assert 1 <= len(done) < N_BATCHES and missing, (done.keys(), missing)
    assert not (tmp_path / "results" / "cases.csv").exists()
    # SIGKILL leaves Snakemake's lock (the same command would stop with LockException: "... --unlock")
    assert list((tmp_path / ".snakemake" / "locks").iterdir())
    subprocess.run(command(tmp_path, "--unlock"), check=True, capture_output=True, timeout=120)
    log = run(tmp_path)
    # only the missing batches ran again; the finished ones were not touched
    # each batch job announces itself with the rule's message: "LIGGGHTS batch b00k (progress in ...)"
    assert log.count("LIGGGHTS batch b") == N_BATCHES - len(done), log[-3000:]
    for name, (mtime, data) in done.items():
        path = batches / name / "states.csv"
        assert path.stat().st_mtime_ns == mtime and path.read_bytes() == data
    assert outputs(tmp_path) == outputs(reference)
