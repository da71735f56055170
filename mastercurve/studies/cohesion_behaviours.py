"""LIGGGHTS' cohesion behaviours, quantified: each departure of the Debian LIGGGHTS 3.8.0 binary's cohesion models
from their documentation or from textbook physics, its size measured on the real binary with small decks of ours
(:mod:`mastercurve.io.cohesion_run`: one sphere on a primitive or a mesh wall, or two spheres head-on), the source
line and the setting that removes it.

``python -m mastercurve.studies.cohesion_behaviours [workdir]`` runs them all (about a minute) and prints the
table (markdown, the one of docs/cohesion.md); each ``measure_*`` function
returns one row and its raw figures.  The spheres: D = 1 mm, 2500 kg/m^3, hertz (Y 5e7 Pa on a 7e10 Pa wall),
the liquid of docs/cohesion.md (water: 0.072 N/m, 20/40 degrees, 1 % liquid) unless a row says otherwise.
"""

from __future__ import annotations

import math
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from ..io.cohesion_run import fragments, run_cohesion_deck, run_pair_rows, run_wall_friction_rows, run_wall_rows
from ..io.resources import templates_dir
from ..io.runner import LiggghtsError
from ..models.cohesion import MODELS as COHESION_MODELS
from ..models.cohesion_cases import prepared
from ..physics import cohesion as C

R = 5.0e-4
RHO = 2500.0
HERTZ = dict(model="hertz", youngs_modulus=5.0e7, poisson_ratio=0.3, youngs_modulus_wall=7.0e10,
             poisson_ratio_wall=0.3, e_requested=0.5)
HOOKE = dict(HERTZ, model="hooke", characteristic_velocity=1.0)
WATER = dict(surface_tension=0.072, contact_angle=20.0, contact_angle_j=40.0, liquid_content=0.01,
             fluid_viscosity=1.0e-3, min_separation_ratio=0.01, max_separation_ratio=1.1, tangential_reduce=False)
EASO, WASHINO = "easo/capillary/viscous", "washino/capillary/viscous"
COLUMNS = ("behaviour", "size measured", "source", "what removes it / what to do")


def _wall_rows(cohesion, speed, dt, n_steps, law=HERTZ, radius=R, gap0=0.0, gravity=0.0, **extra):
    row = dict(rho=RHO, diameter=2 * radius, limit_force=False, impact_speed=speed, gap0=gap0, gravity=gravity, dt=dt,
               n_steps=n_steps, **law, **cohesion, **extra)
    return prepared(pd.DataFrame([row]))


def _pair_rows(cohesion, speed, dt, n_steps, law=HERTZ, radius=R, gap0=0.0):
    row = dict(rho=RHO, diameter=2 * radius, rho_j=RHO, diameter_j=2 * radius, limit_force=False, impact_speed=speed,
               gap0=gap0, gravity=0.0, dt=dt, n_steps=n_steps, **law, **cohesion)
    return prepared(pd.DataFrame([row]), pair=True)


def _pair_series(rows, workdir):
    """``(gap, fx_i)`` of every step of a head-on pair run (sphere i at x = 0 moving towards j)."""
    r = 0.5 * float(rows["diameter"].iat[0])
    scene = dict(diameter_i=2 * r, diameter_j=2 * r, density_i=RHO, density_j=RHO, xi0=0.0,
                 xj0=2 * r + float(rows["gap0"].iat[0]), vxi0=float(rows["impact_speed"].iat[0]),
                 dt=float(rows["dt"].iat[0]), n_steps=int(rows["n_steps"].iat[0]), box=max(0.02, 20 * r), skin=r)
    _, series, _ = run_cohesion_deck(Path(workdir), "pair", scene, *fragments(rows), series_every=1)
    gaps, forces = [], []
    for fr in series:
        order = np.argsort(fr.columns["id"])
        x, f = fr.columns["x"][order], fr.columns["fx"][order]
        gaps.append(x[1] - x[0] - 2 * r)
        forces.append(f[0])
    return np.array(gaps), np.array(forces)


