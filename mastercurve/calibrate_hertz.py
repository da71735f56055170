"""``mastercurve calibrate --model hertz``: the coefficientRestitution to state for a target rebound e.

LIGGGHTS' ``model hertz`` gives back the requested e exactly only without
gravity during the contact and with ``limitForce off`` (docs/hertz.md).  For a
sphere of a material on a wall of another material, dropped at a stated impact
speed, this module finds the ``coefficientRestitution`` ``e_set`` whose real
rebound (RK4 reference with gravity, and the force-zero contact end with
``limitForce on``) is the target, by inverting
:func:`~mastercurve.physics.hertz.coefficient_restitution_for`; then

* the reference e of ``e_set`` with and without gravity, and of the naive
  ``e_set = e_target``;
* the value for particle-particle contacts (no gravity in the relative motion);
* the Hertz contact time, the recommended dt and the expected error ``C / N``;
* one LIGGGHTS run of the single-sphere Hertz scene with ``e_set``
  (:mod:`mastercurve.cli.measure`);
* a paste-ready snippet (atom type 1 particles, type 2 the wall).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from .physics.hertz import (MIN_COEFFICIENT_RESTITUTION, TSUJI_EXPONENT, coefficient_restitution_for,
                            expected_restitution_error_hertz, gravity_group, hertz_contact_time_s,
                            hertz_parameters_from_material, hertz_rebound, pi_hertz)
from .physics.linear import STANDARD_GRAVITY_M_PER_S2, sphere_mass_kg
from .calibrate import check_material
from .verify import SceneCase, measure_restitution

HERTZ_DEFAULT_STEPS_PER_CONTACT = 4096  # as config/hertz.yaml: expected error 0.24 / 4096 = 5.9e-5
LIGGGHTS_YOUNGS_RANGE_PA = (5e6, 1e9)  # SI: outside it LIGGGHTS needs soft_particles / hard_particles yes


class HertzCalibrationError(ValueError):
    """A value that cannot be calibrated; the message names it and what is valid."""


@dataclass
class HertzMaterial:
    """One ``model hertz`` calibration request (SI units): a sphere on a wall of another material."""

    youngs_modulus_Pa: float
    poisson_ratio: float
    youngs_modulus_wall_Pa: float
    poisson_ratio_wall: float
    rho_kg_per_m3: float
    diameter_m: float
    e_target: float
    impact_speed_m_per_s: float
    limit_force: bool = False
    label: str = "material"

    def validate(self):
        for name in ("poisson_ratio", "poisson_ratio_wall"):
            value = getattr(self, name)
            if not (np.isfinite(value) and 0.0 <= value <= 0.5):
                raise HertzCalibrationError(f"{self.label}: {name} = {value!r}: LIGGGHTS requires 0 <= nu <= 0.5")
        check_material(self, ("youngs_modulus_Pa", "youngs_modulus_wall_Pa", "rho_kg_per_m3", "diameter_m",
                              "impact_speed_m_per_s"), self.label, HertzCalibrationError)
        return self


@dataclass
class HertzCalibration:
    """Result for one :class:`HertzMaterial`; ``e_*`` are reference (RK4) rebounds unless named LIGGGHTS."""

    material: dict
    mass_kg: float
    gravity_m_per_s2: float
    h0_m: float
    youngs_effective_Pa: float
    k_hertz_N_per_m1_5: float
    gravity_group: float
    e_set: float
    reachable: bool
    e_set_pair: float
    e_of_set: float
    e_of_set_no_gravity: float
    e_of_naive: float
    pi_hertz: float
    contact_time_s: float
    steps_per_contact: float
    dt_recommended_s: float
    expected_error: float
    overlap_max_over_radius: float
    e_liggghts: float = math.nan
    liggghts_status: str = "not run"
    liggghts_reason: str = ""
    liggghts_n_steps: int = 0
    flags: list = field(default_factory=list)
    snippet: str = ""

    def as_dict(self):
        return asdict(self)


def calibrate_hertz(material, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2,
                    steps_per_contact=HERTZ_DEFAULT_STEPS_PER_CONTACT, run_liggghts=True, binary=None, workdir=None):
    """Calibrate one :class:`HertzMaterial`; a :class:`HertzCalibration`."""
    mat = material.validate()
    g = float(gravity_m_per_s2)
    v0 = float(mat.impact_speed_m_per_s)
    m = float(sphere_mass_kg(mat.rho_kg_per_m3, mat.diameter_m))
    r = 0.5 * mat.diameter_m
    k_h = float(hertz_parameters_from_material(mat.youngs_modulus_Pa, mat.poisson_ratio, mat.youngs_modulus_wall_Pa,
                                               mat.poisson_ratio_wall, 1.0, m, r).k_N_per_m1_5)
    gg = float(gravity_group(m, k_h, v0, g))
    e_set, reachable = coefficient_restitution_for(mat.e_target, gg, limit_force=mat.limit_force)
    if mat.limit_force:
        e_pair, _ = coefficient_restitution_for(mat.e_target, 0.0, limit_force=True)
    else:  # no gravity, overlap criterion: the requested e is exact (Antypov & Elliott 2011; docs/hertz.md)
        e_pair = mat.e_target
    candidates = [e_set if reachable else 1.0, mat.e_target]
    p = hertz_parameters_from_material(mat.youngs_modulus_Pa, mat.poisson_ratio, mat.youngs_modulus_wall_Pa,
                                       mat.poisson_ratio_wall, np.array(candidates + candidates[:1]), m, r)
    ref = hertz_rebound(m, p.k_N_per_m1_5, p.c, TSUJI_EXPONENT, v0, np.array([g, g, 0.0]),
                        limit_force=mat.limit_force)
    t_c = float(hertz_contact_time_s(m, k_h, v0))
    res = HertzCalibration(
        material=asdict(mat), mass_kg=m, gravity_m_per_s2=g, h0_m=v0 * v0 / (2.0 * g),
        youngs_effective_Pa=float(np.ravel(p.youngs_effective_Pa)[0]), k_hertz_N_per_m1_5=k_h, gravity_group=gg,
        e_set=float(e_set), reachable=bool(reachable), e_set_pair=float(e_pair),
        e_of_set=float(ref.e[0]) if reachable else math.nan,
        e_of_set_no_gravity=float(ref.e[2]) if reachable else math.nan, e_of_naive=float(ref.e[1]),
        pi_hertz=float(pi_hertz(p.c[0], mat.rho_kg_per_m3, mat.diameter_m, k_h, TSUJI_EXPONENT, v0)),
        contact_time_s=t_c, steps_per_contact=float(steps_per_contact), dt_recommended_s=t_c / steps_per_contact,
        expected_error=float(expected_restitution_error_hertz("hertz", steps_per_contact)),
        overlap_max_over_radius=float(ref.overlap_max_m[0] / r))
    res.flags = _flags(res)
    if run_liggghts:
        _verify(res, binary, workdir)
    res.snippet = snippet_hertz(res)
    return res


def _flags(res):
    mat = res.material
    flags = []
    if not res.reachable:
        flags.append(f"e = {mat['e_target']:g} cannot be reached at {mat['impact_speed_m_per_s']:g} m/s with gravity"
                     f"{' and limitForce on' if mat['limit_force'] else ''}: coefficientRestitution in "
                     f"({MIN_COEFFICIENT_RESTITUTION:g}, 1] (LIGGGHTS' range) gives none")
    if res.overlap_max_over_radius > 0.1:
        flags.append(f"peak overlap {res.overlap_max_over_radius:.3g} radii > 0.1: soft for this impact speed")
    for name in ("youngs_modulus_Pa", "youngs_modulus_wall_Pa"):
        y = mat[name]
        if not LIGGGHTS_YOUNGS_RANGE_PA[0] <= y <= LIGGGHTS_YOUNGS_RANGE_PA[1]:
            flags.append(f"{name} = {y:g}: outside [5e6, 1e9] Pa LIGGGHTS needs "
                         f"'{'hard' if y > 1e9 else 'soft'}_particles yes' (in the snippet)")
    return flags


def _verify(res, binary, workdir):
    if not res.reachable:
        res.liggghts_status, res.liggghts_reason = "not measured", "no coefficientRestitution reaches the target"
        return
    mat = res.material
    law = {"youngs_modulus": mat["youngs_modulus_Pa"], "poisson_ratio": mat["poisson_ratio"],
           "youngs_modulus_wall": mat["youngs_modulus_wall_Pa"], "poisson_ratio_wall": mat["poisson_ratio_wall"],
           "e": res.e_set}
    case = SceneCase(kappa_N_per_m=math.nan, rho_kg_per_m3=mat["rho_kg_per_m3"], diameter_m=mat["diameter_m"],
                     eta_N_s_per_m=math.nan, h0_m=res.h0_m, steps_per_contact=res.steps_per_contact,
                     limit_force=mat["limit_force"], model="hertz", law=law)
    meas = measure_restitution([case], res.gravity_m_per_s2, binary=binary, workdir=workdir)[0]
    res.e_liggghts, res.liggghts_status, res.liggghts_reason = meas.e, meas.status, meas.reason
    res.liggghts_n_steps = meas.n_steps


def snippet_hertz(res):
    """LIGGGHTS lines (``model hertz``) for one calibration, ready to paste.

    Atom type 1 is the particles, type 2 the wall; ``coefficientRestitution``
    1-2 is the calibrated particle-wall value, 1-1 the particle-particle value
    (no gravity), 2-2 (wall-wall, never used) repeats 1-2.  The tangential part
    is frictionless (normal contact only, as calibrated): set your own.
    """
    mat = res.material
    if not res.reachable:
        return "# no snippet: no coefficientRestitution gives this e (see the flags)"
    limit = "on" if mat["limit_force"] else "off"
    lines = [
        f"# mastercurve calibrate --model hertz: Y = {mat['youngs_modulus_Pa']!r} Pa, nu = {mat['poisson_ratio']!r}; "
        f"wall Y = {mat['youngs_modulus_wall_Pa']!r} Pa, nu = {mat['poisson_ratio_wall']!r}; "
        f"rho = {mat['rho_kg_per_m3']!r} kg/m^3, D = {mat['diameter_m']!r} m; e = {mat['e_target']!r} at "
        f"{mat['impact_speed_m_per_s']!r} m/s",
        f"# particle-wall gives e = {res.e_of_set:.6g} (reference, gravity {res.gravity_m_per_s2:g} m/s^2); "
        f"particle-particle (1-1 = {res.e_set_pair:.6g}) gives {mat['e_target']!r} (no gravity)",
        "# SI units; paste after 'units si' and 'create_box 2 ...' (atom type 1: particles, type 2: the wall)",
    ]
    ys = (mat["youngs_modulus_Pa"], mat["youngs_modulus_wall_Pa"])
    if max(ys) > LIGGGHTS_YOUNGS_RANGE_PA[1]:
        lines.append("hard_particles  yes  # a youngsModulus > 1e9 Pa")
    if min(ys) < LIGGGHTS_YOUNGS_RANGE_PA[0]:
        lines.append("soft_particles  yes  # a youngsModulus < 5e6 Pa")
    e_w, e_p = res.e_set, res.e_set_pair
    lines += [
        f"fix m1 all property/global youngsModulus peratomtype {ys[0]!r} {ys[1]!r}",
        f"fix m2 all property/global poissonsRatio peratomtype {mat['poisson_ratio']!r} {mat['poisson_ratio_wall']!r}",
        f"fix m3 all property/global coefficientRestitution peratomtypepair 2 {e_p!r} {e_w!r} {e_w!r} {e_w!r}",
        "# tangential: frictionless here (normal contact only, as calibrated); set your own coefficientFriction",
        "fix m4 all property/global coefficientFriction peratomtypepair 2 0.0 0.0 0.0 0.0",
        f"fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant {mat['rho_kg_per_m3']!r} "
        f"radius constant {0.5 * mat['diameter_m']!r}",
        f"pair_style gran model hertz tangential no_history limitForce {limit}",
        "pair_coeff * *",
        f"fix wall all wall/gran model hertz tangential no_history primitive type 2 zplane 0.0 limitForce {limit}",
        f"timestep        {res.dt_recommended_s!r}  # Hertz t_c / {res.steps_per_contact:g}; expected |e error| "
        f"{res.expected_error:.2g} (0.24/N)",
    ]
    return "\n".join(lines)
