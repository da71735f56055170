"""What ``model hertz`` and ``model hertz/stiffness`` share: the reference (converged), stability, Pi_H and columns.

Both give ``F = k_H x^(3/2) + c x^a x'`` (:mod:`mastercurve.physics.hertz`, eq 1);
each law module derives ``k_hertz``, ``damping_hertz`` and ``damping_exponent``
from its own keys and uses these functions for the rest.
"""

from __future__ import annotations

import numpy as np

from ...physics.accurate import accurate_rebound_rows
from ...physics.hertz import hertz_contact_time_s, linearised_at_peak, pi_hertz
from ...physics.hertz_reference import hertz_rebound_converged
from ...physics.laws import HertzDamped
from ...physics.linear import Rebound
from ...physics.stability import is_stable, largest_stable_dt_s
from ..base import MIN_COEFFICIENT_RESTITUTION, column

HERTZ_COLUMNS = ("k_hertz", "damping_hertz", "damping_exponent", "Pi_hertz")


def finish(cases):
    """``Pi_hertz`` (eq 3) and ``t_contact`` (the undamped Hertz contact time at the impact speed)."""
    cases["Pi_hertz"] = pi_hertz(cases["damping_hertz"], column(cases, "rho"), column(cases, "diameter"),
                                 cases["k_hertz"], cases["damping_exponent"], cases["impact_speed"])
    cases["t_contact"] = hertz_contact_time_s(column(cases, "mass"), cases["k_hertz"], cases["impact_speed"])
    return cases


def reference(cases, gravity_m_per_s2, steps_per_contact=None):
    """The rebound: converged (default; :mod:`mastercurve.physics.hertz_reference`, error in e < 5e-9), or by RK4
    at ``steps_per_contact`` per Hertz contact time (:mod:`mastercurve.physics.accurate`).

    ``t_separation_s`` adds, with ``limitForce on``, a bound on the flight out of
    the overlap after the force vanishes: at most the peak overlap at ``e v0``.
    ``gravity_m_per_s2`` is one gravity for all rows or one per row (shape
    ``(n,)``): the RK4 costs per step of the slowest row, not per row, so the
    rows of several gravities and both contact-end criteria go in one call.
    """
    gravity = np.broadcast_to(np.asarray(gravity_m_per_s2, dtype=float), (len(cases),))
    limit_force = cases["limit_force"].to_numpy(dtype=bool)  # each row's contact-end criterion, in one call
    law = HertzDamped.of(cases["k_hertz"], cases["damping_hertz"], cases["damping_exponent"], len(cases))
    tc, v0 = column(cases, "t_contact"), column(cases, "impact_speed")
    rb = accurate_rebound_rows(column(cases, "mass"), law, v0, tc, steps_per_contact, gravity, limit_force,
                              converged=hertz_rebound_converged if steps_per_contact is None else None)
    with np.errstate(divide="ignore", invalid="ignore"):
        flight = rb.overlap_max_m / (np.maximum(rb.e, MIN_COEFFICIENT_RESTITUTION) * v0)
    t_sep = np.where(limit_force, rb.t_end_s + flight, rb.t_end_s)
    return Rebound(e=rb.e, t_end_s=rb.t_end_s, overlap_max_m=rb.overlap_max_m, leaves=rb.leaves,
                   t_separation_s=t_sep)


def e_no_gravity(cases):
    return reference(cases, 0.0).e


def _linearised(cases):
    return linearised_at_peak(column(cases, "mass"), cases["k_hertz"], cases["damping_hertz"],
                              cases["damping_exponent"], cases["impact_speed"])


def stable(cases, dt_s):
    """Stability of LIGGGHTS' step at the stiffest point of the contact (the peak overlap, linearised)."""
    k, c = _linearised(cases)
    return is_stable(column(cases, "mass"), k, c, dt_s)


def largest_stable_dt(cases):
    k, c = _linearised(cases)
    return largest_stable_dt_s(column(cases, "mass"), k, c)


COMMON = dict(pi_column="Pi_hertz", reference=reference, e_no_gravity=e_no_gravity, closed_form=False,
              stable=stable, largest_stable_dt=largest_stable_dt, stiffness_column="k_hertz",
              damping_column="damping_hertz", stiffness_label="k_H [N/m^1.5]", damping_label="c [N s/m^(1+a)]")
