"""Pure functions of check.cohesion and the resting overlap of physics.cohesion_reference (no LIGGGHTS)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mastercurve.check.cohesion import effective_contact_distance_factor, rebound, softening_ratio
from mastercurve.physics import cohesion as C
from mastercurve.physics.cohesion_reference import CohesiveImpact, resting_overlap_m
from mastercurve.physics.cohesion import cohesion_params


def test_rebound_wall_corrects_the_free_flight_under_gravity():
    r, g, v0 = 1e-3, 9.81, 0.1
    # left the plane at 0.05 m/s, then flew 1e-4 m up: vz^2 = 0.05^2 - 2 g h; exact to rounding (1e-12)
    h = 1e-4
    e, status = rebound("wall", (r + h, math.sqrt(0.05 ** 2 - 2 * g * h)), v0, r, gravity=g)
    assert status == "ok" and abs(e - 0.5) < 1e-12
    assert rebound("wall", (r - 1e-9, 0.01), v0, r, gravity=g) == (0.0, "stuck")
    assert rebound("wall", (math.nan, 0.0), v0, r)[1] == "not finite"


def test_rebound_pair_needs_the_bridge_broken():
    r = 1e-3
    state = (0.0, -0.1, 2 * r + 5e-5, 0.2)  # separating at 0.3 m/s, 5e-5 m apart
    assert rebound("pair", state, 1.0, r, r, rupture=1e-4)[1] == "not ended"
    e, status = rebound("pair", state, 1.0, r, r, rupture=1e-5)
    assert status == "ok" and e == pytest.approx(0.3, rel=1e-15)  # 0.2 - (-0.1) in floating point
    assert rebound("pair", (0.0, 0.1, 2 * r - 1e-7, 0.0), 1.0, r, r) == (0.0, "stuck")


def test_softening_ratio_is_kc_over_kn():
    # wall: kc = 2 pi R k (cohesion_model_sjkr2.h:96); pair: 2 pi (2 R*) k (:98); exact arithmetic to 1e-15
    assert softening_ratio("sjkr2", "wall", 2 * math.pi * 1e-3 * 1e5, 1e5, 1e-3) == pytest.approx(1.0, rel=1e-15)
    assert softening_ratio("sjkr", "pair", 1.0, 1.0, 1e-3, 1e-3) == pytest.approx(2 * math.pi * 1e-3, rel=1e-15)
    assert math.isnan(softening_ratio("easo/capillary/viscous", "wall", 1.0, 1.0, 1e-3))


def test_contact_distance_factor_is_the_largest():
    assert effective_contact_distance_factor(None, None) == 1.0
    assert effective_contact_distance_factor(1.5, 1.21) == 1.5
    assert effective_contact_distance_factor(None, 1.21) == 1.21


def _hertz(delta, vn, p1, p2, radius, mass):
    """4/3 Y* sqrt(R) delta^1.5, no damping (p1 = Y*)."""
    return 4.0 / 3.0 * p1 * np.sqrt(radius) * np.maximum(delta, 0.0) ** 1.5


def test_resting_overlap_hertz_sjkr2_is_the_closed_form():
    """Without gravity the static root equals (3 kc / (4 Y* sqrt R))^2 to the bisection's 1e-15 (1e-12 here)."""
    r, y, k = 5e-4, 3e7, 3e5
    imp = CohesiveImpact(1e-6, r, None, _hertz, y, 0.0, r, False, C.SJKR2, cohesion_params(1, energy_density=k))
    closed = C.hertz_sjkr2_resting_overlap_m(y, r, C.sjkr2_wall_stiffness_N_per_m(k, r))
    assert resting_overlap_m(imp) == pytest.approx(closed, rel=1e-12)


