"""From a validated config to the plan: one row per case, grouped into segments and batches.

A *case* is one sphere dropped once.  A *segment* is a set of cases that one
LIGGGHTS run section simulates together: the same time step, run length and
scene, each sphere its own atom type carrying its own stiffness and damping
and its own diameter and density, spaced so that no two ever meet.  A *batch* is one LIGGGHTS process (one Snakemake job)
running several segments separated by ``clear``.

Plan columns (SI units): ``case_id, group, scene, kappa, rho, diameter, eta,
Pi, h0, gravity, limit_force, mass, radius, t_contact, dt, steps_per_contact,
impact_speed, z0, vz0, t_run, n_steps, segment, sphere, batch``.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pandas as pd

from .physics.linear import (Rebound, contact_time_s, eta_from_pi, exact_rebound, impact_speed_m_per_s,
                             pi_group, sphere_mass_kg)
from .physics.stability import is_stable, largest_stable_dt_s
from .plan_hertz import HERTZ_COLUMNS, HERTZ_MODELS, derive_hertz, hertz_group_rows, hertz_segment_key

SCENES = ("contact", "full_drop")
MODELS = ("hooke_stiffness",) + HERTZ_MODELS  # a group's `model` (default hooke_stiffness)
MIN_STEPS_PER_CONTACT = 8  # below this the rebound is not resolved (and may be unstable)
# Smallest steps per contact keeping max |e_liggghts - e_exact| <= 1e-4 over the paper grid
# (precision study, README "Choosing the time step"): the error is about 0.58 / N.
DEFAULT_STEPS_PER_CONTACT = 6144
MAX_SPHERES_PER_SEGMENT = 64  # peratomtypepair tables grow as (spheres + 1)^2
DT_BIN_RATIO = 1.25  # cases whose dt differ by less than this share a segment (at the smaller dt)
RUN_MARGIN = 0.02  # run past the exact contact end by this fraction of it, plus a few steps
RUN_EXTRA_STEPS = 4
# Cost model used to balance batches (seconds): per sphere-step and per segment.
COST_PER_SPHERE_STEP_S = 1e-7
COST_PER_SEGMENT_S = 2e-3


class ConfigError(ValueError):
    """A config value the planner refuses; the message names the key and what is valid."""


def expand_values(spec, key):
    """Values of one parameter: a number, a list, or ``{start, stop, num, spacing}``.

    ``spacing`` is ``linear`` (default) or ``log``.  Ranges must be non-empty
    and increasing; the message names ``key``.
    """
    if isinstance(spec, dict):
        start, stop, num = spec["start"], spec["stop"], spec["num"]
        spacing = spec.get("spacing", "linear")
        if num < 1:
            raise ConfigError(f"{key}.num = {num}: a range needs at least 1 value")
        if num > 1 and not stop > start:
            raise ConfigError(f"{key}: start = {start}, stop = {stop}: a range must increase (stop > start)")
        if spacing == "log":
            if start <= 0:
                raise ConfigError(f"{key}.start = {start}: a log range needs start > 0")
            return np.geomspace(start, stop, num)
        return np.linspace(start, stop, num)
    if isinstance(spec, list):
        if not spec:
            raise ConfigError(f"{key} = []: give at least one value")
        return np.asarray(spec, dtype=float)
    return np.asarray([spec], dtype=float)


def _group_rows(group, index, defaults):
    """Cartesian product of one config group, as a list of dicts."""
    name = group.get("name", f"group{index}")
    where = f"groups[{index}] ({name})"
    model = group.get("model", "hooke_stiffness")
    if model in HERTZ_MODELS:
        return hertz_group_rows(dict(group, name=name), where, defaults, expand_values, ConfigError)
    if model != "hooke_stiffness":
        raise ConfigError(f"{where}.model = {model!r}: valid are {list(MODELS)}")
    values = {k: expand_values(group[k], f"{where}.{k}") for k in ("kappa", "rho", "diameter")}
    damping_keys = [k for k in ("eta", "Pi") if k in group]
    if len(damping_keys) != 1:
        raise ConfigError(f"{where}: give the damping as exactly one of 'eta' (N s/m) or 'Pi', got {damping_keys}")
    damping_key = damping_keys[0]
    damping = expand_values(group[damping_key], f"{where}.{damping_key}")
    for key, arr in list(values.items()) + [(damping_key, damping)]:
        bad = arr[~(arr > 0)] if key in ("kappa", "rho", "diameter") else arr[~(arr >= 0)]
        if bad.size:
            valid = "> 0" if key in ("kappa", "rho", "diameter") else ">= 0"
            raise ConfigError(f"{where}.{key} = {float(bad[0])!r}: must be {valid}")
    h0s = expand_values(group.get("h0", defaults["h0"]), f"{where}.h0")
    if not (h0s > 0).all():
        raise ConfigError(f"{where}.h0 = {float(h0s[~(h0s > 0)][0])!r}: the drop height must be > 0 m")
    timestep = group.get("timestep", defaults["timestep"])
    limit_force = bool(group.get("limit_force", defaults["limit_force"]))
    scenes = ("contact", "full_drop") if group.get("full_drop", False) else ("contact",)
    rows = []
    for h0, scene, kappa, rho, diameter, d in itertools.product(h0s, scenes, values["kappa"], values["rho"],
                                                                values["diameter"], damping):
        rows.append(dict(group=name, scene=scene, model=model, kappa=kappa, rho=rho, diameter=diameter,
                         damping_key=damping_key, damping=d, h0=h0, limit_force=limit_force,
                         steps_per_contact_requested=timestep.get("steps_per_contact", np.nan),
                         dt_requested=timestep.get("dt_s", np.nan), where=where))
    return rows


def _refuse_unstable(cases):
    """Refuse time steps that resolve the contact too coarsely or are unstable."""
    coarse = (cases["steps_per_contact"] < MIN_STEPS_PER_CONTACT).to_numpy()
    m, kappa, eta, dt = (cases[c].to_numpy() for c in ("mass", "kappa", "eta", "dt"))
    unstable = ~is_stable(m, kappa, eta, dt)
    bad = np.flatnonzero(coarse | unstable)
    if bad.size:
        first = cases.iloc[bad[0]]
        safe_dt = float(largest_stable_dt_s(m[bad[0]], kappa[bad[0]], eta[bad[0]]))
        largest = min(first["t_contact"] / MIN_STEPS_PER_CONTACT, safe_dt)
        raise ConfigError(
            f"{bad.size} case(s) have a time step too large; first: {first['where']} kappa={first['kappa']:g} "
            f"rho={first['rho']:g} diameter={first['diameter']:g} eta={first['eta']:g}: dt = {first['dt']:.3g} s "
            f"gives {first['steps_per_contact']:.3g} steps per contact (minimum {MIN_STEPS_PER_CONTACT}) and the "
            f"stability limit is dt < {safe_dt:.3g} s; largest safe dt = {largest:.3g} s")


def _segments(cases, dt_bin_ratio):
    """Group cases into segments; return ``(segment, sphere, dt, n_steps)`` per case.

    A segment shares its scene, h0, contact law switches, time step and run
    length; its spheres may differ in material and damping (each has its own
    atom type and its own diameter and density).  Within a scene, cases are
    binned by time step: a bin takes every case whose own ``dt`` lies within
    ``dt_bin_ratio`` of the bin's largest, and runs them all at the bin's
    smallest ``dt`` (so no case gets fewer steps per contact than asked for;
    ``dt_bin_ratio = 1`` keeps each case's own dt).  Bins are then sorted by
    run length and cut into segments of ``MAX_SPHERES_PER_SEGMENT``, so that
    short contacts do not run as long as the longest.

    A full drop gets a segment of its own: its run ends at its own apex, and a
    sphere of a shared segment could fall back onto the wall before the
    highest bouncer reaches its apex.
    """
    n = len(cases)
    own_dt = cases["dt"].to_numpy()
    t_run = cases["t_run"].to_numpy()
    solo = np.where(cases["scene"] == "full_drop", cases["case_id"], -1)
    key = ([cases[c] for c in ("scene", "h0", "limit_force")] + [pd.Series(solo, index=cases.index)]
           + [hertz_segment_key(cases)])
    segment = np.empty(n, dtype=np.int64)
    sphere = np.empty(n, dtype=np.int64)
    dt = np.empty(n)
    n_steps = np.empty(n, dtype=np.int64)
    next_segment = 0
    for _, idx in cases.groupby(key, sort=False).indices.items():
        idx = idx[np.argsort(-own_dt[idx], kind="stable")]
        start = 0
        while start < idx.size:
            stop = start + int(np.searchsorted(-own_dt[idx[start:]], -own_dt[idx[start]] / dt_bin_ratio,
                                                side="right"))
            members = idx[start:stop]
            dt_bin = own_dt[members].min()
            steps = np.ceil(t_run[members] / dt_bin).astype(np.int64) + RUN_EXTRA_STEPS
            members, steps = members[np.argsort(-steps, kind="stable")], np.sort(steps)[::-1]
            for first in range(0, members.size, MAX_SPHERES_PER_SEGMENT):
                chunk = members[first:first + MAX_SPHERES_PER_SEGMENT]
                segment[chunk] = next_segment
                sphere[chunk] = np.arange(1, chunk.size + 1)
                dt[chunk] = dt_bin
                n_steps[chunk] = steps[first]  # the longest of the chunk
                next_segment += 1
            start = stop
    return segment, sphere, dt, n_steps


def _batches(cases, batch_size, min_batches):
    """Longest-processing-time packing of segments into batches (deterministic)."""
    seg = cases.groupby("segment").agg(n=("case_id", "size"), n_steps=("n_steps", "max"))
    cost = seg["n"] * seg["n_steps"] * COST_PER_SPHERE_STEP_S + COST_PER_SEGMENT_S
    n_batches = max(int(min_batches), math.ceil(len(cases) / batch_size))
    n_batches = min(n_batches, len(seg))
    load = np.zeros(n_batches)
    batch_of = {}
    for s in cost.sort_values(ascending=False, kind="stable").index:
        b = int(np.argmin(load))
        batch_of[s] = b
        load[b] += cost[s]
    return cases["segment"].map(batch_of).to_numpy()


def _exact_by_criterion(cases, gravity):
    """Exact rebound of each case with its own contact-end criterion (``limit_force``)."""
    lf = cases["limit_force"].to_numpy(dtype=bool)
    fields = {}
    for flag in (False, True):
        part = cases[lf == flag]
        r = exact_rebound(part["mass"], part["kappa"], part["eta"], part["impact_speed"], gravity, limit_force=flag)
        for name, values in r._asdict().items():
            fields.setdefault(name, np.empty(len(cases), dtype=values.dtype))[lf == flag] = values
    return Rebound(**fields)


def plan_cases(config):
    """The plan of a validated config, as a DataFrame with one row per case.

    Raises
    ------
    ConfigError
        For values the schema cannot judge (reversed ranges, time steps that
        are too coarse or unstable), naming the key and the valid range.
    """
    gravity = float(config.get("gravity", 9.81))
    defaults = dict(h0=config.get("h0", 1.0),
                    timestep=config.get("timestep", {"steps_per_contact": DEFAULT_STEPS_PER_CONTACT}),
                    limit_force=config.get("limit_force", False))
    rows = [r for i, g in enumerate(config["groups"]) for r in _group_rows(g, i, defaults)]
    if not rows:
        raise ConfigError("groups: the config defines no cases")
    all_rows = pd.DataFrame(rows)
    linear = (all_rows["model"] == "hooke_stiffness").to_numpy()
    parts = []
    if linear.any():
        parts.append(_derive_linear(all_rows[linear].drop(columns=[c for c in HERTZ_COLUMNS if c in all_rows
                                                                    and c != "model"]), gravity))
    if (~linear).any():
        hertz, t_end = derive_hertz(all_rows[~linear], gravity, ConfigError, MIN_STEPS_PER_CONTACT)
        hertz["t_run"] = t_end * (1.0 + RUN_MARGIN)
        parts.append(hertz)
    cases = pd.concat(parts).sort_index(kind="stable").reset_index(drop=True)
    for column in HERTZ_COLUMNS:
        if column not in cases:
            cases[column] = np.nan
    cases["case_id"] = np.arange(len(cases), dtype=np.int64)
    cases["segment"], cases["sphere"], cases["dt"], cases["n_steps"] = _segments(
        cases, float(config.get("dt_bin_ratio", DT_BIN_RATIO)))
    cases["steps_per_contact"] = cases["t_contact"] / cases["dt"]
    cases["batch"] = _batches(cases, int(config.get("batch_size", 2000)), int(config.get("min_batches", 2)))
    columns = ["case_id", "group", "scene", "kappa", "rho", "diameter", "eta", "Pi", "h0", "gravity",
               "limit_force", "mass", "radius", "t_contact", "dt", "steps_per_contact", "impact_speed", "z0",
               "vz0", "t_run", "n_steps", "segment", "sphere", "batch"] + HERTZ_COLUMNS
    return cases[columns]


def _derive_linear(cases, gravity):
    """Derived columns of the linear (``hooke_stiffness``) rows: eta and Pi, dt, start state and run length."""
    cases = cases.copy()
    cases["gravity"] = gravity
    cases["mass"] = sphere_mass_kg(cases["rho"].to_numpy(), cases["diameter"].to_numpy())
    cases["radius"] = 0.5 * cases["diameter"]
    by_pi = cases["damping_key"] == "Pi"
    eta_of_pi = eta_from_pi(cases["damping"], cases["rho"], cases["kappa"], cases["diameter"])
    cases["eta"] = np.where(by_pi, eta_of_pi, cases["damping"])
    cases["Pi"] = np.where(by_pi, cases["damping"], pi_group(cases["eta"], cases["rho"], cases["kappa"],
                                                             cases["diameter"]))
    cases["t_contact"] = contact_time_s(cases["mass"], cases["kappa"])
    fixed_dt = cases["dt_requested"].notna()
    cases["dt"] = np.where(fixed_dt, cases["dt_requested"], cases["t_contact"] / cases["steps_per_contact_requested"])
    cases["steps_per_contact"] = cases["t_contact"] / cases["dt"]
    _refuse_unstable(cases)

    cases["impact_speed"] = impact_speed_m_per_s(cases["h0"], gravity)
    exact = _exact_by_criterion(cases, gravity)
    contact_run = np.where(exact.leaves, exact.t_separation_s, cases["t_contact"]) * (1.0 + RUN_MARGIN)
    full = (cases["scene"] == "full_drop").to_numpy()
    t_fall = np.sqrt(2.0 * cases["h0"] / gravity)
    t_rise = exact.e * cases["impact_speed"] / gravity  # to the apex of the rebound
    cases["z0"] = np.where(full, cases["radius"] + cases["h0"], cases["radius"])
    cases["vz0"] = np.where(full, 0.0, -cases["impact_speed"])
    cases["t_run"] = np.where(full, t_fall + contact_run + np.where(exact.leaves, t_rise, 0.0), contact_run)
    return cases


def batch_names(plan):
    """Snakemake wildcard values for the batches of a plan: ``b000``, ``b001``, ..."""
    return [batch_name(b) for b in sorted(plan["batch"].unique())]


def batch_name(batch_index):
    """Name of batch ``batch_index`` as used in paths."""
    return f"b{int(batch_index):03d}"
