"""Properties every contact law of the registry must have, one parametrised test each (no LIGGGHTS).

A new law in :data:`mastercurve.models.LAWS` gets these tests by being there;
it only has to add its LIGGGHTS operation order to ``LIGGGHTS_FORCE`` below
(read from its ``normal_model_*.h``), which a test insists on.
"""

import math
import re

import numpy as np
import pytest

from mastercurve.io.deck import contact_values, read_template, render, segment_values
from mastercurve.models import LAWS, SCENES
from mastercurve.pipeline.plan import plan_cases
from mastercurve.studies.collapse import fit_collapse, linear_curve
from mastercurve.studies.precision import law_representative_config, law_work_precision

SQRT_FIVE_OVER_SIX = 0.91287092917527685576161630466800355658790782499663875  # normal_model_hertz.h


def _hooke_stiffness(deltan, vn, kn, gamman, reff, meff):
    # normal_model_hooke_stiffness.h, absolute_damping on (model hooke computes kn and gamman once, then the same)
    fn_damping = -gamman * vn
    fn_contact = kn * deltan
    return fn_damping + fn_contact


def _hertz(deltan, vn, yeff, betaeff, reff, meff):
    # normal_model_hertz.h
    sqrtval = math.sqrt(reff * deltan)
    sn = 2. * yeff * sqrtval
    kn = 4. / 3. * yeff * sqrtval
    gamman = -2. * SQRT_FIVE_OVER_SIX * betaeff * math.sqrt(sn * meff)
    return -gamman * vn + kn * deltan


def _hertz_stiffness(deltan, vn, k_n, gamma_n, reff, meff):
    # normal_model_hertz_stiffness.h
    polyhertz = math.sqrt(reff * deltan)
    kn = polyhertz * k_n
    gamman = polyhertz * meff * gamma_n
    return -gamman * vn + kn * deltan


# LIGGGHTS' normal force of each law in scalar C order (before limitForce), with the law's two force parameters
LIGGGHTS_FORCE = {"hooke/stiffness": _hooke_stiffness, "hooke": _hooke_stiffness, "hertz": _hertz,
                  "hertz/stiffness": _hertz_stiffness}
GRAVITY = 9.81
# the accurate RK4 of a law without closed form is first order (the x^a dashpot is not smooth at the contact's
# ends): |e - e_limit| ~ 0.018 / N measured for the Hertz laws; 0.025 / N allowed
RK4_CONSTANT = 0.025
LAW_IDS = list(LAWS)


def representative(law, steps_per_contact=512, limit_force=False):
    """The plan of the law's representative cases (each at its own dt)."""
    config = law_representative_config(steps_per_contact, [law])
    config["limit_force"] = limit_force
    return plan_cases(config)


@pytest.fixture(params=LAW_IDS)
def law(request):
    return LAWS[request.param]


def test_every_law_has_a_representative_and_a_liggghts_transcription():
    assert sorted(LIGGGHTS_FORCE) == sorted(LAWS)
    for law in LAWS.values():
        assert law.representative, law.name
        assert not {"name", "model"} & set(law.representative), law.name


def test_replica_force_is_liggghts_operation_order(law):
    """The replica's vectorised force equals LIGGGHTS' scalar order bit for bit (tolerance 0)."""
    rows = representative(law)
    n = len(rows)
    radius, mass = rows["radius"].to_numpy(), rows["mass"].to_numpy()
    p1, p2 = (rows[c].to_numpy(dtype=float) for c in law.force_columns)
    for fraction in (1e-9, 1e-5, 3e-2):
        overlap = fraction * radius
        vn = np.linspace(-2.3, 0.7, n)  # approach (< 0) and separation
        vector = law.liggghts_force(overlap, vn, p1, p2, radius, mass)
        scalar = [LIGGGHTS_FORCE[law.name](*map(float, a)) for a in zip(overlap, vn, p1, p2, radius, mass)]
        np.testing.assert_array_equal(vector, scalar)


