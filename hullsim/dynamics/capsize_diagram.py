"""Safe basins of a hull's reduced roll model, transient capsize diagrams and the
index of capsizability (paper §1, §3.2; Rainey & Thompson 1991).

The reduced (static-balance) roll equation of a hull in a regular beam wave,
eq. (30a) (:mod:`hullsim.models.reduced`), written in the canonical variables of
§2.6 (:mod:`hullsim.models.mapping`: ``x = s (theta - theta_e) / theta_v``,
``t = omega_n tau``) is

.. math::

    \\ddot x + \\beta \\dot x + q\\theta_v |\\dot x|\\dot x
    + R(x)\\,[1 + G \\cos \\omega t] = F \\sin \\omega t,
    \\qquad R(x) = \\frac{s\\, M(\\theta_e + s\\theta_v x)}{c\\,\\theta_v},

with ``M(theta) = m g [G_z(theta) - l_w(theta)]`` the hull's whole biased righting
moment, tabulated (not the quadratic fit of eq. 32, which gives back eq. 36), and
beta, omega, F, G of eqs (33)-(35), (34a), (35a).  It runs in the same compiled
kernel as the canonical equation (:mod:`hullsim.dynamics.basins`) through a
:class:`~hullsim.dynamics.basins.TabulatedRestoring`.  The linearised wave of the
paper is assumed at the hull (g_e = g (1 + G cos wt) on the roll, eqs 22-24); the
wind lever, if any, is scaled with g_e like the rest of the moment (see
:func:`hullsim.models.mapping.canonical_parameters` for the size of that misfit).

A start is safe if the roll does not pass the angle of vanishing stability by
half of theta_v (on the heeled side; by the same angle past the other side's
vanishing angle, if any) during the pulse of ``pulse_cycles`` regular waves.

Transient capsize diagram: for each wave period, the *critical wave height* at
which the integrity (the safe area normalised by calm water, GIM) falls through
0.5.  Index of capsizability: the lowest critical steepness ``H / lambda`` over the
periods swept, with the period where it occurs; the smaller it is, the more
capsizable the hull.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from hullsim import limits
from hullsim.dynamics.basins import (
    DEFAULT_STEPS,
    DEFAULT_WINDOW,
    Basin,
    RollModel,
    TabulatedRestoring,
    check_basin_args,
)
from hullsim.errors import HullsimError
from hullsim.results import SweepResult

#: Default pulse length, regular waves.
DEFAULT_PULSE = 8
#: Escape margin past the angle of vanishing stability, in units of theta_v.
ESCAPE_MARGIN = 0.5
#: The integrity level that defines the critical wave height.
CRITICAL_LEVEL = 0.5


@dataclass(frozen=True)
class HullRoll:
    """A hull's roll restoring, its linear coefficients and canonical scales.

    Attributes
    ----------
    hull
        The :class:`hullsim.hull.Hull`.
    restoring, linear
        :func:`hullsim.models.mapping.restoring_fit` and
        :func:`~hullsim.models.mapping.linear_coefficients`.
    table
        R(x) of the module docstring.
    x_escape, x_escape_lo
        Escape thresholds on x.
    """

    hull: Any
    restoring: Any
    linear: Any
    table: TabulatedRestoring
    x_escape: float
    x_escape_lo: float

    @property
    def theta_v(self) -> float:
        """Canonical theta_v, rad."""
        return self.restoring.theta_v

    @property
    def omega_n(self) -> float:
        """Roll natural frequency about the equilibrium, rad/s."""
        return self.linear.omega_roll

    def theta_of_x(self, x: np.ndarray) -> np.ndarray:
        """Relative roll (rad) of canonical x."""
        r = self.restoring
        return r.theta_e + r.side * r.theta_v * np.asarray(x)

    def rate_of_v(self, v: np.ndarray) -> np.ndarray:
        """Roll rate (rad/s) of canonical x'."""
        r = self.restoring
        return r.side * r.theta_v * self.omega_n * np.asarray(v)

    def x_of_theta(self, theta: np.ndarray) -> np.ndarray:
        """Canonical x of a relative roll (rad)."""
        r = self.restoring
        return r.side * (np.asarray(theta) - r.theta_e) / r.theta_v

    def v_of_rate(self, rate: np.ndarray) -> np.ndarray:
        """Canonical x' of a roll rate (rad/s)."""
        r = self.restoring
        return r.side * np.asarray(rate) / (r.theta_v * self.omega_n)

    def canonical(self, wave: Any) -> Any:
        """The canonical parameters of the hull in ``wave`` (eqs 32-35, 34a, 35a).

        :func:`hullsim.models.mapping.canonical_parameters` with this restoring fit and
        these linear coefficients: the one path from a hull to the canonical equation
        (GZ table -> restoring fit (32) -> linear coefficients -> beta, omega, F, G).
        """
        from hullsim.models.mapping import canonical_parameters

        # the midship mapping (34a)/(35a): these studies scale time by the still-water
        # omega_n and take the still-water restoring R(x) (the along-hull G and omega_n of
        # the mapping would not match them; in beam seas the two mappings are the same)
        return canonical_parameters(
            self.hull, wave, self.restoring, self.linear, reduction="midship"
        )


