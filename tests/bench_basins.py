"""Benchmark of the safe-basin kernel: prints figures, asserts targets.

Run with ``python -m pytest -m benchmark -s tests/bench_basins.py``.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from benchtools import best_time

from hullsim.dynamics.basins import (
    DEFAULT_ESCAPE,
    DEFAULT_STEPS,
    DEFAULT_WINDOW,
    canonical_model,
    equation_basin,
    integrate_starts,
)

pytestmark = pytest.mark.benchmark

# a basin before the cliff of Fig. 6 on the ray G = 5F: large, with a fractal-free edge
CASES = [
    ("F = G = 0", 0.0, 0.0),
    ("G = 5F, F = 0.06", 0.06, 0.30),
    ("G = 5F, F = 0.07 (eroding)", 0.07, 0.35),
]


def _best_of(fn, n=3):
    fn()  # compile / warm up
    return best_time(fn, n, clock=time.perf_counter)


def test_bench_256_basin_time():
    print()
    worst = 0.0
    for label, F, G in CASES:
        m = canonical_model(F, G)
        t = _best_of(
            lambda m=m: equation_basin(m, grid=256, cycles=16, steps_per_cycle=DEFAULT_STEPS)
        )
        frac = equation_basin(m, grid=256).safe_fraction
        print(
            f"256x256 basin, 16 cycles, {DEFAULT_STEPS} RK4 steps/cycle, {label}: "
            f"{t:.3f} s (safe fraction {frac:.4f})"
        )
        worst = max(worst, t)
    # the same with the restoring as a cubic table (how a hull's GZ curve plugs in)
    from dataclasses import replace

    from hullsim.models.roll import RestoringCurve

    xt = np.linspace(-3.0, 3.0, 1441)
    m = replace(
        canonical_model(0.06, 0.30), restoring=RestoringCurve.from_samples(xt, xt * (1 - xt))
    )
    t = _best_of(lambda: equation_basin(m, grid=256))
    print(f"the same, G = 5F, F = 0.06, restoring x(1 - x) as a 1440-interval table: {t:.3f} s")
    assert worst <= 1.0


def test_bench_speed_against_solve_ivp():
    from scipy.integrate import solve_ivp

    from hullsim.models.canonical import rhs

    F, G = 0.06, 0.30
    m = canonical_model(F, G)
    rng = np.random.default_rng(7)
    xmin, xmax, vmin, vmax = DEFAULT_WINDOW
    x0 = rng.uniform(xmin, xmax, 200)
    v0 = rng.uniform(vmin, vmax, 200)
    cycles = 16
    t_end = cycles * m.period

    def escape(t, y, *a):
        return y[0] - DEFAULT_ESCAPE

    escape.terminal = True
    escape.direction = 1

    t = time.perf_counter()
    safe_ivp = np.empty(200, dtype=bool)
    for i in range(200):
        sol = solve_ivp(
            rhs,
            (0.0, t_end),
            [x0[i], v0[i]],
            method="DOP853",
            rtol=1e-9,
            atol=1e-12,
            events=escape,
            args=(m.beta, m.omega, m.F, m.G, m.psi),
        )
        safe_ivp[i] = sol.t_events[0].size == 0
    t_ivp = (time.perf_counter() - t) / 200

    # the kernel on the same 200 starts (its speed per start on a full basin is lower
    # still: threads and the tables pay off over many starts)
    integrate_starts(m, x0, v0, cycles)
    t_k200 = _best_of(lambda: integrate_starts(m, x0, v0, cycles), n=5) / 200
    X = np.resize(x0, 256 * 256)
    V = np.resize(v0, 256 * 256)
    t_kgrid = _best_of(lambda: integrate_starts(m, X, V, cycles)) / X.size
    esc, _, _, _ = integrate_starts(m, x0, v0, cycles)
    agree = np.mean((esc < 0) == safe_ivp)
    print(f"\nper start, 16 cycles, F = {F}, G = {G}:")
    print(f"  solve_ivp DOP853 rtol 1e-9 atol 1e-12 + escape event: {t_ivp * 1e3:9.3f} ms")
    print(
        f"  kernel, the same 200 starts:                          {t_k200 * 1e6:9.3f} us "
        f"-> {t_ivp / t_k200:8.0f}x"
    )
    print(
        f"  kernel, 65536 starts (a 256x256 basin's worth):       {t_kgrid * 1e6:9.3f} us "
        f"-> {t_ivp / t_kgrid:8.0f}x"
    )
    print(f"  safe/capsize verdicts agreeing: {agree * 100:.1f} % of the 200 starts")
    assert t_ivp / t_kgrid >= 1000.0
    assert agree >= 0.99


def test_bench_convergence_with_step():
    print()
    worst = 0.0
    for label, F, G in CASES:
        m = canonical_model(F, G)
        fr = {
            n: equation_basin(m, grid=256, steps_per_cycle=n).safe_fraction
            for n in (50, DEFAULT_STEPS, 200, 400, 800)
        }
        fine = fr[800]
        line = ", ".join(
            f"n={n}: {f:.5f} ({(f - fine) / fine * 100:+.3f} %)" for n, f in fr.items()
        )
        print(f"safe fraction vs RK4 steps/cycle, {label}: {line}")
        worst = max(worst, abs(fr[DEFAULT_STEPS] - fine) / fine)
    print(
        f"worst relative change of the default ({DEFAULT_STEPS}) from n = 800: {worst * 100:.3f} %"
    )
    assert worst <= 2e-3
    assert math.isfinite(worst)
