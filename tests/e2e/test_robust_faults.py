"""LIGGGHTS missing or failing, and broken dumps: the batch fails loudly, the other batches are kept.

Faults are injected by tests/e2e/liggghts_fault.sh, which runs the real
LIGGGHTS on a corrupted deck (or corrupts a dump LIGGGHTS wrote).  Only the
"non-zero exit without an ERROR line" message uses a stand-in,
tests/e2e/fake_liggghts_exit1.sh.
"""

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from mastercurve.io.batch import simulate_batch, write_states
from mastercurve.io.dump import DumpError
from mastercurve.io.runner import BINARY_ENV, LiggghtsError
from mastercurve.pipeline.plan import batch_name, plan_cases

from conftest import REPO

pytestmark = pytest.mark.liggghts

HERE = Path(__file__).resolve().parent
FAULT = HERE / "liggghts_fault.sh"
EXIT1 = HERE / "fake_liggghts_exit1.sh"
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
# three materials, one batch each (the faults hit segment 1 of a batch, or its last dump)
CONFIG = {"timestep": {"steps_per_contact": 64}, "sweep_groups": [], "min_batches": 3,
          "groups": [{"name": "a", "kappa": 1.0e4, "rho": 2500, "diameter": 0.001, "Pi": [0.0, 0.3, 0.6]},
                     {"name": "b", "kappa": 1.0e3, "rho": 1000, "diameter": 0.002, "Pi": [0.0, 0.3, 0.6]},
                     {"name": "c", "kappa": 1.0e5, "rho": 5000, "diameter": 0.0005, "Pi": [0.0, 0.3, 0.6]}]}
LOG = r"; log: /\S+/b000/liggghts\.log"

FAULTS = [
    ("unknown_command", LiggghtsError,
     r"^batch b000: LIGGGHTS failed \(exit code 1\): ERROR: Unknown command: this_is_not_a_command .*" + LOG + "$"),
    ("error_in_log", LiggghtsError,
     r"^batch b000: LIGGGHTS failed \(exit code 0\): ERROR: injected by liggghts_fault\.sh" + LOG + "$"),
    ("lost_atoms", LiggghtsError, r"^batch b000: LIGGGHTS failed \(exit code 1\): ERROR: Lost atoms: .*" + LOG + "$"),
    ("through_wall", LiggghtsError, r"^batch b000: LIGGGHTS failed \(exit code 1\): ERROR: Lost atoms: .*" + LOG + "$"),
    ("truncate_dump", DumpError, r"^batch b000: \S+/b000/segment_1\.dump: frame 0 is truncated: 2 of 3 atom lines"
     + LOG + "$"),
    ("nan_dump", DumpError, r"^batch b000: \S+/b000/segment_1\.dump: frame 0: non-finite value in atom line 3: "
     r"'3 3 \S+ nan'" + LOG + "$"),
    ("empty_dump", DumpError, r"^batch b000: \S+/b000/segment_1\.dump: dump file is empty" + LOG + "$"),
    ("missing_column", DumpError, r"^batch b000: \S+/b000/segment_1\.dump: frame 0: columns \['vz'\] missing from "
     r"header \['id', 'type', 'z', 'vy'\]" + LOG + "$"),
]


@pytest.fixture(scope="module")
def plan(liggghts):
    return plan_cases(CONFIG)


def batch_rows(plan, batch):
    return plan[plan["batch"] == batch]


def test_fault_free_wrapper_is_the_real_liggghts(tmp_path, plan, monkeypatch):
    monkeypatch.delenv("FAULT", raising=False)
    rows = batch_rows(plan, 0)
    assert len(rows) == 3
    direct = simulate_batch(rows, tmp_path / "direct" / "b000", label="batch b000")
    wrapped = simulate_batch(rows, tmp_path / "wrapped" / "b000", binary=str(FAULT), label="batch b000")
    pd.testing.assert_frame_equal(direct, wrapped, check_exact=True)


@pytest.mark.parametrize("fault, error, message", FAULTS, ids=[f[0] for f in FAULTS])
def test_batch_fails_naming_batch_error_and_log(tmp_path, plan, monkeypatch, fault, error, message):
    monkeypatch.setenv("FAULT", fault)
    with pytest.raises(error, match=message):
        simulate_batch(batch_rows(plan, 0), tmp_path / "b000", binary=str(FAULT), label="batch b000")


