"""Reference exact Froude-Krylov loads, written independently of the ``fk`` kernel.

Plain numpy + shapely + scipy, no numba: clarity over speed.  For one station section, or
for a whole hull (stations summed with their weights), placed at a pose in a
:class:`hullsim.waves.Wave` at time t, it integrates the incident wave's pressure over the
wetted contour cut by the *curved* wave surface across the section.

Conventions (the same as :mod:`hullsim.core.coupled`'s state and ``rhs_at``)
------------------------------------------------------------------------------
* Earth frame (y, z): y to port, z up, z = 0 the mean water level; x is the station's
  body x (the frame moving ahead with the ship's speed, :mod:`hullsim.waves`).
* Body frame: the hull's section coordinates (y, z), z up from the baseline; G at body
  (tcg, kg).
* Pose ``(y_g, z_g, theta)``: the earth position of G and the absolute roll theta
  (positive starboard-down, right-handed about x).  A body point p goes to the earth point
  ``(y_g, z_g) + R(theta) (p - (tcg, kg))`` with ``R = [[cos, -sin], [sin, cos]]``: these
  are exactly the coupled model's state columns ``C_Y, C_Z, C_TH``.  The restrained
  upright hull at its calm-water draught, centreline on earth y = 0, is
  :func:`upright_pose` = ``(tcg, kg - T, 0)``.
* The wave: component j has phase ``chi_j = kx_j x + ky_j y - omega_e,j t + eps_j``
  (kx = k cos heading, ky = k sin heading, omega_e the encounter frequency,
  :attr:`hullsim.waves.Wave.omega_e`), elevation ``eta = sum_j a_j cos chi_j``.  Only the
  arrays amp, omega_e, k, heading, eps, depth are used (no pulse taper: a pulse or a
  container wave is refused).
* Pressure (``stretching="wheeler"``, the default):
  ``p = rho g (sum_j a_j F_j(z') cos chi_j - z)``, Wheeler ``z' = (z - eta) d / (d + eta)``
  (deep water ``z' = z - eta``), ``F_j(z') = cosh(k_j (z' + d)) / cosh(k_j d)`` (deep
  ``exp(k_j z')``); p = 0 on the surface z = eta.  ``stretching="linear"``: no stretching,
  F at z for z <= 0 and ``F(0) + z F'(0) = 1 + z k tanh(k d)`` above the mean level (then
  p is not zero on the surface).  rho and g are the hull's (the wave's g in the phases is
  not used: only its k and omega arrays).
* Loads: ``(F_y, F_z) = -int p n ds`` over the *hull's* wetted contour (n outward from the
  hull, into the water), the force of the water on the hull in the earth frame (the
  buoyancy included, the weight not: in calm water ``F_z = rho g V``).  The roll moment
  ``M = int ((y - y_P) dF_z - (z - z_P) dF_y)``, right-handed about x (positive
  starboard-down, the sense of theta), about G ``(y_g, z_g)`` unless another earth point
  is given (:func:`moment_about` moves it; the body origin's earth point is
  :func:`body_origin`).  Per section: per unit length (N/m, N m/m); per hull: the
  stations summed with ``hull.sections.weight`` (N, N m).
* The wetted contour (``contour="hull"``, the default): each edge of the section's
  rings (shapely-oriented: exteriors counter-clockwise) is cut where it crosses the exact
  surface z = eta(x, y, t) (sampled at 1/32 of the shortest wavelength along the edge, each
  crossing refined by Brent's method to 1e-14 of the edge), the parts below kept; with
  ``"linear"`` the edges are also split at z = 0, where its F has a kink.  Gauss-Legendre
  with 16 points on sub-edges of k_max * length <= 0.5: about 1e-13 relative for the
  smooth pressure.  ``contour="closed"`` (Wheeler only) integrates instead over the whole
  boundary of the wetted region, the section polygon intersected (shapely) with the region
  below the surface polyline ``z = eta`` sampled at ``n_surface`` points across the
  section (a polygon closed far below): its surface edges carry p ~ 0 (zero at their
  ends); it agrees with ``"hull"`` to the polyline's chord error, ~ (k dy)^2 a / 8.

Use
---
``reference_loads(hull, wave, t, y_g, z_g, theta, stretching="wheeler")`` -> ndarray
``(F_y, F_z, M_G)`` of the whole hull; ``compare_fk(model_loads, hull, wave, cases=None,
stretching="wheeler")`` with ``model_loads(t, y_g, z_g, theta) -> (F_y, F_z, M_G)`` runs
both over :func:`finite_amplitude_cases` (or given :class:`Case` s) and returns the
differences scaled by rho g V (rho g V B for the moment).  ~0.05 s per whole-hull
evaluation on a 20-station box, ~0.3 s on the 40-station Wigley.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq
from shapely import affinity
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.polygon import orient

#: Gauss-Legendre points per sub-edge.
N_GAUSS = 16
#: Largest k * length of a sub-edge.
K_SUB = 0.5
#: Surface samples per shortest wavelength along a hull edge (for the crossings).
SAMPLES_PER_WAVELENGTH = 32
_XG, _WG = np.polynomial.legendre.leggauss(N_GAUSS)


# ----------------------------------------------------------------------------- the wave


@dataclass(frozen=True)
class WaveArrays:
    """The wave's component arrays used by the reference (see the module)."""

    a: np.ndarray
    k: np.ndarray
    kx: np.ndarray
    ky: np.ndarray
    omega_e: np.ndarray
    eps: np.ndarray
    depth: float

    @property
    def kmax(self) -> float:
        return float(self.k.max()) if self.k.size else 0.0


