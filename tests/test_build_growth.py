"""Coverage seeding: the saturation stop, option bounds."""

from __future__ import annotations

from dataclasses import replace

import pytest

from conftest import TINY_OPTIONS
from tango_planner.errors import ConfigError
from tango_planner.mapping import BuildOptions, build_map
from tango_planner.mapping.build import STALL_WINDOW
from tango_planner.robots import get_robot


def test_coverage_stall_stops_growth(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import tango_planner.mapping.build as build

    assert STALL_WINDOW == 40
    monkeypatch.setattr(build, "STALL_WINDOW", 8)  # the tiny map has fewer than 40 regions
    opts = replace(TINY_OPTIONS, max_regions=30, seed_chunk=4)
    # any gain per region below 0.9 counts as saturated: growth stops at the first round that
    # has 8 regions behind it
    m = build_map(get_robot("planar3"), replace(opts, coverage_stall=0.9), rng=7)
    n_grown = m.report.regions.n_grown
    assert 8 <= n_grown <= 8 + 4
    full = build_map(get_robot("planar3"), opts, rng=7)
    assert full.report.regions.n_grown > n_grown
    with pytest.raises(ConfigError, match="coverage_stall"):
        BuildOptions(coverage_stall=1.0)
    with pytest.raises(ConfigError, match="max_refinements"):
        BuildOptions(max_refinements=-1)
    with pytest.raises(ConfigError, match="refine_samples"):
        BuildOptions(refine_samples=-1)
    with pytest.raises(ConfigError, match="tt_max_rank"):
        BuildOptions(tt_max_rank=0)
