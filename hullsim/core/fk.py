"""Compiled exact Froude-Krylov station forces: the piece of the coupled right-hand side
that the ``fk`` model swaps in (paper, Appendix A1-A6).

Each station's section (the layout of :mod:`hullsim.core.clip`, body frame) is placed at
the hull's pose (G at (y_G, z_G), absolute roll theta_a, earth frame), and cut by the
water surface across it: a polyline of ``npl`` points spread evenly over the section's
earth-frame breadth at the station's x, each point at the height where the modelled
pressure vanishes.  The wetted contour is the hull boundary below that polyline; the
incident wave's pressure is integrated over it, and the force -oint p n ds and its
moment about G are summed with the station weights.

The integration (:func:`fk_forces`) splits the pressure into its polynomial terms (of
second degree, below) and the rest, and each is integrated exactly on its own form:

* the polynomial terms on every wetted edge: on the runs of wholly wet edges from
  prefix sums of the edges' moments, precomputed in the body frame
  (:func:`edge_weights`), and on the edges the surface crosses by Gauss-Legendre points
  on each wetted piece (the edge cut where it crosses the polyline and at its vertices);
* the rest (of third degree in k times the distance from the surface particle, small and
  smooth): each ring is cut into panels that end at its corners and are at most a
  fraction of the wavelength long (:func:`panel_grid`); on each wet panel the exact
  pressure is evaluated at a few nodes over its wetted part and interpolated by a
  polynomial in arclength, which is integrated exactly against the same moments.

The exact pressure is thus evaluated at a few points a station (the polyline's and the
rest's nodes) instead of at every quadrature point of every edge; refined (more nodes,
shorter panels, panels ending at every vertex, more polyline points) the result converges
to the exact pressure's integral to rounding (tests/test_fk_reference.py), and at the
defaults it is within 5e-5 of rho g V of it at H/lambda = 1/20 and kB up to 2.

Pressure, in metres of water head q = p / (rho g), of the wave potential of
:mod:`hullsim.waves` (component j: amplitude a_j, taper E_j, phase chi_j, wavenumber k_j,
tanh(k_j d)):

    q = sum_j a_j E_j f_j(z') cos chi_j - z,
    f_j(z') = cosh(k (z' + d)) / cosh(k d) = cosh(k z') + tanh(k d) sinh(k z')  (e^{k z'} deep)

above the mean level either Wheeler-stretched, z' = (z - eta) d / (d + eta) (deep water:
z - eta), so that q vanishes on the surface z = eta, or linearly extrapolated, z' = z and
f_j = 1 + f_j'(0) z' for z > 0.  The container oscillation (k = 0, a rigid vertical motion
of the water) has f = 1 + (omega^2 / g) z': its pressure is rho (g + a_z)(eta - z).

The pressure is split into switchable terms (the bits of ``mask``), about the station's
surface particle, with the names and the Taylor terms of :mod:`hullsim.excitation` (there
about the waterline centre of the restrained hull; here about the point (y_G, eta_s) of
the surface above G, with y = Y - y_G, zeta = Z - eta_s and the phases chi_j0 at the
particle's label):

* ``FIRST``: the first approximation, rho |g_e,s| times the depth below the straight
  surface through (y_G, eta_s) normal to g_e,s: exactly the pressure of
  :mod:`hullsim.core.coupled` (whose buoyancy rho g_e A n is its integral);
* ``ROCKING``: -sum a E k_y f'(0) sin chi_0 y zeta (the harmonic r^2 sin 2 theta, A2);
* ``BENDING``: -1/4 sum a E (k^2 + k_y^2) cos chi_0 (y^2 - zeta^2) (r^2 cos 2 theta, A2);
* ``OBLIQUE``: 1/4 sum a E k_x^2 cos chi_0 (y^2 + zeta^2) (zero in beam seas);
* ``REST``: the exact pressure minus the four above.

With every term the pressure is the exact one; the surface drawn is always where the
chosen pressure vanishes (Newton's method at each polyline point; the exact Wheeler
pressure's surface is the elevation itself, and the first approximation's the straight
line of the coupled model, drawn with two points).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hullsim.core.waves import phase, pulse_envelope

#: Bits of the term mask.
FIRST, ROCKING, BENDING, OBLIQUE, REST = 1, 2, 4, 8, 16
ALL_TERMS = 31
#: The extension of the pressure above the mean level.
WHEELER, LINEAR = 0, 1
#: Columns of the per-component array ``fkc`` (:func:`component_factors`).
FK_K, FK_TANH, FK_F1, FK_F2 = range(4)


@nb.njit(cache=True, nogil=True, inline="always")
def chi(comp, j, x, y, t):
    """Phase chi_j of component j of ``comp``: :func:`hullsim.core.waves.phase`, the one
    place it is formed (k_x x + k_y y - omega_e t + eps, omega_e the encounter frequency)."""
    return phase(comp, j, x, y, t)


@nb.njit(cache=True, nogil=True, inline="always")
def _taper(comp, pulse, j, c):
    """The pulse taper E of component j at phase c (1 without a pulse)."""
    if pulse[0] > 0.0:
        return pulse_envelope(-(c - comp[j, 5]) / (2.0 * math.pi), pulse[0], pulse[1])[0]
    return 1.0


def component_factors(comp: np.ndarray, depth: float, g: float) -> np.ndarray:
    """Per-component factors of the pressure: k, tanh(k d), f'(0), f''(0) (Nc, 4).

    Parameters
    ----------
    comp
        The component array of :attr:`hullsim.waves.Wave.arrays`.
    depth
        Water depth, m (inf: deep water).
    g
        Gravity, m/s^2.

    Returns
    -------
    numpy.ndarray
        k; tanh(k d) (1 on deep water); f'(0) = k tanh(k d) (omega^2 / g for the
        container, k = 0); f''(0) = k^2.
    """
    out = np.zeros((comp.shape[0], 4))
    for j in range(comp.shape[0]):
        k = math.hypot(comp[j, 2], comp[j, 3])
        th = 1.0 if (not math.isfinite(depth) or k * depth > 40.0) else math.tanh(k * depth)
        out[j, FK_K] = k
        out[j, FK_TANH] = th
        out[j, FK_F1] = k * th if k > 0.0 else comp[j, 1] ** 2 / g
        out[j, FK_F2] = k * k
    return out


@nb.njit(cache=True, nogil=True, inline="always")
def polynomial_head(poly, sc, yy, zz):
    """The polynomial terms ``poly`` (bits of :data:`FIRST` ... :data:`OBLIQUE`) of the head
    and its dq/dz at the earth point (yy, zz); ``sc`` of :func:`station_coefficients`."""
    gr, sp, cp, y0, e0, cr, cb, co = sc
    y = yy - y0
    z = zz - e0
    pq = 0.0
    pd = 0.0
    if poly & FIRST:
        pq += gr * (sp * y - cp * z)
        pd -= gr * cp
    if poly & ROCKING:
        pq += cr * y * z
        pd += cr * y
    if poly & BENDING:
        pq += cb * (y * y - z * z)
        pd -= 2.0 * cb * z
    if poly & OBLIQUE:
        pq += co * (y * y + z * z)
        pd += 2.0 * co * z
    return pq, pd


@nb.njit(cache=True, nogil=True)
def heads(mask, sc, comp, fkc, pulse, depth, ext, x, t, ys, zs, n, cw, q, dq, eta):
    """Head q = p / (rho g) of the chosen terms at the earth points (x, ys[i], zs[i]),
    i < n, at time t; fills q, dq (= dq/dz) and eta (the elevation at (x, ys[i])).

    With ``REST`` in ``mask`` the exact head less the polynomial terms left out, else the
    sum of the polynomial terms chosen; ``sc`` the station's coefficients of
    :func:`station_coefficients`.  ``cw`` is scratch (Nc,): a_j E_j cos chi_j at a point.
    The points it is given are few (the rest's nodes, the surface polyline's points).
    """
    poly = mask & (FIRST | ROCKING | BENDING | OBLIQUE)
    sign = 1.0
    if mask & REST:
        poly = ~mask & (FIRST | ROCKING | BENDING | OBLIQUE)  # subtracted from the exact
        sign = -1.0
    nc = comp.shape[0]
    finite = math.isfinite(depth)
    for i in range(n):
        zz = zs[i]
        qi = 0.0
        di = 0.0
        ei = 0.0
        if mask & REST:
            for j in range(nc):
                a = comp[j, 0]
                w = 0.0
                if a != 0.0:
                    c = chi(comp, j, x, ys[i], t)
                    w = a * _taper(comp, pulse, j, c) * math.cos(c)
                cw[j] = w
                ei += w
            st = 1.0
            if ext == LINEAR:
                zp = zz
            elif finite:
                st = depth / (depth + ei)
                zp = (zz - ei) * st
            else:
                zp = zz - ei
            qi = -zz
            di = -1.0
            for j in range(nc):
                w = cw[j]
                if w == 0.0:
                    continue
                k = fkc[j, FK_K]
                th = fkc[j, FK_TANH]
                f1 = fkc[j, FK_F1]
                if k == 0.0 or (ext == LINEAR and zp > 0.0):
                    f = 1.0 + f1 * zp
                    fp = f1
                elif th == 1.0:
                    f = math.exp(k * zp)
                    fp = k * f
                else:  # cosh(k z') + tanh(k d) sinh(k z')
                    e = math.exp(k * zp)
                    em = 1.0 / e
                    f = 0.5 * ((1.0 + th) * e + (1.0 - th) * em)
                    fp = 0.5 * k * ((1.0 + th) * e - (1.0 - th) * em)
                qi += w * f
                di += w * fp * st
        if poly:
            pq, pd = polynomial_head(poly, sc, ys[i], zz)
            qi += sign * pq
            di += sign * pd
        q[i] = qi
        dq[i] = di
        eta[i] = ei


@nb.njit(cache=True, nogil=True)
def elevations(comp, pulse, x, t, y0, hy, n, out):
    """The elevation eta(x, y0 + i hy, t), i < n, into ``out`` (the surface of the exact
    Wheeler pressure, on which it vanishes: the eta of :func:`heads`).  The points are
    evenly spaced: cos chi_j is stepped from one to the next by the rotation through
    k_y hy (cos and sin of it once per component), to rounding."""
    for i in range(n):
        out[i] = 0.0
    for j in range(comp.shape[0]):
        a = comp[j, 0]
        if a == 0.0:
            continue
        c0 = chi(comp, j, x, y0, t)
        dc = chi(comp, j, x, y0 + hy, t) - c0
        cd = math.cos(dc)
        sd = math.sin(dc)
        cc = math.cos(c0)
        ss = math.sin(c0)
        for i in range(n):
            ae = a
            if pulse[0] > 0.0:
                c = c0 + i * dc
                ae *= pulse_envelope(-(c - comp[j, 5]) / (2.0 * math.pi), pulse[0], pulse[1])[0]
            out[i] += ae * cc
            cn = cc * cd - ss * sd
            ss = ss * cd + cc * sd
            cc = cn


@nb.njit(cache=True, nogil=True)
def station_coefficients(comp, fkc, pulse, t, g, ge, phs, y0, e0, lx, ly):
    """The station's coefficients ``sc`` of :func:`_head`: the first approximation's
    (|g_e|/g, sin phi, cos phi, the point (y_G, eta_s)) and the second-degree harmonics'
    (rocking, bending, oblique) from the phases at the particle's label (lx, ly)."""
    cr = 0.0
    cb = 0.0
    co = 0.0
    for j in range(comp.shape[0]):
        a = comp[j, 0]
        if a == 0.0:
            continue
        c = chi(comp, j, lx, ly, t)
        ae = a * _taper(comp, pulse, j, c)
        kx = comp[j, 2]
        ky = comp[j, 3]
        cr -= ae * ky * fkc[j, FK_F1] * math.sin(c)
        cc = ae * math.cos(c)
        cb -= 0.25 * (fkc[j, FK_F2] + ky * ky) * cc
        co += 0.25 * kx * kx * cc
    return (ge / g, math.sin(phs), math.cos(phs), y0, e0, cr, cb, co)


