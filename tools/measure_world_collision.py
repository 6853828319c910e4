"""CPU-time rates of world collision for panda7 in MotionBenchMaker scenes (one thread).

Usage: PYTHONPATH=src python tools/measure_world_collision.py [MBM_DIR] [N]
(MBM_DIR defaults to data/mbm/panda of the repository.)

Process CPU time (not wall time), so the figures hold on a shared, loaded machine: world check
(pre-filter + exact), exact pool without the filter, the per-configuration computeCollisions
loop, self-collision, and any collision (self, then world), on N uniform samples (seed 0); and
that the three world checks agree exactly.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from tango_planner.robots import get_robot
from tango_planner.scenes import load_scene


def _rate(fn, n: int) -> float:
    t = time.process_time()
    fn()
    return n / max(time.process_time() - t, 1e-9)


def main() -> None:
    default = Path(__file__).resolve().parents[1] / "data" / "mbm" / "panda"
    mbm = Path(sys.argv[1]) if len(sys.argv) > 1 else default
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 20000
    base = get_robot("panda7")
    q = np.random.default_rng(0).uniform(base.lower, base.upper, size=(n, 7))
    n_ex, n_loop = min(n, 5000), min(n, 2000)
    print("| scene | objects | world (filter + exact) /s | exact pool /s | loop /s | self /s "
          "| any /s | colliding | sent to coal | agree |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for sc in ("table_pick", "bookshelf_tall", "cage", "box"):
        robot = base.with_scene(load_scene(mbm / sc / "scene0001.yaml"))
        w = robot.world
        w.in_collision(q[:100])  # warm-up
        r_f = _rate(lambda: w.in_collision(q), n)  # noqa: B023
        r_e = _rate(lambda: w.in_collision_exact(q[:n_ex]), n_ex)  # noqa: B023
        r_l = _rate(lambda: w.in_collision_loop(q[:n_loop]), n_loop)  # noqa: B023
        r_s = _rate(lambda: robot.self_collision(q), n)  # noqa: B023
        r_a = _rate(lambda: robot.in_collision(q), n)  # noqa: B023
        flags = w.in_collision(q)
        agree = (np.array_equal(flags[:n_ex], w.in_collision_exact(q[:n_ex]))
                 and np.array_equal(flags[:n_loop], w.in_collision_loop(q[:n_loop])))
        print(f"| {sc} 0001 | {len(w.scene)} | {r_f:,.0f} | {r_e:,.0f} | {r_l:,.0f} | {r_s:,.0f} "
              f"| {r_a:,.0f} | {flags.mean():.1%} | {w.maybe_colliding(q).mean():.1%} "
              f"| {agree} |")


if __name__ == "__main__":
    main()
