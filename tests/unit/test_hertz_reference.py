"""The converged Hertz reference (mastercurve.physics.hertz_reference): order 4 in every phase, LIGGGHTS'
model hertz giving back its requested e without gravity, the RK4 in t converging to it at its own order, each
row's doubles its own, and the rows it hands to the RK4 in t."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import mastercurve.physics.hertz_reference as H
from mastercurve.physics.accurate import accurate_rebound, accurate_rebound_rows, rebound_cache
from mastercurve.physics.hertz import hertz_contact_time_s, restitution_model_hertz
from mastercurve.physics.laws import HertzDamped

# a scaled grid (m = k = v0 = 1): damping alpha, the two exponents of LIGGGHTS' models, gravity groups g X / v0^2
# from none to far beyond a deck's (1e-4), both contact-end criteria
GRID = list(itertools.product([0.0, 0.02, 0.1, 0.3, 0.6, 1.0], [0.25, 0.5], [0.0, 0.01, 0.2], [False, True]))


def _grid():
    alpha, a, g, lf = (np.array(col) for col in zip(*GRID))
    n = alpha.size
    tc = hertz_contact_time_s(np.ones(n), np.ones(n), np.ones(n))
    return np.ones(n), HertzDamped.of(1.0, alpha, a, n), np.ones(n), tc, g, lf


def _at(scale, monkeypatch, *args):
    """The converged rebound with every phase's step count times ``scale``."""
    with monkeypatch.context() as mp:
        for name in ("TAU_STEPS", "TIME_STEPS_PER_CONTACT", "W_STEPS"):
            mp.setattr(H, name, int(getattr(H, name) * scale))
        return H.hertz_rebound_converged(*args)


def test_the_error_falls_sixteenfold_per_doubling_and_is_below_its_stated_bound(monkeypatch):
    """Order 4: the differences to the run at 8 times the steps fall by >= 12 per doubling (16 in theory) in e,
    t_end and the deepest overlap, over the grid; at the defaults |e - e(8x)| <= DEFAULT_E_ERROR (measured
    3.4e-9).  Tolerances: the ratio 12 (measured 15.8-17.0); the bound as stated in the module."""
    args = _grid()
    runs = [_at(s, monkeypatch, *args) for s in (1, 2, 4, 8)]
    fine = runs[-1]
    assert np.array_equal(fine.leaves, runs[0].leaves)
    out = fine.leaves
    for field in ("e", "t_end_s", "overlap_max_m"):
        err = [np.abs(getattr(r, field)[out] / getattr(fine, field)[out] - 1.0).max() for r in runs[:3]]
        assert err[0] / err[1] >= 12.0 and err[1] / err[2] >= 12.0, (field, err)
    assert np.abs(runs[0].e - fine.e).max() <= H.DEFAULT_E_ERROR
    assert np.all(runs[0].e[~out] == 0.0) and np.all(np.isinf(runs[0].t_end_s[~out]))


def test_model_hertz_without_gravity_gives_back_the_requested_e(monkeypatch):
    """LIGGGHTS' model hertz damps so that e is the requested one at any impact speed; the converged reference
    gives it within 2.4e-9 (measured, over e = 0.05 .. 0.99), 16 times closer per doubling of the steps, where
    the RK4 in t at 8000 steps was off by up to 1.8e-6.  Tolerances: 3e-9 (DEFAULT_E_ERROR's grid is harder:
    gravity); the ratio 12 per doubling."""
    e_req = np.array([0.05, 0.1, 0.3, 0.5, 0.6, 0.75, 0.8, 0.95, 0.99])
    err = []
    for scale in (1, 2):
        with monkeypatch.context() as mp:
            for name in ("TAU_STEPS", "TIME_STEPS_PER_CONTACT", "W_STEPS"):
                mp.setattr(H, name, int(getattr(H, name) * scale))
            err.append(np.abs(restitution_model_hertz(e_req) - e_req))
    assert err[0].max() <= 3e-9
    assert np.all(err[0][err[0] > 1e-10] / err[1][err[0] > 1e-10] >= 12.0)


def test_the_rk4_in_time_converges_to_it_at_its_own_order():
    """accurate.accurate_rebound (RK4 in t, order 1.25 here: the x^(1/4) dashpot) converges to the converged
    rebound: on the grid's spheres that leave, its difference in e falls >= 3.5 times from t_c / 8000 to
    t_c / 32000 (4^1.25 = 5.7; measured 4.25-5.7) and is at most 4e-6 at 8000 (measured 3.7e-6, at the gravity
    group 0.2, beyond physics.hertz's 3e-6 for decks' gravity); both agree on which spheres leave, and t_end
    within 1e-5.  Tolerances: the ratio 3.5 (the RK4's error is not yet one clean power at 8000 steps); 4e-6 and
    1e-5 from the measured 3.7e-6 and 4e-6."""
    m, law, v0, tc, g, lf = _grid()
    conv = H.hertz_rebound_converged(m, law, v0, tc, g, lf)
    out = conv.leaves
    j = np.flatnonzero(out)
    diff = []
    for steps in (8000, 32000):
        rk4 = accurate_rebound(m[j], law.take(j), v0[j], tc[j] / steps, contact_time_s=tc[j], gravity_m_per_s2=g[j],
                               limit_force=lf[j])
        assert np.all(rk4.leaves)
        diff.append(np.abs(conv.e[j] - rk4.e))
        if steps == 8000:
            assert np.abs(conv.t_end_s[j] / rk4.t_end_s - 1.0).max() <= 1e-5
    assert diff[0].max() <= 4e-6
    big = diff[0] > 1e-8  # the rows where the RK4's error stands above round-off and the converged one's 5e-9
    assert big.sum() >= 20 and np.all(diff[0][big] / diff[1][big] >= 3.5)
    stuck = H.hertz_rebound_converged(m[~out], law.take(np.flatnonzero(~out)), v0[~out], tc[~out], g[~out], lf[~out])
    rk4 = accurate_rebound(m[~out], law.take(np.flatnonzero(~out)), v0[~out], tc[~out] / 8000,
                           contact_time_s=tc[~out], gravity_m_per_s2=g[~out], limit_force=lf[~out])
    assert not rk4.leaves.any() and np.all(stuck.e == 0.0)


