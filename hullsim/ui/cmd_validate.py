"""``hullsim validate``: where does the static-balance G_z reduction hold (coupled vs reduced)?"""

from __future__ import annotations

import argparse
import copy
import math
import sys
import warnings

from hullsim import limits
from hullsim.errors import HullsimError
from hullsim.ui.cmd_motion import add_recording_args, add_run_args, add_sea_args, check_run_args
from hullsim.ui.common import add_hull_args, load_hull_from_args, parse_range, provenance


def register(sub) -> None:
    """Add the ``validate`` command to the CLI's subparsers."""
    p = sub.add_parser(
        "validate",
        help="compare the coupled and the reduced (static-balance GZ) roll models",
        description="Run the coupled heave-sway-roll model (eqs 25-28), the reduced GZ model "
        "(30a/31a) and the canonical equation (36) in the same sea from the same state, and "
        "report where the static-balance reduction (§2.2, §2.5, A6) holds: steady roll "
        "amplitudes and their relative difference, phase, max roll difference, capsize "
        "disagreement, heave slave error max|v - v_s(theta)|, and the frequency ratios. "
        "With --sweep-period/--sweep-height, a family of seas as a table and a plot.",
    )
    add_hull_args(p)
    add_sea_args(p)
    r = p.add_argument_group("run")
    add_run_args(r)
    s = p.add_argument_group("sweep")
    s.add_argument(
        "--sweep-period",
        metavar="START:STOP:STEP",
        help="wave periods to sweep, s (STOP included); replaces --wave-period",
    )
    s.add_argument(
        "--sweep-height",
        metavar="START:STOP:STEP",
        help="wave heights to sweep, m (STOP included); replaces --wave-height",
    )
    s.add_argument(
        "--out",
        metavar="DIR",
        help="keep each finished sweep point in DIR; a rerun with the same DIR resumes",
    )
    s.add_argument(
        "--scheduler", metavar="ADDR", help="run the sweep on an existing Dask scheduler"
    )
    p.add_argument(
        "--csv", metavar="FILE", help="write the sweep table (or one run's time series) to FILE"
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument(
        "--png",
        metavar="FILE",
        help="plot: discrepancy against encounter frequency / wave height (sweep), or the "
        "roll and heave histories (one run)",
    )
    add_recording_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Execute ``hullsim validate`` (warnings given once the inputs passed every check)."""
    from hullsim.ui.cmd_motion import warnings_after_checks

    sweeping = args.sweep_period is not None or args.sweep_height is not None
    if sweeping and (args.rrd or args.spawn):
        raise HullsimError("--rrd records one run: leave out --sweep-period/--sweep-height")
    if not sweeping and (args.out or args.scheduler):
        raise HullsimError("--out and --scheduler apply to a sweep (--sweep-period/--sweep-height)")
    with warnings_after_checks() as release:
        theta0, cap = check_run_args(args)
        if sweeping:
            return _run_sweep(args, theta0, cap, release)
        return _run_one(args, theta0, cap, release)


def _run_one(args: argparse.Namespace, theta0, cap, release) -> int:
    from hullsim.io import dumps, write_text
    from hullsim.models.simulate import check_keel
    from hullsim.ui.cmd_motion import _progress, make_wave, write_rrd
    from hullsim.validate import validate

    hull = load_hull_from_args(args)
    check_keel(hull, args.depth)
    wave = make_wave(args, hull.g)
    steps = int(round(args.duration / args.dt))
    enabled = steps * hull.sections.n_stations > 5_000_000 and sys.stderr.isatty()
    sim, metrics = validate(
        hull,
        wave,
        args.duration,
        args.dt,
        theta0,
        args.initial_heave,
        cap,
        progress_factory=lambda n: _progress(n, enabled, release),
    )
    prov = provenance(args, hull, seed=args.seed, dt=args.dt)
    result = {"models": {k: r.summary for k, r in sim.runs.items()}}
    result.update(metrics)
    result["skipped_models"] = sim.skipped
    result["capsize_rule"] = sim.setup.capsize_rule
    result["wave"] = wave.params
    result.update(prov)
    if args.csv:
        comment = "hullsim validate: " + dumps(prov).replace("\n", " ")
        write_text(args.csv, sim.csv_text(comment))
    if args.png:
        from viz.validate_plots import plot_histories

        plot_histories(sim, metrics, args.png, title=f"{hull.name}: coupled vs reduced")
    if args.rrd:
        result["recording"] = write_rrd(args, sim, prov, {"validate": _scalars(metrics)})
    if args.json:
        sys.stdout.write(dumps(result) + "\n")
        return 0
    sys.stdout.write(_text_one(hull, wave, sim, metrics, args) + "\n")
    return 0


def _scalars(metrics: dict) -> dict:
    """The metrics as recording properties (numbers and flags only)."""
    return {k: v for k, v in metrics.items() if isinstance(v, (int, float, bool)) and v is not None}


def _pct(v, sign: bool = True) -> str:
    return "-" if v is None else (f"{100 * v:+.2f} %" if sign else f"{100 * v:.2f} %")


def _metric(m: dict, key: str, fmt) -> str:
    """A metric as text: ``fmt(value)``, or ``not defined (reason)`` where it is None."""
    v = m.get(key)
    if v is not None:
        return fmt(v)
    why = m.get("not_defined", {}).get(key)
    return f"not defined ({why})" if why else "-"


def _text_one(hull, wave, sim, m: dict, args) -> str:
    from hullsim.ui.cmd_motion import _wave_text
    from hullsim.validate import REDUCTION, REFERENCE

    lines = [
        f"{hull.name} in {wave.kind} sea ({_wave_text(wave)}), dt {args.dt:g} s, "
        f"{args.duration:g} s; capsize: {sim.setup.capsize_rule}",
        f"{'model':10s} {'capsize':>10s} {'max roll':>9s} {'roll amp':>9s} {'heave amp':>10s}",
    ]
    for name, r in sim.runs.items():
        s = r.summary
        cap_txt = f"{s['capsize_time_s']:.1f} s" if s["capsized"] else "no"
        amp = "-" if s["roll_amplitude_deg"] is None else f"{s['roll_amplitude_deg']:.3f}°"
        ha = "-" if s["heave_amplitude_m"] is None else f"{s['heave_amplitude_m']:.3g} m"
        lines.append(f"{name:10s} {cap_txt:>10s} {s['max_roll_deg']:8.2f}° {amp:>9s} {ha:>10s}")
    lines += [
        "roll amplitude (coupled - reduced)/coupled: "
        + _metric(m, "roll_amplitude_rel_diff", _pct)
        + "   max|diff|/max|coupled|: "
        + _metric(m, "max_roll_diff_rel", lambda v: _pct(v, False))
        + "   phase: "
        + _metric(m, "phase_diff_deg", lambda v: f"{v:+.2f}°"),
        f"heave slave error max|v - v_s(theta)|: {m['heave_slave_error_m']:.4g} m "
        f"(slave heave amplitude {m['slave_heave_amplitude_m']:.3g} m)",
    ]
    if m["heave_error_2w_m"] is not None:
        lines.append(
            f"  at 2 omega_e: heave error {m['heave_error_2w_m']:.3g} m, roll-induced slave heave "
            f"{m['slave_heave_2w_m']:.3g} m"
        )
    lines += [
        f"frequency ratios: heave/roll {m['heave_roll_frequency_ratio']:.3f}, "
        + (
            "calm water"
            if m["encounter_frequency_rad_s"] is None
            else f"encounter/heave {m['encounter_heave_frequency_ratio']:.3f} "
            f"(roll-induced heave resonance at 0.5), "
            f"encounter/roll {m['encounter_roll_frequency_ratio']:.3f}"
        ),
    ]
    if m["capsize_disagreement"]:
        which = REFERENCE if sim.runs[REFERENCE].capsized else REDUCTION
        lines.append(f"CAPSIZE DISAGREEMENT: only the {which} model capsized")
    for name in sim.runs:
        if m.get(f"capsize_disagreement_{name}"):
            lines.append(f"capsize: the {name} model disagrees with the {REFERENCE} one")
    for k, why in sim.skipped.items():
        lines.append(f"{k}: not run ({why})")
    if args.csv:
        lines.append(f"time series written to {args.csv}")
    if args.png:
        lines.append(f"plot written to {args.png}")
    if args.rrd:
        lines.append(f"rerun recording written to {args.rrd}")
    return "\n".join(lines)


#: The options a sweep point needs to rebuild its hull and sea (JSON-serialisable).
_POINT_OPTIONS = (
    "hull",
    "mass",
    "draught",
    "kg",
    "tcg",
    "gyradius",
    "rho",
    "stations",
    "axes",
    "wave_height",
    "wave_period",
    "heading",
    "depth",
    "spectrum",
    "seed",
    "pulse_cycles",
    "linear_ge",
    "duration",
    "dt",
    "initial_heave",
)


def sweep_point(
    options: dict,
    height: float,
    period: float,
    initial_roll: float | None,
    capsize_angle: float | None,
) -> dict:
    """One point of a validate sweep (a Dask task): rebuild the hull and the sea from the
    command-line options, validate at (height, period), return the table row."""
    from hullsim.ui.cmd_motion import make_wave
    from hullsim.validate import sweep_row, validate

    args = argparse.Namespace(**options)
    args.wave_height, args.wave_period = height, period
    with warnings.catch_warnings():
        # every point was checked, and warned about, before the sweep was submitted
        warnings.simplefilter("ignore")
        hull = load_hull_from_args(args)
        sim, m = validate(
            hull,
            make_wave(args, hull.g),
            args.duration,
            args.dt,
            initial_roll,
            args.initial_heave,
            capsize_angle,
        )
    return sweep_row(sim, m, height, period)


def _sweep_values(text: str | None, single: float | None, option: str, single_option: str):
    """The swept values of one axis: ``--sweep-*`` parsed, or the one ``--wave-*`` value."""
    values = parse_range(text, option) if text is not None else [single]
    if values == [None]:
        raise HullsimError(f"a sweep needs {single_option} or {option}")
    return values


def check_sweep(
    args: argparse.Namespace, hull, heights, periods, theta0: float | None, cap: float | None
) -> None:
    """Check every point of a validate sweep before the first task is submitted.

    Each height and period within :data:`hullsim.limits.WAVE_HEIGHT` (and positive: no
    calm water) and :data:`hullsim.limits.WAVE_PERIOD`, each point's sea as
    :func:`hullsim.ui.cmd_motion.make_wave` builds it (breaking, depth, spectrum), and
    the run in the shortest wave among them
    (:func:`hullsim.models.simulate.prepare_run`: steps, start, work, depth, time step),
    which is what varies from point to point.  The warnings of the points are given
    once, with the number of points they concern.
    """
    from hullsim.models import MODELS
    from hullsim.models.simulate import check_keel, prepare_run
    from hullsim.ui.cmd_motion import make_wave

    check_keel(hull, args.depth)
    for H in heights:
        limits.WAVE_HEIGHT.check(H, "--sweep-height" if args.sweep_height else "--wave-height")
        if H == 0:
            raise HullsimError("a sweep needs positive wave heights (no calm water)")
    for T in periods:
        limits.WAVE_PERIOD.check(T, "--sweep-period" if args.sweep_period else "--wave-period")
    point = copy.copy(args)
    shortest = None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        for H in heights:
            for T in periods:
                point.wave_height, point.wave_period = H, T
                try:
                    wave = make_wave(point, hull.g)
                except HullsimError as exc:
                    raise HullsimError(f"sweep point H {H:g} m, T {T:g} s: {exc}") from None
                top = float(max(wave.omega))
                if shortest is None or top > shortest[0]:
                    shortest = (top, wave)
    _warn_once([str(w.message) for w in caught], "sweep points")
    prepare_run(
        hull, shortest[1], list(MODELS), args.duration, args.dt, theta0, args.initial_heave, cap
    )


def _warn_once(messages: list[str], what: str) -> None:
    """Warn with the first of ``messages``, saying how many more there were."""
    if messages:
        more = len(messages) - 1
        warnings.warn(messages[0] + (f" (and {more} more {what})" if more else ""), stacklevel=3)


def _run_sweep(args: argparse.Namespace, theta0, cap, release) -> int:
    from hullsim.io import dumps, write_text
    from hullsim.models import mapping
    from hullsim.sweep import Point, run_sweep
    from hullsim.validate import SWEEP_COLUMNS

    periods = _sweep_values(args.sweep_period, args.wave_period, "--sweep-period", "--wave-period")
    heights = _sweep_values(args.sweep_height, args.wave_height, "--sweep-height", "--wave-height")
    limits.SWEEP_POINTS.check(
        len(heights) * len(periods),
        f"--sweep-height x --sweep-period ({len(heights):,} x {len(periods):,} points)",
    )
    hull = load_hull_from_args(args)
    check_sweep(args, hull, heights, periods, theta0, cap)  # every point, before any task
    release()
    options = {k: getattr(args, k) for k in _POINT_OPTIONS}
    # heights outer, periods inner (the table's order)
    points = [
        Point(
            f"H{i:03d}_T{j:03d}",
            sweep_point,
            {
                "options": options,
                "height": H,
                "period": T,
                "initial_roll": theta0,
                "capsize_angle": cap,
            },
        )
        for i, H in enumerate(heights)
        for j, T in enumerate(periods)
    ]
    res, stats = run_sweep(
        points, args.out, {"kind": "validate"}, scheduler=args.scheduler, label="validate sweep"
    )
    rows = [res[p.key] for p in points]
    rest = mapping.restoring_fit(hull)
    lin = mapping.linear_coefficients(hull, rest)
    prov = provenance(args, hull, seed=args.seed, dt=args.dt)
    result = {
        "sweep": rows,
        "heave_roll_frequency_ratio": lin.omega_heave / lin.omega_roll,
        "roll_natural_frequency_rad_s": lin.omega_roll,
        "heave_natural_frequency_rad_s": lin.omega_heave,
        "half_heave_natural_frequency_rad_s": 0.5 * lin.omega_heave,
        "capsize_disagreements": sum(bool(r["capsize_disagreement"]) for r in rows),
        "sweep_points": {"computed": len(stats.computed), "reused": len(stats.reused)},
    }
    result.update(prov)
    if args.csv:
        write_text(args.csv, _csv(rows, SWEEP_COLUMNS, "hullsim validate: " + dumps(prov)))
    if args.png:
        from viz.validate_plots import plot_sweep

        plot_sweep(
            rows,
            lin.omega_roll,
            lin.omega_heave,
            args.png,
            title=f"{hull.name}: coupled vs reduced "
            f"(heave/roll {lin.omega_heave / lin.omega_roll:.2f})",
        )
    if args.json:
        sys.stdout.write(dumps(result) + "\n")
        return 0
    lines = [
        f"{hull.name}: heave/roll frequency ratio {result['heave_roll_frequency_ratio']:.3f}; "
        f"omega_roll {lin.omega_roll:.4f}, omega_heave {lin.omega_heave:.4f}, "
        f"omega_heave/2 {0.5 * lin.omega_heave:.4f} rad/s",
        f"{'H m':>6s} {'T s':>7s} {'we/wr':>6s} {'we/wh':>6s} {'coupled':>8s} {'reduced':>8s} "
        f"{'rel diff':>9s} {'max diff':>9s} {'phase':>7s} {'slave m':>8s}  capsize",
    ]
    for r in rows:
        ca = r["coupled_roll_amplitude_deg"]
        ra = r["reduced_roll_amplitude_deg"]
        ph = r["phase_diff_deg"]
        capt = "-"
        if r["coupled_capsized"] or r["reduced_capsized"]:
            capt = "coupled" if r["coupled_capsized"] else ""
            capt += ("+" if capt else "") + "reduced" if r["reduced_capsized"] else ""
            capt += " DISAGREE" if r["capsize_disagreement"] else ""
        lines.append(
            f"{r['wave_height_m']:6.3g} {r['wave_period_s']:7.3f} "
            f"{r['encounter_roll_frequency_ratio']:6.3f} "
            f"{r['encounter_heave_frequency_ratio']:6.3f} "
            f"{'-' if ca is None else f'{ca:.2f}°':>8s} {'-' if ra is None else f'{ra:.2f}°':>8s} "
            f"{_pct(r['roll_amplitude_rel_diff']):>9s} {_pct(r['max_roll_diff_rel'], False):>9s} "
            f"{'-' if ph is None else f'{ph:+.1f}°':>7s} {r['heave_slave_error_m']:8.4f}  {capt}"
        )
    if args.csv:
        lines.append(f"table written to {args.csv}")
    if args.png:
        lines.append(f"plot written to {args.png}")
    sys.stdout.write("\n".join(lines) + "\n")
    return 0


def _csv(rows: list[dict], columns, comment: str) -> str:
    out = [f"# {line}" for line in comment.splitlines()]
    out.append(",".join(columns))
    for r in rows:
        cells = []
        for c in columns:
            v = r.get(c)
            if v is None:
                cells.append("")
            elif isinstance(v, bool):
                cells.append("true" if v else "false")
            elif isinstance(v, float):
                cells.append(f"{v:.10g}" if math.isfinite(v) else "")
            else:
                cells.append(str(v))
        out.append(",".join(cells))
    return "\n".join(out) + "\n"
