"""Golden outputs: the numbers of every command stay what they were before a refactor.

Each case is one command line; its ``--json`` output (and, for ``simulate``, every 25th
row of its ``--csv`` time series) was recorded once in ``tests/golden/<case>.json``, before
the redesign of issue 11 moved any code.  A later run must give every recorded number to
1e-12 relative (absolute 1e-12 for numbers that are zero to rounding), every string and
flag the same, and lists of the same length.  The CSV holds 10 significant digits, so its
rows are compared to that precision (1e-9 relative, 1e-9 absolute): a change of 1e-13 may
flip the last printed digit.  Keys added to an output since the recording
are allowed; keys removed are not.  The provenance (``hullsim_version``, ``inputs``) is not
compared: it records options, not results.

A number that moves must be explained in the commit that moves it, and the recording
refreshed there: ``HULLSIM_GOLDEN_WRITE=1 python -m pytest tests/test_golden.py``.
"""

from __future__ import annotations

import csv
import json
import math
import os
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
    # gz and hydrostatics are at free trim by default since issue 13; the recordings are
    # of the fixed-trim (level) balance, which --trim fixed keeps bit for bit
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


def _compare(old, new, path: str = "", rel: float = REL, abs_: float = ABS) -> list[str]:
    """Differences between the recorded value ``old`` and the new ``new``."""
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
                diffs += _compare(v, new[k], f"{path}/{k}", CSV_REL, CSV_ABS)
            else:
                diffs += _compare(v, new[k], f"{path}/{k}", rel, abs_)
        return diffs
    if isinstance(old, list):
        if not isinstance(new, list) or len(new) != len(old):
            return [f"{path}: length {len(old)} -> {len(new) if isinstance(new, list) else new}"]
        return [
            d
            for i, (a, b) in enumerate(zip(old, new))
            for d in _compare(a, b, f"{path}[{i}]", rel, abs_)
        ]
    if isinstance(old, bool) or not isinstance(old, (int, float)):
        return [] if old == new else [f"{path}: {old!r} -> {new!r}"]
    if isinstance(new, bool) or not isinstance(new, (int, float)):
        return [f"{path}: {old!r} -> {new!r}"]
    if math.isnan(old) and math.isnan(new):
        return []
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
    diffs = _compare(json.loads(path.read_text()), result)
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
