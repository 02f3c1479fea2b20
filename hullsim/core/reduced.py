"""Compiled reduced roll model, eq. (30a)/(31a): its right-hand side and RK4 loop.

The equation, its terms and the tables are described in :mod:`hullsim.models.reduced`,
which builds the arguments (:class:`~hullsim.models.reduced.ReducedParams`) and calls
:func:`reduced_rk4`.  The wave is :mod:`hullsim.core.waves`' at the hull's mean
position, the G_z and v_s tables those of :mod:`hullsim.core.table`.

With a wave that varies along the hull (:mod:`hullsim.models.reduction`) the same loop
takes the restoring m g_e G_z(theta, psi), the height of G and the stations' mean wave
angle phi(psi) from tables over the relative roll and the wave phase psi: each a Fourier
series in psi whose coefficients are cubic tables in theta (:func:`wave_series`).  The
phase at time t is ``psi0 + rate * t`` (:func:`phase_at`, the one place it is formed).
In a wave uniform along the hull ``along`` is False and the midship path runs unchanged.

Data layout
-----------
:func:`reduced_rk4` takes its scalars in one float vector and its tables as arrays:

``ph``      (P_N,) parameters, indices :data:`P_M` ... :data:`P_ALONG`:
            m (kg), I, I + a44 (kg m^2), b44 (N m s), the quadratic coefficient q,
            the wind lever l_w (m) and exponent n, g (m/s^2), the point (x0, y0) where
            the wave is evaluated, the start and step of the G_z and v_s tables (rad),
            the capsize limits on the relative roll (rad), and 1.0 where the restoring
            comes from the tables of the wave along the hull (0.0: the midship path)
``gzc``     (cells, 4) the G_z table's cubic coefficients (:mod:`hullsim.core.table`)
``vsc``     (cells, 4) the v_s table's
``wave``    (components, pulse, linear): the arguments of
            :func:`hullsim.core.waves.kinematics` and :func:`~hullsim.core.waves.roll_field`
``wt``      the tables of the wave along the hull, a tuple indexed by :data:`W_MOMENT`
            ... :data:`W_DRIFT` (:func:`_along_acc`; of the right types but never read on
            the midship path)
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hullsim.core.table import table_cell, table_eval
from hullsim.core.waves import GE, NKIN, PHI, PHI2, UY, kinematics, roll_field

#: Columns of the reduced model's output.
R_T, R_TH, R_OM, R_PHI, R_GE, R_GZ, R_ETA, R_SWAY, R_HEAVE = range(9)
R_NCOL = 9

OK, CAPSIZED, NONFINITE = 0, 1, 2

#: Indices of the parameter vector ``ph`` of :func:`reduced_rk4` (see the module docstring).
(
    P_M,
    P_I,
    P_IA,
    P_B44,
    P_QUAD,
    P_LW,
    P_NW,
    P_G,
    P_X0,
    P_Y0,
    P_GZ0,
    P_GZH,
    P_VS0,
    P_VSH,
    P_THLO,
    P_THHI,
    P_ALONG,
) = range(17)
P_N = 17

#: Indices of the tuple ``wt`` of the wave along the hull: the moment g_e G_z and height
#: of G tables cell by cell (cells, terms, 4), the roll grid's start, step and 1 / step,
#: the harmonics kept, the phase law (psi0, rate), the Fourier series in psi of phi-bar,
#: of the mean |g_e|, of eta and of the integral of u_y at midship, and the mean u_y.
(
    W_MOMENT,
    W_HEIGHT,
    W_X0,
    W_H,
    W_IH,
    W_NH,
    W_PSI0,
    W_RATE,
    W_PHI,
    W_GE,
    W_ETA,
    W_SWAY,
    W_DRIFT,
) = range(13)
W_N = 13


@nb.njit(cache=True, nogil=True, inline="always")
def phase_at(psi0, rate, t):
    """The wave phase psi seen by the hull at time t (crest amidships at psi = 0 mod 2 pi)."""
    return psi0 + rate * t


@nb.njit(cache=True, nogil=True, inline="always")
def _harmonics(psi, nh, cs):
    """cs[0] = 1, cs[2h-1] = cos(h psi), cs[2h] = sin(h psi) for h = 1..nh (recurrence)."""
    c1 = math.cos(psi)
    s1 = math.sin(psi)
    cs[0] = 1.0
    c = 1.0
    s = 0.0
    for h in range(1, nh + 1):
        c, s = c * c1 - s * s1, s * c1 + c * s1
        cs[2 * h - 1] = c
        cs[2 * h] = s


@nb.njit(cache=True, nogil=True, inline="always")
def wave_series(fc, x0, h, ih, th, cs, nterm, cub):
    """sum_m table_m(th) cs[m]: a Fourier series in psi with theta tables as coefficients.

    ``fc`` (cells, terms, 4) holds the tables cell by cell: the series' cubic on th's cell
    is formed first (into the (1, 4) scratch ``cub``) and evaluated once.
    """
    j, _ = table_cell(fc, x0, h, ih, th)
    c0 = 0.0
    c1 = 0.0
    c2 = 0.0
    c3 = 0.0
    for m in range(nterm):  # four independent sums over contiguous memory
        w = cs[m]
        c0 += fc[j, m, 0] * w
        c1 += fc[j, m, 1] * w
        c2 += fc[j, m, 2] * w
        c3 += fc[j, m, 3] * w
    cub[0, 0] = c0
    cub[0, 1] = c1
    cub[0, 2] = c2
    cub[0, 3] = c3
    return table_eval(cub, x0 + j * h, h, ih, th)


@nb.njit(cache=True, nogil=True, inline="always")
def _along_acc(t, th, om, coef, wt, scr):
    """Roll acceleration with the restoring and phi of the wave along the hull.

    ``wt`` the tables of the wave along the hull (indices :data:`W_MOMENT` ...
    :data:`W_DRIFT`), ``scr`` = (harmonics,
    cubic scratch, their time); returns (acceleration, 0, 0, M = g_e G_z): the loop forms
    phi-bar, |g_e| and G_z of its output rows from the harmonics left in ``scr``.
    """
    m, I, Ia, b44, quad, lw, nw, g = coef
    mc = wt[W_MOMENT]
    x0 = wt[W_X0]
    h = wt[W_H]
    ih = wt[W_IH]
    nh = wt[W_NH]
    psi0 = wt[W_PSI0]
    rate = wt[W_RATE]
    phs = wt[W_PHI]
    cs, cub, tl = scr
    if t != tl[0]:  # RK4's stages 2 and 3 share their time
        _harmonics(phase_at(psi0, rate, t), nh, cs)
        tl[0] = t
    nterm = 2 * nh + 1
    mom_g = wave_series(mc, x0, h, ih, th, cs, nterm, cub)  # g_e G_z, m^2/s^2
    phi2 = 0.0
    for j in range(1, phs.shape[0]):  # phs is [0] where phi-bar vanishes (head seas)
        k = (j + 1) // 2
        phi2 -= k * k * phs[j] * cs[j]
    phi2 *= rate * rate  # d^2/dt^2 of a harmonic in psi0 + rate t
    mom = -b44 * om - quad * Ia * abs(om) * om - m * mom_g - I * phi2  # I phi'' (30a)
    if lw != 0.0:
        c = math.cos(th + _series(phs, cs))
        mom += m * g * lw * math.copysign(abs(c) ** nw, c)
    return mom / Ia, 0.0, 0.0, mom_g  # phi, |g_e| and G_z for the output: _along_row


@nb.njit(cache=True, nogil=True, inline="always")
def _series(a, cs):
    """sum_j a[j] cs[j]: a Fourier series in psi at the harmonics ``cs`` (a no longer)."""
    acc = 0.0
    for j in range(a.shape[0]):
        acc += a[j] * cs[j]
    return acc


@nb.njit(cache=True, nogil=True, inline="always")
def _midship_acc(t, th, om, coef, gzt, wave, buf, wt, scr):
    """:func:`_reduced_acc` in the form of :func:`_rk4_loop`'s ``acc``."""
    return _reduced_acc(t, th, om, coef, gzt, wave, buf)


