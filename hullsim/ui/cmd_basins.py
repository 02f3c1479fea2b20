"""Commands ``basin``, ``integrity`` and ``capsize-diagram`` (paper §3.2, Figs 5, 6).

numba, dask and matplotlib are imported inside the command functions only, so
``hullsim --help`` stays fast.
"""

from __future__ import annotations

import argparse
import math

from hullsim import limits
from hullsim.errors import HullsimError
from hullsim.ui.common import (
    add_equation_args,
    add_hull_args,
    add_study_outputs,
    count_arg,
    emit,
    finite_float,
    hull_overrides,
    load_hull_from_args,
    parse_range,
    provenance,
    range_arg,
)

#: The options of the canonical basin, as the library's checks name their inputs
#: (:data:`hullsim.dynamics.basins.NAMES`).
BASIN_OPTIONS = {
    "F": "--F",
    "G": "--G",
    "beta": "--beta",
    "omega": "--omega",
    "psi": "--psi",
    "escape": "--escape",
    "grid": "--grid",
    "cycles": "--cycles",
    "steps": "--steps",
    "phase": "--phase",
    "window": "--window",
}
#: The options of a hull's basin (its F, G, beta, omega come from the mapping).
HULL_OPTIONS = {
    "grid": "--grid",
    "cycles": "--cycles",
    "steps": "--steps",
    "phase": "--phase",
    "heading": "--heading",
    "period": "--wave-period",
    "height": "--wave-height",
    "window": "--window (mapped to the canonical x, x')",
}


def _window(text: str) -> tuple[float, float, float, float]:
    parts = text.split(",")
    try:
        w = tuple(float(p) for p in parts)
    except ValueError:
        raise HullsimError(f"--window must be XMIN,XMAX,VMIN,VMAX, got {text!r}") from None
    if len(w) != 4 or not all(math.isfinite(v) for v in w):
        raise HullsimError(
            f"--window must be four finite numbers XMIN,XMAX,VMIN,VMAX, got {text!r}"
        )
    if not (w[1] > w[0] and w[3] > w[2]):
        raise HullsimError(f"--window is empty: {text!r}")
    return w  # type: ignore[return-value]


def _add_basin_args(p: argparse.ArgumentParser) -> None:
    # defaults are None and resolved from hullsim.dynamics.basins inside the commands, so
    # that registering the commands does not import numba
    g = p.add_argument_group("basin")
    g.add_argument(
        "--grid",
        type=count_arg(limits.GRID),
        help="starts per side (default 201; 21 with --model coupled)",
    )
    g.add_argument(
        "--cycles",
        type=count_arg(limits.CYCLES),
        help="forcing cycles a safe start survives (default 16)",
    )
    g.add_argument(
        "--steps",
        type=count_arg(limits.BASIN_STEPS),
        help="RK4 steps per forcing cycle (default 100)",
    )
    g.add_argument(
        "--phase",
        type=range_arg(limits.ANGLE),
        default=0.0,
        metavar="DEG",
        help="start phase omega t0, degrees (default 0)",
    )
    g.add_argument(
        "--escape", type=range_arg(limits.ESCAPE), help="escape threshold on x (default 1.5)"
    )
    g.add_argument(
        "--window",
        type=_window_arg,
        default=None,
        metavar="XMIN,XMAX,VMIN,VMAX",
        help="window of starts x, x' (default -0.8,1.2,-1,1 as in Fig. 5); with HULL roll "
        "angle and rate, deg and deg/s (default that window mapped by (32)-(35))",
    )
    p.add_argument("--npz", metavar="FILE", help="write the arrays to FILE (.npz)")


def _resolve(args: argparse.Namespace) -> None:
    """Fill the basin options left at None with the library's defaults."""
    from hullsim.dynamics import basins as b

    if args.cycles is None:
        args.cycles = b.DEFAULT_CYCLES
    if args.steps is None:
        args.steps = b.DEFAULT_STEPS
    if args.escape is None:
        args.escape = b.DEFAULT_ESCAPE
    if args.window is None:
        args.window = b.DEFAULT_WINDOW
    if args.grid is None:
        args.grid = 201