def hull_roll(hull, step_deg: float = 0.25) -> HullRoll:
    """Tabulate a hull's biased righting moment as the restoring R(x) of the kernel.

    Parameters
    ----------
    hull
        The hull (:func:`hullsim.load_hull`).
    step_deg
        Spacing of the G_z table over [-180°, 180°].

    Returns
    -------
    HullRoll
    """
    from hullsim.models.mapping import linear_coefficients, restoring_fit
    from hullsim.models.reduced import gz_tables

    gz = gz_tables(hull, step_deg)[0]
    rest = restoring_fit(hull, gz)
    if not math.isfinite(rest.theta_v):
        raise HullsimError(
            "the hull has no angle of vanishing stability below 180°: it cannot "
            "capsize in the reduced model",
            hull.source,
        )
    lin = linear_coefficients(hull, rest, gz)
    n = int(round(360.0 / step_deg))
    th = np.linspace(-math.pi, math.pi, n + 1)
    moment = hull.mass * hull.g * (gz(th) - hull.wind(th))
    s = rest.side
    x = s * (th - rest.theta_e) / rest.theta_v
    r = s * moment / (rest.c * rest.theta_v)
    if s < 0:
        x, r = x[::-1], r[::-1]
    # uniform in x to rounding; resample exactly uniform for the table
    xu = np.linspace(x[0], x[-1], x.size)
    table = TabulatedRestoring.from_samples(xu, np.interp(xu, x, r))
    x_end_hi, x_end_lo = float(xu[-1]), float(xu[0])
    x_hi = min(1.0 + ESCAPE_MARGIN, x_end_hi)
    other = rest.theta_vanish_other
    if math.isfinite(other):
        x_lo = max(float(s * (other - rest.theta_e) / rest.theta_v) - ESCAPE_MARGIN, x_end_lo)
    else:
        x_lo = x_end_lo
    return HullRoll(hull, rest, lin, table, x_hi, x_lo)


def hull_model(
    roll: HullRoll,
    height: float,
    period: float,
    heading_deg: float = 90.0,
    names: dict[str, str] | None = None,
) -> tuple[RollModel, Any]:
    """The reduced roll model of a hull in a regular wave, in canonical variables.

    Parameters
    ----------
    roll
        From :func:`hull_roll`.
    height, period
        Wave height H (m) and period T (s) of a deep-water regular wave.
    heading_deg
        Direction of travel (90: beam sea towards port).
    names
        How to name ``heading``, ``period`` and ``height`` in the errors (the command
        line passes its options).

    Returns
    -------
    model : RollModel
        eq. (45) with psi = 0, the tabulated restoring and quadratic damping.
    canonical : hullsim.models.mapping.Canonical
        beta, omega, F, G, theta_v of the mapping (eqs 33-35).

    Raises
    ------
    HullsimError
        For a wave outside the valid ranges, or one that maps the hull outside those
        of the canonical equation (:func:`hullsim.dynamics.basins.check_basin_args`).
    """
    from hullsim.dynamics.basins import _check_model
    from hullsim.waves import regular

    n = {"heading": "heading", "period": "wave period", "height": "wave height", **(names or {})}
    limits.ANGLE.check(heading_deg, n["heading"])
    if not (math.isfinite(height) and height >= 0):
        raise HullsimError(f"{n['height']} must be a non-negative number, got {height}")
    if not (math.isfinite(period) and period > 0):
        raise HullsimError(f"{n['period']} must be positive, got {period}")
    # in calm water the mapping has no wave frequency; keep the wave's, for the duration
    omega = (2 * math.pi / period) / roll.omega_n
    wave_of = f"of {roll.hull.name} in a {height:g} m, {period:g} s wave"
    limits.OMEGA.check(
        omega, f"{n['period']}: frequency ratio omega (wave / natural roll frequency) {wave_of}"
    )
    wave = regular(height, period, heading_deg=heading_deg, linear=True, g=roll.hull.g)
    can = roll.canonical(wave)
    q = roll.hull.hydro.roll_damping_quadratic
    model = RollModel(
        F=can.F,
        G=can.G,
        beta=can.beta,
        omega=omega,
        psi=can.psi,
        beta2=q * roll.theta_v,
        restoring=roll.table,
        x_escape=roll.x_escape,
        x_escape_lo=roll.x_escape_lo,
    )
    _check_model(
        model,
        {k: f"canonical {k} {wave_of}" for k in ("F", "G", "beta", "omega", "psi")}
        | {"escape": f"capsize angle {wave_of}"},
    )
    return model, can


