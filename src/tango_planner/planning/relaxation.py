"""``solver="gcs-relaxation"``: Drake's convex relaxation of the GCS shortest path + rounding.

The same problem as :mod:`tango_planner.planning.gcs` written as a Drake ``GraphOfConvexSets``:

* one vertex per region, its point ``x_v ∈ R_v`` is the *entry point* of region ``v``; a source
  vertex ``{s}`` and a target vertex ``{t}``;
* directed edges ``u → v`` (both directions) for every region-graph edge, with the constraint
  ``x_v ∈ R_u`` (so ``x_v`` is a crossing point in ``R_u ∩ R_v`` and segment ``x_u x_v`` lies in
  ``R_u``) and cost ``‖x_v − x_u‖`` (or its square);
* ``source → v`` for the start regions with ``x_v = s``; ``v → target`` for the goal regions
  (``t ∈ R_v`` holds by construction).

The relaxation is solved once with Clarabel (Drake's default mixed-integer form needs a
mixed-integer solver such as Mosek, which is not available); its optimum is a **lower bound** on
the optimal cost. Drake's randomized rounding (``SamplePaths``) then proposes up to
``max_rounded_paths`` paths, each solved by our exact restriction; the best is returned. The
relaxation grows with the number of edges and is very slow on dense graphs: use it on small
graphs.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning.restriction import solve_restriction
from tango_planner.planning.solution import (
    GcsOptions,
    PathSolution,
    PathStatus,
    clean_waypoints,
    collapse_sequence,
)

__all__ = ["solve_relaxation"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@contextmanager
def _quiet_drake() -> Iterator[None]:
    """Silence Drake's INFO lines (relaxation/rounding summaries) for the duration of a solve."""
    logger = logging.getLogger("drake")
    old = logger.level
    logger.setLevel(logging.WARNING)
    try:
        yield
    finally:
        logger.setLevel(old)


def _edge_cost(n: int, energy: bool) -> Any:
    import pydrake.solvers as _solvers

    ds: Any = _solvers  # pydrake's stubs reject plain float arrays
    Binding, Cost, L2NormCost, QuadraticCost = ds.Binding, ds.Cost, ds.L2NormCost, \
        ds.QuadraticCost
    M = np.hstack([-np.eye(n), np.eye(n)])
    if energy:
        return lambda vars_: Binding[Cost](QuadraticCost(2 * M.T @ M, np.zeros(2 * n), 0.0),
                                           vars_)
    return lambda vars_: Binding[Cost](L2NormCost(M, np.zeros(n)), vars_)


def _build_gcs(graph: RegionGraph, s: FloatArray, t: FloatArray, S: IntArray, T: IntArray,
               energy: bool) -> tuple[Any, Any, Any, dict[int, tuple[int, int]]]:
    """Drake ``GraphOfConvexSets`` of the query: (program, source, target, edge id → (u, v))."""
    import pydrake.geometry.optimization as _opt
    import pydrake.solvers as _solvers

    do: Any = _opt  # pydrake's stubs reject plain float arrays
    ds: Any = _solvers
    Binding = ds.Binding
    LinearConstraint, LinearEqualityConstraint = ds.LinearConstraint, ds.LinearEqualityConstraint
    n = s.shape[0]
    cost_of = _edge_cost(n, energy)
    g: Any = do.GraphOfConvexSets()
    verts = [g.AddVertex(do.HPolyhedron(P.A, P.b), f"r{i}") for i, P in enumerate(graph.regions)]
    src = g.AddVertex(do.Point(s), "source")
    dst = g.AddVertex(do.Point(t), "target")
    edge_regions: dict[int, tuple[int, int]] = {}
    for i, j in graph.edges.tolist():
        for u, v in ((i, j), (j, i)):
            e = g.AddEdge(verts[u], verts[v], f"{u}->{v}")
            P = graph.regions[u]
            e.AddConstraint(Binding[LinearConstraint](
                LinearConstraint(P.A, np.full(P.n_faces, -np.inf), P.b), e.xv()))
            e.AddCost(cost_of(np.concatenate([e.xu(), e.xv()])))
            edge_regions[e.id().get_value()] = (u, v)
    eq = np.hstack([np.eye(n), -np.eye(n)])
    for r in S.tolist():
        e = g.AddEdge(src, verts[r], f"s->{r}")
        e.AddConstraint(Binding[LinearEqualityConstraint](
            LinearEqualityConstraint(eq, np.zeros(n)), np.concatenate([e.xu(), e.xv()])))
    for r in T.tolist():
        e = g.AddEdge(verts[r], dst, f"{r}->t")
        e.AddCost(cost_of(np.concatenate([e.xu(), e.xv()])))
    return g, src, dst, edge_regions


