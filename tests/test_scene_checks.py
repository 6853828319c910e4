"""The checks shared by `tango bench mbm` and `tango bench iriszo` against direct computation."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.bench.scene_checks import (
    check_regions,
    free_and_safe,
    sample_safe,
    union_contains,
)
from tango_planner.errors import SolverError
from tango_planner.metrics.density import DensityOptions, make_density
from tango_planner.metrics.safety import make_safe_set
from tango_planner.robots import get_robot
from tango_planner.scenes import Box, Pose, Scene


@pytest.fixture(scope="module")
def scene_robot():
    robot = get_robot("panda4").with_scene(
        Scene((Box("slab", pose=Pose([0.45, 0.0, 0.35]), size=[0.3, 1.2, 0.4]),), name="slab"))
    safe = make_safe_set(make_density(robot, DensityOptions(metric="riemannian", gamma=0.1)),
                         n_samples=3000)
    return robot, safe


def test_free_and_safe_match_the_safe_set(scene_robot):
    robot, safe = scene_robot
    rng = np.random.default_rng(2)
    span = robot.upper - robot.lower
    q = rng.uniform(robot.lower - 0.1 * span, robot.upper + 0.1 * span, size=(1500, 4))
    free, ok = free_and_safe(q, robot, safe)
    truth_free = robot.within_limits(q) & ~robot.in_collision(q)
    assert np.array_equal(free, truth_free)
    assert np.array_equal(ok, safe(q))
    assert 0 < ok.sum() < free.sum() < q.shape[0]  # all three outcomes exercised


def test_sample_safe_is_safe_deterministic_and_refuses_an_empty_set(scene_robot):
    robot, safe = scene_robot
    a = sample_safe(robot, safe, 25, np.random.default_rng(7))
    b = sample_safe(robot, safe, 25, np.random.default_rng(7))
    assert a.shape == (25, 4) and np.array_equal(a, b) and np.all(safe(a))
    assert sample_safe(robot, safe, 0, np.random.default_rng(7)).shape == (0, 4)
    with pytest.raises(SolverError, match="0 of 3"):
        sample_safe(robot, lambda q: np.zeros(q.shape[0], dtype=bool), 3,
                    np.random.default_rng(0))


def test_union_and_region_checks(scene_robot):
    robot, safe = scene_robot
    d = robot.dof
    eye = np.vstack([np.eye(d), -np.eye(d)])
    c = 0.5 * (robot.lower + robot.upper)
    small = (eye, np.concatenate([c + 0.05, -(c - 0.05)]))
    whole = (eye, np.concatenate([robot.upper, -robot.lower]))
    empty = (eye, np.concatenate([c - 1.0, -(c + 1.0)]))  # lower bound above the upper one
    q = np.random.default_rng(3).uniform(robot.lower, robot.upper, size=(400, d))
    inside_small = np.all(np.abs(q - c) <= 0.05 + 1e-9, axis=1)
    assert np.array_equal(union_contains([small], q), inside_small)
    assert union_contains([small, whole], q).all() and not union_contains([], q).any()
    rows = check_regions([whole, empty], 800, np.random.default_rng(4), robot, safe)
    x = np.random.default_rng(9).uniform(robot.lower, robot.upper, size=(20000, d))
    free, ok = free_and_safe(x, robot, safe)
    # the whole box: the shares of uniform points (binomial sd ≈ 0.018 at 800 points)
    assert abs(rows[0]["collision"] - np.mean(~free)) < 0.07
    assert abs(rows[0]["unsafe"] - np.mean(~ok)) < 0.07
    assert rows[0]["unsafe"] >= rows[0]["collision"] and np.isnan(rows[0]["drake_collision"])
    assert all(np.isnan(v) for v in rows[1].values())
