"""Benchmark code stays on top: ``cli`` reaches ``bench`` only through ``tango bench``, and no test
imports a private name of ``bench`` (the library holds what tests need)."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CLI = ROOT / "src" / "tango_planner" / "cli"


def _imports(path: Path) -> list[tuple[str, list[str]]]:
    """(module, imported names) of every import statement in ``path``, functions included."""
    out: list[tuple[str, list[str]]] = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out += [(a.name, []) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.append((node.module, [a.name for a in node.names]))
    return out


def _is_bench(module: str) -> bool:
    return module == "tango_planner.bench" or module.startswith("tango_planner.bench.")


def test_cli_imports_bench_only_in_the_bench_command():
    bad = [(p.name, m) for p in sorted(CLI.glob("*.py")) if p.name != "bench.py"
           for m, _ in _imports(p) if _is_bench(m)]
    assert bad == []


def test_tests_import_no_bench_privates():
    bad = []
    for p in sorted((ROOT / "tests").glob("*.py")):
        for module, names in _imports(p):
            if not _is_bench(module):
                continue
            private = [n for n in names if n.startswith("_")]
            if private or any(part.startswith("_") for part in module.split(".")):
                bad.append((p.name, module, private))
    assert bad == []


def test_the_checks_see_a_private_import(tmp_path):
    f = tmp_path / "t.py"
    f.write_text("def f():\n    from tango_planner.bench.plan import _x, y\n"
                 "import tango_planner.bench._pairs\n")
    found = _imports(f)
    assert ("tango_planner.bench.plan", ["_x", "y"]) in found
    assert ("tango_planner.bench._pairs", []) in found
