"""A build records each stage's CPU seconds beside its wall time, and leaves the BLAS thread
count as it found it (the build runs on one BLAS thread)."""

from __future__ import annotations

import dataclasses

from threadpoolctl import threadpool_info

from tango_planner.mapping import build_map
from tango_planner.mapping.report import STAGES
from tango_planner.robots import get_robot


def _blas_threads() -> list[int]:
    return [lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"]


def test_stage_cpu_seconds_and_blas_threads_restored():
    from conftest import TINY_OPTIONS

    before = _blas_threads()
    opts = dataclasses.replace(TINY_OPTIONS, max_regions=6, n_seeds=30, workers=1)
    m = build_map(get_robot("planar3"), opts, rng=2)
    assert _blas_threads() == before
    t = m.report.timings_s
    cpu = {s: t[f"cpu:{s}"] for s in STAGES}
    assert all(v >= 0.0 for v in cpu.values())
    # the stages run inside the total, in this process (one worker)
    assert sum(cpu.values()) <= t["cpu:total"] + 1e-3
    assert t["cpu:total"] > 0.0 and set(STAGES) <= set(t)
