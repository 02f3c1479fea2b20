"""Malformed input found by the s5 corpus (helper "robust5"), one test per class of defect.

The command line ends in exit status 2 and one stderr line naming the input and the
problem (``assert_one_line``), the library in one :class:`HullsimError`; what is accepted
is checked against the physics.  Hulls are box-2to1 on 4 stations or boxes made here with
trimesh; the sweeps are one basin of 3 x 3 starts.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh
from test_cli_errors import assert_one_line

import hullsim
from hullsim.errors import HullsimError
from hullsim.ui.cli import main

BOX = ["box-2to1", "--stations", "4"]
RUN = ["--wave-height", "1", "--wave-period", "8"]


def _run(capsys, argv):
    code = main(argv)
    return code, capsys.readouterr().err


def _lines(err: str) -> list[str]:
    return [ln for ln in err.splitlines() if ln.strip()]


@pytest.fixture(scope="module")
def box():
    return hullsim.load_hull("box-2to1", stations=4)


# ------------------------------------------------------------- G above the metacentre

#: box-2to1 (B 10 m, T 5 m): KB = T / 2 = 2.5 m, BM = B^2 / (12 T) = 1.6667 m, KM 4.1667 m.
KM_BOX = 5.0 / 2 + 10.0**2 / (12 * 5.0)


def test_an_unstable_upright_is_one_warning_of_the_static_commands(capsys):
    """KG 5 m > KM: hydrostatics and gz said nothing of GM = -0.83 m."""
    for command in ("hydrostatics", "gz"):
        code, err = _run(capsys, [command, *BOX, "--kg", "5"])
        assert code == 0
        lines = _lines(err)
        assert len(lines) == 1 and lines[0].startswith("hullsim: warning: box-2to1:"), err
        assert f"GM = {KM_BOX - 5.0:.4g} m <= 0" in lines[0]
        assert "unstable" in lines[0] and f"KM = {KM_BOX:.4g} m" in lines[0]
    code, err = _run(capsys, ["hydrostatics", *BOX, "--kg", "4"])  # GM +0.17 m
    assert code == 0 and err == ""


@pytest.mark.parametrize(
    "argv",
    [
        ["simulate", *BOX, *RUN, "--duration", "4", "--dt", "0.05", "--model", "reduced"],
        ["basin", *BOX, *RUN, "--grid", "5"],  # said "it cannot capsize"
        ["capsize-diagram", *BOX, "--grid", "3", "--periods", "8:8:1", "--heights", "1:1:1"],
    ],
    ids=["simulate", "basin", "capsize-diagram"],
)
def test_an_unstable_upright_is_refused_as_such_by_the_dynamic_commands(capsys, argv):
    code, err = _run(capsys, [*argv, "--kg", "5"])
    assert_one_line(code, err, "box-2to1", "unstable", f"G_z' = {KM_BOX - 5.0:.4g} m", "KG = 5 m")
    assert "cannot capsize" not in err


# ------------------------------------------------------------- hull files and meshes


def test_a_keel_far_below_the_baseline_is_warned_of(tmp_path, capsys):
    """A section drawn about its waterline (z = -1 to 2 m): the draught 1 m is a height
    above z = 0, so the box floats 2 m deep (volume 2 x 2 x 10 = 40 m^3)."""
    p = tmp_path / "w.toml"
    p.write_text(
        'name = "w"\n[geometry]\ntype = "section"\nlength = 10.0\n'
        "polygon = [[-1.0, -1.0], [1.0, -1.0], [1.0, 2.0], [-1.0, 2.0], [-1.0, -1.0]]\n"
        "[loading]\ndraught = 1.0\nkg = 0.5\n"
    )
    with pytest.warns(UserWarning, match="33.3 % of its height below the baseline") as rec:
        hull = hullsim.load_hull(str(p))
    assert len(rec) == 1
    assert hull.volume == pytest.approx(2.0 * 2.0 * 10.0, rel=1e-12)


def _box_mesh(extents=(20.0, 4.0, 3.0), centre=(0.0, 0.0, 1.5)) -> trimesh.Trimesh:
    return trimesh.creation.box(
        extents=extents, transform=trimesh.transformations.translation_matrix(centre)
    )


def test_a_mesh_with_inverted_normals_is_the_same_hull_without_a_warning(tmp_path, recwarn):
    """Its (negative) volume made the stations' error 200 % and a warning to add stations."""
    inv = _box_mesh()
    inv.invert()
    inv.export(tmp_path / "inv.stl")
    hull = hullsim.load_hull(str(tmp_path / "inv.stl"), draught=1.0, kg=1.0)
    assert not recwarn.list
    assert hull.volume == pytest.approx(20.0 * 4.0 * 1.0, rel=1e-9)
    assert hull.sections.volume_error() < 1e-9


