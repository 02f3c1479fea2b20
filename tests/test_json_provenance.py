"""Every command's JSON carries hullsim_version and the inputs used, at the top level;
a study's --rrd logs its picture into a recording that the rerun CLI verifies."""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import pytest

from hullsim import __version__
from hullsim.ui.cli import main

COMMANDS = {
    "hulls": ["hulls"],
    "hydrostatics": ["hydrostatics", "vee"],
    "gz": ["gz", "vee", "--angles", "0:30:10"],
    "simulate": [
        "simulate",
        "box-2to1",
        "--stations",
        "2",
        "--wave-height",
        "1",
        "--wave-period",
        "8",
        "--duration",
        "4",
    ],
    "basin": ["basin", "--eq", "36", "--F", "0.05", "--G", "0.25", "--grid", "21", "--cycles", "2"],
    "melnikov": ["melnikov", "--eq", "46", "--ray", "-5"],
    "mathieu": ["mathieu"],
}


@pytest.mark.parametrize("name", list(COMMANDS))
def test_json_has_version_and_inputs(name, capsys):
    assert main([*COMMANDS[name], "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["hullsim_version"] == __version__
    assert out["inputs"]["command"] == name
    assert "provenance" not in out


def test_study_recording(tmp_path, capsys):
    from rerun.chunk import RrdReader

    rrd = tmp_path / "basin.rrd"
    assert main([*COMMANDS["basin"], "--rrd", str(rrd)]) == 0
    ents = {ch.entity_path for ch in RrdReader(str(rrd)).stream()}
    assert {"/basin/image/safe_basin", "/basin/figure/figure"} <= ents
    assert not list(tmp_path.glob(".basin.rrd.*"))
    exe = shutil.which("rerun")
    out = subprocess.run(
        [exe, "rrd", "verify", str(rrd)],
        capture_output=True,
        text=True,
        env=dict(os.environ, CI="true"),
        timeout=120,
    )
    assert out.returncode == 0, out.stderr
