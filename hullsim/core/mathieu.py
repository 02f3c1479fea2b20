"""Compiled Ince-Strutt chart of the tilted equilibrium x = 0 (:mod:`hullsim.dynamics.mathieu`)."""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hullsim.core.orbits import flow_var_canonical


@nb.njit(cache=True, nogil=True)
def multiplier_chart(omegas, Gs, beta, nsteps):
    """Largest Floquet multiplier modulus of x = 0 (F = 0) at every (Gs[i], omegas[j])."""
    out = np.empty((Gs.shape[0], omegas.shape[0]))
    for j in range(omegas.shape[0]):
        for i in range(Gs.shape[0]):
            r = flow_var_canonical(0.0, 0.0, 1, nsteps, beta, omegas[j], 0.0, Gs[i], 0.0, 0.0, 0.0)
            tr = r[2] + r[5]
            det = r[2] * r[5] - r[3] * r[4]
            disc = tr * tr - 4.0 * det
            if disc >= 0.0:
                s = math.sqrt(disc)
                out[i, j] = max(abs(0.5 * (tr + s)), abs(0.5 * (tr - s)))
            else:
                out[i, j] = math.sqrt(abs(det))
    return out
