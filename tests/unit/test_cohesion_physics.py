"""The cohesion physics (physics/cohesion.py) and its reference (physics/cohesion_reference.py): pure functions,
no LIGGGHTS.  Tolerances are stated at each assertion."""

import math

import numpy as np
import pandas as pd
import pytest

from mastercurve.models import LAWS
from mastercurve.models.cohesion import MODELS
from mastercurve.models.cohesion_cases import cohesion_law, prepared, wall_replica
from mastercurve.physics import cohesion as C
from mastercurve.physics.cohesion_reference import (CohesiveImpact, dense, dopri_step, impact, impacts,
                                                   sticking_speed, sticking_speeds)

R = 5.0e-4
HERTZ = dict(model="hertz", youngs_modulus=5.0e7, poisson_ratio=0.3, youngs_modulus_wall=7.0e10,
             poisson_ratio_wall=0.3, e_requested=0.5)


def test_sjkr_areas_are_the_cut_of_the_spheres():
    delta = np.array([1e-7, 1e-5, 1e-4])
    # wall: pi (R^2 - r^2) = pi (2 R delta - delta^2), exactly up to round-off (rel 1e-12: a difference of squares)
    np.testing.assert_allclose(C.sjkr_area_wall_m2(R, R - delta), C.sjkr_textbook_area_wall_m2(R, delta), rtol=1e-9)
    # pair of equal spheres: the intersection circle a^2 = R delta - delta^2 / 4 (rel 1e-9, cancellation)
    r = 2 * R - delta
    np.testing.assert_allclose(C.sjkr_area_pair_m2(r, R, R), np.pi * (R * delta - delta ** 2 / 4), rtol=1e-6)
    # sjkr2: 2 pi (2R*) delta; R* = R/2 for equal spheres, so 2 pi R delta (rel 1e-15: a product)
    np.testing.assert_allclose(C.sjkr2_area_pair_m2(r, R, R), 2 * np.pi * R * delta, rtol=1e-12)
    np.testing.assert_allclose(C.sjkr2_area_wall_m2(R, R - delta), 2 * np.pi * R * delta, rtol=1e-12)


def test_capillary_rupture_distance_and_units():
    # contactAngle in degrees -> radians (global_properties.cpp:727)
    assert C.contact_angle_rad(180.0) == math.pi
    # %e keeps 7 digits of surfaceLiquidContentInitial
    assert C.liggghts_initial_liquid_content(0.0123456789) == 0.01234568
    # Lian: (1 + theta/2) V^(1/3), V = volBond1000 / 1000 (rel 1e-15)
    v1000 = np.array([1e-9])
    np.testing.assert_allclose(C.lian_rupture_distance_m(v1000, np.array([0.0])), 1e-4, rtol=1e-14)
    # easo's bridge share on a wall is half the sphere's liquid; on equal spheres (1 - sqrt(3)/2)/2 each
    vi = C.liquid_volume_1000(np.array([R]), 0.01)
    assert C.easo_bond_volumes_1000(np.array([R]), np.array([R]), np.array([R]), vi, 0 * vi)[2][0] == 0.5 * vi[0]
    share = C.easo_bond_volumes_1000(np.array([R]), np.array([R]), np.array([2 * R]), vi, vi)[0][0] / vi[0]
    assert share == pytest.approx(0.5 * (1 - math.sqrt(0.75)), rel=1e-12)


def test_every_cohesion_model_is_registered_with_its_fragment():
    assert list(MODELS) == ["sjkr", "sjkr2", "easo/capillary/viscous", "washino/capillary/viscous"]
    for law in MODELS.values():
        assert law.template.startswith("contact_cohesion_") and law.kernel.touching is not None
        assert law.acts_across_gap == (law.kernel.close is not None)