def _contact_force(cohesion, workdir, speed=0.0, radius=R, law=HERTZ):
    """LIGGGHTS' force on sphere i of a pair placed touching (overlap 1e-15 m, the elastic force 1e-13 of the
    capillary one) after one step: the cohesion model's force at contact (attractive: positive along +x)."""
    with np.errstate(divide="ignore"):  # at rest: the law's contact time at speed 0 is infinite (unused here)
        rows = _pair_rows(cohesion, speed, 1e-9, 1, law=dict(law, e_requested=1.0), radius=radius, gap0=-1e-15)
    _, f = _pair_series(rows, workdir)
    return float(f[1])


def _e_pair(cohesion, speed, workdir, radius=R, law=HERTZ, t_run=None):
    rows = _pair_rows(cohesion, speed, 1e-8 * radius / R, 1, law=law, radius=radius, gap0=1e-3 * radius)
    t_c = float(rows["t_contact"].iat[0])
    dt = t_c / 2000.0
    t_run = 6.0 * t_c if t_run is None else t_run
    rows = _pair_rows(cohesion, speed, dt, int(t_run / dt), law=law, radius=radius, gap0=1e-3 * radius)
    out = run_pair_rows(rows, workdir)
    if out["error"].iat[0]:
        raise RuntimeError(out["error"].iat[0])
    return float(out["vx_j"].iat[0] - out["vx_i"].iat[0]) / speed


def _e_wall(cohesion, speed, workdir, law=HERTZ, n_steps=40000, dt=1e-8, scene="wall"):
    rows = _wall_rows(cohesion, speed, dt, n_steps, law=law)
    if scene == "wall":
        out = run_wall_rows(rows, workdir)
        if out["error"].iat[0]:
            raise RuntimeError(out["error"].iat[0])
        return float(out["vz"].iat[0]) / speed, float(out["z"].iat[0])
    return _e_mesh(rows, workdir)


def _e_mesh(rows, workdir):
    """e on a mesh wall (``cohesion_wall_mesh.in``, plane.stl scaled to 20 D); raises LiggghtsError on a crash."""
    d = float(rows["diameter"].iat[0])
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    shutil.copy(templates_dir() / "plane.stl", workdir / "plane.stl")
    scale = 20.0 * d
    scene = dict(diameter=d, density=RHO, z0=0.5 * d, vz0=-float(rows["impact_speed"].iat[0]), gravity=0.0,
                 dt=float(rows["dt"].iat[0]), n_steps=int(rows["n_steps"].iat[0]), box=8.0 * d, skin=0.5 * d,
                 mesh_scale=scale, x0=0.3 * scale, y0=0.02 * scale)
    last, _, _ = run_cohesion_deck(workdir, "wall_mesh", scene, *fragments(rows))
    return float(last.columns["vz"][0]) / float(rows["impact_speed"].iat[0]), float(last.columns["z"][0])


def _e_replica_close_on_wall(cohesion, speed, dt=1e-8, n_steps=40000):
    """e of the 1-D replica with the wall's close path of the source (``close_on_wall=True``: the bridge across
    the gap, ``fix_wall_gran.cpp:1066``), which Debian's binary does not apply."""
    from ..models import LAWS
    from ..models.base import column
    from ..physics.integrator import liggghts_verlet
    rows = _wall_rows(cohesion, speed, dt, n_steps)
    law, coh = LAWS[rows["model"].iat[0]], COHESION_MODELS[rows["cohesion"].iat[0]]
    p1, p2 = (column(rows, c) for c in law.force_columns)
    wall = C.WallCohesion1D(coh.kernel, coh.params(rows), close_on_wall=True)
    r = column(rows, "radius")
    st = liggghts_verlet(column(rows, "mass"), r, p1, p2, r.copy(), -column(rows, "impact_speed"), column(rows, "dt"),
                         rows["n_steps"].to_numpy(dtype=np.int64), gravity_m_per_s2=0.0, limit_force=False,
                         replay=True, normal_force=law.liggghts_force, cohesion=wall)
    return float(st.vz_m_per_s[0]) / speed


def _error_line(err):
    text = str(err)
    for line in text.splitlines():
        if "ERROR" in line or "rror" in line:
            return line.strip()[:160]
    return text.splitlines()[0][:160] if text else "crash"