def _window_arg(text: str):
    try:
        return _window(text)
    except HullsimError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def register(sub) -> None:
    """Add the ``basin``, ``integrity`` and ``capsize-diagram`` commands."""
    p = sub.add_parser(
        "basin",
        help="safe basin of non-capsizing starts (Fig. 5)",
        description="Safe basin of the canonical equation (36)/(46)/(45), or with HULL of "
        "the hull's reduced roll model in a regular beam wave: the starts that do not "
        "capsize within N cycles.",
    )
    add_hull_args(p, optional=True)  # without HULL: the canonical equation
    p.add_argument(
        "--F", type=range_arg(limits.FORCING_F), help="direct forcing F (eq. 34), default 0"
    )
    p.add_argument(
        "--G", type=range_arg(limits.FORCING_G), help="parametric forcing G (eq. 35), default 0"
    )
    add_equation_args(p)
    _add_wave_args(p)
    p.add_argument(
        "--model",
        choices=["reduced", "coupled"],
        default="reduced",
        help="with HULL: the reduced roll model (30a), or the coupled heave-sway-roll "
        "model (25-28) on a small grid",
    )
    _add_basin_args(p)
    add_study_outputs(p, cmd_basin)

    p = sub.add_parser(
        "integrity",
        help="integrity diagram along a ray G = alpha F (Fig. 6)",
        description="GIM, LIM and IF of the safe basin against F along the "
        "control ray G = alpha F, as a resumable Dask sweep.",
    )
    p.add_argument(
        "--ray",
        type=range_arg(limits.RAY_SLOPE),
        required=True,
        metavar="ALPHA",
        help="slope of the control ray G = ALPHA F",
    )
    p.add_argument("--F", required=True, metavar="START:STOP:STEP", help="F values")
    add_equation_args(p)
    _add_basin_args(p)
    _add_sweep_args(p)
    p.add_argument(
        "--no-attractors",
        action="store_true",
        help="skip the attractor search (no LIM, no steady-state escape)",
    )
    add_study_outputs(p, cmd_integrity)

    p = sub.add_parser(
        "capsize-diagram",
        help="transient capsize diagram and index of capsizability of a hull",
        description="Critical wave height (integrity through 0.5 under a pulse of regular "
        "waves) against wave period, and the index of capsizability (lowest critical H/lambda).",
    )
    add_hull_args(p)
    p.add_argument(
        "--periods",
        metavar="START:STOP:STEP",
        help="wave periods, s (default: roll period / 1.3 ... / 0.7)",
    )
    p.add_argument(
        "--heights",
        metavar="START:STOP:STEP",
        help="wave heights, m (default: 24 steps up to steepness 1/10 at the roll period)",
    )
    p.add_argument(
        "--pulse-cycles",
        type=count_arg(limits.CYCLES),
        default=8,
        metavar="N",
        help="the pulse: N whole cycles (an integer) of the regular wave at full amplitude "
        "from the start, no ramps, each start judged over those N cycles (default 8); not "
        "the tapered pulse of simulate --pulse-cycles",
    )
    p.add_argument(
        "--measure",
        choices=["GIM", "IF"],
        default="GIM",
        help="integrity measure for the critical level (default GIM)",
    )
    p.add_argument(
        "--grid", type=count_arg(limits.GRID), default=101, help="starts per side (default 101)"
    )
    p.add_argument(
        "--steps",
        type=count_arg(limits.BASIN_STEPS),
        help="RK4 steps per wave period (default 100)",
    )
    p.add_argument(
        "--phase",
        type=range_arg(limits.ANGLE),
        default=0.0,
        metavar="DEG",
        help="wave phase at the start, deg (default 0: crest at the hull)",
    )
    _add_wave_args(p, single=False)
    _add_sweep_args(p)
    p.add_argument("--npz", metavar="FILE", help="write the arrays to FILE (.npz)")
    add_study_outputs(p, cmd_capsize_diagram)


def _add_wave_args(p: argparse.ArgumentParser, single: bool = True) -> None:
    g = p.add_argument_group("wave (with HULL)")
    if single:
        g.add_argument("--wave-height", type=finite_float, metavar="H", help="wave height H, m")
        g.add_argument("--wave-period", type=finite_float, metavar="T", help="wave period T, s")
    g.add_argument(
        "--heading",
        type=range_arg(limits.ANGLE),
        default=90.0,
        metavar="DEG",
        help="wave direction of travel, deg (default 90: beam sea towards port)",
    )