def test_missing_binary_in_config(tmp_path, plan, monkeypatch):
    monkeypatch.delenv(BINARY_ENV, raising=False)
    with pytest.raises(LiggghtsError, match=r"^batch b000: LIGGGHTS executable '/nonexistent/liggghts' not found "
                       r"\(set 'liggghts' in the config or \$MASTERCURVE_LIGGGHTS\); on Debian: apt-get install "
                       r"liggghts" + LOG + r" \(not written\)$"):
        simulate_batch(batch_rows(plan, 0), tmp_path / "b000", binary="/nonexistent/liggghts", label="batch b000")


def test_missing_binary_in_environment_wins(tmp_path, plan, monkeypatch):
    monkeypatch.setenv(BINARY_ENV, str(tmp_path / "no_liggghts_here"))
    with pytest.raises(LiggghtsError, match=r"LIGGGHTS executable '\S+/no_liggghts_here' not found"):
        simulate_batch(batch_rows(plan, 0), tmp_path / "b000", binary="liggghts", label="batch b000")


def test_non_zero_exit_without_error_line(tmp_path, plan):
    # a stand-in, not LIGGGHTS: exits 1 after one line, writes no log
    with pytest.raises(LiggghtsError, match=r"^batch b000: LIGGGHTS failed \(exit code 1\): fake_liggghts_exit1\.sh: "
                       r"giving up" + LOG + "$"):
        simulate_batch(batch_rows(plan, 0), tmp_path / "b000", binary=str(EXIT1), label="batch b000")


def test_stale_dump_never_read(tmp_path, plan, monkeypatch):
    # a complete dump from an earlier run is removed before LIGGGHTS runs: a failing run cannot pass for good
    rows = batch_rows(plan, 0)
    workdir = tmp_path / "b000"
    monkeypatch.delenv("FAULT", raising=False)
    simulate_batch(rows, workdir, label="batch b000")
    assert (workdir / "segment_1.dump").exists()
    monkeypatch.setenv("FAULT", "lost_atoms")  # LIGGGHTS stops at the end of the run, before its write_dump
    with pytest.raises(LiggghtsError):
        simulate_batch(rows, workdir, binary=str(FAULT), label="batch b000")
    assert not (workdir / "segment_1.dump").exists()


def test_snakemake_keep_going_keeps_the_good_batches(tmp_path, plan):
    configfile = tmp_path / "config.yaml"
    configfile.write_text(yaml.safe_dump(dict(CONFIG, liggghts=str(FAULT))))
    workdir = tmp_path / "run"
    env = dict(os.environ, FAULT="lost_atoms", FAULT_BATCH="b001")
    env.pop(BINARY_ENV, None)
    proc = subprocess.run([str(SNAKEMAKE), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
                           "--cores", "2", "--configfile", str(configfile), "--keep-going",
                           "results/cases.csv"], capture_output=True, text=True, env=env, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Error in rule simulate_batch" in out and "results/logs/simulate_batch/b001.log" in out
    lost = "batch b001: LIGGGHTS failed (exit code 1): ERROR: Lost atoms"
    liggghts_log = f"; log: {workdir}/results/batches/b001/liggghts.log"
    job_log = (workdir / "results" / "logs" / "simulate_batch" / "b001.log").read_text()
    for text in (out, job_log):  # on the console and in the job's log
        assert lost in text and liggghts_log in text, text[-2000:]
    assert not (workdir / "results" / "batches" / "b001" / "states.csv").exists()
    assert not (workdir / "results" / "cases.csv").exists()
    # the other batches ran to the end and hold what LIGGGHTS gives for them when run alone
    assert sorted(plan["batch"].unique()) == [0, 1, 2]
    for batch in (0, 2):
        name = batch_name(batch)
        kept = workdir / "results" / "batches" / name / "states.csv"
        reference = tmp_path / "reference" / name
        write_states(simulate_batch(batch_rows(plan, batch), reference, label=f"batch {name}"),
                     reference / "states.csv")
        assert kept.read_bytes() == (reference / "states.csv").read_bytes(), name
        assert len(pd.read_csv(kept)) == len(batch_rows(plan, batch))
