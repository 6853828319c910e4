"""RSS and CPU time of a large scene: ``with_scene``, then one batch of collision checks.

Usage: PYTHONPATH=src python tools/measure_scene_memory.py [N_OBJECTS] [N_CONFIGS] [MAP [PAIRS]]

N_OBJECTS (default 10 000) primitives, half 1 cm-radius spheres and half 2 cm boxes, uniform over
6 × 6 × 2 m around panda7 (seed 0); then ``robot.in_collision`` of N_CONFIGS (default 2 000)
uniform configurations. Prints the RSS after each step and the process's peak RSS; CPU seconds
are process time. With MAP (a robot-only panda7 map): PAIRS (default 5) full queries in the
scene (``Planner.plan(..., scene=)``: the map's view, the graph, repairs, the fallback),
seeded random pairs whose endpoints are free in it; each answer re-checked at 0.005 rad with
the scene's exact collision checks.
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
    if len(sys.argv) > 3:
        _plans(scene, sys.argv[3], int(sys.argv[4]) if len(sys.argv) > 4 else 5, rng)


def _plans(scene: Scene, path: str, n_pairs: int,
           rng: np.random.Generator) -> None:
    from tango_planner.mapping import load_map
    from tango_planner.planning import Planner
    from tango_planner.planning.verify import densify

    m = load_map(path)
    safe = m.safe_set
    planner = Planner(m)
    seen = m.robot.with_scene(scene)
    n_ok = 0
    free: list[np.ndarray] = []
    while len(free) < 2 * n_pairs:  # batched draws: in a dense scene few configurations are free
        q = rng.uniform(m.robot.lower, m.robot.upper, size=(2000, m.robot.dof))
        q = q[safe(q)]
        free += list(q[~seen.in_collision(q)])
    for k in range(n_pairs):
        q = np.stack([free[2 * k], free[2 * k + 1]])
        t = time.process_time()
        res = planner.plan(q[0], q[1], scene=scene)
        dt = time.process_time() - t
        ok = "-"
        if res.success:
            dense = densify(res.waypoints, 0.005)
            free = not seen.in_collision(dense).any() and bool(safe.density(dense).min()
                                                               >= safe.tau)
            ok = "free" if free else "COLLIDES"
            n_ok += free
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(f"pair {k}: {res.status} (fallback {res.fallback}), {dt:.1f} CPU s, re-check "
              f"{ok}, peak RSS {peak:.0f} MB", flush=True)
    print(f"{n_ok} of {n_pairs} solved and free at the 0.005 rad re-check")


if __name__ == "__main__":
    main()