def _add_sweep_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("sweep (Dask)")
    g.add_argument(
        "--scheduler",
        metavar="ADDR",
        help="address of an existing Dask scheduler (default: a local cluster)",
    )
    g.add_argument(
        "--workers",
        type=count_arg(limits.WORKERS),
        help="local cluster worker processes (default: one in-process worker)",
    )
    g.add_argument(
        "--out",
        metavar="DIR",
        help="keep finished points in DIR; a rerun with the same DIR resumes",
    )


def _psi(args) -> float:
    from hullsim.models.canonical import psi_for

    return psi_for(args.eq, args.psi)


def _attractors_json(att) -> list[dict]:
    return [
        {
            "points": a.points.tolist(),
            "period": a.period,
            "basin_fraction": a.basin_fraction,
            "lim": a.lim,
        }
        for a in att
    ]


def _save_npz(path: str, **arrays) -> None:
    import numpy as np

    from hullsim.io import atomic_path

    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            np.savez_compressed(fh, **arrays)


def cmd_basin(args: argparse.Namespace) -> int:
    """``hullsim basin``: safe basin, safe fraction and normalised integrity."""
    if args.hull is not None:
        return _cmd_hull_basin(args)
    for opt in ("wave_height", "wave_period"):
        if getattr(args, opt) is not None:
            raise HullsimError(f"--{opt.replace('_', '-')} needs a HULL")
    if args.model != "reduced":
        raise HullsimError("--model applies to a HULL")
    if args.heading != 90.0 or hull_overrides(args):
        raise HullsimError("--heading and the loading overrides apply to a HULL")
    from hullsim.dynamics.basins import canonical_model, check_basin_args, safe_basin
    from hullsim.dynamics.integrity import find_attractors, integrity_factor, reference

    _resolve(args)
    F = 0.0 if args.F is None else args.F
    G = 0.0 if args.G is None else args.G
    window = args.window
    model = canonical_model(F, G, args.beta, args.omega, _psi(args), args.escape)
    kw = {
        "grid": args.grid,
        "cycles": args.cycles,
        "steps_per_cycle": args.steps,
        "phase_deg": args.phase,
        "window": window,
    }
    check_basin_args(model, **kw, names=BASIN_OPTIONS)
    b = safe_basin(model, **kw)
    ref = reference(model, **kw)
    att = find_attractors(b)
    if_raw = integrity_factor(b)
    result = {
        "safe_fraction": b.safe_fraction,
        "integrity": b.safe_fraction / ref.gim,
        "IF": if_raw / ref.if_,
        "LIM": [None if ref.lim is None else a.lim / ref.lim for a in att],
        "attractors": _attractors_json(att),
        "reference": {"safe_fraction": ref.gim, "IF": ref.if_, "LIM": ref.lim},
        "window": list(window),
        "provenance": provenance(args, psi_rad=model.psi),
    }
    if args.npz:
        _save_npz(
            args.npz,
            safe=b.safe,
            x0=b.xs,
            v0=b.vs,
            escape_cycle=b.escape_cycle,
            x_end=b.x_end,
            v_end=b.v_end,
        )
    args.rrd_images = {"safe_basin": b.safe}
    if args.png:
        from viz.basin_plots import basin_portrait

        basin_portrait(
            b.safe,
            window,
            args.png,
            title=f"eq. ({args.eq}) F = {F:g}, G = {G:g}, phase {args.phase:g} deg",
            attractors=[a.points for a in att],
        )
    text = (
        f"safe fraction {b.safe_fraction:.4f} of the window, integrity (GIM) "
        f"{result['integrity']:.4f}, IF {result['IF']:.4f}, {len(att)} attractor(s)"
    )
    emit(result, args, text)
    return 0


