"""Array-in, array-out access to 3-D impacts in one LIGGGHTS process (a thin shim for tests and studies).

:func:`run_wall` builds the plan rows of the registry's ``oblique_wall`` scene
(:mod:`mastercurve.models.oblique`) with one normal law (``model hooke`` or
``hertz``) and ``tangential history`` (:mod:`mastercurve.models.tangential_history`)
for all cases, and runs them through the generic path
(:func:`mastercurve.io.batch.simulate_batch`: the scene skeleton
``oblique_wall.in`` with the laws' fragments, one segment, one process).
The start positions are returned as LIGGGHTS holds them, so that the NumPy
replica (:mod:`mastercurve.physics.verlet3d`) can start from the same doubles.

:func:`run_spheres` (two free spheres, ``impact3d_spheres.in``) still renders
its own deck: the two-sphere scene is not in the registry yet.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import NamedTuple

import numpy as np

import pandas as pd

from ..models.oblique import positions
from ..physics.linear import sphere_mass_kg
from .batch import simulate_batch
from .deck import TEMPLATE_DIR, FileName, Table, read_template, render
from .dump import read_last_frame
from .runner import run_liggghts

SPHERES_TEMPLATE = "impact3d_spheres.in"
PLACE_TEMPLATE = "place_spheres3d.in"
SPACING_PER_DIAMETER = 8.0  # case centres this many (largest) diameters apart along x
DUMP_COLUMNS = ("vx", "vy", "vz", "omegax", "omegay", "omegaz", "x", "y", "z")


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


def _values(spec, diameters, densities, x0, v0, w0, dt, n_steps, box, dump):
    return {
        "n_spheres": int(len(diameters)), "diameters": Table(diameters), "densities": Table(densities),
        "x0s": Table(x0[:, 0]), "y0s": Table(x0[:, 1]), "z0s": Table(x0[:, 2]),
        "vx0s": Table(v0[:, 0]), "vy0s": Table(v0[:, 1]), "vz0s": Table(v0[:, 2]),
        "wx0s": Table(w0[:, 0]), "wy0s": Table(w0[:, 1]), "wz0s": Table(w0[:, 2]),
        "youngs_moduli": Table([spec.youngs, spec.youngs_wall]),
        "poisson_ratios": Table([spec.poisson, spec.poisson_wall]),
        "restitution": float(spec.restitution), "friction": float(spec.friction), "char_vel": float(spec.char_vel),
        "use_hertz": int(spec.model == "hertz"), "tangential_damping": bool(spec.tangential_damping),
        "limit_force": bool(spec.limit_force), "kt_to_kn": bool(spec.kt_to_kn),
        "dt": float(dt), "n_steps": int(n_steps), "box_xlo": float(box[0]), "box_xhi": float(box[1]),
        "box_y": float(box[2]), "box_zhi": float(box[3]), "skin": float(box[4]), "dump_file": FileName(dump),
    }


def _run(template, spec, diameters, densities, x0, v0, w0, dt, n_steps, workdir, binary):
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    d_max = float(np.max(diameters))
    extent = np.max(np.abs(x0), axis=0)
    box = (-2.0 * d_max, extent[0] + 2.0 * d_max, extent[1] + 4.0 * d_max, extent[2] + 4.0 * d_max, 0.5 * d_max)
    deck = workdir / "impact3d.in"
    deck.write_text(render(read_template(template), _values(spec, diameters, densities, x0, v0, w0, dt, n_steps,
                                                            box, "final.dump")))
    shutil.copy(Path(TEMPLATE_DIR) / PLACE_TEMPLATE, workdir / PLACE_TEMPLATE)
    run_liggghts(deck, workdir, workdir / "liggghts.log", binary=binary, label="impact3d")
    frame = read_last_frame(workdir / "final.dump", required=DUMP_COLUMNS, n_atoms=len(diameters))
    c = frame.columns
    return Final(v=np.column_stack([c["vx"], c["vy"], c["vz"]]),
                 omega=np.column_stack([c["omegax"], c["omegay"], c["omegaz"]]),
                 x=np.column_stack([c["x"], c["y"], c["z"]]))


def case_offsets(n, diameter_max):
    """x offsets of the cases: ``k * SPACING_PER_DIAMETER * d_max`` (k = 0 .. n-1)."""
    return np.arange(n) * (SPACING_PER_DIAMETER * float(diameter_max))


def wall_rows(spec, diameter_m, density_kg_per_m3, z0_m, v0_m_per_s, omega0_rad_per_s, dt_s, n_steps):
    """Plan rows of the ``oblique_wall`` scene for the cases: one segment, one batch, the law of ``spec``."""
    d = np.asarray(diameter_m, dtype=float)
    n = d.size
    v0 = np.array(np.broadcast_to(v0_m_per_s, (n, 3)), dtype=float)
    w0 = np.array(np.broadcast_to(omega0_rad_per_s, (n, 3)), dtype=float)
    rho = np.broadcast_to(np.asarray(density_kg_per_m3, dtype=float), (n,))
    return pd.DataFrame({
        "case_id": np.arange(n), "scene": "oblique_wall", "model": spec.model, "tangential": "history",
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


def run_spheres(spec, diameter_i, density_i, diameter_j, density_j, xrel_j_m, v0_i, w0_i, v0_j, w0_j, dt_s, n_steps,
                workdir, binary=None):
    """Pairs of spheres: ``i`` at ``(offset_k, 0, 0)``, ``j`` at ``i + xrel_j``.

    Returns ``(x0_i, x0_j, Final_i, Final_j)``; all arrays per case, ``(n, 3)``.
    """
    di, dj = (np.asarray(a, dtype=float) for a in (diameter_i, diameter_j))
    n = di.size
    x0_i = np.zeros((n, 3))
    x0_i[:, 0] = case_offsets(n, max(di.max(), dj.max()) * 2.0)
    x0_j = x0_i + np.asarray(xrel_j_m, dtype=float)
    inter = lambda a, b: np.stack([np.broadcast_to(a, b.shape) if np.ndim(a) == 0 else np.asarray(a, float),
                                   b], axis=1).reshape((-1,) + b.shape[1:])
    diam = inter(di, dj)
    rho = inter(np.broadcast_to(np.asarray(density_i, float), (n,)), np.broadcast_to(np.asarray(density_j, float),
                                                                                      (n,)))
    x0 = inter(x0_i, x0_j)
    v0 = inter(np.broadcast_to(v0_i, (n, 3)).astype(float), np.broadcast_to(v0_j, (n, 3)).astype(float))
    w0 = inter(np.broadcast_to(w0_i, (n, 3)).astype(float), np.broadcast_to(w0_j, (n, 3)).astype(float))
    final = _run(SPHERES_TEMPLATE, spec, diam, rho, x0, v0, w0, dt_s, n_steps, workdir, binary)
    fi = Final(final.v[0::2], final.omega[0::2], final.x[0::2])
    fj = Final(final.v[1::2], final.omega[1::2], final.x[1::2])
    return x0_i, x0_j, fi, fj
