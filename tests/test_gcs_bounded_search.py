"""The bounded line-graph searches give the whole graph's answers (planning/gcs.py).

The candidates and the single-route searches first run on the nodes of a start-goal ellipsoid
(``_CANDIDATE_BOUNDS`` / ``_ROUTE_BOUNDS``) and fall back to larger bounds, then the whole graph.
Ground truth: the same functions with no finite bound (the whole line graph, the code before),
on random dense graphs with holes; and the lemma itself (distances inside the bound equal the
whole graph's, bit for bit).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import tango_planner.planning.gcs as gcs
from tango_planner.bench.gcs import random_polytope_graph
from tango_planner.planning.gcs import GcsOptions, GcsWorkspace, solve_shortest_path


@pytest.fixture(scope="module")
def graph():
    return random_polytope_graph(60, 3, side=(0.12, 0.3), n_obstacles=4, rng=11)


@pytest.fixture(scope="module")
def ws(graph):
    return GcsWorkspace.build(graph, 6)


def _queries(graph, n, seed):
    gen = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        i, j = gen.choice(graph.n_regions, 2, replace=False)
        s = graph.regions[int(i)].chebyshev()[0]
        t = graph.regions[int(j)].chebyshev()[0]
        S, T = graph.containing(s), graph.containing(t)
        if S.size and T.size:
            out.append((s, t, S, T))
    return out


def _whole_graph(monkeypatch):
    monkeypatch.setattr(gcs, "_CANDIDATE_BOUNDS", ())
    monkeypatch.setattr(gcs, "_ROUTE_BOUNDS", ())


def test_distances_inside_the_bound_equal_the_whole_graph(graph, ws):
    c = graph.centers
    for s, t, S, _T in _queries(graph, 8, 1):
        full, pred_full, _ = gcs._dijkstra_from(ws, s, S, "length")
        bound = 1.2 * float(np.linalg.norm(t - s)) + 0.05
        sub = gcs._subgraph(ws, gcs._ellipse_nodes(c, s, t, bound))
        d, pred = gcs._sub_dijkstra(ws, sub, ws.lg_length[sub.entry],
                                    *gcs._attached(ws, s, S, "length", c))
        dt, _, _ = gcs._dijkstra_from(ws, t, _T, "length")
        N = ws.n_nodes
        inside = np.flatnonzero(full[:N] + dt[:N] <= bound)
        np.testing.assert_array_equal(d[inside], full[inside])  # bit for bit
        np.testing.assert_array_equal(pred[inside], pred_full[inside])
        assert np.all(d[:N] >= full[:N])  # never shorter than the whole graph's


@pytest.mark.parametrize("k", [1, 4, 12])
def test_candidates_equal_the_whole_graph_s(graph, ws, monkeypatch, k):
    qs = _queries(graph, 12, 2)
    bounded = [gcs._candidate_sequences(ws, s, t, S, T, "length", k) for s, t, S, T in qs]
    _whole_graph(monkeypatch)
    whole = [gcs._candidate_sequences(ws, s, t, S, T, "length", k) for s, t, S, T in qs]
    assert bounded == whole
    assert any(len(b) > 1 for b in bounded) or k == 1


def test_route_search_equals_the_whole_graph_s(graph, ws, monkeypatch):
    qs = _queries(graph, 12, 3)
    pulled = [gcs._pulled_positions(ws, np.stack([s, t]), 0.3 * float(np.linalg.norm(t - s)))
              for s, t, _S, _T in qs]
    bounded = [gcs._dijkstra_sequence(ws, (pos, moved), s, t, S, T, "length")
               for (pos, moved), (s, t, S, T) in zip(pulled, qs, strict=True)]
    lazy = [gcs._dijkstra_sequence(ws, gcs._Pulled(ws, np.stack([s, t]),
                                                   0.3 * float(np.linalg.norm(t - s))),
                                   s, t, S, T, "length") for s, t, S, T in qs]
    assert lazy == bounded  # ray casts on demand: the same routes
    _whole_graph(monkeypatch)
    whole = [gcs._dijkstra_sequence(ws, (pos, moved), s, t, S, T, "length")
             for (pos, moved), (s, t, S, T) in zip(pulled, qs, strict=True)]
    assert bounded == whole and sum(b is not None for b in bounded) >= 6


def test_tight_bounds_fall_back_to_the_same_answers(graph, ws, monkeypatch):
    """Bounds below every route force the fallbacks; the answers do not change."""
    qs = _queries(graph, 10, 4)
    ref = [solve_shortest_path(graph, s, t, S, T, GcsOptions(), workspace=ws) for s, t, S, T in qs]
    monkeypatch.setattr(gcs, "_CANDIDATE_BOUNDS", ((0.5, 0.0), (1.01, 0.0)))
    monkeypatch.setattr(gcs, "_ROUTE_BOUNDS", ((0.5, 0.0),))
    tight = [solve_shortest_path(graph, s, t, S, T, GcsOptions(), workspace=ws)
             for s, t, S, T in qs]
    _whole_graph(monkeypatch)
    whole = [solve_shortest_path(graph, s, t, S, T, GcsOptions(), workspace=ws)
             for s, t, S, T in qs]
    for a, b, c in zip(ref, tight, whole, strict=True):
        assert a.regions == b.regions == c.regions
        assert a.cost == b.cost == c.cost
        np.testing.assert_array_equal(a.points, c.points)


def test_energy_cost_searches_the_whole_graph(graph, ws):
    s, t, _S, _T = _queries(graph, 1, 5)[0]
    assert gcs._search_bounds(ws, s, t, "energy", gcs._CANDIDATE_BOUNDS) == [np.inf]
    b = gcs._search_bounds(ws, s, t, "length", gcs._CANDIDATE_BOUNDS)
    assert len(b) == len(gcs._CANDIDATE_BOUNDS) + 1 and b[-1] == np.inf
    assert all(x < y for x, y in itertools.pairwise(b))


def test_positions_on_demand_equal_all_at_once(graph, ws):
    gen = np.random.default_rng(6)
    poly = np.stack([graph.regions[i].chebyshev()[0] for i in (0, 5, 9, 17)])
    pos_all, moved = gcs._pulled_positions(ws, poly, 0.4)
    lazy = gcs._Pulled(ws, poly, 0.4)
    assert np.array_equal(lazy.moved, moved) and moved.size
    for _ in range(3):
        some = gen.choice(ws.n_nodes, ws.n_nodes // 4, replace=False)
        got = lazy.positions(some)
        np.testing.assert_array_equal(got[some], pos_all[some])  # bit for bit
    np.testing.assert_array_equal(lazy.positions(), pos_all)
    move = np.linalg.norm(pos_all - graph.centers, axis=1)
    assert np.all(move <= lazy.move_bound + 1e-12)
