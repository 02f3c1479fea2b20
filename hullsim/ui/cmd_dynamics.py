"""Commands ``bifurcation``, ``bifurcation-diagram``, ``melnikov`` and ``mathieu`` (paper §3.1,
§3.3, Figs 3, 4, 7).

numba, scipy and matplotlib are imported inside the command functions only, so
``hullsim --help`` stays fast.
"""

from __future__ import annotations

import argparse
import math
import sys

from hullsim import limits
from hullsim.errors import HullsimError
from hullsim.ui.common import (
    add_equation_args,
    add_hull_args,
    add_study_outputs,
    count_arg,
    emit,
    finite_float,
    json_number,
    json_rows,
    parse_range,
    provenance,
    range_arg,
)

#: The options of the orbit analyses, as the library's checks name their inputs
#: (:data:`hullsim.dynamics.orbits.NAMES`).
RAY_OPTIONS = {
    "beta": "--beta",
    "omega": "--omega",
    "psi": "--psi",
    "steps": "--steps",
    "alpha": "--ray",
    "lam_max": "--F-max",
    "cascade": "--cascade",
    "crisis": "--crisis-cycles",
    "ramp": "--ramp-rate",
    "rays": "--rays",
    "r_max": "--F-max",
}


def _equation(args: argparse.Namespace) -> tuple[float, float, float]:
    """(beta, omega, psi) from the options (each checked against its range as parsed)."""
    from hullsim.models.canonical import psi_for

    return args.beta, args.omega, psi_for(args.eq, args.psi)


def _positive(name: str, value: float) -> float:
    if not (math.isfinite(value) and value > 0):
        raise HullsimError(f"{name} must be a finite number > 0, got {value}")
    return value


def _ray(text: str) -> float:
    """ALPHA of a control ray: within :data:`hullsim.limits.RAY_SLOPE`, or +-inf (the G
    axis)."""
    try:
        a = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"ALPHA must be a number (or inf), got {text!r}") from None
    if math.isnan(a):
        raise argparse.ArgumentTypeError("ALPHA must not be nan")
    return a if math.isinf(a) else limits.RAY_SLOPE.check(a)


