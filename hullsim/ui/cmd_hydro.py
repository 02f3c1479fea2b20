"""Commands ``hulls``, ``hydrostatics`` and ``gz``."""

from __future__ import annotations

import argparse

from hullsim import limits
from hullsim.ui.common import (
    add_hull_args,
    add_output_args,
    count_arg,
    emit,
    finite_float,
    load_hull_from_args,
    parse_range,
    provenance,
)


def _add_trim_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--trim",
        choices=["free", "fixed"],
        default="free",
        help="free: balanced in trim about the LCG (--lcg), the naval-architecture "
        "convention (default); fixed: level, as the dynamic models",
    )


def _add_wave_args(p: argparse.ArgumentParser) -> None:
    """``gz``'s options of a regular wave along the hull (GZ in waves)."""
    w = p.add_argument_group("GZ in a regular wave (static balance on the wave's profile)")
    w.add_argument("--wave-height", type=finite_float, metavar="H", help="wave height H, m")
    w.add_argument("--wave-length", type=finite_float, metavar="L", help="wave length, m")
    w.add_argument(
        "--wave-period",
        type=finite_float,
        metavar="T",
        help="wave period, s (instead of --wave-length; both: they must agree)",
    )
    w.add_argument(
        "--heading",
        type=finite_float,
        default=180.0,
        metavar="DEG",
        help="direction of travel: 180 head seas (default), 0 following, 90/270 beam",
    )
    w.add_argument("--depth", type=finite_float, metavar="D", help="water depth, m (deep)")
    at = w.add_mutually_exclusive_group()
    at.add_argument(
        "--crest-at",
        type=finite_float,
        metavar="X",
        help="a crest X m forward of midship, on the hull (default 0: crest amidships)",
    )
    at.add_argument(
        "--wave-phases",
        type=count_arg(limits.GZ_WAVE_PHASES),
        metavar="N",
        help="the family over N wave phases (j = 0 crest amidships, N/2 trough) and its envelope",
    )
    w.add_argument(
        "--wave-pressure",
        choices=["hydrostatic", "smith", "ge"],
        default="hydrostatic",
        help="hydrostatic with g below the profile (default, the naval-architecture "
        "convention); smith: the Smith effect; ge: the dynamic models' per-station g_e",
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
    _add_trim_arg(p)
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
    _add_trim_arg(p)
    _add_wave_args(p)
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
    from hullsim.limits import HEEL
    from hullsim.stability import particulars

    heel = HEEL.check(args.heel, "--heel")
    hull = load_hull_from_args(args)
    res = particulars(hull, heel_deg=heel, trim=args.trim)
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
            f"  at {heel:g} deg ({args.trim} trim): v_s {a['v_s_m']:.4f} m   "
            f"GZ {a['gz_m']:.4f} m   trim {a['trim_deg']:+.4f} deg (+ bow down)",
        ]
    )
    emit(res, args, text)
    return 0


def cmd_gz(args: argparse.Namespace) -> int:
    from hullsim.limits import HEEL
    from hullsim.results import gz_report

    angles = [HEEL.check(a, "--angles") for a in parse_range(args.angles, "--angles")]
    hull = load_hull_from_args(args)
    rep = gz_report(
        hull,
        angles,
        trim=args.trim,
        wave_height=args.wave_height,
        wave_length=args.wave_length,
        wave_period=args.wave_period,
        heading_deg=args.heading,
        depth=args.depth,
        crest_at=args.crest_at,
        phases=args.wave_phases,
        pressure=args.wave_pressure,
    )
    res = rep.to_json() | provenance(args, hull)
    if args.png:
        from viz.gz_plot import plot_gz

        plot_gz(res, args.png)
    emit(res, args, "\n".join(gz_lines(res)))
    return 0


def gz_lines(res: dict) -> list[str]:
    """Text lines of :func:`hullsim.stability.gz_report`."""
    avs = res["angle_of_vanishing_stability_deg"]
    lines = [
        f"{res['hull']}: GM {res['gm_m']:.4f} m, max GZ {res['max_gz_m']:.4f} m at "
        f"{res['angle_of_max_gz_deg']:.2f} deg, vanishing stability at "
        + ("none below 180 deg" if avs is None else f"{avs:.2f} deg")
        + f" (still water, {res['trim']} trim, LCG {res['lcg_m']:.4f} m)",
        f"areas: 0-30 deg {res['area_0_30_mrad']:.4f} m rad, "
        f"0-40 deg {res['area_0_40_mrad']:.4f} m rad",
    ]
    wave = res.get("wave")
    if not wave:
        lines.append(f"{'heel deg':>9} {'GZ m':>9} {'heave m':>9} {'trim deg':>9}")
        rows = zip(res["angles_deg"], res["gz_m"], res["heave_m"], res["trim_deg"])
        lines += [f"{a:9.2f} {g:9.4f} {h:9.4f} {t:9.4f}" for a, g, h, t in rows]
        return lines
    lines.append(
        f"wave: H {wave['height_m']:g} m, length {wave['length_m']:.4g} m, period "
        f"{wave['period_s']:.4g} s, heading {wave['heading_deg']:g} deg; pressure "
        f"{res['pressure']}; GM still water {res['gm_still_water_m']:.4f} m"
    )
    if isinstance(res["wave_gm_m"], list):
        for ph, x, gm, mx in zip(
            res["phase_deg"], res["crest_at_m"], res["wave_gm_m"], res["wave_max_gz_m"]
        ):
            at = "" if x is None else f", crest at {x:+.3f} m"
            lines.append(f"  phase {ph:6.1f} deg{at}: GM {gm:.4f} m, max GZ {mx:.4f} m")
        lines.append(f"{'heel deg':>9} {'still GZ m':>10} {'min GZ m':>9} {'max GZ m':>9}")
        rows = zip(
            res["angles_deg"],
            res["still_water_gz_m"],
            res["envelope_min_gz_m"],
            res["envelope_max_gz_m"],
        )
        lines += [f"{a:9.2f} {s:10.4f} {lo:9.4f} {hi:9.4f}" for a, s, lo, hi in rows]
        return lines
    lines.append(
        f"  crest at {res['crest_at_m']:+.3f} m: GM {res['wave_gm_m']:.4f} m, max GZ "
        f"{res['wave_max_gz_m']:.4f} m at {res['wave_angle_of_max_gz_deg']:.2f} deg"
    )
    lines.append(f"{'heel deg':>9} {'still GZ m':>10} {'GZ m':>9} {'heave m':>9} {'trim deg':>9}")
    rows = zip(
        res["angles_deg"], res["still_water_gz_m"], res["gz_m"], res["heave_m"], res["trim_deg"]
    )
    lines += [f"{a:9.2f} {s:10.4f} {g:9.4f} {h:9.4f} {t:9.4f}" for a, s, g, h, t in rows]
    return lines
