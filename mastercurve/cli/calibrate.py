"""``mastercurve calibrate``: the dashpot eta for a material and a target e, by four routes, checked.

For each material (rho, D, kappa) and target restitution e:

* eta from the exact inverse with gravity at the stated impact speed (the
  recommended value), and without gravity (Tsuji; what ``model hooke`` uses);
* eta from the paper's eq 11 (flagged where e is outside its range) and eq 14;
* the exact e each of those eta values really gives, at the impact speed;
* one LIGGGHTS run of the single-sphere scene with the recommended eta at
  the recommended dt (:mod:`mastercurve.cli.measure`);
* a LIGGGHTS snippet (``model hooke/stiffness`` with absolute damping).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from ..physics.inverse import eta_exact, eta_no_gravity, pi_eq11, pi_eq14
from ..physics.linear import (PI_CRITICAL, STANDARD_GRAVITY_M_PER_S2, contact_time_s, eta_from_pi, exact_rebound,
                             pi_group, restitution_no_gravity, sphere_mass_kg)
from ..physics.stability import expected_restitution_error, largest_stable_dt_s
from ..pipeline.plan import DEFAULT_STEPS_PER_CONTACT
from .measure import SceneCase, measure_restitution

DEFAULT_H0_M = 1.0  # the paper's drop height (impact speed 4.43 m/s) when none is given
SNIPPET_PARTICLE_TYPE = 1  # the snippet uses one atom type for the particles and the wall


class CalibrationError(ValueError):
    """A material value that cannot be calibrated; the message names it and what is valid."""


@dataclass
class Material:
    """One calibration request (SI units)."""

    rho_kg_per_m3: float
    diameter_m: float
    kappa_N_per_m: float
    e_target: float
    impact_speed_m_per_s: float
    limit_force: bool = False
    label: str = ""

    def validate(self):
        check_material(self, ("rho_kg_per_m3", "diameter_m", "kappa_N_per_m", "impact_speed_m_per_s"),
                       self.label or "material", CalibrationError)
        return self


def check_material(material, positive_fields, label, error):
    """Raise ``error`` naming the first of ``positive_fields`` that is not a finite number > 0,
    or a target ``e_target`` outside ``0 < e < 1``."""
    for name in positive_fields:
        value = getattr(material, name)
        if not (np.isfinite(value) and value > 0):
            raise error(f"{label}: {name} = {value!r}: must be a finite number > 0")
    if not (np.isfinite(material.e_target) and 0.0 < material.e_target < 1.0):
        raise error(f"{label}: e = {material.e_target!r}: the target restitution must satisfy 0 < e < 1 "
                    "(e = 1 needs no damping, e = 0 is not a rebound)")


@dataclass
class Calibration:
    """Result for one :class:`Material`; ``eta_*`` in N s/m, ``e_of_*`` the exact e each gives."""

    material: dict
    mass_kg: float
    gravity_m_per_s2: float
    h0_m: float
    eta_exact_N_s_per_m: float
    eta_exact_reachable: bool
    eta_no_gravity_N_s_per_m: float
    eta_eq11_N_s_per_m: float
    eq11_in_range: bool
    eta_eq14_N_s_per_m: float
    pi_exact: float
    pi_no_gravity: float
    pi_eq11: float
    pi_eq14: float
    e_of_exact: float
    e_of_no_gravity: float
    e_of_eq11: float
    e_of_eq14: float
    e_no_gravity_of_exact: float
    e_pair_of_exact: float
    contact_time_s: float
    steps_per_contact: float
    dt_recommended_s: float
    dt_stability_limit_s: float
    expected_error: float
    overlap_max_over_radius: float
    e_liggghts: float = float("nan")
    liggghts_status: str = "not run"
    liggghts_reason: str = ""
    liggghts_n_steps: int = 0
    flags: list = field(default_factory=list)
    snippet: str = ""

    def as_dict(self):
        return asdict(self)


def calibrate(materials, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2, steps_per_contact=DEFAULT_STEPS_PER_CONTACT,
              run_liggghts=True, binary=None, workdir=None):
    """Calibrate every material (vectorised physics, one LIGGGHTS process); a list of :class:`Calibration`."""
    materials = [m.validate() for m in materials]
    rho = np.array([m.rho_kg_per_m3 for m in materials])
    d = np.array([m.diameter_m for m in materials])
    kappa = np.array([m.kappa_N_per_m for m in materials])
    e = np.array([m.e_target for m in materials])
    v0 = np.array([m.impact_speed_m_per_s for m in materials])
    limit = np.array([m.limit_force for m in materials])
    g = float(gravity_m_per_s2)
    mass = sphere_mass_kg(rho, d)

    eta_chosen, reachable = _eta_exact_by_limit(mass, kappa, e, v0, g, limit)
    # without gravity: Tsuji's closed form; with limitForce the contact end differs, so bisect the exact form
    eta_ng = eta_no_gravity(mass, kappa, e)
    if limit.any():
        eta_ng[limit] = eta_exact(mass[limit], kappa[limit], e[limit], v0[limit], 0.0,
                                  limit_force=True).eta_N_s_per_m
    eq11 = pi_eq11(e)
    pi14 = pi_eq14(e)
    eta_11 = eta_from_pi(eq11.pi, rho, kappa, d)
    eta_14 = eta_from_pi(pi14, rho, kappa, d)

    def e_of(eta):
        out = np.full(len(materials), np.nan)
        ok = np.isfinite(eta)
        for lf in (False, True):
            sel = ok & (limit == lf)
            if sel.any():
                out[sel] = exact_rebound(mass[sel], kappa[sel], eta[sel], v0[sel], g, limit_force=lf).e
        return out

    t_c = contact_time_s(mass, kappa)
    dt = t_c / steps_per_contact
    safe = largest_stable_dt_s(mass, kappa, np.where(np.isfinite(eta_chosen), eta_chosen, 0.0))
    overlap = np.full(len(materials), np.nan)
    ok = np.isfinite(eta_chosen)
    if ok.any():
        overlap[ok] = exact_rebound(mass[ok], kappa[ok], eta_chosen[ok], v0[ok], g).overlap_max_m / (0.5 * d[ok])
    e_exact_of = {name: e_of(eta) for name, eta in (("exact", eta_chosen), ("no_gravity", eta_ng),
                                                    ("eq11", eta_11), ("eq14", eta_14))}
    results = []
    for k, mat in enumerate(materials):
        results.append(Calibration(
            material=asdict(mat), mass_kg=float(mass[k]), gravity_m_per_s2=g, h0_m=float(v0[k] ** 2 / (2 * g)),
            eta_exact_N_s_per_m=float(eta_chosen[k]), eta_exact_reachable=bool(reachable[k]),
            eta_no_gravity_N_s_per_m=float(eta_ng[k]), eta_eq11_N_s_per_m=float(eta_11[k]),
            eq11_in_range=bool(eq11.in_range[k]), eta_eq14_N_s_per_m=float(eta_14[k]),
            pi_exact=float(pi_group(eta_chosen[k], rho[k], kappa[k], d[k])),
            pi_no_gravity=float(pi_group(eta_ng[k], rho[k], kappa[k], d[k])), pi_eq11=float(eq11.pi[k]),
            pi_eq14=float(pi14[k]), e_of_exact=float(e_exact_of["exact"][k]),
            e_of_no_gravity=float(e_exact_of["no_gravity"][k]), e_of_eq11=float(e_exact_of["eq11"][k]),
            e_of_eq14=float(e_exact_of["eq14"][k]),
            e_no_gravity_of_exact=_e_no_gravity(mass[k], kappa[k], eta_chosen[k], v0[k], limit[k]),
            e_pair_of_exact=_e_no_gravity(0.5 * mass[k], kappa[k], eta_chosen[k], v0[k], limit[k]),
            contact_time_s=float(t_c[k]), steps_per_contact=float(steps_per_contact),
            dt_recommended_s=float(dt[k]), dt_stability_limit_s=float(safe[k]),
            expected_error=float(expected_restitution_error(steps_per_contact)),
            overlap_max_over_radius=float(overlap[k])))
    for res in results:
        res.flags = _flags(res)
    if run_liggghts:
        _verify(results, g, binary, workdir)
    for res in results:
        res.snippet = snippet(res)
    return results


def _e_no_gravity(mass, kappa, eta, v0, limit_force):
    """Exact e without gravity (Tsuji's closed form; the force-zero contact end with limitForce)."""
    if not np.isfinite(eta):
        return float("nan")
    if limit_force:
        return float(exact_rebound([mass], [kappa], [eta], [v0], 0.0, limit_force=True).e[0])
    return float(restitution_no_gravity(mass, kappa, eta))


def _eta_exact_by_limit(mass, kappa, e, v0, g, limit):
    eta = np.full(mass.shape, np.nan)
    reachable = np.zeros(mass.shape, dtype=bool)
    for lf in (False, True):
        sel = limit == lf
        if sel.any():
            inv = eta_exact(mass[sel], kappa[sel], e[sel], v0[sel], g, limit_force=lf)
            eta[sel], reachable[sel] = inv.eta_N_s_per_m, inv.reachable
    return eta, reachable


def _flags(res):
    flags = []
    if not res.eta_exact_reachable:
        flags.append(f"e = {res.material['e_target']:g} is too close to 0 at {res.material['impact_speed_m_per_s']:g} "
                     "m/s with gravity: the sphere sticks to the wall (stuck region) before any eta gives it")
    if not res.eq11_in_range:
        flags.append("eq 11 has no Pi in its range 0 <= Pi <= 1 for this e")
    if res.pi_eq11 > 1.0:
        flags.append(f"eq 11 gives Pi = {res.pi_eq11:.3g} > 1, outside the range it was fitted on")
    if not np.isnan(res.pi_eq14) and res.pi_eq14 > 1.0:
        flags.append(f"eq 14 gives Pi = {res.pi_eq14:.3g} > 1, outside the paper's range 0 <= Pi <= 1")
    if res.overlap_max_over_radius > 0.1:
        flags.append(f"peak overlap {res.overlap_max_over_radius:.3g} radii > 0.1: the material is soft for this "
                     "impact speed")
    if res.pi_exact > PI_CRITICAL:
        flags.append("eta is beyond critical damping")
    return flags


def _verify(results, g, binary, workdir):
    cases, where = [], []
    for k, res in enumerate(results):
        if not res.eta_exact_reachable:
            res.liggghts_status, res.liggghts_reason = "not measured", "no exact eta"
            continue
        mat = res.material
        cases.append(SceneCase(kappa_N_per_m=mat["kappa_N_per_m"], rho_kg_per_m3=mat["rho_kg_per_m3"],
                               diameter_m=mat["diameter_m"], eta_N_s_per_m=res.eta_exact_N_s_per_m, h0_m=res.h0_m,
                               steps_per_contact=res.steps_per_contact, limit_force=mat["limit_force"]))
        where.append(k)
    for k, meas in zip(where, measure_restitution(cases, g, binary=binary, workdir=workdir)):
        res = results[k]
        res.e_liggghts, res.liggghts_status, res.liggghts_reason = meas.e, meas.status, meas.reason
        res.liggghts_n_steps = meas.n_steps


def snippet(res):
    """LIGGGHTS lines (``model hooke/stiffness``, absolute damping) for one calibration, ready to paste.

    One atom type (1) for the particles and the wall: ``kn`` = kappa and
    ``gamman_abs`` = eta for every contact.  The tangential part is zero
    (normal contact only, as calibrated): set your own ``kt``,
    ``gammat_abs`` and ``coefficientFriction``.
    """
    mat = res.material
    eta = res.eta_exact_N_s_per_m
    if not np.isfinite(eta):
        return "# no snippet: no exact eta for this e (see the flags)"
    t = SNIPPET_PARTICLE_TYPE
    limit = "on" if mat["limit_force"] else "off"
    r = 0.5 * mat["diameter_m"]
    return "\n".join([
        f"# mastercurve calibrate: rho = {mat['rho_kg_per_m3']!r} kg/m^3, D = {mat['diameter_m']!r} m, "
        f"kappa = {mat['kappa_N_per_m']!r} N/m, e = {mat['e_target']!r} at {mat['impact_speed_m_per_s']!r} m/s",
        f"# particle-wall contacts give e = {res.e_of_exact:.6g} (exact, gravity {res.gravity_m_per_s2:g} m/s^2); "
        f"particle-particle contacts with the same kn and gamman_abs give e = {res.e_pair_of_exact:.6g} "
        "(m* = m/2, no gravity)",
        "# SI units; paste after 'units si' and 'create_box' (atom type 1: particles and wall)",
        f"fix m1 all property/global kn peratomtypepair 1 {mat['kappa_N_per_m']!r}",
        f"fix m2 all property/global gamman_abs peratomtypepair 1 {eta!r}",
        "# tangential: zero here (normal contact only, as calibrated); set your own kt, gammat_abs, friction",
        "fix m3 all property/global kt peratomtypepair 1 0.0",
        "fix m4 all property/global gammat_abs peratomtypepair 1 0.0",
        "fix m5 all property/global coefficientFriction peratomtypepair 1 0.0",
        f"fix pts1 all particletemplate/sphere 15485863 atom_type {t} density constant {mat['rho_kg_per_m3']!r} "
        f"radius constant {r!r}",
        f"pair_style gran model hooke/stiffness tangential no_history absolute_damping on limitForce {limit}",
        "pair_coeff * *",
        f"fix wall all wall/gran model hooke/stiffness tangential no_history primitive type {t} zplane 0.0 "
        f"absolute_damping on limitForce {limit}",
        f"timestep        {res.dt_recommended_s!r}  # t_c / {res.steps_per_contact:g}; expected |e error| "
        f"{res.expected_error:.2g}",
    ])
