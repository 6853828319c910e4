"""Build a map with each stage's CPU seconds recorded, on whatever source tree is on PYTHONPATH.

It patches ``BuildProgress.stage`` to time each stage with ``time.process_time`` (what the
build's own ``cpu:<stage>`` timings do since issue 26), so that code from before that change
reports the same figures. Writes the CPU per stage, the total, the wall timings and the map's
region inequalities, edges and edge centres (to compare two builds exactly) as JSON.

Usage: ``PYTHONPATH=SRC python tools/stage_cpu_build.py ROBOT SEED OUT.json`` (``--workers 1``).
"""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import tango_planner.mapping._progress as progress
from tango_planner.mapping import BuildOptions, build_map
from tango_planner.robots import get_robot


def main() -> int:
    robot, seed, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    cpu: dict[str, float] = {}
    original = progress.BuildProgress.stage

    @contextmanager
    def stage(self: Any, name: str) -> Iterator[None]:
        c0 = time.process_time()
        with original(self, name):
            yield
        cpu[name] = time.process_time() - c0

    progress.BuildProgress.stage = stage  # type: ignore[method-assign]
    c0 = time.process_time()
    m = build_map(get_robot(robot), BuildOptions(workers=1), rng=seed)
    total = time.process_time() - c0
    wall = {k: v for k, v in m.report.timings_s.items() if not k.startswith("cpu:")}
    with open(out, "w") as fh:
        json.dump({"cpu": cpu, "cpu_total": total, "wall": wall,
                   "regions": [[r.polytope.A.tolist(), r.polytope.b.tolist()] for r in m.regions],
                   "edges": m.graph.edges.tolist(), "centers": m.graph.centers.tolist()}, fh)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
