"""The compiled clip kernel against shapely, the reference, on random polygons and poses."""

from __future__ import annotations

import math

import numpy as np
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, MultiPolygon, Polygon

from hullsim import geometry
from hullsim.core import clip


def _star_polygon(radii, angles, cy=0.0, cz=0.0) -> Polygon:
    """A simple (possibly very non-convex) star-shaped polygon about (cy, cz)."""
    a = np.sort(np.asarray(angles))
    r = np.asarray(radii)
    return Polygon(np.column_stack([cy + r * np.cos(a), cz + r * np.sin(a)]))


polygons = (
    st.integers(3, 24)
    .flatmap(
        lambda n: st.tuples(
            st.lists(st.floats(0.2, 5.0), min_size=n, max_size=n),
            st.lists(st.floats(0.0, 2 * math.pi - 1e-3), min_size=n, max_size=n, unique=True),
            st.floats(-3, 3),
            st.floats(-3, 3),
        )
    )
    .map(lambda t: _star_polygon(*t))
    .filter(lambda p: p.is_valid and p.area > 1e-3)
)


def _reference(poly, gy, gz, ny, nz, h):
    """Shapely: area, first moments about G and chord of the water half-plane."""
    big = 1e3
    t = np.array([nz, -ny])
    n = np.array([ny, nz])
    foot = np.array([gy, gz]) + h * n
    water = Polygon(
        [foot + big * t, foot - big * t, foot - big * t - big * n, foot + big * t - big * n]
    )
    wet = poly.intersection(water)
    A = wet.area
    if A > 0:
        c = wet.centroid
        Sy, Sz = A * (c.x - gy), A * (c.y - gz)
    else:
        Sy = Sz = 0.0
    chord = poly.intersection(LineString([foot - big * t, foot + big * t])).length
    return A, Sy, Sz, chord


def _kernel(poly, gy, gz, ny, nz, h):
    secs = geometry.build_sections([0.0], [1.0], [poly], "test")
    out = np.empty((1, clip.NOUT))
    clip.clip_sections(
        secs.verts,
        secs.ring_ptr,
        secs.ring_station,
        gy,
        gz,
        np.array([ny]),
        np.array([nz]),
        np.array([h]),
        out,
    )
    return out[0]


@settings(max_examples=300, deadline=None)
@given(
    poly=polygons,
    ang=st.floats(-math.pi, math.pi),
    h=st.floats(-6, 6),
    gy=st.floats(-2, 2),
    gz=st.floats(-2, 2),
)
def test_kernel_equals_shapely(poly, ang, h, gy, gz):
    ny, nz = math.sin(ang), math.cos(ang)
    # an edge lying on the water line: the chord jumps there (its length from above, 0 from
    # below), a measure-zero pose where either one-sided value is right (found by
    # hypothesis: a star's flat bottom at h = 0); area and moments stay continuous
    d = (np.asarray(poly.exterior.coords) - [gy, gz]) @ [ny, nz] - h
    assume(not np.any((np.abs(d[:-1]) < 1e-9) & (np.abs(d[1:]) < 1e-9)))
    A, Sy, Sz, chord = _reference(poly, gy, gz, ny, nz, h)
    out = _kernel(poly, gy, gz, ny, nz, h)
    scale = poly.area
    assert abs(out[clip.A] - A) <= 1e-9 * scale
    lever = scale * 10.0
    assert abs(out[clip.SY] - Sy) <= 1e-9 * lever
    assert abs(out[clip.SZ] - Sz) <= 1e-9 * lever
    assert abs(out[clip.L0] - chord) <= 1e-9 * math.sqrt(scale) * 10


