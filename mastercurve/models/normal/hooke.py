"""LIGGGHTS ``model hooke``: a linear spring and dashpot derived per contact from material properties.

``normal_model_hooke.h`` (``surfacesIntersect``) computes, every step,

    kn     = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5),
    gamman = sqrt(4 m* kn ln(e)^2 / (ln(e)^2 + pi^2)),

with ``V`` the ``characteristicVelocity``, ``e`` the ``coefficientRestitution``
and ``Y*`` of ``createYeff``, then ``Fn = kn x - gamman vn``: the force of
``hooke/stiffness`` with these ``kn`` and ``gamman``.  They are the same
doubles every step, so the replica computes them once in the same operations
(:mod:`mastercurve.physics.hooke`) and runs the ``hooke/stiffness`` force.
``gamman`` is Tsuji's inverse, so e is exact without gravity; the reference
is the damped oscillator with gravity of :mod:`mastercurve.physics.linear`.
"""

from __future__ import annotations

import numpy as np

from ..deckvalues import Table, pair_table, per_type_list
from ...physics.effective import effective_youngs_modulus_Pa
from ...physics.hooke import KT_TO_KN_USER, hooke_coefficients_3d, hooke_gamman_N_s_per_m, hooke_kn_N_per_m
from ...physics.integrator import hooke_stiffness_wall_force
from ...physics.linear import contact_time_s, pi_group, restitution_no_gravity
from ...physics.verlet3d import NormalKernel
from . import hooke_stiffness as linear
from ..base import (COEFFICIENT_RESTITUTION, MATERIAL_KEYS, MIN_CHARACTERISTIC_VELOCITY_SI, Bound, ContactLaw,
                    Replica3D, checked, column, material_keys)

CHARACTERISTIC_VELOCITY = Bound(lambda a: a >= MIN_CHARACTERISTIC_VELOCITY_SI,
                                f">= {MIN_CHARACTERISTIC_VELOCITY_SI} m/s (LIGGGHTS' SI check)")
MATERIAL_COLUMNS = ("youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall", "e_requested",
                    "characteristic_velocity")


def derive(cases):
    """``kappa`` (kn) and ``eta`` (gamman) as LIGGGHTS computes them, ``Pi`` (eq 10) and ``t_contact``."""
    cases = cases.copy()
    m, r = column(cases, "mass"), column(cases, "radius")
    y_eff = effective_youngs_modulus_Pa(cases["youngs_modulus"], cases["poisson_ratio"], cases["youngs_modulus_wall"],
                                        cases["poisson_ratio_wall"])
    cases["kappa"] = hooke_kn_N_per_m(y_eff, r, m, column(cases, "characteristic_velocity"))
    cases["eta"] = hooke_gamman_N_s_per_m(m, cases["kappa"].to_numpy(), column(cases, "e_requested"))
    cases["Pi"] = pi_group(cases["eta"], cases["rho"], cases["kappa"], cases["diameter"])
    cases["t_contact"] = contact_time_s(cases["mass"], cases["kappa"])
    return cases


def deck_values(rows, n_types):
    cv = rows["characteristic_velocity"].iloc[0]
    return {"youngs_moduli": per_type_list(column(rows, "youngs_modulus"), rows["youngs_modulus_wall"].iloc[0]),
            "poisson_ratios": per_type_list(column(rows, "poisson_ratio"), rows["poisson_ratio_wall"].iloc[0]),
            "restitution_table": pair_table(n_types, column(rows, "e_requested"), default=1.0),
            "characteristic_velocity": Table([cv]), "kt_to_kn": kt_to_kn_setting(rows)}


def kt_to_kn_setting(rows):
    """``ktToKnUser`` (a setting of ``normal_model_hooke.h``): the tangential law's ``kt_to_kn``, off without one."""
    if "kt_to_kn" not in rows or rows["kt_to_kn"].isna().all():
        return False
    values = rows["kt_to_kn"].astype(bool).unique()
    if values.size != 1:
        raise ValueError("spheres of a segment must share kt_to_kn (ktToKnUser is one setting of the wall line)")
    return bool(values[0])


def kt_over_kn(rows):
    """``kt / kn`` of ``model hooke``: 1, or 0.285714286 with ``ktToKnUser on`` (``normal_model_hooke.h:271``)."""
    on = rows["kt_to_kn"].fillna(False).astype(bool).to_numpy() if "kt_to_kn" in rows else np.zeros(len(rows), bool)
    return np.where(on, KT_TO_KN_USER, 1.0)


def from_deck(lookup):
    keys, notes = material_keys(lookup)
    keys["e"] = checked(COEFFICIENT_RESTITUTION, lookup.pair("coefficientRestitution"), "coefficientRestitution")
    cv = lookup.scalar("characteristicVelocity")
    if lookup.units == "si":
        checked(CHARACTERISTIC_VELOCITY, cv, "characteristicVelocity")
    keys["characteristic_velocity"] = cv
    return keys, notes


