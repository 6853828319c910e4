"""Comparing planner answers (``PlanResult.to_json()`` objects) across entry points.

Shared by the tests that plan one query through ``plan()``, ``Planner``, ``tango plan --json``,
``tango plan --queries`` and ``POST /plan`` (joint goals, pose goals, query scenes).
"""

from __future__ import annotations

import math
from typing import Any

#: Fields that hold wall-clock timings, left out of comparisons.
TIMINGS = {"plan_time_s", "timings_s"}


def strip_timings(obj: dict[str, Any], *envelope: str) -> dict[str, Any]:
    """``obj`` without its timings (also the IK time of a pose goal) and the entry point's
    ``envelope`` keys (``written``, ``id``, ``line``)."""
    out = {k: v for k, v in obj.items() if k not in TIMINGS and k not in envelope}
    if out.get("goal_pose"):
        out["goal_pose"] = {k: v for k, v in out["goal_pose"].items() if k != "ik_time_s"}
    return out


def assert_same(a: Any, b: Any, where: str) -> None:
    """``a`` and ``b`` agree: the same keys, strings, bools and None; floats to 1e-12 of their
    magnitude."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), (where, set(a) ^ set(b))
        for k in a:
            assert_same(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), (where, a, b)
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_same(x, y, f"{where}[{i}]")
    elif isinstance(a, float) and not isinstance(b, bool) and isinstance(b, (int, float)):
        scale = max(1.0, abs(a), abs(b))
        assert math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12 * scale), (where, a, b)
    else:
        assert type(a) is type(b) and a == b, (where, a, b)
