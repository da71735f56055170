"""Oblique impacts: a sphere on a rigid plane (scene ``oblique_wall``) and two free spheres (``oblique_spheres``).

The deck skeleton is ``liggghts_templates/oblique_wall.in``: spheres in a row
along x, far apart, each its own atom type (its own contact parameters with the
wall, the last type), above the primitive plane ``zplane 0.0`` of
``fix wall/gran model <normal> tangential <tangential>``; the normal law's
fragment (``contact_*.in``, frictionless) and then the tangential law's
(``contact_tangential_*.in``, whose ``fix friction`` replaces the normal
fragment's by its ID) are included.  No gravity.  Only the final frame
is dumped: ``id type vx vy vz omegax omegay omegaz x y z`` at 17 digits.

Start state (plan columns): the sphere's centre ``x0, y0, z0`` (``x0`` from
its place in the segment, :func:`positions`), velocity ``vx0, vy0, vz0`` and
spin ``wx0, wy0, wz0``.  A case given as ``normal_speed`` ``v_n0``,
``tangential_speed`` ``v_t0`` and ``spin`` ``omega_0`` (Chung & Ooi's tests)
starts with ``v = (v_t0, 0, -v_n0)`` and ``omega = (0, omega_0, 0)``, so that
the contact point slips at ``u_0 = v_t0 - R omega_0`` along ``+x``
(:mod:`mastercurve.physics.sliding`, eq 1), half a step above the plane: the
contact starts inside the first step, after LIGGGHTS' ``setup`` (a contact that
exists at ``setup`` gets one tangential dashpot half-kick, ``docs/friction3d.md``).
The run lasts ``RUN_FACTOR`` contact times (the normal law's ``t_contact`` at
the normal speed).

Observables of a final state (:func:`observables`): ``e_n = v_z' / v_n0``,
``e_t = v_x' / v_x0``, the rebound spin ``omega_y'``, the rebound angle of the
contact point ``arctan(u' / v_z')`` (deg, ``u' = v_x' - R omega_y'``) and of the
centre, and Chung & Ooi's normalised test-5/6 axes.  The theory
(:func:`theory`) is the rigid-body limit of :func:`mastercurve.physics.sliding.rigid_rebound`
with the run's own ``e_n``.  The replica (:func:`replica`) is
:func:`mastercurve.physics.verlet3d.wall_impact`, bit for bit.

``oblique_spheres`` (``liggghts_templates/oblique_spheres.in``, ``pair_style
gran``): case k is sphere i of atom type k and sphere j of the last type (the
*partner* type, in the place of the wall), so the contact (k, last) carries
case k's parameters in the laws' tables exactly as a sphere against a wall does
and the normal and tangential fragments serve both scenes unchanged (the j
spheres of a segment share the partner material: ``youngs_modulus_wall``,
``poisson_ratio_wall``; each has its own diameter, density and start state).
Its start state is given per case (``xrel_x, xrel_y, xrel_z``: j relative to i;
``v*0_i``, ``w*0_i``, ``v*0_j``, ``w*0_j``); the state has every dump column of
both spheres (``vx_i ... z_j``); the replica is
:func:`mastercurve.physics.verlet3d.sphere_impact`, bit for bit; the observables
are the relative ``e_n`` (along the start line of centres) and ``e_t``, and in
the pair's contact frame (:func:`pair_frame`) sphere i's spin, tangential
velocity, contact-point rebound angle and Chung & Ooi's normalised axes; the
theory (:func:`pair_theory`) is the rigid two-sphere limit
(:func:`mastercurve.physics.sliding.rigid_pair_rebound`) at the run's own ``e_n``.

Time series (both scenes; Chung & Ooi's tests 1 and 2): with a plan column
``series_every`` > 0 the segment also dumps ``id type x y z fx fy fz`` every
that many steps to ``segment_<k>_series.dump`` (17 digits); the scene's
``series`` hook turns the frames into per-case ``contact_time_s`` (steps with a
force times dt: resolution one step), ``overlap_max_m`` (wall: ``R - z``; pair:
``R_i + R_j - |x_i - x_j|``) and ``force_max_N`` (``|f|`` of sphere i), and the
replica computes the same from its own series (:func:`contact_peaks`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .deckvalues import FileName, Table, series_file_name
from ..physics import verlet3d
from ..physics.effective import effective_mass_kg, effective_radius_m
from ..physics.sliding import rigid_pair_rebound, rigid_rebound
from . import wall
from .base import MESH_WALL, PAIR, PRIMITIVE_WALL, LawInputError, Scene, column, pair_rows_checked
from .slots import model_of

TEMPLATE = "oblique_wall.in"
DUMP_COLUMNS = ("id", "type", "vx", "vy", "vz", "omegax", "omegay", "omegaz", "x", "y", "z")
START_COLUMNS = ("z0", "vx0", "vy0", "vz0", "wx0", "wy0", "wz0", "t_run")
RUN_FACTOR = 1.6  # run this many contact times at the normal speed (the damped Hertz contact is < 1.2 of them)
SPACING_PER_DIAMETER = 8.0  # case centres this many (largest) diameters apart along x
SKIN_PER_DIAMETER = 0.5
DIAGNOSTIC_COLUMNS = ("contact_steps", "slip_steps")  # of the replica: steps in contact, steps capped at mu |Fn|


def start(cases, rebound, gravity_m_per_s2):
    """Start state from ``normal_speed``, ``tangential_speed``, ``spin`` (and ``dt``, ``t_contact``).

    ``rebound`` and the gravity are not used: the run length follows from
    the normal law's contact time, and the scene has no gravity.
    """
    vn = column(cases, "normal_speed")
    zeros = np.zeros(len(cases))
    return {"z0": column(cases, "radius") + 0.5 * vn * column(cases, "dt"), "vx0": column(cases, "tangential_speed"),
            "vy0": zeros, "vz0": -vn, "wx0": zeros, "wy0": column(cases, "spin"), "wz0": zeros,
            "t_run": RUN_FACTOR * column(cases, "t_contact")}


def positions(rows):
    """Start centres ``(n, 3)`` of a segment's rows (sorted by ``sphere``): ``x`` from the sphere's place."""
    d_max = float(column(rows, "diameter").max())
    x = (rows["sphere"].to_numpy(dtype=float) - 1.0) * (SPACING_PER_DIAMETER * d_max)
    y = column(rows, "y0") if "y0" in rows else np.zeros(len(rows))
    return np.column_stack([x, y, column(rows, "z0")])


def _vectors(rows, prefix):
    return np.column_stack([column(rows, f"{prefix}{a}0") for a in "xyz"])


SEGMENT_SHARED = ("dt", "n_steps", "limit_force")  # the impacts of a segment share these (io.deck.check_segments)


def series_every(rows):
    """Steps between frames of a segment's contact time series (plan column ``series_every``; 0 or absent: none)."""
    if "series_every" not in rows:
        return 0
    every = rows["series_every"].to_numpy()
    if not (np.all(every == every[0]) and float(every[0]) == int(every[0]) and int(every[0]) >= 0):
        raise LawInputError(f"segment {rows.iloc[0]['segment']}: series_every must be one integer >= 0 per segment")
    return int(every[0])


