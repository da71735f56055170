"""LIGGGHTS ``model hooke/stiffness`` with ``absolute_damping on``: the paper's spring ``kappa`` and dashpot ``eta``.

The force is ``Fn = kn overlap - gamman vn`` (``normal_model_hooke_stiffness.h``)
with ``kn`` = kappa (N/m) and ``gamman_abs`` = eta (N s/m) from the deck's
tables; the reference is the exact damped oscillator with gravity
(:mod:`mastercurve.physics.linear`), the stability limit the spectral radius of
LIGGGHTS' step (:mod:`mastercurve.physics.stability`), the calibration the
exact inverse (:mod:`mastercurve.physics.inverse`) beside the paper's eq 11 and 14.
"""

from __future__ import annotations

import numpy as np

from ..deckvalues import pair_table
from ...physics.hooke import hooke_stiffness_gamman_N_s_per_m
from ...physics.integrator import hooke_stiffness_wall_force
from ...physics.inverse import eta_exact, eta_no_gravity, pi_eq11, pi_eq14
from ...physics.linear import (contact_time_s, eta_from_pi, exact_rebound, pi_group, restitution_no_gravity)
from ...physics.stability import is_stable, largest_stable_dt_s
from ..base import NON_NEGATIVE, POSITIVE, ContactLaw, by_criterion, column

# LIGGGHTS' scheme is first order: |e - e_exact| is about 0.6 / N at N steps per contact, measured over
# the paper's grid (docs/accuracy.md: 0.58, rounded up)
SCHEME_ERROR_COEFFICIENT = 0.6


def derive(cases):
    """``eta`` and ``Pi`` (whichever was not given, paper eq 10) and ``t_contact = pi sqrt(m / kappa)``."""
    cases = cases.copy()
    pi_given = cases["Pi"].notna().to_numpy() if "Pi" in cases else np.zeros(len(cases), dtype=bool)
    if "Pi" not in cases:
        cases["Pi"] = np.nan
    if "eta" not in cases:
        cases["eta"] = np.nan
    eta_of_pi = eta_from_pi(cases["Pi"], cases["rho"], cases["kappa"], cases["diameter"])
    cases["eta"] = np.where(pi_given, eta_of_pi, cases["eta"])
    cases["Pi"] = np.where(pi_given, cases["Pi"], pi_group(cases["eta"], cases["rho"], cases["kappa"],
                                                           cases["diameter"]))
    cases["t_contact"] = contact_time_s(cases["mass"], cases["kappa"])
    return cases


def reference(cases, gravity_m_per_s2, steps_per_contact=None):
    """Exact rebound with gravity during contact, per contact-end criterion (closed form: no steps)."""
    return by_criterion(cases, lambda rows, lf: exact_rebound(rows["mass"], rows["kappa"], rows["eta"],
                                                              rows["impact_speed"], gravity_m_per_s2,
                                                              limit_force=lf))


def e_no_gravity(cases):
    """Tsuji's e without gravity (the overlap criterion; what eq 14 rounds)."""
    return restitution_no_gravity(cases["mass"], cases["kappa"], cases["eta"])


def stable(cases, dt_s):
    """Whether LIGGGHTS' step at ``dt_s`` is stable for each row (spectral radius of the step <= 1)."""
    return is_stable(column(cases, "mass"), column(cases, "kappa"), column(cases, "eta"), dt_s)


def largest_stable_dt(cases):
    return largest_stable_dt_s(column(cases, "mass"), column(cases, "kappa"), column(cases, "eta"))


def deck_values(rows, n_types):
    return {"kn_table": pair_table(n_types, column(rows, "kappa")),
            "gamman_abs_table": pair_table(n_types, column(rows, "eta"))}


def from_deck(lookup):
    """``kappa`` from the ``kn`` table; ``eta`` from ``gamman_abs`` (absolute damping) or ``gamman`` times ``m*``.

    Returns ``(keys, notes)``: with ``absolute_damping off`` the keys hold
    ``gamman_mass_scaled`` (1/s) instead of eta, which needs ``m*``:
    :func:`complete_from_deck` turns it into eta.
    """
    kn = lookup.pair("kn")
    if lookup.setting("absolute_damping"):
        return {"kappa": kn, "eta": lookup.pair("gamman_abs")}, []
    return {"kappa": kn, "gamman_mass_scaled": lookup.pair("gamman")}, []


def complete_from_deck(keys, mass_eff_kg):
    """The deck keys with ``eta`` in N s/m (``absolute_damping off``: ``gamman`` times ``m*``) and notes."""
    if "gamman_mass_scaled" not in keys:
        return {"kappa": keys["kappa"], "eta": keys["eta"]}, []
    gamma = keys["gamman_mass_scaled"]
    eta = float(hooke_stiffness_gamman_N_s_per_m(gamma, mass_eff_kg, False))
    return {"kappa": keys["kappa"], "eta": eta}, [
        f"absolute_damping off: gamman = {gamma:g} (1/s) is multiplied by m* = {mass_eff_kg:.4g} kg, so eta = "
        f"{eta:.4g} N s/m (mass-scaled; set absolute_damping on and gamman_abs if gamman was meant in N s/m)"]


