"""Malformed input on the surface added since issue 10 (helper "robust", s4).

One test per class of defect the s4 corpus found: the command line ends in exit status 2
and one stderr line naming the option and the problem (``assert_one_line``), the library
in one :class:`HullsimError`; what is accepted is checked against the physics.  Runs are
short (box-2to1 on 4 stations, a few seconds of simulated time).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_cli_errors import assert_one_line

import hullsim
from hullsim import limits, waves
from hullsim.errors import HullsimError
from hullsim.ui.cli import main

G = 9.80665
BOX = ["box-2to1", "--stations", "4"]
RUN = ["--duration", "4", "--dt", "0.05", "--model", "reduced"]


def _run(capsys, argv):
    code = main(argv)
    return code, capsys.readouterr().err


@pytest.fixture(scope="module")
def box():
    return hullsim.load_hull("box-2to1", stations=4)


# ----------------------------------------------------------------- headings


@pytest.mark.parametrize(
    "argv",
    [
        ["simulate", *BOX, "--wave-height", "1", "--wave-period", "8", *RUN],
        ["excitation", *BOX, "--wave-height", "1", "--wave-period", "8"],
        ["gz", *BOX, "--wave-height", "1", "--wave-length", "40", "--wave-phases", "4"],
    ],
    ids=["simulate", "excitation", "gz"],
)
@pytest.mark.parametrize("heading", ["1e300", "-1e17"])
def test_a_heading_too_large_to_take_modulo_360_is_refused(capsys, argv, heading):
    """1e300 degrees has no direction left (a float step there is many turns)."""
    assert_one_line(*_run(capsys, [*argv, "--heading", heading]), "--heading", "outside")


def test_a_heading_within_the_limit_is_the_direction_modulo_360():
    """1e6 deg = 2777 turns + 280 deg: the same sea as 280 deg, to the rounding of 1e6."""
    a, b = waves.regular(1.0, 9.0, 1.0e6), waves.regular(1.0, 9.0, 280.0)
    x, y = np.array([3.0, -20.0]), np.array([7.0, 1.5])
    assert np.abs(a.elevation(x, y, 1.3) - b.elevation(x, y, 1.3)).max() <= 1e-9


# ----------------------------------------------------------------- a pulse under way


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


# ----------------------------------------------------------------- gravity of a sea


@pytest.mark.parametrize("g", [0.0, -9.8, math.nan, math.inf, 1e9, "9.8", None])
def test_gravity_of_a_sea_is_checked(g):
    for make in (
        lambda: hullsim.sea(1.0, 8.0, g=g),
        lambda: hullsim.sea(1.0, 8.0, spectrum="pm", seed=1, g=g),
        lambda: waves.pulse(1.0, 8.0, 3.0, g=g),
        lambda: waves.container(1.0, 8.0, g=g),
    ):
        with pytest.raises(HullsimError, match="^g "):
            make()


def test_gravity_within_range_sets_the_dispersion():
    """The Moon's 1.62 m/s^2: deep water k = omega^2 / g."""
    assert hullsim.sea(1.0, 8.0, g=1.62).k[0] == pytest.approx((2 * math.pi / 8) ** 2 / 1.62)


# ----------------------------------------------------------------- recording frames


def test_a_frame_rate_too_low_for_one_frame_draws_the_first(capsys, tmp_path):
    """1 / (fps dt) past any integer: one frame (t = 0), not an IndexError."""
    from viz.recording import frame_count, frame_indices

    assert frame_count(1001, 0.02, 1e-300) == 1
    assert list(frame_indices(np.arange(1001) * 0.02, 1e-300)) == [0]
    assert frame_count(1001, 0.02, 10.0) == 201  # ceil(1001 / 5): unchanged
    out = tmp_path / "r.rrd"
    argv = ["simulate", *BOX, "--wave-height", "1", "--wave-period", "8", *RUN]
    code, err = _run(capsys, [*argv, "--rrd", str(out), "--fps", "1e-300"])
    assert code == 0, err
    assert out.stat().st_size > 0