def calibrate(rows, e_target, gravity_m_per_s2):
    """The ``coefficientRestitution`` whose contact gives the target with gravity at the impact speed.

    ``kn`` does not depend on e; the exact inverse with gravity gives the eta
    needed, and since LIGGGHTS' gamman is Tsuji's inverse the value to state is
    Tsuji's e of that eta (:func:`~mastercurve.physics.linear.restitution_no_gravity`).
    """
    trial = derive(rows.assign(e_requested=0.5))
    routes = linear.calibrate(trial, e_target, gravity_m_per_s2)
    eta, reachable = routes["exact, gravity (recommended)"]
    e_set = np.where(reachable, restitution_no_gravity(column(trial, "mass"), column(trial, "kappa"),
                                                       np.where(reachable, eta, 0.0)), np.nan)
    ok = reachable & COEFFICIENT_RESTITUTION.test(np.nan_to_num(e_set))
    e_target = np.broadcast_to(np.asarray(e_target, dtype=float), e_set.shape)
    return {"calibrated (recommended)": (np.where(ok, e_set, np.nan), ok),
            "naive (= target)": (e_target.copy(), COEFFICIENT_RESTITUTION.test(e_target))}


def snippet(row, particle_type=1):
    limit = "on" if row["limit_force"] else "off"
    e_w = float(row["e_requested"])
    ys = (float(row["youngs_modulus"]), float(row["youngs_modulus_wall"]))
    return [
        f"fix m1 all property/global youngsModulus peratomtype {ys[0]!r} {ys[1]!r}",
        f"fix m2 all property/global poissonsRatio peratomtype {float(row['poisson_ratio'])!r} "
        f"{float(row['poisson_ratio_wall'])!r}",
        f"fix m3 all property/global coefficientRestitution peratomtypepair 2 {e_w!r} {e_w!r} {e_w!r} {e_w!r}",
        f"fix m4 all property/global characteristicVelocity scalar {float(row['characteristic_velocity'])!r}",
        "# tangential: frictionless here (normal contact only, as calibrated); set your own coefficientFriction",
        "fix m5 all property/global coefficientFriction peratomtypepair 2 0.0 0.0 0.0 0.0",
        f"fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant {float(row['rho'])!r} "
        f"radius constant {0.5 * float(row['diameter'])!r}",
        f"pair_style gran model hooke tangential no_history limitForce {limit}",
        "pair_coeff * *",
        f"fix wall all wall/gran model hooke tangential no_history primitive type 2 zplane 0.0 limitForce {limit}",
        "# kn and gamman follow m* and R*: particle-particle contacts (m* = m/2) give another e with gravity",
    ]


LAW = ContactLaw(
    name="hooke",
    summary="linear spring and dashpot from youngsModulus, poissonsRatio, coefficientRestitution and "
            "characteristicVelocity (kn matches Hertz's peak overlap at V)",
    template="contact_hooke.in",
    keys=dict(MATERIAL_KEYS, e=COEFFICIENT_RESTITUTION, characteristic_velocity=CHARACTERISTIC_VELOCITY),
    key_columns={"e": "e_requested"},
    columns=("kappa", "eta", "Pi") + MATERIAL_COLUMNS,
    force_columns=("kappa", "eta"),
    pi_column="Pi",
    derive=derive,
    liggghts_force=hooke_stiffness_wall_force,
    reference=linear.reference,
    e_no_gravity=linear.e_no_gravity,
    closed_form=True,
    stable=linear.stable,
    largest_stable_dt=linear.largest_stable_dt,
    scheme_error_coefficient=linear.SCHEME_ERROR_COEFFICIENT,  # the same scheme and force as hooke/stiffness
    collapse_constant=1.0,
    deck_values=deck_values,
    from_deck=from_deck,
    calibrated_key="e",
    calibrate=calibrate,
    snippet=snippet,
    product_order=("scene", "rho", "diameter", "h0", "youngs_modulus", "poisson_ratio", "youngs_modulus_wall",
                   "poisson_ratio_wall", "e", "characteristic_velocity"),
    segment_columns=("youngs_modulus_wall", "poisson_ratio_wall", "characteristic_velocity"),
    settings_refused=("viscous",),
    # soft/stiff spheres on a steel-like wall, light/heavy, small/large, low/mid/high e, two impact speeds
    representative=dict(youngs_modulus=[5.0e6, 5.0e8], poisson_ratio=0.3, youngs_modulus_wall=7.0e10,
                        poisson_ratio_wall=0.3, rho=[1000.0, 5000.0], diameter=[1.0e-3, 1.0e-2], e=[0.1, 0.5, 0.9],
                        characteristic_velocity=1.0, h0=[0.05, 1.0]),
    # kn, kt, gamman, gammat once per contact (normal_model_hooke.h); ktToKnUser is its setting
    replica_3d=Replica3D(kernel=NormalKernel("hooke", constant=hooke_coefficients_3d), kt_over_kn=kt_over_kn,
                         settings=("kt_to_kn",)),
)
