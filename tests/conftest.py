"""Shared fixtures: a tiny planar3 map built once per test session (fast options)."""

from __future__ import annotations

import pytest

from tango_planner.mapping import BuildOptions, build_map, save_map
from tango_planner.robots import get_robot

#: Small but complete build: every stage runs, in a few seconds.
TINY_OPTIONS = BuildOptions(bins=32, n_good=3000, n_bad=3000, n_seeds=100, n_obstacles=2000,
                            max_regions=40, workers=1)


@pytest.fixture(scope="session", autouse=True)
def _private_verdict_cache(tmp_path_factory):
    """Map verdicts of the test session go to a fresh directory, never to the user's cache
    (subprocesses inherit it through the environment)."""
    from tango_planner.mapping.verified import ENV_VAR

    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(ENV_VAR, str(tmp_path_factory.mktemp("verified")))
        yield


@pytest.fixture(scope="session")
def tiny_map_path(tmp_path_factory):
    path = tmp_path_factory.mktemp("maps") / "tiny_planar3.tmap"
    m = build_map(get_robot("planar3"), TINY_OPTIONS, rng=7)
    save_map(m, path)
    return path


@pytest.fixture(scope="session")
def tiny_map(tiny_map_path):
    from tango_planner.mapping import load_map

    return load_map(tiny_map_path)
