"""The sizes of LIGGGHTS' cohesion behaviours (docs/cohesion.md, ``python -m mastercurve.studies.cohesion_behaviours``)
measured on the real binary, each against what the code as read says it should be."""

import math

import pytest

from mastercurve.studies import cohesion_behaviours as cb

pytestmark = [pytest.mark.liggghts, pytest.mark.usefixtures("liggghts")]


def test_capillary_models_on_walls(tmp_path):
    _, out = cb.measure_walls(tmp_path)
    # washino on a wall gives no force at all: e equals the dry run's to the last bit
    assert out["washino wall"]["e"] == out["washino wall"]["e_dry"] == out["washino mesh"]["e"]
    # easo pulls while touching (e lower than dry); the mesh wall gives the primitive wall's doubles
    assert out["easo wall"]["e"] < out["easo wall"]["e_dry"] - 0.05
    assert out["easo mesh"]["e"] == out["easo wall"]["e"]


def test_small_bridges_are_skipped_below_the_threshold_radius(tmp_path):
    _, out = cb.measure_small_particles(tmp_path)
    e = out["e"]
    assert e[(0.98, 0.01)] == e[(0.98, 0.0)]  # 2 % below the radius: the dry contact bit for bit
    assert e[(1.02, 0.01)] < 0.0 < e[(1.02, 0.0)]  # 2 % above: the bridge holds the pair


def test_contact_angle_is_debians_product(tmp_path):
    _, out = cb.measure_contact_angle(tmp_path)
    for a, f in out["force_N"].items():
        # one step of a pair 1e-15 m in overlap: its elastic force (2e-17 N, 1e-13 of it) is all that is added
        assert f == pytest.approx(out["binary_formula_N"][a], rel=1e-9)
    assert out["force_N"][40.0] / out["source_N"][40.0] - 1 > 0.05  # 40/40 degrees: +8 % over the source's


def test_liquid_content_is_a_fraction(tmp_path):
    _, out = cb.measure_liquid_content(tmp_path)
    lo, hi = out["rupture_gap_m"][0.01], out["rupture_gap_m"][1.0]
    # Lian's rupture distance goes as V^(1/3): 100 times the liquid breaks 4.64 times farther; the bracket of
    # one step (1e-7 s at about 1 m/s) is 1e-7 m on 1e-4 m: 1e-3
    assert math.sqrt(hi[0] * hi[1]) / math.sqrt(lo[0] * lo[1]) == pytest.approx(100 ** (1 / 3), rel=2e-3)


def test_separation_ratios(tmp_path):
    _, out = cb.measure_separation_ratios(tmp_path)
    v = out["viscous_N"]
    # the viscous force at contact is 6 pi eta R* v / minSep: the ratio is 1.01 / 0.01; the difference of two
    # runs carries the elastic force of one step's extra 1e-11 m overlap (4e-11 N on 5e-8 N): 1e-3
    assert v[0.01] / v[1.01] == pytest.approx(101.0, rel=1e-3)
    assert out["break"][0] <= out["cap_m"] <= out["break"][1]  # the rupture at (maxSep - 1)(R_i + R_j)


def test_hooke_with_sjkr_sinks_to_the_closed_form_past_zero_stiffness(tmp_path):
    _, out = cb.measure_hooke_softening(tmp_path)
    # 3 ms of a damped oscillation at the new equilibrium: settled to 1e-12 relative (measured 2.5e-13)
    assert out["depth_m"] == pytest.approx(out["closed_m"], rel=1e-9)
    assert out["e"][0.02] < out["e_dry"] - 0.1  # softer spring: lower e, nearly the same at both speeds
    assert out["e"][0.02] == pytest.approx(out["e"][0.1], rel=1e-3)  # sjkr's delta^2 term: 4e-4 apart
