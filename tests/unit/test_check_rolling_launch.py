"""The rolling check's launch speed: the deck's impact speed unless a roll from it outlasts the step budget."""

import math

import pytest

from mastercurve.check.rolling import MAX_ROLLING_STEPS, RUN_FACTOR, launch_speed


def test_slow_enough_launch_keeps_the_impact_speed():
    # rigid stop from 0.05 m/s at mu_r 0.1, g 9.81: 1.4 * 0.05 / 0.981 = 0.0714 s, 1.6 of it at dt 1e-5: 11,400 steps
    v0, note = launch_speed(0.05, 9.81, 0.1, 1.0e-5)
    assert v0 == 0.05 and note == ""  # exact: returned unchanged


def test_fast_launch_is_slowed_to_the_step_budget():
    v, g, mu_r, dt = 1.0, 9.81, 0.1, 2.5e-7
    v0, note = launch_speed(v, g, mu_r, dt)
    steps = RUN_FACTOR * v0 / (5.0 / 7.0 * mu_r * g) / dt  # the run a launch at v0 gets
    assert steps == pytest.approx(MAX_ROLLING_STEPS, rel=1e-12)  # rel 1e-12: a few roundings of the same formula
    assert v0 < v
    assert "not the impact speed 1 m/s" in note and "9.13e+06 steps" in note


@pytest.mark.parametrize("bad", [(0.0, 9.81, 0.1, 1e-5), (1.0, 0.0, 0.1, 1e-5), (1.0, 9.81, 0.0, 1e-5),
                                 (1.0, 9.81, 0.1, math.nan)])
def test_degenerate_inputs_leave_the_speed_alone(bad):
    v0, note = launch_speed(*bad)
    assert v0 == bad[0] and note == ""  # nothing to scale: the plan's own checks name the bad value
