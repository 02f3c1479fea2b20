"""Compiled exact Froude-Krylov station forces: the piece of the coupled right-hand side
that the ``fk`` model swaps in (paper, Appendix A1-A6).

Each station's section (the layout of :mod:`hullsim.core.clip`, body frame) is placed at
the hull's pose (G at (y_G, z_G), absolute roll theta_a, earth frame), and cut by the
water surface across it: a polyline of ``npl`` points spread evenly over the section's
earth-frame breadth at the station's x, each point at the height where the modelled
pressure vanishes.  The wetted contour is the hull boundary below that polyline; the
incident wave's pressure is integrated over it by Gauss-Legendre quadrature on each
wetted piece of each edge (the edge split where it crosses the polyline's vertices), and
the force -oint p n ds and its moment about G are summed with the station weights.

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


#: 1/n!, the Taylor coefficients of the small rotations and stretchings in :func:`heads`.
F2, F3, F4, F5, F6, F7, F8, F9 = (1.0 / math.factorial(n) for n in range(2, 10))
#: :func:`heads` steps cos, sin chi_j and e^{k_j z'} from one point to the next by the
#: Taylor series of the increment (to 1e-16 for increments up to SMALL_STEP), and
#: evaluates them afresh for a larger one and every ANCHOR_POINTS points.
SMALL_STEP = 0.05
ANCHOR_POINTS = 16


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
    :func:`station_coefficients`.  ``cw`` is scratch (Nc + 2, :data:`ANCHOR_POINTS`).  One
    call per batch of points: the loop over the points and the components is the hot one.
    Consecutive points are close (along a contour): cos, sin chi_j and e^{k_j z'} are
    carried from one point to the next by the increment's Taylor series (to rounding, see
    :data:`SMALL_STEP`), cos(chi + d) = cos chi cos d - sin chi sin d and e^{k z'} e^{k dz'},
    instead of the transcendental functions at every point.
    """
    poly = mask & (FIRST | ROCKING | BENDING | OBLIQUE)
    sign = 1.0
    if mask & REST:
        poly = ~mask & (FIRST | ROCKING | BENDING | OBLIQUE)  # subtracted from the exact
        sign = -1.0
    nc = comp.shape[0]
    finite = math.isfinite(depth)
    zpc = cw[nc]  # z' of the points of a chunk
    stc = cw[nc + 1]  # the stretching's dz'/dz there
    for i0 in range(0, n, ANCHOR_POINTS):
        # a chunk of points: each component carried along it from its first point, where
        # cos, sin and exp are evaluated afresh (the loop over the components outside,
        # so that what is carried stays in registers)
        i1 = min(i0 + ANCHOR_POINTS, n)
        for i in range(i0, i1):
            q[i] = 0.0
            dq[i] = 0.0
            eta[i] = 0.0
        if mask & REST:
            for j in range(nc):
                a = comp[j, 0]
                if a == 0.0:
                    continue
                cp = 0.0
                cc = 1.0
                ss = 0.0
                for i in range(i0, i1):
                    c = chi(comp, j, x, ys[i], t)
                    d = c - cp
                    if i == i0 or abs(d) > SMALL_STEP:
                        cc = math.cos(c)
                        ss = math.sin(c)
                    else:
                        d2 = d * d
                        cd = 1.0 - d2 * (0.5 - d2 * (F4 - d2 * (F6 - d2 * F8)))
                        sd = d * (1.0 - d2 * (F3 - d2 * (F5 - d2 * (F7 - d2 * F9))))
                        cn = cc * cd - ss * sd
                        ss = ss * cd + cc * sd
                        cc = cn
                    cp = c
                    ae = a
                    if pulse[0] > 0.0:
                        ae *= pulse_envelope(
                            -(c - comp[j, 5]) / (2.0 * math.pi), pulse[0], pulse[1]
                        )[0]
                    w = ae * cc
                    cw[j, i - i0] = w
                    eta[i] += w
            for i in range(i0, i1):
                zz = zs[i]
                ei = eta[i]
                st = 1.0
                if ext == LINEAR:
                    zp = zz
                elif finite:
                    st = depth / (depth + ei)
                    zp = (zz - ei) * st
                else:
                    zp = zz - ei
                zpc[i - i0] = zp
                stc[i - i0] = st
                q[i] = -zz
                dq[i] = -1.0
            for j in range(nc):
                if comp[j, 0] == 0.0:
                    continue
                k = fkc[j, FK_K]
                th = fkc[j, FK_TANH]
                f1 = fkc[j, FK_F1]
                e = 1.0
                for i in range(i0, i1):
                    zp = zpc[i - i0]
                    if k != 0.0:  # e^{k z'}, carried like cos chi
                        dd = k * (zp - zpc[i - i0 - 1]) if i > i0 else 0.0
                        if i == i0 or abs(dd) > SMALL_STEP:
                            e = math.exp(k * zp)
                        else:
                            e7 = F4 + dd * (F5 + dd * (F6 + dd * F7))
                            e *= 1.0 + dd * (1.0 + dd * (0.5 + dd * (F3 + dd * e7)))
                    w = cw[j, i - i0]
                    if w == 0.0:
                        continue
                    if k == 0.0 or (ext == LINEAR and zp > 0.0):
                        f = 1.0 + f1 * zp
                        fp = f1
                    elif th == 1.0:
                        f = e
                        fp = k * f
                    else:  # cosh(k z') + tanh(k d) sinh(k z')
                        em = 1.0 / e
                        f = 0.5 * ((1.0 + th) * e + (1.0 - th) * em)
                        fp = 0.5 * k * ((1.0 + th) * e - (1.0 - th) * em)
                    q[i] += w * f
                    dq[i] += w * fp * stc[i - i0]
        if poly:
            for i in range(i0, i1):
                pq, pd = polynomial_head(poly, sc, ys[i], zs[i])
                q[i] += sign * pq
                dq[i] += sign * pd


