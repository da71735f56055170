"""The 3-D replica's shortcuts give its step loop's doubles: the Python-float lanes of a few wall cases
(physics.verlet3d_lanes) and the free-flight jumps (verlet3d._fly), each against the plain NumPy step loop.

Tolerance 0 everywhere, signs of zeros included: the shortcuts claim the same IEEE operations in the same order
(the step loop itself is compared with LIGGGHTS bit for bit in tests/e2e/test_verlet3d.py)."""

import numpy as np
import pytest

from mastercurve.models import replica_kernel
from mastercurve.physics import verlet3d as V
from mastercurve.physics.linear import sphere_mass_kg

from conftest import assert_same_states

Y, NU, RHO, D = 5.0e7, 0.3, 2500.0, 0.004
R, M = 0.5 * D, sphere_mass_kg(RHO, D)
N_CASES = 12  # within LANES_MAX_CASES: wall_impact takes the lanes


def _no_lanes(monkeypatch):
    monkeypatch.setattr(V.lanes, "LANES_MAX_CASES", 0)


def _no_flight(monkeypatch):
    monkeypatch.setattr(V, "_fly", lambda s, pair: np.zeros(s["steps"].size, dtype=np.int64))


def _wall_cases(model, limit_force, damping):
    """Oblique impacts with and without spin, from above the plane (a flight first), under gravity: some hop
    and land again (a second contact from the kept spring)."""
    rng = np.random.default_rng(7)
    k = np.arange(N_CASES)
    e = 0.35 + 0.6 * rng.random(N_CASES)
    mu = np.where(k % 4 == 0, 0.0, 0.05 + 0.6 * rng.random(N_CASES))
    law = V.material_coefficients(replica_kernel(model), Y, NU, V.RIGID_WALL_YOUNGS_PA, NU, e, mu,
                                  char_vel_m_per_s=1.0, limit_force=limit_force, tangential_damping=damping,
                                  kt_to_kn=(model == "hooke") & (k % 3 == 0))
    angle = np.radians(np.linspace(0.0, 85.0, N_CASES))
    speed = np.where(k % 4 == 3, 0.02, 0.2 + 1.5 * rng.random(N_CASES))  # 0.02 m/s: hops of ~1000 steps
    v0 = np.column_stack([speed * np.sin(angle), np.where(k % 5 == 1, 0.1, 0.0), -speed * np.cos(angle)])
    w0 = np.column_stack([np.zeros(N_CASES), np.where(k % 2 == 0, 0.0, 30.0 * rng.standard_normal(N_CASES)),
                          np.where(k % 3 == 2, -0.0, 0.0)])
    x0 = np.column_stack([np.zeros(N_CASES), np.zeros(N_CASES), R * (1.0 + 0.05 * rng.random(N_CASES))])
    return law, x0, v0, w0


@pytest.mark.parametrize("model", ["hooke", "hertz"])
@pytest.mark.parametrize("limit_force,damping", [(False, True), (True, True), (False, False)])
def test_lanes_and_flight_jumps_give_the_step_loop(monkeypatch, model, limit_force, damping):
    law, x0, v0, w0 = _wall_cases(model, limit_force, damping)
    dt = np.full(N_CASES, 2.0e-6)
    steps = 1200 + 400 * (np.arange(N_CASES) % 4)  # contacts of ~100-200 steps, flights of hundreds
    args = (law, R, M, x0, v0, w0, dt, steps)
    lanes = V.wall_impact(*args, gravity_m_per_s2=9.81)
    assert lanes.contact_steps.min() > 0 and (lanes.contact_steps < steps).all()
    with monkeypatch.context() as mp:
        _no_lanes(mp)
        jumps = V.wall_impact(*args, gravity_m_per_s2=9.81)
        _no_flight(mp)
        loop = V.wall_impact(*args, gravity_m_per_s2=9.81)
    assert_same_states(lanes, loop)
    assert_same_states(jumps, loop)
    # without gravity: after the contact the sphere flies away for the rest of the run (one jump)
    with monkeypatch.context() as mp:
        _no_lanes(mp)
        jumps = V.wall_impact(*args)
        _no_flight(mp)
        loop = V.wall_impact(*args)
    assert_same_states(V.wall_impact(*args), loop)
    assert_same_states(jumps, loop)


