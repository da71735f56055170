"""The 3-D replica's free-flight jumps (verlet3d._fly) with a cohesion model give its step loop's doubles.

A flight is jumped outside the window of the model's ``surfacesClose`` path (regime FREE of verlet3d._regime) and
inside it where the model cannot act (IDLE: no bridge, none to form); the loop takes every step into another
regime.  Each case below is run with the jumps and with the plain step loop (``_fly`` replaced by one that jumps
nothing).  Tolerance 0 everywhere, signs of zeros and the bridge history included: the jumps claim the same IEEE
operations in the same order (the step loop itself is compared with LIGGGHTS bit for bit in
tests/e2e/test_cohesion_liggghts.py).  Each test also asserts which regimes were jumped, so a case that stops
jumping (or never needed the jump) fails rather than passing trivially."""

import numpy as np
import pytest

from mastercurve.models import replica_kernel
from mastercurve.physics import cohesion as C
from mastercurve.physics import verlet3d as V
from mastercurve.physics.linear import sphere_mass_kg

from conftest import assert_same_states

Y, NU, RHO, D = 5.0e7, 0.3, 2500.0, 1.0e-3
R, M = 0.5 * D, sphere_mass_kg(RHO, D)
KERNELS = {"sjkr": C.SJKR, "sjkr2": C.SJKR2, "easo": C.EASO, "washino": C.WASHINO}


def _params(name, n):
    """The e2e decks' values (tests/e2e/test_cohesion_liggghts.py): 3e5 J/m^3, or water-like bridges."""
    if name.startswith("sjkr"):
        return C.cohesion_params(n, energy_density=3.0e5)
    theta_i, theta_j = C.contact_angle_rad(20.0), C.contact_angle_rad(40.0)
    return C.cohesion_params(n, surface_tension=0.072, contact_angle_i_rad=theta_i, contact_angle_j_rad=theta_j,
                             fluid_viscosity=1.0e-4, min_separation_ratio=0.01, max_separation_ratio=1.1,
                             liquid_i=0.01, liquid_j=0.01, bond_fraction=0.05 if name == "washino" else 0.0)


def _law(name, n, wall, close_on_wall=False, mu=0.3):
    y_j = V.RIGID_WALL_YOUNGS_PA if wall else Y
    law = V.material_coefficients(replica_kernel("hertz"), Y, NU, y_j, NU, np.full(n, 0.5), mu)
    return law._replace(cohesion=C.Cohesion3D(KERNELS[name], _params(name, n), close_on_wall=close_on_wall))


def _no_flight(monkeypatch):
    monkeypatch.setattr(V, "_fly", lambda s, pair: np.zeros(s["steps"].size, dtype=np.int64))


def _jumped_regimes(monkeypatch, pair):
    """Record the regimes (verlet3d._regime at the flight's start) of the cases each jump advanced."""
    seen = set()
    fly = V._fly

    def recording(s, pair_):
        regime, _ = V._regime(s["xs"], s["rs"], pair_, s["law"].cohesion)
        advanced = fly(s, pair_)
        seen.update(regime[advanced > 0].tolist())
        return advanced

    monkeypatch.setattr(V, "_fly", recording)
    return seen


def _both(monkeypatch, run, pair):
    """``run(record)`` with the jumps (and the regimes they jumped) and with the plain step loop, recorded (the
    series: what the cases went through); every field but the series compared."""
    with monkeypatch.context() as mp:
        seen = _jumped_regimes(mp, pair)
        jumped = run(False)
    with monkeypatch.context() as mp:
        _no_flight(mp)
        loop = run(True)
    for a, b in zip(jumped if pair else [jumped], loop if pair else [loop]):
        assert_same_states(a._replace(**SERIES), b._replace(**SERIES))
    return jumped, loop, seen


SERIES = dict(series_x_m=None, series_f_N=None, series_v_m_per_s=None, series_omega_rad_per_s=None)


def _contacts(series_x, radii, pair):
    """Per case: how many contacts the recorded positions went through (steps into touching)."""
    regime, _ = V._regime(series_x, radii, pair)
    touch = regime == V.STEPPED
    return (touch[1:] & ~touch[:-1]).sum(axis=0) + touch[0]


