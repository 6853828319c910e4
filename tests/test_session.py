"""The Planner session and the RRT-Connect fallback on the tiny planar3 map."""

from __future__ import annotations

import dataclasses
import itertools
import json
import threading

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError, MapFormatError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning import FallbackOptions, Planner, SessionResult, rrt_connect
from tango_planner.planning.fallback import query_seed
from tango_planner.planning.plan import PlanningWorkspace, PlanOptions, PlanStatus
from tango_planner.planning.session import plan
from tango_planner.studies.pairs import random_pairs


@pytest.fixture(scope="module")
def planner(tiny_map):
    return Planner(tiny_map)


@pytest.fixture(scope="module")
def pairs(tiny_map):
    return random_pairs(tiny_map.safe_set, 6, rng=11)


@pytest.fixture(scope="module")
def outside(tiny_map):
    """Safe configurations outside every map region (the graph cannot reach them with attach
    disabled), and safe ones inside."""
    m = tiny_map
    q = np.random.default_rng(3).uniform(m.robot.lower, m.robot.upper, size=(3000, m.robot.dof))
    q = q[m.safe_set(q)]
    inside = np.array([m.graph.containing(x).size > 0 for x in q])
    assert (~inside).sum() >= 4 and inside.sum() >= 4
    return q[~inside], q[inside]


def _dense_recheck(m, waypoints, step=0.001):
    """Independent check of a polyline: its own sampling (finer than the planner's 0.005 rad),
    the density and the collision model called directly."""
    pts = [waypoints[:1]]
    for a, b in itertools.pairwise(waypoints):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
        pts.append(a + np.linspace(0.0, 1.0, k + 1)[1:, None] * (b - a))
    P = np.vstack(pts)
    r = m.robot
    assert np.all(r.within_limits(P))
    p = m.density(P)
    assert p.min() >= m.safe_set.tau, (p.min(), m.safe_set.tau)
    if r.collision is not None:
        assert not np.any(r.in_collision(P))
    return P


def test_session_answers_like_plan(tiny_map, planner, pairs):
    ws = PlanningWorkspace(tiny_map)
    for s, g in pairs:
        ref = plan(tiny_map, s, g, workspace=ws)
        res = planner.plan(s, g)
        assert isinstance(res, SessionResult)
        assert res.status == ref.status
        if ref.success:
            assert res.fallback is None
            np.testing.assert_allclose(res.waypoints, ref.waypoints, rtol=1e-9, atol=1e-12)
            np.testing.assert_allclose(res.cost, ref.cost, rtol=1e-9)
    out = json.loads(json.dumps(planner.plan(*pairs[0]).to_json(), allow_nan=False))
    assert out["fallback"] is None and out["graph_status"] is None
    assert out["robot"] == tiny_map.robot.name
    for key in ("success", "status", "message", "waypoints", "trajectory", "pdf_score",
                "path_length", "cost", "lower_bound", "plan_time_s", "regions"):
        assert key in out
    assert planner.n_queries >= len(pairs) + 1
    assert "warmup_s" in planner.timings
    n = planner.n_queries
    assert planner.warm_query() > 0 and "warm_query_s" in planner.timings
    assert planner.n_queries == n  # a throw-away query is not counted
    assert planner.health()["status"] == "ok" and planner.info()["n_regions"] == \
        tiny_map.graph.n_regions


