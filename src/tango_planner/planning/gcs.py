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
   whose nodes are pulled towards the straight segment ``s t``. For the length cost every
   search first runs on the nodes of the ellipsoid ``‖c − s‖ + ‖c − t‖ ≤ L`` of a bound ``L``
   (a few times ``‖t − s‖``): a route of cost ``≤ L`` and every shortest route to its nodes lie
   in it, so the routes found below ``L`` are the whole graph's, with the same distances; when
   the answer is not below ``L``, a larger bound and finally the whole graph is searched. The
   answers are those of the whole-graph search; only the work differs.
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
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning.relaxation import solve_relaxation
from tango_planner.planning.restriction import (
    CostName,
    RestrictionResult,
    path_cost,
    solve_restriction,
    solve_restrictions,
)
from tango_planner.planning.solution import (
    DEFAULT_K_NEAREST,
    GcsOptions,
    PathSolution,
    PathStatus,
    clean_waypoints,
    collapse_sequence,
)

__all__ = [
    "EPS_WEIGHT",
    "SOLVERS",
    "GcsOptions",
    "GcsWorkspace",
    "PathSolution",
    "PathStatus",
    "QuerySolver",
    "SolverEntry",
    "clean_waypoints",
    "goal_set_costs",
    "path_cost",
    "predecessor_chain",
    "prepare_query",
    "solve_restriction_search",
    "solve_shortest_path",
    "solver_entry",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
#: Small positive weight added to line-graph edges so that coincident centres remain edges.
EPS_WEIGHT = 1e-12
#: Point updates a workspace serves by gathering rows before it computes every node's rows
#: (:meth:`GcsWorkspace.shared_rows`; a query makes ~2–3).
SHARED_ROWS_AFTER = 8
#: Relative cost difference under which two solutions tie (the solver is accurate to ~1e-8).
_TIE_RTOL = 1e-7


@dataclass(eq=False)
class GcsWorkspace:
    """Per-graph scratch of the planner: the line graph (the stacked region inequalities are
    the graph's own, :attr:`RegionGraph.stacked`).

    Built once per :class:`RegionGraph` (:meth:`build`, or :meth:`derive` / :meth:`extend` from
    the workspace of the graph it was made from) and held by whoever plans on that graph (the
    :class:`~tango_planner.planning.plan.PlanningWorkspace`; a session shares the map graph's
    between its threads): never attached to the graph, which stays immutable. Read-only after
    construction; the derived arrays are computed once, on first use. The point updates read
    :attr:`node_inequalities` once it was computed (a warm session computes it for its many
    queries, or the workspace itself after a few queries) and otherwise gather the rows of the
    nodes they move (one query, a scene view: the same values up to rounding, without the
    ~0.3 s of every node's rows on panda7).

    Attributes
    ----------
    graph : RegionGraph
    incident : tuple of ndarray of int64
        ``incident[r]`` = indices of the region-graph edges touching region ``r``.
    lg_indptr, lg_indices : ndarray of int64
        CSR structure of the symmetric line graph (nodes = region-graph edges).
    lg_length, lg_energy : ndarray of float64
        Line-graph weights: centre distance and its square.
    lg_rows, lg_transpose : ndarray of int64
        Row of each line-graph entry, and the index of its transposed entry (computed on
        first use).
    node_rows, node_ptr : ndarray of int64
        Rows of ``A_all`` (``graph.stacked.A``) of both regions of each line-graph node
        (CSR-like: node ``e`` owns
        ``node_rows[node_ptr[e]:node_ptr[e+1]]``; computed on first use; :meth:`rows_of`
        gathers those of a few nodes).
    adjacency : ndarray of bool, shape (n_regions, n_regions)
        Symmetric adjacency matrix of the region graph.
    edge_index : dict
        ``(i, j) → e`` for every region-graph edge (``i < j``; computed on first use).
    """

    graph: RegionGraph
    incident: tuple[IntArray, ...]
    lg_indptr: IntArray
    lg_indices: IntArray
    lg_length: FloatArray
    lg_energy: FloatArray
    lg_rows: IntArray
    adjacency: NDArray[np.bool_]
    k_nearest: int
    #: :attr:`node_rows` and :attr:`node_ptr`, computed on first use.
    _node_rows: tuple[IntArray, IntArray] | None = field(default=None, repr=False,
                                                         compare=False)
    #: :attr:`lg_transpose` and :attr:`edge_index`, computed on first use.
    _transpose: IntArray | None = field(default=None, repr=False, compare=False)
    _edge_index: dict[tuple[int, int], int] | None = field(default=None, repr=False,
                                                            compare=False)
    #: Per-region k-nearest crossings (what :meth:`derive` carries over); None = recompute.
    _knn: list[_Knn] | None = field(default=None, repr=False, compare=False)
    _node_ineq: tuple[FloatArray, FloatArray] | None = field(default=None, repr=False,
                                                             compare=False)
    #: :attr:`node_row_norms`, computed on first use.
    _node_row_norms: FloatArray | None = field(default=None, repr=False, compare=False)
    #: :attr:`entry_matrix`, built on first use.
    _entry_matrix: Any = field(default=None, repr=False, compare=False)
    #: Point updates served without :attr:`node_inequalities` so far (see :meth:`shared_rows`).
    _n_pulls: int = field(default=0, repr=False, compare=False)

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
        incident = _incidence(graph)
        knn = [_region_knn(graph.centers, inc, k_nearest) for inc in incident]
        rows, cols = _symmetric_entries([_knn_pairs(inc, kn) for inc, kn in
                                         zip(incident, knn, strict=True)], graph.n_edges)
        return cls._assemble(graph, incident, rows, cols, k_nearest, knn)

    def extend(self, graph: RegionGraph) -> GcsWorkspace:
        """The workspace of ``graph``, a graph made from this one by appending regions.

        ``graph`` must hold this workspace's regions (the same objects, in the same slots),
        its edges and appended regions with their edges (what :meth:`RegionGraph.add_region`
        returns, applied once or more). Only the line-graph entries of the regions whose edge
        set changed (the appended regions and their neighbours) are recomputed; the others are
        carried over, renumbered. The result equals :meth:`build` on ``graph`` (same arrays) and
        is a new object: this workspace is never modified (it is shared between threads).

        Parameters
        ----------
        graph : RegionGraph

        Returns
        -------
        GcsWorkspace

        Raises
        ------
        InputError
            ``graph`` is not this workspace's graph with regions appended.
        """
        old = self.graph
        n0, ne0 = old.n_regions, old.n_edges
        if graph.n_regions < n0 or any(a is not b for a, b in zip(old.regions, graph.regions,
                                                                     strict=False)):
            raise InputError("extend: the graph does not start with this workspace's regions")
        nr = max(graph.n_regions, 1)
        E = graph.edges
        key_new = E[:, 0] * nr + E[:, 1]
        key_old = old.edges[:, 0] * nr + old.edges[:, 1]
        perm = np.searchsorted(key_new, key_old).astype(np.int64)
        if (np.any(perm >= key_new.size) or not np.array_equal(key_new[np.minimum(
                perm, max(key_new.size - 1, 0))], key_old)
                or int(np.count_nonzero(E[:, 1] < n0)) != ne0
                or not np.array_equal(graph.is_active[:n0], old.is_active)):
            raise InputError("extend: the graph's edges between the old regions differ from "
                             "this workspace's (not a graph with regions appended)")
        return self.derive(graph)

    def derive(self, graph: RegionGraph) -> GcsWorkspace:
        """The workspace of ``graph``, any graph made from this one's: regions cut, replaced,
        dropped or appended, edges dropped, moved or added (a scene view's cut graph, a
        repair's).

        ``graph`` must keep this workspace's region slots (as many regions or more). The
        line-graph entries of every region whose crossings are unchanged (the same edges, with
        the same Chebyshev centres) are carried over, renumbered; in the others only the
        crossings whose ``k_nearest`` nearest may differ (new or moved crossings, those that
        lost one of theirs, those a new crossing comes closer to than their farthest) are
        computed again, so the result equals :meth:`build` on ``graph`` (same arrays, up to
        the choice among exactly equidistant crossings) at the cost of what changed. Falls back
        to :meth:`build` when the edges are not sorted by ``(i, j)`` (never the case for
        graphs made by this package). The result is a new object.

        Parameters
        ----------
        graph : RegionGraph

        Returns
        -------
        GcsWorkspace

        Raises
        ------
        InputError
            ``graph`` has fewer regions than this workspace's.
        """
        old = self.graph
        n0 = old.n_regions
        if graph.n_regions < n0:
            raise InputError("derive: the graph has fewer regions than this workspace's")
        nr = max(graph.n_regions, 1)
        E = graph.edges
        key_new = E[:, 0] * nr + E[:, 1]
        if key_new.size > 1 and np.any(key_new[1:] <= key_new[:-1]):
            return type(self).build(graph, self.k_nearest)
        key_old = old.edges[:, 0] * nr + old.edges[:, 1]
        pos = np.minimum(np.searchsorted(key_new, key_old), max(key_new.size - 1, 0))
        same = np.zeros(key_old.size, dtype=bool)
        if key_new.size:
            same = key_new[pos] == key_old
            same[same] = np.all(graph.centers[pos[same]] == old.centers[same], axis=1)
        perm = np.where(same, pos, -1).astype(np.int64)
        carried = np.zeros(graph.n_edges, dtype=bool)
        carried[pos[same]] = True
        changed = np.zeros(graph.n_regions, dtype=bool)
        changed[old.edges[~same].reshape(-1)] = True
        changed[E[~carried].reshape(-1)] = True
        changed[n0:] = True
        incident = _incidence(graph)
        k = self.k_nearest
        old_knn = self._knn if self._knn is not None else [
            _region_knn(old.centers, inc, k) for inc in self.incident]
        knn: list[_Knn] = []
        for r, inc in enumerate(incident):
            if r >= n0:
                knn.append(_region_knn(graph.centers, inc, k))
            elif changed[r]:  # rows whose k nearest may differ are computed again
                knn.append(_derived_knn(graph.centers, inc, self.incident[r], old_knn[r],
                                        perm, k))
            else:  # the same crossings, renumbered (perm keeps their order)
                kn = old_knn[r]
                knn.append(None if kn is None else (perm[kn[0]], kn[1]))
        rows, cols = _symmetric_entries([_knn_pairs(inc, kn) for inc, kn in
                                         zip(incident, knn, strict=True)], graph.n_edges)
        return type(self)._assemble(graph, incident, rows, cols, k, knn)

    @classmethod
    def _assemble(cls, graph: RegionGraph, incident: tuple[IntArray, ...], rows: IntArray,
                  cols: IntArray, k_nearest: int, knn: list[_Knn] | None) -> GcsWorkspace:
        """The workspace from its line-graph entries (sorted by row, then column)."""
        nr, ne, edges = graph.n_regions, graph.n_edges, graph.edges
        indptr = np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=ne))]).astype(
            np.int64)
        d = np.linalg.norm(graph.centers[rows] - graph.centers[cols], axis=1)
        adjacency = np.zeros((nr, nr), dtype=bool)
        adjacency[edges[:, 0], edges[:, 1]] = True
        adjacency[edges[:, 1], edges[:, 0]] = True
        ws = cls(graph=graph, incident=incident, lg_indptr=indptr, lg_indices=cols,
                 lg_length=d + EPS_WEIGHT, lg_energy=d * d + EPS_WEIGHT, lg_rows=rows,
                 adjacency=adjacency, k_nearest=int(k_nearest))
        ws._knn = knn
        for arr in (indptr, cols, ws.lg_length, ws.lg_energy, rows, adjacency):
            arr.setflags(write=False)
        return ws

    @property
    def node_rows(self) -> IntArray:
        """Stacked-inequality rows of every line-graph node (class notes; first use)."""
        return self._rows()[0]

    @property
    def node_ptr(self) -> IntArray:
        """CSR pointer of :attr:`node_rows`, shape ``(n_nodes + 1,)`` (first use)."""
        return self._rows()[1]

    def _rows(self) -> tuple[IntArray, IntArray]:
        cached = self._node_rows
        if cached is None:
            cached = _node_rows(self.graph)
            for arr in cached:
                arr.setflags(write=False)
            self._node_rows = cached
        return cached

    def rows_of(self, nodes: IntArray) -> tuple[IntArray, IntArray]:
        """The :attr:`node_rows` of ``nodes`` only: ``(rows, counts)``, the rows of each node
        in turn (its first region's, then its second's) and how many each has; the same values
        as slicing :attr:`node_rows`, without computing them for every node."""
        return _node_rows(self.graph, nodes)

    @property
    def lg_transpose(self) -> IntArray:
        """Index of the transposed entry of each line-graph entry (computed on first use)."""
        cached = self._transpose
        if cached is None:
            # the entries sorted by (col, row) are the transposes of the entries sorted by
            # (row, col) (the pattern is symmetric); cols is sorted inside each row, so a
            # stable sort by col gives that order
            cached = np.argsort(self.lg_indices, kind="stable").astype(np.int64)
            cached.setflags(write=False)
            self._transpose = cached
        return cached

    @property
    def edge_index(self) -> dict[tuple[int, int], int]:
        """``(i, j) → e`` for every region-graph edge, ``i < j`` (computed on first use)."""
        cached = self._edge_index
        if cached is None:
            cached = {(int(i), int(j)): e for e, (i, j) in enumerate(self.graph.edges.tolist())}
            self._edge_index = cached
        return cached

    @property
    def n_nodes(self) -> int:
        """Number of line-graph nodes (= region-graph edges)."""
        return self.graph.n_edges

    @property
    def node_inequalities(self) -> tuple[FloatArray, FloatArray]:
        """Rows of both regions of each line-graph node and their slack at its centre.

        ``(A, slack)`` of shapes ``(len(node_rows), n_dim)`` and ``(len(node_rows),)``:
        ``A = A_all[node_rows]``, ``slack = max(b − A c_e, 0)`` with ``c_e`` the node's
        Chebyshev centre (the ray casts of the point updates read them). Computed on first use
        (idempotent, so concurrent first calls are harmless).
        """
        cached = self._node_ineq
        if cached is None:
            counts = np.diff(self.node_ptr)
            owner = np.repeat(np.arange(self.n_nodes), counts)
            A = np.ascontiguousarray(self.A_all[self.node_rows])
            slack = self.b_all[self.node_rows] - np.einsum("ij,ij->i", A,
                                                           self.graph.centers[owner])
            slack = np.maximum(slack, 0.0)
            A.setflags(write=False)
            slack.setflags(write=False)
            cached = (A, slack)
            self._node_ineq = cached
        return cached

    def shared_rows(self) -> bool:
        """Whether a point update reads :attr:`node_inequalities` (every node's rows, computed
        once: ~0.3 s on panda7) rather than gathering the rows of the nodes it moves: once they
        are computed (a warm session computes them), or from the
        :data:`SHARED_ROWS_AFTER`-th update on (a workspace that serves many queries); a one-off
        query or a scene view's few never pay for them. Both give the same positions up to
        rounding (the same products, gathered differently)."""
        if self._node_ineq is not None:
            return True
        self._n_pulls += 1  # a race only moves the switch by a call
        if self._n_pulls > SHARED_ROWS_AFTER:
            self.node_inequalities  # noqa: B018
            return True
        return False

    @property
    def node_row_norms(self) -> FloatArray:
        """Euclidean norm of each row of :attr:`node_inequalities`' ``A``, shape
        ``(len(node_rows),)``; computed on first use (idempotent)."""
        cached = self._node_row_norms
        if cached is None:
            A, _ = self.node_inequalities
            cached = np.sqrt(np.einsum("ij,ij->i", A, A))
            cached.setflags(write=False)
            self._node_row_norms = cached
        return cached

    @property
    def entry_matrix(self) -> Any:
        """The line graph as a SciPy CSR matrix whose value at each entry is its index + 1
        (exact in float64), for selecting sub-graphs; built on first use (idempotent)."""
        cached = self._entry_matrix
        if cached is None:
            from scipy.sparse import csr_matrix

            n = self.n_nodes
            cached = csr_matrix((np.arange(1, self.lg_indices.size + 1, dtype=np.float64),
                                 self.lg_indices, self.lg_indptr), shape=(n, n))
            cached.has_sorted_indices = True
            self._entry_matrix = cached
        return cached

    @property
    def A_all(self) -> FloatArray:
        """All region inequalities stacked, shape ``(Σ m_r, n_dim)`` (the graph's)."""
        return self.graph.stacked.A

    @property
    def b_all(self) -> FloatArray:
        """Right-hand sides, shape ``(Σ m_r,)``."""
        return self.graph.stacked.b

    def violation(self, points: FloatArray) -> FloatArray:
        """Largest violation of each point in each region (:meth:`RegionGraph.violation`)."""
        return self.graph.violation(points)

    def weights(self, cost: CostName) -> FloatArray:
        """Line-graph weights for ``cost``."""
        return self.lg_length if cost == "length" else self.lg_energy


