"""``mastercurve calibrate``: the damping setting of any law for a material and a target e, checked.

For each material (the law's keys except the one calibrated, ``rho``, ``D``,
the impact speed) and target restitution e, the law's own routes
(``law.calibrate``: for ``hooke/stiffness`` the exact inverse with gravity,
without gravity, and the paper's eq 11 and eq 14; for ``hooke`` and ``hertz``
the ``coefficientRestitution`` to state and the naive value; for
``hertz/stiffness`` the ``gamman``), and, the same way for every law:

* the reference e each route's value really gives, with and without gravity;
* the contact time, the recommended dt = t_c / N, the law's stability limit
  and expected error ``C / N``, the peak overlap;
* the e of two such spheres meeting each other (``m* = m/2``, ``R* = r/2``, no gravity);
* one LIGGGHTS run of the single-sphere scene with the recommended value for
  all materials at once (:mod:`mastercurve.check.measure`);
* a LIGGGHTS snippet to paste (``law.snippet``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd

from ..models import LAWS
from ..models.base import ERROR_TARGET, POSITIVE, PRIMITIVE_WALL
from ..physics.linear import STANDARD_GRAVITY_M_PER_S2, sphere_mass_kg
from .measure import SceneCase, measure_restitution

DEFAULT_H0_M = 1.0  # the paper's drop height (impact speed 4.43 m/s) when none is given
OVERLAP_FLAG = 0.1  # peak overlap / radius beyond which the material is flagged as soft


class CalibrationError(ValueError):
    """A value that cannot be calibrated; the message names it and what is valid."""


@dataclass(frozen=True)
class Material:
    """One calibration request (SI units): the law's keys (all but the calibrated one) and the sphere."""

    model: str
    keys: dict
    rho_kg_per_m3: float
    diameter_m: float
    e_target: float
    impact_speed_m_per_s: float
    limit_force: bool = False
    label: str = "material"

    def validate(self):
        """Refuse, naming the value, what the law or the sphere cannot take."""
        if self.model not in LAWS:
            raise CalibrationError(f"{self.label}: model {self.model!r}: valid are {', '.join(LAWS)}")
        law = LAWS[self.model]
        needed = [k for k in law.keys if k != law.calibrated_key and k not in law.one_of]
        missing = [k for k in needed if k not in self.keys]
        extra = [k for k in self.keys if k not in needed]
        if missing or extra:
            raise CalibrationError(f"{self.label}: model {law.name} needs {', '.join(needed)}"
                                   + (f"; {', '.join(extra)} {'is' if len(extra) == 1 else 'are'} not used by it"
                                      if extra else ""))
        for name, value in [("rho", self.rho_kg_per_m3), ("diameter", self.diameter_m),
                            ("impact speed", self.impact_speed_m_per_s)]:
            if not (np.isfinite(value) and POSITIVE.test(np.asarray(value))):
                raise CalibrationError(f"{self.label}: {name} = {value!r}: must be a finite number > 0")
        for key, value in self.keys.items():
            bound = law.keys[key]
            if not np.isfinite(value) or bound.first_bad([value]) is not None:
                raise CalibrationError(f"{self.label}: {key} = {value!r}: must be {bound.text}")
        if not (np.isfinite(self.e_target) and 0.0 < self.e_target < 1.0):
            raise CalibrationError(f"{self.label}: e = {self.e_target!r}: the target restitution must satisfy "
                                   "0 < e < 1 (e = 1 needs no damping, e = 0 is not a rebound)")
        return self


@dataclass(frozen=True)
class Route:
    """One way to the calibrated value and what it really gives (reference rebound)."""

    name: str
    value: float
    available: bool
    pi: float
    e: float
    e_no_gravity: float


@dataclass(frozen=True)
class Calibration:
    """Result for one :class:`Material`; the first route is the recommended one."""

    material: dict
    model: str
    calibrated_key: str
    mass_kg: float
    gravity_m_per_s2: float
    h0_m: float
    routes: list
    value: float
    reachable: bool
    pi: float
    pi_column: str
    e_pair: float
    contact_time_s: float
    steps_per_contact: float
    dt_recommended_s: float
    dt_stability_limit_s: float
    expected_error: float
    overlap_max_over_radius: float
    e_liggghts: float = math.nan
    liggghts_status: str = "not run"
    liggghts_reason: str = ""
    liggghts_n_steps: int = 0
    flags: tuple = ()
    snippet: str = ""

    def as_dict(self):
        return asdict(self)


