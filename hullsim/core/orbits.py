"""Compiled loops of the periodic-orbit studies of eq. (45) (:mod:`hullsim.dynamics.orbits`).

Every loop integrates the one right-hand side of :mod:`hullsim.core.canonical` by its
RK4 steps, over whole forcing periods from t = 0 (the forcing ``F sin(omega t)``,
``G cos(omega t + psi)``, no pulse); the quadratic damping, the restoring and the escape
thresholds are passed as one tuple ``model = (beta2, kind, coef, cx0, ch, cih, xhi, xlo)``
(:attr:`hullsim.dynamics.orbits.System.kernel_args`), unpacked once per kernel.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hullsim.core.canonical import QUADRATIC, forcing, rk4_step, rk4_step_variational

#: |x| beyond which a trajectory counts as escaped (capsized); far past the hilltop x = 1.
XESC = 20.0


@nb.njit(cache=True, nogil=True)
def flow_var(x0, v0, nper, nsteps, beta, omega, F, G, psi, dF, dG, model):
    """Integrate state + monodromy + sensitivity over ``nper`` forcing periods from t = 0.

    Returns ``[x, v, P11, P12, P21, P22, s1, s2]`` (:func:`hullsim.core.canonical.variational`);
    NaN everywhere on escape (``x`` leaves ``(xlo, xhi)``).
    """
    beta2, kind, coef, cx0, ch, cih, xhi, xlo = model
    rest = (kind, coef, cx0, ch, cih)
    drive = (omega, psi, F, G, dF, dG)
    y = np.zeros(8)
    y[0] = x0
    y[1] = v0
    y[2] = 1.0
    y[5] = 1.0
    k = np.empty((4, 8))
    tmp = np.empty(8)
    T = 2.0 * math.pi / omega
    dt = T / nsteps
    for _p in range(nper):
        for i in range(nsteps):
            rk4_step_variational(y, i * dt, dt, drive, beta, beta2, rest, k, tmp)
            if not (xlo < y[0] < xhi):
                y[:] = np.nan
                return y
    return y


@nb.njit(cache=True, nogil=True)
def flow_var_canonical(x0, v0, nper, nsteps, beta, omega, F, G, psi, dF, dG):
    """:func:`flow_var` for the canonical eq. (45): ``x(1 - x)``, linear damping, |x| < XESC."""
    model = (0.0, QUADRATIC, np.zeros((0, 4)), 0.0, 1.0, 1.0, XESC, -XESC)
    return flow_var(x0, v0, nper, nsteps, beta, omega, F, G, psi, dF, dG, model)


@nb.njit(cache=True, nogil=True)
def cycle(x, v, nsteps, beta, omega, F, G, psi, model):
    """One forcing period of the model from t = 0 by RK4 (state only); NaN on escape."""
    beta2, kind, coef, cx0, ch, cih, xhi, xlo = model
    T = 2.0 * math.pi / omega
    dt = T / nsteps
    for i in range(nsteps):
        t = i * dt
        f0, g0 = forcing(t, omega, psi, 0.0, F, G, 0.0, 0.0, 0.0)
        f1, g1 = forcing(t + 0.5 * dt, omega, psi, 0.0, F, G, 0.0, 0.0, 0.0)
        f2, g2 = forcing(t + dt, omega, psi, 0.0, F, G, 0.0, 0.0, 0.0)
        x, v = rk4_step(x, v, dt, f0, g0, f1, g1, f2, g2, beta, beta2, kind, coef, cx0, ch, cih)
        if not (xlo < x < xhi):
            return np.nan, np.nan
    return x, v


@nb.njit(cache=True, nogil=True)
def strobe_ramp(x0, v0, Fs, Gs, nsteps, beta, omega, psi, model):
    """Stroboscopic samples under per-cycle forcing ``Fs[k], Gs[k]``; stops at escape.

    Returns ``(samples (n + 1, 2), k_escape)`` with ``k_escape = -1`` if none; samples
    after an escape are NaN.
    """
    n = Fs.shape[0]
    out = np.full((n + 1, 2), np.nan)
    out[0, 0] = x0
    out[0, 1] = v0
    x, v = x0, v0
    for k in range(n):
        x, v = cycle(x, v, nsteps, beta, omega, Fs[k], Gs[k], psi, model)
        if x != x:
            return out, k
        out[k + 1, 0] = x
        out[k + 1, 1] = v
    return out, -1


@nb.njit(cache=True, nogil=True)
def cloud(xs, vs, ncycles, nkeep, nsteps, beta, omega, F, G, psi, model):
    """Integrate many starts for ``ncycles``; keep the last ``nkeep`` stroboscopic points.

    Returns ``(tail (npts, nkeep, 2), escaped (npts,) bool)``.
    """
    npts = xs.shape[0]
    tail = np.full((npts, nkeep, 2), np.nan)
    esc = np.zeros(npts, dtype=np.bool_)
    for i in range(npts):
        x, v = xs[i], vs[i]
        for k in range(ncycles):
            x, v = cycle(x, v, nsteps, beta, omega, F, G, psi, model)
            if x != x:
                esc[i] = True
                break
            j = k - (ncycles - nkeep)
            if j >= 0:
                tail[i, j, 0] = x
                tail[i, j, 1] = v
    return tail, esc