def test_multipolygon_with_hole():
    """Two parts, one with a hole (a moonpool): signed rings add up."""
    outer = Polygon([(-6, 0), (-2, 0), (-2, 4), (-6, 4)], [[(-5, 1), (-3, 1), (-3, 3), (-5, 3)]])
    other = Polygon([(2, 0), (6, 0), (6, 4), (2, 4)])
    poly = MultiPolygon([outer, other])
    for ang in np.linspace(-1.2, 1.2, 13):
        for h in (-3.0, -1.0, 0.5, 2.0):
            ny, nz = math.sin(ang), math.cos(ang)
            A, Sy, Sz, chord = _reference(poly, 0.3, 2.0, ny, nz, h)
            out = _kernel(poly, 0.3, 2.0, ny, nz, h)
            np.testing.assert_allclose(out[:4], [A, Sy, Sz, chord], rtol=1e-9, atol=1e-9)


def test_waterplane_moments_of_a_box():
    """Chord moments: L0 = B, L1 = 0 and L2 = B^3/12 about the centre of an upright box."""
    poly = Polygon([(-5, 0), (5, 0), (5, 10), (-5, 10)])
    out = _kernel(poly, 0.0, 3.0, 0.0, 1.0, 2.0)
    np.testing.assert_allclose(out[3:], [10.0, 0.0, 1000 / 12], rtol=1e-14, atol=1e-12)
    assert shapely.area(poly) == 100.0


@settings(max_examples=150, deadline=None)
@given(poly=polygons, ang=st.floats(-math.pi, math.pi), h=st.floats(-6, 6))
def test_kernel_equals_shapely_on_convex_polygons(poly, ang, h):
    hull = poly.convex_hull
    ny, nz = math.sin(ang), math.cos(ang)
    ref = _reference(hull, 0.0, 0.0, ny, nz, h)
    out = _kernel(hull, 0.0, 0.0, ny, nz, h)
    np.testing.assert_allclose(out[:4], ref, rtol=1e-9, atol=1e-9 * hull.area * 10)


half_sections = st.integers(2, 10).flatmap(
    lambda n: st.tuples(
        st.lists(st.floats(0.3, 4.0), min_size=n, max_size=n),
        st.lists(st.floats(0.05, 1.0), min_size=n, max_size=n),
    )
)


@settings(max_examples=60, deadline=None)
@given(
    half=half_sections,
    theta=st.floats(0.01, 3.1),
    kg_frac=st.floats(0.2, 0.8),
    t_frac=st.floats(0.2, 0.8),
)
def test_symmetric_sections_give_odd_gz(half, theta, kg_frac, t_frac):
    """A random section mirrored about the centreline: G_z(-theta) = -G_z(theta)."""
    from test_hydrostatics import make_hull

    widths, dz = half
    z = np.concatenate([[0.0], np.cumsum(dz)])
    y = np.concatenate([[0.0], widths])
    port = np.column_stack([y, z])
    ring = np.vstack([port, [[0.0, z[-1]]], (port * [-1, 1])[:0:-1]])
    poly = Polygon(ring)
    assume(poly.is_valid and poly.area > 1e-3)
    hull = make_hull([poly], draught=t_frac * z[-1], kg=kg_frac * z[-1])
    from hullsim.hydrostatics import gz_curve

    g = gz_curve(hull, [theta, -theta]).gz
    assert abs(g[0] + g[1]) <= 1e-9 * max(1.0, abs(g[0]))


@settings(max_examples=40, deadline=None)
@given(theta=st.floats(-3.1, 3.1), ge=st.floats(0.5, 20.0))
def test_balance_is_independent_of_ge_and_moment_scales(theta, ge):
    """Eq. (10) has no g, so v_s(theta) holds at any g_e; the moment is proportional to g_e."""
    from scipy.optimize import brentq

    import hullsim
    from hullsim.hydrostatics import pose, static_balance

    hull = hullsim.load_hull("vee")
    v = brentq(
        lambda v: pose(hull, theta, v, ge).buoyancy - hull.mass * ge,
        -hull.vmax,
        hull.vmax,
        xtol=1e-12,
    )
    vs = static_balance(hull, theta)
    assert abs(v - vs) < 1e-9
    m1 = pose(hull, theta, vs, ge).moment
    m0 = pose(hull, theta, vs, 1.0).moment
    assert abs(m1 - ge * m0) <= 1e-12 * max(1.0, abs(ge * m0))
