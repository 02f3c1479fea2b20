"""``hullsim simulate``: one hull in one sea through the coupled, reduced and canonical models."""

from __future__ import annotations

import argparse
import contextlib
import math
import sys
import warnings

from hullsim import limits
from hullsim.errors import HullsimError
from hullsim.models import DEFAULT, MODELS
from hullsim.ui.common import (
    RUN_OPTIONS,
    add_hull_args,
    add_speed_arg,
    load_hull_from_args,
    provenance,
)


def register(sub) -> None:
    """Add the ``simulate`` command to the CLI's subparsers."""
    p = sub.add_parser(
        "simulate",
        help="simulate heave, sway and roll in waves (coupled, reduced, canonical models; fk on "
        "request)",
        description="Simulate a hull in a sea with the coupled Froude-Krylov model (eqs 25-28), "
        "the reduced GZ model (30a/31a) and the canonical equation (36); report roll (relative "
        "to the wave normal, from upright), heave, sway and capsize.",
    )
    add_hull_args(p)
    add_sea_args(p)
    r = p.add_argument_group("run")
    r.add_argument(
        "--model",
        choices=[*MODELS, "all"],
        default=None,
        help="the model to run (default coupled, reduced and canonical, in this order; all "
        "adds fk, the exact Froude-Krylov pressure under the curved surface)",
    )
    add_run_args(r)
    r.add_argument(
        "--fk-terms",
        metavar="TERMS",
        help="the fk model's pressure terms, comma-separated from first, rocking, bending, "
        "oblique, rest (default all: the exact pressure; first alone is coupled's)",
    )
    r.add_argument(
        "--fk-extension",
        metavar="NAME",
        help="the fk model's pressure above the mean level: wheeler (stretching, the "
        "default) or linear (extrapolation)",
    )
    p.add_argument("--csv", metavar="FILE", help="write the time series to FILE")
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    add_recording_args(p)
    p.set_defaults(func=run)


def add_sea_args(p: argparse.ArgumentParser) -> None:
    """The sea options shared by ``simulate`` and ``validate``."""
    w = p.add_argument_group("sea")
    w.add_argument(
        "--wave-height",
        type=float,
        required=True,
        metavar="H",
        help="crest-to-trough height H = 2A, m (Hs for a spectrum; 0 = calm water)",
    )
    w.add_argument(
        "--wave-period",
        type=float,
        metavar="T",
        help="wave period, s (Tp for a spectrum); required unless --wave-height 0",
    )
    w.add_argument(
        "--heading",
        type=float,
        default=90.0,
        metavar="DEG",
        help="direction of travel: 90 = beam sea towards port (+y), 270 towards "
        "starboard; others oblique (default 90)",
    )
    w.add_argument("--depth", type=float, metavar="D", help="water depth, m (default deep)")
    add_speed_arg(w)
    w.add_argument(
        "--spectrum",
        choices=["jonswap", "pm"],
        help="irregular sea from a JONSWAP or Pierson-Moskowitz spectrum",
    )
    w.add_argument("--seed", type=int, help="random seed of the irregular sea")
    w.add_argument(
        "--pulse-cycles",
        type=float,
        metavar="N",
        help="a pulse of N regular waves (N > 0, not necessarily whole) instead of a steady "
        "sea, its amplitude tapered by sin^2 ramps over the first and the last cycle (over "
        "half the pulse each if N < 2) and travelling with the wave (hullsim.waves.pulse)",
    )
    w.add_argument(
        "--linear-ge",
        action="store_true",
        help="use the paper's linearised g_e (eqs 22-24) instead of the exact vector",
    )


def add_run_args(r) -> None:
    """The run options shared by ``simulate`` and ``validate`` (duration, dt, start, capsize)."""
    r.add_argument(
        "--duration", type=float, default=300.0, metavar="S", help="simulated time, s (default 300)"
    )
    r.add_argument("--dt", type=float, default=0.02, metavar="S", help="RK4 step, s (0.02)")
    r.add_argument(
        "--initial-roll",
        type=float,
        metavar="DEG",
        help="initial relative roll, deg (default the calm-water equilibrium)",
    )
    r.add_argument(
        "--initial-heave",
        type=float,
        default=0.0,
        metavar="M",
        help="initial rise of G above static balance, m (coupled model)",
    )
    r.add_argument(
        "--capsize-angle",
        type=float,
        metavar="DEG",
        help="capsize at this relative roll (default: angle of vanishing stability)",
    )
    r.add_argument(
        "--reduction",
        default="along-hull",
        metavar="R",
        help="the reduced model's wave: along-hull (default: static balance in the wave along "
        "the hull, each station its own surface and g_e; in long beam seas eq. 30a itself) or "
        "midship (the midship wave as if uniform along the hull, for comparison)",
    )


