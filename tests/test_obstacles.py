"""Convex obstacles: the swallowing rule splits a curved cluster below the threshold, no obstacle
point is ever dropped (H-form and, by LP, V-form), hulls without safe samples are not split,
degenerate clusters, an independent point-in-hull check (Delaunay), determinism, error paths."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import Delaunay

from tango_planner.clustering import ClusterOptions, cluster
from tango_planner.errors import ConfigError, InputError
from tango_planner.regions.obstacles import (
    ConvexObstacle,
    ObstacleOptions,
    ObstacleSet,
    make_obstacles,
)


def _banana(seed: int, n: int = 600, d: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Obstacle points on a half annulus (radius 1 ± 0.1) and safe samples off the annulus in
    the box around it (many of them inside the annulus' concavity). Extra axes are thin noise."""
    rng = np.random.default_rng(seed)
    t = rng.uniform(0, np.pi, n)
    r = 1 + rng.uniform(-0.1, 0.1, n)
    pts = np.c_[r * np.cos(t), r * np.sin(t), rng.uniform(-0.1, 0.1, (n, d - 2))]
    safe = np.c_[
        rng.uniform([-1.2, -0.3], [1.2, 1.2], (3000, 2)), rng.uniform(-0.1, 0.1, (3000, d - 2))
    ]
    rs = np.linalg.norm(safe[:, :2], axis=1)
    safe = safe[(rs < 0.85) | (rs > 1.15)]
    return pts, safe


def _in_vertex_hull(vertices: np.ndarray, x: np.ndarray, tol: float = 1e-7) -> bool:
    """LP: is x a convex combination of the vertices (up to tol in each coordinate)?

    Minimise the total slack s of ``|Vᵀλ − x| ≤ s`` over ``λ ≥ 0, Σλ = 1``: zero iff x ∈ conv V.
    """
    v, d = vertices.shape
    res = linprog(
        np.concatenate([np.zeros(v), np.ones(d)]),
        A_ub=np.block([[vertices.T, -np.eye(d)], [-vertices.T, -np.eye(d)]]),
        b_ub=np.concatenate([x, -x]),
        A_eq=np.c_[np.ones((1, v)), np.zeros((1, d))],
        b_eq=[1.0],
        bounds=[(0, None)] * (v + d),
        method="highs",
    )
    return bool(res.status == 0 and res.fun <= tol)


def _assert_no_point_dropped(obs: ObstacleSet, pts: np.ndarray, *, vform: bool = False) -> None:
    n = pts.shape[0]
    members = [h.member_indices for h in obs.hulls] + [obs.point_indices]
    allidx = np.concatenate(members)
    # Partition: every index exactly once.
    np.testing.assert_array_equal(np.sort(allidx), np.arange(n))
    np.testing.assert_array_equal(obs.points, pts[obs.point_indices])
    for h in obs.hulls:
        inside = h.contains(pts[h.member_indices])
        assert inside.all(), f"hull of cluster {h.cluster}: {np.count_nonzero(~inside)} outside"
        assert h.as_polytope().contains(pts[h.member_indices], tol=h.atol).all()
        if vform:
            for i in h.member_indices:
                assert _in_vertex_hull(h.vertices, pts[i]), f"point {i} outside its vertex hull"
    assert obs.contains(pts).all()


