"""Benchmark of GZ in waves and at free trim (run: `python -m pytest -m benchmark -s
tests/bench_stability.py`).

Prints, in one run, on DTMB 5415 (100 stations, T = 6.15 m, KG = 7.555 m), after the mesh
is loaded: the whole of ``hullsim gz HULL --wave-height 7 --wave-length 142 --wave-phases
16`` (default angles 0:90:5, free trim: the still-water curve and its summary, the upright
particulars, 16 curves in the wave with their GM), target under 0.5 s; the same at fixed
trim; and the family alone (16 x 21 static balances with GM).
"""

from __future__ import annotations

import time
from functools import partial

import numpy as np
import pytest
from benchtools import best_time

import hullsim
from hullsim import stability as st

pytestmark = pytest.mark.benchmark


_best = partial(best_time, repeat=5, clock=time.perf_counter)


def test_gz_wave_phases_16_dtmb(dtmb_path):
    t = time.perf_counter()
    hull = hullsim.load_hull(str(dtmb_path), draught=6.15, kg=7.555)
    t_load = time.perf_counter() - t
    angles = list(np.arange(0.0, 91.0, 5.0))
    wave = dict(wave_height=7.0, wave_length=142.0, phases=16)
    st.gz_data(hull, angles, **wave)  # compile / load the kernels' cache
    t_free = _best(lambda: st.gz_data(hull, angles, trim="free", **wave))
    t_fixed = _best(lambda: st.gz_data(hull, angles, trim="fixed", **wave))
    water = st.wave_water(hull, st.regular_wave(hull, 7.0, 142.0), 2 * np.pi * np.arange(16) / 16)
    t_family = _best(lambda: st.curves_with_gm(hull, np.radians(angles), water, "free"))
    t_still = _best(lambda: st.gz_data(hull, angles, trim="free"))
    print(
        f"\nDTMB 5415, {hull.sections.n_stations} stations (mesh load + slice {t_load:.2f} s):"
        f"\n  gz --wave-phases 16, free trim  {t_free * 1e3:.0f} ms (target < 500 ms)"
        f"\n  gz --wave-phases 16, fixed trim {t_fixed * 1e3:.0f} ms"
        f"\n  the 16 wave curves alone (free) {t_family * 1e3:.0f} ms"
        f"\n  gz in still water, free trim    {t_still * 1e3:.0f} ms"
    )
    assert t_free < 0.5
