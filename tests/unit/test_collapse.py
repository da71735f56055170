"""The collapse study and its figure (results/hertz.csv, hertz.json, master_curve_hertz.png) on every law.

The "LIGGGHTS" frames here are the NumPy replica's (LIGGGHTS bit for bit, tests/e2e), so no binary is run.
"""

import numpy as np
import pandas as pd
import pytest

from mastercurve.models import LAWS
from mastercurve.pipeline.cases import assemble_cases
from mastercurve.pipeline.plan import plan_cases
from mastercurve.pipeline.references import compute_references
from mastercurve.plots.collapse import collapse_figure
from mastercurve.studies.collapse import (SQRT_PI_OVER_6, collapse_summary, collapse_table, fit_collapse,
                                          linear_curve, own_group_laws, paper_group_rows, summary_key, table_columns)
from mastercurve.studies.precision import law_representative_config


@pytest.fixture(scope="module")
def cases():
    config = law_representative_config(64)  # the replica's own frames: the steps do not matter here
    # and each law's first case with limitForce on (the force-criterion curve costs ~0.5 s per point to fit)
    first = [{k: v[:1] if isinstance(v, list) else v for k, v in g.items()} for g in config["groups"]]
    config["groups"] += [dict(g, name=g["name"] + "_lf", limit_force=True) for g in first]
    plan = plan_cases(config)
    refs = compute_references(plan)
    states = refs[["case_id"]].assign(z=refs["z_numpy"], vz=refs["vz_numpy"])
    return assemble_cases(plan, states, refs)


@pytest.mark.parametrize("lam, limit_force", [(0.45, False), (0.8944, False), (1.7, False), (0.8944, True)])
def test_fit_collapse_recovers_a_constructed_constant(lam, limit_force):
    pi = np.linspace(0.02, 1.0, 40 if not limit_force else 4)
    e = linear_curve(lam * pi, limit_force)
    fitted, rms, worst = fit_collapse(pi, e, limit_force)
    assert fitted == pytest.approx(lam, abs=1e-8)  # the grid resolves ~1e-9 of the range
    assert worst <= 1e-7


def test_table_holds_the_laws_with_a_group_of_their_own(cases):
    table = collapse_table(cases)
    assert list(table.columns) == table_columns()
    assert set(table["model"]) == {law.name for law in own_group_laws()}
    assert set(paper_group_rows(cases)["model"]) == set(LAWS) - set(table["model"])
    assert table["case_id"].is_monotonic_increasing
    for name, rows in table.groupby("model"):
        np.testing.assert_array_equal(rows["alpha"], rows[LAWS[name].pi_column] / SQRT_PI_OVER_6)
    np.testing.assert_array_equal(table["err_liggghts_exact"], table["e_liggghts"] - table["e_exact"])


def test_summary_follows_each_law(cases):
    table = collapse_table(cases)
    summary = collapse_summary(table)
    groups = table.groupby(["model", "limit_force"])
    assert set(summary) == {summary_key(m, lf) for m, lf in groups.groups}
    for (name, lf), rows in groups:
        law, entry = LAWS[name], summary[summary_key(name, lf)]
        assert entry["n_cases"] == len(rows) and entry["liggghts_equals_replica_bitwise"]
        assert ("liggghts_vs_requested" in entry) == bool(rows["e_requested"].notna().all())
        assert ("lambda_theory" in entry["collapse"]) == (law.collapse_constant is not None)
        if law.collapse_constant is not None:
            # the converged reference without gravity is within 5e-9 in e: far inside 1e-4 in lambda
            assert entry["collapse_no_gravity"]["lambda_fitted"] == pytest.approx(law.collapse_constant, abs=1e-4)
        elif rows["impact_speed"].nunique() > 1:  # no constant puts several speeds on the curve
            assert entry["collapse_no_gravity"]["residual_max"] > 1e-2


def test_figure_is_written_whole(cases, tmp_path):
    table = collapse_table(cases)
    path = tmp_path / "master_curve_hertz.png"
    collapse_figure(table, paper_group_rows(cases), collapse_summary(table), path)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]  # no partial file left beside it


def test_table_of_a_run_without_such_laws_is_empty(cases):
    table = collapse_table(paper_group_rows(cases))
    assert table.empty and list(table.columns) == table_columns()
    assert collapse_summary(table) == {}
    pd.testing.assert_frame_equal(paper_group_rows(paper_group_rows(cases)), paper_group_rows(cases))