def _series_values(rows, dump_file):
    return {"series_every": series_every(rows), "series_file": FileName(series_file_name(dump_file))}


def contact_peaks(overlap_m, force_N, dt_s):
    """Contact duration, peak overlap and peak force from a time series (frames ``(k, n)``, every ``dt_s``).

    ``contact_time_s = dt_s * #{frames with |F| > 0}`` (resolution one frame: the
    true duration lies within ``dt_s`` of it); ``contact_time_interp_s``: the time
    between the zero crossings of the sampled overlap, each placed by linear
    interpolation between the frames around it (error O(dt_s^2) for a smooth
    overlap); ``overlap_max_m`` and ``force_max_N``: the largest sampled values
    (``force_N`` is ``|F|`` of the frame).
    """
    overlap, force = np.asarray(overlap_m, dtype=float), np.asarray(force_N, dtype=float)
    dt = np.broadcast_to(np.asarray(dt_s, dtype=float), overlap.shape[1:])
    inside = np.nan_to_num(overlap, nan=-np.inf) > 0.0
    cols = np.arange(overlap.shape[1])
    first = np.argmax(inside, axis=0)  # first frame with overlap
    last = overlap.shape[0] - 1 - np.argmax(inside[::-1], axis=0)  # last frame with overlap
    ok = inside.any(axis=0) & (first > 0) & (last < overlap.shape[0] - 1)
    f0, l0 = np.maximum(first - 1, 0), np.minimum(last + 1, overlap.shape[0] - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        t_in = f0 + -overlap[f0, cols] / (overlap[first, cols] - overlap[f0, cols])
        t_out = last + overlap[last, cols] / (overlap[last, cols] - overlap[l0, cols])
    return {"contact_time_s": dt * (force > 0.0).sum(axis=0),
            "contact_time_interp_s": np.where(ok, (t_out - t_in) * dt, np.nan),
            "overlap_max_m": np.nanmax(overlap, axis=0), "force_max_N": np.nanmax(force, axis=0)}


def _norm(a):
    return np.sqrt(a[..., 0] * a[..., 0] + a[..., 1] * a[..., 1] + a[..., 2] * a[..., 2])


def _wall_peaks(rows, x, f):
    """Peaks of wall cases from positions and forces ``(frames, n, 3)``: overlap ``R - z``."""
    every = series_every(rows)
    return contact_peaks(column(rows, "radius")[None, :] - x[:, :, 2], _norm(f), column(rows, "dt") * every)


def _frames_array(frames, name_axes, atoms):
    """Frames ``(k, n, len(name_axes))`` of the columns name_axes of the atoms ``atoms`` (a copy of the dump's doubles,
    C-ordered): one array per column, not per frame."""
    return np.ascontiguousarray(np.stack([np.array([fr.columns[c] for fr in frames])[:, atoms] for c in name_axes],
                                         axis=-1))


def wall_series(rows, frames):
    """Per-case contact peaks from the frames of the segment's time series (atom k is sphere k)."""
    rows = rows.sort_values("sphere")
    atoms = np.arange(len(rows))
    return _wall_peaks(rows, _frames_array(frames, "xyz", atoms), _frames_array(frames, ("fx", "fy", "fz"), atoms))


def deck_values(rows, dump_file, contact_deck, fragments):
    """Values of ``oblique_wall.in`` for one segment's rows (they share ``dt`` and ``n_steps``)."""
    rows = rows.sort_values("sphere")  # checked by io.deck.check_segments (SEGMENT_SHARED)
    n = len(rows)
    x0, v0, w0 = positions(rows), _vectors(rows, "v"), _vectors(rows, "w")
    d = column(rows, "diameter")
    d_max = float(d.max())
    dt, n_steps = float(rows["dt"].iloc[0]), int(rows["n_steps"].iloc[0])
    travel = float(np.abs(v0).max()) * dt * n_steps  # furthest a sphere can fly in the run
    return {
        "n_spheres": n, "n_types": n + 1, "diameters": Table(d), "densities": Table(column(rows, "rho")),
        "x0s": Table(x0[:, 0]), "y0s": Table(x0[:, 1]), "z0s": Table(x0[:, 2]),
        "vx0s": Table(v0[:, 0]), "vy0s": Table(v0[:, 1]), "vz0s": Table(v0[:, 2]),
        "wx0s": Table(w0[:, 0]), "wy0s": Table(w0[:, 1]), "wz0s": Table(w0[:, 2]),
        "dt": dt, "n_steps": n_steps,
        "box_xlo": -2.0 * d_max - travel, "box_xhi": float(x0[:, 0].max()) + 2.0 * d_max + travel,
        "box_y": float(np.abs(x0[:, 1]).max()) + 4.0 * d_max + travel,
        "box_zhi": float(x0[:, 2].max()) + 4.0 * d_max + travel,
        "skin": SKIN_PER_DIAMETER * float(d.min()), "zero_table": Table(np.zeros((n + 1) ** 2)),
        "dump_file": FileName(dump_file), "contact_deck": FileName(contact_deck),
        "tangential_deck": FileName(fragments["tangential"]), **_series_values(rows, dump_file),
    }


def replica(rows):
    """The replica's final state of every row (per segment: the positions LIGGGHTS starts from).

    Returns a DataFrame with ``case_id``, the state columns and the replica's
    ``DIAGNOSTIC_COLUMNS``, in the order of ``rows``.
    """
    parts, runs = [], {}
    for key, seg in rows.groupby(["segment", "model"], sort=False):
        seg = seg.sort_values("sphere")
        # the segments of one model without a time series run in one array (each row has its own dt and
        # n_steps; the arithmetic is elementwise, so each row gets the doubles it gets alone)
        runs.setdefault((key[1], key[0] if series_every(seg) else None), []).append(seg)
    for segs in runs.values():
        seg = pd.concat(segs)
        law = model_of(seg, "tangential").replica_law(seg)
        every = series_every(seg)
        x0 = np.concatenate([positions(s) for s in segs])  # each segment's own start positions
        s = verlet3d.wall_impact(law, column(seg, "radius"), column(seg, "mass"), x0, _vectors(seg, "v"),
                                 _vectors(seg, "w"), column(seg, "dt"), seg["n_steps"].to_numpy(dtype=np.int64),
                                 record=every > 0)
        parts.append(pd.DataFrame({
            "case_id": seg["case_id"].to_numpy(),
            "vx": s.v_m_per_s[:, 0], "vy": s.v_m_per_s[:, 1], "vz": s.v_m_per_s[:, 2],
            "omegax": s.omega_rad_per_s[:, 0], "omegay": s.omega_rad_per_s[:, 1], "omegaz": s.omega_rad_per_s[:, 2],
            "x": s.x_m[:, 0], "y": s.x_m[:, 1], "z": s.x_m[:, 2],
            "contact_steps": s.contact_steps, "slip_steps": s.slip_steps,
            **({} if every == 0 else _wall_peaks(seg, s.series_x_m[::every], s.series_f_N[::every]))}))
    out = pd.concat(parts, ignore_index=True).set_index("case_id").loc[rows["case_id"].to_numpy()]
    return out.reset_index()


def observables(rows, state):
    """Rebound observables of final states ``state`` (columns as dumped) of ``rows`` (same order).

    Returns a dict of arrays: ``e_n``, ``e_t`` (NaN without a start tangential
    speed), ``spin`` (``omega_y'``, rad/s), ``rebound_angle`` (contact point, deg),
    ``rebound_angle_centre`` (deg), ``psi_out = u' / (mu v_z')`` and
    ``spin_change = R (omega_y' - omega_0) / (mu v_n0)`` (Chung & Ooi's
    normalised axes; NaN with mu = 0), ``left`` (above the plane, moving away).
    """
    r, vn0, vt0, w0 = column(rows, "radius"), -column(rows, "vz0"), column(rows, "vx0"), column(rows, "wy0")
    mu = column(rows, "friction")
    vx, vz, wy, z = (np.asarray(state[c], dtype=float) for c in ("vx", "vz", "omegay", "z"))
    slip = vx - r * wy
    with np.errstate(invalid="ignore", divide="ignore"):
        return {"e_n": vz / vn0, "e_t": np.where(vt0 != 0.0, vx / vt0, np.nan), "spin": wy,
                "rebound_angle": np.degrees(np.arctan2(slip, vz)), "rebound_angle_centre": np.degrees(np.arctan2(vx, vz)),
                "psi_out": np.where(mu > 0.0, slip / (mu * vz), np.nan),
                "spin_change": np.where(mu > 0.0, r * (wy - w0) / (mu * vn0), np.nan),
                "left": (z > r) & (vz > 0.0)}


def theory(rows, observed):
    """The rigid-body limit with Coulomb friction (gross sliding or rolling) at the run's own ``e_n``."""
    r, vn0, vt0, w0 = column(rows, "radius"), -column(rows, "vz0"), column(rows, "vx0"), column(rows, "wy0")
    mu = column(rows, "friction")
    ref = rigid_rebound(vn0, vt0, w0, r, mu, observed["e_n"])
    with np.errstate(invalid="ignore", divide="ignore"):
        return {"e_t": ref.e_t, "spin": ref.omega, "rebound_angle": np.degrees(ref.rebound_angle),
                "rebound_angle_centre": np.degrees(ref.rebound_angle_centre), "sliding": ref.sliding,
                "psi_out": np.where(mu > 0.0, ref.slip / (mu * ref.v_n), np.nan),
                "spin_change": np.where(mu > 0.0, r * (ref.omega - w0) / (mu * vn0), np.nan)}


def reduce_to_wall(cases):
    """The reference problem: the sphere itself on a rigid plane (no gravity in the scene)."""
    return wall.reduce_to_wall(cases)


def reduce_pair(cases):
    """The reference problem of the pair: ``m* = m_i m_j / (m_i + m_j)``, ``R* = R_i R_j / (R_i + R_j)``."""
    return {"mass": effective_mass_kg(column(cases, "mass_i"), column(cases, "mass_j")),
            "radius": effective_radius_m(column(cases, "radius_i"), column(cases, "radius_j"))}


# ---- oblique_spheres: two free spheres -------------------------------------------------------------------------
PAIR_TEMPLATE = "oblique_spheres.in"
_AXES = ("vx", "vy", "vz", "omegax", "omegay", "omegaz", "x", "y", "z")
PAIR_STATE = tuple(f"{c}_{s}" for s in ("i", "j") for c in _AXES)


def start_pair(cases, rebound, gravity_m_per_s2):
    """The pair scene takes its start state as given (``xrel_*``, ``v*0_i/j``, ``w*0_i/j``); ``t_run`` from ``t_contact``."""
    missing = [c for c in ("xrel_x", "xrel_y", "xrel_z", "vx0_i", "vx0_j", "wy0_i", "wy0_j") if c not in cases]
    if missing:
        raise LawInputError(f"oblique_spheres needs the start columns {missing}")
    return {"t_run": RUN_FACTOR * column(cases, "t_contact")}


def pair_positions(rows):
    """Start centres ``(n, 3)`` of spheres i and j of a segment's rows (sorted by ``sphere``)."""
    d_max = float(max(column(rows, "radius_i").max(), column(rows, "radius_j").max())) * 2.0
    xi = np.zeros((len(rows), 3))
    xi[:, 0] = (rows["sphere"].to_numpy(dtype=float) - 1.0) * (2.0 * SPACING_PER_DIAMETER * d_max)
    return xi, xi + np.column_stack([column(rows, f"xrel_{a}") for a in "xyz"])


def _pair_vectors(rows, prefix, which):
    return np.column_stack([column(rows, f"{prefix}{a}0_{which}") for a in "xyz"])


def pair_deck_values(rows, dump_file, contact_deck, fragments):
    """Values of ``oblique_spheres.in`` for one segment's rows (they share ``dt`` and ``n_steps``)."""
    rows = rows.sort_values("sphere")  # checked by io.deck.check_segments (SEGMENT_SHARED)
    n = len(rows)
    xi, xj = pair_positions(rows)
    vi, vj = _pair_vectors(rows, "v", "i"), _pair_vectors(rows, "v", "j")
    wi, wj = _pair_vectors(rows, "w", "i"), _pair_vectors(rows, "w", "j")
    di, dj = 2.0 * column(rows, "radius_i"), 2.0 * column(rows, "radius_j")
    d_max = float(max(di.max(), dj.max()))
    dt, n_steps = float(rows["dt"].iloc[0]), int(rows["n_steps"].iloc[0])
    travel = float(max(np.abs(vi).max(), np.abs(vj).max())) * dt * n_steps
    allx = np.vstack([xi, xj])
    values = {"n_spheres": n, "n_types": n + 1, "diameters_i": Table(di), "diameters_j": Table(dj),
              "densities_i": Table(column(rows, "rho_i")), "densities_j": Table(column(rows, "rho_j")),
              "dt": dt, "n_steps": n_steps, "box_xlo": float(allx[:, 0].min()) - 2.0 * d_max - travel,
              "box_xhi": float(allx[:, 0].max()) + 2.0 * d_max + travel,
              "box_y": float(np.abs(allx[:, 1]).max()) + 4.0 * d_max + travel,
              "box_z": float(np.abs(allx[:, 2]).max()) + 4.0 * d_max + travel,
              "skin": SKIN_PER_DIAMETER * float(min(di.min(), dj.min())), "zero_table": Table(np.zeros((n + 1) ** 2)),
              "dump_file": FileName(dump_file), **_series_values(rows, dump_file),
              "contact_deck": FileName(contact_deck), "tangential_deck": FileName(fragments["tangential"])}
    for which, x, v, w in (("i", xi, vi, wi), ("j", xj, vj, wj)):
        for k, a in enumerate("xyz"):
            values[f"{a}{which}0s"] = Table(x[:, k])
            values[f"v{a}{which}0s"] = Table(v[:, k])
            values[f"w{a}{which}0s"] = Table(w[:, k])
    return values


def pair_state_of_frame(rows, columns):
    """Atoms ``2k-1`` (type k) and ``2k`` (the partner type) of the dump as the state of case k."""
    pair_rows_checked(rows, columns)
    return {f"{c}_{s}": columns[c][k::2] for s, k in (("i", 0), ("j", 1)) for c in _AXES}


def _pair_peaks(rows, xi, xj, fi):
    """Peaks of pair cases from positions of both spheres and the force on ``i`` ``(frames, n, 3)``."""
    overlap = (column(rows, "radius_i") + column(rows, "radius_j"))[None, :] - _norm(xi - xj)
    return contact_peaks(overlap, _norm(fi), column(rows, "dt") * series_every(rows))


def pair_series(rows, frames):
    """Per-case contact peaks from the frames of the segment's time series (atoms 2k-1, 2k are case k's i, j)."""
    rows = rows.sort_values("sphere")
    i, j = np.arange(0, 2 * len(rows), 2), np.arange(1, 2 * len(rows), 2)
    return _pair_peaks(rows, _frames_array(frames, "xyz", i), _frames_array(frames, "xyz", j),
                       _frames_array(frames, ("fx", "fy", "fz"), i))


def pair_state_frame(seg, si, sj):
    """The state columns of both spheres and the contact diagnostics of a segment's replica run
    (:class:`~mastercurve.physics.verlet3d.ImpactState` of i and j), with ``case_id``."""
    frame = {"case_id": seg["case_id"].to_numpy()}
    for which, st in (("i", si), ("j", sj)):
        for k, a in enumerate("xyz"):
            frame[f"v{a}_{which}"] = st.v_m_per_s[:, k]
            frame[f"omega{a}_{which}"] = st.omega_rad_per_s[:, k]
            frame[f"{a}_{which}"] = st.x_m[:, k]
    frame["contact_steps"], frame["slip_steps"] = si.contact_steps, si.slip_steps
    return frame


def pair_replica(rows):
    """The replica's final state of both spheres of every row (:func:`mastercurve.physics.verlet3d.sphere_impact`),
    with the rows' ``rolling_friction`` model where they name one (the scene ``rolling_spheres``)."""
    parts = []
    for _, seg in rows.groupby(["segment", "model"], sort=False):
        seg = seg.sort_values("sphere")
        law = model_of(seg, "tangential").replica_law(seg)
        rolling = model_of(seg, "rolling_friction").replica_law(seg) if "rolling_friction" in seg else None
        xi, xj = pair_positions(seg)
        every = series_every(seg)
        si, sj = verlet3d.sphere_impact(law, column(seg, "radius_i"), column(seg, "mass_i"), xi,
                                        _pair_vectors(seg, "v", "i"), _pair_vectors(seg, "w", "i"),
                                        column(seg, "radius_j"), column(seg, "mass_j"), xj,
                                        _pair_vectors(seg, "v", "j"), _pair_vectors(seg, "w", "j"),
                                        column(seg, "dt"), seg["n_steps"].to_numpy(dtype=np.int64),
                                        rolling=rolling, record=every > 0)
        frame = pair_state_frame(seg, si, sj)
        if every > 0:
            frame.update(_pair_peaks(seg, si.series_x_m[::every], sj.series_x_m[::every], si.series_f_N[::every]))
        parts.append(pd.DataFrame(frame))
    out = pd.concat(parts, ignore_index=True).set_index("case_id").loc[rows["case_id"].to_numpy()]
    return out.reset_index()


def pair_frame(rows):
    """The pair's contact frame at the start: ``n`` (from j to i along the start line of centres), a tangent
    ``t`` (``e_x`` projected on the tangent plane, ``e_z`` if ``n`` is near ``e_x``) and the spin axis ``b = n x t``."""
    xi, xj = pair_positions(rows.assign(sphere=1))  # the relative geometry does not depend on the place
    n = (xi - xj) / np.linalg.norm(xi - xj, axis=1)[:, None]
    ref = np.where((np.abs(n[:, 0]) > 0.9)[:, None], np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]))
    t = ref - (ref * n).sum(axis=1)[:, None] * n
    t /= np.linalg.norm(t, axis=1)[:, None]
    return n, t, np.cross(n, t)