def _pair_cases(n_steps):
    """Head-on pairs from inside the capillary window (gap 0.5e-4 m < 0.21 D) and from outside it, slow (trapped
    by a bridge) and fast (rupture, then out of the window), with spin; and off-centre pairs that miss each other,
    passing through the window at a least gap of 0.3e-4 m (inside washino's formation distance, about 8e-5 m: it
    forms a bridge apart) and of 1.5e-4 m (beyond it: the window is crossed without a force)."""
    speed = np.array([0.2, 1.0, 2.0, 1.0, 3.0, 1.0, 1.0])
    gap0 = np.array([0.5e-4, 0.5e-4, 3.0e-4, 3.0e-4, 0.5e-4, 0.0, 0.0])
    offset = np.array([0.0, 0.0, 0.0, 0.2 * D, 0.0, D + 0.3e-4, D + 1.5e-4])
    n = speed.size
    xi = np.zeros((n, 3))
    xj = np.column_stack([np.where(offset > D, 4.0 * D, D + gap0), offset, np.zeros(n)])
    vi = np.column_stack([speed, np.zeros(n), np.zeros(n)])
    wi = np.column_stack([np.zeros(n), np.zeros(n), np.where(np.arange(n) % 2 == 1, 200.0, 0.0)])
    zero = np.zeros((n, 3))
    return n, (R, M, xi, vi, wi, R, M, xj, zero, zero, 5.0e-7, n_steps + 100 * np.arange(n))


@pytest.mark.parametrize("name", list(KERNELS))
def test_pair_flights_with_cohesion_give_the_step_loop(monkeypatch, name):
    n, args = _pair_cases(2500)
    law = _law(name, n, wall=False)
    jumped, loop, seen = _both(monkeypatch, lambda record: V.sphere_impact(law, *args, record=record), pair=True)
    contacts = _contacts([loop[0].series_x_m, loop[1].series_x_m], [np.full(n, R)] * 2, True)
    np.testing.assert_array_equal(contacts, [1, 1, 1, 1, 1, 0, 0])  # the last two miss each other
    assert V.FREE in seen
    if name in ("easo", "washino"):
        assert V.IDLE in seen  # approaches and departures inside the window jumped too
        assert jumped[0].bridge[0] == 1.0 and jumped[0].bridge[2] == 0.0  # trapped; ruptured
    if name == "washino":
        assert jumped[0].bridge[5] == 0.0 and jumped[0].contact_steps[5] == 0  # formed apart and ruptured


def _wall_cases(n_steps):
    """Spheres falling onto the plane from 1 um and from 2e-5 m (inside the capillary window, 0.21 R), with and
    without gravity; slow ones bounce back onto it under gravity (they leave the contact, and at 0.03 m/s the
    window, and land again); oblique and spinning ones."""
    speed = np.array([0.03, 0.02, 0.3, 0.05, 0.3, 1.0, 0.1, 0.2])
    gap0 = np.array([1.0e-6, 1.0e-6, 1.0e-6, 2.0e-5, 1.0e-6, 2.0e-5, 1.0e-6, 2.0e-5])
    g = np.array([9.81, 9.81, 0.0, 0.0, 9.81, 0.0, 9.81, 9.81])
    n = speed.size
    x0 = np.column_stack([np.zeros(n), np.zeros(n), R + gap0])
    v0 = np.column_stack([np.where(np.arange(n) >= 6, 0.05, 0.0), np.zeros(n), -speed])
    w0 = np.column_stack([np.zeros(n), np.where(np.arange(n) % 2 == 1, 100.0, 0.0), np.zeros(n)])
    return n, (R, M, x0, v0, w0, 5.0e-7, n_steps + 100 * np.arange(n)), g


@pytest.mark.parametrize("close_on_wall", [False, True])
@pytest.mark.parametrize("name", list(KERNELS))
def test_wall_flights_with_cohesion_give_the_step_loop(monkeypatch, name, close_on_wall):
    n, args, g = _wall_cases(5000)
    law = _law(name, n, wall=True, close_on_wall=close_on_wall)
    jumped, loop, seen = _both(monkeypatch, lambda record: V.wall_impact(law, *args, gravity_m_per_s2=g,
                                                                         record=record), pair=False)
    contacts = _contacts([loop.series_x_m], [np.full(n, R)], False)
    assert contacts.min() >= 1 and contacts[:2].max() >= 2  # every case lands; a slow one lands again
    assert V.FREE in seen
    if close_on_wall and name in ("easo", "washino"):  # the window acts on the wall: jumped where it cannot
        assert V.IDLE in seen
        assert (jumped.bridge == 1.0).any() and (jumped.bridge == 0.0).any()  # held by a bridge; ruptured


