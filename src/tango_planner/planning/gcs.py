"""Shortest paths in the graph of convex sets (paper §V-C): candidates + convex restriction.

Problem. Given the region graph (regions ``R_i = {x | A_i x ≤ b_i}``, undirected edges where two
regions intersect), a start ``s`` and a goal ``t``, find a region sequence ``R_0 ∋ s, …, R_K ∋ t``
(consecutive regions adjacent) and crossing points ``x_k ∈ R_{k-1} ∩ R_k`` minimising the length
``Σ‖p_{k+1} − p_k‖`` (or the energy ``Σ‖p_{k+1} − p_k‖²``) of ``s, x_1, …, x_K, t``. One point
per region visit, as in GCS; each segment lies in one convex region, so the polyline is in the
union of the regions.

Solver ``"restriction"`` (default; after Marcucci et al. 2023, "Fast path planning through large
collections of safe boxes"):

1. **Line graph** (once per region graph, cached in a :class:`GcsWorkspace`): one node per edge
   of the region graph, placed at the Chebyshev centre of that intersection; two nodes are joined
   when their intersections share a region, with the distance between the centres as weight (the
   segment lies in the shared region). Inside each region a node is joined only to its
   ``k_nearest`` nearest nodes (hops inside one region stay in it), which shrinks the line graph
   of dense maps from ``Σ deg²`` to about ``Σ deg·k`` entries. Start and goal are attached per
   query to the nodes of their regions.
2. **Candidates**: two Dijkstra runs (from ``s`` and from ``t``); every line-graph node ``v``
   gives the shortest path through ``v``; the ``n_candidates`` cheapest distinct region sequences
   are kept (the first is the Dijkstra shortest path over centres), plus one from the line graph
   whose nodes are pulled towards the straight segment ``s t``.
3. **Convex restriction** of each candidate (:func:`~tango_planner.planning.restriction.
   solve_restrictions`, exact SOCP/QP, Clarabel).
4. **Alternating improvement** of the ``n_improve`` best candidates:

   * *sequence update*: with the optimal points fixed, a dynamic program over the path points
     finds the cheapest sub-polyline whose segments each lie in *some* region of the graph, with
     consecutive regions adjacent (this skips regions, jumps to regions outside the sequence and
     removes detours); the new sequence is re-solved exactly; repeated while the cost drops by
     more than ``rtol``;
   * *point update*: the line-graph nodes near the current path are moved, inside their
     intersections, towards the path (exact ray casts), and Dijkstra on the re-weighted line
     graph proposes a new sequence, which is solved and improved in turn
     (``max_point_updates`` rounds).

   Every accepted step is a feasible solution no worse than the previous one.

Guarantee: the returned path is feasible (every segment inside one region, up to the solver
tolerance ``~1e-8``); its cost is exact for its region sequence, but the sequence is a local
optimum over sequences, not a certified global one. ``lower_bound`` is ``‖t − s‖`` for the length
cost (the straight line) and ``None`` for energy (no cheap bound: energy decreases with the
number of regions visited), except with ``solver="gcs-relaxation"`` where it is the convex
relaxation's optimum.
"""

from __future__ import annotations

import itertools
import time
import weakref
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning.restriction import (
    CostName,
    RestrictionResult,
    path_cost,
    solve_restriction,
    solve_restrictions,
)

