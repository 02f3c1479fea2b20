"""One hull, one sea, three fidelity levels: the common runner of the coupled, reduced and
canonical models, with capsize detection and JSON/CSV-ready summaries.

- coupled: eqs (25)-(28), :mod:`hullsim.models.coupled`;
- reduced: eqs (30a)/(31a), :mod:`hullsim.models.reduced`;
- canonical: eq. (36) (biased hull) or its symmetric form (unbiased hull), with the
  parameters of :func:`hullsim.models.mapping.canonical_parameters`, integrated in the
  scaled time t = omega_n tau and mapped back to degrees and seconds.

All three start from the same state (design notes: relative roll theta0 at static
balance, with the water particle's velocity) and report the same quantities: relative
roll from upright (eq. 28) with the absolute roll beside it, heave of G from its
calm-water equilibrium height, sway.  A run stops at capsize: relative roll past the
angle of vanishing stability on either side (or a user-set angle).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hullsim.core import canonical as K
from hullsim.core.waves import pulse_envelope
from hullsim.errors import HullsimError

MODELS = ("coupled", "reduced", "canonical")

#: Most steps one run keeps (16 columns of float64: 256 MB for the coupled model).
MAX_STEPS = 2_000_000


@dataclass
class Setup:
    """What every model of one run shares: the hull, the sea, the GZ tables and mapping."""

    hull: Any
    wave: Any
    restoring: Any
    lin: Any
    gz_table: Any
    vs_table: Any
    canonical: Any
    canonical_note: str | None
    theta_lo: float
    theta_hi: float
    capsize_rule: str


def prepare(hull, wave, capsize_angle: float | None = None) -> Setup:
    """Tabulate G_z and v_s, fit the restoring curve, map to the canonical parameters.

    Parameters
    ----------
    hull, wave
        The hull and the sea.
    capsize_angle
        A user-set capsize angle (rad) on the relative roll; default the angles of
        vanishing stability on either side.
    """
    from hullsim.models import mapping, reduced

    gz_t, vs_t = reduced.gz_tables(hull)
    rest = mapping.restoring_fit(hull, gz_t)
    lin = mapping.linear_coefficients(hull, rest)
    try:
        can = mapping.canonical_parameters(hull, wave, rest, lin)
        note = None
    except HullsimError as exc:
        can, note = None, str(exc)
    if capsize_angle is not None:
        if not (0 < capsize_angle <= math.pi):
            raise HullsimError("--capsize-angle must be in (0, 180] degrees")
        lo, hi = -capsize_angle, capsize_angle
        rule = f"relative roll past ±{math.degrees(capsize_angle):g}°"
    else:
        a, b = rest.theta_vanish, rest.theta_vanish_other
        angs = [x for x in (a, b) if math.isfinite(x)]
        hi = max([x for x in angs if x > 0], default=math.pi)
        lo = min([x for x in angs if x < 0], default=-math.pi)
        rule = (
            f"relative roll past the angles of vanishing stability "
            f"{math.degrees(lo):.2f}° / {math.degrees(hi):.2f}°"
        )
    return Setup(hull, wave, rest, lin, gz_t, vs_t, can, note, lo, hi, rule)


@dataclass
class ModelRun:
    """The time series and summary of one model.

    Attributes
    ----------
    name
        ``"coupled"``, ``"reduced"`` or ``"canonical"``.
    columns
        Name -> array; ``t_s``, ``roll_deg`` (relative), ``abs_roll_deg``, ``heave_m``,
        ``sway_m`` and the model's own state variables, G_z and g_e.
    capsized, capsize_time_s
        Whether and when the relative roll left the safe range.
    summary
        The JSON summary (see :func:`summarize`).
    """

    name: str
    columns: dict[str, np.ndarray]
    capsized: bool
    capsize_time_s: float | None
    summary: dict[str, Any] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)


def _status(name: str, status: int, t_end: float) -> tuple[bool, float | None]:
    if status == 2:
        raise HullsimError(
            f"the {name} model diverged (non-finite state) at t = {t_end:.4g} s; try a smaller --dt"
        )
    return (status == 1), (t_end if status == 1 else None)


def run_coupled(
    s: Setup, theta0: float, heave0: float, duration: float, dt: float, progress=None
) -> ModelRun:
    """Run the coupled model (eqs 25-28) from relative roll theta0 and heave offset heave0."""
    from hullsim.hydrostatics import static_balance
    from hullsim.models import coupled as C

    p = C.params_for(s.hull, s.lin, s.theta_lo, s.theta_hi)
    model = C.Coupled(p, s.wave)
    st0 = model.initial_state(theta0, static_balance(s.hull, theta0) + heave0)
    out, status = model.integrate(st0, duration, dt, chunk=2000, progress=progress)
    z_eq = static_balance(s.hull, s.restoring.theta_e)
    cols = {
        "t_s": out[:, C.C_T],
        "roll_deg": np.degrees(out[:, C.C_REL]),
        "abs_roll_deg": np.degrees(out[:, C.C_TH]),
        "heave_m": out[:, C.C_Z] - z_eq,
        "sway_m": out[:, C.C_Y],
        "roll_rate_deg_s": np.degrees(out[:, C.C_OM] - out[:, C.C_PHI1]),
        "abs_roll_rate_deg_s": np.degrees(out[:, C.C_OM]),
        "heave_rate_m_s": out[:, C.C_VZ],
        "sway_rate_m_s": out[:, C.C_VY],
        "gz_m": out[:, C.C_GZ],
        "ge_m_s2": out[:, C.C_GE],
        "phi_deg": np.degrees(out[:, C.C_PHI]),
        "eta_m": out[:, C.C_ETA],
        "v_m": out[:, C.C_V],
    }
    cap, tc = _status("coupled", status, float(out[-1, 0]))
    return ModelRun("coupled", cols, cap, tc)


def run_reduced(s: Setup, theta0: float, duration: float, dt: float, progress=None) -> ModelRun:
    """Run the reduced model (eq. 30a) from relative roll theta0 at rest relative to the water."""
    from hullsim.hydrostatics import static_balance
    from hullsim.models import reduced as R

    h = s.hull
    p = R.ReducedParams.for_hull(h, s.lin, s.gz_table, s.vs_table, s.theta_lo, s.theta_hi)
    out, status = R.integrate(p, s.wave, theta0, duration, dt, chunk=20000, progress=progress)
    z_eq = static_balance(h, s.restoring.theta_e)
    cols = {
        "t_s": out[:, R.R_T],
        "roll_deg": np.degrees(out[:, R.R_TH]),
        "abs_roll_deg": np.degrees(out[:, R.R_TH] + out[:, R.R_PHI]),
        "heave_m": out[:, R.R_HEAVE] - z_eq,
        "sway_m": out[:, R.R_SWAY],
        "roll_rate_deg_s": np.degrees(out[:, R.R_OM]),
        "gz_m": out[:, R.R_GZ],
        "ge_m_s2": out[:, R.R_GE],
        "phi_deg": np.degrees(out[:, R.R_PHI]),
        "eta_m": out[:, R.R_ETA],
    }
    cap, tc = _status("reduced", status, float(out[-1, 0]))
    return ModelRun("reduced", cols, cap, tc)


def run_canonical(s: Setup, theta0: float, duration: float, dt: float) -> ModelRun:
    """Integrate eq. (36) (or the symmetric form) and map x back to the relative roll.

    The forcing is the wave's at the point where the reduced and coupled models take
    it, midship (``wave_x``, 0): its time origin is t0 = wave_phase / omega (the crest
    at midship), the pulse's taper is the one midship sees (it starts there at
    tau = k cos(mu) wave_x / omega_f), and phi is taken there too.
    """
    c = s.canonical
    if c is None:
        raise HullsimError(f"canonical model: {s.canonical_note}")
    wn = c.omega_n
    x0 = float(c.x_of_theta(theta0))
    nsteps = int(round(duration / dt))
    sym = c.form == "symmetric"
    # capsize limits on the relative roll, in x
    xa = float(c.x_of_theta(s.theta_hi))
    xb = float(c.x_of_theta(s.theta_lo))
    x_lo, x_hi = min(xa, xb), max(xa, xb)
    w = s.wave
    ncyc = w.pulse_cycles if w.kind == "pulse" else 0.0
    chi0 = c.wave_phase
    # the taper's cycle count at midship, (omega_f tau - (chi0 - eps)) / 2 pi, at tau = 0
    eps = float(w.eps[0]) if len(w.eps) else 0.0
    cyc0 = -(chi0 - eps) / (2 * math.pi)
    # x'' + beta x' + r(x)[1 + E G cos(omega t - chi0 + psi)] = E F sin(omega t - chi0),
    # r(x) = x(1 - x) (eq. 36/45) or x(1 - x^2) (symmetric), E the pulse taper at midship
    kind = K.SYMMETRIC if sym else K.QUADRATIC
    none = np.zeros((0, 4))
    out, status = K.trajectory(
        x0, 0.0, 0.0, dt * wn, nsteps, c.omega, c.psi, chi0, c.F, c.G, c.beta, 0.0,
        kind, none, 0.0, 1.0, 1.0, ncyc, w.ramp_cycles, cyc0, x_lo, x_hi,
    )  # fmt: skip
    t = np.arange(len(out)) * dt
    th = c.theta_of_x(out[:, 0])
    phi = np.array([w.roll_field(c.wave_x, 0.0, ti)[0, 0] for ti in t]) if not w.is_calm else 0 * t
    r = np.empty(len(out))
    K.restoring_values(np.ascontiguousarray(out[:, 0]), kind, none, 0.0, 1.0, 1.0, r)
    h = s.hull
    gz = c.side * s.restoring.c * c.theta_v * r / (h.mass * h.g)
    env = np.ones_like(t)
    if ncyc > 0:
        cyc = c.omega * wn * t / (2 * math.pi) + cyc0
        env = np.array([pulse_envelope(n, ncyc, w.ramp_cycles)[0] for n in cyc])
    ge = h.g * (1 + env * c.G * np.cos(c.omega * wn * t - chi0 + c.psi))
    cols = {
        "t_s": t,
        "roll_deg": np.degrees(th),
        "abs_roll_deg": np.degrees(th + phi),
        "x": out[:, 0],
        "x_dot": out[:, 1],
        "roll_rate_deg_s": np.degrees(c.side * c.theta_v * wn * out[:, 1]),
        "gz_m": gz,
        "ge_m_s2": ge,
    }
    cap, tc = _status("canonical", status, float(t[-1]))
    return ModelRun(
        "canonical", cols, cap, tc, notes=["heave and sway are not modelled (static balance)"]
    )


def summarize(run: ModelRun, s: Setup, window: float) -> dict[str, Any]:
    """JSON summary: capsize, maximum roll, steady amplitudes over the last ``window`` s."""
    cols = run.columns
    t = cols["t_s"]
    sel = t >= t[-1] - window

    def amp(name):
        if name not in cols or run.capsized:
            return None
        x = cols[name][sel]
        return float(0.5 * (x.max() - x.min()))

    return {
        "capsized": bool(run.capsized),
        "capsize_time_s": run.capsize_time_s,
        "max_roll_deg": float(np.abs(cols["roll_deg"]).max()),
        "roll_amplitude_deg": amp("roll_deg"),
        "heave_amplitude_m": amp("heave_m"),
        "sway_amplitude_m": amp("sway_m"),
        "roll_natural_period_s": s.lin.roll_period,
        "heave_natural_period_s": s.lin.heave_period,
        "duration_s": float(t[-1]),
        "notes": run.notes,
    }


@dataclass
class Simulation:
    """Results of :func:`simulate`: the setup and one :class:`ModelRun` per model."""

    setup: Setup
    runs: dict[str, ModelRun]
    dt: float
    duration: float
    theta0: float
    heave0: float
    skipped: dict[str, str] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """``models`` (summaries), ``canonical_parameters``, wave and hull particulars."""
        s = self.setup
        cp = None
        if s.canonical is not None and s.wave.kind != "irregular":
            cp = s.canonical.to_json()
        rest = s.restoring
        return {
            "models": {k: r.summary for k, r in self.runs.items()},
            "skipped_models": self.skipped,
            "canonical_parameters": cp,
            "canonical_note": s.canonical_note,
            "capsize_rule": s.capsize_rule,
            "hull": {
                "name": s.hull.name,
                "source": s.hull.source,
                "mass_kg": s.hull.mass,
                "kg_m": s.hull.kg,
                "tcg_m": s.hull.tcg,
                "gyradius_m": s.hull.gyradius,
                "rho_kg_m3": s.hull.rho,
                "stations": s.hull.sections.n_stations,
                "equilibrium_deg": math.degrees(rest.theta_e),
                "vanishing_stability_deg": [
                    math.degrees(rest.theta_vanish_other),
                    math.degrees(rest.theta_vanish),
                ],
                "hydro": dataclasses.asdict(s.hull.hydro),
                "wind_lever_m": s.hull.wind.lever,
            },
            "wave": s.wave.params,
            "dt_s": self.dt,
            "duration_s": self.duration,
            "initial_roll_deg": math.degrees(self.theta0),
            "initial_heave_m": self.heave0,
        }

    def table(self) -> tuple[list[str], np.ndarray]:
        """Columns and rows of the CSV: ``t_s`` then each model's columns (prefixed if several)."""
        names = list(self.runs)
        n = max(len(r.columns["t_s"]) for r in self.runs.values())
        t = np.arange(n) * self.dt
        header = ["t_s"]
        data = [t]
        for name in names:
            r = self.runs[name]
            for col, v in r.columns.items():
                if col == "t_s":
                    continue
                header.append(f"{name}_{col}" if len(names) > 1 else col)
                full = np.full(n, np.nan)
                full[: len(v)] = v
                data.append(full)
        return header, np.column_stack(data)

    def csv_text(self, comment: str) -> str:
        """CSV with a provenance comment block; empty cells after a model stopped."""
        import io

        header, rows = self.table()
        buf = io.StringIO()
        for line in comment.splitlines():
            buf.write(f"# {line}\n")
        buf.write(",".join(header) + "\n")
        for row in rows:
            buf.write(",".join("" if not math.isfinite(v) else f"{v:.10g}" for v in row) + "\n")
        return buf.getvalue()