def _hertz_impact(cohesion, k=3.0e5):
    rows = prepared(pd.DataFrame([dict(rho=2500.0, diameter=2 * R, limit_force=False, impact_speed=0.05, gap0=0.0,
                                       gravity=0.0, dt=1e-8, n_steps=1, **HERTZ, cohesion=cohesion,
                                       cohesion_energy_density=k, tangential_reduce=False)]))
    cl = cohesion_law(rows)
    law = LAWS["hertz"]
    return rows, CohesiveImpact(rows.mass.iat[0], R, None, law.liggghts_force, rows.youngs_effective.iat[0],
                                rows.beta.iat[0], R, False, cl.kernel, cl.params(rows))


def test_dormand_prince_is_fifth_order_with_a_fourth_order_dense_output():
    # y' = y (1 - y) from 0.1 over [0, 2] with N fixed steps: global error ~ N^-5; the dense output at each step's
    # middle is at least 4th order
    fun = lambda t, y: y * (1.0 - y)
    exact = lambda t: 1.0 / (1.0 + 9.0 * np.exp(-t))
    errs, dense_errs = [], []
    for n in (10, 20):
        h, y, t, worst = 2.0 / n, np.array([0.1]), 0.0, 0.0
        for _ in range(n):
            y_new, _, _, k = dopri_step(fun, t, y, fun(t, y), h)
            worst = max(worst, abs(dense(y, h, k, 0.5)[0] - exact(t + h / 2)))
            t, y = t + h, y_new
        errs.append(abs(y[0] - exact(2.0)))
        dense_errs.append(worst)
    assert math.log2(errs[0] / errs[1]) == pytest.approx(5.0, abs=0.4)  # order 5 (measured at N = 10, 20)
    assert math.log2(dense_errs[0] / dense_errs[1]) >= 3.8  # the continuous extension: order 4


def test_reference_converges_as_rtol_falls():
    _, imp = _hertz_impact("sjkr2")
    e = [impact(imp, 0.05, rtol=r).e for r in (1e-6, 1e-8, 1e-10, 1e-12)]
    d = np.abs(np.diff(e))
    assert d[1] < d[0] and d[2] < d[1]  # each tightening moves e less
    # measured: 1.4e-5, 4.9e-7, 3.3e-9 -- e moves by 3.3e-9 from rtol 1e-10 to 1e-12, so the rtol 1e-12 value the
    # replica tests use is good to ~1e-10 (each factor 100 in rtol gains > 30 here)
    assert d[2] < 5e-9 and d[1] / d[2] > 30


def test_replica_converges_to_the_reference_at_first_order():
    rows, imp = _hertz_impact("sjkr2")
    e_ref = impact(imp, 0.05, rtol=1e-12).e
    errors = []
    for dt in (4e-8, 2e-8, 1e-8):
        r = rows.copy()
        r["dt"], r["n_steps"] = dt, int(2e-4 / dt)
        errors.append(abs(wall_replica(r, replay=False)["vz"].iat[0] / 0.05 - e_ref))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # LIGGGHTS' scheme on a Hertz contact: first order in e (docs/hertz.md); measured 0.90 and 1.02 here
    assert np.all(np.abs(orders - 1.0) < 0.2), orders
    assert errors[-1] < 2e-5  # 13,600 steps per contact: 1.9e-5


def test_sticking_speed_scales_as_k_to_the_five_halves_with_hertz_and_sjkr2():
    # hertz + sjkr2 without gravity is self-similar in delta_eq = (3 kc / (4 Y* sqrt R))^2 and
    # v* = sqrt(kc delta_eq^2 / m): v_stick = v* f(beta) ∝ k^(5/2) (docs/cohesion.md)
    v = []
    for k in (2.0e5, 4.0e5):
        _, imp = _hertz_impact("sjkr2", k)
        v.append(sticking_speed(imp, 1e-5, 0.5, rtol=1e-10, speed_rtol=1e-8)[0])
    assert math.log(v[1] / v[0]) / math.log(2.0) == pytest.approx(2.5, abs=1e-6)  # bisection 1e-8, rtol 1e-10


def _bisection(imp, lo, hi, rtol, speed_rtol):
    """A plain bisection on single impacts: the independent check of the lane search."""
    while (hi - lo) > speed_rtol * hi:
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if impact(imp, mid, rtol=rtol).trapped else (lo, mid)
    return 0.5 * (lo + hi)