def test_a_body_inside_another_is_refused(tmp_path, capsys):
    """The inner box was a hole of the sections: 142.4 m^3 displaced at T 1.8 m, not 144."""
    nested = trimesh.util.concatenate([_box_mesh(), _box_mesh((2.0, 1.0, 1.0), (0, 0, 1.5))])
    nested.export(tmp_path / "nest.stl")
    code, err = _run(capsys, ["hydrostatics", str(tmp_path / "nest.stl"), "--draught", "1.8"])
    assert_one_line(code, err, "nest.stl", "a body inside another", "2 m^3")
    # two bodies side by side (a catamaran) are one hull
    side = [_box_mesh(centre=(0, y, 1.5)) for y in (-4.0, 4.0)]
    apart = trimesh.util.concatenate(side)
    apart.export(tmp_path / "two.stl")
    hull = hullsim.load_hull(str(tmp_path / "two.stl"), draught=1.8, kg=1.0)
    assert hull.volume == pytest.approx(2 * 20.0 * 4.0 * 1.8, rel=1e-9)


def test_a_mesh_in_millimetres_beyond_any_hull_is_one_line(tmp_path, capsys):
    """20 m in millimetres: a warning to give --scale 0.001, then the refusal (two lines)."""
    _box_mesh((20000.0, 4000.0, 3000.0), (0, 0, 1500.0)).export(tmp_path / "mm.stl")
    code, err = _run(capsys, ["hydrostatics", str(tmp_path / "mm.stl"), "--draught", "1000"])
    assert_one_line(code, err, "mm.stl", "20000 m across", "--scale 0.001")


def test_a_mesh_wholly_to_one_side_asks_for_its_axes(tmp_path, capsys):
    """A y-up mesh: the hull lies at y = 0..3 m, and G on the centreline is at its side."""
    _box_mesh((20.0, 3.0, 4.0), (0, 1.5, 0)).export(tmp_path / "yup.stl")
    argv = ["hydrostatics", str(tmp_path / "yup.stl"), "--draught", "1", "--kg", "1"]
    code, err = _run(capsys, argv)
    assert_one_line(code, err, "yup.stl", "wholly to one side", "--axes")


def _faces(mesh: trimesh.Trimesh, keep: np.ndarray) -> trimesh.Trimesh:
    return trimesh.Trimesh(mesh.vertices.copy(), mesh.faces[keep], process=False)


def test_a_half_hull_mesh_is_named_as_such(tmp_path, capsys):
    """One side of a box (y >= 0), open on the centreline plane: "a hole" alone before."""
    b = _box_mesh().subdivide()
    y = b.triangles[:, :, 1]
    _faces(b, (y >= 0).all(axis=1) & ~(y == 0).all(axis=1)).export(tmp_path / "half.stl")
    code, err = _run(capsys, ["hydrostatics", str(tmp_path / "half.stl"), "--draught", "1"])
    assert_one_line(code, err, "half.stl", "not watertight", "half-hull mesh", "mirror it")


def test_repeated_triangles_are_named(tmp_path, capsys):
    b = _box_mesh()
    dup = trimesh.Trimesh(b.vertices, np.vstack([b.faces, b.faces[:3]]), process=False)
    dup.export(tmp_path / "dup.stl")
    code, err = _run(capsys, ["hydrostatics", str(tmp_path / "dup.stl"), "--draught", "1"])
    assert_one_line(code, err, "dup.stl", "3 triangles are repeated")


def test_one_flipped_triangle_is_the_same_hull_without_a_warning(tmp_path, recwarn):
    """One triangle wound the other way made trimesh's volume 3 % off, and a warning."""
    b = _box_mesh().subdivide()
    f = b.faces.copy()
    f[0] = f[0][::-1]
    trimesh.Trimesh(b.vertices, f, process=False).export(tmp_path / "flip.stl")
    hull = hullsim.load_hull(str(tmp_path / "flip.stl"), draught=1.0, kg=1.0)
    assert not recwarn.list
    assert hull.volume == pytest.approx(20.0 * 4.0 * 1.0, rel=1e-9)


def test_a_hull_name_of_more_than_one_line_is_refused(tmp_path, capsys):
    """The name is quoted in messages (``... of NAME in a 1 m wave``): one line each."""
    p = tmp_path / "n.toml"
    p.write_text(
        'name = "a\\nb"\n[geometry]\ntype = "section"\nlength = 10.0\n'
        "polygon = [[-1.0, 0.0], [1.0, 0.0], [1.0, 2.0], [-1.0, 2.0], [-1.0, 0.0]]\n"
        "[loading]\ndraught = 1.0\nkg = 0.5\n"
    )
    assert_one_line(*_run(capsys, ["hydrostatics", str(p)]), "n.toml", "control character")
    p.write_text(p.read_text().replace('"a\\nb"', '"  "'))
    assert hullsim.load_hull(str(p)).name == "n"  # a blank name is the file's