def _incidence(graph: RegionGraph) -> tuple[IntArray, ...]:
    """``incident[r]`` = indices of the region-graph edges touching region ``r``."""
    ne = graph.n_edges
    edges = np.asarray(graph.edges, dtype=np.int64).reshape(-1, 2)
    # one stable sort by (region, edge) instead of a Python loop over the edges
    ends = edges.T.reshape(-1)
    eids = np.tile(np.arange(ne, dtype=np.int64), 2)
    by_region = eids[np.argsort(ends * max(ne, 1) + eids, kind="stable")]
    counts = np.bincount(ends, minlength=graph.n_regions)
    return tuple(np.split(by_region, np.cumsum(counts)[:-1]))


#: A region's k nearest crossings: ``(nn, kth)``, the edge ids of each crossing's nearest
#: (shape ``(deg, k)``, in the order of ``incident[r]``) and the distance of its farthest one;
#: None when every pair of the region's crossings is joined (``deg <= k + 1`` or ``k <= 0``).
_Knn = tuple[IntArray, FloatArray] | None


def _row_distances(C: FloatArray, rows: IntArray) -> FloatArray:
    """Distances from ``C[rows]`` to every point of ``C`` ``(m, n)``, shape ``(len(rows), m)``,
    the point itself at ∞.

    Summed coordinate by coordinate, in the order ``np.linalg.norm(x[:, None] - x[None],
    axis=2)`` sums, without the ``(r, m, n)`` temporary; a row has the same values whichever
    rows are computed with it (so a crossing's nearest do not depend on that).
    """
    D2 = np.zeros((rows.size, C.shape[0]))
    for j in range(C.shape[1]):
        dk = C[rows, j, None] - C[None, :, j]
        D2 += dk * dk
    D = np.sqrt(D2)
    D[np.arange(rows.size), rows] = np.inf
    return D


