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

# ------------------------------------------------------------------ command line and studies

# ------------------------------------------------------------------ hydrostatics

#: A heel angle (``hydrostatics --heel``, ``gz --angles``).
HEEL = Range(
    "heel angle",
    -360.0,
    360.0,
    "deg",
    "a heel repeats every full turn; give the equivalent angle within one",
)
