"""Independent cross-check of the coupled heave-sway-roll model (hullsim.models.coupled).

The model of :mod:`hullsim.models.coupled` (eqs 25-28 in the general form of §2.4, §2.7,
with the empirical added masses and damping of :func:`hullsim.models.mapping.linear_coefficients`)
is re-implemented here from its definition, in plain Python:

- the wave is written from linear deep-water theory: a beam sea travelling towards
  s y (s = sin mu = +1 at heading 90 deg, -1 at 270 deg), phase chi = s k y - omega t,
  eta = A cos chi; surface particle velocity u_y = s A omega cos chi, u_z = d eta/dt,
  accelerations their time derivatives at fixed label, displacement xi_y = -s A sin chi;
- the particle now at the hull's position y_G is found by solving a + xi(a, t) = y_G
  (Newton here), and all wave quantities are taken at its label a;
- g_e = a_p + g e_z (exact vector), phi its angle from the vertical in the roll sense,
  its derivatives at fixed label from the complex form phi = arg(q + i p);
- the water is the half-plane below the straight line through (y_G, eta(a, t)) normal
  to g_e, built as a big shapely polygon in the EARTH frame; the hull section is
  rotated by the absolute roll and placed at G in the earth frame (shapely.affinity),
  clipped with shapely.intersection; buoyancy rho |g_e| w A along n_e through the
  centroid, moment (C - G) x F about G;
- integration with scipy's DOP853 (rtol 1e-10, atol 1e-12; and 1e-13, 1e-15 to size its error).

It is compared with hullsim's compiled RK4 (``Coupled.integrate``) at dt, dt/2, dt/4,
whose differences show the 4th-order convergence and bounds hullsim's time-step error.
Only the hull's geometry and loading and the empirical coefficients are taken from
hullsim as inputs; its clip kernel, wave kernels and coupled model are not called by
the re-implementation (the wave formulas are checked against hullsim.waves first).
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest
import shapely
from scipy.integrate import solve_ivp
from shapely import affinity
from shapely.geometry import Polygon

import hullsim
from hullsim import waves
from hullsim.hydrostatics import static_balance
from hullsim.models import coupled, mapping

H_WAVE = 2.0  # m
T_WAVE = 10.0  # s
DURATION = 5 * T_WAVE  # s
DT = 0.02  # hullsim RK4 step; checked against DT / 2
BIG = 200.0  # m, half-size of the water polygon (the section is 10 m x 7 m)


# ----------------------------------------------------------------------------- the wave


class BeamWave:
    """Regular linear deep-water wave travelling towards s*y (heading 90: s = +1, 270: s = -1)."""

    def __init__(self, height: float, period: float, heading_deg: float, g: float):
        self.a = 0.5 * height
        self.w = 2.0 * math.pi / period
        self.k = self.w**2 / g  # deep water
        self.s = round(math.sin(math.radians(heading_deg)))
        assert self.s in (-1, 1)
        self.g = g

    def chi(self, y, t):
        return self.s * self.k * y - self.w * t

    def displacement(self, a_lab, t):
        """Horizontal displacement of the surface particle of label a: integral of u_y dt."""
        return -self.s * self.a * math.sin(self.chi(a_lab, t))

    def label(self, y, t):
        """Label a of the surface particle now at y: a + xi(a, t) = y (Newton, monotone map)."""
        a_lab = y
        for _ in range(60):
            r = a_lab + self.displacement(a_lab, t) - y
            d = 1.0 - self.a * self.k * math.cos(self.chi(a_lab, t))
            step = r / d
            a_lab -= step
            if abs(step) < 1e-15 * (1.0 + abs(y)):
                break
        return a_lab

    def surface(self, a_lab, t):
        """dict of eta, u_y, u_z, a_y, a_z and d/dt, d2/dt2 of a_y, a_z at fixed label."""
        A, w, s = self.a, self.w, self.s
        c = math.cos(self.chi(a_lab, t))
        sn = math.sin(self.chi(a_lab, t))
        # d chi / dt = -w: d(cos chi)/dt = w sin chi, d(sin chi)/dt = -w cos chi
        return {
            "eta": A * c,
            "uy": s * A * w * c,
            "uz": A * w * sn,
            "ay": s * A * w**2 * sn,
            "az": -A * w**2 * c,
            "ay1": -s * A * w**3 * c,
            "az1": -A * w**3 * sn,
            "ay2": -s * A * w**4 * sn,
            "az2": A * w**4 * c,
        }

    def field(self, a_lab, t):
        """(phi, phi', phi'', |g_e|) of g_e = a_p + g e_z at the label a, time derivatives at a.

        g_e = |g_e| (-sin phi, cos phi): with Z = g_e,z - i g_e,y = |g_e| e^{i phi},
        phi = arg Z, phi' = Im(Z'/Z), phi'' = Im(Z''/Z - (Z'/Z)^2).
        """
        q = self.surface(a_lab, t)
        Z = complex(self.g + q["az"], -q["ay"])
        Z1 = complex(q["az1"], -q["ay1"])
        Z2 = complex(q["az2"], -q["ay2"])
        r1 = Z1 / Z
        return math.atan2(Z.imag, Z.real), r1.imag, (Z2 / Z - r1 * r1).imag, abs(Z)


# ----------------------------------------------------------------------------- the model


class Model:
    """The coupled model re-implemented with shapely clipping in the earth frame."""

    def __init__(self, hull, wave: BeamWave):
        self.hull = hull
        self.wave = wave
        lin = mapping.linear_coefficients(hull)
        self.a22, self.a33, self.a44 = lin.a22, lin.a33, lin.a44
        self.b22, self.b33, self.b44 = lin.b22, lin.b33, lin.b44
        self.quad = hull.hydro.roll_damping_quadratic
        self.m = hull.mass
        self.inertia = hull.inertia
        self.rho = hull.rho
        self.g = hull.g
        self.gh = (hull.tcg, hull.kg)  # G in hull coordinates
        # the sections with G at the origin (hull coordinates)
        self.sections = [
            (float(w), affinity.translate(p, -hull.tcg, -hull.kg))
            for w, p in zip(hull.sections.weight, hull.sections.polygons)
        ]

    def hydrostatic(self, t, yG, zG, th_a):
        """Buoyancy (F_y, F_z) and its moment about G, with the wave at the label of y_G."""
        wv = self.wave
        a_lab = wv.label(yG, t)
        eta = wv.surface(a_lab, t)["eta"]
        phi, _, _, ge = wv.field(a_lab, t)
        n = np.array([-math.sin(phi), math.cos(phi)])  # out of the water, along g_e
        tng = np.array([n[1], -n[0]])
        p0 = np.array([yG, eta])  # the surface point
        water = Polygon(
            [p0 + BIG * tng, p0 - BIG * tng, p0 - BIG * tng - BIG * n, p0 + BIG * tng - BIG * n]
        )
        fy = fz = mom = 0.0
        for w, sec in self.sections:
            earth = affinity.translate(
                affinity.rotate(sec, th_a, origin=(0.0, 0.0), use_radians=True), yG, zG
            )
            wet = shapely.intersection(earth, water)
            area = wet.area
            if area == 0.0:
                continue
            c = wet.centroid
            f = self.rho * ge * w * area
            Fy, Fz = f * n[0], f * n[1]
            fy += Fy
            fz += Fz
            mom += (c.x - yG) * Fz - (c.y - zG) * Fy
        return fy, fz, mom

    def rhs(self, t, st):
        yG, zG, th_a, vy, vz, om = st
        wv = self.wave
        a_lab = wv.label(yG, t)
        q = wv.surface(a_lab, t)
        phi, phi1, phi2, _ = wv.field(a_lab, t)
        fy, fz, mom = self.hydrostatic(t, yG, zG, th_a)
        rel = om - phi1
        ia = self.inertia + self.a44
        lw = self.hull.wind.lever * math.cos(th_a) ** self.hull.wind.exponent
        ydd = (fy + self.a22 * q["ay"] - self.b22 * (vy - q["uy"])) / (self.m + self.a22)
        zdd = (fz - self.m * self.g + self.a33 * q["az"] - self.b33 * (vz - q["uz"])) / (
            self.m + self.a33
        )
        thdd = (
            mom
            + self.a44 * phi2
            - self.b44 * rel
            - self.quad * ia * abs(rel) * rel
            + self.m * self.g * lw
        ) / ia
        return [vy, vz, om, ydd, zdd, thdd]

    def initial_state(self, theta0, v):
        """At rest relative to the particle of label 0, relative roll theta0, G at v above."""
        wv = self.wave
        q = wv.surface(0.0, 0.0)
        phi, phi1, _, _ = wv.field(0.0, 0.0)
        return np.array(
            [
                wv.displacement(0.0, 0.0),
                q["eta"] + v / math.cos(phi),
                theta0 + phi,
                q["uy"],
                q["uz"],
                phi1,
            ]
        )

    def relative_roll(self, t, yG, th_a):
        return th_a - self.wave.field(self.wave.label(yG, t), t)[0]


# ----------------------------------------------------------------------------- cases

CASES = {
    # symmetric box, 0.1 rad initial relative roll, wave travelling towards +y
    "box-90": dict(tcg=None, heading=90.0, theta0=0.1),
    # box with G 0.3 m to starboard (equilibrium heel ~0.40 rad, deck edge under), towards -y
    "box-biased-270": dict(tcg=-0.3, heading=270.0, theta0=None),
}


def _hull(case):
    c = CASES[case]
    kw = {} if c["tcg"] is None else {"tcg": c["tcg"]}
    return hullsim.load_hull("box-2to1", stations=1, **kw)


def _theta0(case, hull):
    c = CASES[case]
    if c["theta0"] is not None:
        return c["theta0"]
    return mapping.restoring_fit(hull).theta_e  # the heeled equilibrium


def _hullsim_model(hull, heading):
    lin = mapping.linear_coefficients(hull)
    return coupled.Coupled(coupled.params_for(hull, lin), waves.regular(H_WAVE, T_WAVE, heading))


@cache
def hullsim_run(case, dt):
    hull = _hull(case)
    c = _hullsim_model(hull, CASES[case]["heading"])
    th0 = _theta0(case, hull)
    s0 = c.initial_state(th0, static_balance(hull, th0))
    out, status = c.integrate(s0, DURATION, dt)
    assert status == coupled.OK
    return out


@cache
def independent_run(case, rtol=1e-10, atol=1e-12):
    """The re-implementation integrated by DOP853, sampled at hullsim's output times."""
    hull = _hull(case)
    model = Model(hull, BeamWave(H_WAVE, T_WAVE, CASES[case]["heading"], hull.g))
    th0 = _theta0(case, hull)
    s0 = model.initial_state(th0, static_balance(hull, th0))
    t_eval = hullsim_run(case, DT)[:, coupled.C_T]
    sol = solve_ivp(
        model.rhs, (0.0, DURATION), s0, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol
    )
    assert sol.success
    rel = [model.relative_roll(t, y, th) for t, y, th in zip(sol.t, sol.y[0], sol.y[2])]
    return np.vstack([sol.y[:3], rel])


def _series(out, every=1):
    """sway, heave, absolute roll, relative roll of a hullsim output, every ``every`` rows."""
    cols = [coupled.C_Y, coupled.C_Z, coupled.C_TH, coupled.C_REL]
    return out[::every, cols].T


NAMES = ("sway y (m)", "heave z (m)", "roll theta_a (rad)", "relative roll (rad)")


def _maxdiff(a, b):
    return np.abs(a - b).max(axis=1)


def _report(label, d):
    print(label + ": " + ", ".join(f"{n} {x:.2e}" for n, x in zip(NAMES, d)))


# ----------------------------------------------------------------------------- tests


@pytest.mark.parametrize("heading", [90.0, 270.0])
def test_wave_formulas_match_hullsim(heading):
    """My linear-theory wave equals hullsim.waves (signs, phases, labels) to 1e-12."""
    g = waves.G_STANDARD
    mine = BeamWave(H_WAVE, T_WAVE, heading, g)
    ref = waves.regular(H_WAVE, T_WAVE, heading)
    cols = {
        "eta": waves.ETA,
        "uy": waves.UY,
        "uz": waves.UZ,
        "ay": waves.AY,
        "az": waves.AZ,
        "ay1": waves.AY1,
        "az1": waves.AZ1,
        "ay2": waves.AY2,
        "az2": waves.AZ2,
    }
    for y, t in [(0.0, 0.0), (1.3, 0.7), (-7.9, 3.1), (40.0, 12.345), (-0.4, 27.0)]:
        kin = ref.kinematics(0.0, y, t)[0]
        q = mine.surface(y, t)
        for key, col in cols.items():
            assert q[key] == pytest.approx(kin[col], abs=1e-12), (key, y, t)
        rf = ref.roll_field(0.0, y, t)[0]
        phi, phi1, phi2, ge = mine.field(y, t)
        assert phi == pytest.approx(rf[waves.PHI], abs=1e-12)
        assert phi1 == pytest.approx(rf[waves.PHI1], abs=1e-12)
        assert phi2 == pytest.approx(rf[waves.PHI2], abs=1e-12)
        assert ge == pytest.approx(rf[waves.GE], abs=1e-12)
        xi = ref.displacement(0.0, y, t)[0, 1]
        assert mine.displacement(y, t) == pytest.approx(xi, abs=1e-12)
        assert mine.label(y, t) == pytest.approx(ref.labels(0.0, y, t)[0, 1], abs=1e-12)
        assert mine.label(y, t) + mine.displacement(mine.label(y, t), t) == pytest.approx(
            y, abs=1e-12
        )
    # the crest passes y = 0 at t = 0 and travels towards sin(heading) * y
    assert mine.surface(0.0, 0.0)["eta"] == pytest.approx(0.5 * H_WAVE)
    dy = 0.25 * 2 * math.pi / mine.k  # a quarter wavelength on
    assert mine.surface(math.copysign(dy, mine.s), 0.25 * T_WAVE)["eta"] == pytest.approx(
        0.5 * H_WAVE
    )


@pytest.mark.parametrize("case", list(CASES))
def test_initial_state_and_rhs_match(case):
    """Same initial state; same accelerations and buoyancy at states off the trajectory."""
    hull = _hull(case)
    c = _hullsim_model(hull, CASES[case]["heading"])
    model = Model(hull, BeamWave(H_WAVE, T_WAVE, CASES[case]["heading"], hull.g))
    th0 = _theta0(case, hull)
    v0 = static_balance(hull, th0)
    np.testing.assert_allclose(
        model.initial_state(th0, v0), c.initial_state(th0, v0), rtol=0, atol=1e-12
    )
    rng = np.random.default_rng(7)
    for _ in range(20):
        t = rng.uniform(0.0, DURATION)
        st = np.array(
            [
                rng.uniform(-3, 3),
                rng.uniform(-2.5, 0.0),
                th0 + rng.uniform(-0.5, 0.5),
                rng.uniform(-1, 1),
                rng.uniform(-1, 1),
                rng.uniform(-0.3, 0.3),
            ]
        )
        acc, _, f = c.rhs(t, st)
        mine = model.rhs(t, st)
        fmine = model.hydrostatic(t, st[0], st[1], st[2])
        scale = hull.mass * hull.g
        np.testing.assert_allclose(np.array(fmine) / scale, np.array(f) / scale, atol=1e-12)
        np.testing.assert_allclose(mine[3:], acc, rtol=0, atol=1e-11)
        np.testing.assert_array_equal(mine[:3], st[3:])


@pytest.mark.parametrize("case", list(CASES))
def test_hullsim_rk4_converges(case):
    """hullsim's RK4 at dt, dt/2, dt/4: the differences shrink ~16x (~8x across the kinks of
    the clip when the deck edge goes under, biased case), and are below 1e-8 at dt/2."""
    a = _series(hullsim_run(case, DT))
    b = _series(hullsim_run(case, DT / 2), 2)
    c = _series(hullsim_run(case, DT / 4), 4)
    d1, d2 = _maxdiff(a, b), _maxdiff(b, c)
    _report(f"{case} RK4 |dt - dt/2|", d1)
    _report(f"{case} RK4 |dt/2 - dt/4|", d2)
    ratio = d1 / d2
    print(f"{case} ratios", ratio)
    assert np.all(ratio > (12.0 if CASES[case]["tcg"] is None else 6.0))
    assert np.all(d2 < 1e-9)  # so hullsim at dt/4 is within ~1e-10 of its exact solution
    assert np.all(d1 < 1e-8)


@pytest.mark.parametrize("case", list(CASES))
def test_independent_model_agrees(case):
    """The shapely/DOP853 re-implementation and hullsim's RK4 (dt/4) agree over 5 wave periods.

    Measured (see the printout): DOP853 at rtol 1e-10 is itself within <= 7.3e-9 (heave,
    the largest) of the same integration at rtol 1e-13; hullsim at dt/4 is within ~1e-10
    of its limit (test_hullsim_rk4_converges).  So the agreement is asserted to 2e-8 (m and
    rad) at rtol 1e-10, and to 5e-10 at rtol 1e-13, where it is limited by hullsim's dt/4
    error and rounding.
    """
    ref = _series(hullsim_run(case, DT / 4), 4)
    loose = independent_run(case)
    tight = independent_run(case, 1e-13, 1e-15)
    d_loose, d_tight = _maxdiff(loose, ref), _maxdiff(tight, ref)
    _report(f"{case} mine(rtol 1e-10) - hullsim(dt/4)", d_loose)
    _report(f"{case} mine(rtol 1e-13) - hullsim(dt/4)", d_tight)
    _report(f"{case} mine(rtol 1e-10) - mine(rtol 1e-13)", _maxdiff(loose, tight))
    # the motion is not trivial: a sway orbit of ~A, heave of ~A about the balance, roll
    assert np.ptp(ref[0]) > 1.5 and np.ptp(ref[1]) > 1.5 and np.ptp(ref[3]) > 0.2
    assert np.all(d_loose < 2e-8)
    assert np.all(d_tight < 5e-10)
