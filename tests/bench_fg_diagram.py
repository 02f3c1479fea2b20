"""Benchmark: the full (F, G) diagrams of Figs 3 and 7.

Prints the timing and the located loci; asserts the figure takes minutes at most.
Run with ``python -m pytest -m benchmark -s tests/bench_fg_diagram.py``; writes
``fig3.png`` and ``fig7.png`` to ``$HULLSIM_BENCH_OUT`` if set.
"""

from __future__ import annotations

import math
import os
import time

import pytest

from hullsim.dynamics.fg_diagram import fg_diagram
from hullsim.dynamics.orbits import System

pytestmark = pytest.mark.benchmark


@pytest.mark.parametrize("name,psi", [("fig3 (eq. 36)", 0.0), ("fig7 (eq. 46)", 1.5 * math.pi)])
def test_full_fg_diagram(name, psi):
    t = time.perf_counter()
    d = fg_diagram(System(0.1, 0.85, psi, 200), n_rays=48, r_max=0.4, crisis_cycles=500)
    dt = time.perf_counter() - t
    rays = [r for r in d["rays"] if not r.get("mirrored")]
    found = {k: sum(r.get(k) is not None for r in rays) for k in "ABCE"}
    print(
        f"\n{name}: 48 rays + loci in {dt:.1f} s; located {found}; Mathieu G = {d['mathieu_G']:.6f}"
    )
    for r in rays[::6]:
        row = "  ".join(
            f"{k}=({r[k]['F']:.4f},{r[k]['G']:.3f})" if r.get(k) else f"{k}=-" for k in "ABCE"
        )
        print(f"  phi={math.degrees(r['theta']):6.1f}  {row}  jump A: {r.get('A_jump')}")
    assert dt < 300
    assert found["A"] == found["B"] == 48
    out = os.environ.get("HULLSIM_BENCH_OUT")
    if out:
        from viz.dynamics_plots import plot_fg_diagram

        plot_fg_diagram(os.path.join(out, name.split()[0] + ".png"), d, title=name)