# --------------------------------------------------------------------------------------------
# The swallowing rule
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("d", [2, 3, 4])
def test_banana_is_split_below_threshold(d: int) -> None:
    pts, safe = _banana(0, d=d)
    opts = ObstacleOptions(max_safe_fraction=0.05)
    obs = make_obstacles(pts, np.zeros(len(pts), dtype=int), safe, opts)
    st = obs.stats
    msg = (
        f"d={d}: initial safe fraction {st.initial_safe_fraction[0]:.3f}, final "
        f"{st.hull_safe_fraction.round(3).tolist()}, {st.n_splits} splits, swallowed "
        f"{st.n_safe_swallowed_initial} -> {st.n_safe_swallowed} of {st.n_safe}"
    )
    assert st.initial_safe_fraction[0] > 0.2, msg  # the whole hull swallows the concavity
    assert st.n_splits >= 1, msg
    assert obs.n_hulls >= 2, msg
    assert np.all(st.hull_safe_fraction <= 0.05), msg
    assert st.final_max_safe_fraction[0] <= 0.05, msg
    assert st.n_safe_swallowed < 0.1 * st.n_safe_swallowed_initial, msg
    # progress per level of the split recursion: one call per level, the final hull count,
    # and the same obstacles
    calls: list[tuple[int, int, int]] = []
    again = make_obstacles(pts, np.zeros(len(pts), dtype=int), safe, opts,
                           on_level=lambda *a: calls.append(a))
    assert [c[0] for c in calls] == list(range(1, len(calls) + 1)) and len(calls) >= 2
    assert calls[0][1] == 1 and calls[-1][2] == obs.n_hulls == again.n_hulls
    assert sum(c[1] for c in calls) == 1 + 2 * st.n_splits  # every tested part reported
    # Safe fractions recomputed from scratch agree with the stored ones.
    for h in obs.hulls:
        s = int(np.count_nonzero(h.contains(safe)))
        assert s == h.n_safe_inside
        assert h.safe_fraction == pytest.approx(s / (s + h.n_members))
    _assert_no_point_dropped(obs, pts)


def test_hull_without_safe_samples_is_not_split() -> None:
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(500, 3))
    safe = rng.normal(size=(400, 3)) + np.array([20.0, 0, 0])
    obs = make_obstacles(
        pts, np.zeros(500, dtype=int), safe, ObstacleOptions(max_safe_fraction=0.0)
    )
    assert obs.n_hulls == 1 and obs.stats.n_splits == 0 and obs.n_points == 0
    h = obs.hulls[0]
    assert h.n_safe_inside == 0 and h.safe_fraction == 0.0
    assert h.is_full_dimensional and h.n_vertices < 500
    _assert_no_point_dropped(obs, pts)


def test_safe_weight_and_threshold_control_splitting() -> None:
    pts, safe = _banana(2)
    labels = np.zeros(len(pts), dtype=int)
    loose = make_obstacles(pts, labels, safe, ObstacleOptions(max_safe_fraction=0.9))
    assert loose.n_hulls == 1 and loose.stats.n_splits == 0
    heavy = make_obstacles(
        pts, labels, safe, ObstacleOptions(max_safe_fraction=0.9, safe_weight=10)
    )
    assert heavy.stats.n_splits >= 1
    assert heavy.stats.initial_safe_fraction[0] > loose.stats.initial_safe_fraction[0]


def test_depth_and_size_limits_demote_to_point_obstacles() -> None:
    pts, safe = _banana(3)
    labels = np.zeros(len(pts), dtype=int)
    no_split = make_obstacles(pts, labels, safe, ObstacleOptions(max_depth=0))
    assert no_split.n_hulls == 0 and no_split.n_points == len(pts)
    assert no_split.stats.n_demoted_points == len(pts)
    _assert_no_point_dropped(no_split, pts)
    big_min = make_obstacles(pts, labels, safe, ObstacleOptions(min_hull_points=200))
    assert all(h.n_members >= 200 for h in big_min.hulls)
    assert np.all(big_min.stats.hull_safe_fraction <= 0.05)
    _assert_no_point_dropped(big_min, pts)


# --------------------------------------------------------------------------------------------
# Coverage guarantee, noise, small and degenerate clusters
# --------------------------------------------------------------------------------------------
def test_no_point_dropped_vertex_form_lp_check() -> None:
    rng = np.random.default_rng(4)
    pts = np.vstack(
        [rng.normal(0, 1, (60, 4)), rng.normal(6, 0.5, (50, 4)), rng.uniform(-9, 9, (5, 4))]
    )
    labels = np.repeat([0, 1, -1], [60, 50, 5])
    safe = rng.uniform(-3, 8, (300, 4))
    obs = make_obstacles(pts, labels, safe, ObstacleOptions(max_safe_fraction=0.02))
    _assert_no_point_dropped(obs, pts, vform=True)
    assert np.all(obs.stats.hull_safe_fraction <= 0.02)
    assert set(obs.point_indices.tolist()) >= {110, 111, 112, 113, 114}
    assert obs.stats.n_noise_points == 5


