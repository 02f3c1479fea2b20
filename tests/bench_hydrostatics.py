"""Benchmark of the clip kernel (run: `python -m pytest -m benchmark -s tests/bench_*.py`).

Prints, in one run:
- one hydrostatic evaluation of a 60-station hull against shapely's vectorised
  intersection of the same polygons (target: at least 20x faster, equal to 1e-9);
- a 13-point GZ curve (0-60 deg by 5) of DTMB 5415 (target: at most 10 ms), with
  mesh loading and slicing timed apart.
"""

from __future__ import annotations

import math
import time
from functools import partial

import numpy as np
import pytest
import shapely
from benchtools import best_time
from shapely.geometry import Polygon

import hullsim
from hullsim.core import clip
from hullsim.hydrostatics import gz_curve

pytestmark = pytest.mark.benchmark


_best = partial(best_time, repeat=7, number=50, clock=time.perf_counter)


def test_kernel_against_shapely():
    hull = hullsim.load_hull("wigley", stations=60)
    s = hull.sections
    theta, v = math.radians(25.0), hull.kg - hull.draught
    ns = s.n_stations
    ny, nz, h = np.full(ns, math.sin(theta)), np.full(ns, math.cos(theta)), np.full(ns, -v)
    out = np.empty((ns, clip.NOUT))

    def kernel():
        clip.clip_sections(s.verts, s.ring_ptr, s.ring_station, hull.tcg, hull.kg, ny, nz, h, out)
        return clip.integrate(out, s.weight)

    kernel()
    polys = np.array(s.polygons, dtype=object)
    n = np.array([math.sin(theta), math.cos(theta)])
    t = np.array([n[1], -n[0]])
    foot = np.array([hull.tcg, hull.kg]) - v * n
    big = 1e3
    water = Polygon([foot + big * t, foot - big * t, foot - big * (t + n), foot + big * (t - n)])

    def reference():
        wet = shapely.intersection(polys, water)
        a = shapely.area(wet)
        c = shapely.get_coordinates(shapely.centroid(wet))
        W = float(np.dot(s.weight, a))
        return (
            W,
            float(np.dot(s.weight, a * (c[:, 0] - hull.tcg))),
            float(np.dot(s.weight, a * (c[:, 1] - hull.kg))),
        )

    ours, ref = kernel(), reference()
    t_k, t_s = _best(kernel), _best(reference, number=10)
    rel = max(abs(ours[i] - ref[i]) / abs(ref[0]) for i in range(3))
    print(
        f"\n60-station Wigley, one hydrostatic evaluation at 25 deg:"
        f"\n  kernel  {t_k * 1e6:9.2f} us\n  shapely {t_s * 1e6:9.2f} us (vectorised intersection)"
        f"\n  speed-up {t_s / t_k:.1f}x (target >= 20x); max relative difference {rel:.2e}"
    )
    assert rel < 1e-9


def test_dtmb_gz_curve(dtmb_path):
    t = time.perf_counter()
    hull = hullsim.load_hull(str(dtmb_path), draught=6.15, kg=7.555)
    t_load = time.perf_counter() - t
    th = np.radians(np.arange(0.0, 61.0, 5.0))
    gz_curve(hull, th)
    t_gz = _best(lambda: gz_curve(hull, th), number=20)
    print(
        f"\nDTMB 5415, {hull.sections.n_stations} stations: "
        f"mesh load + slice {t_load * 1e3:.1f} ms;"
        f" 13-point GZ curve {t_gz * 1e3:.2f} ms (target <= 10 ms)"
    )
