"""End to end: Chung & Ooi's tests 1, 2, 3, 7 and 8 through the registry's scenes on the real LIGGGHTS.

The library path of ``snakemake --cores 2 oblique`` (plan, LIGGGHTS per batch, replica, table) at
N = 200 steps per contact (the target runs 1000): tests 2 and 3 on ``oblique_wall``, tests 1, 7
and 8 on ``oblique_spheres``, tests 1 and 2 with a time series dumped every step.  Tolerances and
their reasons next to each assertion.
"""

import numpy as np
import pandas as pd
import pytest

from mastercurve.io.batch import simulate_batch
from mastercurve.studies.chung_ooi import PEAKS, impact_table, load_config, plan_impacts, replicate

from conftest import REPO

pytestmark = pytest.mark.liggghts
N = 200  # steps per contact here
# LIGGGHTS' e with model hertz is first order: |e - e_ref| <= 0.24 / N for N >= 256 (models/normal/hertz.py,
# docs/hertz.md); at N = 200 measured 0.253 / N (e = 0.2, limitForce off)
E_N_CONSTANT = 0.3


@pytest.fixture(scope="module")
def table(tmp_path_factory, liggghts):
    work = tmp_path_factory.mktemp("chung")
    plan = plan_impacts(load_config(REPO / "config" / "chung_ooi_2011.yaml"), steps_per_contact=N,
                        tests=(1, 2, 3, 7, 8))
    path = work / "plan.csv"
    plan.to_csv(path, index=False)
    plan = pd.read_csv(path)  # as the workflow reads it back
    states = pd.concat([simulate_batch(rows, work / f"b{b}") for b, rows in plan.groupby("batch")])
    return impact_table(plan, states, replicate(plan))


def test_every_case_left_and_replica_is_bit_identical(table):
    # tests 1, 2: 2 materials, defaults only; 3: 2 x 5 e; 7, 8: 2 x 17 angles; 3, 7, 8 under 2 settings
    assert len(table) == 2 + 2 + 2 * (10 + 34 + 34)
    assert (table["status"] == "ok").all(), table.loc[table["status"] != "ok", ["test", "status"]]
    assert table["replica_identical"].all()  # every dumped column and every peak of the series: tolerance 0
    for q in ("e_n", "spin", "v_t", "psi_out", "spin_change") + PEAKS:
        sel = table[f"{q}_liggghts"].notna()
        np.testing.assert_array_equal(table.loc[sel, f"{q}_liggghts"], table.loc[sel, f"{q}_replica"])


def test_elastic_peaks_match_hertz(table):
    """Tests 1, 2 against the Hertz closed forms (physics.hertz.hertz_elastic_impact)."""
    t12 = table[table["test"].isin([1, 2])]
    assert len(t12) == 4 and t12["contact_time_s_liggghts"].notna().all()
    # duration counted in steps with a force: resolution one step (dt = t_c / N by construction; measured 0 steps)
    steps_off = (t12["contact_time_s_liggghts"] - t12["contact_time_s_theory"]) / t12["time_resolution_s"]
    assert steps_off.abs().max() <= 1.0 + 1e-9, steps_off
    rel = {q: (t12[f"{q}_liggghts"] / t12[f"{q}_theory"] - 1.0).abs().max() for q in PEAKS}
    # peaks sampled at the frames: a peak between two frames is missed by at most (F/m*) (dt/2)^2 / 2, i.e.
    # 1.35 / N^2 of the overlap (eq in docs/oblique.md), 3/2 of that in F ~ delta^(3/2); Verlet's own error is
    # O(1/N^2) too.  Measured at N = 200: overlap 0.91 / N^2, force 1.37 / N^2, interpolated duration 0.51 / N^2
    assert rel["overlap_max_m"] < 1.5 / N ** 2, rel
    assert rel["force_max_N"] < 2.25 / N ** 2, rel
    assert rel["contact_time_interp_s"] < 1.0 / N ** 2, rel


def test_restitution_against_requested_and_own_law(table):
    t3 = table[table["test"] == 3]
    d = (t3["e_n_liggghts"] - t3["e_n_theory"]).abs()
    assert d.max() < E_N_CONSTANT / N, d.max()  # first-order scheme error (see E_N_CONSTANT)
    elastic = t3["e_requested"] == 1.0
    # no dashpot: only Verlet's energy error, O(1/N^2) or better (measured 7.6e-9 at N = 200, 2.8e-11 at 1000)
    assert (t3.loc[elastic, "e_n_liggghts"] - 1.0).abs().max() < 1.0 / N ** 2
    default = ~t3["limit_force"]
    # limitForce off: LIGGGHTS gives the requested e back (dt -> 0, Antypov & Elliott 2011) within the scheme error
    assert (t3.loc[default, "e_n_liggghts"] - t3.loc[default, "e_requested"]).abs().max() < E_N_CONSTANT / N
    # limitForce on: more than requested (the attractive tail is cut), measured +0.124 at e = 0.2
    low = t3["limit_force"] & (t3["e_requested"] == 0.2)
    assert (t3.loc[low, "e_n_liggghts"] - 0.2 > 0.1).all()


def test_equal_and_opposite_spins_change_nothing_tangential(table):
    """Test 7: the contact points move together (u_0 = 0): LIGGGHTS' relative velocity at the contact,
    vt - delta x (cr_i w_i + cr_j w_j) / r, is exactly zero (cr_i = cr_j for identical spheres, w_j = -w_i), so
    no tangential force acts in any step: spin and tangential velocity unchanged to the last bit."""
    t7 = table[table["test"] == 7]
    assert len(t7) == 68
    np.testing.assert_array_equal(t7["spin_liggghts"], t7["spin0"])  # tolerance 0
    np.testing.assert_array_equal(t7["v_t_liggghts"], 0.0)
    np.testing.assert_array_equal(t7["spin_theory"], t7["spin0"])
    assert (t7["e_n_liggghts"] - t7["e_n_theory"]).abs().max() < E_N_CONSTANT / N


def test_small_sphere_on_heavy_one_sliding_regime(table):
    """Test 8 in the rigid sliding regime (psi_in above 3.5 (1 + e) plus a margin): the spin change against the
    rigid two-sphere limit at LIGGGHTS' own e_n.  textbook settings: short by the lever arm R - delta/2 only
    (measured 0.2-0.9 %); defaults: the tangential damping added after the Coulomb cap (behaviour (a)) spins the
    sphere up beyond the Coulomb limit (measured +13 to +18 %)."""
    t8 = table[table["test"] == 8]
    sliding = t8[t8["psi_in"].abs() > 3.5 * (1.0 + t8["e_n_liggghts"]) + 1.0]
    assert sliding["sliding_theory"].all() and len(sliding) == 16
    ratio = sliding["spin_change_liggghts"] / sliding["spin_change_theory"]
    textbook = sliding["setting"] == "textbook"
    assert ((ratio[textbook] > 0.98) & (ratio[textbook] < 1.0)).all(), ratio[textbook]
    assert (ratio[~textbook] > 1.1).all(), ratio[~textbook]
