"""The compiled clip kernel against shapely, the reference, on random polygons and poses."""

from __future__ import annotations

import math

import numpy as np
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, MultiPolygon, Polygon

from hullsim import clip, geometry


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