# ----------------------------------------------------------------- excitation


def test_excitation_warns_where_the_stations_sample_the_wave_too_coarsely(capsys):
    """Head seas of 1.5 s: lambda = g T^2 / 2 pi = 3.51 m over stations 50 m / 20 = 2.5 m
    apart is 1.4 spacings, below 6; a 8 s wave (100 m) is not warned of."""
    lam = G * 1.5**2 / (2 * math.pi)
    argv = ["excitation", "box-2to1", "--wave-height", "0.2", "--heading", "180"]
    code, err = _run(capsys, [*argv, "--wave-period", "1.5"])
    assert code == 0
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("hullsim: warning:"), err
    assert f"({lam:.4g} m) spans only {lam / 2.5:.3g} station spacings" in lines[0]
    code, err = _run(capsys, [*argv, "--wave-period", "8"])
    assert code == 0 and err == ""


def test_excitation_of_anything_but_a_regular_wave_is_refused(box):
    from hullsim.excitation import excitation_study, excitation_sweep

    with pytest.raises(HullsimError, match="regular wave"):
        excitation_sweep(box, [hullsim.sea(0.0)])  # was an IndexError
    with pytest.raises(HullsimError, match="at least 1"):
        excitation_sweep(box, [])
    with pytest.raises(HullsimError, match="must be a list"):
        excitation_study(box, 1.0, None)  # type: ignore[arg-type]
    with pytest.raises(HullsimError, match="must be a list"):
        excitation_sweep(box, [hullsim.sea(1.0, 8.0)], scales=2.0)  # type: ignore[arg-type]


# ----------------------------------------------------------------- hydrostatics and A5


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda h: hullsim.pose(h, math.nan, 0.0), "^theta must be finite"),
        (lambda h: hullsim.pose(h, 0.0, math.inf), "^v must be finite"),
        (lambda h: hullsim.pose(h, 0.0, 0.0, -1.0), "^ge = -1"),
        (lambda h: hullsim.pose(h, "8", 0.0), "^theta must be a number"),
        (lambda h: hullsim.static_balance(h, math.nan), "^theta must be finite"),
        (lambda h: hullsim.gz_curve(h, ["8"]), "^heel angles must be finite numbers"),
        (lambda h: hullsim.gz_curve(h, [1j]), "^heel angles must be finite numbers"),
        (
            lambda h: hullsim.gz_curve(h, np.zeros(limits.GZ_CURVE_ANGLES.maximum + 1)),
            "above the limit",
        ),
    ],
)
def test_hydrostatics_entry_points_check_their_numbers(box, call, needle):
    with pytest.raises(HullsimError, match=needle):
        call(box)


def test_appendix_entry_points_check_their_inputs(box):
    from hullsim import appendix

    sea = hullsim.sea(1.0, 8.0)
    with pytest.raises(HullsimError, match="^kB = 0"):
        appendix.a5_table([box], kB=0.0)  # was a ZeroDivisionError
    with pytest.raises(HullsimError, match="calm water"):
        appendix.a5_table([box], height=0.0)
    with pytest.raises(HullsimError, match="regular wave"):
        appendix.table1_terms(box, hullsim.sea(0.0))
    with pytest.raises(HullsimError, match="two different scales"):
        appendix.fit_table1(box, sea, [1.0, 1.0])  # a slope of one point
    with pytest.raises(HullsimError, match="^scale factor must be a number"):
        appendix.fit_table1(box, sea, [1.0, None])  # type: ignore[list-item]


# ----------------------------------------------------------------- figure files


