"""Every file and every hullsim object a docstring or comment cites exists."""

from __future__ import annotations

import importlib
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SOURCES = sorted([*(REPO / "hullsim").rglob("*.py"), *(REPO / "viz").rglob("*.py")])
PATH = re.compile(r"\b((?:tests|hullsim|viz|hulls)/[\w/.-]+\.(?:py|toml))\b")
OBJECT = re.compile(r":(?:mod|func|class|data|meth|attr):`~?(hullsim\.[\w.]+)`")


def _resolves(dotted: str) -> bool:
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ModuleNotFoundError:
            continue
        for name in parts[cut:]:
            if not hasattr(obj, name):
                # a dataclass field or an attribute set in __init__ is not a class attribute
                annotations = getattr(obj, "__annotations__", {})
                return name in annotations or name in getattr(obj, "__dataclass_fields__", {})
            obj = getattr(obj, name)
        return True
    return False


def test_cited_files_exist():
    missing = [
        f"{src.relative_to(REPO)}: {m}"
        for src in SOURCES
        for m in PATH.findall(src.read_text())
        if not (REPO / m).exists()
    ]
    assert missing == []


def test_cited_objects_exist():
    missing = [
        f"{src.relative_to(REPO)}: {m}"
        for src in SOURCES
        for m in set(OBJECT.findall(src.read_text()))
        if not _resolves(m)
    ]
    assert missing == []


def test_no_citation_of_notes_outside_the_repository():
    cited = [str(s.relative_to(REPO)) for s in SOURCES if "design notes" in s.read_text()]
    assert cited == []
