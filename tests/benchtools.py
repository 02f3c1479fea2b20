"""The timer of the benchmarks (tests/bench_*.py): the best of repeated calls."""

from __future__ import annotations

import math
import time
from collections.abc import Callable


def best_time(
    fn: Callable[[], object],
    repeat: int = 3,
    number: int = 1,
    clock: Callable[[], float] = time.process_time,
) -> float:
    """Best time of ``repeat`` rounds of ``number`` calls of ``fn``, per call, s.

    ``clock`` is CPU time by default (on a shared machine the other processes' share would
    otherwise enter the figures compared unequally); ``time.perf_counter`` for wall time.
    """
    best = math.inf
    for _ in range(repeat):
        t0 = clock()
        for _ in range(number):
            fn()
        best = min(best, (clock() - t0) / number)
    return best
