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

#: Starts per side of a safe basin (basin, integrity, capsize-diagram ``--grid``).
GRID = Count(
    "starts per side",
    1000,
    "memory: a basin of grid^2 starts holds ~100 bytes a start and the attractor search up "
    "to a few kB a safe start, so 1000^2 starts already take a few GB",
    minimum=2,
)
#: Starts per side of a basin of the coupled model (``basin HULL --model coupled``).
COUPLED_GRID = Count(
    "starts per side of a coupled-model basin",
    101,
    "time: each start is one integration of the coupled model (~0.1 s), so 101^2 starts "
    "take several minutes on two cores",
    minimum=2,
)
#: Forcing cycles a safe start survives (``--cycles``, capsize-diagram ``--pulse-cycles``).
CYCLES = Count(
    "forcing cycles",
    10_000,
    "time: each start is integrated for cycles x steps RK4 steps; the safe basin has "
    "settled long before 10,000 cycles",
)
#: RK4 steps per forcing cycle of the basin kernel (``--steps`` of the basin commands).
STEPS = Count(
    "RK4 steps per forcing cycle",
    10_000,
    "time: the default 100 steps a cycle already resolve the roll (85 steps a natural "
    "period); past 10,000 only the time grows",
    minimum=4,
)
#: RK4 steps per period of the orbit analyses (bifurcation, bifurcation-diagram, mathieu).
ORBIT_STEPS = Count(
    "RK4 steps per period",
    10_000,
    "20 is the fewest the orbit analyses are run at (their tests use 100 to 400); past "
    "10,000 the RK4 error of a step is below rounding and only the time grows",
    minimum=20,
)
#: The least RK4 steps per natural period of the (stiffened) equation: ``steps omega /
#: sqrt(1 + |G|)`` (the natural period is 2 pi in the canonical time).
STEPS_PER_NATURAL_PERIOD = Range(
    "RK4 steps per natural period (steps x omega / sqrt(1 + |G|))",
    8.0,
    None,
    "",
    "below 8 steps a natural period RK4 damps over 1 % of the amplitude a period by "
    "itself (at 4 steps as much as beta = 0.1 does) and the verdicts become the "
    "integrator's, not the equation's",
)
#: RK4 start-steps of one basin: starts x cycles x steps per cycle.
BASIN_WORK = Count(
    "RK4 start-steps of a basin (starts x cycles x steps per cycle)",
    10**11,
    "time: the kernel does ~1e8 start-steps a second a core, so 1e11 is a quarter of an "
    "hour on two cores (the default basin is 6.4e7)",
)
#: Period-doubling flips located (``bifurcation --cascade``).
CASCADE = Count(
    "period-doubling flips",
    10,
    "each flip doubles the period integrated (the 10th is of period 512) and they close "
    "up by the Feigenbaum ratio 4.67 each, the 10th within 1e-6 of the first interval "
    "from the 9th",
    minimum=0,
)
#: Periods an attractor must survive in the crisis search (``--crisis-cycles``).
CRISIS_CYCLES = Count(
    "periods of the crisis test",
    100_000,
    "time: the crisis search runs them at each of up to thousands of F values",
    minimum=0,
)
#: RK4 steps of one attractor test of the crisis search: crisis cycles x steps.
CRISIS_WORK = Count(
    "RK4 steps of one crisis test (crisis cycles x steps per period)",
    10**8,
    "time: the crisis search repeats the test at each F it steps through (up to 20,000), "
    "about a second each at 1e8 steps",
    minimum=0,
)
#: Rays of the (F, G) diagram (``bifurcation-diagram --rays``).
RAYS = Count(
    "rays",
    1000,
    "time: each ray is a continuation, a jump and a crisis search of several seconds; "
    "1000 rays are already 0.18 degree apart",
    minimum=2,
)
#: Periods of one quasi-static sweep of F (``bifurcation``: --F-max / --ramp-rate).
RAMP_PERIODS = Count(
    "periods of a quasi-static sweep (F-max / ramp-rate)",
    10_000_000,
    "memory and time: one stroboscopic point (16 bytes) and one period of RK4 per period "
    "swept; the default sweep is 50,000 periods",
)
#: Cells of the Ince-Strutt chart (``mathieu --chart-omega`` x ``--chart-G``).
CHART_CELLS = Count(
    "cells of the Ince-Strutt chart (omegas x Gs)",
    1_000_000,
    "time: each cell is one monodromy matrix of up to 200 RK4 steps; the default chart "
    "is 60,000 cells",
)
#: Values of one START:STOP:STEP range on the command line.
RANGE_VALUES = Count(
    "values of a START:STOP:STEP range",
    100_000,
    "each value is at least one computation (a GZ angle, a basin); 100,000 is past "
    "anything a plot can show",
)
#: Points of one Dask sweep (integrity: the F values + 1; capsize-diagram: periods x
#: (heights + 1)).
SWEEP_POINTS = Count(
    "points of a sweep",
    10_000,
    "each point is a basin (seconds to minutes), a Dask task and a file in --out",
)
#: Local Dask worker processes (``--workers``).
WORKERS = Count(
    "worker processes",
    64,
    "memory: each worker is a Python process holding numba's kernels and the hull "
    "(~0.3 GB), so 64 of them already need ~20 GB",
)