def test_flight_jumps_of_sphere_pairs(monkeypatch):
    """Pairs that meet off-centre, pass each other without touching (delta changes sign in flight) or start
    apart and meet late; spin exactly zero (the sign of a zero torque follows delta's)."""
    n = 6
    law = V.material_coefficients(replica_kernel("hertz"), Y, NU, Y, NU, 0.6, 0.4)
    xi = np.zeros((n, 3))
    offset = np.array([0.0, 0.3, 0.9, 1.5, 2.5, 0.0]) * D  # 1.5 D, 2.5 D: they miss
    xj = np.column_stack([np.full(n, 3.0 * D), offset, np.where(np.arange(n) == 5, -0.2 * D, 0.0)])
    vi = np.column_stack([np.full(n, 0.8), np.zeros(n), np.zeros(n)])
    vj = np.column_stack([np.full(n, -0.4), np.zeros(n), np.zeros(n)])
    zero = np.zeros((n, 3))
    args = (law, R, M, xi, vi, zero, R, M, xj, vj, zero, 2.0e-6, 12000)
    jumped = V.sphere_impact(*args)
    with monkeypatch.context() as mp:
        _no_flight(mp)
        loop = V.sphere_impact(*args)
    assert jumped[0].contact_steps[:3].min() > 0 and jumped[0].contact_steps[3:5].max() == 0
    for a, b in zip(jumped, loop):
        assert_same_states(a, b)


@pytest.mark.parametrize("name", ["cdt", "epsd", "epsd2", "epsd3"])
def test_lanes_with_rolling_models_and_series(monkeypatch, name):
    """Spheres rolling and sliding on a slope (gravity tilted), rolling friction, the series recorded: the lanes'
    final state and every recorded frame are the step loop's."""
    from mastercurve.physics import rolling as RF
    n = 6
    k = np.arange(n)
    kernel = {"cdt": RF.cdt_torque, "epsd": RF.epsd_torque, "epsd2": RF.epsd2_torque, "epsd3": RF.epsd3_torque}[name]
    roll = RF.RollingCoefficients(name, kernel, name != "cdt", np.full(n, 0.05) + 0.02 * k, np.full(n, 0.3),
                                  np.full(n, 2.0), k % 2 == 1)
    model = "hertz" if name in ("epsd2", "cdt") else "hooke"
    law = V.material_coefficients(replica_kernel(model), Y, NU, V.RIGID_WALL_YOUNGS_PA, NU, 0.5, 0.4,
                                  char_vel_m_per_s=1.0, limit_force=k % 3 == 0)
    x0 = np.column_stack([np.zeros(n), np.zeros(n), np.full(n, R * (1.0 - 1e-4))])
    v0 = np.column_stack([0.05 * k, np.where(k % 2 == 0, 0.0, 0.01), np.where(k == 5, -0.05, 0.0)])
    w0 = np.column_stack([np.zeros(n), 0.05 * k / R, np.zeros(n)])
    slope = np.radians(2.0 + 3.0 * k)
    direction = np.column_stack([np.sin(slope), np.zeros(n), -np.cos(slope)])
    args = (law, R, M, x0, v0, w0, 2.0e-6, 1500 + 100 * k)
    kw = dict(gravity_m_per_s2=9.81, gravity_direction=direction, rolling=roll, record=True, record_every=7)
    lanes = V.wall_impact(*args, **kw)
    assert lanes.contact_steps.min() > 0
    with monkeypatch.context() as mp:
        _no_lanes(mp)
        loop = V.wall_impact(*args, **kw)
    assert_same_states(lanes, loop)


# ------------------------------------------------------------------------------- head-on pairs with cohesion


def _pair_params(name, n, reduce_):
    """The e2e decks' cohesion values (tests/e2e/test_cohesion_liggghts.py), with ``tangential_reduce``."""
    from mastercurve.physics import cohesion as C
    if name.startswith("sjkr"):
        return C.cohesion_params(n, energy_density=3.0e5, tangential_reduce=reduce_)
    return C.cohesion_params(n, surface_tension=0.072, contact_angle_i_rad=C.contact_angle_rad(20.0),
                             contact_angle_j_rad=C.contact_angle_rad(40.0), fluid_viscosity=1.0e-4,
                             min_separation_ratio=0.01, max_separation_ratio=1.1, liquid_i=0.01, liquid_j=0.01,
                             bond_fraction=0.05 if name == "washino" else 0.0, tangential_reduce=reduce_)


def _pair_cases(name):
    """Head-on pairs of 1 mm spheres: slow ones held by the bridge (or by sjkr2), fast ones that leave (bridges
    rupture), unequal spheres, from inside and outside a capillary window (washino's bridge forms on
    approach), two starting with a bridge (``contflag`` 1), one at a gap of exactly 0 (touching at the next
    step); ``(law arguments, head_on_impact arguments after the law)``."""
    r = 0.5e-3
    m = sphere_mass_kg(RHO, 2.0 * r)
    speed = np.array([0.002, 0.05, 0.2, 1.0, 2.0, 3.0, 0.5, 0.02, 0.3])
    gap0 = np.array([1e-6, 0.5e-4, 0.5e-4, 0.5e-4, 3.0e-4, 1.0e-6, 0.0, 2.0e-5, 1.0e-6])
    rj = r * np.array([1.0, 1.0, 0.7, 1.0, 1.0, 1.3, 1.0, 0.8, 1.0])
    mj = sphere_mass_kg(RHO, 2.0 * rj)
    steps = 3000 + 150 * np.arange(speed.size)
    bridge = np.where(np.arange(speed.size) % 4 == 1, 1.0, 0.0)
    return bridge, (r, m, 0.0, speed, rj, mj, r + rj + gap0, 0.0, 5.0e-7, steps)


