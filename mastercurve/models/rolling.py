"""Rolling friction: a sphere on a plane under gravity (scene ``rolling_wall``) and a spinning pair (``rolling_spheres``).

``rolling_wall`` (``liggghts_templates/rolling_wall.in``): spheres side by side
along y, far apart, each its own atom type, resting on the primitive plane
``zplane 0.0`` of ``fix wall/gran model <normal> tangential history
rolling_friction <model>`` at their static overlap (:func:`static_overlap_m`)
under ``fix gravity g vector sin(theta) 0 -cos(theta)`` (a slope ``theta`` =
plan column ``slope_deg`` tilts gravity, not the plane: down the slope is +x).
Plan column ``launch`` says how a case starts:

* ``roll``: ``v = (v0, 0, 0)``, ``omega = (0, v0/R, 0)`` (``v0`` = ``launch_speed``);
* ``slide``: ``v = (v0, 0, 0)``, ``omega = 0`` (it slides, then rolls);
* ``spin``: ``v = 0``, ``omega = (0, 0, v0/R)`` (spin about the contact normal);
* ``rest``: ``v = 0``, ``omega = 0`` (on a slope: does it stay?);
* ``rock``: ``v = 0``, ``omega = (0, 1e-4 v0/R, 0)``: the spring models' rocking about the resting
  contact, its period and damping ratio (:func:`rocking_summary`) against the slow mode of
  :func:`mastercurve.physics.rolling_theory.rocking_modes`.

Every ``series_every`` steps the deck dumps ``x y z fx fy fz vx vy vz omegax
omegay omegaz`` (17 digits); :func:`motion_summary` turns the frames into the
observables: the stop (where the down-slope velocity ``vx`` reaches 0,
extrapolated from the deceleration of the last two frames before it), the
distance rolled to it, and what the sphere does after it (``after_stop``: ``at
rest``, ``creeping``, ``rolling back``, ``rocking``, or ``never stops``).  The
replica (:func:`replica`) is :func:`mastercurve.physics.verlet3d.wall_impact`
with the rolling model, bit for bit, and gives the same summary from its own
series.  The theory (:func:`theory`) is :mod:`mastercurve.physics.rolling_theory`
in both geometries.

``rolling_spheres`` (``liggghts_templates/rolling_spheres.in``, ``pair_style
gran``, no gravity): two spheres meet head on (approach speed ``launch_speed``,
``xrel``: j below i) while spinning in opposite senses about y
(``spin`` rad/s each); the rolling model acts on ``omega_i - omega_j`` during the
impact.  Observables: the spins after it and their change; replica
:func:`mastercurve.models.oblique.pair_replica` (with the rows' rolling model), bit for bit.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..physics import continuous3d as c3
from ..physics import rolling_theory as rt
from ..physics import verlet3d
from . import oblique
from .base import LawInputError, Scene, column
from .deckvalues import FileName, Table, series_file_name
from .slots import model_of

TEMPLATE = "rolling_wall.in"
PAIR_TEMPLATE = "rolling_spheres.in"
LAUNCHES = ("roll", "slide", "spin", "rest", "rock")
ROCK_SPIN_FRACTION = 1e-4  # the rock launch spins at this fraction of v0 / R: the springs stay far below their cap
SERIES_AXES = ("x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz")
SEGMENT_SHARED = ("dt", "n_steps", "limit_force", "gravity", "slope_deg", "series_every", "rolling_friction",
                  "torsion_torque")
SPACING_PER_DIAMETER = 8.0
REST_SPEED_FRACTION = 1e-3  # after the stop, |vx| below this fraction of v0 counts as rest
DRIFT_FRACTION = 1e-3  # after the stop, a drift beyond this fraction of R counts as creeping or rolling back
SUMMARY = ("stop_time_s", "stop_distance_m", "after_stop_drift_m", "after_stop_speed_max", "reverse_speed_max",
           "final_speed", "late_drift_m", "rocking_period_s", "rocking_damping_ratio")
AFTER_STOP = ("at rest", "creeping", "rolling back", "rocking", "never stops", "moves")


def gravity_direction(slope_deg):
    """``fix gravity ... vector`` of a slope ``theta``: ``(sin theta, 0, -cos theta)`` (down the slope is +x)."""
    t = np.radians(float(slope_deg))
    return (float(np.sin(t)), 0.0, float(-np.cos(t)))


def _normal_kn(rows, overlap_m, law=None):
    """``kn`` (N/m) of each row's normal law at ``overlap_m`` (sphere on the rigid plane); ``law``: the rows'
    replica law if already built (``model_of(rows, "tangential").replica_law(rows)``)."""
    law = model_of(rows, "tangential").replica_law(rows) if law is None else law
    r, m = column(rows, "radius"), column(rows, "mass")
    if law.kernel.constant is not None:
        return law.kernel.constant(law, r, m)[0]
    return law.kernel.at_overlap(law, r, m, np.asarray(overlap_m, float))[0]


def static_overlap_m(rows):
    """The overlap at which ``kn(delta) delta = m g cos(theta)`` (the sphere at rest), by bisection in
    ``log delta`` (64 halvings of [1e-16 R, 0.5 R]: a relative error below 1e-17), per normal model of the rows."""
    out = np.empty(len(rows))
    model = rows["model"].to_numpy()
    for name in np.unique(model):
        sel = model == name
        out[sel] = _static_overlap_one_model(rows[sel])
    return out


def _static_overlap_one_model(rows):
    r, m, g = column(rows, "radius"), column(rows, "mass"), column(rows, "gravity")
    weight = m * g * np.cos(np.radians(column(rows, "slope_deg")))
    lo, hi = np.log(1e-16 * r), np.log(0.5 * r)
    law = model_of(rows, "tangential").replica_law(rows)  # built once: the 64 halvings only change the overlap
    for _ in range(64):
        mid = 0.5 * (lo + hi)
        d = np.exp(mid)
        over = _normal_kn(rows, d, law) * d > weight
        hi, lo = np.where(over, mid, hi), np.where(over, lo, mid)
    return np.exp(0.5 * (lo + hi))


def start(rows):
    """Start centre height, velocity and spin of each row (its ``launch``, ``launch_speed``)."""
    launch = rows["launch"].to_numpy()
    bad = sorted(set(launch) - set(LAUNCHES))
    if bad:
        raise LawInputError(f"launch {bad}: must be one of {list(LAUNCHES)}")
    r, v0 = column(rows, "radius"), column(rows, "launch_speed")
    zeros = np.zeros(len(rows))
    moving = np.isin(launch, ("roll", "slide"))
    return {"z0": r - static_overlap_m(rows), "vx0": np.where(moving, v0, 0.0), "vy0": zeros, "vz0": zeros,
            "wx0": zeros, "wy0": np.where(launch == "roll", v0 / r, np.where(launch == "rock", ROCK_SPIN_FRACTION * v0 / r,
                                                                                0.0)),
            "wz0": np.where(launch == "spin", v0 / r, 0.0)}


def positions(rows):
    """Start centres ``(n, 3)``: ``x = 0``, ``y`` from the sphere's place in the segment, ``z0``."""
    d_max = float(column(rows, "diameter").max())
    y = (rows["sphere"].to_numpy(dtype=float) - 1.0) * (SPACING_PER_DIAMETER * d_max)
    return np.column_stack([np.zeros(len(rows)), y, column(rows, "z0")])