def test_threads_give_the_sequential_results(tiny_map, pairs, outside):
    """4 threads × N queries on one shared session = the sequential answers (fallbacks too)."""
    out, inside = outside
    no_attach = PlanOptions(attach=False)
    queries = [(s, g, None) for s, g in pairs]
    queries += [(out[i], inside[i], no_attach) for i in range(3)]
    queries += [(np.array(tiny_map.robot.lower) * 0.0, pairs[0][1], None)]  # maybe unsafe
    seq_planner = Planner(tiny_map)
    expected = [seq_planner.plan(s, g, o) for s, g, o in queries]
    assert any(r.fallback for r in expected)
    shared = Planner(tiny_map)
    results: dict[tuple[int, int], SessionResult] = {}
    errors: list[BaseException] = []

    def worker(t: int) -> None:
        try:
            order = list(range(len(queries)))
            np.random.default_rng(t).shuffle(order)  # each thread in its own order
            for i in order:
                s, g, o = queries[i]
                results[(t, i)] = shared.plan(s, g, o)
        except BaseException as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=worker, args=(t,)) for t in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join(timeout=120)
    assert not errors and not any(th.is_alive() for th in threads)
    for (_, i), res in results.items():
        ref = expected[i]
        assert (res.status, res.fallback) == (ref.status, ref.fallback)
        assert res.waypoints.shape == ref.waypoints.shape
        np.testing.assert_allclose(res.waypoints, ref.waypoints, rtol=1e-9, atol=1e-12)
    assert len(results) == 4 * len(queries)
    assert shared.n_queries == 4 * len(queries)


def test_fallback_answers_an_endpoint_outside_the_regions(tiny_map, planner, outside):
    out, inside = outside
    s, g = out[0], inside[0]
    res = planner.plan(s, g, PlanOptions(attach=False))
    # the endpoint variant: RRT-Connect from the start to a region's seed, the graph the rest
    assert res.graph_status == "attach_failed" and res.fallback == "rrtconnect-endpoint"
    assert res.success and res.status == "solved", res.message
    np.testing.assert_array_equal(res.waypoints[0], s)
    np.testing.assert_array_equal(res.waypoints[-1], g)
    _dense_recheck(tiny_map, res.waypoints)
    assert len(res.regions) >= 1 and "fallback" in res.timings
    assert tiny_map.graph.containing(g)[0] in res.regions or any(
        tiny_map.graph.regions[k].contains(g, 1e-9)[0] for k in res.regions)
    # a waypoint of the path is the seed of a map region (where the RRT leg meets the graph)
    seeds = np.array([r.seed for r in tiny_map.regions])
    assert min(np.min(np.max(np.abs(seeds - w), axis=1)) for w in res.waypoints) == 0.0
    np.testing.assert_allclose(res.path_length, np.sum(np.linalg.norm(
        np.diff(res.waypoints, axis=0), axis=1)), rtol=1e-12)
    T = res.trajectory
    assert T is not None and T.method == "stop"
    assert np.all(tiny_map.safe_set(T.positions))
    np.testing.assert_allclose(res.pdf_score, tiny_map.density(T.positions).min(), rtol=1e-12)
    js = res.to_json()
    assert js["fallback"] == "rrtconnect-endpoint" and js["graph_status"] == "attach_failed"
    # only the direct variant: RRT-Connect start → goal, no regions
    direct = Planner(tiny_map, PlanOptions(attach=False),
                     fallback=FallbackOptions(variants=("direct",)))
    res_d = direct.plan(s, g)
    # per-query options carry their own fallback
    res_q = planner.plan(s, g, PlanOptions(attach=False,
                                           fallback=FallbackOptions(variants=("direct",))))
    np.testing.assert_array_equal(res_q.waypoints, res_d.waypoints)
    assert res_d.fallback == "rrtconnect" and res_d.success and res_d.regions == ()
    _dense_recheck(tiny_map, res_d.waypoints)
    # disabled: the graph planner's own answer
    off = Planner(tiny_map, PlanOptions(attach=False, fallback=FallbackOptions(enabled=False)))
    res_off = off.plan(s, g)
    assert res_off.status == "attach_failed" and res_off.fallback is None
    assert not res_off.success