@nb.njit(cache=True, nogil=True, inline="always")
def _wave_acc(t, th, om, coef, gzt, wave, buf, wt, scr):
    """:func:`_along_acc` in the form of :func:`_rk4_loop`'s ``acc``."""
    return _along_acc(t, th, om, coef, wt, scr)


@nb.njit(cache=True, nogil=True, inline="always")
def _reduced_acc(t, th, om, coef, gzt, wave, buf):
    """Roll acceleration of eq. (30a) and (phi, |g_e|, G_z) at time t, state (th, om).

    ``coef`` = (m, I, I + a44, b44, q, wind lever, wind exponent, g), ``gzt`` the G_z
    table (coefficients, theta0, step, 1 / step), ``wave`` = (components, pulse, linear), ``buf``
    the scratch (px, py, kin, rf) with the wave's point in px, py.
    """
    m, I, Ia, b44, quad, lw, nw, g = coef
    gzc, gz0, gzh, gzi = gzt
    wv, pulse, lin = wave
    px, py, kin, rf = buf
    kinematics(wv, pulse, px, py, t, kin)
    roll_field(kin, g, lin, rf)
    phi = rf[0, PHI]
    ge = rf[0, GE]
    gzv = table_eval(gzc, gz0, gzh, gzi, th)
    mom = -b44 * om - quad * Ia * abs(om) * om - m * ge * gzv - I * rf[0, PHI2]  # I phi'' (30a)
    if lw != 0.0:
        c = math.cos(th + phi)  # the lever of hullsim.hull.WindLever, any exponent
        mom += m * g * lw * math.copysign(abs(c) ** nw, c)
    return mom / Ia, phi, ge, gzv


