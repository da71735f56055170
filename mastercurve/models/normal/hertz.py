"""LIGGGHTS ``model hertz``: Hertzian spring and Tsuji damping from Young's modulus, Poisson's ratio and e.

``kn = 4/3 Y* sqrt(R* x)``, ``gamman = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* x) m*)``
(``normal_model_hertz.h``; :mod:`mastercurve.physics.hertz` derives and cites
them).  Without gravity and with ``limitForce off`` the requested e is given
back exactly (Antypov & Elliott 2011), so the law collapses onto the linear
master curve with ``lambda = 2 / sqrt(5)`` (docs/hertz.md).  The reference is
the accurate RK4 of :mod:`mastercurve.physics.accurate`.
"""

from __future__ import annotations

import math

import numpy as np

from ..deckvalues import pair_table, per_type_list
from ...physics.hertz import (TSUJI_EXPONENT, coefficient_restitution_for, gravity_group, hertz_coefficients_3d,
                              hertz_parameters_from_material, hertz_wall_force)
from ...physics.sliding import hertz_kt_over_kn
from ...physics.verlet3d import NormalKernel
from ..base import (COEFFICIENT_RESTITUTION, MATERIAL_KEYS, YOUNGS_MODULUS_SI_RANGE_PA, ContactLaw, Replica3D, checked,
                    column, material_keys)
from ._hertz_family import COMMON, HERTZ_COLUMNS, finish

# LIGGGHTS' scheme with model hertz: max |e - e_ref| = 0.24 / N at N steps per Hertz contact time, measured
# over 96 representative cases, N = 256 ... 8192 (docs/hertz.md, results/hertz_precision.csv)
SCHEME_ERROR_COEFFICIENT = 0.24
MATERIAL_COLUMNS = ("youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall", "e_requested")


def derive(cases):
    """``k_H``, ``c`` (eq 1), ``Y*`` and ``beta`` (the replica's force parameters), ``Pi_H``, ``t_contact``."""
    cases = cases.copy()
    p = hertz_parameters_from_material(cases["youngs_modulus"], cases["poisson_ratio"], cases["youngs_modulus_wall"],
                                       cases["poisson_ratio_wall"], cases["e_requested"], column(cases, "mass"),
                                       column(cases, "radius"))
    cases["k_hertz"], cases["damping_hertz"], cases["damping_exponent"] = p.k_N_per_m1_5, p.c, TSUJI_EXPONENT
    cases["youngs_effective"], cases["beta"] = p.youngs_effective_Pa, p.beta
    return finish(cases)


def deck_values(rows, n_types):
    # sphere-sphere pairs never touch; 1.0 keeps LIGGGHTS' check 0.05 < e <= 1 happy
    return {"youngs_moduli": per_type_list(column(rows, "youngs_modulus"), rows["youngs_modulus_wall"].iloc[0]),
            "poisson_ratios": per_type_list(column(rows, "poisson_ratio"), rows["poisson_ratio_wall"].iloc[0]),
            "restitution_table": pair_table(n_types, column(rows, "e_requested"), default=1.0)}


def kt_over_kn(rows):
    """``kt / kn = 8 G* / (4/3 Y*)`` of ``model hertz`` (:func:`~mastercurve.physics.sliding.hertz_kt_over_kn`)."""
    return hertz_kt_over_kn(column(rows, "poisson_ratio"), column(rows, "poisson_ratio_wall"),
                            column(rows, "youngs_modulus"), column(rows, "youngs_modulus_wall"))


def from_deck(lookup):
    keys, notes = material_keys(lookup)
    keys["e"] = checked(COEFFICIENT_RESTITUTION, lookup.pair("coefficientRestitution"), "coefficientRestitution")
    return keys, notes


def calibrate(rows, e_target, gravity_m_per_s2):
    """The ``coefficientRestitution`` whose reference rebound (gravity, limitForce) is the target."""
    rows = derive(rows.assign(e_requested=1.0))
    lf = rows["limit_force"].to_numpy(dtype=bool)
    gg = gravity_group(column(rows, "mass"), column(rows, "k_hertz"), column(rows, "impact_speed"), gravity_m_per_s2)
    e_target = np.broadcast_to(np.asarray(e_target, dtype=float), gg.shape)
    found = [coefficient_restitution_for(float(e), g, limit_force=bool(f)) for e, g, f in zip(e_target, gg, lf)]
    e_set = np.array([v for v, _ in found])
    return {"calibrated (recommended)": (e_set, np.array([ok for _, ok in found])),
            "naive (= target)": (e_target.copy(), COEFFICIENT_RESTITUTION.test(e_target))}


