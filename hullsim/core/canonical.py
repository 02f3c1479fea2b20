"""The roll equation of the canonical family, eq. (45): one right-hand side, its restoring
variants, its variational form and one classical RK4 step.

.. math::

    \\ddot x + \\beta \\dot x + \\beta_2 \\dot x|\\dot x|
    + r(x)\\,[1 + E\\,G\\cos(\\omega t - \\chi_0 + \\psi)] = E\\,F\\sin(\\omega t - \\chi_0)

with the restoring ``r(x)`` one of

``QUADRATIC``  ``x(1 - x)``, eq. (32): eqs (36) (``psi = 0``), (46) (``psi = 270°``), (45)
``SYMMETRIC``  ``x(1 - x^2)``, the symmetric form of an unbiased hull
``TABLE``      a piecewise cubic of :mod:`hullsim.core.table` (a hull's tabulated moment)

``beta2`` the quadratic damping (0 for the canonical model), ``E`` the pulse taper of
:func:`hullsim.core.waves.pulse_envelope` (1 without a pulse) and ``chi0`` the wave's
phase at the hull (the time origin of the forcing, 0 in the studies).

The restoring is ``(kind, coef, x0, h, ih)``: its kind and the table (an empty ``(0, 4)``
array for the polynomials), one tuple ``rest`` for :func:`variational`, its RK4 step and
:func:`trajectory`, its five values for :func:`rk4_step` (in the basin kernel's vectorised
lane loop), :func:`restoring`, :func:`restoring_slope` and :func:`restoring_values`.
The forcing enters :func:`accel` and :func:`rk4_step` as its values ``fs = E F sin(...)``
and ``gc = E G cos(...)`` at the stage times, so that the basin kernel can take them from periodic
tables (:mod:`hullsim.core.basins`) and the others from :func:`forcing`.

The functions of the inner loops are compiled into their callers (numba's
``inline="always"``), where measured to matter: without it the basin kernel's lane
loop no longer vectorises (2.5 times slower) and the period map passes its arrays on
every step (30 % slower).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hullsim.core.table import table_deriv, table_eval
from hullsim.core.waves import pulse_envelope

#: Kinds of restoring r(x).
QUADRATIC, SYMMETRIC, TABLE = 0, 1, 2
#: Status of :func:`trajectory`: ran to the end, left (x_lo, x_hi) (capsize), non-finite.
OK, ESCAPED, NONFINITE = 0, 1, 2


@nb.njit(cache=True, nogil=True, inline="always")
def restoring(x, kind, coef, x0, h, ih):
    """The restoring r(x) of the given kind (see the module docstring)."""
    # the quadratic case first: tested first, the table stops the basin kernel's lane
    # loop from vectorising for the polynomials (measured 2.7 times slower)
    if kind == QUADRATIC:
        return x * (1.0 - x)
    if kind == SYMMETRIC:
        return x * (1.0 - x * x)
    return table_eval(coef, x0, h, ih, x)


@nb.njit(cache=True, nogil=True)
def restoring_slope(x, kind, coef, x0, h, ih):
    """The slope r'(x) of :func:`restoring`."""
    if kind == QUADRATIC:
        return 1.0 - 2.0 * x
    if kind == SYMMETRIC:
        return 1.0 - 3.0 * x * x
    return table_deriv(coef, x0, h, ih, x)


@nb.njit(cache=True, nogil=True, inline="always")
def accel(v, r, fs, gc, beta, beta2):
    """x'' of eq. (45): ``fs - beta v - beta2 v|v| - r (1 + gc)``.

    Parameters
    ----------
    v
        x'.
    r
        The restoring r(x) (:func:`restoring`).
    fs, gc
        The forcing ``E F sin(omega t - chi0)`` and ``E G cos(omega t - chi0 + psi)``.
    beta, beta2
        Linear and quadratic damping.
    """
    return fs - beta * v - beta2 * v * abs(v) - r * (1.0 + gc)


@nb.njit(cache=True, nogil=True)
def forcing(t, omega, psi, chi0, F, G, ncyc, ramp, cyc0):
    """``(fs, gc)`` of :func:`accel` at time t.

    ``E`` is the pulse taper at the cycle count ``omega t / 2 pi + cyc0`` of a pulse of
    ``ncyc`` cycles with ramps of ``ramp`` cycles (1 when ``ncyc <= 0``).
    """
    ph = omega * t - chi0
    e = 1.0
    if ncyc > 0.0:
        e = pulse_envelope(omega * t / (2.0 * math.pi) + cyc0, ncyc, ramp)[0]
    return e * F * math.sin(ph), e * G * math.cos(ph + psi)


@nb.njit(cache=True, nogil=True, inline="always")
def rk4_step(x, v, dt, f0, g0, f1, g1, f2, g2, beta, beta2, kind, coef, x0, h, ih):
    """One classical RK4 step of eq. (45) from (x, v); returns the new (x, v).

    ``(f0, g0)``, ``(f1, g1)``, ``(f2, g2)`` are the forcing values of :func:`accel` at
    the start, the middle and the end of the step; ``(kind, coef, x0, h, ih)`` the
    restoring.  Its 16 arguments stay apart: the basin kernel's lane loop, into which
    this step is inlined, no longer vectorised with the restoring passed as one tuple
    (measured 2 times slower).
    """
    hdt = 0.5 * dt
    a1 = accel(v, restoring(x, kind, coef, x0, h, ih), f0, g0, beta, beta2)
    xa = x + hdt * v
    va = v + hdt * a1
    a2 = accel(va, restoring(xa, kind, coef, x0, h, ih), f1, g1, beta, beta2)
    xb = x + hdt * va
    vb = v + hdt * a2
    a3 = accel(vb, restoring(xb, kind, coef, x0, h, ih), f1, g1, beta, beta2)
    xc = x + dt * vb
    vc = v + dt * a3
    a4 = accel(vc, restoring(xc, kind, coef, x0, h, ih), f2, g2, beta, beta2)
    d6 = dt / 6.0
    return x + d6 * (v + 2.0 * va + 2.0 * vb + vc), v + d6 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)


