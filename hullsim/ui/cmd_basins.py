"""Commands ``basin``, ``integrity`` and ``capsize-diagram`` (paper §3.2, Figs 5, 6).

numba, dask and matplotlib are imported inside the command functions only, so
``hullsim --help`` stays fast.
"""

from __future__ import annotations

import argparse
import math

from hullsim.errors import HullsimError
from hullsim.ui.common import add_output_args, emit, parse_range, provenance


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


def _add_equation_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("canonical equation (36)/(46)/(45)")
    g.add_argument(
        "--eq",
        choices=["36", "46", "45"],
        default="36",
        help="36: cos/sin (psi 0), 46: sin/sin (psi 270), 45: general phase --psi",
    )
    g.add_argument("--psi", type=float, metavar="DEG", help="parametric phase for --eq 45, deg")
    g.add_argument("--beta", type=float, default=0.1, help="damping coefficient (default 0.1)")
    g.add_argument("--omega", type=float, default=0.85, help="frequency ratio (default 0.85)")


def _add_basin_args(p: argparse.ArgumentParser) -> None:
    # defaults are None and resolved from hullsim.dynamics.basins inside the commands, so
    # that registering the commands does not import numba
    g = p.add_argument_group("basin")
    g.add_argument("--grid", type=int, default=201, help="starts per side (default 201)")
    g.add_argument("--cycles", type=int, help="forcing cycles a safe start survives (default 16)")
    g.add_argument("--steps", type=int, help="RK4 steps per forcing cycle (default 100)")
    g.add_argument(
        "--phase",
        type=float,
        default=0.0,
        metavar="DEG",
        help="start phase omega t0, degrees (default 0)",
    )
    g.add_argument("--escape", type=float, help="escape threshold on x (default 1.5)")
    g.add_argument(
        "--window",
        type=_window_arg,
        default=None,
        metavar="XMIN,XMAX,VMIN,VMAX",
        help="window of starts (default -0.8,1.2,-1,1 as in Fig. 5)",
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
        description="Safe basin of the canonical equation (36)/(46)/(45): the "
        "starts (x(0), x'(0)) that do not escape within N cycles.",
    )
    p.add_argument("--F", type=float, default=0.0, help="direct forcing F (eq. 34)")
    p.add_argument("--G", type=float, default=0.0, help="parametric forcing G (eq. 35)")
    _add_equation_args(p)
    _add_basin_args(p)
    add_output_args(p)
    p.set_defaults(func=cmd_basin)

    p = sub.add_parser(
        "integrity",
        help="integrity diagram along a ray G = alpha F (Fig. 6)",
        description="GIM, LIM and IF of the safe basin against F along the "
        "control ray G = alpha F, as a resumable Dask sweep.",
    )
    p.add_argument(
        "--ray",
        type=float,
        required=True,
        metavar="ALPHA",
        help="slope of the control ray G = ALPHA F",
    )
    p.add_argument("--F", required=True, metavar="START:STOP:STEP", help="F values")
    _add_equation_args(p)
    _add_basin_args(p)
    _add_sweep_args(p)
    p.add_argument(
        "--no-attractors",
        action="store_true",
        help="skip the attractor search (no LIM, no steady-state escape)",
    )
    add_output_args(p)
    p.set_defaults(func=cmd_integrity)


def _add_sweep_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("sweep (Dask)")
    g.add_argument(
        "--scheduler",
        metavar="ADDR",
        help="address of an existing Dask scheduler (default: a local cluster)",
    )
    g.add_argument(
        "--workers",
        type=int,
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


def cmd_basin(args: argparse.Namespace) -> int:
    """``hullsim basin``: safe basin, safe fraction and normalised integrity."""
    import numpy as np

    from hullsim.dynamics.basins import canonical_model, safe_basin
    from hullsim.dynamics.integrity import find_attractors, integrity_factor, reference

    _resolve(args)
    window = args.window
    model = canonical_model(args.F, args.G, args.beta, args.omega, _psi(args), args.escape)
    kw = {
        "grid": args.grid,
        "cycles": args.cycles,
        "steps_per_cycle": args.steps,
        "phase_deg": args.phase,
        "window": window,
    }
    b = safe_basin(model, **kw)
    ref = reference(model, **kw)
    att = find_attractors(b)
    if_raw = integrity_factor(b)
    result = {
        "safe_fraction": b.safe_fraction,
        "integrity": b.safe_fraction / ref.gim,
        "IF": if_raw / ref.if_,
        "LIM": [a.lim / ref.lim for a in att],
        "attractors": [
            {
                "points": a.points.tolist(),
                "period": a.period,
                "basin_fraction": a.basin_fraction,
                "lim": a.lim,
            }
            for a in att
        ],
        "reference": {"safe_fraction": ref.gim, "IF": ref.if_, "LIM": ref.lim},
        "window": list(window),
        "provenance": provenance(args, psi_rad=model.psi),
    }
    if args.npz:
        from hullsim.io import atomic_path

        with atomic_path(args.npz) as tmp:
            with open(tmp, "wb") as fh:
                np.savez_compressed(
                    fh,
                    safe=b.safe,
                    x0=b.xs,
                    v0=b.vs,
                    escape_cycle=b.escape_cycle,
                    x_end=b.x_end,
                    v_end=b.v_end,
                )
    if args.png:
        from viz.basin_plots import basin_portrait

        basin_portrait(
            b.safe,
            window,
            args.png,
            title=f"eq. ({args.eq}) F = {args.F:g}, G = {args.G:g}, phase {args.phase:g} deg",
            attractors=[a.points for a in att],
        )
    text = (
        f"safe fraction {b.safe_fraction:.4f} of the window, integrity (GIM) "
        f"{result['integrity']:.4f}, IF {result['IF']:.4f}, {len(att)} attractor(s)"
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
