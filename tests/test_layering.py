"""Imports point one way: down the pipeline, never into ``cli``/``bench``, and without cycles.

The imports of every module under ``src/tango_planner`` are read with :mod:`ast` (all of them:
module level, inside functions and under ``TYPE_CHECKING``), so an import moved into a function
to hide a cycle or an upward dependency is found as well.

Layers, bottom to top (a package may import only packages of a lower rank, and itself)::

    base modules (errors, _rng, _format, the package __init__)
    scenes → robots → metrics → tt → sampling → clustering → regions → graph → io → mapping
    → planning → baselines, viz (independent of each other) → studies → service → bench → cli

``service`` (the HTTP planning service) is library code on top of planning; ``io`` (the
map-file format) sits below ``mapping`` because ``mapping`` saves and loads maps
through it; ``studies`` (the experiments behind ``tango demo``) is library code above every
stage; ``bench`` may import everything but ``cli``; ``cli`` may import anything.
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PKG = "tango_planner"

LAYERS: tuple[tuple[str, ...], ...] = (
    ("",),  # base modules directly under tango_planner/
    ("scenes",), ("robots",), ("metrics",), ("tt",), ("sampling",), ("clustering",), ("regions",),
    ("graph",), ("io",), ("mapping",), ("planning",), ("baselines", "viz"), ("studies",),
    ("service",), ("bench",), ("cli",),
)
RANK = {pkg: i for i, group in enumerate(LAYERS) for pkg in group}

# Violations in modules another branch owns (bench/query.py still formats through cli._common).
# Each entry must still be a violation — the test fails once it is fixed, so the entry is removed
# then.
PENDING_UPWARD: set[tuple[str, str]] = set()
PENDING_CYCLES: set[frozenset[str]] = set()


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted((SRC / PKG).rglob("*.py")):
        parts = path.relative_to(SRC).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _package(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1:
        return ""
    if len(parts) == 2 and (SRC / PKG / f"{parts[1]}.py").exists():
        return ""  # a base module such as tango_planner.errors
    return parts[1]


def _imports(module: str) -> set[str]:
    """The tango_planner modules that ``module`` imports anywhere in its source."""
    tree = ast.parse(MODULES[module].read_text(encoding="utf-8"))
    is_pkg = MODULES[module].name == "__init__.py"
    found: set[str] = set()
    for node in ast.walk(tree):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative import
                anchor = module.split(".")
                anchor = anchor if is_pkg else anchor[:-1]
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join([*anchor, *([base] if base else [])])
            names = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base
                     for a in node.names]
        for name in names:
            if name == PKG or name.startswith(PKG + "."):
                while name not in MODULES and "." in name:
                    name = name.rsplit(".", 1)[0]
                if name != module:
                    found.add(name)
    return found


GRAPH = {m: _imports(m) for m in MODULES}


def test_the_layer_table_covers_every_package():
    packages = {_package(m) for m in MODULES}
    assert packages <= set(RANK), f"packages without a layer: {sorted(packages - set(RANK))}"


def test_imports_run_down_the_layers_only():
    upward = set()
    for module, targets in GRAPH.items():
        mine = _package(module)
        for target in targets:
            theirs = _package(target)
            if theirs != mine and RANK[theirs] >= RANK[mine]:
                upward.add((module, target))
    assert upward - PENDING_UPWARD == set(), "imports that run up (or across) the layers:\n" + \
        "\n".join(f"  {a} -> {b}" for a, b in sorted(upward - PENDING_UPWARD))
    assert PENDING_UPWARD <= upward, \
        f"fixed, remove from PENDING_UPWARD: {sorted(PENDING_UPWARD - upward)}"


def test_no_library_module_imports_cli_or_bench():
    bad = sorted((m, t) for m, ts in GRAPH.items() for t in ts
                 if _package(m) not in ("cli", "bench") and _package(t) in ("cli", "bench"))
    assert bad == []


def _cycles(graph: dict[str, set[str]]) -> list[frozenset[str]]:
    """Strongly connected components with more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    out: list[frozenset[str]] = []
    counter = 0
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = set()
                    while True:
                        x = stack.pop()
                        on_stack.discard(x)
                        comp.add(x)
                        if x == v:
                            break
                    if len(comp) > 1:
                        out.append(frozenset(comp))
            elif w not in index:
                index[w] = low[w] = counter
                counter += 1
                stack.append(w)
                on_stack.add(w)
                work.append((w, iter(sorted(graph.get(w, ())))))
            elif w in on_stack:
                low[v] = min(low[v], index[w])
    return out


def test_no_import_cycles_between_modules():
    # A package __init__ that re-exports its submodules is not a cycle with them: Python
    # imports the parent package first by design. Drop edges from a module to its own
    # package __init__ and from an __init__ to its own submodules.
    graph: dict[str, set[str]] = defaultdict(set)
    for m, ts in GRAPH.items():
        for t in ts:
            if m.startswith(t + ".") or t.startswith(m + "."):
                continue
            graph[m].add(t)
        graph.setdefault(m, set())
    cycles = set(_cycles(dict(graph)))
    assert cycles - PENDING_CYCLES == set(), "import cycles:\n" + "\n".join(
        "  " + " <-> ".join(sorted(c)) for c in cycles - PENDING_CYCLES)
    assert PENDING_CYCLES <= cycles, \
        f"fixed, remove from PENDING_CYCLES: {sorted(map(sorted, PENDING_CYCLES - cycles))}"


def test_the_checker_sees_hidden_imports():
    """The parser finds an import inside a function (the way cycles used to be hidden)."""
    assert "tango_planner.robots.urdf" in GRAPH["tango_planner.robots.registry"]
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [
        frozenset({"a", "b", "c"})]
    assert _cycles({"a": {"b"}, "b": set()}) == []


@pytest.mark.parametrize("module", ["tango_planner.mapping.build", "tango_planner.cli.demo",
                                    "tango_planner.robots.robot"])
def test_the_fixed_violations_stay_fixed(module):
    targets = GRAPH[module]
    if module == "tango_planner.mapping.build":
        assert not any(t.startswith("tango_planner.cli") for t in targets)
    elif module == "tango_planner.cli.demo":
        assert not any(t.startswith("tango_planner.bench") for t in targets)
    else:
        assert "tango_planner.robots.registry" not in targets
