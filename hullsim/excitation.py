"""Linear Froude-Krylov excitation of the restrained, upright hull (paper, Appendix A1-A5).

The hull is held at its calm-water draught T, upright, in a regular linear wave of
:func:`hullsim.waves.regular` (finite depth, any heading).  The pressure is

    p = -rho g z' + p_d,   p_d = -rho dphi/dt = rho g A f(z') cos(chi),
    f(z') = cosh(k (z' + d)) / cosh(k d)   (e^{k z'} on deep water),

with z' = z - T the height above the mean water level and chi the phase of
:mod:`hullsim.waves` (eta = A cos chi, eqs 14-20).  The hydrostatic part, integrated over
the fixed mean wetted surface, is the constant buoyancy: it has no part at the wave
frequency and is left out.  What is reported is the linear Froude-Krylov force, the
incident wave's dynamic pressure p_d integrated over the mean wetted contour of each
station (its edges below z = T, the waterline lid excluded), with the station weights
along x: the same quantity as capytaine's ``froude_krylov_force``.

Per station the force on the hull is -oint p n ds (n outward) and the roll moment about
the station's waterline centre (y = 0, z = T) is y dF_z - (z - T) dF_y (right-handed
about x, y to port, z up).  These in-plane components of the three-dimensional
integral are exact on a strip (the normal's x part does not enter them).

The pressure is split, about each station's waterline centre, by the degree of its
Taylor expansion in (y, z'):

* degree <= 1, the **first approximation** of the main text: the straight surface above
  the uniform gradient (rho g_e), p = rho g A e^{-i kx dx} (1 + k tanh(kd) z' - i k_y y);
* degree 2 (Appendix A2): the **rocking mode** (the circular harmonic r^2 sin 2 theta =
  2 y z', antisymmetric: direct roll), the **bending mode** (r^2 cos 2 theta = y^2 - z'^2,
  symmetric: heave and parametric roll) and, in oblique seas only, the axisymmetric
  r^2 = y^2 + z'^2 part that the wave's variation along x leaves in the section
  (coefficient k_x^2 / 4; zero in beam seas);
* the rest (degree >= 3), so that the parts sum to the exact value.

Complex amplitudes ``Q`` are relative to the elevation at the hull's centre (midship on
the centreline, :func:`hullsim.models.mapping.wave_point`): with eta_c = A cos(omega t -
chi_0), a quantity is q(t) = |Q| cos(omega t - chi_0 + arg Q); a positive phase leads
the elevation.  (capytaine's convention Re[C e^{-i omega t}] with the elevation 1 at the
origin gives Q = conj(C).)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hullsim import limits
from hullsim.errors import HullsimError
from hullsim.waves import PHI2, Wave

#: Gauss-Legendre points per sub-edge; an edge is cut into sub-edges of k * length <= 1.
GAUSS_POINTS = 8

#: The parts of the pressure, in the order of :attr:`Excitation.parts`.
PARTS = (
    "first_approximation",
    "rocking_mode",
    "bending_mode",
    "second_degree_oblique",
    "higher_degrees",
    "exact",
)


@dataclass(frozen=True)
class WettedContour:
    """The wetted edges of every station below the mean waterline, in (y, z') = (y, z - T).

    Attributes
    ----------
    station
        (Ne,) station index of each edge.
    p0, p1
        (Ne, 2) edge ends, oriented so that the outward normal of the edge
        (dz', -dy) / length points into the water.
    waterline_breadth
        (Ns,) breadth of each station's section at z = T (the lid, left out), m.
    """

    station: np.ndarray
    p0: np.ndarray
    p1: np.ndarray
    waterline_breadth: np.ndarray


def wetted_contour(hull) -> WettedContour:
    """The mean wetted contour of each station: its polygon clipped below z = T.

    Parameters
    ----------
    hull
        A :class:`hullsim.hull.Hull` (its ``sections.polygons``, (y, z) from the baseline).

    Returns
    -------
    WettedContour

    Raises
    ------
    HullsimError
        If no station crosses the waterline (the hull is below or above the water).
    """
    from shapely import clip_by_rect
    from shapely.geometry import MultiPolygon, Polygon
    from shapely.geometry.polygon import orient

    T = hull.draught
    ymin, zmin, ymax, zmax = hull.sections.bounds
    tol = 1e-9 * max(1.0, ymax - ymin, zmax - zmin)
    st, a, b = [], [], []
    breadth = np.zeros(hull.sections.n_stations)
    for i, poly in enumerate(hull.sections.polygons):
        wet = clip_by_rect(poly, ymin - 1.0, zmin - 1.0, ymax + 1.0, T)
        parts = list(wet.geoms) if isinstance(wet, MultiPolygon) else [wet] if wet.area > 0 else []
        for part in parts:
            if not isinstance(part, Polygon) or part.area <= 0:
                continue
            part = orient(part, 1.0)  # exterior counter-clockwise, holes clockwise
            for ring in (part.exterior, *part.interiors):
                c = np.asarray(ring.coords)[:, :2] - [0.0, T]
                e0, e1 = c[:-1], c[1:]
                lid = (np.abs(e0[:, 1]) <= tol) & (np.abs(e1[:, 1]) <= tol)
                breadth[i] += np.abs(e1[lid, 0] - e0[lid, 0]).sum()
                keep = ~lid & (np.hypot(*(e1 - e0).T) > 0)
                st.append(np.full(int(keep.sum()), i))
                a.append(e0[keep])
                b.append(e1[keep])
    if not np.any(breadth > 0):
        raise HullsimError(
            f"{hull.name}: the hull has no waterline at its draught {T:g} m (no station "
            "crosses z = T): the excitation is that of a hull at the surface"
        )
    return WettedContour(np.concatenate(st), np.concatenate(a), np.concatenate(b), breadth)


def _subedges(contour: WettedContour, k: float) -> np.ndarray:
    """Sub-edges per wetted edge, so that k * length <= 1 on each."""
    d = contour.p1 - contour.p0
    return np.maximum(1.0, np.ceil(k * np.hypot(d[:, 0], d[:, 1])))


def check_points(contour: WettedContour, k: float, what: str = "--wave-period") -> int:
    """The quadrature's point count for wavenumber k, within ``EXCITATION_POINTS``.

    Checked before any allocation; ``what`` names the input that makes the wave short.
    """
    n = float(_subedges(contour, k).sum()) * GAUSS_POINTS
    lim = limits.EXCITATION_POINTS
    if n > lim.maximum:
        raise HullsimError(
            f"{what}: a wave {2 * math.pi / k:.3g} m long needs {n:,.0f} {lim.name}, more "
            f"than the limit of {lim.maximum:,} ({lim.why})"
        )
    return int(n)


def _quadrature(contour: WettedContour, k: float):
    """Gauss-Legendre points on the wetted edges: station, y, z', and the weights times
    the outward normal (w n_y, w n_z), edges cut into sub-edges of k * length <= 1."""
    check_points(contour, k)
    xg, wg = np.polynomial.legendre.leggauss(GAUSS_POINTS)
    d = contour.p1 - contour.p0
    nsub = _subedges(contour, k).astype(int)
    e = np.repeat(np.arange(len(nsub)), nsub)
    j = np.arange(len(e)) - np.repeat(np.cumsum(nsub) - nsub, nsub)  # index within the edge
    # sub-edge of edge e: from p0 + d j / n to p0 + d (j + 1) / n
    u = (j[:, None] + 0.5 * (xg[None, :] + 1.0)) / nsub[e][:, None]  # (Nsub, G) in [0, 1]
    y = contour.p0[e, 0][:, None] + u * d[e, 0][:, None]
    z = contour.p0[e, 1][:, None] + u * d[e, 1][:, None]
    w = 0.5 * wg[None, :] / nsub[e][:, None]  # times the edge's length: n ds = (dz, -dy) w
    wny = w * d[e, 1][:, None]
    wnz = -w * d[e, 0][:, None]
    s = np.broadcast_to(contour.station[e][:, None], y.shape)
    return s.ravel(), y.ravel(), z.ravel(), wny.ravel(), wnz.ravel()


@dataclass(frozen=True)
class Excitation:
    """Complex excitation amplitudes of the restrained upright hull (see the module).

    Attributes
    ----------
    parts
        Part name (:data:`PARTS`) -> complex (sway force N, heave force N, roll moment
        N m about the waterline centre), relative to the elevation at the hull's centre.
    direct_forcing
        The main text's direct forcing of relative roll, -I phi'' (I = m k_xx^2 with the
        hull's gyradius, phi the linearised wave slope angle at the hull's centre,
        eqs 22-24), complex, N m.
    x0
        The hull's centre (midship) x, m.
    wave
        The wave.
    """

    parts: dict[str, np.ndarray]
    direct_forcing: complex
    x0: float
    wave: Wave

    @property
    def extra_direct(self) -> complex:
        """Exact minus first-approximation roll moment (the Appendix's extra term), N m."""
        return complex(self.parts["exact"][2] - self.parts["first_approximation"][2])

    @property
    def extra_over_direct(self) -> complex | None:
        """The extra direct roll moment over -I phi'' (real part < 0: cancelling); None
        where there is no -I phi'' (head and following seas)."""
        if self.direct_forcing == 0:
            return None
        return self.extra_direct / self.direct_forcing


def depth_factor(k: float, depth: float):
    """f(z') = cosh(k (z' + d)) / cosh(k d) of the potential, with f'(0) and f''(0).

    Returns
    -------
    (callable, float, float)
        f, f'(0) = k tanh(k d) (k on deep water), f''(0) = k^2.
    """
    if not math.isfinite(depth) or k * depth > 40.0:
        return (lambda z: np.exp(k * z)), k, k * k
    c = math.cosh(k * depth)
    return (lambda z: np.cosh(k * (z + depth)) / c), k * math.tanh(k * depth), k * k


def _complex_at_centre(wave: Wave, x0: float, fn) -> complex:
    """Complex amplitude of fn(t) (linear in the wave) relative to eta at (x0, 0).

    Sampled at the encounter frequency (the wave's at zero speed; signed, the phase at
    the moving hull advancing as omega_e t), which must not be zero.
    """
    w = float(wave.omega_e[0])
    alpha = float(wave.k[0] * math.cos(wave.heading[0]) * x0 + wave.eps[0])
    q1 = fn(alpha / w)
    q2 = fn((alpha + 0.5 * math.pi) / w)
    return complex(q1, -q2)


def excitation(hull, wave: Wave, contour: WettedContour | None = None) -> Excitation:
    """Linear Froude-Krylov sway force, heave force and roll moment on the restrained hull.

    Parameters
    ----------
    hull
        The hull (upright at its calm-water draught, restrained).
    wave
        A regular wave of :func:`hullsim.waves.regular` (one component).
    contour
        The wetted contour (:func:`wetted_contour`), to reuse over a sweep.

    Returns
    -------
    Excitation
        The parts of the pressure (:data:`PARTS`, see the module) and -I phi''.
    """
    from hullsim.models.mapping import wave_point

    if len(wave.amp) != 1 or wave.kind != "regular":
        raise HullsimError("the excitation needs a regular wave (--wave-height, --wave-period)")
    if contour is None:
        contour = wetted_contour(hull)
    A, k, mu = float(wave.amp[0]), float(wave.k[0]), float(wave.heading[0])
    kx, ky = k * math.cos(mu), k * math.sin(mu)
    x0 = wave_point(hull)[0]
    f, f1, f2 = depth_factor(k, float(wave.depth))
    s, y, z, wny, wnz = _quadrature(contour, k)
    xs = np.asarray(hull.sections.x, float)
    # each station's phase relative to the centre, times its weight, times rho g A
    ph = hull.rho * hull.g * A * np.asarray(hull.sections.weight) * np.exp(-1j * kx * (xs - x0))
    lat = np.exp(-1j * ky * y)
    pressures = {
        "first_approximation": 1.0 + f1 * z - 1j * ky * y,
        "rocking_mode": -1j * ky * f1 * y * z,
        "bending_mode": -0.25 * (f2 + ky * ky) * (y * y - z * z),
        "second_degree_oblique": 0.25 * kx * kx * (y * y + z * z),
        "exact": f(z) * lat,
    }
    parts = {}
    for name, p in pressures.items():
        fy = -p * wny
        fz = -p * wnz
        mx = y * fz - z * fy
        per = np.stack([np.bincount(s, w, len(xs)) for w in (fy.real, fz.real, mx.real)])
        per = per + 1j * np.stack([np.bincount(s, w, len(xs)) for w in (fy.imag, fz.imag, mx.imag)])
        parts[name] = per @ ph
    parts["higher_degrees"] = parts["exact"] - sum(
        parts[n] for n in PARTS if n not in ("higher_degrees", "exact")
    )
    # what symmetry makes zero is rounding: below 1e-12 of the force (moment) that the
    # pressure rho g A would give over the whole wetted girth (times the largest lever)
    girth = np.hypot(*(contour.p1 - contour.p0).T)
    scale = (
        hull.rho
        * hull.g
        * A
        * float(np.dot(np.bincount(contour.station, girth, len(xs)), hull.sections.weight))
    )
    lever = float(np.abs(np.concatenate([contour.p0, contour.p1])).max())
    floor = 1e-12 * scale * np.array([1.0, 1.0, lever])
    parts = {n: np.where(np.abs(parts[n]) < floor, 0.0, parts[n]) for n in PARTS}
    lin = wave.with_linear(True)
    direct = 0j  # riding with the wave (omega_e = 0): phi'' = 0 at the hull
    if wave.omega_e[0] != 0.0:
        direct = _complex_at_centre(
            wave, x0, lambda t: -hull.inertia * lin.roll_field(x0, 0.0, t)[0, PHI2]
        )
    if abs(direct) < floor[2]:  # head and following seas: no slope across the hull
        direct = 0j
    return Excitation(parts, direct, x0, wave)
