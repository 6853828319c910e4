"""IRIS regions: separating planes, min-norm QP, MVIE, cross-check with Drake, parallel growth."""

from __future__ import annotations

import itertools
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.regions.certify import CertificateOptions
from tango_planner.regions.iris import (
    IrisOptions,
    ObstacleData,
    Region,
    grow_regions,
    inflate_region,
    min_norm_point,
)
from tango_planner.regions.mvie import mvie, mvie_drake, mvie_newton
from tango_planner.regions.polytope import Polytope


class BallsUnsafe:
    """Synthetic picklable safety oracle: unsafe inside any of the given balls."""

    def __init__(self, centres: np.ndarray, radii: np.ndarray) -> None:
        self.centres = np.asarray(centres, dtype=float)
        self.radii = np.asarray(radii, dtype=float)

    def __call__(self, q: np.ndarray) -> np.ndarray:
        q = np.atleast_2d(q)
        d = np.linalg.norm(q[:, None, :] - self.centres[None], axis=2)
        return ~np.any(d < self.radii[None], axis=1)


def _box(n: int) -> tuple[np.ndarray, np.ndarray]:
    return -np.pi * np.ones(n), np.pi * np.ones(n)


@pytest.mark.parametrize("n", [2, 3, 4])
def test_point_regions_contain_seed_inside_box_no_obstacle(n: int) -> None:
    rng = np.random.default_rng(n)
    lo, hi = _box(n)
    X = rng.uniform(lo, hi, (3000, n))
    obs = ObstacleData.build(X, [], lo, hi)
    for s in rng.uniform(0.9 * lo, 0.9 * hi, (5, n)):
        P, E, it = inflate_region(s, obs, IrisOptions())
        assert P.contains(s, tol=0.0)[0]
        assert not np.any(P.contains(X, tol=0.0))
        # every obstacle point is at least `margin` beyond some face
        viol = (X @ P.A.T - P.b).max(axis=1)
        assert viol.min() >= IrisOptions().margin - 1e-12
        lo_b, hi_b = Region.from_polytope(P).box_lower, Region.from_polytope(P).box_upper
        assert np.all(lo_b >= lo - 1e-9) and np.all(hi_b <= hi + 1e-9)
        # the ellipsoid lies inside the polytope: ‖C a_i‖ + a_i·d ≤ b_i
        assert np.all(np.linalg.norm(P.A @ E.C, axis=1) + P.A @ E.d <= P.b + 1e-6)
        assert 1 <= it <= 2


def test_hull_obstacles_excluded_entirely() -> None:
    rng = np.random.default_rng(3)
    lo, hi = _box(3)
    hulls = []
    for c in rng.uniform(lo + 0.5, hi - 0.5, (25, 3)):
        hulls.append(c + rng.normal(scale=0.15, size=(rng.integers(1, 12), 3)))
    pts = rng.uniform(lo, hi, (200, 3))
    obs = ObstacleData.build(pts, hulls, lo, hi)
    assert obs.n_hulls == 25
    safe = BallsUnsafe(np.array([h.mean(0) for h in hulls]), np.full(25, 1e-9))
    seeds = [s for s in rng.uniform(lo, hi, (40, 3)) if safe(s)[0]][:6]
    for s in seeds:
        try:
            P, _, _ = inflate_region(s, obs)
        except SolverError:
            continue  # seed inside a hull: legitimately refused
        assert P.contains(s, tol=0.0)[0]
        assert not np.any(P.contains(pts, tol=0.0))
        for V in hulls:
            assert not np.any(P.contains(V, tol=0.0))
            # one face separates the whole hull with the margin
            assert (V @ P.A.T - P.b).min(axis=0).max() >= IrisOptions().margin - 1e-12
            w = rng.dirichlet(np.ones(V.shape[0]), size=200)
            assert not np.any(P.contains(w @ V, tol=0.0))  # interior of the hull too


def test_seed_inside_hull_raises() -> None:
    lo, hi = _box(2)
    square = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])
    obs = ObstacleData.build(None, [square], lo, hi)
    with pytest.raises(SolverError, match="obstacle"):
        inflate_region(np.zeros(2), obs)