def test_resting_overlap_without_attraction_or_when_sinking():
    r = 5e-4
    linear = lambda d, vn, p1, p2, radius, mass: p1 * np.maximum(d, 0.0)
    none = CohesiveImpact(1e-6, r, None, linear, 100.0, 0.0, r, False, C.SJKR2, cohesion_params(1, energy_density=0.0))
    assert resting_overlap_m(none) == 0.0  # nothing pulls: no rest inside the contact
    # gravity on a linear spring: m g / kn (to the bisection's 1e-15; 1e-12 here)
    heavy = none._replace(gravity=9.81)
    assert resting_overlap_m(heavy) == pytest.approx(1e-6 * 9.81 / 100.0, rel=1e-12)
    kc = C.sjkr2_wall_stiffness_N_per_m(1e6, r)  # 3141.6 N/m > kn = 100 N/m: attractive everywhere
    sinking = none._replace(params=cohesion_params(1, energy_density=1e6))
    assert kc > 100.0 and math.isnan(resting_overlap_m(sinking))


def _problem(law, coh, pair=False):
    from mastercurve.models.cohesion_cases import prepared
    from mastercurve.studies.cohesion import SPHERE, pair_impact_of, wall_impact_of
    import pandas as pd
    run = dict(SPHERE, impact_speed=0.05, gap0=0.0, gravity=0.0, dt=1e-8, n_steps=1)
    if pair:
        run |= dict(rho_j=2500.0, diameter_j=SPHERE["diameter"])
    rows = prepared(pd.DataFrame([dict(run, **law, **coh)]), pair=pair)
    return pair_impact_of(rows) if pair else wall_impact_of(rows)


def test_the_ladder_pruning_gives_what_the_whole_ladder_gives(monkeypatch):
    # round 1 of the sticking-speed search stops the rungs it will not read (check.cohesion._LadderPruning): the
    # side away from the threshold, and the rungs past the first that flips.  Every outcome it returns, the
    # brackets and so the sticking speeds are those of the whole ladder, bit for bit (tolerance 0): a v0 that
    # leaves (the search goes down), one that is trapped (up), and a pair that never sticks
    import mastercurve.check.cohesion as CC
    from mastercurve.studies.cohesion import HERTZ, HOOKE, SJKR, SJKR2
    imps = [_problem(HERTZ, SJKR2), _problem(HERTZ, SJKR2), _problem(HOOKE, dict(SJKR, cohesion_energy_density=1e3),
                                                                     pair=True)]
    v0s = [0.5, 1e-4, 0.1]
    rounds = []
    real = CC.impacts
    monkeypatch.setattr(CC, "impacts", lambda *a, **k: rounds.append(real(*a, **k)) or rounds[-1])
    pruned = CC._sticking_references(imps, v0s)
    monkeypatch.setattr(CC, "_LadderPruning", lambda ladders: (lambda lane, outcome: []))
    rounds_whole = len(rounds)
    whole = CC._sticking_references(imps, v0s)
    # the rungs that stopped (9 here: how many depends on when the lanes end) are rungs the bracket does not read:
    # on the side of v0 away from the threshold, or past the first rung whose outcome is not v0's
    stopped, full = rounds[0], rounds[rounds_whole]
    assert sum(o is None for o in stopped) >= 1
    start = 0
    for v0 in v0s:
        down, up = CC._rungs(v0)
        at_v0 = full[start]
        side = list(range(start + 1 + len(down), start + 1 + len(down) + len(up))) if at_v0.trapped else \
            list(range(start + 1, start + 1 + len(down)))
        flip = next((k for k in side if full[k].trapped != at_v0.trapped), side[-1])
        for k in [start] + [k for k in side if k <= flip]:  # ran to their end: the whole ladder's outcomes
            assert stopped[k] is not None and all(x == y or (x != x and y != y) for x, y in zip(stopped[k], full[k]))
        start += 1 + len(down) + len(up)
    assert pruned[1] == whole[1]  # the sticking speeds
    assert 0.0 < pruned[1][0] < 0.5 and 1e-4 < pruned[1][1] < math.inf and pruned[1][2] == 0.0
    for a, b in zip(pruned[0] + [o for o in pruned[2] if o is not None], whole[0] + [o for o in whole[2] if o]):
        assert all(x == y or (x != x and y != y) for x, y in zip(a, b))
    assert [o is None for o in pruned[2]] == [o is None for o in whole[2]] == [False, False, True]
    # the impacts at v0 rode in the background of rounds 1 and 2 and ended in round 3: the outcome of one run
    from mastercurve.physics.cohesion_reference import impact
    for imp, v0, out in zip(imps, v0s, pruned[0]):
        assert all(x == y or (x != x and y != y) for x, y in zip(out, impact(imp, v0, rtol=CC.REFERENCE_RTOL)))


