"""A function tabulated as a piecewise cubic on a uniform grid: evaluation and slope.

One layout for every table of hullsim (the G_z and v_s tables of the reduced model,
:class:`hullsim.models.reduced.Table`, and the restoring curves R(x) of the roll
equation, :class:`hullsim.models.roll.RestoringCurve`):

``coef``   (m, 4) row ``j`` the cubic of interval ``j``, lowest power first:
           ``c0 + c1 d + c2 d^2 + c3 d^3`` with ``d = x - (x0 + j h)``
           (scipy's ``CubicSpline.c[::-1].T``)
``x0, h``  left end of the table and the interval width
``ih``     ``1 / h``, so that the hot loops multiply instead of divide

Beyond the table the end cubics extend.
"""

from __future__ import annotations

import numba as nb
import numpy as np


@nb.njit(cache=True, nogil=True, inline="always")
def table_cell(coef, x0, h, ih, x):
    """Interval ``j`` of ``x`` and the offset ``d = x - (x0 + j h)`` in it, as ``(j, d)``.

    Left of the table ``j = 0``, right of it ``j = m - 1`` (the end cubics extend); a
    NaN ``x`` gives ``j = 0`` and a NaN ``d``.
    """
    m = coef.shape[0]
    # clamped as a float, so that no integer conversion is out of range: max(0.0, nan)
    # is 0.0 (Python's rule, the first argument unless the second is larger)
    j = int(min(max(0.0, (x - x0) * ih), m - 1.0))
    return j, x - (x0 + j * h)


@nb.njit(cache=True, nogil=True, inline="always")
def table_eval(coef, x0, h, ih, x):
    """The tabulated function at ``x``."""
    j, d = table_cell(coef, x0, h, ih, x)
    return coef[j, 0] + d * (coef[j, 1] + d * (coef[j, 2] + d * coef[j, 3]))


@nb.njit(cache=True, nogil=True)
def table_deriv(coef, x0, h, ih, x):
    """The slope of the tabulated function at ``x``."""
    j, d = table_cell(coef, x0, h, ih, x)
    return coef[j, 1] + d * (2.0 * coef[j, 2] + 3.0 * d * coef[j, 3])


@nb.njit(cache=True, nogil=True)
def table_values(coef, x0, h, ih, xs, deriv, out):
    """:func:`table_eval` (:func:`table_deriv` with ``deriv``) at each ``xs[i]``, into ``out``."""
    for i in range(xs.shape[0]):
        if deriv:
            out[i] = table_deriv(coef, x0, h, ih, xs[i])
        else:
            out[i] = table_eval(coef, x0, h, ih, xs[i])


def evaluate(coef, x0: float, h: float, x, deriv: bool = False):
    """The table (or its slope) at ``x`` of any shape; a float for a scalar ``x``.

    Parameters
    ----------
    coef, x0, h
        The table (see the module docstring).
    x
        Where to evaluate.
    deriv
        The slope instead of the value.
    """
    xa = np.asarray(x, dtype=float)
    flat = np.ascontiguousarray(xa.ravel())
    out = np.empty(flat.shape)
    table_values(coef, float(x0), float(h), 1.0 / h, flat, deriv, out)
    return out.reshape(xa.shape) if xa.ndim else float(out[0])