def test_min_norm_point_kkt_and_brute_force() -> None:
    rng = np.random.default_rng(0)
    from scipy.optimize import minimize

    for _ in range(30):
        k, n = int(rng.integers(1, 15)), int(rng.integers(2, 5))
        P = rng.normal(size=(k, n)) + rng.normal(scale=2.0, size=n)
        x, w = min_norm_point(P)
        assert np.all(w >= 0) and abs(w.sum() - 1) < 1e-9
        np.testing.assert_allclose(w @ P, x, atol=1e-9)
        # optimality (KKT): every vertex satisfies p·x ≥ ‖x‖²
        assert np.all(P @ x >= x @ x - 1e-9)
        cons = [{"type": "eq", "fun": lambda lam: lam.sum() - 1}]
        res = minimize(lambda lam, P=P: np.sum((lam @ P) ** 2), np.full(k, 1 / k),
                       bounds=[(0, 1)] * k, constraints=cons, method="SLSQP",
                       options={"ftol": 1e-14, "maxiter": 500})
        assert x @ x <= res.fun + 1e-7


def test_min_norm_point_degenerate_sets() -> None:
    """Repeated and collinear points (singular KKT systems: the least-squares fallback) and an
    origin inside the hull (min-norm point 0) in 7-D, where the point-in-hull test uses it."""
    rng = np.random.default_rng(4)
    a = rng.normal(size=7)
    line = np.array([a * t for t in (1.0, 2.0, 2.0, 3.0)])  # collinear, away from 0
    x, w = min_norm_point(line)
    np.testing.assert_allclose(x, a, atol=1e-9)
    assert abs(w.sum() - 1) < 1e-9 and np.all(w >= 0)
    V = rng.normal(size=(60, 7))
    z, w = min_norm_point(np.vstack([V, V[:5]]) - V.mean(axis=0))  # the mean is inside
    assert np.linalg.norm(z) <= 1e-9 and abs(w.sum() - 1) < 1e-9
    pt = V.max(axis=0) + 1.0  # outside: z separates the point from every vertex
    z, _ = min_norm_point(V - pt)
    assert np.linalg.norm(z) > 0.5 and np.all((V - pt) @ z >= z @ z - 1e-9)


def test_min_norm_point_empty() -> None:
    with pytest.raises(InputError):
        min_norm_point(np.empty((0, 3)))


