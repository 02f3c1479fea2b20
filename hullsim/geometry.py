"""Hull cross-sections: from polygons, offsets tables, meshes and the Wigley formula.

Every hull becomes a set of stations along x, each a shapely (multi)polygon in the
(y, z) plane of hull coordinates (y to port, z up from the baseline), with an
integration weight along the length.  :class:`Sections` holds them both as
shapely objects (for validation, pictures and reference checks) and as the flat
vertex arrays the compiled kernel :mod:`hullsim.core.clip` works on.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.polygon import orient

from hullsim.errors import HullsimError


@dataclass(frozen=True)
class Sections:
    """Station cross-sections of a hull and their flattened kernel arrays.

    Attributes
    ----------
    x
        (Ns,) station positions along the length, m.
    weight
        (Ns,) integration weights along the length, m (sum = integrated length).
    polygons
        Ns shapely Polygon or MultiPolygon, (y, z) in m.
    verts, ring_ptr, ring_station
        The flat rings of :mod:`hullsim.core.clip` (exteriors counter-clockwise, holes
        clockwise).
    """

    x: np.ndarray
    weight: np.ndarray
    polygons: list
    verts: np.ndarray = field(repr=False)
    ring_ptr: np.ndarray = field(repr=False)
    ring_station: np.ndarray = field(repr=False)

    @property
    def n_stations(self) -> int:
        """Number of stations."""
        return len(self.x)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(ymin, zmin, ymax, zmax) over all stations."""
        v = self.verts
        return (
            float(v[:, 0].min()),
            float(v[:, 1].min()),
            float(v[:, 0].max()),
            float(v[:, 1].max()),
        )

    def total_volume(self) -> float:
        """Enclosed volume of the whole hull, m^3 (sum of weight x area)."""
        return float(sum(w * p.area for w, p in zip(self.weight, self.polygons)))


def build_sections(
    x: Sequence[float], weight: Sequence[float], polygons: Sequence, where: str
) -> Sections:
    """Validate station polygons and flatten them into kernel arrays.

    Parameters
    ----------
    x, weight
        Station positions and integration weights along the length.
    polygons
        One shapely Polygon or MultiPolygon per station.
    where
        Name of the source (file), for error messages.

    Raises
    ------
    HullsimError
        On a self-intersecting, empty or non-finite section.
    """
    verts: list[np.ndarray] = []
    ptr = [0]
    station: list[int] = []
    polys = []
    for s, poly in enumerate(polygons):
        check_polygon(poly, where, f"station {s} (x = {x[s]:.3f} m)")
        parts = list(poly.geoms) if isinstance(poly, MultiPolygon) else [poly]
        parts = [orient(p, 1.0) for p in parts]
        polys.append(MultiPolygon(parts) if len(parts) > 1 else parts[0])
        for p in parts:
            for ring in [p.exterior, *p.interiors]:
                c = np.asarray(ring.coords, dtype=float)[:-1]
                verts.append(c)
                ptr.append(ptr[-1] + len(c))
                station.append(s)
    return Sections(
        x=np.asarray(x, dtype=float),
        weight=np.asarray(weight, dtype=float),
        polygons=polys,
        verts=np.ascontiguousarray(np.concatenate(verts)),
        ring_ptr=np.asarray(ptr, dtype=np.int64),
        ring_station=np.asarray(station, dtype=np.int64),
    )


def check_polygon(poly, where: str, what: str) -> None:
    """Raise :class:`HullsimError` unless ``poly`` is a valid section of positive area."""
    if poly.is_empty:
        raise HullsimError(f"{what} is empty", where)
    coords = shapely.get_coordinates(poly)
    if not np.all(np.isfinite(coords)):
        raise HullsimError(f"{what} has non-finite coordinates", where)
    if not poly.is_valid:
        reason = shapely.is_valid_reason(poly)
        raise HullsimError(f"{what} is not a simple closed polygon ({reason})", where)
    if not poly.area > 0.0:
        raise HullsimError(f"{what} has zero area", where)