@dataclass
class HullBasin:
    """A hull's safe basin with its physical axes.

    Attributes
    ----------
    basin
        The basin in canonical units (:class:`~hullsim.dynamics.basins.Basin`).
    theta_deg, rate_deg_s
        Start roll angles (axis 1) and rates (axis 0) of the cells, increasing.
    canonical
        The mapping's parameters.
    """

    basin: Basin
    theta_deg: np.ndarray
    rate_deg_s: np.ndarray
    canonical: Any

    @property
    def window_deg(self) -> tuple[float, float, float, float]:
        """(theta_min, theta_max, rate_min, rate_max) of the cell edges, deg and deg/s."""
        dt = self.theta_deg[1] - self.theta_deg[0]
        dr = self.rate_deg_s[1] - self.rate_deg_s[0]
        return (
            float(self.theta_deg[0] - dt / 2),
            float(self.theta_deg[-1] + dt / 2),
            float(self.rate_deg_s[0] - dr / 2),
            float(self.rate_deg_s[-1] + dr / 2),
        )


def hull_basin(
    roll: HullRoll,
    height: float,
    period: float,
    grid: int = 101,
    pulse_cycles: int = DEFAULT_PULSE,
    steps_per_cycle: int = DEFAULT_STEPS,
    phase_deg: float = 0.0,
    heading_deg: float = 90.0,
    window: tuple[float, float, float, float] = DEFAULT_WINDOW,
    unforced: bool = False,
) -> HullBasin:
    """Safe basin of a hull's reduced roll model under a pulse of regular waves.

    Parameters
    ----------
    roll
        From :func:`hull_roll`.
    height, period
        Wave height (m) and period (s).
    grid
        Starts per side.
    pulse_cycles
        Length of the pulse, waves; a start is safe if it survives the pulse.
    steps_per_cycle
        RK4 steps per wave period.
    phase_deg
        Wave phase at the start, deg (0: crest at the hull).
    heading_deg
        Wave direction of travel.
    window
        Window of starts in canonical units (x, x'), default that of Fig. 5; the
        physical axes follow from ``theta = theta_e + s theta_v x``,
        ``theta' = s theta_v omega_n x'``.
    unforced
        Calm water (F = G = 0) with the same period and pulse: the normalisation.

    Returns
    -------
    HullBasin
    """
    from hullsim.dynamics.basins import basin_on_axes, grid_axes

    model, can = hull_model(roll, height, period, heading_deg)
    if unforced:
        model = model.unforced()
    check_basin_args(
        model,
        grid,
        pulse_cycles,
        steps_per_cycle,
        phase_deg,
        window,
        {"cycles": "pulse cycles"},
        escape="capsize angles",
    )
    xs, vs = grid_axes(grid, window)
    s = roll.restoring.side
    if s < 0:  # physical axes increasing: flip the canonical ones
        xs, vs = xs[::-1].copy(), vs[::-1].copy()
    b = basin_on_axes(model, xs, vs, pulse_cycles, steps_per_cycle, phase_deg, window)
    return HullBasin(b, np.degrees(roll.theta_of_x(xs)), np.degrees(roll.rate_of_v(vs)), can)