def _hull_window(roll, text_window) -> tuple[float, float, float, float]:
    """A --window in deg and deg/s as the canonical window (x, x') of the kernel."""
    import math

    from hullsim.dynamics.basins import DEFAULT_WINDOW

    if text_window is None:
        return DEFAULT_WINDOW
    t0, t1, r0, r1 = text_window
    xa = sorted(float(v) for v in roll.x_of_theta([math.radians(t0), math.radians(t1)]))
    va = sorted(float(v) for v in roll.v_of_rate([math.radians(r0), math.radians(r1)]))
    return (xa[0], xa[1], va[0], va[1])


def _cmd_hull_basin(args: argparse.Namespace) -> int:
    import numpy as np

    from hullsim.dynamics import basins as B
    from hullsim.dynamics.capsize_diagram import hull_basin, hull_model, hull_roll
    from hullsim.dynamics.integrity import find_attractors, integrity_factor

    for opt in ("F", "G", "psi", "escape"):
        if getattr(args, opt) is not None:
            raise HullsimError(f"--{opt} applies to the canonical equation, not to a HULL")
    if args.eq != "36" or args.beta != 0.1 or args.omega != 0.85:
        raise HullsimError(
            "--eq, --beta and --omega apply to the canonical equation; a HULL "
            "takes its own from the mapping (33)-(35)"
        )
    if args.wave_height is None or args.wave_period is None:
        raise HullsimError("a HULL basin needs --wave-height H and --wave-period T")
    if args.grid is None:
        args.grid = 21 if args.model == "coupled" else 201
    if args.model == "coupled":
        limits.COUPLED_GRID.check(args.grid, "--grid")
    roll = hull_roll(load_hull_from_args(args))
    window = _hull_window(roll, args.window)
    cycles = B.DEFAULT_CYCLES if args.cycles is None else args.cycles
    steps = B.DEFAULT_STEPS if args.steps is None else args.steps
    # every option checked before the first start is integrated
    model, _ = hull_model(roll, args.wave_height, args.wave_period, args.heading, HULL_OPTIONS)
    B.check_basin_args(
        model, args.grid, cycles, steps, args.phase, window, HULL_OPTIONS, "capsize angles"
    )
    if args.model == "coupled":
        return _cmd_coupled_basin(args, roll, window, cycles, steps)
    kw = dict(
        grid=args.grid,
        pulse_cycles=cycles,
        steps_per_cycle=steps,
        phase_deg=args.phase,
        heading_deg=args.heading,
        window=window,
    )
    hb = hull_basin(roll, args.wave_height, args.wave_period, **kw)
    calm = hull_basin(roll, args.wave_height, args.wave_period, unforced=True, **kw)
    if not calm.basin.safe.any():
        raise HullsimError("no safe starts in calm water in this window")
    att = find_attractors(hb.basin)
    if_raw, if_ref = integrity_factor(hb.basin), integrity_factor(calm.basin)
    result = {
        "safe_fraction": hb.basin.safe_fraction,
        "integrity": hb.basin.safe_fraction / calm.basin.safe_fraction,
        "IF": if_raw / if_ref,
        "attractors_deg": [
            np.degrees(
                np.column_stack([roll.theta_of_x(a.points[:, 0]), roll.rate_of_v(a.points[:, 1])])
            ).tolist()
            for a in att
        ],
        "window_deg": list(hb.window_deg),
        "canonical_parameters": hb.canonical.to_json(),
        "escape_roll_deg": sorted(
            float(np.degrees(roll.theta_of_x(x))) for x in (roll.x_escape, roll.x_escape_lo)
        ),
        "reference": {"safe_fraction": calm.basin.safe_fraction, "IF": if_ref},
        "provenance": provenance(args),
    }
    if args.npz:
        _save_npz(
            args.npz,
            safe=hb.basin.safe,
            theta0_deg=hb.theta_deg,
            rate0_deg_s=hb.rate_deg_s,
            x0=hb.basin.xs,
            v0=hb.basin.vs,
            escape_cycle=hb.basin.escape_cycle,
        )
    args.rrd_images = {"safe_basin": hb.basin.safe}
    if args.png:
        from viz.basin_plots import basin_portrait

        pts = [np.array(p) for p in result["attractors_deg"]]
        basin_portrait(
            hb.basin.safe,
            hb.window_deg,
            args.png,
            title=f"{roll.hull.name}: H = {args.wave_height:g} m, "
            f"T = {args.wave_period:g} s, {cycles} waves",
            attractors=pts,
            xlabel="roll angle at start, deg",
            vlabel="roll rate at start, deg/s",
        )
    text = (
        f"{roll.hull.name}: safe fraction {hb.basin.safe_fraction:.4f} of the window, "
        f"integrity (GIM) {result['integrity']:.4f}, IF {result['IF']:.4f} "
        f"(canonical F = {hb.canonical.F:.4g}, G = {hb.canonical.G:.4g}, "
        f"omega = {hb.canonical.omega:.4g}, beta = {hb.canonical.beta:.4g})"
    )
    emit(result, args, text)
    return 0


