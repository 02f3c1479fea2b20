"""Coupled heave-sway-roll model (eqs 25-28): calm-water periods, energy, reduction, container."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hullsim.hydrostatics as hs
from hullsim import waves
from hullsim.hull import load_hull
from hullsim.models import coupled, mapping


def _model(hull, wave, **kw):
    r = mapping.restoring_fit(hull)
    lin = mapping.linear_coefficients(hull, r)
    return coupled.Coupled(coupled.params_for(hull, lin, **kw), wave), lin


def _period(t, x):
    """Mean period from the upward zero crossings of x (linear interpolation)."""
    x = x - x.mean()
    i = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    tc = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return (tc[-1] - tc[0]) / (len(tc) - 1)


@pytest.mark.parametrize(
    "name", ["box-2to1", "box-wide", "semicircle", "vee", "trawler", "wigley", "catamaran"]
)
def test_calm_water_periods_linear_theory(name):
    """Roll 2 pi sqrt((I+a44)/(m g GM)) and heave 2 pi sqrt((m+a33)/(rho g A_wp)) within 1 %."""
    hull = load_hull(name)
    c, lin = _model(hull, waves.calm(), damping=False)
    up = hs.upright(hull)
    hy = hull.hydro
    t_roll = (
        2
        * math.pi
        * math.sqrt(hull.inertia * (1 + hy.added_inertia_roll) / (hull.mass * hull.g * up.gm))
    )
    t_heave = (
        2
        * math.pi
        * math.sqrt(
            hull.mass * (1 + hy.added_mass_heave) / (hull.rho * hull.g * up.waterplane_area)
        )
    )
    v0 = hs.static_balance(hull, 0.0)
    # roll: 0.5 degree free decay (no damping); heave: 1 cm drop
    out, st = c.integrate(
        c.initial_state(math.radians(0.5), hs.static_balance(hull, 0.0087)),
        12 * t_roll,
        t_roll / 400,
    )
    assert st == coupled.OK
    p_roll = _period(out[:, 0], out[:, coupled.C_REL])
    out, st = c.integrate(c.initial_state(0.0, v0 + 0.01), 12 * t_heave, t_heave / 400)
    p_heave = _period(out[:, 0], out[:, coupled.C_Z])
    print(f"{name}: roll period error {p_roll / t_roll - 1:.2e}, heave {p_heave / t_heave - 1:.2e}")
    assert p_roll == pytest.approx(t_roll, rel=0.01)
    assert p_heave == pytest.approx(t_heave, rel=0.01)
    assert np.abs(out[:, coupled.C_TH]).max() < 1e-12  # a symmetric hull heaves without roll


def test_energy_conservation_100_roll_periods():
    """Calm water, no damping, box released at 20° at static balance, dt = 0.04 s.

    E - E_eq (kinetic energy with added mass, plus m g z + U of eqs 6-7) is conserved
    to 1e-6 relative over 100 roll periods.
    """
    hull = load_hull("box-2to1")
    c, lin = _model(hull, waves.calm(), damping=False)
    th0 = math.radians(20.0)
    s0 = c.initial_state(th0, hs.static_balance(hull, th0))
    out, st = c.integrate(s0, 100 * lin.roll_period, 0.04)
    assert st == coupled.OK
    e = c.energy(out[::10])
    eq_row = np.zeros((1, coupled.C_NCOL))
    eq_row[0, coupled.C_Z] = hs.static_balance(hull, 0.0)
    e_eq = c.energy(eq_row)[0]
    drift = np.abs(e - e[0]).max() / (e[0] - e_eq)
    out2, _ = c.integrate(s0, 100 * lin.roll_period, 0.08)
    e2 = c.energy(out2[::5])
    drift2 = np.abs(e2 - e2[0]).max() / (e2[0] - e_eq)
    print(
        f"energy drift over 100 roll periods: {drift2:.3g} at dt = 0.08 s, {drift:.3g} at "
        f"0.04 s (order {math.log2(drift2 / drift):.2f})"
    )
    assert drift < 1e-6
    assert math.log2(drift2 / drift) > 3.5  # RK4's dissipation, not a modelling leak
    # the hull really does roll through large angles and heave
    assert np.abs(out[:, coupled.C_REL]).max() == pytest.approx(th0, rel=1e-3)


def test_order_of_convergence_rk4():
    """The error at a fixed time falls as dt^4 (measured against dt/8)."""
    hull = load_hull("box-2to1")
    c, lin = _model(hull, waves.regular(2.0, 9.0, 90.0))
    th0 = math.radians(20.0)
    s0 = c.initial_state(th0, hs.static_balance(hull, th0))
    T = 30.0
    ref, _ = c.integrate(s0, T, 0.025)
    errs = []
    for dt in (0.4, 0.2, 0.1):
        out, _ = c.integrate(s0, T, dt)
        errs.append(np.abs(out[-1, 1:7] - ref[-1, 1:7]).max())
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    print(f"RK4 errors {errs}, orders {orders}")
    assert orders.min() > 3.7


@pytest.mark.parametrize("heading", [90.0, 270.0])
def test_force_level_reduction_to_eqs_25_28(heading):
    """At the water particle, zero added mass: forces equal (25)-(28) with R, M of the pose.

    m (y'' - a_p) = (R - m) g_e n (25, 26) and (theta_a'' - phi'') = -M g_e / I - phi''
    (27, 28), with R and M from :func:`hullsim.hydrostatics.pose` and from an
    independent shapely clip of the sections.
    """
    from shapely.geometry import Polygon

    hull = load_hull("box-2to1", tcg=-0.2)
    wave = waves.regular(3.0, 8.0, heading)
    c, _ = _model(hull, wave, added_mass=False, damping=False)
    rng = np.random.default_rng(3)
    for _ in range(6):
        t = rng.uniform(0, 8)
        rel = rng.uniform(-0.6, 0.6)
        v = hs.static_balance(hull, rel) + rng.uniform(-0.4, 0.4)
        rf = wave.roll_field(0.0, 0.0, t)[0]
        kin = wave.kinematics(0.0, 0.0, t)[0]
        phi, ge = rf[waves.PHI], rf[waves.GE]
        # on the particle of label 0: the model takes the wave at the label of the
        # particle that is where the hull is (hullsim.waves.labels)
        y_p = wave.displacement(0.0, 0.0, t)[0, 1]
        state = np.array(
            [
                y_p,
                kin[waves.ETA] + v / math.cos(phi),
                rel + phi,
                kin[waves.UY],
                kin[waves.UZ],
                rf[waves.PHI1],
            ]
        )
        acc, diag, _ = c.rhs(t, state)
        p = hs.pose(hull, rel, v, ge)
        m = hull.mass
        n_e = np.array([-math.sin(phi), math.cos(phi)])
        rhs25 = (p.buoyancy - m * ge) * n_e / m
        lhs = acc[:2] - np.array([kin[waves.AY], kin[waves.AZ]])
        np.testing.assert_allclose(lhs, rhs25, rtol=0, atol=1e-9 * ge)
        rel_acc = acc[2] - rf[waves.PHI2]
        assert rel_acc == pytest.approx(-p.moment / hull.inertia - rf[waves.PHI2], abs=1e-9)
        # independent check of R and M: shapely half-plane clip of every section
        W = 0.0
        Mb = 0.0
        n_h = np.array([math.sin(rel), math.cos(rel)])
        G = np.array([hull.tcg, hull.kg])
        t_h = np.array([n_h[1], -n_h[0]])
        big = 100.0
        base = G - v * n_h
        half = Polygon(
            [
                base + big * t_h,
                base - big * t_h,
                base - big * t_h - big * n_h,
                base + big * t_h - big * n_h,
            ]
        )
        for w, poly in zip(hull.sections.weight, hull.sections.polygons):
            wet = poly.intersection(half)
            if wet.area > 0:
                W += w * wet.area
                b = np.array(wet.centroid.coords[0]) - G
                Mb += w * wet.area * (b[0] * n_h[1] - b[1] * n_h[0])
        assert W * hull.rho * ge == pytest.approx(p.buoyancy, rel=1e-9)
        assert hull.rho * ge * Mb == pytest.approx(-p.moment, rel=1e-9, abs=1e-9 * m * ge)


def test_container_experiment_no_heave_relative_to_water():
    """§2.8: a vertical oscillation of g alone makes no heave relative to the water."""
    hull = load_hull("box-2to1")
    H, T = 4.0, 5.0  # accelerations up to 0.32 g
    wave = waves.container(H, T)
    c, _ = _model(hull, wave)
    v0 = hs.static_balance(hull, 0.0)
    gaps = []
    for dt in (0.02, 0.01):
        out, st = c.integrate(c.initial_state(0.0, v0), 20 * T, dt)
        assert st == coupled.OK
        rel_heave = out[:, coupled.C_Z] - out[:, coupled.C_ETA] - v0
        gaps.append(np.abs(rel_heave).max())
    print(f"container: max relative heave {gaps} m at dt = 0.02, 0.01 s for A = {H / 2} m")
    # what is left is the integrator's truncation error: 1e-8 of A, and it goes as dt^4
    assert gaps[0] < 1e-7 * H / 2
    assert math.log2(gaps[0] / gaps[1]) > 3.5
    assert np.abs(out[:, coupled.C_TH]).max() < 1e-12
    assert np.abs(out[:, coupled.C_Y]).max() < 1e-12
    # while the hull itself moves up and down with the container
    assert np.ptp(out[:, coupled.C_Z]) == pytest.approx(H, rel=1e-3)


def test_oblique_sea_stations_see_their_own_phase():
    """In an oblique sea the stations' surfaces differ: forces differ from a beam sea's."""
    hull = load_hull("wigley")
    beam, _ = _model(hull, waves.regular(2.0, 8.0, 90.0))
    obl, _ = _model(hull, waves.regular(2.0, 8.0, 45.0))
    assert obl._spatial and not beam._spatial
    v0 = hs.static_balance(hull, 0.0)
    s_b = beam.initial_state(0.0, v0)
    s_o = obl.initial_state(0.0, v0)
    ab, _, _ = beam.rhs(1.0, s_b)
    ao, _, _ = obl.rhs(1.0, s_o)
    assert not np.allclose(ab, ao)
    # with the wave travelling along the hull (0°) a symmetric hull gets no roll or sway
    head, _ = _model(hull, waves.regular(2.0, 8.0, 0.0))
    out, st = head.integrate(head.initial_state(0.0, v0), 20.0, 0.05)
    assert np.abs(out[:, coupled.C_TH]).max() < 1e-12
    assert np.abs(out[:, coupled.C_Y]).max() < 1e-12


def test_coupled_and_reduced_part_as_amplitude_squared():
    """Same wave field, same start, same damped quantities: the coupled and
    reduced roll amplitudes differ only by the dynamic (non-static-balance) heave and sway,
    which for a symmetric hull is second order in the amplitude, and smaller when heave is
    faster than roll.  The heights give gaps of 1e-7 to 1e-3, well above the RK4 and
    sampling error of the amplitudes (the exponent at H = 0.1/0.2 m on the stiff-heave
    hull, a gap of 1e-8, still carries a constant part of that error: 2.3).
    """
    from hullsim.models import simulate

    gaps = {}
    for kg in (3.6, 4.1):
        h = load_hull("box-2to1", kg=kg)
        r = mapping.restoring_fit(h)
        lin = mapping.linear_coefficients(h, r)
        ratio = lin.omega_heave / lin.omega_roll
        T = 1.1 * lin.roll_period
        for H in (0.4, 0.8):
            sim = simulate.simulate(
                h, waves.regular(H, T, 90.0), ["coupled", "reduced"], duration=40 * T, dt=T / 400
            )
            a = sim.runs["coupled"].summary["roll_amplitude_deg"]
            b = sim.runs["reduced"].summary["roll_amplitude_deg"]
            gaps[(round(ratio, 2), H)] = abs(a - b) / b
    print(f"relative roll-amplitude gap coupled vs reduced (heave/roll frequency ratio, H): {gaps}")
    (r1, r2) = sorted({k[0] for k in gaps})
    for rr in (r1, r2):
        assert math.log2(gaps[(rr, 0.8)] / gaps[(rr, 0.4)]) == pytest.approx(2.0, abs=0.05)
    assert gaps[(r2, 0.4)] < gaps[(r1, 0.4)] / 4


def test_sway_damping_acts_on_motion_relative_to_the_water():
    """A hull pushed sideways at v0 drifts v0 tau (1 - exp(-t/tau)), tau = (m + a22)/b22.

    Exact in calm water; in a beam sea the drift relative to the water particle stays
    bounded by the same figure (the wave is evaluated where the hull is now).
    """
    hull = load_hull("box-2to1")
    v0 = 1.0
    drift = {}
    for wave in (waves.calm(), waves.regular(2.0, 10.0, 90.0)):
        c, lin = _model(hull, wave)
        s0 = c.initial_state(0.0, hs.static_balance(hull, 0.0))
        s0[3] += v0
        out, st = c.integrate(s0, 400.0, 0.02)
        tau = (hull.mass + lin.a22) / lin.b22
        t = out[:, 0]
        uy = out[:, coupled.C_UY]
        xi = np.concatenate([[0.0], np.cumsum(0.5 * (uy[1:] + uy[:-1]) * np.diff(t))])
        rel = out[:, coupled.C_Y] - xi
        drift[wave.kind] = rel[-1]
        if wave.kind == "calm":
            np.testing.assert_allclose(
                rel, v0 * tau * (1 - np.exp(-t / tau)), rtol=1e-9, atol=1e-12
            )
            assert abs(out[-1, coupled.C_VY]) < 1e-9 * v0
    print(f"sway drift relative to the water: {drift}")
    assert 0 < drift["regular"] < drift["calm"] * 1.01


def test_hull_that_cannot_heave_from_roll_rides_its_particle(tmp_path):
    """A wall-sided box with G on the waterline has v_s(theta) = 0 at every heel, so roll
    drives no heave and no net force: the exact solution of (25)-(28) is the hull riding
    its water particle at static balance (v = 0, sway = the particle's orbit).

    The wave quantities are those of the particle where the hull is (hullsim.waves.labels);
    evaluating the linear surface at the moving hull's position instead puts it k A^2/2 off
    the particle's height at 2 omega and drifts it down-wave (here 1.3 cm and 0.3 m).
    """
    p = tmp_path / "g-on-waterline.toml"
    p.write_text(
        """
name = "g-on-waterline"
[geometry]
type = "section"
length = 50.0
stations = 2
polygon = [[-6.59, 0.0], [6.59, 0.0], [6.59, 9.0], [-6.59, 9.0], [-6.59, 0.0]]
[loading]
draught = 5.0
kg = 5.0
gyradius = 4.0
"""
    )
    hull = load_hull(p)
    wave = waves.regular(2.0, 7.0, 90.0)
    c, _ = _model(hull, wave)
    T = 7.0
    errs = []
    for n in (100, 200):
        out, status = c.integrate(c.initial_state(0.0, 0.0), 20 * T, T / n)
        assert status == 0
        roll = np.degrees(np.abs(out[:, coupled.C_REL]))
        assert 1.0 < roll.max() < 25.0  # rolls, inside the wall-sided range (31°)
        v = out[:, coupled.C_V]  # height of G above the surface along its normal
        y_particle = np.array([wave.displacement(0.0, 0.0, t)[0, 1] for t in out[:, 0]])
        errs.append(max(np.abs(v).max(), np.abs(out[:, coupled.C_Y] - y_particle).max()))
    print(f"hull off its particle over 20 waves, T/100 and T/200: {errs} m")
    # integration error only: RK4's fourth order, and micrometres at the default T/200
    assert errs[1] < errs[0] / 10
    assert errs[1] < 1e-5
