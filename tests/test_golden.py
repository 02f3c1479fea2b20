"""Golden outputs: the numbers of every command stay what they were before a refactor.

Each case is one command line; its ``--json`` output (and, for ``simulate``, every 25th
row of its ``--csv`` time series) was recorded in ``tests/golden/<case>.json``.  A later
run must give every recorded number to the precision the project claims for it, every
string and flag the same, and lists of the
same length.  That precision is 1e-12 relative (absolute 1e-12 for numbers that are zero
to rounding) wherever the number comes from a fixed sequence of operations without
chaotic amplification (hydrostatics, GZ, fixed-step runs of a few periods, Newton's
periodic orbits, the basins' counts of starts on a grid): there another machine's rounding
(its BLAS, libm, vector units) moves the last digits only.  Numbers that end a chaotic
transient (the crisis E, where a quasi-static sweep escapes) carry far less, and
:data:`TOLERANCES` names each with its precision and why: where the study reports an
uncertainty for the number, the recorded uncertainty is the tolerance.  The CSV holds 10
significant digits, so its rows are compared to that precision (1e-9 relative, 1e-9
absolute): a change of 1e-13 may flip the last printed digit.  Keys added to an output
since the recording are allowed; keys removed are not.  The provenance
(``hullsim_version``, ``inputs``) is not compared: it records options, not results.

A golden number that moves on another machine beyond its stated precision is a bug in that
precision (in the study's uncertainty, or in this table), not a reason to re-record.

A number that moves must be explained in the commit that moves it, and the recording
refreshed there: ``HULLSIM_GOLDEN_WRITE=1 python -m pytest tests/test_golden.py``.
"""

from __future__ import annotations

import csv
import fnmatch
import json
import math
import os
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from hullsim.ui.cli import main

GOLDEN = Path(__file__).resolve().parent / "golden"
WRITE = os.environ.get("HULLSIM_GOLDEN_WRITE") == "1"
REL, ABS = 1e-12, 1e-12
CSV_REL, CSV_ABS = 1e-9, 1e-9
SKIP = {"hullsim_version", "inputs"}
CSV_STRIDE = 25

#: case name -> command line (without --json, which is added).
CASES: dict[str, list[str]] = {
    # gz and hydrostatics are at free trim by default; these recordings are of the
    # fixed-trim (level) balance, which --trim fixed keeps bit for bit
    "hydrostatics-trawler-heel20": ["hydrostatics", "trawler", "--heel", "20", "--trim", "fixed"],
    "hydrostatics-box-tcg": [
        "hydrostatics", "box-2to1", "--tcg", "0.3", "--heel", "10", "--trim", "fixed",
    ],
    "gz-wigley": ["gz", "wigley", "--angles", "0:90:5", "--trim", "fixed"],
    "gz-box-biased": ["gz", "box-2to1", "--tcg=-0.3", "--angles", "0:60:10", "--trim", "fixed"],
    "gz-trawler": ["gz", "trawler", "--angles", "0:80:10", "--trim", "fixed"],
    "simulate-box-beam": [
        "simulate", "box-2to1", "--stations", "4", "--wave-height", "1.5",
        "--wave-period", "10", "--duration", "60", "--dt", "0.05",
    ],
    "simulate-trawler-oblique": [
        "simulate", "trawler", "--wave-height", "1", "--wave-period", "6",
        "--heading", "240", "--duration", "36", "--dt", "0.04",
    ],
    "simulate-wigley-pulse": [
        "simulate", "wigley", "--stations", "20", "--wave-height", "2", "--wave-period", "9",
        "--pulse-cycles", "3", "--duration", "45", "--dt", "0.05",
    ],
    "validate-box": [
        "validate", "box-2to1", "--stations", "4", "--wave-height", "1.5",
        "--wave-period", "11", "--duration", "88", "--dt", "0.05",
    ],
    "basin-36": ["basin", "--eq", "36", "--F", "0.06", "--G", "0.3", "--grid", "41"],
    "basin-trawler": [
        "basin", "trawler", "--tcg", "0.05", "--wave-height", "2", "--wave-period", "6",
        "--grid", "31",
    ],
    "integrity-ray5": [
        "integrity", "--eq", "36", "--ray", "5", "--F", "0.05:0.07:0.01", "--grid", "31",
    ],
    "bifurcation-ray0": ["bifurcation", "--eq", "36", "--ray", "0", "--cascade", "2"],
    "bifurcation-ray5": ["bifurcation", "--eq", "36", "--ray", "5", "--cascade", "2"],
    "bifurcation-ray-5": ["bifurcation", "--eq", "36", "--ray=-5", "--cascade", "2"],
    "melnikov-46": ["melnikov", "--eq", "46", "--ray", "5"],
    "mathieu": ["mathieu"],
    "capsize-diagram-box": [
        "capsize-diagram", "box-2to1", "--tcg=-0.1", "--stations", "4", "--grid", "15",
        "--periods", "10:12:1", "--heights", "2:8:2", "--pulse-cycles", "4",
    ],
}  # fmt: skip


