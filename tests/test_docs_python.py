"""The documentation's code: every ```python block of README.md and docs/*.md runs as it
stands, docs/python-api.md shows each function of ``hullsim.__all__``, and the hull file
of docs/hulls.md loads (the command lines are parsed by tests/test_docs_links.py).

The blocks run in order, each in a fresh namespace (so that each is complete as a reader
would copy it), in a temporary working directory; a block that raises fails the test with
its file, number and first line.  The examples are sized to run in well under a few
seconds each once numba's cache is warm.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import hullsim

ROOT = Path(__file__).resolve().parents[1]
#: every page whose Python is run: README and the user guide
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
API = ROOT / "docs" / "python-api.md"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


def python_blocks(text: str) -> list[str]:
    """The bodies of the ```python blocks of a Markdown text, in order."""
    return [m.group(1) for m in BLOCK.finditer(text)]


BLOCKS = [
    (page.relative_to(ROOT).as_posix(), i, code)
    for page in PAGES
    for i, code in enumerate(python_blocks(page.read_text()))
]


def test_blocks_are_found():
    """The extraction itself: two blocks, other languages and unclosed fences left out."""
    text = "a\n```python\nx = 1\n```\n```bash\nls\n```\n```python\ny = 2\n\nz = 3\n```\n"
    assert python_blocks(text) == ["x = 1\n", "y = 2\n\nz = 3\n"]
    assert python_blocks("```python\nx = 1\n") == []
    assert len(python_blocks(API.read_text())) >= 7  # one a topic


@pytest.mark.parametrize(
    ("page", "i", "block"), BLOCKS, ids=[f"{p}-block{i}" for p, i, _ in BLOCKS]
)
def test_docs_python_block_runs(page, i, block, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code = compile(block, f"{page} python block {i}", "exec")
    namespace: dict = {"__name__": f"docs_block_{i}"}
    exec(code, namespace)  # noqa: S102  (the documentation's own examples)
    ran = capsys.readouterr().out
    assert ran.strip(), f"{page} block {i} printed nothing: its results are not shown"


def test_every_api_function_has_an_example():
    """Each public function is called as ``hullsim.NAME(`` in docs/python-api.md."""
    code = "\n".join(python_blocks(API.read_text()))
    names = [n for n in hullsim.__all__ if n not in ("HullsimError", "__version__")]
    missing = [n for n in names if f"hullsim.{n}(" not in code]
    assert not missing, f"no example in docs/python-api.md of {missing}"


def test_the_hull_file_example_loads_and_floats_as_its_closed_form(tmp_path):
    """docs/hulls.md's ```toml block is a hull file: a 10 x 7 m box section at draught
    5 m, KG 3.6 m, whose wall-sided GM is KB + BM - KG = T/2 + B^2/(12 T) - KG."""
    (toml,) = re.findall(
        r"^```toml\n(.*?)^```", (ROOT / "docs" / "hulls.md").read_text(), re.S | re.M
    )
    path = tmp_path / "example.toml"
    path.write_text(toml)
    hull = hullsim.load_hull(str(path))
    exact = 5.0 / 2 + 10.0**2 / (12 * 5.0) - 3.6
    # the clip is exact for a polygon and the balance converges to 1e-12: rounding only
    assert hullsim.upright(hull).gm == pytest.approx(exact, abs=1e-9)
