"""IRIS safe regions (Deits & Tedrake 2015) around seeds, certified and refined.

Notation: a region is the polytope ``P = {x | A x ≤ b}`` inside the joint box
``domain_lower ≤ x ≤ domain_upper``; its ellipsoid ``E = {C u + d | ‖u‖ ≤ 1}``.

**Algorithm** (one region, :func:`inflate_region`). Start from the sphere of radius
``initial_radius`` at the seed and alternate, ``n_iterations`` times (paper: ``n_IRIS = 2``):

1. *Separating hyperplanes* (Deits & Tedrake, Alg. 2). In the ellipsoid's coordinates
   ``u = C⁻¹(x − d)`` take the obstacle closest to the centre; add the hyperplane tangent to the
   scaled ellipsoid at its closest point ``x*``: ``a = C⁻ᵀC⁻¹(x* − d) / ‖·‖``,
   ``b = a·x* − margin``; drop every obstacle the new plane excludes; repeat until no obstacle is
   left. For point obstacles the closest point is the point itself (closed form, vectorised in
   numpy: one sort and one dot product per plane). For a hull ``conv(V)`` it is the
   minimum-norm point of ``conv(C⁻¹(V − d))`` (a small QP over convex weights), solved exactly
   by Wolfe's algorithm; hulls are visited lazily in the order of the cheap lower bound
   ``max(0, min_v u_v·ĉ)`` (``ĉ`` the unit direction of the vertex mean), so the QP is solved only
   for hulls that may still intersect. The plane offset is also lowered to ``min_v a·v − margin``
   so the whole hull is excluded even with round-off in the QP.
2. *Inscribed ellipsoid*: ``E ←`` MVIE of ``P`` (:mod:`tango_planner.regions.mvie`).

**Margin.** Every obstacle point is at distance ``≥ margin`` (default 1e-6 rad) *outside* each plane
that excluded it, so obstacle points are strictly outside the region even after round-off.

**Seed containment.** Iteration 1 always contains the seed (it is the centre of the starting
sphere). A later iteration can exclude it (the ellipsoid drifts); with
``require_seed_contained`` the last polytope that contains the seed is returned instead.

**Parallel growth** (:func:`grow_regions`). Seeds are processed in their given order in batches of
``batch_size``; before a batch, seeds inside a region of an *earlier* batch are skipped (paper §VI).
Each seed owns a child ``SeedSequence`` (spawned by seed index) for its certificate, and the
batch composition does not depend on the executor, so the regions are identical for any number of
workers. Every region is certified (:mod:`tango_planner.regions.certify`); unsafe samples become
point obstacles of that region and it is regrown, up to ``max_refinements``; a region that still
fails is dropped and counted. Nothing uncertified is kept (unless no ``safe_set`` is given, in
which case regions carry ``certificate=None``).
"""

from __future__ import annotations

import heapq
import math
import pickle
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._parallel import (
    SharedPayload,
    local_executor,
    map_tasks,
    needs_pickling,
    owned,
)
from tango_planner._rng import RngLike, spawn_seeds
from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.regions.certify import (
    Certificate,
    CertificateOptions,
    SafetyOracle,
    bisect_to_boundary,
    certify_region,
    sample_uniform,
)
from tango_planner.regions.minnorm import min_norm_point
from tango_planner.regions.mvie import MvieMethod, mvie
from tango_planner.regions.polytope import Ellipsoid, Polytope, bounding_box

if TYPE_CHECKING:  # annotations only: concurrent.futures loads with an executor
    from concurrent.futures import Executor