def register(sub) -> None:
    """Add the ``bifurcation``, ``bifurcation-diagram``, ``melnikov`` and ``mathieu`` commands."""
    p = sub.add_parser(
        "bifurcation",
        help="folds, flips, period doubling and crisis along a ray (Fig. 3 inset)",
        description="Periodic orbits of the canonical equation by shooting, continued along the "
        "control ray G = ALPHA F: saddle-node folds A, B, flips C (with the "
        "period-doubling cascade), the boundary crisis E, and where each jump ends.",
    )
    add_hull_args(p, optional=True)
    p.add_argument(
        "--wave-period", type=finite_float, metavar="T", help="wave period for a HULL, s"
    )
    p.add_argument(
        "--restoring",
        choices=list(HULL_MODELS),
        help="a HULL's restoring: tabulated (its reduced roll model, as basin HULL; default) "
        "or quadratic (the fit (32): eq. 36)",
    )
    p.add_argument(
        "--heading",
        type=range_arg(limits.ANGLE),
        default=90.0,
        metavar="DEG",
        help="wave direction for a HULL: 90 beam sea towards port (default 90)",
    )
    p.add_argument("--depth", type=finite_float, metavar="D", help="water depth for a HULL, m")
    p.add_argument("--ray", type=_ray, metavar="ALPHA", help="control ray G = ALPHA F")
    add_equation_args(p)
    g = p.add_argument_group("numerics")
    g.add_argument(
        "--F-max",
        type=range_arg(limits.F_MAX),
        default=0.5,
        help="largest F followed (default 0.5)",
    )
    g.add_argument(
        "--steps",
        type=count_arg(limits.ORBIT_STEPS),
        default=200,
        help="RK4 steps per period (default 200)",
    )
    g.add_argument(
        "--cascade",
        type=count_arg(limits.CASCADE),
        default=6,
        help="period-doubling flips to locate, C included (default 6; the Feigenbaum "
        f"ratios count as converged from {FEIGENBAUM_MIN_LEVELS} flips on)",
    )
    g.add_argument(
        "--crisis-cycles",
        type=count_arg(limits.CRISIS_CYCLES),
        default=1000,
        help="periods an attractor must survive at each F (default 1000; 0: skip E)",
    )
    g.add_argument(
        "--ramp-rate",
        type=range_arg(limits.RAMP_RATE),
        default=1e-5,
        help="increase of F per period in the quasi-static sweeps (default 1e-5)",
    )
    add_study_outputs(p, cmd_bifurcation)

    p = sub.add_parser(
        "bifurcation-diagram",
        help="(F, G) bifurcation diagram (Figs 3, 7)",
        description="Loci of the folds A, B, the flip C and the crisis E in the (F, G) plane, "
        "from the analysis of a fan of rays, with the Mathieu (transcritical) "
        "points on the G axis and the Melnikov threshold.",
    )
    add_equation_args(p)
    g = p.add_argument_group("numerics")
    g.add_argument(
        "--rays",
        type=count_arg(limits.RAYS),
        default=48,
        help="rays over half a turn (the other half by (F,G)->(-F,-G); default 48)",
    )
    g.add_argument(
        "--F-max",
        type=range_arg(limits.F_MAX),
        default=0.4,
        help="largest |F| (and |G|/|alpha|) followed on a ray (default 0.4)",
    )
    g.add_argument(
        "--steps",
        type=count_arg(limits.ORBIT_STEPS),
        default=200,
        help="RK4 steps per period (default 200)",
    )
    g.add_argument(
        "--crisis-cycles",
        type=count_arg(limits.CRISIS_CYCLES),
        default=500,
        help="periods an attractor must survive at each F (default 500)",
    )
    add_study_outputs(p, cmd_bifurcation_diagram)

    p = sub.add_parser(
        "melnikov",
        help="Melnikov threshold F_M of the hilltop homoclinic tangency",
        description="Melnikov threshold for the homoclinic tangency of the hilltop saddle "
        "along the ray G = ALPHA F, by quadrature along the homoclinic orbit of "
        "x'' + x - x^2 = 0; ALPHA = inf gives the threshold |G| on the G axis.",
    )
    p.add_argument(
        "--ray",
        type=_ray,
        default=0.0,
        metavar="ALPHA",
        help="control ray G = ALPHA F (default 0: direct forcing only)",
    )
    add_equation_args(p)
    add_study_outputs(p, cmd_melnikov)

    p = sub.add_parser(
        "mathieu",
        help="parametric stability of x = 0: G_critical and the Ince-Strutt chart",
        description="Floquet stability of the tilted equilibrium x = 0 under parametric "
        "excitation (F = 0): the critical |G| at the given beta and omega and, "
        "with --png, the Ince-Strutt chart.  Independent of psi and of the sign "
        "of G.",
    )
    add_equation_args(p)
    p.add_argument(
        "--G-max",
        type=range_arg(limits.G_MAX),
        default=5.0,
        help="largest |G| searched for G_critical (default 5)",
    )
    p.add_argument(
        "--steps",
        type=count_arg(limits.ORBIT_STEPS),
        default=400,
        help="RK4 steps per period (default 400)",
    )
    p.add_argument(
        "--chart-omega",
        default="0.2:2.6:0.01",
        metavar="START:STOP:STEP",
        help="frequencies of the chart (default 0.2:2.6:0.01)",
    )
    p.add_argument(
        "--chart-G",
        default="0:2.5:0.01",
        metavar="START:STOP:STEP",
        help="parametric magnitudes of the chart (default 0:2.5:0.01)",
    )
    add_study_outputs(p, cmd_mathieu)


# --------------------------------------------------------------------------------------


#: Fewest period-doubling flips (C included) from which the Feigenbaum ratios are
#: reported as converged: along G = 5 F of eq. (36) the ratios of 6 flips are 6.48, 5.06,
#: 4.674, 4.666, so the third (from 5 flips) is the first within 0.2 % of 4.6692.
FEIGENBAUM_MIN_LEVELS = 5


def _label_feigenbaum(res: dict) -> None:
    """Say in ``period_doubling`` whether its ratios come from enough flips to count."""
    pd = res["period_doubling"]
    if pd["ratios"]:
        pd["feigenbaum_converged"] = len(pd["F"]) >= FEIGENBAUM_MIN_LEVELS
        pd["feigenbaum_note"] = (
            f"ratios from {len(pd['F'])} flips; the early ratios of a cascade are far "
            f"from 4.6692 and only those from {FEIGENBAUM_MIN_LEVELS} or more flips on "
            "approach it (the last is the estimate)"
        )


