"""RSS and CPU time of a large scene: ``with_scene``, then one batch of collision checks.

Usage: PYTHONPATH=src python tools/measure_scene_memory.py [N_OBJECTS] [N_CONFIGS]

N_OBJECTS (default 10 000) primitives, half 1 cm-radius spheres and half 2 cm boxes, uniform over
6 × 6 × 2 m around panda7 (seed 0); then ``robot.in_collision`` of N_CONFIGS (default 2 000)
uniform configurations. Prints the RSS after each step and the process's peak RSS; CPU seconds
are process time.
"""

from __future__ import annotations

import resource
import sys
import time

import numpy as np

from tango_planner.robots import get_robot
from tango_planner.scenes import Box, Pose, Scene, Sphere


def _rss_mb() -> float:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS"):
                return int(line.split()[1]) / 1024
    return float("nan")


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    n_q = int(sys.argv[2]) if len(sys.argv) > 2 else 2_000
    base = get_robot("panda7")
    rng = np.random.default_rng(0)
    centres = rng.uniform([-3.0, -3.0, 0.0], [3.0, 3.0, 2.0], size=(n, 3))
    scene = Scene(tuple(
        Sphere(f"s{i}", pose=Pose(c), radius=0.01) if i % 2
        else Box(f"b{i}", pose=Pose(c), size=[0.02, 0.02, 0.02])
        for i, c in enumerate(centres)))
    print(f"{n} objects: RSS {_rss_mb():.0f} MB after the scene")
    t = time.process_time()
    robot = base.with_scene(scene)
    print(f"with_scene: {time.process_time() - t:.1f} CPU s, RSS {_rss_mb():.0f} MB")
    q = rng.uniform(base.lower, base.upper, size=(n_q, base.dof))
    t = time.process_time()
    hit = robot.in_collision(q)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"in_collision({n_q}): {time.process_time() - t:.1f} CPU s, {hit.mean():.1%} "
          f"colliding, RSS {_rss_mb():.0f} MB, peak RSS {peak:.0f} MB")


if __name__ == "__main__":
    main()
