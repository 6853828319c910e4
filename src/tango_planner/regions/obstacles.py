"""Convex obstacles from clusters of obstacle configurations.

Each cluster of obstacle points (labels from :mod:`tango_planner.clustering`) becomes the convex
hull of its points, held in vertex form (``vertices``, shape ``(v, d)``) together with the
inequalities ``A x ≤ b`` of its facets and, for a flat cluster, the equalities
``A_eq x = b_eq`` of its affine hull. Noise points (label ``-1``) stay point obstacles.

Two representations (``ObstacleOptions.form``; ``"auto"`` = facets for d ≤ ``max_facet_dim``
= 5, vertices above).

Vertex form (high dimension). The facet count of a hull grows exponentially with d (on panda7,
qhull took 11 minutes for the clusters of 10⁴ points), so above 5 joints a hull is kept as its
member points only (reduced exactly by :func:`_reduce_vertices`: points proven inside the hull
of directional extreme points are dropped) and no facet is ever enumerated. Membership
``x ∈ conv(V)`` (the swallowing test, :meth:`ConvexObstacle.contains`) is decided exactly by the
minimum-norm point of ``conv(V − x)`` (Wolfe's QP, :mod:`tango_planner.regions.minnorm`) after a
bounding-box and a radial-plane filter; each QP's separating plane (x outside) or simplex (x
inside) decides the other pending points it covers in one matrix product. The test of a hull
that must be split stops once the count of swallowed samples forces the split. IRIS separates
vertex-form hulls exactly as before: by the minimum-norm point of the hull in the ellipsoid's
metric (Deits & Tedrake; Drake's ``Iris`` does the same for a ``VPolytope``). Measured on the
panda4 build (seed 0): the vertex form gives exactly the facet form's 123 hulls, regions and
coverage, at 18.6 s for the stage instead of 2.1 s (facets are cheap in 4-D, hence ``auto``);
on panda7 the stage took 136 s on a loaded machine (qhull: 11 minutes).

Facet form. scipy's :class:`~scipy.spatial.ConvexHull` (qhull) gives the vertex indices and unit
facet normals (the paper's cases are d = 3 and d = 4). A
cluster whose points span only an r-dimensional affine subspace (r < d) is hulled inside that
subspace (SVD basis) and lifted back; qhull precision failures are retried with joggle ('QJ').
Facet offsets are then widened until every member point satisfies ``A x ≤ b`` exactly, and every
member point within the tolerance of the boundary is added to the vertex list, so the vertex hull
and the H-form both contain all member points (up to ``atol``).

The swallowing rule. The paper warns that the hull of a curved cluster covers safe space. For a
hull H made from the points P of a (part of a) cluster we count the safe samples s(H) inside H
(facet test ``A x ≤ b + atol``, after a bounding-box prefilter; no LP) and define

    safe_fraction(H) = w·s(H) / (w·s(H) + |P|)

with ``w = safe_weight``: the share of safe evidence among the labelled samples H is built from,
counting each safe sample as ``w`` obstacle points. With ``w = 1`` and obstacle points and safe
samples taken from one uniform draw, ``safe_fraction`` estimates the safe share of the hull's
volume (if no other cluster's points lie in H). The rule compares sample *counts*, so it depends
on the sampling densities: when the safe samples are a subsample (by a factor α) of such a draw,
use ``w = 1/α``; ``safe_weight="balanced"`` sets ``w = n_obstacle_points / n_safe_samples``, which
weighs both sets by their totals and makes the result insensitive to the safe-sample budget
(docs/results.md, "Design measurements", compares budgets on panda4). A hull is kept when
``safe_fraction ≤ max_safe_fraction``. Otherwise its points are split in two by 2-means,
initialised with the median cut along the principal axis (deterministic Lloyd iterations, in the
optionally scaled coordinates ``x / scale``), and each part is treated the same way, recursively.
A part with fewer than ``min_hull_points`` points, one that cannot be split, or one still
swallowing at depth ``max_depth`` becomes point obstacles. A hull that contains no safe sample has
safe fraction 0 and is never split.

Guarantees (checked in ``tests/test_obstacles.py``):

* no obstacle point is dropped: the member sets of the hulls and the point obstacles partition
  the input points, and each member lies in its hull (``ConvexObstacle.contains``, tolerance
  ``atol``), and in the convex hull of the hull's ``vertices``;
* every hull in the result has ``safe_fraction ≤ max_safe_fraction``.

Cost: one hull per part (qhull, ``O(n log n)`` in low dimension) and one facet test of the safe
samples; a part tests only the safe samples inside its parent's hull (``conv(part) ⊆
conv(parent)``), after a bounding-box prefilter, facet block by facet block with early exit.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import ArrayLike, DTypeLike, NDArray

from tango_planner._parallel import SharedPayload, group_by_size, map_tasks
from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.regions.minnorm import min_norm_point
from tango_planner.regions.polytope import Polytope

if TYPE_CHECKING:  # annotations only: concurrent.futures loads with an executor
    from concurrent.futures import Executor

__all__ = [
    "ConvexObstacle",
    "ObstacleOptions",
    "ObstacleSet",
    "ObstacleStats",
    "in_vertex_hull",
    "make_obstacles",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]
#: Hull representations (:class:`ObstacleOptions` ``form``).
HullForm = Literal["auto", "facets", "vertices"]

#: Target number of float64 entries per chunk of a (points × facets) product (≈32 MB).
_CHUNK_ENTRIES = 1 << 22


def _ro(a: ArrayLike, dtype: DTypeLike = np.float64) -> NDArray[Any]:
    arr: NDArray[Any] = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


def _max_violation(x: FloatArray, A: FloatArray, b: FloatArray) -> FloatArray:
    """``max_i (A_i·x − b_i)`` per row of ``x`` (``-inf`` if there is no facet), chunked."""
    out = np.full(x.shape[0], -np.inf)
    if A.shape[0] == 0 or x.shape[0] == 0:
        return out
    step = max(1, _CHUNK_ENTRIES // A.shape[0])
    for s in range(0, x.shape[0], step):
        v = x[s : s + step] @ A.T
        v -= b  # in place: the same differences without a second temporary
        out[s : s + step] = v.max(axis=1)
    return out


def _query_points(x: ArrayLike, d: int) -> FloatArray:
    """Points to test for containment, shape ``(k, d)`` (one point may be given as ``(d,)``).

    Raises
    ------
    InputError
        Wrong trailing dimension.
    """
    pts = np.atleast_2d(np.asarray(x, dtype=np.float64))
    if pts.ndim != 2 or pts.shape[1] != d:
        raise InputError(f"contains: expected points of shape (k, {d}), got {pts.shape}")
    return pts


@dataclass(frozen=True, eq=False)
class ConvexObstacle:
    """The convex hull of (part of) one cluster of obstacle points (immutable).

    The hull is the convex hull of ``vertices``. In facet form (``form="facets"``) it is also
    ``{x | A x ≤ b, A_eq x = b_eq}`` (up to ``atol``); in vertex form (``form="vertices"``,
    high dimension) ``A``, ``b``, ``A_eq``, ``b_eq`` are empty, ``vertices`` holds all member
    points and membership is decided by the minimum-norm point QP (:func:`in_vertex_hull`).

    Attributes
    ----------
    vertices : ndarray of shape (v, d)
        Hull vertices (or all member points when vertex reduction is off).
    A : ndarray of shape (f, d)
        Unit facet normals.
    b : ndarray of shape (f,)
        Facet offsets.
    A_eq : ndarray of shape (e, d)
        Orthonormal rows spanning the complement of the affine hull (``e = 0`` when the hull is
        full-dimensional).
    b_eq : ndarray of shape (e,)
    member_indices : ndarray of shape (n,), int64
        Indices (into the points given to :func:`make_obstacles`) of the points this hull covers.
    cluster : int
        Label of the cluster it came from.
    safe_fraction : float
        ``w·s / (w·s + n)`` (module docstring) for this hull.
    n_safe_inside : int
        Number of safe samples inside the hull.
    atol : float
        Absolute tolerance of :meth:`contains`.
    form : {"facets", "vertices"}
        The representation (see above).

    Raises
    ------
    InputError
        Shapes that do not chain, non-finite entries, an unknown form, or constraints given
        with ``form="vertices"``.
    """

    vertices: FloatArray
    A: FloatArray
    b: FloatArray
    A_eq: FloatArray
    b_eq: FloatArray
    member_indices: IntArray
    cluster: int
    safe_fraction: float
    n_safe_inside: int
    atol: float
    form: Literal["facets", "vertices"] = "facets"

    def __post_init__(self) -> None:
        if self.form not in ("facets", "vertices"):
            raise InputError(f"ConvexObstacle: form must be 'facets' or 'vertices', got "
                             f"{self.form!r}")
        V = np.asarray(self.vertices, dtype=np.float64)
        A = np.asarray(self.A, dtype=np.float64)
        b = np.asarray(self.b, dtype=np.float64)
        A_eq = np.asarray(self.A_eq, dtype=np.float64)
        b_eq = np.asarray(self.b_eq, dtype=np.float64)
        if V.ndim != 2 or V.shape[0] < 1:
            raise InputError(f"ConvexObstacle: vertices must be (v, d), v ≥ 1, got {V.shape}")
        d = V.shape[1]
        if A.shape != (A.shape[0], d) or b.shape != (A.shape[0],):
            raise InputError(
                f"ConvexObstacle: A must be (f, {d}) and b (f,), got {A.shape}, {b.shape}"
            )
        if A_eq.shape != (A_eq.shape[0], d) or b_eq.shape != (A_eq.shape[0],):
            raise InputError(
                f"ConvexObstacle: A_eq must be (e, {d}) and b_eq (e,), got {A_eq.shape}, "
                f"{b_eq.shape}"
            )
        if not all(np.all(np.isfinite(a)) for a in (V, A, b, A_eq, b_eq)):
            raise InputError("ConvexObstacle: vertices and constraints must be finite")
        if self.form == "vertices" and (A.shape[0] or A_eq.shape[0]):
            raise InputError("ConvexObstacle: a vertex-form hull has no facets or equalities")
        object.__setattr__(self, "vertices", _ro(V))
        object.__setattr__(self, "A", _ro(A))
        object.__setattr__(self, "b", _ro(b))
        object.__setattr__(self, "A_eq", _ro(A_eq))
        object.__setattr__(self, "b_eq", _ro(b_eq))
        object.__setattr__(self, "member_indices", _ro(self.member_indices, np.int64))

    @property
    def n_dim(self) -> int:
        """Dimension d."""
        return int(self.vertices.shape[1])

    @property
    def n_vertices(self) -> int:
        """Number of stored vertices."""
        return int(self.vertices.shape[0])

    @property
    def n_members(self) -> int:
        """Number of obstacle points the hull covers."""
        return int(self.member_indices.shape[0])

    @property
    def is_full_dimensional(self) -> bool:
        """True when the hull has nonempty interior (no equality constraints; in vertex form:
        the centred vertices have full numerical rank)."""
        if self.form == "vertices":
            X = self.vertices - self.vertices.mean(axis=0)
            if X.shape[0] <= self.n_dim:
                return False
            S = np.linalg.svd(X, compute_uv=False)
            return bool(S[-1] > max(self.atol, 1e-12 * S[0]))
        return int(self.A_eq.shape[0]) == 0

    def contains(self, x: ArrayLike, tol: float | None = None) -> BoolArray:
        """Membership flags, shape ``(k,)``, for points of shape ``(k, d)`` (or ``(d,)``).

        Parameters
        ----------
        x : ndarray of shape (k, d) or (d,)
        tol : float, optional
            Absolute tolerance (default: ``atol``).

        Raises
        ------
        InputError
            Wrong trailing dimension.
        """
        pts = _query_points(x, self.n_dim)
        t = self.atol if tol is None else float(tol)
        if self.form == "vertices":
            return in_vertex_hull(self.vertices, pts, t)
        ok = _max_violation(pts, self.A, self.b) <= t
        if self.A_eq.shape[0]:
            ok &= np.all(np.abs(pts @ self.A_eq.T - self.b_eq) <= t, axis=1)
        return ok

    def as_polytope(self) -> Polytope:
        """The hull as an H-polytope (equalities become pairs of inequalities).

        Raises
        ------
        InputError
            A vertex-form hull (no facets are enumerated in high dimension).
        """
        if self.form == "vertices":
            raise InputError("as_polytope: this hull is kept in vertex form (no facets); use "
                             "contains(), or form='facets' in ObstacleOptions (low dimension)")
        A = np.vstack([self.A, self.A_eq, -self.A_eq])
        b = np.concatenate([self.b, self.b_eq, -self.b_eq])
        return Polytope(A, b)


@dataclass(frozen=True)
class ObstacleOptions:
    """Options of :func:`make_obstacles`.

    Attributes
    ----------
    max_safe_fraction : float
        Largest acceptable safe fraction ``w·s / (w·s + n)`` of a hull, in [0, 1); hulls above it
        are split.
    safe_weight : float or "balanced"
        Weight ``w`` > 0 of one safe sample relative to one obstacle point in the safe fraction;
        ``"balanced"``: ``w = n_obstacle_points / n_safe_samples`` (module docstring).
    min_hull_points : int
        Smallest number of points (≥ 1) a hull is built from; smaller parts become point
        obstacles.
    max_depth : int
        Largest number of recursive splits (≥ 0) of one cluster along any branch.
    kmeans_iterations : int
        Lloyd iterations (≥ 0) refining the principal-axis median cut of a split.
    scale : tuple of float or None
        Per-axis divisor (e.g. the joint ranges) for the split geometry only; membership tests
        are unaffected (convexity is invariant under scaling).
    reduce_to_vertices : bool
        Store only the hull vertices (True) or all member points (False) in ``vertices``.
    rtol : float
        Tolerance of the hull tests relative to the part's extent (``atol = rtol · extent``).
    form : {"auto", "facets", "vertices"}
        Representation of the hulls: ``"facets"`` (qhull facets ``A x ≤ b`` plus vertices),
        ``"vertices"`` (vertex form only, no facet enumeration; membership by the minimum-norm
        point QP), ``"auto"``: facets when ``d ≤ max_facet_dim``, vertices above.
    max_facet_dim : int
        Largest dimension (≥ 1) for which ``form="auto"`` enumerates facets (default 5: the
        facet count of qhull grows exponentially with d; panda7 spent 11 minutes in qhull).
    """

    max_safe_fraction: float = field(default=0.05, metadata={
        "help": "split a cluster whose hull swallows more safe samples than this fraction, "
                "in [0, 1)"})
    safe_weight: float | Literal["balanced"] = field(default=1.0, metadata={
        "help": "weight w > 0 of one safe sample against one obstacle point, or 'balanced'"})
    min_hull_points: int = field(default=8, metadata={
        "help": "fewest points (≥ 1) a hull is built from; smaller parts become points"})
    max_depth: int = field(default=12, metadata={
        "help": "most recursive splits (≥ 0) of one cluster along any branch"})
    kmeans_iterations: int = field(default=10, metadata={
        "help": "Lloyd iterations (≥ 0) refining a split's median cut"})
    scale: tuple[float, ...] | None = field(default=None, metadata={
        "help": "per-axis divisor for the split geometry only (the map build: the joint ranges)"})
    reduce_to_vertices: bool = field(default=True, metadata={
        "help": "store only the hull vertices (else all member points)"})
    rtol: float = field(default=1e-9, metadata={
        "help": "tolerance of the hull tests relative to the part's extent (≥ 0)"})
    form: HullForm = field(default="auto", metadata={
        "help": "hull obstacles: facets (qhull), vertices (no facet enumeration: QP membership "
                "and separation), auto: facets up to 5 joints, vertices above"})
    max_facet_dim: int = field(default=5, metadata={
        "help": "largest dimension (≥ 1) for which form=auto enumerates facets"})

    def __post_init__(self) -> None:
        if self.form not in ("auto", "facets", "vertices"):
            raise ConfigError(f"form: expected 'auto', 'facets' or 'vertices', got {self.form!r}")
        if isinstance(self.max_facet_dim, bool) or not isinstance(
            self.max_facet_dim, (int, np.integer)
        ) or self.max_facet_dim < 1:
            raise ConfigError(f"max_facet_dim: expected an integer ≥ 1, got {self.max_facet_dim!r}")
        if not 0.0 <= self.max_safe_fraction < 1.0:
            raise ConfigError(
                f"max_safe_fraction: expected a value in [0, 1), got {self.max_safe_fraction}"
            )
        w = self.safe_weight
        if w != "balanced" and (isinstance(w, (str, bool)) or not (np.isfinite(w) and w > 0)):
            raise ConfigError(f"safe_weight: expected a finite value > 0 or 'balanced', got {w!r}")
        for name, low in (("min_hull_points", 1), ("max_depth", 0), ("kmeans_iterations", 0)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < low:
                raise ConfigError(f"{name}: expected an integer ≥ {low}, got {v!r}")
        if self.scale is not None:
            sc = np.asarray(self.scale, dtype=np.float64)
            if sc.ndim != 1 or not np.all(np.isfinite(sc)) or np.any(sc <= 0):
                raise ConfigError(
                    f"scale: expected a tuple of positive lengths, got {self.scale!r}; "
                    "hint: tuple(robot.upper - robot.lower)"
                )
        if not (np.isfinite(self.rtol) and 0 <= self.rtol < 1e-3):
            raise ConfigError(f"rtol: expected a value in [0, 1e-3), got {self.rtol}")


@dataclass(frozen=True, eq=False)
class ObstacleStats:
    """What :func:`make_obstacles` did (immutable).

    Attributes
    ----------
    cluster_labels : ndarray of shape (c,), int64
        Labels of the input clusters, ascending.
    initial_safe_fraction : ndarray of shape (c,)
        Safe fraction of each cluster's whole hull before any split (NaN for clusters smaller
        than ``min_hull_points``).
    final_max_safe_fraction : ndarray of shape (c,)
        Largest safe fraction among the final hulls of each cluster (NaN if it has none).
    hull_safe_fraction : ndarray of shape (h,)
        Safe fraction of each final hull, in the order of ``ObstacleSet.hulls``.
    n_splits : int
        Number of 2-way splits performed.
    n_noise_points : int
        Noise points (label −1), kept as point obstacles.
    n_demoted_points : int
        Cluster points kept as point obstacles (part too small, unsplittable, or depth limit).
    n_safe : int
        Number of safe samples given.
    safe_weight : float
        The weight ``w`` used (resolved when ``"balanced"``).
    n_safe_swallowed_initial : int
        Safe samples inside at least one cluster's whole hull (before splitting). In vertex
        form the test of a hull that must be split stops once the split is certain: then this
        counts the samples not proven outside (an upper bound) and ``initial_safe_fraction`` is
        a lower bound (still above ``max_safe_fraction``).
    n_safe_swallowed : int
        Safe samples inside at least one final hull.
    elapsed_s : float
        Wall time, seconds.
    """

    cluster_labels: IntArray
    initial_safe_fraction: FloatArray
    final_max_safe_fraction: FloatArray
    hull_safe_fraction: FloatArray
    n_splits: int
    n_noise_points: int
    n_demoted_points: int
    n_safe: int
    safe_weight: float
    n_safe_swallowed_initial: int
    n_safe_swallowed: int
    elapsed_s: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "cluster_labels", _ro(self.cluster_labels, np.int64))
        for name in ("initial_safe_fraction", "final_max_safe_fraction", "hull_safe_fraction"):
            object.__setattr__(self, name, _ro(getattr(self, name)))


@dataclass(frozen=True, eq=False)
class ObstacleSet:
    """Convex and point obstacles in configuration space (immutable).

    Attributes
    ----------
    hulls : tuple of ConvexObstacle
    points : ndarray of shape (p, d)
        Point obstacles: noise points and demoted cluster points.
    point_indices : ndarray of shape (p,), int64
        Their indices into the points given to :func:`make_obstacles`.
    options : ObstacleOptions
    stats : ObstacleStats
    safe_inside : ndarray of shape (m,), bool, or None
        Per safe sample given to :func:`make_obstacles`: inside some hull (within its
        ``atol``), i.e. ``contains(safe_points)`` without testing again.

    Raises
    ------
    InputError
        Inconsistent dimensions.
    """

    hulls: tuple[ConvexObstacle, ...]
    points: FloatArray
    point_indices: IntArray
    options: ObstacleOptions
    stats: ObstacleStats
    safe_inside: BoolArray | None = None

    def __post_init__(self) -> None:
        if self.safe_inside is not None:
            object.__setattr__(self, "safe_inside", _ro(self.safe_inside, np.bool_))
        pts = np.asarray(self.points, dtype=np.float64)
        if pts.ndim != 2 or self.point_indices.shape != (pts.shape[0],):
            raise InputError(
                f"ObstacleSet: points must be (p, d) with p indices, got {pts.shape}, "
                f"{self.point_indices.shape}"
            )
        if any(h.n_dim != pts.shape[1] for h in self.hulls):
            raise InputError("ObstacleSet: hulls and points must share the dimension d")
        object.__setattr__(self, "hulls", tuple(self.hulls))
        object.__setattr__(self, "points", _ro(pts))
        object.__setattr__(self, "point_indices", _ro(self.point_indices, np.int64))

    @property
    def n_dim(self) -> int:
        """Dimension d."""
        return int(self.points.shape[1])

    @property
    def n_hulls(self) -> int:
        """Number of convex obstacles."""
        return len(self.hulls)

    @property
    def n_points(self) -> int:
        """Number of point obstacles."""
        return int(self.points.shape[0])

    @property
    def n_obstacles(self) -> int:
        """Hulls plus point obstacles."""
        return self.n_hulls + self.n_points

    def contains(self, x: ArrayLike) -> BoolArray:
        """Flags, shape ``(k,)``: inside some hull (within its ``atol``) or equal to a point
        obstacle, for ``x`` of shape ``(k, d)``.

        Raises
        ------
        InputError
            Wrong trailing dimension.
        """
        pts = _query_points(x, self.n_dim)
        out = np.zeros(pts.shape[0], dtype=bool)
        for h in self.hulls:
            out |= h.contains(pts)
        if self.n_points:
            from scipy.spatial import cKDTree

            dist, _ = cKDTree(self.points).query(pts, k=1, workers=1)
            out |= dist == 0.0
        return out

    def vertex_points(self) -> FloatArray:
        """All hull vertices and point obstacles stacked, shape ``(V, d)``.

        Note: a region that excludes these points need not exclude the hulls' interiors; use it
        where obstacles are convex hulls of vertex sets (e.g. Drake ``VPolytope``).
        """
        parts = [h.vertices for h in self.hulls] + [self.points]
        return np.vstack(parts)


# --------------------------------------------------------------------------------------------
# Hull construction
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Hull:
    vertex_idx: IntArray
    A: FloatArray
    b: FloatArray
    A_eq: FloatArray
    b_eq: FloatArray
    atol: float
    lo: FloatArray
    hi: FloatArray


#: scipy.spatial's names this module uses, loaded when hulls are first built (not on import:
#: loading a map imports this module for its options).
_SCIPY_SPATIAL = ("ConvexHull", "QhullError")


def __getattr__(name: str) -> Any:
    if name in _SCIPY_SPATIAL:
        import scipy.spatial

        value = getattr(scipy.spatial, name)
        globals()[name] = value  # later lookups (and monkeypatching) see a plain global
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _spatial(name: str) -> Any:
    """``ConvexHull`` / ``QhullError``: the module global if set (first use loads it)."""
    value = globals().get(name)
    return __getattr__(name) if value is None else value


def _qhull(u: FloatArray) -> tuple[Any, bool]:
    """qhull of ``u``; retried with joggle ('QJ') on precision errors. Returns (hull, joggled)."""
    ConvexHull, QhullError = _spatial("ConvexHull"), _spatial("QhullError")

    try:
        return ConvexHull(u), False
    except QhullError:
        try:
            return ConvexHull(u, qhull_options="QJ"), True
        except QhullError as exc:  # pragma: no cover - qhull gives up even with joggle
            raise SolverError(f"qhull failed on a cluster of {u.shape[0]} points: {exc}") from exc


def _boundary_points(hull: Any) -> IntArray:
    """Vertices plus the points qhull reports coplanar with a facet ('Qc')."""
    cop = np.asarray(hull.coplanar, dtype=np.int64).reshape(-1, 3)[:, 0]
    return np.union1d(np.asarray(hull.vertices, dtype=np.int64), cop)


def _hull(P: FloatArray, rtol: float) -> _Hull:
    """Facets, affine hull and vertices of the points ``P`` (n, d); see the module docstring."""
    n, d = P.shape
    lo, hi = P.min(axis=0), P.max(axis=0)
    extent = float(np.max(hi - lo))
    atol = rtol * max(extent, float(np.max(np.abs(P))), 1.0)
    c = P.mean(axis=0)
    X = P - c
    _, S, Vt = np.linalg.svd(X, full_matrices=False)  # thin: never an (n, n) matrix
    if Vt.shape[0] < d:  # fewer points than dimensions: complete the orthonormal basis
        Q, _ = np.linalg.qr(Vt.T, mode="complete")
        Vt = np.vstack([Vt, Q[:, Vt.shape[0] :].T])
    r = int(np.count_nonzero(S > max(rtol * (S[0] if S.size else 0.0), atol)))
    if r < d:
        residual = np.abs(X @ Vt[r:].T)
        atol = max(atol, float(residual.max()) * (1 + 1e-9) if residual.size else atol)
    if r == d:
        hull, joggled = _qhull(P)
        A = hull.equations[:, :d]
        b = -hull.equations[:, d]
        verts = _boundary_points(hull)
        A_eq = np.zeros((0, d))
    else:
        B = Vt[:r].T  # (d, r) orthonormal basis of the affine hull's directions
        A_eq = Vt[r:]
        joggled = False
        if r == 0:
            a = np.zeros((0, 0))
            beta = np.zeros(0)
            verts = np.array([0], dtype=np.int64)
        else:
            U = X @ B
            if r == 1:
                u = U[:, 0]
                a = np.array([[1.0], [-1.0]])
                beta = np.array([u.max(), -u.min()])
                verts = np.unique(np.array([np.argmin(u), np.argmax(u)], dtype=np.int64))
            else:
                hull, joggled = _qhull(U)
                a = hull.equations[:, :r]
                beta = -hull.equations[:, r]
                verts = _boundary_points(hull)
        A = a @ B.T if r else np.zeros((0, d))
        b = beta + A @ c
    b_eq = A_eq @ c
    if A.shape[0]:
        # Drop duplicate facets (qhull triangulates non-simplicial facets), keep unit normals.
        A = A / np.linalg.norm(A, axis=1, keepdims=True)
        _, keep = np.unique(
            np.round(np.c_[A, b / max(extent, 1e-300)], 10), axis=0, return_index=True
        )
        keep = np.sort(keep)
        A, b = A[keep], b[keep]
    if A.shape[0] and joggled:
        # qhull's facets bound the joggled input only: widen each facet to contain every member
        # point exactly, and keep the points near the boundary as vertices too.
        viol = np.full(A.shape[0], -np.inf)
        step = max(1, _CHUNK_ENTRIES // A.shape[0])
        for s in range(0, n, step):
            viol = np.maximum(viol, np.max(P[s : s + step] @ A.T - b, axis=0))
        b = b + np.maximum(viol, 0.0)
        near = np.flatnonzero(_max_violation(P, A, b) >= -atol)
        verts = np.union1d(verts, near.astype(np.int64))
    return _Hull(verts, A, b, A_eq, b_eq, atol, lo, hi)


#: Facets per block in the point-in-hull test; points outside a block's facets are dropped early.
_FACET_BLOCK = 64


def _inside(safe: FloatArray, h: _Hull, candidates: IntArray | None = None) -> IntArray:
    """Indices of the rows of ``safe`` inside the hull ``h`` (within ``h.atol``).

    Only ``candidates`` (default: all rows) are tested: a bounding-box prefilter, then the facets
    in blocks of :data:`_FACET_BLOCK`, dropping points as soon as they violate one.
    """
    cand = np.arange(safe.shape[0], dtype=np.int64) if candidates is None else candidates
    if cand.size == 0:
        return cand
    x = safe[cand]
    box = np.all((x >= h.lo - h.atol) & (x <= h.hi + h.atol), axis=1)
    cand, x = cand[box], x[box]
    if h.A_eq.shape[0] and cand.size:
        on = np.all(np.abs(x @ h.A_eq.T - h.b_eq) <= h.atol, axis=1)
        cand, x = cand[on], x[on]
    if cand.size <= _ROW_BLOCK:
        return cand[_inside_facets(x, h)]
    # many points: blocks of rows, so each (rows × facets) product stays in cache; a point's
    # test is the same comparison whichever block it is in
    keep = [cand[s : s + _ROW_BLOCK][_inside_facets(x[s : s + _ROW_BLOCK], h)]
            for s in range(0, cand.size, _ROW_BLOCK)]
    return np.concatenate(keep)


#: Points per block of the point-in-hull test (a block's products fit in a core's cache).
_ROW_BLOCK = 2048


def _inside_facets(x: FloatArray, h: _Hull) -> IntArray:
    """Positions of the rows of ``x`` within ``h.atol`` of every facet of ``h``: the facets in
    blocks of :data:`_FACET_BLOCK`, dropping rows as soon as they violate one."""
    pos = np.arange(x.shape[0], dtype=np.int64)
    for s in range(0, h.A.shape[0], _FACET_BLOCK):
        if pos.size == 0:
            break
        A, b = h.A[s : s + _FACET_BLOCK], h.b[s : s + _FACET_BLOCK]
        ok = _max_violation(x, A, b) <= h.atol
        if not ok.all():
            pos, x = pos[ok], x[ok]
    return pos


def _inside_vertices(X: FloatArray, V: FloatArray, atol: float,
                     candidates: IntArray | None = None,
                     stop_after: int | None = None) -> tuple[IntArray, int]:
    """Indices of the rows of ``X`` in ``conv(V)`` (within ``atol``), without facets.

    Only ``candidates`` (default: all rows) are tested. Three exact filters, cheapest first:

    1. the bounding box of ``V`` (``± atol``);
    2. the *radial* direction ``u = (x − c)/‖x − c‖`` from the vertex mean ``c``: ``x`` is
       outside when ``u·x − max_v u·v > atol`` (one matrix product for all candidates);
    3. for each remaining ``x``: the minimum-norm point ``z`` of ``conv(V − x)`` (Wolfe's QP,
       :func:`~tango_planner.regions.minnorm.min_norm_point`). ``x`` is outside iff ``z ≠ 0``;
       the proof kept is ``min_v ẑ·(v − x) > atol`` (``ẑ = z/‖z‖``), and every other pending
       candidate that the same plane ``ẑ`` separates by more than ``atol`` is decided with it.

    A point is reported inside unless one of these planes separates it from ``conv(V)`` by
    more than ``atol`` (conservative within the tolerance band).

    Returns the indices reported inside and the number of them *proven* inside. With
    ``stop_after`` the QP loop stops once more than that many points are proven inside; the
    returned indices are then a superset of the inside points (those not yet proven outside).
    """
    cand = np.arange(X.shape[0], dtype=np.int64) if candidates is None else candidates
    if cand.size == 0 or V.shape[0] == 0:
        return cand[:0], 0
    lo, hi = V.min(axis=0), V.max(axis=0)
    x = X[cand]
    box = np.all((x >= lo - atol) & (x <= hi + atol), axis=1)
    cand, x = cand[box], x[box]
    if cand.size == 0:
        return cand, 0
    c = V.mean(axis=0)
    U = x - c
    nrm = np.linalg.norm(U, axis=1)
    radial_out = np.zeros(cand.size, dtype=bool)
    far = nrm > atol
    if np.any(far):
        fi = np.flatnonzero(far)
        Ud = U[fi] / nrm[fi, None]
        step = max(1, _CHUNK_ENTRIES // V.shape[0])
        Vc = V - c
        for s0 in range(0, fi.size, step):
            blk = fi[s0 : s0 + step]
            support = np.max(Ud[s0 : s0 + step] @ Vc.T, axis=1)
            radial_out[blk] = nrm[blk] - support > atol
    cand, x = cand[~radial_out], x[~radial_out]
    inside = np.ones(cand.size, dtype=bool)
    pending = np.ones(cand.size, dtype=bool)
    d = V.shape[1]
    n_in = 0
    for i in range(cand.size):
        if stop_after is not None and n_in > stop_after:
            break
        if not pending[i]:
            continue
        pending[i] = False
        z, lam = min_norm_point(V - x[i])
        zn = float(np.linalg.norm(z))
        if zn > atol:
            zh = z / zn
            level = float(np.min(V @ zh))
        if zn <= atol or level - float(x[i] @ zh) <= atol:
            # inside (or within the tolerance band: counted as inside)
            n_in += 1 + _share_simplex(V, lam, x, pending, d)
            continue
        inside[i] = False
        rest = np.flatnonzero(pending)
        if rest.size:
            sep = level - x[rest] @ zh > atol
            inside[rest[sep]] = False
            pending[rest[sep]] = False
    return cand[inside], n_in


def _reduce_vertices(P: FloatArray) -> IntArray:
    """Indices of a subset of the rows of ``P`` with the same convex hull, without facets.

    ``S``: the maximisers of ``u·x`` over the radial directions ``u = p_i − c`` of all points and
    the ± coordinate axes (each maximiser is a vertex of ``conv(P)``); a point proven inside
    ``conv(S)`` (tolerance 0, :func:`_inside_vertices`) is dropped, all others are kept, so
    ``conv(kept) = conv(P)`` up to round-off.
    """
    n, d = P.shape
    if n <= d + 1:
        return np.arange(n, dtype=np.int64)
    c = P.mean(axis=0)
    X = P - c
    dirs = np.vstack([X, np.eye(d), -np.eye(d)])
    step = max(1, _CHUNK_ENTRIES // n)
    S = np.unique(np.concatenate([np.argmax(dirs[s : s + step] @ X.T, axis=1)
                                  for s in range(0, dirs.shape[0], step)])).astype(np.int64)
    rest = np.setdiff1d(np.arange(n, dtype=np.int64), S)
    inner, _ = _inside_vertices(P, P[S], 0.0, rest)
    return np.setdiff1d(np.arange(n, dtype=np.int64), inner)


def _share_simplex(V: FloatArray, lam: FloatArray, x: FloatArray, pending: BoolArray,
                   d: int) -> int:
    """Mark as decided (inside) the pending rows of ``x`` inside the simplex of the support of
    ``lam`` (barycentric coordinates ≥ 0 up to round-off), when that support has d + 1 points.

    A point with nonnegative barycentric coordinates is a convex combination of vertices of
    ``conv(V)``, hence inside: exact, no tolerance needed beyond round-off (−1e-12).
    Returns the number of rows decided.
    """
    S = np.flatnonzero(lam > 0)
    rest = np.flatnonzero(pending)
    if S.size != d + 1 or rest.size == 0:
        return 0
    T = np.vstack([V[S].T, np.ones((1, d + 1))])  # (d+1, d+1)
    if not np.isfinite(c := np.linalg.cond(T)) or c > 1e10:
        return 0  # ill-conditioned simplex: decide the points one by one
    B = np.linalg.inv(T) @ np.vstack([x[rest].T, np.ones((1, rest.size))])
    good = np.all(B >= -1e-12, axis=0)
    pending[rest[good]] = False
    return int(np.count_nonzero(good))


def in_vertex_hull(vertices: ArrayLike, x: ArrayLike, tol: float = 0.0) -> BoolArray:
    """Flags ``x ∈ conv(vertices)`` (within ``tol``) without enumerating facets.

    Exact up to round-off in any dimension: bounding box, radial separation and the
    minimum-norm-point QP (Wolfe), see the module's vertex-form notes.

    Parameters
    ----------
    vertices : ndarray of shape (v, d)
    x : ndarray of shape (k, d) or (d,)
    tol : float
        Absolute tolerance (≥ 0): points within ``tol`` of the hull may count as inside.

    Returns
    -------
    ndarray of shape (k,), bool

    Raises
    ------
    InputError
        Shapes that do not match, no vertices, non-finite values or a negative ``tol``.
    """
    V = np.asarray(vertices, dtype=np.float64)
    pts = np.atleast_2d(np.asarray(x, dtype=np.float64))
    if V.ndim != 2 or V.shape[0] < 1 or pts.ndim != 2 or pts.shape[1] != V.shape[1]:
        raise InputError(f"in_vertex_hull: expected vertices (v, d), v ≥ 1, and points (k, d); "
                         f"got {V.shape} and {pts.shape}")
    if not (np.all(np.isfinite(V)) and np.all(np.isfinite(pts))):
        raise InputError("in_vertex_hull: expected finite values")
    if not (np.isfinite(tol) and tol >= 0):
        raise InputError(f"in_vertex_hull: tol must be finite and ≥ 0, got {tol}")
    out = np.zeros(pts.shape[0], dtype=bool)
    out[_inside_vertices(pts, V, float(tol))[0]] = True
    return out


def _split(Y: FloatArray, iterations: int) -> BoolArray | None:
    """Two-way split of ``Y`` (n, d): principal-axis median cut refined by Lloyd iterations.

    Returns the mask of the first part, or None when no split into two nonempty parts exists.
    """
    X = Y - Y.mean(axis=0)
    _, _, Vt = np.linalg.svd(X, full_matrices=False)
    t = X @ Vt[0]
    first = t <= np.median(t)
    if first.all() or not first.any():
        first = t < t.max()
        if not first.any():
            return None
    for _ in range(iterations):
        c0 = Y[first].mean(axis=0)
        c1 = Y[~first].mean(axis=0)
        new = np.sum((Y - c0) ** 2, axis=1) <= np.sum((Y - c1) ** 2, axis=1)
        if new.all() or not new.any() or np.array_equal(new, first):
            break
        first = new
    return first


#: Member points per swallowing-test task (parts of one level are grouped up to about this many).
_TASK_POINTS = 1000


@dataclass(frozen=True)
class _Node:
    """One part of a cluster to hull and test: ``path`` is its position in the split tree
    (0 = first part, 1 = second), so sorting leaves by ``(cluster, path)`` is the depth-first
    order of the serial recursion."""

    ci: int
    cluster: int
    path: tuple[int, ...]
    idx: IntArray
    cand: IntArray | None


@dataclass(frozen=True)
class _Outcome:
    """What testing one part gave (computed in a worker)."""

    kind: Literal["demote", "keep", "split"]
    frac: float = float("nan")
    inside: IntArray | None = None
    hull: ConvexObstacle | None = None
    first: BoolArray | None = None  # split: mask of the first part


def _test_part(P: FloatArray, Y: FloatArray, safe: FloatArray, w: float, opts: ObstacleOptions,
               node: _Node) -> _Outcome:
    """Hull one part and decide: keep it, split it in two, or demote it to points."""
    idx = node.idx
    if idx.size < opts.min_hull_points:
        return _Outcome("demote")
    d = P.shape[1]
    if opts.form == "vertices" or (opts.form == "auto" and d > opts.max_facet_dim):
        PP = P[idx]
        vatol = opts.rtol * max(float(np.max(PP.max(axis=0) - PP.min(axis=0))),
                                float(np.max(np.abs(PP))), 1.0)
        # stop proving points inside once the count forces a split: then `inside` is a
        # superset (not proven outside) and only bounds the parts' candidates
        limit = opts.max_safe_fraction * idx.size / (w * (1 - opts.max_safe_fraction))
        inside, n_proven = _inside_vertices(safe, PP, vatol, node.cand, int(limit))
        n_in = n_proven if n_proven > limit else int(inside.size)
        frac = w * n_in / (w * n_in + idx.size)
        if frac <= opts.max_safe_fraction:
            empty = np.zeros((0, d))
            verts = PP[_reduce_vertices(PP)] if opts.reduce_to_vertices else PP
            hull = ConvexObstacle(vertices=verts, A=empty, b=np.zeros(0), A_eq=empty,
                                  b_eq=np.zeros(0), member_indices=idx, cluster=node.cluster,
                                  safe_fraction=float(frac), n_safe_inside=n_in, atol=vatol,
                                  form="vertices")
            return _Outcome("keep", frac, inside, hull)
        return _split_or_demote(Y, opts, node, frac, inside)
    h = _hull(P[idx], opts.rtol)
    inside = _inside(safe, h, node.cand)
    n_in = int(inside.size)
    frac = w * n_in / (w * n_in + idx.size)
    if frac <= opts.max_safe_fraction:
        verts = P[idx[h.vertex_idx]] if opts.reduce_to_vertices else P[idx]
        hull = ConvexObstacle(vertices=verts, A=h.A, b=h.b, A_eq=h.A_eq, b_eq=h.b_eq,
                              member_indices=idx, cluster=node.cluster,
                              safe_fraction=float(frac), n_safe_inside=n_in, atol=h.atol)
        return _Outcome("keep", frac, inside, hull)
    return _split_or_demote(Y, opts, node, frac, inside)


def _split_or_demote(Y: FloatArray, opts: ObstacleOptions, node: _Node, frac: float,
                     inside: IntArray) -> _Outcome:
    depth = len(node.path)
    mask = _split(Y[node.idx], opts.kmeans_iterations) if depth < opts.max_depth else None
    if mask is None:
        return _Outcome("demote", frac, inside)
    return _Outcome("split", frac, inside, first=mask)


def _swallow_task(shared: SharedPayload, nodes: list[_Node]) -> list[_Outcome]:
    P, Y, safe, w, opts = shared.payload
    return [_test_part(P, Y, safe, w, opts, n) for n in nodes]


def _run_level(shared: SharedPayload, nodes: list[_Node],
               executor: Executor | None) -> list[_Outcome]:
    """Test all parts of one level; tasks of about ``_TASK_POINTS`` points, fixed by the data."""
    groups = group_by_size(nodes, [int(node.idx.size) for node in nodes], _TASK_POINTS)
    if executor is None or len(groups) <= 1:
        outs = [_swallow_task(shared, g) for g in groups]
    else:
        outs = list(map_tasks(executor, _swallow_task, [shared] * len(groups), groups))
    return [o for part in outs for o in part]


# --------------------------------------------------------------------------------------------
# Stage function
# --------------------------------------------------------------------------------------------
def _as_points(name: str, a: ArrayLike, d: int | None) -> FloatArray:
    try:
        arr = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name}: expected a numeric array of shape (n, d): {exc}") from exc
    if arr.ndim != 2 or (d is not None and arr.shape[1] != d) or arr.shape[1] < 1:
        want = f"(n, {d})" if d is not None else "(n, d)"
        raise InputError(f"{name}: expected shape {want}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name}: expected finite values, got NaN or inf")
    return arr


def _check_labels(labels: ArrayLike, n: int) -> IntArray:
    """Cluster labels as int64, shape ``(n,)``, each ``≥ −1`` (−1: noise).

    Raises
    ------
    InputError
        Wrong shape, non-integer values or labels below −1.
    """
    lab = np.asarray(labels)
    if lab.shape != (n,):
        raise InputError(f"labels: expected shape ({n},), got {lab.shape}")
    if lab.size and not np.issubdtype(lab.dtype, np.integer):
        if not np.all(np.isfinite(lab)) or not np.all(lab == np.round(lab)):
            raise InputError("labels: expected integer cluster labels (−1 for noise)")
    lab = lab.astype(np.int64)
    if lab.size and lab.min() < -1:
        raise InputError(f"labels: expected labels ≥ −1, got {lab.min()}")
    return lab


def _scaled_points(P: FloatArray, opts: ObstacleOptions) -> FloatArray:
    """``P / scale`` (``scale`` of :class:`ObstacleOptions`, 1 when unset): the coordinates the
    splits are computed in.

    Raises
    ------
    ConfigError
        ``opts.scale`` not of length ``d``.
    """
    d = P.shape[1]
    scale = np.ones(d)
    if opts.scale is not None:
        scale = np.asarray(opts.scale, dtype=np.float64)
        if scale.shape != (d,):
            raise ConfigError(f"ObstacleOptions.scale: expected {d} lengths, got {scale.shape[0]}")
    return P / scale


@dataclass
class _Split:
    """What the level-synchronous split recursion of :func:`make_obstacles` accumulates.

    Attributes
    ----------
    leaves : list of ((int, tuple of int), ConvexObstacle or ndarray of int64)
        Finished parts keyed by ``(cluster position, split path)``: a kept hull, or the indices
        of a part demoted to point obstacles.
    n_demoted, n_splits : int
        Points demoted to point obstacles; parts split in two.
    swallowed_initial, swallowed : ndarray of bool, shape (m,)
        Safe samples inside some cluster's first hull; inside some kept hull.
    initial, final_max : ndarray of shape (n_clusters,)
        Per cluster: safe fraction of its first hull; largest safe fraction of its kept hulls
        (NaN where none).
    """

    leaves: list[tuple[tuple[int, tuple[int, ...]], ConvexObstacle | IntArray]]
    n_demoted: int
    n_splits: int
    swallowed_initial: BoolArray
    swallowed: BoolArray
    initial: FloatArray
    final_max: FloatArray

    @classmethod
    def empty(cls, n_safe: int, n_clusters: int) -> _Split:
        """Nothing decided yet for ``n_clusters`` clusters and ``n_safe`` safe samples."""
        return cls([], 0, 0, np.zeros(n_safe, dtype=bool), np.zeros(n_safe, dtype=bool),
                   np.full(n_clusters, np.nan), np.full(n_clusters, np.nan))

    @property
    def n_hulls(self) -> int:
        """Hulls kept so far."""
        return sum(1 for _, v in self.leaves if isinstance(v, ConvexObstacle))

    def absorb(self, node: _Node, out: _Outcome) -> list[_Node]:
        """File the outcome of one tested part; return its two halves when it was split."""
        key = (node.ci, node.path)
        if not node.path and out.inside is not None:
            self.initial[node.ci] = out.frac
            self.swallowed_initial[out.inside] = True
        if out.kind == "keep":
            assert out.hull is not None and out.inside is not None
            self.leaves.append((key, out.hull))
            self.swallowed[out.inside] = True
            fm = self.final_max[node.ci]
            self.final_max[node.ci] = out.frac if np.isnan(fm) else max(fm, out.frac)
            return []
        if out.kind == "demote":
            self.leaves.append((key, node.idx))
            self.n_demoted += int(node.idx.size)
            return []
        assert out.first is not None
        self.n_splits += 1
        return [_Node(node.ci, node.cluster, (*node.path, 0), node.idx[out.first], out.inside),
                _Node(node.ci, node.cluster, (*node.path, 1), node.idx[~out.first], out.inside)]

    def sorted_leaves(self, lab: IntArray) -> tuple[list[ConvexObstacle], IntArray, int]:
        """The leaves in the serial depth-first order.

        Returns
        -------
        hulls : list of ConvexObstacle
        point_idx : ndarray of int64
            Indices of the point obstacles: the noise points, then the demoted parts.
        n_noise : int
        """
        self.leaves.sort(key=lambda kv: kv[0])
        hulls = [v for _, v in self.leaves if isinstance(v, ConvexObstacle)]
        point_idx: list[IntArray] = [np.flatnonzero(lab == -1).astype(np.int64)]
        n_noise = int(point_idx[0].size)
        point_idx += [v for _, v in self.leaves if not isinstance(v, ConvexObstacle)]
        pidx = np.concatenate(point_idx) if point_idx else np.zeros(0, dtype=np.int64)
        return hulls, pidx, n_noise


def _split_clusters(shared: SharedPayload, lab: IntArray, clusters: IntArray, n_safe: int,
                    executor: Executor | None,
                    on_level: Callable[[int, int, int], None] | None) -> _Split:
    """Hull every cluster and split the parts that swallow too much, level by level.

    Every part of one level is tested in parallel (parts are independent: ``conv(part) ⊆
    conv(parent)``, so a part only tests the safe samples inside its parent's hull); the
    leaves are keyed so that sorting them gives the serial depth-first order, so the result is
    the same for any executor.
    """
    split = _Split.empty(n_safe, clusters.size)
    level = [_Node(ci, int(c), (), np.flatnonzero(lab == c).astype(np.int64), None)
             for ci, c in enumerate(clusters)]
    depth = 0
    while level:
        nxt: list[_Node] = []
        for node, out in zip(level, _run_level(shared, level, executor), strict=True):
            nxt += split.absorb(node, out)
        depth += 1
        if on_level is not None:
            on_level(depth, len(level), split.n_hulls)
        level = nxt
    return split


def make_obstacles(
    points: ArrayLike,
    labels: ArrayLike,
    safe_points: ArrayLike,
    options: ObstacleOptions | None = None,
    *,
    executor: Executor | None = None,
    on_level: Callable[[int, int, int], None] | None = None,
) -> ObstacleSet:
    """Convex obstacles from clustered obstacle points, split where hulls swallow safe samples.

    Parameters
    ----------
    points : ndarray of shape (n, d)
        Obstacle configurations.
    labels : ndarray of shape (n,), int
        Cluster label per point (``-1`` for noise), e.g. ``ClusterResult.labels``.
    safe_points : ndarray of shape (m, d)
        Safe samples (m may be 0); used only to measure and limit what the hulls swallow.
    options : ObstacleOptions, optional
        Defaults to ``ObstacleOptions()``.
    executor : concurrent.futures.Executor, optional
        Runs the per-cluster hull and swallowing tests (groups of clusters of about
        ``_TASK_POINTS`` points per task); default inline. The result does not depend on it.
    on_level : callable, optional
        Called after each level of the split recursion with the level (1-based), the parts it
        tested and the hulls kept so far (progress; it cannot change the result).

    Returns
    -------
    ObstacleSet
        Hulls with ``safe_fraction ≤ max_safe_fraction`` and point obstacles; together they
        cover every input point (module docstring). Deterministic (no randomness).

    Raises
    ------
    InputError
        Wrong shapes, non-finite values, non-integer labels or labels below −1.
    ConfigError
        ``options.scale`` of the wrong length.
    SolverError
        qhull fails even with joggle.
    """
    t0 = time.perf_counter()
    opts = options if options is not None else ObstacleOptions()
    P = _as_points("points", points, None)
    n, d = P.shape
    lab = _check_labels(labels, n)
    safe = _as_points("safe_points", safe_points, d) if np.size(safe_points) else np.zeros((0, d))
    Y = _scaled_points(P, opts)
    if opts.safe_weight == "balanced":
        w = n / safe.shape[0] if safe.shape[0] else 1.0
    else:
        w = float(opts.safe_weight)
    clusters = np.unique(lab[lab >= 0])
    split = _split_clusters(SharedPayload((P, Y, safe, w, opts)), lab, clusters,
                            safe.shape[0], executor, on_level)
    hulls, pidx, n_noise = split.sorted_leaves(lab)
    stats = ObstacleStats(
        cluster_labels=clusters,
        initial_safe_fraction=split.initial,
        final_max_safe_fraction=split.final_max,
        hull_safe_fraction=np.array([h.safe_fraction for h in hulls]),
        n_splits=split.n_splits,
        n_noise_points=n_noise,
        n_demoted_points=split.n_demoted,
        n_safe=int(safe.shape[0]),
        safe_weight=w,
        n_safe_swallowed_initial=int(np.count_nonzero(split.swallowed_initial)),
        n_safe_swallowed=int(np.count_nonzero(split.swallowed)),
        elapsed_s=time.perf_counter() - t0,
    )
    return ObstacleSet(
        hulls=tuple(hulls), points=P[pidx], point_indices=pidx, options=opts, stats=stats,
        safe_inside=split.swallowed,
    )
