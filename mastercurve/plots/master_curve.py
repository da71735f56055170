"""Figures: the master curve (paper Fig. 2) and the three sweeps (paper Fig. 1)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..io.files import atomic_path  # noqa: E402
from ..models import DEFAULT_LAW, FITTED_SCENES, LAWS  # noqa: E402
from ..physics.linear import (PI_CRITICAL, restitution_limit_force_of_damping_ratio,  # noqa: E402
                             restitution_of_damping_ratio)
from ..physics.paper import restitution_eq11, restitution_eq14_of_pi  # noqa: E402
from ..studies.precision import COST_SLOPE_MIN_STEPS, cost_slope  # noqa: E402

PI_AXIS_MAX = 1.6  # past critical damping (1.447); beyond it every case is stuck at e = 0
MASTER_CURVE_MARGINS = {"left": 0.06, "right": 0.985, "bottom": 0.11, "top": 0.935, "wspace": 0.13}
SWEEP_PARAMETERS = {"kappa": ("kappa", "N/m"), "rho": ("rho", "kg/m^3"), "diameter": ("D", "m")}


def _curve_values(pi_max, fit_coefficients=None):
    """``(Pi, [(e, style, width, label), ...])``: the closed-form curves of Fig. 2, computed once for both panels."""
    pi = np.linspace(0.0, pi_max, 801)
    curves = [(restitution_of_damping_ratio(pi / PI_CRITICAL), "k-", 1.2, "exact, no gravity (Tsuji)"),
              (restitution_limit_force_of_damping_ratio(pi / PI_CRITICAL), "C5-", 1.0,
               "exact, no gravity, limitForce on"),
              (restitution_eq11(pi), "C1--", 1.2, "paper eq 11"),
              (restitution_eq14_of_pi(pi), "C2:", 1.5, "paper eq 14")]
    if fit_coefficients is not None:
        curves.append((restitution_eq11(pi, fit_coefficients), "C3-.", 1.0, "cubic fitted to LIGGGHTS"))
    return pi, curves


def _curves(ax, curve_values):
    pi, curves = curve_values
    for e, style, width, label in curves:
        ax.plot(pi, e, style, lw=width, label=label)


def master_curve_figure(cases, fit_coefficients, path):
    """e against Pi for every case: LIGGGHTS, the NumPy replica, exact, eq 11, eq 14; linear and log e."""
    contact = cases[cases["scene"].isin(FITTED_SCENES)]
    lf = contact["limit_force"].astype(bool)
    ok = contact[(contact["status"] == "ok") & ~lf]
    stuck = contact[(contact["status"] == "stuck") & ~lf]
    invalid = contact[contact["status"] == "invalid"]
    limited = contact[(contact["status"] == "ok") & lf]
    pi_max = PI_AXIS_MAX
    # fixed margins: constrained layout measured every tick label again, 0.2 s on the run's last stretch
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw=MASTER_CURVE_MARGINS)
    curve_values = _curve_values(pi_max, fit_coefficients)
    for ax, log in zip(axes, (False, True)):
        _curves(ax, curve_values)
        ax.plot(ok["Pi"], ok["e_liggghts"], "o", mfc="none", mec="C0", ms=5, label=f"LIGGGHTS ({len(ok)} ok)")
        ax.plot(ok["Pi"], ok["e_numpy"], "+", color="C4", ms=4, label="NumPy replica of LIGGGHTS")
        ax.plot(ok["Pi"], ok["e_exact"], ".", color="k", ms=2, label="exact with gravity")
        if len(limited):
            ax.plot(limited["Pi"], limited["e_liggghts"], "s", mfc="none", mec="C5", ms=4,
                    label=f"LIGGGHTS, limitForce on ({len(limited)})")
        if not log:
            ax.plot(stuck["Pi"], np.zeros(len(stuck)), "v", color="C7", ms=4, label=f"stuck, e = 0 ({len(stuck)}, "
                    f"{int((stuck['Pi'] > pi_max).sum())} beyond the axis)")
            if len(invalid):
                ax.plot(invalid["Pi"], invalid["e_exact"], "x", color="C3", ms=5,
                        label=f"invalid: overlap > radius ({len(invalid)})")
        ax.axvline(PI_CRITICAL, color="0.6", lw=0.8)
        ax.set_xlabel(r"$\Pi = \eta / \sqrt{\rho \kappa D^3}$")
        ax.set_xlim(0.0, pi_max)
    axes[0].set_ylim(-0.05, 1.05)
    axes[0].set_ylabel(r"coefficient of restitution $e = \sqrt{h / h_0}$")
    axes[0].set_title("Master curve (Lim 2008, Fig. 2)")
    axes[0].legend(fontsize=7, loc="upper right")
    axes[1].set_yscale("log")
    axes[1].set_ylim(1e-4, 1.5)
    axes[1].set_title(r"low-$e$ end (log scale); grey line: critical damping")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=130)
    plt.close(fig)


def sweep_figure(cases, sweep_groups, path):
    """e against eta for each sweep group (one panel each), LIGGGHTS points over the exact curve."""
    groups = [g for g in sweep_groups if (cases["group"] == g).any()]
    width_in, height_in = 5.0 * max(len(groups), 1), 4.5
    # fixed margins (in inches, so any number of panels fits): constrained layout took 0.2 s on the last stretch
    fig, axes = plt.subplots(1, max(len(groups), 1), figsize=(width_in, height_in), squeeze=False,
                             gridspec_kw={"left": 0.6 / width_in, "right": 1.0 - 0.15 / width_in, "wspace": 0.22,
                                          "bottom": 0.55 / height_in, "top": 1.0 - 0.7 / height_in})
    for ax, group in zip(axes[0], groups):
        rows = cases[(cases["group"] == group) & cases["scene"].isin(FITTED_SCENES)]
        varying = [c for c in SWEEP_PARAMETERS if rows[c].nunique() > 1]
        key = varying[0] if varying else "diameter"
        fixed = ", ".join(f"{SWEEP_PARAMETERS[c][0]} = {rows[c].iloc[0]:g} {SWEEP_PARAMETERS[c][1]}"
                          for c in SWEEP_PARAMETERS if c != key)
        for k, (value, curve) in enumerate(rows.groupby(key)):
            curve = curve.sort_values("eta")
            ax.plot(curve["eta"], curve["e_exact"], "-", color=f"C{k}", lw=1.0)
            good = curve[curve["status"] != "invalid"]
            ax.plot(good["eta"], good["e_liggghts"], "o", mfc="none", mec=f"C{k}", ms=4,
                    label=f"{SWEEP_PARAMETERS[key][0]} = {value:g} {SWEEP_PARAMETERS[key][1]}")
        ax.set_xlabel(r"damping coefficient $\eta$ (N s/m)")
        ax.set_ylabel("e")
        ax.set_title(f"{group}: {fixed}", fontsize=9)
        ax.set_ylim(-0.05, 1.05)
        ax.legend(fontsize=7, title="LIGGGHTS (o), exact (line)", title_fontsize=7)
    fig.suptitle("Calibration curves e(eta) (Lim 2008, Fig. 1)")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=130)
    plt.close(fig)


METHOD_STYLE = {"liggghts": ("C0", "o", "LIGGGHTS (velocity Verlet)"),
                "numpy_replica": ("C4", "+", "NumPy replica of LIGGGHTS' scheme"),
                "numpy_rk4_event": ("C3", "s", "NumPy RK4, contact end located")}


def work_precision_figure(records, path):
    """Error against cost (left), against steps per contact (middle); cost against steps per contact (right).

    LIGGGHTS' cost is its own loop time (time stepping net of start-up, from its
    log), the NumPy methods' the wall time of the call; LIGGGHTS' wall time per
    case, start-up included, is drawn dashed in the right panel where the records have it.
    """
    fig, axes = plt.subplots(1, 3, figsize=(18, 5.2), constrained_layout=True)
    for method, (color, marker, label) in METHOD_STYLE.items():
        rows = records[records["method"] == method]
        ladder = rows[rows["steps_per_contact"].notna()].sort_values("steps_per_contact")
        paper = rows[rows["dt_s"].notna()]
        axes[0].loglog(ladder["seconds_per_case"], ladder["err_max"], marker=marker, color=color, mfc="none",
                       label=label)
        axes[2].loglog(ladder["steps_per_contact"], ladder["seconds_per_case"], marker=marker, color=color,
                       mfc="none", label=f"{label}: slope {cost_slope(records, method):.2f}")
        if method == "liggghts" and "seconds_per_case_wall" in ladder:
            axes[2].loglog(ladder["steps_per_contact"], ladder["seconds_per_case_wall"], "--", color=color, lw=1,
                           label="LIGGGHTS wall time per case, start-up included")
        axes[1].loglog(ladder["steps_per_contact"], ladder["err_max"], marker=marker, color=color, mfc="none",
                       label=label)
        if len(paper):
            axes[0].loglog(paper["seconds_per_case"], paper["err_max"], "*", color=color, ms=14, mec="k",
                           label=f"{label.split(' (')[0].split(' of ')[0]} at the paper's dt = 1e-8 s")
    n = np.array([8.0, 8192.0])
    c = LAWS[DEFAULT_LAW].scheme_error_coefficient  # LIGGGHTS' error law for the paper's contact law
    axes[1].loglog(n, c / n, "k:", lw=1, label=rf"${c:g}\,N^{{-1}}$")
    axes[1].loglog(n, 0.5 * (8.0 / n) ** 4 * 1e-3, "k--", lw=1, label=r"$\propto N^{-4}$")
    axes[1].axhline(1e-4, color="0.5", lw=0.8)
    axes[0].axhline(1e-4, color="0.5", lw=0.8)
    cost_label = ("seconds per case of time stepping (LIGGGHTS: its log's loop time,\n"
                  "net of start-up; NumPy: wall time); minimum of repeats")
    axes[0].set_xlabel(f"cost: {cost_label}")
    axes[1].set_xlabel(r"steps per contact $N = t_c / \Delta t$")
    axes[2].set_xlabel(r"steps per contact $N = t_c / \Delta t$")
    axes[2].set_ylabel("cost: seconds per case (as in the left panel)")
    for ax, where in zip(axes, ("lower left", "best", "best")):
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=7, loc=where)
    for ax in axes[:2]:
        ax.set_ylabel(r"max $|e - e_{exact}|$ over the representative cases")
    axes[0].set_title("Work-precision (grey line: error target 1e-4)")
    axes[1].set_title("Convergence in the time step")
    axes[2].set_title(f"Cost of the time step (slopes: log-log fit for N >= {COST_SLOPE_MIN_STEPS})")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=130)
    plt.close(fig)
