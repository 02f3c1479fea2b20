"""docs/errors-and-limits.md's table of limits is the table ``hullsim.limits`` defines."""

from __future__ import annotations

import re
from pathlib import Path

from hullsim import limits

PAGE = Path(__file__).resolve().parents[1] / "docs" / "errors-and-limits.md"


def test_docs_list_every_limit_as_defined():
    text = PAGE.read_text()
    block = re.search(r"<!-- limits:begin -->\n(.*?)<!-- limits:end -->", text, re.S)
    assert block, "docs/errors-and-limits.md has no limits table between its markers"
    assert block.group(1) == limits.markdown_table(), "regenerate: python -m hullsim.limits"
    for lim in limits.defined():  # each limit once, with its values
        assert block.group(1).count(f"| {lim.name} |") == 1, lim.name


def test_no_limit_is_defined_twice():
    """A second definition of a name would silently replace the first limit."""
    import ast

    tree = ast.parse(Path(limits.__file__).read_text())
    names = [t.id for node in tree.body if isinstance(node, ast.Assign) for t in node.targets]
    assert sorted({n for n in names if names.count(n) > 1}) == []