#: Damping coefficient beta of the canonical equation (damping ratio beta / 2).
BETA = Range(
    "damping coefficient beta",
    0.0,
    4.0,
    "",
    "beta = 2 is critical damping; past twice that no forcing of the paper's size moves "
    "the roll and the RK4 step would have to shrink as 1 / beta",
)
#: Frequency ratio omega of the canonical equation (wave / natural roll frequency, eq. 33).
OMEGA = Range(
    "frequency ratio omega",
    0.05,
    10.0,
    "",
    "the roll resonances lie near omega = 1 and 2; below 0.05 a cycle spans 20 natural "
    "periods, above 10 the Melnikov integrals (~omega^2 exp(-pi omega)) reach their "
    "quadrature's absolute tolerance 1e-14",
)
#: Direct forcing F of the canonical equation (eq. 34).
FORCING_F = Range(
    "direct forcing F",
    -10.0,
    10.0,
    "",
    "the paper's F are below 0.2 and the Melnikov threshold at beta = 4 is 2.5; past 10 "
    "every start escapes within the first cycle",
)
#: Largest F followed by the orbit analyses (``--F-max``).
F_MAX = Range(
    "largest F followed",
    0.0,
    10.0,
    "",
    "the main-sequence bifurcations lie below the Melnikov threshold's scale (2.5 at "
    "beta = 4); the crisis search steps F by 5e-4 up to it",
    open_low=True,
)
#: Increase of F per period of the quasi-static sweeps (``bifurcation --ramp-rate``).
RAMP_RATE = Range(
    "ramp rate (increase of F per period)",
    1e-9,
    1.0,
    "",
    "a sweep is quasi-static only while F changes little in a period (the default is "
    "1e-5); past 1 it is a jump, below 1e-9 even F-max 0.01 takes ten million periods",
)
#: Parametric forcing G of the canonical equation (eq. 35).
FORCING_G = Range(
    "parametric forcing G",
    -100.0,
    100.0,
    "",
    "|G| > 1 already reverses the restoring every cycle; past 100 the stiffened natural "
    "period is under a tenth of the canonical one and the forcing dwarfs the well",
)
#: Largest |G| searched for the Mathieu critical G (``mathieu --G-max``).
G_MAX = Range(
    "largest |G| searched",
    0.0,
    100.0,
    "",
    "the parametric forcing's valid range (|G| <= 100)",
    open_low=True,
)
#: Slope alpha of a control ray G = alpha F.
RAY_SLOPE = Range(
    "ray slope alpha",
    -1000.0,
    1000.0,
    "",
    "past |alpha| = 1000 the ray is the G axis to 0.06 degrees: use ALPHA = inf "
    "(melnikov) or `hullsim mathieu`",
)
#: A phase or direction in degrees (``--psi``, ``--phase``, ``--heading``).
ANGLE = Range(
    "angle",
    -360.0,
    360.0,
    "deg",
    "a phase or direction is periodic in 360 degrees: one turn either way holds every value",
)
#: Escape threshold on x of the canonical equation (``--escape``).
ESCAPE = Range(
    "escape threshold on x",
    1.0,
    100.0,
    "",
    "past the hilltop x = 1 every trajectory runs away; a threshold past 100 only delays "
    "the verdict",
    open_low=True,
)
#: Corners of a window of starts in the canonical x and x' (``--window``, mapped).
WINDOW = Range(
    "window of starts (canonical x, x')",
    -100.0,
    100.0,
    "",
    "the well is of size 1 and depth 1/6 in x, x': a start past 100 has 30,000 times the "
    "well's energy and escapes in the first cycle",
)
#: Least width of a window of starts in canonical x and x'.
WINDOW_WIDTH = Range(
    "width of the window of starts (canonical x, x')",
    1e-6,
    None,
    "",
    "a narrower window has cells of ~1e-9 (grid 1000), where the distances that the "
    "integrity measures (IF, LIM) are made of lose their digits to rounding against "
    "coordinates of order 1",
)


# ------------------------------------------------------------------ hydrostatics
