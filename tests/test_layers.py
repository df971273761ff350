"""The package's import structure: no import cycle, one-way layers, world at the bottom.

The graph is read from the source with ``ast`` (nothing is imported): an edge ``a -> b``
for every ``import coactive_torch.b`` / ``from coactive_torch.b import x`` in module ``a``
(``from coactive_torch.p import m`` with ``m`` a submodule of package ``p`` counts as
``a -> p.m``). Imports under ``if TYPE_CHECKING:`` count too. Run as a script to print the
module-level cycles and, separately, the cycles that imports inside functions add.
"""

from __future__ import annotations

import ast
import functools
import sys
from pathlib import Path

PACKAGE = "coactive_torch"
ROOT = Path(__file__).resolve().parents[1] / PACKAGE
UPPER_LAYERS = (
    "planning",
    "language",
    "feedback",
    "attribution",
    "learning",
    "metrics",
    "experiments",
)
"""What ``coactive_torch.world`` must not import."""


def module_names() -> dict[str, Path]:
    """Every module of the package by dotted name.

    A package by its own name, for its ``__init__.py``.
    """
    out = {}
    for f in sorted(ROOT.rglob("*.py")):
        parts = f.relative_to(ROOT.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = f
    return out


def _resolve(target: str, names: dict[str, Path]) -> str | None:
    """The known module ``target`` names, or its nearest known parent package."""
    while target and target not in names:
        target = target.rpartition(".")[0]
    return target or None


def import_graph(*, function_level: bool) -> dict[str, set[str]]:
    """Edges ``module -> imported modules`` of the package.

    Args:
        function_level: Count only imports inside functions (else only the others).
    """
    return _import_graphs()[function_level]


def _imports(tree: ast.AST) -> list[tuple[ast.Import | ast.ImportFrom, bool]]:
    """Every import statement of ``tree`` and whether it is inside a function or lambda."""
    found: list[tuple[ast.Import | ast.ImportFrom, bool]] = []
    todo: list[tuple[ast.AST, bool]] = [(tree, False)]
    while todo:
        node, inside = todo.pop()
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            found.append((node, inside))
        nested = inside or isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
        todo.extend((child, nested) for child in ast.iter_child_nodes(node))
    return found


@functools.cache  # the source does not change during a test session; parsed once
def _import_graphs() -> dict[bool, dict[str, set[str]]]:
    names = module_names()
    graphs: dict[bool, dict[str, set[str]]] = {
        level: {m: set() for m in names} for level in (False, True)
    }
    for mod, path in names.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        is_package = path.name == "__init__.py"
        for node, inside in _imports(tree):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            else:
                base = node.module or ""
                if node.level:
                    pkg = mod if is_package else mod.rpartition(".")[0]
                    for _ in range(node.level - 1):
                        pkg = pkg.rpartition(".")[0]
                    base = f"{pkg}.{base}" if base else pkg
                for a in node.names:
                    sub = f"{base}.{a.name}"
                    targets.append(sub if sub in names else base)
            for t in targets:
                if t == PACKAGE or t.startswith(PACKAGE + "."):
                    r = _resolve(t, names)
                    if r is not None and r != mod:
                        graphs[inside][mod].add(r)
    return graphs


def find_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    counter = [0]
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10 * len(graph) + 100))

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(out)


def test_no_import_cycle():
    cycles = find_cycles(import_graph(function_level=False))
    assert not cycles, f"module-level import cycles: {cycles}"


def test_world_imports_nothing_above_it():
    graph = import_graph(function_level=False)
    inner = import_graph(function_level=True)
    bad = sorted(
        (m, t)
        for g in (graph, inner)
        for m, ts in g.items()
        if m == f"{PACKAGE}.world" or m.startswith(f"{PACKAGE}.world.")
        for t in ts
        if any(t == f"{PACKAGE}.{u}" or t.startswith(f"{PACKAGE}.{u}.") for u in UPPER_LAYERS)
    )
    assert not bad, f"world imports upper layers: {bad}"


LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors",),
    ("yaml_io", "atomic_io", "memo", "gc_tuning", "checks"),
    ("world",),
    ("data",),
    ("metrics", "planning"),
    ("language",),
    ("feedback", "attribution"),
    ("learning",),
    ("experiments", "config_schema"),
    ("train", "eval", "serve"),
)
"""The layers of ``docs/design.md``'s picture, bottom first.

A part imports only from lower layers."""


def _part(module: str) -> str:
    """The top-level part a module is in (``coactive_torch.planning.ompl.arm`` → ``planning``)."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def test_parts_import_only_from_lower_layers():
    """docs/design.md's picture holds for every import, at module level and inside functions."""
    tier = {part: i for i, layer in enumerate(LAYERS) for part in layer}
    names = module_names()
    unplaced = sorted({_part(m) for m in names} - set(tier) - {PACKAGE})
    assert not unplaced, (
        f"parts missing from LAYERS (and from docs/design.md's picture): {unplaced}"
    )
    bad = sorted(
        (m, t)
        for g in (import_graph(function_level=False), import_graph(function_level=True))
        for m, ts in g.items()
        for t in ts
        if _part(m) != _part(t) and _part(m) != PACKAGE and tier.get(_part(t), -1) >= tier[_part(m)]
    )
    assert not bad, f"imports that go sideways or up: {bad}"
    design = (ROOT.parent / "docs" / "design.md").read_text(encoding="utf-8")
    for layer in LAYERS:
        assert " · ".join(layer) in design, (
            f"docs/design.md's layer picture lacks the row {' · '.join(layer)}"
        )


if __name__ == "__main__":
    top = import_graph(function_level=False)
    print("module-level cycles:", find_cycles(top) or "none")
    inner = import_graph(function_level=True)
    both = {m: top[m] | inner[m] for m in top}
    extra = [c for c in find_cycles(both) if c not in find_cycles(top)]
    print("cycles that function-level imports add:", extra or "none")
