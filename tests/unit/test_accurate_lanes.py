"""The RK4 reference's Python-float lanes (physics.accurate._hertz_lanes, a few Hertz cases) and its NumPy lanes
with the Hertz force written out (_hertz_batch) give the doubles of its generic NumPy loop: tolerance 0, every field,
with and without limitForce, gravity that leaves some spheres stuck, both dashpot exponents."""

import numpy as np

from mastercurve.physics import accurate as A
from mastercurve.physics.hertz import hertz_contact_time_s
from mastercurve.physics.laws import HertzDamped


def _cases(n=12):
    rng = np.random.default_rng(3)
    m = 10.0 ** rng.uniform(-7, -3, n)
    k = 10.0 ** rng.uniform(6, 9, n)
    a = np.where(np.arange(n) % 2 == 0, 0.25, 0.5)
    v0 = 10.0 ** rng.uniform(-2, 0.5, n)
    c = -rng.uniform(0.0, 2.0, n) * np.sqrt(m * k) * 0.5  # LIGGGHTS' gamman < 0 convention of the law: damping
    c = np.abs(c) * 10.0 ** rng.uniform(-3, 0, n)
    g = np.where(np.arange(n) % 3 == 0, 0.0, 10.0 ** rng.uniform(0, 4, n))  # strong gravity: some stick
    lf = np.arange(n) % 4 >= 2
    tc = hertz_contact_time_s(m, k, v0)
    return m, HertzDamped.of(k, c, a, n), v0, tc, g, lf


def test_lanes_give_the_numpy_lanes(monkeypatch):
    m, law, v0, tc, g, lf = _cases()
    for steps in (50.0, 400.0):
        args = (m, law, v0, tc / steps)
        kw = dict(contact_time_s=tc, gravity_m_per_s2=g, limit_force=lf)
        lanes = A.accurate_rebound(*args, **kw)
        with monkeypatch.context() as mp:
            mp.setattr(A, "LANES_MAX_CASES", 0)
            batch = A.accurate_rebound(*args, **kw)
        assert lanes.leaves.any() and not lanes.leaves.all()  # the cases cover both outcomes
        for name, x, y in zip(lanes._fields, lanes, batch):
            assert np.array_equal(np.asarray(x), np.asarray(y)), name
            if np.asarray(x).dtype.kind == "f":
                assert np.array_equal(np.signbit(x), np.signbit(y)), name
        # one criterion for all cases (a bool, not one per case): the same doubles as the per-case call
        for crit in (False, True):
            one = A.accurate_rebound(*args, contact_time_s=tc, gravity_m_per_s2=g, limit_force=crit)
            per_case = A.accurate_rebound(*args, contact_time_s=tc, gravity_m_per_s2=g,
                                          limit_force=np.full(m.size, crit))
            assert all(np.array_equal(x, y) for x, y in zip(one, per_case))


class _AnyLaw(HertzDamped):
    """The Hertz law under another type: ``accurate_rebound`` runs it in its generic loop (law.force)."""

    __slots__ = ()


def test_hertz_batch_gives_the_generic_loop(monkeypatch):
    # _hertz_batch (the Hertz force written out) against the generic loop: tolerance 0, every field
    m, law, v0, tc, g, lf = _cases()
    monkeypatch.setattr(A, "LANES_MAX_CASES", 0)
    outcomes = set()
    for steps in (50.0, 400.0):
        for crit in (lf, False, True):
            kw = dict(contact_time_s=tc, gravity_m_per_s2=g, limit_force=crit)
            batch = A.accurate_rebound(m, law, v0, tc / steps, **kw)
            generic = A.accurate_rebound(m, _AnyLaw(*law), v0, tc / steps, **kw)
            outcomes.update(zip(batch.leaves.tolist(), np.isinf(batch.t_end_s).tolist()))
            for name, x, y in zip(batch._fields, batch, generic):
                assert np.array_equal(np.asarray(x), np.asarray(y)), name
                if np.asarray(x).dtype.kind == "f":
                    assert np.array_equal(np.signbit(x), np.signbit(y)), name
    assert {(True, False), (False, True)} <= outcomes  # the cases cover leaving and sticking
