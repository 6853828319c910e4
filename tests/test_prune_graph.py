"""Pruning rule and region graph: containment/coverage drops, edges only between intersecting
regions, completeness against brute force."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.graph.build import build_graph, candidate_pairs
from tango_planner.regions.certify import sample_uniform
from tango_planner.regions.iris import IrisOptions, Region, grow_regions
from tango_planner.regions.polytope import Polytope, chebyshev_ball
from tango_planner.regions.prune import PruneOptions, prune_regions


def _box_region(lo, hi) -> Region:
    return Region.from_polytope(Polytope.from_box(lo, hi))


def _covered_fraction(reg: Region, others: list[Region], rng, n: int = 4000) -> tuple[float, float]:
    x = sample_uniform(reg.polytope, n, rng, box=(reg.box_lower, reg.box_upper))
    inside = np.stack([o.polytope.contains(x, tol=0.0) for o in others]) if others else \
        np.zeros((1, n), bool)
    return float(inside.mean(1).max()), float(inside.any(0).mean())


def test_prune_contained_covered_and_kept() -> None:
    big = _box_region([0, 0], [4, 4])
    inner = _box_region([1, 1], [2, 2])                 # contained
    mostly = _box_region([3.0, 0.0], [4.2, 1.0])        # 5/6 ≈ 0.83 covered: kept
    almost = _box_region([3.5, 0.5], [4.02, 1.5])       # ≈ 0.96 covered by big
    outside = _box_region([5, 5], [6, 6])               # disjoint
    regs = [inner, mostly, big, almost, outside]
    res = prune_regions(regs, PruneOptions(max_covered_fraction=0.9), rng=0)
    assert set(res.dropped_contained.tolist()) == {0}
    assert set(res.dropped_covered.tolist()) == {3}
    assert set(res.kept.tolist()) == {1, 2, 4}
    assert res.kept[0] == 2  # largest first
    # with 1.0 only containment drops
    res = prune_regions(regs, PruneOptions(max_covered_fraction=1.0), rng=0)
    assert set(res.kept.tolist()) == {1, 2, 3, 4}


def test_union_rule_prunes_region_covered_by_two() -> None:
    left = _box_region([0, 0], [2, 2])
    right = _box_region([2, 0], [4, 2.1])
    middle = _box_region([1, 0.5], [3, 1.5])  # half in each, covered by the union only
    res_one = prune_regions([left, right, middle], PruneOptions(cover_by="one"), rng=0)
    res_union = prune_regions([left, right, middle], PruneOptions(cover_by="union"), rng=0)
    assert 2 in res_one.kept.tolist()
    assert 2 in res_union.dropped_covered.tolist()


def test_pruning_never_drops_beyond_the_rule() -> None:
    # Random IRIS regions; check every decision against an independent, larger estimate.
    rng = np.random.default_rng(5)
    lo, hi = -np.pi * np.ones(3), np.pi * np.ones(3)
    X = rng.uniform(lo, hi, (400, 3))
    seeds = rng.uniform(lo, hi, (40, 3))
    rs = grow_regions(seeds, X, [], lo, hi, IrisOptions(n_workers=1, batch_size=40))
    regs = list(rs.regions)
    thr = 0.7
    for cover_by in ("one", "union"):
        res = prune_regions(regs, PruneOptions(max_covered_fraction=thr, cover_by=cover_by),
                            rng=1)
        assert len(res.kept) + len(res.dropped_contained) + len(res.dropped_covered) == len(regs)
        vols = np.array([r.volume_proxy for r in regs])
        kept = res.kept.tolist()
        check = np.random.default_rng(2)
        col = 0 if cover_by == "one" else 1
        for i in range(len(regs)):
            larger_kept = [regs[j] for j in kept if vols[j] > vols[i]]
            f = _covered_fraction(regs[i], larger_kept, check)[col]
            if i in res.dropped_covered or i in res.dropped_contained:
                assert f > thr - 0.05, (i, f)
            else:
                assert f <= thr + 0.05, (i, f)
        assert len(res.dropped_covered) + len(res.dropped_contained) > 0


def test_prune_errors() -> None:
    for bad in ({"max_covered_fraction": 0.0}, {"cover_by": "all"}, {"n_samples": 0}):
        with pytest.raises(ConfigError):
            PruneOptions(**bad)  # type: ignore[arg-type]
    with pytest.raises(InputError):
        prune_regions([_box_region([0, 0], [1, 1]), _box_region([0, 0, 0], [1, 1, 1])])
    assert prune_regions([]).regions == ()


def test_candidate_pairs_vs_brute_force() -> None:
    rng = np.random.default_rng(0)
    lo = rng.uniform(0, 10, (300, 3))
    hi = lo + rng.uniform(0.1, 2.0, (300, 3))
    pairs = candidate_pairs(lo, hi, chunk=64)
    brute = [(i, j) for i, j in itertools.combinations(range(300), 2)
             if np.all(np.minimum(hi[i], hi[j]) > np.maximum(lo[i], lo[j]))]
    assert [tuple(p) for p in pairs.tolist()] == brute


def test_graph_edges_only_between_intersecting_regions_and_complete() -> None:
    rng = np.random.default_rng(3)
    lo, hi = -np.pi * np.ones(3), np.pi * np.ones(3)
    X = rng.uniform(lo, hi, (300, 3))
    rs = grow_regions(rng.uniform(lo, hi, (25, 3)), X, [], lo, hi,
                      IrisOptions(n_workers=1, batch_size=25))
    regs = list(rs.regions)
    g = build_graph(regs, min_radius=1e-3)
    assert g.n_regions == len(regs)
    found = {tuple(e) for e in g.edges.tolist()}
    brute = set()
    for i, j in itertools.combinations(range(len(regs)), 2):
        Pi, Pj = regs[i].polytope, regs[j].polytope
        _, r = chebyshev_ball(np.vstack([Pi.A, Pj.A]), np.concatenate([Pi.b, Pj.b]))
        if r > 1e-3 + 1e-7:
            brute.add((i, j))
    assert brute <= found
    assert len(found) > 0
    for (i, j), c, r in zip(g.edges.tolist(), g.centers, g.radii, strict=True):
        assert r > 1e-3
        assert regs[i].polytope.contains(c, tol=0.0)[0] and regs[j].polytope.contains(c, 0.0)[0]
        # the whole ball of radius r around c is in both (rows are unit normals)
        for P in (regs[i].polytope, regs[j].polytope):
            assert np.all(P.A @ c + r <= P.b + 1e-7)
    assert np.all(np.diff(g.edges[:, 0]) >= 0)


def test_graph_disjoint_touching_and_polytopes() -> None:
    a = Polytope.from_box([0, 0], [1, 1])
    b = Polytope.from_box([1, 0], [2, 1])      # touches a: zero radius
    c = Polytope.from_box([0.5, 0.5], [1.5, 1.5])
    d = Polytope.from_box([5, 5], [6, 6])
    g = build_graph([a, b, c, d], min_radius=1e-3)
    assert g.edges.tolist() == [[0, 2], [1, 2]]
    np.testing.assert_allclose(g.radii, [0.25, 0.25], atol=1e-7)
    assert build_graph([a]).n_edges == 0
    with pytest.raises(ConfigError):
        build_graph([a, b], min_radius=-1.0)
    with pytest.raises(InputError):
        build_graph([a, "x"])  # type: ignore[list-item]


def test_a_region_too_thin_to_sample_is_kept_not_an_error() -> None:
    # a diagonal slab 2e-5 wide sticking out of a big box: rejection from its 5 × 5 bounding box
    # accepts ≈ 4e-6 of the draws, so 1000 samples exhaust the 2e6-draw budget
    big = _box_region([0, 0], [4, 4])
    A = np.array([[1.0, -1.0], [-1.0, 1.0], [-1, 0], [0, -1], [1, 0], [0, 1]])
    b = np.array([1e-5, 1e-5, 0, 0, 5, 5])
    thin = Region.from_polytope(Polytope(A, b))
    with pytest.raises(SolverError, match="very thin"):
        sample_uniform(thin.polytope, 1000, 0, box=(thin.box_lower, thin.box_upper))
    res = prune_regions([big, thin], PruneOptions(), rng=0)
    assert set(res.kept.tolist()) == {0, 1}
    assert res.covered_fraction[0] == 0.0 and np.isnan(res.covered_fraction[1])


def _random_regions(seed: int, n_seeds: int) -> list[Region]:
    rng = np.random.default_rng(seed)
    lo, hi = -np.pi * np.ones(3), np.pi * np.ones(3)
    rs = grow_regions(rng.uniform(lo, hi, (n_seeds, 3)), rng.uniform(lo, hi, (300, 3)), [], lo,
                      hi, IrisOptions(n_workers=1, batch_size=n_seeds))
    return list(rs.regions)


def test_graph_on_a_process_pool_equals_inline() -> None:
    from tango_planner._parallel import local_executor, terminate_executor

    regs = _random_regions(3, 25)
    g = build_graph(regs, min_radius=1e-3)
    ex = local_executor(2)
    try:
        gp = build_graph(regs, min_radius=1e-3, executor=ex)
    finally:
        terminate_executor(ex)
    assert g.n_edges > 10
    np.testing.assert_array_equal(gp.edges, g.edges)
    np.testing.assert_array_equal(gp.centers, g.centers)
    np.testing.assert_array_equal(gp.radii, g.radii)


def test_covered_fractions_equal_a_per_region_recount() -> None:
    """The stacked membership test gives each region's covered fraction as a loop over its
    candidate covers would (same samples: the region's own stream)."""
    from tango_planner._rng import spawn_seeds

    regs = _random_regions(7, 40)
    res = prune_regions(regs, PruneOptions(max_covered_fraction=0.8), rng=4)
    seqs = spawn_seeds(4, len(regs))
    vols = np.array([r.volume_proxy for r in regs])
    kept_so_far: list[int] = []
    checked = 0
    for i in sorted(range(len(regs)), key=lambda k: (-vols[k], k)):
        reg = regs[i]
        cand = [j for j in kept_so_far
                if np.all(regs[j].box_lower <= reg.box_upper)
                and np.all(regs[j].box_upper >= reg.box_lower)]
        if cand and i not in res.dropped_contained:
            x = sample_uniform(reg.polytope, 1000, np.random.Generator(np.random.PCG64(seqs[i])),
                               box=(reg.box_lower, reg.box_upper))
            inside = np.stack([regs[j].polytope.contains(x, tol=0.0) for j in cand])
            assert res.covered_fraction[i] == pytest.approx(inside.mean(axis=1).max(), abs=1e-12)
            checked += 1
        if i in res.kept:
            kept_so_far.append(i)
    assert checked > 5 and res.dropped_covered.size > 0
