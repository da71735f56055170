"""Figures of Chung & Ooi's tests: 1-3 (normal impacts), 4, 5/6, 7/8, and the convergence (speed against error).

Each panel shows LIGGGHTS (markers), its NumPy replica (crosses on the same
points: bit-identical) and the theory (lines: the rigid-body limit with
Coulomb friction at LIGGGHTS' own e_n, :mod:`mastercurve.physics.sliding`).
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..io.files import atomic_path  # noqa: E402
from ..physics.sliding import normalised_rebound  # noqa: E402

SETTING_MARKERS = {"defaults": "o", "textbook": "s"}
SETTING_LABELS = {"defaults": "LIGGGHTS defaults (tangential_damping on, limitForce off)",
                  "textbook": "tangential_damping off, limitForce on"}


def _save(fig, path):
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=130, format="png")
    plt.close(fig)


def test4_figure(table, path):
    """Test 4: e_t, rebound spin and contact-point rebound angle against the incidence angle."""
    t4 = table[table["test"] == 4]
    panels = [("e_t", "tangential restitution e_t = v_t' / v_t0"), ("spin", "rebound spin omega' [rad/s]"),
              ("rebound_angle", "rebound angle of the contact point [deg]")]
    fig, axes = plt.subplots(1, 3, figsize=(16, 5.2))
    colours = dict(zip(sorted(t4["material"].unique()), ("C0", "C3", "C2", "C1")))
    for ax, (q, label) in zip(axes, panels):
        for (material, setting), part in t4.groupby(["material", "setting"], sort=True):
            part = part.sort_values("incidence_deg")
            c = colours[material]
            ax.plot(part["incidence_deg"], part[f"{q}_liggghts"], SETTING_MARKERS.get(setting, "^"), color=c,
                    mfc="none" if setting == "textbook" else c, ms=6, label=f"LIGGGHTS, {material}, {setting}")
            ax.plot(part["incidence_deg"], part[f"{q}_replica"], "+", color="k", ms=5,
                    label="replica (bit-identical)" if (material, setting) == (sorted(colours)[0], "defaults") else None)
            if setting == "textbook":
                ax.plot(part["incidence_deg"], part[f"{q}_theory"], "-", color=c, lw=1,
                        label=f"theory (rigid limit, own e_n), {material}")
        thr = t4["threshold_rigid_deg"].iloc[0]
        ax.axvline(thr, color="grey", ls=":", lw=1)
        ax.set_xlabel("incidence angle [deg]")
        ax.set_ylabel(label)
    axes[0].legend(fontsize=7, loc="lower right")
    fig.suptitle(f"Chung & Ooi (2011) test 4: model hertz, tangential history, mu = {t4['friction'].iloc[0]:g}, "
                 f"e = {t4['e_requested'].iloc[0]:g}, {t4['normal_speed'].pow(2).add(t4['tangential_speed'].pow(2)).pow(0.5).iloc[0]:.3g} m/s; "
                 f"dotted: rigid sliding threshold {thr:.1f} deg", fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def tests56_figure(table, path):
    """Tests 5 and 6 on Chung & Ooi's normalised axes (signs for a positive slip), with the rigid limit."""
    part56 = table[table["test"].isin([5, 6])]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2))
    colours = {}
    for (test, material, setting), part in part56.groupby(["test", "material", "setting"], sort=True):
        c = colours.setdefault((test, material), f"C{len(colours)}")
        sign = np.sign(part["psi_in"])
        x = np.abs(part["psi_in"])
        for ax, q in zip(axes, ("psi_out", "spin_change")):
            ax.plot(x, sign * part[f"{q}_liggghts"], SETTING_MARKERS.get(setting, "^"), color=c,
                    mfc="none" if setting == "textbook" else c, ms=6,
                    label=f"LIGGGHTS, test {test} {material}, {setting}")
            ax.plot(x, sign * part[f"{q}_replica"], "+", color="k", ms=5)
    for (test, material), c in colours.items():
        rows = part56[(part56["test"] == test) & (part56["material"] == material)]
        e = rows["e_requested"].iloc[0]
        grid = np.linspace(0.0, float(np.abs(rows["psi_in"]).max()), 400)
        psi_out, spin = normalised_rebound(grid, e)
        axes[0].plot(grid, psi_out, "-", color=c, lw=1, label=f"rigid limit, e = {e:g} (test {test})")
        axes[1].plot(grid, spin, "-", color=c, lw=1)
    _normalised_axes(axes[0], axes[1], "  (contact-point recoil)")
    axes[0].legend(fontsize=7)
    fig.suptitle("Chung & Ooi (2011) tests 5 (tangential speed varied) and 6 (spin only): model hertz, "
                 "tangential history", fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def _normalised_axes(ax_psi, ax_spin, psi_note=""):
    """Chung & Ooi's normalised axes: psi_in against psi_out (``ax_psi``) and the normalised spin change."""
    for ax in (ax_psi, ax_spin):
        ax.set_xlabel("psi_in = |u_0| / (mu v_n0)")
        ax.set_xscale("symlog", linthresh=1.0)
    ax_psi.set_ylabel("psi_out = u' / (mu v_n')" + psi_note)
    ax_spin.set_ylabel("R (omega' - omega_0) / (mu v_n0)")


def convergence_figure(records, summary, path):
    """Max error in e_t and spin against steps per contact (left) and LIGGGHTS' stepping time (right)."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    target = summary["error_target"]
    for k, (name, part) in enumerate(records.groupby("setting", sort=False)):
        for q, style in (("e_t", "-o"), ("spin", "--s")):
            r = part[part["quantity"] == q].sort_values("steps_per_contact")
            p = summary["settings"][name][q]["order"]
            axes[0].loglog(r["steps_per_contact"], r["error_max"], style, color=f"C{k}", ms=4,
                           label=f"{name}, {q} (order {p:.2f})")
            axes[1].loglog(r["liggghts_stepping_s_per_case"], r["error_max"], style, color=f"C{k}", ms=4)
    for ax in axes:
        ax.axhline(target, color="grey", ls=":", lw=1)
        ax.set_ylabel("max over angles |x - x_ref| (x = e_t, omega R / v)")
    axes[0].axvline(summary["default_steps_per_contact"], color="grey", ls="-.", lw=1)
    axes[0].set_xlabel("steps per contact time N")
    axes[1].set_xlabel("LIGGGHTS time stepping per case [s]")
    axes[0].legend(fontsize=7)
    fig.suptitle(f"Oblique impact on LIGGGHTS (replica bit-identical): error against steps per contact; "
                 f"{target:g} needs {summary['default_steps_per_contact']} steps per contact (damped settings)",
                 fontsize=10)
    fig.tight_layout()
    _save(fig, path)


PEAK_PANELS = (("contact_time_s", "contact duration (steps with a force x dt)"),
               ("contact_time_interp_s", "contact duration (overlap zero crossings interpolated)"),
               ("overlap_max_m", "peak overlap"), ("force_max_N", "peak contact force"))


def tests123_figure(table, path):
    """Tests 1, 2 (measured/Hertz - 1 of duration, overlap, force) and test 3 (e_n out against e in)."""
    fig, axes = plt.subplots(1, 5, figsize=(22, 4.8), gridspec_kw={"width_ratios": [1, 1, 1, 1, 1.4]})
    t12 = table[table["test"].isin([1, 2])].sort_values(["test", "material"])
    labels = [f"test {t}\n{m}" for t, m in zip(t12["test"], t12["material"])]
    x = np.arange(len(t12))
    for ax, (q, title) in zip(axes[:4], PEAK_PANELS):
        theory = t12[f"{q}_theory"].to_numpy()
        ax.axhline(0.0, color="k", lw=1, label="Hertz closed form")
        ax.plot(x, t12[f"{q}_liggghts"] / theory - 1.0, "o", color="C0", ms=8, label="LIGGGHTS")
        ax.plot(x, t12[f"{q}_replica"] / theory - 1.0, "+", color="k", ms=10, label="replica (bit-identical)")
        if q == "contact_time_s":
            res = (t12["time_resolution_s"] / t12["contact_time_s_theory"]).to_numpy()
            ax.fill_between(x, -res, res, color="grey", alpha=0.2, step="mid", label="+- one step")
        ax.set_xticks(x, labels, fontsize=7)
        ax.set_title(title, fontsize=9)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    axes[0].set_ylabel("measured / theory - 1")
    axes[0].legend(fontsize=7)
    ax = axes[4]
    t3 = table[table["test"] == 3]
    colours = dict(zip(sorted(t3["material"].unique()), ("C0", "C3")))
    ax.plot([0, 1], [0, 1], "-", color="grey", lw=1, label="requested (Chung & Ooi's theory)")
    for (material, setting), part in t3.groupby(["material", "setting"], sort=True):
        part = part.sort_values("e_requested")
        c = colours[material]
        ax.plot(part["e_requested"], part["e_n_liggghts"], SETTING_MARKERS.get(setting, "^"), color=c,
                mfc="none" if setting == "textbook" else c, ms=7, label=f"LIGGGHTS, {material}, {setting}")
        ax.plot(part["e_requested"], part["e_n_replica"], "+", color="k", ms=6)
    for setting, part in t3.groupby("setting"):
        part = part.drop_duplicates("e_requested").sort_values("e_requested")
        ax.plot(part["e_requested"], part["e_n_theory"], "--" if part["limit_force"].iloc[0] else ":", color="k",
                lw=1, label=f"LIGGGHTS' law, dt -> 0 ({setting}: limitForce "
                            f"{'on' if part['limit_force'].iloc[0] else 'off'})")
    ax.set_xlabel("requested coefficient of restitution e")
    ax.set_ylabel("measured e_n = v_n' / v_n0")
    ax.set_title("test 3: restitution varied", fontsize=9)
    ax.legend(fontsize=7)
    n = table.loc[table["test"].isin([1, 2, 3]), "steps_per_contact"].min()
    fig.suptitle(f"Chung & Ooi (2011) tests 1 (two spheres), 2 (sphere on plane), elastic, and 3 (restitution): "
                 f"model hertz, {n:.0f} steps per contact, series dumped every step", fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def tests78_figure(table, path):
    """Test 7: rebound spin and tangential velocity against the initial spin (theory: unchanged, zero); test 8 on
    the normalised axes of tests 5/6 with the rigid two-sphere limit."""
    fig, axes = plt.subplots(1, 4, figsize=(21, 5))
    t7 = table[table["test"] == 7]
    colours = {}
    for (material, setting), part in t7.groupby(["material", "setting"], sort=True):
        c = colours.setdefault(("7", material), f"C{len(colours)}")
        part = part.sort_values("spin0")
        for ax, q in zip(axes[:2], ("spin", "v_t")):
            ax.plot(part["spin0"], part[f"{q}_liggghts"], SETTING_MARKERS.get(setting, "^"), color=c,
                    mfc="none" if setting == "textbook" else c, ms=6, label=f"LIGGGHTS, {material}, {setting}")
            ax.plot(part["spin0"], part[f"{q}_replica"], "+", color="k", ms=5)
    if len(t7):
        grid = np.linspace(0.0, float(t7["spin0"].max()), 50)
        axes[0].plot(grid, grid, "-", color="grey", lw=1, label="theory: no slip, spin unchanged")
        axes[1].plot(grid, 0 * grid, "-", color="grey", lw=1, label="theory: 0")
    axes[0].set_xlabel("initial spin omega_0 [rad/s]")
    axes[0].set_ylabel("rebound spin omega' [rad/s]")
    axes[1].set_xlabel("initial spin omega_0 [rad/s]")
    axes[1].set_ylabel("rebound tangential centre velocity [m/s]")
    axes[0].set_title("test 7: identical spheres, equal and opposite spins", fontsize=9)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    t8 = table[table["test"] == 8]
    for (material, setting), part in t8.groupby(["material", "setting"], sort=True):
        c = colours.setdefault(("8", material), f"C{len(colours)}")
        sign = np.sign(part["psi_in"])
        for ax, q in zip(axes[2:], ("psi_out", "spin_change")):
            ax.plot(np.abs(part["psi_in"]), sign * part[f"{q}_liggghts"], SETTING_MARKERS.get(setting, "^"),
                    color=c, mfc="none" if setting == "textbook" else c, ms=6,
                    label=f"LIGGGHTS, {material}, {setting}")
            ax.plot(np.abs(part["psi_in"]), sign * part[f"{q}_replica"], "+", color="k", ms=5)
            part = part.assign(x=np.abs(part["psi_in"])).sort_values("x")
            ax.plot(part["x"], np.sign(part["psi_in"]) * part[f"{q}_theory"], "--" if setting == "textbook" else "-",
                    color="grey", lw=1, label=f"rigid two-sphere limit, own e_n ({setting})"
                    if material == t8["material"].min() else None)
    _normalised_axes(axes[2], axes[3])
    axes[2].set_title("test 8: small sphere, spin only, onto a large heavy one", fontsize=9)
    axes[2].legend(fontsize=7)
    fig.suptitle("Chung & Ooi (2011) tests 7 and 8 (two spheres, oblique_spheres scene): model hertz, tangential "
                 "history; markers LIGGGHTS, crosses replica, lines theory", fontsize=10)
    fig.tight_layout()
    _save(fig, path)
