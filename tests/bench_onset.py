"""The susceptibility chart's speed: 20 wave periods x 3 models (reduced, coupled, fk).

Run: ``python -m pytest -m benchmark -s tests/bench_onset.py`` (about a minute).  The
trawler in head seas, T = 3.0 ... 4.9 s (20 periods, about the principal resonance
omega_e = 2 omega_roll at 3.37 s), as ``hullsim onset trawler --wave-period 3:4.9:0.1
--workers 2``: a Dask sweep on two local worker processes.  Printed: the wall time of the
chart (the target is under a minute on 2 cores), and, measured in the same run, the wall
time of one period in this process, per model and for the Ince-Strutt estimate, to say
where the time goes.
"""

from __future__ import annotations

import time

import pytest

from hullsim.dynamics import onset as onset_mod
from hullsim.hull import load_hull
from tests.benchtools import best_time

pytestmark = pytest.mark.benchmark

PERIODS = [round(3.0 + 0.1 * i, 10) for i in range(20)]


def test_chart_of_twenty_periods_and_three_models():
    h = load_hull("trawler")
    onset_mod.onset(h, 3.4, models=["reduced"])  # compile the kernels (numba cache)
    print()
    for m in onset_mod.ONSET_MODELS:
        t = best_time(lambda m=m: onset_mod._mathieu and onset_mod.model_onset(
            h, lambda H: __import__("hullsim").sea(H, 4.0, 180.0), m,
            onset_mod.breaking_height(4.0), onset_mod.DEFAULT_STEPS), repeat=1,
            clock=time.perf_counter)  # fmt: skip
        print(f"one period (T 4 s), {m:8s}: {t:6.2f} s")
    t = best_time(lambda: onset_mod._mathieu(h, 4.0, 180.0, 0.0, None,
                                             onset_mod.breaking_height(4.0)),
                  repeat=1, clock=time.perf_counter)  # fmt: skip
    print(f"one period (T 4 s), Ince-Strutt: {t:6.2f} s")
    t0 = time.perf_counter()
    chart = onset_mod.onset_sweep("trawler", {}, PERIODS, 180.0, workers=2)
    wall = time.perf_counter() - t0
    print(f"chart of {len(PERIODS)} periods x {len(chart.models)} models, 2 workers: "
          f"{wall:.1f} s wall (target < 60 s)")  # fmt: skip
    print(chart.text())
    assert len(chart.rows) == len(PERIODS)