@nb.njit(cache=True, nogil=True, inline="always")
def _rk4_loop(acc, state, t0, dt, nsteps, out, i0, ph, gzc, vsc, wave, wt):
    """Integrate eq. (30a) with classical RK4; writes rows i0+1 .. into ``out``.

    ``state`` = [theta, theta', sway_particle] is updated in place.  Returns
    (steps done, status) with status OK, CAPSIZED or NONFINITE.  ``ph``, ``gzc``, ``vsc``,
    ``wave`` and ``wt`` are laid out as the module docstring says.  With ``ph[P_ALONG]``
    the restoring, phi and the height of G come from the wave tables ``wt`` (see
    :func:`_along_acc`), and so do eta and the particle's sway at midship (``wt[W_ETA]``,
    ``wt[W_SWAY]``: Fourier series in psi of eta and of the integral of u_y,
    ``wt[W_DRIFT]`` the mean u_y): no wave kinematics is evaluated.
    """
    along = ph[P_ALONG] != 0.0
    th_lo = ph[P_THLO]
    th_hi = ph[P_THHI]
    vs0 = ph[P_VS0]
    vsh = ph[P_VSH]
    gzh = ph[P_GZH]
    px = np.array([ph[P_X0]])
    py = np.array([ph[P_Y0]])
    kin = np.empty((1, NKIN))
    rf = np.empty((1, 6))
    coef = (ph[P_M], ph[P_I], ph[P_IA], ph[P_B44], ph[P_QUAD], ph[P_LW], ph[P_NW], ph[P_G])
    gzt = (gzc, ph[P_GZ0], gzh, 1.0 / gzh)
    vsi = 1.0 / vsh
    buf = (px, py, kin, rf)
    nh = wt[W_NH]
    cs = np.empty(2 * nh + 1)
    cub = np.empty((1, 4))
    scr = (cs, cub, np.full(1, np.nan))
    th = state[0]
    om = state[1]
    sw = state[2]
    t = t0
    a1, _, _, _ = acc(t, th, om, coef, gzt, wave, buf, wt, scr)
    u1 = kin[0, UY]
    s_prev = _series(wt[W_SWAY], cs) if along else 0.0
    for n in range(nsteps):
        # RK4 stages 2-4 (stage 1 is the evaluation at the current state)
        kth = om
        kom = a1
        sth = kth
        som = kom
        su = u1
        for j in range(1, 4):
            c = 0.5 if j < 3 else 1.0
            thj = th + c * dt * kth
            omj = om + c * dt * kom
            aj, _, _, _ = acc(t + c * dt, thj, omj, coef, gzt, wave, buf, wt, scr)
            kth = omj
            kom = aj
            w = 2.0 if j < 3 else 1.0
            sth += w * kth
            som += w * kom
            if j != 2:  # the particle's sway by Simpson's rule: u(t), u(t + dt/2), u(t + dt)
                su += (4.0 if j == 1 else 1.0) * kin[0, UY]
        th = th + dt / 6.0 * sth
        om = om + dt / 6.0 * som
        t = t0 + (n + 1) * dt
        a1, phi, ge, gzv = acc(t, th, om, coef, gzt, wave, buf, wt, scr)
        u1 = kin[0, UY]
        eta = kin[0, 0]
        if along:  # phi-bar, |g_e|, G_z = M / |g_e|, eta and the sway at the phase of t
            phi = _series(wt[W_PHI], cs)
            ge = _series(wt[W_GE], cs)
            gzv = gzv / ge
            eta = _series(wt[W_ETA], cs)
            s_new = _series(wt[W_SWAY], cs)
            sw = sw + (s_new - s_prev) + wt[W_DRIFT] * dt
            s_prev = s_new
        else:
            sw = sw + dt / 6.0 * su
        r = i0 + n + 1
        out[r, R_T] = t
        out[r, R_TH] = th
        out[r, R_OM] = om
        out[r, R_PHI] = phi
        out[r, R_GE] = ge
        out[r, R_GZ] = gzv
        out[r, R_ETA] = eta
        out[r, R_SWAY] = sw
        if along:  # the height of G from the balance in the wave along the hull
            zc = wt[W_HEIGHT]
            out[r, R_HEAVE] = wave_series(zc, wt[W_X0], wt[W_H], wt[W_IH], th, cs, 2 * nh + 1, cub)
        else:
            out[r, R_HEAVE] = kin[0, 0] + table_eval(vsc, vs0, vsh, vsi, th) / math.cos(phi)
        state[0] = th
        state[1] = om
        state[2] = sw
        if not (math.isfinite(th) and math.isfinite(om)):
            return n + 1, NONFINITE
        if th > th_hi or th < th_lo:
            return n + 1, CAPSIZED
    return nsteps, OK


@nb.njit(cache=True, nogil=True)
def reduced_rk4(state, t0, dt, nsteps, out, i0, ph, gzc, vsc, wave, wt):
    """Integrate eq. (30a) with classical RK4 (:func:`_rk4_loop`): the midship
    acceleration, or with ``ph[P_ALONG]`` the wave tables' (each path compiled on its own).

    Parameters
    ----------
    state
        [theta, theta', sway of the particle], updated in place.
    t0, dt, nsteps
        Start time, step (s) and the number of steps.
    out, i0
        (n, R_NCOL) output; rows i0+1 .. i0+nsteps are written.
    ph, gzc, vsc, wave, wt
        The parameters, the G_z and v_s tables, the wave and the tables of the wave along
        the hull (the module docstring's layout).

    Returns
    -------
    (steps done, status)
        status OK, CAPSIZED or NONFINITE.
    """
    if ph[P_ALONG] != 0.0:
        return _rk4_loop(_wave_acc, state, t0, dt, nsteps, out, i0, ph, gzc, vsc, wave, wt)
    return _rk4_loop(_midship_acc, state, t0, dt, nsteps, out, i0, ph, gzc, vsc, wave, wt)
