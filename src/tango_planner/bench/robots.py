"""``tango bench robots``: batched Jacobians, densities and self-collision vs per-config pinocchio.

For each robot it times, in the same process and on the same uniform samples (fixed seed):

* **Jacobians/s**: our batched numpy chain (``robot.jacobian``) vs a Python loop of pinocchio's
  ``computeFrameJacobian(..., LOCAL_WORLD_ALIGNED)`` (FK included), the usual way to get one;
* **densities/s**: ``make_density(robot).evaluate`` (batched) vs a per-configuration loop of a
  pinocchio Jacobian + ``numpy.linalg.eigvalsh`` of ``J Jᵀ`` + ξ and ``p``;
* **self-collision checks/s** (robots with a collision model): our batched pinocchio/coal pool
  (1 and 2 C++ threads) vs a Python loop of ``pinocchio.computeCollisions``;

* **world-collision checks/s** (with ``--scene FILE``, robots with a collision model): the
  robot's geometry against the scene's objects (:meth:`Robot.with_scene
  <tango_planner.robots.Robot.with_scene>`), exact pool vs the capsule/box pre-filter + pool
  vs the default sphere-first check (:mod:`tango_planner.robots.spheres`), vs a Python loop of
  ``pinocchio.computeCollisions`` over the same (robot, object) pairs, with the fraction the
  spheres decide alone;

and reports medians over ``--runs`` runs (after one warm-up; process CPU time), the largest
disagreement between the two sides (they must agree), the fraction of uniform samples in
self-collision and σ auto. Per-configuration loops run on a subset (``--loop-n``) because
they are slow; rates are per configuration either way. The planar arm has no pinocchio model
of its own, so one is built here with the same link lengths (unit links along ``x``, revolute
``z`` joints).
"""

from __future__ import annotations

import argparse
import functools
import statistics
import time
from collections.abc import Callable
from typing import Any

DESCRIPTION = "Jacobians/s, densities/s, self-collision checks/s: batched vs per-config pinocchio"

