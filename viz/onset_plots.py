"""The figure of ``hullsim onset --png``: the parametric-roll susceptibility chart."""

from __future__ import annotations

import numpy as np

from viz import pyplot, save_png

#: Line style of each model's curve.
STYLES = {"reduced": ("tab:blue", "o"), "coupled": ("tab:green", "s"), "fk": ("tab:red", "^")}


def plot_chart(head: list[str], rows: list[list[float]], models: list[str], path: str,
               title: str = "", axis: str = "period") -> None:  # fmt: skip
    """Onset height against encounter period (or forward speed), one curve per model, with
    the breaking limit and the Ince-Strutt estimate (``OnsetChart.table()``'s columns).

    Parameters
    ----------
    head, rows
        The chart's columns and rows (NaN: no onset below breaking).
    models
        The models, whose columns are ``<model>_onset_m``.
    path
        PNG written atomically.
    title
        Figure title.
    axis
        ``"period"``: against the encounter period; ``"speed"``: against the speed.
    """
    plt = pyplot()
    a = np.asarray(rows, float).reshape(len(rows), len(head))
    col = {h: a[:, i] for i, h in enumerate(head)}
    te = col["speed_m_s"] if axis == "speed" else col["encounter_period_s"]
    fig, ax = plt.subplots(figsize=(7.5, 5.0), dpi=110)
    ax.plot(te, col["breaking_height_m"], color="k", lw=1.2, label="breaking (H/λ = 0.142)")
    for m in models:
        c, mk = STYLES.get(m, ("tab:purple", "x"))
        ax.plot(te, col[f"{m}_onset_m"], color=c, marker=mk, ms=4, lw=1.2, label=f"{m} (Floquet)")
    # on top of the reduced model's curve, which it estimates (they often coincide)
    ax.plot(te, col["mathieu_onset_m"], color="k", ls=(0, (4, 3)), lw=1.0, zorder=5,
            label="Ince-Strutt (reduced GM in waves)")  # fmt: skip
    ax.set_xlabel("forward speed U, m/s" if axis == "speed" else "encounter period T_e, s")
    ax.set_ylabel("onset wave height H, m")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or "parametric roll onset")
    save_png(fig, path)
