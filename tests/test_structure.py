"""The shape of the package: its import graph runs one way (no cycle), modules stay small,
private helpers stay in their file, and nothing cites a file outside the repository.

The graph is built from the modules' own import statements (at the top and inside
functions alike: an import deferred into a function still ties two modules together).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "aepromp"
#: The longest module (lines); a module that grows past it becomes a package.
MAX_LINES = 500


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def imported_names(name: str, path: Path) -> list[tuple[str, str | None]]:
    """(module, imported name or None) of every import of the package in ``path``."""
    is_package = path.name == "__init__.py"
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(alias.name, None) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".") if is_package else name.split(".")[:-1]
                base = base[: len(base) - node.level + 1]
                module = ".".join([*base, node.module] if node.module else base)
            else:
                module = node.module or ""
            found += [(module, alias.name) for alias in node.names]
    return [(m, n) for m, n in found if m == "aepromp" or m.startswith("aepromp.")]


def imported_modules(name: str, path: Path) -> set[str]:
    """The modules of the package that ``path`` imports (``from pkg import module`` counts
    as importing the module)."""
    targets = set()
    for module, imported in imported_names(name, path):
        submodule = f"{module}.{imported}" if imported else None
        targets.add(submodule if submodule in MODULES else module)
    return {t for t in targets if t in MODULES and t != name}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` (its modules in order, the first repeated), or None."""
    state: dict[str, str] = {}

    def visit(node: str, path: list[str]) -> list[str] | None:
        state[node] = "open"
        for target in sorted(graph.get(node, ())):
            if state.get(target) == "open":
                return [*path[path.index(target) :], target]
            if target not in state and (cycle := visit(target, [*path, target])):
                return cycle
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state and (cycle := visit(node, [node])):
            return cycle
    return None


def test_the_cycle_finder_finds_a_cycle_and_accepts_a_tree() -> None:
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) is None


def test_the_import_graph_of_the_package_has_no_cycle() -> None:
    graph = {name: imported_modules(name, path) for name, path in MODULES.items()}
    assert len(graph) > 60 and any(graph.values())
    assert find_cycle(graph) is None, f"import cycle: {' -> '.join(find_cycle(graph))}"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_exceeds_the_line_limit(name: str) -> None:
    lines = len(MODULES[name].read_text(encoding="utf-8").splitlines())
    assert lines <= MAX_LINES, f"{name} has {lines} lines; split it into a package"


def test_no_private_helper_is_imported_across_files() -> None:
    crossing = [
        f"{name} imports {module}.{imported}"
        for name, path in MODULES.items()
        for module, imported in imported_names(name, path)
        if imported and imported.startswith("_") and not imported.startswith("__")
    ]
    assert not crossing, crossing


def test_no_file_cites_a_file_outside_the_repository() -> None:
    folders = ("src", "workflow", "tests", "benchmarks", "config", "docs")
    texts = [p for folder in folders for p in (ROOT / folder).rglob("*")
             if p.is_file() and p.suffix in {".py", ".smk", ".yaml", ".md", ".rst", ".tsv"}
             and p != Path(__file__)]  # fmt: skip
    citing = [str(p.relative_to(ROOT)) for p in texts
              if any(s in p.read_text(encoding="utf-8", errors="replace")
                     for s in ("DESIGN.md", "../shared"))]  # fmt: skip
    assert not citing, citing
