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
    # type = "mesh": file = "ship.stl" (relative to the hull file; .stl/.obj/.ply/.off,
    #   optionally .gz/.bz2/.xz), axes = "x,y,z", scale = 1.0, stations = 100,
    #   baseline_z = 0.0 (the mesh's z of the baseline: hull z = scale (z - baseline_z)),
    #   waterline_z (the mesh's z of the upright waterline: gives the draught, and then
    #   [loading] has no draught or mass; the baseline defaults to the lowest point)
    # type = "wigley": length, beam, draught, depth, stations

    [loading]
    draught = 5.0         # upright draught above the baseline z = 0, m (or mass = kg)
    kg = 3.5              # height of G above the baseline, m
    tcg = 0.0             # transverse position of G, m, positive to port (cargo bias)
    # lcg = 70.0          # x of G, m (hull x, forward; free-trim curves); default the upright LCB
    gyradius = 4.0        # roll radius of gyration about G, m (default 0.4 x beam)
    rho = 1025.0          # water density, kg/m^3 (default 1025)

    [hydrodynamics]       # optional; defaults in HydroCoefficients
    [wind]                # optional: heeling lever l_w(theta) = lever * cos(theta)^exponent

Hull coordinates: x forward, y to port, z up from the baseline (z = 0 at the keel
or the mesh's own origin); the waterline of draught T is the plane z = T.

Every count and number of a hull file, and every override of :func:`load_hull`, is
checked at input against :mod:`hullsim.limits` (counts before anything is allocated):
a bad one is a :class:`HullsimError` naming the file and the field (``loading.kg``) or
the override (``kg``, or as ``names`` calls it: the command line's ``--kg``); a suspect
loading, or too few stations for the hull, a warning.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
import stat
import tomllib
import unicodedata
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar, overload

import numpy as np

from hullsim import geometry, limits, meshio
from hullsim.errors import HullsimError

if TYPE_CHECKING:
    from _typeshed import DataclassInstance

#: A dataclass of number fields (:func:`_table`).
_T = TypeVar("_T", bound="DataclassInstance")

#: Standard gravity, m/s^2.
G_STANDARD = 9.80665

#: Mesh file suffixes (each optionally compressed: see :mod:`hullsim.meshio`).
MESH_SUFFIXES = tuple(meshio.FORMATS)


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

    @overload
    def __call__(self, theta: float) -> float: ...
    @overload
    def __call__(self, theta: np.ndarray) -> np.ndarray: ...
    def __call__(self, theta: float | np.ndarray) -> float | np.ndarray:
        """Lever at roll angle ``theta`` (radians), a float or an array like ``theta``."""
        c = np.cos(theta)
        return self.lever * np.sign(c) * np.abs(c) ** self.exponent

    @overload
    def derivative(self, theta: float) -> float: ...
    @overload
    def derivative(self, theta: np.ndarray) -> np.ndarray: ...
    def derivative(self, theta: float | np.ndarray) -> float | np.ndarray:
        """d l_w / d theta (radians), a float or an array like ``theta``."""
        if self.exponent == 0.0:  # a constant lever (its sign flip at 90° aside)
            return np.zeros_like(np.asarray(theta, dtype=float))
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
    g
        Gravity, m/s^2.
    lcg
        x of G in hull coordinates (forward), m, or None for the upright LCB (the level
        loading).  Only the free-trim static curves use it (:mod:`hullsim.stability`); the
        dynamic models and the fixed-trim curves have no pitch.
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
    lcg: float | None = None
    #: Derived properties computed once (:meth:`derived`); not a field of the loading, so
    #: neither compared, hashed nor copied by :meth:`with_loading` (a new loading is a new
    #: Hull with an empty cache: a cached value cannot outlive the fields it came from).
    _cache: dict = field(default_factory=dict, init=False, repr=False, compare=False, hash=False)

    def derived(self, key: tuple, compute: Callable[[], Any]) -> Any:
        """A derived property of the hull, computed once per ``key`` and cached.

        As trimesh caches a mesh's properties: the Hull is frozen (its fields cannot be
        reassigned, :meth:`with_loading` returns a new Hull with an empty cache), so a
        value keyed by its parameters (a table's step) cannot go stale.  The cached values
        are shared: treat them as read-only.

        The hull does not know who fills it: the models keep their tables and fits here
        (:func:`hullsim.models.mapping.hull_gz_tables` and its siblings), keyed by name.

        Parameters
        ----------
        key
            The property's name and the parameters it depends on, e.g. ``("gz", 0.25)``.
        compute
            Called without arguments the first time ``key`` is asked for.
        """
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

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

    @cached_property
    def digest(self) -> str:
        """SHA-256 of what the hull is: its stations and every number of its loading,
        hydrodynamics and wind (not its name, source or description).

        A resumable sweep keeps it in its description (:func:`hullsim.sweep.run_sweep`),
        so that a hull file edited under the same name is a different sweep, not one
        whose finished points are reused.
        """
        import hashlib

        h = hashlib.sha256()
        sec = self.sections
        for arr in (sec.x, sec.weight, sec.verts, sec.ring_ptr, sec.ring_station):
            h.update(np.ascontiguousarray(arr, dtype=float).tobytes())
        numbers_ = (self.mass, self.draught, self.kg, self.tcg, self.gyradius, self.rho, self.g)
        h.update(repr((numbers_, self.lcg, self.hydro, self.wind)).encode())
        return h.hexdigest()

    def with_loading(self, **changes: Any) -> Hull:
        """A copy with a changed loading condition (mass, kg, tcg, gyradius, rho...)."""
        return dataclasses.replace(self, **changes)


# ----------------------------------------------------------------------------- loading


def check_hull(hull: object, what: str = "hull") -> None:
    """Refuse an argument ``what`` that is not a :class:`Hull` (a name, a path, None...).

    Raises
    ------
    HullsimError
        Naming the type given and how a Hull is made.
    """
    if not isinstance(hull, Hull):
        raise HullsimError(f"{what} must be a Hull (hullsim.load_hull), got {type(hull).__name__}")


def wave_point(hull: Hull) -> tuple[float, float]:
    """Where every model takes the wave: midship on the centreline (x0, 0), m.

    x0 = (min + max) / 2 of the stations' x, the point of
    :meth:`hullsim.models.reduced.ReducedParams.for_hull` and of the coupled model's
    ``xm`` (:func:`hullsim.models.coupled.params_for`).
    """
    xs = hull.sections.x
    return 0.5 * (float(np.min(xs)) + float(np.max(xs))), 0.0


def keel_draught(hull: Hull) -> float:
    """Depth of the hull's lowest point below the still water, upright, m."""
    return hull.draught - hull.sections.bounds[1]


def check_keel(hull: Hull, depth: float | None, names: Mapping[str, str] | None = None) -> None:
    """Refuse a seabed at or above the keel (:data:`hullsim.limits.DEPTH_OVER_DRAUGHT`).

    The models have no seabed (the waves of :mod:`hullsim.waves` feel it, the hull does
    not): the water depth must exceed the keel's draught.  ``None`` or ``inf`` is deep
    water.  ``names["depth"]`` names the depth in the errors (default ``depth``).
    """
    if depth is None or depth == math.inf:
        return
    what = (names or {}).get("depth", "depth")
    depth = limits.WATER_DEPTH.check(depth, what)
    keel = keel_draught(hull)
    if keel > 0:
        limits.DEPTH_OVER_DRAUGHT.check(
            depth / keel, f"{what} {depth:g} m over the keel's draught {keel:.4g} m"
        )


def check_overrides(overrides: object, what: str = "overrides") -> dict[str, Any]:
    """``overrides`` of :func:`load_hull` as a dict (None: none), its keys among
    :data:`OVERRIDE_NAMES`; anything else is a :class:`HullsimError` naming ``what``."""
    if overrides is None:
        return {}
    if not isinstance(overrides, Mapping):
        raise HullsimError(
            f"{what} must be a mapping of load_hull's overrides, got {type(overrides).__name__}"
        )
    unknown = sorted(str(k) for k in overrides if k not in OVERRIDE_NAMES)
    if unknown:
        raise HullsimError(
            f"unknown {what} {', '.join(unknown)}; allowed: {', '.join(sorted(OVERRIDE_NAMES))}"
        )
    out = dict(overrides)
    for k, v in out.items():  # a numpy number, a Fraction: an int or a float (a sweep's JSON)
        if isinstance(v, numbers.Integral) and not isinstance(v, (int, bool)):
            out[k] = int(v)
        elif isinstance(v, numbers.Real) and not isinstance(v, (int, float)):
            out[k] = limits.real_number(v, k)
    return out


def bundled_dir() -> Traversable:
    """The directory of bundled hull files (package data ``hullsim.hulls``)."""
    return resources.files("hullsim.hulls")


def list_hulls() -> dict[str, str]:
    """Bundled hull names and their one-sentence descriptions."""
    out = {}
    for entry in sorted(bundled_dir().iterdir(), key=lambda p: p.name):
        if entry.name.endswith(".toml"):
            data = tomllib.loads(entry.read_text(encoding="utf-8"))
            out[entry.name[:-5]] = data.get("description", "")
    return out


_LOADING_KEYS = ("mass", "draught", "kg", "tcg", "lcg", "gyradius", "rho")


@limits.hooks()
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
    lcg: float | None = None,
    axes: str | None = None,
    scale: float | None = None,
    baseline_z: float | None = None,
    waterline_z: float | None = None,
    names: Mapping[str, str] | None = None,
) -> Hull:
    """Load a hull by bundled name, hull-file path or mesh path, with overrides.

    Parameters
    ----------
    spec
        A bundled name (``hullsim hulls``), a ``.toml`` hull file, or a mesh
        (``.stl``, ``.obj``, ``.ply``, ``.off``, each optionally ``.gz``, ``.bz2`` or
        ``.xz`` compressed; then ``draught``, ``mass`` or ``waterline_z``, and ``kg``
        are needed).  Any other suffix is refused as an unsupported format.
    mass, draught
        Displacement (kg) or upright draught (m above the baseline); one of them.
        The mass of a given draught is rho times the volume below z = T.
    kg, tcg, gyradius, rho
        Loading overrides (m, m, m, kg/m^3); KG is measured from the baseline.
    lcg
        x of G in hull coordinates, m (default the hull file's ``loading.lcg``, else the
        upright LCB); within the hull's length (:data:`hullsim.limits.LCG_LENGTH`).    stations
        Number of stations for prismatic, Wigley and mesh geometry.
    axes
        Mesh axes (see :func:`hullsim.geometry.axes_matrix`).
    scale
        Mesh only: multiply the mesh's coordinates by ``scale`` (a model at scale
        1:S read at full scale, or 0.001 for a mesh in millimetres); replaces the
        hull file's ``geometry.scale``.  Refused for other geometry.
    baseline_z
        Mesh only: the mesh's z (after ``axes``, in mesh units) of the baseline, so
        that hull ``z = scale * (mesh z - baseline_z)`` (default 0; with
        ``waterline_z`` alone, the mesh's lowest point).
    waterline_z
        Mesh only: the mesh's z (after ``axes``, in mesh units) of the upright
        waterline (0 for a capytaine, WAMIT or Nemoh mesh): it gives the draught
        ``scale * (waterline_z - baseline_z)``, so ``draught`` and ``mass`` must not be
        given.
    names
        How to name the overrides in the errors (keys of :data:`OVERRIDE_NAMES`: by
        default each by its keyword); the command line passes its options.

    Returns
    -------
    Hull

    Raises
    ------
    HullsimError
        For every problem with the file or the loading, naming the file and the field
        or option: counts and numbers outside the limits and ranges of
        :mod:`hullsim.limits` (checked before anything is allocated), fields of the
        wrong type, unreadable files, and impossible loadings (a draught or a mass
        that leaves the deck awash, G outside the hull's breadth...).

    Warns
    -----
    UserWarning
        On a suspect but possible loading (G above the deck or below the keel, a large
        TCG, an unusual gyradius, a freeboard under 1 % of the hull's height) and on
        too few stations for the hull (:meth:`hullsim.geometry.Sections.volume_error`
        above :data:`hullsim.limits.STATION_VOLUME_ERROR`).
    """
    if names is not None and not isinstance(names, Mapping):
        raise HullsimError(f"names must be a mapping of names, got {type(names).__name__}")
    opt = {**OVERRIDE_NAMES, **{k: v for k, v in (names or {}).items() if k in OVERRIDE_NAMES}}
    overrides = {
        k: v
        for k, v in dict(
            mass=mass, draught=draught, kg=kg, tcg=tcg, lcg=lcg, gyradius=gyradius, rho=rho
        ).items()
        if v is not None
    }
    text_spec = str(spec)
    path = _check_spec(text_spec)
    if meshio.mesh_suffix(path) is not None:
        data = {
            "name": meshio.mesh_stem(path),
            "description": f"mesh {path.name}",
            "geometry": {"type": "mesh", "file": str(path.absolute())},
            "loading": {},
        }
        where, base = text_spec, path.parent
    elif path.suffix.lower() == ".toml":
        data = _read_toml(_read_hull_file(path, text_spec), text_spec)
        where, base = text_spec, path.parent
    elif text_spec in (known := list_hulls()):
        entry = bundled_dir() / f"{text_spec}.toml"
        data = _read_toml(entry.read_bytes(), f"{text_spec}.toml")
        where, base = text_spec, None
    elif path.is_dir():
        raise HullsimError("is a directory, not a hull file or a mesh", text_spec)
    elif path.suffix or path.exists():
        raise HullsimError(
            f"unsupported file format {_format_of(path)}: hull files are .toml, {meshio.ACCEPTED}",
            text_spec,
        )
    else:
        raise HullsimError(
            f"unknown hull {text_spec!r}; known hulls: {', '.join(known)} "
            "(or give a .toml or mesh path)"
        )
    _mesh_placement(
        data, where, base, overrides, axes, opt, scale=scale, baseline_z=baseline_z,
        waterline_z=waterline_z,
    )  # fmt: skip
    return _build(data, where, base, overrides, stations, axes, opt)


#: How :func:`load_hull` names its overrides in its errors: by their keywords (the
#: command line passes its options instead).
OVERRIDE_NAMES = {
    k: k
    for k in ("mass", "draught", "kg", "tcg", "lcg", "gyradius", "rho", "stations", "axes")
    + ("scale", "baseline_z", "waterline_z")
}

#: The fields of a mesh geometry, besides its type.
_MESH_KEYS = ("file", "axes", "scale", "stations", "baseline_z", "waterline_z")

#: The overrides of a mesh's placement.
_MESH_OPTIONS = ("scale", "baseline_z", "waterline_z")


def _mesh_placement(
    data: dict[str, Any],
    where: str,
    base: Path | None,
    overrides: dict[str, Any],
    axes: str | None,
    opt: dict[str, str],
    **options: float | None,
) -> None:
    """Put the overrides ``scale``, ``baseline_z`` and ``waterline_z`` into the mesh geometry
    (named as ``opt`` says).

        A waterline gives the draught (an override): ``scale * (waterline - baseline)``,
        the baseline defaulting to the mesh's lowest point.
    """
    given = {k: v for k, v in options.items() if v is not None}
    geo = data.get("geometry")
    is_mesh = isinstance(geo, dict) and geo.get("type") == "mesh"
    if given and not is_mesh:
        kind = geo.get("type") if isinstance(geo, dict) else None
        raise HullsimError(
            f"{opt[next(iter(given))]} applies to a mesh only, and this hull's "
            f"geometry is {kind!r} (change its size or baseline in its hull file)",
            where,
        )
    if not is_mesh or not isinstance(geo, dict):
        return
    geo = data["geometry"] = dict(geo)
    labels = {k: f"geometry.{k}" for k in _MESH_OPTIONS}
    for k, v in given.items():
        check = limits.MESH_SCALE if k == "scale" else limits.MESH_LEVEL
        geo[k] = check.check(v, opt[k])
        labels[k] = opt[k]
    if "waterline_z" not in geo:
        return
    w = limits.MESH_LEVEL.check(geo["waterline_z"], labels["waterline_z"], where)
    loading = data.get("loading")
    for key in ("draught", "mass"):
        if key in overrides:
            raise HullsimError(
                f"{labels['waterline_z']} gives the draught: do not give {opt[key]} as well",
                where,
            )
        if isinstance(loading, dict) and key in loading:
            raise HullsimError(
                f"{labels['waterline_z']} gives the draught: [loading] must not give {key} as well",
                where,
            )
    path, mesh_axes, mesh_where = _mesh_file(geo, where, base, axes)
    z = geometry.mesh_vertices(path, mesh_axes, mesh_where)[0][:, 2]
    if not z.min() < w <= z.max():
        raise HullsimError(
            f"{labels['waterline_z']} = {w:g} is outside the mesh's height ({z.min():g} to "
            f"{z.max():g} in mesh units, along hull z after the axes)",
            where,
        )
    if "baseline_z" not in geo:
        geo["baseline_z"] = float(z.min())
    b = limits.MESH_LEVEL.check(geo["baseline_z"], labels["baseline_z"], where)
    if not b < w:
        raise HullsimError(
            f"the waterline ({labels['waterline_z']} = {w:g}) must lie above the baseline "
            f"({labels['baseline_z']} = {b:g})",
            where,
        )
    scale = limits.MESH_SCALE.check(geo.get("scale", 1.0), labels["scale"], where)
    overrides["draught"] = scale * (w - b)


def hull_files(spec: str | Path) -> list[Path]:
    """The files :func:`load_hull` reads for ``spec``: a mesh; or a hull file (a bundled
    hull's too) and the mesh its ``geometry.file`` names.  Best effort, never raising: a
    spec that :func:`load_hull` would refuse gives the files found so far (it is
    load_hull's to name what is wrong).  For a writer that must not overwrite its input.
    """
    import contextlib

    text = str(spec)
    files: list[Path] = []
    with contextlib.suppress(OSError, ValueError, RecursionError, HullsimError):
        path = _check_spec(text)
        if meshio.mesh_suffix(path) is not None:
            return [path]
        if path.suffix.lower() == ".toml":
            base: Path | None = path.parent
        elif text in list_hulls():
            path, base = Path(str(bundled_dir() / f"{text}.toml")), None
        else:
            return []
        files.append(path)
        # within the size limit (a larger file is load_hull's to refuse, not parsed here)
        geo = tomllib.loads(_read_hull_file(path, text).decode("utf-8")).get("geometry")
        if isinstance(geo, dict) and isinstance(geo.get("file"), str):
            files.append(_mesh_file(geo, text, base)[0])
    return files


def _mesh_file(
    geo: dict, where: str, base: Path | None, axes: str | None = None
) -> tuple[Path, str, str]:
    """A mesh geometry's file path, axes, and how to name the file in messages."""
    if "file" not in geo:
        raise HullsimError("missing field file in [geometry]", where)
    file = geo["file"]
    if not isinstance(file, str):
        raise HullsimError(
            f"geometry.file must be a string (the mesh's path), got {type(file).__name__} {file!r}",
            where,
        )
    if not file.strip():
        raise HullsimError("geometry.file is empty: give the mesh's path", where)
    axes = geo.get("axes", "x,y,z") if axes is None else axes
    if not isinstance(axes, str):
        raise HullsimError(
            f"geometry.axes must be a string such as 'x,y,z', got {type(axes).__name__} {axes!r}",
            where,
        )
    path = Path(file)
    if not path.is_absolute() and base is not None:
        path = base / path
    direct = Path(where).absolute() == path.absolute()
    mesh_where = where if direct else f"{where}: mesh {file}"
    if meshio.mesh_suffix(path) is None:
        raise HullsimError(
            f"geometry.file {file!r} is not a mesh: unsupported format {_format_of(path)} "
            f"({meshio.ACCEPTED})",
            where,
        )
    return path, axes, mesh_where


def _format_of(path: Path) -> str:
    """A file's format as its suffixes say, for a message: ``'.xyz'`` or ``(no suffix)``."""
    return repr("".join(path.suffixes)) if path.suffix else "(no suffix)"


def _check_spec(text: str) -> Path:
    """The path of a HULL argument, refusing one that names nothing or cannot be a path."""
    if not text.strip():
        raise HullsimError(
            f"HULL is empty ({text!r}): give a bundled hull name (see `hullsim hulls`), "
            "a hull .toml file or a mesh file"
        )
    if "\0" in text:
        raise HullsimError("HULL contains a NUL character", repr(text))
    path = Path(text)
    try:
        path.exists()
    except OSError as exc:  # a name too long, a directory that cannot be searched...
        raise HullsimError(f"cannot use this path: {exc.strerror or exc}", text) from None
    return path


def _read_hull_file(path: Path, where: str) -> bytes:
    """The bytes of a hull file, at most :data:`hullsim.limits.HULL_FILE_BYTES` of them."""
    try:
        st = path.stat()
    except FileNotFoundError:
        bundled = path.suffix == ".toml" and (bundled_dir() / path.name).is_file()
        hint = f" (the bundled hull is named {path.stem!r}, without .toml)" if bundled else ""
        raise HullsimError(f"hull file not found{hint}", where) from None
    except NotADirectoryError:
        raise HullsimError(
            "hull file not found (a part of its path is a file, not a directory)", where
        ) from None
    except OSError as exc:
        raise HullsimError(f"cannot read the hull file: {exc.strerror or exc}", where) from None
    if stat.S_ISDIR(st.st_mode):
        raise HullsimError("is a directory, not a hull file", where)
    if not stat.S_ISREG(st.st_mode):
        raise HullsimError("is not a regular file (a hull file is a TOML text file)", where)
    size = limits.HULL_FILE_BYTES
    size.check(st.st_size, where=where)
    try:
        with path.open("rb") as f:
            # its size as stated (a read of the limit would hold a buffer of the limit, 16 MB),
            # then up to the limit where it grew since
            raw = f.read(st.st_size + 1)
            if len(raw) > st.st_size:
                raw += f.read(size.maximum + 1 - len(raw))
    except OSError as exc:
        raise HullsimError(f"cannot read the hull file: {exc.strerror or exc}", where) from None
    size.check(len(raw), where=where)  # it grew after the stat
    if not raw.strip():
        raise HullsimError("the hull file is empty (it needs [geometry] and [loading])", where)
    return raw


def _read_toml(raw: bytes, where: str) -> dict:
    if raw[:2] in (b"\xff\xfe", b"\xfe\xff"):
        raise HullsimError("UTF-16 text: TOML files are UTF-8 (save it as UTF-8)", where)
    if b"\0" in raw:
        raise HullsimError("not a text TOML file (unreadable binary)", where)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        raise HullsimError(
            f"not UTF-8 text: byte 0x{raw[exc.start]:02x} on line {line} is not UTF-8 "
            "(TOML files are UTF-8: save it as UTF-8)",
            where,
        ) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise HullsimError(f"malformed TOML: {str(exc).splitlines()[0]}", where) from None
    except ValueError:  # Python's limit on the digits of an integer
        raise HullsimError("malformed TOML: an integer of over 4300 digits", where) from None
    except RecursionError:
        raise HullsimError("malformed TOML: arrays or tables nested too deeply", where) from None
    except MemoryError:
        raise HullsimError("the hull file is too large to parse in memory", where) from None
    _check_integers(data, where)
    return data


def _check_integers(data: dict, where: str) -> None:
    """Refuse an integer outside TOML's 64-bit range (tomllib reads any size, which no
    float conversion downstream would survive)."""
    stack: list[tuple[str, object]] = [("", data)]
    while stack:
        label, val = stack.pop()
        if isinstance(val, dict):
            stack.extend((f"{label}.{k}" if label else k, v) for k, v in val.items())
        elif isinstance(val, list):
            stack.extend((f"{label}[{i}]", v) for i, v in enumerate(val))
        elif isinstance(val, int) and not -(2**63) <= val < 2**63:
            raise HullsimError(
                f"{label} is an integer beyond TOML's 64-bit range (-2^63 to 2^63 - 1)", where
            )


def _describe(val: object) -> str:
    """A short description of a TOML value for a message (never its whole text)."""
    if isinstance(val, bool):
        return f"the boolean {str(val).lower()}"
    if isinstance(val, int):
        return f"the integer {val}"
    if isinstance(val, float):
        return f"the number {val:g}"
    if isinstance(val, str):
        return f"the string {val if len(val) <= 40 else val[:37] + '...'!r}"
    if isinstance(val, list):
        return f"an array of {len(val)} item{'' if len(val) == 1 else 's'}"
    if isinstance(val, dict):
        return "a table"
    return f"a {type(val).__name__}"  # TOML dates and times


def _is_number(val: object) -> bool:
    return isinstance(val, numbers.Real) and not isinstance(val, bool)


#: Hull-file fields that must be strings, arrays or tables (numbers go through _number,
#: station counts through _int): field -> (kind, what it holds).
_TOP_FIELDS = {
    "name": ("string", "the hull's name"),
    "description": ("string", "one sentence on the hull"),
    "geometry": ("table", "[geometry]"),
    "loading": ("table", "[loading]"),
    "hydrodynamics": ("table", "[hydrodynamics]"),
    "wind": ("table", "[wind]"),
}
_GEOMETRY_FIELDS = {
    "type": ("string", "section, offsets, mesh or wigley"),
    "file": ("string", "the mesh file's path"),
    "axes": ("string", "such as 'x,y,z'"),
    "polygon": ("array", "of [y, z] points"),
    "polygons": ("array", "of polygons, each an array of [y, z] points"),
    "station": ("array", "of tables, [[geometry.station]]"),
}
_KINDS = {"string": str, "array": list, "table": dict}


def _check_types(table: dict, fields: dict, where: str, name: str) -> None:
    """Refuse a field of ``fields`` present in ``table`` with a value of the wrong kind."""
    for key, (kind, hint) in fields.items():
        if key in table and not isinstance(table[key], _KINDS[kind]):
            label = f"{name}.{key}" if name else key
            raise HullsimError(
                f"{label} must be a{'n' if kind[0] == 'a' else ''} {kind} ({hint}), "
                f"got {_describe(table[key])}",
                where,
            )


def _check_keys(table: dict, allowed: set[str], where: str, name: str) -> None:
    if not isinstance(table, dict):
        raise HullsimError(f"[{name}] must be a table, got {_describe(table)}", where)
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
    positive: bool = False,
    nonneg: bool = False,
    rng: limits.Range | None = None,
) -> float:
    """A number field of ``table`` (``name.key`` in messages), required, finite, optionally
    in ``rng``."""
    if key not in table:
        raise HullsimError(f"missing field {key} in [{name}]", where)
    val = table[key]
    if not _is_number(val):
        raise HullsimError(f"{name}.{key} must be a number, got {_describe(val)}", where)
    val = float(val)
    if not math.isfinite(val):
        raise HullsimError(f"{name}.{key} must be finite, got {val}", where)
    if positive and val <= 0:
        raise HullsimError(f"{name}.{key} must be positive, got {val:g}", where)
    if nonneg and val < 0:
        raise HullsimError(f"{name}.{key} must not be negative, got {val:g}", where)
    if rng is not None:
        rng.check(val, f"{name}.{key}", where)
    return val


