"""README.md, CHANGELOG.md and docs/*.md: every relative link and #anchor resolves, no
heading names an issue, and every ``hullsim`` command line they show parses.

Anchors are GitHub's: the heading in lower case, punctuation other than ``-`` and ``_``
dropped, spaces as hyphens, a repeated heading suffixed ``-1``, ``-2``...  The command
lines (console blocks' ``$ hullsim ...`` lines, README's table of examples) are parsed by
the command line's own parser, not run: a misspelt or removed option fails here.
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from hullsim.ui.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", ROOT / "CHANGELOG.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^```.*?^```", re.S | re.M)
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^(#{1,6}) (.+)$", re.M)


def prose(text: str) -> str:
    """The text outside fenced code blocks (a ``#`` comment in a block is no heading)."""
    return FENCE.sub("", text)


def slug(heading: str) -> str:
    """GitHub's anchor of a heading's text."""
    text = re.sub(r"`|\*\*|\*", "", heading).strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path: Path) -> set[str]:
    """Every anchor of a Markdown page, repeated headings numbered as GitHub numbers them."""
    seen: dict[str, int] = {}
    out = set()
    for m in HEADING.finditer(prose(path.read_text())):
        s = slug(m.group(2))
        n = seen.get(s, 0)
        out.add(s if n == 0 else f"{s}-{n}")
        seen[s] = n + 1
    return out


def test_slug_is_githubs():
    """Three headings of these pages with GitHub's anchors, written out by hand."""
    assert slug("Free trim and GZ in waves") == "free-trim-and-gz-in-waves"
    assert slug("How the hydrostatics is computed, and how well") == (
        "how-the-hydrostatics-is-computed-and-how-well"
    )
    assert slug("Head and oblique seas: the reduction in waves along the hull") == (
        "head-and-oblique-seas-the-reduction-in-waves-along-the-hull"
    )


LINKS = [
    (page, target)
    for page in PAGES
    for target in LINK.findall(prose(page.read_text()))
    if not re.match(r"[a-z]+:", target)  # http(s), mailto: not checked here
]


@pytest.mark.parametrize(("page", "target"), LINKS, ids=[f"{p.name}->{t}" for p, t in LINKS])
def test_link_resolves(page, target):
    file, _, anchor = target.partition("#")
    dest = (page.parent / file).resolve() if file else page
    assert dest.exists(), f"{page.name}: {target}: no such file"
    if anchor:
        assert dest.suffix == ".md", f"{page.name}: {target}: an anchor into a non-page"
        assert anchor in anchors(dest), f"{page.name}: {target}: no such heading"


def test_every_page_is_linked_from_the_index():
    index = (ROOT / "docs" / "index.md").read_text()
    pages = {p.name for p in (ROOT / "docs").glob("*.md")} - {"index.md"}
    assert pages, "docs/ holds no pages"
    assert sorted(p for p in pages if f"]({p})" not in index) == []


def test_no_heading_names_an_issue():
    """The guide is by subject: what changed when is the CHANGELOG's (its headings may)."""
    named = [
        (page.name, m.group(2))
        for page in PAGES
        if page.name != "CHANGELOG.md"
        for m in HEADING.finditer(prose(page.read_text()))
        if re.search(r"\bissue\b", m.group(2), re.I)
    ]
    assert named == []


def command_lines(text: str) -> list[str]:
    """``hullsim`` command lines: console blocks' ``$ hullsim`` lines and bash blocks'
    ``hullsim`` lines (continued by a trailing backslash, comments cut), and the examples
    in a table's backquoted cells."""
    lines = []
    for lang, block in re.findall(r"^```(console|bash)\n(.*?)^```", text, re.S | re.M):
        joined = re.sub(r"\s*\\\n\s*", " ", block)
        for ln in joined.splitlines():
            if lang == "console" and ln.startswith("$ hullsim "):
                ln = ln[2:]
            if ln.startswith("hullsim "):
                lines.append(ln.split(" #", 1)[0].strip())
    for row in re.findall(r"^\|.*\|$", prose(text), re.M):
        lines += re.findall(r"`(hullsim [^`]+)`", row)
    return lines


COMMANDS = [
    (page.name, cmd)
    for page in PAGES
    for cmd in command_lines(page.read_text())
    if "..." not in cmd  # an elided line ("hullsim simulate ... --rrd run.rrd") is no command
]


def test_command_lines_are_found():
    text = (
        "```console\n$ hullsim gz a --angles 0:9:3   # x\n$ rerun a.rrd\n"
        "$ hullsim simulate a \\\n      --json\n```\n```bash\nhullsim basin  # b\npip x\n```\n"
        "| `hulls` | `hullsim hulls` |\n"
    )
    assert command_lines(text) == [
        "hullsim gz a --angles 0:9:3",
        "hullsim simulate a --json",
        "hullsim basin",
        "hullsim hulls",
    ]
    assert len(COMMANDS) >= 40  # README's table alone has 14


@pytest.mark.parametrize(("page", "cmd"), COMMANDS, ids=[f"{p}: {c}" for p, c in COMMANDS])
def test_documented_command_parses(page, cmd):
    argv = shlex.split(cmd)[1:]
    try:
        build_parser().parse_args(argv)
    except SystemExit as exc:  # argparse's way of refusing (status 2) or of --help (0)
        pytest.fail(f"{page}: `{cmd}` does not parse (exit {exc.code})")