@pytest.mark.parametrize("seed", range(4))
def test_mvie_newton_matches_drake(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = 2 + seed % 3
    m = 3 * n + 5
    A = rng.normal(size=(m, n))
    b = rng.uniform(0.5, 1.5, m)
    E1, E2 = mvie_newton(A, b), mvie_drake(A, b)
    ld1, ld2 = np.linalg.slogdet(E1.C)[1], np.linalg.slogdet(E2.C)[1]
    assert abs(ld1 - ld2) < 1e-5
    np.testing.assert_allclose(E1.d, E2.d, atol=1e-3)
    np.testing.assert_allclose(E1.C, E2.C, atol=1e-3)
    An = A / np.linalg.norm(A, axis=1)[:, None]
    bn = b / np.linalg.norm(A, axis=1)
    for E in (E1, E2):
        assert np.all(np.linalg.norm(An @ E.C, axis=1) + An @ E.d <= bn + 1e-6)


def test_mvie_box_is_exact() -> None:
    P = Polytope.from_box([0, 0, 0], [2, 4, 6])
    E = mvie(P.A, P.b, "newton")
    np.testing.assert_allclose(np.sort(np.linalg.eigvalsh(E.C)), [1, 2, 3], atol=1e-5)
    np.testing.assert_allclose(E.d, [1, 2, 3], atol=1e-5)


def test_mvie_errors() -> None:
    with pytest.raises(InputError):
        mvie_newton(np.eye(2), np.ones(2))
    with pytest.raises(InputError, match="interior"):
        P = Polytope.from_box([0, 0], [1, 1])
        mvie_newton(P.A, P.b, interior_point=np.array([2.0, 2.0]))
    with pytest.raises(SolverError):
        A = np.array([[1.0, 0], [-1, 0], [0, 1], [0, -1]])
        mvie_newton(A, np.array([1.0, -1.0, 1.0, 1.0]))  # flat: x = 1
    with pytest.raises(ConfigError):
        P = Polytope.from_box([0, 0], [1, 1])
        mvie(P.A, P.b, "nope")  # type: ignore[arg-type]


def test_same_regions_as_drake_iris_with_points() -> None:
    from pydrake.geometry.optimization import HPolyhedron, Iris, Point
    from pydrake.geometry.optimization import IrisOptions as DrakeIrisOptions

    rng = np.random.default_rng(1)
    lo, hi = -np.ones(3), np.ones(3)
    X = rng.uniform(lo, hi, (200, 3))
    obs = ObstacleData.build(X, [], lo, hi)
    o = DrakeIrisOptions()
    o.iteration_limit = 2
    o.termination_threshold = -1
    o.relative_termination_threshold = -1
    for s in (np.zeros(3), np.array([0.3, -0.4, 0.5])):
        P, _, _ = inflate_region(s, obs, IrisOptions(margin=0.0,
                                                     relative_termination_threshold=0.0))
        H = Iris([Point(x) for x in X], s, HPolyhedron.MakeBox(lo, hi), o)
        A2, b2 = np.asarray(H.A()), np.asarray(H.b())
        nrm = np.linalg.norm(A2, axis=1)

        def canon(A: np.ndarray, b: np.ndarray) -> np.ndarray:
            M = np.round(np.c_[A, b], 3)
            return M[np.lexsort(M.T[::-1])]

        c1, c2 = canon(P.A, P.b), canon(A2 / nrm[:, None], b2 / nrm)
        assert c1.shape == c2.shape
        np.testing.assert_allclose(c1, c2, atol=2e-3)


def _problem(n: int = 3, n_pts: int = 1500, seed: int = 0):
    rng = np.random.default_rng(seed)
    lo, hi = _box(n)
    centres = rng.uniform(lo, hi, (12, n))
    radii = rng.uniform(0.3, 0.7, 12)
    safe = BallsUnsafe(centres, radii)
    cand = rng.uniform(lo, hi, (20000, n))
    flags = safe(cand)
    X = cand[~flags][:n_pts]
    seeds = cand[flags][:40]
    return lo, hi, X, seeds, safe


def test_grow_regions_deterministic_across_workers() -> None:
    lo, hi, X, seeds, safe = _problem()
    opts = IrisOptions(batch_size=8, n_workers=1)
    r1 = grow_regions(seeds, X, [], lo, hi, opts, safe_set=safe, rng=7)
    with ThreadPoolExecutor(2) as ex:
        r2 = grow_regions(seeds, X, [], lo, hi, opts, safe_set=safe, executor=ex, rng=7)
    with ProcessPoolExecutor(2) as ex:
        r3 = grow_regions(seeds, X, [], lo, hi, opts, safe_set=safe, executor=ex, rng=7)
    r4 = grow_regions(seeds, X, [], lo, hi, IrisOptions(batch_size=8, n_workers=2),
                      safe_set=safe, rng=7)
    assert len(r1.regions) > 3
    for other in (r2, r3, r4):
        assert len(other.regions) == len(r1.regions)
        np.testing.assert_array_equal(other.skipped_covered, r1.skipped_covered)
        for a, b in zip(r1.regions, other.regions, strict=True):
            assert a.seed_index == b.seed_index
            assert a.polytope.A.tobytes() == b.polytope.A.tobytes()
            assert a.polytope.b.tobytes() == b.polytope.b.tobytes()
            assert a.certificate == b.certificate


def test_grow_regions_invariants_and_certificate() -> None:
    lo, hi, X, seeds, safe = _problem(seed=2)
    rs = grow_regions(seeds, X, [], lo, hi, IrisOptions(n_workers=1, batch_size=4),
                      safe_set=safe, rng=0)
    assert rs.n_seeds == seeds.shape[0]
    accounted = len(rs.regions) + len(rs.skipped_covered) + rs.n_dropped
    assert accounted == seeds.shape[0]
    rng = np.random.default_rng(99)
    for reg in rs.regions:
        P = reg.polytope
        assert P.contains(reg.seed, tol=0.0)[0]
        np.testing.assert_array_equal(reg.seed, seeds[reg.seed_index])
        assert np.all(reg.box_lower >= lo - 1e-9) and np.all(reg.box_upper <= hi + 1e-9)
        assert not np.any(P.contains(X, tol=0.0))
        assert reg.certificate is not None and reg.certificate.certified
        assert reg.certificate.n_unsafe == 0
        assert reg.certificate.n_samples == CertificateOptions().samples == 477
        # brute-force check of the certificate: independent uniform samples
        from tango_planner.regions.certify import sample_uniform

        x = sample_uniform(P, 3000, rng, box=(reg.box_lower, reg.box_upper))
        assert np.mean(~safe(x)) <= 0.03
    # skipped seeds are covered by a region of an earlier batch
    for i in rs.skipped_covered:
        assert any(r.polytope.contains(seeds[i], tol=0.0)[0] and r.seed_index // 4 < i // 4
                   for r in rs.regions)


def test_refinement_adds_unsafe_samples() -> None:
    # No obstacle points at all: the only knowledge of the unsafe ball comes from the certificate.
    lo, hi = _box(2)
    safe = BallsUnsafe(np.array([[1.5, 0.0]]), np.array([0.8]))
    rs = grow_regions(np.array([[-1.0, 0.0]]), None, [], lo, hi,
                      IrisOptions(n_workers=1, certificate=CertificateOptions(max_refinements=5)),
                      safe_set=safe, rng=1)
    assert len(rs.regions) == 1
    cert = rs.regions[0].certificate
    assert cert is not None and cert.certified
    assert cert.n_refinements >= 1 and cert.n_added_obstacles >= 1
    # a second run without refinements must drop it and count it
    rs0 = grow_regions(np.array([[-1.0, 0.0]]), None, [], lo, hi,
                       IrisOptions(n_workers=1, certificate=CertificateOptions(max_refinements=0)),
                       safe_set=safe, rng=1)
    assert len(rs0.regions) == 0 and rs0.n_dropped == 1
    assert rs0.dropped[0].reason == "uncertified"
    # the points the refinements added are returned: verified unsafe, as many as the
    # certificate counts (a dropped seed's last failed test adds its points too)
    assert rs.unsafe_points.shape == (cert.n_added_obstacles, 2)
    assert not np.any(safe(rs.unsafe_points))
    assert rs0.unsafe_points.shape[0] >= 1 and not np.any(safe(rs0.unsafe_points))
    # handed to a second seed as point obstacles they shape its first region: it excludes them
    # and needs no more refinements than without them
    seed2 = np.array([[-1.0, 0.4]])
    opts = IrisOptions(n_workers=1, certificate=CertificateOptions(max_refinements=5))
    alone = grow_regions(seed2, None, [], lo, hi, opts, safe_set=safe, rng=2)
    shared = grow_regions(seed2, rs.unsafe_points, [], lo, hi, opts, safe_set=safe, rng=2)
    c_alone, c_shared = alone.regions[0].certificate, shared.regions[0].certificate
    assert c_alone is not None and c_shared is not None
    assert not np.any(shared.regions[0].polytope.contains(rs.unsafe_points, tol=0.0))
    assert c_shared.n_refinements <= c_alone.n_refinements


def test_unsafe_seed_dropped_and_uncertified_mode() -> None:
    lo, hi = _box(2)
    safe = BallsUnsafe(np.array([[0.0, 0.0]]), np.array([0.5]))
    rs = grow_regions(np.array([[0.1, 0.0], [2.0, 2.0]]), None, [], lo, hi,
                      IrisOptions(n_workers=1, batch_size=1), safe_set=safe, rng=0)
    assert [d.reason for d in rs.dropped] == ["unsafe_seed"]
    rs2 = grow_regions(np.array([[2.0, 2.0]]), None, [], lo, hi, IrisOptions(n_workers=1))
    assert rs2.regions[0].certificate is None


def test_covered_seeds_skipped() -> None:
    lo, hi = _box(2)
    seeds = np.array([[0.0, 0.0], [0.01, 0.0], [0.02, 0.01]])
    rs = grow_regions(seeds, np.array([[3.0, 3.0]]), [], lo, hi,
                      IrisOptions(n_workers=1, batch_size=1))
    assert len(rs.regions) == 1
    np.testing.assert_array_equal(rs.skipped_covered, [1, 2])
    # within one batch nothing is skipped
    rs = grow_regions(seeds, np.array([[3.0, 3.0]]), [], lo, hi,
                      IrisOptions(n_workers=1, batch_size=3))
    assert len(rs.regions) == 3


def test_input_and_config_errors() -> None:
    lo, hi = _box(2)
    obs = ObstacleData.build(None, [], lo, hi)
    with pytest.raises(InputError, match="strictly inside"):
        inflate_region(np.array([5.0, 0.0]), obs)
    with pytest.raises(InputError, match="seed"):
        inflate_region(np.zeros(3), obs)
    with pytest.raises(InputError, match="point_obstacles"):
        ObstacleData.build(np.zeros((4, 3)), [], lo, hi)
    with pytest.raises(InputError, match="hull 0"):
        ObstacleData.build(None, [np.zeros((3, 3))], lo, hi)
    with pytest.raises(InputError, match="domain"):
        ObstacleData.build(None, [], hi, lo)
    with pytest.raises(InputError, match="non-finite"):
        ObstacleData.build(np.array([[np.nan, 0.0]]), [], lo, hi)
    with pytest.raises(InputError, match="seeds"):
        grow_regions(np.zeros((2, 3)), None, [], lo, hi)
    with pytest.raises(InputError, match="pickled"):
        grow_regions(np.array([[0.0, 0.0], [1.0, 1.0]]), None, [], lo, hi,
                     IrisOptions(n_workers=2), safe_set=lambda q: np.ones(len(q), bool))
    for bad in ({"n_iterations": 0}, {"initial_radius": 0.0}, {"margin": -1.0},
                {"mvie_method": "x"}, {"batch_size": 0}, {"n_workers": 0},
                {"relative_termination_threshold": -1.0}):
        with pytest.raises(ConfigError):
            IrisOptions(**bad)  # type: ignore[arg-type]


def test_hull_objects_with_vertices_attribute() -> None:
    class Hull:
        def __init__(self, v: np.ndarray) -> None:
            self.vertices = v

    lo, hi = _box(2)
    V = np.array([[1.0, -1.0], [2.0, -1.0], [1.5, 1.0]])
    obs = ObstacleData.build(None, [Hull(V)], lo, hi)
    P, _, _ = inflate_region(np.array([-1.0, 0.0]), obs)
    assert not np.any(P.contains(V, tol=0.0))
    assert P.contains(np.array([-1.0, 0.0]))[0]


def test_lazy_hull_order_matches_eager_reference() -> None:
    """The lazily-bounded heap must give exactly the planes of the eager Deits–Tedrake loop."""
    from tango_planner.regions.iris import separating_hyperplanes
    from tango_planner.regions.polytope import Ellipsoid

    rng = np.random.default_rng(11)
    lo, hi = _box(3)
    hulls = [c + rng.normal(scale=0.2, size=(int(rng.integers(2, 9)), 3))
             for c in rng.uniform(lo + 0.4, hi - 0.4, (30, 3))]
    pts = rng.uniform(lo, hi, (150, 3))
    obs = ObstacleData.build(pts, hulls, lo, hi)
    Q = rng.normal(size=(3, 3))
    E = Ellipsoid(0.2 * (Q @ Q.T + np.eye(3)), np.array([0.1, -0.2, 0.3]))
    margin = 1e-6
    A, b = separating_hyperplanes(E, obs, margin)

    Cinv = np.linalg.inv(E.C)
    sets = [p[None, :] for p in obs.points] + hulls
    closest, dist = [], []
    for V in sets:
        u, _ = min_norm_point((V - E.d) @ Cinv.T)
        closest.append(E.C @ u + E.d)
        dist.append(u @ u)
    alive = np.ones(len(sets), bool)
    ref_A, ref_b = [], []
    for j in np.argsort(dist, kind="stable"):
        if not alive[j]:
            continue
        a = Cinv.T @ Cinv @ (closest[j] - E.d)
        a /= np.linalg.norm(a)
        off = min(a @ closest[j], float(np.min(sets[j] @ a))) - margin
        ref_A.append(a)
        ref_b.append(off)
        alive[j] = False
        for k in np.flatnonzero(alive):
            if np.min(sets[k] @ a) >= off + margin:
                alive[k] = False
    assert A.shape == (len(ref_A), 3)
    np.testing.assert_allclose(A, np.array(ref_A), atol=1e-8)
    np.testing.assert_allclose(b, np.array(ref_b), atol=1e-8)


def test_on_chunk_progress_callback_and_refine_samples() -> None:
    """on_chunk sees every grown or dropped seed once (inline and in a thread pool) and does not
    change the result; refine_samples finds more unsafe points so fewer refinements are needed,
    and the kept region is still certified."""
    from tango_planner.regions.iris import DroppedSeed, Region

    lo, hi = _box(2)
    safe = BallsUnsafe(np.array([[1.5, 0.0], [-1.5, 1.5]]), np.array([0.8, 0.6]))
    seeds = np.array([[-1.0, 0.0], [0.5, 2.0], [2.5, -2.5], [-2.5, -2.5], [0.0, -1.5]])
    opts = IrisOptions(n_workers=1, batch_size=2,
                       certificate=CertificateOptions(max_refinements=5))
    ref = grow_regions(seeds, None, [], lo, hi, opts, safe_set=safe, rng=1)
    for executor in (None, ThreadPoolExecutor(2)):
        seen: list[object] = []
        rs = grow_regions(seeds, None, [], lo, hi, opts, safe_set=safe, rng=1,
                          executor=executor, on_chunk=seen.extend)
        assert all(isinstance(x, (Region, DroppedSeed)) for x in seen)
        assert len(seen) == len(rs.regions) + rs.n_dropped == k_done(rs)
        assert [r.seed_index for r in rs.regions] == [r.seed_index for r in ref.regions]
        if executor is not None:
            executor.shutdown()
    more = IrisOptions(n_workers=1, batch_size=2, certificate=CertificateOptions(
        max_refinements=5, refine_samples=2000))
    rs2 = grow_regions(seeds[:1], None, [], lo, hi, more, safe_set=safe, rng=1)
    base = grow_regions(seeds[:1], None, [], lo, hi, opts, safe_set=safe, rng=1)
    c2, c1 = rs2.regions[0].certificate, base.regions[0].certificate
    assert c2 is not None and c1 is not None and c2.certified
    assert c2.n_added_obstacles > c1.n_added_obstacles
    assert c2.n_refinements <= c1.n_refinements
    with pytest.raises(ConfigError, match="refine_samples"):
        CertificateOptions(refine_samples=-1)


def k_done(rs: object) -> int:
    """Seeds that were grown (not skipped as covered)."""
    return int(rs.n_seeds - rs.skipped_covered.size)  # type: ignore[attr-defined]


# --------------------------------------------------------------------------------------------
# The steps of the MVIE Newton method and of the separating planes
# --------------------------------------------------------------------------------------------
def _random_polytope(seed: int, n: int = 3) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(3 * n + 4, n))
    A /= np.linalg.norm(A, axis=1)[:, None]
    return A, rng.uniform(0.5, 1.5, A.shape[0])


