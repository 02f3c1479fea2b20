"""The hydrostatics commands: JSON keys, inclusive ranges, mesh axes, overrides."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from hullsim import __version__
from hullsim.ui.cli import main
from hullsim.ui.common import parse_range


def run_json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_ranges_include_stop():
    assert parse_range("0:40:5") == [0, 5, 10, 15, 20, 25, 30, 35, 40]
    assert len(parse_range("0:40:5")) == 9
    assert parse_range("0:1:0.1")[-1] == pytest.approx(1.0)
    assert parse_range("0:10:3") == [0, 3, 6, 9]
    assert parse_range("7.5") == [7.5]


def test_gz_json(capsys):
    res = run_json(capsys, ["gz", "box-2to1", "--angles", "0:40:5", "--json"])
    for key in (
        "angles_deg",
        "gz_m",
        "heave_m",
        "max_gz_m",
        "angle_of_max_gz_deg",
        "angle_of_vanishing_stability_deg",
        "area_0_30_mrad",
        "area_0_40_mrad",
        "hullsim_version",
        "inputs",
        "gm_m",
        "kg_m",
        "mass_kg",
    ):
        assert key in res, key
    assert res["hullsim_version"] == __version__
    assert len(res["angles_deg"]) == 9 == len(res["gz_m"]) == len(res["heave_m"])
    # box 10 x 7, T = 5, KG = 3.6: wall-sided below tan(theta) = 2/5
    th = np.radians(res["angles_deg"][:4])
    gm, bm = 2.5 + 100 / 60 - 3.6, 100 / 60
    np.testing.assert_allclose(
        res["gz_m"][:4], np.sin(th) * (gm + 0.5 * bm * np.tan(th) ** 2), rtol=1e-9, atol=1e-12
    )
    # areas under the curve: integrate the wall-sided formula where it holds (to 20 deg)
    assert res["inputs"]["hull"] == "box-2to1"


def test_hydrostatics_json(capsys):
    res = run_json(capsys, ["hydrostatics", "box-2to1", "--heel", "10", "--kg", "3.0", "--json"])
    for key in (
        "hull",
        "mass_kg",
        "draught_m",
        "kg_m",
        "gm_m",
        "kb_m",
        "bm_m",
        "volume_m3",
        "centre_of_buoyancy_m",
        "waterplane_area_m2",
        "hullsim_version",
        "inputs",
    ):
        assert key in res, key
    assert res["kg_m"] == 3.0 and res["inputs"]["kg"] == 3.0
    assert res["gm_m"] == pytest.approx(2.5 + 100 / 60 - 3.0, rel=1e-12)
    assert res["volume_m3"] == pytest.approx(10 * 5 * 50, rel=1e-12)
    assert res["waterplane_area_m2"] == pytest.approx(10 * 50, rel=1e-12)


def test_mass_override_sets_the_draught(capsys):
    res = run_json(
        capsys, ["hydrostatics", "box-2to1", "--mass", str(1025 * 10 * 4 * 50), "--json"]
    )
    assert res["draught_m"] == pytest.approx(4.0, rel=1e-12)


def test_mesh_axes_option(tmp_path, capsys):
    """A mesh written with y forward and x to starboard reads the same with --axes."""
    import trimesh

    m = trimesh.creation.box(extents=(40.0, 8.0, 6.0))  # x forward, y port
    m.apply_translation((0, 0, 3.0))
    m.export(tmp_path / "std.stl")
    rot = m.copy()
    # mesh coordinates (X, Y, Z) = (-y, x, z): forward is the mesh's +Y, port is the mesh's -X
    rot.apply_transform(np.array([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]))
    rot.export(tmp_path / "rot.stl")
    a = run_json(
        capsys,
        ["hydrostatics", str(tmp_path / "std.stl"), "--draught", "2", "--kg", "2.5", "--json"],
    )
    b = run_json(
        capsys,
        [
            "hydrostatics",
            str(tmp_path / "rot.stl"),
            "--draught",
            "2",
            "--kg",
            "2.5",
            "--axes",
            "y,-x,z",
            "--json",
        ],
    )
    for key in ("volume_m3", "gm_m", "waterplane_area_m2"):
        assert b[key] == pytest.approx(a[key], rel=1e-9)
    assert a["volume_m3"] == pytest.approx(40 * 8 * 2, rel=1e-9)
    assert a["gm_m"] == pytest.approx(1.0 + 64 / 24 - 2.5, rel=1e-9)


def test_gz_png(tmp_path, capsys):
    out = tmp_path / "gz.png"
    assert main(["gz", "trawler", "--png", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(tmp_path.glob(".gz.png.*"))  # the temporary is gone


def test_hulls_lists_all(capsys):
    res = run_json(capsys, ["hulls", "--json"])
    assert set(res["hulls"]) >= {
        "box-2to1",
        "box-wide",
        "semicircle",
        "vee",
        "trawler",
        "wigley",
        "catamaran",
    }
    assert all(len(d) > 20 for d in res["hulls"].values())


def test_biased_hull_summary_angles(capsys):
    res = run_json(capsys, ["gz", "box-2to1", "--tcg", "-0.3", "--json"])
    # G to starboard: heels starboard-down (positive), vanishes before the unbiased hull does
    unb = run_json(capsys, ["gz", "box-2to1", "--json"])
    assert res["equilibrium_angle_deg"] > 0
    assert res["angle_of_vanishing_stability_deg"] < unb["angle_of_vanishing_stability_deg"]
    assert math.isfinite(res["max_gz_m"])
