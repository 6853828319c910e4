"""Benchmark-only baselines of the shortest-path query (``tango bench query`` / ``bench gcs``).

* :func:`k_shortest_sequences` — the ``k`` shortest region sequences by centre-path cost
  (Yen's algorithm on the directed line graph; one Dijkstra per spur node, slow);
* :func:`exhaustive_restriction` — the best exact convex restriction over given sequences.

Together they give the "exhaustive restriction over the k shortest sequences" reference the
planner's solver is compared against. They are not used by queries.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from tango_planner.errors import ConfigError, InputError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning.gcs import EPS_WEIGHT, GcsWorkspace, predecessor_chain, prepare_query
from tango_planner.planning.restriction import CostName, RestrictionResult, solve_restriction

__all__ = ["exhaustive_restriction", "k_shortest_sequences"]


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
    if k < 1:
        raise ConfigError(f"k must be >= 1, got {k}")
    s, t, S, T = prepare_query(graph, start, goal, start_regions, goal_regions, 1e-7)
    ws = GcsWorkspace.build(graph)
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
    D = (d if cost == "length" else d * d) + EPS_WEIGHT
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
        from scipy.sparse import csr_matrix  # loads when a baseline runs, not on import
        from scipy.sparse.csgraph import dijkstra

        mat = csr_matrix((D[mask], (R[mask], C[mask])), shape=(n_states, n_states))
        dist, pred = dijkstra(mat, directed=True, indices=root, return_predecessors=True)
        if not np.isfinite(dist[dst]):
            return None
        return [root, *predecessor_chain(np.asarray(pred, dtype=np.int64), dst, root)]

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
