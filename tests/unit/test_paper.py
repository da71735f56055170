"""The paper's correlations and the fit (mastercurve.physics.paper, fit)."""

import numpy as np
import pytest

from mastercurve.physics.fit import fit_cubic
from mastercurve.physics.linear import PI_CRITICAL, restitution_of_damping_ratio, sphere_mass_kg
from mastercurve.physics.paper import restitution_eq11, restitution_eq14, restitution_eq14_of_pi


def test_eq11_values():
    assert restitution_eq11(0.0) == 1.0
    # the cubic's only real root is Pi = 1: (Pi - 1)(-0.8 Pi^2 + 1.1 Pi - 1)
    assert restitution_eq11(1.0) == pytest.approx(0.0, abs=1e-15)
    assert restitution_eq11(0.5) == pytest.approx(-0.1 + 0.475 - 1.05 + 1.0, abs=1e-15)


def test_eq14_is_tsuji_rounded():
    pi = np.linspace(0.0, 1.2, 50)
    # the same in Pi or in dimensional form (rtol 1e-13: round-off)
    rho, kappa, d = 2500.0, 1e4, 1e-3
    eta = pi * np.sqrt(rho * kappa * d ** 3)
    np.testing.assert_allclose(restitution_eq14(eta, rho, kappa, d), restitution_eq14_of_pi(pi), rtol=1e-13)
    # 2.2 vs pi/sqrt(2 pi/3) = 2.1708 and 0.5 vs 3/(2 pi): eq 14 is within 0.03 of Tsuji's exact form
    exact = restitution_of_damping_ratio(pi / PI_CRITICAL)
    assert np.max(np.abs(restitution_eq14_of_pi(pi) - exact)) < 0.03
    assert np.isnan(restitution_eq14_of_pi(1.5))  # beyond sqrt(2) the root is imaginary


def test_fit_recovers_a_cubic():
    pi = np.linspace(0.0, 1.0, 41)
    coefficients = (-0.5, 1.6, -2.0, 1.0)
    fit = fit_cubic(pi, restitution_eq11(pi, coefficients))
    np.testing.assert_allclose(fit.coefficients, coefficients, atol=1e-12)
    assert fit.residual_max < 1e-13 and fit.n_points == 41
    with pytest.raises(ValueError, match="at least 4 points"):
        fit_cubic([0.0, 0.1], [1.0, 0.9])


def test_mass_formula_shared():
    assert sphere_mass_kg(6.0 / np.pi, 1.0) == pytest.approx(1.0, rel=1e-15)
