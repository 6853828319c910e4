"""RegionGraph edits (add, replace, drop) against building the graph from scratch; containment."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.graph.build import build_graph
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.regions.polytope import Polytope

MIN_R = 1e-3


def _random_regions(n: int, dim: int, seed: int) -> list[Polytope]:
    """Random boxes in [0, 1]^dim, each cut by one random half-space through its interior."""
    gen = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        w = gen.uniform(0.2, 0.5, dim)
        lo = gen.uniform(0.0, 1.0 - w)
        P = Polytope.from_box(lo, lo + w)
        a = gen.normal(size=dim)
        a /= np.linalg.norm(a)
        b = a @ (lo + w / 2) + 0.6 * (np.abs(a) @ (w / 2))
        out.append(Polytope(np.vstack([P.A, a]), np.append(P.b, b)))
    return out


def _edge_map(g: RegionGraph) -> dict[tuple[int, int], float]:
    return {(int(i), int(j)): float(r) for (i, j), r in zip(g.edges, g.radii, strict=True)}


def _assert_same_edges(got: RegionGraph, want: RegionGraph, relabel: dict[int, int] | None = None
                       ) -> None:
    """Same edge set, radii to LP accuracy, and every centre deep enough in both regions."""
    w = _edge_map(want)
    if relabel is not None:
        w = {tuple(sorted((relabel[i], relabel[j]))): r for (i, j), r in w.items()}
    g = _edge_map(got)
    assert set(g) == set(w)
    for key, r in g.items():
        assert r == pytest.approx(w[key], rel=1e-6, abs=1e-9)
    assert np.all(np.diff(got.edges[:, 0]) >= 0)  # sorted lexicographically
    for (i, j), c, r in zip(got.edges, got.centers, got.radii, strict=True):
        for k in (i, j):  # the ball of radius r around c lies in both regions
            P = got.regions[k]
            slack = P.b - P.A @ c
            assert np.all(slack >= r * np.linalg.norm(P.A, axis=1) - 1e-7)


@pytest.fixture(scope="module")
def regions() -> list[Polytope]:
    return _random_regions(14, 3, seed=4)


@pytest.fixture(scope="module")
def full(regions) -> RegionGraph:
    return build_graph(regions, min_radius=MIN_R)


def test_graph_is_dense_enough_to_test(full):
    assert full.n_edges >= 15


def test_add_region_matches_build_from_scratch(regions, full):
    g = build_graph(regions[:-1], min_radius=MIN_R)
    added = g.add_region(regions[-1])
    assert added.n_regions == full.n_regions
    _assert_same_edges(added, full)
    np.testing.assert_allclose(added.lower, full.lower, atol=1e-9)
    np.testing.assert_allclose(added.upper, full.upper, atol=1e-9)
    assert g.n_regions == len(regions) - 1  # the original is untouched


def test_add_several_regions_one_by_one(regions, full):
    g = build_graph(regions[:5], min_radius=MIN_R)
    for P in regions[5:]:
        g = g.add_region(P)
    _assert_same_edges(g, full)


def test_replace_region_matches_build_from_scratch(regions, full):
    other = _random_regions(1, 3, seed=99)[0]
    k = 6
    want = build_graph([*regions[:k], other, *regions[k + 1:]], min_radius=MIN_R)
    got = full.replace_region(k, other)
    _assert_same_edges(got, want)
    assert got.regions[k] is other and full.regions[k] is regions[k]


def test_drop_region_matches_build_without_it(regions, full):
    k = int(full.edges[0, 0])  # a region with edges
    got = full.drop_region(k)
    rest = [i for i in range(len(regions)) if i != k]
    want = build_graph([regions[i] for i in rest], min_radius=MIN_R)
    _assert_same_edges(got, want, relabel=dict(enumerate(rest)))
    assert got.n_regions == full.n_regions  # indices stay stable
    assert not got.is_active[k] and got.is_active.sum() == full.n_regions - 1
    assert k not in got.edges


def test_containing_is_brute_force_and_skips_dropped(regions, full):
    gen = np.random.default_rng(1)
    pts = gen.uniform(0, 1, (300, 3))
    viol = full.violation(pts)
    assert viol.shape == (300, len(regions))
    for x, v in zip(pts, viol, strict=True):
        brute = [k for k, P in enumerate(regions) if np.all(P.A @ x <= P.b + 1e-9)]
        assert full.containing(x).tolist() == brute
        np.testing.assert_allclose(v, [np.max(P.A @ x - P.b) for P in regions], atol=1e-12)
    x = regions[3].chebyshev()[0]
    assert 3 in full.containing(x) and 3 not in full.drop_region(3).containing(x)


def test_edit_errors(regions, full):
    with pytest.raises(InputError, match="out of range"):
        full.drop_region(len(regions))
    with pytest.raises(InputError, match="out of range"):
        full.replace_region(-1, regions[0])
    with pytest.raises(InputError, match="dimension"):
        full.add_region(Polytope.from_box([0, 0], [1, 1]))
    with pytest.raises(InputError, match="dropped"):
        full.drop_region(2).replace_region(2, regions[2])
    with pytest.raises(InputError, match="shape"):
        full.violation(np.zeros((2, 2)))
    with pytest.raises(ConfigError, match="min_radius"):
        RegionGraph(tuple(regions[:2]), np.empty((0, 2)), np.empty((0, 3)), np.empty(0),
                    min_radius=-1.0)
    with pytest.raises(InputError, match="inactive"):
        RegionGraph(full.regions, full.edges, full.centers, full.radii, full.lower, full.upper,
                    MIN_R, np.zeros(full.n_regions, dtype=bool))
