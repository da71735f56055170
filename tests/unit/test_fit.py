"""The master-curve fit: least squares by Householder QR with exactly rounded sums."""

import numpy as np
import pytest

from mastercurve.physics.fit import fit_cubic, least_squares


def test_an_exact_cubic_is_recovered_to_round_off():
    pi = np.linspace(0.0, 1.0, 559)
    coefficients = (-0.8, 1.9, -2.1, 1.0)  # eq 11
    e = ((coefficients[0] * pi + coefficients[1]) * pi + coefficients[2]) * pi + coefficients[3]
    fit = fit_cubic(pi, e)
    # condition number of the design ~110 (docs/regression.md): round-off 110 * 2.2e-16 * |c| ~ 1e-13
    np.testing.assert_allclose(fit.coefficients, coefficients, rtol=0, atol=1e-13)
    assert fit.residual_max <= 1e-15 and fit.n_points == 559


def test_it_agrees_with_lapack_to_round_off_on_noisy_data():
    rng = np.random.default_rng(7)
    pi = rng.uniform(0.0, 1.0, 2000)
    e = 1.0 - 2.0 * pi + 1.5 * pi ** 2 - 0.5 * pi ** 3 + rng.normal(0.0, 1e-3, pi.size)
    ours = np.array(fit_cubic(pi, e).coefficients)
    lapack = np.polyfit(pi, e, 3)
    np.testing.assert_allclose(ours, lapack, rtol=0, atol=1e-12)  # both backward stable: round-off apart


def test_a_rank_deficient_design_is_refused():
    x = np.linspace(0.0, 1.0, 10)
    with pytest.raises(ValueError, match="column 1 of the design is dependent"):
        least_squares([x, 2.0 * x - 2.0 * x + 0.0 * x], x)
