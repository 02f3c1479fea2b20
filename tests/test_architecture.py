"""Import contracts: data flows one way, hull file -> physics -> studies -> ui.

The layers (design notes, README's package map): ``hullsim.core`` holds the compiled
kernels and imports nothing of hullsim above it; the physics (``models``, ``dynamics``
and the modules beside them) never imports ``ui`` or ``viz``; only ``ui`` imports ``viz``
(lazily, inside functions, so that ``hullsim --help`` stays fast); ``viz`` draws and records
and never imports ``ui``.  The rules are checked on the source with :mod:`ast`, every
``import`` statement counted wherever it stands (top level or inside a function).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

#: (layer, forbidden import prefixes, why).  A layer is a dotted module prefix.
RULES: list[tuple[str, tuple[str, ...], str]] = [
    ("hullsim.core", ("hullsim.",), "the kernels import nothing of hullsim above them"),
    ("hullsim.models", ("hullsim.ui", "viz"), "the physics does not know the command line"),
    ("hullsim.dynamics", ("hullsim.ui", "viz"), "the studies do not know the command line"),
    ("viz", ("hullsim.ui",), "figures and recordings do not know the command line"),
]
#: Modules outside ``hullsim.ui`` that may import ``viz``: none.
VIZ_IMPORTERS = ("hullsim.ui", "viz")


def module_name(path: Path, root: Path) -> str:
    """Dotted name of ``path`` below ``root``: ``hullsim/ui/cli.py`` is ``hullsim.ui.cli``."""
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports_of(path: Path, name: str) -> list[tuple[int, str]]:
    """Every module ``path`` imports (absolute names; relative imports resolved)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                mod = ".".join([*base, node.module] if node.module else base)
            else:
                mod = node.module or ""
            # `from hullsim import ui` imports hullsim.ui
            found += [(node.lineno, f"{mod}.{a.name}") for a in node.names]
            found.append((node.lineno, mod))
    return found


def _matches(mod: str, prefix: str) -> bool:
    return mod == prefix.rstrip(".") or mod.startswith(
        prefix if prefix.endswith(".") else prefix + "."
    )


def violations(root: Path) -> list[str]:
    """Every import under ``root`` (a tree holding ``hullsim/`` and ``viz/``) that breaks a rule."""
    out: dict[tuple[str, int, str], str] = {}  # one report per statement and rule
    files = [p for top in ("hullsim", "viz") for p in sorted((root / top).rglob("*.py"))]
    for path in files:
        name = module_name(path, root)
        rel = str(path.relative_to(root))
        for line, mod in imports_of(path, name):
            broken = [
                why
                for layer, forbidden, why in RULES
                if _matches(name, layer)
                and not _matches(mod, layer)
                and any(_matches(mod, prefix) for prefix in forbidden)
            ]
            if _matches(mod, "viz") and not any(_matches(name, p) for p in VIZ_IMPORTERS):
                broken.append("only hullsim.ui imports viz")
            for why in broken:
                out.setdefault((rel, line, why), f"{rel}:{line} imports {mod}: {why}")
    return list(out.values())


def test_the_package_keeps_its_import_contracts():
    assert violations(REPO) == []


@pytest.mark.parametrize(
    ("module", "text", "rule"),
    [
        ("hullsim/core/kern.py", "from hullsim.errors import HullsimError\n", "kernels import"),
        ("hullsim/core/kern.py", "def f():\n    import hullsim.hull\n", "kernels import"),
        ("hullsim/models/m.py", "from hullsim.ui.common import emit\n", "command line"),
        ("hullsim/dynamics/d.py", "from ..ui import cli\n", "command line"),
        (
            "hullsim/hydrostatics.py",
            "def plot():\n    from viz.gz_plot import x\n",
            "only hullsim.ui",
        ),
        ("viz/fig.py", "import hullsim.ui.cli\n", "command line"),
    ],
)
def test_a_broken_import_is_caught(tmp_path, module, text, rule):
    """The checker itself: each kind of forbidden import, in a tree of its own, fails."""
    for pkg in ("hullsim", "hullsim/core", "hullsim/models", "hullsim/dynamics", "viz"):
        (tmp_path / pkg).mkdir(parents=True, exist_ok=True)
        (tmp_path / pkg / "__init__.py").write_text("")
    (tmp_path / module).write_text(text)
    found = violations(tmp_path)
    assert len(found) == 1 and rule in found[0], found
    # the same import where it is allowed is not a violation
    (tmp_path / module).unlink()
    (tmp_path / "hullsim" / "ui").mkdir()
    (tmp_path / "hullsim" / "ui" / "cmd.py").write_text(
        "from viz.gz_plot import x\nfrom hullsim.core import clip\nfrom hullsim.hull import Hull\n"
    )
    assert violations(tmp_path) == []
