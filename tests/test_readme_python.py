"""README's Python: every ```python block of README.md runs as it stands, and the
"Python API" section shows each function of ``hullsim.__all__``.

The blocks run in order, each in a fresh namespace (so that each is complete as a reader
would copy it), in a temporary working directory; a block that raises fails the test with
its number and first line.  The examples are sized to run in well under a few seconds
each once numba's cache is warm.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import hullsim

README = Path(__file__).resolve().parents[1] / "README.md"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


def python_blocks(text: str) -> list[str]:
    """The bodies of the ```python blocks of a Markdown text, in order."""
    return [m.group(1) for m in BLOCK.finditer(text)]


def api_section(text: str) -> str:
    """README's "Python API" section (up to the next heading of the same level or above)."""
    start = text.index("### Python API\n")
    body = start + len("### Python API\n")
    nxt = re.search(r"^#{1,3} ", text[body:], re.M)
    return text[start : body + nxt.start()] if nxt else text[start:]


BLOCKS = python_blocks(README.read_text())


def test_blocks_are_found():
    """The extraction itself: two blocks, other languages and unclosed fences left out."""
    text = "a\n```python\nx = 1\n```\n```bash\nls\n```\n```python\ny = 2\n\nz = 3\n```\n"
    assert python_blocks(text) == ["x = 1\n", "y = 2\n\nz = 3\n"]
    assert python_blocks("```python\nx = 1\n") == []
    assert len(python_blocks(api_section(README.read_text()))) >= 7  # one a topic


@pytest.mark.parametrize("i", range(len(BLOCKS)), ids=lambda i: f"block{i}")
def test_readme_python_block_runs(i, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code = compile(BLOCKS[i], f"README.md python block {i}", "exec")
    namespace: dict = {"__name__": f"readme_block_{i}"}
    exec(code, namespace)  # noqa: S102  (README's own examples)
    ran = capsys.readouterr().out
    assert ran.strip(), f"block {i} printed nothing: its results are not shown"


def test_every_api_function_has_a_readme_example():
    """Each public function is called as ``hullsim.NAME(`` in the Python API section."""
    section = api_section(README.read_text())
    code = "\n".join(python_blocks(section))
    names = [n for n in hullsim.__all__ if n not in ("HullsimError", "__version__")]
    missing = [n for n in names if f"hullsim.{n}(" not in code]
    assert not missing, f"no README example of {missing}"
