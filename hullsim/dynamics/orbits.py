"""Periodic orbits of the canonical equation and their bifurcations (paper §3.1, §3.3).

Everything here is for the general-phase canonical equation (45),

.. math::

    \\ddot x + \\beta \\dot x + x(1 - x)[1 + G\\cos(\\omega t + \\psi)] = F \\sin \\omega t ,

(``psi = 0`` is eq. 36, ``psi = 270°`` is eq. 46), sampled stroboscopically at
``t = k T``, ``T = 2 pi / omega`` (the Poincaré map ``P`` of Fig. 3's inset).

* :func:`period_map` integrates the state together with its variational equations
  (monodromy matrix ``dP/dy``, whose eigenvalues are the Floquet multipliers) and the
  sensitivity to the continuation parameter, by classical RK4 with ``nsteps`` steps a
  forcing period, in a numba kernel (:mod:`hullsim.core.orbits`).
* :func:`shoot` finds a period-``m`` orbit ``P^m(y) = y`` by Newton's method.
* :func:`continue_branch` follows a branch of period-``m`` orbits along a line in the
  ``(F, G)`` plane (a ray ``G = alpha F``) by pseudo-arclength continuation, and
  detects and locates saddle-node folds (a multiplier through +1, A and B of Fig. 3)
  and flips (a multiplier through -1, C).
* :func:`period_doubling_cascade` switches to the period-doubled branch at a flip and
  follows the cascade; :func:`locate_crisis` finds the boundary crisis E at which the
  bounded attractor is lost under slowly increasing forcing; :func:`jump_outcome`
  says where the jump from a fold ends (a cloud of starts about the fold).
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hullsim import limits
from hullsim.core.orbits import XESC, cloud, flow_var, strobe_ramp
from hullsim.dynamics.basins import check_resolution
from hullsim.errors import HullsimError
from hullsim.models.roll import RollEquation


class ConvergenceError(RuntimeError):
    """Newton's method or the continuation failed to converge."""


# --------------------------------------------------------------------------------------
# systems, lines in the (F, G) plane, the period map
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class System:
    """A roll equation (45) with the RK4 step of its period map.

    The equation is the one :class:`~hullsim.models.roll.RollEquation` of every study
    (its F, G are the continuation's parameters here, so they are not used): the same
    restoring (eq. 32 or a hull's table), damping and escape thresholds as the basins
    integrate.  For the orbits, an escape threshold is at least :data:`XESC` away for the
    polynomials (the orbits are followed past the basins' threshold), and a lower
    threshold at ``-inf`` is ``-XESC``.

    Attributes
    ----------
    roll
        The equation.
    nsteps
        RK4 steps per forcing period.
    """

    roll: RollEquation = field(default_factory=RollEquation)
    nsteps: int = 200

    @classmethod
    def canonical(
        cls, beta: float = 0.1, omega: float = 0.85, psi: float = 0.0, nsteps: int = 200
    ) -> System:
        """Eq. (45) with the quadratic restoring of (32) at ``nsteps`` steps a period."""
        # a whole float (200.0) as its int; anything else as given, for check_system to name
        steps: Any = nsteps
        if isinstance(steps, float) and steps.is_integer():
            steps = int(steps)
        return cls(RollEquation(beta=beta, omega=omega, psi=psi), steps)

    @property
    def beta(self) -> float:
        """Linear damping."""
        return self.roll.beta

    @property
    def omega(self) -> float:
        """Forcing frequency ratio (eq. 33)."""
        return self.roll.omega

    @property
    def psi(self) -> float:
        """Phase of the parametric term, rad."""
        return self.roll.psi

    @property
    def beta2(self) -> float:
        """Quadratic damping."""
        return self.roll.beta2

    @property
    def period(self) -> float:
        """Forcing period ``T = 2 pi / omega``."""
        return self.roll.period

    @property
    def x_escape(self) -> float:
        """Upper escape threshold of the orbits (the class docstring)."""
        r = self.roll
        return r.x_escape if r.restoring.tabulated else max(r.x_escape, XESC)

    @property
    def x_escape_lo(self) -> float:
        """Lower escape threshold of the orbits (the class docstring)."""
        lo = self.roll.x_escape_lo
        return lo if math.isfinite(lo) else -XESC

    @functools.cached_property
    def kernel_args(self) -> tuple:
        """``(beta2, kind, coef, cx0, ch, cih, xhi, xlo)`` of the restoring and escape: the
        ``model`` argument of the kernels of :mod:`hullsim.core.orbits` (the table of
        :mod:`hullsim.core.table`)."""
        return (
            self.beta2,
            *self.roll.restoring.kernel_args,
            float(self.x_escape),
            float(self.x_escape_lo),
        )


@dataclass(frozen=True)
class Line:
    """A straight line ``(F, G) = (F0 + lam dF, G0 + lam dG)`` in the control plane.

    :meth:`ray` gives ``G = alpha F`` with ``lam = F``; :meth:`g_axis` gives ``F = F0``
    with ``lam = G``.
    """

    F0: float = 0.0
    G0: float = 0.0
    dF: float = 1.0
    dG: float = 0.0

    @classmethod
    def ray(cls, alpha: float) -> Line:
        """The ray ``G = alpha F`` parameterised by F."""
        return cls(0.0, 0.0, 1.0, float(alpha))

    @classmethod
    def g_axis(cls, F0: float = 0.0) -> Line:
        """The line ``F = F0`` parameterised by G."""
        return cls(float(F0), 0.0, 0.0, 1.0)

    def at(self, lam: float) -> tuple[float, float]:
        """``(F, G)`` at parameter ``lam``."""
        return self.F0 + lam * self.dF, self.G0 + lam * self.dG


