"""``hullsim simulate --model fk``: the options of the fk model and their errors (one line,
exit status 2), and the run through the registry."""

from __future__ import annotations

import json

import pytest
from test_cli_errors import assert_one_line

from hullsim.ui.cli import main

RUN = [
    "simulate", "box-2to1", "--stations", "2", "--wave-height", "1", "--wave-period", "8",
    "--heading", "60", "--duration", "16", "--dt", "0.1",
]  # fmt: skip


@pytest.mark.parametrize(
    "argv, needles",
    [
        (["--fk-terms", "first,bogus"], ("--fk-terms", "'bogus' is not a pressure term")),
        (["--fk-terms", ""], ("--fk-terms", "no term")),
        (["--fk-terms", ","], ("--fk-terms", "no term")),
        (["--fk-terms", "rest,rest"], ("--fk-terms", "named twice")),
        (["--fk-terms", "all,first"], ("--fk-terms", "'all' is not a pressure term")),
        (["--fk-terms", "rocking,rest"], ("--fk-terms", "leaves out first")),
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
    lines = capsys.readouterr().err.strip().splitlines()
    # once, one line (beside the short run's warning that its amplitudes are not steady)
    assert [ln for ln in lines if "apply to the fk model only" in ln] == [
        "hullsim: warning: --fk-terms and --fk-extension apply to the fk model only "
        "(--model fk or all)"
    ]
    assert all(ln.startswith("hullsim: warning: ") for ln in lines)


VALIDATE = [
    "validate", "box-2to1", "--stations", "2", "--wave-height", "1", "--wave-period", "8",
    "--duration", "24", "--dt", "0.1",
]  # fmt: skip


def test_validate_with_fk_reports_the_three_levels(capsys):
    """``validate --with-fk`` adds fk and the gaps between the levels; each gap is the
    difference of the two models' steady roll amplitudes in ``models``; without it the
    output has neither (the default keys unchanged)."""
    assert main([*VALIDATE, "--with-fk", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert list(out["models"]) == ["coupled", "reduced", "canonical", "fk"]
    lv = out["levels"]
    assert list(lv) == [
        "exact_fk_vs_first_approximation",
        "first_approximation_vs_reduction",
        "exact_fk_vs_reduction",
    ]
    for g in lv.values():
        hi, lo = (out["models"][m]["roll_amplitude_deg"] for m in g["models"])
        assert g["roll_amplitude_abs_diff_deg"] == pytest.approx(abs(hi - lo), rel=1e-12)
    assert lv["first_approximation_vs_reduction"]["roll_amplitude_abs_diff_deg"] == (
        pytest.approx(out["roll_amplitude_abs_diff_deg"], rel=1e-12)
    )
    assert main(VALIDATE + ["--json"]) == 0
    plain = json.loads(capsys.readouterr().out)
    assert "levels" not in plain and "fk" not in plain["models"]
    assert main([*VALIDATE, "--with-fk"]) == 0
    assert "exact FK - first approximation (fk - coupled)" in capsys.readouterr().out


def test_validate_with_fk_is_one_run(capsys):
    code = main([*VALIDATE, "--with-fk", "--sweep-period", "6:8:1"])
    assert_one_line(code, capsys.readouterr().err, "--with-fk", "--sweep-period")


def test_fk_work_limit_one_line(capsys):
    """fk costs ~15 coupled station-steps: a run past FK_WORK (but within COUPLED_WORK) is
    refused before it starts, naming the options."""
    argv = ["simulate", "wigley", "--stations", "200", "--wave-height", "1", "--wave-period"]
    code = main([*argv, "8", "--duration", "20000", "--dt", "0.02", "--model", "fk"])
    assert_one_line(code, capsys.readouterr().err, "--duration/--dt", "--stations", "fk model")


# ------------------------------------------------------------------------------------- fk terms


BOX = ["box-2to1", "--stations", "4"]

SHORT_RUN = ["--duration", "4", "--dt", "0.05", "--model", "reduced"]


def _run(capsys, argv):
    code = main(argv)
    return code, capsys.readouterr().err


@pytest.mark.parametrize(
    "spec",
    ["first,,rocking", "first,", ",first", "first, ,rest"],
    ids=["double", "end", "start", "blank"],
)
def test_an_empty_fk_term_is_refused(capsys, spec):
    """An empty item in --fk-terms was dropped silently (first,,rocking ran first,rocking)."""
    argv = ["simulate", *BOX, "--wave-height", "1", "--wave-period", "6", *SHORT_RUN[:4]]
    code, err = _run(capsys, [*argv, "--model", "fk", "--fk-terms", spec])
    assert_one_line(code, err, "--fk-terms", "an empty term")