# ------------------------------------------------------------------------------------------------ the rows


def measure_walls(workdir):
    """easo and washino on a primitive and a mesh wall (hertz, 0.05 m/s): e with the model against e dry."""
    workdir = Path(workdir)
    dry = dict(WATER, liquid_content=0.0)  # no liquid: the bridge volume 0 is skipped, the dry contact
    out = {}
    for name in (EASO, WASHINO):
        for scene in ("wall", "mesh"):
            key = f"{name.split('/')[0]} {scene}"
            try:
                e, _ = _e_wall(dict(WATER, cohesion=name), 0.05, workdir / key.replace(" ", "_"), scene=scene)
                e_dry, _ = _e_wall(dict(dry, cohesion=name), 0.05, workdir / (key.replace(" ", "_") + "_dry"),
                                   scene=scene)
                out[key] = {"e": e, "e_dry": e_dry, "error": ""}
            except (LiggghtsError, RuntimeError) as err:
                out[key] = {"e": math.nan, "e_dry": math.nan, "error": _error_line(err)}
    # the source's wall bridge across the gap (surfacesClose, fix_wall_gran.cpp:1066), easo: rupture distance
    p = C.cohesion_params(1, contact_angle_i_rad=C.contact_angle_rad(20.0),
                          contact_angle_j_rad=C.contact_angle_rad(40.0),
                          liquid_i=0.01)
    v_b = 0.5 * C.liquid_volume_1000(R, 0.01)  # a wall takes half of the sphere's liquid (easo :202-204)
    theta = float(C.contact_angle_eff_rad(p.contact_angle_i_rad, p.contact_angle_j_rad)[0])
    rupture = min(float(C.lian_rupture_distance_m(np.array([v_b]), theta)[0]), 2 * 0.1 * R, (1.1 * 1.1 - 1) * R)
    out["easo wall"]["e_source"] = _e_replica_close_on_wall(dict(WATER, cohesion=EASO), 0.05)
    rows = []

    def size(key, extra=""):
        m = out[key]
        if m["error"]:
            return f"LIGGGHTS stops: `{m['error']}`"
        return f"e = {m['e']:.6f} against {m['e_dry']:.6f} dry{extra}"

    rows.append({"behaviour": "easo/capillary/viscous on a primitive wall: the bridge pulls only while touching "
                              "(documented pair-only; the source's bridge across the gap never acts)",
                 "size measured": size("easo wall", f"; across the gap 0 N where the source's bridge acts up to "
                                                    f"{rupture:.4g} m: with it (the replica, close path on) the "
                                                    + (f"sphere stays bridged (vz = {out['easo wall']['e_source']:.3f}"
                                                       " v after 0.4 ms)" if out['easo wall']['e_source'] < 0 else
                                                       f"rebound is e = {out['easo wall']['e_source']:.6f}")),
                 "source": "cohesion_model_easo_capillary_viscous.h:107-108, 274-472; fix_wall_gran.cpp:1066",
                 "what removes it / what to do": "liquid bridges between particles only: use sjkr/sjkr2 or no "
                                                 "cohesion on the wall line"})
    rows.append({"behaviour": "washino/capillary/viscous on a primitive wall: no force at all (touching: "
                              "sidata.radj = 0 gives R* = 0)",
                 "size measured": size("washino wall", " (the same to the last digit: the bridge does nothing)")
                 if out["washino wall"]["e"] == out["washino wall"]["e_dry"] else size("washino wall"),
                 "source": "cohesion_model_washino_capillary_viscous.h:239, 271, 277; contact_interface.h:105",
                 "what removes it / what to do": "none for walls; do not expect wetted walls with washino"})
    for name in ("easo", "washino"):
        rows.append({"behaviour": f"{name} on a mesh wall (fix mesh/surface + wall/gran mesh)",
                     "size measured": size(f"{name} mesh"),
                     "source": "fix_wall_gran.cpp:987 (the mesh's close path, as :1066 on a primitive wall)",
                     "what removes it / what to do": "as on a primitive wall" if not out[f"{name} mesh"]["error"]
                     else "no liquid-bridge model on mesh walls with this binary"})
    return rows, out


