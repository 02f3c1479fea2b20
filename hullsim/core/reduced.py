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

    ``wt`` = (moment table, height table, theta0, step, 1 / step, harmonics, psi0, rate,
    phi series, lever-g series, eta series, sway series, mean u_y), ``scr`` = (harmonics,
    cubic scratch, their time); returns (acceleration, 0, 0, M = g_e G_z): the loop forms
    phi-bar, |g_e| and G_z of its output rows from the harmonics left in ``scr``.
    """
    m, I, Ia, b44, quad, lw, nw, g = coef
    mc, zc, x0, h, ih, nh, psi0, rate, phs, ges, _, _, _ = wt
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
def _rk4_loop(
    acc,
    state,
    t0,
    dt,
    nsteps,
    out,
    i0,
    m,
    I,
    Ia,
    b44,
    quad,
    lw,
    nw,
    g,
    x0,
    y0,
    gzc,
    gz0,
    gzh,
    vsc,
    vs0,
    vsh,
    wv,
    pulse,
    lin,
    th_lo,
    th_hi,
    along,
    wt,
):
    """Integrate eq. (30a) with classical RK4; writes rows i0+1 .. into ``out``.

    ``state`` = [theta, theta', sway_particle] is updated in place.  Returns
    (steps done, status) with status OK, CAPSIZED or NONFINITE.  With ``along`` the
    restoring, phi and the height of G come from the wave tables ``wt`` (see
    :func:`_along_acc`), and so do eta and the particle's sway at midship (``wt[10]``,
    ``wt[11]``: Fourier series in psi of eta and of the integral of u_y, ``wt[12]`` the
    mean u_y): no wave kinematics is evaluated.
    """
    px = np.array([x0])
    py = np.array([y0])
    kin = np.empty((1, NKIN))
    rf = np.empty((1, 6))
    coef = (m, I, Ia, b44, quad, lw, nw, g)
    gzt = (gzc, gz0, gzh, 1.0 / gzh)
    vsi = 1.0 / vsh
    wave = (wv, pulse, lin)
    buf = (px, py, kin, rf)
    nh = wt[5]
    cs = np.empty(2 * nh + 1)
    cub = np.empty((1, 4))
    scr = (cs, cub, np.full(1, np.nan))
    th = state[0]
    om = state[1]
    sw = state[2]
    t = t0
    a1, _, _, _ = acc(t, th, om, coef, gzt, wave, buf, wt, scr)
    u1 = kin[0, UY]
    s_prev = _series(wt[11], cs) if along else 0.0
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
            phi = _series(wt[8], cs)
            ge = _series(wt[9], cs)
            gzv = gzv / ge
            eta = _series(wt[10], cs)
            s_new = _series(wt[11], cs)
            sw = sw + (s_new - s_prev) + wt[12] * dt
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
            out[r, R_HEAVE] = wave_series(wt[1], wt[2], wt[3], wt[4], th, cs, 2 * nh + 1, cub)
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
def reduced_rk4(
    state,
    t0,
    dt,
    nsteps,
    out,
    i0,
    m,
    I,
    Ia,
    b44,
    quad,
    lw,
    nw,
    g,
    x0,
    y0,
    gzc,
    gz0,
    gzh,
    vsc,
    vs0,
    vsh,
    wv,
    pulse,
    lin,
    th_lo,
    th_hi,
    along,
    wt,
):
    """Integrate eq. (30a) with classical RK4 (:func:`_rk4_loop`): the midship
    acceleration, or with ``along`` the wave tables' (each path compiled on its own)."""
    if along:
        return _rk4_loop(
            _wave_acc,
            state,
            t0,
            dt,
            nsteps,
            out,
            i0,
            m,
            I,
            Ia,
            b44,
            quad,
            lw,
            nw,
            g,
            x0,
            y0,
            gzc,
            gz0,
            gzh,
            vsc,
            vs0,
            vsh,
            wv,
            pulse,
            lin,
            th_lo,
            th_hi,
            along,
            wt,
        )
    return _rk4_loop(
        _midship_acc,
        state,
        t0,
        dt,
        nsteps,
        out,
        i0,
        m,
        I,
        Ia,
        b44,
        quad,
        lw,
        nw,
        g,
        x0,
        y0,
        gzc,
        gz0,
        gzh,
        vsc,
        vs0,
        vsh,
        wv,
        pulse,
        lin,
        th_lo,
        th_hi,
        along,
        wt,
    )
