"""Pruning of redundant regions (paper §VI).

Regions are sorted by volume in descending order (the inscribed ellipsoid's volume is the proxy;
ties keep the input order). Walking that list, a region is **dropped** when

* it is *contained* in a kept larger region (exact: one LP per face of the larger region, via
  Drake's ``HPolyhedron.ContainedIn``), or
* its *covered fraction* — the share of its volume inside the kept larger region(s) — exceeds
  ``max_covered_fraction``. With ``cover_by="one"`` (the paper's "mostly covered by a set of
  greater volume") the fraction is the largest over single kept regions; with ``"union"`` it is
  the fraction inside their union (prunes more).

The covered fraction is estimated from ``n_samples`` exactly uniform samples of the region
(:func:`~tango_planner.regions.certify.sample_uniform`), with a fixed child stream per region, so
the outcome is deterministic for a given ``rng``. The estimate has a standard error of at most
``0.5/√n_samples`` (≈0.016 for 1000 samples); a dropped region's true covered fraction exceeds
``max_covered_fraction − 3·se`` except with probability ≈0.1 %. Only kept regions whose bounding
boxes overlap the region's box are tested. A region too thin to sample (rejection from its box
exhausts the draw budget) is kept: its covered fraction cannot be estimated.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike, spawn_seeds
from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.regions.certify import sample_uniform
from tango_planner.regions.iris import Region
from tango_planner.regions.polytope import Polytope, drake_hpolyhedron

__all__ = ["PruneOptions", "PruneResult", "is_contained", "prune_regions"]


@dataclass(frozen=True)
class PruneOptions:
    """Options of region pruning.

    Attributes
    ----------
    max_covered_fraction : float
        Drop a region whose covered fraction exceeds this (in (0, 1]; 1 keeps all but contained).
    cover_by : {"one", "union"}
        Covered by the single best larger region (paper) or by the union of larger kept ones.
    n_samples : int
        Uniform samples per region for the covered-fraction estimate (≥ 1).
    check_containment : bool
        Also test exact containment by LPs (drops contained regions whatever the estimate).
    """

    max_covered_fraction: float = field(default=0.9, metadata={
        "help": "drop a region covered more than this by larger ones, in (0, 1]"})
    cover_by: Literal["one", "union"] = field(default="one", metadata={
        "help": "covered by the best larger region (one, paper) or the union of larger ones"})
    n_samples: int = field(default=1000, metadata={
        "help": "uniform samples per region for the covered fraction (≥ 1)"})
    check_containment: bool = field(default=True, metadata={
        "help": "also test exact containment by LPs"})

    def __post_init__(self) -> None:
        if not 0.0 < self.max_covered_fraction <= 1.0:
            raise ConfigError(f"prune: max_covered_fraction must be in (0, 1], got "
                              f"{self.max_covered_fraction}")
        if self.cover_by not in ("one", "union"):
            raise ConfigError(f"prune: cover_by must be 'one' or 'union', got {self.cover_by!r}")
        if self.n_samples < 1:
            raise ConfigError(f"prune: n_samples must be >= 1, got {self.n_samples}")


@dataclass(frozen=True, eq=False)
class PruneResult:
    """Outcome of :func:`prune_regions`.

    Attributes
    ----------
    regions : tuple of Region
        Kept regions, in descending volume order.
    kept : ndarray of int64
        Their indices in the input.
    dropped_contained : ndarray of int64
        Input indices dropped because a kept larger region contains them.
    dropped_covered : ndarray of int64
        Input indices dropped for their covered fraction.
    covered_fraction : ndarray of float, shape (n_input,)
        Estimated covered fraction of each input region at the time it was visited (NaN: too
        thin to sample, kept).
    options : PruneOptions
    """

    regions: tuple[Region, ...]
    kept: NDArray[np.int64]
    dropped_contained: NDArray[np.int64]
    dropped_covered: NDArray[np.int64]
    covered_fraction: NDArray[np.float64]
    options: PruneOptions

    def __post_init__(self) -> None:
        for name in ("kept", "dropped_contained", "dropped_covered", "covered_fraction"):
            getattr(self, name).setflags(write=False)


#: A sample outside a region by more than this (in its face units) proves the sampled region is
#: not contained in it (far above ``is_contained``'s LP tolerance, 1e-9).
_CONTAINMENT_SKIP = 1e-6


def _violations(x: NDArray[np.float64], polys: Sequence[Polytope]) -> tuple[
        NDArray[np.float64], NDArray[np.bool_]]:
    """Largest violation of the points ``x`` in each polytope, shape ``(n_polys,)``, and the
    membership flags ``inside[j, k]`` of point ``k`` in polytope ``j`` (as
    :meth:`Polytope.contains` with ``tol=0``: the same products, one small one per polytope,
    which stays on one BLAS thread)."""
    worst = np.empty(len(polys))
    inside = np.empty((len(polys), x.shape[0]), dtype=bool)
    for j, P in enumerate(polys):
        V = x @ P.A.T
        inside[j] = np.all(V <= P.b, axis=1)
        worst[j] = float(np.max(V - P.b))
    return worst, inside


def is_contained(inner: Region, outer: Region, tol: float = 1e-9) -> bool:
    """Exact test ``inner.polytope ⊆ outer.polytope`` (Drake ``HPolyhedron.ContainedIn``, LPs)."""
    if np.any(inner.box_lower < outer.box_lower - tol) or np.any(inner.box_upper >
                                                                 outer.box_upper + tol):
        return False
    Hi = drake_hpolyhedron(inner.polytope.A, inner.polytope.b)
    Ho = drake_hpolyhedron(outer.polytope.A, outer.polytope.b)
    return bool(Hi.ContainedIn(Ho, tol))


def prune_regions(regions: Sequence[Region], options: PruneOptions | None = None,
                  rng: RngLike = 0) -> PruneResult:
    """Drop regions contained in, or mostly covered by, larger kept regions.

    Guarantee: a region is dropped only if (a) a kept region contains it exactly, or (b) its
    estimated covered fraction by kept larger regions exceeds ``max_covered_fraction``; every
    kept region is never dropped later (larger regions are decided first).

    Parameters
    ----------
    regions : sequence of Region
    options : PruneOptions, optional
    rng : Generator, int or None
        Seeds the per-region sampling streams (deterministic default 0).

    Returns
    -------
    PruneResult

    Raises
    ------
    InputError
        Regions of different dimensions.
    """
    opts = options or PruneOptions()
    n_reg = len(regions)
    if n_reg and len({r.polytope.n_dim for r in regions}) != 1:
        raise InputError("prune: all regions must have the same dimension")
    vols = np.array([r.volume_proxy for r in regions])
    order = sorted(range(n_reg), key=lambda i: (-vols[i], i))
    seqs = spawn_seeds(rng, n_reg)
    lows = np.array([r.box_lower for r in regions]) if n_reg else np.empty((0, 0))
    highs = np.array([r.box_upper for r in regions]) if n_reg else np.empty((0, 0))
    kept: list[int] = []
    contained: list[int] = []
    covered: list[int] = []
    frac = np.zeros(n_reg)
    for i in order:
        reg = regions[i]
        if kept:
            karr = np.asarray(kept)
            overlap = np.all((lows[karr] <= highs[i]) & (highs[karr] >= lows[i]), axis=1)
            cand = karr[overlap]
        else:
            cand = np.empty(0, dtype=np.int64)
        if cand.size:
            try:
                x = sample_uniform(reg.polytope, opts.n_samples,
                                   np.random.Generator(np.random.PCG64(seqs[i])),
                                   box=(reg.box_lower, reg.box_upper))
            except SolverError:
                # too thin to sample within the draw budget: its covered fraction is unknown,
                # so it is kept (pruning only ever drops what it has shown to be covered)
                if opts.check_containment and any(is_contained(reg, regions[j]) for j in cand):
                    contained.append(i)
                    frac[i] = 1.0
                    continue
                frac[i] = np.nan
                kept.append(i)
                continue
            worst, inside = _violations(x, [regions[j].polytope for j in cand])
            if opts.check_containment:
                # a sample of this region outside a kept region by more than the LP's
                # tolerance proves it is not contained there: the LPs run only on the others
                maybe = cand[worst <= _CONTAINMENT_SKIP]
                if any(is_contained(reg, regions[j]) for j in maybe):
                    contained.append(i)
                    frac[i] = 1.0
                    continue
            if opts.cover_by == "one":
                frac[i] = float(inside.mean(axis=1).max())
            else:
                frac[i] = float(inside.any(axis=0).mean())
            if frac[i] > opts.max_covered_fraction:
                covered.append(i)
                continue
        kept.append(i)
    return PruneResult(regions=tuple(regions[i] for i in kept),
                       kept=np.asarray(kept, dtype=np.int64),
                       dropped_contained=np.asarray(contained, dtype=np.int64),
                       dropped_covered=np.asarray(covered, dtype=np.int64),
                       covered_fraction=frac, options=opts)