@pytest.mark.parametrize("name, says", [("e.pdf", "extension .pdf"), ("e", "no extension")])
def test_a_png_under_another_name_is_warned_of(capsys, tmp_path, name, says):
    """--png plot.pdf writes a PNG (not a PDF): said once the file is written."""
    out = tmp_path / name
    argv = ["excitation", *BOX, "--wave-height", "1", "--wave-period", "8", "--png", str(out)]
    code, err = _run(capsys, argv)
    assert code == 0
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("hullsim: warning:"), err
    assert str(out) in lines[0] and "PNG" in lines[0] and says in lines[0]
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code, err = _run(capsys, [*argv[:-1], str(tmp_path / "E.PNG")])
    assert code == 0 and err == ""


# ------------------------------------------- found by the corpus, fixed by the lead


@pytest.mark.parametrize(
    "spec",
    ["first,,rocking", "first,", ",first", "first, ,rest"],
    ids=["double", "end", "start", "blank"],
)
def test_an_empty_fk_term_is_refused(capsys, spec):
    """An empty item in --fk-terms was dropped silently (first,,rocking ran first,rocking)."""
    argv = ["simulate", *BOX, "--wave-height", "1", "--wave-period", "6", *RUN[:4]]
    code, err = _run(capsys, [*argv, "--model", "fk", "--fk-terms", spec])
    assert_one_line(code, err, "--fk-terms", "an empty term")


SIM = ["simulate", *BOX, "--wave-height", "1", "--wave-period", "6", *RUN]


@pytest.mark.parametrize(
    "argv, opt",
    [(SIM, "--csv"), (SIM, "--rrd"), (["gz", *BOX], "--png"), (["basin", "--grid", "8"], "--npz")],
)
def test_an_empty_output_name_is_refused(capsys, argv, opt):
    """``--png ""`` wrote nothing and said nothing (exit 0); a blank name likewise."""
    for name in ("", "   "):
        code, err = _run(capsys, [*argv, opt, name])
        assert_one_line(code, err, opt, "empty file name")


def test_two_outputs_naming_one_file_are_refused(capsys, tmp_path):
    """``--csv X --rrd X`` wrote the CSV and then the recording over it."""
    out = tmp_path / "run.out"
    argv = ["simulate", *BOX, "--wave-height", "1", "--wave-period", "6", *RUN]
    code, err = _run(capsys, [*argv, "--csv", str(out), "--rrd", str(tmp_path / "." / "run.out")])
    assert_one_line(code, err, "--csv and --rrd", "the same file")
    assert not out.exists()


def test_basin_hull_names_the_wave_option(capsys):
    """basin HULL said "wave height = 1e+300 m" (the library's term) where the user gave
    --wave-height."""
    code, err = _run(
        capsys, ["basin", "trawler", "--wave-height", "1e300", "--wave-period", "5", "--grid", "5"]
    )
    assert_one_line(code, err, "--wave-height", "outside [0, 100] m")


@pytest.mark.parametrize(
    "kw, needle",
    [
        (dict(models=[]), "no model"),
        (dict(models=3), "a name or a list of names"),
        (dict(models=None), "a name or a list of names"),
        (dict(models=["reduced", 2]), "unknown model 2"),
        (dict(initial_roll="5"), "initial"),
        (dict(capsize_angle="1"), "capsize"),
    ],
)
def test_simulate_api_refuses_malformed_arguments(box, kw, needle):
    """hullsim.simulate raised TypeError for these (or returned nothing for no model)."""
    sea = hullsim.sea(height=1.0, period=6.0)
    with pytest.raises(HullsimError, match=needle):
        hullsim.simulate(box, sea, duration=2.0, dt=0.05, **kw)


def test_simulate_api_refuses_a_hull_or_sea_of_the_wrong_kind(box):
    sea = hullsim.sea(height=1.0, period=6.0)
    with pytest.raises(HullsimError, match="hull must be a Hull"):
        hullsim.simulate("box-2to1", sea, duration=2.0, dt=0.05)
    with pytest.raises(HullsimError, match="sea must be a Wave"):
        hullsim.simulate(box, {"height": 1.0}, duration=2.0, dt=0.05)