def _eq_block(args: argparse.Namespace, beta: float, omega: float, psi: float) -> dict:
    return {"equation": args.eq, "psi_deg": math.degrees(psi), "beta": beta, "omega": omega}


def cmd_melnikov(args: argparse.Namespace) -> int:
    """``hullsim melnikov``: the Melnikov threshold along a ray."""
    from hullsim.dynamics.melnikov import (
        closed_form_integrals,
        melnikov_curve,
        melnikov_integrals,
        melnikov_threshold,
    )

    beta, omega, psi = _equation(args)
    I = melnikov_integrals(omega)
    alpha = args.ray
    thr = melnikov_threshold(beta, omega, psi, alpha, integrals=I)
    on_g_axis = math.isinf(alpha)
    # an infinite threshold: the forcing terms cancel in M on this ray (no tangency)
    tangency = math.isfinite(thr)
    if not tangency and args.png:
        raise HullsimError(
            "the ray has no homoclinic tangency (its forcing terms cancel in the Melnikov "
            "function): no threshold to plot; leave out --png"
        )
    F_M = 0.0 if on_g_axis else thr
    G_M = thr if on_g_axis else alpha * thr
    cf = closed_form_integrals(omega)
    result = {
        **_eq_block(args, beta, omega, psi),
        "ray_alpha": None if on_g_axis else alpha,
        "F_M": F_M if tangency else None,
        "G_M": G_M if tangency else None,
        "F_M_direct_only_closed_form": beta * math.sinh(math.pi * omega) / (5 * math.pi * omega**2),
        "integrals": {
            "damping": I.damping,
            "direct_sin": I.direct_sin,
            "param_sin": I.param_sin,
            "closed_form": {
                "damping": cf.damping,
                "direct_sin": cf.direct_sin,
                "param_sin": cf.param_sin,
            },
        },
        "provenance": provenance(args),
    }
    if args.png:
        from viz.dynamics_plots import plot_melnikov

        curve = melnikov_curve(beta, omega, psi, integrals=I)
        plot_melnikov(
            args.png,
            curve,
            (F_M, G_M),
            title=f"Melnikov threshold, eq. ({args.eq}), beta={beta:g}, omega={omega:g}",
        )
    where = "G_M" if on_g_axis else "F_M"
    value = f"{thr:.8g}" if tangency else "none (the forcing terms cancel on this ray)"
    emit(
        result,
        args,
        f"{where} = {value}  (eq. {args.eq}, psi = {math.degrees(psi):g} deg, "
        f"ray alpha = {alpha:g}, beta = {beta:g}, omega = {omega:g})",
    )
    return 0


def cmd_mathieu(args: argparse.Namespace) -> int:
    """``hullsim mathieu``: critical |G| of x = 0 and the Ince-Strutt chart."""
    from hullsim.dynamics.basins import check_resolution
    from hullsim.dynamics.mathieu import critical_G, ince_strutt_chart

    beta, omega, psi = _equation(args)
    nsteps = args.steps
    check_resolution(nsteps, omega, args.G_max, "--steps")
    if args.png:  # the chart's options are checked before anything is computed
        omegas, Gs, chart_steps = _chart_args(args)
    crit = critical_G(beta, omega, G_max=args.G_max, nsteps=nsteps)
    result = {
        **_eq_block(args, beta, omega, psi),
        "G_critical": None if crit is None else crit.G_critical,
        "multiplier_crossing": None if crit is None else crit.multiplier,
        "mode": None
        if crit is None
        else ("harmonic (transcritical)" if crit.multiplier > 0 else "subharmonic (period 2T)"),
        "multipliers": None
        if crit is None
        else [[float(m.real), float(m.imag)] for m in crit.multipliers],
        "note": "independent of psi and of the sign of G",
        "provenance": provenance(args),
    }
    if args.png:
        from viz.dynamics_plots import plot_ince_strutt

        chart = ince_strutt_chart(omegas, Gs, beta, nsteps=chart_steps)
        plot_ince_strutt(
            args.png,
            omegas,
            Gs,
            chart,
            None if crit is None else (omega, crit.G_critical),
            title=f"Ince-Strutt chart of x = 0, beta = {beta:g}",
        )
    if crit is None:
        text = f"x = 0 stays stable up to |G| = {args.G_max:g} (beta = {beta:g}, omega = {omega:g})"
    else:
        text = (
            f"G_critical = {crit.G_critical:.8g}: a Floquet multiplier of x = 0 crosses "
            f"{crit.multiplier:+d} ({result['mode']}; beta = {beta:g}, omega = {omega:g})"
        )
    emit(result, args, text)
    return 0


