"""What the shortest-path solvers share: their options, their result, and two path helpers.

Both solvers of the graph of convex sets (:mod:`tango_planner.planning.gcs`, the default
restriction-based search, and :mod:`tango_planner.planning.relaxation`, Drake's convex
relaxation) take a :class:`GcsOptions` and return a :class:`PathSolution`; they live here so that
neither solver module imports the other's internals.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError
from tango_planner.planning.restriction import CostName

__all__ = ["DEFAULT_K_NEAREST", "GcsOptions", "PathSolution", "PathStatus", "SolverName",
           "clean_waypoints", "collapse_sequence"]

FloatArray = NDArray[np.float64]
#: A query solver's name: a key of :data:`tango_planner.planning.gcs.SOLVERS`.
SolverName = str
#: Default line-graph sparsification (nearest crossings per region; 0 = full line graph).
DEFAULT_K_NEAREST = 12


class PathStatus(StrEnum):
    """Outcome of a shortest-path solve (the values are the JSON strings)."""

    #: A path was found.
    SOLVED = "solved"
    #: Start or goal is in no region, or they lie in different components of the graph.
    NO_PATH = "no_path"
    #: Every convex program the solver tried failed.
    SOLVER_FAILED = "solver_failed"
    #: ``gcs-relaxation`` only: the relaxation stopped at ``relaxation_time_limit_s``.
    TIMEOUT = "timeout"


@dataclass(frozen=True)
class GcsOptions:
    """Options of :func:`solve_shortest_path`.

    Attributes
    ----------
    cost : {"length", "energy"}
        Edge cost: Euclidean segment length (default) or squared length.
    solver : str
        A key of the solver table :data:`tango_planner.planning.gcs.SOLVERS` (checked there,
        when a query is solved, and by ``PlanOptions``): ``restriction``: line-graph candidates
        + exact convex restriction + alternating improvement (fast). ``gcs-relaxation``: Drake's
        full convex relaxation with Clarabel and random rounding (small graphs only; gives a
        lower bound).
    n_candidates : int
        Default 4 (and ``n_improve`` 1): on real maps (planar3, 23 regions; panda4, 97 regions;
        40 pairs each) 10/2 gave the same costs (all within 1 % of the exhaustive restriction
        over the 20 shortest sequences) at 1.6× the solve time (panda4: 54 → 35 ms median).
        Number of distinct candidate region sequences from the centre line graph, each solved
        exactly (≥ 1); one more candidate comes from the line graph pulled towards the straight
        start–goal segment.
    n_improve : int
        Number of the best candidates that are then improved by alternating updates (≥ 1).
    max_improve_iters : int
        Budget of DP shortcut rounds per candidate (≥ 0).
    max_point_updates : int
        Budget of pulled-line-graph Dijkstra rounds per improved candidate (≥ 0).
    k_nearest : int
        Line-graph sparsification (see :meth:`GcsWorkspace.build`; 0 = full line graph).
    pull_reach : float
        Point updates move the line-graph nodes within ``pull_reach × path length`` of the
        current path towards it (> 0).
    line_candidate : bool
        Add the candidate from the line graph pulled towards the straight start–goal segment.
    rtol : float
        Relative cost decrease below which the improvement stops (> 0).
    containment_tol : float
        Tolerance on ``A x ≤ b`` when deciding whether a point lies in a region (≥ 0).
    max_rounded_paths : int
        ``gcs-relaxation`` only: number of rounded paths tried (≥ 1).
    relaxation_time_limit_s : float
        ``gcs-relaxation`` only: Clarabel time limit in seconds for the relaxation (> 0).
    preprocessing : bool
        ``gcs-relaxation`` only: Drake's edge preprocessing before the relaxation.
    """

    cost: CostName = "length"
    solver: SolverName = "restriction"
    n_candidates: int = 4
    n_improve: int = 1
    max_improve_iters: int = 10
    max_point_updates: int = 2
    k_nearest: int = DEFAULT_K_NEAREST
    pull_reach: float = 0.25
    line_candidate: bool = True
    rtol: float = 1e-6
    containment_tol: float = 1e-7
    max_rounded_paths: int = 10
    relaxation_time_limit_s: float = 60.0
    preprocessing: bool = False

    def __post_init__(self) -> None:
        if self.cost not in ("length", "energy"):
            raise ConfigError(f"cost must be 'length' or 'energy', got {self.cost!r}")
        if not (isinstance(self.solver, str) and self.solver):
            raise ConfigError(f"solver must be a solver's name, got {self.solver!r}")
        if self.n_candidates < 1:
            raise ConfigError(f"n_candidates must be >= 1, got {self.n_candidates}")
        if self.n_improve < 1:
            raise ConfigError(f"n_improve must be >= 1, got {self.n_improve}")
        if not self.pull_reach > 0:
            raise ConfigError(f"pull_reach must be > 0, got {self.pull_reach}")
        if self.k_nearest < 0:
            raise ConfigError(f"k_nearest must be >= 0, got {self.k_nearest}")
        if self.max_point_updates < 0:
            raise ConfigError(f"max_point_updates must be >= 0, got {self.max_point_updates}")
        if self.max_improve_iters < 0:
            raise ConfigError(f"max_improve_iters must be >= 0, got {self.max_improve_iters}")
        if not self.rtol > 0:
            raise ConfigError(f"rtol must be > 0, got {self.rtol}")
        if not self.containment_tol >= 0:
            raise ConfigError(f"containment_tol must be >= 0, got {self.containment_tol}")
        if self.max_rounded_paths < 1:
            raise ConfigError(f"max_rounded_paths must be >= 1, got {self.max_rounded_paths}")
        if not self.relaxation_time_limit_s > 0:
            raise ConfigError("relaxation_time_limit_s must be > 0, got "
                              f"{self.relaxation_time_limit_s}")


@dataclass(frozen=True, eq=False)
class PathSolution:
    """Result of a shortest-path query (a status, never an exception for "no path").

    Attributes
    ----------
    success : bool
    status : PathStatus
        ``solved``, ``no_path`` (start or goal in no region, or in different components),
        ``solver_failed`` (every candidate's convex program failed) or ``timeout``
        (``gcs-relaxation`` only: the relaxation hit its time limit).
    message : str
        One readable line.
    waypoints : ndarray of shape (k, n_dim)
        Vertices of the polyline, start first, goal last; coincident points merged and collinear
        interior points dropped (the polyline as a set is unchanged). Empty ``(0, n_dim)`` on
        failure.
    points : ndarray of shape (K + 2, n_dim)
        Raw solution ``s, x_1, …, x_K, t``: ``x_k`` is the crossing point in
        ``regions[k-1] ∩ regions[k]`` (may contain duplicates).
    regions : tuple of int
        Region sequence ``R_0, …, R_K``; segment ``points[k] → points[k+1]`` lies in ``R_k``.
    cost : float
        Objective at ``points`` (``inf`` on failure).
    lower_bound : float or None
        A proven lower bound on the optimal cost, when one is known.
    solve_time_s : float
        Wall time of the query (attach + search + restriction solves).
    n_solves : int
        Number of convex programs solved.
    solver : str
        Solver that produced the result.
    """

    success: bool
    status: PathStatus
    message: str
    waypoints: FloatArray
    points: FloatArray
    regions: tuple[int, ...]
    cost: float
    lower_bound: float | None
    solve_time_s: float
    n_solves: int = 0
    solver: str = "restriction"

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", PathStatus(self.status))
        for name in ("waypoints", "points"):
            arr = np.array(getattr(self, name), dtype=np.float64)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)


def clean_waypoints(points: FloatArray, atol: float = 1e-9) -> FloatArray:
    """Merge coincident consecutive points and drop collinear interior points.

    Dropping a point that lies on the segment between its neighbours leaves the polyline (as a
    set, and its length) unchanged, so safety established for the raw polyline carries over.

    Parameters
    ----------
    points : ndarray of shape (k, n)
    atol : float
        Distance below which points coincide / a point counts as on the segment.

    Returns
    -------
    ndarray of shape (k', n), k' ≤ k
        First and last points are kept.
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.shape[0] <= 2:
        return pts.copy()
    keep = [pts[0]]
    for p in pts[1:]:
        if np.linalg.norm(p - keep[-1]) > atol:
            keep.append(p)
    if np.linalg.norm(keep[-1] - pts[-1]) > 0:  # the goal itself ends the path
        keep[-1] = pts[-1]
    if len(keep) == 1:
        keep.append(pts[-1])
    out = [keep[0]]
    for k in range(1, len(keep) - 1):
        a, p, b = out[-1], keep[k], keep[k + 1]
        ab = b - a
        L2 = float(ab @ ab)
        u = float((p - a) @ ab) / L2 if L2 > 0 else 0.0
        if 0.0 <= u <= 1.0 and np.linalg.norm(a + u * ab - p) <= atol:
            continue
        out.append(p)
    out.append(keep[-1])
    return np.array(out)


def collapse_sequence(seq: Sequence[int]) -> tuple[int, ...]:
    """Merge consecutive repeats of a region sequence: ``[3, 3, 5, 3] → (3, 5, 3)``."""
    out: list[int] = []
    for r in seq:
        if not out or out[-1] != r:
            out.append(int(r))
    return tuple(out)
