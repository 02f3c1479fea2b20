"""The (F, G) bifurcation diagrams of Figs 3 and 7 (paper §3.1, §3.3).

The loci of the folds A and B, the flip C and the crisis E are traced through the control
plane by analysing a fan of rays ``(F, G) = r (cos phi, s sin phi)`` from the origin
(:func:`hullsim.dynamics.orbits.analyse_ray` on each), ``s`` a fixed scale of G against F
so that the rays are spread evenly over the figure.  On each ray the folds and flips are
located by pseudo-arclength continuation to ~1e-12 in ``r`` and the crisis by bisection,
so each ray gives one point of each locus; the loci are the polylines through them.  The
half-plane ``F < 0`` is the image of ``F > 0`` under ``(F, G) -> (-F, -G)`` (a shift of
half a forcing period, an exact symmetry of eq. 45 for every psi).  The Mathieu
(transcritical) points ``G = +-G_critical`` on the G axis come from
:mod:`hullsim.dynamics.mathieu`, the homoclinic-tangency curve from
:mod:`hullsim.dynamics.melnikov`.

The region with no main-sequence attractor lies beyond ``max(A, E)`` on each ray: past E
the resonant (and period-doubled, chaotic) attractor is gone, past A the non-resonant one.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from hullsim.dynamics.orbits import Line, System, analyse_ray, jump_outcome, main_sequence


def ray_summary(
    sys: System,
    phi: float,
    *,
    scale: float = 8.0,
    r_max: float = 0.4,
    crisis_cycles: int = 500,
) -> dict:
    """A, B, C, E and the jump from A on the ray of direction ``phi``.

    The ray is ``(F, G) = r (cos phi, scale sin phi)``, ``0 <= r <= r_max``.
    """
    dF, dG = math.cos(phi), scale * math.sin(phi)
    out: dict = {"theta": phi, "dF": dF, "dG": dG}
    line = Line(0.0, 0.0, dF, dG)
    ms = main_sequence(sys, line, r_max, hmax=0.01)
    for key in "ABC":
        s = getattr(ms, key)
        out[key] = None if s is None else {"F": s.F, "G": s.G, "x": s.x, "xdot": s.xdot}
        out[key + "_r"] = None if s is None else s.lam
    if ms.A is not None:
        out["A_jump"] = jump_outcome(sys, line, ms.A, n_starts=16, ncycles=1000).ends
    out["E"] = out["E_r"] = None
    if ms.C is not None and crisis_cycles > 0:
        from hullsim.dynamics.orbits import locate_crisis, lower_branch

        cr = locate_crisis(
            sys,
            line,
            ms.C.lam,
            np.array([ms.C.x, ms.C.xdot]),
            lam_max=r_max,
            dlam=5e-4,
            ncycles=crisis_cycles,
            tol=1e-5,
            other=lower_branch(ms),
        )
        if cr is not None:
            out["E"] = {"F": cr.F, "G": cr.G}
            out["E_r"] = cr.lam
    # no main-sequence attractor beyond max(A, E); with no flip C the resonant branch may
    # end instead at a further upper fold whose jump escapes (eq. 46 on G ~ 5F)
    out["lost_r"] = None
    if out["E_r"] is not None:
        out["lost_r"] = max(out["E_r"], out["A_r"] or 0.0)
    elif ms.C is None and ms.B is not None:
        later = [q for q in ms.folds if q.index > ms.B.index and q.sense > 0]
        if later:
            j = jump_outcome(sys, line, later[0], n_starts=16, ncycles=1000)
            out["end_fold"] = {"F": later[0].F, "G": later[0].G, "jump": j.ends}
            if j.ends == "escape":
                out["lost_r"] = later[0].lam
    return out


def _mirror(sys: System, p: dict) -> dict:
    """The point ``p`` under ``(F, G) -> (-F, -G)``: the same orbit half a period later."""
    from hullsim.models.canonical import rk4

    out = {"F": -p["F"], "G": -p["G"]}
    if "x" in p:
        n = 2 * (sys.nsteps // 2)
        y = rk4(
            p["x"],
            p["xdot"],
            0.0,
            sys.period / n,
            n // 2,
            sys.beta,
            sys.omega,
            p["F"],
            p["G"],
            sys.psi,
        )[-1]
        out["x"], out["xdot"] = float(y[0]), float(y[1])
    return out


def fg_diagram(
    sys: System,
    *,
    n_rays: int = 48,
    r_max: float = 0.4,
    scale: float = 8.0,
    crisis_cycles: int = 500,
    progress: Callable[[], None] | None = None,
) -> dict:
    """Two-parameter (F, G) diagram from a fan of rays (Figs 3 and 7).

    Parameters
    ----------
    sys
        Equation (45) at its beta, omega, psi and RK4 step.
    n_rays
        Rays over the half-plane ``F > 0`` (directions strictly between the G-axis halves).
    r_max
        Largest ``r`` followed on a ray (``|F| = r cos phi``).
    scale
        G scale of the rays: ``G = scale r sin phi``.
    crisis_cycles
        Periods an attractor must survive in the crisis search.
    progress
        Called once per ray.

    Returns
    -------
    dict
        ``rays`` (one :func:`ray_summary` each, both half-planes, the ``F < 0`` half
        mirrored), ``loci`` ({A, B, C, E: list of [F, G]}), ``mathieu_G``,
        ``melnikov_curve``, ``r_max``, ``scale``.
    """
    from hullsim.dynamics.mathieu import critical_G
    from hullsim.dynamics.melnikov import melnikov_curve

    phis = -0.5 * math.pi + (np.arange(n_rays) + 0.5) * math.pi / n_rays
    rays = []
    for phi in phis:
        rays.append(
            ray_summary(sys, float(phi), scale=scale, r_max=r_max, crisis_cycles=crisis_cycles)
        )
        if progress is not None:
            progress()
    mirrored = []
    for r in rays:
        m = dict(r)
        m["theta"] = r["theta"] + math.pi
        m["dF"], m["dG"] = -r["dF"], -r["dG"]
        for key in "ABCE":
            if r.get(key) is not None:
                m[key] = _mirror(sys, r[key])
        if r.get("end_fold") is not None:
            m["end_fold"] = dict(r["end_fold"], F=-r["end_fold"]["F"], G=-r["end_fold"]["G"])
        m["mirrored"] = True
        mirrored.append(m)
    allrays = rays + mirrored
    loci = {
        k: [[r[k]["F"], r[k]["G"]] if r.get(k) is not None else None for r in allrays]
        for k in "ABCE"
    }
    crit = critical_G(sys.beta, sys.omega)
    return {
        "rays": allrays,
        "loci": loci,
        "mathieu_G": None if crit is None else crit.G_critical,
        "melnikov_curve": melnikov_curve(sys.beta, sys.omega, sys.psi),
        "r_max": r_max,
        "scale": scale,
        "crisis_cycles": crisis_cycles,
        "rk4_steps_per_period": sys.nsteps,
    }


__all__ = ["fg_diagram", "ray_summary", "analyse_ray"]
