"""BuildOptions.obstacle_safe_samples: a seeded subset of the safe draws for the hull stage."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from conftest import TINY_OPTIONS
from tango_planner.errors import ConfigError
from tango_planner.mapping import BuildOptions, build_map
from tango_planner.robots import get_robot


def _same(a, b) -> bool:
    return (len(a.regions) == len(b.regions)
            and all(np.array_equal(r.polytope.A, s.polytope.A)
                    for r, s in zip(a.regions, b.regions, strict=True))
            and len(a.obstacle_hulls) == len(b.obstacle_hulls))


def test_cap_above_the_safe_draws_changes_nothing_and_a_small_cap_is_seeded():
    robot = get_robot("planar3")
    opts = replace(TINY_OPTIONS, max_regions=10)
    full = build_map(robot, opts, rng=3)
    big = build_map(robot, replace(opts, obstacle_safe_samples=10_000_000), rng=3)
    assert _same(full, big)  # the cap is above every count: the same map
    small = replace(opts, obstacle_safe_samples=300)
    a = build_map(robot, small, rng=3)
    b = build_map(robot, small, rng=3)
    assert _same(a, b)  # seeded: the same subset, the same map
    assert a.options.obstacle_safe_samples == 300
    assert len(a.regions) >= 1


def test_cap_is_validated_and_old_maps_read_zero(tiny_map):
    with pytest.raises(ConfigError, match="obstacle_safe_samples"):
        BuildOptions(obstacle_safe_samples=-1)
    assert tiny_map.options.obstacle_safe_samples == 0


def test_bench_plan_ablation_cap(tiny_map):
    from tango_planner.bench.plan import ablation_obstacle_cap, ablation_options

    o = tiny_map.options
    assert ablation_obstacle_cap(tiny_map) == max(200_000, 2 * (o.n_good + o.n_bad))
    opts = ablation_options(tiny_map, 1, ablation_obstacle_cap(tiny_map))
    assert opts.sampler == "uniform" and opts.obstacle_safe_samples == 200_000
    assert ablation_options(tiny_map, 1).obstacle_safe_samples == 0
