"""The robot registry's cache: explicit, bounded (LRU), clearable; one spec, one robot."""

from __future__ import annotations

import threading

import pytest

from tango_planner.errors import ConfigError
from tango_planner.robots import load_robot, make_planar
from tango_planner.robots.registry import DEFAULT_CACHE_SIZE, ROBOT_CACHE, RobotCache


@pytest.fixture(autouse=True)
def _keep_the_global_cache():
    """These tests clear ROBOT_CACHE: put its robots back, so other modules keep theirs."""
    held = ROBOT_CACHE.items()
    yield
    ROBOT_CACHE.clear()
    for spec, robot in held:
        ROBOT_CACHE.put(spec, robot)


def _spec(dof: int):
    return make_planar(dof).spec


def test_load_robot_returns_the_cached_robot_until_cleared():
    spec = _spec(2)
    first = load_robot(spec)
    assert load_robot(spec) is first
    assert spec in ROBOT_CACHE and len(ROBOT_CACHE) <= DEFAULT_CACHE_SIZE
    ROBOT_CACHE.clear()
    assert spec not in ROBOT_CACHE and len(ROBOT_CACHE) == 0
    again = load_robot(spec)
    assert again is not first and again.spec == first.spec


def test_bound_evicts_the_least_recently_used():
    cache = RobotCache(max_size=2)
    robots = {d: make_planar(d) for d in (2, 3, 4)}
    cache.put(robots[2].spec, robots[2])
    cache.put(robots[3].spec, robots[3])
    assert cache.get(robots[2].spec) is robots[2]  # the 2-joint arm is now the most recently used
    cache.put(robots[4].spec, robots[4])
    assert len(cache) == 2
    assert [s for s, _ in cache.items()] == [robots[2].spec, robots[4].spec]
    assert robots[3].spec not in cache  # the least recently used went
    assert cache.get(robots[2].spec) is robots[2]
    assert cache.get(robots[4].spec) is robots[4]
    assert cache.get(robots[3].spec) is None


def test_put_keeps_the_first_robot_of_a_spec():
    cache = RobotCache(max_size=4)
    a, b = make_planar(2), make_planar(2)
    assert cache.put(a.spec, a) is a
    assert cache.put(b.spec, b) is a
    assert len(cache) == 1


def test_concurrent_loads_give_one_robot():
    ROBOT_CACHE.clear()
    spec = _spec(4)
    got = []

    def work() -> None:
        got.append(load_robot(spec))

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len({id(r) for r in got}) == 1


@pytest.mark.parametrize("bad", [0, -1, 1.5, True])
def test_bad_bound_is_refused(bad):
    with pytest.raises(ConfigError, match="max_size"):
        RobotCache(max_size=bad)
