"""Pure parts of the cohesion study (studies.cohesion_study): the sticking-speed search's bracket, the measured
order, the collapse spread, the closed-form scale and the config check."""

import numpy as np
import pandas as pd
import pytest

from conftest import REPO
from mastercurve.studies import cohesion_study as S


def test_search_speeds_are_even_in_log_inside_the_bracket():
    v = S.search_speeds(1.0, 16.0, 3)
    np.testing.assert_allclose(v, (2.0, 4.0, 8.0), rtol=1e-15)  # 16^(1/4), 16^(2/4), 16^(3/4)


@pytest.mark.parametrize("left, expected", [((False, False, True), (4.0, 8.0)), ((True, True, True), (1.0, 2.0)),
                                            ((False, False, False), (8.0, 16.0)), ((False, True, False), (2.0, 4.0))])
def test_narrowed_keeps_the_last_stuck_below_the_first_left(left, expected):
    assert S.narrowed(1.0, 16.0, (2.0, 4.0, 8.0), left) == expected


def test_convergence_order_of_a_power_law():
    n = np.array([25.0, 50, 100, 200])
    p, c = S.convergence_order(n, 0.5 / n)  # exactly first order: p = 1, C = 0.5 to 1e-12
    assert p == pytest.approx(1.0, abs=1e-12) and c == pytest.approx(0.5, rel=1e-12)
    p, _ = S.convergence_order(n, -3.0 / n ** 2)  # the sign does not matter
    assert p == pytest.approx(2.0, abs=1e-12)
    assert np.isnan(S.convergence_order(n[:1], [0.1])[0])


def test_collapse_spread_is_max_minus_min_over_materials():
    master = pd.DataFrame({"cohesion": "sjkr2", "e_requested": 0.5, "material": [0, 1, 0, 1],
                           "speed_over_sticking": [2.0, 2.0, 5.0, 5.0], "e_reference": [0.30, 0.31, 0.40, 0.43],
                           "resting_overlap_over_radius": [1e-3, 2e-3, 1e-3, 2e-3]})
    master["e_over_e_requested"] = master["e_reference"] / 0.5
    t = S.collapse_table(master)
    assert t["spread_materials"].iat[0] == pytest.approx(0.03, abs=1e-15)  # at v / v_stick = 5
    assert t["at_speed_over_sticking"].iat[0] == 5.0 and t["overlap_over_radius_max"].iat[0] == 2e-3
    assert t["spread_damping"].iat[0] == pytest.approx(0.06, abs=1e-15)


def test_velocity_scale_follows_k_to_the_five_halves():
    config = S.load_config(REPO / "config" / "cohesion.yaml")
    row = dict(S.base_row(config, "hertz", False), **S.cohesion_columns(config, "sjkr2"))
    v1 = S.velocity_scale(row)
    v2 = S.velocity_scale(dict(row, cohesion_energy_density=2 * row["cohesion_energy_density"]))
    assert v2 / v1 == pytest.approx(2 ** 2.5, rel=1e-12)  # closed form: exact to roundings
    v3 = S.velocity_scale(dict(row, diameter=3 * row["diameter"]))
    assert v3 / v1 == pytest.approx(1.0, rel=1e-12)  # independent of the radius


def test_the_config_names_valid_models(tmp_path):
    config = (REPO / "config" / "cohesion.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(config.replace("models: [sjkr, sjkr2]", "models: [sjkr, sjkr3]", 1))
    with pytest.raises(ValueError, match=r"cohesion models \['sjkr3'\]"):
        S.load_config(bad)
    (tmp_path / "empty.yaml").write_text("sphere: {}\n")
    with pytest.raises(ValueError, match="missing keys"):
        S.load_config(tmp_path / "empty.yaml")
