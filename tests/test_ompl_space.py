"""The one OMPL set-up and run helper (``planning.ompl_space``) and its bounded cache."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import ConfigError
from tango_planner.metrics.density import DensityOptions, make_density
from tango_planner.metrics.safety import make_safe_set
from tango_planner.planning.fallback import FallbackOptions, rrt_connect
from tango_planner.planning.ompl_space import OmplSafeSpace, OmplSpaceCache
from tango_planner.planning.verify import densify, verify_path
from tango_planner.robots import get_robot
from tango_planner.studies.pairs import random_pairs


@pytest.fixture(scope="module")
def safe():
    robot = get_robot("planar3")
    return make_safe_set(make_density(robot, DensityOptions(metric="riemannian", gamma=1.0)))


def test_solve_is_seeded_and_its_path_is_valid(safe):
    sp = OmplSafeSpace(safe, 0.01)
    (s, g), = random_pairs(safe, 1, np.random.default_rng(2))
    assert sp.endpoints_valid(s, g)
    paths = []
    for _ in range(2):
        run = sp.solve(lambda: sp.og.RRT(sp.si), s, g, seed=7, time_limit=5.0)
        assert run.solved and run.time_s >= 0 and run.cpu_s >= 0
        paths.append(sp.waypoints(run.path))
    np.testing.assert_array_equal(paths[0], paths[1])  # same seed, same path
    W = paths[0]
    np.testing.assert_allclose(W[[0, -1]], np.stack([s, g]), atol=1e-12)
    assert verify_path(densify(W, 0.01), safe).ok
    other = sp.solve(lambda: sp.og.RRT(sp.si), s, g, seed=8, time_limit=5.0)
    assert not np.array_equal(sp.waypoints(other.path), W)


def test_solve_reports_a_timeout(safe):
    sp = OmplSafeSpace(safe, 0.01)
    (s, g), = random_pairs(safe, 1, np.random.default_rng(5))
    run = sp.solve(lambda: sp.og.RRT(sp.si), s, g, seed=1, time_limit=1e-9)
    if not run.solved:  # a solve may still succeed before its first time check
        assert run.path is None


def test_cache_is_bounded_and_keyed_by_identity(safe):
    other = make_safe_set(safe.density, tau=safe.tau)  # equal, but another object
    cache = OmplSpaceCache(max_size=2)
    a = cache.get(safe, 0.01)
    assert cache.get(safe, 0.01) is a and len(cache) == 1
    b = cache.get(other, 0.01)
    assert b is not a and b.safe_set is other and len(cache) == 2
    assert cache.get(safe, 0.01) is a  # now `other` is the least recently used
    c = cache.get(safe, 0.005)  # a third entry drops it
    assert len(cache) == 2 and c is not a and c.safe_set is safe
    assert cache.get(safe, 0.01) is a and cache.get(safe, 0.005) is c
    assert cache.get(other, 0.01) is not b  # set up anew
    with pytest.raises(ConfigError, match="max_size"):
        OmplSpaceCache(max_size=0)


def test_fallback_with_and_without_a_cache_gives_the_same_path(safe):
    (s, g), = random_pairs(safe, 1, np.random.default_rng(4))
    cache = OmplSpaceCache()
    opts = FallbackOptions(seed=3)
    plain = rrt_connect(safe, s, g, opts)
    cached = [rrt_connect(safe, s, g, opts, cache=cache) for _ in range(2)]
    assert len(cache) == 1 and plain.success
    for res in cached:
        assert res.success and res.seed == plain.seed
        np.testing.assert_array_equal(res.waypoints, plain.waypoints)