def _chart_args(args: argparse.Namespace):
    """The Ince-Strutt chart's frequencies, magnitudes and RK4 steps, checked.

    The chart takes ``min(--steps, 200)`` steps a period, or ``--steps`` where 200 do
    not resolve the natural period at its lowest omega and largest |G|.
    """
    import numpy as np

    from hullsim.dynamics.basins import check_resolution

    omegas = parse_range(args.chart_omega, "--chart-omega")
    Gs = parse_range(args.chart_G, "--chart-G")
    if len(omegas) < 2 or len(Gs) < 2:
        raise HullsimError("--chart-omega and --chart-G need ranges START:STOP:STEP")
    limits.CHART_CELLS.check(len(omegas) * len(Gs), "--chart-omega x --chart-G cells")
    for w in (omegas[0], omegas[-1]):
        limits.OMEGA.check(w, "--chart-omega")
    for g in (Gs[0], Gs[-1]):
        limits.FORCING_G.check(g, "--chart-G")
    g_top = max(abs(Gs[0]), abs(Gs[-1]))
    steps = min(args.steps, 200)
    if steps * omegas[0] / math.sqrt(1.0 + g_top) < limits.STEPS_PER_NATURAL_PERIOD.low:
        steps = args.steps
    check_resolution(steps, omegas[0], g_top, "--steps (for the chart)")
    return np.array(omegas), np.array(Gs), steps


def _progress(desc: str):
    """A tqdm bar on stderr (silent when stderr is not a terminal)."""
    from tqdm import tqdm

    return tqdm(desc=desc, file=sys.stderr, disable=not sys.stderr.isatty(), leave=False)


def cmd_bifurcation(args: argparse.Namespace) -> int:
    """``hullsim bifurcation``: folds, flips, cascade, crisis and jumps along a ray."""
    if args.hull is not None or args.wave_period is not None:
        return _bifurcation_hull(args)
    if args.ray is None:
        raise HullsimError(
            "give --ray ALPHA (the control ray G = ALPHA F), or HULL --wave-period T"
        )
    if args.restoring is not None:
        raise HullsimError("--restoring applies to a HULL (the canonical equation has x(1 - x))")
    if math.isinf(args.ray):
        raise HullsimError("--ray must be finite for bifurcation (the G axis is `hullsim mathieu`)")
    beta, omega, psi = _equation(args)
    nsteps = args.steps
    from hullsim.dynamics.melnikov import melnikov_threshold
    from hullsim.dynamics.orbits import System, analyse_ray, check_ray_args

    system = System(beta, omega, psi, nsteps)
    check_ray_args(
        system,
        args.ray,
        args.F_max,
        args.cascade,
        args.crisis_cycles,
        args.ramp_rate,
        RAY_OPTIONS,
    )
    bar = _progress("bifurcation")

    def say(stage: str) -> None:
        bar.set_postfix_str(stage)
        bar.update(1)

    try:
        res = analyse_ray(
            system,
            args.ray,
            lam_max=args.F_max,
            cascade_levels=args.cascade,
            crisis_cycles=args.crisis_cycles,
            ramp_rate=args.ramp_rate,
            progress=say,
        )
    finally:
        bar.close()
    arrays = res.pop("_ramp_arrays", None)
    branch = res.pop("branch")
    _label_feigenbaum(res)
    res["branch_stop_reason"] = branch["stop_reason"]
    res["melnikov_F"] = json_number(melnikov_threshold(beta, omega, psi, args.ray))
    result = {
        **_eq_block(args, beta, omega, psi),
        "ray_alpha": args.ray,
        **res,
        "numerics": {
            "rk4_steps_per_period": nsteps,
            "newton_tol": 1e-12,
            "crisis_cycles": args.crisis_cycles,
        },
        "provenance": provenance(args),
    }
    if args.png:
        from viz.dynamics_plots import plot_branch

        plot_branch(
            args.png,
            branch,
            res,
            arrays,
            title=f"eq. ({args.eq}), G = {args.ray:g} F, beta = {beta:g}, omega = {omega:g}",
        )
    emit(result, args, _bifurcation_text(result))
    return 0


