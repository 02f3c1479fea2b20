"""What talks to the outside world, under malformed conditions (round s6): the point files
and the manifest of a resumable sweep, Dask scheduler addresses, recordings under a
non-UTF-8 file name, the locale, matplotlib's environment, the temporary directory."""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pytest

from hullsim.errors import HullsimError
from hullsim.sweep import Point, run_sweep
from hullsim.ui.cli import main
from tests.test_cli_errors import assert_one_line

ROOT = Path(__file__).resolve().parents[1]
INTEGRITY = ["integrity", "--ray", "5", "--F", "0.05", "--grid", "21", "--cycles", "4"]


def _square(x: float) -> dict:
    return {"y": x * x}


def _points(n: int) -> list[Point]:
    return [Point(f"p{i}", _square, {"x": float(i) + 0.5}) for i in range(n)]


def _nan(path: Path) -> None:
    d = json.loads(path.read_text())
    d["result"]["y"] = float("nan")
    path.write_text(json.dumps(d))  # json writes NaN, which is not JSON


def _edited(path: Path) -> None:
    d = json.loads(path.read_text())
    d["result"]["y"] = 1234.5  # valid JSON of the right shape, a wrong number
    path.write_text(json.dumps(d))


def _foreign(path: Path) -> None:
    d = json.loads(path.read_text())
    d["sweep"] = "0" * 64
    path.write_text(json.dumps(d))


DAMAGES = {
    "p0": (lambda p: p.write_text(p.read_text()[:40]), "not a complete JSON"),
    "p1": (lambda p: p.write_text(""), "not a complete JSON"),
    "p2": (_nan, "not a complete JSON"),
    "p3": (lambda p: p.write_text("[1, 2]"), "not a point"),
    "p4": (lambda p: p.write_bytes(b"\xff\xfe\x00"), "not a text file"),
    "p5": (_edited, "check sum"),
    "p6": (_foreign, "another sweep"),
}


def test_damaged_point_files_are_recomputed_with_a_warning(tmp_path):
    """Each damaged point file (truncated, empty, NaN, another shape, not text, a number
    edited, another sweep's) is warned of by name and recomputed: the results are the
    exact squares, never the file's numbers; the intact point is reused."""
    pts = _points(8)
    first, _ = run_sweep(pts, tmp_path, progress=False)
    for key, (damage, _) in DAMAGES.items():
        damage(tmp_path / f"{key}.json")
    with pytest.warns(UserWarning) as rec:
        results, stats = run_sweep(pts, tmp_path, progress=False)
    said = [str(w.message) for w in rec]
    for key, (_, why) in DAMAGES.items():
        assert any(f"{key}.json" in s and why in s and "recomputing" in s for s in said), key
    assert sorted(stats.computed) == sorted(DAMAGES) and stats.reused == ["p7"]
    assert results == first == {p.key: {"y": p.params["x"] ** 2} for p in pts}
    # the rewritten files are intact: a third run reuses all of them, silently
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        again, stats = run_sweep(pts, tmp_path, progress=False)
    assert again == first and len(stats.reused) == 8


def test_a_directory_in_a_points_place_is_one_line_before_any_work(tmp_path):
    pts = _points(2)
    run_sweep(pts, tmp_path, progress=False)
    (tmp_path / "p1.json").unlink()
    (tmp_path / "p1.json").mkdir()
    with pytest.raises(HullsimError, match=r"p1\.json is not a regular file"):
        run_sweep(pts, tmp_path, progress=False, scheduler="tcp://127.0.0.1:1")


@pytest.mark.parametrize("text", ["", '{"sweep": "ab', "[]", '{"points": {}}', "\xff"])
def test_a_damaged_manifest_is_named_and_how_to_resume(capsys, tmp_path, text):
    out = tmp_path / "sw"
    out.mkdir()
    (out / "sweep.json").write_text(text, errors="surrogateescape")
    code = main([*INTEGRITY, "--out", str(out)])
    assert_one_line(code, capsys.readouterr().err, "sweep.json is not the description", "--out")


def test_a_manifest_that_is_a_directory_is_named(capsys, tmp_path):
    out = tmp_path / "sw"
    (out / "sweep.json").mkdir(parents=True)
    code = main([*INTEGRITY, "--out", str(out)])
    assert_one_line(code, capsys.readouterr().err, "sweep.json", "cannot read")


@pytest.mark.parametrize(
    "address,says",
    [
        ("", "is empty"),
        ("  ", "is empty"),
        ("tcp://", "no host"),
        ("tcp://:8786", "no host"),
        ("localhost", "no port"),
        ("tcp://host:99999", "out of range"),
        ("tcp://host:-5", "integer"),
        ("tcp://[::1", "IPv6"),
        ("foo://x", "unknown scheme"),
        ("unix:///nonexistent", "unknown scheme"),
        ("inproc://x", "unknown scheme"),
        ("tcp://host:8786/path", "nothing more"),
    ],
)
def test_a_malformed_scheduler_is_refused_while_parsing(capsys, address, says):
    code = main([*INTEGRITY, "--scheduler", address])
    assert_one_line(code, capsys.readouterr().err, "--scheduler", says)