def add_recording_args(p: argparse.ArgumentParser) -> None:
    """``--rrd FILE``, ``--spawn`` and ``--fps`` (a rerun recording of the run)."""
    g = p.add_argument_group("rerun recording")
    g.add_argument("--rrd", metavar="FILE", help="write a rerun recording (.rrd) of the motions")
    g.add_argument(
        "--spawn",
        action="store_true",
        help="open the recording in a rerun viewer (where a display exists)",
    )
    g.add_argument(
        "--fps",
        type=float,
        default=60.0,
        metavar="N",
        help="section frames per simulated second in the recording, at most (60)",
    )


def write_rrd(args: argparse.Namespace, sim, prov: dict, extra: dict | None = None) -> dict:
    """Write the recording asked for by ``--rrd`` (viz is imported here only)."""
    limits.RECORDING_FPS.check(args.fps, "--fps")
    from hullsim.io import dumps
    from viz.recording import record_simulation

    props = {
        "provenance": {"hullsim_version": prov["hullsim_version"], "inputs": dumps(prov["inputs"])}
    }
    props.update(extra or {})
    return record_simulation(args.rrd, sim, fps=args.fps, properties=props, spawn=args.spawn)


def make_wave(args: argparse.Namespace, g: float):
    """The :class:`hullsim.waves.Wave` the options describe (:func:`hullsim.waves.sea`)."""
    from hullsim.ui.common import WAVE_OPTIONS
    from hullsim.waves import sea

    return sea(
        args.wave_height,
        args.wave_period,
        args.heading,
        args.depth,
        spectrum=args.spectrum,
        seed=args.seed,
        pulse_cycles=args.pulse_cycles,
        linear=args.linear_ge,
        g=g,
        names=WAVE_OPTIONS,
        speed=args.speed,
    )


@contextlib.contextmanager
def warnings_after_checks():
    """Hold the warnings given while a command checks its inputs; yield ``release``.

    ``release()`` gives the warnings held so far, each text once (call it when the
    checks are done and the work starts); the rest are given when the block ends.  If
    the block raises (a refused input), the held warnings are dropped, so that the
    refusal is the one line on stderr.
    """
    show = warnings.showwarning
    seen: set[str] = set()
    with warnings.catch_warnings(record=True) as held:

        def release() -> None:
            for w in held:
                text = str(w.message)
                if text not in seen:
                    seen.add(text)
                    show(w.message, w.category, w.filename, w.lineno)
            held.clear()

        yield release
        release()


def _progress(total: int, enabled: bool, release=None):
    if release is not None:  # the checks are done: the run starts
        release()
    from tqdm import tqdm

    return tqdm(
        total=total,
        unit="step",
        unit_scale=True,
        desc="simulate",
        leave=False,
        disable=not enabled,
        file=sys.stderr,
        mininterval=0.5,
    )


def check_run_args(args: argparse.Namespace) -> tuple[float | None, float | None]:
    """Check the run, heading and recording options before anything is loaded or kept.

    The step count (:func:`hullsim.models.simulate.run_steps`), the ranges of
    :mod:`hullsim.limits` and, with ``--rrd``, the frame rate and the number of frames
    (:data:`hullsim.limits.RECORDING_FRAMES`).  Returns (initial roll, capsize angle) in
    rad.
    """
    from hullsim.models.simulate import check_work, run_steps

    steps = run_steps(args.duration, args.dt, RUN_OPTIONS)
    stations = getattr(args, "stations", None)
    if isinstance(stations, int) and 0 < stations <= limits.STATIONS.maximum:
        # the work of a run, before the hull is sliced (again after, for its own)
        check_work(stations, steps, _models(args), RUN_OPTIONS)
    limits.WAVE_HEADING.check(args.heading, "--heading")
    limits.SPEED.check(args.speed, "--speed")
    if args.initial_roll is not None:
        limits.INITIAL_ROLL.check(args.initial_roll, "--initial-roll")
    if args.capsize_angle is not None:
        limits.CAPSIZE_ANGLE.check(args.capsize_angle, "--capsize-angle")
    limits.INITIAL_HEAVE.check(args.initial_heave, "--initial-heave")
    if args.spawn and not args.rrd:
        raise HullsimError("--spawn needs --rrd FILE (the recording to open)")
    fps = limits.RECORDING_FPS.check(args.fps, "--fps")
    if args.rrd:
        from viz.recording import frame_count

        limits.RECORDING_FRAMES.check(
            frame_count(steps + 1, args.dt, fps),
            f"--rrd frames ({args.duration:g} s at --fps {fps:g}, at most one a step)",
        )
    theta0 = None if args.initial_roll is None else math.radians(args.initial_roll)
    cap = None if args.capsize_angle is None else math.radians(args.capsize_angle)
    return theta0, cap