__all__ = [
    "DroppedSeed",
    "IrisOptions",
    "ObstacleData",
    "Region",
    "RegionSet",
    "grow_regions",
    "inflate_region",
    "min_norm_point",
    "point_faces",
    "separating_hyperplanes",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class IrisOptions:
    """Options of IRIS region growth.

    Attributes
    ----------
    n_iterations : int
        Alternations of separating hyperplanes and MVIE (≥ 1; paper ``n_IRIS = 2``).
    initial_radius : float
        Radius (rad) of the starting sphere at the seed (Drake's default 1e-2).
    margin : float
        Obstacle clearance (rad, ≥ 0): each excluded obstacle lies this far beyond its plane.
    mvie_method : {"drake", "newton"}
        MVIE solver: Drake's ``HPolyhedron`` SDP (Clarabel; default, the faster of the two on
        the panda4 IRIS polytopes) or our barrier-Newton method (no Drake needed).
    relative_termination_threshold : float
        Stop early when the ellipsoid volume grows by less than this fraction (≥ 0).
    require_seed_contained : bool
        Return the last polytope that contains the seed if a later iteration excludes it.
    batch_size : int
        Seeds grown per batch; seeds covered by earlier batches are skipped (≥ 1).
    n_workers : int
        Worker processes of the default executor (1 = run inline, no pool).
    certificate : CertificateOptions
        Certificate ε, δ, sample count and refinement budget.
    """

    n_iterations: int = field(default=2, metadata={
        "help": "n_IRIS: IRIS iterations per region (≥ 1; paper 2)"})
    initial_radius: float = field(default=1e-2, metadata={
        "help": "radius (rad, > 0) of the starting sphere at the seed"})
    margin: float = field(default=1e-6, metadata={
        "help": "obstacle clearance (rad, ≥ 0) beyond each separating plane"})
    mvie_method: MvieMethod = field(default="drake", metadata={
        "help": "MVIE solver: drake (SDP) or newton (barrier Newton, no Drake)"})
    relative_termination_threshold: float = field(default=1e-3, metadata={
        "help": "stop when the ellipsoid volume grows by less than this fraction (≥ 0)"})
    require_seed_contained: bool = field(default=True, metadata={
        "help": "keep the last polytope that contains the seed"})
    batch_size: int = field(default=32, metadata={"help": "seeds grown per batch (≥ 1)"})
    n_workers: int = field(default=2, metadata={
        "help": "worker processes of the default executor (the map build: its workers)"})
    certificate: CertificateOptions = field(default_factory=CertificateOptions, metadata={
        "help": "the region certificate and its refinements"})

    def __post_init__(self) -> None:
        if self.n_iterations < 1:
            raise ConfigError(f"iris: n_iterations must be >= 1, got {self.n_iterations}")
        if not (math.isfinite(self.initial_radius) and self.initial_radius > 0):
            raise ConfigError(f"iris: initial_radius must be > 0, got {self.initial_radius}")
        if not (math.isfinite(self.margin) and self.margin >= 0):
            raise ConfigError(f"iris: margin must be >= 0, got {self.margin}")
        if self.mvie_method not in ("drake", "newton"):
            raise ConfigError(f"iris: mvie_method must be 'drake' or 'newton', got "
                              f"{self.mvie_method!r}")
        if not self.relative_termination_threshold >= 0:
            raise ConfigError("iris: relative_termination_threshold must be >= 0, got "
                              f"{self.relative_termination_threshold}")
        if self.batch_size < 1:
            raise ConfigError(f"iris: batch_size must be >= 1, got {self.batch_size}")
        if self.n_workers < 1:
            raise ConfigError(f"iris: n_workers must be >= 1, got {self.n_workers}")


# --------------------------------------------------------------------------------------------
# Obstacles
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class ObstacleData:
    """Validated obstacles inside a box domain (immutable).

    Attributes
    ----------
    points : ndarray of shape (p, n)
        Point obstacles strictly relevant to the domain (those outside the box are dropped).
    hull_vertices : ndarray of shape (v, n)
        Vertices of all hulls, stacked.
    hull_offsets : ndarray of int64, shape (h,)
        Start of each hull in ``hull_vertices`` (hull ``j`` is ``[offsets[j], offsets[j+1])``).
    lower, upper : ndarray of shape (n,)
        The joint box.
    """

    points: FloatArray
    hull_vertices: FloatArray
    hull_offsets: NDArray[np.int64]
    lower: FloatArray
    upper: FloatArray

    @classmethod
    def build(cls, point_obstacles: ArrayLike | None, hull_obstacles: Sequence[ArrayLike],
              domain_lower: ArrayLike, domain_upper: ArrayLike) -> ObstacleData:
        """Validate and pack obstacles.

        Parameters
        ----------
        point_obstacles : ndarray of shape (p, n) or None
        hull_obstacles : sequence of ndarray of shape (k_i, n)
            Vertex sets of convex obstacles (need not be minimal).
        domain_lower, domain_upper : ndarray of shape (n,)

        Returns
        -------
        ObstacleData

        Raises
        ------
        InputError
            Shapes that do not match the domain, non-finite values, an empty box.
        """
        lo = np.asarray(domain_lower, dtype=np.float64)
        hi = np.asarray(domain_upper, dtype=np.float64)
        if lo.ndim != 1 or hi.shape != lo.shape or not np.all(np.isfinite(lo) & np.isfinite(hi)):
            raise InputError(f"iris: domain bounds must be finite (n,) arrays, got {lo.shape} "
                             f"and {hi.shape}")
        if np.any(hi <= lo):
            raise InputError("iris: domain_upper must exceed domain_lower in every coordinate")
        n = lo.shape[0]
        if point_obstacles is None:
            pts = np.empty((0, n))
        else:
            pts = np.asarray(point_obstacles, dtype=np.float64)
            if pts.size == 0:
                pts = pts.reshape(0, n)
        if pts.ndim != 2 or pts.shape[1] != n:
            raise InputError(f"iris: point_obstacles must have shape (p, {n}), got {pts.shape}")
        if not np.all(np.isfinite(pts)):
            raise InputError("iris: point_obstacles contain non-finite values")
        inside = np.all((pts >= lo) & (pts <= hi), axis=1)
        pts = np.ascontiguousarray(pts[inside])
        verts: list[FloatArray] = []
        offsets: list[int] = []
        count = 0
        for j, h in enumerate(hull_obstacles):
            V = np.asarray(getattr(h, "vertices", h), dtype=np.float64)
            if V.ndim != 2 or V.shape[1] != n or V.shape[0] < 1:
                raise InputError(f"iris: hull {j} must have vertices of shape (k, {n}), got "
                                 f"{V.shape}")
            if not np.all(np.isfinite(V)):
                raise InputError(f"iris: hull {j} has non-finite vertices")
            if np.any(np.all(V < lo, axis=0)) or np.any(np.all(V > hi, axis=0)):
                continue  # entirely outside the box: excluded by a box face
            verts.append(V)
            offsets.append(count)
            count += V.shape[0]
        hv = np.concatenate(verts) if verts else np.empty((0, n))
        out = cls(points=pts, hull_vertices=np.ascontiguousarray(hv),
                  hull_offsets=np.asarray(offsets, dtype=np.int64), lower=lo, upper=hi)
        for arr in (out.points, out.hull_vertices, out.hull_offsets, out.lower, out.upper):
            arr.setflags(write=False)
        return out

    @property
    def n_dim(self) -> int:
        """Dimension n."""
        return int(self.lower.shape[0])

    @property
    def n_hulls(self) -> int:
        """Number of hulls kept."""
        return int(self.hull_offsets.shape[0])

    def with_points(self, extra: FloatArray) -> ObstacleData:
        """A copy with ``extra`` point obstacles (shape ``(k, n)``) appended."""
        if extra.shape[0] == 0:
            return self
        pts = np.concatenate([self.points, extra])
        pts.setflags(write=False)
        return ObstacleData(points=pts, hull_vertices=self.hull_vertices,
                            hull_offsets=self.hull_offsets, lower=self.lower, upper=self.upper)


def _tangent_plane(M: FloatArray, d: FloatArray, xstar: FloatArray, extra_min: float | None,
                   margin: float) -> tuple[FloatArray, float]:
    """The plane through ``xstar`` tangent to the level set of ``(x − d)ᵀ M (x − d)``,
    moved back by ``margin`` (and to ``extra_min`` first when that is smaller).

    Returns
    -------
    a : ndarray of shape (n,)
        Unit normal ``M (xstar − d) / ‖·‖``.
    offset : float
        ``min(a·xstar, extra_min) − margin``.

    Raises
    ------
    SolverError
        ``xstar`` at the centre ``d`` (no tangent plane).
    """
    a = M @ (xstar - d)
    nrm = float(np.linalg.norm(a))
    if nrm <= 1e-300:  # obstacle at the centre: no tangent plane; cannot happen for seeds
        raise SolverError("iris: an obstacle lies at the ellipsoid centre; hint: the seed is "
                          "inside an obstacle")
    a = a / nrm
    off = float(a @ xstar)
    if extra_min is not None:
        off = min(off, extra_min)
    return a, off - margin


class _PointQueue:
    """Point obstacles not yet excluded, in index order, with their metric distances.

    The nearest one is found by argmin when a plane is due (its first minimum: ties go to the
    lower index, the order of a stable sort by distance), not by sorting all of them: most are
    excluded by the first few planes.
    """

    def __init__(self, points: FloatArray, d: FloatArray, Cinv: NDArray[np.floating[Any]]
                 ) -> None:
        self.X = points
        if points.shape[0]:
            U = (points - d) @ Cinv.T
            self.dist = np.einsum("ij,ij->i", U, U)
        else:
            self.dist = np.empty(0)
        self.nearest = int(np.argmin(self.dist)) if self.dist.size else -1

    def nearest_distance(self) -> float:
        """Squared metric distance ``‖C⁻¹(x − d)‖²`` of the nearest point (``inf`` if none)."""
        return float(self.dist[self.nearest]) if self.dist.size else math.inf

    def pop_nearest(self) -> FloatArray:
        """Remove and return the nearest point, shape ``(n,)``."""
        xstar = self.X[self.nearest]
        drop = np.ones(self.dist.size, dtype=bool)
        drop[self.nearest] = False
        self.X, self.dist = self.X[drop], self.dist[drop]
        return xstar

    def drop_excluded(self, a: FloatArray, off: float, margin: float) -> None:
        """Remove the points at least ``margin`` beyond the plane ``a·x ≤ off``."""
        if self.dist.size:
            keep = self.X @ a < off + margin
            if not keep.all():
                self.X, self.dist = self.X[keep], self.dist[keep]
            self.nearest = int(np.argmin(self.dist)) if self.dist.size else -1


class _HullQueue:
    """Hull obstacles not yet excluded, in a heap keyed by squared metric distance.

    A hull enters with a lower bound (its vertices projected on the direction of their mean,
    in the whitened coordinates ``u = C⁻¹(x − d)``); when a bound comes to the top it is
    replaced by the exact distance (:func:`min_norm_point`). Heap entries are ``(key, exact
    flag 1 = exact / 0 = bound, hull index)``: bounds sort before equal exacts.
    """

    def __init__(self, obstacles: ObstacleData, d: FloatArray,
                 Cinv: NDArray[np.floating[Any]]) -> None:
        V = self.V = obstacles.hull_vertices
        offsets = self.offsets = obstacles.hull_offsets
        nh = self.n_hulls = offsets.shape[0]
        self.heap: list[tuple[float, int, int]] = []
        self.alive = np.ones(nh, dtype=bool)
        self.closest: dict[int, FloatArray] = {}
        self.UV = np.empty((0, d.shape[0]))
        if nh:
            UV = self.UV = (V - d) @ Cinv.T
            counts = np.diff(np.append(offsets, V.shape[0]))
            means = np.add.reduceat(UV, offsets, axis=0) / counts[:, None]
            norms = np.linalg.norm(means, axis=1)
            dirs = means / np.maximum(norms, 1e-300)[:, None]
            seg = np.repeat(np.arange(nh), counts)
            proj = np.einsum("ij,ij->i", UV, dirs[seg])
            lb = np.maximum(np.minimum.reduceat(proj, offsets), 0.0)
            self.heap = [(float(lb[j] ** 2), 0, j) for j in range(nh)]
            heapq.heapify(self.heap)

    def top_key(self) -> float:
        """Key of the nearest hull still alive (``inf`` if none); drops excluded hulls."""
        while self.heap and not self.alive[self.heap[0][2]]:
            heapq.heappop(self.heap)
        return self.heap[0][0] if self.heap else math.inf

    def pop_closest(self, C: FloatArray, d: FloatArray, M: FloatArray
                    ) -> tuple[FloatArray, float] | None:
        """Take the top hull: ``None`` if its key was a bound (now replaced by the exact
        distance), else its closest point ``x*`` and ``min_v a₀·v`` over its vertices, ``a₀``
        the unit normal of the tangent plane at ``x*``."""
        _, exact, j = heapq.heappop(self.heap)
        lo_ = int(self.offsets[j])
        hi_ = int(self.offsets[j + 1]) if j + 1 < self.n_hulls else self.V.shape[0]
        if not exact:
            u, _ = min_norm_point(self.UV[lo_:hi_])
            self.closest[j] = u
            heapq.heappush(self.heap, (float(u @ u), 1, j))
            return None
        xstar = C @ self.closest[j] + d
        a0 = M @ (xstar - d)
        a0 = a0 / max(float(np.linalg.norm(a0)), 1e-300)
        return xstar, float(np.min(self.V[lo_:hi_] @ a0))

    def drop_excluded(self, a: FloatArray, off: float, margin: float) -> None:
        """Mark the hulls whose every vertex is at least ``margin`` beyond ``a·x ≤ off``."""
        if self.n_hulls:
            mins = np.minimum.reduceat(self.V @ a, self.offsets)
            self.alive &= ~(mins >= off + margin)


def separating_hyperplanes(ellipsoid: Ellipsoid, obstacles: ObstacleData, margin: float
                           ) -> tuple[FloatArray, FloatArray]:
    """Deits–Tedrake separating hyperplanes of all obstacles from an ellipsoid.

    Repeatedly takes the obstacle nearest to the ellipsoid in its metric (a point, or a hull's
    closest point), adds the plane tangent to the scaled ellipsoid there, and removes every
    obstacle at least ``margin`` beyond it, until none is left.

    Parameters
    ----------
    ellipsoid : Ellipsoid
    obstacles : ObstacleData
    margin : float
        Each excluded obstacle ends at least ``margin`` beyond its plane.

    Returns
    -------
    A : ndarray of shape (k, n)
        Unit normals.
    b : ndarray of shape (k,)
        The planes ``A x ≤ b`` (the box faces are not included).

    Raises
    ------
    SolverError
        An obstacle at the ellipsoid centre.
    """
    C = np.asarray(ellipsoid.C)
    d = np.asarray(ellipsoid.d)
    n = d.shape[0]
    Cinv = np.linalg.inv(C)
    M = Cinv.T @ Cinv  # metric: ‖C⁻¹(x − d)‖² = (x − d)ᵀ M (x − d)
    rows: list[FloatArray] = []
    offs: list[float] = []
    points = _PointQueue(obstacles.points, d, Cinv)
    hulls = _HullQueue(obstacles, d, Cinv)
    while True:
        # smallest remaining point distance vs the top of the hull heap
        pd = points.nearest_distance()
        if hulls.top_key() < pd:
            found = hulls.pop_closest(C, d, M)
            if found is None:
                continue
            a, off = _tangent_plane(M, d, found[0], found[1], margin)
        elif points.dist.size:
            a, off = _tangent_plane(M, d, points.pop_nearest(), None, margin)
        else:
            break
        rows.append(a)
        offs.append(off)
        # An obstacle counts as excluded only once it is ``margin`` beyond the plane; one that is
        # beyond by less stays in the queue and later gets a plane of its own.
        points.drop_excluded(a, off, margin)
        hulls.drop_excluded(a, off, margin)
    if not rows:
        return np.empty((0, n)), np.empty(0)
    return np.asarray(rows), np.asarray(offs)


# --------------------------------------------------------------------------------------------
# One region
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class Region:
    """One safe region grown by IRIS (immutable).

    Attributes
    ----------
    polytope : Polytope
        ``{x | A x ≤ b}``: the joint-box faces followed by the separating planes.
    ellipsoid : Ellipsoid
        MVIE of ``polytope`` (volume proxy for pruning).
    seed : ndarray of shape (n,)
    seed_index : int
        Index of the seed in the ``seeds`` array given to :func:`grow_regions` (-1 if standalone).
    n_iterations : int
        IRIS iterations whose polytope was kept.
    box_lower, box_upper : ndarray of shape (n,)
        Exact axis-aligned bounding box of ``polytope``.
    certificate : Certificate or None
        None when grown without a safety oracle.
    iris_time_s : float
        Wall time of the (last) IRIS growth.
    certify_time_s : float
        Wall time of all certificate tests of this region.
    """

    polytope: Polytope
    ellipsoid: Ellipsoid
    seed: FloatArray
    seed_index: int
    n_iterations: int
    box_lower: FloatArray
    box_upper: FloatArray
    certificate: Certificate | None = None
    iris_time_s: float = 0.0
    certify_time_s: float = 0.0

    def __post_init__(self) -> None:
        for name in ("seed", "box_lower", "box_upper"):
            arr = np.array(getattr(self, name), dtype=np.float64)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def volume_proxy(self) -> float:
        """Volume of the inscribed ellipsoid."""
        return self.ellipsoid.volume()

    @classmethod
    def from_polytope(cls, polytope: Polytope, seed: ArrayLike | None = None,
                      mvie_method: MvieMethod = "drake") -> Region:
        """Wrap a bounded polytope (MVIE and bounding box computed; no certificate).

        Parameters
        ----------
        polytope : Polytope
        seed : ndarray of shape (n,), optional
            Default: the MVIE centre.
        mvie_method : {"drake", "newton"}

        Returns
        -------
        Region

        Raises
        ------
        SolverError
            Unbounded or empty polytope.
        """
        E = mvie(polytope.A, polytope.b, mvie_method)
        lo, hi = bounding_box(polytope.A, polytope.b)
        s = np.asarray(E.d if seed is None else seed, dtype=np.float64)
        return cls(polytope, E, s, -1, 0, lo, hi)


def _check_seed(seed: ArrayLike, obstacles: ObstacleData) -> FloatArray:
    s = np.asarray(seed, dtype=np.float64)
    if s.shape != (obstacles.n_dim,) or not np.all(np.isfinite(s)):
        raise InputError(f"iris: seed must be a finite ({obstacles.n_dim},) array, got shape "
                         f"{s.shape}")
    if np.any(s <= obstacles.lower) or np.any(s >= obstacles.upper):
        raise InputError("iris: seed must be strictly inside the joint box")
    return s


def inflate_region(seed: ArrayLike, obstacles: ObstacleData,
                   options: IrisOptions | None = None) -> tuple[Polytope, Ellipsoid, int]:
    """Grow one IRIS region around ``seed``.

    Guarantee: every obstacle point and every hull vertex of ``obstacles`` lies outside the
    returned polytope by at least ``margin`` along some face normal (hence strictly outside), and
    the polytope lies inside the joint box; it contains the seed when ``require_seed_contained``.

    Parameters
    ----------
    seed : ndarray of shape (n,)
    obstacles : ObstacleData
    options : IrisOptions, optional

    Returns
    -------
    polytope : Polytope
    ellipsoid : Ellipsoid
        MVIE of ``polytope``.
    n_iterations : int
        Iterations whose polytope was kept.

    Raises
    ------
    InputError
        Seed of the wrong shape or outside the box.
    SolverError
        The seed is inside an obstacle (within ``margin``), or the first MVIE failed.
    """
    opts = options or IrisOptions()
    s = _check_seed(seed, obstacles)
    n = obstacles.n_dim
    box = Polytope.from_box(obstacles.lower, obstacles.upper)
    E = Ellipsoid(np.eye(n) * opts.initial_radius, s)
    best: tuple[Polytope, Ellipsoid, int] | None = None
    prev_vol = E.volume()
    for it in range(1, opts.n_iterations + 1):
        Ah, bh = separating_hyperplanes(E, obstacles, opts.margin)
        P = Polytope(np.vstack([box.A, Ah]), np.concatenate([box.b, bh]))
        slack = float(np.min(P.b - P.A @ s))
        if slack <= 0:
            if best is None:
                raise SolverError(f"iris: the seed is not strictly inside its first polytope "
                                  f"(slack {slack:.3g}); hint: the seed lies within margin of an "
                                  f"obstacle")
            if opts.require_seed_contained:
                break
        try:
            interior = s if slack > 0 else None
            E_new = mvie(P.A, P.b, opts.mvie_method, interior_point=interior)
        except SolverError:
            if best is None:
                raise
            break
        best = (P, E_new, it)
        vol = E_new.volume()
        E = E_new
        if vol - prev_vol < opts.relative_termination_threshold * prev_vol:
            break
        prev_vol = vol
    assert best is not None  # the first iteration either sets best or raises
    return best


# --------------------------------------------------------------------------------------------
# Many regions, in parallel
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class DroppedSeed:
    """A seed whose region was not kept.

    Attributes
    ----------
    seed_index : int
    reason : str
        ``"uncertified"`` (still unsafe after the refinements), ``"unsafe_seed"`` (the seed itself
        is unsafe) or ``"failed"`` (IRIS or the sampler raised; see ``message``).
    n_refinements : int
    unsafe_upper_bound : float
        Of the last test (NaN if none ran).
    message : str
    time_s : float
        Wall time spent on the seed (IRIS runs, certificates, refinement samples), s.
    """

    seed_index: int
    reason: str
    n_refinements: int = 0
    unsafe_upper_bound: float = float("nan")
    message: str = ""
    time_s: float = field(default=0.0, compare=False)


@dataclass(frozen=True, eq=False)
class RegionSet:
    """Result of :func:`grow_regions` (immutable).

    Attributes
    ----------
    regions : tuple of Region
        Kept (certified) regions, in seed order.
    n_seeds : int
    skipped_covered : ndarray of int64
        Seed indices skipped because a region of an earlier batch contained them.
    dropped : tuple of DroppedSeed
    options : IrisOptions
    n_point_obstacles : int
    n_hull_obstacles : int
    wall_time_s : float
    unsafe_points : ndarray of shape (u, n)
        The verified-unsafe points the certificate refinements added as obstacles (bisected
        towards their seeds), over all seeds in seed order, kept and dropped alike.
    """

    regions: tuple[Region, ...]
    n_seeds: int
    skipped_covered: NDArray[np.int64]
    dropped: tuple[DroppedSeed, ...]
    options: IrisOptions
    n_point_obstacles: int
    n_hull_obstacles: int
    wall_time_s: float
    unsafe_points: FloatArray = field(default_factory=lambda: np.empty((0, 0)))

    def __post_init__(self) -> None:
        sk = np.asarray(self.skipped_covered, dtype=np.int64)
        sk.setflags(write=False)
        object.__setattr__(self, "skipped_covered", sk)
        up = np.array(self.unsafe_points, dtype=np.float64)
        up.setflags(write=False)
        object.__setattr__(self, "unsafe_points", up)

    @property
    def polytopes(self) -> tuple[Polytope, ...]:
        """The regions' polytopes."""
        return tuple(r.polytope for r in self.regions)

    @property
    def n_dropped(self) -> int:
        """Number of seeds whose region was dropped."""
        return len(self.dropped)


def _grow_certified(seed: FloatArray, index: int, obstacles: ObstacleData,
                    options: IrisOptions, safe_set: SafetyOracle | None,
                    seq: np.random.SeedSequence) -> tuple[Region | DroppedSeed, FloatArray]:
    """Grow, certify and refine the region of one seed (runs in a worker); also returns the
    unsafe points its refinements added as obstacles."""
    t_seed = time.perf_counter()
    res, pts = _grow_certified_inner(seed, index, obstacles, options, safe_set, seq)
    if isinstance(res, DroppedSeed):
        res = replace(res, time_s=time.perf_counter() - t_seed)
    return res, pts


#: Regrowths of one refinement's ``faces`` bisection at most (each refines the new face points).
MAX_FACE_ROUNDS = 8


def point_faces(polytope: Polytope, points: FloatArray, margin: float) -> NDArray[np.intp]:
    """The points a face of ``polytope`` was drawn at: ``a·x − margin = b`` for some row (the
    plane :func:`separating_hyperplanes` draws at a point obstacle), to round-off.

    Parameters
    ----------
    polytope : Polytope
    points : ndarray of shape (k, n)
    margin : float
        The IRIS margin the polytope was grown with.

    Returns
    -------
    ndarray of int, shape (f,)
        Indices into ``points``, ascending.
    """
    A, b = np.asarray(polytope.A), np.asarray(polytope.b)
    gap = points @ A.T - margin - b[None, :]
    return np.flatnonzero(np.any(np.abs(gap) <= 1e-9 * (1.0 + np.abs(b))[None, :], axis=1))


_Grown = tuple[Polytope, Ellipsoid, int, float]


def _bisect_faces(safe_set: SafetyOracle, seed: FloatArray, unsafe: FloatArray, steps: int,
                  obs: ObstacleData, options: IrisOptions) -> tuple[FloatArray, _Grown | None]:
    """Bisect the unsafe points towards ``seed`` coarsely, and finely only those the regrown
    region draws a face at (see
    :attr:`~tango_planner.regions.certify.CertificateOptions.bisection_points`).

    Every point takes ``⌈steps/2⌉`` steps; then the region is regrown with the points added
    and the points it draws faces at that were not refined yet take the other ``⌊steps/2⌋``
    steps (on the segment from the seed to their coarse point), up to :data:`MAX_FACE_ROUNDS`
    times, until no unrefined point gives a face.

    Returns
    -------
    points : ndarray of shape (k, n)
        Each verified unsafe (or an input point).
    grown : (Polytope, Ellipsoid, int, float) or None
        The region regrown from ``obs`` with exactly these points and its growth time (s), to be
        tested next; None when the last round changed the points (or a growth failed).
    """
    coarse = (steps + 1) // 2
    pts = bisect_to_boundary(safe_set, seed, unsafe, coarse)
    done = np.zeros(pts.shape[0], dtype=bool)
    for _ in range(MAX_FACE_ROUNDS if steps > coarse and pts.shape[0] else 0):
        t0 = time.perf_counter()
        try:
            P, E, n_it = inflate_region(seed, obs.with_points(pts), options)
        except (SolverError, InputError):
            return pts, None  # the caller's own growth meets the same error and drops the seed
        grown = (P, E, n_it, time.perf_counter() - t0)
        faces = point_faces(P, pts, options.margin)
        new = faces[~done[faces]]
        if new.size == 0:
            return pts, grown
        pts[new] = bisect_to_boundary(safe_set, seed, pts[new], steps - coarse)
        done[new] = True
    return pts, None


def _grow_certified_inner(seed: FloatArray, index: int, obstacles: ObstacleData,
                          options: IrisOptions, safe_set: SafetyOracle | None,
                          seq: np.random.SeedSequence
                          ) -> tuple[Region | DroppedSeed, FloatArray]:
    n0 = obstacles.points.shape[0]
    obs = obstacles
    copts = options.certificate
    if safe_set is not None and not bool(np.asarray(safe_set(seed[None, :]))[0]):
        return (DroppedSeed(index, "unsafe_seed", message="the seed fails the safety oracle"),
                obs.points[n0:])
    gen = np.random.Generator(np.random.PCG64(seq))
    added = 0
    t_cert = 0.0
    cert: Certificate | None = None
    grown: _Grown | None = None  # the next region, when the faces bisection grew it already
    for refinement in range(copts.max_refinements + 1):
        t0 = time.perf_counter()
        try:
            P, E, n_it, t_grow = grown if grown is not None else (
                *inflate_region(seed, obs, options), 0.0)
            lo, hi = bounding_box(P.A, P.b)
        except (SolverError, InputError) as exc:
            return DroppedSeed(index, "failed", refinement, message=str(exc)), obs.points[n0:]
        t_iris = time.perf_counter() - t0 + t_grow
        if safe_set is None:
            return Region(P, E, seed, index, n_it, lo, hi, None, t_iris, 0.0), obs.points[n0:]
        t0 = time.perf_counter()
        try:
            cert, unsafe = certify_region(P, safe_set, copts, gen, box=(lo, hi))
        except SolverError as exc:
            return DroppedSeed(index, "failed", refinement, message=str(exc)), obs.points[n0:]
        t_cert += time.perf_counter() - t0
        if cert.certified:
            cert = Certificate(cert.n_samples, cert.n_unsafe, cert.unsafe_upper_bound,
                               cert.epsilon, cert.delta, True, refinement, added,
                               cert.test_delta)
            return (Region(P, E, seed, index, n_it, lo, hi, cert, t_iris, t_cert),
                    obs.points[n0:])
        if copts.refine_samples and refinement < copts.max_refinements:
            try:
                extra = sample_uniform(P, copts.refine_samples, gen, box=(lo, hi),
                                       max_draws=copts.max_draws)
            except SolverError:
                extra = np.empty((0, seed.shape[0]))
            if extra.shape[0]:
                bad = ~np.asarray(safe_set(extra), dtype=bool)
                unsafe = np.concatenate([unsafe, extra[bad]])
        grown = None
        if copts.bisection_steps and copts.bisection_points == "faces":
            unsafe, grown = _bisect_faces(safe_set, seed, unsafe, copts.bisection_steps, obs,
                                          options)
        elif copts.bisection_steps:
            unsafe = bisect_to_boundary(safe_set, seed, unsafe, copts.bisection_steps)
        obs = obs.with_points(unsafe)
        added += unsafe.shape[0]
    assert cert is not None
    return (DroppedSeed(index, "uncertified", copts.max_refinements, cert.unsafe_upper_bound,
                       f"{cert.n_unsafe} of {cert.n_samples} samples unsafe after "
                       f"{copts.max_refinements} refinements"), obs.points[n0:])


def _run_chunk(shared: SharedPayload, items: list[tuple[int, FloatArray, np.random.SeedSequence]]
               ) -> list[tuple[Region | DroppedSeed, FloatArray]]:
    obstacles, options, safe_set = shared.payload
    return [_grow_certified(s, i, obstacles, options, safe_set, q) for i, s, q in items]


def _check_seeds(seeds: ArrayLike, n: int) -> FloatArray:
    """Seeds as a finite float array of shape ``(k, n)``.

    Raises
    ------
    InputError
        Wrong shape or non-finite values.
    """
    S = np.asarray(seeds, dtype=np.float64)
    if S.ndim != 2 or S.shape[1] != n or not np.all(np.isfinite(S)):
        raise InputError(f"iris: seeds must be a finite (k, {n}) array, got {S.shape}")
    return S


def _pools(shared: SharedPayload, executor: Executor | None, n_workers: int, k: int
           ) -> tuple[Executor | None, Executor | None, int]:
    """The executor the seeds run on.

    Returns
    -------
    own_pool : Executor or None
        A local pool of ``n_workers`` processes made here (the caller shuts it down), when no
        executor is given, ``n_workers > 1`` and there is more than one seed.
    pool : Executor or None
        ``executor``, else ``own_pool`` (None: inline).
    n_parallel : int
        Its number of workers (1 inline).

    Raises
    ------
    InputError
        A process pool is used and the task context (typically ``safe_set``) cannot be pickled
        (pickled once here: the blob is cached and sent to the workers).
    """
    use_own_pool = executor is None and n_workers > 1 and k > 1
    if use_own_pool or needs_pickling(executor):
        try:
            shared.blob()
        except (pickle.PicklingError, AttributeError, TypeError) as exc:
            raise InputError(f"iris: the task context cannot be pickled for a process pool "
                             f"({exc}); hint: define safe_set at module level, or use "
                             f"n_workers=1 or a ThreadPoolExecutor") from exc
    own_pool = local_executor(n_workers) if use_own_pool else None
    pool = executor if executor is not None else own_pool
    n_parallel = int(getattr(pool, "_max_workers", n_workers)) if pool else 1
    return own_pool, pool, n_parallel


_Item = tuple[int, FloatArray, np.random.SeedSequence]
_Result = tuple[Region | DroppedSeed, FloatArray]


def _run_batch(shared: SharedPayload, items: list[_Item], pool: Executor | None,
               n_parallel: int,
               on_chunk: Callable[[Sequence[Region | DroppedSeed]], None] | None
               ) -> list[_Result]:
    """Grow and certify the seeds of one batch; results in seed order.

    Inline (``pool`` None) one chunk per seed, so progress is reported after each region; on a
    pool four chunks per worker for load balance (one seed per task for the coverage rounds of
    8 seeds on 2 workers: a seed's cost varies several-fold with its refinements, and two
    chunks per worker left a worker idle for much of a round). Chunking never changes the
    result.
    """
    results: list[_Result] = []
    if pool is None:
        for item in items:
            part = _run_chunk(shared, [item])
            results.extend(part)
            if on_chunk is not None:
                on_chunk([r for r, _ in part])
        return results
    size = max(1, math.ceil(len(items) / (4 * max(1, n_parallel))))
    chunks = [items[j:j + size] for j in range(0, len(items), size)]
    for part in map_tasks(pool, _run_chunk, [shared] * len(chunks), chunks):
        results.extend(part)
        if on_chunk is not None:
            on_chunk([r for r, _ in part])
    return results


@dataclass
class _Growth:
    """What :func:`grow_regions` accumulates over the batches of seeds.

    Attributes
    ----------
    covered : ndarray of bool, shape (k,)
        Seeds inside a region of an earlier batch (skipped when their batch comes).
    skipped : list of int
        Indices of the skipped seeds.
    regions : list of Region
    dropped : list of DroppedSeed
    found : list of ndarray of shape (u_i, n)
        Unsafe points the refinements added as obstacles, per seed.
    """

    covered: NDArray[np.bool_]
    skipped: list[int] = field(default_factory=list)
    regions: list[Region] = field(default_factory=list)
    dropped: list[DroppedSeed] = field(default_factory=list)
    found: list[FloatArray] = field(default_factory=list)

    def absorb(self, results: list[_Result], S: FloatArray, later: NDArray[np.int64]) -> None:
        """File one batch's results and mark the ``later`` seeds inside its new regions."""
        new: list[Region] = []
        for res, pts in results:
            self.found.append(pts)
            if isinstance(res, Region):
                new.append(res)
            else:
                self.dropped.append(res)
        self.regions.extend(new)
        for reg in new:
            if later.size:
                self.covered[later] |= reg.polytope.contains(S[later], tol=0.0)

    def result(self, obstacles: ObstacleData, opts: IrisOptions, wall_time_s: float
               ) -> RegionSet:
        """The :class:`RegionSet` of all batches."""
        return RegionSet(regions=tuple(self.regions), n_seeds=int(self.covered.shape[0]),
                         skipped_covered=np.asarray(self.skipped, dtype=np.int64),
                         dropped=tuple(self.dropped), options=opts,
                         n_point_obstacles=int(obstacles.points.shape[0]),
                         n_hull_obstacles=obstacles.n_hulls, wall_time_s=wall_time_s,
                         unsafe_points=np.concatenate(self.found))


def grow_regions(seeds: ArrayLike, point_obstacles: ArrayLike | None,
                 hull_obstacles: Sequence[ArrayLike], domain_lower: ArrayLike,
                 domain_upper: ArrayLike, options: IrisOptions | None = None, *,
                 safe_set: SafetyOracle | None = None, executor: Executor | None = None,
                 rng: RngLike = None,
                 on_chunk: Callable[[Sequence[Region | DroppedSeed]], None] | None = None
                 ) -> RegionSet:
    """Grow certified IRIS regions from seeds, skipping seeds already covered.

    Seeds are taken in the given order (sort them best first) in batches of
    ``options.batch_size``. A seed inside a region of an earlier batch is skipped. The result is
    the same for any executor and worker count: batches are fixed, and each seed's certificate
    stream is the child ``SeedSequence`` of its index.

    Guarantee (with ``safe_set``): each kept region contains its seed, lies in the box, has every
    obstacle point strictly outside, and passed the uniform-sampling test of
    :func:`~tango_planner.regions.certify.certify_region` at level ``δ / (max_refinements + 1)``
    per test, so ``Pr[unsafe fraction of the kept region > ε] ≤ δ`` per seed, refinements
    included.

    Parameters
    ----------
    seeds : ndarray of shape (k, n)
    point_obstacles : ndarray of shape (p, n) or None
    hull_obstacles : sequence of ndarray of shape (k_i, n)
        Vertex sets of convex obstacles (objects with a ``vertices`` attribute also work).
    domain_lower, domain_upper : ndarray of shape (n,)
        Joint box.
    options : IrisOptions, optional
    safe_set : callable, optional
        Safety oracle ``(m, n) → (m,) bool`` (e.g. :class:`~tango_planner.metrics.safety.SafeSet`);
        must be picklable for a process pool. Without it regions are not certified.
    executor : concurrent.futures.Executor, optional
        Runs the tasks (any ``concurrent.futures``-style executor: a process pool, a Dask
        ``Client.get_executor()``); default a local pool of ``options.n_workers`` workers that
        die with this process (:func:`tango_planner._parallel.local_executor`; inline when 1).
    rng : Generator, int or None
        Seeds the per-seed certificate streams.
    on_chunk : callable, optional
        Called in the calling process with the results (``Region`` or ``DroppedSeed``) of each
        finished chunk of seeds, in seed order (progress reporting; it cannot change the
        result).

    Returns
    -------
    RegionSet

    Raises
    ------
    InputError
        Malformed seeds, obstacles or box; a ``safe_set`` that cannot be pickled for a process
        pool.
    ConfigError
        Invalid options.
    """
    t_start = time.perf_counter()
    opts = options or IrisOptions()
    obstacles = ObstacleData.build(point_obstacles, hull_obstacles, domain_lower, domain_upper)
    n = obstacles.n_dim
    S = _check_seeds(seeds, n)
    k = S.shape[0]
    seqs = spawn_seeds(rng, k)
    shared = SharedPayload((obstacles, opts, safe_set))
    own_pool, pool, n_parallel = _pools(shared, executor, opts.n_workers, k)
    growth = _Growth(covered=np.zeros(k, dtype=bool), found=[np.empty((0, n))])
    with owned(own_pool):
        for start in range(0, k, opts.batch_size):
            batch = range(start, min(k, start + opts.batch_size))
            idx = [i for i in batch if not growth.covered[i]]
            growth.skipped.extend(i for i in batch if growth.covered[i])
            if not idx:
                continue
            results = _run_batch(shared, [(i, S[i], seqs[i]) for i in idx], pool, n_parallel,
                                 on_chunk)
            growth.absorb(results, S, np.arange(start + opts.batch_size, k))
    return growth.result(obstacles, opts, time.perf_counter() - t_start)