def bridge_threshold_radius_m(liquid_content, share):
    """The radius below which ``1000 V_b < 1e-14`` (``V_b < 1e-17`` m^3 in SI) skips the bridge: ``V_b = share
    4/3 pi R^3 c`` (easo: share 1/2 on a wall, ``1 - sqrt(3)/2`` for equal spheres; washino 0.05 and 0.1)."""
    return (1e-17 / (share * 4.0 / 3.0 * math.pi * liquid_content)) ** (1.0 / 3.0)


def measure_small_particles(workdir):
    """easo pair at 0.1 m/s just above and below the radius where the bridge is skipped (c = 1 %)."""
    share = 1.0 - math.sqrt(3.0) / 2.0  # easo :202-204, equal spheres: each gives (1 - sqrt(1 - 1/4))/2 of its liquid
    r_min = bridge_threshold_radius_m(0.01, share)
    coh = dict(WATER, cohesion=EASO, fluid_viscosity=0.0)
    e = {}
    for f in (1.02, 0.98):
        for c in (0.01, 0.0):
            e[(f, c)] = _e_pair(dict(coh, liquid_content=c), 0.1, Path(workdir) / f"r{f}_c{c}", radius=f * r_min)
    row = {"behaviour": "liquid bridges of small particles silently skipped (no force, no warning)",
           "size measured": f"easo, 1 % liquid, equal spheres: skipped below R = {r_min * 1e6:.2f} um (pair); at "
                            f"1.02 R the pair stays bridged (relative speed {e[(1.02, 0.01)]:.4f} v at the end; dry e "
                            f"{e[(1.02, 0.0)]:.4f}), at 0.98 R: e = "
                            f"{e[(0.98, 0.01)]:.4f} = dry {e[(0.98, 0.0)]:.4f}; on a wall below "
                            f"{bridge_threshold_radius_m(0.01, 0.5) * 1e6:.2f} um; washino pair "
                            f"{bridge_threshold_radius_m(0.01, 0.1) * 1e6:.2f} um",
           "source": "cohesion_model_easo_capillary_viscous.h:207, 334; "
                     "cohesion_model_washino_capillary_viscous.h:269, 392",
           "what removes it / what to do": "a unit system where 1e-14 of 1000 V_b is small (cgs or micro units), or "
                                           "scale the particles up; check R > (1e-17 m^3 / (share 4/3 pi c))^(1/3)"}
    return row, {"r_min_m": r_min, "e": e}


