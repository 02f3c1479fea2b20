"""Hydrostatics against exact results: wall-sided formula, circles, semicircle, symmetry."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import Polygon

from hullsim import geometry
from hullsim.hull import Hull
from hullsim.hydrostatics import gz_curve, pose, static_balance, upright


def make_hull(
    polys, *, draught=None, mass=None, kg, tcg=0.0, length=10.0, rho=1025.0, name="test"
) -> Hull:
    """A prismatic test hull of one station (weight = length)."""
    from hullsim.hull import _draught_for, _volume_below

    secs = geometry.prismatic(polys, length, 1, name)
    if draught is not None:
        mass = rho * _volume_below(secs, draught)
    else:
        draught = _draught_for(secs, mass / rho)
    return Hull(
        name=name,
        source=name,
        description="",
        sections=secs,
        mass=mass,
        draught=draught,
        kg=kg,
        tcg=tcg,
        gyradius=1.0,
        rho=rho,
    )


def box(B, D):
    return Polygon([(-B / 2, 0), (B / 2, 0), (B / 2, D), (-B / 2, D)])


@pytest.mark.parametrize(
    "B,T,D,KG",
    [(10.0, 5.0, 10.0, 3.5), (18.0, 3.0, 6.0, 5.5), (4.0, 1.0, 3.0, 1.8), (10.0, 5.0, 7.0, 4.5)],
)
def test_wall_sided_formula(B, T, D, KG):
    """GZ = sin(theta) (GM + BM tan^2(theta) / 2) until deck-edge immersion or bilge emergence."""
    hull = make_hull([box(B, D)], draught=T, kg=KG)
    up = upright(hull)
    BM = B**2 / (12 * T)
    GM = T / 2 + BM - KG
    assert up.bm == pytest.approx(BM, rel=1e-12)
    assert up.gm == pytest.approx(GM, rel=1e-12)
    # wall-sided while the waterline stays on both sides: tan(theta) < min(D - T, T) / (B/2)
    lim = math.atan(min(D - T, T) / (B / 2))
    th = np.linspace(-lim, lim, 41)[1:-1]
    curve = gz_curve(hull, th)
    exact = np.sin(th) * (GM + 0.5 * BM * np.tan(th) ** 2)
    np.testing.assert_allclose(curve.gz, exact, rtol=1e-9, atol=1e-12 * B)
    # the slave heave keeps the waterline on the centreline at the upright draught:
    # the centreline point at height T is on the surface, so v_s = (KG - T) cos(theta)
    np.testing.assert_allclose(curve.vs, (KG - T) * np.cos(th), rtol=0, atol=1e-12 * D)
    # and G rises cosinusoidally: heave = (KG - T)(cos(theta) - 1)
    np.testing.assert_allclose(curve.heave, (KG - T) * (np.cos(th) - 1.0), atol=1e-12 * D)
    # past deck-edge immersion the formula no longer holds
    past = gz_curve(hull, [1.3 * lim])
    exact_past = math.sin(1.3 * lim) * (GM + 0.5 * BM * math.tan(1.3 * lim) ** 2)
    assert abs(past.gz[0] - exact_past) > 1e-3 * abs(exact_past)


def _order(ns, errs) -> float:
    """Least-squares slope of log(error) against log(vertex count)."""
    return float(np.polyfit(np.log(ns), np.log(errs), 1)[0])


@pytest.mark.parametrize("offset", [0.0, 0.7])
def test_circle_converges_to_a_sin_theta(offset):
    """Full circle, G a distance a below the centre: GZ = a sin(theta), converging with vertices.

    The inscribed n-gon's error depends on how its vertices fall relative to the
    waterline, so it does not fall smoothly; its trend over n = 32 ... 512 is
    at least second order (the polygon's area error is O(1/n^2)).
    """
    r, a = 3.0, offset
    th = np.linspace(0.0, math.pi, 1001)  # dense, so the max is not aliased to the vertices
    ns = [32, 64, 128, 256, 512]
    errs = []
    for n in ns:
        poly = geometry.circle_polygon(r, (0.0, r), n)
        hull = make_hull([poly], draught=1.4 * r, kg=r - a)
        errs.append(np.abs(gz_curve(hull, th).gz - a * np.sin(th)).max())
    assert np.all(np.diff(errs) < 0), errs
    assert _order(ns, errs) < -2.0, errs
    assert errs[-1] < 1e-7 * r


def test_semicircle_with_freeboard():
    """Semicircle (deck at the diameter): GZ = a sin(theta) only while sin(theta) < f/r."""
    r, f, a = 5.0, 2.0, 1.0
    lim = math.asin(f / r)
    th_in = np.linspace(0.0, lim, 301)[1:-1]
    ns = [64, 128, 256, 512, 1024]
    errs = []
    for n in ns:
        ang = np.linspace(math.pi, 2 * math.pi, n + 1)
        poly = Polygon(np.column_stack([r * np.cos(ang), r + r * np.sin(ang)]))
        hull = make_hull([poly], draught=r - f, kg=r - a)
        errs.append(np.abs(gz_curve(hull, th_in).gz - a * np.sin(th_in)).max())
    assert np.all(np.diff(errs) < 0), errs
    assert _order(ns, errs) < -2.0, errs
    assert errs[-1] < 1e-8 * r
    # once the deck edge wets, the circular symmetry is lost
    th_out = 1.4 * lim
    assert abs(gz_curve(hull, [th_out]).gz[0] - a * math.sin(th_out)) > 1e-2


def test_bundled_semicircle_matches_its_description():
    import hullsim

    hull = hullsim.load_hull("semicircle")
    r, f = 5.0, 5.0 - hull.draught
    a = r - hull.kg
    th = np.linspace(0.0, 0.95 * math.asin(f / r), 8)
    # 64-gon: within the discretisation error measured above for n = 64
    np.testing.assert_allclose(gz_curve(hull, th).gz, a * np.sin(th), atol=2e-3)


@pytest.mark.parametrize(
    "name", ["box-2to1", "box-wide", "semicircle", "vee", "trawler", "wigley", "catamaran"]
)
def test_symmetric_hulls_are_odd(name):
    import hullsim

    hull = hullsim.load_hull(name)
    th = np.radians(np.arange(0.0, 180.0, 3.0))
    g_pos = gz_curve(hull, th).gz
    g_neg = gz_curve(hull, -th).gz
    np.testing.assert_allclose(g_neg, -g_pos, atol=1e-9 * np.abs(g_pos).max())


def test_tcg_bias_shifts_the_curve_by_tcg_cos_theta():
    """A TCG offset adds the cargo-bias lever -TCG cos(theta) with G to port heeling to port."""
    base = make_hull([box(10, 10)], draught=5.0, kg=3.5)
    biased = make_hull([box(10, 10)], draught=5.0, kg=3.5, tcg=-0.4)
    th = np.radians(np.arange(-40.0, 41.0, 5.0))
    # the lever of B about a G moved by tcg changes by -(-tcg cos(theta)) = tcg cos(theta)
    np.testing.assert_allclose(
        gz_curve(biased, th).gz, gz_curve(base, th).gz + (-0.4) * np.cos(th), atol=1e-9
    )
    # G to starboard (tcg < 0) heels the ship to positive (starboard-down) roll
    s = gz_curve(biased, th).summary
    assert s.equilibrium_angle > 0


def test_moment_scales_with_ge_and_balance_does_not_depend_on_it():
    """Eq. (10) has no g: v_s is the same at any g_e; the moment is m g_e G_z (eq. 30a)."""
    from scipy.optimize import brentq

    import hullsim

    hull = hullsim.load_hull("trawler")
    for th in np.radians([0.0, 12.0, 35.0, 70.0]):
        vs = static_balance(hull, th)
        for ge in (4.0, 9.80665, 13.5):
            v = brentq(
                lambda v, th=th, ge=ge: pose(hull, th, v, ge).buoyancy - hull.mass * ge,
                -hull.vmax,
                hull.vmax,
                xtol=1e-13,
            )
            assert v == pytest.approx(vs, abs=1e-9)
            p = pose(hull, th, vs, ge)
            p0 = pose(hull, th, vs, 9.80665)
            assert p.moment == pytest.approx(p0.moment * ge / 9.80665, rel=1e-12, abs=1e-6)
            assert p.buoyancy == pytest.approx(hull.mass * ge, rel=1e-12)


def test_upright_of_a_wigley_hull_against_its_formula():
    """Wigley: V = (4/9) L B T and A_wp = (2/3) L B; I_T = (2/105)... converge with stations."""
    import hullsim

    L, B, T = 100.0, 10.0, 6.25
    errs = []
    for n in (20, 40, 80):
        hull = hullsim.load_hull("wigley", stations=n)
        up = upright(hull)
        errs.append(
            (
                abs(up.waterplane_area / (2 / 3 * L * B) - 1),
                abs(up.bm / (L * B**3 * 8 / 105 / 12 / (4 / 9 * L * B * T) * 1.0) - 1),
            )
        )
    awp_err = [e[0] for e in errs]
    # midpoint rule along the length: second order
    assert awp_err[0] / awp_err[1] == pytest.approx(4.0, rel=0.05)
    assert awp_err[-1] < 1e-4
    # volume to the vertical discretisation (24 points)
    assert upright(hullsim.load_hull("wigley", stations=80)).volume == pytest.approx(
        4 / 9 * L * B * T, rel=5e-4
    )


def test_wind_lever_any_exponent():
    """l_w = lever cos^n(theta) (§2.6) is real for any n and reverses past 90°."""
    from hullsim.hull import WindLever

    w = WindLever(0.1, 1.5)
    th = np.radians(np.linspace(-180.0, 180.0, 73))
    lw = w(th)
    assert np.all(np.isfinite(lw))
    np.testing.assert_allclose(
        lw[np.abs(th) < math.pi / 2], 0.1 * np.cos(th[np.abs(th) < math.pi / 2]) ** 1.5
    )
    assert w(np.radians(120.0)) == pytest.approx(-0.1 * 0.5**1.5)
    h = 1e-6
    t = np.radians(np.array([-150.0, -30.0, 10.0, 70.0, 130.0]))
    np.testing.assert_allclose(w.derivative(t), (w(t + h) - w(t - h)) / (2 * h), rtol=1e-6)
    assert WindLever(0.2, 2.0)(0.3) == pytest.approx(0.2 * math.cos(0.3) ** 2)
