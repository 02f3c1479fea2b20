"""The reduction under way: the wave along the hull is frozen, so the tables of the
reduction over its phase psi do not depend on the speed (only the rate -omega_e at which
the hull meets the phases does), and the canonical forcing frequency is the encounter
frequency omega_e = omega - k U cos(mu)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hullsim
from hullsim import stability, waves
from hullsim.models import mapping, reduction

G = 9.80665


@pytest.fixture(scope="module")
def trawler():
    return hullsim.load_hull("trawler")


@pytest.mark.parametrize("heading", [180.0, 150.0, 120.0, 45.0, 0.0])
def test_wave_tables_do_not_depend_on_the_speed(heading):
    """GM(psi) and GZ(theta, psi) of the reduction are those of the wave frozen along the
    hull, whatever the speed (to 1e-12 of their scale): only the rate at which the hull
    meets the phases goes with it (-omega_e), and the midship particle's sway (its
    displacement, amplitude A coth(kd) sin(mu)) is the same."""
    hull = hullsim.load_hull("box-2to1")
    base = reduction.wave_tables(hull, waves.regular(2.0, 6.0, heading, g=hull.g))
    scale = np.abs(base.samples).max()
    for U in (2.5, 6.0):
        w = waves.regular(2.0, 6.0, heading, g=hull.g, speed=U)
        tab = reduction.wave_tables(hull, w)
        assert tab.rate == pytest.approx(-float(w.omega_e[0]), rel=1e-15)
        np.testing.assert_allclose(tab.samples, base.samples, rtol=0, atol=1e-12 * scale)
        for name in ("moment", "height", "phi", "lever_g", "eta", "sway"):
            got, ref = getattr(tab, name), getattr(base, name)
            assert got.shape == ref.shape, name
            np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 * max(np.abs(ref).max(), 1.0))
        gz_u = stability.wave_water(hull, w, base.phases, pressure="hydrostatic")
        gz_0 = stability.wave_water(hull, waves.regular(2.0, 6.0, heading, g=hull.g), base.phases)
        for f in ("eta", "phi", "gradient"):
            np.testing.assert_allclose(getattr(gz_u, f), getattr(gz_0, f), rtol=0, atol=1e-12 * G)
    a = 1.0 * abs(math.sin(math.radians(heading)))
    assert math.hypot(*base.sway[1:3]) == pytest.approx(a, abs=1e-12)


@pytest.mark.parametrize(("heading", "speed"), [(180.0, 3.76), (150.0, 5.0), (45.0, 2.0)])
def test_canonical_frequency_is_the_encounter_frequency(trawler, heading, speed):
    """Along the hull the canonical forcing frequency omega omega_n is the encounter
    frequency omega - k U cos(mu) (closed form, deep water k = omega^2 / g, heading
    relative to the course: 180° head seas), to 1e-12."""
    period = 5.0
    w = waves.regular(1.0, period, heading, g=trawler.g, speed=speed)
    om = 2.0 * math.pi / period
    want = om - om * om / trawler.g * speed * math.cos(math.radians(heading))
    can = mapping.canonical_parameters(trawler, w, warn=False)  # representable or not
    assert can.reduction == "along-hull"
    assert can.omega * can.omega_n == pytest.approx(want, rel=1e-12)