__all__ = [
    "GcsOptions",
    "GcsWorkspace",
    "PathSolution",
    "clean_waypoints",
    "k_shortest_sequences",
    "solve_shortest_path",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
SolverName = Literal["restriction", "gcs-relaxation"]
#: Small positive weight added to line-graph edges so that coincident centres remain edges.
_EPS_W = 1e-12
#: Default line-graph sparsification (nearest crossings per region; 0 = full line graph).
DEFAULT_K_NEAREST = 12
#: Relative cost difference under which two solutions tie (the solver is accurate to ~1e-8).
_TIE_RTOL = 1e-7


@dataclass(frozen=True)
class GcsOptions:
    """Options of :func:`solve_shortest_path`.

    Attributes
    ----------
    cost : {"length", "energy"}
        Edge cost: Euclidean segment length (default) or squared length.
    solver : {"restriction", "gcs-relaxation"}
        ``restriction``: line-graph candidates + exact convex restriction + alternating
        improvement (fast). ``gcs-relaxation``: Drake's full convex relaxation with Clarabel and
        random rounding (small graphs only; gives a lower bound).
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
        if self.solver not in ("restriction", "gcs-relaxation"):
            raise ConfigError(f"solver must be 'restriction' or 'gcs-relaxation', got "
                              f"{self.solver!r}")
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
    status : str
        ``"solved"``, ``"no_path"`` (start and goal in different components),
        ``"solver_failed"`` (every candidate's convex program failed) or ``"timeout"``
        (relaxation only).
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
    status: str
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
        for name in ("waypoints", "points"):
            arr = np.array(getattr(self, name), dtype=np.float64)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)


@dataclass(eq=False)
class GcsWorkspace:
    """Per-graph scratch of the planner: line graph and stacked region inequalities.

    Built once per :class:`RegionGraph` (``GcsWorkspace.for_graph`` caches it on the graph
    object, so a rebuilt graph gets a fresh workspace); read-only after construction.

    Attributes
    ----------
    graph : RegionGraph
    incident : tuple of ndarray of int64
        ``incident[r]`` = indices of the region-graph edges touching region ``r``.
    lg_indptr, lg_indices : ndarray of int64
        CSR structure of the symmetric line graph (nodes = region-graph edges).
    lg_length, lg_energy : ndarray of float64
        Line-graph weights: centre distance and its square.
    A_all, b_all : ndarray
        All region inequalities stacked, shape ``(Σ m_r, n_dim)`` and ``(Σ m_r,)``.
    row_start : ndarray of int64
        First row of each region in ``A_all``, shape ``(n_regions,)``.
    lg_rows, lg_transpose : ndarray of int64
        Row of each line-graph entry, and the index of its transposed entry.
    node_rows, node_ptr : ndarray of int64
        Rows of ``A_all`` of both regions of each line-graph node (CSR-like: node ``e`` owns
        ``node_rows[node_ptr[e]:node_ptr[e+1]]``).
    adjacency : ndarray of bool, shape (n_regions, n_regions)
        Symmetric adjacency matrix of the region graph.
    edge_index : dict
        ``(i, j) → e`` for every region-graph edge (``i < j``).
    """

    graph: RegionGraph
    incident: tuple[IntArray, ...]
    lg_indptr: IntArray
    lg_indices: IntArray
    lg_length: FloatArray
    lg_energy: FloatArray
    A_all: FloatArray
    b_all: FloatArray
    row_start: IntArray
    lg_rows: IntArray
    lg_transpose: IntArray
    node_rows: IntArray
    node_ptr: IntArray
    adjacency: NDArray[np.bool_]
    k_nearest: int
    edge_index: dict[tuple[int, int], int] = field(default_factory=dict, repr=False)

    @classmethod
    def build(cls, graph: RegionGraph, k_nearest: int = DEFAULT_K_NEAREST) -> GcsWorkspace:
        """Build the workspace of ``graph`` (no caching).

        ``k_nearest > 0`` sparsifies the line graph: inside each region a crossing is joined
        only to its ``k_nearest`` nearest crossings (by centre distance; the union of both
        directions) instead of to all of them. Paths then hop between crossings of the same
        region (each hop stays in that convex region, consecutive repeats are merged), which
        keeps the search complete while cutting the line graph from ``Σ deg²`` to about
        ``Σ deg·k`` entries; ``0`` keeps the full line graph.

        Raises
        ------
        InputError
            The graph has no regions.
        """
        if graph.n_regions == 0:
            raise InputError("region graph has no regions; hint: build the map first")
        nr = graph.n_regions
        ne = graph.n_edges
        edges = np.asarray(graph.edges, dtype=np.int64).reshape(-1, 2)
        base = max(ne, 1)
        # incident edges of each region, in increasing edge order (one stable sort, no loop)
        ends = edges.T.reshape(-1)
        eids = np.tile(np.arange(ne, dtype=np.int64), 2)
        by_region = eids[np.argsort(ends * base + eids, kind="stable")]
        counts = np.bincount(ends, minlength=nr)
        incident = tuple(np.split(by_region, np.cumsum(counts)[:-1]))
        # line-graph pairs (r < c) of each region: all pairs, or each crossing's k nearest
        rows_l: list[IntArray] = []
        cols_l: list[IntArray] = []
        centers = np.asarray(graph.centers, dtype=np.float64)
        for inc in incident:
            if inc.size < 2:
                continue
            if k_nearest <= 0 or inc.size <= k_nearest + 1:
                iu, ju = np.triu_indices(inc.size, 1)
            else:  # each crossing joined to its k nearest crossings of the same region
                D = _pairwise_distances(centers[inc])
                np.fill_diagonal(D, np.inf)
                nn = np.argpartition(D, k_nearest, axis=1)[:, :k_nearest]
                a = np.repeat(np.arange(inc.size), k_nearest)
                b = nn.reshape(-1)
                iu, ju = np.minimum(a, b), np.maximum(a, b)
            rows_l.append(inc[iu])
            cols_l.append(inc[ju])
        if rows_l:
            # unique pairs via one int64 key and a sort (the incident lists are increasing, so
            # r < c already)
            key0 = np.sort(np.concatenate(rows_l) * base + np.concatenate(cols_l))
            key0 = key0[np.concatenate([[True], key0[1:] != key0[:-1]])]
        else:
            key0 = np.zeros(0, dtype=np.int64)
        r, c = key0 // base, key0 % base
        n_half = key0.size
        # symmetric CSR: both directions, sorted by (row, col); the transpose of entry p is
        # found from the permutation instead of a search
        order = np.argsort(np.concatenate([key0, c * base + r]), kind="stable")
        rows = np.concatenate([r, c])[order]
        cols = np.concatenate([c, r])[order]
        position = np.empty_like(order)
        position[order] = np.arange(order.size)
        partner = np.where(order < n_half, order + n_half, order - n_half)
        transpose = position[partner].astype(np.int64)
        indptr = np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=ne))]
                                ).astype(np.int64)
        d_half = np.linalg.norm(centers[r] - centers[c], axis=1)
        d = np.concatenate([d_half, d_half])[order]
        A_all = np.vstack([P.A for P in graph.regions])
        b_all = np.concatenate([P.b for P in graph.regions])
        faces = np.array([P.n_faces for P in graph.regions], dtype=np.int64)
        row_start = np.concatenate([[0], np.cumsum(faces[:-1])]).astype(np.int64)
        # rows of both regions of each line-graph node, as concatenated ranges
        starts = row_start[edges].reshape(-1)
        lens = faces[edges].reshape(-1)
        node_ptr = np.concatenate([[0], np.cumsum(lens.reshape(-1, 2).sum(axis=1))]
                                  ).astype(np.int64)
        offsets = (np.cumsum(lens) - lens).astype(np.int64)
        node_rows = (np.repeat(starts - offsets, lens)
                     + np.arange(int(lens.sum()), dtype=np.int64))
        adjacency = np.zeros((nr, nr), dtype=bool)
        adjacency[edges[:, 0], edges[:, 1]] = True
        adjacency[edges[:, 1], edges[:, 0]] = True
        ws = cls(graph=graph, incident=incident, lg_indptr=indptr, lg_indices=cols,
                 lg_length=d + _EPS_W, lg_energy=d * d + _EPS_W, A_all=A_all, b_all=b_all,
                 row_start=row_start, lg_rows=rows, lg_transpose=transpose,
                 node_rows=node_rows, node_ptr=node_ptr, adjacency=adjacency,
                 k_nearest=int(k_nearest),
                 edge_index={(i, j): e for e, (i, j) in enumerate(edges.tolist())})
        for arr in (indptr, cols, ws.lg_length, ws.lg_energy, A_all, b_all, row_start, rows,
                    transpose, node_rows, node_ptr, adjacency, by_region):
            arr.setflags(write=False)
        return ws

    @classmethod
    def for_graph(cls, graph: RegionGraph, k_nearest: int = -1) -> GcsWorkspace:
        """The cached workspace of ``graph`` (built on first use).

        ``k_nearest = -1`` accepts whatever is cached (default sparsification otherwise); any
        other value rebuilds the cache entry if it was built with a different one.
        """
        ws = _cached_workspace(graph)
        if ws is None or (k_nearest >= 0 and ws.k_nearest != k_nearest):
            ws = cls.build(graph, DEFAULT_K_NEAREST if k_nearest < 0 else k_nearest)
            _cache_workspace(graph, ws)
        return ws

    @property
    def n_nodes(self) -> int:
        """Number of line-graph nodes (= region-graph edges)."""
        return self.graph.n_edges

    def violation(self, points: FloatArray) -> FloatArray:
        """Largest constraint violation ``max_i (A_i x − b_i)`` of each point in each region.

        Parameters
        ----------
        points : ndarray of shape (k, n_dim)

        Returns
        -------
        ndarray of shape (k, n_regions)
            ``≤ 0`` means inside.
        """
        v = points @ self.A_all.T - self.b_all
        return np.maximum.reduceat(v, self.row_start, axis=1)

    def weights(self, cost: CostName) -> FloatArray:
        """Line-graph weights for ``cost``."""
        return self.lg_length if cost == "length" else self.lg_energy


def _pairwise_distances(points: FloatArray) -> FloatArray:
    """Euclidean distance matrix of ``points`` (shape ``(m, n)`` → ``(m, m)``).

    Summed coordinate by coordinate, in the order ``np.linalg.norm(x[:, None] - x[None],
    axis=2)`` sums (so the values are the same), without the ``(m, m, n)`` temporary.
    """
    D2 = np.zeros((points.shape[0], points.shape[0]))
    for k in range(points.shape[1]):
        dk = points[:, k, None] - points[None, :, k]
        D2 += dk * dk
    return np.sqrt(D2)


#: Fallback cache for graph types that take no attributes. (A WeakKeyDictionary alone leaks:
#: its values hold their keys through ``GcsWorkspace.graph``, so no entry is ever dropped.)
_WORKSPACES: weakref.WeakKeyDictionary[RegionGraph, GcsWorkspace] = weakref.WeakKeyDictionary()
#: Attribute under which a graph carries its cached workspace.
_CACHE_ATTR = "_gcs_workspace"


def _cached_workspace(graph: RegionGraph) -> GcsWorkspace | None:
    ws = getattr(graph, "__dict__", {}).get(_CACHE_ATTR)
    return ws if ws is not None else _WORKSPACES.get(graph)


def _cache_workspace(graph: RegionGraph, ws: GcsWorkspace) -> None:
    """Cache ``ws`` on ``graph`` itself: the pair is one reference cycle that the garbage
    collector frees with the graph (query-local graphs of a long-running service included)."""
    try:
        object.__setattr__(graph, _CACHE_ATTR, ws)
    except (AttributeError, TypeError):  # e.g. a graph class with __slots__
        _WORKSPACES[graph] = ws


# ----------------------------------------------------------------------------------------------
# query preparation


def _prepare(graph: RegionGraph, start: ArrayLike, goal: ArrayLike,
             start_regions: ArrayLike | None, goal_regions: ArrayLike | None,
             tol: float) -> tuple[FloatArray, FloatArray, IntArray, IntArray]:
    n = graph.regions[0].n_dim if graph.n_regions else 0
    s = np.asarray(start, dtype=np.float64)
    t = np.asarray(goal, dtype=np.float64)
    for name, x in (("start", s), ("goal", t)):
        if x.shape != (n,) or not np.all(np.isfinite(x)):
            raise InputError(f"{name}: expected a finite vector of shape ({n},), got {x.shape}")
    out = []
    for name, x, given in (("start", s, start_regions), ("goal", t, goal_regions)):
        if given is None:
            ws = GcsWorkspace.for_graph(graph)
            idx = np.flatnonzero(ws.violation(x[None, :])[0] <= tol).astype(np.int64)
        else:
            idx = np.unique(np.asarray(given, dtype=np.int64).reshape(-1))
            if idx.size and (idx.min() < 0 or idx.max() >= graph.n_regions):
                raise InputError(f"{name}_regions: indices must be in 0..{graph.n_regions - 1}, "
                                 f"got {idx.tolist()}")
            bad = [int(r) for r in idx if not graph.regions[r].contains(x, 1e-6)[0]]
            if bad:
                raise InputError(f"{name}_regions: {name} is not inside regions {bad}; hint: "
                                 "pass the regions that contain it")
        out.append(idx)
    return s, t, out[0], out[1]


def _fail(status: str, message: str, n: int, t0: float, lower: float | None,
          n_solves: int = 0, solver: str = "restriction") -> PathSolution:
    empty = np.zeros((0, n))
    return PathSolution(success=False, status=status, message=message, waypoints=empty,
                        points=empty, regions=(), cost=float("inf"), lower_bound=lower,
                        solve_time_s=time.perf_counter() - t0, n_solves=n_solves, solver=solver)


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


# ----------------------------------------------------------------------------------------------
# line-graph search


def _dijkstra_from(ws: GcsWorkspace, x: FloatArray, regions: IntArray, cost: CostName,
                   pos: FloatArray | None = None,
                   data: FloatArray | None = None) -> tuple[FloatArray, IntArray, IntArray]:
    """Dijkstra from point ``x`` attached to the line-graph nodes of ``regions``.

    ``pos`` / ``data`` override the node positions (default: the Chebyshev centres) and the
    line-graph weights. Returns distances and predecessors over ``n_nodes + 1`` nodes (the last
    is ``x``) and the attached node indices.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    N = ws.n_nodes
    nodes = np.unique(np.concatenate([ws.incident[r] for r in regions])) if regions.size else \
        np.zeros(0, dtype=np.int64)
    centers = ws.graph.centers if pos is None else pos
    d = np.linalg.norm(centers[nodes] - x, axis=1)
    w = (d if cost == "length" else d * d) + _EPS_W
    indptr = np.concatenate([ws.lg_indptr, [ws.lg_indptr[-1] + nodes.size]])
    indices = np.concatenate([ws.lg_indices, nodes])
    vals = np.concatenate([ws.weights(cost) if data is None else data, w])
    mat = csr_matrix((vals, indices, indptr), shape=(N + 1, N + 1))
    dist, pred = dijkstra(mat, directed=True, indices=N, return_predecessors=True)
    return np.asarray(dist), np.asarray(pred, dtype=np.int64), nodes


def _chain(pred: IntArray, v: int, root: int) -> list[int]:
    """Node chain root → … → v (excluding root) from a predecessor array."""
    out = []
    while v != root and v >= 0:
        out.append(v)
        v = int(pred[v])
    out.reverse()
    return out


def _shared(e1: NDArray[np.int64], e2: NDArray[np.int64]) -> int:
    a, b = int(e1[0]), int(e1[1])
    return a if a in (int(e2[0]), int(e2[1])) else b


def _collapse(seq: Sequence[int]) -> tuple[int, ...]:
    out: list[int] = []
    for r in seq:
        if not out or out[-1] != r:
            out.append(int(r))
    return tuple(out)


def _sequence_from_nodes(ws: GcsWorkspace, nodes: Sequence[int], start_set: set[int],
                         goal_set: set[int]) -> tuple[int, ...] | None:
    """Region sequence of a line-graph node path attached to start/goal regions."""
    E = ws.graph.edges
    if not nodes:
        both = start_set & goal_set
        return (min(both),) if both else None
    inner = [_shared(E[a], E[b]) for a, b in itertools.pairwise(nodes)]
    first = [int(r) for r in E[nodes[0]] if int(r) in start_set]
    last = [int(r) for r in E[nodes[-1]] if int(r) in goal_set]
    if not first or not last:
        return None
    nxt = inner[0] if inner else None
    r0 = next((r for r in first if r != nxt), first[0])
    prv = inner[-1] if inner else r0
    rk = next((r for r in last if r != prv), last[0])
    return _collapse([r0, *inner, rk])


def _candidate_sequences(ws: GcsWorkspace, s: FloatArray, t: FloatArray, S: IntArray,
                         T: IntArray, cost: CostName, k: int) -> list[tuple[int, ...]]:
    """Up to ``k`` distinct region sequences: shortest line-graph paths through each node."""
    start_set = {int(r) for r in S}
    goal_set = {int(r) for r in T}
    seqs: list[tuple[int, ...]] = []
    if start_set & goal_set:
        seqs.append((min(start_set & goal_set),))
    N = ws.n_nodes
    if N == 0:
        return seqs
    ds, ps, _ = _dijkstra_from(ws, s, S, cost)
    dt, pt, _ = _dijkstra_from(ws, t, T, cost)
    total = ds[:N] + dt[:N]
    finite = np.flatnonzero(np.isfinite(total))
    if finite.size == 0:
        return seqs
    order = finite[np.argsort(total[finite], kind="stable")]
    seen = set(seqs)
    for v in order[: max(50 * k, 200)].tolist():
        a = _chain(ps, v, N)
        b = _chain(pt, v, N)
        b.reverse()  # v → … → goal node, b[0] == v
        nodes = a + b[1:]
        seq = _sequence_from_nodes(ws, nodes, start_set, goal_set)
        if seq is None or seq in seen:
            continue
        seen.add(seq)
        seqs.append(seq)
        if len(seqs) >= k + (1 if start_set & goal_set else 0):
            break
    return seqs


# ----------------------------------------------------------------------------------------------
# improvement


def _improve_sequence(ws: GcsWorkspace, points: FloatArray, cost: CostName,
                      tol: float) -> tuple[int, ...] | None:
    """Cheapest sub-polyline of ``points`` whose segments each lie in one region (a DP).

    States are (point index, region of the segment arriving there); a segment ``p_i → p_j`` may
    use any region containing both ends, and consecutive segment regions must be adjacent in the
    graph (or equal), so the result is a valid region sequence of the graph. Ties are broken
    towards regions that contain the segment ends more deeply. Returns None when no chain exists.
    """
    P = points
    m = P.shape[0]
    viol = ws.violation(P)  # (m, nr)
    inside = viol <= tol
    members = [np.flatnonzero(inside[j]) for j in range(m)]
    seg = np.linalg.norm(P[None, :, :] - P[:, None, :], axis=2)
    if cost == "energy":
        seg = seg * seg
    adj = ws.adjacency
    # per point: regions of arriving segments, their costs, back-pointers (point, state index)
    st_reg: list[NDArray[np.int64]] = [members[0]]
    st_cost: list[FloatArray] = [np.zeros(members[0].size)]
    st_len: list[NDArray[np.int64]] = [np.zeros(members[0].size, dtype=np.int64)]
    st_back: list[tuple[NDArray[np.int64], NDArray[np.int64]]] = [
        (np.full(members[0].size, -1), np.full(members[0].size, -1))]
    for j in range(1, m):
        regs_j = members[j]
        best = np.full(regs_j.size, np.inf)
        depth = np.full(regs_j.size, np.inf)
        nseg = np.full(regs_j.size, np.iinfo(np.int64).max)
        back_i = np.full(regs_j.size, -1)
        back_s = np.full(regs_j.size, -1)
        for i in range(j):
            common_mask = inside[i, regs_j]
            if not common_mask.any() or st_reg[i].size == 0:
                continue
            cols = np.flatnonzero(common_mask)
            common = regs_j[cols]
            prev = st_reg[i]
            if i == 0:
                allowed = np.ones((prev.size, common.size), dtype=bool)
                allowed &= prev[:, None] == common[None, :]
            else:
                allowed = adj[np.ix_(prev, common)] | (prev[:, None] == common[None, :])
            c = np.where(allowed, st_cost[i][:, None], np.inf)
            k = np.argmin(c, axis=0)
            val = c[k, np.arange(common.size)] + seg[i, j]
            dep = np.maximum(viol[i, common], viol[j, common])
            cnt = st_len[i][k] + 1
            tie = val <= best[cols] + 1e-12
            better = (val < best[cols] - 1e-12) | (tie & (cnt < nseg[cols])) | (
                tie & (cnt == nseg[cols]) & (dep < depth[cols]))
            better &= np.isfinite(val)
            upd = cols[better]
            best[upd] = val[better]
            depth[upd] = dep[better]
            nseg[upd] = cnt[better]
            back_i[upd] = i
            back_s[upd] = k[better]
        ok = np.isfinite(best)
        st_reg.append(regs_j[ok])
        st_cost.append(best[ok])
        st_len.append(nseg[ok])
        st_back.append((back_i[ok], back_s[ok]))
    if st_reg[-1].size == 0:
        return None
    # back-pointers refer to state indices of the compacted arrays of point i
    fin = st_cost[-1]
    tied = np.flatnonzero(fin <= fin.min() + 1e-12)
    s_idx = int(tied[np.argmin(st_len[-1][tied])])
    j = m - 1
    regs: list[int] = []
    while j > 0:
        regs.append(int(st_reg[j][s_idx]))
        i, s_prev = int(st_back[j][0][s_idx]), int(st_back[j][1][s_idx])
        j, s_idx = i, s_prev
    regs.reverse()
    return _collapse(regs)


def _insert_regions(ws: GcsWorkspace, seq: tuple[int, ...], points: FloatArray,
                    tol: float) -> tuple[int, ...] | None:
    """Energy only: visit one more region at each crossing point that allows it.

    The energy ``Σ‖p_{k+1} − p_k‖²`` decreases when a segment is split, so a region ``R'`` that
    contains the crossing point ``x_k`` (and is adjacent to both ``R_{k-1}`` and ``R_k``) is
    inserted between them (the deepest such region); the old points stay feasible with ``x_k``
    doubled, so the re-solved cost is no higher. Returns None when nothing can be inserted.
    """
    viol = ws.violation(points[1:-1])  # crossing points x_1..x_K
    adj = ws.adjacency
    out: list[int] = [seq[0]]
    changed = False
    for k in range(1, len(seq)):
        a, b = seq[k - 1], seq[k]
        ok = (viol[k - 1] <= tol) & adj[a] & adj[b]
        ok[[a, b]] = False
        if ok.any():
            cand = np.flatnonzero(ok)
            out.append(int(cand[np.argmin(viol[k - 1, cand])]))
            changed = True
        out.append(b)
    return tuple(out) if changed else None


def _solve_and_improve(ws: GcsWorkspace, seq: tuple[int, ...], s: FloatArray, t: FloatArray,
                       options: GcsOptions,
                       cache: dict[tuple[int, ...], RestrictionResult]) -> tuple[
                           tuple[int, ...], RestrictionResult]:
    regions = ws.graph.regions

    def solve(q: tuple[int, ...]) -> RestrictionResult:
        if q not in cache:
            cache[q] = solve_restriction(regions, q, s, t, options.cost)
        return cache[q]

    cur_seq, cur = seq, solve(seq)
    if not cur.success:
        return cur_seq, cur
    for _ in range(options.max_improve_iters):
        new_seq = _improve_sequence(ws, cur.points, options.cost, options.containment_tol)
        if (new_seq is None or new_seq == cur_seq) and options.cost == "energy":
            new_seq = _insert_regions(ws, cur_seq, cur.points, options.containment_tol)
        if new_seq is None or new_seq == cur_seq:
            break
        new = solve(new_seq)
        if not new.success:
            break
        strict = new.cost < cur.cost * (1.0 - options.rtol)
        if strict or (len(new_seq) < len(cur_seq) and new.cost <= cur.cost * (1.0 + _TIE_RTOL)):
            cur_seq, cur = new_seq, new  # cheaper, or as cheap with fewer regions
        if not strict:
            break
    return cur_seq, cur


def _pulled_positions(ws: GcsWorkspace, polyline: FloatArray,
                      reach: float) -> tuple[FloatArray, NDArray[np.int64]]:
    """Line-graph node positions pulled towards ``polyline``.

    For every node whose Chebyshev centre ``c_e`` lies within ``reach`` of the polyline, move it
    along the straight line to its nearest polyline point ``q_e`` as far as the intersection
    allows (an exact ray cast against both regions' inequalities; the result stays inside
    ``P_i ∩ P_j``). Line-graph distances between pulled points estimate the restriction cost
    near that polyline much better than distances between centres; far nodes keep their
    centres. Returns the positions and the indices of the moved nodes.
    """
    c = ws.graph.centers
    a = polyline[:-1]
    ab = polyline[1:] - a
    L2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    u = np.clip(np.einsum("nkj,kj->nk", c[:, None, :] - a[None], ab) / L2, 0.0, 1.0)
    proj = a[None] + u[..., None] * ab[None]  # (N, K, n)
    diff = proj - c[:, None, :]
    dist2 = np.einsum("nkj,nkj->nk", diff, diff)
    k = np.argmin(dist2, axis=1)
    rows = np.arange(c.shape[0])
    near = np.flatnonzero(dist2[rows, k] <= reach * reach)
    pos = np.array(c, dtype=np.float64)
    if near.size == 0:
        return pos, near
    d = diff[near, k[near]]  # (M, n)
    counts = ws.node_ptr[near + 1] - ws.node_ptr[near]
    starts = np.repeat(ws.node_ptr[near], counts)
    offs = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    idx = ws.node_rows[starts + offs]
    owner = np.repeat(np.arange(near.size), counts)
    A = ws.A_all[idx]
    ad = np.einsum("ij,ij->i", A, d[owner])
    slack = ws.b_all[idx] - np.einsum("ij,ij->i", A, c[near][owner])
    ratio = np.where(ad > 1e-15, np.maximum(slack, 0.0) / np.maximum(ad, 1e-300), np.inf)
    seg_start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    lam = np.minimum(np.minimum.reduceat(ratio, seg_start), 1.0)
    pos[near] = c[near] + (0.999 * lam)[:, None] * d
    return pos, near


def _dijkstra_sequence(ws: GcsWorkspace, pos: FloatArray, moved: NDArray[np.int64],
                       s: FloatArray, t: FloatArray, S: IntArray, T: IntArray,
                       cost: CostName) -> tuple[int, ...] | None:
    """Region sequence of the shortest line-graph path with node positions ``pos``.

    Only the line-graph weights of entries touching ``moved`` nodes are recomputed.
    """
    N = ws.n_nodes
    data = np.array(ws.weights(cost), dtype=np.float64)
    if moved.size:
        mask = np.zeros(N, dtype=bool)
        mask[moved] = True
        ent = np.flatnonzero(mask[ws.lg_rows] | mask[ws.lg_indices])
        dv = pos[ws.lg_rows[ent]] - pos[ws.lg_indices[ent]]
        d2 = np.einsum("ij,ij->i", dv, dv)
        data[ent] = (np.sqrt(d2) if cost == "length" else d2) + _EPS_W
    ds, ps, _ = _dijkstra_from(ws, s, S, cost, pos, data)
    goal_nodes = np.unique(np.concatenate([ws.incident[r] for r in T]))
    if goal_nodes.size == 0:
        return None
    dg = np.linalg.norm(pos[goal_nodes] - t, axis=1)
    tot = ds[goal_nodes] + ((dg if cost == "length" else dg * dg) + _EPS_W)
    if not np.any(np.isfinite(tot)):
        return None
    v = int(goal_nodes[int(np.argmin(tot))])
    return _sequence_from_nodes(ws, _chain(ps, v, N), {int(r) for r in S}, {int(r) for r in T})


def _point_update(ws: GcsWorkspace, seq: tuple[int, ...], res: RestrictionResult, s: FloatArray,
                  t: FloatArray, S: IntArray, T: IntArray, options: GcsOptions,
                  cache: dict[tuple[int, ...], RestrictionResult]) -> tuple[
                      tuple[int, ...], RestrictionResult]:
    """Alternate point and sequence updates on the line graph.

    Every line-graph node is moved to the point of its Chebyshev ball nearest the current path;
    Dijkstra on the re-weighted line graph proposes a sequence, which is solved and improved and
    kept if cheaper. Stops when Dijkstra proposes a sequence already solved or on the budget.
    """
    if ws.n_nodes == 0:
        return seq, res
    for _ in range(options.max_point_updates):
        reach = options.pull_reach * float(np.sum(np.linalg.norm(np.diff(res.points, axis=0),
                                                                  axis=1)))
        pos, moved = _pulled_positions(ws, res.points, reach)
        new_seq = _dijkstra_sequence(ws, pos, moved, s, t, S, T, options.cost)
        if new_seq is None or new_seq in cache:
            break
        cand_seq, cand = _solve_and_improve(ws, new_seq, s, t, options, cache)
        if not cand.success or cand.cost >= res.cost * (1.0 - options.rtol):
            break
        seq, res = cand_seq, cand
    return seq, res


# ----------------------------------------------------------------------------------------------
# public entry points


def solve_shortest_path(graph: RegionGraph, start: ArrayLike, goal: ArrayLike,
                        start_regions: ArrayLike | None = None,
                        goal_regions: ArrayLike | None = None,
                        options: GcsOptions | None = None,
                        workspace: GcsWorkspace | None = None) -> PathSolution:
    """Shortest path from ``start`` to ``goal`` through the graph of convex sets.

    Parameters
    ----------
    graph : RegionGraph
        Regions and their intersections. A modified graph (e.g. regions rebuilt around a point
        that failed verification) is simply passed as a new ``RegionGraph``.
    start, goal : array_like of shape (n_dim,)
    start_regions, goal_regions : array_like of int, optional
        Regions containing start / goal (from the attach step); found by a containment test when
        omitted.
    options : GcsOptions, optional
    workspace : GcsWorkspace, optional
        Precomputed workspace of ``graph``; by default the cached one.

    Returns
    -------
    PathSolution
        ``status="no_path"`` when start or goal is in no region or they are not connected;
        ``"solver_failed"`` if every convex program failed.

    Raises
    ------
    InputError
        Wrong shapes, non-finite values, region indices out of range or not containing the
        point, an empty graph.
    ConfigError
        Invalid options.
    """
    t0 = time.perf_counter()
    opts = options or GcsOptions()
    if graph.n_regions == 0:
        raise InputError("region graph has no regions; hint: build the map first")
    s, t, S, T = _prepare(graph, start, goal, start_regions, goal_regions, opts.containment_tol)
    n = s.shape[0]
    lower = float(np.linalg.norm(t - s)) if opts.cost == "length" else None
    if S.size == 0 or T.size == 0:
        which = "start" if S.size == 0 else "goal"
        return _fail("no_path", f"the {which} is not inside any region", n, t0, lower)
    if opts.solver == "gcs-relaxation":
        from tango_planner.planning.relaxation import solve_relaxation

        return solve_relaxation(graph, s, t, S, T, opts, t0)
    ws = workspace if workspace is not None else GcsWorkspace.for_graph(graph, opts.k_nearest)
    seqs = _candidate_sequences(ws, s, t, S, T, opts.cost, opts.n_candidates)
    if seqs and ws.n_nodes and opts.line_candidate:
        # one more candidate: nodes pulled towards the straight segment start → goal
        pos, moved = _pulled_positions(ws, np.stack([s, t]),
                                       opts.pull_reach * float(np.linalg.norm(t - s)))
        line_seq = _dijkstra_sequence(ws, pos, moved, s, t, S, T, opts.cost)
        if line_seq is not None and line_seq not in seqs:
            seqs.append(line_seq)
    if not seqs:
        return _fail("no_path", "start and goal are not connected in the region graph", n, t0,
                     lower)
    cache: dict[tuple[int, ...], RestrictionResult] = {}
    for seq, res0 in zip(seqs, solve_restrictions(graph.regions, seqs, s, t, opts.cost),
                         strict=True):
        cache[seq] = res0
    ranked = sorted((q for q in seqs if cache[q].success), key=lambda q: cache[q].cost)
    if not ranked:
        return _fail("solver_failed", f"all {len(cache)} convex restrictions failed", n, t0,
                     lower, len(cache))
    best: tuple[tuple[int, ...], RestrictionResult] | None = None
    for seq0 in ranked[: opts.n_improve]:
        q, r = _solve_and_improve(ws, seq0, s, t, opts, cache)
        q, r = _point_update(ws, q, r, s, t, S, T, opts, cache)
        if best is None or r.cost < best[1].cost:
            best = (q, r)
    assert best is not None
    seq, res = best
    return PathSolution(success=True, status="solved",
                        message=f"path through {len(seq)} regions, cost {res.cost:.6g}",
                        waypoints=clean_waypoints(res.points), points=res.points, regions=seq,
                        cost=res.cost, lower_bound=lower,
                        solve_time_s=time.perf_counter() - t0, n_solves=len(cache),
                        solver="restriction")


def k_shortest_sequences(graph: RegionGraph, start: ArrayLike, goal: ArrayLike, k: int,
                         start_regions: ArrayLike | None = None,
                         goal_regions: ArrayLike | None = None, cost: CostName = "length",
                         max_paths: int | None = None) -> list[tuple[int, ...]]:
    """The ``k`` shortest region sequences by centre-path cost (Yen's algorithm).

    Yen's k-shortest loopless paths on the *directed* line graph whose states are "crossed the
    intersection ``e`` into region ``r``" (two per region-graph edge), placed at the Chebyshev
    centre of ``e``; a transition ``(e, r) → (e', r')`` with ``e' = (r, r')`` traverses region
    ``r`` in a straight line. Paths of this graph and region sequences (without immediate
    back-and-forth) correspond one to one, so each path is a distinct sequence. Slow (one
    Dijkstra per spur node): the exhaustive baseline of the benchmark, not for queries.

    Parameters
    ----------
    graph : RegionGraph
    start, goal : array_like of shape (n_dim,)
    k : int
        Number of sequences wanted (≥ 1).
    start_regions, goal_regions : array_like of int, optional
    cost : {"length", "energy"}
        Weights: centre distances or their squares.
    max_paths : int, optional
        Budget of paths enumerated (default ``k``; duplicates cannot occur).

    Returns
    -------
    list of tuple of int
        In order of increasing centre-path cost; fewer than ``k`` if the graph has fewer. The
        single-region sequence comes first when start and goal share a region.

    Raises
    ------
    InputError, ConfigError
        As :func:`solve_shortest_path`; ``k < 1``.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    if k < 1:
        raise ConfigError(f"k must be >= 1, got {k}")
    s, t, S, T = _prepare(graph, start, goal, start_regions, goal_regions, 1e-7)
    ws = GcsWorkspace.for_graph(graph)
    E = graph.edges
    ne = graph.n_edges
    # state 2e: crossed e = (i, j) into j;  state 2e + 1: crossed e into i
    into = np.concatenate([E[:, 1:2], E[:, 0:1]], axis=1).reshape(-1)  # region entered
    frm = np.concatenate([E[:, 0:1], E[:, 1:2]], axis=1).reshape(-1)  # region left
    cpos = np.repeat(graph.centers, 2, axis=0)
    rows_l, cols_l = [], []
    for r, inc in enumerate(ws.incident):
        if inc.size < 2:
            continue
        st_in = 2 * inc + (E[inc, 1] != r)  # states entering r
        st_out = 2 * inc + (E[inc, 1] == r)  # states leaving r through e'
        a, b = np.meshgrid(np.arange(inc.size), np.arange(inc.size), indexing="ij")
        m = a != b
        rows_l.append(st_in[a[m]])
        cols_l.append(st_out[b[m]])
    src, dst = 2 * ne, 2 * ne + 1
    start_set = {int(r) for r in S}
    goal_set = {int(r) for r in T}
    st_start = np.flatnonzero(np.isin(frm, S))
    st_goal = np.flatnonzero(np.isin(into, T))
    rows_l += [np.full(st_start.size, src), st_goal]
    cols_l += [st_start, np.full(st_goal.size, dst)]
    R = np.concatenate(rows_l) if rows_l else np.zeros(0, dtype=np.int64)
    C = np.concatenate(cols_l) if cols_l else np.zeros(0, dtype=np.int64)
    pos = np.vstack([cpos, s, t])
    d = np.linalg.norm(pos[R] - pos[C], axis=1)
    D = (d if cost == "length" else d * d) + _EPS_W
    n_states = 2 * ne + 2
    wmap = {(int(a), int(b)): float(w) for a, b, w in zip(R, C, D, strict=True)}

    def shortest(removed_nodes: set[int], removed_edges: set[tuple[int, int]],
                 root: int) -> list[int] | None:
        mask = np.ones(R.size, dtype=bool)
        if removed_nodes:
            rn = np.fromiter(removed_nodes, dtype=np.int64)
            mask &= ~np.isin(R, rn) & ~np.isin(C, rn)
        if removed_edges:
            re_ = np.array(sorted(removed_edges), dtype=np.int64)
            mask &= ~np.isin(R * n_states + C, re_[:, 0] * n_states + re_[:, 1])
        mat = csr_matrix((D[mask], (R[mask], C[mask])), shape=(n_states, n_states))
        dist, pred = dijkstra(mat, directed=True, indices=root, return_predecessors=True)
        if not np.isfinite(dist[dst]):
            return None
        return [root, *_chain(np.asarray(pred, dtype=np.int64), dst, root)]

    def cost_of(path: list[int]) -> float:
        return sum(wmap[(a, b)] for a, b in itertools.pairwise(path))

    def to_seq(path: list[int]) -> tuple[int, ...]:
        states = path[1:-1]
        return (int(frm[states[0]]), *(int(into[x]) for x in states))

    out: list[tuple[int, ...]] = []
    both = start_set & goal_set
    if both:
        out.append((min(both),))
    if ne == 0 or len(out) >= k:
        return out[:k]
    first = shortest(set(), set(), src)
    if first is None:
        return out
    A: list[list[int]] = [first]
    out.append(to_seq(first))
    B: list[tuple[float, list[int]]] = []
    budget = max_paths if max_paths is not None else k
    while len(out) < k and len(A) < budget:
        last = A[-1]
        for i in range(len(last) - 2):
            spur, root_path = last[i], last[: i + 1]
            rem_e = {(p[i], p[i + 1]) for p in A if len(p) > i + 1 and p[: i + 1] == root_path}
            res = shortest(set(root_path[:-1]), rem_e, spur)
            if res is None:
                continue
            cand = root_path[:-1] + res
            if cand not in A and all(cand != b for _, b in B):
                B.append((cost_of(cand), cand))
        if not B:
            break
        B.sort(key=lambda cb: cb[0])
        _, nxt = B.pop(0)
        A.append(nxt)
        out.append(to_seq(nxt))
    return out[:k]


def exhaustive_restriction(graph: RegionGraph, start: ArrayLike, goal: ArrayLike,
                           sequences: Sequence[Sequence[int]],
                           cost: CostName = "length") -> tuple[tuple[int, ...], RestrictionResult]:
    """Best exact restriction over the given region sequences (benchmark baseline).

    Raises
    ------
    InputError
        No sequences, or bad sequences (see :func:`solve_restriction`).
    """
    if not sequences:
        raise InputError("exhaustive_restriction: no sequences given")
    s = np.asarray(start, dtype=np.float64)
    t = np.asarray(goal, dtype=np.float64)
    best: tuple[tuple[int, ...], RestrictionResult] | None = None
    for seq in sequences:
        q = tuple(int(r) for r in seq)
        res = solve_restriction(graph.regions, q, s, t, cost)
        if best is None or res.cost < best[1].cost:
            best = (q, res)
    assert best is not None
    return best


__all__ += ["exhaustive_restriction", "path_cost"]