def _vectors(rows, prefix):
    return np.column_stack([column(rows, f"{prefix}{a}0") for a in "xyz"])


def _shared(rows, name):
    values = rows[name].unique()
    if values.size != 1:
        raise LawInputError(f"segment {rows.iloc[0]['segment']}: its spheres must share {name}, got {values.tolist()}")
    return values[0]


def deck_values(rows, dump_file, contact_deck, fragments):
    """Values of ``rolling_wall.in`` for one segment's rows (they share ``SEGMENT_SHARED``)."""
    rows = rows.sort_values("sphere")
    n = len(rows)
    x0, v0, w0 = positions(rows), _vectors(rows, "v"), _vectors(rows, "w")
    d = column(rows, "diameter")
    d_max = float(d.max())
    dt, n_steps = float(_shared(rows, "dt")), int(_shared(rows, "n_steps"))
    travel = float(np.abs(v0).max()) * dt * n_steps + 0.5 * float(_shared(rows, "gravity")) * (dt * n_steps) ** 2
    gx, gy, gz = gravity_direction(_shared(rows, "slope_deg"))
    return {
        "n_spheres": n, "n_types": n + 1, "diameters": Table(d), "densities": Table(column(rows, "rho")),
        "x0s": Table(x0[:, 0]), "y0s": Table(x0[:, 1]), "z0s": Table(x0[:, 2]),
        "vx0s": Table(v0[:, 0]), "vy0s": Table(v0[:, 1]), "vz0s": Table(v0[:, 2]),
        "wx0s": Table(w0[:, 0]), "wy0s": Table(w0[:, 1]), "wz0s": Table(w0[:, 2]),
        "gravity": float(_shared(rows, "gravity")), "gx": gx, "gy": gy, "gz": gz,
        "dt": dt, "n_steps": n_steps, "box_xlo": -2.0 * d_max - travel, "box_xhi": 2.0 * d_max + travel,
        "box_y": float(np.abs(x0[:, 1]).max()) + 4.0 * d_max, "box_zhi": 4.0 * d_max,
        "skin": oblique.SKIN_PER_DIAMETER * float(d.min()), "zero_table": Table(np.zeros((n + 1) ** 2)),
        "dump_file": FileName(dump_file), "series_every": int(_shared(rows, "series_every")),
        "series_file": FileName(series_file_name(dump_file)), "contact_deck": FileName(contact_deck),
        "tangential_deck": FileName(fragments["tangential"]), "rolling_deck": FileName(fragments["rolling_friction"]),
    }


