"""The independent exact Froude-Krylov reference (tests/fk_reference.py) checked itself.

Against exact results: Archimedes in calm water, the clip kernel's answer for a uniform
pressure gradient, the closed form of a box in a small deep-water beam wave, the project's
linear Froude-Krylov excitation (checked against capytaine) in the small-amplitude limit,
p = 0 on the surface with Wheeler stretching, and the coupled model's loads in calm water
(the pose and moment conventions).
"""

from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace

import fk_reference as fr
import numpy as np
import pytest
from shapely.geometry import Point, Polygon, box

import hullsim
from hullsim import waves
from hullsim.core.clip import SY, SZ, clip_sections
from hullsim.core.clip import A as CA
from hullsim.excitation import excitation
from hullsim.models import coupled

RHO, G = 1025.0, waves.G_STANDARD


def _close(got, want, tol):
    """|got - want| <= tol, componentwise (tol an array: one per component)."""
    err = np.abs(np.asarray(got) - np.asarray(want))
    assert np.all(err <= tol), f"error {err} above {tol} (got {got}, want {want})"


def _calm_expected(section, g_body, pose):
    """rho g A upward through the centroid of the wetted area (shapely's clip), about G."""
    earth = fr.to_earth(section, g_body, pose)
    ylo, zlo, yhi, _ = earth.bounds
    wet = earth.intersection(box(ylo - 1.0, zlo - 1.0, yhi + 1.0, 0.0))
    f = RHO * G * wet.area
    return np.array([0.0, f, f * (wet.centroid.x - pose[0])]), f


SECTIONS = {
    "box": (box(-5.0, 0.0, 5.0, 8.0), (0.0, 3.0), (0.0, -1.0, 0.0)),
    "heeled box": (box(-5.0, 0.0, 5.0, 8.0), (0.3, 3.0), (0.4, -1.2, math.radians(25.0))),
    # a 256-gon circle of radius 3 about (0, 3), heeled about an off-centre G
    "circle": (Point(0.0, 3.0).buffer(3.0, 64), (0.5, 2.0), (0.2, -0.5, math.radians(-40.0))),
    "triangle": (Polygon([(0, 0), (4, 6), (-4, 6)]), (0.0, 4.0), (-0.3, 0.5, math.radians(15))),
}


@pytest.mark.parametrize("contour", ["hull", "closed"])
@pytest.mark.parametrize("name", list(SECTIONS))
def test_calm_water_is_archimedes(name, contour):
    """Calm water: the force is rho g A upward through the wetted area's centroid; the
    divergence theorem makes the Gauss sum exact for the linear pressure -rho g z: to 1e-12
    of rho g A (and rho g A times the section's size for the moment)."""
    section, g_body, pose = SECTIONS[name]
    got = fr.section_loads(section, 0.0, 0.0, waves.calm(), pose, g_body, RHO, G, contour=contour)
    want, f = _calm_expected(section, g_body, pose)
    size = math.sqrt(section.area)
    assert f > 0
    _close(got, want, 1e-12 * f * np.array([1, 1, size]))


def test_uniform_gradient_matches_the_clip_kernel():
    """A single linear pressure field p = rho g_e (h - n.(p - G)) over the water half-plane
    n.(p - G) < h: force rho g_e A n and moment rho g_e (S_y n_z - S_z n_y) about G, with
    A, S from hullsim's compiled clip (Sutherland-Hodgman), to 1e-12.  The half-plane's
    line is the 'surface' of the reference's crossing code."""
    hull = hullsim.load_hull("trawler")
    sec = hull.sections
    i = sec.n_stations // 2
    gy, gz = hull.tcg, hull.kg
    ge, th, h = 9.3, math.radians(30.0), 0.4
    ny, nz = math.sin(th), math.cos(th)
    out = np.zeros((sec.n_stations, 6))
    ns = sec.n_stations
    clip_sections(
        sec.verts, sec.ring_ptr, sec.ring_station, gy, gz,
        np.full(ns, ny), np.full(ns, nz), np.full(ns, h), out,
    )  # fmt: skip
    a, sy, sz = out[i, CA], out[i, SY], out[i, SZ]
    assert a > 0

    # the line ny (y - gy) + nz (z - gz) = h as z(y), body frame (pose: G at G, no roll)
    def line(y):
        return gz + (h - ny * (np.asarray(y) - gy)) / nz

    segs = fr.hull_wetted_segments(sec.polygons[i], line, math.inf)

    def p(y, z):
        return RHO * ge * (h - ny * (y - gy) - nz * (z - gz))

    got = fr.integrate_pressure(segs, p, 1.0, (gy, gz))
    f = RHO * ge * a
    want = np.array([f * ny, f * nz, RHO * ge * (sy * nz - sz * ny)])
    _close(got, want, 1e-12 * f * np.array([1, 1, hull.beam]))