# ------------------------------------------------------------- bifurcation HULL


@pytest.mark.parametrize(
    "depth, needles",
    [
        ("4", ["--depth 4 m over the keel's draught 5 m", "outside (1, inf)"]),  # was run
        ("1e300", ["--depth = 1e+300 m is outside"]),  # was named "depth"
    ],
)
def test_bifurcation_of_a_hull_checks_the_depth_as_simulate_does(capsys, depth, needles):
    argv = ["bifurcation", *BOX, "--tcg", "0.3", "--wave-period", "8", "--depth", depth]
    assert_one_line(*_run(capsys, argv), *needles)


# ------------------------------------------------------------- capsize-diagram ranges


@pytest.mark.parametrize(
    "periods, heights, needles",
    [
        ("1e300:1e301:1e299", "1:1:1", ["--periods", "frequency ratio", "outside"]),
        ("8:8:1", "1e300:1e301:1e299", ["--heights", "outside [0, 100] m"]),
        ("8:8:1", "50:60:10", ["--heights", "above breaking", "14.18 m at 8 s"]),
    ],
    ids=["period-huge", "height-huge", "all-breaking"],
)
def test_capsize_diagram_periods_and_heights_are_checked(capsys, periods, heights, needles):
    """1e300 s was a ZeroDivisionError (its wavenumber underflows); heights all above
    breaking (H > 0.142 g T^2 / 2 pi = 14.18 m at 8 s) gave a diagram of nothing."""
    assert 0.142 * 9.80665 * 64 / (2 * math.pi) == pytest.approx(14.18, abs=5e-3)
    argv = ["capsize-diagram", *BOX, "--grid", "3", "--periods", periods, "--heights", heights]
    assert_one_line(*_run(capsys, argv), *needles)


@pytest.mark.parametrize(
    "argv, basins",
    [
        (
            ["integrity", "--ray", "0", "--F", "0:0.1:0.0001", "--grid", "1000", "--cycles", "100"],
            1002,
        ),
        (
            ["capsize-diagram", *BOX, "--grid", "1000", "--pulse-cycles", "100", "--steps", "1000"]
            + ["--periods", "8:9:0.1", "--heights", "1:5:0.5"],
            110,  # 11 periods x (9 heights + calm), all below breaking (14.2 m at 8 s)
        ),
    ],
    ids=["integrity", "capsize-diagram"],
)
def test_a_sweep_of_many_large_basins_is_refused_before_it_runs(capsys, monkeypatch, argv, basins):
    """Each basin within BASIN_WORK (1e11), the sweep 1e13 start-steps and more: days."""
    import hullsim.sweep

    def never(*a, **k):
        raise AssertionError("the sweep ran")

    monkeypatch.setattr(hullsim.sweep, "run_sweep", never)
    code, err = _run(capsys, argv)
    assert_one_line(code, err, f"RK4 start-steps of the sweep ({basins:,} basins", "--grid^2")
    assert "above the limit of 10,000,000,000,000" in err


# ------------------------------------------------------------- resumable sweeps


def test_a_sweep_of_an_edited_hull_file_is_not_reused(tmp_path, capsys):
    """The points' parameters name the hull file, not what it holds: an edited KG reused
    every finished point (a silently wrong diagram)."""
    text = open(hullsim.hull.bundled_dir() / "box-2to1.toml").read()
    hull_file, out = tmp_path / "h.toml", tmp_path / "sweep"
    hull_file.write_text(text)
    argv = ["capsize-diagram", str(hull_file), "--stations", "4", "--grid", "3"]
    argv += ["--periods", "8:8:1", "--heights", "1:1:1", "--out", str(out)]
    assert _run(capsys, argv)[0] == 0
    assert _run(capsys, argv)[0] == 0  # the same hull resumes
    hull_file.write_text(text.replace("kg = 3.6", "kg = 3.25"))
    assert_one_line(*_run(capsys, argv), str(out), "different sweep", "hull_digest differs")
    code, err = _run(capsys, [*argv, "--grid", "5"])
    assert_one_line(code, err, "different sweep", "grid")


def test_the_hull_digest_is_what_the_hull_is(box):
    assert box.digest == hullsim.load_hull("box-2to1", stations=4).digest
    assert box.digest != hullsim.load_hull("box-2to1", stations=4, kg=3.5).digest
    assert box.digest != hullsim.load_hull("box-2to1", stations=5).digest


