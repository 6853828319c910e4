"""`tango bench seeds`: median [min – max] aggregation over seeds."""

from __future__ import annotations

import argparse

from tango_planner.bench.seeds import report, span


def test_span_median_and_range() -> None:
    assert span([3.0, 1.0, 2.0], "f0") == "2 [1 – 3]"
    assert span([0.5, 0.5], "pct") == "50 %"
    assert span([None, float("nan")], "g3") == "–"
    assert span([0.25, None, 0.75, 1.0], "pct") == "75 % [25 % – 100 %]"


def _run(seed: int, regions: int, success: float, pdf: float) -> dict:
    return {
        "seed": seed, "build_wall_s": 1.0 + seed,
        "info": {"n_regions": regions, "n_edges": 2 * regions, "coverage": 0.9},
        "query": {"summary": {"success_rate": success, "recheck_pass_rate": 1.0,
                              "query_ms_p10_median_p90_max": [1.0, 2.0 + seed, 9.0, 20.0]}},
        "plan": {"summary": {"tango": {"label": "TANGO", "success_rate": 1.0,
                                       "pdf_score": {"median": pdf}},
                             "rrt": {"label": "RRT", "success_rate": 1.0,
                                     "pdf_score": {"median": pdf / 2}}},
                 "comparisons": [{"b": "rrt", "fraction_higher": 0.7 + 0.1 * seed,
                                  "n_higher": 7, "n_both": 10, "n_equal": seed}]},
    }


def test_report_aggregates_over_seeds() -> None:
    args = argparse.Namespace(robot="planar3", pairs=10, planners=None)
    md = report([_run(0, 20, 1.0, 0.02), _run(1, 30, 0.9, 0.04), _run(2, 25, 0.95, 0.03)],
                args, "machine: test")
    assert "| regions" in md and "25 [20 – 30]" in md
    assert "50 [40 – 60]" in md                      # edges
    assert "95 % [90 % – 100 %]" in md               # query success
    assert "0.03 [0.02 – 0.04]" in md                # TANGO PDF score
    assert "0.015 [0.01 – 0.02]" in md               # RRT PDF score
    assert "80 % [70 % – 90 %]" in md                # TANGO higher vs RRT
    assert "9 [8 – 10]" in md                        # pairs not tied
    assert "78 % [70 % – 88 %]" in md                # higher of not tied: 7/10, 7/9, 7/8
