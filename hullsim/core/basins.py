"""The compiled safe-basin kernel: many starts of eq. (45) at once (:mod:`hullsim.dynamics.basins`).

One loop over all starts, threaded (``prange``) across the cores.  The forcing
``sin(omega t)`` and ``cos(omega t + psi)`` at the RK4 stage times are evaluated once
per (half) step, for all starts together, in two periodic tables of ``2 n`` entries
(the forcing repeats every cycle of ``n`` steps).  Each thread runs :data:`LANES`
starts side by side, one vectorised RK4 step (:func:`hullsim.core.canonical.rk4_step`)
for all of them at a time, and a start leaves its lane, for the next, as soon as it
escapes.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from hullsim.core.canonical import rk4_step

#: Starts a kernel thread integrates side by side (one vectorised RK4 step for all).
LANES = 16


@nb.njit(cache=True, parallel=True)
def basin_kernel(starts, tabs, nper, ncycles, dt, eq, rest, bounds, nrec, outs):
    """RK4 of every start over ``ncycles`` cycles of ``nper`` steps, early exit on escape.

    ``sin_tab[k]``, ``cos_tab[k]`` (k < 2 nper) are the forcing at ``t0 + k dt / 2``;
    they repeat every cycle.  Fills ``esc[i]`` (escape step, or -1 if safe), the end
    state and, if ``nrec > 0``, ``rec[i, r]`` the Poincaré points (x, v) after each of
    the last ``nrec`` cycles.

    Each of (up to) 64 chunks, spread over the threads, takes the starts ``b, b +
    nchunk, ...`` (so that every thread gets starts from the whole window and they
    finish together) and runs them :data:`LANES` at a time: one RK4 step of all lanes
    is a loop without branches (the compiler vectorises it; the step is
    :func:`hullsim.core.canonical.rk4_step`), then a lane whose start
    escaped or finished takes the next start of the chunk.  Each lane does exactly the
    arithmetic of a one-start RK4 loop, so the results do not depend on the lanes.
    The restoring is ``(kind, coef, cx0, ch, cih)`` of :mod:`hullsim.core.canonical`.

    Parameters
    ----------
    starts
        (x0s, v0s): the starts, (n,) each.
    tabs
        (sin_tab, cos_tab), (2 nper,) each.
    nper, ncycles, dt
        Steps per cycle, cycles and the step.
    eq
        (F, G, beta, beta2) of eq. (45).
    rest
        The restoring ``(kind, coef, cx0, ch, cih)``.
    bounds
        (x_hi, x_lo): a start escapes when x leaves (x_lo, x_hi).
    nrec
        Cycles recorded at the end (0: none).
    outs
        (rec, esc, x_end, v_end), filled: (n, nrec, 2), (n,), (n,), (n,).
    """
    x0s, v0s = starts
    sin_tab, cos_tab = tabs
    F, G, beta, beta2 = eq
    kind, coef, cx0, ch, cih = rest
    x_hi, x_lo = bounds
    rec, esc, x_end, v_end = outs
    n = x0s.shape[0]
    nchunk = 64 if n >= 64 * LANES else max(1, n // LANES)
    nsteps = nper * ncycles
    first_rec = ncycles - nrec
    for b in nb.prange(nchunk):
        x = np.zeros(LANES)
        v = np.zeros(LANES)
        idx = np.full(LANES, -1, dtype=np.int64)
        stp = np.zeros(LANES, dtype=np.int64)
        kk = np.zeros(LANES, dtype=np.int64)
        q = b * 1 + 0  # the next start of this chunk (a copy: numba forbids writing b)
        nact = 0
        for lane in range(LANES):
            if q < n:
                idx[lane] = q
                x[lane] = x0s[q]
                v[lane] = v0s[q]
                q += nchunk
                nact += 1
        while nact > 0:
            for lane in range(LANES):  # one RK4 step of every lane
                k = kk[lane]
                kn = k + 1
                if kn == nper:
                    kn = 0
                s0 = sin_tab[2 * k]
                c0 = cos_tab[2 * k]
                s1 = sin_tab[2 * k + 1]
                c1 = cos_tab[2 * k + 1]
                s2 = sin_tab[2 * kn]
                c2 = cos_tab[2 * kn]
                x[lane], v[lane] = rk4_step(
                    x[lane], v[lane], dt, F * s0, G * c0, F * s1, G * c1, F * s2, G * c2,
                    beta, beta2, kind, coef, cx0, ch, cih,
                )  # fmt: skip
                kk[lane] = kn
                stp[lane] += 1
            for lane in range(LANES):  # escapes, records, finished starts, refills
                i = idx[lane]
                if i < 0:
                    x[lane] = 0.0
                    v[lane] = 0.0
                    continue
                xl = x[lane]
                st = stp[lane]
                if not (xl < x_hi and xl > x_lo):  # escaped (also catches nan)
                    esc[i] = st
                    x_end[i] = np.nan
                    v_end[i] = np.nan
                else:
                    if nrec > 0 and kk[lane] == 0:
                        cyc = st // nper - 1
                        if cyc >= first_rec:
                            rec[i, cyc - first_rec, 0] = xl
                            rec[i, cyc - first_rec, 1] = v[lane]
                    if st < nsteps:
                        continue
                    esc[i] = -1
                    x_end[i] = xl
                    v_end[i] = v[lane]
                if q < n:
                    idx[lane] = q
                    x[lane] = x0s[q]
                    v[lane] = v0s[q]
                    q += nchunk
                else:
                    idx[lane] = -1
                    x[lane] = 0.0
                    v[lane] = 0.0
                    nact -= 1
                stp[lane] = 0
                kk[lane] = 0
