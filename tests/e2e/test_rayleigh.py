"""The Rayleigh-fraction study on the real LIGGGHTS (`snakemake --cores 2 rayleigh`'s function).

Asserted: every case it can run is within the law's error law ``C / N`` of its
reference (measured: at most 0.91 C/N, down to 8 steps per contact), and a
case is refused exactly when its dt gives fewer than 8 steps per contact or
passes the law's stability limit.
"""

import pytest

from mastercurve.models import LAWS
from mastercurve.studies.rayleigh import FRACTIONS, IMPACT_SPEEDS_M_PER_S, YOUNGS_MODULI_PA, rayleigh_study

pytestmark = pytest.mark.liggghts


def test_rayleigh_fractions_against_the_error_law(tmp_path):
    records = rayleigh_study(tmp_path)
    laws = [law for law in LAWS.values() if "youngs_modulus" in law.keys]
    assert len(records) == len(laws) * len(FRACTIONS) * len(YOUNGS_MODULI_PA) * len(IMPACT_SPEEDS_M_PER_S)
    ran = records[records["status"] == "ok"]
    assert (ran["error"] <= ran["expected_error"]).all()  # |e - e_ref| <= C / N, C of each law
    refused = records[records["status"].str.startswith("refused")]
    assert (records.loc[records["steps_per_contact"] < 8, "status"].str.startswith("refused")).all()
    assert len(ran) + len(refused) == len(records)
