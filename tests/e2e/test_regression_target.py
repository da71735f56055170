"""End to end: `snakemake --cores 2 regression` with the real LIGGGHTS, passing and failing on purpose.

Runs in a scratch working directory holding copies of config/regression.yaml and
the golden, so a perturbed golden never touches the repository's.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO

CONFIG = Path("config/regression.yaml")
GOLDEN = Path("tests/golden/coefficients.json")

pytestmark = pytest.mark.liggghts


def snakemake(workdir, *targets, env=None):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir), "--cores", "2", *targets]
    return subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, **(env or {})})


def write_golden(workdir, golden):
    (workdir / GOLDEN).write_text(json.dumps(golden, indent=2))


def row(stdout, name):
    """Cells of the comparison table's row ``name``."""
    return next(line for line in stdout.splitlines() if line.startswith(name + " ")).split()


@pytest.fixture(scope="module")
def run(tmp_path_factory, liggghts):
    work = tmp_path_factory.mktemp("regression")
    for path in (CONFIG, GOLDEN):
        (work / path).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(REPO / path, work / path)
    proc = snakemake(work, "regression")
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "regression: PASSED" in proc.stdout
    return work, proc.stdout


@pytest.fixture
def workdir(run):
    return run[0]


@pytest.fixture
def golden():
    return json.loads((REPO / GOLDEN).read_text())


def test_committed_golden_passes_bit_for_bit(run, golden):
    workdir, report = run
    for name in ("a3", "a2", "a1", "a0", "residual_rms", "residual_max"):
        # same binary, same config: the same doubles (the table prints a difference of exactly 0)
        assert row(report, name)[3] == "+0.000e+00" and row(report, name)[5] == "ok"
    assert golden["liggghts"]["version"] in report
    assert "paper eq 11" in report and "verdict:" in report
    # the regression never writes the default run's table
    assert not (workdir / "results/cases.csv").exists()
    # its study's own plan, batches and tables, in the one DAG (no nested snakemake)
    for path in ("plan.csv", "batches/b000/states.csv", "references.csv", "cases.csv", "fit.json", "liggghts.json"):
        assert (workdir / "results/regression" / path).exists(), path


def test_golden_beyond_tolerance_fails(workdir, golden):
    tol = golden["tolerances"]["tolerance"]["a2"]
    golden["fit"]["coefficients"]["a2"] += 2.0 * tol
    write_golden(workdir, golden)
    proc = snakemake(workdir, "regression")
    assert proc.returncode != 0
    cells = row(proc.stdout, "a2")
    assert cells[-1] == "DRIFT" and float(cells[3]) == pytest.approx(-2.0 * tol, rel=1e-3)  # 4 digits printed
    assert "regression: FAILED" in proc.stdout and "regression_update" in proc.stdout


def test_golden_within_tolerance_passes(workdir, golden):
    tol = golden["tolerances"]["tolerance"]["residual_max"]
    golden["fit"]["residual_max"] -= 0.5 * tol
    golden["fit"]["coefficients"]["a3"] += 0.5 * golden["tolerances"]["tolerance"]["a3"]
    write_golden(workdir, golden)
    proc = snakemake(workdir, "regression")
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "regression: PASSED" in proc.stdout and row(proc.stdout, "a3")[-1] == "ok"


def test_other_binary_via_environment_and_update(workdir, golden, tmp_path):
    wrapper = tmp_path / "my-liggghts"
    wrapper.write_text(f'#!/bin/sh\nexec {shutil.which("liggghts")} "$@"\n')
    wrapper.chmod(0o755)
    write_golden(workdir, golden)
    proc = snakemake(workdir, "regression", env={"MASTERCURVE_LIGGGHTS": str(wrapper)})
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    # a new binary re-runs the regression's plan and every batch with it, and the report names it
    output = proc.stdout + proc.stderr
    assert "rule regression_provenance" in output and "rule plan" in output
    assert "results/regression/batches/b000/states.csv" in output and "results/regression/batches/b001/states.csv" in output
    assert f"now    : {golden['liggghts']['version']} ({wrapper})" in proc.stdout
    log = (workdir / "results/logs/regression_provenance.log").read_text()
    assert str(wrapper) in log
    # regenerating the golden shows old and new values and records the binary
    proc = snakemake(workdir, "regression_update", env={"MASTERCURVE_LIGGGHTS": str(wrapper)})
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "old golden:" in proc.stdout and "new golden:" in proc.stdout
    new = json.loads((workdir / GOLDEN).read_text())
    assert new["liggghts"]["binary"] == str(wrapper)
    assert new["fit"]["coefficients"] == golden["fit"]["coefficients"]  # same LIGGGHTS underneath: bit for bit
