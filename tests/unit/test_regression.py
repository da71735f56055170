"""The coefficient regression's pure logic (mastercurve.studies.regression): tolerances, comparison, tables."""

import copy

import numpy as np
import pandas as pd
import pytest

from mastercurve.physics.fit import fit_cubic
from mastercurve.physics.paper import EQ11_COEFFICIENTS, restitution_eq11
from mastercurve.studies.regression import (E_ERROR_CONSTANT, MACHINE_EPS, PAPER_ROUNDING, compare, fit_tolerances,
                                    format_comparison, format_paper_comparison, format_update, make_record,
                                    paper_comparison, settings_digest, table)
from mastercurve.studies.master_curve import COEFFICIENT_NAMES

N = 2048  # steps per contact of the synthetic records
N_STEPS = 2300
OURS = (-0.5, 1.6, -2.04, 0.996)  # a cubic of eq 11's form near our fit
SETTINGS = {"timestep": {"steps_per_contact": N}, "groups": [{"name": "g", "Pi": {"start": 0, "stop": 1, "num": 21}}]}
LIGGGHTS = {"binary": "/usr/bin/liggghts", "version": "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, test)"}


def synthetic_cases(coefficients=OURS, pi=None, wiggle=1e-3, error=1e-4):
    """A cases table of the contact scene: e on a cubic plus a smooth non-cubic wiggle, e_exact nearby."""
    pi = np.repeat(np.linspace(0.0, 1.0, 21), 5) if pi is None else np.asarray(pi)
    e = restitution_eq11(pi, coefficients) + wiggle * np.sin(7.0 * pi)
    n = pi.size
    return pd.DataFrame({"scene": "contact", "status": "ok", "limit_force": False, "Pi": pi, "e_liggghts": e,
                         "e_exact": e + error * np.cos(3.0 * pi), "steps_per_contact": np.full(n, float(N)),
                         "n_steps": np.full(n, N_STEPS)})


def fit_json(cases):
    fit = fit_cubic(cases["Pi"], cases["e_liggghts"])
    return {"form": "e = a3 Pi^3 + a2 Pi^2 + a1 Pi + a0",
            "fit": {"pi_range": [0.0, 1.0], "n_points": fit.n_points,
                    "coefficients": dict(zip(COEFFICIENT_NAMES, fit.coefficients)),
                    "residual_rms": fit.residual_rms, "residual_max": fit.residual_max}}


def record(cases=None, settings=SETTINGS):
    cases = synthetic_cases() if cases is None else cases
    return make_record(fit_json(cases), cases, settings, "config/regression.yaml", LIGGGHTS, "2026-01-01")


def test_tolerances_bound_the_worst_perturbation():
    pi = np.repeat(np.linspace(0.0, 1.0, 21), 5)
    derivation = fit_tolerances(pi, N, N_STEPS, OURS)
    tol, e_bound = derivation["tolerance"], derivation["e_bound"]
    assert e_bound == pytest.approx(E_ERROR_CONSTANT / N + N_STEPS * MACHINE_EPS, rel=1e-15)
    e = restitution_eq11(pi, OURS) + 1e-3 * np.sin(7.0 * pi)
    base = fit_cubic(pi, e)
    pinv = np.linalg.pinv(np.vander(pi, 4))
    for k, name in enumerate(COEFFICIENT_NAMES):
        # the adversarial perturbation sign(P_k) * e_bound attains the bound (up to the solve's round-off 1e-12)
        moved = fit_cubic(pi, e + e_bound * np.sign(pinv[k]))
        change = abs(moved.coefficients[k] - base.coefficients[k])
        assert change <= tol[name]
        assert change == pytest.approx(tol[name], rel=1e-9)
    rng = np.random.default_rng(6)
    for _ in range(200):  # random perturbations within the bound stay within every tolerance
        moved = fit_cubic(pi, e + rng.uniform(-e_bound, e_bound, pi.size))
        for k, name in enumerate(COEFFICIENT_NAMES):
            assert abs(moved.coefficients[k] - base.coefficients[k]) <= tol[name]
        assert abs(moved.residual_rms - base.residual_rms) <= tol["residual_rms"]
        assert abs(moved.residual_max - base.residual_max) <= tol["residual_max"]


def test_tolerance_is_first_order_in_steps():
    pi = np.linspace(0.0, 1.0, 21)
    coarse, fine = (fit_tolerances(pi, n, 0, OURS)["tolerance"] for n in (1024, 2048))
    for name in COEFFICIENT_NAMES:  # halving dt halves the bound (round-off 1e-13 aside)
        assert coarse[name] == pytest.approx(2.0 * fine[name], rel=1e-9)


def test_identical_records_pass():
    golden = record()
    result = compare(golden, record())
    assert result.passed and not result.problems
    assert [r.name for r in result.rows] == [*COEFFICIENT_NAMES, "residual_rms", "residual_max"]
    assert all(r.difference == 0.0 for r in result.rows)  # same inputs, same doubles


