"""The canonical capsize equation in its general phase, eqs (36), (45), (46).

.. math::

    \\ddot x + \\beta \\dot x + x(1 - x)[1 + G\\cos(\\omega t + \\psi)] = F \\sin \\omega t

``psi = 0`` is the cos/sin equation (36); ``psi = 3*pi/2`` (270°) is the sin/sin
equation (46) (``cos(wt + 3pi/2) = sin wt``); any other ``psi`` is (45) with
``G = -b w^2/g`` and ``F = -a w^2``.  Time is the scaled time ``t = omega_n tau``
and ``x = theta/theta_v`` is measured from the tilted equilibrium, positive
towards the heeled side; escape over the hilltop (``x > 1``) is capsize.

The right-hand side, its variational form and the RK4 step are plain numba functions
on floats in :mod:`hullsim.core.canonical`; :func:`rhs` and :func:`rk4` call them.
"""

from __future__ import annotations

import math

import numpy as np

from hullsim.core.canonical import QUADRATIC, accel, forcing, restoring, trajectory

#: Phase psi of the parametric term for each named equation.
EQ_PSI: dict[str, float] = {"36": 0.0, "46": 1.5 * math.pi}

_NO_TABLE = np.zeros((0, 4))


def psi_for(eq: str, psi_deg: float | None = None) -> float:
    """Phase psi (radians) of the parametric term for ``--eq 36|46|45``.

    Parameters
    ----------
    eq
        ``"36"`` (cos/sin, psi = 0), ``"46"`` (sin/sin, psi = 270°) or ``"45"``
        (general phase, ``psi_deg`` required).
    psi_deg
        Phase in degrees for eq. (45).

    Returns
    -------
    float
        psi in radians.
    """
    from hullsim.errors import HullsimError

    if eq == "45":
        if psi_deg is None:
            raise HullsimError("--eq 45 needs --psi DEG")
        return math.radians(psi_deg)
    if eq not in EQ_PSI:
        raise HullsimError(f"unknown equation {eq!r}: choose 36, 46 or 45")
    if psi_deg is not None:
        raise HullsimError(f"--psi applies to --eq 45 only, not {eq}")
    return EQ_PSI[eq]


def rhs(
    t: float, y: np.ndarray, beta: float, omega: float, F: float, G: float, psi: float
) -> np.ndarray:
    """First-order form of eq. (45) for :func:`scipy.integrate.solve_ivp`."""
    x, v = float(y[0]), float(y[1])
    fs, gc = forcing(float(t), float(omega), float(psi), 0.0, float(F), float(G), 0.0, 0.0, 0.0)
    r = restoring(x, QUADRATIC, _NO_TABLE, 0.0, 1.0, 1.0)
    return np.array([v, accel(v, r, fs, gc, float(beta), 0.0)])


def rk4(
    x0: float,
    v0: float,
    t0: float,
    dt: float,
    nsteps: int,
    beta: float,
    omega: float,
    F: float,
    G: float,
    psi: float,
) -> np.ndarray:
    """Classical RK4 trajectory of eq. (45); returns an (nsteps + 1, 2) array of (x, x').

    Steps at ``t0 + n dt`` (:func:`hullsim.core.canonical.trajectory`); rows after a
    non-finite state are NaN.
    """
    out, _ = trajectory(
        float(x0), float(v0), float(t0), float(dt), int(nsteps), float(omega), float(psi), 0.0,
        float(F), float(G), float(beta), 0.0, QUADRATIC, _NO_TABLE, 0.0, 1.0, 1.0,
        0.0, 0.0, 0.0, -math.inf, math.inf,
    )  # fmt: skip
    if len(out) < nsteps + 1:
        out = np.vstack([out, np.full((nsteps + 1 - len(out), 2), np.nan)])
    return out