def polygon_from_points(points, where: str, what: str) -> Polygon:
    """A shapely Polygon from a closed ring of [y, z] points, with clear errors.

    The ring must be closed: its last point repeats the first (as in GeoJSON).
    """
    try:
        arr = np.asarray(points, dtype=float)
    except (TypeError, ValueError):
        raise HullsimError(f"{what} must be a list of [y, z] number pairs", where) from None
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise HullsimError(f"{what} must be a list of [y, z] number pairs", where)
    if not np.all(np.isfinite(arr)):
        raise HullsimError(f"{what} has non-finite coordinates", where)
    if len(arr) < 4:
        raise HullsimError(
            f"{what} needs at least 4 points (3 corners and the first repeated to close it)", where
        )
    if not np.array_equal(arr[0], arr[-1]):
        raise HullsimError(
            f"{what} is open: its last point {arr[-1].tolist()} does not repeat "
            f"the first {arr[0].tolist()}",
            where,
        )
    return Polygon(arr[:-1])


def prismatic(polygons: list[Polygon], length: float, n_stations: int, where: str) -> Sections:
    """A prismatic hull: one cross-section repeated at ``n_stations`` midpoints.

    Parameters
    ----------
    polygons
        The section's parts (several for a catamaran).
    length
        Length of the hull, m (centred on x = 0).
    n_stations
        Stations along the length, each of weight ``length / n_stations``.
    """
    poly = MultiPolygon(polygons) if len(polygons) > 1 else polygons[0]
    if len(polygons) > 1:
        check_polygon(poly, where, "section")
    dx = length / n_stations
    x = -0.5 * length + dx * (np.arange(n_stations) + 0.5)
    return build_sections(x, np.full(n_stations, dx), [poly] * n_stations, where)


def offsets(xs: Sequence[float], polygons: list, where: str) -> Sections:
    """Stations from an offsets table, weighted by the trapezoidal rule along x."""
    xs = np.asarray(xs, dtype=float)
    if len(xs) < 2:
        raise HullsimError("an offsets table needs at least 2 stations", where)
    if np.any(np.diff(xs) <= 0):
        raise HullsimError("offset stations must be listed with x increasing", where)
    w = np.zeros(len(xs))
    dx = np.diff(xs)
    w[:-1] += 0.5 * dx
    w[1:] += 0.5 * dx
    return build_sections(xs, w, polygons, where)


def wigley_polygon(
    xi: float, beam: float, draught: float, depth: float, n_vertical: int = 24
) -> Polygon:
    """Wigley section at ``xi = 2x/L``: y = (B/2)(1 - xi^2)(1 - zeta^2) below the waterline.

    ``zeta = (T - z)/T`` runs from 0 at the waterline to 1 at the keel; above the
    waterline the side is vertical up to the deck at ``depth``.
    """
    zs = np.linspace(0.0, draught, n_vertical + 1)
    zeta = (draught - zs) / draught
    half = 0.5 * beam * (1.0 - xi * xi) * (1.0 - zeta * zeta)
    # the keel point (zeta = 1) has zero half-breadth; keep one point there
    stb = np.column_stack([-half[1:], zs[1:]])
    port = np.column_stack([half[1:], zs[1:]])[::-1]
    pts = np.vstack([[[0.0, 0.0]], stb, [[-half[-1], depth], [half[-1], depth]], port])
    return Polygon(pts)


def wigley(
    length: float,
    beam: float,
    draught: float,
    depth: float,
    n_stations: int,
    where: str,
    n_vertical: int = 24,
) -> Sections:
    """The Wigley hull, midpoint stations along ``length`` (centred on x = 0)."""
    dx = length / n_stations
    x = -0.5 * length + dx * (np.arange(n_stations) + 0.5)
    polys = [wigley_polygon(2.0 * xi / length, beam, draught, depth, n_vertical) for xi in x]
    return build_sections(x, np.full(n_stations, dx), polys, where)


_AXIS = {"x": 0, "y": 1, "z": 2}