def snippet(row, particle_type=1):
    """``model hertz`` lines: atom type 1 the particles, type 2 the wall."""
    limit = "on" if row["limit_force"] else "off"
    e_w = float(row["e_requested"])
    # particle-particle (no gravity): limitForce off gives the requested e back exactly (Antypov & Elliott 2011)
    e_p = coefficient_restitution_for(float(row["e_target"]), 0.0, limit_force=True)[0] if row["limit_force"] \
        else float(row["e_target"])
    ys = (float(row["youngs_modulus"]), float(row["youngs_modulus_wall"]))
    lines = []
    if max(ys) > YOUNGS_MODULUS_SI_RANGE_PA[1]:
        lines.append("hard_particles  yes  # a youngsModulus > 1e9 Pa")
    if min(ys) < YOUNGS_MODULUS_SI_RANGE_PA[0]:
        lines.append("soft_particles  yes  # a youngsModulus < 5e6 Pa")
    return lines + [
        f"fix m1 all property/global youngsModulus peratomtype {ys[0]!r} {ys[1]!r}",
        f"fix m2 all property/global poissonsRatio peratomtype {float(row['poisson_ratio'])!r} "
        f"{float(row['poisson_ratio_wall'])!r}",
        f"fix m3 all property/global coefficientRestitution peratomtypepair 2 {e_p!r} {e_w!r} {e_w!r} {e_w!r}",
        "# tangential: frictionless here (normal contact only, as calibrated); set your own coefficientFriction",
        "fix m4 all property/global coefficientFriction peratomtypepair 2 0.0 0.0 0.0 0.0",
        f"fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant {float(row['rho'])!r} "
        f"radius constant {0.5 * float(row['diameter'])!r}",
        f"pair_style gran model hertz tangential no_history limitForce {limit}",
        "pair_coeff * *",
        f"fix wall all wall/gran model hertz tangential no_history primitive type 2 zplane 0.0 limitForce {limit}",
        f"# particle-particle coefficientRestitution 1-1 = {e_p:.6g} gives e = {float(row['e_target']):g} (no gravity)",
    ]


LAW = ContactLaw(
    name="hertz",
    summary="Hertzian spring and Tsuji dashpot from youngsModulus, poissonsRatio and coefficientRestitution",
    template="contact_hertz.in",
    keys=dict(MATERIAL_KEYS, e=COEFFICIENT_RESTITUTION),
    key_columns={"e": "e_requested"},
    columns=MATERIAL_COLUMNS + HERTZ_COLUMNS + ("youngs_effective", "beta"),
    force_columns=("youngs_effective", "beta"),
    derive=derive,
    liggghts_force=hertz_wall_force,
    scheme_error_coefficient=SCHEME_ERROR_COEFFICIENT,
    collapse_constant=2.0 / math.sqrt(5.0),
    deck_values=deck_values,
    from_deck=from_deck,
    calibrated_key="e",
    calibrate=calibrate,
    snippet=snippet,
    product_order=("scene", "rho", "diameter", "h0", "youngs_modulus", "poisson_ratio", "youngs_modulus_wall",
                   "poisson_ratio_wall", "e"),
    segment_columns=("youngs_modulus_wall", "poisson_ratio_wall"),
    settings_refused=("viscous",),
    # the 96 cases of SCHEME_ERROR_COEFFICIENT: e, speed, size, material
    representative=dict(youngs_modulus=[5.0e6, 5.0e8], poisson_ratio=0.3, youngs_modulus_wall=7.0e10,
                        poisson_ratio_wall=0.3, rho=[1000.0, 5000.0], diameter=[1.0e-3, 1.0e-2],
                        e=[0.1, 0.3, 0.5, 0.7, 0.9, 1.0], h0=[0.05, 1.0]),
    # kn, kt, gamman, gammat from the overlap at every step (normal_model_hertz.h)
    replica_3d=Replica3D(kernel=NormalKernel("hertz", at_overlap=hertz_coefficients_3d), kt_over_kn=kt_over_kn),
    **COMMON,
)
