"""A new contact law is one module, one registry entry, one deck fragment and one schema branch.

The throwaway law here is LIGGGHTS' ``hooke/stiffness`` with ``absolute_damping
off`` (the dashpot is the ``gamman`` table in 1/s times ``m*``), a setting the
project does not ship.  Everything it needs lives in this file: the law (data
plus pointers to the functions of ``hooke/stiffness``), its registry entry
(``monkeypatch``), its deck fragment (written to a template folder of the test)
and its schema branch (added to the loaded schema).  No other module of the
package is edited, yet the planner, the deck renderer, the real LIGGGHTS, the
replica, the reference, the case table and ``check`` all serve it.

Tolerances: the replica reproduces LIGGGHTS bit for bit (``==``, as for every
shipped law); LIGGGHTS against the exact solution within ``C / N`` with the
law's ``C = 0.6`` at ``N = 512`` (measured constant 0.58, docs/accuracy.md).
"""

import copy
import dataclasses
import shutil

import numpy as np
import pytest

from mastercurve import models
from mastercurve.io.batch import simulate_batch
from mastercurve.io.deck import TEMPLATE_DIR
from mastercurve.models.deckvalues import pair_table
from mastercurve.models.normal import hooke_stiffness
from mastercurve.models.base import NON_NEGATIVE, POSITIVE, column
from mastercurve.pipeline.cases import assemble_cases, case_columns
from mastercurve.pipeline.config import load_schema, validated_config
from mastercurve.pipeline.plan import plan_cases
from mastercurve.pipeline.references import compute_references

from conftest import REPO

pytestmark = pytest.mark.liggghts
N = 512

# --- the module: a law is data plus pointers --------------------------------------------------------------
FRAGMENT = """# throwaway law: hooke/stiffness with mass-scaled damping (gamman in 1/s, times m*)
variable kn_table         string "{{kn_table}}"
variable gamman_table     string "{{gamman_table}}"
variable contact_model    string hooke/stiffness
variable contact_settings string "absolute_damping off limitForce {{limit_force}}"
fix kn          all property/global kn peratomtypepair ${n_types} ${kn_table}
fix gamman      all property/global gamman peratomtypepair ${n_types} ${gamman_table}
fix kt          all property/global kt peratomtypepair ${n_types} ${zero_table}
fix gammat      all property/global gammat peratomtypepair ${n_types} ${zero_table}
fix friction    all property/global coefficientFriction peratomtypepair ${n_types} ${zero_table}
"""


def derive(cases):
    """eta = m* gamman (normal_model_hooke_stiffness.h: ``gamman = meff*gamma_n``), then as hooke/stiffness."""
    cases = cases.assign(eta=column(cases, "mass") * column(cases, "gamman_mass_scaled"))
    return hooke_stiffness.derive(cases)


def deck_values(rows, n_types):
    return {"kn_table": pair_table(n_types, column(rows, "kappa")),
            "gamman_table": pair_table(n_types, column(rows, "gamman_mass_scaled"))}


THROWAWAY = dataclasses.replace(
    hooke_stiffness.LAW, name="throwaway", summary="hooke/stiffness, absolute_damping off",
    template="contact_throwaway.in", keys={"kappa": POSITIVE, "gamman": NON_NEGATIVE}, one_of=(),
    key_columns={"gamman": "gamman_mass_scaled"}, columns=("kappa", "eta", "Pi", "gamman_mass_scaled"),
    derive=derive, deck_values=deck_values, calibrated_key="gamman",
    product_order=("scene", "rho", "diameter", "h0", "kappa", "gamman"))


@pytest.fixture
def throwaway_law(monkeypatch, tmp_path):
    """The registry entry, the deck fragment (a template folder of the test) and the schema branch."""
    monkeypatch.setitem(models.LAWS, THROWAWAY.name, THROWAWAY)
    templates = tmp_path / "templates"
    shutil.copytree(TEMPLATE_DIR, templates)
    (templates / THROWAWAY.template).write_text(FRAGMENT)
    schema = copy.deepcopy(load_schema(REPO / "workflow" / "schemas" / "config.schema.yaml"))
    group = schema["properties"]["groups"]["items"]
    group["properties"]["model"]["enum"].append(THROWAWAY.name)
    group["oneOf"].append({"required": ["model", "kappa", "gamman"], "properties": {"model": {"const": "throwaway"}}})
    return templates, schema


def test_a_new_law_runs_through_the_whole_pipeline(throwaway_law, tmp_path):
    templates, schema = throwaway_law
    config = validated_config({"timestep": {"steps_per_contact": N}, "min_batches": 1, "groups": [
        {"name": "new", "model": "throwaway", "kappa": [1e3, 1e4], "gamman": [0.0, 200.0, 2000.0], "rho": 2500,
         "diameter": 1e-3},
        {"name": "old", "kappa": 1e4, "eta": 0.05, "rho": 2500, "diameter": 1e-3}]}, schema)
    plan = plan_cases(config)
    new = plan[plan["model"] == "throwaway"]
    assert len(new) == 6 and np.allclose(new["eta"], new["mass"] * new["gamman_mass_scaled"], rtol=0, atol=0)
    states = simulate_batch(plan, tmp_path / "run", template_dir=templates)
    cases = assemble_cases(plan, states, compute_references(plan))
    assert list(cases.columns) == case_columns() and "gamman_mass_scaled" in cases.columns
    assert (cases["status"] == "ok").all()
    assert (cases["e_liggghts"] == cases["e_numpy"]).all()  # the replica, bit for bit, through the new law too
    assert np.abs(cases["e_liggghts"] - cases["e_exact"]).max() <= THROWAWAY.scheme_error_coefficient / N
    fragment = next((tmp_path / "run").glob("segment_*_contact.in")).read_text()
    assert "absolute_damping off" in fragment
