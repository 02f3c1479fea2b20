"""§2.8's catamaran, free, in the time domain: what the exact Froude-Krylov model (fk) says
about the main text's direct forcing of relative roll -I phi''."""

from __future__ import annotations

import numpy as np

import hullsim


def test_free_catamaran_relative_roll_is_reversed_and_smaller_under_the_exact_pressure():
    """Restrained, the catamaran's extra direct roll moment is -1.20 times the main text's
    -I phi'' in long waves (tests/test_appendix.py): the demihulls each follow their own
    particle, and the water they displace at +-4 m has more roll inertia (16 m^2 of
    lever^2) than the hull (gyradius^2 12.96 m^2).  Free, in a 0.5 m beam sea of 8 s
    (lambda = 100 m, 12 beams; roll period 2.64 s), the relative roll of fk after the
    transient is 0.32 of the coupled model's and anti-correlated with it (-0.51), where the
    first approximation alone (coupled) would have it in phase with -I phi''.  Bounds: the
    restrained ratio |1 - 1.20| = 0.2 with the free-roll transient on top: below 0.5, and a
    correlation below -0.3."""
    hull = hullsim.load_hull("catamaran")
    sim = hullsim.simulate(hull, hullsim.sea(0.5, 8.0), models=["coupled", "fk"], duration=80.0)
    c, f = sim.runs["coupled"].columns, sim.runs["fk"].columns
    late = c["t_s"] > 40.0
    rc = c["roll_deg"][late] - c["roll_deg"][late].mean()
    rf = f["roll_deg"][late] - f["roll_deg"][late].mean()
    ratio = np.ptp(rf) / np.ptp(rc)
    corr = float(rc @ rf / np.sqrt((rc @ rc) * (rf @ rf)))
    print(f"fk / coupled relative roll range {ratio:.3f}, correlation {corr:.3f}")
    assert 0.05 < ratio < 0.5
    assert corr < -0.3