def _odd_part(section, g_body, pose, wave, t, about, scale=1e-4):
    """(F(a) - F(-a)) / 2 per unit of the wave's amplitude: the first-order loads."""
    v = []
    for sgn in (1.0, -1.0):
        wv = dataclasses.replace(wave, amp=wave.amp * sgn * scale)
        v.append(fr.section_loads(section, 0.0, t, wv, pose, g_body, RHO, G, about=about))
    return 0.5 * (v[0] - v[1]) / scale


@pytest.mark.parametrize("kb", [0.3, 1.2])
def test_box_small_wave_closed_form(kb):
    """Restrained upright box (half-beam b, draught T) in a deep beam sea eta = a cos(ky -
    omega t): per unit length, to first order in a,

        F_z = rho g a e^{-kT} (2 sin kb / k) cos(omega t)        (the bottom)
        F_y = -rho g a (1 - e^{-kT}) / k  2 sin kb  sin(omega t)   (the sides)
        M   = rho g a sin(omega t) [2 e^{-kT} (sin kb / k^2 - b cos kb / k)
              + 2 sin kb (e^{-kT} (T / k + 1 / k^2) - 1 / k^2)]   (about the waterline
                                                                    centre)

    (the mean contour's integral of rho g a e^{kz} cos chi; the extra wetted strip and the
    stretching are second order).  At kb -> 0 the moment tends to rho g a k (2 b^3 / 3 - b
    T^2) sin(omega t): the wave slope times rho g (I_wp - A T / 2).  Odd part of +-1e-4 a:
    the third order is (k a)^2 ~ 1e-9 smaller; to 1e-8 of each amplitude (reached ~6e-11, the
    rounding of the odd part beside the static buoyancy)."""
    b, T = 5.0, 3.0
    k = kb / b
    wave = waves.regular(0.5, 2.0 * math.pi / math.sqrt(G * k), 90.0)
    a = float(wave.amp[0])
    k = float(wave.k[0])
    w = float(wave.omega[0])
    section = box(-b, 0.0, b, 2.0 * T)
    g_body, pose = (0.0, T), (0.0, 0.0, 0.0)  # G on the waterline at the earth origin
    e = math.exp(-k * T)
    amp_z = RHO * G * a * e * 2.0 * math.sin(k * b) / k
    amp_y = -RHO * G * a * (1.0 - e) / k * 2.0 * math.sin(k * b)
    amp_m = (
        RHO
        * G
        * a
        * (
            2.0 * e * (math.sin(k * b) / k**2 - b * math.cos(k * b) / k)
            + 2.0 * math.sin(k * b) * (e * (T / k + 1.0 / k**2) - 1.0 / k**2)
        )
    )
    for frac in (0.13, 0.61):
        t = frac * 2.0 * math.pi / w
        got = _odd_part(section, g_body, pose, wave, t, (0.0, 0.0))
        want = np.array([amp_y * math.sin(w * t), amp_z * math.cos(w * t), amp_m * math.sin(w * t)])
        scale = np.array([abs(amp_y), abs(amp_z), abs(amp_m)])
        _close(got, want, 1e-8 * scale)


CASES = [
    ("box-2to1", 6.0, 90.0, None, 0.0),
    ("box-2to1", 12.0, 90.0, None, 0.0),
    ("box-2to1", 8.0, 135.0, 30.0, 0.0),  # oblique, finite depth
    ("trawler", 5.0, 90.0, None, 0.0),
    ("trawler", 10.0, 270.0, None, 0.0),
    ("trawler", 7.0, 60.0, 20.0, 0.0),
    ("trawler", 7.0, 150.0, None, 4.0),  # under way: met at the encounter frequency
]


@pytest.mark.parametrize(("name", "period", "heading", "depth", "speed"), CASES)
def test_small_amplitude_limit_is_the_linear_excitation(name, period, heading, depth, speed):
    """Small amplitude: the reference's first-order (F_y, F_z, M about the waterline centre)
    equal hullsim.excitation's 'exact' linear Froude-Krylov parts (checked against
    capytaine), relative to the largest component, to 1e-8 (reached: ~1e-10; the limit is
    the rounding of the +-1e-4 a odd part beside the static buoyancy, ~4e5 times larger)."""
    hull = hullsim.load_hull(name)
    wave = waves.regular(0.5, period, heading, depth, speed=speed)
    want = excitation(hull, wave).parts["exact"]
    got = fr.first_order_amplitudes(hull, wave)
    assert np.abs(got - want).max() <= 1e-8 * np.abs(want).max()


