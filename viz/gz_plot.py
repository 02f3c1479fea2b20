"""The GZ curve figure of ``hullsim gz --png``."""

from __future__ import annotations

import math

import numpy as np

from hullsim.io import atomic_path


def plot_gz(curve, gm: float, path: str) -> None:
    """Plot G_z(theta) with the GM slope, the maximum and the vanishing angle marked.

    Parameters
    ----------
    curve
        A :class:`hullsim.hydrostatics.GZCurve`.
    gm
        Upright metacentric height, m (the initial slope of G_z per radian).
    path
        PNG file to write (atomically).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = curve.summary
    deg = np.degrees(curve.thetas)
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=120)
    ax.plot(deg, curve.gz, "k-", lw=1.8, label="$G_z(\\theta)$, static balance (eq. 12)")
    ax.axhline(0.0, color="0.6", lw=0.8)
    t = np.radians(np.linspace(0, min(deg.max(), 57.3), 2)) if deg.max() > 0 else np.zeros(2)
    ax.plot(np.degrees(t), curve.gz[0] + gm * t, "b--", lw=1, label=f"GM slope, GM = {gm:.3f} m")
    ax.axvline(math.degrees(1.0), color="b", lw=0.5, ls=":")
    ax.plot(
        math.degrees(s.angle_of_max_gz),
        s.max_gz,
        "ro",
        label=f"max GZ {s.max_gz:.3f} m at {math.degrees(s.angle_of_max_gz):.1f}°",
    )
    if not math.isnan(s.angle_of_vanishing_stability):
        av = math.degrees(s.angle_of_vanishing_stability)
        ax.plot(av, 0.0, "gs", label=f"vanishing stability {av:.1f}°")
    ax.set_xlabel("heel θ, degrees (positive starboard-down)")
    ax.set_ylabel("GZ, m")
    ax.set_title(f"{curve.hull.name}: KG {curve.hull.kg:.3f} m, mass {curve.hull.mass:.4g} kg")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
