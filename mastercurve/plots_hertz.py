"""Figure of the Hertzian master curve (results/master_curve_hertz.png)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .hertz_summary import LAMBDA_HERTZ_THEORY, linear_curve  # noqa: E402
from .physics.hertz import VISCOELASTIC_EXPONENT, restitution_hertz  # noqa: E402

SQRT_PI_OVER_6 = np.sqrt(np.pi / 6.0)


def master_curve_hertz_figure(hertz, linear, summary, path):
    """Four panels: Hertz e(Pi_H) beside the linear e(Pi); the collapse; hertz/stiffness raw and against alpha.

    ``hertz`` is the table of :func:`mastercurve.hertz_summary.hertz_table`,
    ``linear`` the linear rows of the same run's ``cases.csv`` (may be empty),
    ``summary`` the dict of :func:`mastercurve.hertz_summary.hertz_summary`.
    """
    ok = hertz[hertz["status"] == "ok"]
    hz = ok[(ok["model"] == "hertz") & ~ok["limit_force"].astype(bool)]
    hz_lf = ok[(ok["model"] == "hertz") & ok["limit_force"].astype(bool)]
    hs = ok[ok["model"] == "hertz_stiffness"]
    lin = linear[(linear["status"] == "ok") & ~linear["limit_force"].astype(bool)] if len(linear) else linear
    fig, axes = plt.subplots(2, 2, figsize=(13, 10), constrained_layout=True)
    pi = np.linspace(0.0, 1.6, 801)

    ax = axes[0, 0]
    ax.plot(pi, linear_curve(pi), "k-", lw=1.2, label="linear, exact, no gravity: e(Pi)")
    if len(lin):
        ax.plot(lin["Pi"], lin["e_liggghts"], "o", mfc="none", mec="k", ms=5, label=f"linear, LIGGGHTS ({len(lin)})")
    ax.plot(pi, linear_curve(LAMBDA_HERTZ_THEORY * pi), "C0--", lw=1.0,
            label=f"linear curve at lambda Pi_H, lambda = 2/sqrt(5) = {LAMBDA_HERTZ_THEORY:.4f}")
    for h0, rows in hz.groupby("h0"):
        ax.plot(rows["Pi_hertz"], rows["e_liggghts"], "s" if h0 < 0.5 else "^", mfc="none", ms=6,
                label=f"model hertz, LIGGGHTS, v0 = {rows['impact_speed'].iloc[0]:.2f} m/s ({len(rows)})")
    if len(hz_lf):
        ax.plot(hz_lf["Pi_hertz"], hz_lf["e_liggghts"], "D", mfc="none", mec="C5", ms=5,
                label=f"model hertz, limitForce on ({len(hz_lf)})")
        ax.plot(pi, linear_curve(LAMBDA_HERTZ_THEORY * pi, limit_force=True), "C5:", lw=1.0,
                label="linear limitForce curve at lambda Pi_H")
    ax.set_xlabel("Pi = eta / sqrt(rho kappa D^3) (linear);  Pi_H = c / sqrt(rho D^3 k_H) (Hertz)")
    ax.set_ylabel("e")
    ax.set_title("model hertz (Y, nu, rho, D, e, v0 varied) beside the linear curve")
    ax.legend(fontsize=7)
    ax.set_xlim(0, 1.6)
    ax.set_ylim(-0.02, 1.02)

    ax = axes[0, 1]
    ax.plot(pi, linear_curve(pi), "k-", lw=1.2, label="linear, exact, no gravity")
    if len(lin):
        ax.plot(lin["Pi"], lin["e_liggghts"], "o", mfc="none", mec="k", ms=5, label="linear, LIGGGHTS")
    c = summary.get("hertz", {}).get("collapse")
    if c:
        ax.plot(LAMBDA_HERTZ_THEORY * hz["Pi_hertz"], hz["e_liggghts"], "s", mfc="none", mec="C0", ms=6,
                label=f"model hertz, LIGGGHTS, at 2/sqrt(5) Pi_H: max residual {c['theory_residual']['max']:.1e}"
                      f" (gravity)\nRK4 without gravity: fitted lambda = "
                      f"{summary['hertz']['collapse_no_gravity']['lambda_fitted']:.6f}, max residual "
                      f"{summary['hertz']['collapse_no_gravity']['residual_max']:.0e}")
    cs = summary.get("hertz_stiffness", {}).get("collapse")
    if cs:
        ax.plot(cs["lambda_fitted"] * hs["Pi_hertz"], hs["e_liggghts"], "x", color="C3", ms=5,
                label=f"hertz/stiffness at its best lambda = {cs['lambda_fitted']:.4f}:\n"
                      f"max residual {cs['residual_max']:.3f} (no collapse)")
    ax.set_xlabel("Pi, or lambda Pi_H")
    ax.set_ylabel("e")
    ax.set_title("Collapse onto the linear curve by a constant rescaling of Pi_H")
    ax.legend(fontsize=7)
    ax.set_xlim(0, 1.6)
    ax.set_ylim(-0.02, 1.02)

    ax = axes[1, 0]
    for (group, h0), rows in hs.groupby(["group", "h0"]):
        rows = rows.sort_values("gamman_hertz")
        ax.plot(rows["gamman_hertz"] / rows["gamman_hertz"].max(), rows["e_liggghts"], "o-", ms=4, lw=0.8,
                label=f"{group}, v0 = {rows['impact_speed'].iloc[0]:.2f} m/s")
    ax.set_xlabel("gamman / largest gamman of the group (deck value)")
    ax.set_ylabel("e (LIGGGHTS)")
    ax.set_title("hertz/stiffness: e depends on the impact speed")
    ax.legend(fontsize=7)

    ax = axes[1, 1]
    alpha = np.linspace(0.0, max(3.3, float(hs["Pi_hertz"].max() / SQRT_PI_OVER_6) if len(hs) else 3.3), 34)
    ax.plot(alpha, restitution_hertz(alpha, VISCOELASTIC_EXPONENT, steps_per_contact=2000), "k-", lw=1.2,
            label="RK4, no gravity: s'' = -s^(3/2) - alpha s^(1/2) s'")
    sc = ax.scatter(hs["Pi_hertz"] / SQRT_PI_OVER_6, hs["e_liggghts"], c=np.log10(hs["impact_speed"]), s=22,
                    cmap="viridis", marker="o", label="hertz/stiffness, LIGGGHTS")
    fig.colorbar(sc, ax=ax, label="log10 v0 (m/s)")
    ax.set_xlabel("alpha = gamman m^(3/5) R^(1/5) v0^(1/5) / kn^(3/5)")
    ax.set_ylabel("e")
    ax.set_title("hertz/stiffness against its velocity group")
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=120)
    plt.close(fig)