def test_linear_extension_has_the_same_first_order():
    """The 'linear' extension (no stretching, F extrapolated above z = 0) differs from
    Wheeler at second order only: the same first-order loads to 1e-8, and a different
    finite-amplitude heave force (by more than 1e-4 of rho g V at H/lambda = 1/20)."""
    hull = hullsim.load_hull("trawler")
    wave = waves.regular(0.5, 6.0, 90.0)
    q_w = fr.first_order_amplitudes(hull, wave)
    q_l = fr.first_order_amplitudes(hull, wave, stretching="linear")
    assert np.abs(q_w - q_l).max() <= 1e-8 * np.abs(q_w).max()
    lam = 2.0 * math.pi / float(wave.k[0])
    steep = waves.regular(lam / 20.0, 6.0, 90.0)
    pose = fr.upright_pose(hull)
    f_w = fr.hull_loads(hull, steep, 0.3, pose).vector
    f_l = fr.hull_loads(hull, steep, 0.3, pose, stretching="linear").vector
    assert abs(f_w[1] - f_l[1]) > 1e-4 * RHO * G * hull.volume


def test_wheeler_pressure_vanishes_on_the_surface():
    """With Wheeler stretching p = 0 at z = eta (z' = 0, F = 1), sampled over an irregular
    sea on finite depth and a steep regular wave on deep water: to 1e-12 of rho g Hs;
    with the linear extension it does not vanish (second order)."""
    irr = waves.irregular(4.0, 9.0, seed=3, heading_deg=120.0, depth=40.0, n_components=40)
    reg = waves.regular(6.0, 8.0, 90.0)
    y = np.linspace(-20.0, 20.0, 101)
    for wave in (irr, reg):
        w = fr.wave_arrays(wave)
        for x, t in ((0.0, 0.0), (13.0, 4.7)):
            eta = fr.elevation(w, x, y, t)
            assert np.abs(eta).max() > 0.5
            p = fr.pressure(w, x, y, eta, t, RHO, G)
            assert np.abs(p).max() <= 1e-12 * RHO * G * 4.0
    w = fr.wave_arrays(reg)
    p_lin = fr.pressure(w, 0.0, y, fr.elevation(w, 0.0, y, 0.0), 0.0, RHO, G, "linear")
    assert np.abs(p_lin).max() > 1e-3 * RHO * G * 3.0


def test_closed_contour_agrees_at_finite_amplitude():
    """Finite amplitude (H/lambda = 1/20, heeled 20 deg, heaved, oblique, finite depth): the
    whole boundary of the shapely wetted region under the surface polyline gives the loads
    of the hull's exactly cut edges, to the polyline's chord error (4001 points across
    ~8 m: (k dy)^2 a / 8 ~ 1e-10 m of surface; reached ~1e-9 of rho g V), asserted to 1e-8
    of rho g V (V B for the moment)."""
    hull = hullsim.load_hull("trawler")
    T = 6.0
    k = waves.wavenumber(2.0 * math.pi / T, 25.0)
    wave = waves.regular(2.0 * math.pi / k / 20.0, T, 120.0, 25.0)
    y0, z0, _ = fr.upright_pose(hull)
    pose = (y0 + 0.3, z0 - 0.2, math.radians(20.0))
    a = fr.hull_loads(hull, wave, 1.1, pose)
    b = fr.hull_loads(hull, wave, 1.1, pose, contour="closed")
    scale = RHO * G * hull.volume
    _close(b.vector, a.vector, 1e-8 * scale * np.array([1, 1, 7]))
    assert abs(a.vector[0]) > 1e-3 * scale  # a real sway force at this pose


def test_moment_points():
    """The moment about another point (and the body origin) from the force and the moment
    about G equals the one integrated about that point directly, to 1e-12."""
    hull = hullsim.load_hull("trawler")
    wave = waves.regular(1.0, 6.0, 100.0)
    pose = (0.2, -0.1, 0.3)
    lg = fr.hull_loads(hull, wave, 0.7, pose)
    o = fr.body_origin(hull, pose)
    lo = fr.hull_loads(hull, wave, 0.7, pose, about=o)
    scale = RHO * G * hull.volume * hull.beam
    assert abs(fr.moment_about(lg, o) - lo.moment) <= 1e-12 * scale
    np.testing.assert_allclose(lo.force, lg.force, rtol=1e-14)
    # the body origin is where the baseline centre went
    c, s = math.cos(0.3), math.sin(0.3)
    assert o == pytest.approx((0.2 - c * hull.tcg + s * hull.kg, -0.1 - s * hull.tcg - c * hull.kg))