@nb.njit(cache=True, nogil=True, inline="always")
def polynomial_coefficients(poly, sc):
    """The head of the polynomial terms ``poly`` as q = c1 y + c2 z + c11 y^2 + c12 y z +
    c22 z^2 in y = Y - y_G, z = Z - eta_s (those of :func:`polynomial_head`)."""
    gr, sp, cp, y0, e0, cr, cb, co = sc
    c1 = 0.0
    c2 = 0.0
    c11 = 0.0
    c12 = 0.0
    c22 = 0.0
    if poly & FIRST:
        c1 += gr * sp
        c2 -= gr * cp
    if poly & ROCKING:
        c12 += cr
    if poly & BENDING:
        c11 += cb
        c22 -= cb
    if poly & OBLIQUE:
        c11 += co
        c22 += co
    return c1, c2, c11, c12, c22


@nb.njit(cache=True, nogil=True, inline="always")
def _piece(pc, sc, gauss, coef, p, ya, za, dyy, dzz, ta, dta, wa, wb, yG, zG):
    """Force and moment (per rho g) of the head on the wetted piece u in [wa, wb] of the
    edge (ya, za) + u (dyy, dzz): the polynomial terms (coefficients ``pc`` of
    :func:`polynomial_coefficients`, about the point ``sc[3:5]``) plus, with ``coef``
    rows, the rest's interpolant on panel p (monomials in its arclength tau = ta + u dta),
    by the Gauss-Legendre points ``gauss`` of the piece."""
    c1, c2, c11, c12, c22 = pc
    y0 = sc[3]
    e0 = sc[4]
    m = coef.shape[1]
    rest = coef.shape[0] > 0
    du = wb - wa
    fy = 0.0
    fz = 0.0
    mo = 0.0
    for k in range(gauss.shape[0]):
        u = wa + du * gauss[k, 0]
        w = du * gauss[k, 1]
        y = ya + u * dyy
        z = za + u * dzz
        yl = y - y0
        zl = z - e0
        q = yl * (c1 + c11 * yl + c12 * zl) + zl * (c2 + c22 * zl)
        if rest:
            tau = ta + u * dta
            c = coef[p, m - 1]
            for e in range(m - 2, -1, -1):
                c = c * tau + coef[p, e]
            q += c
        py = q * (-w * dzz)  # -n ds = -(dz, -dy) du
        pz = q * (w * dyy)
        fy += py
        fz += pz
        mo += (y - yG) * pz - (z - zG) * py
    return fy, fz, mo