def coupled_basin(
    roll: HullRoll,
    height: float,
    period: float,
    grid: int = 21,
    cycles: int = DEFAULT_PULSE,
    steps_per_cycle: int = DEFAULT_STEPS,
    phase_deg: float = 0.0,
    heading_deg: float = 90.0,
    window: tuple[float, float, float, float] = DEFAULT_WINDOW,
    threads: int = 2,
) -> tuple[np.ndarray, HullBasin]:
    """Safe basin of the coupled heave-sway-roll model (eqs 25-28) on a small grid.

    The same starts as :func:`hull_basin` (roll angle and rate relative to the
    surface), each with the heave at static balance for its roll and the sway at the
    water particle's velocity (:meth:`hullsim.models.coupled.Coupled.initial_state`),
    in the full (not linearised) regular wave, with the same capsize angles.  One
    compiled integration per start, ``threads`` at a time (the kernel releases the GIL).

    Parameters
    ----------
    roll, height, period, grid, cycles, steps_per_cycle, phase_deg, heading_deg, window
        As for :func:`hull_basin`.
    threads
        Starts integrated at once.

    Returns
    -------
    safe : ndarray
        (nv, nx) bool on the grid of the returned basin.
    reduced : HullBasin
        The reduced model's basin on the same grid, for comparison and the axes.
    """
    from concurrent.futures import ThreadPoolExecutor

    from hullsim.hydrostatics import static_balance
    from hullsim.models import coupled as C
    from hullsim.waves import regular

    limits.COUPLED_GRID.check(grid, "grid")
    red = hull_basin(
        roll, height, period, grid, cycles, steps_per_cycle, phase_deg, heading_deg, window
    )
    hull = roll.hull
    lo, hi = sorted(float(roll.theta_of_x(x)) for x in (roll.x_escape, roll.x_escape_lo))
    params = C.params_for(hull, roll.linear, lo, hi)
    # the wave at the start phase omega t0 is the wave of phase eps = -omega t0 at t = 0
    wave = regular(
        height, period, heading_deg=heading_deg, phase=-math.radians(phase_deg), g=hull.g
    )
    model = C.Coupled(params, wave)
    th = np.radians(red.theta_deg)
    rates = np.radians(red.rate_deg_s)
    duration = cycles * period
    dt = period / steps_per_cycle

    def one(ij: tuple[int, int]) -> bool:
        j, i = ij
        st = model.initial_state(float(th[i]), static_balance(hull, float(th[i])))
        st[5] += rates[j]  # relative roll rate on top of the surface's
        _, status = model.integrate(st, duration, dt)
        return status == 0  # OK; capsized or non-finite count as unsafe

    cells = [(j, i) for j in range(len(rates)) for i in range(len(th))]
    with ThreadPoolExecutor(max_workers=max(1, int(threads))) as ex:
        ok = list(ex.map(one, cells))
    return np.array(ok, dtype=bool).reshape(len(rates), len(th)), red


# --------------------------------------------------------------------------- diagram


@functools.lru_cache(maxsize=8)
def _roll_for(spec: str, overrides: tuple) -> HullRoll:
    from hullsim.hull import load_hull

    return hull_roll(load_hull(spec, **dict(overrides)))


def capsize_point(
    hull: str,
    overrides: list,
    height: float,
    period: float,
    grid: int,
    pulse_cycles: int,
    steps_per_cycle: int,
    phase_deg: float,
    heading_deg: float,
    window: list[float],
) -> dict:
    """Raw integrity of one (period, height) of the diagram: a sweep point (plain JSON).

    The hull is loaded (and tabulated once per worker) from its spec and overrides.

    Returns
    -------
    dict
        ``safe_fraction`` and ``IF`` (raw, canonical units).
    """
    from hullsim.dynamics.integrity import integrity_factor

    roll = _roll_for(hull, tuple(tuple(o) for o in overrides))
    hb = hull_basin(
        roll,
        height,
        period,
        grid,
        pulse_cycles,
        steps_per_cycle,
        phase_deg,
        heading_deg,
        tuple(window),
        unforced=height == 0.0,
    )
    return {"safe_fraction": hb.basin.safe_fraction, "IF": integrity_factor(hb.basin)}