@dataclass(frozen=True)
class Tolerance:
    """The precision of the numbers at the key paths matching ``keys`` (a regular
    expression on ``/key/sub[i]`` paths) in the cases matching ``cases`` (a glob).

    ``uncertainty`` names the recorded key (a path without indices) whose value, times
    ``factor``, is the absolute tolerance (at least 1e-12): the study's own report of its
    precision.
    Without it, ``rel`` is a relative tolerance.  ``reason`` says why.
    """

    cases: str
    keys: str
    reason: str
    uncertainty: str | None = None
    factor: float = 1.0
    rel: float | None = None

    def tol(self, recorded: dict) -> tuple[float, float]:
        """``(rel, abs)`` for math.isclose, from the recording."""
        if self.uncertainty is None:
            assert self.rel is not None
            return self.rel, ABS
        u: object = recorded
        for part in self.uncertainty.split("/"):
            assert isinstance(u, dict), self.uncertainty
            u = u[part]
        assert isinstance(u, float) and u >= 0, f"{self.uncertainty} = {u!r}"
        return 0.0, max(self.factor * u, ABS)  # u = 0: G on G = 0, exactly 0


_CRISIS = (
    "the crisis E ends a chaotic transient (still bounded after 1000 periods?): another "
    "machine's rounding moves one bisection by 1e-5 (the two machines' brackets of ray0 "
    "did not overlap); the study reports its uncertainty from 16 bisections from "
    "different points of the attractor, and the median of every emulated machine lay "
    "within every other's"
)
_SPREAD = (
    "an uncertainty from the spread of 16 members is itself known to about a factor of "
    "two (1.1e-5 to 2.3e-5 for the crisis on G = 0 over twelve emulated machines): within "
    "a factor of three"
)
_RAMP = (
    "where a sweep escapes ends a chaotic transient past E: an ulp of the forcing moves it "
    "by hundreds of periods (1e-3 in F on G = 0); the study reports its uncertainty from "
    "16 members with the forcing moved by ulps"
)

#: The numbers that carry less than 1e-12, with their precision and why.  Not in it, and
#: so at 1e-12: the basins' fractions, integrity, IF, LIM, attractors and critical heights
#: (basin-*, integrity-ray5, capsize-diagram-box): each start's verdict comes from a short
#: fixed-step run, and with F (basin-36, integrity-ray5) or H (basin-trawler,
#: capsize-diagram-box) moved by one ulp no number of these cases moved beyond 1e-12; the
#: jumps' outcomes and the sweeps' first jumps (the forcing moved by up to 7 ulps for the
#: jump from A on G = -5F, 15 for the sweeps, changed none); the bifurcations A, B, C and
#: the cascade (Newton, Brent).
TOLERANCES: list[Tolerance] = [
    Tolerance("bifurcation-*", r"/(E|crisis_F)", _CRISIS, "crisis_F_uncertainty"),
    Tolerance("bifurcation-*", r"/crisis_G", _CRISIS, "crisis_G_uncertainty"),
    Tolerance(
        "bifurcation-*",
        r"/crisis_bracket_F\[\d\]",
        "E +- its uncertainty: E moves by under the uncertainty, and the uncertainty by up "
        "to twice itself (" + _SPREAD + ")",
        "crisis_F_uncertainty",
        factor=3.0,
    ),
    Tolerance("bifurcation-*", r"/crisis_[FG]_uncertainty", _SPREAD, rel=2.0 / 3.0),
    Tolerance("bifurcation-*", r"/ramp/up_escape_F", _RAMP, "ramp/up_escape_F_uncertainty"),
    Tolerance("bifurcation-*", r"/ramp/down_escape_F", _RAMP, "ramp/down_escape_F_uncertainty"),
    Tolerance("bifurcation-*", r"/ramp/(up|down)_escape_F_uncertainty", _SPREAD, rel=2.0 / 3.0),
]