@pytest.mark.parametrize("limit_force,mu", [(False, 0.3), (True, 0.0)])
@pytest.mark.parametrize("name,reduce_", [(None, False)] + [(name, reduce_) for name in ("sjkr", "sjkr2", "easo",
                                                                                         "washino")
                                                             for reduce_ in (False, True)])
@pytest.mark.parametrize("model", ["hooke", "hertz"])
def test_pair_lanes_give_the_numpy_step_loop(monkeypatch, model, name, reduce_, limit_force, mu):
    """verlet3d.head_on_impact case by case in Python floats (verlet3d_lanes.pair_on_line_case) against its
    NumPy step loop (PAIR_LANES_MAX_CASES 0): the final x and vx of both spheres to the last bit, signs of zeros
    included (tolerance 0), on hooke and hertz, without and with every cohesion model, limitForce, a zero
    friction (every step with a spring slips), tangential_reduce.  Every case took the float lanes, but the one
    whose float operation raised (its NumPy loop ran it alone)."""
    from mastercurve.physics import cohesion as C
    kernels = {"sjkr": C.SJKR, "sjkr2": C.SJKR2, "easo": C.EASO, "washino": C.WASHINO}
    bridge, args = _pair_cases(name or "")
    n = args[3].size
    law = V.material_coefficients(replica_kernel(model), Y, NU, Y, NU, np.full(n, 0.5), mu, char_vel_m_per_s=1.0,
                                  limit_force=limit_force)
    if name is not None:
        law = law._replace(cohesion=C.Cohesion3D(kernels[name], _pair_params(name, n, reduce_), bridge=bridge))
    taken = []
    case = V.lanes.pair_on_line_case
    monkeypatch.setattr(V.lanes, "pair_on_line_case", lambda *a: (taken.append(1), case(*a), taken.pop())[1])
    lanes = V.head_on_impact(law, *args)
    # every case ran in floats but washino's at a gap of exactly 0, whose force NumPy evaluates as inf and NaN
    assert taken == ([1] if name == "washino" else [])
    with monkeypatch.context() as mp:
        mp.setattr(V.lanes, "PAIR_LANES_MAX_CASES", 0)
        loop = V.head_on_impact(law, *args)
    for got, want in zip(lanes, loop):
        np.testing.assert_array_equal(np.signbit(got), np.signbit(want))
        np.testing.assert_array_equal(got, want)
    xi, vi, xj, vj = loop
    assert (vj > vi).any()  # some pairs leave
    if name in ("easo", "washino") or (name == "sjkr2" and model == "hertz"):
        assert (np.abs(vj - vi) < 1e-3).any()  # and some are held together


def test_a_pair_whose_float_operation_raises_takes_the_numpy_path(monkeypatch):
    """Where a case's float operation raises (a division by zero: NumPy gives an inf there) head_on_impact runs
    that case in its NumPy loop alone: all cases are its loop's doubles (tolerance 0), not an error."""
    from mastercurve.physics import cohesion as C
    bridge, args = _pair_cases("easo")
    n = args[3].size
    law = V.material_coefficients(replica_kernel("hooke"), Y, NU, Y, NU, np.full(n, 0.5), 0.3, char_vel_m_per_s=1.0)
    law = law._replace(cohesion=C.Cohesion3D(C.EASO, _pair_params("easo", n, False), bridge=bridge))
    with monkeypatch.context() as mp:
        mp.setattr(V.lanes, "PAIR_LANES_MAX_CASES", 0)
        loop = V.head_on_impact(law, *args)

    case, seen = V.lanes.pair_on_line_case, []

    def raising(*a):  # the second case and the fifth raise
        seen.append(1)
        if len(seen) in (2, 5):
            raise ZeroDivisionError("float division by zero")
        return case(*a)
    monkeypatch.setattr(V.lanes, "pair_on_line_case", raising)
    for got, want in zip(V.head_on_impact(law, *args), loop):
        np.testing.assert_array_equal(np.signbit(got), np.signbit(want))
        np.testing.assert_array_equal(got, want)
    assert len(seen) == n