def wave_arrays(wave) -> WaveArrays:
    """The arrays of a :class:`hullsim.waves.Wave` (calm, regular or irregular)."""
    if wave.kind not in ("calm", "regular", "irregular"):
        raise ValueError(f"the reference takes calm, regular or irregular seas, not {wave.kind}")
    k = np.asarray(wave.k, float)
    mu = np.asarray(wave.heading, float)
    return WaveArrays(
        a=np.asarray(wave.amp, float),
        k=k,
        kx=k * np.cos(mu),
        ky=k * np.sin(mu),
        omega_e=np.asarray(wave.omega_e, float),
        eps=np.asarray(wave.eps, float),
        depth=float(wave.depth),
    )


def phases(w: WaveArrays, x: float, y, t: float) -> np.ndarray:
    """chi_j at (x, y, t): (Np, Nc)."""
    y = np.atleast_1d(np.asarray(y, float))
    return w.kx[None, :] * x + w.ky[None, :] * y[:, None] - w.omega_e[None, :] * t + w.eps


def elevation(w: WaveArrays, x: float, y, t: float) -> np.ndarray:
    """eta = sum_j a_j cos chi_j at the points y of station x, m."""
    return np.cos(phases(w, x, y, t)) @ w.a


def depth_factor(w: WaveArrays, zp) -> np.ndarray:
    """F_j(z') = cosh(k (z' + d)) / cosh(k d) (deep: exp(k z')): (Np, Nc)."""
    zp = np.atleast_1d(np.asarray(zp, float))[:, None]
    k = w.k[None, :]
    if not math.isfinite(w.depth):
        return np.exp(k * zp)
    d = w.depth
    # (e^{k z'} + e^{-k (z' + 2 d)}) / (1 + e^{-2 k d}): no overflow for large k d
    return (np.exp(k * zp) + np.exp(-k * (zp + 2.0 * d))) / (1.0 + np.exp(-2.0 * k * d))


def pressure(
    w: WaveArrays, x: float, y, z, t: float, rho: float, g: float, stretching: str = "wheeler"
) -> np.ndarray:
    """The incident wave's total pressure p (hydrostatic + dynamic), Pa (see the module)."""
    y = np.atleast_1d(np.asarray(y, float))
    z = np.atleast_1d(np.asarray(z, float))
    if w.a.size == 0:
        return -rho * g * z
    c = np.cos(phases(w, x, y, t))
    if stretching == "wheeler":
        eta = c @ w.a
        zp = z - eta if not math.isfinite(w.depth) else (z - eta) * w.depth / (w.depth + eta)
        F = depth_factor(w, zp)
    elif stretching == "linear":
        below = depth_factor(w, np.minimum(z, 0.0))
        th = 1.0 if not math.isfinite(w.depth) else np.tanh(w.k * w.depth)
        above = 1.0 + z[:, None] * (w.k * th)[None, :]
        F = np.where(z[:, None] <= 0.0, below, above)
    else:
        raise ValueError(f"stretching must be 'wheeler' or 'linear', not {stretching!r}")
    return rho * g * ((F * c) @ w.a - z)