def motion_summary(t_s, x_m, vx_m_per_s, v0_m_per_s, *, launched):
    """The stop and what follows it, from frames ``(k, n)`` of time, down-slope position and velocity.

    ``stop_time_s``: when ``vx`` reaches 0, extrapolated from the last two frames before the first frame with
    ``vx <= 0`` (exact for a constant deceleration; NaN if it never stops, or for a case not ``launched``);
    ``stop_distance_m``: ``x`` there minus ``x`` at the start;
    ``after_stop_drift_m``: ``x`` at the end minus ``x`` at the stop; ``after_stop_speed_max``: largest ``|vx|``
    after the stop; ``reverse_speed_max``: largest ``-vx`` after it; ``final_speed``: ``vx`` of the last frame;
    ``late_drift_m``: ``x`` at the end minus ``x`` halfway from the stop to the end (a creep goes on, an
    elastic settling does not).
    A case not launched (``rest``, ``spin``) reports its drift from the start.
    """
    x, v = (np.asarray(a, dtype=float) for a in (x_m, vx_m_per_s))
    n = x.shape[1]
    cols = np.arange(n)
    t = np.broadcast_to(np.asarray(t_s, dtype=float).reshape(-1, 1) if np.ndim(t_s) == 1 else t_s, x.shape)
    last = x.shape[0] - 1 - np.argmax(~np.isnan(x[::-1]), axis=0)  # a case's last frame (NaN-padded after it)
    launched = np.broadcast_to(np.asarray(launched, bool), (n,))
    stopped = (v <= 0.0) & launched[None, :]
    has = stopped[1:].any(axis=0)
    k = np.where(has, np.argmax(stopped[1:], axis=0) + 1, 0)  # first frame with vx <= 0 (after the start)
    k0 = np.maximum(k - 1, 0)  # the last frame still moving down the slope
    km = np.maximum(k0 - 1, 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        # extrapolate the deceleration of frames k0-1, k0 to v = 0 (what follows the stop, e.g. cdt's chatter
        # about v = 0, does not enter); the distance adds the triangle v(k0) (t* - t(k0)) / 2
        slope = (v[k0, cols] - v[km, cols]) / (t[k0, cols] - t[km, cols])
        t_stop = np.where(has & (k0 > 0), t[k0, cols] - v[k0, cols] / slope, np.nan)
    x_stop = np.where(has, x[k0, cols] + 0.5 * v[k0, cols] * (t_stop - t[k0, cols]), x[0])
    after = np.arange(x.shape[0])[:, None] >= np.where(has, k, 0)[None, :]
    after &= (has | ~launched)[None, :]
    speed = np.where(after, np.nan_to_num(np.abs(v)), 0.0).max(axis=0)
    reverse = np.where(after, np.nan_to_num(-v), 0.0).max(axis=0)
    x_end, v_end = x[last, cols], v[last, cols]
    mid = (np.where(has, k, 0) + last) // 2  # halfway from the stop (the start if not launched) to the end
    late = x_end - x[mid, cols]
    return {"stop_time_s": t_stop, "stop_distance_m": np.where(has, x_stop - x[0], np.nan),
            "after_stop_drift_m": np.where(has | ~launched, x_end - x_stop, np.nan),
            "after_stop_speed_max": np.where(has | ~launched, speed, np.nan),
            "reverse_speed_max": np.where(has | ~launched, np.maximum(reverse, 0.0), np.nan), "final_speed": v_end,
            "late_drift_m": np.where(has | ~launched, late, np.nan)}


def after_stop(rows, summary):
    """One word per case for what follows the stop (see :data:`AFTER_STOP`), from :func:`motion_summary`.

    With ``tol_x = DRIFT_FRACTION R`` and ``tol_v = REST_SPEED_FRACTION v0``: ``never stops`` (a launched case
    whose ``vx`` never reached 0); ``moves`` (a case at rest at the start that drifts by more than ``tol_x`` and
    ends faster than ``tol_v``);
    ``creeping`` (after the stop it drifts down the slope by more than ``tol_x``, and still by more than
    ``tol_x / 2`` in the second half of the time after the stop); ``rolling back`` (the same up the slope);
    ``rocking`` (no such drift, but ``|vx|`` exceeds ``tol_v`` after the stop: an elastic settling too);
    ``at rest`` otherwise.
    """
    tol_v = REST_SPEED_FRACTION * column(rows, "launch_speed")
    tol_x = DRIFT_FRACTION * column(rows, "radius")
    launched = np.isin(rows["launch"].to_numpy(), ("roll", "slide"))
    speed, drift, final = (np.asarray(summary[c], float) for c in ("after_stop_speed_max", "after_stop_drift_m",
                                                                    "final_speed"))
    late = np.asarray(summary.get("late_drift_m", drift), float)
    words = np.where((drift > tol_x) & (late > 0.5 * tol_x), "creeping",
                     np.where((drift < -tol_x) & (late < -0.5 * tol_x), "rolling back",
                              np.where(speed > tol_v, "rocking", "at rest")))
    words = np.where(launched & np.isnan(summary["stop_time_s"]), "never stops", words)
    return np.where(~launched & (drift > tol_x) & (np.abs(final) > tol_v), "moves", words)


def _frames_array(frames, names, atoms):
    """Frames ``(k, n, len(names))`` of the columns names of the atoms ``atoms`` (a copy of the dump's doubles,
    C-ordered): one array per column, not per frame."""
    return np.ascontiguousarray(np.stack([np.array([fr.columns[c] for fr in frames])[:, atoms] for c in names],
                                         axis=-1))


def rocking_summary(t_s, omega_rad_per_s):
    """Period and damping ratio of a rocking from frames ``(k, n)`` of time and spin ``omega_y``, measured
    on the second half of each case's run (the fast mode has died out there).

    ``rocking_period_s``: twice the mean spacing of the zero crossings of ``omega_y`` (each placed by
    linear interpolation between frames); ``rocking_damping_ratio``: ``delta / sqrt(4 pi^2 + delta^2)``
    with ``delta`` the log decrement per period, twice the mean ``ln(p_k / p_(k+1))`` of the successive
    half-wave peaks ``p_k = max |omega_y|``.  NaN with fewer than three crossings.
    """
    w = np.asarray(omega_rad_per_s, dtype=float)
    t = np.broadcast_to(np.asarray(t_s, dtype=float).reshape(-1, 1) if np.ndim(t_s) == 1 else t_s, w.shape)
    period, zeta = np.full(w.shape[1], np.nan), np.full(w.shape[1], np.nan)
    for c in range(w.shape[1]):
        keep = ~np.isnan(w[:, c])
        wc, tc = w[keep, c], t[keep, c]
        half = wc.size // 2
        wc, tc = wc[half:], tc[half:]
        z = np.flatnonzero((wc[1:] != 0.0) & (np.sign(wc[1:]) != np.sign(wc[:-1])))
        if z.size < 3:
            continue
        tz = tc[z] - wc[z] * (tc[z + 1] - tc[z]) / (wc[z + 1] - wc[z])
        period[c] = 2.0 * float(np.mean(np.diff(tz)))
        peaks = np.array([np.abs(wc[z[i] + 1:z[i + 1] + 1]).max() for i in range(z.size - 1)])
        delta = 2.0 * float(np.mean(np.log(peaks[:-1] / peaks[1:]))) if peaks.size > 1 else np.nan
        zeta[c] = delta / np.sqrt(4.0 * np.pi ** 2 + delta ** 2)
    return {"rocking_period_s": period, "rocking_damping_ratio": zeta}


def _summary_of(rows, t, xyz_v):
    """``motion_summary`` of frames ``(k, n, 9)`` of ``SERIES_AXES`` (and :func:`rocking_summary` of the rock
    launches, NaN for the others)."""
    launch = rows["launch"].to_numpy()
    launched = np.isin(launch, ("roll", "slide"))
    out = motion_summary(t, xyz_v[:, :, 0], xyz_v[:, :, 3], column(rows, "launch_speed"), launched=launched)
    rock = rocking_summary(t, xyz_v[:, :, 7])
    out.update({k: np.where(launch == "rock", v, np.nan) for k, v in rock.items()})
    return out


def wall_series(rows, frames):
    """Per-case motion summary from the frames of the segment's time series (atom k is sphere k)."""
    rows = rows.sort_values("sphere")
    atoms = np.arange(len(rows))
    t = np.array([fr.timestep for fr in frames], dtype=float) * float(rows["dt"].iloc[0])
    return _summary_of(rows, t, _frames_array(frames, SERIES_AXES, atoms))


def _replica_segment(seg):
    """The replica run of rows of one normal and one rolling model and one series_every (one or several
    segments: each case has its own dt, steps and gravity, as LIGGGHTS' segments do) with their time series:
    ``(ImpactState, t (k, n), frames (k, n, 9))``."""
    law = model_of(seg, "tangential").replica_law(seg)
    roll = model_of(seg, "rolling_friction").replica_law(seg)
    every = int(_shared(seg, "series_every"))
    directions = np.array([gravity_direction(a) for a in seg["slope_deg"]])
    s = verlet3d.wall_impact(law, column(seg, "radius"), column(seg, "mass"), _positions_by_segment(seg),
                             _vectors(seg, "v"), _vectors(seg, "w"), column(seg, "dt"),
                             seg["n_steps"].to_numpy(dtype=np.int64), gravity_m_per_s2=column(seg, "gravity"),
                             gravity_direction=directions, rolling=roll, record=True, record_every=every)
    t = np.arange(s.series_x_m.shape[0])[:, None] * every * column(seg, "dt")[None, :]
    return s, t, np.concatenate([s.series_x_m, s.series_v_m_per_s, s.series_omega_rad_per_s], axis=2)


def _positions_by_segment(rows):
    """Start centres of rows of several segments, each segment's from its own places (:func:`positions`)."""
    out = np.empty((len(rows), 3))
    for _, seg in rows.groupby("segment", sort=False):
        out[rows.index.get_indexer(seg.index)] = positions(seg)
    return out


def replica(rows, series_of=None):
    """The replica's final state and motion summary of every row, in the order of ``rows``.

    ``series_of``: a dict that receives the time series of each row, ``{case_id: (t_s, frames (k, 9) of
    SERIES_AXES)}`` (the frames of its run, every ``series_every`` steps).
    """
    parts = []
    for _, seg in rows.groupby(["model", "rolling_friction", "series_every"], sort=False):
        s, t, series = _replica_segment(seg)
        if series_of is not None:
            for k, case in enumerate(seg["case_id"].to_numpy()):
                keep = ~np.isnan(series[:, k, 0])
                series_of[int(case)] = (t[keep, k], series[keep, k, :])
        parts.append(pd.DataFrame({
            "case_id": seg["case_id"].to_numpy(),
            "vx": s.v_m_per_s[:, 0], "vy": s.v_m_per_s[:, 1], "vz": s.v_m_per_s[:, 2],
            "omegax": s.omega_rad_per_s[:, 0], "omegay": s.omega_rad_per_s[:, 1], "omegaz": s.omega_rad_per_s[:, 2],
            "x": s.x_m[:, 0], "y": s.x_m[:, 1], "z": s.x_m[:, 2],
            "contact_steps": s.contact_steps, "slip_steps": s.slip_steps, **_summary_of(seg, t, series)}))
    out = pd.concat(parts, ignore_index=True).set_index("case_id").loc[rows["case_id"].to_numpy()]
    return out.reset_index()


def observables(rows, state):
    """The stop, the distance, what follows, and the final spins of final states ``state`` of ``rows``."""
    out = {c: np.asarray(state[c], dtype=float) for c in SUMMARY if c in state}
    out["after_stop"] = after_stop(rows, out)
    out["spin_normal"] = np.asarray(state["omegaz"], dtype=float)
    out["spin_rolling"] = np.asarray(state["omegay"], dtype=float)
    return out


def theory(rows, observed):
    """Closed forms (:mod:`mastercurve.physics.rolling_theory`) in LIGGGHTS' geometry (``<q>_theory``: lever arm
    ``R - delta/2`` at the case's static overlap) and the textbook rigid sphere's (``<q>_rigid``).

    The torque is the cap ``mu_r Fn reff`` with ``Fn = m g cos(theta)`` (``cdt``'s spring part ``kn delta`` is
    that force at the static overlap).  A ``roll`` launch (``omega0 = v0 / R``, which LIGGGHTS' lever arm turns
    into ``v_roll = L0 / (I / cr + m cr)``: ``rolling_theory.rolling_stop``) and a ``slide`` launch
    (``rolling_theory.slide_then_roll``) get stopping times and distances; every case the critical slope
    ``atan(mu_r reff / arm)``.
    """
    r, m, g = column(rows, "radius"), column(rows, "mass"), column(rows, "gravity")
    g_n = g * np.cos(np.radians(column(rows, "slope_deg")))
    mu_r, mu = column(rows, "rolling_coefficient"), column(rows, "friction")
    sliding = rows["launch"].to_numpy() == "slide"
    launched = np.isin(rows["launch"].to_numpy(), ("roll", "slide"))
    v0, w0 = column(rows, "launch_speed"), column(rows, "wy0")
    geometries = {"theory": rt.with_normal_force(rt.liggghts_geometry(m, r, r - column(rows, "z0")), m * g_n),
                  "rigid": rt.textbook_geometry(m, r, g_n)}
    out = {}
    for name, geo in geometries.items():
        roll, slide = rt.rolling_stop(m, geo, mu_r, v0, w0), rt.slide_then_roll(m, geo, mu, mu_r, v0)
        for q in ("stop_time_s", "stop_distance_m"):
            value = np.where(sliding, getattr(slide, q), getattr(roll, q))
            out[f"{q}_{name}"] = np.where(launched, value, np.nan)
        out[f"critical_slope_deg_{name}"] = np.degrees(np.arctan(mu_r * geo.reff_m / geo.lever_m))
    out.update(rocking_theory(rows, only_rock=True))
    return out


def rocking_theory(rows, only_rock=False):
    """The slow rocking mode (``rolling_theory.rocking_modes``, LIGGGHTS' geometry at the row's static
    overlap) of each row of a spring model (``only_rock``: of its ``rock`` rows):
    ``rocking_period_s_theory``, ``rocking_damping_ratio_theory`` (NaN elsewhere)."""
    r_all, m_all, g_all = column(rows, "radius"), column(rows, "mass"), column(rows, "gravity")
    g_n = g_all * np.cos(np.radians(column(rows, "slope_deg")))
    geometry = rt.with_normal_force(rt.liggghts_geometry(m_all, r_all, r_all - column(rows, "z0")), m_all * g_n)
    period, zeta = np.full(len(rows), np.nan), np.full(len(rows), np.nan)
    pick = rows["rolling_friction"].isin(["epsd", "epsd2", "epsd3"]).to_numpy().copy()
    if only_rock:
        pick &= rows["launch"].to_numpy() == "rock"
    for k in np.flatnonzero(pick):
        one = rows.iloc[[k]]
        law = model_of(one, "tangential").replica_law(one)
        r, m = one["radius"].to_numpy(float), one["mass"].to_numpy(float)
        if law.kernel.constant is not None:
            kn, kt, _, gt = (float(a[0]) for a in law.kernel.constant(law, r, m))
        else:
            kn, kt, _, gt = (float(a[0]) for a in law.kernel.at_overlap(law, r, m, r - one["z0"].to_numpy(float)))
        name = one["rolling_friction"].iloc[0]
        kr = rt.rolling_stiffness_N_m(name, one["rolling_coefficient"].iloc[0], r[0], kn, kt,
                                      one["rolling_stiffness"].iloc[0] if name == "epsd3" else None)
        eta = float(one["rolling_damping"].fillna(0.0).iloc[0]) if "rolling_damping" in one else 0.0
        damp = rt.rolling_damping_N_m_s(name, eta, rt.rolling_inertia_kg_m2(m[0], r[0]), kr)
        geo = geometry._replace(**{f: np.asarray(getattr(geometry, f))[k] for f in geometry._fields})
        modes = rt.rocking_modes(m[0], geo, kt, gt, kr, damp)
        period[k], zeta[k] = modes.period_s[0], modes.damping_ratio[0]
    return {"rocking_period_s_theory": period, "rocking_damping_ratio_theory": zeta}


REFERENCE_RTOL = 1e-9  # the continuous reference's tolerance (its stop distance is converged to < 1e-14 m)
REFERENCE_COLUMNS = ("stop_time_s_reference", "stop_distance_m_reference", "after_stop_reference")


def _continuous_law(row, law):
    """The continuous reference's normal law of one row (its replica coefficients, :mod:`continuous3d`)."""
    r, m = np.array([row["radius"]]), np.array([row["mass"]])
    if law.kernel.constant is not None:
        kn, kt, gn, gt = (float(a[0]) for a in law.kernel.constant(law, r, m))
        return c3.hooke_stiffness(kn, kt, gn, gt)
    return c3.hertz(law.youngs_eff_Pa[0], law.shear_eff_Pa[0], law.beta[0], row["radius"], row["mass"],
                    bool(law.tangential_damping[0]))


def reference(rows):
    """The continuous reference (:func:`mastercurve.physics.continuous3d.wall`: the same laws, ``dt -> 0``,
    Dormand-Prince 5(4) with located events, ``rtol`` :data:`REFERENCE_RTOL`) of each launched row
    (``roll``, ``slide``): a DataFrame of ``case_id`` and :data:`REFERENCE_COLUMNS`."""
    out = []
    launched = rows[rows["launch"].isin(["roll", "slide"])]
    for case_id, row in launched.set_index("case_id").iterrows():
        one = launched[launched["case_id"] == case_id]
        law = model_of(one, "tangential").replica_law(one)
        spin = None if row["rolling_friction"] != "epsd3" else float(row["rolling_stiffness"])
        rolling = c3.Rolling(row["rolling_friction"], float(row["rolling_coefficient"]),
                             float(row.get("rolling_damping", 0.0) or 0.0), spin, bool(row["torsion_torque"]))
        g = float(row["gravity"]) * np.array(gravity_direction(row["slope_deg"]))
        run = c3.wall(_continuous_law(row, law), float(row["friction"]), float(row["mass"]), float(row["radius"]),
                      (0.0, 0.0, float(row["z0"])), (float(row["vx0"]), 0.0, 0.0), (0.0, float(row["wy0"]), 0.0),
                      float(row["t_run"]), rolling=rolling, gravity_m_per_s2=tuple(g),
                      limit_force=bool(row["limit_force"]), rtol=REFERENCE_RTOL)
        out.append({"case_id": case_id, "stop_time_s_reference": run.stop_time_s,
                    "stop_distance_m_reference": run.stop_distance_m, "after_stop_reference": run.after_stop})
    return pd.DataFrame(out, columns=("case_id",) + REFERENCE_COLUMNS)


def reduce_to_wall(cases):
    return oblique.reduce_to_wall(cases)


ROLLING_WALL = Scene(name="rolling_wall", summary="sphere at rest on a plane, launched rolling, sliding or spinning",
                     template=TEMPLATE, dump_columns=oblique.DUMP_COLUMNS, start=lambda cases, rebound, g: start(cases),
                     reduce=reduce_to_wall, deck_values=deck_values, included_decks=("place_spheres_moving.in",),
                     observables=observables, replica=replica, theory=theory,
                     slots=("tangential", "rolling_friction"), series=wall_series, plannable=False,
                     segment_shared=SEGMENT_SHARED, serves=())


# ---- rolling_spheres: a head-on pair with opposite spins ----------------------------------------------------
def pair_deck_values(rows, dump_file, contact_deck, fragments):
    """Values of ``rolling_spheres.in``: those of ``oblique_spheres.in`` and the rolling fragment."""
    values = oblique.pair_deck_values(rows, dump_file, contact_deck, fragments)
    values["rolling_deck"] = FileName(fragments["rolling_friction"])
    return values


def pair_observables(rows, state):
    """The relative ``e_n`` and the spins about y after the impact, and the change of the relative spin."""
    obs = oblique.pair_observables(rows, state)
    wi0, wj0 = column(rows, "wy0_i"), column(rows, "wy0_j")
    wi, wj = (np.asarray(state[f"omegay_{s}"], float) for s in "ij")
    return {"e_n": obs["e_n"], "left": obs["left"], "spin_i": wi, "spin_j": wj,
            "relative_spin_change": (wi - wj) - (wi0 - wj0)}


ROLLING_SPHERES = Scene(name="rolling_spheres", summary="two spheres meeting head on with opposite spins",
                        template=PAIR_TEMPLATE, dump_columns=oblique.DUMP_COLUMNS, start=oblique.start_pair,
                        reduce=oblique.reduce_pair, deck_values=pair_deck_values, included_decks=("place_pairs.in",),
                        observables=pair_observables, replica=oblique.pair_replica,
                        slots=("tangential", "rolling_friction"),
                        atoms_per_case=2, state_of_frame=oblique.pair_state_of_frame, state_names=oblique.PAIR_STATE,
                        plannable=False, segment_shared=oblique.SEGMENT_SHARED + ("rolling_friction", "torsion_torque"),
                        serves=())
SCENES = (ROLLING_WALL, ROLLING_SPHERES)