def _pair_slip(n, t, ri, rj, vi, vj, wi, wj):
    """Relative contact-point velocity along ``t``: ``((v_i - R_i w_i x n) - (v_j + R_j w_j x n)) . t``."""
    u = (vi - ri[:, None] * np.cross(wi, n)) - (vj + rj[:, None] * np.cross(wj, n))
    return (u * t).sum(axis=1)


def _state_vectors(state, prefix, which):
    return np.column_stack([np.asarray(state[f"{prefix}{a}_{which}"], float) for a in "xyz"])


def pair_observables(rows, state):
    """Relative rebound: ``e_n`` along the start line of centres, ``e_t`` of the relative tangential velocity.

    ``left``: the spheres have separated and move apart.  In the frame of
    :func:`pair_frame` also (sphere ``i``, Chung & Ooi's tests 7 and 8): ``spin``
    (``omega_i' . b``), ``v_t`` (``v_i' . t``), ``rebound_angle`` of the contact
    point ``arctan(u' / v_n')`` (deg, ``u'`` the relative slip along ``t``,
    ``v_n'`` the relative separation speed), ``psi_out = u' / (mu v_n')`` and
    ``spin_change = R_i (spin' - spin_0) / (mu v_n0)``.
    """
    n0, t0, b0 = pair_frame(rows)
    v0 = _pair_vectors(rows, "v", "i") - _pair_vectors(rows, "v", "j")
    vi1, vj1 = _state_vectors(state, "v", "i"), _state_vectors(state, "v", "j")
    wi1, wj1 = _state_vectors(state, "omega", "i"), _state_vectors(state, "omega", "j")
    v1 = vi1 - vj1
    d1 = _state_vectors(state, "", "i") - _state_vectors(state, "", "j")
    vn0, vn1 = -(v0 * n0).sum(axis=1), (v1 * n0).sum(axis=1)
    vt0 = np.linalg.norm(v0 + vn0[:, None] * n0, axis=1)
    vt1 = np.linalg.norm(v1 - vn1[:, None] * n0, axis=1)
    ri, rj = column(rows, "radius_i"), column(rows, "radius_j")
    gap = np.linalg.norm(d1, axis=1) - ri - rj
    slip = _pair_slip(n0, t0, ri, rj, vi1, vj1, wi1, wj1)
    spin, spin0 = (wi1 * b0).sum(axis=1), (_pair_vectors(rows, "w", "i") * b0).sum(axis=1)
    mu = column(rows, "friction")
    with np.errstate(invalid="ignore", divide="ignore"):
        return {"e_n": vn1 / vn0, "e_t": np.where(vt0 > 0.0, vt1 / vt0, np.nan),
                "left": (gap > 0.0) & ((v1 * d1).sum(axis=1) > 0.0),
                "spin": spin, "v_t": (vi1 * t0).sum(axis=1), "rebound_angle": np.degrees(np.arctan2(slip, vn1)),
                "psi_out": np.where(mu > 0.0, slip / (mu * vn1), np.nan),
                "spin_change": np.where(mu > 0.0, ri * (spin - spin0) / (mu * vn0), np.nan)}