@pytest.mark.parametrize("limit_force", [False, True])
def test_reference_converges(law, limit_force):
    """A closed form does not depend on steps; the RK4 reference converges as RK4_CONSTANT / N."""
    rows = representative(law, limit_force=limit_force).iloc[::4]  # a quarter of the cases, all ranges
    fine = law.reference(rows, GRAVITY, 16000).e
    coarse = law.reference(rows, GRAVITY, 1000).e
    default = law.reference(rows, GRAVITY).e
    if law.closed_form:
        np.testing.assert_array_equal(coarse, fine)
        np.testing.assert_array_equal(default, fine)
        return
    err_coarse = np.abs(coarse - fine).max()
    err_mid = np.abs(law.reference(rows, GRAVITY, 4000).e - fine).max()
    assert err_coarse <= RK4_CONSTANT / 1000
    assert err_mid < err_coarse / 2.0  # it converges, at least at first order
    # the default (converged: cases.csv's) and the fine RK4 differ by the fine run's own error (< 3e-6)
    assert np.abs(default - fine).max() <= 3e-6


def test_collapse_constant(law):
    """``collapse_constant`` lambda: e without gravity is the linear curve at lambda Pi; None: no lambda does it.

    Tolerance: 1e-12 for a closed form, 5e-6 for the converged reference (its error < 5e-9).
    """
    rows = representative(law)
    e = np.asarray(law.e_no_gravity(rows), dtype=float)
    pi = rows[law.pi_column].to_numpy(dtype=float)
    leaves = e > 0
    if law.collapse_constant is not None:
        tolerance = 1e-12 if law.closed_form else 5e-6
        np.testing.assert_allclose(e[leaves], linear_curve(law.collapse_constant * pi[leaves]), atol=tolerance)
    else:
        lam, rms, worst = fit_collapse(pi[leaves], e[leaves])
        assert worst > 1e-2, f"{law.name} collapses with lambda = {lam} (max residual {worst:.2e})"


def test_scheme_error_coefficient_bounds_liggghts_scheme(law):
    """The replica (LIGGGHTS bit for bit) against the law's reference: max error <= C / N, first order.

    C is the law's stated ``scheme_error_coefficient`` (measured, rounded up), so the
    measured ``max N err`` lies in ``[C / 2, C]``; the order from N = 256 to 1024 is 1 +- 0.25.
    """
    records = law_work_precision(ladder=(256, 1024), laws=[law])
    assert list(records["model"]) == [law.name, law.name]
    assert (records["n_cases"] > 0).all()
    assert np.all(records["err_max"] <= law.expected_error(records["steps_per_contact"]))
    assert records["err_max_times_n"].max() >= law.scheme_error_coefficient / 2.0
    order = math.log(records["err_max"].iloc[0] / records["err_max"].iloc[1]) / math.log(4.0)
    assert order == pytest.approx(1.0, abs=0.25)


@pytest.mark.parametrize("limit_force", [False, True])
def test_contact_deck_renders_every_placeholder(law, limit_force):
    """The law's deck fragment and the scene skeleton render with every placeholder filled, none left over."""
    rows = representative(law, steps_per_contact=64, limit_force=limit_force)
    segment = rows[rows["segment"] == rows["segment"].iloc[0]]
    template = read_template(law.template)
    assert re.findall(r"\{\{\s*(\w+)\s*\}\}", template)  # the fragment has values to fill
    text = render(template, contact_values(segment))  # raises on a missing or an unused value
    assert "{{" not in text
    assert re.search(r"^variable\s+contact_model\s+string\s+(\S+)", text, re.M).group(1) == law.name
    assert f"limitForce {'on' if limit_force else 'off'}" in text
    scene = SCENES[segment["scene"].iloc[0]]
    skeleton = render(read_template(scene.template), segment_values(segment, "segment_1.dump", "segment_1_contact.in"))
    assert "{{" not in skeleton and "include         segment_1_contact.in" in skeleton
