"""End to end: `snakemake --cores 2` on a tiny config with the real LIGGGHTS binary."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mastercurve.pipeline.cases import CASE_COLUMNS, read_cases

from conftest import REPO

TINY = Path(__file__).with_name("tiny.yaml")
STEPS_PER_CONTACT = 512  # as in tiny.yaml
# LIGGGHTS' scheme is first order in dt: |e - e_exact| ~ C / N with C about 0.6
# measured over the paper's ranges (docs/accuracy.md); 1 / N leaves a margin.
TOLERANCE_EXACT = 1.0 / STEPS_PER_CONTACT

pytestmark = pytest.mark.liggghts


def snakemake(workdir, *args):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir), "--cores", "2",
           "--configfile", str(TINY), *args]
    return subprocess.run(cmd, capture_output=True, text=True)


@pytest.fixture(scope="module")
def run(tmp_path_factory, liggghts):
    workdir = tmp_path_factory.mktemp("pipeline")
    proc = snakemake(workdir)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return workdir


def test_outputs_exist(run):
    for name in ("cases.csv", "fit.json", "master_curve.png", "sweeps.png", "plan.csv", "parity.png", "parity.json"):
        assert (run / "results" / name).stat().st_size > 0, name


def test_case_table_contract(run):
    cases = read_cases(run / "results" / "cases.csv")
    assert list(cases.columns) == CASE_COLUMNS
    assert len(cases) == 2 * 2 * 2 * 6 + 2
    assert set(cases["status"]) <= {"ok", "stuck", "invalid"}


def test_liggghts_against_exact_and_replica(run):
    cases = read_cases(run / "results" / "cases.csv")
    ok = cases[cases["status"] == "ok"]
    assert len(ok) >= 30
    assert np.max(np.abs(ok["e_liggghts"] - ok["e_exact"])) <= TOLERANCE_EXACT
    contact = ok[ok["scene"] == "contact"]
    # same doubles through the same operations: LIGGGHTS and the replica agree bit for bit
    assert (contact["e_liggghts"] == contact["e_numpy"]).all()
    # full drop: the replica skips the free fall exactly, round-off over ~1e6 steps (1e-10)
    full = ok[ok["scene"] == "full_drop"]
    assert np.max(np.abs(full["e_liggghts"] - full["e_numpy"])) <= 1e-10


def test_full_drop_equals_shortcut(run):
    cases = read_cases(run / "results" / "cases.csv")
    group = cases[cases["group"] == "full_drop"].set_index("scene")
    assert group.loc["full_drop", "status"] == group.loc["contact", "status"] == "ok"
    # both are discretisations of the same contact: within the discretisation tolerance
    assert abs(group.loc["full_drop", "e_liggghts"] - group.loc["contact", "e_liggghts"]) <= TOLERANCE_EXACT


def test_statuses_follow_the_physics(run):
    cases = read_cases(run / "results" / "cases.csv")
    contact = cases[cases["scene"] == "contact"]
    # beyond critical damping (Pi = 2 > 1.447) every sphere stays on the wall
    assert (contact.loc[contact["Pi"] == 2.0, "status"] == "stuck").all()
    # softest, heaviest, largest: peak overlap beyond the radius -> invalid, with its reason
    soft = contact[(contact["kappa"] == 1e3) & (contact["rho"] == 5000) & (contact["diameter"] == 1e-2)
                   & (contact["Pi"] == 0.0)]
    assert soft["status"].item() == "invalid" and "overlap" in soft["reason"].item()


def test_fit_json(run):
    fit = json.loads((run / "results" / "fit.json").read_text())
    assert fit["fit"]["pi_range"] == [0.0, 1.0]
    assert set(fit["fit"]["coefficients"]) == {"a3", "a2", "a1", "a0"}
    assert fit["fit"]["coefficients"]["a0"] == pytest.approx(1.0, abs=0.02)  # e(0) = 1


def test_parity_json(run):
    # the paper's Fig. 3 in numbers: every fitted case in one of the two ranges of e
    parity = json.loads((run / "results" / "parity.json").read_text())
    fit = json.loads((run / "results" / "fit.json").read_text())
    ranges = parity["ranges"]
    assert sum(r["n_cases"] for r in ranges.values()) == fit["fit"]["n_points"]
    assert ranges["0-0.2"]["n_cases"] > 0  # tiny.yaml's Pi = 0.9 rebounds with e about 0.1
    for r in ranges.values():
        # the exact solution predicts LIGGGHTS within the scheme's error (1/N, as above)
        assert r["e_exact"]["max_abs"] <= TOLERANCE_EXACT


def test_rerun_does_nothing(run):
    proc = snakemake(run, "--dry-run")
    assert proc.returncode == 0 and "Nothing to be done" in proc.stdout + proc.stderr