def test_sticking_speed_search_of_many_problems_at_once_brackets_the_threshold_of_a_plain_bisection():
    # the rounds of sticking_speeds (all problems' trial speeds integrated together) and a bisection on single
    # impacts both return the middle of a bracket [trapped, leaving] of relative width <= 1e-4, so they agree to
    # 1e-4 (the bracket width), and the impacts just outside it are trapped and leave
    imps = [_hertz_impact(cohesion, k)[1] for cohesion, k in (("sjkr2", 3.0e5), ("sjkr", 3.0e5), ("sjkr2", 4.0e5))]
    v, run = sticking_speeds(imps, 1e-4, 0.5, rtol=1e-8, speed_rtol=1e-4)
    for imp, v_lanes in zip(imps, v):
        assert v_lanes == pytest.approx(_bisection(imp, 1e-4, 0.5, 1e-8, 1e-4), rel=1e-4)
        assert impact(imp, v_lanes * (1 - 1e-4), rtol=1e-8).trapped
        assert not impact(imp, v_lanes * (1 + 1e-4), rtol=1e-8).trapped
    assert run == 6 + 3 * 3 * 144  # the two ends, then three rounds of 144 trials bring 8.5 in log width to 1e-4


def _same_outcome(a, b):
    """Two outcomes field by field, bit for bit (NaN equal to NaN)."""
    return all(x == y or (x != x and y != y) for x, y in zip(a, b))


def _capillary_impact(cohesion, pair):
    """A hooke sphere with a capillary model on a wall (``close_on_wall``: its bridge acts across the gap) or on an
    equal sphere (mastercurve.studies.cohesion's materials)."""
    from mastercurve.studies.cohesion import CAPILLARY, HOOKE, SPHERE, pair_impact_of, wall_impact_of
    run = dict(SPHERE, impact_speed=0.05, gap0=0.0, gravity=0.0, dt=1e-8, n_steps=1)
    if pair:
        run |= dict(rho_j=2500.0, diameter_j=2 * R)
    rows = prepared(pd.DataFrame([dict(run, **HOOKE, **CAPILLARY, cohesion=cohesion)]), pair=pair)
    return pair_impact_of(rows) if pair else wall_impact_of(rows)._replace(close_on_wall=True)


def _sjkr_pair_impact(cohesion, k):
    """A hertz pair of equal spheres with sjkr or sjkr2 (mastercurve.studies.cohesion's materials): its lanes share
    one block with the walls of the same normal law and model (cohesion_reference._group_key)."""
    from mastercurve.studies.cohesion import HERTZ as HERTZ_STUDY, SPHERE, pair_impact_of
    run = dict(SPHERE, impact_speed=0.05, gap0=0.0, gravity=0.0, dt=1e-8, n_steps=1, rho_j=2500.0,
               diameter_j=SPHERE["diameter"])
    rows = prepared(pd.DataFrame([dict(run, **HERTZ_STUDY, cohesion=cohesion, cohesion_energy_density=k,
                                       tangential_reduce=False)]), pair=True)
    return pair_impact_of(rows)


def test_impacts_integrated_together_are_the_impacts_integrated_alone():
    # lanes of different problems (sjkr, sjkr2, easo and washino, walls and pairs; the sjkr walls and pairs of one
    # normal law in one block) and speeds step together, each with its own step size, phase and events: every
    # operation is elementwise (the stages summed by einsum's own
    # loop, the dense output term by term, an event's Newton iterations frozen once that lane has converged), so
    # each outcome is bit for bit that of a one-lane run (tolerance 0).  With the stages summed by BLAS matrix
    # products, every one of 62 lanes of the test decks' problems differed from its one-lane run in some bit.
    problems = [_hertz_impact("sjkr2")[1], _hertz_impact("sjkr", 2.0e5)[1]]
    problems += [_sjkr_pair_impact(c, k) for c, k in (("sjkr2", 3.0e5), ("sjkr", 2.0e5))]  # with the walls: one block
    from mastercurve.physics.cohesion_reference import _group_key
    assert _group_key(problems[0]) == _group_key(problems[2]) and _group_key(problems[1]) == _group_key(problems[3])
    problems += [_capillary_impact(c, pair) for c in ("easo/capillary/viscous", "washino/capillary/viscous")
                 for pair in (False, True)]
    speeds = [0.01, 0.05, 0.2]
    lanes = [(p, v) for p in problems for v in speeds]
    together = impacts([p for p, _ in lanes], [v for _, v in lanes], rtol=1e-9)
    for out, (p, v) in zip(together, lanes):
        assert _same_outcome(out, impact(p, v, rtol=1e-9)), (p.kernel, v)
    # and in another batch: the same lanes in the reverse order, half of them
    for out, (p, v) in zip(impacts([p for p, _ in lanes[::2]], [v for _, v in lanes[::2]], rtol=1e-9),
                           lanes[::2]):
        assert _same_outcome(out, together[lanes.index((p, v))])