@nb.njit(cache=True, nogil=True, inline="always")
def _body_coefficients(pco, sc, yG, zG, gy, gz, c, s):
    """The polynomial head of :func:`polynomial_coefficients` as a quadratic in the body
    coordinates (u, v) of the hull (the monomials 1, u, v, u^2, u v, v^2 of
    :func:`edge_weights`), the hull at (y_G, z_G, theta) with cos, sin theta = c, s."""
    c1, c2, c11, c12, c22 = pco
    # Y - y0 = ay + au u + av v, Z - eta_s = az + bu u + bv v
    ay = yG - sc[3] - c * gy + s * gz
    az = zG - sc[4] - s * gy - c * gz
    au, av, bu, bv = c, -s, s, c
    b0 = ay * (c1 + c11 * ay + c12 * az) + az * (c2 + c22 * az)
    b1 = c1 * au + c2 * bu + 2.0 * c11 * ay * au + c12 * (ay * bu + az * au) + 2.0 * c22 * az * bu
    b2 = c1 * av + c2 * bv + 2.0 * c11 * ay * av + c12 * (ay * bv + az * av) + 2.0 * c22 * az * bv
    b11 = c11 * au * au + c12 * au * bu + c22 * bu * bu
    b12 = 2.0 * c11 * au * av + c12 * (au * bv + av * bu) + 2.0 * c22 * bu * bv
    b22 = c11 * av * av + c12 * av * bv + c22 * bv * bv
    return b0, b1, b2, b11, b12, b22


@nb.njit(cache=True, nogil=True, inline="always")
def _run(wt, cum, bb, coef, p, i, j):
    """Body-frame (F_u, F_v, M_o) of the head on the wholly wet edges i..j of panel p: the
    weights of :func:`edge_weights` summed over them (the panel's prefix sums ``cum``),
    times the polynomial's body coefficients ``bb`` and the rest's ``coef[p]``."""
    out0 = 0.0
    out1 = 0.0
    out2 = 0.0
    for k in range(6):
        b = bb[k]
        out0 += b * (cum[j, 0, k] - cum[i, 0, k] + wt[i, 0, k])
        out1 += b * (cum[j, 1, k] - cum[i, 1, k] + wt[i, 1, k])
        out2 += b * (cum[j, 2, k] - cum[i, 2, k] + wt[i, 2, k])
    if coef.shape[0] > 0:
        for e in range(coef.shape[1]):
            b = coef[p, e]
            k = 6 + e
            out0 += b * (cum[j, 0, k] - cum[i, 0, k] + wt[i, 0, k])
            out1 += b * (cum[j, 1, k] - cum[i, 1, k] + wt[i, 1, k])
            out2 += b * (cum[j, 2, k] - cum[i, 2, k] + wt[i, 2, k])
    return out0, out1, out2