def measure_contact_angle(workdir):
    """easo's capillary force at contact (pair, no viscosity) for 20/20 and 40/40 degrees, and for 0.349 (20
    degrees given in radians), against the source's formula with its 0.5 (theta_i + theta_j)."""
    coh = dict(WATER, cohesion=EASO, fluid_viscosity=0.0)
    f = {}
    for a in (20.0, 40.0, math.radians(20.0)):
        f[a] = _contact_force(dict(coh, contact_angle=a, contact_angle_j=a), Path(workdir) / f"theta_{a:.4g}")
    # the source's force (:216-221) with theta = 0.5 (theta_i + theta_j) = theta
    vi = C.liquid_volume_1000(np.array([R]), 0.01)
    vb = C.easo_bond_volumes_1000(np.array([R]), np.array([R]), np.array([2 * R]), vi, vi)[2]
    vs = C.easo_scaled_volume(vb, np.array([R]), np.array([R]))

    def source(deg):
        _, b, c = C.easo_capillary_parameters(vs, math.radians(deg))
        return -float(C.easo_capillary_touching_N(0.072, np.array([R]), np.array([R]), b, c)[0])

    def binary(deg):  # the same with Debian's 0.5 theta_i theta_j (physics.cohesion.contact_angle_eff_rad)
        t = C.contact_angle_eff_rad(C.contact_angle_rad(deg), C.contact_angle_rad(deg))
        _, b, c = C.easo_capillary_parameters(vs, t)
        return -float(C.easo_capillary_touching_N(0.072, np.array([R]), np.array([R]), b, c)[0])

    row = {"behaviour": "contactAngle: degrees (undocumented unit); the Debian binary uses 0.5 theta_i theta_j "
                        "(radians) where the source has 0.5 (theta_i + theta_j)",
           "size measured": f"easo capillary force at contact, R = 0.5 mm: 20/20 deg {f[20.0]:.4e} N against the "
                            f"source's {source(20.0):.4e} N ({f[20.0] / source(20.0) - 1:+.1%}); 40/40 deg "
                            f"{f[40.0]:.4e} N against {source(40.0):.4e} N ({f[40.0] / source(40.0) - 1:+.1%}); "
                            f"20 deg given as 0.349 (radians) {f[math.radians(20.0)]:.4e} N "
                            f"({f[math.radians(20.0)] / f[20.0] - 1:+.1%} against 20 deg); all three equal the formula "
                            "with "
                            f"0.5 theta_i theta_j to {max(abs(f[a] / binary(a) - 1) for a in f):.0e}",
           "source": "global_properties.cpp:723-727; cohesion_model_easo_capillary_viscous.h:210, 309; "
                     "cohesion_model_washino_capillary_viscous.h:272, 368",
           "what removes it / what to do": "give degrees; to get an effective angle theta on Debian's binary set "
                                           "both types to sqrt(2 theta_rad) rad in degrees (20 deg: 47.9 deg), "
                                           "or build LIGGGHTS from source"}
    return row, {"force_N": f, "source_N": {20.0: source(20.0), 40.0: source(40.0)},
                 "binary_formula_N": {a: binary(a) for a in f}}


def _rupture_gap(cohesion, workdir, speed=2.0, law=HOOKE):
    """``(last gap with a bridge force, first gap without)`` of a head-on pair leaving at ``speed`` (2 m/s: the
    pair leaves fast enough for the bridge to break, hooke e 0.5); RuntimeError if it did not break."""
    rows = _pair_rows(cohesion, speed, 1e-7, 20000, law=law, gap0=1e-4)
    gaps, forces = _pair_series(rows, workdir)
    after = np.arange(gaps.size) > np.argmin(gaps)
    apart = np.flatnonzero(after & (gaps > 0))
    last = apart[forces[apart] != 0.0].max()
    if last + 1 >= gaps.size or np.any(forces[last + 1:] != 0.0):
        raise RuntimeError(f"the bridge did not break within the run (gap {gaps[-1]:.3g} m at the end)")
    return float(gaps[last]), float(gaps[last + 1])


def measure_liquid_content(workdir):
    """The force at contact and the rupture gap of an easo pair with surfaceLiquidContentInitial 0.01 and 1 (a
    user who reads the documentation's % and means 1 %)."""
    coh = dict(WATER, cohesion=EASO, fluid_viscosity=0.0, max_separation_ratio=2.0)
    f = {c: _contact_force(dict(coh, liquid_content=c), Path(workdir) / f"force_c{c}") for c in (0.01, 1.0)}
    gap = {c: _rupture_gap(dict(coh, liquid_content=c, fluid_viscosity=1e-4), Path(workdir) / f"rupture_c{c}")
           for c in (0.01, 1.0)}
    row = {"behaviour": "surfaceLiquidContent is a fraction of the solid volume, documented as %",
           "size measured": f"easo pair, R = 0.5 mm: 0.01 (1 %) gives {f[0.01]:.4e} N at contact and a bridge to a "
                            f"gap of {gap[0.01][0]:.4e} m; 1 (what '1 %' becomes if the documented unit is believed) "
                            f"gives {f[1.0]:.4e} N ({f[1.0] / f[0.01] - 1:+.1%}) and a bridge to {gap[1.0][0]:.4e} m "
                            f"(x{gap[1.0][0] / gap[0.01][0]:.2f}; 100 times the liquid, Lian's V^(1/3): x4.64)",
           "source": "cohesion_model_easo_capillary_viscous.h:200, 218, 310 (doc :110-111)",
           "what removes it / what to do": "give the fraction (0.01 for 1 %)"}
    return row, {"force_N": f, "rupture_gap_m": gap}


