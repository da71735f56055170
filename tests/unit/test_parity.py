"""The paper's Fig. 3 as numbers (mastercurve.parity): which cases, which predictors, which offsets."""

import numpy as np
import pandas as pd
import pytest

from mastercurve.studies.parity import E_RANGES, PREDICTORS, offsets, parity_summary, parity_table
from mastercurve.physics.linear import PI_CRITICAL, restitution_of_damping_ratio
from mastercurve.physics.paper import EQ11_COEFFICIENTS, restitution_eq11, restitution_eq14_of_pi


def cases_table():
    """A cases.csv-shaped table: one material, Pi over 0-1.2, e_liggghts on the gravity-free exact curve."""
    pi = np.linspace(0.0, 1.2, 25)
    rho, kappa, d = 2500.0, 1e4, 1e-3
    e = restitution_of_damping_ratio(pi / PI_CRITICAL)
    rows = pd.DataFrame({"case_id": np.arange(pi.size), "scene": "contact", "status": "ok", "limit_force": False,
                         "Pi": pi, "rho": rho, "kappa": kappa, "diameter": d,
                         "eta": pi * np.sqrt(rho * kappa * d ** 3), "e_liggghts": e, "e_exact": e})
    extra = rows.iloc[:3].copy()  # rows the master curve is not fitted to
    extra["scene"] = ["full_drop", "contact", "contact"]
    extra["status"] = ["ok", "stuck", "ok"]
    extra["limit_force"] = [False, False, True]
    return pd.concat([rows, extra], ignore_index=True)


def test_table_uses_the_fitted_cases_and_the_physics_functions():
    cases = cases_table()
    table = parity_table(cases, EQ11_COEFFICIENTS)
    # only contact, ok, limitForce off, 0 <= Pi <= 1 (eq 11's range): 21 of the 25 even points
    assert len(table) == 21 and table["Pi"].max() == pytest.approx(1.0)
    assert np.array_equal(table["e_eq11"], restitution_eq11(table["Pi"]))
    # eq 14 of (eta, rho, kappa, D) is eq 14 of Pi alone (same formula divided through): round-off only
    np.testing.assert_allclose(table["e_eq14"], restitution_eq14_of_pi(table["Pi"]), rtol=1e-12)
    # the fit evaluated with the paper's coefficients is eq 11
    assert np.array_equal(table["e_fit"], table["e_eq11"])
    assert set(PREDICTORS) <= set(table.columns)


def test_offsets_signs_and_worst():
    got = offsets([0.1, 0.25, 0.3], [0.2, 0.2, 0.3])
    assert got["n"] == 3
    assert got["mean"] == pytest.approx(-0.05 / 3, abs=1e-15)
    assert got["min"] == pytest.approx(-0.1, abs=1e-15)
    assert got["worst"] == pytest.approx(-0.1, abs=1e-15)  # |-0.1| > 0.05
    assert got["max_abs"] == pytest.approx(0.1, abs=1e-15)
    assert got["mean_relative"] == pytest.approx((-0.5 + 0.25 + 0.0) / 3, abs=1e-15)
    assert got["fraction_below"] == pytest.approx(1 / 3, abs=1e-15)
    assert offsets([np.nan], [0.1])["n"] == 0


def test_summary_ranges_partition_the_cases():
    table = parity_table(cases_table(), EQ11_COEFFICIENTS)
    summary = parity_summary(table)
    ranges = summary["ranges"]
    assert list(ranges) == list(E_RANGES)
    # every case in exactly one range; e = 1 (Pi = 0) in the upper one
    assert sum(r["n_cases"] for r in ranges.values()) == len(table)
    low = table[table["e_liggghts"] < 0.2]
    assert ranges["0-0.2"]["n_cases"] == len(low) > 0
    # e_liggghts is the gravity-free exact curve here: eq 14 (its rounded form) under-predicts it
    # at every Pi > 0 (equal at Pi = 0, e = 1, the one case of the upper range not below)
    assert ranges["0-0.2"]["e_eq14"]["fraction_below"] == 1.0
    upper = ranges["0.2-1.0"]
    assert upper["e_eq14"]["fraction_below"] == (upper["n_cases"] - 1) / upper["n_cases"]
    for r in ranges.values():
        assert r["e_eq14"]["worst"] < 0.0 and r["e_exact"]["max_abs"] == 0.0