def test_a_paused_impact_continued_is_the_impact_run_alone():
    # a background lane stops, unfinished, once no other lane of its normal law and cohesion model runs, with its
    # whole state (Paused); a later call continues it from there: the outcome is bit for bit that of one
    # uninterrupted run (tolerance 0), its steps counted across the calls
    from mastercurve.physics.cohesion_reference import Paused
    problems = [_hertz_impact("sjkr2")[1], _capillary_impact("easo/capillary/viscous", True),
                _capillary_impact("washino/capillary/viscous", True)]
    pauses = 0
    for imp in problems:
        for v in (0.01, 0.2):
            state = impacts([imp, imp], [v, 5 * v], rtol=[1e-9, 1e-7], background=[0])[0]
            for call in range(3):  # twice more in the background, then to its end
                if not isinstance(state, Paused):
                    break
                pauses += 1
                state = impacts([imp, imp], [v, 3 * v], rtol=[1e-9, 1e-7], background=[0] if call < 2 else [],
                                resume=[state, None])[0]
            assert _same_outcome(state, impact(imp, v, rtol=1e-9)), (imp.kernel, v)
    assert pauses >= 6  # every impact paused at least once (measured: 9 pauses in all)
    only_background = impacts([problems[0]], [0.05], rtol=1e-9, background=[0])[0]
    assert isinstance(only_background, Paused) and only_background.steps == 0  # nothing else ran: not started


def test_pruned_lanes_stop_and_the_others_are_unchanged():
    _, imp = _hertz_impact("sjkr2")
    speeds = [0.01, 0.02, 0.05, 0.1, 0.2]
    full = impacts([imp] * 5, speeds, rtol=1e-9)
    calls = []

    def prune(k, outcome):  # once the first lane has ended, the last two are not needed
        calls.append(k)
        return [3, 4] if k == 0 else []
    pruned = impacts([imp] * 5, speeds, rtol=1e-9, prune=prune)
    assert pruned[3] is None and pruned[4] is None  # full[3], full[4] end later than full[0]
    assert all(_same_outcome(a, b) for a, b in zip(pruned[:3], full[:3]))
    assert sorted(calls) == [0, 1, 2]  # called once per lane that ended
    assert impacts([], []) == []  # a round with no lane (no contact traps)


def test_resting_overlap_of_hertz_with_sjkr2_is_the_closed_form():
    rows, imp = _hertz_impact("sjkr2")
    kc = C.sjkr2_wall_stiffness_N_per_m(3.0e5, R)
    y = rows.youngs_effective.iat[0]
    delta_eq = (3.0 * kc / (4.0 * y * math.sqrt(R))) ** 2
    # the static force balance: elastic 4/3 Y* sqrt(R) d^1.5 = kc d (rel 1e-12)
    f = imp.normal_force(np.array([delta_eq]), np.array([0.0]), np.array([imp.p1]), np.array([imp.p2]),
                         np.array([R]), np.array([imp.mass]))[0]
    assert f == pytest.approx(kc * delta_eq, rel=1e-12)
    assert C.hertz_sjkr2_resting_overlap_m(y, R, kc) == pytest.approx(delta_eq, rel=1e-15)



