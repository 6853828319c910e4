"""RNN-DBSCAN: density clustering from reverse-nearest-neighbour counts (Bryant & Kim 2017).

Notation (all distances Euclidean, after the optional per-axis scaling ``x ↦ x / scale``):

* ``N_k(x)``: the ``k`` nearest neighbours of ``x``, excluding ``x`` itself.
* ``R_k(x) = {y | x ∈ N_k(y)}``: the reverse ``k`` nearest neighbours; ``|R_k(x)|`` is the
  in-degree of ``x`` in the directed k-NN graph and serves as the density estimate.
* ``x`` is a **core** point when ``|R_k(x)| ≥ k``.
* ``neighbourhood(x) = N_k(x) ∪ {y ∈ R_k(x) | y core}``.
* ``den(C) = max{dist(x, y) | x, y ∈ C core, y ∈ N_k(x)}``: the density of cluster ``C``
  (0 for a cluster whose single core point has no core neighbour).

The published algorithm is a DBSCAN-like queue expansion: starting at each unassigned core point
(in index order) it labels the neighbourhood, expands every core point it reaches, and finally
assigns each remaining noise point ``x`` to the cluster of its nearest core neighbour
``n ∈ N_k(x)`` with ``dist(x, n) ≤ den(cluster(n))``; points without one stay noise.

This module computes the same labels with array operations (the paper's graph interpretation):

1. one :meth:`scipy.spatial.cKDTree.query` for all points (``workers=1``, deterministic order);
2. ``|R_k|`` by ``bincount`` over the k-NN index array;
3. clusters of core points = weakly connected components of the k-NN graph restricted to core
   points (:func:`scipy.sparse.csgraph.connected_components`), numbered in the order of their
   smallest point index — the order in which the sequential algorithm opens them;
4. a non-core point that is a k-neighbour of some core point (a *border* point) takes the smallest
   label among the clusters of those core points, which is the cluster that reaches it first in
   the sequential expansion;
5. the remaining points (noise) are assigned by the ``den(C)`` rule above (first minimum in
   ``N_k`` order, as the sequential loop with a strict ``<`` does).

Tie convention. A border point in the k-neighbourhood of core points of two clusters goes to the
cluster opened first. We treat the initial seeds of a cluster like every later reached point
(labelled only when unassigned or noise); transcriptions of the pseudo-code that label the initial
seeds unconditionally can move such a shared border point to a later cluster when it is a
k-neighbour of that cluster's first core point. Only border points shared by two clusters are
affected. ``tests/test_clustering.py`` checks equality with a sequential queue implementation.

Cost: the k-NN query is ``O(n log n)`` (k-d tree, low dimension); everything else is ``O(n k)``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, DTypeLike, NDArray

from tango_planner.errors import ConfigError, InputError

__all__ = [
    "NOISE",
    "ClusterOptions",
    "ClusterResult",
    "cluster",
    "k_nearest_neighbours",
    "rnn_dbscan",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]

#: Label of points that belong to no cluster.
NOISE = -1


def _ro(a: ArrayLike, dtype: DTypeLike) -> NDArray[Any]:
    arr: NDArray[Any] = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class ClusterResult:
    """Labels and by-products of one RNN-DBSCAN run (immutable).

    Attributes
    ----------
    labels : ndarray of shape (n,), int64
        Cluster label per point, ``0 … n_clusters − 1``; ``-1`` (:data:`NOISE`) for noise.
        Clusters are numbered in the order of their smallest core-point index.
    n_clusters : int
        Number of clusters.
    k : int
        Number of nearest neighbours used.
    core : ndarray of shape (n,), bool
        Core-point mask, ``reverse_counts ≥ k``.
    reverse_counts : ndarray of shape (n,), int64
        ``|R_k(x)|`` per point.
    densities : ndarray of shape (n_clusters,), float64
        ``den(C)`` per cluster, in scaled units.
    scale : ndarray of shape (d,) or None
        Per-axis divisor applied before clustering (None: unscaled).
    elapsed_s : float
        Wall time of the run (neighbour query included), seconds.

    Raises
    ------
    InputError
        Inconsistent shapes or labels outside ``[-1, n_clusters)``, or a core point labelled noise.
    """

    labels: IntArray
    n_clusters: int
    k: int
    core: BoolArray
    reverse_counts: IntArray
    densities: FloatArray
    scale: FloatArray | None = None
    elapsed_s: float = 0.0

    def __post_init__(self) -> None:
        labels = np.asarray(self.labels)
        n = labels.shape[0] if labels.ndim == 1 else -1
        core = np.asarray(self.core)
        counts = np.asarray(self.reverse_counts)
        dens = np.asarray(self.densities)
        if (
            labels.ndim != 1
            or core.shape != (n,)
            or counts.shape != (n,)
            or dens.shape != (self.n_clusters,)
        ):
            raise InputError(
                "ClusterResult: expected labels, core, reverse_counts of shape (n,) and densities "
                f"of shape (n_clusters,), got {labels.shape}, {core.shape}, {counts.shape}, "
                f"{dens.shape} with n_clusters={self.n_clusters}"
            )
        if n and (labels.min() < NOISE or labels.max() >= self.n_clusters):
            raise InputError(
                f"ClusterResult: labels must lie in [-1, {self.n_clusters}), got "
                f"[{labels.min()}, {labels.max()}]"
            )
        if np.any(core & (labels == NOISE)):
            raise InputError("ClusterResult: a core point is labelled noise")
        object.__setattr__(self, "labels", _ro(labels, np.int64))
        object.__setattr__(self, "core", _ro(core, np.bool_))
        object.__setattr__(self, "reverse_counts", _ro(counts, np.int64))
        object.__setattr__(self, "densities", _ro(dens, np.float64))
        if self.scale is not None:
            object.__setattr__(self, "scale", _ro(self.scale, np.float64))

    @property
    def n_points(self) -> int:
        """Number of clustered points n."""
        return int(self.labels.shape[0])

    @property
    def noise(self) -> BoolArray:
        """Noise mask, shape ``(n,)``."""
        return self.labels == NOISE

    @property
    def n_noise(self) -> int:
        """Number of noise points."""
        return int(np.count_nonzero(self.labels == NOISE))

    def cluster_sizes(self) -> IntArray:
        """Number of points per cluster, shape ``(n_clusters,)``."""
        return np.bincount(self.labels[self.labels >= 0], minlength=self.n_clusters).astype(
            np.int64
        )


ScaleOption = tuple[float, ...] | Literal["range"] | None


@dataclass(frozen=True)
class ClusterOptions:
    """Options of :func:`cluster`.

    Attributes
    ----------
    k : int
        Number of nearest neighbours (≥ 1, < number of points); a point is core when it is among
        the k nearest neighbours of at least k points. Default 20: on the varying-density test
        set of ``tests/test_clustering.py`` k = 10 fragments the curved band (ARI 0.51–0.77 over
        six seeds), k = 20–25 recovers it (ARI 0.81–0.999); the paper gives no value.
    scale : tuple of float, "range" or None
        Per-axis divisor applied before the neighbour search: a tuple of d positive lengths
        (e.g. the joint range ``upper − lower``, so every joint counts alike), ``"range"`` for the
        data's own per-axis extent (max − min; axes of zero extent are left unscaled), or None.
    """

    k: int = field(default=20, metadata={"help": "RNN-DBSCAN neighbour count k (≥ 1)"})
    scale: ScaleOption = field(default=None, metadata={
        "help": "per-axis divisor of the distances: a tuple, 'range' or None (the map build: "
                "the joint ranges)"})

    def __post_init__(self) -> None:
        _check_k(self.k)
        if self.scale is not None and self.scale != "range":
            if not isinstance(self.scale, tuple):
                raise ConfigError(
                    f"ClusterOptions.scale: expected a tuple of floats, 'range' or None, got "
                    f"{self.scale!r}; hint: pass tuple(robot.upper - robot.lower)"
                )
            _check_scale(np.asarray(self.scale, dtype=np.float64), None)


def _check_k(k: object) -> None:
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)):
        raise ConfigError(f"k: expected an integer ≥ 1, got {k!r}")
    if k < 1:
        raise ConfigError(f"k: expected an integer ≥ 1, got {k}; hint: k = 10 … 30 is typical")


def _check_scale(scale: FloatArray, d: int | None) -> FloatArray:
    if scale.ndim != 1 or (d is not None and scale.shape[0] != d):
        raise ConfigError(
            f"scale: expected shape ({d if d is not None else 'd'},), got {scale.shape}"
        )
    if not np.all(np.isfinite(scale)) or np.any(scale <= 0):
        raise ConfigError(f"scale: expected finite positive lengths, got {scale.tolist()}")
    return scale


def _check_points(points: ArrayLike, k: int | None = None) -> FloatArray:
    try:
        pts = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"points: expected a numeric array of shape (n, d): {exc}") from exc
    if pts.ndim != 2 or pts.shape[1] < 1:
        raise InputError(
            f"points: expected an array of shape (n, d), got shape {pts.shape}; "
            "hint: a single point must be passed as shape (1, d)"
        )
    if not np.all(np.isfinite(pts)):
        bad = int(np.count_nonzero(~np.all(np.isfinite(pts), axis=1)))
        raise InputError(f"points: expected finite values, got {bad} rows with NaN or inf")
    if k is not None and k >= pts.shape[0]:
        raise ConfigError(f"k: expected k < n = {pts.shape[0]} (number of points), got k = {k}")
    return pts


def k_nearest_neighbours(points: ArrayLike, k: int) -> tuple[IntArray, FloatArray]:
    """The directed k-NN graph: for every point its k nearest other points.

    One :meth:`scipy.spatial.cKDTree.query` with ``k + 1`` neighbours and ``workers=1``; the point
    itself is removed from its row (with more than ``k + 1`` exact duplicates the point may not be
    returned, then the farthest of the ``k + 1`` is dropped instead).

    Parameters
    ----------
    points : ndarray of shape (n, d)
    k : int
        1 ≤ k < n.

    Returns
    -------
    indices : ndarray of shape (n, k), int64
        Neighbour indices, by increasing distance.
    distances : ndarray of shape (n, k), float64

    Raises
    ------
    ConfigError
        ``k < 1`` or ``k ≥ n``.
    InputError
        ``points`` not of shape (n, d) or not finite.
    """
    _check_k(k)
    pts = _check_points(points, int(k))
    n = pts.shape[0]
    k = int(k)
    from scipy.spatial import cKDTree  # scipy loads when clustering runs, not on import

    dist, idx = cKDTree(pts).query(pts, k=k + 1, workers=1)
    idx = np.asarray(idx, dtype=np.int64).reshape(n, k + 1)
    dist = np.asarray(dist, dtype=np.float64).reshape(n, k + 1)
    drop = idx == np.arange(n, dtype=np.int64)[:, None]
    no_self = ~drop.any(axis=1)
    drop[no_self, -1] = True
    keep = ~drop
    return idx[keep].reshape(n, k), dist[keep].reshape(n, k)


def _labels_from_graph(
    indices: IntArray, distances: FloatArray, k: int
) -> tuple[IntArray, BoolArray, IntArray, FloatArray, int]:
    """RNN-DBSCAN labels from a k-NN graph (steps 2–5 of the module docstring)."""
    n = indices.shape[0]
    counts = np.bincount(indices.ravel(), minlength=n).astype(np.int64)
    core = counts >= k
    src = np.repeat(np.arange(n, dtype=np.int64), k)
    dst = indices.ravel()
    dd = distances.ravel()
    labels = np.full(n, NOISE, dtype=np.int64)

    core_ids = np.flatnonzero(core)
    n_core = core_ids.shape[0]
    if n_core == 0:
        return labels, core, counts, np.zeros(0), 0
    pos = np.full(n, -1, dtype=np.int64)
    pos[core_ids] = np.arange(n_core)
    cc = core[src] & core[dst]
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    graph = coo_matrix(
        (np.ones(np.count_nonzero(cc)), (pos[src[cc]], pos[dst[cc]])), shape=(n_core, n_core)
    ).tocsr()
    n_clusters, comp = connected_components(graph, directed=True, connection="weak")
    # Number components by their smallest core index (core_ids is sorted ascending).
    _, first = np.unique(comp, return_index=True)
    rank = np.empty(n_clusters, dtype=np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(n_clusters)
    labels[core_ids] = rank[comp]

    densities = np.zeros(n_clusters)
    np.maximum.at(densities, labels[src[cc]], dd[cc])

    # Border points: k-neighbours of core points; smallest reaching cluster wins.
    border_edge = core[src] & ~core[dst]
    border = np.full(n, np.iinfo(np.int64).max, dtype=np.int64)
    np.minimum.at(border, dst[border_edge], labels[src[border_edge]])
    reached = border < np.iinfo(np.int64).max
    labels[reached] = border[reached]

    # Remaining noise: nearest core k-neighbour within den(cluster).
    noise_ids = np.flatnonzero(labels == NOISE)
    if noise_ids.size:
        nbr = indices[noise_ids]
        ndist = distances[noise_ids]
        nbr_label = labels[nbr]
        ok = core[nbr]
        ok &= ndist <= densities[np.where(ok, nbr_label, 0)]
        masked = np.where(ok, ndist, np.inf)
        j = np.argmin(masked, axis=1)
        rows = np.arange(noise_ids.size)
        found = ok[rows, j]
        labels[noise_ids[found]] = nbr_label[rows, j][found]
    return labels, core, counts, densities, int(n_clusters)


def rnn_dbscan(points: ArrayLike, k: int, *, scale: ArrayLike | None = None) -> ClusterResult:
    """Cluster points with RNN-DBSCAN.

    Parameters
    ----------
    points : ndarray of shape (n, d)
        Finite points (e.g. obstacle configurations in joint space).
    k : int
        Number of nearest neighbours, ``1 ≤ k < n``. Larger k gives fewer, larger clusters and
        more noise in sparse areas.
    scale : ndarray of shape (d,), optional
        Positive per-axis divisor applied before the neighbour search (e.g. the joint ranges).

    Returns
    -------
    ClusterResult
        Labels (``-1`` for noise), core mask, reverse-neighbour counts and cluster densities.
        The result depends only on the points and their order (no randomness; exact-distance ties
        are broken by the k-d tree's deterministic order).

    Raises
    ------
    ConfigError
        ``k < 1``, ``k ≥ n``, or a non-positive / wrongly shaped ``scale``.
    InputError
        ``points`` not of shape (n, d), or containing NaN or inf.
    """
    t0 = time.perf_counter()
    _check_k(k)
    pts = _check_points(points, int(k))
    sc: FloatArray | None = None
    if scale is not None:
        sc = _check_scale(np.asarray(scale, dtype=np.float64), pts.shape[1])
        pts = pts / sc
    idx, dist = k_nearest_neighbours(pts, int(k))
    labels, core, counts, dens, n_clusters = _labels_from_graph(idx, dist, int(k))
    return ClusterResult(
        labels=labels,
        n_clusters=n_clusters,
        k=int(k),
        core=core,
        reverse_counts=counts,
        densities=dens,
        scale=sc,
        elapsed_s=time.perf_counter() - t0,
    )


def cluster(points: ArrayLike, options: ClusterOptions | None = None) -> ClusterResult:
    """Clustering stage: RNN-DBSCAN of obstacle points with :class:`ClusterOptions`.

    Parameters
    ----------
    points : ndarray of shape (n, d)
    options : ClusterOptions, optional
        Defaults to ``ClusterOptions()``.

    Returns
    -------
    ClusterResult

    Raises
    ------
    ConfigError
        Bad options, ``k ≥ n``, or a scale tuple whose length is not d.
    InputError
        ``points`` not of shape (n, d), or not finite.
    """
    opts = options if options is not None else ClusterOptions()
    pts = _check_points(points, opts.k)
    scale: FloatArray | None
    if opts.scale is None:
        scale = None
    elif opts.scale == "range":
        extent = pts.max(axis=0) - pts.min(axis=0)
        scale = np.where(extent > 0, extent, 1.0)
    else:
        scale = np.asarray(opts.scale, dtype=np.float64)
    return rnn_dbscan(pts, opts.k, scale=scale)
