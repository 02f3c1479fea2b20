"""Upper limits on counts and valid ranges of physical inputs, stated in one place.

Every count a user can give (stations, grid sides, rays, steps, cycles, periods,
heights, polygon parts...) has a :class:`Count` here, checked *before* anything is
allocated, and every physical input a :class:`Range`.  README's section on errors
lists them (a test checks that it lists every one defined here), so the limits a
user meets are the limits the documentation states.

A violation raises :class:`hullsim.errors.HullsimError` with one line that names
the input, the limit and why the limit is there.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

from hullsim.errors import HullsimError


@dataclass(frozen=True)
class Count:
    """An integer input with a lower and an upper limit.

    Attributes
    ----------
    name
        What is counted, as a user would say it ("stations").
    maximum
        The largest value accepted.
    why
        Why the limit is there (memory, time), quoted in the error.
    minimum
        The smallest value accepted (default 1).
    """

    name: str
    maximum: int
    why: str
    minimum: int = 1

    def check(self, value: object, what: str | None = None, where: str | None = None) -> int:
        """Return ``value`` as an int, or raise :class:`HullsimError`.

        Parameters
        ----------
        value
            The count given (an int; a float, bool or anything else is refused).
        what
            How to name the input in the message (an option such as ``--grid``, or a
            hull-file field such as ``geometry.stations``); default :attr:`name`.
        where
            The file the value came from, prefixed to the message.
        """
        label = what or self.name
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise HullsimError(f"{label} must be an integer, got {value!r}", where)
        n = int(value)
        if n < self.minimum:
            raise HullsimError(f"{label} must be at least {self.minimum}, got {n}", where)
        if n > self.maximum:
            raise HullsimError(
                f"{label} = {n:,} is above the limit of {self.maximum:,} ({self.why})", where
            )
        return n


@dataclass(frozen=True)
class Range:
    """A real input with a closed (or open) valid interval.

    Attributes
    ----------
    name
        The quantity ("water density").
    low, high
        The interval's ends (None: unbounded on that side).
    unit
        Its unit, for the message ("kg/m^3"; empty for a ratio).
    why
        Why the interval is what it is, quoted in the error.
    open_low
        The low end itself is excluded (a positive quantity: ``low = 0``).
    """

    name: str
    low: float | None
    high: float | None
    unit: str
    why: str
    open_low: bool = False

    def check(self, value: object, what: str | None = None, where: str | None = None) -> float:
        """Return ``value`` as a float, or raise :class:`HullsimError` naming it."""
        label = what or self.name
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise HullsimError(f"{label} must be a number, got {value!r}", where)
        x = float(value)
        if not math.isfinite(x):
            raise HullsimError(f"{label} must be finite, got {x}", where)
        below = self.low is not None and (x <= self.low if self.open_low else x < self.low)
        above = self.high is not None and x > self.high
        if below or above:
            raise HullsimError(
                f"{label} = {x:g}{' ' + self.unit if self.unit else ''} is outside "
                f"{self.describe()} ({self.why})",
                where,
            )
        return x

    def describe(self) -> str:
        """The interval as text, e.g. ``(0, 1e+06] m``."""
        lo = "-inf" if self.low is None else f"{self.low:g}"
        hi = "inf" if self.high is None else f"{self.high:g}"
        left = "(" if (self.low is None or self.open_low) else "["
        right = ")" if self.high is None else "]"
        return f"{left}{lo}, {hi}{right}{' ' + self.unit if self.unit else ''}"


def defined() -> list[Count | Range]:
    """Every limit defined in this module (for README's table and its test)."""
    return [v for v in globals().values() if isinstance(v, (Count, Range))]


# ------------------------------------------------------------------ hull files and meshes

#: Stations along the length (hull files, ``--stations``, meshes).
STATIONS = Count(
    "stations",
    5000,
    "each station is clipped four times per time step; 160 stations already reach 0.04 % of "
    "GZmax on DTMB 5415",
)

# ------------------------------------------------------------------ mesh files

#: Size of a mesh file, and of what a compressed one decompresses to.
MESH_BYTES = Count(
    "mesh file size (bytes)",
    256 * 2**20,
    "a mesh is read whole into memory: 256 MiB is a binary STL of 5 million triangles or "
    "an ASCII STL of about a million",
    minimum=0,
)

#: Triangles of a mesh (after its polygons are split into triangles).
MESH_TRIANGLES = Count(
    "mesh triangles",
    2_000_000,
    "trimesh joins and slices a mesh at about 1 kB a triangle; 10^5 triangles already "
    "describe a hull far more finely than any station spacing",
    minimum=0,
)

#: Vertices a mesh file may announce (a PLY or OFF header).
MESH_VERTICES = Count(
    "mesh vertices",
    6_000_000,
    "three for each of the most triangles a mesh may have",
    minimum=0,
)

#: The largest extent of a mesh's bounding box, in metres after --scale.
MESH_SIZE = Range(
    "mesh size (largest extent after --scale)",
    0.01,
    1e5,
    "m",
    "trimesh merges vertices closer than 1e-8 m (trimesh.tol.merge, an absolute "
    "tolerance) when it joins the triangles and slices the hull: a hull of at least "
    "10^6 times that keeps its triangles' edges far above it; above 100 km no floating "
    "hull exists (a mesh in millimetres needs --scale 0.001)",
)

#: Above this size (m) a mesh is larger than any ship: a warning suggests millimetres.
MESH_SIZE_SUSPECT = 2000.0

#: How far from the hull's origin a mesh's vertices may lie, in metres after --scale.
MESH_COORDINATE = Range(
    "mesh coordinate (after --scale and the baseline)",
    -1e6,
    1e6,
    "m",
    "at 10^6 m a double's resolution is 1e-10 m, still 100 times finer than trimesh's "
    "1e-8 m merge tolerance; a mesh far from its origin loses its small triangles",
)

#: The factor a mesh's coordinates are multiplied by (``--scale``, ``geometry.scale``).
MESH_SCALE = Range(
    "mesh scale",
    1e-6,
    1e6,
    "",
    "a units factor (0.001 for a mesh in millimetres) or a model scale (24.824 for a "
    "1:24.824 model); the scaled hull must also lie within the mesh size range",
)

#: A height in a mesh's own coordinates (``--baseline-z``, ``--waterline-z``).
MESH_LEVEL = Range(
    "mesh height",
    None,
    None,
    "mesh units",
    "any finite height along the hull's up axis; a waterline must also lie within the "
    "mesh's own height",
)

# ------------------------------------------------------------------ command line and studies

# ------------------------------------------------------------------ hydrostatics
