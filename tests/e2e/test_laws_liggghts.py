"""End to end: every law of the registry through `snakemake` with the real LIGGGHTS, against its reference.

Tolerances come from the law (``scheme_error_coefficient`` C: LIGGGHTS' error is
about C / N) and its reference (closed form: 0; the converged Hertz reference: < 5e-9).
"""

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mastercurve.models import LAWS
from mastercurve.physics.hertz_reference import DEFAULT_E_ERROR
from mastercurve.pipeline.cases import CASE_COLUMNS, read_cases
from mastercurve.studies.collapse import collapse_summary, collapse_table, own_group_laws, summary_key, table_columns

from conftest import REPO

CONFIG = Path(__file__).with_name("laws_tiny.yaml")
STEPS_PER_CONTACT = 1024  # as in laws_tiny.yaml, per the law's contact time
# C is the largest N |e - e_ref| over each law's representative cases, rounded up; 25 % more for cases
# outside them.  The converged reference of a law without closed form adds < DEFAULT_E_ERROR.
C_MARGIN = 1.25
REFERENCE_ERROR = DEFAULT_E_ERROR
LAW_IDS = list(LAWS)

pytestmark = pytest.mark.liggghts


@pytest.fixture(scope="module")
def run(tmp_path_factory, liggghts):
    workdir = tmp_path_factory.mktemp("laws")
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir), "--cores", "2",
           "results/cases.csv", "--configfile", str(CONFIG)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return workdir


@pytest.fixture(scope="module")
def cases(run):
    return read_cases(run / "results" / "cases.csv")


def tolerance(law, rows):
    return C_MARGIN * law.expected_error(rows["steps_per_contact"]) + (0.0 if law.closed_form else REFERENCE_ERROR)


def test_every_law_ran_in_its_own_deck(run, cases):
    assert list(cases.columns) == CASE_COLUMNS
    assert set(cases["model"]) == set(LAWS), "laws_tiny.yaml needs a group of every law"
    assert (cases["status"] == "ok").all(), cases.loc[cases["status"] != "ok", ["case_id", "reason"]]
    decks = sorted((run / "results" / "batches").glob("*/segment_*_contact.in"))
    models = {re.search(r"^variable\s+contact_model\s+string\s+(\S+)", d.read_text(), re.M).group(1) for d in decks}
    assert models == set(LAWS)


def test_liggghts_equals_replica_bitwise(cases):
    """The NumPy replica with each law's force reproduces LIGGGHTS' final frame to the last bit (tolerance 0)."""
    np.testing.assert_array_equal(cases["e_liggghts"].to_numpy(), cases["e_numpy"].to_numpy())


@pytest.mark.parametrize("name", LAW_IDS)
def test_liggghts_against_the_law_reference(cases, name):
    """|e_liggghts - e_ref| <= 1.25 C / N (+ DEFAULT_E_ERROR for a converged reference), gravity in both."""
    law = LAWS[name]
    rows = cases[cases["model"] == name]
    err = np.abs(rows["e_liggghts"] - rows["e_exact"])
    assert np.all(err <= tolerance(law, rows)), rows.loc[err.idxmax()]


def test_laws_that_request_e_give_it_back_without_gravity(cases):
    """A law that states e (coefficientRestitution) gives it without gravity (reference < 5e-9 off);
    LIGGGHTS is off only by its time step and gravity; gravity lowers e more at the slower impact."""
    rows = cases[cases["e_requested"].notna() & ~cases["limit_force"].astype(bool)]
    assert set(rows["model"]) == {law.name for law in LAWS.values() if "e_requested" in law.columns}
    np.testing.assert_allclose(rows["e_exact_no_gravity"], rows["e_requested"], atol=REFERENCE_ERROR)
    for name, part in rows.groupby("model"):
        gravity_effect = np.abs(part["e_exact"] - part["e_requested"])
        assert np.all(np.abs(part["e_liggghts"] - part["e_requested"]) <= tolerance(LAWS[name], part) + gravity_effect)
        if part["h0"].nunique() > 1:
            slow = part["h0"] == part["h0"].min()
            assert gravity_effect[slow].mean() > gravity_effect[~slow].mean()


def test_limit_force_gives_higher_e(cases):
    """limitForce on ends the contact where the force vanishes: e above the requested, beyond the scheme error."""
    rows = cases[cases["e_requested"].notna() & cases["limit_force"].astype(bool)]
    assert len(rows) >= 2
    for name, part in rows.groupby("model"):
        assert np.all(part["e_liggghts"] - part["e_requested"] > tolerance(LAWS[name], part)), part


def test_collapse_study_of_the_run(cases):
    """results/hertz.csv and hertz.json of this run: the laws with a Pi group of their own, their collapse."""
    table = collapse_table(cases)
    assert list(table.columns) == table_columns()
    assert set(table["model"]) == {law.name for law in own_group_laws()}
    summary = collapse_summary(table)
    for (name, lf), rows in table.groupby(["model", "limit_force"]):
        law, entry = LAWS[name], summary[summary_key(name, lf)]
        assert entry["n_cases"] == len(rows) and entry["liggghts_equals_replica_bitwise"]
        if law.collapse_constant is not None:
            # without gravity and time step the fitted constant is the law's (the reference's error 5e-9 in e is
            # far below the 1e-4 in lambda asked here)
            assert entry["collapse_no_gravity"]["lambda_fitted"] == pytest.approx(law.collapse_constant, abs=1e-4)
            assert entry["collapse"]["lambda_theory"] == law.collapse_constant


def test_a_law_that_does_not_collapse_depends_on_the_impact_speed(cases):
    """The same deck damping at two impact speeds gives two e, further apart than the scheme error."""
    lone = [law for law in own_group_laws() if law.collapse_constant is None]
    assert lone
    for law in lone:
        rows = cases[(cases["model"] == law.name) & (cases[law.damping_column] > 0)]
        spread = rows.groupby(law.damping_column)["e_liggghts"].agg(lambda e: e.max() - e.min())
        counts = rows.groupby(law.damping_column)["impact_speed"].nunique()
        assert (counts > 1).any()
        assert np.all(spread[counts > 1] > 10 * tolerance(law, rows).max())