@nb.njit(cache=True, nogil=True, inline="always")
def variational(y, s, c, F, G, dF, dG, beta, beta2, rest, out):
    """Eq. (45) with its variational equations and parameter sensitivity (8 states).

    ``y = [x, v, P11, P12, P21, P22, s1, s2]``: the state, the monodromy matrix
    ``d(x, v)/d(x0, v0)`` (row-major) and the derivative along ``(dF, dG)`` in the
    (F, G) plane; ``s = sin(omega t)``, ``c = cos(omega t + psi)``.  Fills ``out`` with
    ``dy/dt``; ``rest`` is the restoring ``(kind, coef, x0, h, ih)``.
    """
    kind, coef, x0, h, ih = rest
    x = y[0]
    v = y[1]
    r = restoring(x, kind, coef, x0, h, ih)
    a = accel(v, r, F * s, G * c, beta, beta2)
    j21 = -restoring_slope(x, kind, coef, x0, h, ih) * (1.0 + G * c)
    j22 = -beta - 2.0 * beta2 * abs(v)
    out[0] = v
    out[1] = a
    out[2] = y[4]
    out[3] = y[5]
    out[4] = j21 * y[2] + j22 * y[4]
    out[5] = j21 * y[3] + j22 * y[5]
    out[6] = y[7]
    out[7] = j21 * y[6] + j22 * y[7] + dF * s - dG * r * c


@nb.njit(cache=True, nogil=True, inline="always")
def rk4_step_variational(y, t, dt, drive, beta, beta2, rest, k, tmp):
    """One classical RK4 step of :func:`variational` from time t; updates ``y`` in place.

    ``drive`` = ``(omega, psi, F, G, dF, dG)``: the forcing and the direction of the
    sensitivity; ``rest`` the restoring ``(kind, coef, x0, h, ih)``; ``k`` (4, 8) and
    ``tmp`` (8) are scratch.  The state ``(x, v)`` takes exactly the
    arithmetic of :func:`rk4_step`.  The four stages are one loop (one copy of the
    inlined right-hand side, for the compile time).
    """
    omega, psi, F, G, dF, dG = drive
    n = y.shape[0]
    for st in range(4):
        c = 0.0 if st == 0 else (0.5 if st < 3 else 1.0)
        s, co = forcing(t + c * dt, omega, psi, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0)
        for j in range(n):
            tmp[j] = y[j] + c * dt * k[st - 1, j] if st > 0 else y[j]
        variational(tmp, s, co, F, G, dF, dG, beta, beta2, rest, k[st])
    for j in range(n):
        y[j] += dt / 6.0 * (k[0, j] + 2.0 * k[1, j] + 2.0 * k[2, j] + k[3, j])


@nb.njit(cache=True, nogil=True)
def trajectory(x0, v0, t0, dt, nsteps, wave, beta, beta2, rest, bounds):
    """RK4 trajectory of eq. (45) from (x0, v0) at t0, steps t0 + n dt.

    Parameters
    ----------
    x0, v0, t0
        The start (x, x') and its time.
    dt, nsteps
        The step and the number of steps.
    wave
        ``(omega, psi, chi0, F, G, ncyc, ramp, cyc0)``: the forcing of :func:`forcing`
        (the pulse ``ncyc``, ``ramp``, ``cyc0``; ``ncyc`` 0 without one).
    beta, beta2
        Linear and quadratic damping.
    rest
        The restoring ``(kind, coef, x0, h, ih)`` (the module docstring).
    bounds
        ``(x_lo, x_hi)``: the run stops when x leaves them (or the state is not finite).

    Returns
    -------
    (out, status)
        ``out`` (n + 1, 2) rows (x, x') up to and including the last step taken; status
        OK, ESCAPED or NONFINITE.
    """
    omega, psi, chi0, F, G, ncyc, ramp, cyc0 = wave
    kind, coef, tx0, th, tih = rest
    x_lo, x_hi = bounds
    out = np.empty((nsteps + 1, 2))
    out[0, 0] = x0
    out[0, 1] = v0
    x = x0
    v = v0
    for n in range(nsteps):
        t = t0 + n * dt
        f0, g0 = forcing(t, omega, psi, chi0, F, G, ncyc, ramp, cyc0)
        f1, g1 = forcing(t + 0.5 * dt, omega, psi, chi0, F, G, ncyc, ramp, cyc0)
        f2, g2 = forcing(t + dt, omega, psi, chi0, F, G, ncyc, ramp, cyc0)
        x, v = rk4_step(x, v, dt, f0, g0, f1, g1, f2, g2, beta, beta2, kind, coef, tx0, th, tih)
        out[n + 1, 0] = x
        out[n + 1, 1] = v
        if not (math.isfinite(x) and math.isfinite(v)):
            return out[: n + 2], NONFINITE
        if x > x_hi or x < x_lo:
            return out[: n + 2], ESCAPED
    return out, OK


@nb.njit(cache=True, nogil=True)
def restoring_values(xs, kind, coef, x0, h, ih, out):
    """:func:`restoring` at every ``xs[i]``, into ``out``."""
    for i in range(xs.shape[0]):
        out[i] = restoring(xs[i], kind, coef, x0, h, ih)
