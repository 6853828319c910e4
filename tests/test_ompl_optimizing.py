"""OMPL RRT*, BIT* and AORRTC baselines: valid paths on the safe set, the whole time budget used."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.baselines import OmplOptions, OmplPlanner
from tango_planner.errors import ConfigError
from tango_planner.metrics.density import DensityOptions, make_density
from tango_planner.metrics.safety import make_safe_set
from tango_planner.planning.verify import densify, verify_path
from tango_planner.robots import get_robot
from tango_planner.studies.pairs import random_pairs


@pytest.mark.parametrize("name", ["rrtstar", "bitstar", "aorrtc"])
def test_optimizing_planners_return_safe_paths(name: str) -> None:
    robot = get_robot("planar3")
    safe = make_safe_set(make_density(robot, DensityOptions(metric="riemannian", gamma=1.0)))
    (s, g), = random_pairs(safe, 1, np.random.default_rng(3))
    planner = OmplPlanner(safe, OmplOptions(planner=name, time_limit=0.3, resolution=0.01))
    res = planner.plan(s, g, rng=1)
    assert res.success and res.status == "solved"
    assert np.allclose(res.waypoints[0], s, atol=1e-9) and np.allclose(res.waypoints[-1], g,
                                                                       atol=1e-9)
    assert verify_path(densify(res.waypoints, 0.01), safe).ok
    # a straight line is the shortest path: the optimiser's path is at least as long
    assert np.sum(np.linalg.norm(np.diff(res.waypoints, axis=0), axis=1)) >= \
        np.linalg.norm(g - s) * (1 - 1e-9)
    assert OmplOptions(planner=name).label == {"rrtstar": "RRT*", "bitstar": "BIT*",
                                               "aorrtc": "AORRTC"}[name]


def test_unknown_planner() -> None:
    with pytest.raises(ConfigError, match="bitstar"):
        OmplOptions(planner="fmt")  # type: ignore[arg-type]
