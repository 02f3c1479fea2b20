"""One sea for every model: where and how each model samples the wave along and across the
hull.

Along the hull a station does not surge: the water at a station is the water at its own x
(Eulerian in x); across the hull the hull follows the surface particle (the paper's frame in
beam seas).  Every model samples a station's wave at the centre of its integration cell
(``hull.sections.cell_centres``).  With its heave and sway slaved to the static balance
the coupled model is then the reduced model along the hull.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import hullsim
from hullsim import stability, waves
from hullsim.core import fk as core_fk
from hullsim.hydrostatics import static_balance
from hullsim.models import coupled as cm
from hullsim.models import mapping, reduction
from hullsim.models.simulate import simulate

G = 9.80665


@pytest.fixture(scope="module")
def trawler():
    return hullsim.load_hull("trawler")


def _steep(ka: float, period: float, heading: float, speed: float = 0.0) -> waves.Wave:
    """A deep-water regular wave of steepness k A = ka."""
    k = (2.0 * math.pi / period) ** 2 / G
    return waves.regular(2.0 * ka / k, period, heading, speed=speed)


# ------------------------------------------------------------------- the label rule


@pytest.mark.parametrize("heading", [180.0, 135.0, 60.0])
def test_labels_keep_the_station_x_and_find_the_particle_across(heading):
    """The label of the water at (x, y) is (x, a_y): x the point's own (no surge), a_y
    the transverse label of the surface particle now at y across x, so that a_y +
    xi_y(x, a_y, t) = y to rounding (the residual of Newton's method, 1e-10 m here on
    orbits of 1 m)."""
    w = _steep(0.3, 4.0, heading)
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-20, 20, 40), rng.uniform(-5, 5, 40)
    for t in (0.0, 1.7, 9.2):
        lab = w.labels(x, y, t)
        assert np.array_equal(lab[:, 0], x)  # copied, not computed: bit for bit
        back = lab[:, 1] + w.displacement(x, lab[:, 1], t)[:, 1]
        np.testing.assert_allclose(back, y, rtol=0, atol=1e-10)


# ------------------------------------------------------------------- the mean level


def _period_mean(f, period: float, n: int = 64) -> float:
    """Mean over one period of a smooth periodic f(t) by n equally spaced samples (the
    trapezoidal rule, exact for harmonics below n: here to rounding)."""
    return float(np.mean([f(period * i / n) for i in range(n)]))


@pytest.mark.parametrize("ka", [0.1, 0.2, 0.3])
@pytest.mark.parametrize("heading", [180.0, 150.0, 135.0, 90.0])
def test_mean_surface_at_a_fixed_station_is_the_still_water(trawler, ka, heading):
    """The time mean of the surface elevation at a fixed station (x fixed; across the hull
    the hull on the particle, as the free hull rides it) is the still-water level, to
    1e-3 A, for k A up to 0.3, in what each model uses: the coupled (and fk) model's wave
    at the label of :func:`hullsim.waves.Wave.labels`, the reduced model's tables
    (:func:`hullsim.stability.wave_water`), the fk model's exact surface at the station
    (:func:`hullsim.core.fk.elevations`, at the earth point: its pressure is the Eulerian
    field).  Evaluated at the full 2-D label (a station surging with its particle) the
    coupled model's mean was the Gerstner trochoid's, -k A^2 cos^2(mu) / 2 (-0.15 A at
    k A = 0.3 in head seas): that is what the tolerance rules out."""
    w = _steep(ka, 3.4, heading)
    a, per = float(w.amp[0]), 3.4
    comp, pulse = w.arrays
    xs = trawler.sections.cell_centres
    for x in (xs[0], 0.0, xs[-1]):
        # the particle of transverse label 0 at the station: where the hull is across
        def y_p(t, x=x):
            return float(w.displacement(x, 0.0, t)[0, 1])

        def coupled(t, x=x):
            lab = w.labels(x, y_p(t), t)
            return float(w.kinematics(lab[:, 0], lab[:, 1], t)[0, waves.ETA])

        def fk(t, x=x):
            out = np.empty(1)
            core_fk.elevations(comp, pulse, float(x), t, 0.0, 1.0, 1, out)
            return float(out[0])

        assert abs(_period_mean(coupled, per)) <= 1e-3 * a
        assert abs(_period_mean(fk, per)) <= 1e-3 * a
    psi = 2.0 * np.pi * np.arange(64) / 64
    eta = stability.wave_water(trawler, w, psi).eta
    assert np.abs(eta.mean(axis=0)).max() <= 1e-3 * a


def test_models_mean_level_in_a_head_sea_run(trawler):
    """The same from the models' own runs: the midship elevation of the coupled, fk and
    reduced models over whole periods of a run in a steep head sea (k A = 0.3, 3.4 s) is
    the still water to 1e-3 A (the coupled model sampling the wave at the wrong level gave a
    mean of -0.15 A, -0.177 m on the trawler at H = 2 m)."""
    w = _steep(0.3, 3.4, 180.0)
    a, per, n = float(w.amp[0]), 3.4, 64
    dt = per / n
    sim = simulate(trawler, w, ["coupled", "fk", "reduced"], 6 * per, dt, 0.0)
    for name, run in sim.runs.items():
        eta = run.columns["eta_m"][n : 6 * n]  # whole periods, the first left out
        assert abs(float(np.mean(eta))) <= 1e-3 * a, name


# ------------------------------------------------------------------- one x per station


def test_every_model_samples_a_station_at_its_cell_centre(trawler):
    """The one rule: a station's wave is sampled at the centre of its integration cell (the
    station itself but for the trawler's two end stations, half cells of the offsets
    table: -11 and 10.625 m against stations at -12 and 11.5 m).  The coupled and fk
    kernels get those x; the reduced tables' eta is the closed form at them (1e-12 m); and
    the coupled model's forces at a slaved state (heave at static balance) are the
    reduced tables' balance: the heave force equals m times the mean vertical g_e to the
    balance's tolerance and the roll moment the table's sample M(theta, psi) to 1e-9 of
    g GM (at the 1 m shift of the end stations it would differ by ~1e-3)."""
    sec = trawler.sections
    xc = sec.cell_centres
    assert (xc[0], xc[-1]) == (-11.0, 10.625) and (sec.x[0], sec.x[-1]) == (-12.0, 11.5)
    lin = mapping.hull_linear_coefficients(trawler)
    p = cm.params_for(trawler, lin)
    assert np.array_equal(p.xs, xc)
    w = waves.regular(1.5, 3.4, 150.0, g=trawler.g)
    a, kx = float(w.amp[0]), float(w.k[0] * math.cos(w.heading[0]))
    psi = np.array([0.3, 2.1])
    water = stability.wave_water(trawler, w, psi, pressure="ge")
    xm = stability.midship(trawler)
    want = a * np.cos(kx * (xc[None, :] - xm) + psi[:, None])
    np.testing.assert_allclose(water.eta, want, rtol=0, atol=1e-12)
    # the slaved coupled model against the tables in a head sea
    w = waves.regular(2.0, 3.4, 180.0, g=trawler.g)
    tab = reduction.wave_tables(trawler, w)
    model = cm.Coupled(dataclasses.replace(p, slaved=True), w)
    g_gm = mapping.hull_restoring_fit(trawler).c / trawler.mass  # g GM, the scale of M per radian
    for j in (0, 5, 17):
        t = (tab.phases[j] - tab.psi0) / tab.rate  # the time the hull meets phase psi_j
        for i in (720 + 20, 720 + 60):  # 5 and 15 degrees on the table's grid
            th = tab.thetas[i]
            st = model.initial_state(th, float(static_balance(trawler, th)), t)
            _, _, (fy, fz, mom) = model.rhs(t, st)
            assert -mom / trawler.mass == pytest.approx(tab.samples[j, i], abs=1e-9 * g_gm)


# ------------------------------------------------------------------- slaved heave and sway


def _slaved_run(hull, wave, theta0, duration, dt):
    p = dataclasses.replace(
        cm.params_for(hull, mapping.hull_linear_coefficients(hull)), slaved=True
    )
    model = cm.Coupled(p, wave)
    out, status = model.integrate(
        model.initial_state(theta0, float(static_balance(hull, theta0))), duration, dt
    )
    assert status == cm.OK
    return out[:, cm.C_T], out[:, cm.C_REL]


def test_slaved_coupled_rolls_as_the_reduced_model_in_head_seas():
    """With its heave and sway slaved to the static balance the coupled model is the
    reduced model along the hull: the trawler at KG 3.3 m in 2 m, 4.5 s head seas rolls
    parametrically to the same steady amplitude, within 1 % (measured 0.013 %: 22.908°
    against 22.905°, the reduced tables' interpolation in roll and phase), where the free
    coupled model, whose heave is dynamic, rolls 18.7°."""
    hull = hullsim.load_hull("trawler", kg=3.3)
    w = waves.regular(2.0, 4.5, 180.0, g=hull.g)
    th0, dur, dt = math.radians(5.0), 300.0, 0.02
    t, roll = _slaved_run(hull, w, th0, dur, dt)
    red = simulate(hull, w, ["reduced"], dur, dt, th0).runs["reduced"]
    last = t >= dur - 3 * 4.5
    amp = 0.5 * (roll[last].max() - roll[last].min())
    assert math.degrees(amp) > 15.0  # steady parametric roll, not a decay
    assert math.degrees(amp) == pytest.approx(red.summary["roll_amplitude_deg"], rel=0.01)


def _growth(t, roll, period):
    """Growth rate of a small roll, 1/s, from the largest |roll| over two subharmonic
    periods (4 encounter periods) after 80 periods and at the end: the subdominant
    Floquet mode has decayed by e^-5 at 80 periods (the two exponents sum to -2 zeta
    omega_n), and windows of whole periods of the mode compare the same phase."""
    th = np.abs(roll)

    def amp(t1):
        return th[(t >= t1 - 4 * period) & (t <= t1)].max()

    return math.log(amp(t[-1]) / amp(80 * period)) / (t[-1] - 80 * period)


def _onset(rate, lo, hi, steps):
    """Bisection on the sign of the growth rate (decay below, growth above)."""
    assert rate(lo) < 0 < rate(hi)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if rate(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


@pytest.mark.slow
def test_slaved_coupled_has_the_reduced_parametric_onset():
    """The parametric-roll onset of the slaved coupled model is the reduced model's, within
    1 %, both by direct simulation (growth above, decay below, from 1e-6 rad over 200
    encounter periods): the trawler at 1 % roll damping in head seas at omega_e = 2
    omega_roll.  Measured 1.9545 m against 1.9533 m (0.06 %; the bisection resolves 0.8
    mm, 0.04 %); the Mathieu estimate is 1.9523 m."""
    tr = hullsim.load_hull("trawler")
    hy = dataclasses.replace(tr.hydro, roll_damping_ratio=0.01, roll_damping_quadratic=0.0)
    hull = dataclasses.replace(tr, hydro=hy)
    per = mapping.hull_linear_coefficients(hull).roll_period / 2
    dt, dur = per / 160, 200 * per

    def slaved(h):
        return _growth(
            *_slaved_run(hull, waves.regular(h, per, 180.0, g=hull.g), 1e-6, dur, dt), per
        )

    def reduced(h):
        run = simulate(hull, waves.regular(h, per, 180.0, g=hull.g), ["reduced"], dur, dt, 1e-6)
        c = run.runs["reduced"].columns
        return _growth(c["t_s"], np.radians(c["roll_deg"]), per)

    h_s = _onset(slaved, 1.90, 2.00, 7)
    h_r = _onset(reduced, 1.90, 2.00, 7)
    assert h_s == pytest.approx(h_r, rel=0.01)