def _nearest_rows(C: FloatArray, rows: IntArray, k: int) -> tuple[IntArray, FloatArray]:
    """Local indices of the ``k`` nearest points of ``C`` to each of ``C[rows]`` (itself
    excluded), shape ``(len(rows), k)``, and the distance of the farthest of them."""
    D = _row_distances(C, rows)
    nn = np.argpartition(D, k, axis=1)[:, :k]
    return nn, D[np.arange(rows.size)[:, None], nn].max(axis=1)


def _region_knn(centers: FloatArray, inc: IntArray, k: int) -> _Knn:
    """The k nearest crossings of each crossing ``inc`` of one region (:data:`_Knn`)."""
    if k <= 0 or inc.size <= k + 1:
        return None
    nn, kth = _nearest_rows(centers[inc], np.arange(inc.size), k)
    return inc[nn], kth


def _derived_knn(centers: FloatArray, inc: IntArray, old_inc: IntArray, old: _Knn,
                 perm: IntArray, k: int) -> _Knn:
    """:func:`_region_knn` of a region whose crossings changed (now ``inc``), from its old one
    (``old`` of the crossings ``old_inc``, in old edge ids; ``perm`` maps an old edge id to
    its new one, or −1 when the edge was dropped or its centre moved): a kept crossing keeps
    its nearest unless one of them is gone or a new crossing is at most as far as its
    farthest; the other rows are computed again
    (each row's values as :func:`_region_knn` computes them)."""
    if k <= 0 or inc.size <= k + 1:
        return None
    C = centers[inc]
    if old is None:
        return _region_knn(centers, inc, k)
    nn_old, kth_old = old
    # where each old row's crossing is now (its new local index, or -1)
    rows_old_new = perm[old_inc]
    loc = np.full(rows_old_new.size, -1, dtype=np.int64)
    alive = rows_old_new >= 0
    if alive.any():
        p = np.searchsorted(inc, rows_old_new[alive])
        hit = (p < inc.size) & (inc[np.minimum(p, inc.size - 1)] == rows_old_new[alive])
        loc[np.flatnonzero(alive)[hit]] = p[hit]
    keep = (loc >= 0) & np.all(perm[nn_old] >= 0, axis=1)
    fresh = np.ones(inc.size, dtype=bool)
    fresh[loc[loc >= 0]] = False
    if keep.any() and fresh.any():  # a new crossing as near as a row's farthest: recompute
        F = C[fresh]
        X = C[loc[keep]]
        dmin = np.sqrt(np.min(np.sum((X[:, None, :] - F[None]) ** 2, axis=2), axis=1))
        idx = np.flatnonzero(keep)
        keep[idx[~(dmin > kth_old[keep])]] = False
    nn = np.empty((inc.size, k), dtype=np.int64)
    kth = np.empty(inc.size)
    filled = np.zeros(inc.size, dtype=bool)
    src = np.flatnonzero(keep)
    dst = loc[src]
    nn[dst] = perm[nn_old[src]]
    kth[dst] = kth_old[src]
    filled[dst] = True
    todo = np.flatnonzero(~filled)
    if todo.size:
        nl, kt = _nearest_rows(C, todo, k)
        nn[todo] = inc[nl]
        kth[todo] = kt
    return nn, kth