# ----------------------------------------------------------------------------- geometry


def upright_pose(hull) -> tuple[float, float, float]:
    """The restrained upright hull at its calm-water draught T, centreline on earth y = 0:
    ``(y_g, z_g, theta) = (tcg, kg - T, 0)``."""
    return float(hull.tcg), float(hull.kg - hull.draught), 0.0


def body_origin(hull, pose) -> tuple[float, float]:
    """Earth (y, z) of the body origin (centreline, baseline) at ``pose``."""
    y_g, z_g, th = pose
    c, s = math.cos(th), math.sin(th)
    return y_g - c * hull.tcg + s * hull.kg, z_g - s * hull.tcg - c * hull.kg


def to_earth(section, g_body: tuple[float, float], pose) -> Polygon | MultiPolygon:
    """The section (body (y, z)) placed at ``pose`` in the earth frame."""
    y_g, z_g, th = pose
    p = affinity.translate(section, -g_body[0], -g_body[1])
    p = affinity.rotate(p, th, origin=(0.0, 0.0), use_radians=True)
    return affinity.translate(p, y_g, z_g)


def _parts(geom) -> list[Polygon]:
    if isinstance(geom, Polygon):
        return [geom] if geom.area > 0 else []
    if isinstance(geom, MultiPolygon):
        return [p for p in geom.geoms if p.area > 0]
    return [p for p in getattr(geom, "geoms", []) if isinstance(p, Polygon) and p.area > 0]


def _rings(geom) -> list[np.ndarray]:
    """Oriented rings (exteriors counter-clockwise, holes clockwise), closed coordinates."""
    out = []
    for part in _parts(geom):
        part = orient(part, 1.0)
        for ring in (part.exterior, *part.interiors):
            out.append(np.asarray(ring.coords)[:, :2])
    return out


def wetted_region(
    section_earth, w: WaveArrays, x: float, t: float, n_surface: int = 4001
) -> Polygon | MultiPolygon:
    """The section (earth frame) intersected with the water below the polyline z = eta
    sampled at ``n_surface`` points across it (shapely)."""
    ylo, zlo, yhi, zhi = section_earth.bounds
    pad = 1e-3 * (yhi - ylo) + 1e-9
    ys = np.linspace(ylo - pad, yhi + pad, n_surface)
    zs = elevation(w, x, ys, t)
    bottom = zlo - 1.0 - (zhi - zlo)
    ring = np.vstack([[ys[0], bottom], np.column_stack([ys, zs]), [ys[-1], bottom]])
    return section_earth.intersection(Polygon(ring))


def hull_wetted_segments(
    section_earth, surface: Callable, wavelength: float, split_at_zero: bool = False
) -> np.ndarray:
    """The hull's wetted edges (M, 2, 2), oriented (the hull on their left).

    Each edge of the section's rings (earth frame) is cut where it crosses the surface
    ``z = surface(y)`` (vectorised in y): sampled ``SAMPLES_PER_WAVELENGTH`` times per
    ``wavelength`` along the edge, each sign change refined by Brent's method; the parts
    below the surface are kept.  ``split_at_zero``: cut the edges at z = 0 too.
    """
    segs = []
    for ring in _rings(section_earth):
        for p0, p1 in zip(ring[:-1], ring[1:]):
            d = p1 - p0
            L = math.hypot(*d)
            if L == 0.0:
                continue

            def f(s, p0=p0, d=d):
                s = np.atleast_1d(s)
                return p0[1] + s * d[1] - surface(p0[0] + s * d[0])

            m = max(2, math.ceil(SAMPLES_PER_WAVELENGTH * L / wavelength) + 1)
            s = np.linspace(0.0, 1.0, m)
            fs = f(s)
            cuts = [0.0, 1.0, *s[fs == 0.0]]
            for i in np.nonzero(fs[:-1] * fs[1:] < 0.0)[0]:
                cuts.append(
                    brentq(lambda u: float(f(u)[0]), s[i], s[i + 1], xtol=1e-14, rtol=1e-15)
                )
            if split_at_zero and (p0[1] < 0.0) != (p1[1] < 0.0):
                cuts.append(-p0[1] / d[1])
            cuts = np.unique(np.clip(cuts, 0.0, 1.0))
            wet = f(0.5 * (cuts[:-1] + cuts[1:])) < 0.0
            for a, b in zip(cuts[:-1][wet], cuts[1:][wet]):
                segs.append([p0 + a * d, p0 + b * d])
    return np.asarray(segs, float).reshape(-1, 2, 2)