@pytest.mark.parametrize("name", ["trawler", "catamaran"])
def test_conventions_are_the_coupled_models_in_calm_water(name):
    """In calm water the pressure is hydrostatic and the coupled model's clip is exact: its
    (F_y, F_z, M about G) at the state (y_G, z_G, theta_a) equal the reference's at the same
    pose, heeled and heaved, G off the centreline, to 1e-12 of rho g V (V B for the moment)
    (the pose and moment conventions are the same); compare_fk reports that as its error."""
    hull = hullsim.load_hull(name, tcg=0.15)
    zero = SimpleNamespace(a22=0.0, a33=0.0, a44=0.0, b22=0.0, b33=0.0, b44=0.0)
    calm = waves.calm()
    model = coupled.Coupled(coupled.params_for(hull, zero), calm)

    def model_loads(t, y_g, z_g, theta):
        return model.rhs(t, np.array([y_g, z_g, theta, 0.0, 0.0, 0.0]))[2]

    y0, z0, _ = fr.upright_pose(hull)
    cases = [fr.Case(y0, z0, 0.0, 0.0), fr.Case(y0 + 1.0, z0 - 0.5, math.radians(35.0), 2.0)]
    res = fr.compare_fk(model_loads, hull, calm, cases)
    assert res["max_error"].max() <= 1e-12
    assert res["reference"][1, 0] == pytest.approx(0.0, abs=1e-9 * res["reference"][1, 1])
    assert abs(res["reference"][1, 2]) > 1e-3 * RHO * G * hull.volume  # a righting moment


def _grad_p_deep(w, x, t, y, z):
    """Gradient of the deep-water Wheeler pressure, written out: with z' = z - eta,
    p / (rho g) = sum a e^{k z'} cos chi - z, so d/dz = sum a k e^{k z'} cos chi - 1 and
    d/dy = sum a e^{k z'} (-k eta_y cos chi - k_y sin chi), eta_y = -sum a k_y sin chi."""
    chi = w.kx * x + w.ky * y[:, None] - w.omega_e * t + w.eps
    c, s = np.cos(chi), np.sin(chi)
    eta = c @ w.a
    eta_y = -(s * w.ky) @ w.a
    e = np.exp(w.k * (z - eta)[:, None])
    pz = (e * c * w.k) @ w.a - 1.0
    py = (e * (-w.k * eta_y[:, None] * c - w.ky * s)) @ w.a
    return RHO * G * py, RHO * G * pz


def _area_loads(region, grad, about, n=8):
    """-int grad p dA and -int (r x grad p) dA over the region: constrained Delaunay
    triangles (shapely), each mapped from the square by Duffy's collapse, n x n
    Gauss-Legendre."""
    import shapely

    tris = shapely.get_parts(shapely.constrained_delaunay_triangles(region))
    v = np.array([np.asarray(tr.exterior.coords)[:3] for tr in tris])  # (Nt, 3, 2)
    xg, wg = np.polynomial.legendre.leggauss(n)
    u, wu = 0.5 * (xg + 1.0), 0.5 * wg
    U, V = np.meshgrid(u, u, indexing="ij")
    W = np.outer(wu, wu) * (1.0 - U)  # the Jacobian of (u, v) -> (u, (1 - u) v)
    a, b = U.ravel(), ((1.0 - U) * V).ravel()
    p = v[:, 0, None, :] + a[None, :, None] * (v[:, 1] - v[:, 0])[:, None, :]
    p = p + b[None, :, None] * (v[:, 2] - v[:, 0])[:, None, :]
    d1, d2 = v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]
    jac = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    y, z = p[..., 0].ravel(), p[..., 1].ravel()
    gy, gz = grad(y, z)
    wt = (jac[:, None] * W.ravel()[None, :]).ravel()
    return -np.array(
        [
            (wt * gy).sum(),
            (wt * gz).sum(),
            (wt * ((y - about[0]) * gz - (z - about[1]) * gy)).sum(),
        ]
    )


