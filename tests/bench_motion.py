"""Speed of the coupled model (per-step clipping of every station) and of the reduced model.

Run with ``python -m pytest tests/bench_motion.py -m benchmark -s``.  Targets:
at least 10,000 RK4 steps per second of the coupled model for a 60-station hull (600 s of
motion at dt = 0.02 s in at most 3 s), and the reduced model at least 50x faster,
measured in the same run.  Prints figures; asserts nothing about speed.
"""

from __future__ import annotations

import math
import time
from functools import partial

import pytest
from benchtools import best_time

import hullsim.hydrostatics as hs
from hullsim import waves
from hullsim.hull import load_hull
from hullsim.models import coupled, mapping, reduced, simulate

_best = partial(best_time, clock=time.perf_counter)


@pytest.mark.benchmark
@pytest.mark.parametrize("heading", [90.0, 60.0])
def test_bench_coupled_vs_reduced(heading):
    hull = load_hull("wigley", stations=60)
    assert hull.sections.n_stations == 60
    wave = waves.regular(3.0, 10.0, heading)
    setup = simulate.prepare(hull, wave)
    model = coupled.Coupled(
        coupled.params_for(hull, setup.lin, setup.theta_lo, setup.theta_hi), wave
    )
    th0 = math.radians(5.0)
    s0 = model.initial_state(th0, hs.static_balance(hull, th0))
    dt, duration = 0.02, 600.0
    n = int(round(duration / dt))
    model.integrate(s0, 1.0, dt)  # compile / load the cache
    t_c = _best(lambda: model.integrate(s0, duration, dt), repeat=2)
    p = reduced.ReducedParams.for_hull(
        hull, setup.lin, setup.gz_table, setup.vs_table, setup.theta_lo, setup.theta_hi
    )
    reduced.integrate(p, wave, th0, 1.0, dt)
    t_r = _best(lambda: reduced.integrate(p, wave, th0, duration, dt), repeat=5)
    nv = len(hull.sections.verts)
    print(
        f"\nheading {heading:g}°, 60 stations ({nv} vertices): coupled {n / t_c:,.0f} RK4 "
        f"steps/s ({t_c:.2f} s for 600 s at dt 0.02; target >= 10,000 steps/s), reduced "
        f"{n / t_r:,.0f} steps/s; reduced/coupled speed ratio {t_c / t_r:.0f}x (target >= 50x)"
    )
    _ = mapping
