"""``check`` evaluates a deck's contacts together (issue 23): the batched calls give each contact the doubles
it gets alone (tolerance 0: the arithmetic is elementwise, so any difference is a bug, not round-off)."""

import numpy as np
import pytest

from mastercurve.check.contacts import contacts_of
from mastercurve.check.deck import impact_speed, timestep_warning
from mastercurve.check.evaluate import evaluate_contacts, references
from mastercurve.check.report import Stopwatch
from mastercurve.io.deckread import read_deck
from mastercurve.models import LAWS
from mastercurve.physics.accurate import accurate_rebound
from mastercurve.physics.laws import HertzDamped

from conftest import DECKS


def hertz_rows(deck_name):
    """The derived rows of the hertz contacts of a test deck, as evaluate_contacts builds them."""
    import pandas as pd

    from mastercurve.check.evaluate import law_keys
    from mastercurve.physics.linear import sphere_diameter_m

    deck = read_deck(DECKS / deck_name)
    rows = []
    for k, c in enumerate(contacts_of(deck, impact_speed(deck)[0])):
        if c.model != "hertz":
            continue
        keys, _ = law_keys(deck, c)
        rho = c.density_kg_per_m3[0]
        rows.append({"index": k, "model": "hertz", "mass": c.mass_eff_kg, "radius": c.radius_eff_m, "rho": rho,
                     "diameter": sphere_diameter_m(rho, c.mass_eff_kg), "impact_speed": c.impact_speed_m_per_s,
                     "limit_force": c.limit_force, "gravity_normal": c.gravity_normal_m_per_s2}
                    | {LAWS["hertz"].column_of(key): v for key, v in keys.items()})
    return LAWS["hertz"].derive(pd.DataFrame(rows))


def test_hertz_references_of_all_gravities_in_one_call_equal_one_call_per_gravity():
    law = LAWS["hertz"]
    rows = hertz_rows("centrifuge.in")
    g = rows["gravity_normal"].to_numpy()
    assert len(set(g.tolist())) >= 3 and (g == 0.0).any()  # walls at several angles, and pairs without gravity
    ref, ref_ng = references(law, rows, g)
    for value in set(g.tolist()):
        sel = g == value
        alone = law.reference(rows[sel], value)
        alone_ng = law.reference(rows[sel], 0.0)
        for name in alone._fields:
            assert np.array_equal(getattr(ref, name)[sel], getattr(alone, name)), name
            assert np.array_equal(getattr(ref_ng, name)[sel], getattr(alone_ng, name)), name


def test_rk4_with_a_criterion_per_case_equals_one_call_per_criterion():
    n = 6
    law = HertzDamped.of(np.linspace(2e5, 8e5, n), np.linspace(0.3, 1.2, n), np.where(np.arange(n) < 3, 0.25, 0.5), n)
    m = np.linspace(1e-5, 4e-5, n)
    tc = np.full(n, 1e-4)
    lf = np.array([True, False, True, False, False, True])
    both = accurate_rebound(m, law, 1.0, tc / 2000, contact_time_s=tc, gravity_m_per_s2=9.81, limit_force=lf)
    for flag in (False, True):
        idx = np.flatnonzero(lf == flag)
        alone = accurate_rebound(m[idx], law.take(idx), 1.0, tc[idx] / 2000, contact_time_s=tc[idx],
                                 gravity_m_per_s2=9.81, limit_force=flag)
        for name in ("e", "t_end_s", "leaves", "steps", "overlap_max_m"):
            assert np.array_equal(getattr(both, name)[idx], getattr(alone, name)), name


def test_evaluation_counts_its_reference_time():
    deck = read_deck(DECKS / "hertz_walls.in")
    clock = Stopwatch()
    evaluate_contacts(deck, contacts_of(deck, 1.0), clock=clock)
    timing = clock.timing()
    assert timing["references_s"] > 0.0 and timing["liggghts_s"] == 0.0
    # the parts and the rest add up to the total and the seconds they ran beside LIGGGHTS (none here)
    assert timing["concurrent_s"] == 0.0
    assert sum(timing[k] for k in ("liggghts_s", "references_s", "replicas_s", "planning_s", "rest_s")) == \
        pytest.approx(timing["total_s"] + timing["concurrent_s"], rel=1e-12)


class _Row:
    def __init__(self, status, steps, limit, e=0.5, reason=""):
        self.liggghts_status, self.steps_per_contact, self.dt_stability_limit_s = status, steps, limit
        self.e_liggghts, self.liggghts_reason = e, reason


def test_timestep_warning_names_coarse_and_unstable():
    assert timestep_warning(_Row("ok", 100.0, 1e-5), 1e-7) == ()
    coarse = timestep_warning(_Row("ok", 3.39, 5e-5), 3e-5)[0]
    assert "3.39 steps per contact (< 8)" in coarse and "stability" not in coarse and "e = 0.5 is what" in coarse
    both = timestep_warning(_Row("not measured", 1.69, 5.31e-5, reason="below the wall"), 6e-5)[0]
    assert "past the stability limit 5.31e-05 s" in both and "LIGGGHTS gives no e (below the wall)" in both
    assert timestep_warning(_Row("not run", 1.69, 5.31e-5), 6e-5) == ()