def cmd_integrity(args: argparse.Namespace) -> int:
    """``hullsim integrity``: integrity diagram along a ray, as a resumable sweep."""
    import numpy as np

    from hullsim.dynamics.integrity import integrity_diagram

    Fs = parse_range(args.F, "--F")
    _resolve(args)
    window = args.window
    res, stats = integrity_diagram(
        args.ray,
        Fs,
        beta=args.beta,
        omega=args.omega,
        psi=_psi(args),
        grid=args.grid,
        cycles=args.cycles,
        steps_per_cycle=args.steps,
        phase_deg=args.phase,
        x_escape=args.escape,
        window=window,
        out_dir=args.out,
        scheduler=args.scheduler,
        workers=args.workers,
        attractors=not args.no_attractors,
        names={**BASIN_OPTIONS, "alpha": "--ray", "G": "G = --ray x --F"},
    )
    if args.npz:
        from hullsim.io import atomic_path

        with atomic_path(args.npz) as tmp:
            with open(tmp, "wb") as fh:
                np.savez_compressed(
                    fh,
                    F=np.array(res["F"]),
                    G=np.array(res["G"]),
                    GIM=np.array(res["integrity"]),
                    IF=np.array(res["IF"]),
                    safe_fraction=np.array(res["safe_fraction"]),
                )
    if args.png:
        from viz.basin_plots import integrity_diagram as plot

        lim = [row[0] if row and row[0] is not None else 0.0 for row in res["LIM"]]
        plot(
            [
                {
                    "label": f"G = {args.ray:g}F",
                    "F": res["F"],
                    "GIM": res["integrity"],
                    "IF": res["IF"],
                    "LIM": None if args.no_attractors else lim,
                    "F_M": res["F_M"],
                    "F_escape": res["F_escape"],
                }
            ],
            args.png,
            title=f"eq. ({args.eq}), beta = {args.beta:g}, omega = {args.omega:g}",
        )
    out = dict(res)
    out["sweep"] = {"computed": len(stats.computed), "reused": len(stats.reused), "out": args.out}
    out["provenance"] = provenance(args)
    lines = [f"{'F':>10} {'G':>10} {'GIM':>8} {'IF':>8}  attractors"]
    for F, G, g, i, n in zip(res["F"], res["G"], res["integrity"], res["IF"], res["n_attractors"]):
        lines.append(f"{F:10.5f} {G:10.5f} {g:8.4f} {i:8.4f}  {n}")
    lines.append(
        f"Melnikov F_M: {res['F_M']}, steady-state escape F: {res['F_escape']}, "
        f"cliff: {res['cliff']}"
    )
    emit(out, args, "\n".join(lines))
    return 0


