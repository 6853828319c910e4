"""The one edge builder of the region graph: box pre-filter, then one Chebyshev LP per pair.

An undirected edge ``(i, j)`` joins two regions when their intersection ``P_i ∩ P_j`` contains a
ball of radius greater than ``min_radius`` (its Chebyshev radius, one LP). To avoid ``n²`` LPs,
pairs are first filtered by the overlap of the regions' exact axis-aligned bounding boxes (a
vectorised test): a ball of radius ``r`` in the intersection lies in both boxes, so boxes that
overlap by ``≤ 2·min_radius`` along some axis cannot hold a ball of radius ``> min_radius`` and the
filter loses no edge. Each edge stores the Chebyshev centre and radius of the intersection.

Both the map build (:func:`~tango_planner.graph.build.build_graph`) and the query-local edits of
:class:`~tango_planner.graph.region_graph.RegionGraph` (add, replace a region) use
:func:`edges_to`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from tango_planner.regions.polytope import Polytope, chebyshev_ball

__all__ = ["candidate_pairs", "edges_to"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def candidate_pairs(lower: FloatArray, upper: FloatArray, min_overlap: float = 0.0,
                    chunk: int = 512) -> IntArray:
    """Pairs ``(i, j)``, ``i < j``, whose boxes overlap by more than ``min_overlap`` on every axis.

    Parameters
    ----------
    lower, upper : ndarray of shape (n_boxes, n)
    min_overlap : float
        Required overlap length per axis (≥ 0).
    chunk : int
        Rows per vectorised block (bounds memory to ``chunk · n_boxes · n`` booleans).

    Returns
    -------
    ndarray of int64, shape (n_pairs, 2)
        Sorted lexicographically.
    """
    lo = np.asarray(lower, dtype=np.float64)
    hi = np.asarray(upper, dtype=np.float64)
    nb = lo.shape[0]
    out: list[IntArray] = []
    for s in range(0, nb, chunk):
        e = min(nb, s + chunk)
        ov = (np.minimum(hi[s:e, None, :], hi[None, :, :])
              - np.maximum(lo[s:e, None, :], lo[None, :, :]))
        ok = np.all(ov > min_overlap, axis=2)
        ii, jj = np.nonzero(ok)
        ii = ii + s
        keep = ii < jj
        out.append(np.stack([ii[keep], jj[keep]], axis=1).astype(np.int64))
    if not out:
        return np.empty((0, 2), dtype=np.int64)
    return np.concatenate(out)


def edges_to(k: int, polytopes: Sequence[Polytope], box_lower: FloatArray, box_upper: FloatArray,
             others: IntArray, min_radius: float) -> tuple[IntArray, FloatArray, FloatArray]:
    """Edges between region ``k`` and the regions ``others``.

    Parameters
    ----------
    k : int
        The region whose edges are computed.
    polytopes : sequence of Polytope
        All regions (indexed by ``k`` and ``others``).
    box_lower, box_upper : ndarray of shape (n_regions, n_dim)
        Exact bounding boxes of ``polytopes``.
    others : ndarray of int64
        Candidate neighbours (``k`` itself is skipped), in the order the edges are returned.
    min_radius : float
        Minimum Chebyshev radius (rad, ≥ 0) of ``P_k ∩ P_j`` for an edge.

    Returns
    -------
    neighbours : ndarray of int64, shape (m,)
        The ``j`` of ``others`` (same order) with an edge to ``k``.
    centers : ndarray of shape (m, n_dim)
        Chebyshev centre of ``P_k ∩ P_j`` (inequalities of ``P_k`` stacked first).
    radii : ndarray of shape (m,)
        Its Chebyshev radius (> ``min_radius``).

    Raises
    ------
    SolverError
        A Chebyshev LP failed.
    """
    Pk = polytopes[k]
    dim = Pk.n_dim
    js = np.asarray(others, dtype=np.int64).reshape(-1)
    js = js[js != k]
    if js.size:
        ov = (np.minimum(box_upper[js], box_upper[k]) - np.maximum(box_lower[js], box_lower[k]))
        js = js[np.all(ov > 2.0 * min_radius, axis=1)]
    nbrs: list[int] = []
    centers: list[FloatArray] = []
    radii: list[float] = []
    for j in js.tolist():
        Pj = polytopes[j]
        c, rad = chebyshev_ball(np.vstack([Pk.A, Pj.A]), np.concatenate([Pk.b, Pj.b]))
        if rad > min_radius:
            nbrs.append(j)
            centers.append(np.asarray(c, dtype=np.float64))
            radii.append(float(rad))
    return (np.asarray(nbrs, dtype=np.int64),
            np.asarray(centers, dtype=np.float64).reshape(-1, dim),
            np.asarray(radii, dtype=np.float64))