def _tolerance_of(case: str, recorded: dict) -> Callable[[str], tuple[float, float]]:
    """The ``(rel, abs)`` tolerance of each key path of ``case``'s recording."""
    rules = [t for t in TOLERANCES if fnmatch.fnmatchcase(case, t.cases)]

    def tol(path: str) -> tuple[float, float]:
        for t in rules:
            if re.fullmatch(t.keys, path):
                return t.tol(recorded)
        return REL, ABS

    return tol


def _run(capsys, tmp_path: Path, argv: list[str]) -> dict:
    extra = []
    csv_path = tmp_path / "series.csv"
    if argv[0] == "simulate":
        extra = ["--csv", str(csv_path)]
    capsys.readouterr()
    code = main([*argv, *extra, "--json"])
    out = capsys.readouterr().out
    assert code == 0, out
    result = json.loads(out)
    if extra:
        with open(csv_path, newline="") as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))
        result["csv_every_25th_row"] = [rows[0]] + [
            [float(v) if v not in ("", "nan") else None for v in row] for row in rows[1::CSV_STRIDE]
        ]
    return {k: v for k, v in result.items() if k not in SKIP}


def _compare(
    old,
    new,
    path: str = "",
    tol: Callable[[str], tuple[float, float]] | None = None,
) -> list[str]:
    """Differences between the recorded value ``old`` and the new ``new``; ``tol`` gives
    the ``(rel, abs)`` tolerance of a number at a key path (default 1e-12, 1e-12)."""
    tol = tol or (lambda p: (REL, ABS))
    if isinstance(old, dict):
        if not isinstance(new, dict):
            return [f"{path}: was a mapping, now {type(new).__name__}"]
        diffs = []
        for k, v in old.items():
            if k in SKIP:
                continue
            if k not in new:
                diffs.append(f"{path}/{k}: missing")
            elif k.startswith("csv_"):
                diffs += _compare(v, new[k], f"{path}/{k}", lambda p: (CSV_REL, CSV_ABS))
            else:
                diffs += _compare(v, new[k], f"{path}/{k}", tol)
        return diffs
    if isinstance(old, list):
        if not isinstance(new, list) or len(new) != len(old):
            return [f"{path}: length {len(old)} -> {len(new) if isinstance(new, list) else new}"]
        return [
            d for i, (a, b) in enumerate(zip(old, new)) for d in _compare(a, b, f"{path}[{i}]", tol)
        ]
    if isinstance(old, bool) or not isinstance(old, (int, float)):
        return [] if old == new else [f"{path}: {old!r} -> {new!r}"]
    if isinstance(new, bool) or not isinstance(new, (int, float)):
        return [f"{path}: {old!r} -> {new!r}"]
    if math.isnan(old) and math.isnan(new):
        return []
    rel, abs_ = tol(path)
    if math.isclose(old, new, rel_tol=rel, abs_tol=abs_):
        return []
    return [f"{path}: {old!r} -> {new!r} (rel {abs(new - old) / max(abs(old), 1e-300):.2e})"]


@pytest.mark.slow
@pytest.mark.parametrize("case", list(CASES))
def test_golden_output(case, capsys, tmp_path):
    result = _run(capsys, tmp_path, CASES[case])
    path = GOLDEN / f"{case}.json"
    if WRITE:
        GOLDEN.mkdir(exist_ok=True)
        path.write_text(json.dumps(result, indent=1, allow_nan=True) + "\n")
        pytest.skip(f"recorded {path.name}")
    assert path.is_file(), f"no recording {path}: run with HULLSIM_GOLDEN_WRITE=1"
    recorded = json.loads(path.read_text())
    diffs = _compare(recorded, result, tol=_tolerance_of(case, recorded))
    assert not diffs, f"{len(diffs)} numbers moved:\n" + "\n".join(diffs[:40])


