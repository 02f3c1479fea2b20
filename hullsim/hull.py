"""Hull files and the :class:`Hull` object.

A hull file is TOML (SI units) with three required tables and two optional ones::

    name = "box-2to1"
    description = "One sentence on what the hull is for."

    [geometry]            # one of four types
    type = "section"      # prismatic: one cross-section and a length
    length = 50.0
    stations = 20         # stations along the length (default 20)
    # a closed ring of [y, z] points: the last repeats the first
    polygon = [[-5.0, 0.0], [5.0, 0.0], [5.0, 10.0], [-5.0, 10.0], [-5.0, 0.0]]
    # polygons = [[...], [...]]   several parts instead (a catamaran)

    # type = "offsets": a table of stations, each with x and either a full
    #   polygon = [[y, z], ...] or half_breadths = [[z, y], ...] (port side, keel
    #   to deck, mirrored to starboard):
    #   [[geometry.station]]
    #   x = 0.0
    #   half_breadths = [[0.0, 0.0], [1.0, 3.0], [4.0, 3.2]]
    # type = "mesh": file = "ship.stl" (relative to the hull file), axes = "x,y,z",
    #   scale = 1.0, stations = 100
    # type = "wigley": length, beam, draught, depth, stations

    [loading]
    draught = 5.0         # upright draught above the baseline z = 0, m (or mass = kg)
    kg = 3.5              # height of G above the baseline, m
    tcg = 0.0             # transverse position of G, m, positive to port (cargo bias)
    gyradius = 4.0        # roll radius of gyration about G, m (default 0.4 x beam)
    rho = 1025.0          # water density, kg/m^3 (default 1025)

    [hydrodynamics]       # optional; defaults in HydroCoefficients
    [wind]                # optional: heeling lever l_w(theta) = lever * cos(theta)^exponent

Hull coordinates: x forward, y to port, z up from the baseline (z = 0 at the keel
or the mesh's own origin); the waterline of draught T is the plane z = T.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import warnings
from dataclasses import dataclass, field
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from hullsim import geometry
from hullsim.errors import HullsimError

#: Standard gravity, m/s^2.
G_STANDARD = 9.80665

MESH_SUFFIXES = (".stl", ".obj", ".ply")


@dataclass(frozen=True)
class HydroCoefficients:
    """Empirical hydrodynamic terms the Froude-Krylov model leaves to be added (§2).

    Added masses are fractions of the mass (sway, heave) or of the roll inertia
    (roll); damping is given as fractions of critical, so that it scales with the
    hull under Froude scaling.

    Attributes
    ----------
    added_mass_sway, added_mass_heave
        a22/m and a33/m.
    added_inertia_roll
        a44/I.
    roll_damping_ratio
        zeta44: linear roll damping b44 = 2 zeta44 (I + a44) omega_roll, so that
        the canonical beta = 2 zeta44 (§2.6).
    roll_damping_quadratic
        q: quadratic roll damping moment q (I + a44) |theta'| theta', per radian.
    heave_damping_ratio
        zeta33: b33 = 2 zeta33 (m + a33) omega_heave.
    sway_damping_ratio
        zeta22: b22 = 2 zeta22 (m + a22) omega_heave, on sway relative to the water.
    """

    added_mass_sway: float = 0.5
    added_mass_heave: float = 1.0
    added_inertia_roll: float = 0.2
    roll_damping_ratio: float = 0.05
    roll_damping_quadratic: float = 0.0
    heave_damping_ratio: float = 0.1
    sway_damping_ratio: float = 0.1


@dataclass(frozen=True)
class WindLever:
    """Wind heeling lever l_w(theta) = lever * cos(theta)^exponent, m (§2.6).

    A positive lever heels the ship to starboard (positive roll).  The wind's moment
    m g l_w(theta) does not scale with g_e (it is not a gravity force), unlike the cargo
    bias of a TCG offset.  Past 90° the power is taken of |cos theta| with the sign of
    cos theta, so that any exponent gives a real lever that reverses with the side the
    wind meets (the same in the compiled models).
    """

    lever: float = 0.0
    exponent: float = 2.0

    def __call__(self, theta):
        """Lever at roll angle ``theta`` (radians)."""
        c = np.cos(theta)
        return self.lever * np.sign(c) * np.abs(c) ** self.exponent

    def derivative(self, theta):
        """d l_w / d theta (radians)."""
        c = np.cos(theta)
        return -self.lever * self.exponent * np.abs(c) ** (self.exponent - 1) * np.sin(theta)


@dataclass(frozen=True)
class Hull:
    """A hull with its stations, loading condition and empirical coefficients.

    Attributes
    ----------
    name, source, description
        Hull name, the file (or bundled name) it came from, what it is for.
    sections
        Station cross-sections (:class:`hullsim.geometry.Sections`).
    mass
        Displacement mass m, kg.
    draught
        Upright draught T above the baseline, m.
    kg, tcg
        Height of G above the baseline and its transverse offset (+port), m.
    gyradius
        Roll radius of gyration about G, m.
    rho
        Water density, kg/m^3.
    hydro, wind
        :class:`HydroCoefficients` and :class:`WindLever`.
    """

    name: str
    source: str
    description: str
    sections: geometry.Sections = field(repr=False)
    mass: float
    draught: float
    kg: float
    tcg: float
    gyradius: float
    rho: float
    hydro: HydroCoefficients = field(default_factory=HydroCoefficients)
    wind: WindLever = field(default_factory=WindLever)
    g: float = G_STANDARD

    @property
    def inertia(self) -> float:
        """Roll moment of inertia about G, I = m k^2, kg m^2."""
        return self.mass * self.gyradius**2

    @property
    def volume(self) -> float:
        """Displaced volume at equilibrium, m/rho, m^3."""
        return self.mass / self.rho

    @property
    def length(self) -> float:
        """Integrated length (sum of the station weights), m."""
        return float(self.sections.weight.sum())

    @property
    def beam(self) -> float:
        """Overall beam of the sections, m."""
        ymin, _, ymax, _ = self.sections.bounds
        return ymax - ymin

    @property
    def deck_height(self) -> float:
        """Highest point of the sections above the baseline, m."""
        return self.sections.bounds[3]

    @cached_property
    def vmax(self) -> float:
        """Bound on |v|: beyond it the hull is wholly dry or wholly submerged."""
        d = self.sections.verts - np.array([self.tcg, self.kg])
        return float(np.sqrt((d**2).sum(axis=1)).max()) * 1.001 + 1e-9

    def with_loading(self, **changes: Any) -> Hull:
        """A copy with a changed loading condition (mass, kg, tcg, gyradius, rho...)."""
        return dataclasses.replace(self, **changes)


# ----------------------------------------------------------------------------- loading


def bundled_dir():
    """The directory of bundled hull files (package data ``hullsim.hulls``)."""
    return resources.files("hullsim.hulls")


def list_hulls() -> dict[str, str]:
    """Bundled hull names and their one-sentence descriptions."""
    out = {}
    for entry in sorted(bundled_dir().iterdir(), key=lambda p: p.name):
        if entry.name.endswith(".toml"):
            data = tomllib.loads(entry.read_text())
            out[entry.name[:-5]] = data.get("description", "")
    return out


_LOADING_KEYS = ("mass", "draught", "kg", "tcg", "gyradius", "rho")


def load_hull(
    spec: str | Path,
    *,
    mass: float | None = None,
    draught: float | None = None,
    kg: float | None = None,
    tcg: float | None = None,
    gyradius: float | None = None,
    rho: float | None = None,
    stations: int | None = None,
    axes: str | None = None,
) -> Hull:
    """Load a hull by bundled name, hull-file path or mesh path, with overrides.

    Parameters
    ----------
    spec
        A bundled name (``hullsim hulls``), a ``.toml`` hull file, or a mesh
        (``.stl``, ``.obj``, ``.ply``; then ``draught`` or ``mass`` and ``kg`` are
        needed).
    mass, draught
        Displacement (kg) or upright draught (m above the baseline); one of them.
        The mass of a given draught is rho times the volume below z = T.
    kg, tcg, gyradius, rho
        Loading overrides (m, m, m, kg/m^3).
    stations
        Number of stations for prismatic, Wigley and mesh geometry.
    axes
        Mesh axes (see :func:`hullsim.geometry.axes_matrix`).

    Returns
    -------
    Hull

    Raises
    ------
    HullsimError
        For every problem with the file or the loading, naming the file.
    """
    overrides = {
        k: v
        for k, v in dict(
            mass=mass, draught=draught, kg=kg, tcg=tcg, gyradius=gyradius, rho=rho
        ).items()
        if v is not None
    }
    text_spec = str(spec)
    path = Path(text_spec)
    if path.suffix.lower() in MESH_SUFFIXES:
        data = {
            "name": path.stem,
            "description": f"mesh {path.name}",
            "geometry": {"type": "mesh", "file": str(path.resolve())},
            "loading": {},
        }
        where, base = str(path), path.parent
    elif path.suffix.lower() == ".toml" or path.exists():
        if not path.is_file():
            raise HullsimError("hull file not found", text_spec)
        data = _read_toml(path.read_bytes(), text_spec)
        where, base = text_spec, path.parent
    else:
        known = list_hulls()
        if text_spec not in known:
            raise HullsimError(
                f"unknown hull {text_spec!r}; known hulls: {', '.join(known)} "
                "(or give a .toml or mesh path)"
            )
        entry = bundled_dir() / f"{text_spec}.toml"
        data = _read_toml(entry.read_bytes(), f"{text_spec}.toml")
        where, base = text_spec, None
    return _build(data, where, base, overrides, stations, axes)


def _read_toml(raw: bytes, where: str) -> dict:
    try:
        return tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise HullsimError("not a text TOML file (unreadable binary)", where) from None
    except tomllib.TOMLDecodeError as exc:
        raise HullsimError(f"malformed TOML: {exc}", where) from None


def _check_keys(table: dict, allowed: set[str], where: str, name: str) -> None:
    if not isinstance(table, dict):
        raise HullsimError(f"[{name}] must be a table", where)
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise HullsimError(
            f"unknown field{'s' if len(unknown) > 1 else ''} "
            f"{', '.join(unknown)} in [{name}]; allowed: "
            f"{', '.join(sorted(allowed))}",
            where,
        )


def _number(
    table: dict,
    key: str,
    where: str,
    name: str,
    *,
    required: bool = False,
    default: float | None = None,
    positive: bool = False,
    nonneg: bool = False,
) -> float | None:
    if key not in table:
        if required:
            raise HullsimError(f"missing field {key} in [{name}]", where)
        return default
    val = table[key]
    if isinstance(val, bool) or not isinstance(val, (int, float)):
        raise HullsimError(f"{name}.{key} must be a number, got {val!r}", where)
    val = float(val)
    if not math.isfinite(val):
        raise HullsimError(f"{name}.{key} must be finite, got {val}", where)
    if positive and val <= 0:
        raise HullsimError(f"{name}.{key} must be positive, got {val:g}", where)
    if nonneg and val < 0:
        raise HullsimError(f"{name}.{key} must not be negative, got {val:g}", where)
    return val


def _int(table: dict, key: str, where: str, name: str, default: int) -> int:
    val = table.get(key, default)
    if isinstance(val, bool) or not isinstance(val, int) or val < 1:
        raise HullsimError(f"{name}.{key} must be a positive integer, got {val!r}", where)
    return val


def _build(
    data: dict,
    where: str,
    base: Path | None,
    overrides: dict,
    stations: int | None,
    axes: str | None,
) -> Hull:
    _check_keys(
        data,
        {"name", "description", "geometry", "loading", "hydrodynamics", "wind"},
        where,
        "top level",
    )
    for req in ("geometry", "loading"):
        if req not in data:
            raise HullsimError(f"missing table [{req}]", where)
    geo = dict(data["geometry"]) if isinstance(data["geometry"], dict) else data["geometry"]
    if stations is not None:
        if stations < 1:
            raise HullsimError(f"--stations must be a positive integer, got {stations}")
        if isinstance(geo, dict) and geo.get("type") == "offsets":
            raise HullsimError(
                "--stations does not apply to an offsets table (its stations are the table's)",
                where,
            )
        geo["stations"] = stations
    if axes is not None:
        geo["axes"] = axes
    sections = _geometry(geo, where, base)

    loading = data["loading"]
    _check_keys(loading, set(_LOADING_KEYS), where, "loading")
    loading = {k: _number(loading, k, where, "loading") for k in loading}
    if ("mass" in overrides) and ("draught" in overrides):
        raise HullsimError("give --mass or --draught, not both")
    if "mass" in overrides or "draught" in overrides:
        loading.pop("mass", None)
        loading.pop("draught", None)
    for k, v in overrides.items():
        if not math.isfinite(v):
            raise HullsimError(f"--{k} must be finite, got {v}")
        loading[k] = v
    src = "the loading condition" if base is not None or where in list_hulls() else "options"
    if "mass" in loading and "draught" in loading:
        raise HullsimError("[loading] gives both mass and draught; give one", where)
    if "mass" not in loading and "draught" not in loading:
        raise HullsimError(f"{src} needs a draught or a mass (--draught or --mass)", where)
    if "kg" not in loading:
        raise HullsimError(f"{src} needs KG (--kg)", where)
    rho = loading.get("rho", 1025.0)
    if not rho > 0:
        raise HullsimError(f"water density must be positive, got {rho:g}", where)
    kg = loading["kg"]
    tcg = loading.get("tcg", 0.0)
    ymin, zmin, ymax, zmax = sections.bounds
    full = sections.total_volume()
    if "draught" in loading:
        draught = loading["draught"]
        if not zmin < draught <= zmax:
            raise HullsimError(
                f"draught {draught:g} m is outside the hull's height "
                f"({zmin:g} to {zmax:g} m above the baseline)",
                where,
            )
        mass = rho * _volume_below(sections, draught)
    else:
        mass = loading["mass"]
        if not mass > 0:
            raise HullsimError(f"mass must be positive, got {mass:g} kg", where)
        if mass >= rho * full:
            raise HullsimError(
                f"mass {mass:g} kg cannot float: the whole hull displaces only {rho * full:g} kg",
                where,
            )
        draught = _draught_for(sections, mass / rho)
    gyradius = loading.get("gyradius", 0.4 * (ymax - ymin))
    if not gyradius > 0:
        raise HullsimError(f"gyradius must be positive, got {gyradius:g} m", where)
    if kg > zmax:
        warnings.warn(f"{where}: KG {kg:g} m is above the deck ({zmax:g} m)", stacklevel=2)

    hydro = _table(data.get("hydrodynamics", {}), HydroCoefficients, where, "hydrodynamics")
    wind = _table(data.get("wind", {}), WindLever, where, "wind")
    name = data.get("name", Path(where).stem)
    return Hull(
        name=str(name),
        source=where,
        description=str(data.get("description", "")),
        sections=sections,
        mass=float(mass),
        draught=float(draught),
        kg=float(kg),
        tcg=float(tcg),
        gyradius=float(gyradius),
        rho=float(rho),
        hydro=hydro,
        wind=wind,
    )


def _table(table: dict, cls, where: str, name: str):
    fields = {f.name for f in dataclasses.fields(cls)}
    _check_keys(table, fields, where, name)
    vals = {k: _number(table, k, where, name, nonneg=(k != "lever")) for k in table}
    return cls(**vals)


def _geometry(geo: dict, where: str, base: Path | None) -> geometry.Sections:
    if not isinstance(geo, dict):
        raise HullsimError("[geometry] must be a table", where)
    kind = geo.get("type")
    if kind == "section":
        _check_keys(geo, {"type", "length", "stations", "polygon", "polygons"}, where, "geometry")
        length = _number(geo, "length", where, "geometry", required=True, positive=True)
        n = _int(geo, "stations", where, "geometry", 20)
        if ("polygon" in geo) == ("polygons" in geo):
            raise HullsimError("[geometry] needs one of polygon or polygons", where)
        parts = [geo["polygon"]] if "polygon" in geo else geo["polygons"]
        if not isinstance(parts, list) or not parts:
            raise HullsimError("geometry.polygons must be a list of polygons", where)
        polys = [
            geometry.polygon_from_points(p, where, f"section part {i}") for i, p in enumerate(parts)
        ]
        for i, p in enumerate(polys):
            geometry.check_polygon(p, where, f"section part {i}")
        return geometry.prismatic(polys, length, n, where)
    if kind == "offsets":
        _check_keys(geo, {"type", "station"}, where, "geometry")
        rows = geo.get("station")
        if not isinstance(rows, list) or not rows:
            raise HullsimError("an offsets geometry needs [[geometry.station]] entries", where)
        xs, polys = [], []
        for i, row in enumerate(rows):
            _check_keys(row, {"x", "polygon", "half_breadths"}, where, f"geometry.station {i}")
            xs.append(_number(row, "x", where, f"geometry.station {i}", required=True))
            if ("polygon" in row) == ("half_breadths" in row):
                raise HullsimError(f"station {i} needs one of polygon or half_breadths", where)
            if "polygon" in row:
                pts = row["polygon"]
            else:
                hb = np.asarray(_pairs(row["half_breadths"], where, f"station {i} half_breadths"))
                z, y = hb[:, 0], hb[:, 1]
                pts = np.vstack([np.column_stack([-y, z]), np.column_stack([y, z])[::-1]])
                # drop duplicate points on the centreline (keel or deck at y = 0)
                keep = np.ones(len(pts), bool)
                keep[1:] = np.any(np.diff(pts, axis=0) != 0, axis=1)
                pts = pts[keep]
                pts = np.vstack([pts, pts[:1]])
            polys.append(geometry.polygon_from_points(pts, where, f"station {i} (x = {xs[-1]:g})"))
        return geometry.offsets(xs, polys, where)
    if kind == "mesh":
        _check_keys(geo, {"type", "file", "axes", "scale", "stations"}, where, "geometry")
        if "file" not in geo:
            raise HullsimError("missing field file in [geometry]", where)
        path = Path(geo["file"])
        if not path.is_absolute() and base is not None:
            path = base / path
        scale = _number(geo, "scale", where, "geometry", default=1.0, positive=True)
        n = _int(geo, "stations", where, "geometry", 100)
        mesh = geometry.load_mesh(path, str(geo.get("axes", "x,y,z")), scale, where)
        return geometry.mesh_sections(mesh, n, where)
    if kind == "wigley":
        _check_keys(
            geo, {"type", "length", "beam", "draught", "depth", "stations"}, where, "geometry"
        )
        vals = {
            k: _number(geo, k, where, "geometry", required=True, positive=True)
            for k in ("length", "beam", "draught", "depth")
        }
        if vals["depth"] < vals["draught"]:
            raise HullsimError("geometry.depth must not be below geometry.draught", where)
        n = _int(geo, "stations", where, "geometry", 40)
        return geometry.wigley(
            vals["length"], vals["beam"], vals["draught"], vals["depth"], n, where
        )
    raise HullsimError(
        f"geometry.type must be section, offsets, mesh or wigley, got {kind!r}", where
    )


def _pairs(val, where: str, what: str) -> list:
    try:
        arr = np.asarray(val, dtype=float)
    except (TypeError, ValueError):
        raise HullsimError(f"{what} must be a list of number pairs", where) from None
    if arr.ndim != 2 or arr.shape[1] != 2 or len(arr) < 2:
        raise HullsimError(f"{what} must be a list of at least 2 number pairs", where)
    if not np.all(np.isfinite(arr)):
        raise HullsimError(f"{what} has non-finite numbers", where)
    return arr.tolist()


def _volume_below(sections: geometry.Sections, z: float) -> float:
    """Volume of the hull below the flat plane at height z (upright)."""
    from hullsim.core import clip

    out = np.empty((sections.n_stations, clip.NOUT))
    return clip.uniform_clip(
        sections.verts,
        sections.ring_ptr,
        sections.ring_station,
        sections.weight,
        0.0,
        z,
        0.0,
        0.0,
        out,
    )[0]


def _draught_for(sections: geometry.Sections, volume: float) -> float:
    """Upright draught at which the hull displaces ``volume`` (bisection on z)."""
    from hullsim.core import clip

    _, zmin, _, zmax = sections.bounds
    out = np.empty((sections.n_stations, clip.NOUT))
    v, ok = clip.solve_heave(
        sections.verts,
        sections.ring_ptr,
        sections.ring_station,
        sections.weight,
        0.0,
        0.0,
        0.0,
        volume,
        1.001 * max(abs(zmin), abs(zmax)) + 1e-9,
        0.5 * (zmin + zmax),
        out,
    )
    return -v
