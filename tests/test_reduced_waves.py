"""The reduction in waves: the reduced model in a wave along the hull.

The generalised reduced model takes its restoring m g_e G_z(theta, psi) from static
balance in the instantaneous wave along the hull, tabulated over roll and wave phase, and
its forcing from the stations' mean wave angle (:mod:`hullsim.models.reduction`).  Here:
its identity with eq. (30a) in long beam seas, its parametric onset against the
Ince-Strutt chart, the trawler's parametric roll in head seas, the canonical mapping's GM
in waves, and the option and fall-backs.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re

import numpy as np
import pytest
from test_cli_errors import assert_one_line

from hullsim import limits, waves
from hullsim.dynamics.mathieu import mathieu_onset
from hullsim.hull import list_hulls, load_hull
from hullsim.models import MODELS, mapping, reduced, reduction
from hullsim.models.base import Start
from hullsim.models.simulate import prepare, simulate
from hullsim.ui.cli import main


@pytest.fixture(scope="module")
def trawler():
    return load_hull("trawler")


# ------------------------------------------------------------------- identity in beam seas


@pytest.mark.parametrize("name", sorted(list_hulls()))
def test_identity_in_long_beam_seas(name):
    """Every bundled hull, beam seas from either side at two wave lengths: the generalised
    reduced model (the default, along-hull) equals today's (30a) to 1e-12 over 20 roll
    periods.  A wave uniform along the hull takes the midship path itself (no tables)."""
    h = load_hull(name)
    if h.sections.n_stations > 8:  # a generated hull: fewer stations, the same identity
        h = load_hull(name, stations=8)
    for heading, ratio in ((90.0, 0.8), (270.0, 1.6)):
        base = prepare(h, waves.calm(h.g))
        period = ratio * base.lin.roll_period
        lam = h.g * period**2 / (2 * math.pi)
        wave = waves.regular(min(1.0, lam / 40), period, heading, g=h.g)
        assert reduction.plan(wave) == (False, None)  # uniform along the hull
        s = prepare(h, wave)
        assert s._wave_tables is None
        dur = 20 * base.lin.roll_period
        dt = base.lin.roll_period / 100
        start = Start(s.restoring.theta_e + math.radians(3.0))
        runs = {}
        for red in ("along-hull", "midship"):
            s.reduction = red
            runs[red] = MODELS["reduced"].run(s, start, dur, dt)
        a, b = runs["along-hull"].columns, runs["midship"].columns
        for col in ("roll_deg", "abs_roll_deg", "heave_m", "gz_m", "ge_m_s2"):
            assert np.abs(a[col] - b[col]).max() <= 1e-12 * max(1.0, np.abs(b[col]).max()), col
        assert np.abs(b["roll_deg"]).max() > 1.0  # the run rolls


def test_along_hull_tables_in_a_beam_sea_reproduce_30a(trawler):
    """Forced through the tables in a beam sea, the along-hull model is (30a) to 1e-9 rad.

    Every station then has the midship water: the balance in the per-station g_e water
    is the paper's static balance (eq. 10) and M = g_e(psi) G_z(theta) on the same knots
    as today's G_z table; its Fourier series in psi holds g_e(psi) to HARMONIC_FLOOR
    (1e-10 relative).  What is left is that and rounding (measured ~1e-11 rad)."""
    h = trawler
    wave = waves.regular(1.0, 6.0, 90.0, g=h.g)
    s = prepare(h, wave)
    p = reduced.ReducedParams.for_hull(h, s.lin, s.gz_table, s.vs_table, s.theta_lo, s.theta_hi)
    pa = dataclasses.replace(p, waves=reduction.wave_tables(h, wave))
    dur = 20 * s.lin.roll_period
    o1, _ = reduced.integrate(p, wave, math.radians(5), dur, 0.02)
    o2, _ = reduced.integrate(pa, wave, math.radians(5), dur, 0.02)
    assert np.abs(o1[:, reduced.R_TH] - o2[:, reduced.R_TH]).max() < 1e-9
    assert np.abs(o1[:, reduced.R_PHI] - o2[:, reduced.R_PHI]).max() < 1e-10
    assert np.abs(o1[:, reduced.R_HEAVE] - o2[:, reduced.R_HEAVE]).max() < 1e-9
    assert np.abs(o1[:, reduced.R_TH]).max() > math.radians(4)
    # eta and the particle's sway from their series in psi (the sway integrated exactly,
    # today's by Simpson's rule: its error is of order dt^4 omega^5 A / 2880, ~1e-10 m)
    assert np.abs(o1[:, reduced.R_ETA] - o2[:, reduced.R_ETA]).max() < 1e-10
    assert np.abs(o1[:, reduced.R_SWAY] - o2[:, reduced.R_SWAY]).max() < 1e-8
    assert np.abs(o1[:, reduced.R_SWAY]).max() > 0.3


# ------------------------------------------------------------------- the wave tables


def test_head_sea_tables_are_the_per_station_balance(trawler):
    """At a sampled phase the tables give back the static balance of
    :func:`hullsim.stability.balance` in the per-station g_e water (to the spline's
    rounding at a knot), and phi-bar is zero in head seas (no transverse slope)."""
    from hullsim import stability

    h = trawler
    wave = waves.regular(1.0, 4.0, 180.0, g=h.g)
    wt = reduction.wave_tables(h, wave)
    j, th = 5, math.radians(20.0)  # 20 deg is a knot of the 0.25 deg grid
    psi = wt.phases[j]
    cs = reduced._harmonic_row(psi, wt.harmonics)
    from hullsim.core.table import evaluate

    mom = sum(evaluate(c, wt.theta0, wt.h, th) * a for c, a in zip(wt.moment, cs))
    water = stability.wave_water(h, wave, [psi], pressure="ge")
    c = stability.balance(h, [th], water, trim="fixed")
    assert mom == pytest.approx(float(c.gz[0, 0] * water.lever_g[0]), rel=1e-9)
    assert abs(float(wt.series("phi", psi))) < 1e-12
    # the phase the hull sees: psi(t) = k cos(mu) x_mid - omega t
    psi0, rate = reduction.phase_law(h, wave)
    k = float(wave.k[0])
    assert psi0 == pytest.approx(-k * stability.midship(h), rel=1e-14)
    assert rate == -float(wave.omega[0])


def test_phase_count_is_a_limit(trawler):
    wave = waves.regular(1.0, 4.0, 180.0, g=trawler.g)
    with pytest.raises(Exception, match="wave table"):
        reduction.wave_tables(trawler, wave, phases=limits.REDUCTION_PHASES.maximum + 1)
    with pytest.raises(Exception, match="at least"):
        reduction.wave_tables(trawler, wave, phases=2)


# ------------------------------------------------------------------- parametric onset


def test_parametric_onset_against_mathieu(trawler):
    """Head seas at omega_e = 2 omega_roll: the wave height at which the reduced model's
    upright state loses stability (its largest Floquet multiplier leaves the unit circle,
    :mod:`hullsim.dynamics.onset`) equals, to 0.5 %, the Ince-Strutt prediction for the
    same hull's mean GM, GM-in-waves amplitude and linear damping.

    The trawler with 1 % of critical roll damping and no quadratic term (the quadratic
    term has no linear part at the upright state, so it does not move the onset).
    Measured: 1.9533 m against 1.9523 m predicted (0.05 %), where G = 0.198 at beta =
    0.019 and omega = 1.90 (the mean GM in waves, 0.794 m against 0.718 m in still water,
    detunes the ratio from 2); the prediction keeps only the first harmonic of GM."""
    from hullsim.dynamics.onset import model_onset

    hy = dataclasses.replace(trawler.hydro, roll_damping_ratio=0.01, roll_damping_quadratic=0.0)
    h = dataclasses.replace(trawler, hydro=hy)
    period = mapping.linear_coefficients(h).roll_period / 2
    pred = mathieu_onset(h, period, bracket=(1.7, 2.2), rtol=1e-3)
    assert pred["G"] == pytest.approx(pred["G_critical"], rel=1e-2)  # at the H found
    assert pred["omega"] == pytest.approx(2 * math.sqrt(0.7176 / pred["gm_mean_m"]), rel=1e-3)
    sea = lambda H: waves.regular(H, period, 180.0, g=h.g)  # noqa: E731
    onset = model_onset(h, sea, "reduced", 2.5, 64)["onset_height_m"]
    assert onset == pytest.approx(pred["height_m"], rel=5e-3)


# ------------------------------------------------------------- the trawler in head seas


def test_trawler_head_sea_three_models(trawler):
    """The trawler's case (1.8 m, 3.37 s, heading 180, from 5°), 120 s: the midship reduction
    rolls parametrically (~19°), the along-hull reduction and its canonical mapping decay
    as the coupled model does (tests/test_validate_regime.py: 0.024° at 120 s)."""
    wave = waves.regular(1.8, 3.37, 180.0, g=trawler.g)
    th0 = math.radians(5.0)
    with pytest.warns(UserWarning, match="single"):
        sim = simulate(trawler, wave, ["reduced", "canonical"], 120.0, 0.02, th0)
    mid = simulate(trawler, wave, ["reduced"], 120.0, 0.02, th0, reduction="midship")
    assert mid.runs["reduced"].summary["roll_amplitude_deg"] > 15.0
    assert sim.runs["reduced"].summary["roll_amplitude_deg"] < 0.1
    assert sim.runs["canonical"].summary["roll_amplitude_deg"] < 0.1
    cp = sim.setup.canonical
    gm = cp.gm_in_waves
    # on a crest GM falls, in a trough it rises; the mean over the period is above still water
    assert gm["min_m"] < gm["still_water_m"] < gm["max_m"]
    assert gm["representable"] is False and "harmonic" in gm["reason"]
    assert cp.reduction == "along-hull" and cp.F == 0.0  # head seas: no direct forcing


def test_validate_trawler_names_no_disagreement_along_the_hull(capsys):
    argv = [
        "validate", "trawler", "--wave-height", "1.8", "--wave-period", "3.37",
        "--heading", "180", "--initial-roll", "5", "--duration", "120",
    ]  # fmt: skip
    assert main([*argv, "--json"]) == 0
    out = capsys.readouterr()
    d = json.loads(out.out)
    assert d["reduction"] == "along-hull" and d["motion_disagreement"] is False
    assert d["reduction_holds"] is True
    assert d["gm_in_waves"]["representable"] is False
    assert "cannot represent" in out.err
    assert main(argv) == 0
    text = capsys.readouterr().out
    pct = [float(v) for v in re.findall(r"([-+]?\d+(?:\.\d+)?) %", text)]
    assert pct and max(abs(p) for p in pct) <= 1000
    assert "MOTION DISAGREEMENT" not in text


# ------------------------------------------------------------------- the canonical mapping


def test_mapping_gm_in_waves(trawler):
    """Beam seas: the mapping is (34a)/(35a) exactly.  A head sea of moderate height at
    lambda = L: G is the GM-in-waves amplitude over the mean GM, one harmonic."""
    r = mapping.restoring_fit(trawler)
    lin = mapping.linear_coefficients(trawler, r)
    beam = waves.regular(1.0, 6.0, 90.0, g=trawler.g)
    a = mapping.canonical_parameters(trawler, beam, r, lin)
    b = mapping.canonical_parameters(trawler, beam, r, lin, reduction="midship")
    assert a == b and a.gm_in_waves is None
    lam = 23.5
    head = waves.regular(lam / 40, math.sqrt(2 * math.pi * lam / trawler.g), 180.0, g=trawler.g)
    c = mapping.canonical_parameters(trawler, head, r, lin)
    gm = c.gm_in_waves
    assert gm["representable"] is True and gm["higher_harmonics_ratio"] < 0.25
    assert c.G == pytest.approx(gm["amplitude_m"] / gm["mean_m"], rel=1e-12)
    assert c.omega_n == pytest.approx(math.sqrt(c.stiffness / (trawler.inertia + lin.a44)))
    assert gm["min_m"] == pytest.approx(gm["mean_m"] - gm["amplitude_m"], rel=0.05)
    # the midship form would put the whole midship g_e variation in G
    m = mapping.canonical_parameters(trawler, head, r, lin, reduction="midship")
    assert m.G == pytest.approx(-head.accel_amplitudes[1] / trawler.g, rel=1e-12)


# ------------------------------------------------------------------- options and fall-backs


def test_irregular_head_sea_falls_back_with_a_note(trawler):
    sea = waves.irregular(1.0, 5.0, heading_deg=180.0, seed=1, g=trawler.g)
    sim = simulate(trawler, sea, ["reduced"], 10.0, 0.02)
    notes = " ".join(sim.runs["reduced"].notes)
    assert "needs a regular wave" in notes and "midship reduction is used" in notes
    assert sim.to_json()["reduction"] == "along-hull"


@pytest.mark.parametrize("value", ["bogus", "", "MIDSHIP"])
def test_bad_reduction_is_one_line(capsys, value):
    code = main(["simulate", "trawler", "--wave-height", "1", "--wave-period", "4",
                 "--duration", "1", "--reduction", value])  # fmt: skip
    assert_one_line(code, capsys.readouterr().err, "--reduction", "must be one of")


def test_no_balance_in_the_wave_falls_back_with_a_note(trawler, monkeypatch):
    """Where the balance in the wave fails at some roll and phase, the reduced and canonical
    models take the midship form and say why; the coupled model still runs."""
    from hullsim.errors import HullsimError

    def fail(*a, **k):
        raise HullsimError("static balance at 170 deg heel (wave phase 3): did not converge")

    monkeypatch.setattr(reduction, "wave_tables", fail)
    wave = waves.regular(1.0, 4.0, 180.0, g=trawler.g)
    sim = simulate(trawler, wave, ["reduced", "canonical"], 5.0, 0.02)
    notes = " ".join(sim.runs["reduced"].notes)
    assert "not possible in this sea" in notes and "170 deg" in notes
    assert sim.setup.canonical.reduction == "midship"