def _knn_pairs(inc: IntArray, knn: _Knn) -> tuple[IntArray, IntArray]:
    """Line-graph pairs ``(a, b)``, ``a < b`` (edge ids), of the crossings ``inc`` of one
    region: each joined to its k nearest (every pair when ``knn`` is None); may hold
    duplicates."""
    if inc.size < 2:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty
    if knn is None:
        iu, ju = np.triu_indices(inc.size, 1)
        return inc[iu], inc[ju]
    nn = knn[0]
    a = np.repeat(inc, nn.shape[1])
    b = nn.reshape(-1)
    return np.minimum(a, b), np.maximum(a, b)


def _symmetric_entries(pairs: Sequence[tuple[IntArray, IntArray]],
                       ne: int) -> tuple[IntArray, IntArray]:
    """Symmetric line-graph entries ``(rows, cols)`` of the per-region pairs, deduplicated,
    sorted by row then column. (Two crossings share at most one region, so only the pairs of
    one region can repeat.)"""
    if not any(a.size for a, _ in pairs):
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    r = np.concatenate([a for a, _ in pairs])
    c = np.concatenate([b for _, b in pairs])
    # unique pairs via one int64 key (np.unique(axis=0) sorts rows and was ~50 % of the build
    # at 8k edges)
    key0 = np.sort(r * max(ne, 1) + c)  # a sort + neighbour test beats np.unique here
    key0 = key0[np.concatenate([[True], key0[1:] != key0[:-1]])]
    r, c = key0 // max(ne, 1), key0 % max(ne, 1)
    rows = np.concatenate([r, c])
    cols = np.concatenate([c, r])
    order = np.argsort(rows * max(ne, 1) + cols, kind="stable")
    return rows[order], cols[order]


def _node_rows(graph: RegionGraph, nodes: IntArray | None = None) -> tuple[IntArray, IntArray]:
    """Rows of the stacked inequalities of both regions of each line-graph node (CSR-like).

    Node ``e = (i, j)`` owns the rows of region ``i`` followed by those of region ``j``. With
    ``nodes``: the rows of those nodes and their counts ``(rows, counts)`` instead of
    ``(node_rows, node_ptr)``.
    """
    st = graph.stacked
    edges = graph.edges if nodes is None else graph.edges[nodes]
    ends = edges.reshape(-1)  # i_0, j_0, i_1, j_1, ...: one block of rows per end
    counts = st.n_faces[ends]
    total = int(counts.sum())
    block_start = np.repeat(st.row_start[ends], counts)
    offset = np.arange(total, dtype=np.int64) - np.repeat(np.cumsum(counts) - counts, counts)
    node_rows = (block_start + offset).astype(np.int64)
    per_node = counts.reshape(-1, 2).sum(axis=1) if ends.size else np.zeros(0, dtype=np.int64)
    if nodes is not None:
        return node_rows, per_node.astype(np.int64)
    node_ptr = np.concatenate([[0], np.cumsum(per_node)]).astype(np.int64)
    return node_rows, node_ptr


# ----------------------------------------------------------------------------------------------
# query preparation