def _rows(law, materials, g):
    """The materials as plan-like rows (mass, radius, impact speed, the law's columns)."""
    rows = []
    for m in materials:
        row = {"rho": m.rho_kg_per_m3, "diameter": m.diameter_m, "impact_speed": m.impact_speed_m_per_s,
               "limit_force": m.limit_force, "h0": m.impact_speed_m_per_s ** 2 / (2.0 * g)}
        rows.append(row | {law.column_of(k): v for k, v in m.keys.items()})
    rows = pd.DataFrame(rows)
    rows["mass"] = sphere_mass_kg(rows["rho"].to_numpy(dtype=float), rows["diameter"].to_numpy(dtype=float))
    rows["radius"] = 0.5 * rows["diameter"]
    return rows


def _with_value(law, rows, values):
    """``rows`` with the calibrated key set to ``values``, derived; rows without a value (NaN) repeat an
    available one and are marked in the returned ``ok`` (None: no row has a value)."""
    ok = np.isfinite(values)
    if not ok.any():
        return None, ok
    trial = rows.assign(**{law.column_of(law.calibrated_key): np.where(ok, values, values[ok][0])})
    return law.derive(trial), ok


def calibrate(materials, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2, steps_per_contact=None, run_liggghts=True,
              binary=None, workdir=None):
    """Calibrate every material of one law (vectorised physics, one LIGGGHTS process); a list of :class:`Calibration`.

    ``steps_per_contact`` (default: the law's ``C / 1e-4``, rounded up to a power of two times 1 or 1.5) sets
    the recommended dt.
    """
    materials = [m.validate() for m in materials]
    models = {m.model for m in materials}
    if len(models) != 1:
        raise CalibrationError(f"one model per calibration, got {sorted(models)}")
    law = LAWS[models.pop()]
    g = float(gravity_m_per_s2)
    steps = default_steps_per_contact(law) if steps_per_contact is None else float(steps_per_contact)
    rows = _rows(law, materials, g)
    e_target = np.array([m.e_target for m in materials])
    routes = law.calibrate(rows, e_target, g)
    evaluated = {}
    nan = np.full(len(rows), np.nan)
    for name, (values, available) in routes.items():
        values = np.where(available, values, np.nan)
        derived, ok = _with_value(law, rows, values)
        if derived is None:
            evaluated[name] = (values, ok, None, nan, nan)
            continue
        e = np.where(ok, law.reference(derived, g).e, np.nan)
        e_ng = np.where(ok, law.reference(derived, 0.0).e, np.nan)
        evaluated[name] = (values, ok, derived, e, e_ng)
    best_values, best_ok, best, _, _ = next(iter(evaluated.values()))
    if best is None:  # nothing reachable: the other routes' rows (or the naive value) still give t_c and the rest
        best = next((d for _, _, d, _, _ in evaluated.values() if d is not None), None)
    if best is None:
        raise CalibrationError(f"no route of model {law.name} gives a value for any material")
    ref = law.reference(best, g)
    pair = law.derive(best.assign(mass=0.5 * best["mass"], radius=0.5 * best["radius"]))
    e_pair = law.reference(pair, 0.0).e
    t_c = best["t_contact"].to_numpy()
    safe = law.largest_stable_dt(best)
    results = []
    for k, mat in enumerate(materials):
        ok = bool(best_ok[k])
        res = Calibration(
            material=asdict(mat), model=law.name, calibrated_key=law.calibrated_key,
            mass_kg=float(best["mass"].iloc[k]), gravity_m_per_s2=g, h0_m=float(rows["h0"].iloc[k]),
            routes=[Route(name, float(v[k]), bool(o[k]), float(d[law.pi_column].iloc[k]) if o[k] else math.nan,
                          float(e[k]), float(e_ng[k])) for name, (v, o, d, e, e_ng) in evaluated.items()],
            value=float(best_values[k]), reachable=ok, pi=float(best[law.pi_column].iloc[k]) if ok else math.nan,
            pi_column=law.pi_column, e_pair=float(e_pair[k]) if ok else math.nan,
            contact_time_s=float(t_c[k]), steps_per_contact=steps, dt_recommended_s=float(t_c[k] / steps),
            dt_stability_limit_s=float(safe[k]), expected_error=float(law.expected_error(steps)),
            overlap_max_over_radius=float(ref.overlap_max_m[k] / best["radius"].iloc[k]) if ok else math.nan)
        results.append(replace(res, flags=tuple(_flags(res, law, bool(ref.leaves[k])))))
    if run_liggghts:
        results = _verify(results, law, g, binary, workdir)
    return [replace(res, snippet=snippet(res, law, row)) for res, (_, row) in zip(results, best.iterrows())]


