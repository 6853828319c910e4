"""Coverage seeding: the coverage trace in the provenance and the saturation stop."""

from __future__ import annotations

from dataclasses import replace

import pytest

from conftest import TINY_OPTIONS
from tango_planner.errors import ConfigError
from tango_planner.mapping import BuildOptions, build_map
from tango_planner.mapping.build import STALL_WINDOW
from tango_planner.robots import get_robot


def test_coverage_stall_stops_growth_and_trace_is_recorded(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import tango_planner.mapping.build as build

    assert STALL_WINDOW == 40
    monkeypatch.setattr(build, "STALL_WINDOW", 8)  # the tiny map has fewer than 40 regions
    opts = replace(TINY_OPTIONS, max_regions=30, seed_chunk=4)
    # any gain per region below 0.9 counts as saturated: growth stops at the first round that
    # has 8 regions behind it
    m = build_map(get_robot("planar3"), replace(opts, coverage_stall=0.9), rng=7)
    r = m.provenance["regions"]
    trace = r["coverage_trace"]
    assert 8 <= r["n_grown"] <= 8 + 4
    assert trace[-1][0] == r["n_grown"]
    counts = [t[0] for t in trace]
    fracs = [t[1] for t in trace]
    assert counts == sorted(counts) and fracs == sorted(fracs)
    assert 0.0 < fracs[-1] <= 1.0
    with pytest.raises(ConfigError, match="coverage_stall"):
        BuildOptions(coverage_stall=1.0)
    with pytest.raises(ConfigError, match="max_refinements"):
        BuildOptions(max_refinements=-1)
    with pytest.raises(ConfigError, match="refine_samples"):
        BuildOptions(refine_samples=-1)
    with pytest.raises(ConfigError, match="tt_max_rank"):
        BuildOptions(tt_max_rank=0)