def prepare_query(graph: RegionGraph, start: ArrayLike, goal: ArrayLike,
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
            idx = np.flatnonzero(graph.violation(x[None, :])[0] <= tol).astype(np.int64)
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


def _fail(status: PathStatus, message: str, n: int, t0: float, lower: float | None,
          n_solves: int = 0, solver: str = "restriction") -> PathSolution:
    empty = np.zeros((0, n))
    return PathSolution(success=False, status=status, message=message, waypoints=empty,
                        points=empty, regions=(), cost=float("inf"), lower_bound=lower,
                        solve_time_s=time.perf_counter() - t0, n_solves=n_solves, solver=solver)


# ----------------------------------------------------------------------------------------------
# line-graph search


def _attached(ws: GcsWorkspace, x: FloatArray, regions: IntArray, cost: CostName,
              centers: FloatArray) -> tuple[IntArray, FloatArray]:
    """Line-graph nodes of ``regions`` and the weights of their edges from ``x``."""
    nodes = np.unique(np.concatenate([ws.incident[r] for r in regions])) if regions.size else \
        np.zeros(0, dtype=np.int64)
    d = np.linalg.norm(centers[nodes] - x, axis=1)
    return nodes, (d if cost == "length" else d * d) + EPS_WEIGHT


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
    nodes, w = _attached(ws, x, regions, cost, ws.graph.centers if pos is None else pos)
    indptr = np.concatenate([ws.lg_indptr, [ws.lg_indptr[-1] + nodes.size]])
    indices = np.concatenate([ws.lg_indices, nodes])
    vals = np.concatenate([ws.weights(cost) if data is None else data, w])
    mat = csr_matrix((vals, indices, indptr), shape=(N + 1, N + 1))
    dist, pred = dijkstra(mat, directed=True, indices=N, return_predecessors=True)
    return np.asarray(dist), np.asarray(pred, dtype=np.int64), nodes


@dataclass(frozen=True, eq=False)
class _Subgraph:
    """The line graph restricted to the nodes ``keep`` (sorted global indices), as CSR over
    local indices ``0..K-1`` (columns in the original order), with the global index of each
    entry (``entry``), for the searches of one query."""

    keep: IntArray
    local: IntArray
    indptr: IntArray
    indices: IntArray
    entry: IntArray


def _subgraph(ws: GcsWorkspace, keep: IntArray) -> _Subgraph:
    """The line-graph entries between the nodes ``keep`` (sorted), renumbered."""
    N, K = ws.n_nodes, keep.size
    local = np.full(N, -1, dtype=np.int64)
    local[keep] = np.arange(K, dtype=np.int64)
    # SciPy's CSR row + column selection (compiled) on a matrix whose values are entry ids
    sub = ws.entry_matrix[keep][:, keep]
    return _Subgraph(keep, local, np.asarray(sub.indptr, dtype=np.int64),
                     np.asarray(sub.indices, dtype=np.int64),
                     sub.data.astype(np.int64) - 1)


def _sub_dijkstra(ws: GcsWorkspace, sub: _Subgraph, data: FloatArray, nodes: IntArray,
                  w: FloatArray) -> tuple[FloatArray, IntArray]:
    """Dijkstra on ``sub`` (entry weights ``data``, by local entry) from a source joined to
    the global nodes ``nodes`` with weights ``w`` (those outside ``sub`` are left out).

    Returns distances and predecessors over the global ``n_nodes + 1`` nodes (the last is the
    source; nodes outside ``sub`` are unreached), as :func:`_dijkstra_from`.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    N, K = ws.n_nodes, sub.keep.size
    loc = sub.local[nodes]
    inside = loc >= 0
    indptr = np.concatenate([sub.indptr, [sub.indptr[-1] + int(inside.sum())]])
    indices = np.concatenate([sub.indices, loc[inside]])
    vals = np.concatenate([data, w[inside]])
    mat = csr_matrix((vals, indices, indptr), shape=(K + 1, K + 1))
    dist_l, pred_l = dijkstra(mat, directed=True, indices=K, return_predecessors=True)
    dist = np.full(N + 1, np.inf)
    dist[sub.keep] = dist_l[:K]
    dist[N] = 0.0
    pred_l = np.asarray(pred_l, dtype=np.int64)
    glob = np.concatenate([sub.keep, [N]])
    pred = np.full(N + 1, -9999, dtype=np.int64)
    pl = pred_l[:K]
    pred[sub.keep] = np.where(pl >= 0, glob[np.maximum(pl, 0)], -9999)
    return dist, pred


#: Bounds of the restricted line-graph searches (length cost), tried in turn:
#: ``L = factor·‖t − s‖ + frac·D`` with ``D`` the diagonal of the line-graph nodes' bounding
#: box, then the whole graph. The candidates (several routes) and the single shortest route
#: have their own; any bounds give the same answers, these the fastest measured.
_CANDIDATE_BOUNDS = ((1.25, 0.01), (1.6, 0.05))
_ROUTE_BOUNDS = ((1.15, 0.01), (1.5, 0.05))


def _search_bounds(ws: GcsWorkspace, s: FloatArray, t: FloatArray, cost: CostName,
                   ladder: tuple[tuple[float, float], ...]) -> list[float]:
    """The bounds to try in turn (``inf``: the whole line graph; energy has no bound)."""
    if cost != "length":
        return [np.inf]
    c = ws.graph.centers
    diag = float(np.linalg.norm(c.max(axis=0) - c.min(axis=0))) if c.shape[0] else 0.0
    d = float(np.linalg.norm(t - s))
    return [f * d + a * diag for f, a in ladder] + [np.inf]


def _ellipse_nodes(pos: FloatArray, s: FloatArray, t: FloatArray, bound: float) -> IntArray:
    """Nodes ``v`` with ``‖p_v − s‖ + ‖p_v − t‖ ≤ bound`` (with a relative slack of 1e-9).

    Every line-graph path weight is at least the Euclidean length of its polyline (weights
    are distances plus ``EPS_WEIGHT``), so a node on a start → goal route of cost ``≤ bound``
    lies in this ellipsoid, and so does every node of the shortest routes to it: the searches
    of such routes need only these nodes, and find the same distances and predecessors.
    """
    e = np.linalg.norm(pos - s, axis=1) + np.linalg.norm(pos - t, axis=1)
    return np.flatnonzero(e <= bound * (1.0 + 1e-9) + 1e-12).astype(np.int64)


def predecessor_chain(pred: IntArray, v: int, root: int) -> list[int]:
    """Node chain root → … → v (excluding root) from a predecessor array (SciPy's
    ``dijkstra(..., return_predecessors=True)``; a negative entry ends the chain)."""
    out = []
    while v != root and v >= 0:
        out.append(v)
        v = int(pred[v])
    out.reverse()
    return out


def _shared(e1: NDArray[np.int64], e2: NDArray[np.int64]) -> int:
    a, b = int(e1[0]), int(e1[1])
    return a if a in (int(e2[0]), int(e2[1])) else b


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
    return collapse_sequence([r0, *inner, rk])


def _candidate_sequences(ws: GcsWorkspace, s: FloatArray, t: FloatArray, S: IntArray,
                         T: IntArray, cost: CostName, k: int) -> list[tuple[int, ...]]:
    """Up to ``k`` distinct region sequences: shortest line-graph paths through each node.

    The nodes are taken by increasing cost ``d_s(v) + d_t(v)`` of the shortest start → goal
    route through them. For the length cost both searches first run on the nodes of the
    ellipsoid of a bound ``L`` (:func:`_ellipse_nodes`): the routes of cost ``≤ L`` and their
    costs are those of the whole line graph, so while the nodes taken cost ``≤ L`` the result
    is the whole graph's; when the sequences are not all found below ``L``, the next bound
    is tried (:func:`_search_bounds`, the last is the whole graph).
    """
    start_set = {int(r) for r in S}
    goal_set = {int(r) for r in T}
    base: list[tuple[int, ...]] = []
    if start_set & goal_set:
        base.append((min(start_set & goal_set),))
    N = ws.n_nodes
    if N == 0:
        return base
    centers = ws.graph.centers
    want = k + (1 if start_set & goal_set else 0)
    cap = max(50 * k, 200)
    seqs = base
    for bound in _search_bounds(ws, s, t, cost, _CANDIDATE_BOUNDS):
        if np.isfinite(bound):
            sub = _subgraph(ws, _ellipse_nodes(centers, s, t, bound))
            data = ws.weights(cost)[sub.entry]
            ds, ps = _sub_dijkstra(ws, sub, data, *_attached(ws, s, S, cost, centers))
            dt, pt = _sub_dijkstra(ws, sub, data, *_attached(ws, t, T, cost, centers))
        else:
            ds, ps, _ = _dijkstra_from(ws, s, S, cost)
            dt, pt, _ = _dijkstra_from(ws, t, T, cost)
        total = ds[:N] + dt[:N]
        finite = np.flatnonzero(np.isfinite(total))
        order = finite[np.argsort(total[finite], kind="stable")][:cap]
        seqs = list(base)
        seen = set(seqs)
        complete = order.size == cap or not np.isfinite(bound)
        for v in order.tolist():
            if total[v] > bound:  # beyond the bound: the whole graph may order differently
                complete = False
                break
            a = predecessor_chain(ps, v, N)
            b = predecessor_chain(pt, v, N)
            b.reverse()  # v → … → goal node, b[0] == v
            nodes = a + b[1:]
            seq = _sequence_from_nodes(ws, nodes, start_set, goal_set)
            if seq is None or seq in seen:
                continue
            seen.add(seq)
            seqs.append(seq)
            if len(seqs) >= want:
                complete = True
                break
        if complete:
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
    return collapse_sequence(regs)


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


class _Pulled:
    """Line-graph node positions pulled towards a polyline (:func:`_pulled_positions`), the
    ray casts done on demand for the nodes asked for (:meth:`positions`).

    The nearest polyline point of every node is computed at once (cheap); the ray cast of a
    near node (the costly part: every inequality of its two regions) only when its position
    is needed. Each node's position is computed by the same arithmetic whichever nodes are
    asked for together, so the positions do not depend on the order of the requests.

    Attributes
    ----------
    moved : ndarray of int64
        The near nodes (within ``reach`` of the polyline), whose positions may change.
    move_bound : ndarray of shape (n_nodes,)
        An upper bound on each node's move ``‖pos − c‖`` (its distance to the polyline if near,
        else 0).
    """

    def __init__(self, ws: GcsWorkspace, polyline: FloatArray, reach: float) -> None:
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
        best = dist2[rows, k]
        near = np.flatnonzero(best <= reach * reach)
        self.ws = ws
        self.moved = near
        self.d = np.zeros_like(c)
        self.d[near] = diff[near, k[near]]
        self.move_bound = np.zeros(c.shape[0])
        self.move_bound[near] = np.sqrt(best[near])
        self.is_near = np.zeros(c.shape[0], dtype=bool)
        self.is_near[near] = True
        self.todo = self.is_near.copy()  # near nodes whose ray cast is not done yet
        self.pos = np.array(c, dtype=np.float64)

    def positions(self, nodes: NDArray[np.int64] | None = None) -> FloatArray:
        """The positions array, final for ``nodes`` (default: every node) and for the nodes
        asked for before; the others hold their centres."""
        ws = self.ws
        want = (np.flatnonzero(self.todo) if nodes is None
                else nodes[self.todo[nodes]])
        if want.size == 0:
            return self.pos
        want = np.unique(want)
        self.todo[want] = False
        c = ws.graph.centers
        d = self.d[want]
        shared = ws.shared_rows()
        if shared:
            counts = ws.node_ptr[want + 1] - ws.node_ptr[want]
            # a row whose slack exceeds ‖a‖·‖d‖ cannot stop the move before λ = 1 (its ratio
            # slack / a·d is > 1): only the others are gathered (λ = min(ratios, 1) is the same)
            node_A, node_slack = ws.node_inequalities
            starts = np.repeat(ws.node_ptr[want], counts)
            offs = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
            idx = starts + offs
            slack = node_slack[idx]
            reach = np.repeat(np.sqrt(np.einsum("ij,ij->i", d, d)), counts)
            live = slack <= reach * ws.node_row_norms[idx] * (1.0 + 1e-9)
            idx = idx[live]
            slack = slack[live]
            owner = np.repeat(np.arange(want.size), counts)[live]
            ad = np.einsum("ij,ij->i", node_A[idx], d[owner])
            counts = np.bincount(owner, minlength=want.size)
        else:  # only the rows of these nodes (the same values up to rounding)
            rows, counts = ws.rows_of(want)
            d_rows = np.repeat(d, counts, axis=0)  # d of each row's node
            A = ws.A_all[rows]
            ad = np.einsum("ij,ij->i", A, d_rows)
            slack = np.maximum(ws.b_all[rows] - np.einsum(
                "ij,ij->i", A, np.repeat(c[want], counts, axis=0)), 0.0)
        # slack / ad where the row limits the move (ad > 1e-15), inf elsewhere
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = slack / ad
        ratio[~(ad > 1e-15)] = np.inf
        lam = np.ones(want.size)
        has = counts > 0
        if ratio.size:
            seg_start = (np.cumsum(counts) - counts)[has]
            lam[has] = np.minimum(np.minimum.reduceat(ratio, seg_start), 1.0)
        self.pos[want] = c[want] + (0.999 * lam)[:, None] * d
        return self.pos


def _pulled_positions(ws: GcsWorkspace, polyline: FloatArray,
                      reach: float) -> tuple[FloatArray, NDArray[np.int64]]:
    """Line-graph node positions pulled towards ``polyline``.

    For every node whose Chebyshev centre ``c_e`` lies within ``reach`` of the polyline, move it
    along the straight line to its nearest polyline point ``q_e`` as far as the intersection
    allows (an exact ray cast against both regions' inequalities; the result stays inside
    ``P_i ∩ P_j``). Line-graph distances between pulled points estimate the restriction cost
    near that polyline much better than distances between centres; far nodes keep their
    centres. Returns the positions and the indices of the moved nodes (:class:`_Pulled`
    computes them on demand).
    """
    pulled = _Pulled(ws, polyline, reach)
    return pulled.positions(), pulled.moved


def _dijkstra_sequence(ws: GcsWorkspace, pulled: _Pulled | tuple[FloatArray, IntArray],
                       s: FloatArray, t: FloatArray, S: IntArray, T: IntArray,
                       cost: CostName) -> tuple[int, ...] | None:
    """Region sequence of the shortest line-graph path with the pulled node positions.

    ``pulled`` is a :class:`_Pulled` (positions computed on demand) or ``(pos, moved)``. Only
    the line-graph weights of entries touching moved nodes are recomputed. For the length
    cost the search first runs on the nodes of the ellipsoid of a bound (as in
    :func:`_candidate_sequences`; a node outside ``‖c − s‖ + ‖c − t‖ − 2·move ≤ bound`` is
    outside it wherever it moves, so only the others are ray cast); its shortest route is the
    whole graph's when it costs no more than the bound, otherwise the next bound is tried.
    """
    N = ws.n_nodes
    goal_nodes = np.unique(np.concatenate([ws.incident[r] for r in T]))
    if goal_nodes.size == 0:
        return None
    src_nodes = np.unique(np.concatenate([ws.incident[r] for r in S])) if S.size else \
        np.zeros(0, dtype=np.int64)
    if isinstance(pulled, tuple):
        pos_all, moved = pulled
        lazy = None
    else:
        lazy, moved = pulled, pulled.moved
    c = ws.graph.centers
    is_moved = np.zeros(N, dtype=bool)
    is_moved[moved] = True
    reach_e = None
    for bound in _search_bounds(ws, s, t, cost, _ROUTE_BOUNDS):
        if np.isfinite(bound):
            if lazy is not None:
                if reach_e is None:
                    reach_e = (np.linalg.norm(c - s, axis=1) + np.linalg.norm(c - t, axis=1)
                               - 2.0 * (lazy.move_bound * (1.0 + 1e-9) + 1e-12))
                cand = np.flatnonzero(reach_e <= bound * (1.0 + 1e-9) + 1e-12)
                pos = lazy.positions(np.concatenate([cand, goal_nodes, src_nodes]))
                keep = cand[_ellipse_nodes(pos[cand], s, t, bound)]
            else:
                pos = pos_all
                keep = _ellipse_nodes(pos, s, t, bound)
            sub = _subgraph(ws, keep)
            ent = sub.entry
            data = np.array(ws.weights(cost)[ent], dtype=np.float64)
            hit = np.flatnonzero(is_moved[ws.lg_rows[ent]] | is_moved[ws.lg_indices[ent]])
        else:
            pos = lazy.positions() if lazy is not None else pos_all
            ent = np.arange(ws.lg_indices.size, dtype=np.int64)
            data = np.array(ws.weights(cost), dtype=np.float64)
            hit = np.flatnonzero(is_moved[ws.lg_rows] | is_moved[ws.lg_indices])
        if hit.size:
            dv = pos[ws.lg_rows[ent[hit]]] - pos[ws.lg_indices[ent[hit]]]
            d2 = np.einsum("ij,ij->i", dv, dv)
            data[hit] = (np.sqrt(d2) if cost == "length" else d2) + EPS_WEIGHT
        dg = np.linalg.norm(pos[goal_nodes] - t, axis=1)
        leg = (dg if cost == "length" else dg * dg) + EPS_WEIGHT
        if np.isfinite(bound):
            ds, ps = _sub_dijkstra(ws, sub, data, *_attached(ws, s, S, cost, pos))
        else:
            ds, ps, _ = _dijkstra_from(ws, s, S, cost, pos, data)
        tot = ds[goal_nodes] + leg
        if not np.any(np.isfinite(tot)):
            if np.isfinite(bound):
                continue
            return None
        i = int(np.argmin(tot))
        if tot[i] > bound:
            continue
        v = int(goal_nodes[i])
        return _sequence_from_nodes(ws, predecessor_chain(ps, v, N), {int(r) for r in S},
                                    {int(r) for r in T})
    return None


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
        new_seq = _dijkstra_sequence(ws, _Pulled(ws, res.points, reach), s, t, S, T,
                                     options.cost)
        if new_seq is None or new_seq in cache:
            break
        cand_seq, cand = _solve_and_improve(ws, new_seq, s, t, options, cache)
        if not cand.success or cand.cost >= res.cost * (1.0 - options.rtol):
            break
        seq, res = cand_seq, cand
    return seq, res


def _initial_candidates(ws: GcsWorkspace, s: FloatArray, t: FloatArray, S: IntArray,
                        T: IntArray, opts: GcsOptions) -> list[tuple[int, ...]]:
    """The centre line graph's candidates plus the one pulled towards the segment ``s t``."""
    seqs = _candidate_sequences(ws, s, t, S, T, opts.cost, opts.n_candidates)
    if seqs and ws.n_nodes and opts.line_candidate:
        # one more candidate: nodes pulled towards the straight segment start → goal
        pulled = _Pulled(ws, np.stack([s, t]), opts.pull_reach * float(np.linalg.norm(t - s)))
        line_seq = _dijkstra_sequence(ws, pulled, s, t, S, T, opts.cost)
        if line_seq is not None and line_seq not in seqs:
            seqs.append(line_seq)
    return seqs