def closed_segments(region) -> np.ndarray:
    """Every edge of the region's oriented rings (M, 2, 2)."""
    segs = []
    for ring in _rings(region):
        segs.extend(zip(ring[:-1], ring[1:]))
    return np.asarray(segs, float).reshape(-1, 2, 2)


def integrate_pressure(
    segs: np.ndarray, pfun: Callable, kmax: float, about: tuple[float, float]
) -> np.ndarray:
    """``(F_y, F_z, M)`` = -int p n ds over oriented segments (the body on their left, the
    outward normal n ds = (dz, -dy)) by Gauss-Legendre; M about the earth point ``about``.

    ``pfun(y, z)`` gives the pressure at arrays of earth points.
    """
    if len(segs) == 0:
        return np.zeros(3)
    p0, p1 = segs[:, 0], segs[:, 1]
    d = p1 - p0
    L = np.hypot(d[:, 0], d[:, 1])
    nsub = np.maximum(1, np.ceil(kmax * L / K_SUB)).astype(int)
    e = np.repeat(np.arange(len(segs)), nsub)
    j = np.arange(len(e)) - np.repeat(np.cumsum(nsub) - nsub, nsub)
    u = (j[:, None] + 0.5 * (_XG[None, :] + 1.0)) / nsub[e][:, None]
    y = p0[e, 0][:, None] + u * d[e, 0][:, None]
    z = p0[e, 1][:, None] + u * d[e, 1][:, None]
    wq = 0.5 * _WG[None, :] / nsub[e][:, None]
    p = pfun(y.ravel(), z.ravel()).reshape(y.shape) * wq
    fy = -(p * d[e, 1][:, None])
    fz = p * d[e, 0][:, None]
    m = (y - about[0]) * fz - (z - about[1]) * fy
    return np.array([fy.sum(), fz.sum(), m.sum()])


# ----------------------------------------------------------------------------- loads


def section_loads(
    section,
    x: float,
    t: float,
    wave,
    pose,
    g_body: tuple[float, float],
    rho: float,
    g: float,
    *,
    stretching: str = "wheeler",
    contour: str = "hull",
    about: tuple[float, float] | None = None,
    n_surface: int = 4001,
) -> np.ndarray:
    """Exact Froude-Krylov ``(F_y, F_z, M)`` per unit length on one station section.

    Parameters
    ----------
    section
        shapely Polygon / MultiPolygon in the body frame (y, z).
    x, t
        Station x (m) and time (s).
    wave
        :class:`hullsim.waves.Wave` or :class:`WaveArrays`.
    pose
        ``(y_g, z_g, theta)``: earth position of G and absolute roll (see the module).
    g_body
        G in the body frame, ``(tcg, kg)``.
    rho, g
        Water density and gravity.
    stretching
        ``"wheeler"`` or ``"linear"`` (see the module).
    contour
        ``"hull"`` (the hull's wetted edges, exact crossings) or ``"closed"`` (the whole
        boundary of the shapely wetted region; Wheeler only).
    about
        Earth point of the moment; G ``(y_g, z_g)`` by default.
    n_surface
        Polyline points of the ``"closed"`` contour.

    Returns
    -------
    ndarray
        ``(F_y, F_z, M)``: N/m, N/m, N m/m, force of the water on the hull, earth frame.
    """
    w = wave if isinstance(wave, WaveArrays) else wave_arrays(wave)
    about = (pose[0], pose[1]) if about is None else about
    sec = to_earth(section, g_body, pose)
    if contour == "hull":
        lam = 2.0 * math.pi / w.kmax if w.kmax > 0 else math.inf
        segs = hull_wetted_segments(
            sec, lambda y: elevation(w, x, y, t), lam, stretching == "linear"
        )
    elif contour == "closed":
        if stretching != "wheeler":
            raise ValueError("contour='closed' needs p = 0 on the surface: Wheeler only")
        segs = closed_segments(wetted_region(sec, w, x, t, n_surface))
    else:
        raise ValueError(f"contour must be 'hull' or 'closed', not {contour!r}")
    return integrate_pressure(
        segs, lambda y, z: pressure(w, x, y, z, t, rho, g, stretching), w.kmax, about
    )


