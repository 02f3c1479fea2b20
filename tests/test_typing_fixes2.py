"""The code paths that the last six modules' typing rewrote (no numbers changed):
the wave given by its length or period (stability.wave_length_period), the GZ report with
and without a wave, and ``basin HULL``'s picture and recording for the reduced model
(the study narrowed by its class) and the 3-DOF models."""

import json
import math

import pytest

import hullsim
from hullsim import limits
from hullsim.errors import HullsimError
from hullsim.stability import gz_data, wave_length_period
from hullsim.ui.cli import main

G = 9.80665


def test_wave_needs_length_or_period():
    with pytest.raises(HullsimError, match="a wave needs wave length or wave period"):
        wave_length_period(None, None)


def test_wave_from_its_period_deep_water():
    """Deep water, omega^2 = g k: lambda = g T^2 / (2 pi)."""
    lam, per = wave_length_period(None, 8.0, g=G)
    assert per == 8.0
    assert lam == pytest.approx(G * 64.0 / (2.0 * math.pi), rel=1e-12)


def test_wave_from_its_length_deep_and_finite_depth():
    lam, per = wave_length_period(100.0, None, g=G)
    assert lam == 100.0
    assert per == pytest.approx(math.sqrt(2.0 * math.pi * 100.0 / G), rel=1e-12)
    # finite depth, eq. (20): omega^2 = g k tanh(k d)
    lam, per = wave_length_period(100.0, None, depth=10.0, g=G)
    k = 2.0 * math.pi / 100.0
    assert (2.0 * math.pi / per) ** 2 == pytest.approx(G * k * math.tanh(10.0 * k), rel=1e-12)


def test_wave_length_and_period_must_agree():
    lam, _ = wave_length_period(None, 8.0, g=G)
    assert wave_length_period(lam * 1.005, 8.0, g=G) == (
        pytest.approx(lam * 1.005),
        pytest.approx(8.0, rel=1e-2),
    )
    gap = 1.0 + 2.0 * limits.DISPERSION_AGREEMENT.high_end
    with pytest.raises(HullsimError, match="disagree"):
        wave_length_period(lam * gap, 8.0, g=G)


def test_gz_report_still_water_then_wave():
    box = hullsim.load_hull("box-2to1", stations=8)
    still = gz_data(box, [0.0, 10.0, 20.0], trim="fixed")
    assert "wave" not in still and "still_water_gz_m" not in still
    assert still["gz_m"][0] == pytest.approx(0.0, abs=1e-9)  # upright, no lever
    wavy = gz_data(box, [0.0, 10.0, 20.0], trim="fixed", wave_height=1.0, wave_period=8.0)
    assert wavy["wave"]["height_m"] == 1.0
    assert wavy["wave"]["length_m"] == pytest.approx(G * 64.0 / (2.0 * math.pi), rel=1e-9)
    assert wavy["still_water_gz_m"] == pytest.approx(still["gz_m"], abs=1e-12)


HULL_BASIN = ["basin", "box-2to1", "--tcg", "-0.1", "--stations", "4", "--wave-height", "2"]
HULL_BASIN += ["--wave-period", "8", "--grid", "5", "--cycles", "2"]


def test_hull_basin_reduced_png_and_recording(tmp_path, capsys):
    """The reduced model's basin: the PNG with its attractors, and the recording with the
    safe basin's array beside the figure."""
    from rerun.chunk import RrdReader

    png, rrd = tmp_path / "b.png", tmp_path / "b.rrd"
    assert main([*HULL_BASIN, "--json", "--png", str(png), "--rrd", str(rrd)]) == 0
    out = json.loads(capsys.readouterr().out)
    box = hullsim.load_hull("box-2to1", tcg=-0.1, stations=4)
    lib = hullsim.hull_basin(box, 2.0, 8.0, grid=5, cycles=2)
    assert out["safe_fraction"] == lib.to_json()["safe_fraction"]
    assert png.read_bytes()[:4] == b"\x89PNG"
    ents = {ch.entity_path for ch in RrdReader(str(rrd)).stream()}
    assert {"/basin/image/safe_basin", "/basin/figure/figure"} <= ents
