"""CPU-time rates of world (+ self) collision in MotionBenchMaker scenes, one thread, side by side.

Usage::

    PYTHONPATH=src python tools/measure_world_collision.py [--robot panda7] [--n 20000]
        [--near 400] [--runs 3] [SCENE_YAML ...]

(default scenes: problem 0001 of every scenario in data/mbm/panda of the repository; then a
table of self-collision alone, on uniform and on self-near-contact configurations.)

Process CPU time (``time.process_time``: all threads of the process, so the figures hold on a
shared, loaded machine and count what a core spends), medians of ``--runs`` interleaved runs
after one warm-up, the robot's collision model on one C++ thread. For each scene, on ``--n``
uniform samples (seed 0) and on near-contact configurations (bisection between free and
colliding samples to ~1e-5 rad, ``--near`` of them), the configurations per second of

* ``exact``: the world's coal narrow phase on every pair of every configuration (C++ pool);
* ``world: capsules+pool``: the capsule/box pre-filter, then the pool on every pair of what it
  cannot prove free (the world check before any sphere test);
* ``world: main``: the world check of main at d000738 (the numpy sphere test, the capsule
  filter on what it leaves undecided, coal on the remaining candidate pairs);
* ``world: now``: the default world check (the compiled sphere kernels with their
  (geometry, object) pass, then the same capsule filter and coal);
* ``self: main``: self-collision as on main (capsules, coal on their candidate pairs);
* ``self: now``: the default self check (the compiled sphere kernel with its separating
  planes, then capsules, then coal), from the first call (``spheres_after = 0``);
* ``any``: self-collision, then the world on the self-free ones (``robot.in_collision``), as on
  main and now;

with the collisions each one misses and invents against the exact checks (must be 0), the
fraction of configurations in any collision, and the fractions the world and self sphere
tests decide without coal.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from tango_planner.robots import get_robot
from tango_planner.robots.collision import PinocchioCollision
from tango_planner.robots.world import WorldCollision
from tango_planner.scenes import load_scene

MBM = Path(__file__).resolve().parents[1] / "data" / "mbm" / "panda"


def _cpu_rates(fns: list[Callable[[], Any]], n: int, runs: int) -> list[float]:
    """Configurations per CPU second of each function (median of interleaved runs)."""
    for fn in fns:
        fn()
    times: list[list[float]] = [[] for _ in fns]
    for _ in range(runs):
        for k, fn in enumerate(fns):
            t0 = time.process_time()
            fn()
            times[k].append(time.process_time() - t0)
    return [n / max(statistics.median(t), 1e-9) for t in times]


def _near_contact(check: Callable[[np.ndarray], np.ndarray], q: np.ndarray, n: int,
                  rng: np.random.Generator, iters: int = 17) -> np.ndarray:
    """``n`` configurations next to a contact (half free, half colliding) by bisection."""
    hit = check(q)
    if hit.all() or not hit.any():
        return q[:0]
    a = q[~hit][rng.integers(0, int((~hit).sum()), n // 2)]
    b = q[hit][rng.integers(0, int(hit.sum()), n // 2)]
    for _ in range(iters):
        m = 0.5 * (a + b)
        c = check(m)
        a = np.where(c[:, None], a, m)
        b = np.where(c[:, None], m, b)
    return np.vstack([a, b])


def _self_rows(coll: PinocchioCollision, main_self: PinocchioCollision, q_rand: np.ndarray,
               args: argparse.Namespace, rng: np.random.Generator) -> None:
    """Self-collision alone (no scene) on uniform and self-near-contact configurations: the
    exact pool, main's capsules + coal on their pairs, and the sphere-first check now."""
    print("| self-collision | configs | exact /s | main /s | now /s | in collision "
          "| no coal | missed / invented (main, now) |")
    print("|---|---|---|---|---|---|---|---|")
    q_near = _near_contact(coll.in_collision_exact, q_rand[:4000], args.near, rng)
    for label, q in (("uniform", q_rand), ("near self-contact", q_near)):
        rates = _cpu_rates([lambda q=q: coll.in_collision_exact(q),
                            lambda q=q: main_self.in_collision(q),
                            lambda q=q: coll.in_collision(q)], len(q), args.runs)
        exact = coll.in_collision_exact(q)
        assert coll.sphere_filter is not None
        sure, rows, _ = coll.sphere_filter.pair_candidates(q)
        coal = np.zeros(len(q), dtype=bool)
        coal[rows] = True
        coal &= ~sure
        m_main = f"{int(np.sum(exact & ~main_self.in_collision(q)))}/" \
                 f"{int(np.sum(main_self.in_collision(q) & ~exact))}"
        now = coll.in_collision(q)
        print(f"| {label} | {len(q)} | " + " | ".join(f"{r:,.0f}" for r in rates)
              + f" | {exact.mean():.1%} | {np.mean(~coal):.1%} | {m_main}, "
              f"{int(np.sum(exact & ~now))}/{int(np.sum(now & ~exact))} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="*", help="scene YAML files")
    parser.add_argument("--robot", default="panda7")
    parser.add_argument("--n", type=int, default=20000, help="uniform samples per scene")
    parser.add_argument("--near", type=int, default=400, help="near-contact configurations")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--self-only", action="store_true",
                        help="only the self-collision rows (no scene)")
    args = parser.parse_args()
    scenes = [Path(s) for s in args.scenes] or sorted(MBM.glob("*/scene0001.yaml"))
    print(f"load average at start: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    base = get_robot(args.robot)
    coll = base.collision
    assert isinstance(coll, PinocchioCollision) and coll.n_threads == 1
    assert coll.sphere_filter is not None
    coll.sphere_filter.spheres_after = 0  # the spheres from the first call (as after 20 000)
    # main (d000738): capsules, then coal on their candidate pairs
    main_self = PinocchioCollision(coll.model, coll.geom_model, kinematics=coll.kinematics,
                                   sphere_first=False)
    rng = np.random.default_rng(0)
    q_rand = rng.uniform(base.lower, base.upper, size=(args.n, base.dof))
    if args.self_only:
        scenes = []
    else:
        print("| scene | objects | configs | exact /s | world: capsules+pool /s | world: main /s "
              "| world: now /s | self: main /s | self: now /s | any: main /s | any: now /s "
              "| in collision | no coal (world, self) | missed / invented (world, self, any) |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for path in scenes:
        scene = load_scene(path, base_frame=base.base_frame)
        robot = base.with_scene(scene)
        world = robot.world
        assert isinstance(world, WorldCollision) and world.sphere_filter is not None
        old = WorldCollision(coll, scene, sphere_first=False)
        old.per_pair = False
        # main (d000738): the numpy sphere test (no kernels, no (geometry, object) pass)
        main_world = WorldCollision(coll, scene)
        assert main_world.sphere_filter is not None
        main_world.sphere_filter._kargs = None  # numpy path
        main_world.sphere_filter._collision = None
        assert world.sphere_filter.available  # the robot's cover (once per process)
        t0 = time.process_time()
        grid = world.sphere_filter.grid  # built once per scene (else after GRID_AFTER checks)
        t_grid = time.process_time() - t0
        main_world.sphere_filter._grid = grid
        q_near = _near_contact(world.in_collision_exact, q_rand[:4000], args.near, rng)
        for label, q in (("uniform", q_rand), ("near contact", q_near)):
            if len(q) == 0:
                continue
            n = len(q)

            def any_main(q: np.ndarray = q, w: WorldCollision = main_world) -> np.ndarray:
                out = main_self.in_collision(q)
                free = np.flatnonzero(~out)
                out[free] = w.in_collision(q[free])
                return out

            fns = [lambda q=q: world.in_collision_exact(q),  # noqa: B023
                   lambda q=q: old.in_collision(q),  # noqa: B023
                   lambda q=q: main_world.in_collision(q),  # noqa: B023
                   lambda q=q: world.in_collision(q),  # noqa: B023
                   lambda q=q: main_self.in_collision(q),
                   lambda q=q: coll.in_collision(q),
                   any_main,
                   lambda q=q: robot.in_collision(q)]  # noqa: B023
            rates = _cpu_rates(fns, n, args.runs)
            exact = world.in_collision_exact(q)
            exact_self = coll.in_collision_exact(q)
            exact_any = exact_self | exact
            maybe, sure = world.sphere_filter.classify(q)
            self_near = coll.sphere_filter.near_pairs(q).any(axis=0)

            def miss(flags: np.ndarray, ref: np.ndarray) -> str:
                return f"{int(np.sum(ref & ~flags))}/{int(np.sum(flags & ~ref))}"

            print(f"| {path.parent.name} {path.stem[-4:]} | {len(scene)} | {label} {n} | "
                  + " | ".join(f"{r:,.0f}" for r in rates)
                  + f" | {exact_any.mean():.1%} | {np.mean(~maybe | sure):.1%}, "
                  f"{np.mean(~self_near):.1%} | {miss(world.in_collision(q), exact)}, "
                  f"{miss(coll.in_collision(q), exact_self)}, "
                  f"{miss(robot.in_collision(q), exact_any)} |")
        print(f"|  | grid {'×'.join(str(d) for d in grid.dims)} cells of {grid.cell * 100:.1f} cm, "
              f"{grid.nbytes / 2**20:.1f} MiB, built in {t_grid:.3f} CPU s "
              + "|  " * 12 + "|")
    # after the scenes: the same allocator state as their rows (glibc's dynamic mmap threshold,
    # raised once the grids were freed, makes numpy's large temporaries ~20 % cheaper)
    _self_rows(coll, main_self, q_rand, args, rng)
    print(f"load average at end: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
