"""Planning of the Hertz groups (``model: hertz`` or ``model: hertz_stiffness``) of a config.

:func:`mastercurve.plan.plan_cases` hands the rows of these groups here; they
come back with the plan's linear columns (``kappa``, ``eta``, ``Pi`` are NaN:
a Hertz contact has no linear stiffness) and the Hertz columns below, then are
segmented and batched with the rest.

Hertz plan columns (SI units):

* ``model``: ``hertz`` or ``hertz_stiffness`` (``hooke_stiffness`` for linear rows);
* ``youngs_modulus``, ``poisson_ratio``, ``youngs_modulus_wall``,
  ``poisson_ratio_wall`` (Pa, -), ``e_requested``: the deck values of ``model hertz``;
* ``kn_hertz`` (Pa), ``gamman_hertz`` (1/(m s)): the deck values of ``hertz/stiffness``;
* ``p1``, ``p2``: what the NumPy replica's force needs, ``Y*`` and ``beta``
  (hertz) or ``kn_hertz`` and ``gamman_hertz`` (hertz/stiffness);
* ``k_hertz`` (N/m^1.5), ``damping_hertz`` (N s/m^(1+a)), ``damping_exponent`` ``a``:
  the law ``F = k_H x^(3/2) + c x^a x'`` (:mod:`mastercurve.physics.hertz`, eq 1);
* ``Pi_hertz``: the Hertzian Pi (eq 3 there); ``t_contact`` is the undamped
  Hertz contact time at the impact speed.
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from .physics.accurate import accurate_rebound
from .physics.hertz import (TSUJI_EXPONENT, VISCOELASTIC_EXPONENT, hertz_contact_time_s,
                            hertz_parameters_from_material, hertz_stiffness_parameters, pi_hertz)
from .physics.laws import HertzDamped
from .physics.linear import impact_speed_m_per_s, sphere_mass_kg

HERTZ_MODELS = ("hertz", "hertz_stiffness")
LIGGGHTS_MODEL = {"hooke_stiffness": "hooke/stiffness", "hertz": "hertz", "hertz_stiffness": "hertz/stiffness"}
MIN_RESTITUTION = 0.05  # LIGGGHTS refuses coefficientRestitution <= 0.05 (createCoeffRest)
PLANNING_STEPS_PER_CONTACT = 400  # RK4 steps per contact for the run length (contact end to ~1e-6 t_c)
HERTZ_COLUMNS = ["model", "youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall",
                 "e_requested", "kn_hertz", "gamman_hertz", "p1", "p2", "k_hertz", "damping_hertz",
                 "damping_exponent", "Pi_hertz"]
_MATERIAL_KEYS = ("youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall", "e")
_STIFFNESS_KEYS = ("kn", "gamman")
_POSITIVE = (lambda a: a > 0, "> 0")
_BOUNDS = {
    "poisson_ratio": (lambda a: (a > -1.0) & (a < 0.5), "in (-1, 0.5)"),
    "poisson_ratio_wall": (lambda a: (a > -1.0) & (a < 0.5), "in (-1, 0.5)"),
    "e": (lambda a: (a > MIN_RESTITUTION) & (a <= 1.0), f"in ({MIN_RESTITUTION}, 1] (LIGGGHTS' limits)"),
    "gamman": (lambda a: a >= 0, ">= 0"),
}


def hertz_group_rows(group, where, defaults, expand_values, error):
    """Cartesian product of one Hertz group, as a list of dicts (``error``: the planner's exception)."""
    model = group["model"]
    keys = ("rho", "diameter", "h0") + (_MATERIAL_KEYS if model == "hertz" else _STIFFNESS_KEYS)
    missing = [k for k in keys if k not in group and not (k == "h0" and "h0" in defaults)]
    if missing:
        raise error(f"{where}: model {model} needs {list(missing)}")
    values = {k: expand_values(group.get(k, defaults.get(k)), f"{where}.{k}") for k in keys}
    for key, arr in values.items():
        valid, text = _BOUNDS.get(key, _POSITIVE)
        bad = arr[~valid(arr)]
        if bad.size:
            raise error(f"{where}.{key} = {float(bad[0])!r}: must be {text}")
    if group.get("full_drop", False):
        raise error(f"{where}: full_drop is only planned for model hooke_stiffness")
    timestep = group.get("timestep", defaults["timestep"])
    limit_force = bool(group.get("limit_force", defaults["limit_force"]))
    names = list(values)
    rows = []
    for combo in itertools.product(*(values[k] for k in names)):
        v = dict(zip(names, combo))
        row = dict(group=group["name"], scene="contact", model=model, rho=v["rho"], diameter=v["diameter"], h0=v["h0"],
                   limit_force=limit_force, steps_per_contact_requested=timestep.get("steps_per_contact", np.nan),
                   dt_requested=timestep.get("dt_s", np.nan), where=where)
        if model == "hertz":
            row.update(youngs_modulus=v["youngs_modulus"], poisson_ratio=v["poisson_ratio"],
                       youngs_modulus_wall=v["youngs_modulus_wall"], poisson_ratio_wall=v["poisson_ratio_wall"],
                       e_requested=v["e"])
        else:
            row.update(kn_hertz=v["kn"], gamman_hertz=v["gamman"])
        rows.append(row)
    return rows


def derive_hertz(cases, gravity, error, min_steps_per_contact):
    """Derived columns of the Hertz rows: law, Pi_H, contact time, dt, start state and run length.

    The run lasts until the contact end of an RK4 solution at
    ``PLANNING_STEPS_PER_CONTACT`` steps per contact (with gravity; with
    ``limitForce`` plus a bound on the flight out of the overlap), plus the
    planner's margin (applied by the caller).  Returns ``(cases, t_end_s)``.
    """
    cases = cases.copy()
    for column in HERTZ_COLUMNS:
        if column not in cases:
            cases[column] = np.nan
    cases["gravity"] = gravity
    rho, d = cases["rho"].to_numpy(float), cases["diameter"].to_numpy(float)
    m = sphere_mass_kg(rho, d)
    r = 0.5 * d
    cases["mass"], cases["radius"] = m, r
    hz = (cases["model"] == "hertz").to_numpy()
    p = hertz_parameters_from_material(cases["youngs_modulus"], cases["poisson_ratio"], cases["youngs_modulus_wall"],
                                       cases["poisson_ratio_wall"], cases["e_requested"].fillna(1.0), m, r)
    k_s, c_s = hertz_stiffness_parameters(cases["kn_hertz"], cases["gamman_hertz"], m, r)
    cases["k_hertz"] = np.where(hz, p.k_N_per_m1_5, k_s)
    cases["damping_hertz"] = np.where(hz, p.c, c_s)
    cases["damping_exponent"] = np.where(hz, TSUJI_EXPONENT, VISCOELASTIC_EXPONENT)
    cases["p1"] = np.where(hz, p.youngs_effective_Pa, cases["kn_hertz"])
    cases["p2"] = np.where(hz, p.beta, cases["gamman_hertz"])
    for column in ("kappa", "eta", "Pi"):
        cases[column] = np.nan
    cases["impact_speed"] = impact_speed_m_per_s(cases["h0"].to_numpy(float), gravity)
    cases["Pi_hertz"] = pi_hertz(cases["damping_hertz"], rho, d, cases["k_hertz"], cases["damping_exponent"],
                                 cases["impact_speed"])
    cases["t_contact"] = hertz_contact_time_s(m, cases["k_hertz"], cases["impact_speed"])
    fixed_dt = cases["dt_requested"].notna()
    cases["dt"] = np.where(fixed_dt, cases["dt_requested"], cases["t_contact"] / cases["steps_per_contact_requested"])
    cases["steps_per_contact"] = cases["t_contact"] / cases["dt"]
    coarse = np.flatnonzero(cases["steps_per_contact"].to_numpy() < min_steps_per_contact)
    if coarse.size:
        first = cases.iloc[coarse[0]]
        raise error(f"{coarse.size} Hertz case(s) have a time step too large; first: {first['where']}: dt = "
                    f"{first['dt']:.3g} s gives {first['steps_per_contact']:.3g} steps per Hertz contact time "
                    f"(minimum {min_steps_per_contact}); largest dt = {first['t_contact'] / min_steps_per_contact:.3g} s")
    t_end = np.empty(len(cases))
    lf = cases["limit_force"].to_numpy(bool)
    law = HertzDamped.of(cases["k_hertz"], cases["damping_hertz"], cases["damping_exponent"], len(cases))
    tc = cases["t_contact"].to_numpy()
    for flag in (False, True):
        sel = np.flatnonzero(lf == flag)
        if sel.size:
            rb = accurate_rebound(m[sel], law.take(sel), cases["impact_speed"].to_numpy()[sel],
                                  tc[sel] / PLANNING_STEPS_PER_CONTACT, contact_time_s=tc[sel],
                                  gravity_m_per_s2=gravity, limit_force=flag)
            t_end[sel] = np.where(rb.leaves, rb.t_end_s, tc[sel])
            if flag:  # after the force vanishes the sphere flies out of the overlap: at most x_max at e v0
                v_out = np.maximum(rb.e, 0.05) * cases["impact_speed"].to_numpy()[sel]
                t_end[sel] += rb.overlap_max_m / v_out
    cases["z0"] = cases["radius"]
    cases["vz0"] = -cases["impact_speed"]
    return cases, t_end


def hertz_segment_key(cases):
    """What a segment's spheres must share besides dt and scene: the contact model and the wall's material."""
    model = cases["model"].fillna("hooke_stiffness") if "model" in cases else pd.Series("hooke_stiffness",
                                                                                          index=cases.index)
    wall = [cases[c].map(repr) if c in cases else "" for c in ("youngs_modulus_wall", "poisson_ratio_wall")]
    return model + "|" + wall[0] + "|" + wall[1]
