"""Bad input: one line on stderr naming the file and the problem, exit status 2."""

from __future__ import annotations

import subprocess
import sys

import pytest

from hullsim.ui.cli import main

BOX = """
name = "b"
[geometry]
type = "section"
length = 10.0
polygon = {poly}
[loading]
{loading}
"""
GOOD_POLY = "[[-1.0, 0.0], [1.0, 0.0], [1.0, 2.0], [-1.0, 2.0], [-1.0, 0.0]]"
GOOD_LOAD = "draught = 1.0\nkg = 0.8"


def run(capsys, argv):
    code = main(argv)
    err = capsys.readouterr().err
    return code, err


def hull_file(tmp_path, text, name="bad.toml"):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def assert_one_line(code, err, *needles):
    assert code == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert "Traceback" not in err
    for n in needles:
        assert n in lines[0], (n, lines[0])


CASES = {
    "malformed TOML": (BOX.format(poly=GOOD_POLY, loading="draught = = 1"), "malformed TOML"),
    "missing field": (BOX.format(poly=GOOD_POLY, loading="draught = 1.0"), "needs KG"),
    "missing table": ('name = "b"\n[loading]\ndraught = 1.0\nkg = 1.0\n', "missing table"),
    "unknown field": (
        BOX.format(poly=GOOD_POLY, loading=GOOD_LOAD + "\nkgg = 1"),
        "unknown field kgg",
    ),
    "open polygon": (
        BOX.format(poly="[[-1.0, 0.0], [1.0, 0.0], [1.0, 2.0], [-1.0, 2.0]]", loading=GOOD_LOAD),
        "is open",
    ),
    "self-intersecting": (
        BOX.format(
            poly="[[-1.0, 0.0], [1.0, 2.0], [1.0, 0.0], [-1.0, 2.0], [-1.0, 0.0]]",
            loading=GOOD_LOAD,
        ),
        "not a simple closed polygon",
    ),
    "zero area": (
        BOX.format(poly="[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [0.0, 0.0]]", loading=GOOD_LOAD),
        "section part 0",
    ),
    "non-finite number": (
        BOX.format(poly=GOOD_POLY, loading="draught = 1.0\nkg = nan"),
        "must be finite",
    ),
    "non-finite coordinate": (
        BOX.format(
            poly="[[-1.0, 0.0], [1.0, 0.0], [1.0, inf], [-1.0, 2.0], [-1.0, 0.0]]",
            loading=GOOD_LOAD,
        ),
        "non-finite",
    ),
    "zero mass": (
        BOX.format(poly=GOOD_POLY, loading="mass = 0.0\nkg = 1.0"),
        "mass must be positive",
    ),
    "negative mass": (
        BOX.format(poly=GOOD_POLY, loading="mass = -5.0\nkg = 1.0"),
        "mass must be positive",
    ),
    "cannot float": (BOX.format(poly=GOOD_POLY, loading="mass = 1e6\nkg = 1.0"), "cannot float"),
    "string number": (
        BOX.format(poly=GOOD_POLY, loading='draught = "deep"\nkg = 1.0'),
        "must be a number",
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_hull_file(tmp_path, capsys, case):
    text, needle = CASES[case]
    path = hull_file(tmp_path, text)
    code, err = run(capsys, ["gz", path])
    assert_one_line(code, err, "bad.toml", needle)


def test_unreadable_binary(tmp_path, capsys):
    p = tmp_path / "junk.toml"
    p.write_bytes(bytes(range(256)) * 4)
    assert_one_line(*run(capsys, ["gz", str(p)]), "junk.toml", "unreadable binary")


def test_unknown_hull_lists_the_known_ones(capsys):
    code, err = run(capsys, ["gz", "titanic"])
    assert_one_line(code, err, "unknown hull 'titanic'", "box-2to1", "wigley", "catamaran")


def test_missing_mesh_file(tmp_path, capsys):
    p = tmp_path / "nothere.stl"
    assert_one_line(
        *run(capsys, ["gz", str(p), "--draught", "1", "--kg", "1"]), "nothere.stl", "not found"
    )


def test_missing_hull_file(tmp_path, capsys):
    assert_one_line(*run(capsys, ["gz", str(tmp_path / "gone.toml")]), "gone.toml", "not found")


def _box_stl(path, open_top=False):
    import trimesh

    m = trimesh.creation.box(extents=(10.0, 4.0, 3.0))
    m.apply_translation((0, 0, 1.5))
    if open_top:
        keep = m.face_normals[:, 2] < 0.9  # drop the top faces: a hole
        m = trimesh.Trimesh(m.vertices, m.faces[keep], process=False)
    m.export(path)


def test_non_watertight_mesh(tmp_path, capsys):
    p = tmp_path / "open.stl"
    _box_stl(p, open_top=True)
    assert_one_line(
        *run(capsys, ["gz", str(p), "--draught", "1", "--kg", "1"]), "open.stl", "not watertight"
    )


def test_empty_mesh(tmp_path, capsys):
    p = tmp_path / "empty.stl"
    p.write_text("solid empty\nendsolid empty\n")
    assert_one_line(*run(capsys, ["gz", str(p), "--draught", "1", "--kg", "1"]), "empty.stl")


def test_unreadable_mesh(tmp_path, capsys):
    p = tmp_path / "junk.ply"
    p.write_bytes(b"\x00\xff" * 300)
    assert_one_line(*run(capsys, ["gz", str(p), "--draught", "1", "--kg", "1"]), "junk.ply")


def test_mesh_needs_loading(tmp_path, capsys):
    p = tmp_path / "box.stl"
    _box_stl(p)
    assert_one_line(*run(capsys, ["gz", str(p)]), "box.stl", "draught or a mass")
    code = main(["gz", str(p), "--draught", "1.0", "--kg", "1.2", "--json"])
    assert code == 0


@pytest.mark.parametrize("angles", ["a:b:c", "0:40", "0:40:-5", "40:0:5", "0:nan:5"])
def test_heel_range_not_numbers(capsys, angles):
    code, err = run(capsys, ["gz", "box-2to1", "--angles", angles])
    assert_one_line(code, err, "--angles")


def test_bad_option_value_is_one_line(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["gz", "box-2to1", "--kg", "heavy"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "--kg" in err


def test_impossible_overrides(capsys):
    assert_one_line(*run(capsys, ["gz", "box-2to1", "--mass", "-1"]), "mass must be positive")
    assert_one_line(*run(capsys, ["gz", "box-2to1", "--draught", "99"]), "outside the hull")
    assert_one_line(*run(capsys, ["gz", "box-2to1", "--mass", "1e9"]), "cannot float")
    assert_one_line(*run(capsys, ["gz", "box-2to1", "--mass", "1e6", "--draught", "2"]), "not both")


def test_kg_above_deck_is_a_warning(capsys):
    code = main(["gz", "box-2to1", "--kg", "7.5", "--json"])
    err = capsys.readouterr().err
    assert code == 0
    assert "warning" in err and "above the deck" in err


def test_exit_status_from_the_real_command(tmp_path):
    """The installed entry point: exit status 2 and one line, no traceback."""
    proc = subprocess.run(
        [sys.executable, "-m", "hullsim", "gz", "titanic"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr


@pytest.mark.parametrize("heel", ["nan", "inf", "-inf", "ten"])
def test_heel_must_be_a_finite_number(capsys, heel):
    with pytest.raises(SystemExit) as exc:
        main(["hydrostatics", "box-2to1", "--heel", heel])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "--heel" in err


def test_range_with_too_many_values(capsys):
    assert_one_line(
        *run(capsys, ["gz", "box-2to1", "--angles", "0:1e9:1"]), "--angles", "more than"
    )


@pytest.mark.parametrize("where", ["missing-dir/gz.png", "file-not-dir/gz.png", "a-dir"])
def test_unwritable_output_is_one_line(tmp_path, capsys, where):
    (tmp_path / "file-not-dir").write_text("x")
    (tmp_path / "a-dir").mkdir()
    target = tmp_path / where
    code, err = run(capsys, ["gz", "box-2to1", "--angles", "0:10:10", "--png", str(target)])
    assert_one_line(code, err, "cannot write", where.split("/")[-1])
    assert not (tmp_path / "missing-dir").exists()  # a mistyped directory is not created


# ---------------------------------------------------------- one line, always, and warnings once


BOX_ARGS = ["box-2to1", "--stations", "4"]

GZ = ["--angles", "0:10:10"]


def run_out(capsys, argv):
    code = main(argv)
    cap = capsys.readouterr()
    return code, cap.err, cap.out


def test_a_newline_or_an_escape_in_a_name_stays_one_line(capsys, tmp_path):
    """A file name with a newline split the error in two lines (and an escape sequence
    reached the terminal): written as their escapes."""
    code, err, _ = run_out(
        capsys, ["gz", *BOX_ARGS, *GZ, "--png", str(tmp_path / "bad\ndir" / "x.png")]
    )
    assert_one_line(code, err, "cannot write", "bad\\ndir")
    escape = str(tmp_path / "x\x1b[31m.txt")
    code, err, _ = run_out(capsys, ["gz", *BOX_ARGS, *GZ, "--png", escape])
    assert code == 0 and err.count("\n") == 1 and "\x1b" not in err and "x\\x1b[31m" in err
    with pytest.raises(SystemExit) as exc:
        main(["hydrostatics", "box-2to1", "x\ny"])
    assert_one_line(exc.value.code, capsys.readouterr().err, "'x\\ny' is a second HULL")


@pytest.mark.parametrize(
    "argv, needle",
    [
        # the KG-above-the-deck warning came before the refusal (basin) ...
        (["basin", "box-2to1", "--kg", "7.5", "--wave-height", "1", "--wave-period", "8"],
         "unstable"),
        # ... and the TCG warning twice (hull loaded by the command line and the library)
        (["capsize-diagram", "box-2to1", "--tcg", "1.5", "--periods", "1e6:1e6:1"],
         "no tilted equilibrium"),
    ],
)  # fmt: skip
def test_a_refusal_is_one_line_without_the_warnings_before_it(capsys, argv, needle):
    code = main(argv)
    assert_one_line(code, capsys.readouterr().err, needle)


def test_warnings_of_a_command_that_succeeds_are_given_once(capsys):
    """The hull's freeboard warning, given by the command line's load and by the
    library's, is one line; the result is printed."""
    assert main(["gz", "box-2to1", "--draught", "6.99", "--angles", "0:10:10"]) == 0
    out, err = capsys.readouterr()
    assert "GZ" in out
    assert [ln for ln in err.splitlines() if "freeboard" in ln] == [err.strip()]
