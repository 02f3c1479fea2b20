"""The susceptibility chart's speed: 20 wave periods x 3 models (reduced, coupled, fk).

Run: ``python -m pytest -m benchmark -s tests/bench_onset.py`` (a minute or two).  The
trawler in head seas, T = 3.0 ... 4.9 s (20 periods about the principal resonance
omega_e = 2 omega_roll at 3.37 s), as ``hullsim onset trawler --wave-period 3:4.9:0.1
--workers 2``: a Dask sweep on two local worker processes.

Printed, measured in the same run: the CPU time of the chart's 20 points computed one
after the other in this process (:func:`onset_point`, the sweep's task), half of which is
what two free cores need at best; the wall time of the sweep itself on two workers (the
target: under a minute on 2 cores), with the load average, since on a shared machine the
other processes' share enters the wall time; and where the time goes: one period (T 4 s)
per model and for the Ince-Strutt estimate.
"""

from __future__ import annotations

import os
import time

import pytest

from hullsim import waves
from hullsim.dynamics import onset as onset_mod
from hullsim.hull import load_hull
from tests.benchtools import best_time

pytestmark = pytest.mark.benchmark

PERIODS = [round(3.0 + 0.1 * i, 10) for i in range(20)]


def _one_period(h, model: str | None, period: float = 4.0) -> None:
    """One model's onset at one period to the chart's tolerance (None: Ince-Strutt)."""
    hb = onset_mod.breaking_height(period)
    tol = onset_mod.CHART_HEIGHT_TOL
    if model is None:
        onset_mod._mathieu(h, period, 180.0, 0.0, None, hb, tol=tol)
        return

    def sea(height: float):
        return waves.regular(height, period, 180.0, g=h.g)

    onset_mod.model_onset(h, sea, model, hb, onset_mod.DEFAULT_STEPS, tol)


def test_chart_of_twenty_periods_and_three_models():
    h = load_hull("trawler")
    onset_mod.onset(h, 3.4, models=list(onset_mod.ONSET_MODELS))  # compile (numba cache)
    print()
    total = 0.0
    for m in (*onset_mod.ONSET_MODELS, None):
        t = best_time(lambda m=m: _one_period(h, m), repeat=1, clock=time.perf_counter)
        total += t
        print(f"one period (T 4 s), {m or 'Ince-Strutt (wide bracket)'}: {t:.2f} s")
    print(f"sum of one period: {total:.2f} s")
    models = list(onset_mod.ONSET_MODELS)
    c0 = time.process_time()
    for t in PERIODS:
        onset_mod.onset_point("trawler", [], t, 180.0, 0.0, None, models, 64)
    cpu = time.process_time() - c0
    print(f"chart's {len(PERIODS)} points one after the other: {cpu:.1f} s CPU "
          f"(on 2 free cores at best {cpu / 2:.1f} s)")  # fmt: skip
    t0 = time.perf_counter()
    chart = onset_mod.onset_sweep("trawler", {}, PERIODS, 180.0, workers=2)
    wall = time.perf_counter() - t0
    print(
        f"chart of {len(PERIODS)} periods x {len(chart.models)} models, 2 workers: "
        f"{wall:.1f} s wall (target < 60 s); load average {os.getloadavg()[0]:.1f}"
    )
    print(chart.text())
    assert len(chart.rows) == len(PERIODS)
