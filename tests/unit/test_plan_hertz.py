"""Planning and decks of the Hertz groups (config switch `model`)."""

import numpy as np
import pytest

from mastercurve.io.deck import read_template, render, segment_values
from mastercurve.physics.hertz import hertz_contact_time_s
from mastercurve.pipeline.plan import ConfigError, plan_cases

HERTZ = dict(name="hz", model="hertz", youngs_modulus=5.0e7, poisson_ratio=0.3, youngs_modulus_wall=7.0e10,
             poisson_ratio_wall=0.3, rho=2500, diameter=1.0e-3, e=[0.2, 0.9], h0=[0.05, 1.0])
STIFF = dict(name="hs", model="hertz_stiffness", kn=5.0e7, gamman=[0.0, 6.0e8], rho=2500, diameter=1.0e-3)
LINEAR = dict(name="lin", kappa=1.0e4, rho=2500, diameter=1.0e-3, Pi=[0.0, 0.5])


def plan(*groups, **extra):
    return plan_cases(dict({"timestep": {"steps_per_contact": 512}, "groups": list(groups)}, **extra))


def test_mixed_config_keeps_linear_rows_and_adds_hertz():
    p = plan(LINEAR, HERTZ, STIFF)
    assert p["model"].tolist() == ["hooke_stiffness"] * 2 + ["hertz"] * 4 + ["hertz_stiffness"] * 2
    lin = p[p["model"] == "hooke_stiffness"]
    np.testing.assert_array_equal(lin.drop(columns=["segment", "batch"]).to_numpy()[:, :20],
                                  plan(LINEAR).drop(columns=["segment", "batch"]).to_numpy()[:, :20])
    hz = p[p["model"] != "hooke_stiffness"]
    assert hz[["kappa", "eta", "Pi"]].isna().all().all()
    np.testing.assert_allclose(hz["t_contact"], hertz_contact_time_s(hz["mass"], hz["k_hertz"], hz["impact_speed"]))
    np.testing.assert_allclose(hz["dt"] * 512, hz["t_contact"], rtol=0.25)  # binned to within 1.25
    # a segment holds one model only
    assert (p.groupby("segment")["model"].nunique() == 1).all()


@pytest.mark.parametrize("change, message", [
    ({"e": 0.05}, r"e = 0.05: must be in \(0.05, 1\]"),
    ({"poisson_ratio": 0.5}, r"poisson_ratio = 0.5: must be in \(-1, 0.5\)"),
    ({"full_drop": True}, "full_drop is only planned for model hooke_stiffness"),
])
def test_refusals(change, message):
    with pytest.raises(ConfigError, match=message):
        plan(dict(HERTZ, **change))


def test_hertz_decks_render():
    p = plan(HERTZ, STIFF)
    for model, template, words in (("hertz", "drop_hertz.in", ("model hertz tangential", "youngsModulus")),
                                   ("hertz_stiffness", "drop_hertz_stiffness.in", ("model hertz/stiffness", "gamman"))):
        seg = p[p["model"] == model]
        seg = seg[seg["segment"] == seg["segment"].iloc[0]]
        deck = render(read_template(template), segment_values(seg, "segment_1.dump"))
        assert all(w in deck for w in words)
    seg = p[(p["model"] == "hertz") & (p["segment"] == p.loc[p["model"] == "hertz", "segment"].iloc[0])]
    values = segment_values(seg, "segment_1.dump")
    assert list(values["youngs_moduli"]) == [5.0e7] * len(seg) + [7.0e10]
    assert values["restitution_table"][-2] == seg.sort_values("sphere")["e_requested"].iloc[-1]