def test_resting_overlaps_of_many_problems_together_are_each_problems_own():
    """cohesion_reference.resting_overlaps_m bisects the problems of one normal law and cohesion model together:
    each value is the one resting_overlap_m gives the problem alone (tolerance 0).  Three hertz + sjkr2 walls (one
    that sinks: NaN), two hertz + sjkr walls, capillary walls and pairs; under gravity too."""
    from mastercurve.physics.cohesion_reference import resting_overlap_m, resting_overlaps_m
    problems = [_hertz_impact("sjkr2", k)[1] for k in (1.0e5, 3.0e5, 5.0e9)]
    problems += [_hertz_impact("sjkr", k)[1] for k in (2.0e5, 4.0e5)]
    problems += [_capillary_impact(c, pair) for c in ("easo/capillary/viscous", "washino/capillary/viscous")
                 for pair in (False, True)]
    problems += [p._replace(gravity=9.81) for p in problems[:5]]
    together = resting_overlaps_m(problems)
    alone = [resting_overlap_m(p) for p in problems]
    assert np.array_equal(np.array(together), np.array(alone), equal_nan=True)
    assert np.isnan(together[2]) and sum(v > 0.0 for v in together) >= 8  # one sinks; most rest at an overlap

def test_zero_cohesion_leaves_both_replicas_bit_for_bit_unchanged():
    # k = 0: the composition points add -0 (and +0 across no gap), so the replicas give the same doubles as
    # without a cohesion model (tolerance 0)
    from mastercurve.physics import verlet3d
    from mastercurve.physics.integrator import liggghts_verlet
    from mastercurve.physics.linear import sphere_mass_kg
    m = sphere_mass_kg(2500.0, 2 * R)
    args = (m, R, 1e4, 0.01, R, -0.05, 1e-8, 20000)
    for replay in (True, False):
        plain = liggghts_verlet(*args, replay=replay)
        coh = C.WallCohesion1D(C.SJKR, C.cohesion_params(1, energy_density=0.0))
        with_k0 = liggghts_verlet(*args, replay=replay, cohesion=coh)
        assert plain.z_m == with_k0.z_m and plain.vz_m_per_s == with_k0.vz_m_per_s
    law = LAWS["hertz"]
    mat = verlet3d.material_coefficients(law.replica_3d.kernel, 5e7, 0.3, 7e10, 0.3, 0.5, 0.3)
    mat_k0 = mat._replace(cohesion=C.Cohesion3D(C.SJKR2, C.cohesion_params(1, energy_density=0.0)))
    x0, v0 = np.array([[0.0, 0.0, R]]), np.array([[0.02, 0.0, -0.05]])
    a = verlet3d.wall_impact(mat, R, m, x0, v0, np.zeros((1, 3)), 1e-8, 20000)
    b = verlet3d.wall_impact(mat_k0, R, m, x0, v0, np.zeros((1, 3)), 1e-8, 20000)
    assert np.array_equal(a.v_m_per_s, b.v_m_per_s) and np.array_equal(a.omega_rad_per_s, b.omega_rad_per_s)


def test_tangential_reduce_moves_the_coulomb_cap_only():
    fn, coh = np.array([1.0, 1.0]), np.array([-0.3, -0.3])
    np.testing.assert_array_equal(C.coulomb_normal_force(fn, coh, np.array([False, True])), [1.0, 0.7])


def test_a_lane_whose_force_is_not_finite_ends_without_an_outcome_and_the_others_go_on():
    # a NaN force rejects every step of its lane until the step collapses (H_COLLAPSE): that lane's outcome is
    # NaN, not a hang of the whole call, and the other lanes give their one-lane outcomes
    _, imp = _hertz_impact("sjkr2")
    bad = imp._replace(params=imp.params._replace(energy_density=np.array([np.nan])))
    outs = impacts([imp, bad, imp], [0.05, 0.05, 0.2], rtol=1e-9)
    assert np.isnan(outs[1].e) and not outs[1].trapped
    for out, v in ((outs[0], 0.05), (outs[2], 0.2)):
        assert out.e == pytest.approx(impact(imp, v, rtol=1e-9).e, rel=1e-8)  # as in the test above


