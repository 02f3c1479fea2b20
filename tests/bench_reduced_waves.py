"""Speed of the generalised reduced model (the wave along the hull) against the coupled model.

Run with ``python -m pytest tests/bench_reduced_waves.py -m benchmark -s``.  Target: the
reduced model in a head and an oblique sea, with its tables over roll and wave phase
(:mod:`hullsim.models.reduction`), at least 100x the coupled model's RK4 steps per second,
measured in the same run on the same hull and wave; the one-off cost of the tables is
printed beside it.  Times are the best CPU time of a few runs.  Prints figures; asserts
nothing about speed.
"""

from __future__ import annotations

import dataclasses
import math
import time

import pytest
from benchtools import best_time

import hullsim.hydrostatics as hs
from hullsim import waves
from hullsim.hull import load_hull
from hullsim.models import coupled, reduced, reduction, simulate


@pytest.mark.benchmark
@pytest.mark.parametrize("heading", [180.0, 135.0])
def test_bench_reduced_waves_vs_coupled(heading):
    hull = load_hull("wigley", stations=60)
    wave = waves.regular(3.0, 8.0, heading)
    setup = simulate.prepare(hull, wave)
    model = coupled.Coupled(
        coupled.params_for(hull, setup.lin, setup.theta_lo, setup.theta_hi), wave
    )
    th0 = math.radians(5.0)
    s0 = model.initial_state(th0, hs.static_balance(hull, th0))
    dt, duration = 0.02, 600.0
    n = int(round(duration / dt))
    model.integrate(s0, 1.0, dt)  # compile / load the cache
    t_c = best_time(lambda: model.integrate(s0, duration, dt), repeat=2)
    t0 = time.perf_counter()
    tables = reduction.wave_tables(hull, wave)
    t_tab = time.perf_counter() - t0
    p = dataclasses.replace(
        reduced.ReducedParams.for_hull(
            hull, setup.lin, setup.gz_table, setup.vs_table, setup.theta_lo, setup.theta_hi
        ),
        waves=tables,
    )
    reduced.integrate(p, wave, th0, 1.0, dt)
    t_r = best_time(lambda: reduced.integrate(p, wave, th0, duration, dt), repeat=5)
    print(
        f"\nheading {heading:g}°, wigley 60 stations: coupled {n / t_c:,.0f} RK4 steps/s, "
        f"reduced along the hull ({tables.harmonics} harmonics) {n / t_r:,.0f} steps/s: "
        f"ratio {t_c / t_r:.0f}x (target >= 100x); tables {t_tab:.2f} s once "
        f"({len(tables.phases)} phases x {len(tables.thetas)} rolls)"
    )