def test_mvie_barrier_gradient_and_newton_step_match_finite_differences() -> None:
    from tango_planner.regions.mvie import _Barrier, _vec_from_sym

    A, b = _random_polytope(3)
    bar = _Barrier(A, b)
    n, p = 3, 6
    c = _vec_from_sym(np.diag([0.2, 0.25, 0.3]) + 0.02)
    d = np.array([0.05, -0.02, 0.01])
    t = 3.0
    grad, step = bar.newton_step(c, d, t)
    x = np.concatenate([c, d])

    def F(z: np.ndarray) -> float:
        return bar.value(z[:p], z[p:], t)

    h = 1e-6
    fd = np.array([(F(x + h * e) - F(x - h * e)) / (2 * h) for e in np.eye(p + n)])
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=1e-6)
    # the step solves H step = −grad with H the finite-difference Hessian
    H = np.array([[(F(x + h * ei + h * ej) - F(x + h * ei - h * ej) - F(x - h * ei + h * ej)
                    + F(x - h * ei - h * ej)) / (4 * h * h) for ej in np.eye(p + n)]
                  for ei in np.eye(p + n)])
    np.testing.assert_allclose(H @ step, -grad, rtol=1e-3, atol=1e-3)
    assert float(-grad @ step) > 0  # a descent direction (H positive definite)
    assert bar.value(c, d + 10.0, t) == np.inf  # outside the polytope


