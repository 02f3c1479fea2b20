"""Shared test fixtures: where the reference data lives, small hull factories."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("HULLSIM_SHARED", REPO.parent / "shared"))
DTMB = SHARED / "data" / "dtmb5415.stl"


@pytest.fixture(scope="session")
def dtmb_path() -> Path:
    if not DTMB.is_file():
        pytest.fail(f"reference mesh missing: {DTMB} (../shared/data beside the repository)")
    return DTMB


def write_hull(tmp_path: Path, name: str, text: str) -> Path:
    """Write a hull TOML file for a test and return its path."""
    p = tmp_path / f"{name}.toml"
    p.write_text(text)
    return p


#: The files whose tests take longest (a fresh venv and a wheel from the registry; the
#: capytaine GZ cross-check): run first, so that with ``-n auto --dist loadfile`` one
#: worker starts on them while the others share the rest, instead of their minutes
#: coming last.
SLOW_FILES = ("test_packaging.py", "test_dtmb5415.py")


def pytest_collection_modifyitems(items: list) -> None:
    """Put the tests of :data:`SLOW_FILES` first, in that order (a stable sort: the rest
    keep theirs)."""
    rank = {name: i for i, name in enumerate(SLOW_FILES)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))
