"""Forward speed: the sea met by a ship under way at U along +x.

A station at body x is at earth x + U t, so the phase advances at the encounter
frequency omega_e = omega - k U cos(mu) (mu relative to the course: 180° head seas, 0
following) while the particle velocities and accelerations keep the amplitudes of omega.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from test_cli_errors import assert_one_line

from hullsim import waves
from hullsim.core.waves import (
    AY,
    AY1,
    AY2,
    AZ,
    AZ1,
    AZ2,
    CW,
    CWE,
    ETA,
    PHI,
    PHI1,
    PHI2,
    SLOPE_Y,
    UY,
    UZ,
)
from hullsim.ui.cli import main

G = waves.G_STANDARD


def omega_e_formula(period: float, heading_deg: float, speed: float, depth=None) -> float:
    """omega - k U cos(mu), k from the dispersion relation (deep water: omega^2 / g)."""
    w = 2 * math.pi / period
    k = w * w / G if depth is None else waves.wavenumber(w, depth)
    return w - k * speed * math.cos(math.radians(heading_deg))


# ----------------------------------------------------------------- the encounter frequency


@pytest.mark.parametrize(
    ("heading", "speed", "depth"),
    [(180.0, 6.0, None), (0.0, 3.0, None), (135.0, 8.0, None), (240.0, 4.5, None), (150, 5, 30)],
    ids=["head", "following", "bow-quartering", "stern-quartering", "finite-depth"],
)
def test_encounter_period_is_the_formula(heading, speed, depth):
    """Head, following and oblique seas: omega_e and 2 pi/|omega_e| against the formula."""
    T = 8.0
    wave = waves.sea(2.0, T, heading, depth, speed=speed)
    we = omega_e_formula(T, heading, speed, depth)
    assert wave.encounter_omega == pytest.approx(we, rel=1e-12)
    assert wave.encounter_period == pytest.approx(2 * math.pi / abs(we), rel=1e-12)
    p = wave.params
    assert p["speed_m_s"] == speed
    assert p["encounter_frequency_rad_s"] == pytest.approx(we, rel=1e-12)
    assert p["encounter_period_s"] == pytest.approx(2 * math.pi / abs(we), rel=1e-12)
    assert "no surge, pitch or yaw; trim fixed" in p["degrees_of_freedom"]
    # head seas meet the waves faster, following seas slower
    if heading == 180.0:
        assert wave.encounter_period < T
    if heading == 0.0:
        assert wave.encounter_period > T


def test_overtaking_is_signed_not_an_error():
    """Faster than the waves in a following sea: omega_e < 0 reported signed, the period
    2 pi/|omega_e| (the stated convention)."""
    T = 4.0
    c = G * T / (2 * math.pi)  # deep-water phase speed, 6.24 m/s
    wave = waves.sea(1.0, T, 0.0, speed=1.5 * c)
    we = omega_e_formula(T, 0.0, 1.5 * c)
    assert we < 0 and wave.encounter_omega == pytest.approx(we, rel=1e-12)
    assert wave.encounter_omega == pytest.approx(-0.5 * 2 * math.pi / T, rel=1e-12)
    assert wave.params["encounter_period_s"] == pytest.approx(2 * T, rel=1e-12)
    assert "signed" in wave.params["encounter_convention"]


# ----------------------------------------------------------------- the moving station


def _pair(heading=150.0, speed=5.0, **kw):
    kind = kw.pop("kind", "regular")
    if kind == "pulse":
        return (
            waves.pulse(2.0, 8.0, 3.0, heading, **kw),
            waves.pulse(2.0, 8.0, 3.0, heading, speed=speed, **kw),
        )
    return (
        waves.regular(2.0, 8.0, heading, **kw),
        waves.regular(2.0, 8.0, heading, speed=speed, **kw),
    )


@pytest.mark.parametrize("kind", ["regular", "pulse"])
@pytest.mark.parametrize("depth", [None, 25.0])
def test_moving_station_sees_the_earth_wave_at_x_plus_Ut(kind, depth):
    """The kinematics at body x are the zero-speed wave's at earth x + U t (1e-12 of the
    quantity's scale); the along-station derivatives a', a'' (and phi', phi'') are the
    time derivatives of that wave followed along x + U t (central differences)."""
    U = 5.0
    w0, wu = _pair(150.0, U, kind=kind, depth=depth)
    x = np.array([-12.0, 0.0, 7.5, 30.0])
    y = np.array([0.5, -1.0, 2.0, 0.0])
    a, om = 1.0, 2 * math.pi / 8.0
    scale = {ETA: a, SLOPE_Y: a * w0.k[0], UY: a * om, UZ: a * om, AY: a * om**2, AZ: a * om**2}
    h = 1e-3
    for t in (1.3, 9.7, 17.1):  # inside the pulse at some stations, ramps at others
        ku = wu.kinematics(x, y, t)
        k0 = w0.kinematics(x + U * t, y, t)
        for col, s in scale.items():
            assert np.abs(ku[:, col] - k0[:, col]).max() <= 1e-12 * s, col

        def along(col, dt, w=w0, t=t):
            return w.kinematics(x + U * (t + dt), y, t + dt)[:, col]

        for c0, c1, c2 in ((AY, AY1, AY2), (AZ, AZ1, AZ2)):
            d1 = (along(c0, h) - along(c0, -h)) / (2 * h)
            d2 = (along(c0, h) - 2 * along(c0, 0.0) + along(c0, -h)) / h**2
            we = abs(wu.encounter_omega)
            # truncation O(h^2 we^2) relative, rounding 1e-16 / h (h^2 for d2)
            assert np.abs(ku[:, c1] - d1).max() <= 2e-6 * a * om**2 * we, c1
            assert np.abs(ku[:, c2] - d2).max() <= 1e-4 * a * om**2 * we**2, c2
        rf = wu.roll_field(x, y, t)

        def phi(dt, t=t):
            return w0.roll_field(x + U * (t + dt), y, t + dt)[:, PHI]

        assert np.abs(rf[:, PHI] - phi(0.0)).max() <= 1e-12
        assert np.abs(rf[:, PHI1] - (phi(h) - phi(-h)) / (2 * h)).max() <= 1e-7
        assert np.abs(rf[:, PHI2] - (phi(h) - 2 * phi(0.0) + phi(-h)) / h**2).max() <= 1e-5


def test_particle_labels_move_with_the_ship():
    """A surface particle's label in the moving frame is its earth label less U t."""
    U = 4.0
    w0, wu = _pair(210.0, U)
    x, y, t = np.array([-5.0, 3.0]), np.array([0.2, -0.4]), 6.2
    lu = wu.labels(x, y, t)
    l0 = w0.labels(x + U * t, y, t)
    assert np.abs(lu[:, 0] + U * t - l0[:, 0]).max() <= 1e-9
    assert np.abs(lu[:, 1] - l0[:, 1]).max() <= 1e-9


def test_zero_speed_is_bitwise_the_wave_of_before():
    """At zero speed the encounter column is the wave frequency bit for bit, so every
    kernel evaluates the numbers it did before speed existed (the recorded outputs of
    tests/test_golden.py stay to 1e-12); beam seas under way keep omega as well to
    rounding (cos 90° = 6e-17)."""
    for w in (
        waves.regular(2.0, 8.0, 240.0),
        waves.sea(2.0, 9.0, 150.0, spectrum="jonswap", seed=3),
        waves.pulse(1.0, 7.0, 3.0, 30.0, depth=20.0),
        waves.container(1.0, 5.0),
    ):
        comp = w.arrays[0]
        assert np.array_equal(comp[:, CWE], comp[:, CW])
        assert w.speed == 0.0
    beam = waves.regular(2.0, 8.0, 90.0, speed=10.0)
    assert beam.encounter_omega == pytest.approx(2 * math.pi / 8.0, rel=1e-15)


# ----------------------------------------------------------------- following seas, omega_e -> 0


def _riding_speed(T: float) -> float:
    """The speed at which a following sea's crests stand still at the hull: c = omega / k."""
    w = 2 * math.pi / T
    return w / (w * w / G)


def test_following_sea_riding_with_the_wave_has_no_steady_amplitude(capsys):
    """omega_e -> 0 in a following sea: the run is done, the steady amplitudes are null
    with the reason, and nothing divides by zero (strict JSON, no NaN)."""
    U = _riding_speed(4.0)
    argv = [
        "validate", "box-2to1", "--stations", "4", "--wave-height", "0.5", "--wave-period",
        "4", "--heading", "20", "--speed", f"{U / math.cos(math.radians(20)):.17g}",
        "--duration", "20", "--dt", "0.05", "--json",
    ]  # fmt: skip
    code = main(argv)
    out, err = capsys.readouterr()
    assert code == 0, err
    d = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-JSON {c}"))
    assert abs(d["wave"]["encounter_frequency_rad_s"]) < 1e-12
    for name in ("coupled", "reduced"):
        m = d["models"][name]
        assert m["roll_amplitude_deg"] is None and m["heave_amplitude_m"] is None
        assert "encounter" in m["steady_amplitude_not_defined"]
    assert d["roll_amplitude_rel_diff"] is None
    assert "encounter" in d["not_defined"]["roll_amplitude_rel_diff"]
    assert "encounter" in d["not_defined"]["phase_diff_deg"]
    assert "canonical" in d["skipped_models"]  # no positive forcing frequency


def test_following_sea_basin_is_refused_in_one_line(capsys):
    """A study counted in encounter cycles cannot be done at omega_e ~ 0 nor overtaking."""
    U = _riding_speed(4.0)
    base = ["basin", "box-2to1", "--wave-height", "0.5", "--wave-period", "4", "--heading", "0"]
    for speed in (U, 1.5 * U):
        code = main([*base, "--speed", f"{speed:.17g}", "--grid", "5"])
        assert_one_line(code, capsys.readouterr().err, "--speed", "encounter")


def test_overtaking_run_reports_the_signed_frequency(capsys):
    """Overtaking a following sea (omega_e < 0) runs; the steady roll is measured over
    three encounter periods 2 pi/|omega_e|."""
    T = 4.0
    U = 1.5 * _riding_speed(T)
    argv = [
        "simulate", "box-2to1", "--stations", "4", "--wave-height", "0.5", "--wave-period",
        "4", "--heading", "30", "--speed", f"{U:.17g}", "--duration", "60", "--dt", "0.05",
        "--model", "reduced", "--json",
    ]  # fmt: skip
    code = main(argv)
    out, err = capsys.readouterr()
    assert code == 0, err
    d = json.loads(out)
    we = omega_e_formula(T, 30.0, U)
    assert we < 0
    assert d["wave"]["encounter_frequency_rad_s"] == pytest.approx(we, rel=1e-12)
    m = d["models"]["reduced"]
    assert m["steady_window_s"] == pytest.approx(3 * 2 * math.pi / abs(we), rel=1e-12)
    assert m["roll_amplitude_deg"] > 0


# ----------------------------------------------------------------- bad input


SEA = ["--wave-height", "1", "--wave-period", "6"]
COMMANDS = {
    "simulate": ["simulate", "box-2to1", "--stations", "4", *SEA, "--duration", "5"],
    "validate": ["validate", "box-2to1", "--stations", "4", *SEA, "--duration", "5"],
    "excitation": ["excitation", "box-2to1", "--stations", "4", *SEA],
    "basin": ["basin", "box-2to1", *SEA, "--grid", "5"],
    "capsize-diagram": [
        "capsize-diagram", "box-2to1", "--stations", "4", "--grid", "5", "--periods", "6:6:1",
        "--heights", "1:1:1",
    ],
}  # fmt: skip


@pytest.mark.parametrize("value", ["-1", "nan", "inf", "1e9"])
@pytest.mark.parametrize("command", list(COMMANDS))
def test_bad_speed_is_one_line(command, value, capsys):
    """A negative, non-finite or planing speed: one line naming --speed, exit 2."""
    code = main([*COMMANDS[command], f"--speed={value}"])
    err = capsys.readouterr().err
    problem = {"-1": "outside", "nan": "finite", "inf": "finite", "1e9": "outside"}[value]
    assert_one_line(code, err, "--speed", problem)


def test_speed_without_a_hull_basin_is_refused(capsys):
    code = main(["basin", "--eq", "36", "--F", "0.06", "--G", "0.3", "--speed", "2"])
    assert_one_line(code, capsys.readouterr().err, "--speed", "HULL")


# ----------------------------------------------------------------- the motion under way


def _peak_frequency(t: np.ndarray, x: np.ndarray, lo: float, hi: float) -> float:
    """The frequency of the largest least-squares sinusoid in x(t) over [lo, hi], refined
    on a fine grid (the spectrum peak of a windowed record)."""
    x = (x - x.mean()) * np.hanning(len(x))
    grid = np.linspace(lo, hi, 4001)
    power = np.abs(np.exp(-1j * np.outer(grid, t)) @ x)
    return float(grid[int(np.argmax(power))])


def test_coupled_head_sea_under_way_moves_at_the_encounter_period():
    """Bow seas (135°) at 5 m/s: the coupled hull's heave and roll, after the start
    transient, oscillate at omega_e = 1.007 rad/s (T_e = 6.24 s), not at the wave's
    0.785 rad/s (8 s).  The peak of a Hann-windowed record of 16 encounter periods
    locates a pure sinusoid's frequency to well under 0.2 % (the grid step is 5e-4
    rad/s); the decaying free roll at the box's own frequency pulls it by less, so 1 %
    separates the encounter frequency from the wave's (28 % away) by far."""
    from hullsim.hull import load_hull
    from hullsim.models.simulate import simulate

    hull = load_hull("box-2to1", stations=4)
    T, U = 8.0, 5.0
    wave = waves.sea(1.0, T, 135.0, speed=U)
    we = wave.encounter_omega
    assert we == pytest.approx(omega_e_formula(T, 135.0, U), rel=1e-12)
    duration = 40 * 2 * math.pi / we
    sim = simulate(hull, wave, ["coupled"], duration, 0.05)
    run = sim.runs["coupled"]
    assert not run.capsized
    t = run.columns["t_s"]
    sel = t >= t[-1] - 16 * 2 * math.pi / we
    lo, hi = 0.5 * we, 1.5 * we
    for col in ("heave_m", "roll_deg"):
        f = _peak_frequency(t[sel], run.columns[col][sel], lo, hi)
        assert f == pytest.approx(we, rel=0.01), col
    assert run.summary["steady_window_s"] == pytest.approx(3 * 2 * math.pi / we, rel=1e-12)


def test_hull_basin_is_forced_at_the_encounter_frequency(capsys):
    """``basin HULL --speed``: the canonical forcing frequency is omega_e / omega_n, and the
    JSON states the speed, the encounter frequency and period and the convention."""
    T, U, mu = 8.0, 3.0, 120.0
    argv = ["basin", "box-2to1", "--stations", "4", "--wave-height", "1", "--wave-period", "8"]
    code = main([*argv, "--heading", "120", "--speed", "3", "--grid", "5", "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    d = json.loads(out)
    we = omega_e_formula(T, mu, U)
    assert d["encounter_frequency_rad_s"] == pytest.approx(we, rel=1e-12)
    assert d["encounter_period_s"] == pytest.approx(2 * math.pi / we, rel=1e-12)
    assert d["speed_m_s"] == U and "trim fixed" in d["degrees_of_freedom"]
    cp = d["canonical_parameters"]
    assert cp["omega"] * cp["omega_n"] == pytest.approx(we, rel=1e-12)


def test_excitation_direct_roll_forcing_goes_with_the_encounter_frequency(capsys):
    """The Froude-Krylov pressure keeps its earth-frame amplitude; -I phi'' at the moving
    hull goes with omega_e^2 (phi'' = (A_h/g) omega_e^2 sin ...), so its ratio to the
    zero-speed value is (omega_e/omega)^2."""
    argv = ["excitation", "box-2to1", "--stations", "4", "--wave-height", "1"]
    argv += ["--wave-period", "6", "--heading", "135", "--json"]
    res = []
    for speed in ("0", "4"):
        assert main([*argv, "--speed", speed]) == 0
        res.append(json.loads(capsys.readouterr().out))
    we, w = omega_e_formula(6.0, 135.0, 4.0), 2 * math.pi / 6.0
    d0, d1 = (r["direct_forcing_relative_roll_Nm"]["amplitude"] for r in res)
    assert d1 / d0 == pytest.approx((we / w) ** 2, rel=1e-12)
    assert res[1]["parts"] == res[0]["parts"]
    assert res[1]["wave"]["encounter_frequency_rad_s"] == pytest.approx(we, rel=1e-12)


# ------------------------------------------------------------------------ a pulse met under way


BOX = ["box-2to1", "--stations", "4"]


def _run(capsys, argv):
    code = main(argv)
    return code, capsys.readouterr().err


def _omega_e(T: float, heading_deg: float, U: float) -> float:
    w = 2 * math.pi / T
    return w - w * w / G * U * math.cos(math.radians(heading_deg))  # deep water


@pytest.mark.parametrize("command", ["simulate", "validate"])
def test_a_pulse_the_ship_overtakes_is_refused(capsys, command):
    """Overtaking the waves (omega_e < 0) the ship never meets a pulse counted in encounter
    cycles: it ran in calm water (max roll 0).  omega_e = omega - k U cos(heading)."""
    argv = [command, *BOX, "--wave-height", "1", "--wave-period", "8", "--pulse-cycles", "3"]
    argv += ["--heading", "30", "--speed", "25", "--duration", "4", "--dt", "0.05"]
    code, err = _run(capsys, argv)
    we = _omega_e(8.0, 30.0, 25.0)
    assert we < 0
    assert_one_line(code, err, "--pulse-cycles", "--speed 25", f"{we:.4g} rad/s", "never meets")


RUN = ["--duration", "4", "--dt", "0.05", "--model", "reduced"]


def test_a_pulse_met_too_slowly_is_refused(capsys):
    """Riding nearly with the wave (U cos(heading) near the phase speed g / omega) the
    encounter period is past the 1000 s of ENCOUNTER_PERIOD."""
    U = G / (2 * math.pi / 8.0) / math.cos(math.radians(30.0))  # omega_e = 0
    argv = ["simulate", *BOX, "--wave-height", "1", "--wave-period", "8", "--pulse-cycles", "3"]
    argv += ["--heading", "30", "--speed", f"{U:.4f}", *RUN]
    assert 2 * math.pi / abs(_omega_e(8.0, 30.0, round(U, 4))) > 1000.0
    assert_one_line(*_run(capsys, argv), "--pulse-cycles", "encounter period", "outside")


def test_a_pulse_met_head_on_still_runs():
    w = waves.pulse(1.0, 8.0, 3.0, 150.0, speed=5.0)
    assert w.encounter_omega == pytest.approx(_omega_e(8.0, 150.0, 5.0), rel=1e-12)
