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

# ------------------------------------------------------------------ motion and waves

#: Time steps of one run of simulate or validate (duration / dt).
STEPS = Count(
    "time steps",
    1_000_000,
    "every step of every model is kept in memory, about 0.4 kB a step for the three models "
    "and 1.5 kB with --csv: some 1.5 GB at this limit",
)

#: Time steps times stations of one coupled-model run.
COUPLED_WORK = Count(
    "coupled-model station-steps",
    1_000_000_000,
    "the coupled model clips every station four times a step, some 5e5 station-steps a "
    "second on one core: this limit is about half an hour",
)

#: Section frames of a rerun recording, per model.
RECORDING_FRAMES = Count(
    "recording frames",
    200_000,
    "each frame logs the sections, the wave profile and a clip of the hull, ~1 kB and "
    "~0.2 ms a frame and model: some 0.2 GB and 40 s per model at this limit",
)

#: Points of a validate sweep (--sweep-height values times --sweep-period values).
SWEEP_POINTS = Count(
    "sweep points",
    10_000,
    "each point is a whole coupled and reduced run (seconds to minutes), kept as a Dask "
    "task, a table row and a point file",
)

#: Components of an irregular sea (hullsim.waves.irregular; the command line uses 120).
SPECTRUM_COMPONENTS = Count(
    "spectrum components",
    5_000,
    "every component is evaluated at every station four times a step; 120 already "
    "resolve the spectrum with a random frequency in each band",
)

#: Seed of an irregular sea.
SEED = Count(
    "random seed",
    2**32 - 1,
    "numpy's generators take a non-negative integer, and a 32-bit one stays exact in "
    "the JSON provenance of every reader",
    minimum=0,
)

#: Crest-to-trough height of a regular wave, Hs of a spectrum (0: calm water).
WAVE_HEIGHT = Range(
    "wave height",
    0.0,
    100.0,
    "m",
    "above the highest waves measured at sea (~30 m) by a margin; the breaking limit "
    "H/lambda <= 0.142 tanh(kd) (Miche) applies on top",
)

#: Period of a regular wave, Tp of a spectrum.
WAVE_PERIOD = Range(
    "wave period",
    0.1,
    1000.0,
    "s",
    "linear gravity waves: below 0.1 s (1.6 cm long) surface tension rules, above 1000 s "
    "(tides, tsunamis) the wave is no sea state",
)

#: Direction of travel of the waves.
WAVE_HEADING = Range("wave heading", None, None, "deg", "any direction, taken modulo 360°")

#: Phase eps of a regular wave (eta = A cos(k.r - omega t + eps)).
WAVE_PHASE = Range("wave phase", None, None, "rad", "any phase, taken modulo 2 pi")

#: Water depth (left out: deep water).
WATER_DEPTH = Range(
    "water depth",
    0.0,
    1.0e5,
    "m",
    "deeper than any ocean (11 km) by far; leave the depth out for deep water",
    open_low=True,
)

#: Water depth over the draught of the keel below the still water.
DEPTH_OVER_DRAUGHT = Range(
    "water depth over the keel's draught",
    1.0,
    None,
    "",
    "the model has no seabed: one at or above the keel would cut the hull",
    open_low=True,
)

#: Below this depth over draught (or an under-keel clearance under the wave height) a
#: warning says that shallow-water added mass and damping, and grounding, are missing.
SHALLOW_DEPTH_RATIO = 1.5

#: Ursell number H lambda^2 / d^3 above which a warning says linear theory is doubtful.
URSELL_LINEAR = 26.0

#: Peak enhancement gamma of a JONSWAP spectrum.
JONSWAP_GAMMA = Range(
    "JONSWAP peak enhancement",
    1.0,
    10.0,
    "",
    "1 is Pierson-Moskowitz, 3.3 the mean JONSWAP, DNV-RP-C205 gives 1 to 5; below 1 "
    "the peak would be a dip",
)

#: Number of regular waves in a pulse (not necessarily whole).
PULSE_CYCLES = Range(
    "pulse cycles",
    0.0,
    1.0e5,
    "cycles",
    "with at least 10 steps a wave period, no run within the step limit sees more than "
    "1e5 cycles: a longer pulse is a steady sea",
    open_low=True,
)

#: Simulated time of a run.
DURATION = Range(
    "run duration",
    0.0,
    1.0e7,
    "s",
    "116 days of simulated time; the step limit and the resolution of the fastest motion "
    "stop a run well before",
    open_low=True,
)

#: RK4 time step (and at most a tenth of the fastest period, STEPS_PER_PERIOD).
TIME_STEP = Range(
    "time step",
    0.0,
    100.0,
    "s",
    "a tenth of the longest wave period; within it the step must resolve the fastest "
    "motion of the run",
    open_low=True,
)

#: RK4 steps per period of the fastest motion: refused below the low end, warned below 20.
STEPS_PER_PERIOD = Range(
    "time steps per period of the fastest motion",
    10.0,
    None,
    "",
    "the fastest of the wave components, a pulse's ramps, the roll and heave natural "
    "periods (with added mass) and the decay times of the damping: RK4 is unstable beyond "
    "2.8 rad a step and "
    "loses 0.4 % of amplitude a period at 10 steps; fewer than 20 steps give a warning",
)

#: Below this many steps per period of the fastest motion a warning is given.
STEPS_PER_PERIOD_WARN = 20.0

#: Initial relative roll of a run.
INITIAL_ROLL = Range(
    "initial roll",
    -180.0,
    180.0,
    "deg",
    "a roll angle; a start past the capsize angle is refused as well",
)

#: User capsize angle on the relative roll.
CAPSIZE_ANGLE = Range(
    "capsize angle",
    0.0,
    180.0,
    "deg",
    "a relative roll on either side, at most upside down",
    open_low=True,
)

#: Initial heave of G above its static balance.
INITIAL_HEAVE = Range(
    "initial heave",
    None,
    None,
    "m",
    "any finite offset less than the hull's size (the farthest vertex from G), beyond "
    "which the hull starts wholly dry or wholly submerged",
)

#: Section frames per simulated second of a recording.
RECORDING_FPS = Range(
    "recording frame rate",
    0.0,
    None,
    "frames/s",
    "at most one frame a step is drawn; the frame limit bounds the total",
    open_low=True,
)