def test_an_address_where_nothing_listens_fails_at_once(capsys, tmp_path):
    with socket.socket() as s:  # a port just freed: nothing listens there
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    t0 = time.monotonic()
    code = main([*INTEGRITY, "--scheduler", f"tcp://127.0.0.1:{port}"])
    assert time.monotonic() - t0 < 10  # not Dask's 20 s of retries
    assert_one_line(code, capsys.readouterr().err, "cannot reach the Dask scheduler", str(port))


def test_a_recording_under_a_name_that_is_not_utf8(tmp_path):
    """A file name of Latin-1 bytes (as a C locale hands it over): the recording is
    written under it, whole, its mode a normal file's, without a warning."""
    import hullsim
    from hullsim import waves
    from hullsim.models.simulate import simulate
    from viz.recording import read_series, record_simulation

    path = tmp_path / os.fsdecode(b"r\xe9sum\xe9.rrd")
    sim = simulate(
        hullsim.load_hull(os.fsdecode(str(ROOT / "hulls" / "box-2to1.toml").encode()), stations=4),
        waves.regular(2.0, 9.0, 90.0),
        duration=4.0,
        dt=0.05,
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        info = record_simulation(path, sim, fps=10.0, properties={"x": {"source": str(path)}})
    assert info["frames"] == 41  # 81 samples, one frame in ceil(1 / (fps dt)) = 2
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temporary left
    assert path.stat().st_mode & 0o777 == 0o666 & ~_umask()
    readable = tmp_path / "copy.rrd"
    shutil.copyfile(path, readable)
    for m, run in sim.runs.items():  # read back exactly, as any recording
        _, roll = read_series(readable, f"/series/roll_deg/{m}")
        assert roll.tolist() == list(run.columns["roll_deg"])


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_a_study_recording_does_not_need_tmpdir(capsys, tmp_path, monkeypatch):
    """The figure a study logs into its recording is drawn beside the recording (whose
    place must be writable anyway), not in an unusable temporary directory."""
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "no-such-dir"))
    out = tmp_path / "m.rrd"
    assert main(["melnikov", "--rrd", str(out)]) == 0
    assert out.stat().st_size > 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.rrd"]  # its figure removed


def _hullsim(argv: list[str], **env: str) -> subprocess.CompletedProcess:
    e = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg", **env}
    return subprocess.run(
        [sys.executable, "-m", "hullsim", *argv], env=e, capture_output=True, timeout=120
    )


def test_an_ascii_locale_writes_files_in_utf8_and_escapes_stdout(tmp_path):
    """LC_ALL=C without Python's UTF-8 mode: the text's degree signs on stdout are escaped
    rather than a UnicodeEncodeError, and a file is written as UTF-8 under a non-ASCII
    name (the hull given as a file: the bundled hulls' names are read from their files,
    which hullsim.hull reads in the locale's encoding)."""
    png = tmp_path / "ö.png"
    hull = str(ROOT / "hulls" / "box-2to1.toml")
    p = _hullsim(
        ["gz", hull, "--angles", "0:30:10", "--png", str(png)],
        LC_ALL="C",
        LANG="C",
        PYTHONUTF8="0",
        PYTHONCOERCECLOCALE="0",
    )
    assert p.returncode == 0, p.stderr.decode()
    assert b"Traceback" not in p.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_unknown_matplotlib_backend_is_one_warning(tmp_path):
    png = tmp_path / "g.png"
    p = _hullsim(["gz", "box-2to1", "--angles", "0:30:10", "--png", str(png)], MPLBACKEND="nope")
    err = [ln for ln in p.stderr.decode().splitlines() if ln.strip()]
    assert p.returncode == 0 and len(err) == 1, err
    assert "MPLBACKEND='nope'" in err[0] and "Agg" in err[0]
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_an_unwritable_matplotlib_config_dir_is_silent(tmp_path):
    """A home that cannot be written (here a file): matplotlib gets a per-user temporary
    configuration directory, and prints nothing."""
    home = tmp_path / "home"
    home.write_text("not a directory")
    png = tmp_path / "h.png"
    p = _hullsim(
        ["gz", "box-2to1", "--angles", "0:30:10", "--png", str(png)],
        HOME=str(home),
        XDG_CONFIG_HOME="",
        MPLCONFIGDIR="",
    )
    assert p.returncode == 0 and not p.stderr.strip(), p.stderr.decode()
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_a_bundled_hull_reads_under_an_ascii_locale():
    """The bundled hull files hold non-ASCII text (degree signs): read as UTF-8 whatever
    the locale (they were read in the locale's encoding: a UnicodeDecodeError)."""
    r = _hullsim(
        ["gz", "box-2to1", "--angles", "0:10:10"],
        LC_ALL="C", LANG="C", PYTHONUTF8="0", PYTHONCOERCECLOCALE="0",
    )  # fmt: skip
    out, err = r.stdout.decode("ascii", "replace"), r.stderr.decode("ascii", "replace")
    assert r.returncode == 0 and "box-2to1: GM" in out and "Traceback" not in err


def test_an_unwritable_numba_cache_dir_is_warned_and_replaced(tmp_path):
    """A NUMBA_CACHE_DIR that cannot be written (here a file) made numba fail at its first
    cached kernel ("no locator available"); hullsim's own cache is used, with one line."""
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("x")
    r = _hullsim(["hydrostatics", "box-2to1"], NUMBA_CACHE_DIR=str(blocker))
    err = r.stderr.decode()
    assert r.returncode == 0 and b"mass" in r.stdout
    assert len(err.strip().splitlines()) == 1 and "cannot be written" in err