def simulate(
    hull,
    wave,
    models=MODELS,
    duration: float = 300.0,
    dt: float = 0.02,
    initial_roll: float | None = None,
    initial_heave: float = 0.0,
    capsize_angle: float | None = None,
    progress_factory=None,
) -> Simulation:
    """Run the chosen models for one hull and sea.

    Parameters
    ----------
    hull, wave
        The hull and a :class:`hullsim.waves.Wave`.
    models
        Any of ``"coupled"``, ``"reduced"``, ``"canonical"``.
    duration, dt
        Simulated time and RK4 step, s.
    initial_roll
        Starting relative roll, rad (default the calm-water equilibrium, tilted for a
        biased hull).
    initial_heave
        Starting height of G above its static balance, m (coupled model only; the
        reduced and canonical models are in static balance by construction).
    capsize_angle
        User capsize angle on the relative roll, rad.
    progress_factory
        ``callable(total_steps) -> context manager with .update(n)`` for a progress bar.

    Returns
    -------
    Simulation
    """
    for name, val in (("--duration", duration), ("--dt", dt)):
        if not (math.isfinite(val) and val > 0):
            raise HullsimError(f"{name} must be positive, got {val!r}")
    if dt > duration:
        raise HullsimError("--dt is longer than --duration")
    if int(round(duration / dt)) > MAX_STEPS:
        raise HullsimError(
            f"more than {MAX_STEPS:.0e} steps (every step is kept in memory): "
            f"increase --dt or shorten --duration"
        )
    if initial_heave is None:
        initial_heave = 0.0
    if not math.isfinite(initial_heave) or abs(initial_heave) >= hull.vmax:
        raise HullsimError(f"--initial-heave {initial_heave!r} m is outside the hull")
    models = list(dict.fromkeys(models))
    for m in models:
        if m not in MODELS:
            raise HullsimError(f"unknown model {m!r}: choose coupled, reduced, canonical or all")
    s = prepare(hull, wave, capsize_angle)
    theta0 = s.restoring.theta_e if initial_roll is None else float(initial_roll)
    if not (s.theta_lo < theta0 < s.theta_hi):
        raise HullsimError(f"--initial-roll {math.degrees(theta0):g}° is past the capsize angle")
    skipped: dict[str, str] = {}
    if "canonical" in models and s.canonical is None:
        if len(models) == 1:
            raise HullsimError(f"canonical model: {s.canonical_note}")
        skipped["canonical"] = s.canonical_note or "not available"
        models.remove("canonical")
    nsteps = int(round(duration / dt))
    total = nsteps * len(models)
    runs: dict[str, ModelRun] = {}
    import contextlib

    ctx = progress_factory(total) if progress_factory else contextlib.nullcontext(None)
    with ctx as bar:
        upd = bar.update if bar is not None else None
        for name in models:
            if name == "coupled":
                r = run_coupled(s, theta0, initial_heave, duration, dt, upd)
            elif name == "reduced":
                r = run_reduced(s, theta0, duration, dt, upd)
                if initial_heave:
                    r.notes.append("--initial-heave ignored: static balance in heave")
            else:
                r = run_canonical(s, theta0, duration, dt)
                if upd:
                    upd(nsteps)
                if initial_heave:
                    r.notes.append("--initial-heave ignored: static balance in heave")
            runs[name] = r
    # steady amplitude over the last three wave periods (or roll periods in calm water)
    if wave.is_calm or wave.kind == "container":
        per = s.lin.roll_period
    elif wave.kind == "irregular":
        per = 2 * math.pi / float(wave.omega[np.argmax(wave.amp)])
    else:
        per = 2 * math.pi / float(wave.omega[0])
    window = min(3 * per, duration)
    for r in runs.values():
        r.summary = summarize(r, s, window)
    return Simulation(s, runs, dt, duration, theta0, initial_heave, skipped)
