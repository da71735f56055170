"""Run LIGGGHTS on the cohesion skeletons: one sphere on the plane ``z = 0`` (``cohesion_wall.in``) or two
spheres head-on (``cohesion_pair.in``), each with a normal law's fragment (``contact_*.in``) and a cohesion
fragment (``contact_cohesion_*.in``).

The caller gives the values of the two fragments (typed deck values only, :func:`mastercurve.io.deck.render`);
this module renders the three files into ``workdir``, runs LIGGGHTS and reads the final frame (17 digits),
with ``series_every > 0`` the time series, and for the liquid-bridge models each atom's ``surfaceLiquidContent``
after the run (``liquid.dump``, 17 digits; :func:`liquid_of`).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pandas as pd

from ..models.deckvalues import FileName, Table
from .deck import read_template, render
from .dump import DumpError, read_frames, read_last_frame
from .runner import LiggghtsError, run_liggghts

SKELETONS = {"wall": "cohesion_wall.in", "pair": "cohesion_pair.in", "wall_friction": "cohesion_wall_friction.in",
             "wall_mesh": "cohesion_wall_mesh.in"}  # wall_mesh reads plane.stl from the run directory
LIQUID_SKELETONS = ("wall", "pair")  # the skeletons that write the liquid per atom (liquid_file)
LIQUID_FILE = "liquid.dump"


def run_cohesion_deck(workdir, scene, scene_values, contact_template, contact_values, cohesion_template,
                      cohesion_values, *, series_every=0, binary=None, label="cohesion"):
    """Render and run one cohesion deck; returns ``(last_frame, frames_of_series_or_None, log_path)``.

    ``scene``: ``"wall"`` or ``"pair"``; ``scene_values``: the skeleton's values but the file names and
    ``series_every``; ``contact_template``/``cohesion_template``: the fragments' file names in
    ``liggghts_templates/`` with their values.  :class:`~mastercurve.io.runner.LiggghtsError` on a failed run
    (a crash of LIGGGHTS is reported there, with its log).
    """
    workdir = Path(workdir)
    deck = render_cohesion_deck(workdir, scene, scene_values, contact_template, contact_values, cohesion_template,
                                cohesion_values, series_every=series_every)
    log = run_liggghts(deck, workdir, workdir / "liggghts.log", binary=binary, label=label)
    last = read_last_frame(workdir / "final.dump")
    series = read_frames(workdir / "series.dump") if series_every > 0 else None
    return last, series, log


def render_cohesion_deck(workdir, scene, scene_values, contact_template, contact_values, cohesion_template,
                         cohesion_values, *, series_every=0):
    """Render the three files of one cohesion deck into ``workdir`` (``run.in``, ``contact.in``, ``cohesion.in``;
    the dumps ``final.dump``, ``series.dump`` go there too); returns the path of ``run.in``."""
    if scene not in SKELETONS:
        raise ValueError(f"scene {scene!r}: one of {sorted(SKELETONS)}")
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "contact.in").write_text(render(read_template(contact_template), contact_values))
    (workdir / "cohesion.in").write_text(render(read_template(cohesion_template), cohesion_values))
    values = dict(scene_values, contact_deck=FileName("contact.in"), cohesion_deck=FileName("cohesion.in"),
                  dump_file=FileName("final.dump"), series_file=FileName("series.dump"), series_every=int(series_every))
    if scene in LIQUID_SKELETONS:
        values["liquid_file"] = FileName(LIQUID_FILE)
        (workdir / LIQUID_FILE).unlink(missing_ok=True)  # a dry model writes none: no stale file is read
    deck = workdir / "run.in"
    deck.write_text(render(read_template(SKELETONS[scene]), values))
    return deck


def liquid_of(workdir, n_atoms):
    """Each atom's ``surfaceLiquidContent`` (by id, ``n_atoms`` of them) from ``workdir/liquid.dump``, or NaN
    where the model keeps no liquid (sjkr, sjkr2: no file)."""
    path = Path(workdir) / LIQUID_FILE
    if not path.exists():
        return np.full(n_atoms, np.nan)
    frame = read_last_frame(path)
    order = np.argsort(frame.columns["id"])
    values = np.asarray(frame.columns["f_surfaceLiquidContent"], dtype=float)[order]
    if values.size != n_atoms:
        raise DumpError(f"{path}: {values.size} atoms, expected {n_atoms}")
    return values


def fragments(row):
    """The normal law's and the cohesion model's fragment (file, values) of one prepared row (2 atom types)."""
    from ..models import LAWS
    from ..models.cohesion import MODELS
    law, coh = LAWS[row["model"].iat[0]], MODELS[row["cohesion"].iat[0]]
    contact = dict(law.deck_values(row, 2), limit_force=bool(row["limit_force"].iat[0]))
    return law.template, contact, coh.template, coh.deck_values(row, 2)


def run_wall_rows(rows, workdir, binary=None, series_every=0):
    """LIGGGHTS' final ``(z, vz)`` and liquid ``liquid_i`` (NaN for sjkr, sjkr2) of each prepared wall row
    (``models.cohesion_cases``), one deck per row in
    ``workdir/row_<k>``; a failed run gives NaN and its error in ``error`` (the other rows are still run)."""
    return _run_rows("wall", rows, workdir, binary, series_every)


def _run_rows(scene, rows, workdir, binary, series_every):
    """:func:`run_wall_rows` / :func:`run_pair_rows`: one deck of ``scene`` per row, its final state by
    :data:`_SCENE_IO`, NaN and the error where a run fails."""
    scene_of, final_of, columns = _SCENE_IO[scene]
    out = []
    for k in range(len(rows)):
        row, rundir = rows.iloc[[k]], Path(workdir) / f"row_{k}"
        try:
            last, _, _ = run_cohesion_deck(rundir, scene, scene_of(row), *fragments(row), binary=binary,
                                           series_every=series_every, label=f"{scene} row {k}")
            out.append(final_of(last, rundir))
        except (LiggghtsError, DumpError) as err:
            out.append(dict.fromkeys(columns, np.nan) | {"error": str(err)})
    return pd.DataFrame(out)


def _wall_scene(row):
    d = float(row["diameter"].iat[0])
    return dict(diameter=d, density=float(row["rho"].iat[0]), z0=0.5 * d + float(row["gap0"].iat[0]),
                vz0=-float(row["impact_speed"].iat[0]), gravity=float(row["gravity"].iat[0]),
                dt=float(row["dt"].iat[0]), n_steps=int(row["n_steps"].iat[0]), box=_box(row),
                skin=float(row["skin"].iat[0]) if "skin" in row else 0.5 * d)


def _wall_final(last, rundir):
    liquid = liquid_of(rundir, 1)
    return {"z": float(last.columns["z"][0]), "vz": float(last.columns["vz"][0]), "liquid_i": float(liquid[0]),
            "error": ""}


def _pair_scene(row):
    di, dj = float(row["diameter"].iat[0]), float(row["diameter_j"].iat[0])
    return dict(diameter_i=di, diameter_j=dj, density_i=float(row["rho"].iat[0]),
                density_j=float(row["rho_j"].iat[0]), xi0=0.0,
                xj0=0.5 * di + 0.5 * dj + float(row["gap0"].iat[0]), vxi0=float(row["impact_speed"].iat[0]),
                dt=float(row["dt"].iat[0]), n_steps=int(row["n_steps"].iat[0]), box=_box(row),
                skin=float(row["skin"].iat[0]) if "skin" in row else 0.5 * min(di, dj))


def _pair_final(last, rundir):
    order = np.argsort(last.columns["id"])
    x, vx = last.columns["x"][order], last.columns["vx"][order]
    liquid = liquid_of(rundir, 2)
    return {"x_i": float(x[0]), "vx_i": float(vx[0]), "x_j": float(x[1]), "vx_j": float(vx[1]),
            "liquid_i": float(liquid[0]), "liquid_j": float(liquid[1]), "error": ""}


# scene -> (its skeleton's values of one row, its final state from the last frame and the run directory, the
# state's columns)
_SCENE_IO = {"wall": (_wall_scene, _wall_final, ("z", "vz", "liquid_i")),
             "pair": (_pair_scene, _pair_final, ("x_i", "vx_i", "x_j", "vx_j", "liquid_i", "liquid_j"))}


def run_batched(parts, workdir, binary=None, label="cohesion batch", while_running=None, timings=None):
    """LIGGGHTS' final states of several one-row cohesion decks in one LIGGGHTS process.

    ``parts``: ``[(scene, rows)]`` with ``scene`` ``"wall"`` or ``"pair"`` and one prepared row each.  Part k is
    rendered into ``workdir/k/row_0`` and ``workdir/batch.in`` runs them in turn (``shell cd`` into the part's
    directory, ``include run.in``, ``clear``): each simulation is the one :func:`run_wall_rows` /
    :func:`run_pair_rows` would run alone (the same final bits).  If the batch fails, every part is run again
    in its own process, so a crash stays in its part.  Returns one DataFrame per part, as those functions.
    ``while_running``: the caller's work while the batch's LIGGGHTS runs (once, also if the batch fails:
    :func:`~mastercurve.io.runner.run_liggghts`); ``timings`` (a dict) gets ``process``, the wall seconds of
    LIGGGHTS' processes (those of the parts run alone, with their decks and dumps), and ``overlap``.
    """
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    lines = []
    for k, (scene, rows) in enumerate(parts):
        scene_values = _SCENE_IO[scene][0](rows)
        render_cohesion_deck(workdir / str(k) / "row_0", scene, scene_values, *fragments(rows))
        lines += [f"shell cd {k}/row_0", "include run.in", "clear", "shell cd ../.."]
    deck = workdir / "batch.in"
    deck.write_text("# check's cohesion decks, one after the other (mastercurve.io.cohesion_run.run_batched)\n"
                    + "\n".join(lines) + "\n")
    process = {"process": 0.0, "overlap": 0.0}
    try:
        run_liggghts(deck, workdir, workdir / "liggghts.log", binary=binary, label=label,
                     while_running=while_running, timings=process)
        out = []
        for k, (scene, _) in enumerate(parts):
            rundir = workdir / str(k) / "row_0"
            last = read_last_frame(rundir / "final.dump")
            out.append(pd.DataFrame([_SCENE_IO[scene][1](last, rundir)]))
    except (LiggghtsError, DumpError):  # one part failed: each alone, so the others keep their measurement
        start = time.perf_counter()
        out = [(run_wall_rows if scene == "wall" else run_pair_rows)(rows, workdir / str(k), binary=binary)
               for k, (scene, rows) in enumerate(parts)]
        process["process"] += time.perf_counter() - start
    if timings is not None:
        timings.update(process)
    return out


def run_pair_rows(rows, workdir, binary=None, series_every=0):
    """LIGGGHTS' final ``(x_i, vx_i, x_j, vx_j)`` and liquid ``(liquid_i, liquid_j)`` of each prepared head-on row,
    as :func:`run_wall_rows`."""
    return _run_rows("pair", rows, workdir, binary, series_every)


def _box(row):
    """Half width of the box: room for the spheres and for the run's travel at the impact speed."""
    d = float(max(row["diameter"].iat[0], row["diameter_j"].iat[0] if "diameter_j" in row else 0.0))
    travel = 2.0 * float(row["impact_speed"].iat[0]) * float(row["dt"].iat[0]) * int(row["n_steps"].iat[0])
    return 4.0 * d + travel + float(row["gap0"].iat[0])