@nb.njit(cache=True, nogil=True, inline="always")
def _store_piece(ev, i, ib, epan, etau, edtau, wa, wb, pcs, npc, plo, phi):
    """Append the wetted piece u in [wa, wb] of the edge i -> ib to ``pcs`` (9, n) at
    column npc (panel, start, vector, tau and its change along the edge, u range), and
    widen its panel's wet range (plo, phi).  Returns the new npc."""
    p = epan[i]
    ta = etau[i]
    dta = edtau[i]
    pcs[0, npc] = p
    pcs[1, npc] = ev[i, 0]
    pcs[2, npc] = ev[i, 1]
    pcs[3, npc] = ev[ib, 0] - ev[i, 0]
    pcs[4, npc] = ev[ib, 1] - ev[i, 1]
    pcs[5, npc] = ta
    pcs[6, npc] = dta
    pcs[7, npc] = wa
    pcs[8, npc] = wb
    plo[p] = min(plo[p], ta + wa * dta)
    phi[p] = max(phi[p], ta + wb * dta)
    return npc + 1


@nb.njit(cache=True, nogil=True)
def _cut_edge(ev, i, ib, epan, etau, edtau, ylo, hy, npl, poly, pcs, npc, plo, phi):
    """The wetted pieces of the edge i -> ib (earth points ``ev``) that the surface polyline
    ``poly`` (npl heights at ylo + k hy) crosses, cut at the polyline's vertices within its
    span (on each part the depth below the polyline is linear), into ``pcs`` (9, n) from
    column npc: panel, start, vector, tau and its change along the edge, u range.  Widens
    the panel's wet range (plo, phi).  Returns the new npc."""
    ya = ev[i, 0]
    za = ev[i, 1]
    dyy = ev[ib, 0] - ya
    dzz = ev[ib, 1] - za
    nbk = 0
    ifirst = 0
    istep = 1
    if dyy > 0.0:
        ifirst = int(math.floor((ya - ylo) / hy)) + 1
        nbk = int(math.ceil((ya + dyy - ylo) / hy)) - ifirst
    elif dyy < 0.0:
        ifirst = int(math.ceil((ya - ylo) / hy)) - 1
        nbk = ifirst - int(math.floor((ya + dyy - ylo) / hy))
        istep = -1
    u0 = 0.0
    d0 = -1.0
    for mm in range(-1, max(nbk, 0) + 1):  # mm = -1: the edge's start
        u1 = 1.0
        if mm == -1:
            u1 = 0.0
        elif mm < nbk:
            u1 = min(max((ylo + (ifirst + mm * istep) * hy - ya) / dyy, u0), 1.0)
        # depth below the polyline (clamped to its ends)
        v = (ya + u1 * dyy - ylo) / hy
        j = min(max(int(v), 0), npl - 2)
        d1 = za + u1 * dzz - (poly[j] + (v - j) * (poly[j + 1] - poly[j]))
        if mm == -1:
            d0 = d1
            continue
        wa = u0
        wb = u1
        if d0 < 0.0 and d1 >= 0.0:
            wb = u0 + (u1 - u0) * d0 / (d0 - d1)
        elif d0 >= 0.0 and d1 < 0.0:
            wa = u0 + (u1 - u0) * d0 / (d0 - d1)
        elif d0 >= 0.0:
            wb = wa  # dry
        if wb > wa:
            npc = _store_piece(ev, i, ib, epan, etau, edtau, wa, wb, pcs, npc, plo, phi)
        u0 = u1
        d0 = d1
    return npc


#: The rest's nodes span at least this fraction of their panel (the conditioning of the
#: interpolant written in the panel's tau: at worst 4^(m-1)).
NODE_SPAN = 0.25


@nb.njit(cache=True, nogil=True, inline="always")
def _node_range(lo, hi):
    """The tau range of a panel's nodes: its wet range [lo, hi], widened about its middle
    to at least :data:`NODE_SPAN` within [0, 1]."""
    if hi - lo < NODE_SPAN:
        mid = min(max(0.5 * (lo + hi), 0.5 * NODE_SPAN), 1.0 - 0.5 * NODE_SPAN)
        lo = mid - 0.5 * NODE_SPAN
        hi = mid + 0.5 * NODE_SPAN
    return lo, hi


@nb.njit(cache=True, nogil=True)
def _place_nodes(ev, p, lo, hi, pan_v0, pan_v1, pan_ve, etau, edtau, xr, ys, zs, npt):
    """The earth points of panel p's rest nodes (``xr`` over its node range [lo, hi] of
    :func:`_node_range`, placed on the panel's edges by tau) into ys, zs from npt.
    Returns the new npt."""
    for jj in range(xr.shape[0]):
        tau = lo + (hi - lo) * xr[jj]
        # the panel's edge holding tau (etau ascending along the panel), from where it
        # would be were the panel's edges of one length
        v0 = pan_v0[p]
        v1 = pan_v1[p]
        a = min(max(v0 + int(tau * (v1 - v0 + 1)), v0), v1)
        while a > v0 and etau[a] > tau:
            a -= 1
        while a < v1 and etau[a + 1] <= tau:
            a += 1
        ib = a + 1 if a < v1 else pan_ve[p]
        f = (tau - etau[a]) / edtau[a] if edtau[a] > 0.0 else 0.0
        ys[npt] = ev[a, 0] + f * (ev[ib, 0] - ev[a, 0])
        zs[npt] = ev[a, 1] + f * (ev[ib, 1] - ev[a, 1])
        npt += 1
    return npt


@nb.njit(cache=True, nogil=True)
def _interpolant(qb, k0, vinv, lo, hi, coef, p):
    """Panel p's rest interpolant through its node heads qb[k0:k0 + m] (nodes at ``xr`` of
    its node range [lo, hi]), as monomial coefficients in the panel's tau, into coef[p]."""
    m = coef.shape[1]
    # P(xi) = sum_e v_e xi^e with xi = (tau - lo) / w = a tau + b: P in tau by Horner's
    # rule in (a tau + b), v_e from the highest degree down
    a = 1.0 / (hi - lo)
    b = -lo * a
    for e in range(m - 1, -1, -1):
        v = 0.0
        for jj in range(m):
            v += vinv[e, jj] * qb[k0 + jj]
        if e == m - 1:
            coef[p, 0] = v
            for ll in range(1, m):
                coef[p, ll] = 0.0
            continue
        # coef := coef * (a tau + b) + v, its degree m - 2 - e before
        deg = m - 2 - e
        coef[p, deg + 1] = coef[p, deg] * a
        for ll in range(deg, 0, -1):
            coef[p, ll] = coef[p, ll] * b + coef[p, ll - 1] * a
        coef[p, 0] = coef[p, 0] * b + v
    return 0


