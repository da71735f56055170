"""From a validated config to the plan: one row per case, grouped into segments and batches.

A *case* is one sphere dropped once.  A *segment* is a set of cases that one
LIGGGHTS run section simulates together: the same sphere material, time step
and scene, each sphere its own atom type carrying its own damping, spaced so
that no two ever meet.  A *batch* is one LIGGGHTS process (one Snakemake job)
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

from .physics.linear import (contact_time_s, eta_from_pi, exact_rebound, impact_speed_m_per_s, pi_group,
                             sphere_mass_kg)
from .physics.stability import largest_stable_dt_s

SCENES = ("contact", "full_drop")
MIN_STEPS_PER_CONTACT = 8  # below this the rebound is not resolved (and may be unstable)
DEFAULT_STEPS_PER_CONTACT = 4096  # as config/config.yaml's timestep; used when a config gives none
MAX_SPHERES_PER_SEGMENT = 64  # peratomtypepair tables grow as (spheres + 1)^2
RUN_MARGIN = 0.1  # run past the exact contact end by this fraction of it, plus a few steps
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
    h0 = float(group.get("h0", defaults["h0"]))
    if not h0 > 0:
        raise ConfigError(f"{where}.h0 = {h0!r}: the drop height must be > 0 m")
    timestep = group.get("timestep", defaults["timestep"])
    limit_force = bool(group.get("limit_force", defaults["limit_force"]))
    scenes = ("contact", "full_drop") if group.get("full_drop", False) else ("contact",)
    rows = []
    for scene, kappa, rho, diameter, d in itertools.product(scenes, values["kappa"], values["rho"],
                                                            values["diameter"], damping):
        rows.append(dict(group=name, scene=scene, kappa=kappa, rho=rho, diameter=diameter,
                         damping_key=damping_key, damping=d, h0=h0, limit_force=limit_force,
                         steps_per_contact_requested=timestep.get("steps_per_contact", np.nan),
                         dt_requested=timestep.get("dt_s", np.nan), where=where))
    return rows


def _refuse_unstable(cases):
    """Refuse time steps that resolve the contact too coarsely or are unstable."""
    coarse = cases["steps_per_contact"] < MIN_STEPS_PER_CONTACT
    safe_dt = largest_stable_dt_s(cases["mass"].to_numpy(), cases["kappa"].to_numpy(), cases["eta"].to_numpy())
    unstable = cases["dt"].to_numpy() > safe_dt
    bad = coarse.to_numpy() | unstable
    if bad.any():
        first = cases[bad].iloc[0]
        largest = min(first["t_contact"] / MIN_STEPS_PER_CONTACT, safe_dt[np.flatnonzero(bad)[0]])
        raise ConfigError(
            f"{int(bad.sum())} case(s) have a time step too large; first: {first['where']} kappa={first['kappa']:g} "
            f"rho={first['rho']:g} diameter={first['diameter']:g} eta={first['eta']:g}: dt = {first['dt']:.3g} s "
            f"gives {first['steps_per_contact']:.3g} steps per contact (minimum {MIN_STEPS_PER_CONTACT}) and the "
            f"stability limit is dt < {safe_dt[np.flatnonzero(bad)[0]]:.3g} s; largest safe dt = {largest:.3g} s")


def _segments(cases):
    """Assign segment and sphere (1-based atom type) numbers; one segment shares dt and n_steps.

    A full drop gets a segment of its own: its run ends at its own apex, and a
    sphere of a shared segment could fall back onto the wall before the
    highest bouncer reaches its apex.
    """
    solo = np.where(cases["scene"] == "full_drop", cases["case_id"], -1)
    key = [cases[c] for c in ("scene", "kappa", "rho", "diameter", "h0", "limit_force", "dt")] + [pd.Series(solo)]
    segment = np.empty(len(cases), dtype=np.int64)
    sphere = np.empty(len(cases), dtype=np.int64)
    next_segment = 0
    for _, idx in cases.groupby(key, sort=False).indices.items():
        for start in range(0, len(idx), MAX_SPHERES_PER_SEGMENT):
            chunk = idx[start:start + MAX_SPHERES_PER_SEGMENT]
            segment[chunk] = next_segment
            sphere[chunk] = np.arange(1, len(chunk) + 1)
            next_segment += 1
    return segment, sphere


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
    cases = pd.DataFrame(rows)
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
    exact = exact_rebound(cases["mass"], cases["kappa"], cases["eta"], cases["impact_speed"], gravity)
    contact_run = np.where(exact.leaves, exact.t_end_s, cases["t_contact"]) * (1.0 + RUN_MARGIN)
    full = (cases["scene"] == "full_drop").to_numpy()
    t_fall = np.sqrt(2.0 * cases["h0"] / gravity)
    t_rise = exact.e * cases["impact_speed"] / gravity  # to the apex of the rebound
    cases["z0"] = np.where(full, cases["radius"] + cases["h0"], cases["radius"])
    cases["vz0"] = np.where(full, 0.0, -cases["impact_speed"])
    cases["t_run"] = np.where(full, t_fall + contact_run + np.where(exact.leaves, t_rise, 0.0), contact_run)
    steps_one = np.ceil(cases["t_run"] / cases["dt"]).astype(np.int64) + RUN_EXTRA_STEPS
    cases["case_id"] = np.arange(len(cases), dtype=np.int64)
    cases["segment"], cases["sphere"] = _segments(cases)
    cases["n_steps"] = pd.Series(steps_one).groupby(cases["segment"]).transform("max").to_numpy()
    cases["batch"] = _batches(cases, int(config.get("batch_size", 2000)), int(config.get("min_batches", 2)))
    columns = ["case_id", "group", "scene", "kappa", "rho", "diameter", "eta", "Pi", "h0", "gravity",
               "limit_force", "mass", "radius", "t_contact", "dt", "steps_per_contact", "impact_speed", "z0",
               "vz0", "t_run", "n_steps", "segment", "sphere", "batch"]
    return cases[columns]


def batch_names(plan):
    """Snakemake wildcard values for the batches of a plan: ``b000``, ``b001``, ..."""
    return [batch_name(b) for b in sorted(plan["batch"].unique())]


def batch_name(batch_index):
    """Name of batch ``batch_index`` as used in paths."""
    return f"b{int(batch_index):03d}"