@dataclass(frozen=True)
class FKLoads:
    """Whole-hull reference loads at one pose and time.

    Attributes
    ----------
    force
        ``(F_y, F_z)``, N, earth frame, the water on the hull (buoyancy included).
    moment
        Roll moment about ``about``, N m, right-handed about x (positive starboard-down).
    about
        The earth point of the moment (G's by default).
    stations
        (Ns, 3) per-station ``(F_y, F_z, M)`` per unit length (same moment point).
    """

    force: np.ndarray
    moment: float
    about: tuple[float, float]
    stations: np.ndarray

    @property
    def vector(self) -> np.ndarray:
        """``(F_y, F_z, M)``."""
        return np.array([self.force[0], self.force[1], self.moment])


def hull_loads(
    hull,
    wave,
    t: float,
    pose,
    *,
    stretching: str = "wheeler",
    contour: str = "hull",
    about: tuple[float, float] | None = None,
    n_surface: int = 4001,
) -> FKLoads:
    """Exact Froude-Krylov loads on the whole hull: :func:`section_loads` of every station
    at the x where every model samples its wave (the centre of its integration cell,
    ``hull.sections.cell_centres``: the station itself but for an offsets table's two
    end stations), summed with ``hull.sections.weight`` (N, N, N m; see the module)."""
    w = wave if isinstance(wave, WaveArrays) else wave_arrays(wave)
    about = (float(pose[0]), float(pose[1])) if about is None else about
    sec = hull.sections
    per = np.array(
        [
            section_loads(
                poly,
                float(x),
                t,
                w,
                pose,
                (hull.tcg, hull.kg),
                hull.rho,
                hull.g,
                stretching=stretching,
                contour=contour,
                about=about,
                n_surface=n_surface,
            )
            for poly, x in zip(sec.polygons, sec.cell_centres)
        ]
    ).reshape(-1, 3)
    tot = np.asarray(sec.weight, float) @ per
    return FKLoads(tot[:2], float(tot[2]), about, per)


def moment_about(loads: FKLoads, point: tuple[float, float]) -> float:
    """The roll moment of ``loads`` moved to another earth point: M_P = M_A + (A - P) x F."""
    a = loads.about
    return loads.moment + (a[0] - point[0]) * loads.force[1] - (a[1] - point[1]) * loads.force[0]


def reference_loads(
    hull, wave, t: float, y_g: float, z_g: float, theta: float, stretching: str = "wheeler"
) -> np.ndarray:
    """``(F_y, F_z, M_G)`` of the whole hull (N, N, N m), the signature to compare with
    ``fk``: G at earth ``(y_g, z_g)`` (the coupled state's C_Y, C_Z), absolute roll
    ``theta`` (C_TH), moment about G, force of the water on the hull without the weight."""
    return hull_loads(hull, wave, t, (y_g, z_g, theta), stretching=stretching).vector


# ----------------------------------------------------------------------------- comparison


@dataclass(frozen=True)
class Case:
    """One comparison case: a pose ``(y_g, z_g, theta)`` and a time t."""

    y_g: float
    z_g: float
    theta: float
    t: float


def finite_amplitude_cases(hull, wave, n_times: int = 4) -> list[Case]:
    """Poses of the finite-amplitude comparison: upright at draught, heeled 20 deg, heaved by T/4,
    swayed by B/4 (with a 10 deg heel), each at ``n_times`` times over the encounter
    period of the wave's main component."""
    y0, z0, _ = upright_pose(hull)
    T, B = hull.draught, hull.beam
    poses = [
        (y0, z0, 0.0),
        (y0, z0, math.radians(20.0)),
        (y0, z0 - 0.25 * T, 0.0),
        (y0 + 0.25 * B, z0 + 0.1 * T, math.radians(-10.0)),
    ]
    we = wave.encounter_omega
    period = 2.0 * math.pi / abs(we) if we else 1.0
    times = [period * i / n_times for i in range(n_times)]
    return [Case(*p, t) for p in poses for t in times]