# ----------------------------------------------------------------------------------------------
# public entry points


def solve_shortest_path(graph: RegionGraph, start: ArrayLike, goal: ArrayLike,
                        start_regions: ArrayLike | None = None,
                        goal_regions: ArrayLike | None = None,
                        options: GcsOptions | None = None,
                        workspace: GcsWorkspace | None = None) -> PathSolution:
    """Shortest path from ``start`` to ``goal`` through the graph of convex sets.

    Checks the query, then hands it to the solver ``options.solver`` names (one of
    :data:`SOLVERS`).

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
        Precomputed workspace of ``graph`` (for solvers that use one); built for this call when
        omitted (keep one per graph for many queries).

    Returns
    -------
    PathSolution
        ``status="no_path"`` when start or goal is in no region or they are not connected;
        ``"solver_failed"`` if every convex program failed.

    Raises
    ------
    InputError
        Wrong shapes, non-finite values, region indices out of range or not containing the
        point, an empty graph, a workspace of another graph.
    ConfigError
        Invalid options (an unknown solver).
    """
    t0 = time.perf_counter()
    opts = options or GcsOptions()
    entry = solver_entry(opts.solver)
    if graph.n_regions == 0:
        raise InputError("region graph has no regions; hint: build the map first")
    if workspace is not None and workspace.graph is not graph:
        raise InputError("the solver workspace belongs to another region graph; hint: "
                         "GcsWorkspace.build(graph)")
    s, t, S, T = prepare_query(graph, start, goal, start_regions, goal_regions,
                               opts.containment_tol)
    lower = float(np.linalg.norm(t - s)) if opts.cost == "length" else None
    if S.size == 0 or T.size == 0:
        which = "start" if S.size == 0 else "goal"
        return _fail(PathStatus.NO_PATH, f"the {which} is not inside any region", s.shape[0],
                     t0, lower)
    return entry.solve(graph, s, t, S, T, opts, t0, workspace)


