"""Array-in, array-out access to 3-D impacts in one LIGGGHTS process (a thin layer for tests and studies).

:func:`run_wall` builds the plan rows of the registry's ``oblique_wall`` scene
(:mod:`mastercurve.models.oblique`) with one normal law (``model hooke`` or
``hertz``) and ``tangential history`` (:mod:`mastercurve.models.tangential_history`)
for all cases, and runs them through the generic path
(:func:`mastercurve.io.batch.simulate_batch`: the scene skeleton
``oblique_wall.in`` with the laws' fragments, one segment, one process).
The start positions are returned as LIGGGHTS holds them, so that the NumPy
replica (:mod:`mastercurve.physics.verlet3d`) can start from the same doubles.

:func:`run_spheres` does the same with the ``oblique_spheres`` scene (two free
spheres, ``pair_style gran``, ``oblique_spheres.in``).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

import pandas as pd

from ..io.batch import simulate_batch
from ..models import scene_serving
from ..models.base import PAIR, PRIMITIVE_WALL
from ..models.oblique import pair_positions, positions
from ..physics.linear import sphere_mass_kg

WALL_SCENE = scene_serving(PRIMITIVE_WALL, tangential=True).name  # a sphere on a plane, with friction
PAIR_SCENE = scene_serving(PAIR, tangential=True).name  # two free spheres, with friction
TANGENTIAL = "history"  # the tangential model these runs are about (LIGGGHTS' tangential history)


class LawSpec(NamedTuple):
    """The deck's contact law: one for all cases of a run (SI units).

    ``youngs`` and ``poisson`` are those of the spheres' type, ``youngs_wall``,
    ``poisson_wall`` of the second type (the wall; unused by the sphere deck).
    """

    model: str
    youngs: float
    poisson: float
    youngs_wall: float
    poisson_wall: float
    restitution: float
    friction: float
    char_vel: float = 1.0
    tangential_damping: bool = True
    limit_force: bool = False
    kt_to_kn: bool = False


class Final(NamedTuple):
    """LIGGGHTS' final frame per sphere, in id order: arrays ``(n, 3)``."""

    v: np.ndarray
    omega: np.ndarray
    x: np.ndarray


def wall_rows(spec, diameter_m, density_kg_per_m3, z0_m, v0_m_per_s, omega0_rad_per_s, dt_s, n_steps):
    """Plan rows of the ``oblique_wall`` scene for the cases: one segment, one batch, the law of ``spec``."""
    d = np.asarray(diameter_m, dtype=float)
    n = d.size
    v0 = np.array(np.broadcast_to(v0_m_per_s, (n, 3)), dtype=float)
    w0 = np.array(np.broadcast_to(omega0_rad_per_s, (n, 3)), dtype=float)
    rho = np.broadcast_to(np.asarray(density_kg_per_m3, dtype=float), (n,))
    return pd.DataFrame({
        "case_id": np.arange(n), "scene": WALL_SCENE, "model": spec.model, "tangential": TANGENTIAL,
        "rho": rho, "diameter": d, "radius": 0.5 * d, "mass": sphere_mass_kg(rho, d),
        "limit_force": bool(spec.limit_force), "youngs_modulus": float(spec.youngs), "poisson_ratio": float(spec.poisson),
        "youngs_modulus_wall": float(spec.youngs_wall), "poisson_ratio_wall": float(spec.poisson_wall),
        "e_requested": float(spec.restitution), "characteristic_velocity": float(spec.char_vel),
        "friction": float(spec.friction), "tangential_damping": bool(spec.tangential_damping),
        "kt_to_kn": bool(spec.kt_to_kn), "z0": np.asarray(z0_m, dtype=float) * np.ones(n),
        "vx0": v0[:, 0], "vy0": v0[:, 1], "vz0": v0[:, 2], "wx0": w0[:, 0], "wy0": w0[:, 1], "wz0": w0[:, 2],
        "dt": float(dt_s), "n_steps": int(n_steps), "segment": 0, "sphere": np.arange(1, n + 1), "batch": 0})