@pytest.mark.parametrize("name", [*COEFFICIENT_NAMES, "residual_rms", "residual_max"])
def test_drift_beyond_tolerance_fails_and_within_passes(name):
    now = record()
    tol = now["tolerances"]["tolerance"][name]
    for factor, should_pass in ((1.5, False), (-1.5, False), (0.5, True), (-0.99, True)):
        golden = copy.deepcopy(now)
        section = golden["fit"]["coefficients"] if name in COEFFICIENT_NAMES else golden["fit"]
        section[name] += factor * tol
        result = compare(golden, now)
        assert result.passed is should_pass, (name, factor)
        text = format_comparison(result, golden, now)
        assert ("regression: PASSED" in text) is should_pass
        assert ("DRIFT" in text) is not should_pass
        row = next(line for line in text.splitlines() if line.startswith(name + " "))
        assert f"{tol:.3e}" in row  # the table shows the tolerance of the row


def test_table_lists_golden_now_difference_tolerance():
    now = record()
    golden = copy.deepcopy(now)
    golden["fit"]["coefficients"]["a2"] += 0.1
    text = format_comparison(compare(golden, now), golden, now)
    header = next(line for line in text.splitlines() if line.startswith("quantity"))
    assert header.split() == ["quantity", "golden", "now", "difference", "tolerance"]
    row = next(line for line in text.splitlines() if line.startswith("a2 ")).split()
    assert float(row[1]) == pytest.approx(now["fit"]["coefficients"]["a2"] + 0.1, abs=1e-10)  # 10 decimals printed
    assert float(row[3]) == pytest.approx(-0.1, abs=1e-3)  # 3 significant digits printed
    assert row[5] == "DRIFT" and "FAILED" in text
    assert LIGGGHTS["version"] in text  # the version used now is printed


def test_structural_changes_fail():
    golden = record()
    other = copy.deepcopy(SETTINGS)
    other["groups"][0]["Pi"]["num"] = 11
    assert "regenerate the golden" in " ".join(compare(golden, record(settings=other)).problems)
    fewer = record(synthetic_cases().iloc[:-1])
    assert any("fitted points" in p for p in compare(golden, fewer).problems)
    far = record(synthetic_cases(error=2.0 * E_ERROR_CONSTANT / N))  # LIGGGHTS twice the bound from exact
    result = compare(golden, far)
    assert not result.passed and any("discretisation bound" in p for p in result.problems)


def test_settings_digest_ignores_key_order():
    assert settings_digest({"a": 1, "b": [1, 2]}) == settings_digest({"b": [1, 2], "a": 1})
    assert settings_digest({"a": 1}) != settings_digest({"a": 1.5})
    # another binary is the same regression: comparable with the same golden
    assert settings_digest({"a": 1, "liggghts": "/opt/lmp"}) == settings_digest({"a": 1, "liggghts": "liggghts"})


def test_paper_comparison_finds_the_paper_and_rejects_ours():
    on_paper = paper_comparison(synthetic_cases(EQ11_COEFFICIENTS, wiggle=0.0))
    assert on_paper["full_range"]["agree"] and len(on_paper["agreeing_pi_max"]) == len(on_paper["ranges"])
    for k in COEFFICIENT_NAMES:  # exact cubic: recovered to round-off (1e-9)
        assert on_paper["full_range"]["difference"][k] == pytest.approx(0.0, abs=1e-9)
        assert on_paper["full_range"]["tolerance"][k] > PAPER_ROUNDING
    assert "AGREE with ours" in format_paper_comparison(on_paper)
    ours = paper_comparison(synthetic_cases(OURS, wiggle=0.0))
    # a3 and a2 are 0.3 off: beyond 0.05 + our bound (about 0.18 for a2 at Pi_max = 0.3) on every range
    assert not ours["full_range"]["agree"] and not ours["agreeing_pi_max"]
    text = format_paper_comparison(ours)
    assert "do NOT agree" in text and "agree with no fitting range" in text
    assert ours["curve_max_deviation_pi"] == 1.0


def test_update_shows_old_and_new():
    old, new = record(), record(synthetic_cases(wiggle=2e-3))
    text = format_update(old, new)
    row = next(line for line in text.splitlines() if line.startswith("a3 ")).split()
    assert float(row[1]) == pytest.approx(old["fit"]["coefficients"]["a3"], abs=1e-10)
    assert float(row[2]) == pytest.approx(new["fit"]["coefficients"]["a3"], abs=1e-10)
    assert "old golden: none" in format_update(None, new)


def test_table_pads_columns():
    lines = table(["a", "bb"], [["xxx", "1"], ["y", "22"]])
    assert lines == ["a    bb", "---  --", "xxx   1", "y    22"]


def test_check_run_refuses_an_unknown_mode(tmp_path):
    from mastercurve.studies.regression import check_run

    with pytest.raises(ValueError, match="mode 'compar': valid are 'compare' and 'update'"):
        check_run(*(tmp_path / n for n in ("cases.csv", "fit.json", "liggghts.json", "c.yaml", "g.json")),
                  "compar", "2026-01-01")