def _bifurcation_text(r: dict, head: str | None = None, melnikov: str = "Melnikov F_M") -> str:
    def f(v):
        return "-" if v is None else f"{v:.6f}"

    lines = [
        head
        or f"eq. ({r['equation']}) along G = {r['ray_alpha']:g} F, beta = {r['beta']:g}, "
        f"omega = {r['omega']:g}"
    ]
    for d in r["folds"]:
        j = d["jump"]
        lines.append(
            f"  fold {d['label'] or '?':2s} F = {d['F']:.6f}  G = {d['G']:.6f}  "
            f"jump ends: {j['ends']} (escaped {j['fraction_escaped']:.0%} of "
            f"{j['n_starts']})"
        )
    for d in r["flips"]:
        lines.append(f"  flip {d['label'] or '?':2s} F = {d['F']:.6f}  G = {d['G']:.6f}")
    pd = r["period_doubling"]
    if len(pd["F"]) > 1:
        lines.append("  period doubling F: " + ", ".join(f"{v:.7f}" for v in pd["F"]))
    if pd["ratios"]:
        tag = (
            ""
            if pd.get("feigenbaum_converged", True)
            else f"  (UNCONVERGED: {len(pd['F'])} flips; give --cascade "
            f"{FEIGENBAUM_MIN_LEVELS} or more)"
        )
        lines.append("  Feigenbaum ratios: " + ", ".join(f"{v:.3f}" for v in pd["ratios"]) + tag)
    lines.append(f"  crisis E: F = {f(r['crisis_F'])}")
    lines.append(f"  {melnikov} = {f(r['melnikov_F'])}")
    if "ramp" in r:
        rp = r["ramp"]
        lines.append(
            f"  sweep up from rest at dF = {rp['rate_dF_per_cycle']:g}/period: first "
            f"jump at F = {f(rp['up_first_jump_F'])}, escape at F = "
            f"{f(rp['up_escape_F'])}"
        )
    return "\n".join(lines)


#: ``--restoring`` choices of ``bifurcation HULL``: what the JSON ``model`` says.
HULL_MODELS = {
    "tabulated": "reduced roll model: tabulated biased G_z, quadratic damping (as basin HULL)",
    "quadratic": "quadratic fit (32): eq. (36), linear damping",
}