@nb.njit(cache=True, nogil=True)
def elevations(comp, pulse, x, t, ys, n, out):
    """The elevation eta(x, ys[i], t), i < n, into ``out`` (the surface of the exact
    Wheeler pressure, on which it vanishes: the eta of :func:`heads`)."""
    for i in range(n):
        e = 0.0
        for j in range(comp.shape[0]):
            a = comp[j, 0]
            if a == 0.0:
                continue
            c = chi(comp, j, x, ys[i], t)
            if pulse[0] > 0.0:
                a *= pulse_envelope(-(c - comp[j, 5]) / (2.0 * math.pi), pulse[0], pulse[1])[0]
            e += a * math.cos(c)
        out[i] = e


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
def _piece(pbits, sc, gauss, ya, za, dyy, dzz, wa, wb, yG, zG, acc, buf, npt):
    """The Gauss-Legendre points of one wetted piece u in [wa, wb] of the edge (ya, za) +
    u (dyy, dzz).  With ``pbits`` (a pressure of polynomial terms alone, bits of
    :data:`FIRST` ... :data:`OBLIQUE`) the force and moment (per rho g) are summed into
    ``acc`` at once; else (the exact pressure) the points and their weights are appended
    to ``buf`` from column npt, for one batch of :func:`heads`.  Returns the new npt."""
    du = wb - wa
    ng = gauss.shape[0]
    if pbits:
        for k in range(ng):
            u = wa + du * gauss[k, 0]
            y = ya + u * dyy
            z = za + u * dzz
            w = du * gauss[k, 1]
            q = polynomial_head(pbits, sc, y, z)[0]
            py = q * (-w * dzz)  # -n ds = -(dz, -dy) du
            pz = q * (w * dyy)
            acc[0] += py
            acc[1] += pz
            acc[2] += (y - yG) * pz - (z - zG) * py
    if pbits == 0 and npt + ng <= buf.shape[1]:
        for k in range(ng):
            u = wa + du * gauss[k, 0]
            w = du * gauss[k, 1]
            buf[0, npt] = ya + u * dyy
            buf[1, npt] = za + u * dzz
            buf[2, npt] = -w * dzz
            buf[3, npt] = w * dyy
            npt += 1
    return npt


