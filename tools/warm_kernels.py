"""Compile the collision kernels once (numba's on-disk cache), so that no query pays for it.

Run by ``make install``. The compiled sphere kernels (``robots/_sphere_kernels.py``) are built
by numba on their first call on a machine (~11 CPU s), then loaded from the cache (~0.3 s).
This script makes that first call: the panda7's self and world checks on 25 000 seeded
configurations in a MotionBenchMaker scene (past the 20 000 after which the sphere tests start).
It prints the CPU time; a failure here is reported and does not fail the install (the planner
then compiles on first use, or runs the numpy path when numba is missing).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np


def main() -> int:
    t0 = time.process_time()
    try:
        from tango_planner.robots import get_robot
        from tango_planner.robots.spheres import sphere_kernels
        from tango_planner.scenes import load_scene

        if sphere_kernels() is None:
            print("warm_kernels: numba not available; the numpy path is used")
            return 0
        scene_file = (Path(__file__).resolve().parents[1] / "data" / "mbm" / "panda"
                      / "table_pick" / "scene0001.yaml")
        robot = get_robot("panda7").with_scene(load_scene(scene_file))
        q = np.random.default_rng(0).uniform(robot.lower, robot.upper, (25_000, robot.dof))
        for chunk in np.array_split(q, 5):
            robot.in_collision(chunk)
    except Exception as exc:  # noqa: BLE001 - a warm-up only: report, never fail the install
        print(f"warm_kernels: skipped ({type(exc).__name__}: {exc})")
        return 0
    print(f"warm_kernels: collision kernels compiled and cached "
          f"({time.process_time() - t0:.1f} CPU s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