def critical_height(
    heights: list[float], integrity: list[float], level: float = CRITICAL_LEVEL
) -> float | None:
    """The wave height at which the integrity first falls through ``level``.

    Linear interpolation between the last height above ``level`` and the first
    below it (from ``(0, 1)``, calm water, if the first height is already below).

    Parameters
    ----------
    heights
        Increasing wave heights, m.
    integrity
        Normalised integrity at each (``None`` above breaking: the search stops there).
    level
        The level (0.5).

    Returns
    -------
    float or None
        ``None`` if the integrity stays above ``level``.
    """
    h_prev, g_prev = 0.0, 1.0
    for h, g in zip(heights, integrity):
        if g is None:  # above breaking: no wave
            break
        if g < level:
            if g_prev == g:
                return float(h)
            return float(h_prev + (g_prev - level) * (h - h_prev) / (g_prev - g))
        h_prev, g_prev = h, g
    return None


def default_periods(roll: HullRoll) -> list[float]:
    """Default periods: the roll natural period over frequency ratios 0.7 to 1.3."""
    tn = 2 * math.pi / roll.omega_n
    return [tn / w for w in np.round(np.arange(1.3, 0.7 - 1e-9, -0.05), 10)]


def default_heights(roll: HullRoll) -> list[float]:
    """Default heights: 24 steps up to steepness 1/10 at the natural roll period."""
    tn = 2 * math.pi / roll.omega_n
    lam = roll.hull.g * tn**2 / (2 * math.pi)
    hmax = lam / 10.0
    return [hmax * (i + 1) / 24 for i in range(24)]