def test_fallback_connects_disconnected_components(tiny_map, pairs):
    """A map cut down to two regions without an edge: the graph says no_path, RRT-Connect
    connects the pair and the path is verified independently."""
    m = tiny_map
    for s, g in pairs:
        S, T = m.graph.containing(s), m.graph.containing(g)
        if S.size and T.size and not set(S.tolist()) & set(T.tolist()):
            break
    else:  # pragma: no cover - the fixture's pairs always have such a pair
        pytest.skip("no pair with endpoints in distinct regions")
    keep = [int(S[0]), int(T[0])]
    sub = RegionGraph(regions=tuple(m.graph.regions[k] for k in keep),
                      edges=np.zeros((0, 2), dtype=np.int64),
                      centers=np.zeros((0, m.robot.dof)), radii=np.zeros(0))
    small = dataclasses.replace(
        m, graph=sub, regions=tuple(m.regions[k] for k in keep))
    p = Planner(small)
    res = p.plan(s, g)
    assert res.graph_status == "no_path" and res.fallback == "rrtconnect-bridge"
    assert res.success, res.message
    _dense_recheck(m, res.waypoints)
    assert p.n_fallbacks == 1
    # without the bridge variant the direct one answers
    q = Planner(small, fallback=FallbackOptions(variants=("endpoint", "direct")))
    res_d = q.plan(s, g)
    assert res_d.fallback == "rrtconnect" and res_d.success
    _dense_recheck(m, res_d.waypoints)


def test_bridge_across_dropped_regions(tiny_map):
    """The edges of the start regions' neighbours removed (RegionGraph.drop_region) cut the
    start's regions off: the bridge variant joins the two components and the graph plans both
    ends."""
    m = tiny_map
    g0 = m.graph
    for s, g in random_pairs(m.safe_set, 40, rng=21):
        S, T = g0.containing(s), g0.containing(g)
        if not (S.size and T.size) or set(S.tolist()) & set(T.tolist()):
            continue
        nb = {int(k) for r in S for k in g0.neighbors(int(r))} - set(S.tolist())
        if nb & set(T.tolist()) or not nb:
            continue
        break
    else:  # pragma: no cover - the fixture's map always has such a pair
        pytest.skip("no suitable pair")
    cut = g0
    for k in sorted(nb):
        cut = cut.drop_region(k)
    # a map keeps every region active: the cut regions stay, without edges
    cut = RegionGraph(regions=g0.regions, edges=cut.edges, centers=cut.centers,
                      radii=cut.radii, box_lower=g0.lower, box_upper=g0.upper,
                      min_radius=g0.min_radius)
    assert cut.n_edges < g0.n_edges and cut.containing(s).size
    small = dataclasses.replace(m, graph=cut)
    p = Planner(small)
    graph_only = plan(small, s, g, PlanOptions(attach=False,
                                               fallback=FallbackOptions(enabled=False)))
    assert graph_only.status == "no_path"
    res = p.plan(s, g)
    assert res.graph_status == "no_path" and res.fallback == "rrtconnect-bridge", res.message
    assert res.success, res.message
    np.testing.assert_array_equal(res.waypoints[0], s)
    np.testing.assert_array_equal(res.waypoints[-1], g)
    _dense_recheck(m, res.waypoints)
    assert "bridged regions" in res.message
    np.testing.assert_allclose(res.path_length, np.sum(np.linalg.norm(
        np.diff(res.waypoints, axis=0), axis=1)), rtol=1e-12)


def test_unsafe_endpoint_is_a_status_without_fallback(tiny_map, planner):
    m = tiny_map
    q = np.random.default_rng(0).uniform(m.robot.lower, m.robot.upper, size=(2000, m.robot.dof))
    ok = m.safe_set(q)
    bad, good = q[~ok][0], q[ok][0]
    res = planner.plan(bad, good)
    assert res.status == "start_unsafe" and res.fallback is None and not res.success
    with pytest.raises(InputError):
        planner.plan(np.zeros(m.robot.dof + 1), good)
    with pytest.raises(InputError):
        rrt_connect(m.safe_set, bad, good)
    with pytest.raises(InputError):
        rrt_connect(m.safe_set, good[:2], good)


def test_rrt_connect_is_seeded_and_bounded(tiny_map, outside):
    out, inside = outside
    s, g = out[1], inside[1]
    a = rrt_connect(tiny_map.safe_set, s, g, FallbackOptions(seed=5))
    b = rrt_connect(tiny_map.safe_set, s, g, FallbackOptions(seed=5))
    assert a.success and b.success and a.seed == b.seed
    np.testing.assert_array_equal(a.waypoints, b.waypoints)
    assert query_seed(5, s, g) == a.seed != query_seed(6, s, g)
    # a pair whose straight segment is unsafe cannot be solved in (almost) no time
    pts = np.linspace(s, g, 400)
    if not np.all(tiny_map.safe_set(pts)):
        t = rrt_connect(tiny_map.safe_set, s, g, FallbackOptions(time_limit_s=1e-9))
        assert not t.success and t.status == "timeout" and t.waypoints.shape == (0, 3)