def _models(args: argparse.Namespace) -> list[str]:
    """The models ``--model`` names (all of :data:`hullsim.models.MODELS` for ``all``,
    :data:`hullsim.models.DEFAULT` without it)."""
    name = getattr(args, "model", None)  # validate runs the default ones
    if name is None:
        return list(DEFAULT)
    return list(MODELS) if name == "all" else [name]


def run(args: argparse.Namespace) -> int:
    """Execute ``hullsim simulate`` (warnings given once the inputs passed every check)."""
    with warnings_after_checks() as release:
        return _run(args, release)


def progress_bar(args: argparse.Namespace, hull, models: list[str], release):
    """The progress factory of a run: a bar on a terminal for runs longer than a few
    seconds (the coupled model makes ~5e6 station-clips/s); ``release`` is called first."""
    steps = int(round(args.duration / args.dt))
    per_station = any(MODELS[m].per_station for m in models)
    work = steps * (hull.sections.n_stations if per_station else 1)
    enabled = work > 5_000_000 and sys.stderr.isatty()
    return lambda n: _progress(n, enabled, release)


def load_sea(args: argparse.Namespace):
    """The hull and the sea of the options (the seabed checked against the keel first)."""
    from hullsim.models.simulate import check_keel

    hull = load_hull_from_args(args)
    check_keel(hull, args.depth, RUN_OPTIONS)
    return hull, make_wave(args, hull.g)


def fk_model(args: argparse.Namespace) -> dict:
    """``{"fk": FKModel(...)}`` for ``--fk-terms`` / ``--fk-extension`` (checked here, one
    line naming the option for an unknown name), ``{}`` without them."""
    terms = getattr(args, "fk_terms", None)
    ext = getattr(args, "fk_extension", None)
    if terms is None and ext is None:
        return {}
    from hullsim.models.fk import FKModel

    return {
        "fk": FKModel(terms if terms is not None else "all", ext if ext is not None else "wheeler")
    }


def _run(args: argparse.Namespace, release) -> int:
    from hullsim.io import dumps, write_text
    from hullsim.models.simulate import simulate

    theta0, cap = check_run_args(args)
    configured = fk_model(args)
    hull, wave = load_sea(args)
    models = _models(args)
    if configured and "fk" not in models:
        warnings.warn(
            "--fk-terms and --fk-extension apply to the fk model only (--model fk or all)",
            stacklevel=2,
        )
    bar = progress_bar(args, hull, models, release)
    run = (args.duration, args.dt, theta0, args.initial_heave, cap)
    sim = simulate(
        hull, wave, models, *run, bar, RUN_OPTIONS, reduction=args.reduction, configured=configured
    )
    prov = provenance(args, hull_resolved=hull.source, seed=args.seed, dt=args.dt)
    result = sim.to_json() | prov
    result["seed"] = args.seed
    lines = [sim.text()]
    if args.csv:
        write_text(args.csv, sim.csv_text("hullsim simulate: " + dumps(prov).replace("\n", " ")))
        lines.append(f"time series written to {args.csv}")
    if args.rrd:
        result["recording"] = write_rrd(args, sim, prov)
        lines.append(
            f"rerun recording written to {args.rrd} ({result['recording']['frames']} "
            "frames): open it with `rerun " + str(args.rrd) + "`"
        )
    sys.stdout.write((dumps(result) if args.json else "\n".join(lines)) + "\n")
    return 0
