"""The viscous loss of a liquid bridge (easo/capillary/viscous) against the DP5 reference.

A head-on pair on an undamped linear spring (hooke, e 1), a bridge with almost no capillary force (surface
tension 1e-9 N/m), and a small fluid viscosity: the kinetic energy lost is the touching viscous work plus the
bridge's from gap 0 to the rupture, ``physics.cohesion.touching_viscous_work_linear_J`` +
``bridge_viscous_work_J``, to first order in the viscosity.  The closed forms' error must fall with it.
"""

import math

import pandas as pd
import pytest

from mastercurve.models.cohesion_cases import prepared
from mastercurve.physics import cohesion as C
from mastercurve.physics.cohesion_reference import impact
from mastercurve.studies.cohesion import CAPILLARY, HOOKE, R, SPHERE, pair_impact_of

SPEED = 0.5  # m/s


def _impact(viscosity):
    coh = dict(CAPILLARY, cohesion="easo/capillary/viscous", surface_tension=1e-9, fluid_viscosity=viscosity,
               contact_angle_j=20.0)
    run = dict(SPHERE, rho_j=2500.0, diameter_j=2 * R, impact_speed=SPEED, gap0=0.0, gravity=0.0, dt=1e-8, n_steps=1)
    rows = prepared(pd.DataFrame([dict(run, **dict(HOOKE, e_requested=1.0), **coh)]), pair=True)
    imp = pair_impact_of(rows)
    return impact(imp, SPEED, rtol=1e-11), imp, float(rows["min_separation_ratio"].iat[0])


def test_integral_of_the_bridge_force_below_and_above_the_floor():
    eta, reff, v, m = 1e-3, 2.5e-4, 0.1, 0.01
    stokes = 6 * math.pi * eta * reff * v
    # below the floor m R* the force is stokes/m throughout; above it the 1/s part adds R* ln(s_r / (m R*))
    assert C.bridge_viscous_work_J(eta, reff, v, m, 0.5 * m * reff) == pytest.approx(stokes * 0.5 * reff, rel=1e-15)
    assert C.bridge_viscous_work_J(eta, reff, v, m, 40 * m * reff) == pytest.approx(
        stokes * reff * (1 + math.log(40)), rel=1e-15)  # rel 1e-15: the same few roundings


def test_viscous_loss_of_the_bridge_against_the_reference():
    dry, imp, min_sep = _impact(1e-15)
    assert dry.e == pytest.approx(1.0, abs=1e-8)  # undamped spring, no capillary force to speak of
    omega = math.sqrt(imp.p1 / imp.mass)
    errors = []
    for eta in (1e-4, 1e-5, 1e-6):
        wet, _, _ = _impact(eta)
        lost = 0.5 * imp.mass * SPEED ** 2 * (dry.e ** 2 - wet.e ** 2)
        bridge = C.bridge_viscous_work_J(eta, imp.radius, dry.e * SPEED, min_sep, dry.exit_gap_m)
        touching = C.touching_viscous_work_linear_J(eta, imp.radius, min_sep, SPEED, omega)
        assert 0.3 < bridge / lost < 0.7  # the bridge's share is about half here: the test sees it
        errors.append(abs((bridge + touching) / lost - 1.0))
    # measured 2.0e-3, 2.1e-4, 4.9e-5: first order in eta, down to the dry run's own 7e-10 in e
    assert errors[0] < 3e-3 and errors[1] < 3e-4 and errors[2] < 1e-4
    assert errors[1] < 0.2 * errors[0]