def test_noise_and_small_clusters_are_point_obstacles() -> None:
    rng = np.random.default_rng(5)
    pts = np.vstack(
        [rng.normal(0, 1, (100, 3)), rng.normal(9, 0.1, (4, 3)), rng.uniform(-5, 5, (7, 3))]
    )
    labels = np.repeat([0, 1, -1], [100, 4, 7])
    obs = make_obstacles(pts, labels, np.zeros((0, 3)))
    assert obs.n_hulls == 1
    assert obs.n_points == 11 and obs.stats.n_noise_points == 7 and obs.stats.n_demoted_points == 4
    assert np.isnan(obs.stats.initial_safe_fraction[1])
    assert obs.n_obstacles == 12
    assert obs.vertex_points().shape == (obs.hulls[0].n_vertices + 11, 3)
    _assert_no_point_dropped(obs, pts)


@pytest.mark.parametrize(
    "kind", ["collinear3", "coplanar3", "identical", "few4", "flat4", "duplicates2"]
)
def test_degenerate_clusters_are_covered(kind: str) -> None:
    rng = np.random.default_rng(6)
    if kind == "collinear3":
        t = rng.uniform(-1, 1, (30, 1))
        pts = np.array([1.0, 2.0, 3.0]) + t * np.array([[1.0, -1.0, 0.5]])
    elif kind == "coplanar3":
        uv = rng.uniform(-1, 1, (40, 2))
        pts = uv @ np.array([[1.0, 0.0, 1.0], [0.0, 1.0, -1.0]]) + 0.5
    elif kind == "identical":
        pts = np.tile([[0.3, -0.2, 0.1]], (12, 1))
    elif kind == "few4":
        pts = rng.normal(size=(9, 4))[:3].repeat(3, axis=0)  # 3 distinct points in 4-D
    elif kind == "flat4":
        pts = np.c_[rng.normal(size=(50, 3)), np.full(50, 2.0)]
    else:
        base = rng.normal(size=(20, 2))
        pts = np.vstack([base, base])
    n, d = pts.shape
    obs = make_obstacles(pts, np.zeros(n, dtype=int), rng.normal(size=(100, d)))
    assert obs.n_hulls == 1
    h = obs.hulls[0]
    assert h.is_full_dimensional == (kind == "duplicates2")
    _assert_no_point_dropped(obs, pts, vform=True)
    # A flat hull only contains safe samples lying on it; a point pushed off its plane is out.
    if not h.is_full_dimensional:
        centre = pts.mean(axis=0)
        assert h.contains(centre).all()
        off = centre + 1e-3 * h.A_eq[0]
        assert not h.contains(off).any()


def test_flat_cluster_counts_safe_samples_on_it() -> None:
    rng = np.random.default_rng(7)
    pts = np.c_[rng.uniform(-1, 1, (80, 2)), np.zeros(80)]
    safe_on = np.c_[rng.uniform(-0.5, 0.5, (30, 2)), np.zeros(30)]
    safe_off = safe_on + np.array([0, 0, 0.01])
    obs = make_obstacles(
        pts,
        np.zeros(80, dtype=int),
        np.vstack([safe_on, safe_off]),
        ObstacleOptions(max_safe_fraction=0.9),
    )
    assert obs.hulls[0].n_safe_inside == 30


def test_inside_test_matches_delaunay_in_4d() -> None:
    rng = np.random.default_rng(8)
    pts = rng.normal(size=(400, 4)) * np.array([1.0, 2.0, 0.5, 1.5])
    obs = make_obstacles(pts, np.zeros(400, dtype=int), np.zeros((0, 4)))
    h = obs.hulls[0]
    queries = rng.normal(size=(3000, 4)) * np.array([1.0, 2.0, 0.5, 1.5]) * 1.2
    ours = h.contains(queries)
    theirs = Delaunay(pts).find_simplex(queries) >= 0
    assert 0.1 < ours.mean() < 0.9
    # Two code paths (facet inequalities vs Delaunay simplices) may disagree on points within
    # rounding of the boundary; compare away from it (relative to the point magnitude).
    margin = np.max(queries @ h.A.T - h.b, axis=1)
    clear = np.abs(margin) > 1e-9 * (1.0 + np.abs(queries).max(axis=1))
    assert clear.mean() > 0.99
    np.testing.assert_array_equal(ours[clear], theirs[clear])
    # The stored vertices are a subset of the members and their hull is the same set.
    theirs_v = Delaunay(h.vertices).find_simplex(queries) >= 0
    np.testing.assert_array_equal(ours[clear], theirs_v[clear])
    assert h.n_vertices < 400


