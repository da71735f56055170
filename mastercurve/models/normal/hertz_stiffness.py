"""LIGGGHTS ``model hertz/stiffness``: Hertzian spring ``kn sqrt(R* x)`` and viscoelastic dashpot from the deck's tables.

``kn(x) = kn sqrt(R* x)``, ``gamman(x) = sqrt(R* x) m* gamman``
(``normal_model_hertz_stiffness.h``, :mod:`mastercurve.physics.hertz`): e
depends on the impact speed through ``alpha ~ v0^(1/5)``, so the law does not
collapse onto the linear curve with one constant.  Reference: accurate RK4.
"""

from __future__ import annotations

import numpy as np

from ..deckvalues import pair_table
from ...physics.hertz import VISCOELASTIC_EXPONENT, damping_group, hertz_stiffness_parameters, hertz_stiffness_wall_force
from ...physics.inverse import invert_decreasing
from ..base import NON_NEGATIVE, POSITIVE, ContactLaw, column
from ._hertz_family import COMMON, HERTZ_COLUMNS, finish, reference

# LIGGGHTS' scheme with hertz/stiffness: max |e - e_ref| = 0.15 / N at N steps per Hertz contact time
# (9 representative cases at 5 speeds, N = 256 ... 8192; docs/hertz.md)
SCHEME_ERROR_COEFFICIENT = 0.15
_CALIBRATION_STEPS = 1000  # RK4 steps per contact while searching gamman (error ~0.018 / N = 2e-5)


def derive(cases):
    """``k_H = kn sqrt(R*)``, ``c = gamman m* sqrt(R*)``, ``Pi_H`` and ``t_contact``."""
    cases = cases.copy()
    cases["k_hertz"], cases["damping_hertz"] = hertz_stiffness_parameters(
        cases["kn_hertz"], cases["gamman_hertz"], column(cases, "mass"), column(cases, "radius"))
    cases["damping_exponent"] = VISCOELASTIC_EXPONENT
    return finish(cases)


def deck_values(rows, n_types):
    return {"kn_table": pair_table(n_types, column(rows, "kn_hertz")),
            "gamman_table": pair_table(n_types, column(rows, "gamman_hertz"))}


def from_deck(lookup):
    return {"kn": lookup.pair("kn"), "gamman": lookup.pair("gamman")}, []


def deck_notes(lookup, keys):
    if lookup.has("coefficientRestitution"):
        return ["coefficientRestitution is stated, but model hertz/stiffness does not use it"]
    return []


def calibrate(rows, e_target, gravity_m_per_s2):
    """The ``gamman`` (1/(m s)) whose reference rebound is the target: e falls monotonically with gamman."""
    out, ok = np.full(len(rows), np.nan), np.zeros(len(rows), dtype=bool)
    e_target = np.broadcast_to(np.asarray(e_target, dtype=float), out.shape)
    for k in range(len(rows)):
        row = rows.iloc[[k]]

        def e_of(gamman, steps, row=row):
            trial = derive(row.loc[row.index.repeat(gamman.size)].assign(gamman_hertz=gamman))
            return reference(trial, gravity_m_per_s2, steps).e

        out[k], ok[k] = invert_decreasing(e_of, float(e_target[k]), coarse_steps=_CALIBRATION_STEPS,
                                          fine_steps=None, scale=_gamman_scale(row))
    return {"calibrated (recommended)": (out, ok)}


def _gamman_scale(row):
    """``gamman`` at which ``alpha`` (eq 2 of :mod:`mastercurve.physics.hertz`) is 1: the search's unit."""
    trial = derive(row.assign(gamman_hertz=1.0))
    alpha_per_unit = damping_group(column(trial, "mass"), column(trial, "k_hertz"), column(trial, "damping_hertz"),
                                   VISCOELASTIC_EXPONENT, column(trial, "impact_speed"))
    return float(1.0 / alpha_per_unit[0])


def snippet(row, particle_type=1):
    limit = "on" if row["limit_force"] else "off"
    return [
        f"fix m1 all property/global kn peratomtypepair 1 {float(row['kn_hertz'])!r}",
        f"fix m2 all property/global gamman peratomtypepair 1 {float(row['gamman_hertz'])!r}",
        "# tangential: zero here (normal contact only, as calibrated); set your own kt, gammat, friction",
        "fix m3 all property/global kt peratomtypepair 1 0.0",
        "fix m4 all property/global gammat peratomtypepair 1 0.0",
        "fix m5 all property/global coefficientFriction peratomtypepair 1 0.0",
        f"fix pts1 all particletemplate/sphere 15485863 atom_type {particle_type} density constant "
        f"{float(row['rho'])!r} radius constant {0.5 * float(row['diameter'])!r}",
        f"pair_style gran model hertz/stiffness tangential no_history limitForce {limit}",
        "pair_coeff * *",
        f"fix wall all wall/gran model hertz/stiffness tangential no_history primitive type {particle_type} "
        f"zplane 0.0 limitForce {limit}",
        "# gamman acts through m* and sqrt(R* delta): particle-particle contacts give another e",
    ]


LAW = ContactLaw(
    name="hertz/stiffness",
    summary="Hertzian spring kn sqrt(R* delta) (kn in Pa) and viscoelastic dashpot gamman m* sqrt(R* delta)",
    template="contact_hertz_stiffness.in",
    keys={"kn": POSITIVE, "gamman": NON_NEGATIVE},
    key_columns={"kn": "kn_hertz", "gamman": "gamman_hertz"},
    columns=("kn_hertz", "gamman_hertz") + HERTZ_COLUMNS,
    force_columns=("kn_hertz", "gamman_hertz"),
    derive=derive,
    liggghts_force=hertz_stiffness_wall_force,
    scheme_error_coefficient=SCHEME_ERROR_COEFFICIENT,
    collapse_constant=None,
    deck_values=deck_values,
    from_deck=from_deck,
    deck_notes=deck_notes,
    calibrated_key="gamman",
    calibrate=calibrate,
    snippet=snippet,
    product_order=("scene", "rho", "diameter", "h0", "kn", "gamman"),
    # the 9 cases of SCHEME_ERROR_COEFFICIENT: three dampings at three impact speeds
    representative=dict(kn=5.0e7, gamman=[2.0e8, 6.0e8, 1.2e9], rho=2500.0, diameter=1.0e-3, h0=[0.01, 1.0, 10.0]),
    **COMMON,
)