def _int(table: dict, key: str, where: str, name: str, default: int) -> int:
    """A station count of ``table`` (default ``default``), within :data:`limits.STATIONS`."""
    val = table.get(key, default)
    if not _is_number(val):
        raise HullsimError(f"{name}.{key} must be an integer, got {_describe(val)}", where)
    return limits.STATIONS.check(val, f"{name}.{key}", where)


def _points(val: object, where: str, what: str, pair: str = "[y, z]") -> np.ndarray:
    """An (n, 2) array from a hull file's array of number pairs, every point checked.

    The count is checked against :data:`limits.POLYGON_POINTS` before anything is
    converted, and every coordinate against :data:`limits.COORDINATE`.
    """
    if not isinstance(val, list):
        raise HullsimError(
            f"{what} must be an array of {pair} number pairs, got {_describe(val)}", where
        )
    limits.POLYGON_POINTS.check(len(val), f"number of points in {what}", where)
    for i, p in enumerate(val):
        if not (isinstance(p, list) and len(p) == 2):
            raise HullsimError(
                f"{what}: point {i} must be a pair of numbers {pair}, got {_describe(p)}", where
            )
        for j, c in enumerate(p):
            if not _is_number(c):
                raise HullsimError(
                    f"{what}: point {i} must be a pair of numbers {pair}; its "
                    f"{('first', 'second')[j]} is {_describe(c)}",
                    where,
                )
    arr = np.array(val, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise HullsimError(f"{what} has non-finite coordinates", where)
    big = np.abs(arr).max(axis=1)
    i = int(np.argmax(big))
    if big[i] > limits.COORDINATE.high:
        raise HullsimError(
            f"{what}: point {i} {arr[i].tolist()} has a coordinate outside "
            f"{limits.COORDINATE.describe()} ({limits.COORDINATE.why})",
            where,
        )
    return arr


#: Ranges of the [hydrodynamics] and [wind] fields (the wind lever's is the hull's beam's).
_TABLE_RANGES = {
    "added_mass_sway": limits.ADDED_MASS,
    "added_mass_heave": limits.ADDED_MASS,
    "added_inertia_roll": limits.ADDED_MASS,
    "roll_damping_ratio": limits.DAMPING_RATIO,
    "roll_damping_quadratic": limits.ROLL_DAMPING_QUADRATIC,
    "heave_damping_ratio": limits.DAMPING_RATIO,
    "sway_damping_ratio": limits.DAMPING_RATIO,
    "exponent": limits.WIND_EXPONENT,
}


def _build(
    data: dict,
    where: str,
    base: Path | None,
    overrides: dict,
    stations: int | None,
    axes: str | None,
    opt: dict[str, str],
) -> Hull:
    _check_keys(data, set(_TOP_FIELDS), where, "top level")
    _check_types(data, _TOP_FIELDS, where, "")
    for req in ("geometry", "loading"):
        if req not in data:
            raise HullsimError(f"missing table [{req}]", where)
    geo = dict(data["geometry"])
    if stations is not None:
        stations = limits.STATIONS.check(stations, opt["stations"], where)
        if geo.get("type") == "offsets":
            raise HullsimError(
                f"{opt['stations']} does not apply to an offsets table (its stations are the "
                "table's)",
                where,
            )
        geo["stations"] = stations
    if axes is not None:
        if geo.get("type") != "mesh":
            raise HullsimError(f"{opt['axes']} applies to a mesh only", where)
        geo["axes"] = axes
    # the cheap tables first: a typing error there is found before a mesh is sliced
    hydro = _table(data.get("hydrodynamics", {}), HydroCoefficients, where, "hydrodynamics")
    wind = _table(data.get("wind", {}), WindLever, where, "wind")
    _check_keys(data["loading"], set(_LOADING_KEYS), where, "loading")
    sections = _geometry(geo, where, base, opt["scale"])
    load = _loading(data["loading"], overrides, sections, where, base, opt)
    beam = load["beam"]
    lever = limits.WIND_LEVER_BEAMS
    if not lever.low_end * beam <= wind.lever <= lever.high_end * beam:
        raise HullsimError(
            f"wind.lever = {wind.lever:g} m is beyond the hull's beam ({beam:g} m): {lever.why}",
            where,
        )
    err = sections.volume_error(load["areas"])
    if err > limits.STATION_VOLUME_ERROR.high_end:
        table = geo.get("type") == "offsets"
        warnings.warn(
            f"{where}: {sections.n_stations} station{'' if sections.n_stations == 1 else 's'} "
            "cannot represent the hull: its volume is "
            f"about {100 * err:.3g} % off (estimated "
            + (
                "from every other station); the table needs more stations"
                if table
                else "against the exact volume of its geometry); use more "
                f"({opt['stations']} or geometry.stations)"
            ),
            stacklevel=3,
        )
    name = data.get("name", "").strip() or Path(where).stem  # blank: the file's name
    if any(unicodedata.category(c).startswith("C") for c in name):
        # the name is quoted in messages, which are one line each
        raise HullsimError(
            f"name {name[:40]!r} holds a control character (a line break, a tab...): a "
            "hull's name is one line of text",
            where,
        )
    return Hull(
        name=str(name),
        source=where,
        description=str(data.get("description", "")),
        sections=sections,
        mass=load["mass"],
        draught=load["draught"],
        kg=load["kg"],
        tcg=load["tcg"],
        gyradius=load["gyradius"],
        rho=load["rho"],
        hydro=hydro,
        wind=wind,
        lcg=load["lcg"],
    )


def _loading(
    table: dict[str, Any],
    overrides: dict[str, Any],
    sections: geometry.Sections,
    where: str,
    base: Path | None,
    opt: dict[str, str],
) -> dict[str, Any]:
    """The checked loading condition of [loading] with the overrides of :func:`load_hull`.

    Returns mass, draught, kg, tcg, lcg (None: the upright LCB), gyradius and rho, with
    the hull's beam and the
    stations' submerged areas at the draught (for the stations' volume error).
    Impossible values are refused, naming ``loading.<key>`` or the override (``opt``); suspect ones
    are warned of (see the ranges of :mod:`hullsim.limits`).
    """
    values, labels = _loading_values(table, overrides, where, base, opt)
    rho = limits.RHO.check(values.get("rho", 1025.0), labels.get("rho", "loading.rho"), where)
    ymin, zmin, ymax, zmax = sections.bounds
    beam, height = ymax - ymin, zmax - zmin
    if "draught" in values:
        draught, label = values["draught"], labels["draught"]
        volume, areas = _displaced_at(draught, label, sections, where)
        mass = rho * volume
    else:
        mass, label = values["mass"], labels["mass"]
        draught, areas = _floating_at(mass, label, rho, sections, where)
    freeboard = zmax - draught
    if freeboard < limits.FREEBOARD_FRACTION.low_end * height:
        warnings.warn(
            f"{where}: the freeboard is only {freeboard:.3g} m, under "
            f"{100 * limits.FREEBOARD_FRACTION.low_end:g} % of the hull's height: the deck edge "
            "immerses at the slightest heel",
            stacklevel=4,
        )
    kg = _check_kg(values["kg"], labels["kg"], sections, where)
    tcg = values.get("tcg", 0.0)
    tcg_label = labels.get("tcg", f"TCG (by default 0: give {opt['tcg']})")
    _check_tcg(tcg, tcg_label, sections, where, opt["axes"])
    lcg = _check_lcg(values.get("lcg"), labels.get("lcg"), sections, areas, where)
    gyradius = values.get("gyradius", 0.4 * beam)
    label = labels.get("gyradius", "loading.gyradius")
    _check_gyradius(gyradius, label, sections, tcg, kg, where)
    if zmin < -limits.KEEL_BELOW_BASELINE.high_end * height:
        warnings.warn(
            f"{where}: the hull's lowest point is at z = {zmin:g} m, "
            f"{100 * -zmin / height:.3g} % of its height below the baseline z = 0: the "
            f"draught {draught:g} m and KG {kg:g} m are heights above z = 0, not above the "
            "keel (a hull drawn about another datum, its waterline say, needs its z shifted)",
            stacklevel=4,
        )
    return dict(
        mass=float(mass),
        draught=float(draught),
        kg=float(kg),
        tcg=float(tcg),
        lcg=lcg,
        gyradius=float(gyradius),
        rho=float(rho),
        beam=beam,
        areas=areas,
    )


def _loading_values(
    table: dict[str, Any],
    overrides: dict[str, Any],
    where: str,
    base: Path | None,
    opt: dict[str, str],
) -> tuple[dict[str, float], dict[str, str]]:
    """The numbers of [loading] with the overrides in their place, and the label of each
    (``loading.<key>`` or the override's name in ``opt``); a draught or a mass, and KG,
    must be among them."""
    values = {k: _number(table, k, where, "loading") for k in table}
    labels = {k: f"loading.{k}" for k in values}
    if ("mass" in overrides) and ("draught" in overrides):
        raise HullsimError(f"give {opt['mass']} or {opt['draught']}, not both")
    if "mass" in overrides or "draught" in overrides:
        values.pop("mass", None)
        values.pop("draught", None)
    for k, v in overrides.items():
        if not _is_number(v):
            raise HullsimError(f"{opt[k]} must be a number, got {v!r}", where)
        x = limits.real_number(v, opt[k])  # (an integer beyond a float's range too)
        if not math.isfinite(x):
            raise HullsimError(f"{opt[k]} must be finite, got {x}")
        values[k] = x
        labels[k] = opt[k]
    src = "the loading condition" if base is not None or where in list_hulls() else "options"
    if "mass" in values and "draught" in values:
        raise HullsimError("[loading] gives both mass and draught; give one", where)
    if "mass" not in values and "draught" not in values:
        raise HullsimError(
            f"{src} needs a draught or a mass ({opt['draught']} or {opt['mass']})", where
        )
    if "kg" not in values:
        raise HullsimError(f"{src} needs KG ({opt['kg']})", where)
    return values, labels


def _displaced_at(
    draught: float, label: str, sections: geometry.Sections, where: str
) -> tuple[float, np.ndarray]:
    """The volume displaced upright at a given draught and the stations' submerged areas;
    a draught outside the hull, at the deck or displacing too little is refused."""
    _, zmin, _, zmax = sections.bounds
    height = zmax - zmin
    full = sections.total_volume()
    least = limits.DISPLACEMENT_FRACTION.low_end
    if not zmin < draught <= zmax:
        raise HullsimError(
            f"{label} = {draught:g} m is outside the hull's height "
            f"({zmin:g} to {zmax:g} m above the baseline)",
            where,
        )
    if zmax - draught <= 1e-9 * height:
        raise HullsimError(
            f"{label} = {draught:g} m is at the deck ({zmax:g} m above the baseline): the "
            "hull would be awash, with no freeboard and no waterplane of its own",
            where,
        )
    volume, areas = _clip_upright(sections, draught)
    if volume < least * full:
        raise HullsimError(
            f"{label} = {draught:g} m displaces only {volume / full:.2g} of the whole hull's "
            f"volume, below {least:g} ({limits.DISPLACEMENT_FRACTION.why})",
            where,
        )
    return volume, areas


def _floating_at(
    mass: float, label: str, rho: float, sections: geometry.Sections, where: str
) -> tuple[float, np.ndarray]:
    """The upright draught of a given mass and the stations' submerged areas; a mass that
    sinks the hull, floats it awash or is too small a part of its displacement is refused."""
    _, zmin, _, zmax = sections.bounds
    height = zmax - zmin
    full = sections.total_volume()
    least = limits.DISPLACEMENT_FRACTION.low_end
    if not mass > 0:
        raise HullsimError(f"{label} must be positive, got {mass:g} kg", where)
    if mass >= rho * full:
        raise HullsimError(
            f"{label} = {mass:g} kg cannot float: the whole hull displaces only {rho * full:g} kg",
            where,
        )
    if mass < least * rho * full:
        raise HullsimError(
            f"{label} = {mass:g} kg is below {least:g} of the whole hull's displacement "
            f"({rho * full:g} kg): {limits.DISPLACEMENT_FRACTION.why}",
            where,
        )
    draught = _draught_for(sections, mass / rho)
    if zmax - draught <= 1e-9 * height:
        raise HullsimError(
            f"{label} = {mass:g} kg would float with the deck awash (draught {draught:g} m, "
            f"the deck at {zmax:g} m): no freeboard and no waterplane of its own",
            where,
        )
    return draught, _clip_upright(sections, draught)[1]


def _check_kg(kg: float, label: str, sections: geometry.Sections, where: str) -> float:
    """KG within :data:`hullsim.limits.KG_REACH` of the hull, warned of above the deck or
    below the keel."""
    ymin, zmin, ymax, zmax = sections.bounds
    beam, height = ymax - ymin, zmax - zmin
    size = max(float(sections.weight.sum()), beam, height)
    reach = limits.KG_REACH.high_end * size
    if not zmin - reach <= kg <= zmax + reach:
        side, edge = ("deck", zmax) if kg > zmax else ("keel", zmin)
        raise HullsimError(
            f"{label} = {kg:g} m puts G {abs(kg - edge):.3g} m beyond the {side} ({edge:g} m), "
            f"more than the hull's largest dimension ({size:g} m): {limits.KG_REACH.why}",
            where,
        )
    if kg > zmax:
        warnings.warn(f"{where}: KG {kg:g} m is above the deck ({zmax:g} m)", stacklevel=5)
    elif kg < zmin:
        warnings.warn(f"{where}: KG {kg:g} m is below the keel ({zmin:g} m)", stacklevel=5)
    return kg


def _check_tcg(
    tcg: float, label: str, sections: geometry.Sections, where: str, axes: str = "axes"
) -> None:
    """TCG inside the hull's side (:data:`hullsim.limits.TCG_HALF_BEAM`), warned of beyond
    :data:`hullsim.limits.TCG_USUAL` of the beam."""
    ymin, _, ymax, _ = sections.bounds
    beam = ymax - ymin
    side, edge = ("port", ymax) if tcg > 0 else ("starboard", ymin)
    if not abs(tcg) < limits.TCG_HALF_BEAM.high_end * (edge if tcg > 0 else -edge):
        hint = ""
        if ymin >= 0.0 or ymax <= 0.0:  # the whole hull on one side of the centreline
            hint = (
                f"; the hull lies wholly to one side of the centreline (y = {ymin:g} to "
                f"{ymax:g} m): " + (f"are the mesh's axes right ({axes})?" if sections.mesh
                else "y is measured from the centreline")
            )  # fmt: skip
        raise HullsimError(
            f"{label} = {tcg:g} m puts G at or beyond the hull's {side} side "
            f"(y = {edge:g} m): {limits.TCG_HALF_BEAM.why}{hint}",
            where,
        )
    usual_tcg = limits.TCG_USUAL.high_end
    if abs(tcg) > usual_tcg * beam:
        warnings.warn(
            f"{where}: TCG {tcg:g} m is more than {100 * usual_tcg:g} % of the beam "
            f"({usual_tcg * beam:g} m): {limits.TCG_USUAL.why}",
            stacklevel=5,
        )


def _check_gyradius(
    gyradius: float, label: str, sections: geometry.Sections, tcg: float, kg: float, where: str
) -> None:
    """The gyradius at least :data:`hullsim.limits.GYRADIUS_MIN` of the beam and within the
    hull's reach from G, warned of outside :data:`hullsim.limits.GYRADIUS_USUAL`."""
    ymin, _, ymax, _ = sections.bounds
    beam = ymax - ymin
    lowest = limits.GYRADIUS_MIN.low_end * beam
    if not gyradius >= lowest:
        raise HullsimError(
            f"{label} = {gyradius:g} m is below {limits.GYRADIUS_MIN.low:g} of the beam "
            f"({lowest:g} m): {limits.GYRADIUS_MIN.why}",
            where,
        )
    reach = float(np.sqrt(((sections.verts - [tcg, kg]) ** 2).sum(axis=1)).max())
    if gyradius > reach:
        raise HullsimError(
            f"{label} = {gyradius:g} m is above the largest distance from G to the hull "
            f"({reach:.3g} m): the mass is inside the hull",
            where,
        )
    usual = limits.GYRADIUS_USUAL
    if not usual.low_end * beam <= gyradius <= usual.high_end * beam:
        warnings.warn(
            f"{where}: gyradius {gyradius:g} m is {gyradius / beam:.2g} of the beam, outside "
            f"the usual {usual.low:g} to {usual.high:g} of it: {usual.why}",
            stacklevel=5,
        )


def _check_lcg(
    lcg: float | None,
    label: str | None,
    sections: geometry.Sections,
    areas: np.ndarray,
    where: str,
) -> float | None:
    """LCG within the hull's length (:data:`hullsim.limits.LCG_LENGTH`), warned of beyond
    :data:`hullsim.limits.LCG_USUAL` of the length from the upright LCB; None stays None
    (the upright LCB)."""
    if lcg is None:
        return None
    aft, fore = sections.x_extent
    length = fore - aft
    frac = (lcg - aft) / length
    rng = limits.LCG_LENGTH
    if not rng.low_end < frac < rng.high_end:
        raise HullsimError(
            f"{label} = {lcg:g} m puts G at or beyond the hull's {'fore' if frac > 0.5 else 'aft'} "
            f"end (hull x = {aft:g} to {fore:g} m): {rng.why}",
            where,
        )
    vol = float(np.dot(sections.weight, areas))
    if vol > 0:
        lcb = float(np.dot(sections.weight, areas * sections.cell_centres)) / vol
        usual = limits.LCG_USUAL
        if abs(lcg - lcb) > usual.high_end * length:
            warnings.warn(
                f"{where}: LCG {lcg:g} m is {abs(lcg - lcb):.3g} m from the upright LCB "
                f"({lcb:.4g} m), more than {100 * usual.high_end:g} % of the length: {usual.why}",
                stacklevel=5,
            )
    return float(lcg)


def _table(table: dict[str, Any], cls: type[_T], where: str, name: str) -> _T:
    """The dataclass ``cls`` from the number fields of ``table`` ([``name``])."""
    fields = {f.name for f in dataclasses.fields(cls)}
    _check_keys(table, fields, where, name)
    vals = {k: _number(table, k, where, name, rng=_TABLE_RANGES.get(k)) for k in table}
    return cls(**vals)


def _geometry(
    geo: dict[str, Any], where: str, base: Path | None, scale_name: str = "scale"
) -> geometry.Sections:
    """The stations of [geometry], of its type (section, offsets, mesh or wigley); a mesh's
    scale named ``scale_name`` in messages."""
    if not isinstance(geo, dict):
        raise HullsimError(f"[geometry] must be a table, got {_describe(geo)}", where)
    _check_types(geo, _GEOMETRY_FIELDS, where, "geometry")
    kind = geo.get("type")
    if kind is None:
        raise HullsimError(
            "missing field type in [geometry] (section, offsets, mesh or wigley)", where
        )
    if kind == "section":
        return _section_geometry(geo, where)
    if kind == "offsets":
        return _offsets_geometry(geo, where)
    if kind == "mesh":
        return _mesh_geometry(geo, where, base, scale_name)
    if kind == "wigley":
        return _wigley_geometry(geo, where)
    raise HullsimError(
        f"geometry.type must be section, offsets, mesh or wigley, got {kind!r}", where
    )


def _section_geometry(geo: dict[str, Any], where: str) -> geometry.Sections:
    """A prismatic hull: one section (polygon, or polygons for several parts) and a length."""
    _check_keys(geo, {"type", "length", "stations", "polygon", "polygons"}, where, "geometry")
    length = _number(geo, "length", where, "geometry", rng=limits.DIMENSION)
    n = _int(geo, "stations", where, "geometry", 20)
    if ("polygon" in geo) == ("polygons" in geo):
        raise HullsimError("[geometry] needs one of polygon or polygons", where)
    if "polygon" in geo:
        parts, names = [geo["polygon"]], ["section part 0 (geometry.polygon)"]
    else:
        parts = geo["polygons"]
        if not parts:
            raise HullsimError("geometry.polygons is empty: it needs a polygon", where)
        limits.POLYGON_PARTS.check(len(parts), "number of parts in geometry.polygons", where)
        names = [f"section part {i} (geometry.polygons[{i}])" for i in range(len(parts))]
    polys = [
        geometry.polygon_from_points(_points(p, where, what), where, what)
        for p, what in zip(parts, names)
    ]
    for p, what in zip(polys, names):
        geometry.check_polygon(p, where, what)
    return geometry.prismatic(polys, length, n, where)


def _offsets_geometry(geo: dict[str, Any], where: str) -> geometry.Sections:
    """A table of stations, each with x and a polygon or half-breadths."""
    _check_keys(geo, {"type", "station"}, where, "geometry")
    rows = geo.get("station")
    if not rows:
        raise HullsimError("an offsets geometry needs [[geometry.station]] entries", where)
    limits.STATIONS.check(len(rows), "number of [[geometry.station]] entries", where)
    xs, polys = [], []
    for i, row in enumerate(rows):
        name = f"geometry.station[{i}]"
        _check_keys(row, {"x", "polygon", "half_breadths"}, where, name)
        xs.append(_number(row, "x", where, name, rng=limits.COORDINATE))
        if ("polygon" in row) == ("half_breadths" in row):
            raise HullsimError(f"{name} needs one of polygon or half_breadths", where)
        if "polygon" in row:
            pts = _points(row["polygon"], where, f"{name}.polygon")
        else:
            pts = _half_breadths_ring(row["half_breadths"], where, f"{name}.half_breadths")
        polys.append(geometry.polygon_from_points(pts, where, f"{name} (x = {xs[-1]:g})"))
    return geometry.offsets(xs, polys, where)


def _half_breadths_ring(val: object, where: str, what: str) -> np.ndarray:
    """The closed ring of [y, z] points of a station's port half-breadths [[z, y], ...]
    (keel to deck), mirrored to starboard."""
    hb = _points(val, where, what, "[z, y]")
    if len(hb) < 2:
        raise HullsimError(f"{what} needs at least 2 [z, y] pairs", where)
    if np.any(hb[:, 1] < 0):
        raise HullsimError(
            f"{what} has a negative half-breadth (y is measured from the centreline, port side)",
            where,
        )
    z, y = hb[:, 0], hb[:, 1]
    pts = np.vstack([np.column_stack([-y, z]), np.column_stack([y, z])[::-1]])
    # drop duplicate points on the centreline (keel or deck at y = 0)
    keep = np.ones(len(pts), bool)
    keep[1:] = np.any(np.diff(pts, axis=0) != 0, axis=1)
    pts = pts[keep]
    return np.vstack([pts, pts[:1]])


def _mesh_geometry(
    geo: dict[str, Any], where: str, base: Path | None, scale_name: str = "scale"
) -> geometry.Sections:
    """A closed triangle mesh sliced into stations."""
    _check_keys(geo, {"type", *_MESH_KEYS}, where, "geometry")
    path, axes, mesh_where = _mesh_file(geo, where, base)
    scale = limits.MESH_SCALE.check(geo.get("scale", 1.0), "geometry.scale", where)
    baseline = limits.MESH_LEVEL.check(geo.get("baseline_z", 0.0), "geometry.baseline_z", where)
    n = _int(geo, "stations", where, "geometry", 100)
    mesh = geometry.load_mesh(path, axes, scale, mesh_where, baseline, scale_name)
    sections = geometry.mesh_sections(mesh, n, mesh_where)
    placement = geometry.MeshPlacement(str(path), axes, scale, baseline, geo.get("waterline_z"))
    return dataclasses.replace(sections, mesh=placement)


def _wigley_geometry(geo: dict[str, Any], where: str) -> geometry.Sections:
    """The Wigley hull of a length, beam, draught and depth."""
    _check_keys(geo, {"type", "length", "beam", "draught", "depth", "stations"}, where, "geometry")
    vals = {
        k: _number(geo, k, where, "geometry", rng=limits.DIMENSION)
        for k in ("length", "beam", "draught", "depth")
    }
    if vals["depth"] < vals["draught"]:
        raise HullsimError("geometry.depth must not be below geometry.draught", where)
    n = _int(geo, "stations", where, "geometry", 40)
    return geometry.wigley(vals["length"], vals["beam"], vals["draught"], vals["depth"], n, where)


def _clip_upright(sections: geometry.Sections, z: float) -> tuple[float, np.ndarray]:
    """Volume of the hull below the flat plane at height z (upright), and each station's
    submerged area."""
    # lazy: the compiled clip imports numba, which `hullsim hulls` (list_hulls, this
    # module) does without
    from hullsim.core import clip

    out = np.empty((sections.n_stations, clip.NOUT))
    volume = clip.uniform_clip(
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
    return volume, out[:, clip.A].copy()


def _volume_below(sections: geometry.Sections, z: float) -> float:
    """Volume of the hull below the flat plane at height z (upright)."""
    return _clip_upright(sections, z)[0]


def _draught_for(sections: geometry.Sections, volume: float) -> float:
    """Upright draught at which the hull displaces ``volume`` (bisection on z)."""
    from hullsim.core import clip  # lazy: numba (see _clip_upright)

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
