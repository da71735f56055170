"""End to end: Hertz groups through `snakemake` with the real LIGGGHTS, against the RK4 reference."""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mastercurve.pipeline.cases import CASE_COLUMNS, read_cases

REPO = Path(__file__).resolve().parents[2]
CONFIG = Path(__file__).with_name("hertz_tiny.yaml")
STEPS_PER_CONTACT = 1024  # as in hertz_tiny.yaml, per undamped Hertz contact time
# LIGGGHTS' scheme with the Hertz force is first order: |e - e_ref| <= C / N with C = 0.22
# measured over e in [0.1, 1], v0 in [0.3, 14] m/s and both models (results/hertz_precision.json);
# 0.3 / N leaves a margin.  The RK4 reference (8000 steps per contact) adds < 3e-6.
TOLERANCE_REFERENCE = 0.3 / STEPS_PER_CONTACT + 3e-6

pytestmark = pytest.mark.liggghts


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    if shutil.which("liggghts") is None:
        pytest.fail("LIGGGHTS is not installed: end-to-end tests need the real binary (make install)")
    workdir = tmp_path_factory.mktemp("hertz")
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir), "--cores", "2",
           "results/cases.csv", "--configfile", str(CONFIG)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    decks = sorted((workdir / "results" / "batches").glob("*/segment_*.in"))
    text = "".join(d.read_text() for d in decks)
    assert "model hertz tangential" in text and "model hertz/stiffness tangential" in text
    return read_cases(workdir / "results" / "cases.csv")


def test_columns_and_status(cases):
    assert list(cases.columns) == CASE_COLUMNS
    assert set(cases["model"]) == {"hertz", "hertz_stiffness"}
    assert (cases["status"] == "ok").all(), cases.loc[cases["status"] != "ok", ["case_id", "reason"]]


def test_liggghts_equals_replica_bitwise(cases):
    """The NumPy replica with the Hertz force reproduces LIGGGHTS' final frame to the last bit."""
    np.testing.assert_array_equal(cases["e_liggghts"].to_numpy(), cases["e_numpy"].to_numpy())


def test_liggghts_against_rk4_reference_at_several_speeds(cases):
    """|e_liggghts - e_RK4| <= 0.3 / N + 3e-6 for every case (gravity in both)."""
    assert cases["impact_speed"].round(6).nunique() >= 3
    err = np.abs(cases["e_liggghts"] - cases["e_exact"])
    assert err.max() <= TOLERANCE_REFERENCE, cases.loc[err.idxmax()]


def test_model_hertz_returns_requested_e(cases):
    """Without gravity the RK4 reference is the requested e (< 3e-6); LIGGGHTS is off only by dt and gravity."""
    hz = cases[(cases["model"] == "hertz") & ~cases["limit_force"].astype(bool)]
    np.testing.assert_allclose(hz["e_exact_no_gravity"], hz["e_requested"], atol=3e-6)
    gravity_effect = np.abs(hz["e_exact"] - hz["e_requested"])
    assert np.all(np.abs(hz["e_liggghts"] - hz["e_requested"]) <= TOLERANCE_REFERENCE + gravity_effect)
    # gravity lowers e, more at the slow impact (v0 = 1 m/s) than at 4.4 m/s
    slow, fast = hz[hz["h0"] < 0.5], hz[hz["h0"] > 0.5]
    assert (gravity_effect[slow.index].mean() > gravity_effect[fast.index].mean())


def test_limit_force_gives_higher_e(cases):
    lf = cases[(cases["model"] == "hertz") & cases["limit_force"].astype(bool)]
    # the zero-force end gives a higher e, by more than the discretisation error (e = 0.8: +0.008)
    assert len(lf) == 2 and np.all(lf["e_liggghts"] - lf["e_requested"] > TOLERANCE_REFERENCE)


def test_hertz_stiffness_depends_on_speed(cases):
    """hertz/stiffness: undamped e = 1; damped e falls with the impact speed (alpha ~ v0^(1/5))."""
    hs = cases[cases["model"] == "hertz_stiffness"]
    undamped = hs[hs["gamman_hertz"] == 0]
    np.testing.assert_allclose(undamped["e_exact_no_gravity"], 1.0, atol=1e-9)  # undamped Hertz: energy kept
    damped = hs[hs["gamman_hertz"] > 0].sort_values("impact_speed")
    assert damped["e_liggghts"].iloc[0] > damped["e_liggghts"].iloc[1] + 0.01
    ratio = damped["Pi_hertz"].iloc[1] / damped["Pi_hertz"].iloc[0]
    speeds = damped["impact_speed"].to_numpy()
    assert ratio == pytest.approx((speeds[1] / speeds[0]) ** 0.2, rel=1e-12)