@nb.njit(cache=True, nogil=True)
def fk_forces(t, st, geo, gy, gz, rho, g, wv, pulse, sta, fk):
    """Force (F_y, F_z) and moment about G of the pressure on every station's wetted contour.

    The head of the polynomial terms (bits of :data:`FIRST` ... :data:`OBLIQUE` in the
    mask) is integrated exactly: on runs of wholly wet edges from the prefix sums of
    :func:`edge_weights`, on the edges the surface crosses by Gauss-Legendre points on
    each wetted piece.  The :data:`REST` (the exact head less all four polynomial terms:
    of third degree in k times the distance from the surface particle) is evaluated at
    ``m`` Gauss-Legendre nodes over the wetted part of each wet panel (the rings cut at
    their corners into panels at most :func:`panel_length` long: :func:`panel_grid`),
    interpolated by the polynomial of degree m - 1 in arclength through them, and that
    integrated exactly against the same weights.  Refined (more nodes, shorter panels,
    panels ending at every vertex, more Gauss and polyline points) it converges to the
    exact pressure's integral to rounding (tests/test_fk_reference.py).

    Parameters
    ----------
    t, st
        Time and state [y_G, z_G, theta_a, ...] (earth frame).
    geo
        (verts, ring_ptr, ring_station, weight, xs), :mod:`hullsim.core.clip`'s layout
        (the rings of a station consecutive); the rings themselves are read from the
        panel grid of ``fk`` (the same rings, their edges split at the panels' ends).
    gy, gz
        G in hull coordinates.
    rho, g
        Water density and gravity.
    wv, pulse
        The wave's component array and taper (:attr:`hullsim.waves.Wave.arrays`).
    sta
        Per station (Ns, 5): |g_e,s|, phi_s, eta_s and the label (x, y) of the surface
        particle above G (those of the coupled model).
    fk
        The tuple of :func:`fk_args`.

    Returns
    -------
    (F_y, F_z, M)
        Earth-frame force on the hull and moment about G (right-handed about x), N, N m.
    """
    _verts, _ring_ptr, ring_station, weight, xs = geo
    mask, ext, npl_max, fkc, depth, gauss, ev, buf, cw, _sta, grid, coef, xr, vinv, scr = fk
    plo, phi, runs, pcs = scr
    verts, ring_ptr, epan, etau, edtau, pan_ring, pan_v0, pan_v1, pan_ve, wt, cum = grid
    ys = buf[0]
    zs = buf[1]
    qb = buf[2]
    dqb = buf[3]
    eb = buf[4]
    poly = buf[5]
    yG = st[0]
    zG = st[1]
    th = st[2]
    c = math.cos(th)
    s = math.sin(th)
    nring = ring_ptr.shape[0] - 1
    npl = 2 if mask == FIRST else npl_max
    # the polynomial terms chosen, integrated exactly; the rest interpolated on panels
    pbits = mask & (FIRST | ROCKING | BENDING | OBLIQUE)
    rest = (mask & REST) != 0
    m = xr.shape[0]
    # the station coefficients depend on the station only through its row of sta (one
    # row for all in a wave that does not vary along x): formed again when it changes
    key = np.full(5, np.nan)
    sc = (0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    fy = 0.0
    fz = 0.0
    mom = 0.0
    r0 = 0
    while r0 < nring:
        # the rings of one station (consecutive in the layout)
        ss = ring_station[r0]
        r1 = r0
        while r1 < nring and ring_station[r1] == ss:
            r1 += 1
        x = xs[ss]
        # the station's vertices in the earth frame, and its breadth there
        ylo = math.inf
        yhi = -math.inf
        for i in range(ring_ptr[r0], ring_ptr[r1]):
            dy = verts[i, 0] - gy
            dz = verts[i, 1] - gz
            ye = yG + c * dy - s * dz
            ev[i, 0] = ye
            ev[i, 1] = zG + s * dy + c * dz
            ylo = min(ylo, ye)
            yhi = max(yhi, ye)
        hy = (yhi - ylo) / (npl - 1)
        if not hy > 0.0:
            r0 = r1
            continue
        ihy = 1.0 / hy
        same = True
        for k in range(5):
            if sta[ss, k] != key[k]:
                same = False
            key[k] = sta[ss, k]
        if not same:
            sc = station_coefficients(
                wv, fkc, pulse, t, g, sta[ss, 0], sta[ss, 1], yG, sta[ss, 2], sta[ss, 3], sta[ss, 4]
            )
        # the surface polyline: where the chosen pressure vanishes, from the first
        # approximation's straight surface (exact for it) by Newton's method
        tn = sc[1] / sc[2] if sc[2] != 0.0 else 0.0
        for i in range(npl):
            ys[i] = ylo + i * hy
            zs[i] = sc[4] + tn * (ys[i] - yG)
        if mask == ALL_TERMS and ext == WHEELER:  # the elevation itself
            elevations(wv, pulse, x, t, ylo, hy, npl, zs)
        elif mask != FIRST:
            for _it in range(30):
                heads(mask, sc, wv, fkc, pulse, depth, ext, x, t, ys, zs, npl, cw, qb, dqb, eb)
                big = 0.0
                for i in range(npl):
                    if dqb[i] != 0.0:
                        d = qb[i] / dqb[i]
                        zs[i] -= d
                        big = max(big, abs(d) / (1.0 + abs(zs[i])))
                if big <= 1e-12:
                    break
        smin = math.inf
        smax = -math.inf
        for i in range(npl):
            poly[i] = zs[i]
            smin = min(smin, zs[i])
            smax = max(smax, zs[i])
        # the wetted contour: runs of wholly wet edges within a panel (summed from the
        # prefix sums) and pieces of the edges the surface crosses (by Gauss points);
        # each panel's wet range of tau, where the rest's nodes go
        pco = polynomial_coefficients(pbits, sc)
        p0 = pan_ring[r0]
        p1 = pan_ring[r1]
        for p in range(p0, p1):
            plo[p] = math.inf
            phi[p] = -math.inf
        nrun = 0
        npc = 0
        for r in range(r0, r1):
            i0 = ring_ptr[r]
            i1 = ring_ptr[r + 1]
            i = i0
            while i < i1:
                ib = i + 1 if i + 1 < i1 else i0
                za = ev[i, 1]
                zb = ev[ib, 1]
                j = -1  # the last edge of a run of wholly wet edges from i
                if max(za, zb) < smin:
                    # wholly wet: the run goes on while the next edge's end is below
                    # the surface's lowest point, within the panel
                    j = i
                    p = epan[i]
                    while j + 1 < i1 and epan[j + 1] == p:
                        jb = j + 2 if j + 2 < i1 else i0
                        if not ev[jb, 1] < smin:
                            break
                        j += 1
                elif min(za, zb) < smax:
                    # within the surface's band: the depths below the polyline at the
                    # ends, linear along the edge where it spans one of its segments
                    va = (ev[i, 0] - ylo) * ihy
                    vb = (ev[ib, 0] - ylo) * ihy
                    ja = min(max(int(va), 0), npl - 2)
                    if ja != min(max(int(vb), 0), npl - 2):  # the general cut
                        npc = _cut_edge(
                            ev, i, ib, epan, etau, edtau, ylo, hy, npl, poly, pcs, npc, plo, phi
                        )
                    else:
                        sl = poly[ja + 1] - poly[ja]
                        da = za - (poly[ja] + (va - ja) * sl)
                        db = zb - (poly[ja] + (vb - ja) * sl)
                        if da < 0.0 and db < 0.0:
                            j = i
                        elif da < 0.0 or db < 0.0:
                            wa = 0.0 if da < 0.0 else da / (da - db)
                            wb = da / (da - db) if da < 0.0 else 1.0
                            npc = _store_piece(
                                ev, i, ib, epan, etau, edtau, wa, wb, pcs, npc, plo, phi
                            )
                if j >= 0:
                    p = epan[i]
                    runs[0, nrun] = p
                    runs[1, nrun] = i
                    runs[2, nrun] = j
                    nrun += 1
                    plo[p] = min(plo[p], etau[i])
                    phi[p] = max(phi[p], etau[j] + edtau[j])
                    i = j
                i += 1
        # the rest at m nodes over each wet panel's wet range (at least a quarter of the
        # panel, so that its interpolant is well conditioned), as monomials in tau
        cf = coef[:0]
        if rest:
            npt = 0
            for p in range(p0, p1):
                if phi[p] >= plo[p]:  # wet: its nodes' range from here on
                    plo[p], phi[p] = _node_range(plo[p], phi[p])
                    npt = _place_nodes(
                        ev, p, plo[p], phi[p], pan_v0, pan_v1, pan_ve, etau, edtau, xr, ys, zs,
                        npt,
                    )  # fmt: skip
            heads(REST, sc, wv, fkc, pulse, depth, ext, x, t, ys, zs, npt, cw, qb, dqb, eb)
            npt = 0
            for p in range(p0, p1):
                if phi[p] >= plo[p]:
                    _interpolant(qb, npt, vinv, plo[p], phi[p], coef, p)
                    npt += m
            cf = coef
        fu = 0.0
        fv = 0.0
        mb = 0.0
        if nrun:
            bb = _body_coefficients(pco, sc, yG, zG, gy, gz, c, s)
            for k in range(nrun):
                a, b, e3 = _run(wt, cum, bb, cf, runs[0, k], runs[1, k], runs[2, k])
                fu += a
                fv += b
                mb += e3
        sfy = 0.0
        sfz = 0.0
        smo = 0.0
        for k in range(npc):
            a, b, e3 = _piece(
                pco,
                sc,
                gauss,
                cf,
                int(pcs[0, k]),
                pcs[1, k],
                pcs[2, k],
                pcs[3, k],
                pcs[4, k],
                pcs[5, k],
                pcs[6, k],
                pcs[7, k],
                pcs[8, k],
                yG,
                zG,
            )
            sfy += a
            sfz += b
            smo += e3
        f = rho * g * weight[ss]
        fy += f * (sfy + c * fu - s * fv)
        fz += f * (sfz + s * fu + c * fv)
        mom += f * (smo + mb - gy * fv + gz * fu)
        r0 = r1
    return fy, fz, mom


def gauss_nodes(n: int) -> np.ndarray:
    """Gauss-Legendre nodes and weights on [0, 1], (n, 2)."""
    x, w = np.polynomial.legendre.leggauss(n)
    return np.ascontiguousarray(np.column_stack([0.5 * (x + 1.0), 0.5 * w]))


def panel_length(comp: np.ndarray, fkc: np.ndarray, per_wavelength: float) -> float:
    """Longest panel of the rest's interpolation: 2 pi / (k_r n), n panels per wavelength.

    k_r = (sum_j a_j k_j^3 / sum_j a_j)^(1/3), the wavenumber that sets the rest's third
    derivative along the contour (the rest is of third degree in k times the distance
    from the surface particle), so that an irregular sea's short components count by
    their share of the rest.  Infinite in calm water or for the container oscillation
    alone (its pressure is linear in z: no rest).
    """
    a = np.abs(comp[:, 0])
    k = fkc[:, FK_K]
    if not a.sum() > 0.0:
        return math.inf
    kr = float((np.sum(a * k**3) / np.sum(a)) ** (1.0 / 3.0))
    return 2.0 * math.pi / (kr * per_wavelength) if kr > 0.0 else math.inf


#: A ring's vertex where the contour turns by more than this (degrees) is a corner: the
#: rest's panels end there (the rest along the contour is smooth between corners).  The
#: bundled hulls' real corners (chines, keels, deck edges) turn by 15 degrees or more,
#: the polygons of their curved sections by under 4.
CORNER_DEG = 10.0


def _ring_breaks(ring: np.ndarray, h: float, corner_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """A ring started at its highest corner (or highest vertex, if it has none), and the
    arclengths of its panels' ends: each run between corners (vertices where the ring
    turns by more than ``corner_deg``) cut into equal panels at most ``h`` long.  Returns
    (ring, breaks) with breaks[0] = 0, breaks[-1] the girth."""
    nxt = np.roll(ring, -1, axis=0)
    d = nxt - ring
    ang = np.arctan2(d[:, 1], d[:, 0])
    turn = np.abs((ang - np.roll(ang, 1) + np.pi) % (2.0 * np.pi) - np.pi)  # at vertex i
    corner = np.degrees(turn) > corner_deg
    cand = np.flatnonzero(corner) if corner.any() else np.arange(len(ring))
    start = int(cand[np.argmax(ring[cand, 1])])
    ring = np.roll(ring, -start, axis=0)
    corner = np.roll(corner, -start)
    lens = np.hypot(*(np.roll(ring, -1, axis=0) - ring).T)
    sig = np.concatenate([[0.0], np.cumsum(lens)])
    ends = [0.0] + [float(sig[i]) for i in np.flatnonzero(corner) if i > 0] + [float(sig[-1])]
    breaks = [0.0]
    for a, b in zip(ends[:-1], ends[1:]):
        if b <= a:
            continue
        n = 1 if not (math.isfinite(h) and b - a > h) else int(math.ceil((b - a) / h))
        breaks += [a + (b - a) * (j + 1) / n for j in range(n)]
    if len(breaks) == 1:
        breaks.append(max(float(sig[-1]), 1.0))
    return ring, np.asarray(breaks)


def panel_grid(
    verts: np.ndarray, ring_ptr: np.ndarray, h: float, corner_deg: float = CORNER_DEG
) -> tuple:
    """The rings cut into the rest's panels (:func:`_ring_breaks`), the edges split at the
    panels' ends.

    Parameters
    ----------
    verts, ring_ptr
        The rings, :mod:`hullsim.core.clip`'s layout (body frame).
    h
        The longest panel, m (:func:`panel_length`).
    corner_deg
        The turn of the contour at a vertex, degrees, above which a panel ends there (0:
        at every vertex, so that the rest is interpolated on straight pieces only and
        converges with the panels to rounding; the default :data:`CORNER_DEG`).

    Returns
    -------
    tuple
        (verts, ring_ptr, epan, etau, edtau, pan_ring, pan_v0, pan_v1, pan_ve): the
        split rings (the same polygons, each from its highest corner), each edge's panel
        (global index), the panel's arclength coordinate tau in [0, 1] at the edge's start
        and its change along the edge, the first panel of each ring (Nr + 1), and each
        panel's first and last edge and the last edge's end.
    """
    vv = np.asarray(verts, dtype=float).reshape(-1, 2)
    rp = np.asarray(ring_ptr, dtype=np.int64)
    out_v: list[tuple[float, float]] = []
    out_rp = [0]
    epan: list[int] = []
    etau: list[float] = []
    edtau: list[float] = []
    pan_ring = [0]
    pan_v0: list[int] = []
    pan_v1: list[int] = []
    pan_ve: list[int] = []
    for r in range(len(rp) - 1):
        ring, brk = _ring_breaks(vv[rp[r] : rp[r + 1]], h, corner_deg)
        npan = len(brk) - 1
        nxt = np.roll(ring, -1, axis=0)
        lens = np.hypot(*(nxt - ring).T)
        per = float(lens.sum())
        base = pan_ring[-1]
        first_new = len(out_v)
        s = 0.0
        for i in range(len(ring)):
            a, ln = ring[i], float(lens[i])
            d = nxt[i] - a
            # the panel ends strictly inside this edge
            inner = brk[(brk > s + 1e-12 * per) & (brk < s + ln - 1e-12 * per)]
            cuts = [0.0] + [float((b - s) / ln) for b in inner] + [1.0]
            for u0, u1 in zip(cuts[:-1], cuts[1:]):
                sa = s + u0 * ln
                p = int(np.clip(np.searchsorted(brk, s + 0.5 * (u0 + u1) * ln) - 1, 0, npan - 1))
                hp = brk[p + 1] - brk[p]
                out_v.append((float(a[0] + u0 * d[0]), float(a[1] + u0 * d[1])))
                epan.append(base + p)
                etau.append((sa - brk[p]) / hp)
                edtau.append((u1 - u0) * ln / hp)
            s += ln
        out_rp.append(len(out_v))
        pe = np.asarray(epan[first_new:]) - base
        for p in range(npan):
            mine = np.flatnonzero(pe == p) + first_new
            if len(mine) == 0:  # a panel within one edge's rounding: that edge's
                mine = np.asarray([first_new + max(int(np.searchsorted(pe, p)) - 1, 0)])
            pan_v0.append(int(mine[0]))
            pan_v1.append(int(mine[-1]))
            pan_ve.append(int(mine[-1] + 1) if mine[-1] + 1 < len(out_v) else first_new)
        pan_ring.append(base + npan)
    return (
        np.array(out_v, dtype=float).reshape(-1, 2),
        np.array(out_rp, dtype=np.int64),
        np.array(epan, dtype=np.int64),
        np.array(etau, dtype=float),
        np.array(edtau, dtype=float),
        np.array(pan_ring, dtype=np.int64),
        np.array(pan_v0, dtype=np.int64),
        np.array(pan_v1, dtype=np.int64),
        np.array(pan_ve, dtype=np.int64),
    )


def edge_weights(grid: tuple, m: int) -> tuple[np.ndarray, np.ndarray]:
    """The integrals over each edge of the panel grid, body frame, against which the head
    is summed on runs of wholly wet edges, and their prefix sums along each panel.

    For the monomials 1, u, v, u^2, u v, v^2 of the body coordinates and tau^0 ...
    tau^(m-1) of the panel's arclength coordinate (K = 6 + m weights), the three
    components of the integral over the edge of the monomial times (-dv, du, u du + v dv)
    (the force -oint p n ds in body axes and its moment about the body origin, per unit
    head): exact, by 8 Gauss-Legendre points (the integrands are of degree 3, and m at
    most 12).

    Returns
    -------
    (wt, cum)
        (Ne, 3, K) each: an edge's own weights, and their sum over the edges of its panel
        up to and including it (the rings' order), so that a run i..j of one panel sums to
        cum[j] - cum[i] + wt[i].
    """
    gv, grp, epan, etau, edtau = grid[:5]
    ne = len(gv)
    wt = np.zeros((max(ne, 1), 3, 6 + m))
    cum = np.zeros_like(wt)
    if ne == 0:
        return wt, cum
    gl = gauss_nodes(8)
    nxt = np.arange(1, ne + 1)
    for r in range(len(grp) - 1):
        nxt[grp[r + 1] - 1] = grp[r]
    a = gv
    d = gv[nxt] - gv
    t = gl[:, 0][None, :]
    u = a[:, 0:1] + t * d[:, 0:1]  # (Ne, 8)
    v = a[:, 1:2] + t * d[:, 1:2]
    tau = etau[:, None] + t * edtau[:, None]
    mono = [np.ones_like(u), u, v, u * u, u * v, v * v] + [tau**e for e in range(m)]
    dens = [-d[:, 1:2] + 0.0 * u, d[:, 0:1] + 0.0 * u, u * d[:, 0:1] + v * d[:, 1:2]]
    for c in range(3):
        for k, mk in enumerate(mono):
            wt[:, c, k] = (mk * dens[c]) @ gl[:, 1]
    run = np.zeros((3, 6 + m))
    for i in range(ne):
        if i == 0 or epan[i] != epan[i - 1]:  # a new panel (a ring's first is one too)
            run = np.zeros((3, 6 + m))
        run = run + wt[i]
        cum[i] = run
    return wt, cum


def fk_args(
    mask: int,
    ext: int,
    npl: int,
    comp: np.ndarray,
    depth: float,
    g: float,
    ng: int,
    ring_ptr: np.ndarray | list[int],
    ring_station: np.ndarray | list[int],
    verts: np.ndarray | None = None,
    rest_points: int = 2,
    panels_per_wavelength: float = 6.0,
    corner_deg: float = CORNER_DEG,
) -> tuple:
    """The ``fk`` tuple of :func:`fk_forces` and :func:`hullsim.core.coupled.coupled_rk4`.

    (mask, ext, npl, fkc, depth, gauss, ev, buf, cw, sta, grid, coef, xr, vinv, scr): the
    terms (bits of :data:`FIRST` ...; 0 is the coupled model's clip, and the rest is then
    not read), the extension (:data:`WHEELER` or :data:`LINEAR`), the polyline's points,
    :func:`component_factors`, the depth, :func:`gauss_nodes` (at least (rest_points +
    1) / 2 of them, so that the rest's interpolant times the moment arm is integrated
    exactly), scratch (the earth position of every vertex of the grid; the polyline's or
    the rest nodes' points, heads and the polyline's heights of one station (6, n); that of
    :func:`heads` (Nc,)), the per-station wave quantities (Ns, 5), :func:`panel_grid` of
    the rings ``verts`` (body frame) with :func:`edge_weights`, the interpolants'
    coefficients (one row per panel), the rest's nodes on a panel (Gauss-Legendre on [0,
    1]) with the inverse of their Vandermonde matrix, and the scratch of a station's walk
    (each panel's wet range of tau, the runs, the pieces).
    """
    ring_st = np.asarray(ring_station, dtype=np.int64)
    ns = int(np.max(ring_st)) + 1 if len(ring_st) else 1
    fkc = component_factors(comp, depth, g)
    m = int(rest_points)
    ng = max(int(ng), (m + 2) // 2)
    xr = gauss_nodes(m)[:, 0].copy()
    vv = np.zeros((0, 2)) if verts is None else np.asarray(verts, dtype=float)
    h = panel_length(comp, fkc, panels_per_wavelength)
    grid = panel_grid(vv, np.asarray(ring_ptr), h, corner_deg)
    grid = grid + edge_weights(grid, m)
    gv, pan_ring = grid[0], grid[5]
    # the most nodes of a station, and the polyline
    per_st = np.zeros(ns, dtype=np.int64)
    np.add.at(per_st, ring_st, np.diff(pan_ring)[: len(ring_st)])
    npt = max(int(per_st.max(initial=0)) * m, npl, 2)
    vinv = np.linalg.inv(np.vander(xr, m, increasing=True))
    return (
        int(mask),
        int(ext),
        int(npl),
        fkc,
        float(depth),
        gauss_nodes(ng),
        np.empty((max(len(gv), 1), 2)),
        np.empty((6, npt)),
        np.empty(max(comp.shape[0], 1)),
        np.empty((ns, 5)),
        grid,
        np.zeros((max(int(pan_ring[-1]), 1), m)),
        xr,
        np.ascontiguousarray(vinv),
        (
            np.empty(max(int(pan_ring[-1]), 1)),
            np.empty(max(int(pan_ring[-1]), 1)),
            np.empty((3, max(len(gv), 1)), dtype=np.int64),
            np.empty((9, max(len(gv), 1) * (npl + 1))),
        ),
    )
