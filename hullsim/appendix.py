"""The Appendix's studies of the restrained hull: Table 1, the catamaran (§2.8) and A5.

Built on :mod:`hullsim.excitation` (the linear Froude-Krylov pressure of the incident
wave integrated over each station's mean wetted contour, complex amplitudes relative
to the elevation at the hull's centre).  Three pieces:

* :func:`table1_terms` and :func:`fit_table1`: the terms of the roll and heave equations
  per unit length, for the first approximation and for the Appendix's extra terms, and
  the power of the beam each grows with when the hull is scaled geometrically in a fixed
  wave (Table 1).
* :func:`demihull_split`: the roll moment of a multihull as each demihull's heave force
  times its lever plus the demihulls' own moments (§2.8's paradox).
* :func:`a5_table`: the extra direct and parametric roll terms over the first
  approximation's, for each hull (A5).

The frame of Table 1 is the main text's: axes that follow the surface particle at the
hull, in which the pressure's first-degree part is rho g_e . x (the uniform gradient)
and its fluctuation rho g A (f'(0) z' - i k_y y) (f'(0) = k tanh kd) about the waterline
centre, the hull's weight m g_e fluctuating with it.  The restrained hull's uniform part
rho g A (the surface rising past the fixed hull) is the particle's own heave, absent in
that frame.  The extra terms (exact minus first approximation: rocking, bending and
higher modes) are the same in either frame to first order in the wave height.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from hullsim import limits, waves
from hullsim.errors import HullsimError
from hullsim.excitation import (
    check_regular,
    excitation,
    point_loads,
    scaled_hull,
    wave_terms,
    wetted_contour,
)
from hullsim.geometry import build_sections
from hullsim.hull import check_hull
from hullsim.hydrostatics import upright
from hullsim.models.mapping import linear_coefficients
from hullsim.waves import Wave

if TYPE_CHECKING:
    from hullsim.hull import Hull

#: The powers of the beam of Table 1: (row, term) -> (first approximation, extra);
#: None where the table has no entry ("—": the first approximation's direct heave is
#: zero).  The heave row is of the equation in heave / beam (A6); "roll coupling" (2nd)
#: is read as the heave row's: the heave force of a roll angle, rho g times the change
#: of displaced area, beam squared (the roll equation's coupling would be the 3rd).
TABLE1 = {
    ("roll", "inertia"): (4, None),
    ("roll", "stiffness"): (3, None),
    ("roll", "parametric"): (3, 4),
    ("roll", "direct"): (4, 4),
    ("heave", "inertia"): (3, None),
    ("heave", "stiffness"): (2, None),
    ("heave", "parametric"): (2, 3),
    ("heave", "direct"): (None, 3),
    ("heave", "roll_coupling"): (2, None),
}

#: Heel angle (rad) and sinkage (fraction of the draught) of the central differences of
#: the parametric terms: their O(step^2) error is 1e-8 of the term.
HEEL_STEP = 1e-4
SINK_STEP = 1e-4
#: Heel angle of the roll coupling's second difference (the area is quadratic in it).
COUPLING_HEEL = 1e-2


def _posed(hull: Hull, heel: float = 0.0, sink: float = 0.0):
    """The hull heeled by ``heel`` (rad, right-handed about x) about its waterline centre
    (0, T) and lowered by ``sink`` (m): the same water plane z = T + sink through the
    (moved) reference point."""
    from shapely import affinity

    T = hull.draught
    sec = hull.sections
    polys = [
        affinity.rotate(p, heel, origin=(0.0, T), use_radians=True) if heel else p
        for p in sec.polygons
    ]
    if heel:
        sections = build_sections(sec.x, sec.weight, polys, hull.name)
        hull = dataclasses.replace(hull, sections=sections)
    return dataclasses.replace(hull, draught=T + sink) if sink else hull


def _particle_loads(hull: Hull, wave: Wave) -> dict[str, np.ndarray]:
    """(F_y, F_z, M_x) of the restrained hull's pressure split (see the module):
    ``uniform`` rho g A, ``first`` rho g A (f'(0) z' - i k_y y), ``extra`` the rest."""
    kx, ky, f, f1, _ = wave_terms(wave)

    def pressures(y, z):
        return {
            "uniform": np.ones_like(y, dtype=complex),
            "first": f1 * z - 1j * ky * y,
            "exact": f(z) * np.exp(-1j * ky * y),
        }

    loads = {
        n: v.sum(axis=0)
        for n, v in point_loads(hull, wetted_contour(hull), wave, pressures).items()
    }
    loads["extra"] = loads["exact"] - loads["uniform"] - loads["first"]
    return loads


def _displaced_area(hull: Hull, heel: float) -> float:
    """Volume below z = T of the hull heeled about (0, T), m^3."""
    from shapely import affinity, clip_by_rect

    T = hull.draught
    ymin, zmin, ymax, zmax = hull.sections.bounds
    r = math.hypot(max(abs(ymin), abs(ymax)), max(abs(zmin - T), abs(zmax - T))) + 1.0
    vol = 0.0
    for w, p in zip(hull.sections.weight, hull.sections.polygons):
        q = affinity.rotate(p, heel, origin=(0.0, T), use_radians=True)
        vol += w * clip_by_rect(q, -r, T - r, r, T).area
    return vol


@dataclass(frozen=True)
class Table1Terms:
    """The terms of Table 1 of one hull in one wave, magnitudes per unit length.

    Attributes
    ----------
    hull, beam, draught, length
        The hull's name, beam B, draught T and integrated length, m.
    kB
        Wavenumber times beam.
    terms
        (row, term, "first" | "extra") -> magnitude per unit length: roll terms of the
        equation in roll angle (N m s^2 / m, N m / m), heave terms of the equation in
        heave / B (so inertia, stiffness and parametric carry a factor B): see
        :func:`table1_terms`.
    particle_direct_heave
        The first approximation's direct heave force in the particle frame (FK of
        rho g A f'(0) z' plus the weight's m g A f'(0)), N / m: zero to rounding, the
        table's "—".
    """

    hull: str
    beam: float
    draught: float
    length: float
    kB: float
    terms: dict[tuple[str, str, str], float]
    particle_direct_heave: float

    def to_json(self) -> dict:
        """The terms as JSON (keys ``row.term.part``, per unit length, SI)."""
        return {
            "hull": self.hull,
            "beam_m": self.beam,
            "draught_m": self.draught,
            "kB": self.kB,
            "per_unit_length": {".".join(k): v for k, v in self.terms.items()},
            "particle_frame_direct_heave_N_per_m": self.particle_direct_heave,
        }


def table1_terms(hull: Hull, wave: Wave) -> Table1Terms:
    """The terms of Table 1 on the hull in a regular beam wave, per unit length.

    Roll (equation in the roll angle):

    * inertia ``I`` (m k_xx^2) and stiffness ``m g GM`` (:func:`hullsim.hydrostatics.upright`);
    * parametric, first approximation: d/dtheta of the FK roll moment of
      rho g A f'(0) z' on the hull heeled about its waterline centre, m g A f'(0) (KM - T),
      plus the moment of the weight's fluctuation, -m g A f'(0) (KG - T) (g_e acting on the
      hull; G swings to y = theta (T - KG)): together m g A f'(0) GM;
    * parametric, extra: d/dtheta of the extra (exact minus first-degree) moment;
    * direct, first: -I phi'' (eqs 22-24, the forcing of relative roll);
      direct, extra: the extra moment of the upright hull (A3).

    Heave (equation in heave / B, A6):

    * inertia ``m B``; stiffness ``rho g B_wl B`` (d F_z / d sinkage of rho g (-z'));
    * parametric, first: B d/ds of the FK heave force of rho g A f'(0) z' with the hull
      sunk by s; extra: B d/ds of the extra heave force;
    * direct, extra: the extra heave force of the upright hull (the first's is zero:
      :attr:`Table1Terms.particle_direct_heave`);
    * roll coupling: rho g d^2 V / d theta^2 / 2, the heave force of a unit roll angle
      squared (the displaced volume of the heeled, restrained hull).

    Central differences (:data:`HEEL_STEP`, :data:`SINK_STEP`) give the derivatives.

    Parameters
    ----------
    hull
        The hull, upright at its calm-water draught.
    wave
        A regular beam wave (heading 90 or 270 deg), small kB for the table's limit.

    Returns
    -------
    Table1Terms
    """
    check_regular(wave)
    if abs(math.sin(float(wave.heading[0]))) < 1.0 - 1e-12:
        raise HullsimError("heading: Table 1 is of beam seas (heading 90 or 270 deg)")
    L, B, T, m, g = hull.length, hull.beam, hull.draught, hull.mass, hull.g
    A = float(wave.amp[0])
    f1 = wave_terms(wave)[3]
    gm = upright(hull).gm
    up = _particle_loads(hull, wave)
    dth, ds = HEEL_STEP, SINK_STEP * T
    heel = [_particle_loads(_posed(hull, heel=h), wave) for h in (dth, -dth)]
    sink = [_particle_loads(_posed(hull, sink=s), wave) for s in (ds, -ds)]

    def d_heel(part: str) -> complex:
        return (heel[0][part][2] - heel[1][part][2]) / (2 * dth)

    def d_sink(part: str, comp: int = 1, p=None) -> complex:
        loads = sink if p is None else p
        return (loads[0][part][comp] - loads[1][part][comp]) / (2 * ds)

    hydro = [_static_heave(_posed(hull, sink=s)) for s in (ds, -ds)]  # rho g V of the sunk hull
    v0 = _displaced_area(hull, 0.0)
    v2 = _displaced_area(hull, COUPLING_HEEL) + _displaced_area(hull, -COUPLING_HEEL) - 2 * v0
    direct = excitation(hull, wave).direct_forcing
    terms = {
        ("roll", "inertia", "first"): hull.inertia,
        ("roll", "stiffness", "first"): m * g * gm,
        ("roll", "parametric", "first"): abs(d_heel("first") - m * g * A * f1 * (hull.kg - T)),
        ("roll", "parametric", "extra"): abs(d_heel("extra")),
        ("roll", "direct", "first"): abs(direct),
        ("roll", "direct", "extra"): abs(up["extra"][2]),
        ("heave", "inertia", "first"): m * B,
        ("heave", "stiffness", "first"): B * abs(hydro[0] - hydro[1]) / (2 * ds),
        ("heave", "parametric", "first"): B * abs(d_sink("first")),
        ("heave", "parametric", "extra"): B * abs(d_sink("extra")),
        ("heave", "direct", "extra"): abs(up["extra"][1]),
        ("heave", "roll_coupling", "first"): hull.rho * g * abs(v2) / COUPLING_HEEL**2 / 2,
    }
    return Table1Terms(
        hull=hull.name,
        beam=B,
        draught=T,
        length=L,
        kB=float(wave.k[0]) * B,
        terms={k: v / L for k, v in terms.items()},
        particle_direct_heave=abs(up["first"][1] + m * g * A * f1) / L,
    )


def _static_heave(hull: Hull) -> float:
    """rho g V below z = T of the (sunk) hull, N."""
    return hull.rho * hull.g * _displaced_area(hull, 0.0)


@dataclass(frozen=True)
class Table1Fit:
    """Fitted powers of the beam of Table 1's terms (hull scaled, wave fixed).

    Attributes
    ----------
    scales
        The geometric scale factors.
    rows
        The :class:`Table1Terms` of each scale.
    powers
        (row, term, part) -> the least-squares slope of log(term) on log(B).
    """

    scales: list[float]
    rows: list[Table1Terms]
    powers: dict[tuple[str, str, str], float]

    def to_json(self) -> dict:
        """Fitted and tabled powers, and the terms of each scale."""
        table = {}
        for (row, term, part), p in self.powers.items():
            first, extra = TABLE1[(row, term)]
            table[f"{row}.{term}.{part}"] = {
                "fitted_power": p,
                "table_1": first if part == "first" else extra,
            }
        return {
            "scales": self.scales,
            "kB": [r.kB for r in self.rows],
            "powers_of_beam": table,
            "terms": [r.to_json() for r in self.rows],
        }


def fit_table1(hull: Hull, wave: Wave, scales: Sequence[float]) -> Table1Fit:
    """Table 1's powers: :func:`table1_terms` of the hull scaled by each factor in the
    same wave, and the slope of each term's logarithm on the beam's.

    Parameters
    ----------
    hull
        The hull at scale 1.
    wave
        The regular beam wave, kept fixed.
    scales
        Geometric scale factors (:func:`scaled_hull`), at least two.

    Returns
    -------
    Table1Fit
    """
    if isinstance(scales, (str, bytes)) or not hasattr(scales, "__len__"):
        raise HullsimError(f"scales must be a list of numbers, got {scales!r}")
    limits.EXCITATION_SCALES.check(len(scales), "number of scales")
    scales = [limits.HULL_SCALE.check(s, "scale factor") for s in scales]
    if len(set(scales)) < 2:
        raise HullsimError("a fit of Table 1's powers needs at least two different scales")
    rows = [table1_terms(scaled_hull(hull, s), wave) for s in scales]
    logb = np.log([r.beam for r in rows])
    powers = {
        key: float(np.polyfit(logb, np.log([r.terms[key] for r in rows]), 1)[0])
        for key in rows[0].terms
    }
    return Table1Fit(scales, rows, powers)


# ----------------------------------------------------------------------------- §2.8


def demihulls(hull: Hull) -> list[Hull]:
    """The demihulls of a multihull: one hull per part of its sections.

    Each station's section must have the same number (two or more) of separate parts;
    part j of every station (sorted by the y of its centroid) makes demihull j.

    Parameters
    ----------
    hull
        A hull whose sections are MultiPolygons (``geometry.polygons``), such as the
        bundled ``catamaran``.

    Returns
    -------
    list of Hull
        The demihulls, starboard (-y) first, with the hull's loading (their masses are
        not split: only their geometry enters the excitation).

    Raises
    ------
    HullsimError
        If a station has one part, or the stations differ in their number of parts.
    """
    from shapely.geometry import MultiPolygon

    sec = hull.sections
    parts = [
        sorted(p.geoms, key=lambda q: q.centroid.x) if isinstance(p, MultiPolygon) else [p]
        for p in sec.polygons
    ]
    counts = {len(p) for p in parts}
    if len(counts) != 1 or min(counts) < 2:
        raise HullsimError(
            f"{hull.name}: not a multihull: its stations have {sorted(counts)} separate parts "
            "(a demihull split needs the same number, two or more, at every station)"
        )
    out = []
    for j in range(counts.pop()):
        where = f"{hull.name} demihull {j}"
        s = build_sections(sec.x, sec.weight, [p[j] for p in parts], where)
        out.append(dataclasses.replace(hull, name=where, sections=s))
    return out


@dataclass(frozen=True)
class DemihullSplit:
    """The roll moment of a restrained multihull split over its demihulls (§2.8).

    Attributes
    ----------
    hull
        The hull's name.
    kB, spacing, k_spacing
        Wavenumber times beam; the demihulls' spacing s (the spread of their levers, m)
        and k s.
    levers
        y of each demihull's centre of buoyancy, m (starboard first).
    heave, sway, own_moment
        Each demihull's exact FK heave and sway force (N) and roll moment about its own
        point (lever, T) (N m), complex, relative to the elevation at the hull's centre.
    roll_exact, roll_first
        The whole hull's exact and first-approximation roll moments about (0, T), N m.
    """

    hull: str
    kB: float
    spacing: float
    k_spacing: float
    levers: list[float]
    heave: list[complex]
    sway: list[complex]
    own_moment: list[complex]
    roll_exact: complex
    roll_first: complex

    @property
    def roll_from_demihulls(self) -> complex:
        """Sum over demihulls of heave force times lever plus own moment, N m."""
        return complex(sum(f * y + m for f, y, m in zip(self.heave, self.levers, self.own_moment)))

    @property
    def heave_phase_difference_deg(self) -> float:
        """Phase of the port demihull's heave force less the starboard one's, deg."""
        return math.degrees(
            math.atan2((self.heave[-1] / self.heave[0]).imag, (self.heave[-1] / self.heave[0]).real)
        )

    def to_json(self) -> dict:
        """The split, amplitudes and phases (deg, leading the elevation at the centre)."""

        def amp(q: complex) -> dict:
            return {"amplitude": abs(q), "phase_deg": math.degrees(math.atan2(q.imag, q.real))}

        return {
            "hull": self.hull,
            "kB": self.kB,
            "spacing_m": self.spacing,
            "k_spacing": self.k_spacing,
            "demihulls": [
                {
                    "lever_m": y,
                    "heave_force_N": amp(f),
                    "sway_force_N": amp(s),
                    "own_roll_moment_Nm": amp(m),
                }
                for y, f, s, m in zip(self.levers, self.heave, self.sway, self.own_moment)
            ],
            "heave_phase_difference_deg": self.heave_phase_difference_deg,
            "roll_moment_exact_Nm": amp(self.roll_exact),
            "roll_moment_from_demihulls_Nm": amp(self.roll_from_demihulls),
            "roll_moment_first_approximation_Nm": amp(self.roll_first),
            "exact_minus_first_over_first": abs(self.roll_exact - self.roll_first)
            / abs(self.roll_first),
        }


def demihull_split(hull: Hull, wave: Wave) -> DemihullSplit:
    """Each demihull's heave force, lever and own moment on the restrained multihull.

    The whole hull's exact roll moment about its waterline centre is
    sum_j (y_j F_z,j + M_j): y_j the y of demihull j's centre of buoyancy, F_z,j its
    exact FK heave force and M_j its moment about (y_j, T).  Treated separately, each
    demihull tracks the surface (no heave relative to its particle, §2.8); together
    their heave forces differ in phase by about k s (s the spacing), which is the first
    approximation's roll moment as k s -> 0.

    Parameters
    ----------
    hull
        A multihull (:func:`demihulls`), upright at its draught.
    wave
        A regular wave.

    Returns
    -------
    DemihullSplit
    """
    from shapely import clip_by_rect

    kx, ky, f, _, _ = wave_terms(wave)

    def exact(y, z):
        return {"exact": f(z) * np.exp(-1j * ky * y)}

    levers, heave, sway, own = [], [], [], []
    T = hull.draught
    for d in demihulls(hull):
        ymin, zmin, ymax, _ = d.sections.bounds
        wet = [clip_by_rect(p, ymin - 1.0, zmin - 1.0, ymax + 1.0, T) for p in d.sections.polygons]
        vol = sum(w * q.area for w, q in zip(d.sections.weight, wet))
        if vol <= 0:
            raise HullsimError(f"{d.name} is dry at the draught {T:g} m: no demihull split")
        yc = sum(w * q.area * q.centroid.x for w, q in zip(d.sections.weight, wet) if q.area > 0)
        yc /= vol
        loads = point_loads(d, wetted_contour(d), wave, exact)["exact"].sum(axis=0)
        levers.append(float(yc))
        sway.append(complex(loads[0]))
        heave.append(complex(loads[1]))
        own.append(complex(loads[2] - yc * loads[1]))
    e = excitation(hull, wave)
    k = float(wave.k[0])
    spacing = max(levers) - min(levers)
    return DemihullSplit(
        hull=hull.name,
        kB=k * hull.beam,
        spacing=spacing,
        k_spacing=k * spacing,
        levers=levers,
        heave=heave,
        sway=sway,
        own_moment=own,
        roll_exact=complex(e.parts["exact"][2]),
        roll_first=complex(e.parts["first_approximation"][2]),
    )


# ----------------------------------------------------------------------------- A5


@dataclass(frozen=True)
class A5Row:
    """A5's comparison on one hull in one wave.

    Attributes
    ----------
    hull, beam, draught, waterline_breadth
        Name, overall beam B, draught T, and the largest station's waterline breadth
        (the sum over a multihull's parts), m.
    kB
        Wavenumber times beam.
    direct_ratio
        Extra direct roll moment (exact minus first, the upright restrained hull) over
        the first approximation's direct forcing -I phi'', complex: real part > 0
        augments, < 0 cancels.
    parametric_ratio
        Extra parametric roll term over the first approximation's (both d M / d theta in
        the particle frame, :func:`table1_terms`), complex.
    """

    hull: str
    beam: float
    draught: float
    waterline_breadth: float
    kB: float
    direct_ratio: complex
    parametric_ratio: complex

    def to_json(self) -> dict:
        """The row, ratios as their in-phase (real) and quadrature parts."""

        def ratio(q: complex) -> dict:
            return {"in_phase": q.real, "quadrature": q.imag, "effect": _effect(q.real)}

        return {
            "hull": self.hull,
            "beam_m": self.beam,
            "draught_m": self.draught,
            "waterline_breadth_m": self.waterline_breadth,
            "kB": self.kB,
            "extra_direct_over_direct": ratio(self.direct_ratio),
            "extra_parametric_over_parametric": ratio(self.parametric_ratio),
        }


def _effect(x: float) -> str:
    return "vanishes" if abs(x) < A5_VANISHES else "augments" if x > 0 else "cancels"


#: Below this |ratio| the extra term counts as vanishing (to leading order) in A5's table.
A5_VANISHES = 0.02


def a5_row(hull: Hull, wave: Wave) -> A5Row:
    """A5's ratios of the extra to the first approximation's roll terms on one hull.

    Parameters
    ----------
    hull
        The hull, upright at its draught.
    wave
        A regular beam wave.

    Returns
    -------
    A5Row
    """
    check_regular(wave)
    if abs(math.sin(float(wave.heading[0]))) < 1.0 - 1e-12:
        raise HullsimError("heading: A5 compares the roll terms in beam seas")
    e = excitation(hull, wave)
    T, m, g, A = hull.draught, hull.mass, hull.g, float(wave.amp[0])
    f1 = wave_terms(wave)[3]
    heel = [_particle_loads(_posed(hull, heel=h), wave) for h in (HEEL_STEP, -HEEL_STEP)]
    d = {p: (heel[0][p][2] - heel[1][p][2]) / (2 * HEEL_STEP) for p in ("first", "extra")}
    first = d["first"] - m * g * A * f1 * (hull.kg - T)
    ratio = e.extra_over_direct
    if ratio is None:
        raise HullsimError(f"{hull.name}: this wave gives no direct roll forcing (-I phi'' = 0)")
    return A5Row(
        hull=hull.name,
        beam=hull.beam,
        draught=T,
        waterline_breadth=float(wetted_contour(hull).waterline_breadth.max()),
        kB=float(wave.k[0]) * hull.beam,
        direct_ratio=complex(ratio),
        parametric_ratio=complex(d["extra"] / first),
    )


def a5_table(hulls: Sequence[Hull], kB: float | None = None, height: float = 0.2) -> list[A5Row]:
    """:func:`a5_row` of each hull in a deep-water beam wave.

    Parameters
    ----------
    hulls
        The hulls.
    kB
        Wavenumber times each hull's beam (the wave length 2 pi B / kB), or None for the
        wave of each hull's natural roll period (omega = omega_roll with added inertia,
        :func:`hullsim.models.mapping.linear_coefficients`; k = omega^2 / g): A3 takes
        the roll and wave periods comparable, and that wave is where roll responds.  A
        small kB gives A5's leading order: the direct ratio tends to a constant as
        kB -> 0 (both terms of the fourth power of the beam) and the parametric ratio
        falls as kB (the extra parametric term is of the fourth power, the first
        approximation's of the third: Table 1).
    height
        Wave height, m (the ratios do not depend on it: linear).

    Returns
    -------
    list of A5Row
    """
    if kB is not None:
        kB = limits.APPENDIX_KB.check(kB, "kB")
    if limits.real_number(height, "height") == 0:
        raise HullsimError("height 0 is calm water: A5 needs a wave")

    hulls = limits.as_list(hulls, "hulls", "Hulls")
    for i, h in enumerate(hulls):
        check_hull(h, f"hulls[{i}]")
    rows = []
    for h in hulls:
        if kB is None:
            omega = linear_coefficients(h).omega_roll
        else:
            omega = math.sqrt(h.g * kB / h.beam)
        rows.append(a5_row(h, waves.regular(height, 2 * math.pi / omega, 90.0, g=h.g)))
    return rows