def test_swallowing_test_in_row_blocks_matches_all_facets_at_once() -> None:
    """More safe points than one row block: the blocked test keeps exactly the points within
    atol of every facet (checked against the full product), in their order."""
    from tango_planner.regions import obstacles as ob

    rng = np.random.default_rng(12)
    pts = rng.normal(size=(600, 4))
    h = ob._hull(pts, 1e-9)
    safe = rng.normal(size=(3 * ob._ROW_BLOCK + 17, 4)) * 1.1
    cand = np.flatnonzero(rng.random(safe.shape[0]) < 0.9).astype(np.int64)
    got = ob._inside(safe, h, cand)
    want = cand[np.max(safe[cand] @ h.A.T - h.b, axis=1) <= h.atol]
    assert cand.size > 2 * ob._ROW_BLOCK and 0 < want.size < cand.size
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(ob._inside(safe, h, cand[:50]), want[want < cand[50]])


def test_pipeline_cluster_then_obstacles_3d() -> None:
    rng = np.random.default_rng(9)
    t = rng.uniform(0, np.pi, 1500)
    band = np.c_[np.cos(t), np.sin(t), rng.uniform(-0.5, 0.5, 1500)] * (
        1 + rng.uniform(-0.08, 0.08, (1500, 1))
    )
    blob = rng.normal([3.0, 3.0, 0.0], 0.3, (800, 3))
    pts = np.vstack([band, blob, rng.uniform(-2, 5, (30, 3))])
    # Safe samples dense around the band (the rule compares sample counts, so the safe samples
    # must be about as dense as the obstacle points where it matters), sparse elsewhere.
    safe = np.vstack(
        [rng.uniform([-1.5, -0.5, -0.6], [1.5, 1.5, 0.6], (4000, 3)), rng.uniform(-2, 5, (2000, 3))]
    )
    keep = ~(
        (np.abs(np.linalg.norm(safe[:, :2], axis=1) - 1) < 0.15) & (np.abs(safe[:, 2]) < 0.6)
    ) & (np.linalg.norm(safe - [3.0, 3.0, 0.0], axis=1) > 1.2)
    safe = safe[keep]
    res = cluster(pts, ClusterOptions(k=20))
    obs = make_obstacles(pts, res.labels, safe, ObstacleOptions(max_safe_fraction=0.05))
    assert res.n_clusters >= 2
    assert np.all(obs.stats.hull_safe_fraction <= 0.05)
    assert np.nanmax(obs.stats.initial_safe_fraction) > 0.05  # the band's hull swallowed
    _assert_no_point_dropped(obs, pts)


# --------------------------------------------------------------------------------------------
# Determinism, immutability, errors
# --------------------------------------------------------------------------------------------
def test_deterministic_and_read_only() -> None:
    pts, safe = _banana(10, d=3)
    labels = np.zeros(len(pts), dtype=int)
    a = make_obstacles(pts, labels, safe)
    b = make_obstacles(pts.copy(), labels.copy(), safe.copy())
    assert a.n_hulls == b.n_hulls
    for ha, hb in zip(a.hulls, b.hulls, strict=True):
        np.testing.assert_array_equal(ha.member_indices, hb.member_indices)
        np.testing.assert_array_equal(ha.vertices, hb.vertices)
        np.testing.assert_array_equal(ha.A, hb.A)
    h = a.hulls[0]
    for arr in (
        h.vertices,
        h.A,
        h.b,
        h.member_indices,
        a.points,
        a.point_indices,
        a.stats.hull_safe_fraction,
    ):
        with pytest.raises(ValueError):
            arr.flat[0] = 0
    with pytest.raises(AttributeError):
        h.cluster = 3  # type: ignore[misc]