@pytest.mark.parametrize("wall", [False, True])
@pytest.mark.parametrize("name", list(KERNELS))
def test_steps_with_no_case_touching_give_the_full_contact_call(monkeypatch, name, wall):
    """verlet3d._contact_apart (a step where no case touches: a bridge's stretch, a window crossed) and
    Cohesion3D.close's return with an empty window against the full calls, the series and the bridge history
    included (tolerance 0, signs of zeros too)."""
    if wall:
        n, args, g = _wall_cases(5000)
        law = _law(name, n, wall=True, close_on_wall=True)
        run = lambda: V.wall_impact(law, *args, gravity_m_per_s2=g, record=True)
    else:
        n, args = _pair_cases(2500)
        law = _law(name, n, wall=False)
        run = lambda: V.sphere_impact(law, *args, record=True)
    calls = []
    apart = V._contact_apart
    monkeypatch.setattr(V, "_contact_apart", lambda *a: calls.append(1) or apart(*a))
    shortcut = run()
    with monkeypatch.context() as mp:
        mp.setattr(V, "APART_SHORTCUT", False)
        mp.setattr(C, "EMPTY_WINDOW_SHORTCUT", False)
        full = run()
    assert len(calls) > 100  # the shortcut was taken (recorded runs step every flight: many apart steps)
    for a, b in zip([shortcut] if wall else shortcut, [full] if wall else full):
        assert_same_states(a, b)


def _head_on_cases(n_steps):
    """Head-on pairs on the x axis, no spin: from inside the capillary window and from outside it, slow (trapped
    by a bridge or by sjkr) and fast (rupture, then out of the window), unequal spheres and a pair that meets at
    3 m/s; ``(n, args of head_on_impact, the same as 3-vectors for sphere_impact)``."""
    speed = np.array([0.05, 0.2, 1.0, 2.0, 3.0, 0.5, 0.002])
    gap0 = np.array([0.5e-4, 0.5e-4, 0.5e-4, 3.0e-4, 1.0e-6, 1.0e-6, 1.0e-6])
    rj = np.array([R, R, 0.7 * R, R, 1.3 * R, R, R])
    mj = sphere_mass_kg(RHO, 2.0 * rj)
    n = speed.size
    xj = R + rj + gap0
    steps = n_steps + 100 * np.arange(n)
    line = (lambda a: np.column_stack([a, np.zeros(n), np.zeros(n)]))
    zero = np.zeros((n, 3))
    return n, (R, M, 0.0, speed, rj, mj, xj, 0.0, 5.0e-7, steps), \
        (R, M, zero, line(speed), zero, rj, mj, line(xj), zero, zero, 5.0e-7, steps)


@pytest.mark.parametrize("limit_force,mu", [(False, 0.3), (True, 0.0)])
@pytest.mark.parametrize("name", [None, *KERNELS])
@pytest.mark.parametrize("model", ["hooke", "hertz"])
def test_head_on_pairs_on_the_line_give_the_3d_replica(model, name, limit_force, mu):
    """verlet3d.head_on_impact (the x components of _pair_forces alone) against sphere_impact on the same head-on
    pairs, without and with every cohesion model, on hooke and hertz: the final x and vx of both spheres to the
    last bit, signs of zeros included (tolerance 0).  The pairs meet, some leave, some are held together (by a
    bridge, or by sjkr2 on hertz), bridges break and the spheres fly apart."""
    n, line_args, args = _head_on_cases(4000)
    plain = V.material_coefficients(replica_kernel(model), Y, NU, Y, NU, np.full(n, 0.5), mu,
                                    char_vel_m_per_s=1.0, limit_force=limit_force)
    law = plain if name is None else plain._replace(cohesion=C.Cohesion3D(KERNELS[name], _params(name, n)))
    si, sj = V.sphere_impact(law, *args)
    xi, vi, xj, vj = V.head_on_impact(law, *line_args)
    for got, want in ((xi, si.x_m[:, 0]), (vi, si.v_m_per_s[:, 0]), (xj, sj.x_m[:, 0]), (vj, sj.v_m_per_s[:, 0])):
        np.testing.assert_array_equal(np.signbit(got), np.signbit(want))
        np.testing.assert_array_equal(got, want)
    assert (si.contact_steps > 0).all() and (vj > vi).any()  # every pair met; some leave
    if name is not None:  # the model acted: the outcome is not the one without it
        assert not np.array_equal(vj, V.head_on_impact(plain, *line_args)[3])
        if name in ("easo", "washino") or (name == "sjkr2" and model == "hertz"):
            assert (np.abs(vj - vi) < 1e-3).any()  # held together