def run_wall(spec, diameter_m, density_kg_per_m3, z0_m, v0_m_per_s, omega0_rad_per_s, dt_s, n_steps, workdir,
             binary=None):
    """Spheres on the plane ``z = 0``; returns ``(x0, Final)`` with the start positions ``(n, 3)`` used.

    ``diameter_m``, ``density_kg_per_m3``, ``z0_m``: shape ``(n,)``; ``v0``, ``omega0``: ``(n, 3)``.
    """
    rows = wall_rows(spec, diameter_m, density_kg_per_m3, z0_m, v0_m_per_s, omega0_rad_per_s, dt_s, n_steps)
    states = simulate_batch(rows, workdir, binary=binary, label="impact3d").set_index("case_id").loc[rows["case_id"]]
    return positions(rows), Final(v=states[["vx", "vy", "vz"]].to_numpy(),
                                  omega=states[["omegax", "omegay", "omegaz"]].to_numpy(),
                                  x=states[["x", "y", "z"]].to_numpy())


def sphere_rows(spec, diameter_i, density_i, diameter_j, density_j, xrel_j_m, v0_i, w0_i, v0_j, w0_j, dt_s, n_steps):
    """Plan rows of the ``oblique_spheres`` scene: both spheres of the sphere type's material (``spec.youngs``,
    ``spec.poisson``), one segment, one batch."""
    di, dj = (np.asarray(a, dtype=float) for a in (diameter_i, diameter_j))
    n = di.size
    di, dj = np.broadcast_to(di, (n,)), np.broadcast_to(dj, (n,))
    rho_i, rho_j = (np.broadcast_to(np.asarray(a, dtype=float), (n,)) for a in (density_i, density_j))
    mi, mj = sphere_mass_kg(rho_i, di), sphere_mass_kg(rho_j, dj)
    xrel = np.array(np.broadcast_to(xrel_j_m, (n, 3)), dtype=float)
    vecs = {name: np.array(np.broadcast_to(a, (n, 3)), dtype=float)
            for name, a in (("v0_i", v0_i), ("w0_i", w0_i), ("v0_j", v0_j), ("w0_j", w0_j))}
    rows = pd.DataFrame({
        "case_id": np.arange(n), "scene": PAIR_SCENE, "model": spec.model, "tangential": TANGENTIAL,
        "radius_i": 0.5 * di, "radius_j": 0.5 * dj, "rho_i": rho_i, "rho_j": rho_j, "mass_i": mi, "mass_j": mj,
        "mass": mi * mj / (mi + mj), "radius": 0.25 * di * dj / (0.5 * di + 0.5 * dj), "rho": rho_i,
        "limit_force": bool(spec.limit_force), "youngs_modulus": float(spec.youngs),
        "poisson_ratio": float(spec.poisson), "youngs_modulus_wall": float(spec.youngs),
        "poisson_ratio_wall": float(spec.poisson), "e_requested": float(spec.restitution),
        "characteristic_velocity": float(spec.char_vel), "friction": float(spec.friction),
        "tangential_damping": bool(spec.tangential_damping), "kt_to_kn": bool(spec.kt_to_kn),
        "xrel_x": xrel[:, 0], "xrel_y": xrel[:, 1], "xrel_z": xrel[:, 2],
        "dt": float(dt_s), "n_steps": int(n_steps), "segment": 0, "sphere": np.arange(1, n + 1), "batch": 0})
    for name, vec in vecs.items():
        prefix, which = name[0], name[-1]
        for k, a in enumerate("xyz"):
            rows[f"{prefix}{a}0_{which}"] = vec[:, k]
    return rows


def run_spheres(spec, diameter_i, density_i, diameter_j, density_j, xrel_j_m, v0_i, w0_i, v0_j, w0_j, dt_s, n_steps,
                workdir, binary=None):
    """Pairs of spheres: ``i`` at ``(offset_k, 0, 0)``, ``j`` at ``i + xrel_j``.

    Returns ``(x0_i, x0_j, Final_i, Final_j)``; all arrays per case, ``(n, 3)``.
    """
    rows = sphere_rows(spec, diameter_i, density_i, diameter_j, density_j, xrel_j_m, v0_i, w0_i, v0_j, w0_j, dt_s,
                       n_steps)
    st = simulate_batch(rows, workdir, binary=binary, label="impact3d").set_index("case_id").loc[rows["case_id"]]
    x0_i, x0_j = pair_positions(rows)
    finals = [Final(v=st[[f"v{a}_{w}" for a in "xyz"]].to_numpy(), omega=st[[f"omega{a}_{w}" for a in "xyz"]].to_numpy(),
                    x=st[[f"{a}_{w}" for a in "xyz"]].to_numpy()) for w in ("i", "j")]
    return x0_i, x0_j, finals[0], finals[1]
