"""Parametric (Mathieu) stability of the tilted equilibrium x = 0 (paper §3.1, Fig. 4).

With ``F = 0`` the equilibrium ``x = x' = 0`` of eq. (45) is always a solution; its
linearisation is the damped Mathieu equation

.. math::

    \\ddot\\xi + \\beta\\dot\\xi + \\xi\\,[1 + G\\cos(\\omega t + \\psi)] = 0 .

Its monodromy matrix ``Phi`` over one forcing period ``T = 2 pi/omega`` has
``det Phi = exp(-beta T)`` (Liouville), so the multipliers are either a complex pair
of modulus ``exp(-beta T/2) < 1`` or real; stability is lost only when a real
multiplier passes through +1 (``tr Phi = 1 + det Phi``: a harmonic, period-T mode; for
the biased, quadratic restoring force this is the *transcritical* bifurcation of
Fig. 4) or through -1 (``tr Phi = -(1 + det Phi)``: a subharmonic, period-2T mode).
The result does not depend on ``psi`` (a shift of time) nor on the sign of G (a shift of
half a period).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hullsim.core.mathieu import multiplier_chart
from hullsim.core.orbits import flow_var_canonical


def monodromy_x0(G: float, beta: float, omega: float, nsteps: int = 400) -> np.ndarray:
    """Monodromy matrix of ``x = 0`` under parametric excitation G (F = 0), eq. (45).

    Parameters
    ----------
    G
        Parametric excitation magnitude.
    beta, omega
        Damping and forcing frequency.
    nsteps
        RK4 steps per forcing period.

    Returns
    -------
    ndarray (2, 2)
    """
    r = flow_var_canonical(
        0.0, 0.0, 1, int(nsteps), float(beta), float(omega), 0.0, float(G), 0.0, 0.0, 0.0
    )
    return r[2:6].reshape(2, 2).copy()


def multipliers_x0(G: float, beta: float, omega: float, nsteps: int = 400) -> np.ndarray:
    """Floquet multipliers of ``x = 0`` (largest modulus first)."""
    mu = np.linalg.eigvals(monodromy_x0(G, beta, omega, nsteps))
    return mu[np.argsort(-np.abs(mu))]


def _margin(G: float, beta: float, omega: float, nsteps: int) -> float:
    """``|tr Phi| - (1 + det Phi)``: negative while x = 0 is stable."""
    P = monodromy_x0(G, beta, omega, nsteps)
    return abs(P[0, 0] + P[1, 1]) - (1.0 + (P[0, 0] * P[1, 1] - P[0, 1] * P[1, 0]))


@dataclass(frozen=True)
class MathieuCritical:
    """The first loss of stability of x = 0 as |G| grows.

    Attributes
    ----------
    G_critical
        Smallest ``|G|`` at which a multiplier reaches the unit circle.
    multiplier
        +1 (harmonic mode: the transcritical point of Figs 3, 4) or -1 (subharmonic).
    multipliers
        Both multipliers at ``G_critical``.
    """

    G_critical: float
    multiplier: int
    multipliers: np.ndarray


def critical_G(
    beta: float,
    omega: float,
    *,
    G_max: float = 5.0,
    dG: float = 0.01,
    nsteps: int = 400,
    tol: float = 1e-12,
) -> MathieuCritical | None:
    """Critical parametric excitation ``G_critical`` of x = 0 at given beta and omega.

    Scans ``G`` upward in steps ``dG`` for the first sign change of
    ``|tr Phi| - (1 + det Phi)`` and refines it by Brent's method.

    Returns
    -------
    MathieuCritical or None
        ``None`` if x = 0 stays stable up to ``G_max``.
    """
    from scipy.optimize import brentq

    g0, f0 = 0.0, _margin(0.0, beta, omega, nsteps)
    n = int(math.ceil(G_max / dG))
    for i in range(1, n + 1):
        g1 = i * dG
        f1 = _margin(g1, beta, omega, nsteps)
        if f0 < 0 <= f1:
            gc = brentq(_margin, g0, g1, args=(beta, omega, nsteps), xtol=tol)
            P = monodromy_x0(gc, beta, omega, nsteps)
            sign = 1 if P[0, 0] + P[1, 1] > 0 else -1
            return MathieuCritical(gc, sign, multipliers_x0(gc, beta, omega, nsteps))
        g0, f0 = g1, f1
    return None


def hill_determinant(
    G: float, beta: float, omega: float, n_harm: int = 20, half: bool = False
) -> float:
    """Hill's determinant of the damped Mathieu equation (an independent check).

    A period-T solution (multiplier +1) ``xi = sum c_n exp(i n w t)`` exists where the
    truncated determinant of ``(1 - n^2 w^2 + i beta n w) c_n + (G/2)(c_{n-1} + c_{n+1})
    = 0`` vanishes; with ``half=True`` the harmonics are ``n + 1/2`` (period 2T,
    multiplier -1).  The determinant is real (conjugation reverses the index order).
    """
    ks = np.arange(-n_harm, n_harm + 1) + (0.5 if half else 0.0)
    if half:
        ks = ks[:-1]
    A = np.diag(1.0 - ks**2 * omega**2 + 1j * beta * ks * omega).astype(complex)
    idx = np.arange(len(ks) - 1)
    A[idx, idx + 1] = G / 2
    A[idx + 1, idx] = G / 2
    # scale rows to keep the determinant O(1)
    d = np.abs(np.diag(A)) + abs(G)
    A = A / d[:, None]
    return float(np.real(np.linalg.det(A)))


def ince_strutt_chart(
    omegas: np.ndarray,
    Gs: np.ndarray,
    beta: float,
    nsteps: int = 200,
) -> np.ndarray:
    """Largest Floquet multiplier modulus of x = 0 on a grid (Ince–Strutt chart).

    Parameters
    ----------
    omegas, Gs
        Grid of frequencies and parametric magnitudes.
    beta
        Damping.
    nsteps
        RK4 steps per forcing period.

    Returns
    -------
    ndarray (len(Gs), len(omegas))
        ``max |mu|``; x = 0 is unstable where it exceeds 1.
    """
    return multiplier_chart(
        np.asarray(omegas, float), np.asarray(Gs, float), float(beta), int(nsteps)
    )


def transcritical_branch(
    beta: float,
    omega: float,
    amplitude: float,
    *,
    nsteps: int = 400,
) -> tuple[np.ndarray, float]:
    """A point of the non-trivial harmonic branch through ``x = 0`` at ``G_critical`` (F = 0).

    Solves ``P(y) = y`` (eq. 45 with F = 0) with ``y . e = amplitude`` for ``(y, G)``,
    ``e`` the eigenvector of the multiplier +1 of x = 0 at ``G_critical``.  For the
    quadratic (biased) restoring force the branch crosses ``x = 0`` transversally:
    ``G - G_critical`` is linear in the amplitude (a transcritical bifurcation, Fig. 4),
    not quadratic as in a pitchfork.

    Returns
    -------
    y, G
        Stroboscopic point and the parametric magnitude.
    """
    from hullsim.dynamics.orbits import ConvergenceError, Line, System, _residual

    crit = critical_G(beta, omega, nsteps=nsteps)
    if crit is None or crit.multiplier != 1:
        raise ConvergenceError("x = 0 has no multiplier +1 crossing at this beta, omega")
    P = monodromy_x0(crit.G_critical, beta, omega, nsteps)
    w, V = np.linalg.eig(P)
    e = np.real(V[:, int(np.argmin(np.abs(w - 1.0)))])
    e /= np.linalg.norm(e)
    sys_ = System(beta, omega, 0.0, nsteps)
    line = Line.g_axis(0.0)
    z = np.array([amplitude * e[0], amplitude * e[1], crit.G_critical])
    for _ in range(50):
        R, J, _ = _residual(sys_, line, z, 1)
        A = np.vstack([J, [e[0], e[1], 0.0]])
        b = -np.concatenate([R, [np.dot(z[:2], e) - amplitude]])
        dz = np.linalg.solve(A, b)
        z = z + dz
        if np.linalg.norm(dz) < 1e-12:
            return z[:2], float(z[2])
    raise ConvergenceError("transcritical branch: Newton did not converge")
