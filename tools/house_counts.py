"""Print the counts by which the package's shape is measured (run ``python tools/house_counts.py``).

Read from the source with :mod:`ast` alone (nothing of hullsim is imported, so a broken
module still counts):

- modules of ``hullsim/`` over 800 lines;
- functions with 10 or more and with 13 or more parameters (``self``/``cls`` of a method
  not counted, ``*args``/``**kwargs`` counted), the compiled kernels of ``hullsim/core``
  (functions decorated by numba) marked as kernel entry points;
- parameters named ``names`` (a table of command-line flags handed to the library);
- call sites of ``check_hull(``;
- imports of the package (``hullsim`` or relative) inside its functions;
- README.md's lines.

Each count is one line ``<label>: <number>``, followed by the items counted (indented), so
a test can check that every count is printed and a reviewer can read what was counted.
"""

from __future__ import annotations

import ast
import sys
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("hullsim",)
LONG_MODULE = 800
MANY_PARAMETERS = (10, 13)


def modules() -> list[Path]:
    """Every Python file of the package, in a stable order."""
    return sorted(p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py"))


def rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


FunctionNode = ast.FunctionDef | ast.AsyncFunctionDef


def functions(tree: ast.AST) -> Iterator[tuple[FunctionNode, bool]]:
    """Every function of a module (nested and methods too), and whether it is a method."""

    def walk(node: ast.AST, in_class: bool) -> Iterator[tuple[FunctionNode, bool]]:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, FunctionNode):
                yield child, in_class
                yield from walk(child, False)
            elif isinstance(child, ast.ClassDef):
                yield from walk(child, True)
            else:
                yield from walk(child, in_class)

    yield from walk(tree, False)


def parameters(fn: FunctionNode, method: bool) -> list[str]:
    a = fn.args
    names = [x.arg for x in (*a.posonlyargs, *a.args)]
    is_static = any(isinstance(d, ast.Name) and d.id == "staticmethod" for d in fn.decorator_list)
    if method and not is_static and names and names[0] in ("self", "cls"):
        names = names[1:]
    names += [x.arg for x in a.kwonlyargs]
    names += [x.arg for x in (a.vararg, a.kwarg) if x is not None]
    return names


def is_kernel(path: Path, fn: FunctionNode) -> bool:
    """A compiled kernel of hullsim/core: decorated by numba (``@nb.njit(...)`` and kin)."""
    if rel(path).split("/")[:2] != ["hullsim", "core"]:
        return False
    for d in fn.decorator_list:
        target = d.func if isinstance(d, ast.Call) else d
        text = ast.unparse(target)
        if text.startswith(("nb.", "numba.")) or text in ("njit", "jit", "vectorize"):
            return True
    return False


def imports_package(node: ast.Import | ast.ImportFrom) -> bool:
    if isinstance(node, ast.ImportFrom):
        mod = node.module or ""
        return node.level > 0 or mod.split(".")[0] in PACKAGES
    return any(alias.name.split(".")[0] in PACKAGES for alias in node.names)


def function_level_imports(fn: FunctionNode) -> Iterator[ast.Import | ast.ImportFrom]:
    """Imports of the package in a function's own body (a nested function's are its own)."""

    def walk(node: ast.AST) -> Iterator[ast.Import | ast.ImportFrom]:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, FunctionNode | ast.ClassDef):
                continue
            if isinstance(child, ast.Import | ast.ImportFrom) and imports_package(child):
                yield child
            yield from walk(child)

    yield from walk(fn)


def calls_named(tree: ast.AST, name: str) -> Iterator[ast.Call]:
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            called = f.id if isinstance(f, ast.Name) else getattr(f, "attr", None)
            if called == name:
                yield node


def report(detail: bool = True) -> list[str]:
    """The counts' lines (with the items counted, indented, where ``detail``)."""
    long_modules: list[str] = []
    many: dict[int, list[str]] = {n: [] for n in MANY_PARAMETERS}
    kernels_many: dict[int, int] = {n: 0 for n in MANY_PARAMETERS}
    n_functions = 0
    names_params: list[str] = []
    check_hull_calls: list[str] = []
    local_imports: list[str] = []
    for path in modules():
        text = path.read_text(encoding="utf-8")
        n_lines = len(text.splitlines())
        if n_lines > LONG_MODULE:
            long_modules.append(f"{rel(path)} {n_lines}")
        tree = ast.parse(text, filename=str(path))
        for fn, method in functions(tree):
            n_functions += 1
            params = parameters(fn, method)
            kernel = is_kernel(path, fn)
            where = f"{rel(path)}:{fn.lineno} {fn.name}"
            for n in MANY_PARAMETERS:
                if len(params) >= n:
                    many[n].append(f"{where} {len(params)}" + (" (kernel entry)" if kernel else ""))
                    kernels_many[n] += kernel
            if "names" in params:
                names_params.append(where)
            for imp in function_level_imports(fn):
                local_imports.append(f"{rel(path)}:{imp.lineno} in {fn.name}")
        for call in calls_named(tree, "check_hull"):
            check_hull_calls.append(f"{rel(path)}:{call.lineno}")
    readme = ROOT / "README.md"
    readme_lines = len(readme.read_text(encoding="utf-8").splitlines()) if readme.exists() else 0

    lines: list[str] = []

    def count(label: str, items: list[str], extra: str = "") -> None:
        lines.append(f"{label}: {len(items)}{extra}")
        if detail:
            lines.extend(f"    {item}" for item in items)

    count(f"modules over {LONG_MODULE} lines", long_modules)
    for n in MANY_PARAMETERS:
        outside = len(many[n]) - kernels_many[n]
        count(
            f"functions with >= {n} parameters",
            many[n],
            f" of {n_functions} ({kernels_many[n]} kernel entry points, {outside} outside)",
        )
    count("names= parameters", names_params)
    count("check_hull( call sites", check_hull_calls)
    count("function-level imports within the package", local_imports)
    lines.append(f"README lines: {readme_lines}")
    return lines


def main(argv: list[str]) -> int:
    print("\n".join(report(detail="--brief" not in argv)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
