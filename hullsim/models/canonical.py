"""The canonical capsize equation in its general phase, eqs (36), (45), (46).

.. math::

    \\ddot x + \\beta \\dot x + x(1 - x)[1 + G\\cos(\\omega t + \\psi)] = F \\sin \\omega t

``psi = 0`` is the cos/sin equation (36); ``psi = 3*pi/2`` (270°) is the sin/sin
equation (46) (``cos(wt + 3pi/2) = sin wt``); any other ``psi`` is (45) with
``G = -b w^2/g`` and ``F = -a w^2``.  Time is the scaled time ``t = omega_n tau``
and ``x = theta/theta_v`` is measured from the tilted equilibrium, positive
towards the heeled side; escape over the hilltop (``x > 1``) is capsize.

The right-hand side is a plain numba function on floats (as poliastro's core):
the studies in :mod:`hullsim.dynamics` call it from their own compiled loops.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

#: Phase psi of the parametric term for each named equation.
EQ_PSI: dict[str, float] = {"36": 0.0, "46": 1.5 * math.pi}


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


@nb.njit(cache=True, fastmath=False)
def accel(
    x: float, v: float, t: float, beta: float, omega: float, F: float, G: float, psi: float
) -> float:
    """Acceleration x'' of eq. (45) at state (x, v = x') and scaled time t."""
    return (
        F * math.sin(omega * t) - beta * v - x * (1.0 - x) * (1.0 + G * math.cos(omega * t + psi))
    )


def rhs(
    t: float, y: np.ndarray, beta: float, omega: float, F: float, G: float, psi: float
) -> np.ndarray:
    """First-order form of eq. (45) for :func:`scipy.integrate.solve_ivp`."""
    x, v = y
    return np.array(
        [
            v,
            F * math.sin(omega * t)
            - beta * v
            - x * (1.0 - x) * (1.0 + G * math.cos(omega * t + psi)),
        ]
    )


@nb.njit(cache=True)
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
    """Classical RK4 trajectory of eq. (45); returns an (nsteps + 1, 2) array of (x, x')."""
    out = np.empty((nsteps + 1, 2))
    x, v, t = x0, v0, t0
    out[0, 0], out[0, 1] = x, v
    for i in range(nsteps):
        k1x, k1v = v, accel(x, v, t, beta, omega, F, G, psi)
        k2x, k2v = (
            v + 0.5 * dt * k1v,
            accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v, t + 0.5 * dt, beta, omega, F, G, psi),
        )
        k3x, k3v = (
            v + 0.5 * dt * k2v,
            accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v, t + 0.5 * dt, beta, omega, F, G, psi),
        )
        k4x, k4v = v + dt * k3v, accel(x + dt * k3x, v + dt * k3v, t + dt, beta, omega, F, G, psi)
        x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x)
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        t += dt
        out[i + 1, 0], out[i + 1, 1] = x, v
    return out
