"""Waves: dispersion, orbits, headings, g_e normal to the surface, spectra, pulse (§2.3, §2.7)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hullsim import waves
from hullsim.errors import HullsimError

g = waves.G_STANDARD


def test_deep_dispersion_eq20():
    w = 2 * math.pi / 8.0
    assert waves.wavenumber(w) == pytest.approx(w * w / g, rel=1e-15)


@pytest.mark.parametrize("depth", [2.0, 10.0, 50.0, 500.0])
def test_finite_depth_dispersion(depth):
    w = 2 * math.pi / 9.0
    k = waves.wavenumber(w, depth)
    assert g * k * math.tanh(k * depth) == pytest.approx(w * w, rel=1e-13)


def test_shallow_limit_speed_sqrt_gd():
    d = 0.5
    w = 2 * math.pi / 60.0
    k = waves.wavenumber(w, d)
    assert w / k == pytest.approx(math.sqrt(g * d), rel=1e-4)


def test_height_is_crest_to_trough_and_crest_at_origin():
    wv = waves.regular(3.0, 7.0, 90.0)
    ts = np.linspace(0, 7.0, 2001)
    eta = np.array([wv.elevation(0.0, 0.0, t)[0] for t in ts])
    assert eta.max() - eta.min() == pytest.approx(3.0, rel=1e-6)
    assert eta[0] == pytest.approx(1.5, rel=1e-15)


@pytest.mark.parametrize("depth", [None, 8.0])
def test_orbit_amplitudes_and_derivatives(depth):
    """A_h = A w^2 coth(kd), A_v = A w^2 (§2.7); accelerations are the time derivatives."""
    wv = waves.regular(2.0, 6.0, 90.0, depth=depth)
    A, w, k = 1.0, 2 * math.pi / 6.0, wv.k[0]
    ts = np.linspace(0, 6.0, 4001)
    kin = np.vstack([wv.kinematics(0.0, 0.3, t) for t in ts])
    cth = 1.0 if depth is None else 1 / math.tanh(k * depth)
    assert np.abs(kin[:, waves.AY]).max() == pytest.approx(A * w * w * cth, rel=1e-5)
    assert np.abs(kin[:, waves.AZ]).max() == pytest.approx(A * w * w, rel=1e-5)
    assert wv.accel_amplitudes == pytest.approx((A * w * w * cth, A * w * w), rel=1e-14)
    # d/dt by central differences, each column from the one before
    h = 1e-4
    for t in (0.37, 2.9):
        kp, km = wv.kinematics(0.0, 0.3, t + h)[0], wv.kinematics(0.0, 0.3, t - h)[0]
        for col, dcol in [
            (waves.ETA, waves.UZ),
            (waves.UZ, waves.AZ),
            (waves.UY, waves.AY),
            (waves.AY, waves.AY1),
            (waves.AZ, waves.AZ1),
            (waves.AY1, waves.AY2),
            (waves.AZ1, waves.AZ2),
        ]:
            assert (kp[col] - km[col]) / (2 * h) == pytest.approx(
                wv.kinematics(0.0, 0.3, t)[0, dcol], rel=1e-6, abs=1e-9
            )
    # slope is d eta / dy
    t = 1.3
    dy = 1e-4
    num = (wv.elevation(0, 0.3 + dy, t) - wv.elevation(0, 0.3 - dy, t)) / (2 * dy)
    assert wv.slope(0, 0.3, t)[0] == pytest.approx(num[0], rel=1e-7)


@pytest.mark.parametrize("depth", [None, 12.0])
def test_ge_normal_to_surface_to_second_order(depth):
    """The angle between g_e and the surface normal is O((Ak)^2) (§2.3, §2.7)."""
    gaps = []
    for H in (0.2, 0.1):
        wv = waves.regular(H, 7.0, 90.0, depth=depth)
        ts = np.linspace(0, 7, 97)
        gap = 0.0
        for t in ts:
            rf = wv.roll_field(0.0, 0.0, t)[0]
            normal_angle = math.atan(wv.slope(0.0, 0.0, t)[0])
            gap = max(gap, abs(rf[waves.PHI] - normal_angle))
        gaps.append(gap)
    assert math.log2(gaps[0] / gaps[1]) == pytest.approx(2.0, abs=0.05)


def test_phi_derivatives_exact_and_linear():
    for lin in (False, True):
        wv = waves.regular(4.0, 6.0, 90.0, depth=20.0, linear=lin)
        h = 1e-4
        for t in (0.4, 3.3):
            f = [wv.roll_field(0.0, 0.0, t + s * h)[0] for s in (-1, 0, 1)]
            assert (f[2][0] - f[0][0]) / (2 * h) == pytest.approx(f[1][1], rel=1e-6)
            assert (f[2][1] - f[0][1]) / (2 * h) == pytest.approx(f[1][2], rel=1e-6)


def test_linear_ge_is_eq22_24():
    """Deep beam sea towards +y at y = 0: phi = Ak sin wt, g_e = g - w^2 A cos wt (22), (24).

    Our roll is right-handed about x; the paper's phi = -eta_z is the same angle
    measured the other way round, so here phi = +eta_y = Ak sin(wt).
    """
    wv = waves.regular(1.0, 8.0, 90.0, linear=True)
    A, w = 0.5, 2 * math.pi / 8
    k = w * w / g
    for t in np.linspace(0, 8, 17):
        rf = wv.roll_field(0.0, 0.0, t)[0]
        assert rf[waves.PHI] == pytest.approx(A * k * math.sin(w * t), abs=1e-15)
        assert rf[waves.PHI2] == pytest.approx(-A * k * w * w * math.sin(w * t), abs=1e-15)
        assert rf[waves.GE] == pytest.approx(g - w * w * A * math.cos(w * t), rel=1e-15)


def test_heading_270_mirrors_90_and_oblique_phase():
    a = waves.regular(2.0, 7.0, 90.0)
    b = waves.regular(2.0, 7.0, 270.0)
    for t in (0.3, 1.9):
        ka, kb = a.kinematics(0, 0, t)[0], b.kinematics(0, 0, t)[0]
        assert kb[waves.ETA] == pytest.approx(ka[waves.ETA])
        assert kb[waves.AY] == pytest.approx(-ka[waves.AY])
        assert kb[waves.SLOPE_Y] == pytest.approx(-ka[waves.SLOPE_Y])
        assert b.roll_field(0, 0, t)[0, 0] == pytest.approx(-a.roll_field(0, 0, t)[0, 0])
    assert not a.varies_along_x
    ob = waves.regular(2.0, 7.0, 60.0)
    assert ob.varies_along_x
    k = ob.k[0]
    x = np.array([-10.0, 0.0, 10.0])
    eta = ob.elevation(x, 0.0, 0.0)
    np.testing.assert_allclose(eta, np.cos(k * math.cos(math.radians(60)) * x), rtol=1e-12)
    # the transverse component of the horizontal acceleration is A_h sin(mu)
    ts = np.linspace(0, 7, 2001)
    ay = max(abs(ob.kinematics(0, 0, t)[0, waves.AY]) for t in ts)
    assert ay == pytest.approx(ob.accel_amplitudes[0] * math.sin(math.radians(60)), rel=1e-5)


def test_irregular_hs_seed_and_peak():
    s1 = waves.irregular(4.0, 10.0, seed=7)
    s2 = waves.irregular(4.0, 10.0, seed=7)
    s3 = waves.irregular(4.0, 10.0, seed=8)
    assert 4 * math.sqrt(0.5 * np.sum(s1.amp**2)) == pytest.approx(4.0, rel=1e-12)
    np.testing.assert_array_equal(s1.eps, s2.eps)
    assert not np.array_equal(s1.eps, s3.eps)
    assert s1.elevation(0, 0, 33.0)[0] == s2.elevation(0, 0, 33.0)[0]
    # the largest component sits at the peak period
    assert 2 * math.pi / s1.omega[np.argmax(s1.amp)] == pytest.approx(10.0, rel=0.03)
    # the record's variance is m0 = (Hs/4)^2 (long record, many components)
    ts = np.arange(0, 4000.0, 0.5)
    x = np.zeros_like(ts)
    out = np.empty((1, waves.NKIN))
    arr = s1.arrays
    eta = np.empty_like(ts)
    for i, t in enumerate(ts):
        waves.kinematics(*arr, x[:1], x[:1], t, out)
        eta[i] = out[0, 0]
    assert eta.var() == pytest.approx(1.0, rel=0.05)
    pm = waves.spectrum(np.linspace(0.2, 3, 5), 3.0, 9.0, "pm")
    assert np.all(pm > 0)
    with pytest.raises(HullsimError):
        waves.spectrum(np.array([1.0]), 3.0, 9.0, "bretschneider")
    with pytest.raises(HullsimError):
        waves.irregular(4.0, 10.0, seed=None)


def test_pulse_taper():
    T = 6.0
    p = waves.pulse(2.0, T, 5)
    r = waves.regular(2.0, T)
    assert p.elevation(0, 0, -0.5)[0] == 0.0
    assert p.elevation(0, 0, 5 * T + 0.1)[0] == 0.0
    for t in (1.3 * T, 2.5 * T, 3.9 * T):
        assert p.elevation(0, 0, t)[0] == pytest.approx(r.elevation(0, 0, t)[0], rel=1e-14)
    assert abs(p.elevation(0, 0, 0.25 * T)[0]) < 0.5
    h = 1e-4
    for t in (0.37 * T, 4.6 * T):
        k0 = p.kinematics(0, 0, t)[0]
        kp, km = p.kinematics(0, 0, t + h)[0], p.kinematics(0, 0, t - h)[0]
        for col, dcol in [
            (waves.ETA, waves.UZ),
            (waves.UY, waves.AY),
            (waves.AY, waves.AY1),
            (waves.AY1, waves.AY2),
            (waves.AZ1, waves.AZ2),
        ]:
            assert (kp[col] - km[col]) / (2 * h) == pytest.approx(k0[dcol], rel=1e-5, abs=1e-8)


def test_container_is_vertical_only():
    c = waves.container(1.0, 5.0)
    w = 2 * math.pi / 5
    for t in (0.0, 1.1, 2.2):
        k = c.kinematics([0.0, 30.0], [0.0, -7.0], t)
        np.testing.assert_allclose(k[:, waves.AZ], -0.5 * w * w * math.cos(w * t), rtol=1e-14)
        assert np.all(k[:, [waves.AY, waves.SLOPE_Y, waves.UY]] == 0.0)
        rf = c.roll_field(0, 0, t)[0]
        assert rf[waves.PHI] == 0.0
        assert rf[waves.GE] == pytest.approx(g - 0.5 * w * w * math.cos(w * t))


def test_bad_inputs():
    with pytest.raises(HullsimError):
        waves.regular(-1.0, 5.0)
    with pytest.raises(HullsimError):
        waves.regular(1.0, 0.0)
    with pytest.raises(HullsimError):
        waves.regular(1.0, 5.0, depth=-3)
    with pytest.raises(HullsimError):
        waves.pulse(1.0, 5.0, 0)
    assert waves.regular(0.0, 5.0).is_calm


@pytest.mark.parametrize(
    "wave",
    [
        waves.regular(3.0, 8.0, 90.0),
        waves.regular(3.0, 8.0, 60.0, depth=15.0),
        waves.irregular(4.0, 9.0, 7, "jonswap", 270.0),
    ],
    ids=["deep beam", "shallow oblique", "irregular"],
)
def test_labels_invert_the_particle_orbit(wave):
    """labels((a_x, a_y + xi_y(a, t)), t) = a: across the hull the particle now at p is
    found to rounding, along it the label is p's own x (a station does not surge), and
    the particle's horizontal velocity is the time derivative of its displacement."""
    rng = np.random.default_rng(5)
    a = rng.uniform(-30, 30, (50, 2))
    for t in (0.0, 3.3, 17.1):
        p = a.copy()
        p[:, 1] += wave.displacement(a[:, 0], a[:, 1], t)[:, 1]
        np.testing.assert_allclose(wave.labels(p[:, 0], p[:, 1], t), a, rtol=0, atol=1e-10)
        h = 1e-4
        dxi = (
            wave.displacement(a[:, 0], a[:, 1], t + h) - wave.displacement(a[:, 0], a[:, 1], t - h)
        ) / (2 * h)
        uy = wave.kinematics(a[:, 0], a[:, 1], t)[:, waves.UY]
        np.testing.assert_allclose(dxi[:, 1], uy, rtol=0, atol=1e-6 * max(1.0, np.abs(uy).max()))


def test_waves_steeper_than_breaking_are_refused():
    """H/lambda above Miche's 0.142 tanh(kd) is no wave: a one-line user error."""
    lam = 9.80665 * 8.0**2 / (2 * math.pi)
    waves.regular(0.14 * lam, 8.0)  # just below the limit: a wave
    with pytest.raises(HullsimError, match="steeper than breaking"):
        waves.regular(0.145 * lam, 8.0)
    with pytest.raises(HullsimError, match="steeper than breaking"):
        waves.pulse(0.145 * lam, 8.0, 6)
    # on finite depth the limit falls with tanh(kd)
    k = waves.wavenumber(2 * math.pi / 8.0, 10.0)
    h_lim = 0.142 * math.tanh(k * 10.0) * 2 * math.pi / k
    waves.regular(0.99 * h_lim, 8.0, depth=10.0)
    with pytest.raises(HullsimError, match="steeper than breaking"):
        waves.regular(1.01 * h_lim, 8.0, depth=10.0)
    with pytest.raises(HullsimError, match="Hs over the peak wavelength"):
        waves.irregular(0.2 * lam, 8.0, 1)