def test_libm_gives_the_c_library_bits_outside_the_reference_and_numpy_ufuncs_inside_it_per_thread():
    import threading

    from mastercurve.physics import libm as L

    x = np.linspace(0.1, 3.0, 7)
    c_bits = np.array([math.exp(v) for v in x])
    assert np.array_equal(L.libm(math.exp, x), c_bits)  # element by element: the C library's doubles
    seen = {}
    with L.numpy_ufuncs():
        assert np.array_equal(L.libm(math.exp, x), np.exp(x))  # the NumPy twin inside the block
        worker = threading.Thread(target=lambda: seen.setdefault("other", L.libm(math.exp, x)))
        worker.start()
        worker.join()
    assert np.array_equal(seen["other"], c_bits)  # another thread keeps the C library's
    assert np.array_equal(L.libm(math.exp, x), c_bits)


def _capillary_written_out(model, p, c, bridge):
    """easo's and washino's forces composed from the formula functions as one expression per source line (the
    kernels' form before their per-case values were memoized): ``(fn, ft_per_vtr, acting, bridge)``."""
    wall, ri = c.wall, c.radius_i
    theta = C.contact_angle_eff_rad(p.contact_angle_i_rad, p.contact_angle_j_rad)
    vi = C.liquid_volume_1000(ri, p.liquid_i)
    with np.errstate(invalid="ignore", divide="ignore"):
        if c.r[0] <= c.radsum[0]:  # touching
            radj = (ri if wall else c.radius_j) if model == "easo" else c.radius_j
            vj = 0.0 * vi if wall else C.liquid_volume_1000(radj, p.liquid_j)
            reff = ri * radj / (ri + radj)
            if model == "easo":
                vb = C.easo_bond_volumes_1000(ri, radj, c.radsum, vi, vj)[2]
                _, b, cc = C.easo_capillary_parameters(C.easo_scaled_volume(vb, ri, radj), theta)
                fcap = C.easo_capillary_touching_N(p.surface_tension, ri, radj, b, cc)
            else:
                vb = C.washino_bond_volume_1000(vi, vj, p.bond_fraction)
                dist = c.r - ri if wall else c.r - (ri + radj)
                fcap = C.washino_capillary_touching_N(p.surface_tension, reff, theta, dist, vb)
            fvisc = C.viscous_normal_N(p.fluid_viscosity, reff, c.vn, p.min_separation_ratio)
            log_inv = C.libm(math.log, 1.0 / p.min_separation_ratio)
            ft = C.viscous_tangential_coefficient(p.fluid_viscosity, reff, log_inv)
            acting = vb >= C.SKIP_BOND_VOLUME_1000
            return np.where(acting, fcap + fvisc, 0.0), np.where(acting, ft, 0.0), np.ones_like(acting), \
                np.ones_like(vb)
        radj = ri if wall else c.radius_j
        vj = 0.0 * vi if wall else C.liquid_volume_1000(radj, p.liquid_j)
        vb = (C.easo_bond_volumes_1000(ri, radj, c.radsum, vi, vj)[2] if model == "easo"
              else C.washino_bond_volume_1000(vi, vj, p.bond_fraction))
        dist = c.r - ri if wall else c.r - (ri + radj)
        reff = ri * radj / (ri + radj)
        dist_max = C.lian_rupture_distance_m(vb, theta)
        exists = np.abs(bridge - 1.0) <= 1e-6
        far = C.break_distance_m(p.max_separation_ratio, ri, radj)
        breaks_far = (dist > far) & exists
        inside = (dist < dist_max) & (dist < far)
        active = ~breaks_far & inside & (exists | (model == "washino"))
        breaks = breaks_far | (~breaks_far & ~inside & exists)
        ratio = np.maximum(p.min_separation_ratio, dist / reff)
        if model == "easo":
            a, b, cc = C.easo_capillary_parameters(C.easo_scaled_volume(vb, ri, radj), theta)
            fcap = C.easo_capillary_close_N(p.surface_tension, ri, radj, dist, a, b, cc)
        else:
            fcap = C.washino_capillary_close_N(p.surface_tension, reff, theta, dist, vb)
        fvisc = C.viscous_normal_N(p.fluid_viscosity, reff, c.vn, ratio)
        ft = C.viscous_tangential_coefficient(p.fluid_viscosity, reff, C.libm(math.log, 1.0 / ratio))
        acting = active & (vb >= C.SKIP_BOND_VOLUME_1000)
        new_bridge = np.where(active, 1.0, np.where(breaks, 0.0, bridge))
        return np.where(acting, fcap + fvisc, 0.0), np.where(acting, ft, 0.0), acting, new_bridge


