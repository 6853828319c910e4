"""Planning stage: shortest paths in the graph of convex sets, verification, time scaling.

* :mod:`~tango_planner.planning.gcs` — :func:`solve_shortest_path` (line-graph candidates + exact
  convex restriction + alternating improvement; or Drake's relaxation), :class:`PathSolution`.
* :mod:`~tango_planner.planning.solution` — :class:`GcsOptions`, :class:`PathSolution`,
  :class:`PathStatus` (shared by both solvers).
* :mod:`~tango_planner.planning.restriction` — the convex restriction for a fixed region sequence.
* :mod:`~tango_planner.planning.verify` — :func:`densify`, :func:`verify_path`.
* :mod:`~tango_planner.planning.trajectory` — :func:`time_parameterize` (exact rest-to-rest
  polyline or blended corners + TOPPRA).
* :mod:`~tango_planner.planning.session` — :func:`~tango_planner.planning.session.plan` (one
  query; not re-exported here, where ``plan`` is the module :mod:`tango_planner.planning.plan`)
  and :class:`Planner` (load a map once, answer many queries from many threads), both with the
  verified RRT-Connect fallback of :mod:`~tango_planner.planning.fallback`; imported on first
  use, as are
  :mod:`~tango_planner.planning.plan`'s :class:`PlanOptions`, :class:`PlanResult`,
  :class:`PlanStatus` and :class:`PlanningWorkspace`.
* :mod:`~tango_planner.planning.smooth` — :func:`smooth_trajectory` (Drake
  ``GcsTrajectoryOptimization`` restriction, retimed with TOPPRA).

Heavy dependencies (Drake, TOPPRA, SciPy's graph routines) are imported inside the functions.
"""

from tango_planner.planning.gcs import SOLVERS, GcsWorkspace, solve_shortest_path
from tango_planner.planning.restriction import RestrictionResult, path_cost, solve_restriction
from tango_planner.planning.smooth import SmoothOptions, SmoothResult, smooth_trajectory
from tango_planner.planning.solution import GcsOptions, PathSolution, PathStatus, clean_waypoints
from tango_planner.planning.trajectory import Trajectory, TrajectoryOptions, time_parameterize
from tango_planner.planning.verify import PathCheck, densify, verify_path

#: Names resolved lazily (they import the map and planner modules).
_LAZY = {"Planner": "session", "SessionResult": "session",
         "PlanOptions": "plan", "PlanResult": "plan", "PlanStatus": "plan",
         "PlanningWorkspace": "plan", "FallbackOptions": "fallback", "FallbackPath": "fallback",
         "rrt_connect": "fallback"}


def __getattr__(name: str) -> object:
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(f"tango_planner.planning.{_LAZY[name]}"), name)
    raise AttributeError(f"module 'tango_planner.planning' has no attribute {name!r}")


__all__ = [
    "SOLVERS",
    "FallbackOptions",
    "FallbackPath",
    "GcsOptions",
    "GcsWorkspace",
    "PathCheck",
    "PathSolution",
    "PathStatus",
    "PlanOptions",
    "PlanResult",
    "PlanStatus",
    "Planner",
    "PlanningWorkspace",
    "RestrictionResult",
    "SessionResult",
    "SmoothOptions",
    "SmoothResult",
    "Trajectory",
    "TrajectoryOptions",
    "clean_waypoints",
    "densify",
    "path_cost",
    "rrt_connect",
    "smooth_trajectory",
    "solve_restriction",
    "solve_shortest_path",
    "time_parameterize",
    "verify_path",
]
