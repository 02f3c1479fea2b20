"""Command ``excitation``: the linear Froude-Krylov excitation of the restrained hull."""

from __future__ import annotations

import argparse

from hullsim.ui.common import (
    WAVE_OPTIONS,
    add_hull_args,
    add_output_args,
    add_speed_arg,
    emit,
    finite_float,
    load_hull_from_args,
    parse_range,
    provenance,
)

#: JSON names of the three components, with their units.
COMPONENTS = ("sway_force_N", "heave_force_N", "roll_moment_Nm")  # as hullsim.excitation's

PRESSURE = (
    "linear Froude-Krylov: the incident wave's dynamic pressure -rho dphi/dt = rho g A "
    "cosh(k(z'+d))/cosh(kd) cos(chi) integrated over each station's mean wetted contour "
    "(below z = T, the waterline lid excluded; Gauss-Legendre on every edge) with the "
    "station weights; the hydrostatic part over the fixed mean surface is the constant "
    "buoyancy and is left out"
)

PHASE = (
    "q(t) = amplitude cos(omega t - chi_0 + phase) with the elevation at the hull's centre "
    "eta = A cos(omega t - chi_0): a positive phase leads the elevation"
)

PART_DOC = {
    "first_approximation": "pressure to first degree about each station's waterline centre: "
    "the uniform gradient rho g_e of the main text",
    "rocking_mode": "second degree, the circular harmonic 2 y z' (A2): direct roll",
    "bending_mode": "second degree, the circular harmonic y^2 - z'^2 (A2): heave, parametric",
    "second_degree_oblique": "second degree, (k_x^2/4)(y^2 + z'^2): oblique seas only",
    "higher_degrees": "degree 3 and above: exact minus the parts above",
    "exact": "the whole linear incident-wave pressure",
}


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``excitation`` to the ``hullsim`` parser."""
    p = sub.add_parser(
        "excitation",
        help="linear Froude-Krylov sway, heave and roll on the restrained upright hull, "
        "split into the first approximation and the Appendix's terms",
    )
    add_hull_args(p)
    w = p.add_argument_group("regular wave")
    w.add_argument(
        "--wave-height", type=finite_float, required=True, metavar="H", help="wave height H, m"
    )
    w.add_argument("--wave-period", type=finite_float, metavar="T", help="wave period, s")
    w.add_argument(
        "--sweep-period",
        metavar="START:STOP:STEP",
        help="periods, s, instead of --wave-period (STOP included)",
    )
    w.add_argument(
        "--heading",
        type=finite_float,
        default=90.0,
        metavar="DEG",
        help="direction of travel: 90 beam sea towards port (default), 270 towards starboard",
    )
    w.add_argument("--depth", type=finite_float, metavar="D", help="water depth, m (deep)")
    add_speed_arg(w)
    p.add_argument(
        "--sweep-scale",
        metavar="S | START:STOP:STEP",
        help="scale the hull geometrically by S (lengths S, mass S^3), the wave fixed: "
        "Table 1's dependence on the beam (with --wave-period; a range gives the fitted "
        "powers of the beam)",
    )
    add_output_args(p)
    p.set_defaults(func=cmd_excitation)


def result_json(exc, hull) -> dict:
    """The JSON of one :class:`hullsim.excitation.Excitation`."""
    from hullsim.excitation import excitation_json

    return excitation_json(exc, hull.beam)


def _periods(args: argparse.Namespace) -> list[float]:
    from hullsim.errors import HullsimError

    if (args.wave_period is None) == (args.sweep_period is None):
        raise HullsimError("give one of --wave-period T or --sweep-period START:STOP:STEP")
    if args.sweep_period is not None:
        from hullsim import limits

        periods = parse_range(args.sweep_period, "--sweep-period")
        limits.EXCITATION_PERIODS.check(len(periods), "--sweep-period's number of periods")
        return periods
    return [args.wave_period]


def _waves(args: argparse.Namespace, periods: list[float]) -> list:
    """Every wave of the command, checked before any is computed."""
    from hullsim import waves
    from hullsim.errors import HullsimError

    if args.wave_height == 0:
        raise HullsimError("--wave-height 0 is calm water: it has no excitation")
    names = dict(WAVE_OPTIONS, period="--sweep-period" if args.sweep_period else "--wave-period")
    return [
        waves.sea(args.wave_height, t, args.heading, args.depth, names=names, speed=args.speed)
        for t in periods
    ]


def _scales(args: argparse.Namespace) -> list[float] | None:
    """The scale factors of ``--sweep-scale`` (checked by the library), or None."""
    if args.sweep_scale is None:
        return None
    from hullsim.errors import HullsimError

    if args.sweep_period is not None:
        raise HullsimError("--sweep-scale scales the hull in one wave: give --wave-period")
    return parse_range(args.sweep_scale, "--sweep-scale")


def cmd_excitation(args: argparse.Namespace) -> int:
    from hullsim.excitation import excitation_sweep
    from hullsim.models.simulate import check_keel
    from hullsim.ui.common import RUN_OPTIONS

    scales = _scales(args)
    periods = _periods(args)
    hull = load_hull_from_args(args)
    check_keel(hull, args.depth, RUN_OPTIONS)
    seas = _waves(args, periods)
    what = "--sweep-period" if args.sweep_period else "--wave-period"
    sweep = excitation_sweep(hull, seas, scales, what)
    rows = sweep.rows_json()
    res = {
        "hull": hull.name,
        "pressure": PRESSURE,
        "phase_convention": PHASE,
        "parts_described": PART_DOC,
        "reference_point": {
            "x_m": excitation_x0(hull),
            "y_m": 0.0,
            "z_above_baseline_m": hull.draught,
            "what": "the roll moment is about the waterline centre (y = 0, z = T), right-handed "
            "about x; forces y to port, z up",
        },
        "roll_inertia_kg_m2": hull.inertia,
        "stations": hull.sections.n_stations,
    }
    if args.sweep_period or scales:
        res["swept"] = sweep.swept
        res["sweep"] = rows
        if scales:
            from hullsim.excitation import POWERS_NOTE

            res["powers_of_beam"] = sweep.powers_of_beam()
            res["powers_of_beam_described"] = POWERS_NOTE
    else:
        res.update(rows[0])
    res.update(provenance(args, hull))
    if args.png:
        from viz.excitation_plot import plot_excitation

        plot_excitation(rows, args.png, hull.name, sweep.swept)
    emit(res, args, "\n".join(text_lines(hull, rows)))
    return 0


def excitation_x0(hull) -> float:
    """The hull's centre, where the phases are referred: midship x, m."""
    from hullsim.models.mapping import wave_point

    return wave_point(hull)[0]