def solve_restriction_search(graph: RegionGraph, s: FloatArray, t: FloatArray, S: IntArray,
                             T: IntArray, options: GcsOptions, t0: float | None = None,
                             workspace: GcsWorkspace | None = None) -> PathSolution:
    """Solver ``"restriction"``: line-graph candidates, exact convex restrictions, alternating
    improvement (module docstring, steps 1–4).

    Parameters
    ----------
    graph : RegionGraph
    s, t : ndarray of shape (n_dim,)
        Start and goal.
    S, T : ndarray of int64
        Regions containing start / goal (non-empty).
    options : GcsOptions
    t0 : float, optional
        ``time.perf_counter()`` at the start of the query (for ``solve_time_s``).
    workspace : GcsWorkspace, optional
        The workspace of ``graph`` (built here when omitted).

    Returns
    -------
    PathSolution
    """
    opts = options
    t0 = time.perf_counter() if t0 is None else t0
    n = s.shape[0]
    lower = float(np.linalg.norm(t - s)) if opts.cost == "length" else None
    ws = workspace if workspace is not None else GcsWorkspace.build(graph, opts.k_nearest)
    seqs = _initial_candidates(ws, s, t, S, T, opts)
    if not seqs:
        return _fail(PathStatus.NO_PATH, "start and goal are not connected in the region graph",
                     n, t0, lower)
    cache: dict[tuple[int, ...], RestrictionResult] = {}
    for seq, res0 in zip(seqs, solve_restrictions(graph.regions, seqs, s, t, opts.cost),
                         strict=True):
        cache[seq] = res0
    ranked = sorted((q for q in seqs if cache[q].success), key=lambda q: cache[q].cost)
    if not ranked:
        return _fail(PathStatus.SOLVER_FAILED, f"all {len(cache)} convex restrictions failed",
                     n, t0, lower, len(cache))
    best: tuple[tuple[int, ...], RestrictionResult] | None = None
    for seq0 in ranked[: opts.n_improve]:
        q, r = _solve_and_improve(ws, seq0, s, t, opts, cache)
        q, r = _point_update(ws, q, r, s, t, S, T, opts, cache)
        if best is None or r.cost < best[1].cost:
            best = (q, r)
    assert best is not None
    seq, res = best
    return PathSolution(success=True, status=PathStatus.SOLVED,
                        message=f"path through {len(seq)} region{'' if len(seq) == 1 else 's'}, "
                                f"cost {res.cost:.6g}",
                        waypoints=clean_waypoints(res.points), points=res.points, regions=seq,
                        cost=res.cost, lower_bound=lower,
                        solve_time_s=time.perf_counter() - t0, n_solves=len(cache),
                        solver="restriction")