def measure_separation_ratios(workdir):
    """minSeparationDistanceRatio: the viscous force at contact (easo pair, hertz e = 1, no surface tension
    effect: the force with and without approach speed) for 1.01 (documented recommendation) and 0.01;
    maxSeparationDistanceRatio: the rupture gap of a pair with much liquid against (maxSep - 1)(R_i + R_j)."""
    coh = dict(WATER, cohesion=EASO, fluid_viscosity=1.0e-3)
    visc = {}
    for ms in (1.01, 0.01):
        f_moving = _contact_force(dict(coh, min_separation_ratio=ms), Path(workdir) / f"min{ms}_v", speed=0.01)
        f_rest = _contact_force(dict(coh, min_separation_ratio=ms), Path(workdir) / f"min{ms}_0")
        visc[ms] = f_rest - f_moving  # the viscous force opposes the approach: along -x on sphere i
    stokes = 6.0 * math.pi * 1.0e-3 * 0.5 * R * 0.01
    brk = _rupture_gap(dict(coh, liquid_content=0.1, max_separation_ratio=1.05, fluid_viscosity=1e-4),
                       Path(workdir) / "max")
    cap = 0.05 * 2 * R
    row = {"behaviour": "minSeparationDistanceRatio is the smallest gap over R* of the viscous force (documented "
                        "as a distance ratio with 1.01 recommended); maxSeparationDistanceRatio caps the rupture "
                        "gap at (maxSep - 1)(R_i + R_j)",
           "size measured": f"viscous force at contact, 0.01 m/s, R* = 0.25 mm, 1 mPa s: minSep 1.01 gives "
                            f"{visc[1.01]:.4e} N = Stokes 6 pi eta R* v / 1.01 ({visc[1.01] * 1.01 / stokes:.4f} of "
                            f"Stokes); 0.01 gives {visc[0.01]:.4e} N (x{visc[0.01] / visc[1.01]:.1f}); maxSep 1.05: "
                            f"bridge breaks between gaps {brk[0]:.4e} and {brk[1]:.4e} m, cap "
                            f"{cap:.4e} m (Lian's distance is larger)",
           "source": "cohesion_model_easo_capillary_viscous.h:225-226, 397-398 (min), 315 (max), 174 (cdf 1.1 maxSep)",
           "what removes it / what to do": "minSep is a gap/R*: 1.01 means a lubrication force floored at 1 R* of gap "
                                           "(no lubrication); use e.g. 0.01; keep maxSep above 1 + Lian/(R_i+R_j)"}
    return row, {"viscous_N": visc, "stokes_N": stokes, "break": brk, "cap_m": cap}


def measure_tangential_reduce(workdir):
    """An oblique hertz impact (45 degrees, 0.05 m/s, mu 0.3, sjkr 3e5 J/m^3): the rebound's tangential speed with
    tangential_reduce off and on."""
    out = {}
    for flag in (False, True):
        rows = _wall_rows(dict(cohesion="sjkr", cohesion_energy_density=3.0e5, tangential_reduce=flag),
                          0.05 / math.sqrt(2.0), 1e-8, 40000, tangential_speed=0.05 / math.sqrt(2.0), friction=0.3)
        res = run_wall_friction_rows(rows, Path(workdir) / f"reduce_{flag}")
        if res["error"].iat[0]:
            raise RuntimeError(res["error"].iat[0])
        out[flag] = float(res["vx"].iat[0])
    row = {"behaviour": "tangential_reduce: documented 'on' = the tangential model does not see the cohesive "
                        "force; the code's 'on' adds it to the Fn of the Coulomb cap (backwards)",
           "size measured": f"oblique hertz + sjkr impact: tangential rebound speed {out[False]:.6f} m/s off, "
                            f"{out[True]:.6f} m/s on ({out[True] / out[False] - 1:+.2%}); the cap is "
                            "mu abs(Fn + F_coh): "
                            "lower while the elastic force dominates, higher where the net force is attractive",
           "source": "cohesion_model_sjkr.h:72, 100; tangential_model_history.h:175 (doc gran_cohesion_sjkr.txt:16-18)",
           "what removes it / what to do": "read 'on' as 'the Coulomb cap sees cohesion'; default off: mu Fn of "
                                           "the elastic force alone"}
    return row, out


