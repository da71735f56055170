"""Figures of the cohesion study: e against the impact speed, the cohesive master curve, the sticking speed's
convergence (``results/cohesion_*.csv``, :mod:`mastercurve.studies.cohesion_study`)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"sjkr": "tab:blue", "sjkr2": "tab:orange", "easo/capillary/viscous": "tab:green",
           "washino/capillary/viscous": "tab:red"}
MARKERS = {"sjkr": "o", "sjkr2": "s", "easo/capillary/viscous": "^", "washino/capillary/viscous": "v"}


def plot_impacts(impacts, path):
    """e against the impact speed, one panel per scene and normal law: LIGGGHTS (markers) and the DP5 reference
    (lines) per cohesion model; the legend says whether every replica case is bit-identical to LIGGGHTS."""
    panels = list(dict.fromkeys(zip(impacts["scene"], impacts["model"])))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 4.2), squeeze=False)
    for ax, (scene, model) in zip(axes[0], panels):
        part = impacts[(impacts["scene"] == scene) & (impacts["model"] == model)]
        for name, rows in part.groupby("cohesion", sort=False):
            rows = rows.sort_values("impact_speed")
            same = "bit-identical" if rows["bit_identical"].all() else "replica DIFFERS"
            ax.plot(rows["impact_speed"], rows["e_reference"], "-", color=COLOURS.get(name), lw=1.0)
            ax.plot(rows["impact_speed"], rows["e_liggghts"], MARKERS.get(name, "o"), color=COLOURS.get(name),
                    fillstyle="none", label=f"{name.split('/')[0]} ({same})")
        ax.set_xscale("log")
        ax.set_xlabel("impact speed (m/s)")
        ax.set_ylabel("e (0: stuck)")
        ax.set_title(f"{scene}, model {model} (lines: DP5 reference)")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_master(master, collapse, path):
    """The cohesive master curve: e (reference) against ``v / v_stick`` for every material, one colour per e, one
    panel per model; the title gives the largest spread of e over the materials."""
    models = list(dict.fromkeys(master["cohesion"]))
    fig, axes = plt.subplots(1, len(models), figsize=(5.5 * len(models), 4.2), squeeze=False)
    cmap = plt.get_cmap("viridis")
    restitutions = sorted(master["e_requested"].unique())
    for ax, name in zip(axes[0], models):
        part = master[master["cohesion"] == name]
        for k, e in enumerate(restitutions):
            colour = cmap(k / max(len(restitutions) - 1, 1))
            for j, (mat, rows) in enumerate(part[part["e_requested"] == e].groupby("material")):
                rows = rows.sort_values("speed_over_sticking")
                ax.plot(rows["speed_over_sticking"], rows["e_reference"], "-",
                        marker="osv^"[j % 4], color=colour, fillstyle="none", ms=5, lw=0.8,
                        label=f"e_dry {e:g}" if j == 0 else None)
        spread = collapse[collapse["cohesion"] == name]["spread_materials"].max()
        ax.set_xscale("log")
        ax.set_xlabel("v / v_stick")
        ax.set_ylabel("e (DP5 reference)")
        ax.set_title(f"hertz + {name} on a wall: {part['material'].nunique()} materials\n"
                     f"largest spread of e over materials {spread:.2g}")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_convergence(convergence, orders, path):
    """``|v_stick LIGGGHTS / v_stick reference - 1|`` against steps per contact, per case, with the fitted order
    in the legend (and whether the error changes sign, where a fitted order means little) and a first-order
    slope for the eye."""
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    for (scene, model, name), part in convergence.groupby(["scene", "model", "cohesion"], sort=False):
        part = part.sort_values("steps_per_contact")
        o = orders[(orders["scene"] == scene) & (orders["model"] == model) & (orders["cohesion"] == name)]
        p = float(o["order"].iloc[0]) if len(o) else np.nan
        note = "" if len(o) and bool(o["one_sign"].iloc[0]) else " (error changes sign)"
        ax.loglog(part["steps_per_contact"], np.abs(part["relative_error"]), "-" + MARKERS.get(name, "o"),
                  color=COLOURS.get(name), fillstyle="none" if scene.endswith("pair") else "full",
                  label=f"{scene.replace('cohesion_', '')} {model} + {name.split('/')[0]}: fitted order {p:.2f}{note}")
    n = np.array(sorted(convergence["steps_per_contact"].unique()), float)
    if n.size:
        top = float(np.abs(convergence["relative_error"]).max())
        ax.loglog(n, top * n[0] / n, "k:", lw=0.8, label="first order")
    ax.set_xlabel("steps per contact (contact time at the sticking speed / dt)")
    ax.set_ylabel("|v_stick LIGGGHTS / v_stick reference - 1|")
    ax.set_title("LIGGGHTS' sticking speed against the DP5 reference (sjkr under sjkr2)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