def default_steps_per_contact(law, error_target=ERROR_TARGET):
    """Steps per contact for an expected error below ``error_target``: ``C / target`` rounded up to 2^k or 1.5 2^k."""
    need = law.steps_for_error(error_target)
    candidates = sorted(c * 2 ** k for k in range(3, 20) for c in (1, 1.5))
    return float(next(c for c in candidates if c >= need))


def _flags(res, law, leaves):
    mat = res.material
    flags = []
    if not res.reachable:
        flags.append(f"e = {mat['e_target']:g} cannot be reached at {mat['impact_speed_m_per_s']:g} m/s with gravity"
                     f"{' and limitForce on' if mat['limit_force'] else ''}: no {law.calibrated_key} of model "
                     f"{law.name} in its valid range gives it")
    elif not leaves:
        flags.append("the recommended value leaves the sphere stuck on the wall")
    for route in res.routes[1:]:
        if route.available is False:
            flags.append(f"{route.name}: no value (outside its range for this e)")
    if res.overlap_max_over_radius > OVERLAP_FLAG:
        flags.append(f"peak overlap {res.overlap_max_over_radius:.3g} radii > {OVERLAP_FLAG:g}: the material is soft "
                     "for this impact speed")
    if law.collapse_constant is not None and res.reachable and law.collapse_constant * res.pi > 1.0:
        flags.append(f"{res.pi_column} = {res.pi:.3g}: outside eq 11's range 0 <= Pi <= 1")
    if res.dt_recommended_s > res.dt_stability_limit_s:
        flags.append(f"recommended dt {res.dt_recommended_s:.3g} s is past the stability limit "
                     f"{res.dt_stability_limit_s:.3g} s")
    return flags


def _verify(results, law, g, binary, workdir):
    """``results`` with LIGGGHTS' e of the recommended value: one sphere on a primitive plane wall, all at once."""
    cases, where = [], []
    results = list(results)
    for k, res in enumerate(results):
        if not res.reachable:
            results[k] = replace(res, liggghts_status="not measured",
                                 liggghts_reason=f"no {law.calibrated_key} reaches the target")
            continue
        mat = res.material
        keys = dict(mat["keys"], **{law.calibrated_key: res.value})
        cases.append(SceneCase(model=law.name, keys=keys, rho_kg_per_m3=mat["rho_kg_per_m3"],
                               diameter_m=mat["diameter_m"], impact_speed_m_per_s=mat["impact_speed_m_per_s"],
                               gravity_m_per_s2=g, steps_per_contact=res.steps_per_contact,
                               limit_force=mat["limit_force"], kind=PRIMITIVE_WALL))
        where.append(k)
    for k, meas in zip(where, measure_restitution(cases, binary=binary, workdir=workdir)):
        results[k] = replace(results[k], e_liggghts=meas.e, liggghts_status=meas.status, liggghts_reason=meas.reason,
                             liggghts_n_steps=meas.n_steps)
    return results


def snippet(res, law, row):
    """LIGGGHTS lines for one calibration, ready to paste: a header, the law's lines, the time step."""
    if not res.reachable:
        return f"# no snippet: no {law.calibrated_key} gives this e (see the flags)"
    mat = res.material
    keys = ", ".join(f"{k} = {v!r}" for k, v in mat["keys"].items())
    lines = [
        f"# mastercurve calibrate --model {law.name}: {keys}; rho = {mat['rho_kg_per_m3']!r} kg/m^3, "
        f"D = {mat['diameter_m']!r} m; e = {mat['e_target']!r} at {mat['impact_speed_m_per_s']!r} m/s",
        f"# particle-wall contacts give e = {res.routes[0].e:.6g} (reference, gravity {res.gravity_m_per_s2:g} "
        f"m/s^2); two such particles meeting give e = {res.e_pair:.6g} (m* = m/2, R* = r/2, no gravity)",
        "# SI units; paste after 'units si' and 'create_box'",
    ]
    row = row.copy()
    row["e_target"] = mat["e_target"]
    lines += law.snippet(row)
    lines.append(f"timestep        {res.dt_recommended_s!r}  # t_c / {res.steps_per_contact:g}; expected |e error| "
                 f"{res.expected_error:.2g} ({law.scheme_error_coefficient:g}/N)")
    return "\n".join(lines)
