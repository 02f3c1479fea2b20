"""docs/validation.md's table of where the G_z reduction holds, for the bundled hulls.

Run: ``python -m pytest -m benchmark -s tests/bench_validate_table.py`` (about a minute).
Each hull at its default loading, in two regular beam seas of one height (wave slope
kA = 1.5° at the linear roll period: H = 2 (1.5 pi/180) g / omega_roll^2): at roll
resonance (T = T_roll) and at omega_e = omega_heave/2 (T = 2 T_heave); each row is
``hullsim validate HULL --wave-height H --wave-period T --duration 40T --dt T/200``.
"""

from __future__ import annotations

import math

import pytest

from hullsim import waves
from hullsim.hull import list_hulls, load_hull
from hullsim.models import mapping
from hullsim.models.validate import validate

pytestmark = pytest.mark.benchmark


def _pct(x):
    return "–" if x is None else f"{100 * x:+.2f} %".replace("-", "−")


def test_print_the_table():
    print()
    print(
        "| hull | ω_h/ω_r | sea | H m | T s | ω_e/ω_h | roll coupled | roll reduced | (c−r)/c "
        "| phase | max\\|v−v_s\\| mm | 2ω_e: heave error / slave heave, mm |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name in list_hulls():
        h = load_hull(name)
        lin = mapping.linear_coefficients(h, mapping.restoring_fit(h))
        H = 2 * math.radians(1.5) * h.g / lin.omega_roll**2
        for sea, T in (("roll res.", lin.roll_period), ("ω_h/2", 2 * lin.heave_period)):
            sim, m = validate(
                h, waves.regular(H, T, 90.0), 40 * T, T / 200, models=("coupled", "reduced")
            )
            c, r = sim.runs["coupled"].summary, sim.runs["reduced"].summary
            ph = (
                "–"
                if m["phase_diff_deg"] is None
                else f"{m['phase_diff_deg']:+.2f}°".replace("-", "−")
            )
            e2 = (
                "–"
                if m["heave_error_2w_m"] is None
                else (f"{1e3 * m['heave_error_2w_m']:.1f} / {1e3 * m['slave_heave_2w_m']:.1f}")
            )
            print(
                f"| {name} | {m['heave_roll_frequency_ratio']:.2f} | {sea} | {H:.2f} | {T:.3f} "
                f"| {m['encounter_heave_frequency_ratio']:.3f} | {c['roll_amplitude_deg']:.2f}° "
                f"| {r['roll_amplitude_deg']:.2f}° | {_pct(m['roll_amplitude_rel_diff'])} | {ph} "
                f"| {1e3 * m['heave_slave_error_m']:.1f} | {e2} |"
            )