def test_each_rows_doubles_are_its_own():
    """Each row of the grid integrated alone and among the grid's other rows gives the same doubles (tolerance
    0), the rows handed to the RK4 in t included: the arithmetic is elementwise, and an event located in a step
    stops iterating row by row (test_an_event_is_located_row_by_row)."""
    m, law, v0, tc, g, lf = _grid()
    both = H.hertz_rebound_converged(m, law, v0, tc, g, lf)
    for i in range(len(GRID)):
        one = H.hertz_rebound_converged(m[[i]], law.take([i]), v0[[i]], tc[[i]], g[[i]], lf[[i]])
        for field in ("e", "t_end_s", "leaves", "steps", "overlap_max_m"):
            assert getattr(one, field)[0] == getattr(both, field)[i], (i, field)


def test_rows_the_phases_do_not_take_are_the_rk4_in_time():
    """An exponent whose 4a is not an integer (x^a is no power series in tau or w) and a sphere so damped that
    it creeps out for ever go to accurate_rebound at t_c / REFERENCE_STEPS_PER_CONTACT: the same doubles as
    that call (tolerance 0).  The others of the call take ~330 RK4 steps, not 8000."""
    m, v0 = np.ones(3), np.ones(3)
    law = HertzDamped(np.ones(3), np.array([0.3, 2.5, 0.3]), np.array([0.3, 0.25, 0.25]))
    tc = hertz_contact_time_s(m, law.k_N_per_m1_5, v0)
    conv = H.hertz_rebound_converged(m, law, v0, tc, 0.0, False)
    rk4 = accurate_rebound(m[:2], law.take([0, 1]), v0[:2], tc[:2] / H.REFERENCE_STEPS_PER_CONTACT,
                           contact_time_s=tc[:2], gravity_m_per_s2=np.zeros(2), limit_force=np.zeros(2, dtype=bool))
    assert np.array_equal(conv.e[:2], rk4.e) and np.array_equal(conv.leaves[:2], rk4.leaves)
    assert conv.leaves[0] and not conv.leaves[1] and conv.e[1] == 0.0
    assert conv.steps[2] < 500


def test_the_rows_function_caches_the_converged_rebound_under_its_own_key():
    """accurate_rebound_rows with ``converged`` gives the function's values, and a cache keyed apart from the
    RK4's (a converged row met again is not taken for an RK4 row of the same parameters); giving both a step count
    and ``converged``, or neither, is refused."""
    m, law, v0, tc, g, lf = _grid()
    direct = H.hertz_rebound_converged(m, law, v0, tc, g, lf)
    with rebound_cache():
        rows = accurate_rebound_rows(m, law, v0, tc, None, g, lf, converged=H.hertz_rebound_converged)
        rk4 = accurate_rebound_rows(m, law, v0, tc, 400, g, lf)
    assert np.array_equal(rows.e, direct.e) and np.array_equal(rows.t_end_s, direct.t_end_s)
    assert not np.array_equal(rk4.e, direct.e)
    with pytest.raises(ValueError, match="not both or neither"):
        accurate_rebound_rows(m, law, v0, tc, 400, g, lf, converged=H.hertz_rebound_converged)
    with pytest.raises(ValueError, match="not both or neither"):
        accurate_rebound_rows(m, law, v0, tc, None, g, lf)


def test_an_event_is_located_row_by_row():
    """Two roots located together get the doubles they get alone (tolerance 0): a row's bracket is frozen once
    it has converged.  With one stop for all rows the cubic's root moved in its last bit while the other row
    still iterated."""
    together = H._root_in_step(lambda s: np.array([0.3 - s[0] ** 3, np.exp(-3.0 * s[1]) - 0.2]),
                               np.array([0.3, 0.8]), np.array([1.0, 1.0]))
    cubic = H._root_in_step(lambda s: 0.3 - s ** 3, np.array([0.3]), np.array([1.0]))
    decay = H._root_in_step(lambda s: np.exp(-3.0 * s) - 0.2, np.array([0.8]), np.array([1.0]))
    assert together[0] == cubic[0] and together[1] == decay[0]
    assert abs(cubic[0] - 0.3 ** (1.0 / 3.0)) <= 1e-12 and abs(decay[0] - np.log(5.0) / 3.0) <= 1e-12
