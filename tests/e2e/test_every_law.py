"""Every law of the registry through the pipeline on the real LIGGGHTS: both scenes of the wall and the pair.

One group per law (a new law adds its line to ``GROUPS`` and gets the test);
``snakemake`` on a config of them all.  Tolerances:

* contact scene: the replica reproduces LIGGGHTS' final frame, so
  ``e_liggghts == e_numpy`` exactly;
* full drop: the replica jumps the 0.2 m free fall exactly while LIGGGHTS
  steps it, so the contact starts a rounding apart: ``|e_liggghts - e_numpy|
  <= 1e-8`` (measured 2.9e-9 for hertz, 3.1e-10 for hooke, 1.1e-11 linear);
* head-on pair (scene ``head_on``: unequal radii, densities and materials, no
  gravity): the 1-D replica of the reduced problem updates one relative
  velocity with ``F / m*`` where LIGGGHTS updates two with ``F / m_i`` and
  ``F / m_j``, so they agree to round-off: ``|e_liggghts - e_numpy| <= 1e-11``
  (measured 4e-13 at most, N = 256 to 4096);
* against the reference: ``1.5 C / N`` with the law's scheme-error constant
  ``C`` at ``N = 512`` steps per contact, plus 3e-6 for an RK4 reference.
"""

import subprocess
import sys

import pytest
import yaml

from mastercurve.models import LAWS
from mastercurve.pipeline.cases import read_cases

from conftest import REPO

pytestmark = pytest.mark.liggghts
N = 512
MATERIAL = {"youngs_modulus": 5.0e7, "poisson_ratio": 0.3, "youngs_modulus_wall": 7.0e10, "poisson_ratio_wall": 0.3}
GROUPS = {
    "hooke/stiffness": {"kappa": 1.0e4, "Pi": [0.2, 0.6]},
    "hooke": dict(MATERIAL, e=[0.5, 0.9], characteristic_velocity=2.0),
    "hertz": dict(MATERIAL, e=[0.5, 0.9]),
    "hertz/stiffness": {"kn": 5.0e7, "gamman": [1.0e8, 4.0e8]},
}


def test_every_law_has_a_group():
    assert sorted(GROUPS) == sorted(LAWS)


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    work = tmp_path_factory.mktemp("every_law")
    groups = [dict(values, name=f"g{k}", model=model, rho=2500.0, diameter=2.0e-3, full_drop=True)
              for k, (model, values) in enumerate(sorted(GROUPS.items()))]
    # the pair: a 2 mm glass-like sphere meeting a 3 mm steel-like one (the "wall" material keys are j's)
    groups += [dict(values, name=f"p{k}", model=model, scene="head_on", rho=2500.0, diameter=2.0e-3, rho_j=7800.0,
                    diameter_j=3.0e-3, impact_speed=1.0)
               for k, (model, values) in enumerate(sorted(GROUPS.items()))]
    config = work / "config.yaml"
    config.write_text(yaml.safe_dump({"h0": 0.2, "timestep": {"steps_per_contact": N}, "min_batches": 2,
                                      "groups": groups}))
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "Snakefile"), "--directory",
                           str(work), "--configfile", str(config), "--cores", "2", "results/cases.csv"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return read_cases(work / "results" / "cases.csv")


@pytest.mark.parametrize("model", sorted(GROUPS))
def test_law_in_both_scenes(cases, model):
    law = LAWS[model]
    rows = cases[(cases["model"] == model) & cases["scene"].isin(["contact", "full_drop"])]
    assert len(rows) == 4 and (rows["status"] == "ok").all()
    contact, full = rows[rows["scene"] == "contact"], rows[rows["scene"] == "full_drop"]
    assert (contact["e_liggghts"] == contact["e_numpy"]).all()
    assert (full["e_liggghts"] - full["e_numpy"]).abs().max() <= 1e-8
    reference_error = 0.0 if law.closed_form else 3e-6
    assert (rows["e_liggghts"] - rows["e_exact"]).abs().max() <= 1.5 * law.scheme_error_coefficient / N + reference_error


@pytest.mark.parametrize("model", sorted(GROUPS))
def test_law_head_on_pair(cases, model):
    """Two unequal spheres meeting head-on: LIGGGHTS' pair contact against the reduced problem (m*, R*)."""
    law = LAWS[model]
    rows = cases[(cases["model"] == model) & (cases["scene"] == "head_on")]
    assert len(rows) == 2 and (rows["status"] == "ok").all()
    assert (rows["rho_j"] == 7800.0).all() and (rows["diameter_j"] == 3.0e-3).all()
    assert (rows["e_liggghts"] - rows["e_numpy"]).abs().max() <= 1e-11  # round-off (module docstring)
    reference_error = 0.0 if law.closed_form else 3e-6
    assert (rows["e_liggghts"] - rows["e_exact"]).abs().max() <= 1.5 * law.scheme_error_coefficient / N + reference_error