def _bifurcation_hull(args: argparse.Namespace) -> int:
    """``hullsim bifurcation HULL --wave-period T``: the ray is the wave height at fixed T.

    By default the orbits are those of the hull's reduced roll model in canonical units,
    the same equation ``basin HULL`` and ``capsize-diagram`` integrate
    (:func:`hullsim.dynamics.capsize_diagram.hull_model`: the tabulated biased righting
    moment and the quadratic damping); ``--restoring quadratic`` analyses eq. (36) with
    the quadratic fit (32) instead.
    """
    if args.hull is None or args.wave_period is None:
        raise HullsimError("a hull needs both HULL and --wave-period T")
    if args.ray is not None:
        raise HullsimError(
            "--ray applies to the canonical equation; a HULL's ray is set by "
            "the wave (G/F at the given --wave-period)"
        )
    if args.eq != "36" or args.psi is not None or args.beta != 0.1 or args.omega != 0.85:
        raise HullsimError(
            "--eq, --psi, --beta and --omega apply to the canonical equation; a "
            "HULL takes its own from the mapping (33)-(35)"
        )
    _positive("--wave-period", args.wave_period)
    if args.depth is not None:
        _positive("--depth", args.depth)
    nsteps = args.steps
    from hullsim import waves
    from hullsim.dynamics.basins import RollModel
    from hullsim.dynamics.capsize_diagram import hull_roll
    from hullsim.dynamics.melnikov import melnikov_threshold
    from hullsim.dynamics.orbits import System, analyse_ray, check_ray_args
    from hullsim.models.mapping import canonical_parameters
    from hullsim.ui.common import load_hull_from_args

    hull = load_hull_from_args(args)
    roll = hull_roll(hull)
    in_wave = f"of {getattr(hull, 'name', args.hull)} in a {args.wave_period:g} s wave"
    limits.OMEGA.check(
        (2 * math.pi / args.wave_period) / roll.omega_n,
        f"--wave-period: the frequency ratio omega (wave / natural roll frequency) {in_wave}",
    )
    wave = waves.regular(1.0, args.wave_period, args.heading, args.depth, g=hull.g)
    can = canonical_parameters(hull, wave, roll.restoring, roll.linear)
    if can.form != "biased":
        raise HullsimError(
            "the hull is unbiased (symmetric restoring x(1 - x^2)): the "
            "bifurcation analysis is for the biased form (36); give it a bias "
            "(--tcg or a wind lever)"
        )
    if can.F == 0.0:
        raise HullsimError("this wave gives no direct forcing (F = 0): see `hullsim mathieu`")
    F1, G1 = can.F, can.G  # per metre of wave height (linear waves)
    alpha = G1 / F1
    if args.restoring is None:
        args.restoring = "tabulated"
    tabulated = args.restoring == "tabulated"
    if tabulated:
        beta2 = hull.hydro.roll_damping_quadratic * roll.theta_v
        model = RollModel(
            0.0,
            0.0,
            can.beta,
            can.omega,
            can.psi,
            beta2,
            roll.table,
            roll.x_escape,
            roll.x_escape_lo,
        )
        system = System.from_model(model, nsteps)
    else:
        beta2 = 0.0
        system = System(can.beta, can.omega, can.psi, nsteps)
    check_ray_args(
        system,
        alpha,
        args.F_max,
        args.cascade,
        args.crisis_cycles,
        args.ramp_rate,
        {
            **RAY_OPTIONS,
            "alpha": f"the ray slope G/F {in_wave}",
            "beta": f"the canonical beta {in_wave}",
            "omega": f"the frequency ratio omega {in_wave}",
            "psi": f"the canonical psi {in_wave}",
        },
    )
    bar = _progress("bifurcation")

    def say(stage: str) -> None:
        bar.set_postfix_str(stage)
        bar.update(1)

    try:
        res = analyse_ray(
            system,
            alpha,
            lam_max=args.F_max,
            cascade_levels=args.cascade,
            crisis_cycles=args.crisis_cycles,
            ramp_rate=args.ramp_rate,
            progress=say,
        )
    finally:
        bar.close()
    arrays = res.pop("_ramp_arrays", None)
    branch = res.pop("branch")
    _label_feigenbaum(res)

    def height(F):
        return None if F is None else abs(F) / abs(F1)

    for d in res["folds"] + res["flips"]:
        d["wave_height_m"] = height(d["F"])
    res["crisis_wave_height_m"] = height(res["crisis_F"])
    res["period_doubling"]["wave_height_m"] = [height(F) for F in res["period_doubling"]["F"]]
    res["melnikov_F"] = json_number(melnikov_threshold(can.beta, can.omega, can.psi, alpha))
    res["melnikov_wave_height_m"] = height(res["melnikov_F"])
    res["melnikov_model"] = HULL_MODELS["quadratic"]
    res["branch_stop_reason"] = branch["stop_reason"]
    cp = can.to_json()
    if tabulated:  # the quadratic damping is in this model, not dropped
        cp["not_represented"] = [
            n for n in cp["not_represented"] if not n.startswith("quadratic roll damping")
        ]
    escape = [roll.x_escape_lo, roll.x_escape] if tabulated else [None, system.x_escape]
    result = {
        "hull": getattr(hull, "name", args.hull),
        "wave_period_s": args.wave_period,
        "heading_deg": args.heading,
        "model": HULL_MODELS[args.restoring],
        "restoring": args.restoring,
        "fit_error": can.fit_error,
        "fit_error_note": "max |moment - quadratic fit (32)| / max |moment| over [0, theta_v]; "
        + (
            "not used: the restoring is the tabulated moment"
            if tabulated
            else "the restoring analysed is this fit"
        ),
        "equation": "reduced" if tabulated else "36",
        "beta": can.beta,
        "beta2": beta2,
        "omega": can.omega,
        "x_escape": escape,
        "ray_alpha": alpha,
        "F_per_m": F1,
        "G_per_m": G1,
        "canonical_parameters": cp,
        "note": "F and G are per the canonical equation; H = |F| / |F_per_m| is the wave "
        "height (linear waves)"
        + ("" if tabulated else " of the quadratic model (32)")
        + "; on F < 0 the results are those of F > 0 by (F, G) -> (-F, -G)",
        **res,
        "numerics": {
            "rk4_steps_per_period": nsteps,
            "newton_tol": 1e-12,
            "crisis_cycles": args.crisis_cycles,
        },
        "provenance": provenance(
            argparse.Namespace(
                **{k: v for k, v in vars(args).items() if k not in ("eq", "psi", "beta", "omega")}
            ),
            hull,
            mapped={"beta": can.beta, "beta2": beta2, "omega": can.omega, "psi": can.psi},
        ),
    }
    if args.png:
        from viz.dynamics_plots import plot_branch

        plot_branch(
            args.png,
            branch,
            res,
            arrays,
            title=f"{args.hull}, T = {args.wave_period:g} s, {args.restoring} restoring: "
            f"G = {alpha:.3g} F, beta = {can.beta:.3g}, omega = {can.omega:.3g}",
        )
    if tabulated:
        head = (
            f"{args.hull}, reduced roll model (tabulated G_z, beta2 = {beta2:.4g}; as basin "
            f"HULL) along G = {alpha:.5g} F, beta = {can.beta:.4g}, omega = {can.omega:.4g}"
        )
        fit = f"  (quadratic fit (32), not used here: error {can.fit_error:.1%})"
        of = ""
    else:
        head = (
            f"{args.hull}, quadratic fit (32) of the restoring: eq. (36) along "
            f"G = {alpha:.5g} F, beta = {can.beta:.4g}, omega = {can.omega:.4g}"
        )
        fit = f"  fit error of (32): {can.fit_error:.1%} of the largest moment up to theta_v"
        of = " (quadratic model)"
    text = _bifurcation_text(result, head, "Melnikov F_M (quadratic fit 32)")
    lines = [text, fit, f"  wave height per unit F: {1 / abs(F1):.4g} m"]
    for d in result["folds"]:
        lines.append(f"  fold {d['label'] or '?'} at H = {d['wave_height_m']:.4g} m{of}")
    for d in result["flips"]:
        lines.append(f"  flip {d['label'] or '?'} at H = {d['wave_height_m']:.4g} m{of}")
    if result["crisis_wave_height_m"] is not None:
        lines.append(f"  crisis E at H = {result['crisis_wave_height_m']:.4g} m{of}")
    emit(result, args, "\n".join(lines))
    return 0