def run_wall_friction_rows(rows, workdir, binary=None):
    """LIGGGHTS' final ``(x, z, vx, vz, omegay)`` of prepared wall rows hitting the wall obliquely (column
    ``tangential_speed``) with ``tangential history`` and ``friction`` (``cohesion_wall_friction.in``)."""
    out = []
    for k in range(len(rows)):
        row = rows.iloc[[k]]
        d = float(row["diameter"].iat[0])
        mu = float(row["friction"].iat[0])
        scene = dict(diameter=d, density=float(row["rho"].iat[0]), z0=0.5 * d + float(row["gap0"].iat[0]),
                     vz0=-float(row["impact_speed"].iat[0]), vx0=float(row["tangential_speed"].iat[0]),
                     friction_table=Table([0.0, mu, mu, 0.0]), gravity=float(row["gravity"].iat[0]),
                     dt=float(row["dt"].iat[0]), n_steps=int(row["n_steps"].iat[0]), box=_box(row) + 0.01, skin=0.5 * d)
        try:
            last, _, _ = run_cohesion_deck(Path(workdir) / f"row_{k}", "wall_friction", scene, *fragments(row),
                                           binary=binary, label=f"wall friction row {k}")
            c = last.columns
            out.append({name: float(c[name][0]) for name in ("x", "z", "vx", "vz", "omegay")} | {"error": ""})
        except (LiggghtsError, DumpError) as err:
            out.append({"x": np.nan, "z": np.nan, "vx": np.nan, "vz": np.nan, "omegay": np.nan, "error": str(err)})
    return pd.DataFrame(out)


def run_scene_rows(rows, workdir, binary=None):
    """LIGGGHTS' final state of plan rows of the scenes ``cohesion_wall`` / ``cohesion_pair``
    (:mod:`mastercurve.models.cohesion_scenes`): ``case_id``, the scene's state columns and ``error`` (a failed run
    gives NaN and its message; the other rows are still run), one deck per row in ``workdir/case_<id>``."""
    from ..models.cohesion_scenes import is_pair, scene_of

    rows = rows.reset_index(drop=True)
    scene = scene_of(rows)
    parts = []
    for k in range(len(rows)):
        one = rows.iloc[[k]]
        case = int(one["case_id"].iat[0])
        run = run_pair_rows if is_pair(one) else run_wall_rows
        out = run(one, Path(workdir) / f"case_{case}", binary=binary)
        out.insert(0, "case_id", case)
        parts.append(out)
    states = pd.concat(parts, ignore_index=True)
    return states[["case_id", *scene.state_columns, "error"]]