def test_finite_amplitude_contour_equals_the_area_integral():
    """At finite amplitude (H/lambda = 1/20, oblique deep sea, the trawler heeled 20 deg,
    swayed and heaved so that the deck edge is wet), the reference's contour integral over
    the hull's wetted edges equals the divergence theorem's area integral of the gradient of
    the written-out Wheeler pressure over the shapely wetted region (p = 0 on the surface):
    to 1e-8 of rho g A (A B for the moment): reached ~1e-9, the chord error of the
    8001-point surface polyline."""
    hull = hullsim.load_hull("trawler")
    i = hull.sections.n_stations // 2
    section, x = hull.sections.polygons[i], float(hull.sections.x[i])
    wave = waves.regular(2.0 * math.pi / waves.wavenumber(2.0 * math.pi / 6.0) / 20.0, 6.0, 110.0)
    w = fr.wave_arrays(wave)
    y0, z0, _ = fr.upright_pose(hull)
    pose = (y0 + 0.5, z0 - 0.6, math.radians(20.0))
    gb = (hull.tcg, hull.kg)
    for t in (0.4, 2.9):
        got = fr.section_loads(section, x, t, w, pose, gb, RHO, G)
        region = fr.wetted_region(fr.to_earth(section, gb, pose), w, x, t, n_surface=8001)
        want = _area_loads(region, lambda y, z, t=t: _grad_p_deep(w, x, t, y, z), pose[:2])
        f = RHO * G * region.area
        _close(got, want, 1e-8 * f * np.array([1, 1, hull.beam]))
        assert abs(got[0]) > 1e-3 * f  # a real sway force


FK_SEAS: dict[str, tuple[str, dict]] = {
    "box-beam": ("box-2to1", dict(height=2.5, period=5.66, heading_deg=90.0)),
    "trawler-oblique-shallow": (
        "trawler",
        dict(height=1.2, period=3.9, heading_deg=120.0, depth=20.0),
    ),
    "trawler-bow-under-way": (
        "trawler",
        dict(height=1.2, period=3.9, heading_deg=150.0, speed=4.0),
    ),
}


@pytest.mark.parametrize("case", list(FK_SEAS))
def test_fk_kernel_converges_to_the_reference_at_finite_amplitude(case):
    """The compiled ``fk`` station force (hullsim.core.fk through the coupled model's rhs)
    against this independent reference at H/lambda = 1/20, upright, heeled 20 deg, heaved
    T/4 and swayed B/4 at four times of the encounter period (beam, oblique in 20 m of
    water, bow seas under way): the difference falls with the kernel's quadrature (Gauss
    points per wetted piece, points of the surface polyline, the rest's nodes per panel
    and panels per wavelength, panels ending at every vertex) to rounding.  Measured, of
    rho g V (V B for the moment): box 3.4e-5, 4.9e-10, 9.1e-12, 5.8e-13; trawler oblique
    in shallow water 3.7e-5, 1.2e-9, 5.5e-12, 2.0e-13; under way 7.4e-6, 1.3e-10, 4.3e-13,
    2.5e-14.  The default (the first level) is the model's; its error is stated."""
    from hullsim.models.fk import fk_station_force

    name, sea = FK_SEAS[case][0], dict(FK_SEAS[case][1])
    hull = hullsim.load_hull(name)
    wave = waves.regular(sea.pop("height"), sea.pop("period"), **sea)
    zero = SimpleNamespace(a22=0.0, a33=0.0, a44=0.0, b22=0.0, b33=0.0, b44=0.0)
    params = coupled.params_for(hull, zero)
    errors = []
    levels = ((2, 9, 2, 6.0, 10.0), (4, 33, 4, 24.0, 0.0), (8, 129, 6, 96.0, 0.0))
    for ng, npl, nr, ppw, corner in levels + ((16, 257, 8, 384.0, 0.0),):
        fk = fk_station_force(
            params,
            wave,
            edge_points=ng,
            surface_points=npl,
            rest_points=nr,
            panels_per_wavelength=ppw,
            corner_deg=corner,
        )
        model = coupled.Coupled(params, wave, fk)

        def loads(t, y_g, z_g, theta, model=model):
            return model.rhs(t, np.array([y_g, z_g, theta, 0.0, 0.0, 0.0]))[2]

        errors.append(float(fr.compare_fk(loads, hull, wave)["max_error"].max()))
    print(case, errors)
    assert errors[0] < 1e-3  # the default quadrature
    assert errors[2] < 1e-10 and errors[3] < 1e-11  # to rounding
    assert errors[1] < errors[0]