def test_mvie_line_search_and_centring_decrease_the_barrier() -> None:
    from tango_planner.regions.mvie import _Barrier, _centre, _line_search, _vec_from_sym

    A, b = _random_polytope(5)
    bar = _Barrier(A, b)
    c, d, t = _vec_from_sym(np.eye(3) * 0.1), np.zeros(3), 1.0
    f = bar.value(c, d, t)
    grad, step = bar.newton_step(c, d, t)
    dec = float(-grad @ step)
    h, f_new = _line_search(bar, c, d, step, dec, f, t)
    assert 0 < h <= 1 and f_new <= f - 0.25 * h * dec  # Armijo
    c2, d2, f2, steps = _centre(bar, c, d, f, t, 0, 400)
    assert f2 < f and 1 <= steps <= 100 and f2 == bar.value(c2, d2, t)
    g2, s2 = bar.newton_step(c2, d2, t)
    assert float(-g2 @ s2) < 1e-7  # centred: the Newton decrement is small
    with pytest.raises(SolverError, match="budget"):
        _centre(bar, c, d, f, t, 0, 1)


def test_point_queue_pops_in_metric_order_ties_to_the_lower_index() -> None:
    from tango_planner.regions.iris import _PointQueue

    C = np.diag([2.0, 0.5])
    d = np.array([0.1, 0.0])
    pts = np.array([[0.1, 1.0], [2.1, 0.0], [0.1, -1.0], [1.1, 0.0], [-3.0, 3.0]])
    q = _PointQueue(pts, d, np.linalg.inv(C))
    metric = np.sum(((pts - d) @ np.linalg.inv(C).T) ** 2, axis=1)  # 4, 1, 4, 0.25, ...
    order = []
    while q.dist.size:
        assert q.nearest_distance() == pytest.approx(np.min(metric[[i for i in range(5)
                                                                    if i not in order]]))
        x = q.pop_nearest()
        order.append(int(np.flatnonzero(np.all(pts == x, axis=1))[0]))
        q.drop_excluded(np.array([1.0, 0.0]), 100.0, 0.0)  # a far plane: excludes nothing
    assert order == [3, 1, 0, 2, 4]
    assert q.nearest_distance() == np.inf


