"""Query statuses (every one documented, JSON strings unchanged) and the planning code's shape."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import numpy as np

from tango_planner.planning.fallback import FallbackOptions
from tango_planner.planning.plan import PlanOptions, PlanResult, PlanStatus
from tango_planner.planning.session import plan
from tango_planner.planning.solution import GcsOptions, PathStatus

PLANNING = Path(__file__).resolve().parents[1] / "src" / "tango_planner" / "planning"
#: The JSON strings of ``tango plan --json`` before the enum (they must not change), and the
#: statuses added since (pose goals and Cartesian moves, issue 24).
JSON_STATUSES = {"solved", "start_unsafe", "goal_unsafe", "attach_failed", "no_path",
                 "solver_failed", "timeout", "verification_failed", "trajectory_failed",
                 "no_ik_solution", "cartesian_failed"}


def test_every_status_is_listed_and_documented():
    assert {s.value for s in PlanStatus} == JSON_STATUSES
    doc = PlanResult.__doc__ or ""
    for s in PlanStatus:
        assert f"``{s.value}``" in doc, s
    # every solver status maps onto a query status of the same string
    assert {s.value for s in PathStatus} <= JSON_STATUSES
    for s in PathStatus:
        assert PlanStatus(s.value) == s


def test_status_json_is_the_plain_string(tiny_map):
    s, g = tiny_map.regions[0].seed, tiny_map.regions[-1].seed  # safe, inside map regions
    res = plan(tiny_map, s, g, PlanOptions(time_parameterize=False))
    assert res.status is PlanStatus.SOLVED and res.status == "solved"
    out = res.to_json(trajectory_samples=False)
    assert type(out["status"]) is str and out["status"] == "solved"
    assert json.loads(json.dumps(out))["status"] == "solved"
    assert f"{res.status}" == "solved"


def test_relaxation_timeout_is_a_documented_status(tiny_map):
    s, g = tiny_map.regions[0].seed, tiny_map.regions[-1].seed
    opts = PlanOptions(gcs=GcsOptions(solver="gcs-relaxation", relaxation_time_limit_s=1e-9),
                       time_parameterize=False, attach=False)
    res = plan(tiny_map, s, g, opts)
    assert not res.success and res.status is PlanStatus.TIMEOUT, res.message
    assert res.to_json()["status"] == "timeout"


def test_attach_disabled_status(tiny_map):
    gen = np.random.default_rng(0)
    q = gen.uniform(tiny_map.robot.lower, tiny_map.robot.upper, size=(5000, 3))
    outside = [x for x in q[tiny_map.safe_set(q)] if not tiny_map.graph.containing(x).size]
    inside = tiny_map.regions[0].seed
    graph_only = FallbackOptions(enabled=False)  # the fallback would answer the query
    res = plan(tiny_map, outside[0], inside, PlanOptions(attach=False, time_parameterize=False,
                                                         fallback=graph_only))
    assert res.status is PlanStatus.ATTACH_FAILED and "attach disabled" in res.message


def _functions(path: Path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            yield node


def test_no_function_in_planning_longer_than_80_lines():
    long = [f"{p.name}:{f.name} ({f.end_lineno - f.lineno + 1} lines)"
            for p in sorted(PLANNING.glob("*.py")) for f in _functions(p)
            if (f.end_lineno or f.lineno) - f.lineno + 1 > 80]
    assert not long, long


def test_no_project_import_hidden_inside_a_function():
    """Layer imports are at module level (heavy third-party ones may be lazy)."""
    hidden = []
    for p in sorted(PLANNING.glob("*.py")):
        for f in _functions(p):
            for node in ast.walk(f):
                if isinstance(node, ast.ImportFrom) and (node.module or "").startswith(
                        "tango_planner"):
                    hidden.append(f"{p.name}:{f.name} imports {node.module}")
    assert not hidden, hidden
