"""Pruning's sample pre-filter of the containment LPs changes no decision (regions/prune.py).

Ground truth: the rule evaluated directly — exact containment (``is_contained``, LPs) against
every kept larger region whose box overlaps, then the covered fraction — on random regions,
including regions contained in the second or a later overlapping kept region and regions
touching a kept region's face from inside.
"""

from __future__ import annotations

import numpy as np

from tango_planner.regions.certify import sample_uniform
from tango_planner.regions.iris import Region
from tango_planner.regions.polytope import Polytope
from tango_planner.regions.prune import PruneOptions, is_contained, prune_regions


def _box(lo, hi) -> Region:
    return Region.from_polytope(Polytope.from_box(lo, hi))


def _reference(regions, opts, rng):
    """The pruning rule without the pre-filter (the code before it)."""
    from tango_planner._rng import spawn_seeds

    vols = np.array([r.volume_proxy for r in regions])
    order = sorted(range(len(regions)), key=lambda i: (-vols[i], i))
    seqs = spawn_seeds(rng, len(regions))
    kept, contained, covered = [], [], []
    for i in order:
        reg = regions[i]
        cand = [j for j in kept
                if np.all(regions[j].box_lower <= reg.box_upper)
                and np.all(regions[j].box_upper >= reg.box_lower)]
        if cand:
            if any(is_contained(reg, regions[j]) for j in cand):
                contained.append(i)
                continue
            x = sample_uniform(reg.polytope, opts.n_samples,
                               np.random.Generator(np.random.PCG64(seqs[i])),
                               box=(reg.box_lower, reg.box_upper))
            inside = np.stack([regions[j].polytope.contains(x, tol=0.0) for j in cand])
            if float(inside.mean(axis=1).max()) > opts.max_covered_fraction:
                covered.append(i)
                continue
        kept.append(i)
    return kept, contained, covered


def test_prefilter_keeps_every_decision() -> None:
    gen = np.random.default_rng(3)
    regs = [_box([0, 0, 0], [4, 4, 4]), _box([3, 0, 0], [7, 4, 4])]
    regs += [_box([3.2, 1, 1], [3.9, 2, 2]),      # inside both: contained
             _box([5, 1, 1], [6.9, 2, 2]),        # inside the second only
             _box([6, 3, 3], [7, 4, 4]),          # touches the second's faces from inside
             _box([3.5, 3.5, 3.5], [7.5, 4.5, 4.5])]  # sticks out: not contained
    for _ in range(14):
        lo = gen.uniform(0, 6, 3)
        regs.append(_box(lo, lo + gen.uniform(0.3, 2.0, 3)))
    for frac in (0.9, 1.0):
        opts = PruneOptions(max_covered_fraction=frac, n_samples=400)
        res = prune_regions(regs, opts, rng=5)
        kept, contained, covered = _reference(regs, opts, 5)
        assert res.kept.tolist() == kept
        assert res.dropped_contained.tolist() == contained
        assert res.dropped_covered.tolist() == covered
        assert {2, 3, 4} <= set(contained) and 5 not in contained