@nb.njit(cache=True, nogil=True)
def fk_forces(t, st, geo, gy, gz, rho, g, wv, pulse, sta, fk):
    """Force (F_y, F_z) and moment about G of the pressure on every station's wetted contour.

    Parameters
    ----------
    t, st
        Time and state [y_G, z_G, theta_a, ...] (earth frame).
    geo
        (verts, ring_ptr, ring_station, weight, xs), :mod:`hullsim.core.clip`'s layout
        (the rings of a station consecutive).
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
        The tuple of :func:`fk_args`: the terms, the extension, the polyline's points,
        :func:`component_factors`, the depth, the Gauss-Legendre nodes and weights on
        [0, 1] (NG, 2), and scratch.

    Returns
    -------
    (F_y, F_z, M)
        Earth-frame force on the hull and moment about G (right-handed about x), N, N m.
    """
    verts, ring_ptr, ring_station, weight, xs = geo
    mask, ext, npl_max, fkc, depth, gauss, ev, buf, cw, _sta, acc = fk
    ys = buf[0]
    zs = buf[1]
    wy = buf[2]
    wz = buf[3]
    qb = buf[4]
    dqb = buf[5]
    eb = buf[6]
    poly = buf[7]
    yG = st[0]
    zG = st[1]
    th = st[2]
    c = math.cos(th)
    s = math.sin(th)
    for i in range(verts.shape[0]):
        dy = verts[i, 0] - gy
        dz = verts[i, 1] - gz
        ev[i, 0] = yG + c * dy - s * dz
        ev[i, 1] = zG + s * dy + c * dz
    nring = ring_ptr.shape[0] - 1
    npl = 2 if mask == FIRST else npl_max
    # a polynomial pressure is summed as its points are made; the exact one in a batch
    pbits = mask & (FIRST | ROCKING | BENDING | OBLIQUE)
    if mask & REST:
        pbits = 0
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
        ylo = math.inf
        yhi = -math.inf
        for i in range(ring_ptr[r0], ring_ptr[r1]):
            ylo = min(ylo, ev[i, 0])
            yhi = max(yhi, ev[i, 0])
        hy = (yhi - ylo) / (npl - 1)
        if not hy > 0.0:
            r0 = r1
            continue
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
            elevations(wv, pulse, x, t, ys, npl, zs)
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
        # the quadrature points on the wetted pieces of every edge
        npt = 0
        acc[0] = 0.0
        acc[1] = 0.0
        acc[2] = 0.0
        for r in range(r0, r1):
            i0 = ring_ptr[r]
            i1 = ring_ptr[r + 1]
            for i in range(i0, i1):
                ib = i + 1 if i + 1 < i1 else i0
                ya = ev[i, 0]
                za = ev[i, 1]
                dyy = ev[ib, 0] - ya
                dzz = ev[ib, 1] - za
                if min(za, za + dzz) >= smax:
                    continue  # dry
                # the pieces of the edge between the polyline's vertices (Y strictly
                # inside the edge's span), on each of which the depth below it is linear
                if max(za, za + dzz) < smin:  # wholly wet
                    npt = _piece(
                        pbits, sc, gauss, ya, za, dyy, dzz, 0.0, 1.0, yG, zG, acc, buf, npt
                    )
                    continue
                whole = False
                nbk = 0
                ifirst = 0
                istep = 1
                if not whole and dyy > 0.0:
                    ifirst = int(math.floor((ya - ylo) / hy)) + 1
                    nbk = int(math.ceil((ya + dyy - ylo) / hy)) - ifirst
                elif not whole and dyy < 0.0:
                    ifirst = int(math.ceil((ya - ylo) / hy)) - 1
                    nbk = ifirst - int(math.floor((ya + dyy - ylo) / hy))
                    istep = -1
                u0 = 0.0
                d0 = -1.0
                for m in range(-1, max(nbk, 0) + 1):  # m = -1: the edge's start
                    u1 = 1.0
                    if m == -1:
                        u1 = 0.0
                    elif m < nbk:
                        u1 = min(max((ylo + (ifirst + m * istep) * hy - ya) / dyy, u0), 1.0)
                    d1 = -1.0
                    if not whole:  # depth below the polyline (clamped to its ends)
                        v = (ya + u1 * dyy - ylo) / hy
                        j = min(max(int(v), 0), npl - 2)
                        d1 = za + u1 * dzz - (poly[j] + (v - j) * (poly[j + 1] - poly[j]))
                    if m == -1:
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
                        npt = _piece(
                            pbits, sc, gauss, ya, za, dyy, dzz, wa, wb, yG, zG, acc, buf, npt
                        )
                    u0 = u1
                    d0 = d1
        if npt:
            heads(mask, sc, wv, fkc, pulse, depth, ext, x, t, ys, zs, npt, cw, qb, dqb, eb)
        sfy = acc[0]
        sfz = acc[1]
        smo = acc[2]
        for i in range(npt):
            py = qb[i] * wy[i]
            pz = qb[i] * wz[i]
            sfy += py
            sfz += pz
            smo += (ys[i] - yG) * pz - (zs[i] - zG) * py
        f = rho * g * weight[ss]
        fy += f * sfy
        fz += f * sfz
        mom += f * smo
        r0 = r1
    return fy, fz, mom


