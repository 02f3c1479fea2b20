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
    """The static-balance GZ curve of a hull with its upright particulars (``hullsim gz``).

    Attributes
    ----------
    angles_deg
        Heel angles, deg.
    curve
        :class:`hullsim.hydrostatics.GZCurve` at those angles (eqs 10-12, heave of eq. 29).
    upright
        :func:`hullsim.hydrostatics.particulars` upright, without its heel block.
    """

    angles_deg: list[float]
    curve: Any
    upright: dict

    @property
    def gm_m(self) -> float:
        """Upright metacentric height GM, m."""
        return self.upright["gm_m"]

    def to_json(self) -> dict:
        """The particulars, the curve (``gz_m``, ``heave_m``) and its summary in degrees."""
        s = self.curve.summary
        avs = s.angle_of_vanishing_stability
        return {
            **self.upright,
            "angles_deg": self.angles_deg,
            "gz_m": self.curve.gz.tolist(),
            "heave_m": self.curve.heave.tolist(),
            "max_gz_m": s.max_gz,
            "angle_of_max_gz_deg": math.degrees(s.angle_of_max_gz),
            "equilibrium_angle_deg": math.degrees(s.equilibrium_angle),
            "angle_of_vanishing_stability_deg": None if math.isnan(avs) else math.degrees(avs),
            "area_0_30_mrad": s.area_0_30,
            "area_0_40_mrad": s.area_0_40,
        }


def gz_report(hull: Any, angles_deg: list[float]) -> GZReport:
    """The GZ curve of ``hull`` at ``angles_deg`` with its particulars (eqs 10-12, 29).

    Parameters
    ----------
    hull
        The hull (:func:`hullsim.load_hull`).
    angles_deg
        Heel angles, degrees (any range, past the vanishing angle and beyond 90°).

    Returns
    -------
    GZReport
    """
    import numpy as np

    from hullsim.hydrostatics import gz_curve, particulars

    curve = gz_curve(hull, np.radians(angles_deg))
    upright = {
        k: v for k, v in particulars(hull).items() if k not in ("heel_deg", "ge_m_s2", "at_heel")
    }
    return GZReport(list(angles_deg), curve, upright)