def pair_start(rows):
    """The pair's start in its contact frame: ``normal_speed`` (relative approach), ``slip`` ``u_0`` along ``t``,
    ``v_t`` and ``spin`` of sphere ``i`` (along ``t``, about ``b``)."""
    n0, t0, b0 = pair_frame(rows)
    vi, vj = _pair_vectors(rows, "v", "i"), _pair_vectors(rows, "v", "j")
    wi, wj = _pair_vectors(rows, "w", "i"), _pair_vectors(rows, "w", "j")
    return {"normal_speed": -((vi - vj) * n0).sum(axis=1),
            "slip": _pair_slip(n0, t0, column(rows, "radius_i"), column(rows, "radius_j"), vi, vj, wi, wj),
            "v_t": (vi * t0).sum(axis=1), "spin": (wi * b0).sum(axis=1)}


def pair_theory(rows, observed):
    """The rigid-body two-sphere limit with Coulomb friction at the run's own ``e_n``
    (:func:`mastercurve.physics.sliding.rigid_pair_rebound`), for sphere ``i``."""
    st = pair_start(rows)
    ri, mu = column(rows, "radius_i"), column(rows, "friction")
    ref = rigid_pair_rebound(st["normal_speed"], st["slip"], column(rows, "mass_i"), column(rows, "mass_j"), ri,
                             column(rows, "radius_j"), mu, observed["e_n"])
    with np.errstate(invalid="ignore", divide="ignore"):
        return {"spin": st["spin"] + ref.domega_i, "v_t": st["v_t"] + ref.dv_t_i, "sliding": ref.sliding,
                "rebound_angle": np.degrees(np.arctan2(ref.slip, ref.v_n)),
                "psi_out": np.where(mu > 0.0, ref.slip / (mu * ref.v_n), np.nan),
                "spin_change": np.where(mu > 0.0, ri * ref.domega_i / (mu * st["normal_speed"]), np.nan)}