def cmd_capsize_diagram(args: argparse.Namespace) -> int:
    """``hullsim capsize-diagram``: transient capsize diagram and index of capsizability."""
    import numpy as np

    from hullsim.dynamics import basins as B
    from hullsim.dynamics.capsize_diagram import capsize_diagram

    periods = None if args.periods is None else parse_range(args.periods, "--periods")
    heights = None if args.heights is None else parse_range(args.heights, "--heights")
    load_hull_from_args(args)  # a bad hull or loading fails here, in one line
    res, stats = capsize_diagram(
        args.hull,
        hull_overrides(args),
        periods=periods,
        heights=heights,
        pulse_cycles=args.pulse_cycles,
        grid=args.grid,
        steps_per_cycle=B.DEFAULT_STEPS if args.steps is None else args.steps,
        phase_deg=args.phase,
        heading_deg=args.heading,
        measure=args.measure,
        out_dir=args.out,
        scheduler=args.scheduler,
        workers=args.workers,
        names={
            **HULL_OPTIONS,
            "window": "window",
            "cycles": "--pulse-cycles",
            "periods": "--periods",
            "heights": "--heights",
        },
    )
    if args.npz:
        crit = [np.nan if h is None else h for h in res["critical_height_m"]]
        _save_npz(
            args.npz,
            periods_s=np.array(res["periods_s"]),
            heights_m=np.array(res["heights_m"]),
            integrity=np.array(res["integrity"], dtype=float),  # NaN above breaking
            critical_height_m=np.array(crit),
            breaking_height_m=np.array(res["breaking_height_m"]),
        )
    if args.png:
        from viz.basin_plots import capsize_diagram as plot

        idx = res["index"]
        plot(
            res["periods_s"],
            res["critical_height_m"],
            args.png,
            title=f"{args.hull}: transient capsize diagram, {args.pulse_cycles} waves",
            index=None if idx is None else (idx["period_s"], idx["steepness"]),
            breaking=res["breaking_height_m"],
        )
    out = dict(res)
    out["sweep"] = {"computed": len(stats.computed), "reused": len(stats.reused), "out": args.out}
    out["provenance"] = provenance(args)
    lines = [f"{'T, s':>8} {'H_crit, m':>10} {'H/lambda':>9}"]
    for T, h, st in zip(res["periods_s"], res["critical_height_m"], res["critical_steepness"]):
        lines.append(
            f"{T:8.3f} {'-' if h is None else f'{h:.3f}':>10} "
            f"{'-' if st is None else f'{st:.4f}':>9}"
        )
    idx = res["index"]
    lines.append(
        "index of capsizability: "
        + (
            "none (no critical height in the heights swept)"
            if idx is None
            else f"H/lambda = {idx['steepness']:.4f} at T = {idx['period_s']:.3f} s"
        )
    )
    emit(out, args, "\n".join(lines))
    return 0


def _cmd_coupled_basin(args, roll, window, cycles: int, steps: int) -> int:
    import numpy as np

    from hullsim.dynamics.capsize_diagram import coupled_basin

    grid = args.grid
    kw = dict(
        grid=grid,
        cycles=cycles,
        steps_per_cycle=steps,
        phase_deg=args.phase,
        heading_deg=args.heading,
        window=window,
    )
    safe, red = coupled_basin(roll, args.wave_height, args.wave_period, **kw)
    calm, _ = coupled_basin(roll, 0.0, args.wave_period, **kw)
    if not calm.any():
        raise HullsimError("no safe starts of the coupled model in calm water in this window")
    result = {
        "model": "coupled",
        "safe_fraction": float(safe.mean()),
        "integrity": float(safe.mean() / calm.mean()),
        "reduced_safe_fraction": red.basin.safe_fraction,
        "agreement_with_reduced": float(np.mean(safe == red.basin.safe)),
        "window_deg": list(red.window_deg),
        "canonical_parameters": red.canonical.to_json(),
        "reference": {"safe_fraction": float(calm.mean())},
        "provenance": provenance(args),
    }
    if args.npz:
        _save_npz(
            args.npz,
            safe=safe,
            reduced_safe=red.basin.safe,
            theta0_deg=red.theta_deg,
            rate0_deg_s=red.rate_deg_s,
        )
    if args.png:
        from viz.basin_plots import basin_portrait

        basin_portrait(
            safe,
            red.window_deg,
            args.png,
            title=f"{roll.hull.name} (coupled): H = {args.wave_height:g} m, "
            f"T = {args.wave_period:g} s, {cycles} waves",
            xlabel="roll angle at start, deg",
            vlabel="roll rate at start, deg/s",
        )
    text = (
        f"{roll.hull.name} (coupled model, {grid}x{grid}): safe fraction "
        f"{result['safe_fraction']:.4f}, integrity (GIM) {result['integrity']:.4f}; "
        f"reduced model {red.basin.safe_fraction:.4f}, same verdict on "
        f"{result['agreement_with_reduced'] * 100:.1f} % of the starts"
    )
    emit(result, args, text)
    return 0
