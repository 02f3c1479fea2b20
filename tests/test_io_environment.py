"""The environment a command runs in: an ASCII locale, matplotlib's backend and
configuration directory, and numba's cache directory, each giving a result (and at most
one warning line) rather than a traceback."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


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


def test_a_bundled_hull_reads_under_an_ascii_locale():
    """The bundled hull files hold non-ASCII text (degree signs): read as UTF-8 whatever
    the locale (they were read in the locale's encoding: a UnicodeDecodeError)."""
    r = _hullsim(
        ["gz", "box-2to1", "--angles", "0:10:10"],
        LC_ALL="C", LANG="C", PYTHONUTF8="0", PYTHONCOERCECLOCALE="0",
    )  # fmt: skip
    out, err = r.stdout.decode("ascii", "replace"), r.stderr.decode("ascii", "replace")
    assert r.returncode == 0 and "box-2to1: GM" in out and "Traceback" not in err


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


def test_an_unwritable_numba_cache_dir_is_warned_and_replaced(tmp_path):
    """A NUMBA_CACHE_DIR that cannot be written (here a file) made numba fail at its first
    cached kernel ("no locator available"); hullsim's own cache is used, with one line."""
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("x")
    r = _hullsim(["hydrostatics", "box-2to1"], NUMBA_CACHE_DIR=str(blocker))
    err = r.stderr.decode()
    assert r.returncode == 0 and b"mass" in r.stdout
    assert len(err.strip().splitlines()) == 1 and "cannot be written" in err
