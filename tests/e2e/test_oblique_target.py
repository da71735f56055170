"""End to end: Chung & Ooi's tests 4-6 through the registry's oblique_wall scene on the real LIGGGHTS (tests
1-3, 7, 8: test_chung_ooi_1to8.py).

The library path of ``snakemake --cores 2 oblique`` (plan, LIGGGHTS per batch,
replica, table) at 200 steps per contact (the target runs 1000), and the
convergence study on two settings.  Tolerances next to each assertion.
"""

import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from mastercurve.io.batch import simulate_batch
from mastercurve.studies import impact_convergence as conv
from mastercurve.studies.chung_ooi import impact_table, load_config, plan_impacts, replicate

from conftest import REPO

pytestmark = pytest.mark.liggghts
N = 200  # steps per contact here
E_T_CONSTANT = 0.46  # LIGGGHTS' e_t error is about C / N, C <= 0.46 (results/oblique_convergence.json: 0.07-0.46)


@pytest.fixture(scope="module")
def table(tmp_path_factory, liggghts):
    work = tmp_path_factory.mktemp("oblique")
    plan = plan_impacts(load_config(REPO / "config" / "chung_ooi_2011.yaml"), steps_per_contact=N,
                        tests=(4, 5, 6))  # tests 1-3, 7, 8: tests/e2e/test_chung_ooi_1to8.py
    path = work / "plan.csv"
    plan.to_csv(path, index=False)
    plan = pd.read_csv(path)  # as the workflow reads it back: the CSV round trip keeps every double
    states = pd.concat([simulate_batch(rows, work / f"b{b}") for b, rows in plan.groupby("batch")])
    return impact_table(plan, states, replicate(plan))


def test_every_case_left_and_replica_is_bit_identical(table):
    assert len(table) == 150  # tests 4 (2 materials x 17 angles), 5 (2 x 12), 6 (17), each under 2 settings
    assert (table["status"] == "ok").all(), table.loc[table["status"] != "ok", ["test", "status"]]
    assert table["replica_identical"].all()  # every dumped column equal: tolerance 0
    for q in ("e_n", "e_t", "spin", "rebound_angle"):
        np.testing.assert_array_equal(table[f"{q}_liggghts"], table[f"{q}_replica"])


def test_sliding_regime_matches_gross_sliding_limit(table):
    sliding = table[(table["incidence_deg"] > table["threshold_rigid_deg"] + 5.0) & (table["test"] != 6)]
    assert sliding["sliding_theory"].all() and len(sliding) == 64
    d = (sliding["e_t_liggghts"] - sliding["e_t_theory"]).abs()
    # the limit with LIGGGHTS' own e_n: within the discretisation error C / N (N = 200: 2.3e-3)
    assert d.max() < E_T_CONSTANT / N, d.max()
    elastic = sliding["test"] == 5  # e = 1, every step slides: round-off (measured 4.6e-15)
    assert sliding.loc[elastic, "slides_throughout"].all()
    assert d[elastic].max() < 1e-13
    textbook4 = (sliding["test"] == 4) & (sliding["setting"] == "textbook")
    assert d[textbook4].max() < 2e-5  # measured 5.3e-7 at N = 1000 (the start-up stick phase, O(dt))
    # spin: short of the limit by the lever arm R - delta/2 (a few 1e-3 here, test 5 polyethylene 1.1e-2)
    deficit = 1.0 - sliding["spin_liggghts"] / sliding["spin_theory"]
    assert ((deficit > 0.0) & (deficit < 0.02)).all(), deficit.describe()


def test_rolling_regime_is_not_the_rigid_limit(table):
    """Below the threshold LIGGGHTS' elastic spring makes the contact point recoil; the rigid limit rolls."""
    t4 = table[(table["test"] == 4) & (table["incidence_deg"] <= 15.0)]
    assert (t4["rebound_angle_theory"].abs() < 1e-12).all()  # rolling: u' = 0
    assert (t4["rebound_angle_liggghts"].abs() > 0.3).all()  # measured 0.48-5.5 deg (N = 200), signs both ways


@pytest.mark.usefixtures("liggghts")
def test_convergence_first_order_and_replica_identical(tmp_path):
    settings = {k: conv.SETTINGS[k] for k in ("hooke e=0.5 textbook", "hertz e=0.5 textbook")}
    records = conv.convergence_study(settings, steps=(100, 200, 400), reference_steps=3200, workdir=tmp_path)
    assert records["replica_identical"].all()  # LIGGGHTS at every N: tolerance 0
    summary = conv.summarise(records)
    for name in settings:
        for q in conv.QUANTITIES:
            p = summary["settings"][name][q]["order"]
            assert 0.8 <= p <= 1.3, (name, q, p)  # first order as the normal direction (measured 1.03-1.07)


def test_snakemake_target_is_wired(tmp_path):
    """``snakemake -n oblique`` plans plan, two batches, replica, table, figures and the convergence study.

    The plan and the batches are the rules every study shares (``plan``, ``simulate_batch``), in results/oblique/.
    """
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--cores", "2", "oblique", "--directory",
                          str(tmp_path), "--snakefile", str(REPO / "Snakefile")], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
    stats = dict(line.split() for line in out.stdout.split("Job stats:")[1].split("total")[0].splitlines()[3:]
                 if line.strip())
    assert stats == {"plan": "1", "simulate_batch": "2", "oblique_replica": "1", "oblique_table": "1",
                     "oblique_figures": "1", "oblique_convergence": "1", "oblique": "1"}
    for path in ("results/oblique/plan.csv", "results/oblique/batches/b000/states.csv",
                 "results/oblique/batches/b001/states.csv"):
        assert path in out.stdout
    for figure in ("oblique_test4.png", "oblique_tests56.png", "oblique_tests123.png", "oblique_tests78.png"):
        assert figure in out.stdout


def test_liggghts_threshold_below_the_rigid_one(table):
    """Test 5 (e = 1): LIGGGHTS slides in every step exactly above its own threshold (eq 7 of sliding.py, 61.4 and
    61.7 deg), so at 63.4 deg it gives the gross-sliding e_t where the rigid limit (64.5 deg) would roll."""
    t5 = table[table["test"] == 5]
    np.testing.assert_array_equal(t5["slides_throughout"], t5["incidence_deg"] > t5["threshold_liggghts_deg"])
    between = t5[(t5["incidence_deg"] > t5["threshold_liggghts_deg"]) & ~t5["sliding_theory"]]
    assert len(between) == 4  # 63.4 deg, both materials, both settings
    gross = 1.0 - between["friction"] * (1.0 + between["e_n_liggghts"]) / np.tan(np.radians(between["incidence_deg"]))
    assert (between["e_t_liggghts"] - gross).abs().max() < 1e-13  # round-off (every step capped at mu Fn)
    assert (between["psi_out_liggghts"] < 0.0).all()  # the contact point leaves backwards