def test_comparison_catches_what_it_should():
    """The comparison itself: a moved number, a missing key, a length and a flag."""
    old = {"a": 1.0, "b": [1.0, 2.0], "c": {"d": True, "e": "x"}, "z": 0.0}
    assert _compare(old, old | {"new": 3}) == []
    assert _compare(old, old | {"a": 1.0 + 1e-14}) == []  # within 1e-12 relative
    assert _compare(old, old | {"z": 1e-13}) == []  # zero to rounding
    assert len(_compare(old, old | {"a": 1.0 + 1e-11})) == 1
    assert len(_compare(old, {k: v for k, v in old.items() if k != "b"})) == 1
    assert len(_compare(old, old | {"b": [1.0]})) == 1
    assert len(_compare(old, old | {"c": {"d": False, "e": "x"}})) == 1
    assert len(_compare(old, old | {"c": {"d": True, "e": "y"}})) == 1
    series = {"csv_rows": [[1.0, 2.0]]}
    assert _compare(series, {"csv_rows": [[1.0 + 1e-10, 2.0]]}) == []  # the CSV's 10 digits
    assert len(_compare(series, {"csv_rows": [[1.0 + 1e-8, 2.0]]})) == 1


def test_tolerances_are_the_studies_own_and_no_wider():
    """The per-key tolerances: a crisis E within its recorded uncertainty passes and one
    just beyond fails, the uncertainty is the recording's (not the new run's), a number
    not in the table keeps 1e-12, and every rule names an existing key of its cases."""
    rec = {
        "A": 0.0687,
        "E": 0.10903,
        "crisis_F": 0.10903,
        "crisis_F_uncertainty": 2e-5,
        "crisis_bracket_F": [0.10901, 0.10905],
        "ramp": {"up_escape_F": 0.1097, "up_escape_F_uncertainty": 8e-4},
    }
    tol = _tolerance_of("bifurcation-ray0", rec)
    assert _compare(rec, rec | {"E": 0.10903 + 1.9e-5, "crisis_F": 0.10903 - 1.9e-5}, tol=tol) == []
    assert len(_compare(rec, rec | {"E": 0.10903 + 2.1e-5}, tol=tol)) == 1
    # a new run that claims a larger uncertainty does not widen the comparison ...
    assert len(_compare(rec, rec | {"E": 0.10906, "crisis_F_uncertainty": 7e-5}, tol=tol)) == 2
    # ... and one whose uncertainty moved by more than a factor of three fails
    assert len(_compare(rec, rec | {"crisis_F_uncertainty": 7e-5}, tol=tol)) == 1
    assert _compare(rec, rec | {"crisis_F_uncertainty": 4e-5}, tol=tol) == []
    # the bracket's ends: E +- u, E moving by up to u and u by up to 2u
    assert _compare(rec, rec | {"crisis_bracket_F": [0.10901 - 5e-5, 0.10905]}, tol=tol) == []
    assert len(_compare(rec, rec | {"crisis_bracket_F": [0.10901 - 7e-5, 0.10905]}, tol=tol)) == 1
    new = rec | {"ramp": {"up_escape_F": 0.1097 + 7e-4, "up_escape_F_uncertainty": 8e-4}}
    assert _compare(rec, new, tol=tol) == []
    new = rec | {"ramp": {"up_escape_F": 0.1097 + 9e-4, "up_escape_F_uncertainty": 8e-4}}
    assert len(_compare(rec, new, tol=tol)) == 1
    # fold A is a Newton solution: 1e-12, as in any case the table does not name
    assert len(_compare(rec, rec | {"A": 0.0687 * (1 + 1e-10)}, tol=tol)) == 1
    other = _tolerance_of("basin-36", rec)
    assert len(_compare(rec, rec | {"E": 0.10903 * (1 + 1e-10)}, tol=other)) == 1
    # a rule whose uncertainty the recording lacks is an error, not a silent 1e-12
    with pytest.raises(KeyError):
        _compare({"E": 0.1}, {"E": 0.1}, tol=_tolerance_of("bifurcation-ray0", {"E": 0.1}))
    # every rule matches a key of a recording of its cases (no rule for a renamed key)
    for t in TOLERANCES:
        cases = [c for c in CASES if fnmatch.fnmatchcase(c, t.cases)]
        assert cases, t.cases
        for c in cases:
            paths = _paths(json.loads((GOLDEN / f"{c}.json").read_text()))
            assert any(re.fullmatch(t.keys, p) for p in paths), (c, t.keys)


def _paths(d, path: str = "") -> list[str]:
    """Every key path of a recording's numbers."""
    if isinstance(d, dict):
        return [p for k, v in d.items() for p in _paths(v, f"{path}/{k}")]
    if isinstance(d, list):
        return [p for i, v in enumerate(d) for p in _paths(v, f"{path}[{i}]")]
    return [path]
