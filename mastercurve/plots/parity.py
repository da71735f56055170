"""The paper's Fig. 3: e predicted by eq 11 and eq 14 (and our fit, and exact) against LIGGGHTS' e."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..io.files import atomic_path  # noqa: E402
from ..studies.parity import E_RANGES, PREDICTORS  # noqa: E402

# colour, marker, size per predictor; the paper's two correlations drawn largest
MARGINS = {"left": 0.06, "right": 0.99, "bottom": 0.09, "top": 0.9, "wspace": 0.12}
STYLE = {"e_eq11": ("C1", "o", 5), "e_eq14": ("C2", "s", 4), "e_fit": ("C3", "^", 3), "e_exact": ("k", ".", 2)}


def parity_figure(table, summary, path):
    """Two panels (paper Fig. 3a: e in 0-0.2, 3b: 0.2-1.0), the measured offsets printed in each.

    ``table`` and ``summary`` are `mastercurve.studies.parity.parity_table` and
    `parity_summary`; the figure is written atomically to ``path``.
    """
    # fixed margins: constrained layout measured every tick label again, 0.1 s on the run's last stretch
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.6), gridspec_kw=MARGINS)
    for ax, (label, (low, high)) in zip(axes, E_RANGES.items()):
        stats = summary["ranges"][label]
        margin = 0.02 * (high - low)
        inside = table[(table["e_liggghts"] >= low - margin) & (table["e_liggghts"] <= high + margin)]
        ax.plot([low - margin, high + margin], [low - margin, high + margin], "-", color="0.5", lw=0.8,
                label="predicted = LIGGGHTS")
        for col, name in PREDICTORS.items():
            color, marker, size = STYLE[col]
            ax.plot(inside["e_liggghts"], inside[col], marker, color=color, mfc="none" if marker != "." else color,
                    ms=size, label=name)
        lines = [f"{'predicted - LIGGGHTS':<26s}{'mean':>9s}{'worst':>9s}{'mean rel':>10s}"]
        for col, name in PREDICTORS.items():
            s = stats[col]
            lines.append(f"{name:<26s}{s['mean']:>+9.4f}{s['worst']:>+9.4f}{s['mean_relative']:>+10.1%}")
        ax.text(0.98, 0.03, "\n".join(lines), transform=ax.transAxes, ha="right", va="bottom", family="monospace",
                fontsize=7.5, bbox={"facecolor": "white", "edgecolor": "0.7", "alpha": 0.9})
        ax.set_xlim(low - margin, high + margin)
        ax.set_ylim(low - margin, high + margin)
        ax.set_aspect("equal")
        ax.set_xlabel(r"$e$ from LIGGGHTS")
        ax.set_title(f"({'ab'[list(E_RANGES).index(label)]}) LIGGGHTS e in {low:.1f}-{high:.1f}: "
                     f"{stats['n_cases']} cases", fontsize=10)
    axes[0].set_ylabel(r"$e$ predicted")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.suptitle(r"Predicted against simulated $e$ (Lim 2008, Fig. 3), $0 \leq \Pi \leq 1$", fontsize=11)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=130)
    plt.close(fig)
