"""tools/house_counts.py prints every count by which the package's shape is measured."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: each count's label, as the script prints it before ``: <number>``
LABELS = [
    "modules over 800 lines",
    "functions with >= 10 parameters",
    "functions with >= 13 parameters",
    "names= parameters",
    "check_hull( call sites",
    "function-level imports within the package",
    "README lines",
]


def test_the_counts_script_prints_every_count():
    """Run as a reviewer runs it; each label once, with a whole number (the values are
    what the script is for, not what this test checks)."""
    proc = subprocess.run(
        [sys.executable, "tools/house_counts.py"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    top = [ln for ln in proc.stdout.splitlines() if not ln.startswith(" ")]
    assert [ln.split(":")[0] for ln in top] == LABELS
    for ln in top:
        assert re.fullmatch(r"[^:]+: \d+( of \d+ \(\d+ kernel entry points, \d+ outside\))?", ln)
