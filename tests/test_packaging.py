"""The wheel carries hulls/ and viz/; README's commands and .ci/run agree."""

from __future__ import annotations

import re
import subprocess
import sys
import venv
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _readme_commands() -> list[str]:
    text = (REPO / "README.md").read_text()
    return re.findall(r"```bash\n(.+?)\n```", text)[:2]


def test_readme_starts_with_the_two_commands():
    install, tests = _readme_commands()
    assert install.startswith("pip install") and "hullsim " in install
    assert "pytest" in tests
    # .ci/run runs exactly the README's test command (after its own install and lint)
    ci = (REPO / ".ci" / "run").read_text()
    test_cmd = tests.split("&&")[-1].strip()
    assert test_cmd in ci.splitlines(), (test_cmd, ci)


@pytest.mark.slow
def test_wheel_installs_and_runs_from_an_empty_directory(tmp_path):
    """Build the wheel, install it in a fresh venv, run `hullsim hulls` elsewhere."""
    dist = tmp_path / "dist"
    subprocess.run(
        [sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(REPO)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    wheel = next(dist.glob("hullsim-*.whl"))
    env_dir = tmp_path / "venv"
    # the dependencies come from this interpreter's site-packages; hullsim from the wheel
    venv.create(env_dir, system_site_packages=True, with_pip=True)
    py = env_dir / "bin" / "python"
    subprocess.run(
        [str(py), "-m", "pip", "install", "-q", "--no-deps", str(wheel)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    empty = tmp_path / "empty"
    empty.mkdir()
    where = subprocess.run(
        [
            str(py),
            "-c",
            "import hullsim, viz, hullsim.hulls; print(hullsim.__file__); print(viz.__file__)",
        ],
        cwd=empty,
        capture_output=True,
        text=True,
        check=True,
    )
    for line in where.stdout.split():
        assert str(env_dir) in line, where.stdout  # not the checkout's editable install
    out = subprocess.run(
        [str(env_dir / "bin" / "hullsim"), "hulls"],
        cwd=empty,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stderr
    for name in ("box-2to1", "box-wide", "semicircle", "vee", "trawler", "wigley", "catamaran"):
        assert name in out.stdout
    gz = subprocess.run(
        [
            str(env_dir / "bin" / "hullsim"),
            "gz",
            "wigley",
            "--angles",
            "0:30:10",
            "--png",
            "wigley.png",
        ],
        cwd=empty,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert gz.returncode == 0, gz.stderr
    assert (empty / "wigley.png").stat().st_size > 1000