def cmd_bifurcation_diagram(args: argparse.Namespace) -> int:
    """``hullsim bifurcation-diagram``: the (F, G) diagram of Fig. 3 / Fig. 7."""
    beta, omega, psi = _equation(args)
    from tqdm import tqdm

    from hullsim.dynamics.fg_diagram import check_fg_args, fg_diagram
    from hullsim.dynamics.orbits import System

    system = System(beta, omega, psi, args.steps)
    check_fg_args(
        system, args.rays, args.F_max, crisis_cycles=args.crisis_cycles, names=RAY_OPTIONS
    )
    bar = tqdm(total=args.rays, desc="rays", file=sys.stderr, disable=not sys.stderr.isatty())
    try:
        diag = fg_diagram(
            system,
            n_rays=args.rays,
            r_max=args.F_max,
            crisis_cycles=args.crisis_cycles,
            progress=lambda: bar.update(1),
        )
    finally:
        bar.close()
    result = {
        **_eq_block(args, beta, omega, psi),
        **diag,
        # the curve's rows where the tangency runs to infinity (eq. 46) are null
        "melnikov_curve": json_rows(diag["melnikov_curve"]),
        "provenance": provenance(args),
    }
    if args.png:
        from viz.dynamics_plots import plot_fg_diagram

        plot_fg_diagram(
            args.png, diag, title=f"eq. ({args.eq}), beta = {beta:g}, omega = {omega:g}"
        )
    n = {k: sum(1 for r in diag["rays"] if r.get(k) is not None) for k in "ABCE"}
    emit(
        result,
        args,
        f"(F, G) diagram of eq. ({args.eq}): {args.rays} rays, located "
        f"A on {n['A']}, B on {n['B']}, C on {n['C']}, E on {n['E']}; "
        f"Mathieu point G = +-{diag['mathieu_G']}",
    )
    return 0
