"""The NumPy replica of LIGGGHTS' scheme and the stability limit."""

import numpy as np
import pytest

from mastercurve.physics.integrator import liggghts_verlet, restitution_from_frame
from mastercurve.physics.linear import contact_time_s, exact_rebound, impact_speed_m_per_s, sphere_mass_kg
from mastercurve.physics.stability import largest_stable_dt_s, spectral_radius

M = sphere_mass_kg(1000.0, 0.01)
R = 0.005
KAPPA = 1000.0
V0 = impact_speed_m_per_s(1.0)
TC = contact_time_s(M, KAPPA)


def test_fast_mode_matches_replay():
    """Skipping free flight and stopping after separation changes e only by round-off (1e-12)."""
    eta = np.array([0.0, 0.05, 0.2, 0.5])
    dt = TC / 512
    n = np.full(4, int(1.2 * TC / dt) + int(np.sqrt(2.0 / 9.81) / dt) + 10)
    args = (M, R, KAPPA, eta, R + 1.0, 0.0, dt, n)
    replay = liggghts_verlet(*args, replay=True)
    fast = liggghts_verlet(*args)
    e_replay, _ = restitution_from_frame(replay.z_m, replay.vz_m_per_s, R, 1.0)
    e_fast, _ = restitution_from_frame(fast.z_m, fast.vz_m_per_s, R, 1.0)
    np.testing.assert_allclose(e_fast, e_replay, atol=1e-12)


def test_cases_are_independent():
    """A case gives the same bits alone or beside others with other step counts."""
    eta = np.array([0.0, 0.1, 0.3])
    dt = np.array([TC / 100, TC / 300, TC / 1000])
    n = np.array([150, 460, 1500])
    together = liggghts_verlet(M, R, KAPPA, eta, R, -V0, dt, n, replay=True)
    for i in range(3):
        alone = liggghts_verlet(M, R, KAPPA, eta[i], R, -V0, dt[i], n[i], replay=True)
        assert alone.z_m == together.z_m[i] and alone.vz_m_per_s == together.vz_m_per_s[i]


def test_first_order_convergence():
    """e converges as dt^1 (the dashpot sees the half-step velocity; the force jumps at contact end)."""
    eta = 0.3 * 2.0 * np.sqrt(KAPPA * M)
    exact = exact_rebound(M, KAPPA, eta, V0).e
    errors = []
    for n_per in (256, 512, 1024, 2048):
        dt = TC / n_per
        final = liggghts_verlet(M, R, KAPPA, eta, R, -V0, dt, int(1.3 * TC / dt), replay=True)
        errors.append(abs(restitution_from_frame(final.z_m, final.vz_m_per_s, R, 1.0)[0] - exact))
    order = np.polyfit(np.log([256, 512, 1024, 2048]), np.log(errors), 1)[0]
    assert -order == pytest.approx(1.0, abs=0.25)  # observed order within 0.25 of 1


def test_stability_limit():
    # undamped velocity Verlet: stable for omega0 dt < 2 (radius 1), unstable beyond
    assert spectral_radius(1.99, 0.0) == pytest.approx(1.0, abs=1e-9)
    assert spectral_radius(2.01, 0.0) > 1.0
    omega0 = np.sqrt(KAPPA / M)
    assert largest_stable_dt_s(M, KAPPA, 0.0) == pytest.approx(2.0 / omega0, rel=1e-9)
    # damping lowers the limit
    assert largest_stable_dt_s(M, KAPPA, 5.0) < 2.0 / omega0


# ----------------------------------------------------------------------------- flights jumped with cohesion

COH_R = 5.0e-4
COH_M = sphere_mass_kg(2500.0, 2.0 * COH_R)


def _wall_cohesion(name, n, close_on_wall):
    """A WallCohesion1D with the e2e decks' values (tests/e2e/test_cohesion_liggghts.py)."""
    from mastercurve.physics import cohesion as C
    kernel = {"sjkr": C.SJKR, "sjkr2": C.SJKR2, "easo": C.EASO, "washino": C.WASHINO}[name]
    if name.startswith("sjkr"):
        params = C.cohesion_params(n, energy_density=3.0e5)
    else:
        params = C.cohesion_params(n, surface_tension=0.072, contact_angle_i_rad=C.contact_angle_rad(20.0),
                                   contact_angle_j_rad=C.contact_angle_rad(40.0), fluid_viscosity=1.0e-3,
                                   min_separation_ratio=0.01, max_separation_ratio=1.1, liquid_i=0.01,
                                   liquid_j=0.01, bond_fraction=0.05 if name == "washino" else 0.0)
    return C.WallCohesion1D(kernel, params, close_on_wall=close_on_wall)