def test_hull_queue_bounds_never_exceed_the_exact_distances() -> None:
    from tango_planner.regions.iris import _HullQueue
    from tango_planner.regions.polytope import Ellipsoid

    rng = np.random.default_rng(8)
    lo, hi = _box(3)
    hulls = [ctr + rng.normal(scale=0.3, size=(6, 3)) for ctr in rng.uniform(-2, 2, (12, 3))]
    obs = ObstacleData.build(None, hulls, lo, hi)
    E = Ellipsoid(np.diag([0.3, 0.2, 0.4]), np.zeros(3))
    Cinv = np.linalg.inv(E.C)
    q = _HullQueue(obs, E.d, Cinv)
    starts = [*obs.hull_offsets.tolist(), obs.hull_vertices.shape[0]]
    exact = [float(np.sum(min_norm_point((obs.hull_vertices[s:e] - E.d) @ Cinv.T)[0] ** 2))
             for s, e in itertools.pairwise(starts)]
    for key, flag, j in q.heap:
        assert flag == 0 and key <= exact[j] + 1e-12
    M = Cinv.T @ Cinv
    taken = []
    while q.top_key() < np.inf:
        got = q.pop_closest(E.C, E.d, M)
        if got is None:
            continue  # a bound was replaced by the exact distance
        taken.append(got)
        if len(taken) == 3:
            q.alive[:] = False  # stop after three hulls
    assert len(taken) == 3
    dists = [float(np.sum(((x - E.d) @ Cinv.T) ** 2)) for x, _ in taken]
    assert dists == sorted(dists) and dists[0] == pytest.approx(min(exact))