def compare_fk(
    model_loads: Callable[[float, float, float, float], Iterable[float]],
    hull,
    wave,
    cases: list[Case] | None = None,
    stretching: str = "wheeler",
) -> dict:
    """Compare a model's ``(F_y, F_z, M_G)`` with the reference over ``cases``.

    Parameters
    ----------
    model_loads
        ``model_loads(t, y_g, z_g, theta) -> (F_y, F_z, M)``: the model's whole-hull force
        of the water on the hull (N, earth frame, buoyancy included, weight not) and roll
        moment about G (N m, positive starboard-down), with G at earth (y_g, z_g) and
        absolute roll theta (the coupled model's ``rhs_at`` returns exactly these as its
        third element).
    hull, wave
        The hull and a calm, regular or irregular :class:`hullsim.waves.Wave`.
    cases
        :class:`Case` list; :func:`finite_amplitude_cases` by default.
    stretching
        The reference's pressure above the mean level (``"wheeler"`` or ``"linear"``).

    Returns
    -------
    dict
        ``"reference"`` and ``"model"``: (Nc, 3) arrays; ``"error"``: (Nc, 3) differences
        model - reference, each divided by its scale (``rho g V`` for the forces and
        ``rho g V B`` for the moment, V the displaced volume m / rho, B the beam);
        ``"max_error"``: the largest of each column.
    """
    cases = finite_amplitude_cases(hull, wave) if cases is None else cases
    w = wave_arrays(wave)
    ref = np.array(
        [
            hull_loads(hull, w, c.t, (c.y_g, c.z_g, c.theta), stretching=stretching).vector
            for c in cases
        ]
    )
    mod = np.array([np.asarray(model_loads(c.t, c.y_g, c.z_g, c.theta), float) for c in cases])
    scale_f = hull.rho * hull.g * hull.volume
    scale = np.array([scale_f, scale_f, scale_f * hull.beam])
    err = (mod - ref) / scale
    return {
        "cases": cases,
        "reference": ref,
        "model": mod,
        "error": err,
        "max_error": np.abs(err).max(axis=0),
    }


# ----------------------------------------------------------------------------- linear limit


def first_order_amplitudes(
    hull,
    wave,
    pose=None,
    about: tuple[float, float] | None = None,
    scale: float = 1e-4,
    stretching: str = "wheeler",
) -> np.ndarray:
    """Complex first-order amplitudes Q of ``(F_y, F_z, M)`` in a regular wave.

    The wave's amplitude is set to ``+-scale * A`` and the odd part (F(a) - F(-a)) / 2
    (static and second-order parts cancel; the third order is (k a)^2 smaller) is taken at
    the two phases of the elevation at the hull's centre (x0, 0) (x0 of
    :func:`hullsim.models.mapping.wave_point`), with eta_c = A cos(omega_e t - chi_0):
    q(t) = Re(Q exp(i (omega_e t - chi_0))), the convention of
    :class:`hullsim.excitation.Excitation` (Q per the wave's own amplitude A).
    ``about``: the moment's earth point (default: the upright waterline centre (0, 0)).
    ``pose``: :func:`upright_pose` by default.
    """
    from hullsim.models.mapping import wave_point

    pose = upright_pose(hull) if pose is None else pose
    about = (0.0, 0.0) if about is None else about
    x0 = wave_point(hull)[0]
    we = float(wave.omega_e[0])
    chi0 = float(wave.k[0] * math.cos(wave.heading[0]) * x0 + wave.eps[0])
    out = []
    for t in (chi0 / we, (chi0 + 0.5 * math.pi) / we):
        v = []
        for sgn in (1.0, -1.0):
            wv = dataclasses.replace(wave, amp=np.asarray(wave.amp) * sgn * scale)
            v.append(hull_loads(hull, wv, t, pose, about=about, stretching=stretching).vector)
        out.append(0.5 * (v[0] - v[1]) / scale)
    return out[0] - 1j * out[1]
