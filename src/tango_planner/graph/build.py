"""Build the :class:`~tango_planner.graph.region_graph.RegionGraph` of a set of regions.

Edges come from the one edge builder :func:`~tango_planner.graph.edges.edges_to` (box
pre-filter, then the Chebyshev radius of each candidate intersection must exceed
``min_radius``); see :mod:`tango_planner.graph.edges`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from tango_planner._parallel import SharedPayload, group_by_size, map_tasks
from tango_planner.errors import ConfigError, InputError
from tango_planner.graph.edges import candidate_pairs, edges_to
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.regions.polytope import Polytope, bounding_box

if TYPE_CHECKING:  # annotations only: concurrent.futures loads with an executor
    from concurrent.futures import Executor

__all__ = ["build_graph", "candidate_pairs"]


def _edges_task(shared: SharedPayload, items: list[tuple[int, NDArray[np.int64]]]
                ) -> list[tuple[NDArray[np.int64], NDArray[np.float64], NDArray[np.float64]]]:
    polys, lo, hi, min_radius = shared.payload
    return [edges_to(i, polys, lo, hi, others, min_radius) for i, others in items]


def build_graph(regions: Sequence[object], *, min_radius: float = 1e-3,
                executor: Executor | None = None) -> RegionGraph:
    """Graph of regions with an edge for each pair whose intersection has a large enough ball.

    Parameters
    ----------
    regions : sequence of Polytope or Region
        Objects with ``polytope`` (and ideally ``box_lower``/``box_upper``), or ``Polytope``\\ s.
    min_radius : float
        Minimum Chebyshev radius (rad, ≥ 0) of ``P_i ∩ P_j`` for an edge.
    executor : concurrent.futures.Executor, optional
        Runs the Chebyshev LPs in chunks of regions (the map build passes its pool); the
        graph is the same as without it. Default: inline.

    Returns
    -------
    RegionGraph
        Edges ``(i, j)``, ``i < j``, sorted, with the Chebyshev centre and radius of each
        intersection (radius > ``min_radius``), the regions' boxes and ``min_radius``.

    Raises
    ------
    ConfigError
        Negative ``min_radius``.
    InputError
        Objects that are not polytopes/regions, or mixed dimensions.
    SolverError
        A bounding-box or Chebyshev LP failed.
    """
    if not (np.isfinite(min_radius) and min_radius >= 0):
        raise ConfigError(f"graph: min_radius must be >= 0, got {min_radius}")
    polys: list[Polytope] = []
    lows: list[NDArray[np.float64]] = []
    highs: list[NDArray[np.float64]] = []
    for k, r in enumerate(regions):
        P = r if isinstance(r, Polytope) else getattr(r, "polytope", None)
        if not isinstance(P, Polytope):
            raise InputError(f"graph: region {k} is a {type(r).__name__}, expected a Polytope or "
                             f"a Region")
        polys.append(P)
        blo, bhi = getattr(r, "box_lower", None), getattr(r, "box_upper", None)
        if blo is None or bhi is None:
            blo, bhi = bounding_box(P.A, P.b)
        lows.append(np.asarray(blo, dtype=np.float64))
        highs.append(np.asarray(bhi, dtype=np.float64))
    if polys and len({P.n_dim for P in polys}) != 1:
        raise InputError("graph: all regions must have the same dimension")
    dim = polys[0].n_dim if polys else 0
    lo = np.asarray(lows, dtype=np.float64).reshape(len(polys), dim)
    hi = np.asarray(highs, dtype=np.float64).reshape(len(polys), dim)
    pairs = candidate_pairs(lo, hi, 2.0 * min_radius) if len(polys) > 1 else \
        np.empty((0, 2), dtype=np.int64)
    edges: list[NDArray[np.int64]] = []
    centers: list[NDArray[np.float64]] = []
    radii: list[NDArray[np.float64]] = []
    firsts, starts = np.unique(pairs[:, 0], return_index=True)
    bounds = [*starts.tolist(), pairs.shape[0]]
    items = [(i, pairs[bounds[n]:bounds[n + 1], 1]) for n, i in enumerate(firsts.tolist())]
    if executor is None or len(items) < 2:
        results = [edges_to(i, polys, lo, hi, others, min_radius) for i, others in items]
    else:
        # chunks of consecutive regions with about equal numbers of candidate pairs, four per
        # worker; every LP is the one the inline loop solves, so the graph does not change
        n_chunks = 4 * int(getattr(executor, "_max_workers", 2))
        chunks = group_by_size(items, [it[1].size for it in items],
                               max(1, math.ceil(pairs.shape[0] / n_chunks)))
        shared = SharedPayload((polys, lo, hi, min_radius))
        results = [res for part in map_tasks(executor, _edges_task, [shared] * len(chunks), chunks)
                   for res in part]
    for (i, _), (nb, c, r) in zip(items, results, strict=True):
        edges.append(np.stack([np.full(nb.size, i, dtype=np.int64), nb], axis=1))
        centers.append(c)
        radii.append(r)
    return RegionGraph(tuple(polys),
                       np.concatenate(edges) if edges else np.empty((0, 2), dtype=np.int64),
                       np.concatenate(centers) if centers else np.empty((0, dim)),
                       np.concatenate(radii) if radii else np.empty(0),
                       box_lower=lo, box_upper=hi, min_radius=min_radius)