def _search_problems():
    """A wall that leaves at v0 (the search goes down), one trapped at v0 (up), an easo wall, a washino pair, and a
    pair that never sticks; their impact speeds."""
    from mastercurve.studies.cohesion import COHESIONS, HERTZ, HOOKE, SJKR, SJKR2
    imps = [_problem(HERTZ, SJKR2), _problem(HERTZ, SJKR2), _problem(HERTZ, COHESIONS["easo/capillary/viscous"]),
            _problem(HERTZ, COHESIONS["washino/capillary/viscous"], pair=True),
            _problem(HOOKE, dict(SJKR, cohesion_energy_density=1e3), pair=True)]
    return imps, [0.5, 1e-4, 0.5, 1.0, 0.1]


def _counting(monkeypatch, CC):
    """Count the contacts that _sticking_references searches again at the tight rtol."""
    again = []
    real = CC._tight_search
    monkeypatch.setattr(CC, "_tight_search", lambda imps, v0s: (again.extend(imps), real(imps, v0s))[1])
    return again


def test_the_sticking_speed_placed_at_the_loose_rtol_is_the_tight_searchs(monkeypatch):
    """Rounds 1 and 2 at STICK_LOOSE_RTOL only place the threshold; round 3 brackets it at STICK_REFERENCE_RTOL
    to STICK_SPEED_RTOL.  Its sticking speed and that of the search with every round at STICK_REFERENCE_RTOL
    (_tight_search) are the middles of two brackets, each at most STICK_SPEED_RTOL wide, around the same
    threshold: they agree to STICK_SPEED_RTOL (relative), and 0 is 0.  No contact needs searching again."""
    import mastercurve.check.cohesion as CC
    imps, v0s = _search_problems()
    tight_search = CC._tight_search
    again = _counting(monkeypatch, CC)
    _, v_stick, near = CC._sticking_references(imps, v0s)
    tight, tight_near = tight_search(imps, v0s)
    assert again == []
    assert v_stick[4] == tight[4] == 0.0 and near[4] is None and tight_near[4] is None
    for v, w in zip(v_stick[:4], tight[:4]):
        assert 0.0 < v < math.inf and abs(v - w) <= CC.STICK_SPEED_RTOL * max(v, w)
    # the impact near the sticking speed (NEAR_STICK times round 2's upper end, about 1 to 1.02 times v_stick)
    # leaves
    for o in near[:4]:
        assert not o.trapped and o.e > 0.0


def test_a_threshold_round_3_does_not_hold_is_searched_again_at_the_tight_rtol(monkeypatch):
    """A round 2 whose bracket misses the threshold (shifted 5 % up here, past STICK_LOOSE_PAD), and a ladder
    whose last rung round 3 contradicts (a bracketed contact reported as trapped up to 1e3 v0): those contacts,
    and only those, are searched again with every round at STICK_REFERENCE_RTOL; their sticking speeds and
    impacts near it are that search's, bit for bit (tolerance 0); the other contacts' are as without the fault."""
    import mastercurve.check.cohesion as CC
    imps, v0s = _search_problems()
    clean = CC._sticking_references(imps, v0s)
    again = _counting(monkeypatch, CC)
    real_round, real_ladder = CC.bracket_round, CC._ladder

    def shifted_round(imps_, lo, hi, *, rtol, trials=144, extra=()):
        new_lo, new_hi, outs = real_round(imps_, lo, hi, rtol=rtol, trials=trials, extra=extra)
        if rtol == CC.STICK_LOOSE_RTOL and imps_ and imps_[0] is imps[0]:
            new_lo[0], new_hi[0] = 1.05 * new_lo[0], 1.05 * new_hi[0]
        return new_lo, new_hi, outs

    def wrong_ladder(imps_, v0s_, rtol, riders=()):
        lo, hi, v_stick, ends, outs = real_ladder(imps_, v0s_, rtol, riders)
        if rtol == CC.STICK_LOOSE_RTOL:
            k = imps_.index(imps[2])
            del lo[k], hi[k]
            v_stick[k], ends[k] = math.inf, (CC.STICK_BRACKET[1] * v0s_[k], True)
        return lo, hi, v_stick, ends, outs

    monkeypatch.setattr(CC, "bracket_round", shifted_round)
    monkeypatch.setattr(CC, "_ladder", wrong_ladder)
    at_v0, v_stick, near = CC._sticking_references(imps, v0s)
    monkeypatch.undo()
    assert again == [imps[0], imps[2]]
    tight, tight_near = CC._tight_search([imps[0], imps[2]], [v0s[0], v0s[2]])
    assert [v_stick[0], v_stick[2]] == tight
    for o, t in zip([near[0], near[2]], tight_near):
        assert all(x == y or (x != x and y != y) for x, y in zip(o, t))
    for k in (1, 3, 4):
        assert v_stick[k] == clean[1][k]
    for o, c in zip(at_v0, clean[0]):
        assert all(x == y or (x != x and y != y) for x, y in zip(o, c))