def test_tangent_plane_touches_the_scaled_ellipsoid() -> None:
    from tango_planner.regions.iris import _tangent_plane

    rng = np.random.default_rng(1)
    Q = rng.normal(size=(3, 3))
    C = Q @ Q.T + np.eye(3)
    d = rng.normal(size=3)
    Cinv = np.linalg.inv(C)
    M = Cinv.T @ Cinv
    xstar = d + C @ np.array([0.6, -0.8, 0.0]) * 1.5  # on the ellipsoid scaled by 1.5
    a, off = _tangent_plane(M, d, xstar, None, 0.01)
    assert np.linalg.norm(a) == pytest.approx(1.0) and off == pytest.approx(a @ xstar - 0.01)
    u = rng.normal(size=(2000, 3))
    surface = d + 1.5 * (u / np.linalg.norm(u, axis=1)[:, None]) @ C.T
    assert np.all(surface @ a <= a @ xstar + 1e-9)  # the scaled ellipsoid is on one side
    _, off2 = _tangent_plane(M, d, xstar, float(a @ xstar) - 0.5, 0.01)
    assert off2 == pytest.approx(a @ xstar - 0.51)
    with pytest.raises(SolverError, match="centre"):
        _tangent_plane(M, d, d.copy(), None, 0.0)


def test_growth_marks_later_seeds_inside_new_regions() -> None:
    from tango_planner.regions.iris import DroppedSeed, _Growth

    lo, hi = _box(2)
    S = np.array([[0.0, 0.0], [0.5, 0.5], [3.0, 3.0], [0.2, -0.1]])
    obs = ObstacleData.build(None, [], lo, hi)
    _, E, n_it = inflate_region(S[0], obs, IrisOptions())
    g = _Growth(covered=np.zeros(4, dtype=bool), found=[np.empty((0, 2))])
    small = Polytope.from_box([-0.3, -0.3], [0.3, 0.3])
    reg = Region(small, E, S[0], 0, n_it, lo, hi, None, 0.0, 0.0)
    g.absorb([(reg, np.ones((1, 2))), (DroppedSeed(1, "failed"), np.empty((0, 2)))], S,
             np.arange(2, 4))
    np.testing.assert_array_equal(g.covered, [False, False, False, True])  # only later seeds
    res = g.result(obs, IrisOptions(), 0.5)
    assert res.n_seeds == 4 and len(res.regions) == 1 and res.n_dropped == 1
    np.testing.assert_array_equal(res.unsafe_points, np.ones((1, 2)))