def axes_matrix(axes: str, where: str) -> np.ndarray:
    """Rotation taking mesh coordinates to hull axes (forward, port, up).

    ``axes`` names, for hull x, y and z in turn, the mesh axis along it, with an
    optional sign: ``"x,y,z"`` is the identity, ``"-y,x,z"`` says the hull's
    forward is the mesh's -y and its port the mesh's x.
    """
    parts = [p.strip().lower() for p in axes.split(",")]
    m = np.zeros((3, 3))
    try:
        if len(parts) != 3:
            raise ValueError
        for row, p in enumerate(parts):
            sign = -1.0 if p.startswith("-") else 1.0
            m[row, _AXIS[p.lstrip("+-")]] = sign
    except (KeyError, ValueError):
        raise HullsimError(
            f"axes must be three of x,y,z with signs, e.g. 'x,y,z' or '-y,x,z'; got {axes!r}", where
        ) from None
    if abs(abs(np.linalg.det(m)) - 1.0) > 1e-12:
        raise HullsimError(f"axes {axes!r} repeat an axis", where)
    return m


def load_mesh(path: Path, axes: str, scale: float, where: str):
    """Load a closed triangle mesh with trimesh, in hull axes, with clear errors."""
    import trimesh

    if not path.is_file():
        raise HullsimError(f"mesh file not found: {path}", where)
    try:
        mesh = trimesh.load(str(path), force="mesh", process=True)
    except Exception as exc:  # trimesh raises many kinds on unreadable files
        raise HullsimError(f"cannot read mesh {path.name}: {exc}".splitlines()[0], where) from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise HullsimError(f"mesh {path.name} is empty (no triangles)", where)
    if not np.all(np.isfinite(mesh.vertices)):
        raise HullsimError(f"mesh {path.name} has non-finite vertices", where)
    if not mesh.is_watertight:
        raise HullsimError(
            f"mesh {path.name} is not watertight (it must be a closed surface)", where
        )
    m = axes_matrix(axes, where)
    if scale != 1.0 or not np.array_equal(m, np.eye(3)):
        t = np.eye(4)
        t[:3, :3] = scale * m
        mesh = mesh.copy()
        mesh.apply_transform(t)
    return mesh


def mesh_sections(mesh, n_stations: int, where: str) -> Sections:
    """Slice a closed mesh into ``n_stations`` midpoint stations along x (trimesh).

    Each station's section is integrated over its own cell of width dx (the
    midpoint rule along the length; the clip of each section is exact).
    """
    x0, x1 = float(mesh.bounds[0, 0]), float(mesh.bounds[1, 0])
    dx = (x1 - x0) / n_stations
    xs = x0 + dx * (np.arange(n_stations) + 0.5)
    paths = mesh.section_multiplane(
        plane_origin=[0.0, 0.0, 0.0], plane_normal=[1.0, 0.0, 0.0], heights=list(xs)
    )
    keep_x, keep_p = [], []
    for xi, path in zip(xs, paths):
        if path is None:
            continue
        t = np.asarray(path.metadata["to_3D"])
        parts = []
        for poly in path.polygons_full:
            parts.append(_to_yz(poly, t))
        if not parts:
            continue
        keep_x.append(xi)
        keep_p.append(MultiPolygon(parts) if len(parts) > 1 else parts[0])
    if not keep_p:
        raise HullsimError("slicing the mesh gave no closed sections", where)
    return build_sections(keep_x, np.full(len(keep_x), dx), keep_p, where)


def _to_yz(poly: Polygon, to_3d: np.ndarray) -> Polygon:
    """Map a section polygon from trimesh's plane frame to hull (y, z)."""

    def conv(ring) -> np.ndarray:
        c = np.asarray(ring.coords)[:, :2]
        p3 = c @ to_3d[:3, :2].T + to_3d[:3, 3]
        return p3[:, 1:3]

    return Polygon(conv(poly.exterior), [conv(r) for r in poly.interiors])


def circle_polygon(radius: float, centre: tuple[float, float], n: int) -> Polygon:
    """A regular ``n``-gon inscribed in a circle (test and generator helper)."""
    a = 2.0 * math.pi * np.arange(n) / n
    return Polygon(
        np.column_stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)])
    )
