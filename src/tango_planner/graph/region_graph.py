"""The region graph: safe convex regions (vertices) and their pairwise intersections (edges).

An undirected edge ``(i, j)``, ``i < j``, exists when ``P_i ∩ P_j`` has a Chebyshev radius above
``min_radius``; the edge stores that intersection's Chebyshev centre and radius (used by the
planner as candidate crossing points).

Edits. A query changes the graph locally (a region grown at the start, a region regrown around
an unsafe stretch, a region dropped). :class:`RegionGraph` is an immutable value, and its edits
return a **new** graph and leave the original untouched (the map's graph is shared by every
query):

* :meth:`RegionGraph.add_region` appends a region (index ``n_regions``) and its edges;
* :meth:`RegionGraph.replace_region` swaps the polytope of one region and recomputes its edges;
* :meth:`RegionGraph.drop_region` removes a region's edges and marks it inactive.

Indices never shift: a dropped region keeps its slot (inactive, no edges, never reported by
:meth:`RegionGraph.containing`), so region sequences computed on an edited graph name the same
regions as on the original. Every edit computes edges with the one edge builder
(:func:`~tango_planner.graph.edges.edges_to`); an edit costs the LPs of the edited region's
candidate neighbours plus ``O(n_edges)`` array work, never a rebuild.

Containment. :meth:`RegionGraph.violation` evaluates every region's inequalities at once (all
``A`` matrices stacked, one product, one segmented maximum); :meth:`RegionGraph.containing` is
built on it, and so is the planner's solver workspace.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.graph.edges import edges_to
from tango_planner.regions.polytope import Polytope, bounding_box

__all__ = ["RegionGraph", "StackedInequalities"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class StackedInequalities:
    """All region inequalities stacked: region ``r`` owns rows ``row_start[r]:row_end[r]``.

    Attributes
    ----------
    A : ndarray of shape (Σ m_r, n_dim)
    b : ndarray of shape (Σ m_r,)
    row_start : ndarray of int64, shape (n_regions,)
        First row of each region.
    n_faces : ndarray of int64, shape (n_regions,)
        Rows of each region.
    """

    A: FloatArray
    b: FloatArray
    row_start: IntArray
    n_faces: IntArray


@dataclass(frozen=True, eq=False)
class RegionGraph:
    """Immutable graph of convex regions.

    Attributes
    ----------
    regions : tuple of Polytope
        The safe regions, length ``n_regions``, all of dimension ``n_dim``.
    edges : ndarray of int64, shape (n_edges, 2)
        Undirected edges ``(i, j)`` with ``i < j``, sorted lexicographically.
    centers : ndarray of shape (n_edges, n_dim)
        Chebyshev centre of ``P_i ∩ P_j``.
    radii : ndarray of shape (n_edges,)
        Chebyshev radius of ``P_i ∩ P_j`` (> ``min_radius``).
    box_lower, box_upper : ndarray of shape (n_regions, n_dim) or None
        Exact bounding box of each region (the edge pre-filter); computed (2·n_dim LPs per
        region) when omitted.
    min_radius : float
        Minimum Chebyshev radius (rad, ≥ 0) of an edge's intersection; used by the edits.
    active : ndarray of bool, shape (n_regions,) or None
        ``False`` for regions dropped by :meth:`drop_region` (default: all active).

    Raises
    ------
    InputError
        Edges out of range or not ``i < j``, mismatched shapes or dimensions, an inactive
        region with edges.
    ConfigError
        Negative ``min_radius``.
    """

    regions: tuple[Polytope, ...]
    edges: IntArray
    centers: FloatArray
    radii: FloatArray
    box_lower: FloatArray | None = None
    box_upper: FloatArray | None = None
    min_radius: float = 1e-3
    active: NDArray[np.bool_] | None = field(default=None)

    def __post_init__(self) -> None:
        n = len(self.regions)
        if n:
            dim = self.regions[0].n_dim
        else:  # an empty graph keeps its dimension in its (0, dim) boxes (a map file's)
            box = None if self.box_lower is None else np.asarray(self.box_lower)
            dim = int(box.shape[-1]) if box is not None and box.ndim == 2 else 0
        if any(P.n_dim != dim for P in self.regions):
            raise InputError("region graph: all regions must have the same dimension")
        if not (np.isfinite(self.min_radius) and self.min_radius >= 0):
            raise ConfigError(f"region graph: min_radius must be >= 0, got {self.min_radius}")
        e = np.asarray(self.edges, dtype=np.int64).reshape(-1, 2)
        c = np.asarray(self.centers, dtype=np.float64).reshape(e.shape[0], dim)
        r = np.asarray(self.radii, dtype=np.float64).reshape(e.shape[0])
        if e.size and (np.any(e[:, 0] >= e[:, 1]) or e.min() < 0 or e.max() >= n):
            raise InputError("region graph: edges must be (i, j) with 0 <= i < j < n_regions")
        if self.box_lower is None or self.box_upper is None:
            boxes = [bounding_box(P.A, P.b) for P in self.regions]
            lo = np.array([bx[0] for bx in boxes], dtype=np.float64).reshape(n, dim)
            hi = np.array([bx[1] for bx in boxes], dtype=np.float64).reshape(n, dim)
        else:
            lo = np.array(self.box_lower, dtype=np.float64)
            hi = np.array(self.box_upper, dtype=np.float64)
            if lo.shape != (n, dim) or hi.shape != (n, dim):
                raise InputError(f"region graph: boxes must have shape ({n}, {dim}), got "
                                 f"{lo.shape} and {hi.shape}")
        act = (np.ones(n, dtype=bool) if self.active is None
               else np.array(self.active, dtype=bool).reshape(-1))
        if act.shape != (n,):
            raise InputError(f"region graph: active must have shape ({n},), got {act.shape}")
        if e.size and not np.all(act[e]):
            raise InputError("region graph: an inactive region has edges")
        for arr in (e, c, r, lo, hi, act):
            arr.setflags(write=False)
        for name, arr in (("edges", e), ("centers", c), ("radii", r), ("box_lower", lo),
                          ("box_upper", hi), ("active", act)):
            object.__setattr__(self, name, arr)
        object.__setattr__(self, "min_radius", float(self.min_radius))

    # ----------------------------------------------------------------------------- queries
    @property
    def n_regions(self) -> int:
        """Number of regions (inactive ones included: indices never shift)."""
        return len(self.regions)

    @property
    def n_edges(self) -> int:
        """Number of undirected edges."""
        return int(self.edges.shape[0])

    @property
    def n_dim(self) -> int:
        """Dimension of the regions (0 for an empty graph)."""
        return self.regions[0].n_dim if self.regions else 0

    @property
    def lower(self) -> FloatArray:
        """Box lower corners, shape ``(n_regions, n_dim)`` (never None after construction)."""
        assert self.box_lower is not None
        return self.box_lower

    @property
    def upper(self) -> FloatArray:
        """Box upper corners, shape ``(n_regions, n_dim)``."""
        assert self.box_upper is not None
        return self.box_upper

    @property
    def is_active(self) -> NDArray[np.bool_]:
        """Active flags, shape ``(n_regions,)``."""
        assert self.active is not None
        return self.active

    def neighbors(self, i: int) -> IntArray:
        """Indices of the regions adjacent to region ``i``."""
        e = self.edges
        return np.concatenate([e[e[:, 0] == i, 1], e[e[:, 1] == i, 0]])

    @cached_property
    def stacked(self) -> StackedInequalities:
        """All inequalities stacked (computed once per graph value)."""
        n_faces = np.array([P.n_faces for P in self.regions], dtype=np.int64)
        row_start = np.concatenate([[0], np.cumsum(n_faces)[:-1]]).astype(np.int64) \
            if n_faces.size else np.zeros(0, dtype=np.int64)
        A = np.vstack([P.A for P in self.regions]) if self.regions else np.zeros((0, 0))
        b = np.concatenate([P.b for P in self.regions]) if self.regions else np.zeros(0)
        for arr in (A, b, row_start, n_faces):
            arr.setflags(write=False)
        return StackedInequalities(A=A, b=b, row_start=row_start, n_faces=n_faces)

    def violation(self, points: ArrayLike) -> FloatArray:
        """Largest constraint violation ``max_i (A_i x − b_i)`` of each point in each region.

        Parameters
        ----------
        points : array_like of shape (k, n_dim)

        Returns
        -------
        ndarray of shape (k, n_regions)
            ``≤ tol`` means inside (up to ``tol``); inactive regions are included.

        Raises
        ------
        InputError
            Points of the wrong dimension, or an empty graph.
        """
        P = np.atleast_2d(np.asarray(points, dtype=np.float64))
        if not self.regions or P.shape[1] != self.n_dim:
            raise InputError(f"region graph: expected points of shape (k, {self.n_dim}) on a "
                             f"non-empty graph, got {P.shape}")
        st = self.stacked
        v = P @ st.A.T - st.b
        return np.maximum.reduceat(v, st.row_start, axis=1)

    def containing(self, x: ArrayLike, tol: float = 1e-9) -> IntArray:
        """Indices (ascending) of the active regions that contain point ``x`` of shape (n_dim,).

        Raises
        ------
        InputError
            ``x`` of the wrong dimension.
        """
        if not self.regions:
            return np.zeros(0, dtype=np.int64)
        inside = (self.violation(np.asarray(x, dtype=np.float64).reshape(1, -1))[0] <= tol)
        return np.flatnonzero(inside & self.is_active).astype(np.int64)

    # ------------------------------------------------------------------------------- edits
    def _with(self, regions: tuple[Polytope, ...], lo: FloatArray, hi: FloatArray,
              active: NDArray[np.bool_], keep: NDArray[np.bool_], k: int | None) -> RegionGraph:
        """Keep the edges flagged ``keep``, add region ``k``'s edges to every active region."""
        E, C, R = self.edges[keep], self.centers[keep], self.radii[keep]
        if k is not None:
            nb, cs, rs = edges_to(k, regions, lo, hi, np.flatnonzero(active), self.min_radius)
            pairs = np.stack([np.minimum(nb, k), np.maximum(nb, k)], axis=1)
            E = np.concatenate([E, pairs.astype(np.int64)])
            C = np.concatenate([C, cs])
            R = np.concatenate([R, rs])
        order = np.lexsort((E[:, 1], E[:, 0])) if E.size else np.zeros(0, dtype=np.int64)
        return RegionGraph(regions=regions, edges=E[order], centers=C[order], radii=R[order],
                           box_lower=lo, box_upper=hi, min_radius=self.min_radius,
                           active=active)

    def _box_of(self, polytope: Polytope, box: tuple[ArrayLike, ArrayLike] | None
                ) -> tuple[FloatArray, FloatArray]:
        if self.regions and polytope.n_dim != self.n_dim:
            raise InputError(f"region graph: region of dimension {polytope.n_dim}, the graph's "
                             f"is {self.n_dim}")
        lo, hi = bounding_box(polytope.A, polytope.b) if box is None else box
        return np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)

    def _check_index(self, k: int) -> int:
        if not 0 <= k < self.n_regions:
            raise InputError(f"region graph: region index {k} out of range 0..{self.n_regions - 1}")
        return int(k)

    def add_region(self, polytope: Polytope, box: tuple[ArrayLike, ArrayLike] | None = None
                   ) -> RegionGraph:
        """A new graph with ``polytope`` appended as region ``n_regions`` and its edges.

        Parameters
        ----------
        polytope : Polytope
        box : (lower, upper), optional
            Its exact bounding box (computed when omitted).

        Returns
        -------
        RegionGraph
            Edges from the new region to every active region, by the one edge builder.

        Raises
        ------
        InputError
            Wrong dimension.
        SolverError
            A bounding-box or Chebyshev LP failed.
        """
        lo_k, hi_k = self._box_of(polytope, box)
        n = self.n_regions
        lo = np.vstack([self.lower, lo_k[None]]) if n else lo_k[None]
        hi = np.vstack([self.upper, hi_k[None]]) if n else hi_k[None]
        active = np.append(self.is_active, True)
        keep = np.ones(self.n_edges, dtype=bool)
        return self._with((*self.regions, polytope), lo, hi, active, keep, n)

    def replace_region(self, k: int, polytope: Polytope,
                       box: tuple[ArrayLike, ArrayLike] | None = None) -> RegionGraph:
        """A new graph with region ``k``'s polytope replaced and its edges recomputed.

        Raises
        ------
        InputError
            Index out of range, inactive region, or wrong dimension.
        SolverError
            A bounding-box or Chebyshev LP failed.
        """
        k = self._check_index(k)
        if not self.is_active[k]:
            raise InputError(f"region graph: region {k} was dropped; it cannot be replaced")
        lo_k, hi_k = self._box_of(polytope, box)
        lo, hi = np.array(self.lower), np.array(self.upper)
        lo[k], hi[k] = lo_k, hi_k
        regions = (*self.regions[:k], polytope, *self.regions[k + 1:])
        keep = ~np.any(self.edges == k, axis=1)
        return self._with(regions, lo, hi, np.array(self.is_active), keep, k)

    def drop_region(self, k: int) -> RegionGraph:
        """A new graph where region ``k`` has no edges and is inactive (its index stays).

        Raises
        ------
        InputError
            Index out of range.
        """
        k = self._check_index(k)
        active = np.array(self.is_active)
        active[k] = False
        keep = ~np.any(self.edges == k, axis=1)
        return self._with(self.regions, self.lower, self.upper, active, keep, None)