def gauss_nodes(n: int) -> np.ndarray:
    """Gauss-Legendre nodes and weights on [0, 1], (n, 2)."""
    x, w = np.polynomial.legendre.leggauss(n)
    return np.ascontiguousarray(np.column_stack([0.5 * (x + 1.0), 0.5 * w]))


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
) -> tuple:
    """The ``fk`` tuple of :func:`fk_forces` and :func:`hullsim.core.coupled.coupled_rk4`.

    (mask, ext, npl, fkc, depth, gauss, ev, buf, cw, sta, acc): the terms (bits of
    :data:`FIRST` ...; 0 is the coupled model's clip, and the rest is then not read),
    the extension (:data:`WHEELER` or :data:`LINEAR`), the polyline's points,
    :func:`component_factors`, the depth, :func:`gauss_nodes`, and scratch: the earth
    position of every vertex (Nv, 2), the points of one station (8, n) (an edge has at
    most ``npl`` + 1 pieces, each with ``ng`` points), that of :func:`heads` (Nc + 2,
    :data:`ANCHOR_POINTS`), the per-station wave quantities (Ns, 5) and a station's sums
    (3).
    """
    ring_ptr = np.asarray(ring_ptr)
    nv = int(ring_ptr[-1]) if len(ring_ptr) else 0
    ns = int(np.max(ring_station)) + 1 if len(ring_station) else 1
    per = np.zeros(ns, dtype=np.int64)
    np.add.at(per, np.asarray(ring_station, dtype=np.int64), np.diff(ring_ptr))
    npt = max(int(per.max(initial=0)) * (npl + 1) * ng, npl, 2)
    return (
        int(mask),
        int(ext),
        int(npl),
        component_factors(comp, depth, g),
        float(depth),
        gauss_nodes(ng),
        np.empty((max(nv, 1), 2)),
        np.empty((8, npt)),
        np.empty((comp.shape[0] + 2, ANCHOR_POINTS)),
        np.empty((ns, 5)),
        np.zeros(3),
    )
