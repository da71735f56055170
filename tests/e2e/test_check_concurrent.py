"""`check` does the work that needs no LIGGGHTS result (the tables' replicas, the cohesion references and
replicas) while LIGGGHTS runs: the reports are those of the same work done after LIGGGHTS (runner.CONCURRENT
off), value for value (tolerance 0), on the real binary; and the timing says how much of it ran beside LIGGGHTS."""

import json

import pytest

from mastercurve.check.deck import check_deck
from mastercurve.io import runner

from conftest import DECKS


@pytest.mark.parametrize("deck", ["box_cohesion.in", "rolling_epsd2.in", "hertz_walls.in"])
def test_concurrent_and_sequential_checks_give_the_same_report(deck, monkeypatch):
    monkeypatch.setattr(runner, "CONCURRENT", False)
    sequential = check_deck(DECKS / deck)
    monkeypatch.setattr(runner, "CONCURRENT", True)
    concurrent = check_deck(DECKS / deck)
    # as check --json writes them (NaN as NaN: equal as text), timing apart
    same = [json.dumps({k: v for k, v in r.as_dict().items() if k != "timing"}) for r in (concurrent, sequential)]
    assert same[0] == same[1]
    assert sequential.timing["concurrent_s"] == 0.0 and concurrent.timing["concurrent_s"] > 0.0
    for timing in (sequential.timing, concurrent.timing):  # the parts add up to the total and the overlap
        parts = sum(timing[k] for k in ("liggghts_s", "references_s", "replicas_s", "planning_s", "rest_s"))
        assert parts == pytest.approx(timing["total_s"] + timing["concurrent_s"], rel=1e-12)