def period_map(
    sys: System,
    y: np.ndarray,
    F: float,
    G: float,
    m: int = 1,
    dF: float = 0.0,
    dG: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The stroboscopic map ``P^m`` of eq. (45) with its derivatives.

    Parameters
    ----------
    sys
        The equation and its step.
    y
        ``(x, x')`` at ``t = 0``.
    F, G
        Forcing magnitudes.
    m
        Number of forcing periods.
    dF, dG
        Direction in the (F, G) plane of the parameter derivative returned.

    Returns
    -------
    Py : ndarray (2,)
        ``P^m(y)`` (NaN if the trajectory escapes).
    Phi : ndarray (2, 2)
        Monodromy matrix ``dP^m/dy``; its eigenvalues are the Floquet multipliers.
    Pp : ndarray (2,)
        ``dP^m/dlam`` along ``(dF, dG)``.
    """
    r = flow_var(
        float(y[0]),
        float(y[1]),
        int(m),
        int(sys.nsteps),
        sys.beta,
        sys.omega,
        float(F),
        float(G),
        sys.psi,
        float(dF),
        float(dG),
        sys.kernel_args,
    )
    return r[:2].copy(), r[2:6].reshape(2, 2).copy(), r[6:8].copy()


def floquet_multipliers(Phi: np.ndarray) -> np.ndarray:
    """Eigenvalues of the monodromy matrix, largest modulus first."""
    mu = np.linalg.eigvals(Phi)
    return mu[np.argsort(-np.abs(mu))]


def shoot(
    sys: System,
    y0: np.ndarray,
    F: float,
    G: float,
    m: int = 1,
    tol: float = 1e-12,
    maxit: int = 40,
) -> tuple[np.ndarray, np.ndarray]:
    """Newton shooting for a period-``m`` orbit ``P^m(y) = y`` at fixed (F, G).

    Returns
    -------
    y : ndarray (2,)
        Stroboscopic point of the orbit.
    Phi : ndarray (2, 2)
        Its monodromy matrix.

    Raises
    ------
    ConvergenceError
        If Newton's method does not converge.
    """
    y = np.array(y0, dtype=float)
    for _ in range(maxit):
        Py, Phi, _ = period_map(sys, y, F, G, m)
        r = Py - y
        if not np.all(np.isfinite(r)):
            break
        dy = np.linalg.solve(Phi - np.eye(2), -r)
        step = np.linalg.norm(dy)
        if step > 0.5:
            dy *= 0.5 / step
        y = y + dy
        if step < tol:
            Py, Phi, _ = period_map(sys, y, F, G, m)
            return y, Phi
    raise ConvergenceError(
        f"shooting for a period-{m} orbit did not converge at F={F:.6g}, G={G:.6g}"
    )


# --------------------------------------------------------------------------------------
# pseudo-arclength continuation
# --------------------------------------------------------------------------------------


@dataclass
class Point:
    """A periodic orbit on a branch: stroboscopic point, parameters, multipliers."""

    lam: float
    F: float
    G: float
    x: float
    xdot: float
    multipliers: np.ndarray
    m: int = 1

    @property
    def stable(self) -> bool:
        """All Floquet multipliers inside the unit circle."""
        return bool(np.all(np.abs(self.multipliers) < 1.0))

    def as_dict(self) -> dict:
        """JSON-friendly dict: F, G, x, xdot, multipliers as [re, im] pairs."""
        return {
            "F": self.F,
            "G": self.G,
            "x": self.x,
            "xdot": self.xdot,
            "multipliers": [[float(np.real(u)), float(np.imag(u))] for u in self.multipliers],
            "period": self.m,
        }


@dataclass
class Special(Point):
    """A located bifurcation: ``kind`` is ``"fold"`` or ``"flip"``.

    ``sense`` is +1 for a fold at which the branch turns back towards smaller ``lam``
    (an upper fold such as A: the lower branch ends and the response jumps on
    increasing forcing) and -1 for a lower fold such as B; 0 for a flip.
    """

    kind: str = "fold"
    sense: int = 0
    index: int = 0
    tangent: np.ndarray | None = None
    eigvec: np.ndarray | None = None
    label: str = ""
    arc: float = 0.0

    def as_dict(self) -> dict:
        d = super().as_dict()
        d.update({"kind": self.kind, "label": self.label})
        return d


@dataclass
class Branch:
    """A branch of period-``m`` orbits from :func:`continue_branch`."""

    line: Line
    m: int
    z: np.ndarray  # (n, 3): x, xdot, lam
    multipliers: np.ndarray  # (n, 2) complex
    specials: list[Special] = field(default_factory=list)
    stop_reason: str = ""

    @property
    def stable(self) -> np.ndarray:
        """Stability flag of each point."""
        return np.all(np.abs(self.multipliers) < 1.0, axis=1)

    def FG(self) -> tuple[np.ndarray, np.ndarray]:
        """F and G along the branch."""
        lam = self.z[:, 2]
        return self.line.F0 + lam * self.line.dF, self.line.G0 + lam * self.line.dG


def _residual(
    sys: System, line: Line, z: np.ndarray, m: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    F, G = line.at(z[2])
    Py, Phi, Pp = period_map(sys, z[:2], F, G, m, line.dF, line.dG)
    R = Py - z[:2]
    J = np.empty((2, 3))
    J[:, :2] = Phi - np.eye(2)
    J[:, 2] = Pp
    return R, J, Phi


def _tangent(J: np.ndarray, ref: np.ndarray | None, lam_sign: float = 1.0) -> np.ndarray:
    t = np.cross(J[0], J[1])
    nt = np.linalg.norm(t)
    if nt == 0 or not np.isfinite(nt):
        raise ConvergenceError("singular continuation Jacobian")
    t /= nt
    if ref is not None:
        if np.dot(t, ref) < 0:
            t = -t
    elif t[2] * lam_sign < 0:
        t = -t
    return t


def _correct(
    sys: System,
    line: Line,
    z_prev: np.ndarray,
    t_prev: np.ndarray,
    h: float,
    m: int,
    tol: float = 1e-11,
    maxit: int = 12,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """Pseudo-arclength corrector from ``z_prev + h t_prev``; returns (z, J, Phi, iters)."""
    z = z_prev + h * t_prev
    for it in range(maxit):
        R, J, Phi = _residual(sys, line, z, m)
        if not np.all(np.isfinite(R)):
            raise ConvergenceError("trajectory escaped during correction")
        A = np.vstack([J, t_prev])
        b = -np.concatenate([R, [np.dot(t_prev, z - z_prev) - h]])
        dz = np.linalg.solve(A, b)
        z = z + dz
        if np.linalg.norm(dz) < tol:
            R, J, Phi = _residual(sys, line, z, m)
            return z, J, Phi, it + 1
    raise ConvergenceError("corrector did not converge")


def _fold_test(Phi: np.ndarray) -> float:
    return float(np.linalg.det(Phi - np.eye(2)))


def _flip_test(Phi: np.ndarray) -> float:
    return float(np.linalg.det(Phi + np.eye(2)))


def continue_branch(
    sys: System,
    line: Line,
    y0: np.ndarray,
    lam0: float,
    *,
    m: int = 1,
    lam_min: float = -math.inf,
    lam_max: float = math.inf,
    direction: float = 1.0,
    h0: float = 1e-3,
    hmax: float = 0.02,
    hmin: float = 1e-9,
    max_points: int = 2000,
    x_max: float = 1.5,
    tangent: np.ndarray | None = None,
    locate_tol: float = 1e-12,
    stop: Callable[[Branch, Special], bool] | None = None,
) -> Branch:
    """Follow a branch of period-``m`` orbits by pseudo-arclength continuation in ``lam``.

    The unknowns are ``z = (x, x', lam)``; the equations ``P^m(x, x'; lam) = (x, x')``
    plus the arclength condition.  After each step the test functions
    ``det(Phi - I)`` (fold: a multiplier through +1) and ``det(Phi + I)`` (flip: through
    -1) are checked for a sign change, and a bifurcation found between two points is
    located by Brent's method on the arclength step (to ``locate_tol``).

    Parameters
    ----------
    sys, line
        Equation and the line in the (F, G) plane.
    y0, lam0
        A starting orbit (corrected by :func:`shoot` first).
    m
        Period of the orbits (in forcing periods).
    lam_min, lam_max
        Stop when ``lam`` leaves this interval.
    direction
        Initial sense of ``lam`` (+1 or -1), unless ``tangent`` is given.
    h0, hmax, hmin
        Initial, largest and smallest arclength step.
    max_points
        Largest number of points.
    x_max
        Stop when ``|x|`` exceeds this (the orbit has left the well).
    tangent
        Initial tangent (overrides ``direction``), for branch switching.
    locate_tol
        Tolerance of the bifurcation location in arclength.
    stop
        Called on each new bifurcation; the continuation ends when it returns True.

    Returns
    -------
    Branch
    """
    F, G = line.at(lam0)
    if tangent is None:
        y, _ = shoot(sys, y0, F, G, m)
    else:
        y = np.array(y0, dtype=float)
    z = np.array([y[0], y[1], lam0])
    R, J, Phi = _residual(sys, line, z, m)
    t = _tangent(J, tangent, direction)
    zs, mus = [z.copy()], [floquet_multipliers(Phi)]
    branch = Branch(line, m, np.empty((0, 3)), np.empty((0, 2), complex))
    h = h0
    fold_prev, flip_prev = _fold_test(Phi), _flip_test(Phi)
    while len(zs) < max_points:
        try:
            zn, tn, Phin, its, tests, found = _arclength_step(
                sys, line, z, t, h, m, (fold_prev, flip_prev), locate_tol, len(zs)
            )
        except (ConvergenceError, np.linalg.LinAlgError, ValueError):
            h *= 0.5
            if h < hmin:
                reason = "step_too_small"
                break
            continue
        for s in found:
            if s.kind == "fold":
                s.sense = 1 if t[2] > 0 else -1
                # sense relative to |lam|: an upper fold (A-like) turns towards smaller |lam|
                if s.lam < 0:
                    s.sense = -s.sense
            branch.specials.append(s)
        z, t, (fold_prev, flip_prev) = zn, tn, tests
        zs.append(z.copy())
        mus.append(floquet_multipliers(Phin))
        if stop is not None and any(stop(branch, s) for s in found):
            reason = "stop"
            break
        reason = _out_of_range(z, lam_min, lam_max, x_max)
        if reason:
            break
        if its <= 3:
            h = min(h * 1.5, hmax)
        elif its >= 6:
            h *= 0.5
    else:
        reason = "max_points"
    branch.z = np.array(zs)
    branch.multipliers = np.array(mus)
    branch.stop_reason = reason
    return branch


def _arclength_step(
    sys: System,
    line: Line,
    z: np.ndarray,
    t: np.ndarray,
    h: float,
    m: int,
    tests: tuple[float, float],
    tol: float,
    index: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, tuple[float, float], list[Special]]:
    """One predictor-corrector step of :func:`continue_branch` from ``z`` along ``t``.

    Returns the new point, tangent, monodromy matrix, corrector iterations, fold and flip
    test values, and the bifurcations located between the points (in arclength order);
    raises :class:`ConvergenceError` (or a linear-algebra error) for a failed step.
    """
    zn, Jn, Phin, its = _correct(sys, line, z, t, h, m)
    tn = _tangent(Jn, t)
    if np.dot(tn, t) < 0.95:
        raise ConvergenceError("tangent turned too sharply")
    new = (_fold_test(Phin), _flip_test(Phin))
    found: list[Special] = []
    for kind, a, b, fun in (
        ("fold", tests[0], new[0], _fold_test),
        ("flip", tests[1], new[1], _flip_test),
    ):
        if a * b < 0:
            found.append(_locate(sys, line, z, t, h, m, kind, fun, tol, index))
    found.sort(key=lambda s: s.arc)
    return zn, tn, Phin, its, new, found


def _out_of_range(z: np.ndarray, lam_min: float, lam_max: float, x_max: float) -> str:
    """Why the branch stops at ``z`` (``lam_range``, ``x_max``), or "" (it goes on)."""
    if not (lam_min <= z[2] <= lam_max):
        return "lam_range"
    if abs(z[0]) > x_max:
        return "x_max"
    return ""


def _locate(
    sys: System,
    line: Line,
    z: np.ndarray,
    t: np.ndarray,
    h: float,
    m: int,
    kind: str,
    fun: Callable[[np.ndarray], float],
    tol: float,
    index: int,
) -> Special:
    """The bifurcation ``kind`` where ``fun`` changes sign within the step ``h`` from ``z``."""
    from scipy.optimize import brentq

    cache: dict[float, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}

    def g(s: float) -> float:
        if s == 0.0:
            R, J, Phi = _residual(sys, line, z, m)
            cache[s] = (z, J, Phi)
            return fun(Phi)
        zs, J, Phi, _ = _correct(sys, line, z, t, s, m)
        cache[s] = (zs, J, Phi)
        return fun(Phi)

    s = brentq(g, 0.0, h, xtol=tol, rtol=4 * np.finfo(float).eps, maxiter=200)
    if s not in cache:
        g(s)
    zs, J, Phi = cache[s]
    F, G = line.at(zs[2])
    mu = floquet_multipliers(Phi)
    target = 1.0 if kind == "fold" else -1.0
    w, V = np.linalg.eig(Phi)
    k = int(np.argmin(np.abs(w - target)))
    ev = np.real(V[:, k])
    ev /= np.linalg.norm(ev)
    return Special(
        lam=float(zs[2]),
        F=F,
        G=G,
        x=float(zs[0]),
        xdot=float(zs[1]),
        multipliers=mu,
        m=m,
        kind=kind,
        index=index,
        tangent=_tangent(J, t),
        eigvec=ev,
        arc=float(s),
    )


# --------------------------------------------------------------------------------------
# the main sequence along a ray: folds A, B, flip C
# --------------------------------------------------------------------------------------


@dataclass
class MainSequence:
    """Result of :func:`main_sequence`: the branch from rest and its labelled bifurcations."""

    branch: Branch
    folds: list[Special]
    flips: list[Special]
    A: Special | None
    B: Special | None
    C: Special | None


def main_sequence(
    sys: System,
    line: Line,
    lam_max: float = 0.5,
    *,
    direction: float = 1.0,
    hmax: float = 0.01,
    max_points: int = 3000,
) -> MainSequence:
    """Continue the harmonic (period-1) branch from rest and label A, B and C (Fig. 3 inset).

    The branch starts at ``x = x' = 0`` at ``lam = 0`` (rest, ``F = G = 0`` on a ray)
    and is followed in the sense ``direction`` of ``lam``.  A is the first upper fold
    (the non-resonant branch ends; jump to resonance), B the first lower fold after it
    (the resonant branch ends on decreasing forcing), C the first flip after B on the
    resonant branch (start of the period-doubling cascade); further folds are labelled
    A2, B2, ... by their sense (an upper fold A2 can end the resonant branch where there is
    no flip, as for eq. 46 along G = 5F).  The continuation stops at C (or when
    ``|lam| > lam_max``, or the orbit leaves the well).
    """

    def _stop(br: Branch, s: Special) -> bool:
        folds = [q for q in br.specials if q.kind == "fold"]
        if s.kind == "flip" and len(folds) >= 2:
            return True
        if s.kind == "flip" and not folds:
            # a flip before any fold: the harmonic branch itself period-doubles
            return True
        return False

    lam0 = 0.0
    y0 = np.zeros(2)
    if line.F0 != 0.0 or line.G0 != 0.0:
        raise ValueError("main_sequence starts at rest: use a ray through the origin")
    br = continue_branch(
        sys,
        line,
        y0,
        lam0,
        direction=direction,
        lam_max=lam_max,
        lam_min=-lam_max,
        hmax=hmax,
        max_points=max_points,
        stop=_stop,
    )
    folds = [s for s in br.specials if s.kind == "fold"]
    flips = [s for s in br.specials if s.kind == "flip"]
    A: Special | None = None
    B: Special | None = None
    C: Special | None = None
    for s in folds:
        if A is None and s.sense > 0:
            A = s
        elif A is not None and B is None and s.sense < 0:
            B = s
    if B is not None:
        later = [s for s in flips if s.index >= B.index]
        C = later[0] if later else None
    elif A is None and flips:
        C = flips[0]
    for labelled, name in ((A, "A"), (B, "B"), (C, "C")):
        if labelled is not None:
            labelled.label = name
    n = {1: 1, -1: 1}
    for s in folds:  # further folds: A2, B2, ... by their sense
        if not s.label:
            n[s.sense] += 1
            s.label = f"{'A' if s.sense > 0 else 'B'}{n[s.sense]}"
    return MainSequence(br, folds, flips, A, B, C)


# --------------------------------------------------------------------------------------
# period doubling
# --------------------------------------------------------------------------------------


def switch_at_flip(
    sys: System,
    line: Line,
    flip: Special,
    amplitude: float = 1e-3,
) -> tuple[np.ndarray, float, np.ndarray]:
    """A point on the period-doubled branch born at a flip.

    Solves ``P^{2m}(y) = y`` with ``(y - y_flip) . e = a`` (``e`` the eigenvector of the
    multiplier -1) for ``(y, lam)`` by Newton from ``(y_flip + a e, lam_flip)``; the
    period-``m`` branch meets that plane only ``O(a)`` away in ``lam``, the doubled one
    ``O(a^2)``.

    Returns
    -------
    y, lam, tangent
        The point, its parameter and the tangent pointing away from the flip.
    """
    m2 = 2 * flip.m
    e = flip.eigvec
    if flip.kind != "flip" or e is None:
        raise HullsimError("switch_at_flip needs a flip located on a branch (with its eigenvector)")
    y_f = np.array([flip.x, flip.xdot])
    for a in (amplitude, -amplitude, 3 * amplitude, -3 * amplitude, 0.3 * amplitude):
        z = np.array([y_f[0] + a * e[0], y_f[1] + a * e[1], flip.lam])
        ok = False
        for _ in range(40):
            R, J, _ = _residual(sys, line, z, m2)
            if not np.all(np.isfinite(R)):
                break
            A = np.vstack([J, [e[0], e[1], 0.0]])
            b = -np.concatenate([R, [np.dot(z[:2] - y_f, e) - a]])
            try:
                dz = np.linalg.solve(A, b)
            except np.linalg.LinAlgError:
                break
            z = z + dz
            if np.linalg.norm(dz) < 1e-12:
                ok = True
                break
        if not ok:
            continue
        F, G = line.at(z[2])
        Py, _, _ = period_map(sys, z[:2], F, G, flip.m)
        if np.linalg.norm(Py - z[:2]) < 0.1 * abs(a):
            continue  # fell back onto the period-m branch
        R, J, _ = _residual(sys, line, z, m2)
        away = np.concatenate([z[:2] - y_f, [z[2] - flip.lam]])
        t = _tangent(J, away)
        return z[:2], float(z[2]), t
    raise ConvergenceError(f"no period-{m2} branch found at the flip lam={flip.lam:.8g}")


def period_doubling_cascade(
    sys: System,
    line: Line,
    C: Special,
    levels: int = 5,
    progress: Callable[[int], None] | None = None,
) -> list[Special]:
    """Follow the period-doubling cascade from the flip C.

    At each flip of the period-``m`` branch, switch to the period-``2m`` branch and
    continue it to its own flip.  Returns the flips of periods ``1, 2, 4, ...``
    (``levels`` of them, or fewer if a branch cannot be followed).
    """
    flips = [C]
    interval = None
    while len(flips) < levels:
        f = flips[-1]
        # the doubled orbit grows like sqrt(lam - lam_f): start it well inside the next
        # interval, expected ~ interval / 4.67
        amp = 1e-3
        try:
            for _ in range(12):
                y, lam, t = switch_at_flip(sys, line, f, amplitude=amp)
                if interval is None or abs(lam - f.lam) < 0.02 * interval:
                    break
                amp /= 3.0
        except ConvergenceError:
            break
        span = 0.05 if interval is None else 2.0 * interval
        hmax = 2e-3 if interval is None else max(0.05 * math.sqrt(interval), 1e-6)
        sgn = 1.0 if lam > f.lam else -1.0
        lo, hi = (f.lam - 1e-12, f.lam + sgn * span) if sgn > 0 else (f.lam - span, f.lam + 1e-12)
        br = continue_branch(
            sys,
            line,
            y,
            lam,
            m=2 * f.m,
            tangent=t,
            lam_min=min(lo, hi),
            lam_max=max(lo, hi),
            h0=min(hmax, amp),
            hmax=hmax,
            max_points=4000,
            stop=lambda b, s: s.kind == "flip",
        )
        nxt = [s for s in br.specials if s.kind == "flip"]
        if not nxt:
            break
        nxt[0].label = f"C{nxt[0].m}"
        interval = abs(nxt[0].lam - f.lam)
        flips.append(nxt[0])
        if progress is not None:
            progress(len(flips))
    return flips


def feigenbaum_ratios(lams: list[float]) -> list[float]:
    """Ratios ``(l_k - l_{k-1}) / (l_{k+1} - l_k)`` of successive period-doubling intervals."""
    d = np.diff(np.asarray(lams, dtype=float))
    return [float(d[i] / d[i + 1]) for i in range(len(d) - 1)]


# --------------------------------------------------------------------------------------
# ramps, jumps and the crisis
# --------------------------------------------------------------------------------------


def ramp(
    sys: System,
    line: Line,
    lam_start: float,
    lam_end: float,
    rate: float,
    y0: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, float | None]:
    """Quasi-static sweep: ``lam`` changed by ``rate`` every forcing period.

    The forcing is held constant during each period and stepped between periods; the
    stroboscopic point is recorded after every period (Fig. 3 inset).

    Returns
    -------
    lam : ndarray
        Parameter during each recorded period (``lam[k]`` is the value that produced
        ``samples[k + 1]``).
    samples : ndarray (n + 1, 2)
        Stroboscopic points (NaN after an escape).
    lam_escape : float or None
        Parameter at which the trajectory escaped, if it did.
    """
    n = max(1, int(math.ceil(abs(lam_end - lam_start) / rate)))
    lam = np.linspace(lam_start, lam_end, n)
    F = line.F0 + lam * line.dF
    G = line.G0 + lam * line.dG
    y = np.zeros(2) if y0 is None else np.asarray(y0, float)
    samples, kesc = strobe_ramp(
        float(y[0]),
        float(y[1]),
        F,
        G,
        int(sys.nsteps),
        sys.beta,
        sys.omega,
        sys.psi,
        sys.kernel_args,
    )
    return lam, samples, (float(lam[kesc]) if kesc >= 0 else None)


#: Members of the ensembles of :func:`analyse_system_ray`: the crisis's bisection
#: (:func:`locate_crisis`) and the end of each quasi-static sweep (:func:`ramp_escape`)
#: are repeated from other starts, as another machine's rounding would start them, and
#: the spread of the members is the uncertainty of the result.  A crisis member costs
#: about a tenth of a second on G = 0 of eq. (36) (ten runs of 1000 periods).
CRISIS_ENSEMBLE = 16

#: The crisis's uncertainty in mean absolute deviations of the members from their median
#: (about three standard deviations of a normal spread; the members' spread has a long
#: tail above E, from transients that outlive ``ncycles``, which the largest deviation
#: would follow from machine to machine).  On twelve emulated machines (the sweep's start
#: moved by ulps) on G = 0 and G = -5F of eq. (36) the median of every machine lay within
#: every other's uncertainty, and 94-98 % of all single bisections within it.
CRISIS_SPREAD = 4.0


#: Periods before its escape from which the members of a sweep's escape ensemble
#: (:func:`ramp_escape`) restart, at most: far more than an ulp takes to grow in a chaotic
#: transient (some hundred periods), and a bound on the ensemble's cost.
RAMP_RESTART_MAX = 5000


def ramp_escape(
    sys: System,
    line: Line,
    lam: np.ndarray,
    samples: np.ndarray,
    ensemble: int = CRISIS_ENSEMBLE,
) -> tuple[float, float] | None:
    """The escape of a quasi-static sweep (:func:`ramp`) with its uncertainty.

    Where a sweep escapes is the end of a chaotic transient (past the crisis E): a
    last-digit difference in the forcing (another machine's ``sin``) moves it by some
    hundred periods, 1e-3 in F at ``rate = 1e-5`` on G = 0 of eq. (36).  So the end of the
    sweep is run again ``ensemble`` times, member ``k`` with the forcing of every period
    scaled by ``1 + k 2**-52`` (member 0 is the sweep itself), from the last period before
    the escape at which the sweep still tracked a period-1 orbit (its stroboscopic point
    moved less than 1e-3; ulps die out on a stable orbit), at most
    :data:`RAMP_RESTART_MAX` periods back.  A member that does not escape counts at the
    sweep's end.

    Returns
    -------
    (lam_escape, uncertainty) or None
        The median of the members' escapes, and :data:`CRISIS_SPREAD` mean absolute
        deviations of them from it (at least one period's change of ``lam``); ``None``
        if the sweep did not escape.
    """
    gone = np.nonzero(~np.isfinite(samples[:, 0]))[0]
    if gone.size == 0:
        return None
    kesc = int(gone[0]) - 1
    step = np.linalg.norm(np.diff(samples[: kesc + 1], axis=0), axis=1)
    tracking = np.nonzero(step < 1e-3)[0]
    r = max(int(tracking[-1]) if tracking.size else 0, kesc - RAMP_RESTART_MAX, 0)
    F = line.F0 + lam[r:] * line.dF
    G = line.G0 + lam[r:] * line.dG
    esc = []
    for k in range(max(1, ensemble)):
        f = 1.0 + k * 2.0**-52
        _, ke = strobe_ramp(
            float(samples[r, 0]),
            float(samples[r, 1]),
            F * f,
            G * f,
            int(sys.nsteps),
            sys.beta,
            sys.omega,
            sys.psi,
            sys.kernel_args,
        )
        esc.append(float(lam[r + ke] if ke >= 0 else lam[-1]))
    e = np.array(esc)
    med = float(np.median(e))
    rate = abs(float(lam[1] - lam[0])) if lam.size > 1 else 0.0
    return med, max(CRISIS_SPREAD * float(np.mean(np.abs(e - med))), rate)


def run_cycles(sys: System, y: np.ndarray, F: float, G: float, n: int) -> np.ndarray:
    """Stroboscopic points over ``n`` periods at fixed forcing (NaN after escape)."""
    s, _ = strobe_ramp(
        float(y[0]),
        float(y[1]),
        np.full(n, float(F)),
        np.full(n, float(G)),
        int(sys.nsteps),
        sys.beta,
        sys.omega,
        sys.psi,
        sys.kernel_args,
    )
    return s


def attractor_period(tail: np.ndarray, tol: float = 1e-6, max_period: int = 64) -> int | None:
    """Smallest period ``p`` of a stroboscopic tail (``None`` if none up to ``max_period``)."""
    n = tail.shape[0]
    for p in range(1, min(max_period, n // 2) + 1):
        if np.max(np.abs(tail[p:] - tail[:-p])) < tol:
            return p
    return None


@dataclass
class JumpOutcome:
    """Where the jump from a fold ends: ``ends`` is one of ``"resonant"`` (restabilises
    on a bounded attractor in the well: safe), ``"non_resonant"`` (the jump down from B),
    ``"escape"`` (out of the well) or ``"indeterminate"`` (the cloud of starts splits:
    the fold lies on a fractal basin boundary)."""

    ends: str
    fraction_escaped: float
    n_starts: int
    F: float
    G: float
    attractor_period: int | None
    attractor_x_range: tuple[float, float] | None
    final: tuple[float, float] | None = None

    def as_dict(self) -> dict:
        return {
            "ends": self.ends,
            "fraction_escaped": self.fraction_escaped,
            "n_starts": self.n_starts,
            "F": self.F,
            "G": self.G,
            "attractor_period": self.attractor_period,
            "attractor_x_range": self.attractor_x_range,
            "final": self.final,
        }


def jump_outcome(
    sys: System,
    line: Line,
    fold: Special,
    *,
    dlam: float = 1e-4,
    radius: float = 1e-3,
    n_starts: int = 24,
    ncycles: int = 1500,
    nkeep: int = 64,
    seed: int = 0,
) -> JumpOutcome:
    """Integrate a cloud of starts about the fold just past it and classify the end state.

    The forcing is set ``dlam`` beyond the fold (in the sense in which the fold's branch
    ends: larger ``|lam|`` for an upper fold A, smaller for a lower fold B); the starts are
    the fold's stroboscopic point and ``n_starts - 1`` points in a disc of ``radius``
    about it.  All starts bounded: the end is ``"resonant"`` for an upper fold and
    ``"non_resonant"`` for a lower one; all escaped: ``"escape"``; a mixture:
    ``"indeterminate"``.
    """
    sgn = 1.0 if fold.lam >= 0 else -1.0
    lam = fold.lam + sgn * fold.sense * dlam
    F, G = line.at(lam)
    rng = np.random.default_rng(seed)
    r = radius * np.sqrt(rng.random(n_starts - 1))
    th = 2 * np.pi * rng.random(n_starts - 1)
    xs = np.concatenate([[fold.x], fold.x + r * np.cos(th)])
    vs = np.concatenate([[fold.xdot], fold.xdot + r * np.sin(th)])
    tail, esc = cloud(
        xs,
        vs,
        int(ncycles),
        int(nkeep),
        int(sys.nsteps),
        sys.beta,
        sys.omega,
        float(F),
        float(G),
        sys.psi,
        sys.kernel_args,
    )
    frac = float(np.mean(esc))
    period = None
    xr = None
    final = None
    if frac < 1.0:
        good = tail[~esc]
        period = attractor_period(good[0])
        xr = (float(np.nanmin(good[:, :, 0])), float(np.nanmax(good[:, :, 0])))
        final = (float(good[0, -1, 0]), float(good[0, -1, 1]))
    if frac == 0.0:
        ends = "resonant" if fold.sense > 0 else "non_resonant"
    elif frac == 1.0:
        ends = "escape"
    else:
        ends = "indeterminate"
    return JumpOutcome(ends, frac, n_starts, F, G, period, xr, final)


def lower_branch(ms: MainSequence) -> Callable[[float], np.ndarray | None]:
    """Stroboscopic point of the non-resonant orbit (the branch from rest up to fold A),
    interpolated along the continuation; ``None`` beyond A."""
    if ms.A is None:
        return lambda lam: None
    z = ms.branch.z[: ms.A.index]
    lam_a = ms.A.lam
    sgn = 1.0 if lam_a >= 0 else -1.0
    lams = sgn * np.append(z[:, 2], lam_a)
    xs = np.append(z[:, 0], ms.A.x)
    vs = np.append(z[:, 1], ms.A.xdot)

    def at(lam: float) -> np.ndarray | None:
        u = sgn * lam
        if u > lams[-1] or u < lams[0]:
            return None
        return np.array([np.interp(u, lams, xs), np.interp(u, lams, vs)])

    return at


@dataclass
class Crisis:
    """Boundary crisis E located by :func:`locate_crisis`.

    Attributes
    ----------
    lam, F, G
        The estimate: the median of the members' bracket midpoints, and its (F, G).
    bracket
        ``(lam - uncertainty, lam + uncertainty)``.
    ncycles
        Periods an attractor had to survive.
    uncertainty
        :data:`CRISIS_SPREAD` mean absolute deviations of the members' midpoints from
        ``lam``, at least the bisection's tolerance.
    members
        Each member's bisection bracket (member 0 is the unperturbed bisection).
    """

    lam: float
    F: float
    G: float
    bracket: tuple[float, float]
    ncycles: int
    uncertainty: float = 0.0
    members: tuple[tuple[float, float], ...] = ()


def _member_start(s: np.ndarray, k: int, stride: int) -> np.ndarray:
    """Member ``k``'s start from a run's stroboscopic points ``s``: the point ``k stride``
    periods before the last, moved ``k`` units in the last place of each component."""
    y = s[max(0, s.shape[0] - 1 - k * stride)]
    return y + k * np.spacing(y)


def _bisect(
    trial: Callable[[float, np.ndarray], tuple[bool, np.ndarray]],
    lo: float,
    y_lo: np.ndarray,
    hi: float,
    tol: float,
) -> tuple[float, np.ndarray, float, bool, bool]:
    """Bisect ``[lo, hi]`` (bounded at ``lo``, lost at ``hi``) to ``tol``, each trial from
    the attractor at the current ``lo``; also whether ``lo`` was raised and ``hi`` lowered."""
    raised = lowered = False
    while abs(hi - lo) > tol:
        mid = 0.5 * (lo + hi)
        ok, y_end = trial(mid, y_lo)
        if ok:
            lo, y_lo, raised = mid, y_end, True
        else:
            hi, lowered = mid, True
    return lo, y_lo, hi, raised, lowered


def _crisis_member(
    trial: Callable[[float, np.ndarray], tuple[bool, np.ndarray]],
    hist: list[tuple[float, np.ndarray]],
    hi: float,
    start: Callable[[np.ndarray], np.ndarray],
    tol: float,
    dlam: float,
    lam_max: float,
) -> tuple[float, float]:
    """One member of the crisis ensemble (:func:`locate_crisis`): the bisection of the
    sweep's bracket from ``start`` of the sweep's last run.

    ``hist`` holds the sweep's bounded values of ``lam`` with their runs' stroboscopic
    points.  The sweep's bracket is the one this machine found; a member whose every
    trial was lost (or bounded) goes on into the sweep step below (or above), where
    another machine's sweep may have put the bracket.
    """
    sgn = 1.0 if hi >= hist[-1][0] else -1.0
    i = len(hist) - 1
    lo, y = hist[i][0], start(hist[i][1])
    while True:
        lo, y, hi, raised, lowered = _bisect(trial, lo, y, hi, tol)
        if not raised and i > 0:
            ok, _ = trial(hist[i][0], start(hist[i - 1][1]))
            if not ok:
                i -= 1
                hi, lo, y = hist[i + 1][0], hist[i][0], start(hist[i][1])
                continue
        if not lowered and sgn * (hi - lam_max) < 0:
            ok, y_end = trial(hi, y)
            if ok:
                lo, y, hi = hi, y_end, hi + sgn * dlam
                continue
        return (min(lo, hi), max(lo, hi))


def locate_crisis(
    sys: System,
    line: Line,
    lam_start: float,
    y_start: np.ndarray,
    *,
    lam_max: float = 1.0,
    dlam: float = 5e-4,
    ncycles: int = 1000,
    tol: float = 1e-6,
    ensemble: int = 1,
    other: Callable[[float], np.ndarray | None] | None = None,
    other_tol: float = 2e-2,
    period1_tol: float | None = 1e-6,
    progress: Callable[[float], None] | None = None,
) -> Crisis | None:
    """Locate the crisis E at which the bounded attractor is lost under increasing forcing.

    From ``y_start`` (an orbit at ``lam_start``, e.g. the resonant orbit at the flip C),
    ``|lam|`` is increased in steps of ``dlam``, running ``ncycles`` forcing periods at
    each value and carrying the state over (a slow quasi-static sweep), until the
    trajectory escapes.  The last bounded value and the escaping one bracket E, which is
    then bisected to ``tol``, each trial starting from the attractor at the current lower
    bound.  A trajectory still bounded after ``ncycles`` counts as on the attractor:
    transient chaos just past E lives longer than ``ncycles`` there, so the convergence in
    ``ncycles`` should be checked.  The attractor also counts as lost when the last ten
    stroboscopic points lie within ``other_tol`` of ``other(lam)``, the stroboscopic point
    of another attractor (the non-resonant orbit below fold A), or, with ``period1_tol``,
    when the trajectory settles on any period-1 orbit (past C the resonant family has
    none): a jump to another attractor within the well rather than an escape.

    Whether a trial near E is still bounded after ``ncycles`` is the outcome of a chaotic
    transient: a last-digit difference in its start (another machine's rounding: its
    BLAS in the Newton iterations that found C, its libm) decides it, and one bisection
    lands anywhere in a band some 1e-5 wide in F (eq. 36, 1000 periods), much wider than
    ``tol``.  So the bisection is repeated ``ensemble`` times, each member from another
    point of the attractor, as another machine would reach it: member ``k`` starts from
    the sweep's stroboscopic point ``k stride`` periods before the end of its last bounded
    run (``stride = ncycles // (2 ensemble)``, so all from its second half), moved ``k``
    ulps (member 0 is the unperturbed bisection).  Starts only ulps apart are not enough:
    their trials stay alike for the hundred-odd periods an ulp takes to grow, so their
    early escapes agree, and their spread was half that between machines.  E is reported
    as the median of the members, with an uncertainty from their spread
    (:data:`CRISIS_SPREAD`, :class:`Crisis`).

    Returns
    -------
    Crisis or None
        ``None`` if nothing escapes up to ``lam_max``.
    """

    def lost(lam: float, s: np.ndarray) -> bool:
        if not np.all(np.isfinite(s[-1])):
            return True
        if period1_tol is not None and np.all(
            np.linalg.norm(np.diff(s[-4:], axis=0), axis=1) < period1_tol
        ):
            return True
        if other is not None:
            y_o = other(lam)
            if y_o is not None and np.all(np.linalg.norm(s[-10:] - y_o, axis=1) < other_tol):
                return True
        return False

    def run(lam: float, y: np.ndarray) -> tuple[bool, np.ndarray]:
        F, G = line.at(lam)
        s = run_cycles(sys, y, F, G, ncycles)
        return not lost(lam, s), s

    def trial(lam: float, y: np.ndarray) -> tuple[bool, np.ndarray]:
        ok, s = run(lam, y)
        return ok, s[-1]

    sgn = 1.0 if lam_max >= lam_start else -1.0
    hist = [(lam_start, np.asarray(y_start, float)[None, :])]
    hi = None
    lam = lam_start
    while sgn * (lam - lam_max) < 0:
        lam = lam + sgn * dlam
        ok, s = run(lam, hist[-1][1][-1])
        if not ok:
            hi = lam
            break
        hist.append((lam, s))
        if progress is not None:
            progress(lam)
    if hi is None:
        return None
    n = max(1, ensemble)
    stride = max(1, ncycles // (2 * n))

    def member(k: int) -> tuple[float, float]:
        start = functools.partial(_member_start, k=k, stride=stride)
        return _crisis_member(trial, hist, hi, start, tol, dlam, lam_max)

    # the members are independent and their kernels release the GIL; each member's
    # bisection is the same whatever thread runs it, so the result does not depend on
    # the number of threads
    with ThreadPoolExecutor(max_workers=min(n, os.cpu_count() or 1)) as pool:
        members = tuple(pool.map(member, range(n)))
    mids = np.array([0.5 * (a + b) for a, b in members])
    lam_e = float(np.median(mids))
    u = max(CRISIS_SPREAD * float(np.mean(np.abs(mids - lam_e))), abs(tol))
    F, G = line.at(lam_e)
    return Crisis(lam_e, F, G, (lam_e - u, lam_e + u), ncycles, u, members)


# --------------------------------------------------------------------------------------
# everything along one ray
# --------------------------------------------------------------------------------------


def _first_jump(lam: np.ndarray, samples: np.ndarray, threshold: float) -> float | None:
    """First parameter at which the stroboscopic point moves more than ``threshold``
    in one period (a jump, as opposed to quasi-static tracking)."""
    d = np.linalg.norm(np.diff(samples, axis=0), axis=1)
    bad = np.nonzero(~(d < threshold))[0]
    return float(lam[bad[0]]) if bad.size else None


#: How the inputs of the orbit analyses are named in their errors (a command passes its
#: options instead, through ``names``).
NAMES = {
    "beta": "beta",
    "omega": "omega",
    "psi": "psi",
    "steps": "RK4 steps per period",
    "alpha": "alpha",
    "lam_max": "lam_max",
    "cascade": "cascade_levels",
    "crisis": "crisis_cycles",
    "ramp": "ramp_rate",
}


def check_system(sys: System, names: dict[str, str] | None = None) -> dict[str, str]:
    """Refuse a system outside the valid ranges of :mod:`hullsim.limits` (beta, omega,
    psi, RK4 steps per period); returns the names used, for further checks."""
    n = {**NAMES, **(names or {})}
    limits.BETA.check(sys.beta, n["beta"])
    limits.OMEGA.check(sys.omega, n["omega"])
    limits.ANGLE.check(math.degrees(sys.psi), f"{n['psi']} (deg)")
    limits.ORBIT_STEPS.check(sys.nsteps, n["steps"])
    if not (math.isfinite(sys.beta2) and sys.beta2 >= 0):
        raise HullsimError(f"quadratic damping beta2 must be finite and >= 0, got {sys.beta2}")
    return n


def check_ray_args(
    sys: System,
    alpha: float,
    lam_max: float = 0.5,
    cascade_levels: int = 4,
    crisis_cycles: int = 1000,
    ramp_rate: float | None = 1e-5,
    names: dict[str, str] | None = None,
) -> None:
    """Every check of :func:`analyse_system_ray`'s inputs, before anything is integrated.

    The system's ranges, the ray's slope and length, the counts (cascade flips, crisis
    periods and their RK4 steps, the periods of the quasi-static sweep) and the RK4
    step against the natural period at the far end of the ray.

    Parameters
    ----------
    sys, alpha, lam_max, cascade_levels, crisis_cycles, ramp_rate
        As for :func:`analyse_system_ray`.
    names
        How to name the inputs in the errors (keys of :data:`NAMES`); the command line
        passes its options.
    """
    n = check_system(sys, names)
    alpha = limits.RAY_SLOPE.check(alpha, n["alpha"])
    lam_max = limits.F_MAX.check(lam_max, n["lam_max"])
    limits.FORCING_G.check(
        abs(alpha) * lam_max, f"the largest |G| on the ray (|{n['alpha']}| x {n['lam_max']})"
    )
    limits.CASCADE.check(cascade_levels, n["cascade"])
    crisis_cycles = limits.CRISIS_CYCLES.check(crisis_cycles, n["crisis"])
    limits.CRISIS_WORK.check(crisis_cycles * sys.nsteps, f"{n['crisis']} x {n['steps']}")
    if ramp_rate is not None:
        ramp_rate = limits.real_number(ramp_rate, n["ramp"])
    if ramp_rate:
        ramp_rate = limits.RAMP_RATE.check(ramp_rate, n["ramp"])
        limits.RAMP_PERIODS.check(
            max(1, math.ceil(lam_max / ramp_rate)), f"{n['lam_max']} / {n['ramp']}"
        )
    check_resolution(sys.nsteps, sys.omega, abs(alpha) * lam_max, n["steps"])


def analyse_system_ray(
    sys: System,
    alpha: float,
    *,
    lam_max: float = 0.5,
    cascade_levels: int = 4,
    crisis_cycles: int = 1000,
    crisis_step: float = 5e-4,
    crisis_tol: float = 1e-6,
    crisis_ensemble: int = CRISIS_ENSEMBLE,
    ramp_rate: float | None = 1e-5,
    jump_starts: int = 24,
    jump_cycles: int = 1500,
    hmax: float = 0.01,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Folds, flips, period doubling, crisis and jumps along the ray ``G = alpha F``.

    Parameters
    ----------
    sys
        Equation (45) at its beta, omega, psi and RK4 step.
    alpha
        Slope of the ray (``F >= 0`` half; the other half is its image under
        ``(F, G) -> (-F, -G)``, a shift of half a period).
    lam_max
        Largest F followed.
    cascade_levels
        Number of period-doubling flips to locate (C, C2, C4, ...); 0 or 1 for C only.
    crisis_cycles, crisis_step, crisis_tol
        Periods run at each F, the sweep step and the bisection tolerance for E
        (:func:`locate_crisis`); ``crisis_cycles = 0`` skips the crisis.
    crisis_ensemble
        Bisections of the crisis from different points of the attractor
        (:func:`locate_crisis`): ``crisis_F`` is their median, ``crisis_F_uncertainty``
        (``crisis_G_uncertainty``) the uncertainty from their spread and
        ``crisis_bracket_F`` ``crisis_F`` +- it.
    ramp_rate
        Increase of F per forcing period of the quasi-static sweeps from rest and down
        from C (``None`` skips them); their escapes are ensembles of ``crisis_ensemble``
        members too (:func:`ramp_escape`).
    jump_starts, jump_cycles
        Cloud size and length of :func:`jump_outcome`.

    Returns
    -------
    dict
        ``folds`` and ``flips`` (lists of dicts with F, G, x, xdot, multipliers, label and,
        for folds, ``jump``), ``A``/``B``/``C``/``E`` (F values or None),
        ``period_doubling`` (flip F values and Feigenbaum ratios), ``crisis_F``,
        ``crisis_G``, their uncertainties and ``crisis_bracket_F``, ``ramp`` and the
        ``branch`` arrays.
    """
    check_ray_args(sys, alpha, lam_max, cascade_levels, crisis_cycles, ramp_rate)
    say = progress or (lambda s: None)
    line = Line.ray(alpha)
    say("continuation")
    ms = main_sequence(sys, line, lam_max, hmax=hmax)
    out: dict = {"alpha": alpha}
    out["folds"] = _fold_jumps(sys, line, ms, jump_starts, jump_cycles, say)
    out["flips"] = [s.as_dict() for s in ms.flips]
    for name in "ABC":
        s = getattr(ms, name)
        out[name] = None if s is None else s.F
    out["period_doubling"] = _cascade(sys, line, ms, cascade_levels, say)
    out["E"] = out["crisis_F"] = out["crisis_G"] = None
    if ms.C is not None and crisis_cycles > 0:
        say("crisis")
        cr = locate_crisis(
            sys,
            line,
            ms.C.lam,
            np.array([ms.C.x, ms.C.xdot]),
            lam_max=lam_max,
            dlam=crisis_step,
            ncycles=crisis_cycles,
            tol=crisis_tol,
            ensemble=crisis_ensemble,
            other=lower_branch(ms),
        )
        if cr is not None:
            out["E"] = out["crisis_F"] = cr.F
            out["crisis_G"] = cr.G
            out["crisis_bracket_F"] = [line.at(lam)[0] for lam in cr.bracket]
            out["crisis_F_uncertainty"] = cr.uncertainty * abs(line.dF)
            out["crisis_G_uncertainty"] = cr.uncertainty * abs(line.dG)
    if ramp_rate:
        say("ramps")
        out["ramp"], out["_ramp_arrays"] = _ramps(
            sys, line, ms, lam_max, ramp_rate, crisis_ensemble
        )
    br = ms.branch
    F, G = br.FG()
    out["branch"] = {
        "F": F,
        "G": G,
        "x": br.z[:, 0],
        "xdot": br.z[:, 1],
        "stable": br.stable,
        "stop_reason": br.stop_reason,
    }
    return out


def _fold_jumps(
    sys: System, line: Line, ms: MainSequence, n_starts: int, ncycles: int, say: Callable
) -> list[dict]:
    """Each fold of the main sequence with where its jump ends (:func:`jump_outcome`)."""
    folds = []
    for s in ms.folds:
        d = s.as_dict()
        say(f"jump from fold {s.label or '?'}")
        d["jump"] = jump_outcome(sys, line, s, n_starts=n_starts, ncycles=ncycles).as_dict()
        d["sense"] = "upper" if s.sense > 0 else "lower"
        folds.append(d)
    return folds


def _cascade(sys: System, line: Line, ms: MainSequence, levels: int, say: Callable) -> dict:
    """The period-doubling flips from C (``F``, ``G``, ``period``) and Feigenbaum ratios."""
    pd: dict = {"F": [], "G": [], "ratios": []}
    if ms.C is not None and levels > 1:
        say("period-doubling cascade")
        flips = period_doubling_cascade(sys, line, ms.C, levels=levels)
        pd["F"] = [f.F for f in flips]
        pd["G"] = [f.G for f in flips]
        pd["period"] = [f.m for f in flips]
        pd["ratios"] = feigenbaum_ratios([f.lam for f in flips])
    elif ms.C is not None:
        pd["F"], pd["G"], pd["period"] = [ms.C.F], [ms.C.G], [1]
    return pd


def _ramps(
    sys: System, line: Line, ms: MainSequence, lam_max: float, rate: float, ensemble: int
) -> tuple[dict, tuple]:
    """The quasi-static sweeps up from rest and down from C: the F of their first jump and
    of their escape with its uncertainty (:func:`ramp_escape`), and the arrays
    ``(lam_up, s_up, lam_dn, s_dn)``."""
    lam_up, s_up, _ = ramp(sys, line, 0.0, lam_max, rate)
    r: dict[str, float | None] = {"rate_dF_per_cycle": rate}
    _put_escape(r, "up", ramp_escape(sys, line, lam_up, s_up, ensemble), line)
    r["up_first_jump_F"] = _first_jump(lam_up, s_up, 0.02)
    lam_dn = s_dn = None
    if ms.C is not None:
        lam_dn, s_dn, _ = ramp(
            sys, line, ms.C.lam * (1 - 1e-3), 0.0, rate, np.array([ms.C.x, ms.C.xdot])
        )
        _put_escape(r, "down", ramp_escape(sys, line, lam_dn, s_dn, ensemble), line)
        r["down_first_jump_F"] = _first_jump(lam_dn, s_dn, 0.02)
    return r, (lam_up, s_up, lam_dn, s_dn)


def _put_escape(r: dict, name: str, esc: tuple[float, float] | None, line: Line) -> None:
    """``{name}_escape_F`` and its uncertainty into the ramp's results ``r``."""
    r[f"{name}_escape_F"] = None if esc is None else line.at(esc[0])[0]
    r[f"{name}_escape_F_uncertainty"] = None if esc is None else esc[1] * abs(line.dF)
