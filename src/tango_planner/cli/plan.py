"""``tango plan MAP --start .. --goal ..``: one planning query on a map."""

from __future__ import annotations

import argparse
from typing import Any


def register(sub: Any) -> None:
    p = sub.add_parser("plan", help="plan a verified, time-parameterized path on a map")
    p.add_argument("map", help="map file written by 'tango build'")
    p.add_argument("--start", help="start configuration, e.g. '0.1,-0.5,1.2'")
    p.add_argument("--goal", help="goal configuration")
    p.add_argument("--queries", metavar="FILE.jsonl",
                   help="batch: one JSON object per line ({\"start\": [..], \"goal\": [..], "
                        "\"id\": ..}; '-' = stdin), one JSON result per line out")
    p.add_argument("--out", metavar="FILE", help="with --queries: write the results here "
                   "instead of stdout")
    p.add_argument("--no-fallback", action="store_true",
                   help="answer from the region graph only (no verified RRT-Connect fallback "
                        "when the graph misses the query)")
    p.add_argument("--cost", choices=["length", "energy"], default="length",
                   help="edge cost: Euclidean length (default) or squared length")
    p.add_argument("--solver", choices=["restriction", "gcs-relaxation"], default="restriction",
                   help="fast convex-restriction search (default) or Drake's relaxation + "
                        "rounding (small maps only)")
    p.add_argument("--smooth", action="store_true",
                   help="Bézier trajectory through the regions (Drake GcsTrajectoryOptimization)")
    p.add_argument("--blend", action="store_true",
                   help="blend corners inside the regions instead of stopping at each vertex")
    p.add_argument("--clearance", type=float, default=0.5,
                   help="keep crossing points this fraction of a region's Chebyshev radius away "
                        "from its faces (0 = exact shortest path; default 0.5)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--trajectory", metavar="CSV", help="write t, q1..qn, p to a CSV file")
    p.add_argument("--plot", metavar="PNG", help="write a figure of the trajectory and p(t)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from tango_planner.cli._common import parse_vector, print_json
    from tango_planner.errors import InputError
    from tango_planner.mapping import load_map
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.plan import PlanOptions
    from tango_planner.planning.session import Planner
    from tango_planner.planning.trajectory import TrajectoryOptions

    one = args.start is not None or args.goal is not None
    if (args.queries is not None and one) or (args.queries is None and (
            args.start is None or args.goal is None)):
        raise InputError("give either --start and --goal, or --queries FILE.jsonl")
    if args.queries is None and args.out:
        raise InputError("--out goes with --queries (use --json and a redirect otherwise)")
    m = load_map(args.map)
    opts = PlanOptions(cost=args.cost, solver=args.solver, smooth=args.smooth,
                       clearance=args.clearance,
                       trajectory=TrajectoryOptions(method="blend" if args.blend else "stop"))
    planner = Planner(m, opts, FallbackOptions(enabled=not args.no_fallback))
    if args.queries is not None:
        planner.warm_query()
        return _batch(args, planner)
    start = parse_vector(args.start, "start")
    goal = parse_vector(args.goal, "goal")
    res = planner.plan(start, goal)
    if res.success and res.trajectory is not None:
        traj = res.trajectory
        p = m.density(traj.positions)
        if args.trajectory:
            header = "t," + ",".join(m.robot.joint_names) + ",p"
            np.savetxt(args.trajectory, np.column_stack([traj.times, traj.positions, p]),
                       delimiter=",", header=header, comments="", fmt="%.9g")
        if args.plot:
            _plot(args.plot, traj.times, traj.positions, p, m.safe_set.tau, m.robot.joint_names,
                  res.waypoints.shape[0])
    if args.json:
        print_json({"robot": m.robot.name, **res.to_json()})
    else:
        print(f"{res.status}: {res.message}")
        if res.success:
            t = res.trajectory
            print(f"waypoints {res.waypoints.shape[0]}, path length {res.path_length:.4f} rad, "
                  f"cost {res.cost:.4f}"
                  + (f" (lower bound {res.lower_bound:.4f})" if res.lower_bound is not None else "")
                  + f", regions {list(res.regions)}")
            if t is not None:
                print(f"trajectory {t.duration_s:.3f} s ({t.method}), PDF score "
                      f"{res.pdf_score:.4g} (τ = {m.safe_set.tau:.4g}), max |q̇|/v "
                      f"{t.max_vel_ratio:.3f}, max |q̈|/a {t.max_acc_ratio:.3f}")
            if res.fallback:
                print(f"fallback: {res.fallback} (the region graph said {res.graph_status})")
            print(f"plan time {1e3 * res.plan_time_s:.1f} ms "
                  f"(attach {res.attached}, {res.n_repairs} repairs)")
            for i, w in enumerate(res.waypoints):
                print(f"  q{i}: " + ", ".join(f"{v:.4f}" for v in w))
    return 0 if res.success else 1


def _batch(args: argparse.Namespace, planner: Any) -> int:
    import os
    import sys

    from tango_planner.cli._batch import run_batch
    from tango_planner.errors import InputError

    if args.trajectory or args.plot:
        raise InputError("--trajectory/--plot are for one query, not with --queries")
    if args.queries != "-" and not os.path.isfile(args.queries):
        raise InputError(f"queries file {args.queries!r} does not exist")
    try:
        out = open(args.out, "w", encoding="utf-8") if args.out else sys.stdout
    except OSError as exc:
        raise InputError(f"cannot write {args.out!r}: {exc.strerror}") from None
    try:
        n, solved, invalid = run_batch(planner, args.queries, out)
    finally:
        if args.out:
            out.close()
    sys.stderr.write(f"tango plan: {n} queries, {solved} solved ({planner.n_fallbacks} by the "
                     f"fallback), {invalid} invalid\n")
    return 0 if solved == n else 1


def _plot(path: str, times: Any, positions: Any, p: Any, tau: float, names: Any,
          n_waypoints: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for j, name in enumerate(names):
        a1.plot(times, positions[:, j], label=name)
    a1.set_ylabel("joint position [rad]")
    a1.legend(fontsize=8, ncol=2)
    a1.set_title(f"TANGO trajectory ({n_waypoints} waypoints)")
    a2.plot(times, p, color="black", label="true p(q(t))")
    a2.axhline(tau, color="red", ls="--", label=f"τ = {tau:.3g}")
    a2.set_ylabel("density p")
    a2.set_xlabel("time [s]")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