# ----------------------------------------------------------------------------------------------
# the query solvers


class QuerySolver(Protocol):
    """A query solver: ``(graph, s, t, S, T, options, t0, workspace) → PathSolution``, called by
    :func:`solve_shortest_path` after the query was checked (``S``, ``T`` non-empty)."""

    def __call__(self, graph: RegionGraph, s: FloatArray, t: FloatArray, S: IntArray,
                 T: IntArray, options: GcsOptions, t0: float | None = None,
                 workspace: GcsWorkspace | None = None) -> PathSolution: ...


@dataclass(frozen=True)
class SolverEntry:
    """One registered query solver.

    Attributes
    ----------
    solve : QuerySolver
    uses_workspace : bool
        Whether it reads the graph's :class:`GcsWorkspace` (planners then keep one per graph).
    help : str
        One line for ``tango plan --solver``.
    """

    solve: QuerySolver
    uses_workspace: bool
    help: str


#: The query solvers by name (``GcsOptions.solver``, ``tango plan --solver``): the one table to
#: extend. Adding a solver is its module (a :class:`QuerySolver`) plus one entry here.
SOLVERS: dict[str, SolverEntry] = {
    "restriction": SolverEntry(solve_restriction_search, True,
                               "fast convex-restriction search (default)"),
    "gcs-relaxation": SolverEntry(solve_relaxation, False,
                                  "Drake's relaxation + rounding (small maps only; gives a lower "
                                  "bound)"),
}


def solver_entry(name: str) -> SolverEntry:
    """The registered solver ``name``.

    Raises
    ------
    ConfigError
        No solver of that name.
    """
    try:
        return SOLVERS[name]
    except (KeyError, TypeError):
        raise ConfigError(f"solver must be one of {', '.join(repr(k) for k in SOLVERS)}, got "
                          f"{name!r}") from None


# ----------------------------------------------------------------------------------------------
# goal sets


def goal_set_costs(ws: GcsWorkspace, start: FloatArray, start_regions: IntArray,
                   goals: FloatArray, goal_regions: Sequence[IntArray],
                   cost: CostName = "length") -> FloatArray:
    """Estimated cost from ``start`` to each of several goals, by one line-graph search.

    The goal set is a goal vertex joined to the line-graph nodes of every candidate's regions
    (edge weight: the node's distance to that candidate): one Dijkstra from the start gives, for
    each candidate, the cheapest line-graph route into one of its regions plus the last leg. A
    candidate sharing a region with the start costs the straight segment.

    Parameters
    ----------
    ws : GcsWorkspace
    start : ndarray of shape (n_dim,)
    start_regions : ndarray of int
        Regions containing the start.
    goals : ndarray of shape (k, n_dim)
    goal_regions : sequence of k int arrays
        Regions containing each goal (empty: the goal is in no region, cost ``inf``).
    cost : {"length", "energy"}

    Returns
    -------
    ndarray of shape (k,)
        ``inf`` where the goal is in no region or not connected to the start.
    """
    out = np.full(goals.shape[0], np.inf)
    if start_regions.size == 0:
        return out
    ds, _, _ = _dijkstra_from(ws, np.asarray(start, dtype=np.float64), start_regions, cost)
    own = {int(r) for r in start_regions}
    for i, (t, T) in enumerate(zip(goals, goal_regions, strict=True)):
        if T.size == 0:
            continue
        if own & {int(r) for r in T}:
            d = float(np.linalg.norm(t - start))
            out[i] = d if cost == "length" else d * d
            continue
        nodes = np.unique(np.concatenate([ws.incident[r] for r in T]))
        if nodes.size == 0:
            continue
        dg = np.linalg.norm(ws.graph.centers[nodes] - t, axis=1)
        out[i] = float(np.min(ds[nodes] + (dg if cost == "length" else dg * dg)))
    return out