@pytest.mark.parametrize("model", ["easo", "washino"])
def test_capillary_forces_with_their_per_case_values_memoized_are_the_formulas_bit_for_bit(model):
    from mastercurve.physics.libm import numpy_ufuncs

    kernel = C.EASO if model == "easo" else C.WASHINO
    n = 3
    p = C.cohesion_params(n, surface_tension=0.072, contact_angle_i_rad=np.radians([0.0, 20.0, 40.0]),
                          contact_angle_j_rad=np.radians([0.0, 20.0, 40.0]), fluid_viscosity=1e-3,
                          min_separation_ratio=0.01, max_separation_ratio=1.1, liquid_i=[0.01, 0.02, 0.05],
                          liquid_j=[0.01, 0.03, 0.05], bond_fraction=0.05)
    ri, rj = np.array([5e-4, 1e-3, 2e-3]), np.array([5e-4, 7e-4, 2e-3])
    bridge = np.ones(n)
    for mode in ("libm", "numpy"):  # the C library's bits (replicas) and NumPy's ufuncs (reference)
        with numpy_ufuncs() if mode == "numpy" else np.errstate():
            for wall in (True, False):
                radsum = ri if wall else ri + rj
                for gap_per_r, vn in ((-1e-3, -0.3), (-1e-6, 0.2), (1e-3, 0.1), (2e-2, -0.05)):
                    r = radsum + gap_per_r * ri
                    radj_touch = np.zeros(n) if wall else rj  # LIGGGHTS' sidata.radj: 0 for a wall's touching
                    c = C.Contact(wall, ri, radj_touch if gap_per_r < 0 else (ri if wall else rj), radsum, r,
                                  np.full(n, vn))
                    for _ in range(2):  # the first call fills the memo, the second takes from it
                        f = (kernel.touching if gap_per_r < 0 else kernel.close)(p, c, bridge)
                        want = _capillary_written_out(model, p, c, bridge)
                        # tolerance 0: the same operations on the same doubles
                        for got, exp in zip((f.fn, f.ft_per_vtr, f.acting, f.bridge), want):
                            np.testing.assert_array_equal(np.broadcast_to(got, np.shape(exp)), exp)


def test_the_per_case_memo_takes_the_radii_by_value_and_its_arrays_are_read_only():
    calls = []

    @C.per_case
    def constants(p, c):
        calls.append(1)
        return dict(twice=2.0 * c.radius_i)

    p = C.cohesion_params(2)
    ri = np.array([1e-3, 2e-3])
    contact = lambda radius: C.Contact(True, radius, np.zeros(2), radius, radius, np.zeros(2))
    first = constants(p, contact(ri))
    assert constants(p, contact(ri.copy()))["twice"] is first["twice"] and len(calls) == 1  # equal bytes: a hit
    moved = ri.copy()
    moved[1] = np.nextafter(moved[1], 1.0)  # one ulp away: computed again
    np.testing.assert_array_equal(constants(p, contact(moved))["twice"], 2.0 * moved)
    assert len(calls) == 2
    constants(C.cohesion_params(2), contact(ri))  # other parameters (another object): computed again
    assert len(calls) == 3
    with pytest.raises(ValueError):
        first["twice"][0] = 0.0  # read-only: a caller cannot change what the next call gets