# ------------------------------------------------------------- the Python API


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda: hullsim.safe_basin(F=None, grid=5, cycles=2), "^F must be a number"),
        (lambda: hullsim.safe_basin(beta="0.1", grid=5, cycles=2), "^beta must be a number"),
        (lambda: hullsim.safe_basin(grid=5, cycles=2, roll=3), "^roll must be a RollEquation"),
        (lambda: hullsim.analyse_ray(0.0, omega=[0.85]), "^omega must be a number"),
        (lambda: hullsim.analyse_ray(0.0, steps=math.nan), "must be an integer"),
        (lambda: hullsim.melnikov(psi=math.nan), "^psi"),  # was a NaN threshold
        (lambda: hullsim.melnikov(alpha="1"), "alpha must be a number"),
        (lambda: hullsim.mathieu(G_max=None), "^G_max must be a number"),
        (lambda: hullsim.mathieu(psi=math.nan), "^psi"),
        (lambda: hullsim.mathieu(chart_omegas=0.5, chart_Gs=[0.1]), "must be a list"),
        (lambda: hullsim.critical_G(0.1, 0.85, tol=math.nan), "^Brent's tolerance"),
        (lambda: hullsim.integrity_diagram(0.0, 0.1, grid=5), "^F must be a list"),
        (lambda: hullsim.integrity_diagram(0.0, [0.1], grid=5, out_dir=3), "directory's path"),
        (lambda: hullsim.RollEquation("x"), "^F must be a number"),
    ],
)
def test_canonical_studies_refuse_arguments_of_the_wrong_type(call, needle):
    """Each was a TypeError or ValueError from inside (or, for "0.1", silently a number)."""
    with pytest.raises(HullsimError, match=needle):
        call()


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda h: hullsim.upright(None), "^hull must be a Hull"),
        (lambda h: hullsim.particulars("box-2to1"), "^hull must be a Hull"),
        (lambda h: hullsim.gz_curve(None, [1.0]), "^hull must be a Hull"),
        (lambda h: hullsim.pose(None, 0.0, 0.0), "^hull must be a Hull"),
        (lambda h: hullsim.excitation_sweep(None, [hullsim.sea(1.0, 8.0)]), "^hull must be"),
        (lambda h: hullsim.a5_table([None]), r"^hulls\[0\] must be a Hull"),
        (lambda h: hullsim.hull_basin("box-2to1", 1.0, 8.0, grid=5), "^hull must be a Hull"),
        (lambda h: hullsim.hull_basin(h, "1", 8.0, grid=5), "^wave height must be a number"),
        (lambda h: hullsim.hull_basin(h, 1.0, 8.0, grid=5, window_deg="abcd"), "^window"),
        (lambda h: hullsim.hull_bifurcation(h, "8"), "^wave period must be a number"),
        (lambda h: hullsim.gz_report(h, [1.0], bogus=1), "^unknown option bogus"),
        (lambda h: hullsim.load_hull("box-2to1", names=3), "^names must be a mapping"),
    ],
)
def test_hull_entry_points_refuse_arguments_of_the_wrong_type(box, call, needle):
    """Each was an AttributeError or TypeError from inside."""
    with pytest.raises(HullsimError, match=needle):
        call(box)


@pytest.mark.parametrize(
    "kw, needle",
    [
        (dict(hull_spec=None), "^hull_spec must be a hull's name or path"),
        (dict(overrides=3), "^overrides must be a mapping"),
        (dict(overrides={"kgg": 1.0}), "^unknown overrides kgg; allowed: axes"),
        (dict(periods=8.0), "^periods must be a list"),
        (dict(periods=["8"]), "^periods must be numbers"),
        (dict(heights=[None]), "^heights must be a number"),
    ],
)
def test_capsize_diagram_api_refuses_malformed_arguments(kw, needle):
    args = dict(hull_spec="box-2to1", periods=[8.0], heights=[1.0], grid=3, progress=False)
    with pytest.raises(HullsimError, match=needle):
        hullsim.capsize_diagram(**{**args, **kw})


@pytest.mark.parametrize(
    "kw, needle",
    [
        (dict(hull=None), "^hull must be a hull's name or path"),
        (dict(overrides={"kgg": 1.0}), "^unknown overrides kgg"),
        (dict(heights=1.0), "^wave heights must be a list"),
        (dict(periods=["8"]), "^wave periods must be a number"),
    ],
)
def test_validate_sweep_api_refuses_malformed_arguments(kw, needle):
    args = dict(hull="box-2to1", overrides=None, heights=[1.0], periods=[8.0], duration=2.0)
    with pytest.raises(HullsimError, match=needle):
        hullsim.validate_sweep(**{**args, **kw})


def test_numpy_scalars_are_numbers():
    """A 0-d array and a numpy float are numbers like any other (as before)."""
    eq = hullsim.RollEquation(F=np.float32(0.25), G=np.array(0.5), beta=np.float64(0.1))
    assert (eq.F, eq.G, eq.beta) == (0.25, 0.5, 0.1)