@pytest.mark.parametrize("close_on_wall", [False, True])
@pytest.mark.parametrize("name", ["sjkr", "sjkr2", "easo", "washino"])
def test_replay_flights_with_cohesion_give_the_step_loop(monkeypatch, name, close_on_wall):
    """replay=True jumps the flights off the wall (_fly_replay) with the doubles of the step loop: final z, vz,
    overlap_max and the bridge history at tolerance 0, signs of zeros included, against the loop with the jumps
    replaced by none.  The spheres start 1 um and 2e-5 m (inside the close window, 0.21 R) above the plane, with
    gravity (slow ones bounce back onto it: they leave the contact, some the window, and land again) and without
    (they leave for good)."""
    import mastercurve.physics.integrator as I
    monkeypatch.setattr(I, "LANES_MAX_CASES", 0)  # the NumPy loop's jumps (the float cases step every step)
    speed = np.array([0.02, 0.03, 0.05, 0.1, 0.3, 1.0])
    gap0 = np.array([1.0e-6, 1.0e-6, 2.0e-5, 1.0e-6, 2.0e-5, 1.0e-6])
    n = speed.size
    kappa, eta = np.full(n, 1.0e4), np.full(n, 0.01)
    for g in (9.81, 0.0):
        args = (COH_M, COH_R, kappa, eta, COH_R + gap0, -speed, 5.0e-7, 8000)  # one step count: no compaction
        jumps, zeroed = [], []

        def recording(z, vz, f, dt, dtf_m, r, left, coh):  # the steps jumped, and bridges a jump zeroed
            before = coh.bridge.copy()
            jumps.append(fly(z, vz, f, dt, dtf_m, r, left, coh))
            zeroed.append(bool(((before == 1.0) & (coh.bridge == 0.0)).any()))
            return jumps[-1]

        with monkeypatch.context() as mp:
            fly = I._fly_replay
            mp.setattr(I, "_fly_replay", recording)
            coh_jumped = _wall_cohesion(name, n, close_on_wall)
            jumped = liggghts_verlet(*args, gravity_m_per_s2=g, replay=True, cohesion=coh_jumped)
        touching = []
        with monkeypatch.context() as mp:
            mp.setattr(I, "_fly_replay", lambda *a, **k: None)
            step = I._step
            mp.setattr(I, "_step", lambda z, *a, **k: (step(z, *a, **k), touching.append(COH_R - np.abs(z) >= 0.0)))
            coh_loop = _wall_cohesion(name, n, close_on_wall)
            loop = liggghts_verlet(*args, gravity_m_per_s2=g, replay=True, cohesion=coh_loop)
        for x, y in zip((*jumped[:3], coh_jumped.bridge), (*loop[:3], coh_loop.bridge)):  # tolerance 0, sign bits too
            assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))
        touching = np.array(touching)
        contacts = (touching[1:] & ~touching[:-1]).sum(axis=0) + touching[0]
        assert contacts.min() >= 1 and sum(int(a.sum()) for a in jumps) > 0
        if g > 0.0:
            assert contacts.max() >= 2  # one bounces back onto the wall between jumps
        if name in ("easo", "washino") and not close_on_wall and g == 0.0:
            assert any(zeroed)  # a jump out of the close window took the history kept inside it


def test_track_separation_reads_the_state_only_and_says_whether_the_first_contact_ended():
    """With track_separation the doubles are the same (tolerance 0), and ``left_wall`` says whether the first
    contact ended.  hooke (1e4 N/m) with sjkr2 under gravity: at 0.005 m/s the sphere hops off the wall and is
    back on it at the last step (it left all the same), at 0.3 m/s it is in flight at the end; with
    cohesionEnergyDensity 5e6 J/m^3 (kc = 2 pi R k = 1.6 kn: the spring softened past zero) it sinks and never
    leaves (measured, 8000 steps of 5e-7 s)."""
    from mastercurve.physics import cohesion as C
    speed = np.array([0.005, 0.3, 0.05])
    n = speed.size
    kappa, eta = np.full(n, 1.0e4), np.full(n, 0.01)
    args = (COH_M, COH_R, kappa, eta, np.full(n, COH_R), -speed, 5.0e-7, 8000)
    coh = lambda: C.WallCohesion1D(C.SJKR2, C.cohesion_params(n, energy_density=np.array([3e5, 3e5, 5e6])))
    plain = liggghts_verlet(*args, gravity_m_per_s2=9.81, replay=True, cohesion=coh())
    tracked = liggghts_verlet(*args, gravity_m_per_s2=9.81, replay=True, cohesion=coh(), track_separation=True)
    assert plain.left_wall is None
    for x, y in zip(plain[:3], tracked[:3]):
        assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))
    on_wall = COH_R - np.abs(tracked.z_m) >= 0.0  # the LIGGGHTS contact test at the last step
    assert tracked.left_wall.tolist() == [True, True, False]
    assert on_wall.tolist() == [True, False, True]


