"""GCS shortest path: known answers on box maps, invariants, cross-checks, error paths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tango_planner.bench.gcs import random_polytope_graph
from tango_planner.bench.gcs_baselines import exhaustive_restriction, k_shortest_sequences
from tango_planner.errors import ConfigError, InputError
from tango_planner.graph.build import build_graph
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning.gcs import (
    GcsOptions,
    GcsWorkspace,
    clean_waypoints,
    solve_shortest_path,
)
from tango_planner.planning.restriction import path_cost, solve_restriction
from tango_planner.regions.polytope import Polytope

box = Polytope.from_box


@pytest.fixture(scope="module")
def l_graph() -> RegionGraph:
    # L-shaped corridor: A = [0,2]x[0,1], B = [1,2]x[0,3]
    return build_graph([box([0, 0], [2, 1]), box([1, 0], [2, 3])], min_radius=1e-4)


@pytest.fixture(scope="module")
def z_graph() -> RegionGraph:
    """3-D Z corridor (z in [0, 1]) with a long detour corridor and a far-away distractor."""
    regs = [
        box([0, 0, 0], [3, 1, 1]),  # 0: A
        box([2, 0, 0], [3, 3, 1]),  # 1: B
        box([2, 2, 0], [5, 3, 1]),  # 2: C
        box([0, -4, 0], [1, 1, 1]),  # 3: detour down from A
        box([0, -4, 0], [6, -3, 1]),  # 4: along the bottom
        box([5, -4, 0], [6, 3, 1]),  # 5: up to C's level (C ∩ 5 = [5,5]x.. is flat: no edge)
        box([4.5, 2.2, 0], [6, 3, 1]),  # 6: joins 5 and C
        box([10, 10, 10], [11, 11, 11]),  # 7: isolated
    ]
    return build_graph(regs, min_radius=1e-4)


S_Z = np.array([0.5, 0.5, 0.5])
T_Z = np.array([4.5, 2.5, 0.5])


def _assert_feasible(graph: RegionGraph, sol, tol: float = 1e-6) -> None:
    pts = sol.points
    assert pts.shape[0] == len(sol.regions) + 1
    for k, r in enumerate(sol.regions):
        P = graph.regions[r]
        assert P.contains(pts[k], tol)[0] and P.contains(pts[k + 1], tol)[0]
    for a, b in zip(sol.regions[:-1], sol.regions[1:], strict=True):
        assert a != b


def test_l_corridor_length_known_answer(l_graph):
    s, t = np.array([0.0, 0.5]), np.array([1.5, 3.0])
    sol = solve_shortest_path(l_graph, s, t)
    assert sol.success and sol.status == "solved"
    expected = math.hypot(1.0, 0.5) + math.hypot(0.5, 2.0)  # taut string over the corner (1,1)
    assert sol.cost == pytest.approx(expected, abs=1e-6)
    assert sol.regions == (0, 1)
    np.testing.assert_allclose(sol.waypoints, [[0, 0.5], [1, 1], [1.5, 3]], atol=1e-5)
    assert sol.lower_bound == pytest.approx(float(np.linalg.norm(t - s)))
    assert sol.lower_bound <= sol.cost
    _assert_feasible(l_graph, sol)


def test_l_corridor_energy_known_answer(l_graph):
    # min |x-s|^2 + |t-x|^2 over x in [1,2]x[0,1]: separable, x = clip((s+t)/2) = (1, 1)
    sol = solve_shortest_path(l_graph, [0.0, 0.5], [1.5, 3.0], options=GcsOptions(cost="energy"))
    assert sol.success
    assert sol.cost == pytest.approx(1.0 + 0.25 + 0.25 + 4.0, abs=1e-6)
    np.testing.assert_allclose(sol.points[1], [1.0, 1.0], atol=1e-5)
    assert sol.lower_bound is None


def test_z_corridor_3d_known_answer_ignores_detour(z_graph):
    sol = solve_shortest_path(z_graph, S_Z, T_Z)
    assert sol.success
    expected = 2 * math.sqrt(1.5**2 + 0.5**2) + math.sqrt(2.0)  # over corners (2,1) and (3,2)
    assert sol.cost == pytest.approx(expected, abs=1e-6)
    assert sol.regions == (0, 1, 2)
    np.testing.assert_allclose(sol.waypoints, [S_Z, [2, 1, 0.5], [3, 2, 0.5], T_Z], atol=1e-5)
    _assert_feasible(z_graph, sol)


def test_detour_taken_when_short_route_removed(z_graph):
    # drop region B: the only route is the long detour 0 -> 3 -> 4 -> 5 -> 6 -> 2
    regs = [P for i, P in enumerate(z_graph.regions) if i != 1]
    g2 = build_graph(regs, min_radius=1e-4)
    sol = solve_shortest_path(g2, S_Z, T_Z)
    assert sol.success
    # the start is also in the detour region (now index 2), the goal on the boundary of 5:
    # taut string (0.5,0.5) -> (1,-3) -> (5,-3) -> (5,2.2) -> (4.5,2.5)
    assert sol.regions == (2, 3, 4, 5)
    _assert_feasible(g2, sol)
    expected = math.hypot(0.5, 3.5) + 4.0 + 5.2 + math.hypot(0.5, 0.3)
    assert sol.cost == pytest.approx(expected, abs=1e-6)
    # a workspace of the other graph is refused; the new graph's gives the same answer
    with pytest.raises(InputError, match="another region graph"):
        solve_shortest_path(g2, S_Z, T_Z, workspace=GcsWorkspace.build(z_graph))
    again = solve_shortest_path(g2, S_Z, T_Z, workspace=GcsWorkspace.build(g2))
    assert again.regions == sol.regions and again.cost == sol.cost


def test_same_region_is_straight_line(z_graph):
    s, t = np.array([0.2, 0.2, 0.2]), np.array([2.8, 0.9, 0.9])
    sol = solve_shortest_path(z_graph, s, t)
    assert sol.success and sol.regions == (0,)
    assert sol.cost == pytest.approx(float(np.linalg.norm(t - s)))
    assert sol.waypoints.shape == (2, 3)


def test_no_path_disconnected_and_outside(z_graph):
    sol = solve_shortest_path(z_graph, S_Z, [10.5, 10.5, 10.5])
    assert not sol.success and sol.status == "no_path"
    assert sol.waypoints.shape == (0, 3) and math.isinf(sol.cost)
    sol = solve_shortest_path(z_graph, [-5.0, 9.0, 0.5], T_Z)
    assert not sol.success and sol.status == "no_path" and "start" in sol.message


def test_given_start_regions_are_used_and_checked(z_graph):
    sol = solve_shortest_path(z_graph, S_Z, T_Z, start_regions=[0], goal_regions=[2])
    assert sol.success and sol.regions == (0, 1, 2)
    with pytest.raises(InputError, match="not inside"):
        solve_shortest_path(z_graph, S_Z, T_Z, start_regions=[2])
    with pytest.raises(InputError, match="indices"):
        solve_shortest_path(z_graph, S_Z, T_Z, start_regions=[99])


def test_bad_inputs_and_options(z_graph):
    with pytest.raises(InputError, match="shape"):
        solve_shortest_path(z_graph, [0.0, 0.5], T_Z)
    with pytest.raises(InputError):
        solve_shortest_path(z_graph, [np.nan, 0.5, 0.5], T_Z)
    for bad in ({"cost": "time"}, {"solver": ""}, {"n_candidates": 0}, {"rtol": 0.0},
                {"max_rounded_paths": 0}, {"n_improve": 0}):
        with pytest.raises(ConfigError):
            GcsOptions(**bad)  # type: ignore[arg-type]
    # a name outside the solver table: refused by the query (and by PlanOptions)
    with pytest.raises(ConfigError, match="solver must be one of 'restriction'"):
        solve_shortest_path(z_graph, S_Z, T_Z, options=GcsOptions(solver="mip"))
    with pytest.raises(InputError, match="consecutive"):
        solve_restriction(z_graph.regions, [0, 0], S_Z, T_Z)
    with pytest.raises(InputError, match="empty"):
        solve_restriction(z_graph.regions, [], S_Z, T_Z)


def test_restriction_infeasible_is_a_status(z_graph):
    res = solve_restriction(z_graph.regions, [0, 7], S_Z, T_Z)  # 0 and 7 do not intersect
    assert not res.success and math.isinf(res.cost)


def test_clean_waypoints_merges_and_drops_collinear():
    pts = np.array([[0, 0], [0, 0], [1, 0], [2, 0], [2, 0], [2, 1.0]])
    out = clean_waypoints(pts)
    np.testing.assert_allclose(out, [[0, 0], [2, 0], [2, 1]])
    assert path_cost(out) == pytest.approx(path_cost(pts))


def test_k_shortest_sequences_distinct_and_contain_both_routes(z_graph):
    seqs = k_shortest_sequences(z_graph, S_Z, T_Z, 5)
    assert len(seqs) == len(set(seqs)) >= 2
    assert seqs[0] == (0, 1, 2)
    assert (3, 4, 5, 6) in seqs  # the detour (start also in 3, goal on the boundary of 6)
    best_seq, best = exhaustive_restriction(z_graph, S_Z, T_Z, seqs)
    assert best_seq[-3:] == (0, 1, 2)  # (3, 0, 1, 2) ties: the start is in 0 and 3
    assert best.cost == pytest.approx(solve_shortest_path(z_graph, S_Z, T_Z).cost, abs=1e-7)


@pytest.fixture(scope="module")
def random_graph() -> RegionGraph:
    return random_polytope_graph(40, 3, side=(0.15, 0.4), rng=7)


def _queries(graph: RegionGraph, n: int, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    gen = np.random.default_rng(seed)
    out = []
    for _ in range(200):
        i, j = gen.choice(graph.n_regions, 2, replace=False)
        s = graph.regions[int(i)].chebyshev()[0]
        t = graph.regions[int(j)].chebyshev()[0]
        if np.linalg.norm(s - t) > 0.6:
            out.append((s, t))
        if len(out) == n:
            break
    return out


def test_random_graph_near_exhaustive_and_feasible(random_graph):
    n_ok = 0
    for s, t in _queries(random_graph, 6, 1):
        sol = solve_shortest_path(random_graph, s, t)
        if not sol.success:
            assert sol.status == "no_path"
            assert not k_shortest_sequences(random_graph, s, t, 1)
            continue
        n_ok += 1
        _assert_feasible(random_graph, sol)
        assert sol.lower_bound is not None and sol.lower_bound <= sol.cost + 1e-9
        seqs = k_shortest_sequences(random_graph, s, t, 20)
        _, ex = exhaustive_restriction(random_graph, s, t, seqs)
        assert sol.cost <= ex.cost * 1.02 + 1e-9
        assert sol.cost == pytest.approx(path_cost(sol.waypoints), rel=1e-9)
    assert n_ok >= 3


def test_relaxation_agrees_on_tiny_graph_and_bounds(z_graph, l_graph):
    opts = GcsOptions(solver="gcs-relaxation")
    sol = solve_shortest_path(z_graph, S_Z, T_Z, options=opts)
    ref = solve_shortest_path(z_graph, S_Z, T_Z)
    assert sol.success and sol.solver == "gcs-relaxation"
    assert sol.cost == pytest.approx(ref.cost, abs=1e-6)
    assert sol.lower_bound is not None and sol.lower_bound <= sol.cost + 1e-6
    assert sol.lower_bound == pytest.approx(ref.cost, rel=1e-4)  # this relaxation is tight
    sol_e = solve_shortest_path(l_graph, [0.0, 0.5], [1.5, 3.0],
                                options=GcsOptions(solver="gcs-relaxation", cost="energy"))
    assert sol_e.cost == pytest.approx(5.5, abs=1e-5)
    assert sol_e.lower_bound is not None and sol_e.lower_bound <= sol_e.cost + 1e-6


def test_relaxation_lower_bound_on_random_graph():
    g = random_polytope_graph(15, 3, rng=3)
    for s, t in _queries(g, 2, 5):
        ours = solve_shortest_path(g, s, t)
        rl = solve_shortest_path(g, s, t, options=GcsOptions(solver="gcs-relaxation"))
        assert ours.success == rl.success
        if ours.success:
            assert rl.lower_bound is not None
            assert rl.lower_bound <= ours.cost + 1e-6
            assert rl.lower_bound <= rl.cost + 1e-6


def test_batched_restrictions_match_individual_and_fall_back(z_graph):
    from tango_planner.planning.restriction import solve_restrictions

    seqs = [(0, 1, 2), (0,), (3, 4, 5, 6, 2), (0, 7)]  # the last one is infeasible
    batch = solve_restrictions(z_graph.regions, seqs, S_Z, T_Z)
    assert len(batch) == len(seqs)
    for q, r in zip(seqs, batch, strict=True):
        ref = solve_restriction(z_graph.regions, q, S_Z, T_Z)
        assert r.success == ref.success
        if ref.success:
            assert r.cost == pytest.approx(ref.cost, rel=1e-7)
    assert not batch[3].success
    ok = solve_restrictions(z_graph.regions, seqs[:3], S_Z, T_Z, "energy")
    for q, r in zip(seqs[:3], ok, strict=True):
        assert r.cost == pytest.approx(solve_restriction(z_graph.regions, q, S_Z, T_Z,
                                                         "energy").cost, rel=1e-6)
