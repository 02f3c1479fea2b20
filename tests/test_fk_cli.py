"""``hullsim simulate --model fk``: the options of the fk model and their errors (one line,
exit status 2), and the run through the registry."""

from __future__ import annotations

import json

import pytest

from hullsim.ui.cli import main

RUN = [
    "simulate", "box-2to1", "--stations", "2", "--wave-height", "1", "--wave-period", "8",
    "--heading", "60", "--duration", "16", "--dt", "0.1",
]  # fmt: skip


def assert_one_line(code, err, *needles):
    assert code == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert "Traceback" not in err
    for n in needles:
        assert n in lines[0], (n, lines[0])


@pytest.mark.parametrize(
    "argv, needles",
    [
        (["--fk-terms", "first,bogus"], ("--fk-terms", "'bogus' is not a pressure term")),
        (["--fk-terms", ""], ("--fk-terms", "no term")),
        (["--fk-terms", ","], ("--fk-terms", "no term")),
        (["--fk-terms", "rest,rest"], ("--fk-terms", "named twice")),
        (["--fk-terms", "all,first"], ("--fk-terms", "'all' is not a pressure term")),
        (["--fk-extension", "cubic"], ("--fk-extension 'cubic'", "wheeler or linear")),
        (["--fk-extension", ""], ("--fk-extension ''", "wheeler or linear")),
    ],
)
def test_bad_fk_options_one_line(argv, needles, capsys):
    code = main([*RUN, "--model", "fk", *argv])
    assert_one_line(code, capsys.readouterr().err, *needles)


def test_fk_runs_through_the_registry(capsys):
    """``--model fk`` runs fk alone and says which pressure it took; ``--fk-terms first``
    is coupled's pressure, so its motion is coupled's (the roll amplitude to 1e-9)."""
    assert main([*RUN, "--model", "all", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert list(out["models"]) == ["coupled", "reduced", "canonical", "fk"]
    assert "Wheeler stretching" in out["models"]["fk"]["notes"][0]
    coupled = out["models"]["coupled"]["roll_amplitude_deg"]
    assert main([*RUN, "--model", "fk", "--fk-terms", "first", "--json"]) == 0
    first = json.loads(capsys.readouterr().out)["models"]
    assert list(first) == ["fk"] and "pressure terms first;" in first["fk"]["notes"][0]
    assert first["fk"]["roll_amplitude_deg"] == pytest.approx(coupled, rel=1e-9)
    assert main([*RUN, "--model", "fk", "--fk-extension", "linear", "--json"]) == 0
    lin = json.loads(capsys.readouterr().out)["models"]["fk"]
    assert "linear extrapolation" in lin["notes"][0]


def test_fk_options_without_fk_warn(capsys):
    assert main([*RUN, "--model", "coupled", "--fk-terms", "first"]) == 0
    err = capsys.readouterr().err
    assert "apply to the fk model only" in err and len(err.strip().splitlines()) == 1