def _gcs_options(options: GcsOptions) -> Any:
    """Relaxation options: Clarabel with the time limit, no rounding (done separately)."""
    import pydrake.geometry.optimization as _opt
    import pydrake.solvers as _solvers

    do: Any = _opt
    ds: Any = _solvers
    solver = ds.ClarabelSolver()
    sopts = ds.SolverOptions()
    sopts.SetOption(solver.solver_id(), "time_limit", float(options.relaxation_time_limit_s))
    gopts = do.GraphOfConvexSetsOptions()
    gopts.convex_relaxation = True
    gopts.max_rounded_paths = 0
    gopts.preprocessing = bool(options.preprocessing)
    gopts.solver = solver
    gopts.solver_options = sopts
    return gopts


def _best_rounded(graph: RegionGraph, paths: Any, edge_regions: dict[int, tuple[int, int]],
                  s: FloatArray, t: FloatArray, options: GcsOptions
                  ) -> tuple[tuple[tuple[int, ...], Any] | None, int]:
    """Solve the exact restriction of every rounded path; the best and the number of solves."""
    best: tuple[tuple[int, ...], Any] | None = None
    n_solves = 0
    for path in paths:
        seq = collapse_sequence([edge_regions[e.id().get_value()][1] for e in path
                                 if e.id().get_value() in edge_regions])
        first = next(iter(path)).v().name()
        r0 = int(first[1:])
        seq = collapse_sequence([r0, *seq])
        res = solve_restriction(graph.regions, seq, s, t, options.cost)
        n_solves += 1
        if res.success and (best is None or res.cost < best[1].cost):
            best = (seq, res)
    return best, n_solves


def solve_relaxation(graph: RegionGraph, s: FloatArray, t: FloatArray, S: IntArray, T: IntArray,
                     options: GcsOptions, t0: float | None = None,
                     workspace: object | None = None) -> PathSolution:
    """Solve with Drake's convex relaxation (Clarabel) and rounding.

    Parameters
    ----------
    graph : RegionGraph
    s, t : ndarray of shape (n_dim,)
        Start and goal.
    S, T : ndarray of int64
        Regions containing start / goal (non-empty).
    options : GcsOptions
        Uses ``cost``, ``max_rounded_paths``, ``relaxation_time_limit_s``, ``preprocessing``.
    t0 : float, optional
        ``time.perf_counter()`` at the start of the query (for ``solve_time_s``).
    workspace : object, optional
        Unused (the relaxation builds its own program); the query-solver signature of
        :data:`tango_planner.planning.gcs.SOLVERS`.

    Returns
    -------
    PathSolution
        ``lower_bound`` = the relaxation optimum (when the relaxation solved);
        status ``timeout`` (the relaxation ran into ``relaxation_time_limit_s``),
        ``solver_failed`` (it failed otherwise, or no rounded path could be solved) or
        ``no_path`` (rounding found no path) otherwise.
    """
    start_time = time.perf_counter() if t0 is None else t0
    n = s.shape[0]
    g, src, dst, edge_regions = _build_gcs(graph, s, t, S, T, options.cost == "energy")
    gopts = _gcs_options(options)
    with _quiet_drake():
        result = g.SolveShortestPath(src, dst, gopts)
    empty = np.zeros((0, n))

    def fail(status: PathStatus, msg: str, lower: float | None = None) -> PathSolution:
        return PathSolution(False, status, msg, empty, empty, (), float("inf"), lower,
                            time.perf_counter() - start_time, 1, "gcs-relaxation")

    if not result.is_success():
        elapsed = time.perf_counter() - start_time
        status = PathStatus.TIMEOUT if elapsed >= 0.95 * options.relaxation_time_limit_s else \
            PathStatus.SOLVER_FAILED
        return fail(status, f"relaxation failed: {result.get_solution_result()} after "
                    f"{elapsed:.1f} s")
    lower = float(result.get_optimal_cost())
    gopts.max_rounded_paths = int(options.max_rounded_paths)
    gopts.rounding_seed = 0
    try:
        with _quiet_drake():
            paths = g.SamplePaths(src, dst, result, gopts)
    except RuntimeError as exc:
        return fail(PathStatus.NO_PATH, f"rounding found no path: {exc}", lower)
    best, n_rounded = _best_rounded(graph, paths, edge_regions, s, t, options)
    if best is None:
        return fail(PathStatus.SOLVER_FAILED, "no rounded path could be solved", lower)
    seq, res = best
    return PathSolution(True, PathStatus.SOLVED,
                        f"relaxation LB {lower:.6g}, rounded cost {res.cost:.6g}",
                        clean_waypoints(res.points), res.points, seq, res.cost, lower,
                        time.perf_counter() - start_time, 1 + n_rounded, "gcs-relaxation")