__all__ = ["DESCRIPTION", "add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Register the benchmark's options."""
    parser.add_argument("--robot", default="panda4",
                        help="comma-separated built-in robots (default panda4; e.g. "
                        "panda4,planar3)")
    parser.add_argument("--n", type=int, default=100_000,
                        help="configurations per batched run (default 100000)")
    parser.add_argument("--loop-n", type=int, default=5000,
                        help="configurations per run of the per-config loops (default 5000)")
    parser.add_argument("--collision-n", type=int, default=20_000,
                        help="configurations per batched collision run (default 20000)")
    parser.add_argument("--threads", default="1,2",
                        help="C++ thread counts for the batched collision check (default 1,2)")
    parser.add_argument("--scene", metavar="FILE", default=None,
                        help="also time world-collision checks against this scene (MoveIt "
                        "planning-scene or tango scene YAML, e.g. a MotionBenchMaker "
                        "sceneNNNN.yaml); robots without collision geometry skip it")
    parser.add_argument("--runs", type=int, default=5, help="timed runs per row (median, ≥1)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the uniform samples")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _interleaved(fns: list[Callable[[], Any]], runs: int) -> list[list[float]]:
    """Process CPU times of ``runs`` rounds, each round timing every function once in turn.

    CPU time (``time.process_time``, every thread of the process) holds on a shared, loaded
    machine and counts what the cores spend (a 2-thread check is charged both threads);
    interleaving makes the remaining effects of load (caches) hit all sides alike (one warm-up
    each).
    """
    for fn in fns:
        fn()
    times: list[list[float]] = [[] for _ in fns]
    for _ in range(runs):
        for k, fn in enumerate(fns):
            t0 = time.process_time()
            fn()
            times[k].append(max(time.process_time() - t0, 1e-9))
    return times


def _planar_pin_model(robot: Any) -> Any:
    """A pinocchio model of a planar n-R arm with the robot's link lengths (TCP frame ``tip``)."""
    import numpy as np
    import pinocchio as pin

    lengths = robot.kinematics.link_lengths
    model = pin.Model()
    parent = 0
    offset = 0.0
    for i, name in enumerate(robot.joint_names):
        placement = pin.SE3(np.eye(3), np.array([offset, 0.0, 0.0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, name)
        offset = float(lengths[i])
    model.addFrame(pin.Frame("tip", parent, pin.SE3(np.eye(3), np.array([offset, 0.0, 0.0])),
                             pin.FrameType.OP_FRAME))
    return model


def _pin_model(robot: Any) -> Any:
    coll = robot.collision
    if coll is not None and hasattr(coll, "model"):
        return coll.model
    if robot.spec.kind == "planar" or robot.name.startswith("planar"):
        return _planar_pin_model(robot)
    import pinocchio as pin

    from tango_planner.robots.urdf import panda_files

    urdf, _, _ = panda_files()  # panda without collision model: rebuild the reduced model
    full = pin.buildModelFromUrdf(str(urdf))
    q_ref = pin.neutral(full)
    for name, value in robot.locked:
        q_ref[full.joints[full.getJointId(name)].idx_q] = value
    return pin.buildReducedModel(full, [full.getJointId(n) for n, _ in robot.locked], q_ref)


def _bench_robot(name: str, args: argparse.Namespace) -> dict[str, Any]:
    import numpy as np
    import pinocchio as pin

    from tango_planner.metrics.density import auto_sigma, make_density
    from tango_planner.robots import get_robot

    robot = get_robot(name)
    rng = np.random.default_rng(args.seed)
    q = rng.uniform(robot.lower, robot.upper, size=(args.n, robot.dof))
    q_loop = q[: args.loop_n]
    model = _pin_model(robot)
    data = model.createData()
    fid = model.getFrameId(robot.tcp_frame)
    m = robot.kinematics.n_task
    rows: list[dict[str, Any]] = []

    def rate(times: list[float], n: int) -> float:
        return n / statistics.median(times)

    # pinocchio's planar Jacobian is 3-D; a planar arm in the xy plane uses rows x, y
    def pin_jac(qi: Any) -> Any:
        return pin.computeFrameJacobian(model, data, qi, fid, pin.LOCAL_WORLD_ALIGNED)[:m]

    # ---------------------------------------------------------------- Jacobians
    t_ours, t_pin = _interleaved(
        [lambda: robot.jacobian(q), lambda: [pin_jac(qi) for qi in q_loop]], args.runs
    )
    diff = float(np.abs(robot.jacobian(q_loop) - np.array([pin_jac(qi) for qi in q_loop])).max())
    rows.append({"what": "Jacobians/s", "ours": rate(t_ours, args.n),
                 "peer": rate(t_pin, len(q_loop)),
                 "peer_name": "pinocchio computeFrameJacobian loop",
                 "max_abs_diff": diff})

    # one configuration per call: the fixed cost of a batched call (callers should batch)
    q_one = [qi[None] for qi in q_loop[: max(1, len(q_loop) // 20)]]
    t_one, t_pin1 = _interleaved(
        [lambda: [robot.jacobian(qi) for qi in q_one],
         lambda: [pin_jac(qi[0]) for qi in q_one]], args.runs
    )
    rows.append({"what": "Jacobians/s, one configuration per call", "ours": rate(t_one, len(q_one)),
                 "peer": rate(t_pin1, len(q_one)),
                 "peer_name": "pinocchio computeFrameJacobian loop", "max_abs_diff": diff})

    # ---------------------------------------------------------------- densities
    density = make_density(robot)
    sigma = density.sigma

    def density_loop() -> Any:
        out = np.empty(len(q_loop))
        for i, qi in enumerate(q_loop):
            jac = pin_jac(qi)
            lam = np.maximum(np.linalg.eigvalsh(jac @ jac.T), 1e-300)
            xi = float(np.sum(np.log(lam / (sigma * sigma)) ** 2))
            out[i] = np.exp(-density.gamma * xi)
        return out

    t_ours, t_loop = _interleaved([lambda: density.evaluate(q), density_loop], args.runs)
    p_ours = density(q_loop)
    p_loop = density_loop()
    rows.append({"what": "densities/s (ξ, p)", "ours": rate(t_ours, args.n),
                 "peer": rate(t_loop, len(q_loop)),
                 "peer_name": "pinocchio J + eigvalsh loop",
                 "max_abs_diff": float(np.abs(p_ours - p_loop).max())})

    # ---------------------------------------------------------------- self-collision
    frac = None
    filter_pass = None
    coll = robot.collision
    if coll is not None:
        from tango_planner.robots.collision import PinocchioCollision

        assert isinstance(coll, PinocchioCollision)
        qc = q[: args.collision_n]
        q_cl = q[: min(args.loop_n, args.collision_n)]
        ref = coll.in_collision_loop(q_cl)
        exact_all = coll.in_collision_exact(qc)
        frac = float(coll.in_collision(q).mean())
        if coll.filter is not None:
            passed = np.mean(np.concatenate([
                coll.filter.maybe_colliding(qc[s : s + coll.chunk])
                for s in range(0, len(qc), coll.chunk)
            ]))
            filter_pass = float(passed)
        variants: list[tuple[str, Any, int]] = [("exact pool, no pre-filter, 1 thread", None, 1)]
        variants += [
            (f"capsule pre-filter + pool, {nt} threads" if nt > 1 else
             "capsule pre-filter + coal on candidate pairs, 1 thread", coll.kinematics, nt)
            for nt in [int(t) for t in args.threads.split(",") if t.strip()]
        ]
        models = [
            PinocchioCollision(coll.model, coll.geom_model, kinematics=kin, n_threads=nt)
            for _, kin, nt in variants
        ]
        checks: list[Callable[[], Any]] = [lambda: coll.in_collision_loop(q_cl)]
        checks += [functools.partial(m_.in_collision, qc) for m_ in models]
        t_loop, *t_variants = _interleaved(checks, args.runs)
        for (label, _, _), model_t, t_ours in zip(variants, models, t_variants, strict=True):
            mismatch = int(np.sum(model_t.in_collision(q_cl) != ref))
            mismatch += int(np.sum(model_t.in_collision(qc) != exact_all))
            rows.append({"what": f"self-collision checks/s ({label})",
                         "ours": rate(t_ours, len(qc)), "peer": rate(t_loop, len(q_cl)),
                         "peer_name": "pinocchio computeCollisions loop",
                         "max_abs_diff": float(mismatch)})
    world = _bench_world(robot, q, args, rate) if coll is not None and args.scene else None
    if world is not None:
        rows += world.pop("rows")
    return {
        "robot": robot.name,
        "dof": robot.dof,
        "world": world,
        "n": args.n,
        "loop_n": len(q_loop),
        "runs": args.runs,
        "seed": args.seed,
        "sigma_auto": float(auto_sigma(robot)),
        "collision_pairs": None if coll is None else coll.n_pairs,
        "self_collision_fraction": frac,
        "prefilter_pass_fraction": filter_pass,
        "collision_n": None if coll is None else min(args.collision_n, args.n),
        "rows": rows,
    }


def _bench_world(robot: Any, q: Any, args: argparse.Namespace,
                 rate: Callable[[list[float], int], float]) -> dict[str, Any]:
    """World-collision rows: exact pool vs pre-filter + pool vs the computeCollisions loop."""
    import numpy as np

    from tango_planner.robots.world import WorldCollision
    from tango_planner.scenes import load_scene

    scene = load_scene(args.scene, base_frame=robot.base_frame)
    ws = robot.with_scene(scene)
    world = ws.world
    assert isinstance(world, WorldCollision)
    qc = q[: args.collision_n]
    q_cl = q[: min(args.loop_n, args.collision_n)]
    ref = world.in_collision_loop(q_cl)
    exact_all = world.in_collision_exact(qc)
    maybe = world.maybe_colliding(qc)
    hidden = int(np.sum(exact_all & ~maybe))
    threads = [int(t) for t in args.threads.split(",") if t.strip()]
    # (label, threads, filter: "none" | "capsules" | "spheres")
    variants = [("exact pool, no pre-filter, 1 thread", 1, "none")]
    variants += [(f"capsule/box pre-filter + pool, {nt} thread{'s' if nt > 1 else ''}", nt,
                  "capsules") for nt in threads]
    variants.append(("sphere-first + capsules + coal on candidate pairs, 1 thread (default)",
                     1, "spheres"))
    from tango_planner.robots.collision import PinocchioCollision

    coll = robot.collision
    assert isinstance(coll, PinocchioCollision)
    models = []
    for _, nt, filt in variants:
        m = WorldCollision(coll, scene, n_threads=nt, sphere_first=filt == "spheres")
        if filt == "none":
            m.filter = None
        if filt == "capsules":
            m.per_pair = False  # the check as it was before the sphere test
        if m.sphere_filter is not None and m.sphere_filter.available:
            m.sphere_filter.grid  # noqa: B018  (built now: a steady-state rate, not a cold one)
        models.append(m)
    decided = None
    if world.sphere_filter is not None and world.sphere_filter.available:
        s_maybe, s_sure = world.sphere_filter.classify(qc)
        hidden_spheres = int(np.sum(exact_all & ~s_maybe)) + int(np.sum(s_sure & ~exact_all))
        decided = float(np.mean(~s_maybe | s_sure))
        hidden += hidden_spheres
    checks: list[Callable[[], Any]] = [lambda: world.in_collision_loop(q_cl)]
    checks += [functools.partial(m_.in_collision, qc) for m_ in models]
    checks.append(functools.partial(ws.in_collision, qc))
    checks.append(functools.partial(robot.in_collision, qc))
    t_loop, *t_rest = _interleaved(checks, args.runs)
    t_variants, t_any, t_self = t_rest[:-2], t_rest[-2], t_rest[-1]
    rows = []
    for (label, _, _), model_t, t_ours in zip(variants, models, t_variants, strict=True):
        mismatch = int(np.sum(model_t.in_collision(q_cl) != ref))
        mismatch += int(np.sum(model_t.in_collision(qc) != exact_all))
        rows.append({"what": f"world-collision checks/s ({label})",
                     "ours": rate(t_ours, len(qc)), "peer": rate(t_loop, len(q_cl)),
                     "peer_name": "pinocchio computeCollisions loop (world pairs)",
                     "max_abs_diff": float(mismatch)})
    any_ref = robot.in_collision(q_cl) | ref
    rows.append({"what": "any collision checks/s (self, then world; robot.in_collision)",
                 "ours": rate(t_any, len(qc)), "peer": rate(t_self, len(qc)),
                 "peer_name": "self-collision only (same batch)",
                 "max_abs_diff": float(np.sum(ws.in_collision(q_cl) != any_ref))})
    return {
        "scene": scene.summary(),
        "world_pairs": world.n_pairs,
        "world_collision_fraction": float(exact_all.mean()),
        "prefilter_pass_fraction": float(maybe.mean()),
        "prefilter_hidden": hidden,
        "spheres_decided_fraction": decided,
        "rows": rows,
    }


def _ratio(x: float) -> str:
    return f"{x:.1f}×" if x >= 1 else f"{x:.2g}×"


def run(args: argparse.Namespace) -> int:
    """Run the benchmark and print a Markdown table (or JSON); returns the exit code."""
    from tango_planner._format import format_table, print_json
    from tango_planner.errors import ConfigError
    from tango_planner.studies.machine import machine_info, machine_line

    if args.runs < 1 or args.n < 1 or args.loop_n < 1 or args.collision_n < 1:
        raise ConfigError("--runs, --n, --loop-n and --collision-n must be >= 1")
    results = [_bench_robot(r.strip(), args) for r in args.robot.split(",") if r.strip()]
    if args.json:
        print_json({"machine": machine_info(), "results": results})
        return 0
    for res in results:
        print(f"### {res['robot']} ({res['dof']} dof), σ auto = {res['sigma_auto']:.4f} m"
              + ("" if res["collision_pairs"] is None
                 else f", {res['collision_pairs']} collision pairs"))
        table = []
        for row in res["rows"]:
            table.append([
                row["what"], f"{row['ours']:,.0f}", f"{row['peer']:,.0f}",
                _ratio(row["ours"] / row["peer"]), row["peer_name"],
                ("mismatches " + f"{row['max_abs_diff']:.0f}") if "collision" in row["what"]
                else f"{row['max_abs_diff']:.1e}",
            ])
        print(format_table(["quantity", "ours (batched)", "peer (per config)", "speed-up",
                            "peer", "agreement (max |Δ|)"], table))
        if res["self_collision_fraction"] is not None:
            print(f"self-collision fraction of {res['n']} uniform samples (seed {res['seed']}): "
                  f"{100 * res['self_collision_fraction']:.2f} %")
        w = res.get("world")
        if w is not None:
            print(f"scene {w['scene']['name']} ({w['scene']['n_objects']} objects, "
                  f"{w['world_pairs']} robot-object pairs): world collision in "
                  f"{100 * w['world_collision_fraction']:.2f} % of {res['collision_n']} uniform "
                  f"samples; the pre-filter passes {100 * w['prefilter_pass_fraction']:.2f} % "
                  f"to coal and hides or invents {w['prefilter_hidden']} collisions (exact: 0)"
                  + ("" if w["spheres_decided_fraction"] is None else
                     f"; the spheres alone decide {100 * w['spheres_decided_fraction']:.1f} %"))
        if res["prefilter_pass_fraction"] is not None:
            print(f"configurations the capsule pre-filter cannot prove free (sent to coal): "
                  f"{100 * res['prefilter_pass_fraction']:.2f} %; batched collision n = "
                  f"{res['collision_n']}; mismatches = vs the loop on its subset + vs the "
                  "unfiltered pool on all")
        print(f"rates per process CPU second, medians of {res['runs']} interleaved runs (after "
              f"one warm-up); batched n = "
              f"{res['n']}, per-config loops n = {res['loop_n']}")
        print()
    print(machine_line())
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point for ``python -m tango_planner.bench.robots``."""
    parser = argparse.ArgumentParser(prog="python -m tango_planner.bench.robots",
                                     description=DESCRIPTION)
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
