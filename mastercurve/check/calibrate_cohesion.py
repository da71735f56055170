"""``mastercurve calibrate`` with cohesion: the ``cohesionEnergyDensity`` that gives a target sticking speed, and
the ``coefficientRestitution`` that gives a target e at an impact speed with a given cohesion, each checked.

The scene is the one of ``calibrate``: one sphere hitting the primitive plane ``z = 0`` (type 2), here with the
cohesion model of the wall contact (gravity into the wall, 0 by default: the sticking speed of the contact itself).
The physics is the accurate DP5 reference of :mod:`mastercurve.physics.cohesion_reference` (the replicas' force
law: the normal law's ``liggghts_force`` plus the cohesion kernel, ``docs/cohesion.md``); the verification is
the real LIGGGHTS on the cohesion wall deck (:mod:`mastercurve.io.cohesion_run`) at the recommended time step.

* :func:`calibrate_energy_density` (``sjkr``, ``sjkr2`` on ``hooke`` or ``hertz``): the sticking speed grows with
  ``k`` (the sphere stays when the cohesion's work beats the rebound), so the ``k`` whose sticking speed is the
  target is where an impact *at the target speed* turns from leaving to trapped: a bisection in ``log k`` on the
  reference's trapped flag.  It starts from the closed form of hertz + sjkr2 (no gravity, self-similar,
  :func:`mastercurve.physics.cohesion.hertz_sjkr2_velocity_scale_m_per_s`: ``v_stick = v*(k) f(e)``,
  ``v* ~ k^(5/2)``), which is exact up to ``f(e)``.  Round trip: the reference's sticking speed at the found ``k``
  (bisection on the speed, :func:`~mastercurve.physics.cohesion_reference.sticking_speed`).  LIGGGHTS: a
  bisection on the speed with the real binary, each run one sphere.
* :func:`calibrate_damping` (any of the four cohesion models on ``hooke`` or ``hertz``): ``e`` grows with the
  requested ``coefficientRestitution`` (less damping), bounded by what it gives at 0.05 and at 1; a target
  outside is refused with that range before any LIGGGHTS run.  Start: the law's own calibration without cohesion;
  then a safeguarded secant (Illinois) on the reference.  LIGGGHTS: one run at the value.

With ``model hooke`` and no gravity, sjkr/sjkr2 only soften the linear spring (``kn - 2 pi R k``, docs/cohesion.md):
whether a sphere stays does not depend on its speed, so no ``k`` gives a sticking speed; the error says so and
names the ``k`` past which every speed stays (the softened spring overdamped).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path
import tempfile

import numpy as np
import pandas as pd

from ..io.cohesion_run import run_wall_rows
from ..models import LAWS
from ..models.base import COEFFICIENT_RESTITUTION, LawInputError, MIN_COEFFICIENT_RESTITUTION, POSITIVE
from ..models.cohesion import MODELS as COHESION_MODELS
from ..models.cohesion_cases import prepared
from ..physics.cohesion_reference import CohesiveImpact, impact, sticking_speed
from ..physics.cohesion_reference import resting_overlap_m as reference_resting_overlap_m  # the static balance
from .calibrate import CalibrationError, default_steps_per_contact

# the registry's laws whose damping setting is coefficientRestitution (calibrated key e), and its cohesion models
# set by a cohesionEnergyDensity
NORMAL_LAWS = tuple(name for name, law in LAWS.items() if law.calibrated_key == "e")
ENERGY_DENSITY_MODELS = tuple(name for name, m in COHESION_MODELS.items() if "cohesion_energy_density" in m.keys)
K_RTOL = 1e-9  # the bisection in k stops at this relative width
E_SET_TOL = 1e-12  # the secant in coefficientRestitution stops at this width or |e - target|
E_SET_MIN = MIN_COEFFICIENT_RESTITUTION * (1.0 + 1e-9)  # LIGGGHTS requires coefficientRestitution > 0.05
LIGGGHTS_SPEED_BRACKET = (0.9, 1.1)  # LIGGGHTS' sticking speed is sought in this band around the target
LIGGGHTS_SPEED_RTOL = 1e-5  # its bisection stops at this relative width (16 runs)
# LIGGGHTS' first-order scheme: its sticking speed and e with cohesion are off by about C/N at N steps per
# contact (t_c the law's contact time at the speed, without cohesion).  |error| N measured on the cases of
# tests/e2e/test_calibrate_cohesion.py: sticking speed 0.67 (hertz + sjkr2, hertz + sjkr), 0.30 (hertz + sjkr2,
# gravity), 1.69 (hooke + sjkr2, gravity); e 0.15 (hertz + sjkr2), 0.41 (hooke + sjkr, gravity), 0.11 (hertz +
# easo, gravity).  The verification's tolerance is C/N with C = 2, above the largest.
SCHEME_COEFFICIENT_COHESION = 2.0
SERIES_EVERY = 10  # with gravity the sticking check reads z every 10 steps (a flight shorter than that is missed)


@dataclass(frozen=True)
class CohesiveMaterial:
    """One sphere on a wall with cohesion (SI): the normal law (``hooke`` or ``hertz``) and its keys but ``e``,
    the sphere, the cohesion model and its keys (config names of :mod:`mastercurve.models.cohesion`; for
    :func:`calibrate_energy_density` without ``cohesion_energy_density``), gravity into the wall."""

    model: str
    keys: dict
    rho_kg_per_m3: float
    diameter_m: float
    cohesion: str
    cohesion_keys: dict
    gravity_m_per_s2: float = 0.0
    limit_force: bool = False
    label: str = "material"

    def validate(self, calibrated=None):
        """Refuse, naming the value and what is valid, what the laws or the sphere cannot take.
        ``calibrated``: the cohesion key left out because it is the one calibrated."""
        if self.model not in NORMAL_LAWS:
            raise CalibrationError(f"{self.label}: model {self.model!r} with cohesion: valid are "
                                   f"{', '.join(NORMAL_LAWS)} (their damping setting is coefficientRestitution)")
        law = LAWS[self.model]
        needed = [k for k in law.keys if k != law.calibrated_key and k not in law.one_of]
        missing = [k for k in needed if k not in self.keys]
        if missing:
            raise CalibrationError(f"{self.label}: model {law.name} needs {', '.join(missing)}")
        for key in needed:
            value = self.keys[key]
            if not np.isfinite(value) or law.keys[key].first_bad([value]) is not None:
                raise CalibrationError(f"{self.label}: {key} = {value!r}: must be {law.keys[key].text}")
        for name, value in [("rho", self.rho_kg_per_m3), ("diameter", self.diameter_m)]:
            if not (np.isfinite(value) and POSITIVE.test(np.asarray(value))):
                raise CalibrationError(f"{self.label}: {name} = {value!r}: must be a finite number > 0")
        if not (np.isfinite(self.gravity_m_per_s2) and self.gravity_m_per_s2 >= 0.0):
            raise CalibrationError(f"{self.label}: gravity = {self.gravity_m_per_s2!r}: must be >= 0 m/s^2 "
                                   "(into the wall)")
        if self.cohesion not in COHESION_MODELS:
            raise CalibrationError(f"{self.label}: cohesion {self.cohesion!r}: valid are {', '.join(COHESION_MODELS)}")
        coh = COHESION_MODELS[self.cohesion]
        wanted = [k for k in coh.columns if k != "tangential_reduce" and k != calibrated]
        missing = [k for k in wanted if k not in self.cohesion_keys]
        extra = [k for k in self.cohesion_keys if k not in wanted]
        if missing or extra:
            raise CalibrationError(f"{self.label}: cohesion {coh.name} needs {', '.join(wanted) or 'nothing'}"
                                   + (f"; {', '.join(extra)} not used here" if extra else ""))
        for key, value in self.cohesion_keys.items():
            bound = coh.keys[key]
            if not np.isfinite(value) or bound.first_bad([value]) is not None:
                raise CalibrationError(f"{self.label}: {key} = {value!r}: must be {bound.text}")
        return self

    @property
    def radius_m(self):
        return 0.5 * self.diameter_m


def rows_of(mat, e_requested, speed_m_per_s, cohesion_keys=None, dt_s=1e-8, n_steps=1):
    """The prepared plan row (:func:`mastercurve.models.cohesion_cases.prepared`) of ``mat`` at a requested e and
    an impact speed, starting at first touch."""
    law = LAWS[mat.model]
    row = {"model": mat.model, "cohesion": mat.cohesion, "rho": mat.rho_kg_per_m3, "diameter": mat.diameter_m,
           "limit_force": mat.limit_force, "impact_speed": float(speed_m_per_s), "gap0": 0.0,
           "gravity": mat.gravity_m_per_s2, "dt": dt_s, "n_steps": int(n_steps), "tangential_reduce": False,
           law.column_of("e"): float(e_requested)}
    row |= {law.column_of(k): v for k, v in mat.keys.items()}
    row |= dict(mat.cohesion_keys if cohesion_keys is None else cohesion_keys)
    try:
        return prepared(pd.DataFrame([row]))
    except LawInputError as err:
        raise CalibrationError(f"{mat.label}: {err}") from None


def impact_of(rows, pair=False):
    """The reference problem (:class:`CohesiveImpact`) of one prepared row: the sphere on the wall with the row's
    gravity, or (``pair``) two such spheres head-on (``m* = m/2``, ``R* = R/2``, the particles' Young's modulus and
    Poisson's ratio on both sides for the normal law; no gravity)."""
    law, coh = LAWS[rows["model"].iat[0]], COHESION_MODELS[rows["cohesion"].iat[0]]
    r = 0.5 * float(rows["diameter"].iat[0])
    if pair:  # particle against particle: both sides have the particles' material
        rows = law.derive(rows.assign(mass=0.5 * rows["mass"], radius=0.5 * r,
                                      youngs_modulus_wall=rows["youngs_modulus"],
                                      poisson_ratio_wall=rows["poisson_ratio"]))
    p1, p2 = (float(rows[c].iat[0]) for c in law.force_columns)
    return CohesiveImpact(float(rows["mass"].iat[0]), r, r if pair else None, law.liggghts_force, p1, p2,
                          float(rows["radius"].iat[0]), bool(rows["limit_force"].iat[0]), coh.kernel,
                          coh.params(rows), gravity=0.0 if pair else float(rows["gravity"].iat[0]))


def leaves(outcome):
    """The impact ended with the sphere leaving (not trapped, and not still in contact after the reference's
    ``t_max``: an overdamped softened spring creeps towards zero overlap for ever)."""
    return (not outcome.trapped) and bool(np.isfinite(outcome.e))


def reference_e(outcome):
    """e of an outcome: 0 when it stays (trapped or creeping)."""
    return float(outcome.e) if leaves(outcome) else 0.0


# ------------------------------------------------------------------------------------------ LIGGGHTS runs


def _liggghts_rows(mat, e_requested, k_keys, speed, dt, t_run):
    return rows_of(mat, e_requested, speed, k_keys, dt_s=dt, n_steps=max(1, int(math.ceil(t_run / dt))))


def liggghts_rebound(mat, e_requested, cohesion_keys, speed, dt, t_run, workdir, binary=None, every_step=False):
    """``(left, e, n_steps)`` of one LIGGGHTS run of the wall scene: whether the sphere left the contact and its e.

    Without gravity, or for a run that ends in the free flight after the exit (``every_step`` False): left is
    the end state out of contact and moving away, and the exit speed follows from the end state by the exact
    ballistic relation ``v_exit^2 = vz^2 + 2 g (z - R)`` (Verlet integrates a free flight under constant gravity
    exactly).  With ``every_step`` (gravity, near the sticking speed: the sphere may leave and land again within
    the run) left is any dumped frame with ``z > R`` (every 10 steps) and e is not measured (NaN)."""
    rows = _liggghts_rows(mat, e_requested, cohesion_keys, speed, dt, t_run)
    out = run_wall_rows(rows, workdir, binary=binary, series_every=SERIES_EVERY if every_step else 0)
    if out["error"].iat[0]:
        raise CalibrationError(f"{mat.label}: LIGGGHTS failed: {out['error'].iat[0]}")
    r = mat.radius_m
    if every_step:
        from ..io.dump import read_frames
        frames = read_frames(Path(workdir) / "row_0" / "series.dump")
        z = np.array([float(fr.columns["z"][0]) for fr in frames[1:]])
        return bool(np.any(z > r)), math.nan, int(rows["n_steps"].iat[0])
    z, vz = float(out["z"].iat[0]), float(out["vz"].iat[0])
    left = z > r and vz > 0.0
    e = math.sqrt(vz * vz + 2.0 * mat.gravity_m_per_s2 * (z - r)) / speed if left else 0.0
    return left, e, int(rows["n_steps"].iat[0])


def _recommended_dt(mat, e_requested, cohesion_keys, speed, steps):
    rows = rows_of(mat, e_requested, speed, cohesion_keys)
    t_c = float(rows["t_contact"].iat[0])
    return t_c, t_c / steps


# ----------------------------------------------------------------------------- (a) the energy density


@dataclass(frozen=True)
class EnergyDensityCalibration:
    """The ``cohesionEnergyDensity`` of a target sticking speed, what it gives and its LIGGGHTS check."""

    material: dict
    v_stick_target_m_per_s: float
    e_requested: float
    cohesion_energy_density_J_per_m3: float
    start_J_per_m3: float
    start_route: str
    reference_impacts: int
    v_stick_reference_m_per_s: float
    v_stick_reference_error: float
    v_stick_pair_m_per_s: float
    resting_overlap_m: float
    contact_time_s: float
    steps_per_contact: float
    dt_recommended_s: float
    t_run_s: float
    v_stick_liggghts_m_per_s: float = math.nan
    v_stick_liggghts_error: float = math.nan
    tolerance: float = math.nan
    liggghts_runs: int = 0
    liggghts_status: str = "not run"
    snippet: str = ""

    def as_dict(self):
        return asdict(self)


def hooke_overdamped_energy_density_J_per_m3(rows):
    """``k`` past which ``model hooke`` with sjkr2 on a wall is overdamped: ``kn - 2 pi R k = gamman^2 / (4 m)``
    (the softened spring, ``cohesion_model_sjkr2.h:96``; sjkr to first order in ``delta / R``)."""
    kn, gamma, m, r = (float(rows[c].iat[0]) for c in ("kappa", "eta", "mass", "radius"))
    return (kn - gamma * gamma / (4.0 * m)) / (2.0 * math.pi * r)


def energy_density_start(mat, rows, v_target):
    """The closed-form start: the ``k`` with ``v*(k) = v_target`` (hertz: ``v* = sqrt(kc d^2 / m)``, the
    velocity scale of hertz + sjkr2; its sticking speed is ``v* f(e)``) or half the overdamping ``k`` (hooke)."""
    if mat.model == "hooke":
        return 0.5 * hooke_overdamped_energy_density_J_per_m3(rows), "half the overdamped k (hooke)"
    y, r, m = float(rows["youngs_effective"].iat[0]), mat.radius_m, float(rows["mass"].iat[0])
    # v* = sqrt(kc^5 / m) (3 / (4 Y* sqrt R))^2 with kc = 2 pi R k: solve v* = v_target for k
    kc = (v_target * math.sqrt(m) / (3.0 / (4.0 * y * math.sqrt(r))) ** 2) ** 0.4
    return kc / (2.0 * math.pi * r), "v*(k) = target (hertz + sjkr2 velocity scale)"


def _trapped_at(mat, e_requested, v, k, count):
    count[0] += 1
    rows = rows_of(mat, e_requested, v, {"cohesion_energy_density": k})
    return not leaves(impact(impact_of(rows), v))


def invert_sticking_speed(mat, v_target, e_requested):
    """``(k, start, start_route, impacts)``: the ``cohesionEnergyDensity`` whose reference sticking speed is
    ``v_target`` (bisection in ``log k`` on the trapped flag at ``v_target``, to :data:`K_RTOL`).

    Refuses (:class:`CalibrationError`) a target no ``k`` gives: hooke without gravity (no sticking speed), a
    sphere that stays at ``v_target`` even without cohesion, or no ``k`` up to the hooke overdamping limit."""
    count = [0]
    rows0 = rows_of(mat, e_requested, v_target, {"cohesion_energy_density": 0.0})
    if mat.model == "hooke" and mat.gravity_m_per_s2 == 0.0:
        k_c = hooke_overdamped_energy_density_J_per_m3(rows0)
        raise CalibrationError(
            f"{mat.label}: sticking speed {v_target!r} m/s: model hooke with cohesion {mat.cohesion} and no gravity "
            f"has no sticking speed: the cohesion only softens the linear spring (kn - 2 pi R k), so whether the "
            f"sphere stays does not depend on its speed: every speed leaves for cohesionEnergyDensity < {k_c:.6g} "
            "J/m^3 and stays for larger ones (the softened spring overdamped). Use --model hertz or give --gravity")
    if _trapped_at(mat, e_requested, v_target, 0.0, count):
        raise CalibrationError(f"{mat.label}: sticking speed {v_target!r} m/s: the sphere stays at this speed even "
                               "without cohesion (cohesionEnergyDensity 0); valid targets are above its sticking "
                               "speed without cohesion")
    k_start, route = energy_density_start(mat, rows0, v_target)
    k_cap = hooke_overdamped_energy_density_J_per_m3(rows0) if mat.model == "hooke" else 1e6 * k_start
    k = min(k_start, k_cap)
    if _trapped_at(mat, e_requested, v_target, k, count):
        hi, lo = k, 0.5 * k
        while _trapped_at(mat, e_requested, v_target, lo, count):
            hi, lo = lo, 0.5 * lo
    else:
        lo, hi = k, min(2.0 * k, k_cap)
        while not _trapped_at(mat, e_requested, v_target, hi, count):
            if hi >= k_cap:
                raise CalibrationError(f"{mat.label}: sticking speed {v_target!r} m/s: no cohesionEnergyDensity up "
                                       f"to {k_cap:.6g} J/m^3 keeps the sphere at this speed")
            lo, hi = hi, min(2.0 * hi, k_cap)
    while hi / lo - 1.0 > K_RTOL:
        mid = math.sqrt(lo * hi)
        if _trapped_at(mat, e_requested, v_target, mid, count):
            hi = mid
        else:
            lo = mid
    return math.sqrt(lo * hi), k_start, route, count[0]


def reference_sticking_speed(mat, e_requested, k, v_guess, pair=False):
    """The reference's sticking speed at ``k`` (bisection on the speed, bracket grown from ``v_guess``)."""
    rows = rows_of(mat, e_requested, v_guess, {"cohesion_energy_density": k})
    imp = impact_of(rows, pair=pair)
    lo, hi = 0.9 * v_guess, 1.1 * v_guess
    for _ in range(60):
        if leaves(impact(imp, lo)):
            lo, hi = 0.25 * lo, lo
            continue
        if not leaves(impact(imp, hi)):
            lo, hi = hi, 4.0 * hi
            continue
        break
    v, _ = sticking_speed(imp, lo, hi, speed_rtol=1e-10)
    return float(v)


def resting_overlap_m(mat, e_requested, k):
    """The overlap the sphere rests at: the reference's static balance ``Fn(d, 0) + F_coh(d) = m g``
    (:func:`~mastercurve.physics.cohesion_reference.resting_overlap_m`); 0 where nothing holds the sphere, inf
    where the spring is softened past zero stiffness and it sinks."""
    rest = reference_resting_overlap_m(impact_of(rows_of(mat, e_requested, 1.0, {"cohesion_energy_density": k})))
    return math.inf if math.isnan(rest) else float(rest)


def calibrate_energy_density(mat, v_stick_target_m_per_s, e_requested, steps_per_contact=None, run_liggghts=True,
                             binary=None, workdir=None):
    """The :class:`EnergyDensityCalibration` of ``mat`` (cohesion sjkr or sjkr2) for a target sticking speed at the
    requested e (``coefficientRestitution`` of the wall contact)."""
    if mat.cohesion in COHESION_MODELS and mat.cohesion not in ENERGY_DENSITY_MODELS:
        raise CalibrationError(f"{mat.label}: a target sticking speed calibrates cohesionEnergyDensity: cohesion "
                               f"must be {' or '.join(ENERGY_DENSITY_MODELS)}, got {mat.cohesion!r}")
    mat.validate(calibrated="cohesion_energy_density")
    v = float(v_stick_target_m_per_s)
    if not (np.isfinite(v) and v > 0.0):
        raise CalibrationError(f"{mat.label}: sticking speed = {v_stick_target_m_per_s!r}: must be a finite number "
                               "> 0 m/s")
    if not (np.isfinite(e_requested) and COEFFICIENT_RESTITUTION.test(np.asarray(e_requested))):
        raise CalibrationError(f"{mat.label}: coefficientRestitution = {e_requested!r}: must be "
                               f"{COEFFICIENT_RESTITUTION.text}")
    law = LAWS[mat.model]
    steps = default_steps_per_contact(law) if steps_per_contact is None else float(steps_per_contact)
    k, k_start, route, n_imp = invert_sticking_speed(mat, v, e_requested)
    v_ref = reference_sticking_speed(mat, e_requested, k, v)
    # two spheres meeting (no gravity): hooke has no sticking speed there (the softened spring, as on a wall)
    v_pair = reference_sticking_speed(mat, e_requested, k, v, pair=True) if mat.model == "hertz" else math.nan
    keys = {"cohesion_energy_density": k}
    t_c, dt = _recommended_dt(mat, e_requested, keys, v, steps)
    out_hi = impact(impact_of(rows_of(mat, e_requested, LIGGGHTS_SPEED_BRACKET[1] * v, keys)),
                    LIGGGHTS_SPEED_BRACKET[1] * v)
    t_run = 4.0 * float(out_hi.t_end_s)
    res = EnergyDensityCalibration(
        material=asdict(mat), v_stick_target_m_per_s=v, e_requested=float(e_requested),
        cohesion_energy_density_J_per_m3=k, start_J_per_m3=k_start, start_route=route, reference_impacts=n_imp,
        v_stick_reference_m_per_s=v_ref, v_stick_reference_error=v_ref / v - 1.0, v_stick_pair_m_per_s=v_pair,
        resting_overlap_m=resting_overlap_m(mat, e_requested, k), contact_time_s=t_c, steps_per_contact=steps,
        dt_recommended_s=dt, t_run_s=t_run, tolerance=SCHEME_COEFFICIENT_COHESION / steps)
    if run_liggghts:
        res = _verify_sticking(res, mat, binary, workdir)
    return replace(res, snippet=snippet(mat, e_requested, keys, dt, res.v_stick_target_m_per_s, res, kind="stick"))


def _workdir(workdir, name):
    base = Path(workdir) if workdir is not None else Path(tempfile.mkdtemp(prefix="mastercurve_calibrate_"))
    return base / name


def _verify_sticking(res, mat, binary, workdir):
    """LIGGGHTS' sticking speed at the calibrated ``k``: bisection on the speed in the band
    :data:`LIGGGHTS_SPEED_BRACKET` around the target (the band's ends must stay and leave)."""
    keys = {"cohesion_energy_density": res.cohesion_energy_density_J_per_m3}
    base = _workdir(workdir, "stick")
    v = res.v_stick_target_m_per_s
    lo, hi = LIGGGHTS_SPEED_BRACKET[0] * v, LIGGGHTS_SPEED_BRACKET[1] * v
    runs = 0

    def left(speed):
        nonlocal runs
        runs += 1
        return liggghts_rebound(mat, res.e_requested, keys, speed, res.dt_recommended_s, res.t_run_s,
                                base / f"run_{runs}", binary, every_step=mat.gravity_m_per_s2 > 0.0)[0]

    if left(lo) or not left(hi):
        return replace(res, liggghts_runs=runs, liggghts_status=f"not bracketed: LIGGGHTS' sticking speed is outside "
                       f"[{lo:.6g}, {hi:.6g}] m/s")
    while hi / lo - 1.0 > LIGGGHTS_SPEED_RTOL:
        mid = math.sqrt(lo * hi)
        if left(mid):
            hi = mid
        else:
            lo = mid
    v_l = math.sqrt(lo * hi)
    err = v_l / v - 1.0
    status = "ok" if abs(err) <= res.tolerance else "outside tolerance"
    return replace(res, v_stick_liggghts_m_per_s=v_l, v_stick_liggghts_error=err, liggghts_runs=runs,
                   liggghts_status=status)


# ----------------------------------------------------------------------------------------- (b) the damping


@dataclass(frozen=True)
class DampingCalibration:
    """The ``coefficientRestitution`` of a target e at an impact speed with cohesion, and its LIGGGHTS check."""

    material: dict
    e_target: float
    impact_speed_m_per_s: float
    e_requested: float
    start: float
    e_range: tuple
    reference_impacts: int
    e_reference: float
    e_pair: float
    e_without_cohesion: float
    contact_time_s: float
    steps_per_contact: float
    dt_recommended_s: float
    t_run_s: float
    e_liggghts: float = math.nan
    e_liggghts_error: float = math.nan
    tolerance: float = math.nan
    liggghts_status: str = "not run"
    snippet: str = ""

    def as_dict(self):
        return asdict(self)


def e_at(mat, e_requested, speed, count=None):
    """The reference e of ``mat`` at a requested e and an impact speed (0 when it stays)."""
    if count is not None:
        count[0] += 1
    rows = rows_of(mat, e_requested, speed)
    return reference_e(impact(impact_of(rows), speed))


def invert_restitution(mat, e_target, speed):
    """``(e_requested, start, (e_min, e_max), impacts)``: the ``coefficientRestitution`` whose reference e at
    ``speed`` is ``e_target`` (Illinois on ``e(e_requested) - e_target`` in ``(0.05, 1]``), refusing a target
    outside ``(e(0.05), e(1))`` with the range."""
    count = [0]
    e_lo_x, e_hi_x = E_SET_MIN, 1.0
    f_lo, f_hi = e_at(mat, e_lo_x, speed, count), e_at(mat, e_hi_x, speed, count)
    if not f_lo < e_target < f_hi:
        raise CalibrationError(
            f"{mat.label}: e = {e_target!r} at {speed:.6g} m/s with cohesion {mat.cohesion} cannot be reached: "
            f"coefficientRestitution in (0.05, 1] gives e in [{f_lo:.6g}, {f_hi:.6g}] (0 = the sphere stays)")
    law = LAWS[mat.model]
    base = rows_of(mat, 0.5, speed).assign(h0=speed * speed / (2.0 * max(mat.gravity_m_per_s2, 1e-300)))
    values, ok = next(iter(law.calibrate(base, np.array([e_target]), mat.gravity_m_per_s2).values()))
    start = float(values[0]) if bool(ok[0]) and np.isfinite(values[0]) else 0.5 * (e_lo_x + e_hi_x)
    start = min(max(start, e_lo_x), e_hi_x)
    a, b = e_lo_x, e_hi_x
    fa, fb = f_lo - e_target, f_hi - e_target
    fs = e_at(mat, start, speed, count) - e_target
    if fs == 0.0:
        return start, start, (f_lo, f_hi), count[0]
    if fs < 0.0:
        a, fa = start, fs
    else:
        b, fb = start, fs
    side = 0
    for _ in range(200):
        x = b - fb * (b - a) / (fb - fa)
        if not a < x < b:
            x = 0.5 * (a + b)
        fx = e_at(mat, x, speed, count) - e_target
        if abs(fx) < E_SET_TOL or b - a < E_SET_TOL:
            return x, start, (f_lo, f_hi), count[0]
        if fx < 0.0:
            a, fa = x, fx
            if side == -1:
                fb *= 0.5
            side = -1
        else:
            b, fb = x, fx
            if side == 1:
                fa *= 0.5
            side = 1
    raise CalibrationError(f"{mat.label}: coefficientRestitution for e = {e_target!r}: no convergence")


def calibrate_damping(mat, e_target, impact_speed_m_per_s, steps_per_contact=None, run_liggghts=True, binary=None,
                      workdir=None):
    """The :class:`DampingCalibration` of ``mat`` (any cohesion model, its keys given) for a target e at
    ``impact_speed_m_per_s``."""
    mat.validate()
    v = float(impact_speed_m_per_s)
    if not (np.isfinite(v) and v > 0.0):
        raise CalibrationError(f"{mat.label}: impact speed = {impact_speed_m_per_s!r}: must be > 0 m/s")
    if not (np.isfinite(e_target) and 0.0 < e_target < 1.0):
        raise CalibrationError(f"{mat.label}: e = {e_target!r}: the target restitution must satisfy 0 < e < 1")
    law = LAWS[mat.model]
    steps = default_steps_per_contact(law) if steps_per_contact is None else float(steps_per_contact)
    x, start, e_range, n_imp = invert_restitution(mat, float(e_target), v)
    rows = rows_of(mat, x, v)
    out = impact(impact_of(rows), v)
    e_pair = reference_e(impact(impact_of(rows, pair=True), v))
    e_dry = float(law.reference(rows, mat.gravity_m_per_s2).e[0])  # the law's own reference, no cohesion
    t_c, dt = _recommended_dt(mat, x, None, v, steps)
    t_run = float(out.t_end_s) + 0.5 * t_c  # past the exit, before any return (free flight)
    res = DampingCalibration(
        material=asdict(mat), e_target=float(e_target), impact_speed_m_per_s=v, e_requested=x, start=start,
        e_range=e_range, reference_impacts=n_imp, e_reference=reference_e(out), e_pair=e_pair, e_without_cohesion=e_dry,
        contact_time_s=t_c, steps_per_contact=steps, dt_recommended_s=dt, t_run_s=t_run,
        tolerance=SCHEME_COEFFICIENT_COHESION / steps)
    if run_liggghts:
        left, e_l, _ = liggghts_rebound(mat, x, None, v, dt, t_run, _workdir(workdir, "rebound"), binary)
        err = e_l - float(e_target)
        status = ("ok" if abs(err) <= res.tolerance else "outside tolerance") if left else "stayed on the wall"
        res = replace(res, e_liggghts=e_l, e_liggghts_error=err, liggghts_status=status)
    return replace(res, snippet=snippet(mat, x, None, dt, v, res, kind="damping"))


# --------------------------------------------------------------------------------------------------- snippet


def _cohesion_lines(mat, keys):
    """The cohesion model's property lines (type 1 the particles, type 2 the wall)."""
    keys = dict(mat.cohesion_keys if keys is None else keys)
    if mat.cohesion in ENERGY_DENSITY_MODELS:
        k = float(keys["cohesion_energy_density"])
        return [f"fix c1 all property/global cohesionEnergyDensity peratomtypepair 2 {k!r} {k!r} {k!r} {k!r}"]
    theta = float(keys["contact_angle"]), float(keys["contact_angle_j"])
    return [
        f"fix c1 all property/global surfaceTension scalar {float(keys['surface_tension'])!r}",
        f"fix c2 all property/global contactAngle peratomtype {theta[0]!r} {theta[1]!r}  # degrees",
        f"fix c3 all property/global surfaceLiquidContentInitial scalar {float(keys['liquid_content'])!r}"
        "  # liquid volume / solid volume (a fraction, not %)",
        f"fix c4 all property/global fluidViscosity scalar {float(keys['fluid_viscosity'])!r}",
        f"fix c5 all property/global minSeparationDistanceRatio scalar {float(keys['min_separation_ratio'])!r}",
        f"fix c6 all property/global maxSeparationDistanceRatio scalar {float(keys['max_separation_ratio'])!r}",
    ]


def snippet(mat, e_requested, cohesion_keys, dt, speed, res, kind):
    """LIGGGHTS lines to paste: the normal law's (:func:`law.snippet`) with ``cohesion <model>`` on the pair and
    wall lines, the cohesion properties and the time step."""
    law = LAWS[mat.model]
    rows = rows_of(mat, e_requested, speed, cohesion_keys)
    row = rows.iloc[0].copy()
    row["e_target"] = e_requested  # the particle-particle entry: the same setting (calibrated on the wall)
    lines = [line for line in law.snippet(row) if not line.startswith("# particle-particle")
             and not line.startswith("# kn and gamman")]
    lines = [line.replace("tangential no_history", f"tangential no_history cohesion {mat.cohesion}")
             if line.startswith(("pair_style gran", "fix wall")) else line for line in lines]
    at = next(k for k, line in enumerate(lines) if line.startswith("fix pts1"))
    lines[at:at] = _cohesion_lines(mat, cohesion_keys)
    keys = ", ".join(f"{k} = {v!r}" for k, v in mat.keys.items())
    coh = ", ".join(f"{k} = {v!r}" for k, v in (mat.cohesion_keys if cohesion_keys is None else cohesion_keys).items())
    if kind == "stick":
        pair = (f"two such particles meeting stick below {res.v_stick_pair_m_per_s:.6g} m/s (m* = m/2, R* = r/2)"
                if np.isfinite(res.v_stick_pair_m_per_s) else "two such particles meeting: no sticking speed "
                "(model hooke without gravity)")
        what = (f"# sticking speed {res.v_stick_target_m_per_s!r} m/s on the wall (reference "
                f"{res.v_stick_reference_m_per_s:.8g} m/s); {pair}")
    else:
        what = (f"# e = {res.e_target!r} at {res.impact_speed_m_per_s!r} m/s on the wall (reference "
                f"{res.e_reference:.8g}); two such particles meeting at that speed give e = {res.e_pair:.6g}")
    head = [f"# mastercurve calibrate --model {law.name} --cohesion {mat.cohesion}: {keys}; {coh}; "
            f"rho = {mat.rho_kg_per_m3!r} kg/m^3, D = {mat.diameter_m!r} m, gravity {mat.gravity_m_per_s2:g} m/s^2",
            what, "# SI units; paste after 'units si' and 'create_box'"]
    return "\n".join(head + lines + [f"timestep        {dt!r}  # t_c / {res.steps_per_contact:g}"])