def test_a_contacts_rows_asked_for_again_are_the_rows_built_anew():
    """check.cohesion._rows builds a contact's row once per report, keys, speed and dt and sets the run's
    n_steps and gap0 on a copy: the frame equals one built anew (values, dtypes, column order; tolerance 0),
    and a caller changing the frame it got does not change the next one."""
    import pandas as pd

    from mastercurve.check import cohesion as CC
    from mastercurve.check.deck import analyse_contacts
    from mastercurve.io.deckread import read_deck

    from conftest import DECKS

    deck = read_deck(DECKS / "box_cohesion.in")
    reports = analyse_contacts(deck, 1.0)
    tables, inputs = CC.cohesion_tables(deck, reports)
    rep, keys = next(item for item in inputs if item is not None)
    v0, dt = rep.impact_speed_m_per_s, deck.timestep_s
    first = CC._rows(rep, keys, v0, dt)
    first["mass"] = -1.0  # the caller's frame is its own
    for n_steps, gap0 in ((1, 0.0), (1234, 0.0), (77, 2.5e-6)):
        again = CC._rows(rep, keys, v0, dt, n_steps, gap0)
        anew = CC._rows_built(rep, keys, np.atleast_1d(v0), dt, n_steps, gap0)
        pd.testing.assert_frame_equal(again, anew, check_exact=True)


def test_the_contacts_rows_built_together_are_each_contacts_own(monkeypatch):
    """check.cohesion.cohesion_tables builds the plan rows of the contacts of one normal law, cohesion model, kind
    and set of columns in one ``prepared`` call (_rows_together): each contact's row equals the row built alone
    (values, dtypes, column order; tolerance 0).  Where that call raises, each contact's row is built alone: the
    tables are the same."""
    import pandas as pd

    from mastercurve.check import cohesion as CC
    from mastercurve.check.deck import analyse_contacts
    from mastercurve.io.deckread import read_deck
    from mastercurve.models.base import LawInputError

    from conftest import DECKS

    deck = read_deck(DECKS / "box_cohesion.in")
    reports = analyse_contacts(deck, 1.0)
    sizes, prepared = [], CC.prepared

    def counted(rows, pair=False):
        sizes.append(len(rows))
        return prepared(rows, pair)
    monkeypatch.setattr(CC, "prepared", counted)
    CC._ROWS_MEMO.clear()
    tables, inputs = CC.cohesion_tables(deck, reports)
    measured = [item for item in inputs if item is not None]
    assert len(measured) == 9 and max(sizes) > 1 and len(sizes) < len(measured)  # several contacts a call
    dt = deck.timestep_s
    for rep, keys in measured:
        together = CC._rows(rep, keys, rep.impact_speed_m_per_s, dt)
        alone = CC._rows_built(rep, keys, np.atleast_1d(rep.impact_speed_m_per_s), dt, 1, 0.0)
        pd.testing.assert_frame_equal(together, alone, check_exact=True)

    def refusing(rows, pair=False):  # a call of several contacts raises: each contact is built alone
        if len(rows) > 1:
            raise LawInputError("refused")
        return prepared(rows, pair)
    monkeypatch.setattr(CC, "prepared", refusing)
    CC._ROWS_MEMO.clear()
    assert CC.cohesion_tables(deck, reports) == (tables, inputs)
