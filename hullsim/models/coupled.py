"""The coupled heave-sway-roll Froude-Krylov model, eqs (25)-(28) in general form (§2.4, §2.7).

The state is earth-fixed: sway y and heave z of G, absolute roll theta_a (positive
starboard-down), and their rates.  At every evaluation each station s is clipped
against its own local water surface: the plane through the surface point
(y_G, eta(x_s, y_G, t)) normal to the local effective gravity g_e,s (from
:mod:`hullsim.waves`, evaluated where the hull is now).  In that station's
surface-aligned frame the pressure is rho |g_e,s| times the depth along the normal
(the straight-surface, uniform-gradient assumption of §2.4), so the station's
buoyancy is rho |g_e,s| A_s w_s along the normal n_s, through its centre of
buoyancy.  Summed over the stations:

    (m + a22) y''   = sum_s rho g_e,s w_s A_s n_s,y  + a22 a_p,y - b22 (y' - u_p,y)
    (m + a33) z''   = sum_s rho g_e,s w_s A_s n_s,z  - m g + a33 a_p,z - b33 (z' - u_p,z)
    (I + a44) theta_a'' = sum_s M_s + a44 phi'' - b44 theta' - q (I + a44)|theta'|theta'
                          + m g l_w(theta_a)

with theta = theta_a - phi the relative roll (eq. 28), phi the angle of the in-plane
g_e at midship and G's current sway position.  For a hull that moves with the water
particle these are (25)-(27) exactly: m (y'' - a_p) = (R - m) g_e n.  The empirical
added masses and damping (the paper leaves them to be added) act on the motion
relative to the local water particle (station-length average of its velocity and
acceleration), so that sway relative to the water stays bounded.  The wave quantities
are those of the surface particle that is at the hull now, at its Lagrangian label
(:func:`hullsim.waves.labels`); the time derivatives of phi are those following that
particle (at a fixed label), as in the reduced model, which rides one particle: the
change of label as the hull sways relative to the water is left out of phi'.

Classical RK4 in a compiled loop (numba); the clip is :func:`hullsim.core.clip.clip_sections`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from hullsim.core.clip import NOUT, clip_sections
from hullsim.core.waves import (
    AY,
    AZ,
    ETA,
    GE,
    NKIN,
    PHI,
    PHI1,
    PHI2,
    UY,
    UZ,
    displacement,
    kinematics,
    labels,
    roll_field,
)

#: Columns of the coupled model's output.
(
    C_T,
    C_Y,
    C_Z,
    C_TH,
    C_VY,
    C_VZ,
    C_OM,
    C_REL,
    C_PHI,
    C_GE,
    C_GZ,
    C_ETA,
    C_V,
    C_UY,
    C_UZ,
    C_PHI1,
) = range(16)
C_NCOL = 16

OK, CAPSIZED, NONFINITE = 0, 1, 2


@dataclass(frozen=True)
class CoupledParams:
    """Everything the compiled coupled model needs, as plain numbers and arrays.

    Build with :func:`params_for`.
    """

    verts: np.ndarray
    ring_ptr: np.ndarray
    ring_station: np.ndarray
    weight: np.ndarray
    xs: np.ndarray
    gy: float
    gz: float
    mass: float
    inertia: float
    rho: float
    g: float
    a22: float
    a33: float
    a44: float
    b22: float
    b33: float
    b44: float
    quad: float
    wind_lever: float
    wind_exponent: float
    xm: float
    theta_lo: float
    theta_hi: float

    @property
    def phys(self) -> np.ndarray:
        """The numeric parameters as one array for the kernel."""
        return np.array(
            [
                self.gy,
                self.gz,
                self.mass,
                self.inertia,
                self.rho,
                self.g,
                self.a22,
                self.a33,
                self.a44,
                self.b22,
                self.b33,
                self.b44,
                self.quad,
                self.wind_lever,
                self.wind_exponent,
                self.xm,
                self.theta_lo,
                self.theta_hi,
            ]
        )


def params_for(
    hull,
    lin,
    theta_lo: float = -math.pi,
    theta_hi: float = math.pi,
    *,
    added_mass: bool = True,
    damping: bool = True,
) -> CoupledParams:
    """Parameters of the coupled model for a hull.

    Parameters
    ----------
    hull
        The hull.
    lin
        :class:`hullsim.models.mapping.Linear` (added masses and damping coefficients).
    theta_lo, theta_hi
        Capsize limits on the relative roll, rad.
    added_mass, damping
        Switch the empirical terms off (for tests against the bare eqs 25-28).
    """
    s = hull.sections
    xs = np.ascontiguousarray(s.x, dtype=float)
    xm = 0.5 * (float(xs.min()) + float(xs.max()))
    am = 1.0 if added_mass else 0.0
    dm = 1.0 if damping else 0.0
    return CoupledParams(
        verts=np.ascontiguousarray(s.verts, dtype=float),
        ring_ptr=s.ring_ptr,
        ring_station=s.ring_station,
        weight=np.ascontiguousarray(s.weight, dtype=float),
        xs=xs,
        gy=hull.tcg,
        gz=hull.kg,
        mass=hull.mass,
        inertia=hull.inertia,
        rho=hull.rho,
        g=hull.g,
        a22=am * lin.a22,
        a33=am * lin.a33,
        a44=am * lin.a44,
        b22=dm * lin.b22,
        b33=dm * lin.b33,
        b44=dm * lin.b44,
        quad=dm * hull.hydro.roll_damping_quadratic,
        wind_lever=hull.wind.lever,
        wind_exponent=hull.wind.exponent,
        xm=xm,
        theta_lo=theta_lo,
        theta_hi=theta_hi,
    )


@nb.njit(cache=True, nogil=True)
def _rhs(t, st, geo, ph, wv, pulse, lin, spatial, wk, acc, diag):
    """Accelerations of the coupled model at time t and state st; fills acc[3] and diag[9].

    diag: relative roll, phi (midship), |g_e| (midship), righting lever -M/(m g_e),
    eta (midship), v (height of G above the midship surface), u_p,y, u_p,z, phi'.
    ``geo`` is the sections (verts, ring_ptr, ring_station, weight, xs), ``wk`` the
    scratch of :func:`_work`.
    """
    verts, ring_ptr, ring_station, weight, xs = geo
    px, py, kin, rf, pm, kinm, rfm, ny, nz, hh, clip_out, lab = wk
    gy = ph[0]
    gzc = ph[1]
    m = ph[2]
    inertia = ph[3]
    rho = ph[4]
    g = ph[5]
    a22 = ph[6]
    a33 = ph[7]
    a44 = ph[8]
    b22 = ph[9]
    b33 = ph[10]
    b44 = ph[11]
    quad = ph[12]
    lw = ph[13]
    nw = ph[14]
    yG = st[0]
    zG = st[1]
    th = st[2]
    vy = st[3]
    vz = st[4]
    om = st[5]
    ns = weight.shape[0]
    # the wave at midship, where G is now: the quantities of the surface particle that
    # is there now, evaluated at its label (mean position), see hullsim.waves.labels
    # (lab holds the previous evaluation's labels, a close start for Newton's method;
    # row ns is midship's)
    warm = not math.isnan(lab[ns, 0])
    pm[0, 1] = yG
    labels(wv, pulse, pm[:, 0], pm[:, 1], t, lab[ns:], warm)
    kinematics(wv, pulse, lab[ns:, 0], lab[ns:, 1], t, kinm)
    roll_field(kinm, g, lin, rfm)
    wsum = 0.0
    uy = 0.0
    uz = 0.0
    ay = 0.0
    az = 0.0
    if spatial:
        for s in range(ns):
            py[s] = yG
        labels(wv, pulse, px, py, t, lab[:ns], warm)
        kinematics(wv, pulse, lab[:ns, 0], lab[:ns, 1], t, kin)
        roll_field(kin, g, lin, rf)
        for s in range(ns):
            phs = rf[s, PHI]
            ny[s] = math.sin(th - phs)
            nz[s] = math.cos(th - phs)
            hh[s] = math.cos(phs) * (kin[s, ETA] - zG)
            w = weight[s]
            wsum += w
            uy += w * kin[s, UY]
            uz += w * kin[s, UZ]
            ay += w * kin[s, AY]
            az += w * kin[s, AZ]
        uy /= wsum
        uz /= wsum
        ay /= wsum
        az /= wsum
    else:
        phs = rfm[0, PHI]
        sn = math.sin(th - phs)
        cs = math.cos(th - phs)
        hv = math.cos(phs) * (kinm[0, ETA] - zG)
        for s in range(ns):
            ny[s] = sn
            nz[s] = cs
            hh[s] = hv
        uy = kinm[0, UY]
        uz = kinm[0, UZ]
        ay = kinm[0, AY]
        az = kinm[0, AZ]
    clip_sections(verts, ring_ptr, ring_station, gy, gzc, ny, nz, hh, clip_out)
    fy = 0.0
    fz = 0.0
    mom = 0.0
    for s in range(ns):
        if spatial:
            ges = rf[s, GE]
            phs = rf[s, PHI]
        else:
            ges = rfm[0, GE]
            phs = rfm[0, PHI]
        f = rho * ges * weight[s]
        a_s = clip_out[s, 0]
        fy += -f * a_s * math.sin(phs)
        fz += f * a_s * math.cos(phs)
        mom += f * (clip_out[s, 1] * nz[s] - clip_out[s, 2] * ny[s])
    phi = rfm[0, PHI]
    phi1 = rfm[0, PHI1]
    phi2 = rfm[0, PHI2]
    rel_rate = om - phi1
    acc[0] = (fy + a22 * ay - b22 * (vy - uy)) / (m + a22)
    acc[1] = (fz - m * g + a33 * az - b33 * (vz - uz)) / (m + a33)
    ia = inertia + a44
    mw = 0.0
    if lw != 0.0:
        c = math.cos(th)  # the lever of hullsim.hull.WindLever, any exponent
        mw = m * g * lw * math.copysign(abs(c) ** nw, c)
    acc[2] = (mom + a44 * phi2 - b44 * rel_rate - quad * ia * abs(rel_rate) * rel_rate + mw) / ia
    ge_m = rfm[0, GE]
    diag[0] = th - phi
    diag[1] = phi
    diag[2] = ge_m
    diag[3] = -mom / (m * ge_m)
    diag[4] = kinm[0, ETA]
    diag[5] = math.cos(phi) * (zG - kinm[0, ETA])
    diag[6] = uy
    diag[7] = uz
    diag[8] = phi1
    return fy, fz, mom


@nb.njit(cache=True, nogil=True)
def _work(ns):
    px = np.empty(ns)
    py = np.empty(ns)
    kin = np.empty((ns, NKIN))
    rf = np.empty((ns, 6))
    pm = np.zeros((1, 2))
    kinm = np.empty((1, NKIN))
    rfm = np.empty((1, 6))
    ny = np.empty(ns)
    nz = np.empty(ns)
    hh = np.empty(ns)
    clip_out = np.empty((ns, NOUT))
    lab = np.full((ns + 1, 2), np.nan)  # Lagrangian labels of the stations and midship
    return px, py, kin, rf, pm, kinm, rfm, ny, nz, hh, clip_out, lab


@nb.njit(cache=True, nogil=True)
def rhs_at(t, st, geo, ph, wv, pulse, lin, spatial):
    """One evaluation: returns (acc[3], diag[9], (F_y, F_z, M)) for tests and diagnostics."""
    xs = geo[4]
    ns = xs.shape[0]
    wk = _work(ns)
    wk[0][:] = xs  # the stations' x
    wk[4][0, 0] = ph[15]  # midship
    acc = np.empty(3)
    diag = np.empty(9)
    f = _rhs(t, st, geo, ph, wv, pulse, lin, spatial, wk, acc, diag)
    return acc, diag, f


@nb.njit(cache=True, nogil=True)
def coupled_rk4(state, t0, dt, nsteps, out, i0, geo, ph, wv, pulse, lin, spatial):
    """Integrate the coupled model with classical RK4, writing rows i0+1 .. of ``out``.

    ``state`` = [y, z, theta_a, y', z', theta_a'] is updated in place.  Returns
    (steps done, status) with status OK, CAPSIZED (relative roll outside
    [ph[16], ph[17]]) or NONFINITE.  ``geo`` is (verts, ring_ptr, ring_station, weight,
    xs).
    """
    xs = geo[4]
    ns = xs.shape[0]
    wk = _work(ns)
    wk[0][:] = xs  # the stations' x
    wk[4][0, 0] = ph[15]  # midship
    th_lo = ph[16]
    th_hi = ph[17]
    acc = np.empty(3)
    diag = np.empty(9)
    kj = np.empty(6)
    ksum = np.empty(6)
    s2 = np.empty(6)
    st = state.copy()
    h = dt
    _rhs(t0, st, geo, ph, wv, pulse, lin, spatial, wk, acc, diag)
    for n in range(nsteps):
        t = t0 + n * h
        # stage 1 from the evaluation at st; stages 2-4 at the intermediate states;
        # a last evaluation at the new state gives its diagnostics and the next k1
        for i in range(3):
            kj[i] = st[3 + i]
            kj[3 + i] = acc[i]
        for i in range(6):
            ksum[i] = kj[i]
        for j in range(1, 5):
            if j < 4:
                c = 0.5 if j < 3 else 1.0
                for i in range(6):
                    s2[i] = st[i] + c * h * kj[i]
                tj = t + c * h
            else:
                for i in range(6):
                    st[i] = st[i] + h / 6.0 * ksum[i]
                    s2[i] = st[i]
                tj = t0 + (n + 1) * h
            _rhs(tj, s2, geo, ph, wv, pulse, lin, spatial, wk, acc, diag)
            if j < 4:
                for i in range(3):
                    kj[i] = s2[3 + i]
                    kj[3 + i] = acc[i]
                w = 2.0 if j < 3 else 1.0
                for i in range(6):
                    ksum[i] += w * kj[i]
        tn = t0 + (n + 1) * h
        r = i0 + n + 1
        out[r, C_T] = tn
        for i in range(6):
            out[r, 1 + i] = st[i]
        for i in range(9):
            out[r, C_REL + i] = diag[i]
        for i in range(6):
            state[i] = st[i]
        fin = True
        for i in range(6):
            if not math.isfinite(st[i]):
                fin = False
        if not fin:
            return n + 1, NONFINITE
        if diag[0] > th_hi or diag[0] < th_lo:
            return n + 1, CAPSIZED
    return nsteps, OK


class Coupled:
    """The coupled model for one hull and one wave (a thin wrapper of the kernels).

    Parameters
    ----------
    params
        :class:`CoupledParams` (see :func:`params_for`).
    wave
        A :class:`hullsim.waves.Wave`.
    """

    def __init__(self, params: CoupledParams, wave) -> None:
        self.p = params
        self.wave = wave
        self._wv, self._pulse = wave.arrays
        self._spatial = wave.varies_along_x
        self._ph = params.phys

    def _args(self):
        p = self.p
        return (
            (p.verts, p.ring_ptr, p.ring_station, p.weight, p.xs),
            self._ph,
            self._wv,
            self._pulse,
            self.wave.linear,
            self._spatial,
        )

    def rhs(self, t: float, state) -> tuple[np.ndarray, np.ndarray, tuple[float, float, float]]:
        """Accelerations (y'', z'', theta_a''), diagnostics and the hydrostatic (F_y, F_z, M)."""
        return rhs_at(float(t), np.asarray(state, float), *self._args())

    def initial_state(self, theta0: float, v: float, t0: float = 0.0) -> np.ndarray:
        """State at static balance: relative roll theta0, G at height v above the local surface.

        The hull starts at the water particle's velocity with its relative roll rate zero
        (design notes: 'start both at the same state').
        """
        p = self.p
        rf = self.wave.roll_field(p.xm, 0.0, t0)[0]
        kin = self.wave.kinematics(p.xm, 0.0, t0)[0]
        phi = rf[PHI]
        z = kin[ETA] + v / math.cos(phi)
        # on the particle of label (xm, 0), the one the reduced model rides
        xi = np.empty((1, 2))
        displacement(self._wv, self._pulse, np.array([p.xm]), np.zeros(1), t0, xi)
        return np.array([xi[0, 1], z, theta0 + phi, kin[UY], kin[UZ], rf[PHI1]])

    def integrate(
        self, state0, duration: float, dt: float, chunk: int | None = None, progress=None
    ):
        """RK4 from state0 for ``duration`` s with step dt.

        Returns
        -------
        (out, status)
            ``out`` (n, C_NCOL): t, y, z, theta_a, y', z', theta_a', relative roll, phi,
            |g_e|, righting lever, eta, v, u_p,y, u_p,z, phi' (midship); status OK, CAPSIZED or
            NONFINITE.
        """
        nsteps = int(round(duration / dt))
        out = np.empty((nsteps + 1, C_NCOL))
        st = np.array(state0, dtype=float)
        acc, diag, _ = self.rhs(0.0, st)
        out[0, C_T] = 0.0
        out[0, 1:7] = st
        out[0, C_REL:] = diag
        done = 0
        chunk = chunk or nsteps
        status = OK
        args = self._args()
        while done < nsteps and status == OK:
            n = min(chunk, nsteps - done)
            k, status = coupled_rk4(st, done * dt, dt, n, out, done, *args)
            done += k
            if progress is not None:
                progress(k)
        return out[: done + 1], status

    def energy(self, out: np.ndarray) -> np.ndarray:
        """Calm-water energy: kinetic (with added mass) + m g z + U of eqs (6)-(7), per row.

        U = rho g W S with S the depth of B: U = -rho g integral(z dV) over the
        displaced water (surface at z = 0).
        """
        from hullsim.core.clip import uniform_clip

        p = self.p
        e = np.empty(len(out))
        buf = np.empty((len(p.weight), NOUT))
        for i, row in enumerate(out):
            z, th = row[C_Z], row[C_TH]
            W, My, Mz, *_ = uniform_clip(
                p.verts, p.ring_ptr, p.ring_station, p.weight, p.gy, p.gz, th, z, buf
            )
            zint = W * z + My * math.sin(th) + Mz * math.cos(th)
            ke = 0.5 * (
                (p.mass + p.a22) * row[C_VY] ** 2
                + (p.mass + p.a33) * row[C_VZ] ** 2
                + (p.inertia + p.a44) * row[C_OM] ** 2
            )
            e[i] = ke + p.mass * p.g * z - p.rho * p.g * zint
        return e