@pytest.mark.parametrize("kw", [{"time_limit_s": 0.0}, {"time_limit_s": float("nan")},
                                {"resolution": 0.02}, {"resolution": 0.0},
                                {"simplify_time_s": -1.0}, {"range": 0.0}, {"seed": -1},
                                {"variants": ()}, {"variants": ("direct", "direct")},
                                {"variants": ("nearest",)}, {"max_targets": 0},
                                {"max_targets": 1.5}, {"direct_time_limit_s": 0.0},
                                {"direct_time_limit_s": float("inf")}])
def test_fallback_option_errors(kw):
    with pytest.raises(ConfigError):
        FallbackOptions(**kw)


def test_planner_errors(tmp_path, tiny_map):
    with pytest.raises(ConfigError):
        Planner("not a map")  # type: ignore[arg-type]
    with pytest.raises(MapFormatError):
        Planner.from_file(tmp_path / "missing.tmap")
    with pytest.raises(ConfigError):
        rrt_connect(tiny_map.safe_set, tiny_map.regions[0].seed, tiny_map.regions[1].seed,
                    max_step=0.0)


def test_solver_workspace_is_the_sessions_not_the_maps(tiny_map):
    """The map graph carries no solver scratch: the session builds the solver workspace once
    and shares it between its threads' planning workspaces (warm start stays warm)."""
    from tango_planner.planning.gcs import GcsWorkspace

    g = tiny_map.graph
    before = dict(vars(g))
    p = Planner(tiny_map)
    shared = p._gcs_workspace
    assert isinstance(shared, GcsWorkspace) and shared.graph is g
    assert shared._node_ineq is not None  # warmed: the point updates' rows are ready
    seen = []

    def worker():
        seen.append(p.workspace().gcs_workspace(p.options.gcs.k_nearest))

    t = threading.Thread(target=worker)
    t.start()
    t.join()
    assert seen[0] is shared and p.workspace().gcs_workspace(12) is shared
    p.plan(tiny_map.regions[0].seed, tiny_map.regions[-1].seed)
    assert p.workspace().gcs_workspace(12) is shared  # a query reuses it, builds nothing
    assert vars(g).keys() == before.keys()  # nothing attached to the map's graph
    # a workspace for another graph is refused
    other = RegionGraph(regions=g.regions, edges=g.edges, centers=g.centers, radii=g.radii)
    with pytest.raises(ConfigError, match="another region graph"):
        PlanningWorkspace(tiny_map, gcs_workspace=GcsWorkspace.build(other))


def test_the_last_resort_gets_its_own_time_budget(tiny_map, monkeypatch):
    """The direct variant (RRT-Connect start -> goal) runs with direct_time_limit_s, the other
    variants with time_limit_s."""
    import tango_planner.planning.session as session_mod
    from tango_planner.planning.plan import PlanResult

    seen: list[tuple[float, float]] = []
    real = session_mod.rrt_connect

    def spy(safe_set, a, b, options=None, **kw):
        seen.append((float(options.time_limit_s), float(options.direct_time_limit_s)))
        return real(safe_set, a, b, options, **kw)

    monkeypatch.setattr(session_mod, "rrt_connect", spy)
    fb = FallbackOptions(time_limit_s=0.5, direct_time_limit_s=1.5, variants=("direct",))
    p = Planner(tiny_map, PlanOptions(time_parameterize=False, fallback=fb), warm=False)
    s, g = random_pairs(tiny_map.safe_set, 1, rng=5)[0]
    res = p.plan(s, g)
    fake = dataclasses.replace(res, success=False, status=PlanStatus.NO_PATH)
    assert isinstance(fake, PlanResult)
    p._fallback(fake, "no_path", p.options)
    assert seen and seen[-1] == (1.5, 1.5)
