"""Commands ``hulls``, ``hydrostatics`` and ``gz``."""

from __future__ import annotations

import argparse

from hullsim.ui.common import (
    add_hull_args,
    add_output_args,
    emit,
    finite_float,
    load_hull_from_args,
    parse_range,
    provenance,
)


def register(sub: argparse._SubParsersAction) -> None:
    """Add the hydrostatics commands to the ``hullsim`` parser."""
    p = sub.add_parser("hulls", help="list the bundled hulls")
    p.add_argument("--json", action="store_true", help="print the list as JSON")
    p.set_defaults(func=cmd_hulls)

    p = sub.add_parser("hydrostatics", help="upright particulars and the balance at a heel")
    add_hull_args(p)
    p.add_argument(
        "--heel",
        type=finite_float,
        default=0.0,
        metavar="DEG",
        help="heel angle for the balance, degrees (default 0)",
    )
    add_output_args(p, png=False)
    p.set_defaults(func=cmd_hydrostatics)

    p = sub.add_parser("gz", help="static-balance GZ curve (eq. 12) with the slave heave")
    add_hull_args(p)
    p.add_argument(
        "--angles",
        default="0:90:5",
        metavar="START:STOP:STEP",
        help="heel angles, degrees (default 0:90:5; STOP included)",
    )
    add_output_args(p)
    p.set_defaults(func=cmd_gz)


def cmd_hulls(args: argparse.Namespace) -> int:
    from hullsim.hull import list_hulls

    hulls = list_hulls()
    width = max(len(n) for n in hulls)
    text = "\n".join(f"{n:<{width}}  {d}" for n, d in hulls.items())
    emit({"hulls": hulls, **provenance(args)}, args, text)
    return 0


def _opt(value: float | None, fmt: str, unit: str = "") -> str:
    """A number for the text output, or "n/a" where it is undefined."""
    return "n/a" if value is None else f"{value:{fmt}}{unit}"


def form_lines(res: dict) -> list[str]:
    """Text lines of the form particulars of :func:`hullsim.hydrostatics.particulars`."""
    ends = res["waterline_ends_x_m"]
    aft, fore = res["hull_x_extent_m"]
    return [
        f"  waterline   Lwl {res['lwl_m']:.3f} m   Bwl {res['bwl_m']:.3f} m   "
        + ("no waterline" if ends is None else f"ends x = {ends[0]:.3f} to {ends[1]:.3f} m")
        + f"   (hull x = {aft:.3f} to {fore:.3f} m)",
        f"  coefficients  CB {_opt(res['cb'], '.4f')}   Cwp {_opt(res['cwp'], '.4f')}   "
        f"CM {_opt(res['cm'], '.4f')}   CP {_opt(res['cp'], '.4f')}",
        f"  LCB {res['lcb_from_aft_m']:.3f} m from aft, {res['lcb_from_midship_m']:+.3f} m "
        f"from midship   LCF {_opt(res['lcf_from_aft_m'], '.3f', ' m')} from aft, "
        f"{_opt(res['lcf_from_midship_m'], '+.3f', ' m')} from midship (+ forward)",
        f"  wetted surface {res['wetted_surface_m2']:.6g} m^2   "
        f"TPC {res['tpc_t_per_cm']:.4g} t/cm   "
        f"MCT 1 cm {_opt(res['mct_1cm_t_m_per_cm'], '.4g', ' t m/cm')}",
        f"  BM_L {_opt(res['bml_m'], '.4f', ' m')}   GM_L {_opt(res['gml_m'], '.4f', ' m')}",
    ]


def cmd_hydrostatics(args: argparse.Namespace) -> int:
    from hullsim.hydrostatics import particulars
    from hullsim.limits import HEEL

    heel = HEEL.check(args.heel, "--heel")
    hull = load_hull_from_args(args)
    res = particulars(hull, heel_deg=heel)
    res.update(provenance(args, hull))
    a = res["at_heel"]
    text = "\n".join(
        [
            f"{hull.name}: {hull.description}",
            f"  mass        {res['mass_kg']:.6g} kg   volume {res['volume_m3']:.6g} m^3",
            f"  draught     {res['draught_m']:.4f} m   KG {res['kg_m']:.4f} m   "
            f"TCG {res['tcg_m']:.4f} m",
            f"  KB {res['kb_m']:.4f} m   BM {res['bm_m']:.4f} m   KM {res['km_m']:.4f} m   "
            f"GM {res['gm_m']:.4f} m",
            f"  waterplane  {res['waterplane_area_m2']:.6g} m^2   stations {res['stations']}",
            *form_lines(res),
            f"  at {heel:g} deg: v_s {a['v_s_m']:.4f} m   GZ {a['gz_m']:.4f} m",
        ]
    )
    emit(res, args, text)
    return 0


def cmd_gz(args: argparse.Namespace) -> int:
    from hullsim.limits import HEEL
    from hullsim.results import gz_report

    angles = [HEEL.check(a, "--angles") for a in parse_range(args.angles, "--angles")]
    hull = load_hull_from_args(args)
    rep = gz_report(hull, angles)
    res = rep.to_json() | provenance(args, hull)
    if args.png:
        from viz.gz_plot import plot_gz

        plot_gz(rep.curve, rep.gm_m, args.png)
    s = rep.curve.summary
    avs = res["angle_of_vanishing_stability_deg"]
    lines = [
        f"{hull.name}: GM {rep.gm_m:.4f} m, max GZ {s.max_gz:.4f} m at "
        f"{res['angle_of_max_gz_deg']:.2f} deg, vanishing stability at "
        + ("none below 180 deg" if avs is None else f"{avs:.2f} deg"),
        f"areas: 0-30 deg {s.area_0_30:.4f} m rad, 0-40 deg {s.area_0_40:.4f} m rad",
        f"{'heel deg':>9} {'GZ m':>9} {'heave m':>9}",
    ]
    curve = rep.curve
    lines += [f"{a:9.2f} {g:9.4f} {h:9.4f}" for a, g, h in zip(angles, curve.gz, curve.heave)]
    emit(res, args, "\n".join(lines))
    return 0