def _float_law(name):
    """``(normal_force, p1, p2)`` of the normal laws the 1-D replica runs in floats (FLOAT_NORMAL_FORCES)."""
    from mastercurve.physics.hertz import hertz_stiffness_wall_force, hertz_wall_force
    from mastercurve.physics.integrator import hooke_stiffness_wall_force
    return {"hooke/stiffness": (hooke_stiffness_wall_force, 2000.0, 0.02),
            "hertz": (hertz_wall_force, 5.0e7 / (2.0 * (1.0 - 0.09)), -0.2),
            "hertz/stiffness": (hertz_stiffness_wall_force, 5.0e7, 200.0)}[name]


@pytest.mark.parametrize("limit_force", [False, True])
@pytest.mark.parametrize("name", ["sjkr", "sjkr2", "easo", "washino"])
@pytest.mark.parametrize("law", ["hooke/stiffness", "hertz", "hertz/stiffness"])
def test_float_cases_with_cohesion_give_the_numpy_loop(monkeypatch, law, name, limit_force):
    """liggghts_verlet (replay) of a few cases with a cohesion model, case by case in Python floats
    (integrator._float_case), against its NumPy loop (LANES_MAX_CASES 0): final z, vz, overlap_max, left_wall
    and the bridge history at tolerance 0, signs of zeros included, with and without gravity.  Spheres of
    0.35-0.65 mm from 1e-6 m above the plane (one from exactly on it, two with a bridge at the start), slow
    ones trapped or hopping, fast ones leaving.  Every case took the float path."""
    import mastercurve.physics.integrator as I
    normal_force, p1, p2 = _float_law(law)
    rng = np.random.default_rng(3)
    n = 9
    r = 0.5e-3 * (0.7 + 0.6 * rng.random(n))
    m = sphere_mass_kg(2500.0, 2.0 * r)
    speed = np.array([0.002, 0.01, 0.05, 0.2, 1.0, 3.0, 0.5, 0.02, 0.3])
    gap0 = np.array([1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 0.0, 1e-6, 1e-6])
    steps = 3000 + 150 * np.arange(n)
    bridge = np.where(np.arange(n) % 4 == 1, 1.0, 0.0)
    cases = []
    floats = I._float_case
    monkeypatch.setattr(I, "_float_case", lambda *a: (cases.append(1), floats(*a))[1])
    for g in (9.81, 0.0):
        results = []
        for lanes in (I.LANES_MAX_CASES, 0):
            with monkeypatch.context() as mp:
                mp.setattr(I, "LANES_MAX_CASES", lanes)
                coh = _wall_cohesion(name, n, False)
                coh.bridge = bridge.copy()
                st = liggghts_verlet(m, r, p1, p2, r + gap0, -speed, 5.0e-7, steps, gravity_m_per_s2=g,
                                     limit_force=limit_force, replay=True, normal_force=normal_force, cohesion=coh,
                                     track_separation=True)
                results.append((st, coh.bridge))
        (a, bridge_a), (b, bridge_b) = results
        for x, y in zip((*a[:3], bridge_a), (*b[:3], bridge_b)):
            assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))
        assert np.array_equal(a.left_wall, b.left_wall)
        assert a.left_wall.any()  # some leave
        if g > 0.0 and law == "hertz" and name != "washino":
            assert not a.left_wall.all()  # some never do (held by the model on the wall)
    assert len(cases) == 2 * n


def test_a_float_case_that_raises_runs_in_the_numpy_loop(monkeypatch):
    """A case whose float operation raises (a division by zero: NumPy gives an inf there) runs in the NumPy loop
    alone, from the bridge history it started with: every case is the loop's doubles (tolerance 0)."""
    import mastercurve.physics.integrator as I
    normal_force, p1, p2 = _float_law("hertz")
    n = 6
    speed = np.array([0.01, 0.05, 0.2, 1.0, 0.02, 0.3])
    bridge = np.array([0.0, 1.0, 0.0, 1.0, 0.0, 0.0])
    args = (COH_M, COH_R, p1, p2, np.full(n, COH_R + 1e-6), -speed, 5.0e-7, 4000)
    kw = dict(gravity_m_per_s2=9.81, replay=True, normal_force=normal_force, track_separation=True)
    with monkeypatch.context() as mp:
        mp.setattr(I, "LANES_MAX_CASES", 0)
        coh_loop = _wall_cohesion("easo", n, False)
        coh_loop.bridge = bridge.copy()
        loop = liggghts_verlet(*args, cohesion=coh_loop, **kw)
    floats, seen = I._float_case, []

    def raising(*a):  # the second case and the fourth raise
        seen.append(1)
        if len(seen) in (2, 4):
            raise ZeroDivisionError("float division by zero")
        return floats(*a)
    monkeypatch.setattr(I, "_float_case", raising)
    coh = _wall_cohesion("easo", n, False)
    coh.bridge = bridge.copy()
    got = liggghts_verlet(*args, cohesion=coh, **kw)
    for x, y in zip((*got[:3], coh.bridge), (*loop[:3], coh_loop.bridge)):
        assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))
    assert np.array_equal(got.left_wall, loop.left_wall) and len(seen) == n
