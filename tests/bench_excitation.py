"""Benchmark of ``hullsim excitation`` on DTMB 5415 (run: `python -m pytest -m benchmark -s
tests/bench_excitation.py`).

Prints, after the mesh is loaded (100 stations, T = 6.15 m, KG = 7.555 m), the time of the
restrained hull's Froude-Krylov excitation in a regular beam wave (the command's work:
the wetted contour, the quadrature of every term, -I phi'') at wave lengths 40, 100 and
250 m, the first call (numba's cache warm) and the best of five; target under
1 s.  Asserts nothing about speed.
"""

from __future__ import annotations

import math
import time

import pytest

import hullsim
from hullsim.excitation import excitation

pytestmark = pytest.mark.benchmark


def test_bench_excitation_dtmb5415(dtmb_path):
    hull = hullsim.load_hull(str(dtmb_path), draught=6.15, kg=7.555, rho=1025.0, stations=100)
    for lam in (40.0, 100.0, 250.0):
        period = math.sqrt(2 * math.pi * lam / 9.80665)
        sea = hullsim.sea(1.0, period)
        t0 = time.perf_counter()
        excitation(hull, sea)
        first = time.perf_counter() - t0
        best = math.inf
        for _ in range(5):
            t0 = time.perf_counter()
            excitation(hull, sea)
            best = min(best, time.perf_counter() - t0)
        print(f"excitation DTMB 5415, lambda {lam:g} m: first {first:.3f} s, best {best:.3f} s")