def test_point_faces_names_the_points_the_region_has_a_face_at() -> None:
    """point_faces finds, for a region grown from point obstacles, one point per separating
    plane (the box faces name none), and each named point lies on its plane's margin."""
    from tango_planner.regions.iris import point_faces

    rng = np.random.default_rng(3)
    for n in (2, 4, 6):
        lo, hi = _box(n)
        pts = rng.uniform(lo, hi, size=(400, n))
        pts = pts[np.linalg.norm(pts, axis=1) > 0.5]
        P, _, _ = inflate_region(np.zeros(n), ObstacleData.build(pts, [], lo, hi),
                                 IrisOptions(n_workers=1))
        f = point_faces(P, pts, 1e-6)
        n_planes = P.A.shape[0] - 2 * n
        assert f.size == n_planes > 0
        gaps = pts[f] @ P.A[2 * n:].T - 1e-6 - P.b[2 * n:]
        assert np.all(np.min(np.abs(gaps), axis=1) <= 1e-12)
        assert point_faces(P, np.empty((0, n)), 1e-6).shape == (0,)


def test_faces_bisection_refines_the_points_the_regrown_region_has_faces_at() -> None:
    """bisection_points = faces: every point takes ⌈steps/2⌉ steps, the points the regrown
    region has a face at the rest; the points stay verified unsafe and on their segments, fewer
    oracle calls are spent than bisecting all, and the region handed back is the growth with
    exactly these points; grown regions are still certified."""
    from tango_planner.regions.iris import _bisect_faces, point_faces

    calls = [0]

    def oracle(q: np.ndarray) -> np.ndarray:
        calls[0] += q.shape[0]
        return q[:, 0] < 0.3  # unsafe: x ≥ 0.3

    rng = np.random.default_rng(0)
    unsafe = np.column_stack([rng.uniform(0.4, 1.0, 200), rng.uniform(-0.5, 0.5, 200)])
    lo, hi = _box(2)
    obs = ObstacleData.build(None, [], lo, hi)
    opts = IrisOptions(n_workers=1)
    seed = np.array([-0.5, 0.0])
    out, grown = _bisect_faces(oracle, seed, unsafe, 8, obs, opts)
    assert not np.any(oracle(out))
    t = (out - seed)[:, 0] / (unsafe - seed)[:, 0]  # on the segment seed → point
    np.testing.assert_allclose(out, seed + t[:, None] * (unsafe - seed), atol=1e-12)
    seg = (unsafe - seed)[:, 0]
    assert np.all(out[:, 0] - 0.3 <= seg / 16 + 1e-12)  # 4 coarse steps for all
    assert grown is not None
    P, _, _ = inflate_region(seed, obs.with_points(out), opts)
    np.testing.assert_array_equal(grown[0].A, P.A)
    np.testing.assert_array_equal(grown[0].b, P.b)
    f = point_faces(P, out, opts.margin)
    assert f.size >= 1 and np.all(out[f, 0] - 0.3 <= seg[f] / 256 + 1e-12)  # 8 for faces
    assert calls[0] < 0.7 * 8 * unsafe.shape[0]  # all: 8 per point
    same, none = _bisect_faces(oracle, seed, unsafe, 0, obs, opts)
    np.testing.assert_array_equal(same, unsafe)
    assert none is None

    safe = BallsUnsafe(np.array([[1.5, 0.0], [-1.5, 1.5]]), np.array([0.8, 0.6]))
    faces = IrisOptions(n_workers=1, certificate=CertificateOptions(
        max_refinements=5, refine_samples=1000, bisection_points="faces"))
    rs = grow_regions(np.array([[-1.0, 0.0], [0.5, 2.0]]), None, [], lo, hi, faces,
                      safe_set=safe, rng=1)
    assert len(rs.regions) == 2 and all(r.certificate.certified for r in rs.regions)
    assert max(r.certificate.n_refinements for r in rs.regions) >= 1  # the faces path ran
    assert not np.any(safe(rs.unsafe_points))
    for r in rs.regions:
        assert r.polytope.contains(r.seed[None, :])[0]
    with pytest.raises(ConfigError, match="bisection_points"):
        CertificateOptions(bisection_points="some")
