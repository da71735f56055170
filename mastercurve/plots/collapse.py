"""Figure of the laws with a Pi group of their own against the master curve (results/master_curve_hertz.png).

Generic over :data:`mastercurve.models.LAWS`: a law that states a collapse
constant is drawn at ``lambda Pi`` on the linear curve, one that does not
against its own damping group ``alpha`` beside its gravity-free reference.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..io.files import atomic_path  # noqa: E402
from ..studies.collapse import SQRT_PI_OVER_6, linear_curve, own_group_laws, summary_key  # noqa: E402
from .master_curve import PI_AXIS_MAX  # noqa: E402

MARKERS = ("s", "^", "D", "v", "P", "X")


def _series(table):
    """``(law, limit_force, ok rows, style)`` of every law and criterion in ``table``, in registry order."""
    ok = table[table["status"] == "ok"]
    out = []
    for law in (law for law in own_group_laws() if (table["model"] == law.name).any()):
        rows = ok[ok["model"] == law.name]
        for lf in (False, True):
            part = rows[rows["limit_force"].astype(bool) == lf]
            if len(part):
                style = dict(marker=MARKERS[len(out) % len(MARKERS)], color=f"C{len(out)}", ls="none", mfc="none",
                             ms=5)
                out.append((law, lf, part, style))
    return out


def _label(law, lf, rows):
    return f"model {law.name}{', limitForce on' if lf else ''} ({len(rows)})"


def _linear(ax, linear, limit_force_too):
    pi = np.linspace(0.0, PI_AXIS_MAX, 801)
    ax.plot(pi, linear_curve(pi), "k-", lw=1.2, label="linear, exact, no gravity: e(Pi)")
    if limit_force_too:
        ax.plot(pi, linear_curve(pi, limit_force=True), "k:", lw=1.0, label="linear, limitForce on, no gravity")
    lin = linear[(linear["status"] == "ok") & ~linear["limit_force"].astype(bool)] if len(linear) else linear
    if len(lin):
        ax.plot(lin["Pi"], lin["e_liggghts"], "o", mfc="none", mec="0.5", ms=4, label=f"linear, LIGGGHTS ({len(lin)})")


def _finish(ax, xlabel, title):
    ax.set_xlabel(xlabel)
    ax.set_ylabel("e (LIGGGHTS)")
    ax.set_title(title, fontsize=10)
    ax.set_ylim(-0.02, 1.02)
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(True, alpha=0.3)


def collapse_figure(table, linear, summary, path):
    """Panels: every law against its own Pi; the collapse onto the linear curve; each non-collapsing law.

    ``table`` is :func:`mastercurve.studies.collapse.collapse_table`, ``linear``
    the rows of the same run's ``cases.csv`` with the paper's Pi group (may be
    empty), ``summary`` :func:`mastercurve.studies.collapse.collapse_summary`.
    """
    series = _series(table)
    lone = [law for law in own_group_laws() if law.collapse_constant is None and (table["model"] == law.name).any()]
    n_panels = 2 + len(lone)
    fig, axes = plt.subplots(1, n_panels, figsize=(6.2 * n_panels, 6.0), constrained_layout=True, squeeze=False)
    axes = axes[0]
    any_lf = any(lf for _, lf, _, _ in series)

    ax = axes[0]
    _linear(ax, linear, False)
    for law, lf, rows, style in series:
        ax.plot(rows[law.pi_column], rows["e_liggghts"], label=_label(law, lf, rows), **style)
    ax.set_xlim(0.0, PI_AXIS_MAX)
    _finish(ax, "each law's own Pi group (linear: Pi = eta / sqrt(rho kappa D^3))",
            "Every law against its own Pi group, beside the linear master curve")

    ax = axes[1]
    _linear(ax, linear, any_lf)
    for law, lf, rows, style in series:
        entry = summary.get(summary_key(law.name, lf), {})
        collapse = entry.get("collapse")
        if law.collapse_constant is not None:
            lam = law.collapse_constant
            worst = collapse["theory_residual"]["max"] if collapse else math.nan
            label = (f"model {law.name}{', limitForce on' if lf else ''} at {lam:.4f} {law.pi_column}\n"
                     f"  (the law's constant): max residual {worst:.1e}")
            ng = entry.get("collapse_no_gravity")
            if ng:
                label += f"; no gravity: fitted {ng['lambda_fitted']:.6f}"
        elif collapse:
            lam = collapse["lambda_fitted"]
            label = (f"model {law.name}{', limitForce on' if lf else ''} at its best {lam:.4f} {law.pi_column}\n"
                     f"  max residual {collapse['residual_max']:.3f}: does not collapse")
        else:
            continue
        ax.plot(lam * rows[law.pi_column], rows["e_liggghts"], label=label, **style)
    ax.set_xlim(0.0, PI_AXIS_MAX)
    _finish(ax, "Pi (linear), lambda Pi (the others)", "Collapse onto the linear curve by one constant lambda")

    for ax, law in zip(axes[2:], lone):
        rows = table[(table["model"] == law.name) & (table["status"] == "ok")]
        alpha = rows[law.pi_column] / SQRT_PI_OVER_6
        ref = rows.assign(alpha=alpha)[~rows["limit_force"].astype(bool)].sort_values("alpha")
        ax.plot(ref["alpha"], ref["e_exact_no_gravity"], "k-", lw=1.2,
                label="the law's reference without gravity (e_exact_no_gravity)")
        sc = ax.scatter(alpha, rows["e_liggghts"], c=np.log10(rows["impact_speed"]), s=24, cmap="viridis",
                        label=f"model {law.name}, LIGGGHTS ({len(rows)}), colour: impact speed")
        fig.colorbar(sc, ax=ax, label="log10 impact speed v0 (m/s)")
        _finish(ax, f"damping group alpha = {law.pi_column} / sqrt(pi/6)",
                f"model {law.name} (no collapse) against its own damping group,\nwhich holds the impact speed")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)