def measure_hooke_softening(workdir):
    """hooke + sjkr on a wall (no gravity): e at two speeds below the zero-stiffness k (the same: a softer
    linear spring), and the depth the sphere sinks to past it (closed form ``2R - kn / (pi k)``)."""
    base = _wall_rows(dict(cohesion="sjkr", cohesion_energy_density=0.0, tangential_reduce=False), 0.05, 1e-8, 1,
                      law=HOOKE)
    kn = float(base["kappa"].iat[0])
    k0 = kn / (2.0 * math.pi * R)  # the linear spring's stiffness cancelled at small overlap
    e = {}
    for v in (0.02, 0.1):
        e[v], _ = _e_wall(dict(cohesion="sjkr", cohesion_energy_density=0.5 * k0, tangential_reduce=False), v,
                          Path(workdir) / f"soft_{v}", law=HOOKE, n_steps=30000)
    e_dry, _ = _e_wall(dict(cohesion="sjkr", cohesion_energy_density=0.0, tangential_reduce=False), 0.1,
                       Path(workdir) / "dry", law=HOOKE, n_steps=30000)
    k = 1.2 * k0
    _, z = _e_wall(dict(cohesion="sjkr", cohesion_energy_density=k, tangential_reduce=False), 0.02,
                   Path(workdir) / "sink", law=HOOKE, n_steps=300000)
    depth = R - z
    closed = 2 * R - kn / (math.pi * k)  # kn d = k pi (2 R d - d^2): the resting overlap past zero stiffness
    row = {"behaviour": "sjkr/sjkr2 with hooke: only a softer linear spring (kn - 2 pi R k), no sticking speed; "
                        "past k = kn / (2 pi R) the spring is attractive and the sphere sinks",
           "size measured": f"kn = {kn:.4g} N/m, zero stiffness at k = {k0:.4g} J/m^3; at 0.5 of it e = "
                            f"{e[0.02]:.6f} at 0.02 m/s and {e[0.1]:.6f} at 0.1 m/s (dry {e_dry:.6f}); at 1.2 of it "
                            f"the sphere sinks to an overlap of {depth:.4e} m = {depth / R:.3f} R (sjkr's closed form "
                            f"2R - kn/(pi k) = {closed:.4e} m; sjkr2 has no bound)",
           "source": "cohesion_model_sjkr.h:96-99, cohesion_model_sjkr2.h:96-100 (doc: 'may not be appropriate for "
                     "the Hookean styles')",
           "what removes it / what to do": "use hertz with sjkr/sjkr2 (a sticking speed; mastercurve calibrate "
                                           "--cohesion); with hooke keep k well below kn / (2 pi R)"}
    return row, {"kn": kn, "k_zero": k0, "e": e, "e_dry": e_dry, "depth_m": depth, "closed_m": closed}


MEASURES = (measure_walls, measure_small_particles, measure_contact_angle, measure_liquid_content,
            measure_separation_ratios, measure_tangential_reduce, measure_hooke_softening)


def behaviours_table(workdir):
    """All rows (a list of dicts with :data:`COLUMNS`) and the raw figures of each measure."""
    rows, raw = [], {}
    for fn in MEASURES:
        got, figures = fn(Path(workdir) / fn.__name__)
        rows.extend(got if isinstance(got, list) else [got])
        raw[fn.__name__] = figures
    return rows, raw


def markdown(rows):
    """The table in markdown."""
    lines = ["| " + " | ".join(COLUMNS) + " |", "| " + " | ".join("---" for _ in COLUMNS) + " |"]
    for r in rows:
        lines.append("| " + " | ".join(str(r[c]).replace("|", "/") for c in COLUMNS) + " |")
    return "\n".join(lines)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    workdir = Path(argv[0]) if argv else Path(tempfile.mkdtemp(prefix="cohesion_behaviours_"))
    rows, _ = behaviours_table(workdir)
    print(markdown(rows))


if __name__ == "__main__":
    main()