def test_all_points_kept_when_reduce_to_vertices_is_off() -> None:
    rng = np.random.default_rng(11)
    pts = rng.normal(size=(50, 3))
    obs = make_obstacles(
        pts, np.zeros(50, dtype=int), np.zeros((0, 3)), ObstacleOptions(reduce_to_vertices=False)
    )
    assert obs.hulls[0].n_vertices == 50


def test_error_paths() -> None:
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(20, 3))
    lab = np.zeros(20, dtype=int)
    safe = rng.normal(size=(5, 3))
    with pytest.raises(InputError, match="points"):
        make_obstacles(pts[0], lab, safe)
    bad = pts.copy()
    bad[0, 0] = np.nan
    with pytest.raises(InputError, match="finite"):
        make_obstacles(bad, lab, safe)
    with pytest.raises(InputError, match="labels"):
        make_obstacles(pts, lab[:-1], safe)
    with pytest.raises(InputError, match="labels"):
        make_obstacles(pts, np.full(20, -2), safe)
    with pytest.raises(InputError, match="labels"):
        make_obstacles(pts, np.full(20, 0.5), safe)
    with pytest.raises(InputError, match="safe_points"):
        make_obstacles(pts, lab, rng.normal(size=(5, 2)))
    with pytest.raises(InputError, match="safe_points"):
        make_obstacles(pts, lab, np.full((5, 3), np.inf))
    with pytest.raises(ConfigError, match="scale"):
        make_obstacles(pts, lab, safe, ObstacleOptions(scale=(1.0, 1.0)))
    for kwargs in (
        {"max_safe_fraction": 1.0},
        {"max_safe_fraction": -0.1},
        {"safe_weight": 0.0},
        {"min_hull_points": 0},
        {"max_depth": -1},
        {"kmeans_iterations": 1.5},
        {"scale": (1.0, -2.0, 1.0)},
        {"rtol": -1.0},
    ):
        with pytest.raises(ConfigError):
            ObstacleOptions(**kwargs)
    h = make_obstacles(pts, lab, safe).hulls[0]
    with pytest.raises(InputError):
        h.contains(np.zeros((2, 2)))
    with pytest.raises(InputError):
        ConvexObstacle(
            vertices=np.zeros((2, 3)),
            A=np.zeros((1, 2)),
            b=np.zeros(1),
            A_eq=np.zeros((0, 3)),
            b_eq=np.zeros(0),
            member_indices=np.arange(2),
            cluster=0,
            safe_fraction=0.0,
            n_safe_inside=0,
            atol=0.0,
        )


def test_joggle_fallback_still_covers_every_point(monkeypatch: pytest.MonkeyPatch) -> None:
    import tango_planner.regions.obstacles as mod

    real = mod.ConvexHull
    calls: list[str | None] = []

    def failing_first(points: np.ndarray, qhull_options: str | None = None) -> object:
        calls.append(qhull_options)
        if qhull_options is None:
            raise mod.QhullError("forced precision error")
        return real(points, qhull_options=qhull_options)

    monkeypatch.setattr(mod, "ConvexHull", failing_first)
    rng = np.random.default_rng(12)
    pts = rng.normal(size=(80, 3))
    pts[:40, 2] = 1e-7 * rng.normal(size=40)  # half of the points nearly coplanar
    obs = make_obstacles(pts, np.zeros(80, dtype=int), rng.normal(size=(200, 3)) + 5)
    assert "QJ" in calls
    _assert_no_point_dropped(obs, pts, vform=True)


