"""Typed results that have no module of their own, and the helpers that make results JSON-ready.

Every study of hullsim returns a result object with a ``to_json()`` method giving a plain
dict (numbers, strings, lists; keys named after what they are, with their units), which
is what the command line prints with ``--json``.  The studies' own result types sit beside
them (:mod:`hullsim.dynamics.bifurcation`, :mod:`hullsim.dynamics.basin_study`, ...); here
are the GZ report of ``hullsim gz`` and the sweep results of the Dask studies.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any


def json_number(value: float | None) -> float | None:
    """``value`` as a JSON number, or ``None`` (JSON null) where it is not finite.

    For results where a non-finite value has a meaning (no threshold on this ray, no
    attractor to normalise by); the JSON writer refuses non-finite numbers anywhere else.
    """
    if value is None:
        return None
    v = float(value)
    return v if math.isfinite(v) else None


def json_rows(rows: Any) -> list:
    """Rows of a 2-d array as lists, a row holding a non-finite value as ``None``."""
    import numpy as np

    a = np.asarray(rows, dtype=float)
    return [r.tolist() if np.all(np.isfinite(r)) else None for r in a]


def equation_json(beta: float, omega: float, psi: float, equation: str | None = None) -> dict:
    """The block naming the canonical equation in a study's JSON.

    Parameters
    ----------
    beta, omega, psi
        Damping, frequency ratio and parametric phase (radians) of eq. (45).
    equation
        Its name, ``"36"``, ``"46"`` or ``"45"``; by default ``"36"`` for psi = 0,
        ``"46"`` for psi = 270° and ``"45"`` otherwise.

    Returns
    -------
    dict
        ``equation``, ``psi_deg``, ``beta``, ``omega``.
    """
    if equation is None:
        from hullsim.models.canonical import EQ_PSI

        equation = next((k for k, v in EQ_PSI.items() if v == psi), "45")
    return {"equation": equation, "psi_deg": math.degrees(psi), "beta": beta, "omega": omega}


@dataclass(frozen=True)
class SweepResult:
    """The result of a resumable Dask sweep (:func:`hullsim.sweep.run_sweep`).

    It unpacks as ``values, stats = integrity_diagram(...)``, as the studies returned
    before they had a result type.

    Attributes
    ----------
    values
        The study's results, plain JSON (see the study's docstring for the keys).
    stats
        :class:`hullsim.sweep.SweepStats`: which points this call computed and which it
        reused from ``out_dir``.
    out_dir
        The sweep's folder (None: nothing kept).
    """

    values: dict
    stats: Any
    out_dir: str | None = None

    def __iter__(self) -> Iterator[Any]:
        return iter((self.values, self.stats))

    def to_json(self) -> dict:
        """The values with a ``sweep`` block: points ``computed``, ``reused``, and ``out``."""
        return {
            **self.values,
            "sweep": {
                "computed": len(self.stats.computed),
                "reused": len(self.stats.reused),
                "out": self.out_dir,
            },
        }


@dataclass(frozen=True)
class GZReport:
    """What ``hullsim gz`` reports (:func:`hullsim.stability.gz_report`), as a result.

    Attributes
    ----------
    data
        The JSON-ready report: the upright particulars, the still-water GZ curve (eqs
        10-12, heave of eq. 29) at free or fixed trim with its figures, and with a wave
        the curve (or family and envelope) in that wave.
    """

    data: dict

    @property
    def gm_m(self) -> float:
        """Upright metacentric height GM, m."""
        return self.data["gm_m"]

    def to_json(self) -> dict:
        """The report, as ``hullsim gz --json`` prints it without its provenance."""
        return dict(self.data)


def gz_report(hull: Any, angles_deg: list[float], **options: Any) -> GZReport:
    """The GZ curve of ``hull`` at ``angles_deg`` with its particulars (eqs 10-12, 29).

    Parameters
    ----------
    hull
        The hull (:func:`hullsim.load_hull`).
    angles_deg
        Heel angles, degrees (any range, past the vanishing angle and beyond 90°).
    **options
        ``trim`` (``"free"``, the default, or ``"fixed"``) and a wave
        (``wave_height``, ``wave_length`` or ``wave_period``, ``heading_deg``,
        ``depth``, ``crest_at`` or ``phases``, ``pressure``): see
        :func:`hullsim.stability.gz_report`.

    Returns
    -------
    GZReport
    """
    from hullsim.stability import gz_report as report

    return GZReport(report(hull, angles_deg, **options))