def capsize_diagram(
    hull_spec: str,
    overrides: dict | None = None,
    periods: list[float] | None = None,
    heights: list[float] | None = None,
    pulse_cycles: int = DEFAULT_PULSE,
    grid: int = 101,
    steps_per_cycle: int = DEFAULT_STEPS,
    phase_deg: float = 0.0,
    heading_deg: float = 90.0,
    window: tuple[float, float, float, float] = DEFAULT_WINDOW,
    measure: str = "GIM",
    out_dir: str | None = None,
    scheduler: str | None = None,
    workers: int | None = None,
    progress: bool = True,
    names: dict[str, str] | None = None,
) -> SweepResult:
    """Transient capsize diagram and index of capsizability of a hull (§1, §3.2).

    At each period, the integrity (GIM or IF, normalised by calm water) of the hull's
    reduced roll model (30a) in canonical variables (32)-(35) under a pulse of regular
    waves, against the wave height; the critical height is where it falls through 0.5.
    Each (period, height) is one point of a resumable Dask sweep
    (:func:`hullsim.sweep.run_sweep`), and so is each period's calm-water basin.

    Parameters
    ----------
    hull_spec, overrides
        The hull as for :func:`hullsim.load_hull` (name or path, and loading
        overrides), so that workers can load it.
    periods, heights
        Wave periods (s) and increasing heights (m); defaults from the hull's roll
        period (:func:`default_periods`, :func:`default_heights`).
    pulse_cycles
        Waves in the pulse.
    grid, steps_per_cycle, phase_deg, heading_deg, window
        Basin options (:func:`hull_basin`).
    measure
        ``"GIM"`` (safe area) or ``"IF"`` (integrity factor) for the critical level.
    out_dir, scheduler, workers, progress
        Sweep options.
    names
        How to name the inputs in the errors (``periods``, ``heights``, ``grid``,
        ``cycles``, ``steps``, ``phase``, ``heading``, ``window``); the command line
        passes its options.  Every input is checked here, before the first point of
        the sweep is submitted.

    Returns
    -------
    SweepResult
        ``(values, stats, out_dir)``: ``values`` holds ``periods_s``, ``heights_m``,
        ``integrity`` (per period, per height), ``critical_height_m`` and
        ``critical_steepness`` per period (``None`` where the integrity stays above 0.5),
        ``wavelength_m``, ``breaking_height_m``, ``index`` (lowest critical steepness and
        its period) and the canonical scales; ``stats`` the points computed and reused.
        ``to_json()`` is ``hullsim capsize-diagram --json``.
    """
    from hullsim.sweep import Point, run_sweep
    from hullsim.waves import BREAKING_STEEPNESS, wavenumber

    n = {
        "periods": "periods",
        "heights": "heights",
        "cycles": "pulse cycles",
        "heading": "heading",
        **(names or {}),
    }
    n["period"], n["height"] = n["periods"], n["heights"]
    if measure not in ("GIM", "IF"):
        raise HullsimError(f"measure must be GIM or IF, got {measure!r}")

    def check_points() -> None:
        limits.SWEEP_POINTS.check(
            len(periods) * (len(heights) + 1),
            f"{n['periods']} x ({n['heights']} + 1) sweep points",
        )

    if periods is not None and heights is not None:
        check_points()  # before the hull is tabulated
    ov = sorted((overrides or {}).items())
    roll = _roll_for(hull_spec, tuple(ov))
    periods = default_periods(roll) if periods is None else [float(p) for p in periods]
    heights = default_heights(roll) if heights is None else [float(h) for h in heights]
    check_points()
    if not periods or not all(math.isfinite(p) and p > 0 for p in periods):
        raise HullsimError(f"{n['periods']}: wave periods must be finite and positive")
    if (
        not heights
        or not all(math.isfinite(h) for h in heights)
        or heights[0] <= 0
        or any(b <= a for a, b in zip(heights, heights[1:]))
    ):
        raise HullsimError(f"{n['heights']}: wave heights must be positive and increasing")
    # heights above breaking (H/lambda > 0.142, Miche, deep water) are not waves: skipped
    lams = [2 * math.pi / wavenumber(2 * math.pi / T, None, roll.hull.g) for T in periods]
    h_break = [BREAKING_STEEPNESS * lam for lam in lams]
    # every input checked here, not in a worker: the basin at each period's highest wave
    # below breaking (the largest |G|) and in calm water
    for T, hb in zip(periods, h_break):
        top = max([h for h in heights if h <= hb], default=0.0)
        for H in {0.0, top}:
            model, _ = hull_model(roll, H, T, heading_deg, n)
            check_basin_args(
                model,
                grid,
                pulse_cycles,
                steps_per_cycle,
                phase_deg,
                window,
                n,
                escape="capsize angles",
            )
    common = {
        "hull": hull_spec,
        "overrides": [list(o) for o in ov],
        "grid": int(grid),
        "pulse_cycles": int(pulse_cycles),
        "steps_per_cycle": int(steps_per_cycle),
        "phase_deg": float(phase_deg),
        "heading_deg": float(heading_deg),
        "window": [float(w) for w in window],
    }
    pts = []
    for i, T in enumerate(periods):
        pts.append(Point(f"T{i:03d}_calm", capsize_point, {"height": 0.0, "period": T, **common}))
        pts += [
            Point(f"T{i:03d}_H{j:03d}", capsize_point, {"height": H, "period": T, **common})
            for j, H in enumerate(heights)
            if H <= h_break[i]
        ]
    res, stats = run_sweep(
        pts,
        out_dir,
        {"kind": "capsize-diagram", "measure": measure},
        scheduler=scheduler,
        workers=workers,
        progress=progress,
        label="capsize-diagram",
    )
    key = "safe_fraction" if measure == "GIM" else "IF"
    integ, crit, steep = [], [], []
    for i, T in enumerate(periods):
        calm = res[f"T{i:03d}_calm"][key]
        if calm <= 0:
            raise HullsimError(f"no safe starts in calm water at T = {T:g} s")
        row = [
            res[f"T{i:03d}_H{j:03d}"][key] / calm if f"T{i:03d}_H{j:03d}" in res else None
            for j in range(len(heights))
        ]
        integ.append(row)
        hc = critical_height(heights, row)
        crit.append(hc)
        steep.append(None if hc is None else hc / lams[i])
    found = [(s, T) for s, T in zip(steep, periods) if s is not None]
    index = None
    if found:
        s_min, t_min = min(found)
        index = {"steepness": s_min, "period_s": t_min}
    r = roll.restoring
    values = {
        "measure": measure,
        "level": CRITICAL_LEVEL,
        "pulse_cycles": int(pulse_cycles),
        "periods_s": periods,
        "heights_m": heights,
        "integrity": integ,
        "critical_height_m": crit,
        "critical_steepness": steep,
        "wavelength_m": lams,
        "breaking_height_m": h_break,
        "index": index,
        "roll_period_s": 2 * math.pi / roll.omega_n,
        "theta_e_deg": math.degrees(r.theta_e),
        "theta_v_deg": math.degrees(r.theta_v),
        "beta": float(roll.linear.b44 / ((roll.hull.inertia + roll.linear.a44) * roll.omega_n)),
    }
    return SweepResult(values, stats, out_dir)
