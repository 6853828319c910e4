"""Vertex-form hull obstacles (no facet enumeration, the default above 5 joints): membership
against an LP ground truth in 7-D, the same hulls as the facet form in 4-D, the Deits–Tedrake
separating planes of 7-D vertex-form hulls checked by brute force (each plane separates all of
its hull's vertices from the ellipsoid; an IRIS region never contains a hull vertex), vertex
reduction keeps the hull, error paths."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog

from tango_planner.errors import ConfigError, InputError
from tango_planner.mapping.options import BuildOptions
from tango_planner.regions.iris import (
    IrisOptions,
    ObstacleData,
    inflate_region,
    separating_hyperplanes,
)
from tango_planner.regions.obstacles import (
    ConvexObstacle,
    ObstacleOptions,
    _reduce_vertices,
    in_vertex_hull,
    make_obstacles,
)
from tango_planner.regions.polytope import Ellipsoid


def _lp_inside(V: np.ndarray, x: np.ndarray) -> bool:
    """Ground truth: is x a convex combination of the rows of V (LP feasibility, HiGHS)?"""
    v = V.shape[0]
    res = linprog(np.zeros(v), A_eq=np.vstack([V.T, np.ones((1, v))]), b_eq=np.r_[x, 1.0],
                  bounds=[(0, None)] * v, method="highs")
    return bool(res.status == 0)


def _lp_distance(V: np.ndarray, x: np.ndarray) -> float:
    """Distance from x to conv(V) (min-norm point), only used to skip points in the 1e-7 band
    where either answer is acceptable."""
    from tango_planner.regions.minnorm import min_norm_point

    z, _ = min_norm_point(V - x)
    return float(np.linalg.norm(z))


def test_in_vertex_hull_matches_lp_in_7d() -> None:
    rng = np.random.default_rng(3)
    V = rng.normal(size=(120, 7)) * np.array([1.0, 2.0, 0.5, 1.5, 1.0, 0.7, 1.2])
    q = rng.normal(size=(160, 7)) * np.array([1.0, 2.0, 0.5, 1.5, 1.0, 0.7, 1.2]) * 0.75
    ours = in_vertex_hull(V, q)
    truth = np.array([_lp_inside(V, x) for x in q])
    assert 0.1 < truth.mean() < 0.9  # both outcomes are exercised
    # points within 1e-7 of the boundary may legitimately go either way
    dist = np.array([_lp_distance(V, x) for x in q])
    clear = dist > 1e-7
    clear |= truth  # inside points: LP says feasible
    np.testing.assert_array_equal(ours[clear], truth[clear])


def test_flat_hull_in_vertex_form() -> None:
    """A cluster on a 2-plane of R^6: points on it inside, points 1e-3 off it outside."""
    rng = np.random.default_rng(4)
    B = np.linalg.qr(rng.normal(size=(6, 2)))[0]
    V = rng.uniform(-1, 1, (50, 2)) @ B.T
    on = rng.uniform(-0.3, 0.3, (40, 2)) @ B.T
    normal = np.linalg.qr(np.c_[B, rng.normal(size=(6, 1))])[0][:, 2]
    off = on + 1e-3 * normal
    assert in_vertex_hull(V, on, tol=1e-9).all()
    assert not in_vertex_hull(V, off, tol=1e-9).any()


def test_vertex_reduction_keeps_the_hull() -> None:
    rng = np.random.default_rng(5)
    P = rng.normal(size=(300, 4))
    keep = _reduce_vertices(P)
    assert keep.size < 300
    # every dropped point is inside the hull of the kept ones, and every true vertex (qhull) is
    # kept
    from scipy.spatial import ConvexHull

    assert set(ConvexHull(P).vertices) <= set(keep.tolist())
    dropped = np.setdiff1d(np.arange(300), keep)
    assert in_vertex_hull(P[keep], P[dropped], tol=1e-9).all()


def _banana4(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    t = rng.uniform(0, np.pi, 500)
    r = 1 + rng.uniform(-0.1, 0.1, 500)
    pts = np.c_[r * np.cos(t), r * np.sin(t), rng.uniform(-0.1, 0.1, (500, 2))]
    safe = np.c_[rng.uniform([-1.2, -0.3], [1.2, 1.2], (2000, 2)),
                 rng.uniform(-0.1, 0.1, (2000, 2))]
    rs = np.linalg.norm(safe[:, :2], axis=1)
    return pts, safe[(rs < 0.85) | (rs > 1.15)]


def test_vertex_form_gives_the_facet_form_hulls_in_4d() -> None:
    pts, safe = _banana4(0)
    labels = np.zeros(len(pts), dtype=int)
    fac = make_obstacles(pts, labels, safe, ObstacleOptions(form="facets"))
    ver = make_obstacles(pts, labels, safe, ObstacleOptions(form="vertices"))
    assert fac.n_hulls >= 2 and fac.n_hulls == ver.n_hulls
    for hf, hv in zip(fac.hulls, ver.hulls, strict=True):
        np.testing.assert_array_equal(hf.member_indices, hv.member_indices)
        assert hf.n_safe_inside == hv.n_safe_inside
        assert hv.form == "vertices" and hf.form == "facets"
        assert hv.contains(pts[hv.member_indices]).all()
    np.testing.assert_array_equal(fac.point_indices, ver.point_indices)
    assert fac.safe_inside is not None and ver.safe_inside is not None
    np.testing.assert_array_equal(fac.safe_inside, ver.safe_inside)
    np.testing.assert_array_equal(ver.safe_inside, ver.contains(safe))
    assert np.all(ver.stats.hull_safe_fraction <= 0.05)
    # "auto" picks facets in 4-D and vertices above max_facet_dim
    auto = make_obstacles(pts, labels, safe, ObstacleOptions(max_facet_dim=3))
    assert all(h.form == "vertices" for h in auto.hulls)


def test_vertex_form_7d_separation_brute_force() -> None:
    """7-D vertex-form hulls: every plane from an ellipsoid separates all vertices of the hull it
    was made for (by ≥ margin) from the whole ellipsoid, and the IRIS region contains no hull
    vertex."""
    rng = np.random.default_rng(6)
    n = 7
    lo, hi = -np.ones(n) * 2, np.ones(n) * 2
    centres = rng.uniform(-1.6, 1.6, (12, n))
    centres = centres[np.linalg.norm(centres, axis=1) > 0.9]
    pts = np.vstack([c + 0.25 * rng.normal(size=(40, n)) for c in centres])
    labels = np.repeat(np.arange(len(centres)), 40)
    obs = make_obstacles(pts, labels, np.zeros((0, n)))
    assert obs.n_hulls == len(centres) and all(h.form == "vertices" for h in obs.hulls)
    data = ObstacleData.build(None, obs.hulls, lo, hi)
    Q = rng.normal(size=(n, n))
    E = Ellipsoid(0.1 * (Q @ Q.T + np.eye(n)), np.zeros(n))
    margin = 1e-6
    A, b = separating_hyperplanes(E, data, margin)
    # support of the ellipsoid along a: a·d + ‖Cᵀa‖
    sup = A @ E.d + np.linalg.norm(A @ E.C, axis=1)
    assert np.all(sup <= b + 1e-9)
    for h in obs.hulls:
        beyond = h.vertices @ A.T - b  # (v, k)
        # some single plane puts every vertex of this hull beyond it by ≥ margin (1e-12 slack)
        assert np.any(np.all(beyond >= margin - 1e-12, axis=0))
    P, _, _ = inflate_region(np.zeros(n), data, IrisOptions(n_iterations=2))
    allv = np.vstack([h.vertices for h in obs.hulls])
    assert not P.contains(allv, tol=0.0).any()
    assert not P.contains(pts, tol=0.0).any()  # nor any member point (vertex reduction)


def test_vertex_form_error_paths() -> None:
    with pytest.raises(ConfigError, match="form"):
        ObstacleOptions(form="qhull")  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="max_facet_dim"):
        ObstacleOptions(max_facet_dim=0)
    with pytest.raises(ConfigError, match="hull_form"):
        BuildOptions(hull_form="facet")  # type: ignore[arg-type]
    V = np.eye(3)
    kw = dict(member_indices=np.arange(3), cluster=0, safe_fraction=0.0, n_safe_inside=0,
              atol=1e-9)
    with pytest.raises(InputError, match="form"):
        ConvexObstacle(V, np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3)), np.zeros(0),
                       form="both", **kw)  # type: ignore[arg-type]
    with pytest.raises(InputError, match="no facets"):
        ConvexObstacle(V, np.ones((1, 3)), np.ones(1), np.zeros((0, 3)), np.zeros(0),
                       form="vertices", **kw)  # type: ignore[arg-type]
    h = ConvexObstacle(V, np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3)), np.zeros(0),
                       form="vertices", **kw)  # type: ignore[arg-type]
    assert not h.is_full_dimensional
    assert h.contains(np.array([1 / 3, 1 / 3, 1 / 3]))[0]
    assert not h.contains(np.zeros(3))[0]
    with pytest.raises(InputError, match="vertex form"):
        h.as_polytope()
    with pytest.raises(InputError):
        in_vertex_hull(np.zeros((0, 3)), np.zeros(3))
    with pytest.raises(InputError):
        in_vertex_hull(V, np.zeros(2))
    with pytest.raises(InputError):
        in_vertex_hull(V, np.full(3, np.nan))
    with pytest.raises(InputError, match="tol"):
        in_vertex_hull(V, np.zeros(3), tol=-1.0)
