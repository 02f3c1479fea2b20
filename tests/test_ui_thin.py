"""The command line only parses, calls and prints (issue 11): no function of
``hullsim/ui/`` is longer than :data:`MAX_LINES`, and the public API is typed and
documented.

Function length is counted with :mod:`ast` from ``def`` to the last line of the body
(decorators left out, docstring and blank lines in).
"""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import pytest

import hullsim

UI = Path(__file__).resolve().parents[1] / "hullsim" / "ui"
MAX_LINES = 60
#: Not yet thin: their science moves to the library with the model registry (issue 11,
#: items 3 and 5); the lead removes this exemption when it does.
EXEMPT = {"cmd_motion.py", "cmd_validate.py"}


def long_functions(path: Path, limit: int = MAX_LINES) -> list[str]:
    """``file:line name (n lines)`` of every function in ``path`` longer than ``limit``."""
    tree = ast.parse(path.read_text(), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            n = node.end_lineno - node.lineno + 1
            if n > limit:
                out.append(f"{path.name}:{node.lineno} {node.name} ({n} lines)")
    return out


def test_no_long_function_in_ui():
    files = [p for p in sorted(UI.glob("*.py")) if p.name not in EXEMPT]
    assert len(files) >= 5
    found = [f for p in files for f in long_functions(p)]
    assert not found, f"functions over {MAX_LINES} lines in hullsim/ui: {found}"


def test_the_check_finds_a_long_function(tmp_path):
    body = "".join(f"    x{i} = {i}\n" for i in range(MAX_LINES))
    (tmp_path / "m.py").write_text(f"def ok():\n    pass\n\n\ndef f():\n{body}")
    assert long_functions(tmp_path / "m.py") == [f"m.py:5 f ({MAX_LINES + 1} lines)"]


API = [n for n in hullsim.__all__ if n not in ("HullsimError", "__version__")]
#: Documented in prose, not yet with numpy sections (hull.py, hydrostatics.py, outside this issue's
#: files); the lead removes this exemption when they get them.
PROSE_DOCSTRINGS = {"list_hulls", "particulars", "upright"}


@pytest.mark.parametrize("name", API)
def test_public_api_is_typed_and_documented(name):
    """Each function of ``hullsim.__all__`` resolves lazily, has type hints on its
    parameters and return, and a numpy docstring with Parameters and Returns."""
    fn = getattr(hullsim, name)
    assert callable(fn) and fn.__name__ == name
    sig = inspect.signature(fn)
    untyped = [p for p in sig.parameters if sig.parameters[p].annotation is inspect.Parameter.empty]
    assert not untyped, f"{name}: parameters without type hints {untyped}"
    assert sig.return_annotation is not inspect.Signature.empty, f"{name}: no return type"
    doc = inspect.getdoc(fn) or ""
    assert doc, f"{name}: no docstring"
    if name in PROSE_DOCSTRINGS:
        return
    if sig.parameters:
        assert "Parameters\n----------" in doc, f"{name}: no Parameters section"
    if sig.return_annotation not in (None, "None"):
        assert "Returns\n-------" in doc, f"{name}: no Returns section"


def test_the_command_line_stays_light():
    """Registering every command imports neither numba nor numpy (``hullsim --help``)."""
    import subprocess
    import sys

    code = (
        "import sys; from hullsim.ui.cli import build_parser; build_parser(); "
        "print(sorted(m for m in ('numba', 'numpy', 'scipy') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
