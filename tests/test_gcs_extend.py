"""The solver workspace of a query-local graph extends the map's: same arrays, same solution."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import InputError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning.gcs import GcsWorkspace, solve_shortest_path
from tango_planner.planning.plan import PlanningWorkspace, PlanOptions
from tango_planner.planning.session import plan
from tango_planner.planning.solution import GcsOptions

_INT_FIELDS = ("lg_indptr", "lg_indices", "lg_rows", "lg_transpose", "node_rows", "node_ptr",
               "adjacency")


def _grown(m, n: int, rng: int = 5):
    """The map graph with ``n`` regions grown at safe points outside every map region."""
    q = np.random.default_rng(rng).uniform(m.robot.lower, m.robot.upper, (4000, m.robot.dof))
    q = q[m.safe_set(q)]
    ws = PlanningWorkspace(m)
    g, seeds = m.graph, []
    for x in q:
        if g.containing(x).size:
            continue
        P = ws._grow(x, np.zeros((0, m.robot.dof)), rng=0)
        if P is None or not P.contains(x, 1e-9)[0]:
            continue
        g = g.add_region(P)
        seeds.append(x)
        if len(seeds) == n:
            return g, np.array(seeds)
    pytest.skip("not enough points to grow regions at")  # pragma: no cover


def _assert_same(a: GcsWorkspace, b: GcsWorkspace) -> None:
    for name in _INT_FIELDS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    for name in ("lg_length", "lg_energy"):
        x, y = getattr(a, name), getattr(b, name)
        np.testing.assert_allclose(x, y, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(y).max()))
    assert len(a.incident) == len(b.incident)
    for x, y in zip(a.incident, b.incident, strict=True):
        np.testing.assert_array_equal(x, y)
    assert a.edge_index == b.edge_index and a.k_nearest == b.k_nearest


@pytest.mark.parametrize("k_nearest", [12, 2, 0])
def test_extended_workspace_equals_a_rebuild(tiny_map, k_nearest):
    m = tiny_map
    g, seeds = _grown(m, 2)
    assert g.n_edges > m.graph.n_edges  # the grown regions touch the map's
    base = GcsWorkspace.build(m.graph, k_nearest)
    ext = base.extend(g)
    ref = GcsWorkspace.build(g, k_nearest)
    _assert_same(ext, ref)
    # extending step by step (one region at a time) gives the same workspace
    g1 = RegionGraph.add_region(m.graph, g.regions[m.graph.n_regions])
    two = base.extend(g1).extend(g1.add_region(g.regions[-1]))
    _assert_same(two, GcsWorkspace.build(g1.add_region(g.regions[-1]), k_nearest))
    # the shared workspace is not modified
    _assert_same(base, GcsWorkspace.build(m.graph, k_nearest))
    # and the solver answers the same on both, between the grown regions and a map region
    opts = GcsOptions(k_nearest=k_nearest)
    for s, t in ((seeds[0], seeds[1]), (seeds[0], m.regions[0].seed)):
        a = solve_shortest_path(g, s, t, options=opts, workspace=ext)
        b = solve_shortest_path(g, s, t, options=opts, workspace=ref)
        assert a.status == b.status
        if a.success:
            assert a.regions == b.regions
            np.testing.assert_allclose(a.cost, b.cost, rtol=1e-9)
            np.testing.assert_allclose(a.waypoints, b.waypoints, atol=1e-7)


def test_queries_use_the_extended_workspace(tiny_map):
    """A query whose endpoint needs a grown region answers as before, on the map's workspace
    extended to its query-local graph (carried by the attachment, not by the graph)."""
    m = tiny_map
    _, seeds = _grown(m, 1, rng=9)
    opts = PlanOptions(time_parameterize=False, attach_order="grow")
    res = plan(m, seeds[0], m.regions[0].seed, opts)
    assert res.attached["start"] == "grown"
    ws = PlanningWorkspace(m)
    att = ws.attach(res.start, res.goal, opts)
    assert att.graph is not m.graph and att.solver_workspace is not None
    assert att.solver_workspace.graph is att.graph
    _assert_same(att.solver_workspace, GcsWorkspace.build(att.graph))


def test_extend_rejects_other_graphs(tiny_map):
    m = tiny_map
    base = GcsWorkspace.build(m.graph)
    with pytest.raises(InputError):  # fewer regions
        base.extend(RegionGraph(regions=m.graph.regions[:2], edges=np.zeros((0, 2), np.int64),
                                centers=np.zeros((0, m.robot.dof)), radii=np.zeros(0)))
    with pytest.raises(InputError):  # an old edge dropped
        base.extend(m.graph.drop_region(int(m.graph.edges[0, 0])))


def _cut_graph(m, rng: int = 3):
    """The map graph with a few regions cut by random colliding points, one dropped."""
    from tango_planner.planning.scene_view import cut_graph
    from tango_planner.regions.certify import sample_uniform

    g = m.graph
    gen = np.random.default_rng(rng)
    busy = np.argsort(np.bincount(g.edges.reshape(-1), minlength=g.n_regions))[::-1]
    bad = {}
    for k in busy[:3].tolist():
        pts = sample_uniform(m.regions[k].polytope, 40, gen, box=(g.lower[k], g.upper[k]))
        far = np.argsort(-np.linalg.norm(pts - m.regions[k].ellipsoid.d, axis=1))[:3]
        bad[k] = pts[far]
    cg, cut, _, _, _ = cut_graph(g, dict(enumerate(m.regions)), bad, m.robot.lower,
                                 m.robot.upper, m.options.iris.margin)
    assert cut and cg.n_edges <= g.n_edges
    return cg.drop_region(int(busy[3]))


@pytest.mark.parametrize("k_nearest", [12, 2, 0])
def test_derived_workspace_equals_a_rebuild(tiny_map, k_nearest):
    """A graph with regions cut, dropped and appended gets the rebuild's workspace from
    ``derive``, and the solver the same answers on both."""
    m = tiny_map
    base = GcsWorkspace.build(m.graph, k_nearest)
    cg = _cut_graph(m)
    assert not np.array_equal(cg.edges, m.graph.edges) or any(
        a is not b for a, b in zip(cg.regions, m.graph.regions, strict=True))
    der = base.derive(cg)
    assert der.graph is cg
    _assert_same(der, GcsWorkspace.build(cg, k_nearest))
    grown, seeds = _grown(m, 1, rng=11)
    g2 = cg.add_region(grown.regions[-1])
    _assert_same(der.derive(g2), GcsWorkspace.build(g2, k_nearest))
    _assert_same(base, GcsWorkspace.build(m.graph, k_nearest))  # never modified
    opts = GcsOptions(k_nearest=k_nearest)
    active = np.flatnonzero(cg.is_active)
    for s, t in ((seeds[0], m.regions[int(active[0])].seed),
                 (m.regions[int(active[1])].seed, m.regions[int(active[-1])].seed)):
        a = solve_shortest_path(g2, s, t, options=opts, workspace=der.derive(g2))
        b = solve_shortest_path(g2, s, t, options=opts)
        assert a.status == b.status
        if a.success:
            assert a.regions == b.regions
            np.testing.assert_allclose(a.cost, b.cost, rtol=1e-9)


def test_derive_rejects_fewer_regions(tiny_map):
    m = tiny_map
    base = GcsWorkspace.build(m.graph)
    with pytest.raises(InputError, match="fewer regions"):
        base.derive(RegionGraph(regions=m.graph.regions[:2], edges=np.zeros((0, 2), np.int64),
                                centers=np.zeros((0, m.robot.dof)), radii=np.zeros(0)))


@pytest.mark.parametrize("seed", range(6))
def test_derived_nearest_crossings_equal_a_recomputation(seed):
    """Row-wise derivation of a region's k nearest crossings (crossings dropped, moved and
    added) against computing them all again, on random centres."""
    from tango_planner.planning.gcs import _derived_knn, _region_knn

    rng = np.random.default_rng(seed)
    k, m, dim = 4, 40, 5
    old_centers = rng.normal(size=(m, dim))
    old_inc = np.arange(m, dtype=np.int64)
    old = _region_knn(old_centers, old_inc, k)
    assert old is not None
    # drop a few crossings, move a few (new centre: not carried), add new ones at the end
    dropped = rng.choice(m, 5, replace=False)
    moved = rng.choice(np.setdiff1d(np.arange(m), dropped), 3, replace=False)
    keep = np.setdiff1d(np.arange(m), dropped)
    new_ids = np.full(m, -1, dtype=np.int64)
    new_ids[keep] = np.arange(keep.size)
    centers = np.vstack([old_centers[keep], rng.normal(size=(4, dim))])
    centers[new_ids[moved]] += rng.normal(scale=0.3, size=(3, dim))
    perm = new_ids.copy()
    perm[moved] = -1  # a moved crossing is not carried
    inc = np.arange(centers.shape[0], dtype=np.int64)
    got = _derived_knn(centers, inc, old_inc, old, perm, k)
    ref = _region_knn(centers, inc, k)
    assert got is not None and ref is not None
    np.testing.assert_array_equal(np.sort(got[0], axis=1), np.sort(ref[0], axis=1))
    np.testing.assert_array_equal(got[1], ref[1])
    # and with nothing changed every row is carried
    same = _derived_knn(old_centers, old_inc, old_inc, old, np.arange(m, dtype=np.int64), k)
    assert same is not None
    np.testing.assert_array_equal(same[0], old[0])