def text_lines(hull, rows: list[dict]) -> list[str]:
    """The text output: one block per wave period (or hull scale)."""
    lines = [
        f"{hull.name}: restrained, upright at T = {hull.draught:g} m; linear Froude-Krylov "
        "(phases lead the elevation at midship)"
    ]
    for r in rows:
        w = r["wave"]
        if r["scale"] != 1.0:
            lines.append(
                f"hull x{r['scale']:g} (geometric): B {r['beam_m']:.4g} m, T {r['draught_m']:.4g} m"
            )
        lines.append(
            f"wave H {w['height_m']:g} m, T {w['period_s']:.4g} s, length "
            f"{w['wavelength_m']:.4g} m, heading {w['heading_deg']:g} deg, kB {w['kB']:.3g}"
        )
        lines.append(f"  {'part':<22} {'sway N':>22} {'heave N':>22} {'roll N m':>22}")
        for name, comp in r["parts"].items():
            cells = [
                f"{comp[c]['amplitude']:12.5g} {comp[c]['phase_deg']:7.1f}deg" for c in COMPONENTS
            ]
            lines.append(f"  {name:<22} " + " ".join(f"{c:>22}" for c in cells))
        d = r["direct_forcing_relative_roll_Nm"]
        e = r["extra_direct_roll_moment_Nm"]
        q = r["extra_direct_over_direct_forcing"]
        ratio = (
            "no -I phi'' (no slope across the hull)"
            if q is None
            else f"ratio in phase {q['in_phase']:+.4g} "
            f"({'cancels' if q['in_phase'] < 0 else 'augments'})"
        )
        lines.append(
            f"  extra direct roll (exact - first) {e['amplitude']:.5g} N m; -I phi'' "
            f"{d['amplitude']:.5g} N m at {d['phase_deg']:.1f} deg; {ratio}"
        )
    return lines
