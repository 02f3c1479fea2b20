"""Compiled kernels of the static curves at free trim and in waves (:mod:`hullsim.stability`).

Plain numba functions on floats and arrays: every station clipped at one attitude (heel
theta, trim tau) and height of G, each under its own straight surface (a wave's local
elevation and normal, or the trimmed still-water plane), with the heave and trim
balanced by a safeguarded Newton iteration.  :mod:`hullsim.stability` documents the
physics and calls them.

Arguments
---------
The kernels take their arrays in tuples, each unpacked in one line at the top:

``sec``     (verts, ring_ptr, ring_station, weight, xi, gy, gzc): the sections
            (:mod:`hullsim.core.clip`), the x of each station's cell centre from G (m),
            TCG and KG (m)
``water``   (eta, cphi, sphi, gs): per station the surface elevation, cos and sin of its
            normal's angle and the pressure gradient per rho along the normal ((Ns,) in the
            inner kernels, (Np, Ns) over the waters of :func:`balance_family`)
``wk``      (ny, nz, hh, out, res): the clip's normals, offsets and output (scratch), and
            the result vector (NRES), left at the last evaluation
``bracket`` (zlo, zhi, target): the bracket of z_G and the vertical force asked for
``trim``    (free, tmax, tol2): free trim (else level), the largest |trim| (rad) and the
            tolerance on the trimming moment
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hullsim.core import clip

# entries of the kernel's result vector
R_F1, R_F2, R_ROLL, R_F1Z, R_F1T, R_F2Z, R_F2T, R_VOL, R_AWP, R_SX, R_SY, R_SZ = range(12)
NRES = 12

# outcome codes of the balance
OK, NO_HEAVE, NO_TRIM, SINKS = 0, 1, 2, 3


# ----------------------------------------------------------------------------- kernels


@nb.njit(cache=True, nogil=True)
def _evaluate(sec, sth, cth, tau, zg, water, wk):
    """Clip every station at the attitude (theta, tau) and height z_G; fill ``res`` (NRES).

    res: vertical force F1 = sum g_s w A cos(phi) (per rho), trimming moment F2 = M . e_y,
    rolling moment M . e_x (per rho), their derivatives dF1/dz_G, dF1/dtau, dF2/dz_G,
    dF2/dtau (through the stations' offsets and the force directions; the rotation of a
    station's waterline with tau in oblique seas, second order, is left out), the volume,
    the sum of the chords w L0 and the first moments of the volume about G in hull axes.
    """
    verts, ring_ptr, ring_station, weight, xi, gy, gzc = sec
    eta, cphi, sphi, gs = water
    ny, nz, hh, out, res = wk
    st = math.sin(tau)
    ct = math.cos(tau)
    ns = weight.shape[0]
    for s in range(ns):
        my = cphi[s] * ct * sth - sphi[s] * cth
        mz = cphi[s] * ct * cth + sphi[s] * sth
        mm = math.sqrt(my * my + mz * mz)
        ny[s] = my / mm
        nz[s] = mz / mm
        hh[s] = cphi[s] * (eta[s] - zg + st * xi[s]) / mm
    clip.clip_sections(verts, ring_ptr, ring_station, gy, gzc, ny, nz, hh, out)
    for j in range(NRES):
        res[j] = 0.0
    for s in range(ns):
        a_s = out[s, 0]
        l0 = out[s, 3]
        if a_s == 0.0 and l0 == 0.0:
            continue
        w = weight[s]
        c = gs[s] * w
        cp = cphi[s]
        sp = sphi[s]
        vy = cp * ct * sth - sp * cth  # the force's direction in hull axes (a unit vector)
        vz = cp * ct * cth + sp * sth
        vx = -cp * st
        mm = math.sqrt(vy * vy + vz * vz)
        nys = ny[s]
        nzs = nz[s]
        h = hh[s]
        x = xi[s]
        sy = out[s, 1]
        sz = out[s, 2]
        l1 = out[s, 4]
        sx = x * a_s
        hz = -cp / mm  # dh/dz_G and dh/dtau
        ht = cp * ct * x / mm + h * cp * cp * ct * st / (mm * mm)
        dsy = h * nys * l0 + nzs * l1  # d/dh of the section's first moments
        dsz = h * nzs * l0 - nys * l1
        dsx = x * l0
        res[R_F1] += c * cp * a_s
        res[R_F1Z] += c * cp * l0 * hz
        res[R_F1T] += c * cp * l0 * ht
        # trimming moment about G, M . e_y with e_y = (0, cos theta, -sin theta)
        pa = sz * cth + sy * sth
        pb = vz * cth + vy * sth
        res[R_F2] += c * (vx * pa - sx * pb)
        dpa = dsz * cth + dsy * sth
        dh_term = vx * dpa - dsx * pb
        res[R_F2Z] += c * dh_term * hz
        dvx = -cp * ct
        dpb = -cp * st  # d(vz cos theta + vy sin theta)/dtau
        res[R_F2T] += c * (dh_term * ht + dvx * pa - sx * dpb)
        # rolling moment about G, M . e_x with e_x = (cos tau, sin tau sin theta, sin tau cos theta)
        mx = sy * vz - sz * vy
        myy = sz * vx - sx * vz
        mzz = sx * vy - sy * vx
        res[R_ROLL] += c * (mx * ct + (myy * sth + mzz * cth) * st)
        res[R_VOL] += w * a_s
        res[R_AWP] += w * l0
        res[R_SX] += w * sx
        res[R_SY] += w * sy
        res[R_SZ] += w * sz


@nb.njit(cache=True, nogil=True)
def _heave(sec, sth, cth, tau, z0, bracket, water, wk):
    """Height z_G at which the vertical force is ``target`` (safeguarded Newton, bisection
    in [zlo, zhi]); ``res`` is left at the returned height.  Returns (z_G, converged)."""
    zlo, zhi, target = bracket
    res = wk[4]
    lo = zlo
    hi = zhi
    z = min(max(z0, lo), hi)
    tol = 1e-13 * (hi - lo)
    for _ in range(200):
        _evaluate(sec, sth, cth, tau, z, water, wk)
        f = res[R_F1] - target
        if abs(f) <= 1e-14 * target:
            return z, True
        if f > 0.0:  # too deep: G must rise
            lo = z
        else:
            hi = z
        d = res[R_F1Z]
        zn = z - f / d if d < 0.0 else 0.5 * (lo + hi)
        if not (lo < zn < hi):
            zn = 0.5 * (lo + hi)
        if abs(zn - z) < tol or hi - lo < tol:
            _evaluate(sec, sth, cth, tau, zn, water, wk)
            return zn, True
        z = zn
    return z, False


@nb.njit(cache=True, nogil=True)
def _balance(sec, sth, cth, z0, t0, bracket, trim, water, wk):
    """Static balance at one heel: heave (and trim if ``free``).  Returns (z_G, tau, code)."""
    free, tmax, tol2 = trim
    res = wk[4]
    tau = t0
    z, ok = _heave(sec, sth, cth, tau, z0, bracket, water, wk)
    if not ok:
        return z, tau, NO_HEAVE
    if not free:
        return z, tau, OK
    have_neg = False
    have_pos = False
    t_neg = 0.0
    t_pos = 0.0
    for _ in range(100):
        f = res[R_F2]
        if abs(f) <= tol2:
            return z, tau, OK
        if f < 0.0:
            have_neg = True
            t_neg = tau
        else:
            have_pos = True
            t_pos = tau
        d = res[R_F2T]
        if res[R_F1Z] != 0.0:  # the heave slaved to the trim: dz_G/dtau = -F1t / F1z
            d -= res[R_F2Z] * res[R_F1T] / res[R_F1Z]
        tn = tau - f / d if d != 0.0 else math.nan
        if have_neg and have_pos:
            a = min(t_neg, t_pos)
            b = max(t_neg, t_pos)
            if b - a <= 1e-15:
                return z, tau, OK
            if not (a < tn < b):
                tn = 0.5 * (a + b)
        else:
            if not math.isfinite(tn):
                return z, tau, NO_TRIM
            tn = tau + min(max(tn - tau, -0.1), 0.1)  # at most 0.1 rad a step
            if tn > tmax or tn < -tmax:
                if abs(tau) >= tmax:
                    return z, tau, NO_TRIM
                tn = tmax if tn > 0.0 else -tmax
        if abs(tn - tau) <= 1e-15:
            tau = tn
            z, ok = _heave(sec, sth, cth, tau, z, bracket, water, wk)
            return z, tau, OK if ok else NO_HEAVE
        tau = tn
        z, ok = _heave(sec, sth, cth, tau, z, bracket, water, wk)
        if not ok:
            return z, tau, NO_HEAVE
    return z, tau, NO_TRIM


@nb.njit(cache=True, nogil=True)
def balance_family(sec, thetas, water, target, z0, zlo, zhi, trim, outs):
    """Static balance of every heel in every water (wave phase); the hot loop of this module.

    Parameters
    ----------
    sec
        The sections, the stations' x from G, TCG and KG (the module docstring).
    thetas
        (Na,) heels, rad, in the order of continuation (from upright outwards).
    water
        (eta, cphi, sphi, gs), each (Np, Ns): per water p and station the surface
        elevation, cos and sin of its normal's angle, pressure gradient per rho along the
        normal.
    target
        (Np,) m g_w / rho: the vertical force the hull's weight asks for.
    z0, zlo, zhi
        (Np,) start and bracket of z_G.
    trim
        (free, tmax, tol2): free trim (else fixed, level), the largest |trim|, rad, and
        the tolerance on the trimming moment.
    outs
        (zg, tau, results, code), each filled: (Np, Na), (Np, Na), (Np, Na, NRES),
        (Np, Na): z_G, trim, the kernel's result vector at the balance, and the outcome
        (OK, NO_HEAVE, NO_TRIM, SINKS).
    """
    eta, cphi, sphi, gs = water
    zg, tau, results, code = outs
    npw = eta.shape[0]
    na = thetas.shape[0]
    ns = sec[3].shape[0]
    res = np.empty(NRES)
    wk = (np.empty(ns), np.empty(ns), np.empty(ns), np.empty((ns, clip.NOUT)), res)
    for p in range(npw):
        row = (eta[p], cphi[p], sphi[p], gs[p])
        # with the whole hull under water, can the water bear the weight at all?
        _evaluate(sec, 0.0, 1.0, 0.0, zlo[p], row, wk)
        if not res[R_F1] > target[p]:
            for i in range(na):
                code[p, i] = SINKS
            continue
        z = z0[p]
        t = 0.0
        for i in range(na):
            th = thetas[i]
            bracket = (zlo[p], zhi[p], target[p])
            z, t, c = _balance(sec, math.sin(th), math.cos(th), z, t, bracket, trim, row, wk)
            zg[p, i] = z
            tau[p, i] = t
            for j in range(NRES):
                results[p, i, j] = res[j]
            code[p, i] = c
            if c != OK:
                for q in range(i + 1, na):
                    code[p, q] = c
                break