OBLIQUE_SPHERES = Scene(name="oblique_spheres", summary="two free spheres colliding with speeds and spins",
                        template=PAIR_TEMPLATE, dump_columns=DUMP_COLUMNS, start=start_pair, reduce=reduce_pair,
                        deck_values=pair_deck_values, included_decks=("place_pairs.in",),
                        observables=pair_observables, replica=pair_replica, theory=pair_theory, slots=("tangential",),
                        atoms_per_case=2, state_of_frame=pair_state_of_frame, state_names=PAIR_STATE,
                        series=pair_series, plannable=False, segment_shared=SEGMENT_SHARED, serves=(PAIR,))


OBLIQUE_WALL = Scene(name="oblique_wall", summary="sphere hitting a rigid plane with normal and tangential speed and spin",
                     template=TEMPLATE, dump_columns=DUMP_COLUMNS, start=start,
                     reduce=reduce_to_wall, own_segment=False, deck_values=deck_values,
                     included_decks=("place_spheres_moving.in",), observables=observables, replica=replica,
                     theory=theory, slots=("tangential",), series=wall_series, plannable=False,
                     segment_shared=SEGMENT_SHARED,
                     # a mesh face is a plane to a sphere that stays away from its edges: check measures a mesh
                     # wall's friction here (its normal part runs on mesh_contact)
                     serves=(PRIMITIVE_WALL, MESH_WALL))
SCENES = (OBLIQUE_WALL, OBLIQUE_SPHERES)
RIGID_WALL_YOUNGS_PA = verlet3d.RIGID_WALL_YOUNGS_PA  # the plane's youngsModulus (rigid to the last bit)