def test_balanced_weight_is_insensitive_to_the_safe_budget() -> None:
    pts, safe = _banana(13, n=800)
    labels = np.zeros(len(pts), dtype=int)
    sub = safe[::10]
    full = make_obstacles(pts, labels, safe, ObstacleOptions(safe_weight="balanced"))
    part = make_obstacles(pts, labels, sub, ObstacleOptions(safe_weight="balanced"))
    plain = make_obstacles(pts, labels, sub, ObstacleOptions(safe_weight=1.0))
    assert part.stats.safe_weight == pytest.approx(800 / len(sub))
    f_full = full.stats.initial_safe_fraction[0]
    f_part = part.stats.initial_safe_fraction[0]
    f_plain = plain.stats.initial_safe_fraction[0]
    msg = f"balanced full {f_full:.3f}, balanced 1/10 {f_part:.3f}, w=1 on 1/10 {f_plain:.3f}"
    assert abs(f_full - f_part) < 0.05, msg
    assert f_plain < f_part - 0.15, msg
    assert np.all(part.stats.hull_safe_fraction <= 0.05)
    with pytest.raises(ConfigError):
        ObstacleOptions(safe_weight="equal")  # type: ignore[arg-type]


# --------------------------------------------------------------------------------------------
# The steps of make_obstacles
# --------------------------------------------------------------------------------------------
def test_split_bookkeeping_keeps_the_depth_first_order() -> None:
    from tango_planner.regions.obstacles import _Node, _Outcome, _Split

    split = _Split.empty(n_safe=5, n_clusters=2)
    hull = ConvexObstacle(vertices=np.eye(2), A=np.zeros((0, 2)), b=np.zeros(0),
                          A_eq=np.zeros((0, 2)), b_eq=np.zeros(0), member_indices=[0, 1],
                          cluster=7, safe_fraction=0.1, n_safe_inside=1, atol=1e-9,
                          form="vertices")
    root = _Node(1, 7, (), np.array([0, 1, 2, 3]), None)
    kids = split.absorb(root, _Outcome("split", 0.6, np.array([0, 4]),
                                       first=np.array([True, True, False, False])))
    assert [k.path for k in kids] == [(0,), (1,)] and split.n_splits == 1
    np.testing.assert_array_equal(kids[1].idx, [2, 3])
    assert split.initial[1] == 0.6 and split.swallowed_initial.tolist() == [1, 0, 0, 0, 1]
    # the second half finishes first (as a level may): the order is still depth-first
    assert split.absorb(kids[1], _Outcome("demote", 0.7, np.array([4]))) == []
    assert split.absorb(kids[0], _Outcome("keep", 0.1, np.array([0]), hull)) == []
    other = _Node(0, 3, (), np.array([4, 5]), None)
    assert split.absorb(other, _Outcome("demote")) == []
    assert split.n_demoted == 4 and split.n_hulls == 1
    assert split.final_max[1] == 0.1 and np.isnan(split.final_max[0])
    assert split.swallowed.tolist() == [1, 0, 0, 0, 0]
    lab = np.array([7, 7, 7, 7, 3, 3, -1])
    hulls, pidx, n_noise = split.sorted_leaves(lab)
    assert hulls == [hull] and n_noise == 1
    np.testing.assert_array_equal(pidx, [6, 4, 5, 2, 3])  # noise, cluster 0, then (1, (1,))


def test_split_recursion_is_the_same_on_a_thread_pool() -> None:
    from concurrent.futures import ThreadPoolExecutor

    pts, safe = _banana(3)
    lab = np.zeros(pts.shape[0], dtype=np.int64)
    opts = ObstacleOptions(max_safe_fraction=0.05)
    ref = make_obstacles(pts, lab, safe, opts)
    with ThreadPoolExecutor(2) as pool:
        par = make_obstacles(pts, lab, safe, opts, executor=pool)
    assert ref.stats.n_splits > 0
    assert len(par.hulls) == len(ref.hulls)
    for a, b in zip(par.hulls, ref.hulls, strict=True):
        np.testing.assert_array_equal(a.member_indices, b.member_indices)
    np.testing.assert_array_equal(par.point_indices, ref.point_indices)
    np.testing.assert_array_equal(par.safe_inside, ref.safe_inside)


def test_query_points_accepts_one_point_and_checks_the_dimension() -> None:
    from tango_planner.regions.obstacles import _query_points

    assert _query_points([1.0, 2.0], 2).shape == (1, 2)
    assert _query_points(np.zeros((4, 3)), 3).shape == (4, 3)
    with pytest.raises(InputError, match=r"shape \(k, 3\)"):
        _query_points(np.zeros((4, 2)), 3)