def deck_notes(lookup, keys):
    notes = []
    if lookup.has("coefficientRestitution"):
        notes.append("coefficientRestitution is stated, but model hooke/stiffness does not use it")
    return notes


def calibrate(rows, e_target, gravity_m_per_s2):
    """Routes to ``eta`` for a target e: ``{route: (eta, in_range)}``, the recommended one first.

    The exact inverse with gravity at the impact speed (recommended), Tsuji's
    inverse without gravity (what ``model hooke`` assumes), paper eq 11 and eq 14.
    """
    m, kappa, v0 = column(rows, "mass"), column(rows, "kappa"), column(rows, "impact_speed")
    rho, d = column(rows, "rho"), column(rows, "diameter")
    e = np.broadcast_to(np.asarray(e_target, dtype=float), m.shape)
    lf = rows["limit_force"].to_numpy(dtype=bool)
    exact = np.full(m.shape, np.nan)
    reachable = np.zeros(m.shape, dtype=bool)
    no_gravity = eta_no_gravity(m, kappa, e)
    for flag in (False, True):
        sel = lf == flag
        if sel.any():
            inv = eta_exact(m[sel], kappa[sel], e[sel], v0[sel], gravity_m_per_s2, limit_force=flag)
            exact[sel], reachable[sel] = inv.eta_N_s_per_m, inv.reachable
            if flag:  # the force criterion ends the contact elsewhere: bisect its gravity-free form
                no_gravity[sel] = eta_exact(m[sel], kappa[sel], e[sel], v0[sel], 0.0, limit_force=True).eta_N_s_per_m
    eq11 = pi_eq11(e)
    return {"exact, gravity (recommended)": (exact, reachable),
            "exact, no gravity" + ("" if lf.all() else " (Tsuji)"): (no_gravity, np.isfinite(no_gravity)),
            "paper eq 11": (eta_from_pi(eq11.pi, rho, kappa, d), eq11.in_range),
            "paper eq 14": (eta_from_pi(pi_eq14(e), rho, kappa, d), np.isfinite(pi_eq14(e)))}


def snippet(row, particle_type=1):
    """LIGGGHTS lines (one atom type for the particles and the wall) for a calibrated ``eta``."""
    limit = "on" if row["limit_force"] else "off"
    return [
        f"fix m1 all property/global kn peratomtypepair 1 {float(row['kappa'])!r}",
        f"fix m2 all property/global gamman_abs peratomtypepair 1 {float(row['eta'])!r}",
        "# tangential: zero here (normal contact only, as calibrated); set your own kt, gammat_abs, friction",
        "fix m3 all property/global kt peratomtypepair 1 0.0",
        "fix m4 all property/global gammat_abs peratomtypepair 1 0.0",
        "fix m5 all property/global coefficientFriction peratomtypepair 1 0.0",
        f"fix pts1 all particletemplate/sphere 15485863 atom_type {particle_type} density constant "
        f"{float(row['rho'])!r} radius constant {0.5 * float(row['diameter'])!r}",
        f"pair_style gran model hooke/stiffness tangential no_history absolute_damping on limitForce {limit}",
        "pair_coeff * *",
        f"fix wall all wall/gran model hooke/stiffness tangential no_history primitive type {particle_type} zplane 0.0 "
        f"absolute_damping on limitForce {limit}",
    ]


LAW = ContactLaw(
    name="hooke/stiffness",
    summary="linear spring kn = kappa (N/m) and absolute dashpot gamman_abs = eta (N s/m): the paper's model",
    template="contact_hooke_stiffness.in",
    keys={"kappa": POSITIVE, "eta": NON_NEGATIVE, "Pi": NON_NEGATIVE},
    one_of=("eta", "Pi"),
    columns=("kappa", "eta", "Pi"),
    force_columns=("kappa", "eta"),
    pi_column="Pi",
    derive=derive,
    liggghts_force=hooke_stiffness_wall_force,
    reference=reference,
    e_no_gravity=e_no_gravity,
    closed_form=True,
    stable=stable,
    largest_stable_dt=largest_stable_dt,
    scheme_error_coefficient=SCHEME_ERROR_COEFFICIENT,
    collapse_constant=1.0,
    deck_values=deck_values,
    from_deck=from_deck,
    complete_from_deck=complete_from_deck,
    deck_notes=deck_notes,
    calibrated_key="eta",
    calibrate=calibrate,
    snippet=snippet,
    settings_used=("absolute_damping", "limitForce"),
    settings_refused=(),
    product_order=("h0", "scene", "kappa", "rho", "diameter", "damping"),
    # soft/stiff, light/heavy, small/large, low/mid/high damping (docs/accuracy.md, "Speed against error")
    representative=dict(kappa=[1.0e3, 1.0e5], rho=[500.0, 5000.0], diameter=[1.0e-4, 1.0e-2], Pi=[0.1, 0.5, 0.9]),
)
