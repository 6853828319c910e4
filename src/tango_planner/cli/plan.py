"""``tango plan MAP --start .. --goal ..``: one planning query on a map."""

from __future__ import annotations

import argparse
import os
from typing import Any

from tango_planner.errors import InputError

#: Figure formats accepted by --plot (matplotlib backends available everywhere).
PLOT_SUFFIXES = (".png", ".pdf", ".svg")


def register(sub: Any) -> None:
    from tango_planner.cli._common import bounded_float

    p = sub.add_parser("plan", help="plan a verified, time-parameterized path on a map")
    p.add_argument("map", help="map file written by 'tango build'")
    p.add_argument("--start", metavar="Q", help="start joint configuration in rad, "
                   "comma-separated, one value per planned joint, e.g. '0.1,-0.5,1.2'")
    p.add_argument("--goal", metavar="Q", help="goal joint configuration in rad (as --start)")
    _add_pose_arguments(p)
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
    p.add_argument("--solver", type=_solver_name, default="restriction",
                   help="query solver, a name of the library's solver table: 'restriction' "
                        "(default: fast convex-restriction search) or 'gcs-relaxation' "
                        "(Drake's relaxation + rounding, small maps only)")
    p.add_argument("--smooth", action="store_true",
                   help="Bézier trajectory through the regions (Drake GcsTrajectoryOptimization)")
    p.add_argument("--blend", action="store_true",
                   help="deprecated: same as --timing blend (kept working)")
    p.add_argument("--clearance", type=bounded_float(0.0, 1.0, hi_open=True), default=0.5,
                   help="keep crossing points this fraction of a region's Chebyshev radius away "
                        "from its faces (0 = exact shortest path; default 0.5)")
    p.add_argument("--shortcut", type=bounded_float(0.0, 1.0), default=None, metavar="KEEP",
                   help="length against quality: shortcut the graph path (the direct segment "
                        "first) where p stays above tau + KEEP*(score - tau), score the graph "
                        "path's PDF score: 1 = shorter only where the PDF score does not fall, "
                        "0 = any valid segment, as RRT-Connect + simplify (default: off, the "
                        "graph path as it is; docs/method.md)")
    p.add_argument("--attach", choices=["connector", "grow"], default="connector",
                   help="an endpoint outside every region: try a verified straight segment to "
                        "the nearest region first (default, ~1 ms), or grow a certified "
                        "query-local region first (slower, more room for the solver)")
    p.add_argument("--escape-distance", type=bounded_float(0.0, 2.0), default=0.5,
                   metavar="M",
                   help="maps with a scene: how far (m) the TCP may retreat along the tool axis "
                        "or move up to bring an endpoint in a pocket to a region (default 0.5; "
                        "0 = never)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--no-samples", action="store_true",
                   help="with --json: leave the trajectory's times/positions "
                        "out of the JSON (as the server's trajectory_samples=false; default: "
                        "every sample, ~200 kB for a 3 s path; --trajectory writes them)")
    p.add_argument("--plot", metavar="PNG", help="write a figure of the trajectory and p(t) "
                   f"({', '.join(PLOT_SUFFIXES)}; written atomically)")
    p.add_argument("-f", "--force", action="store_true",
                   help="replace existing --trajectory/--plot/--view files (default: refuse); "
                        "output paths are checked before planning")
    from tango_planner.cli import _execution

    _execution.add_arguments(p)
    from tango_planner.cli._scene import add_scene_argument

    add_scene_argument(p)
    p.set_defaults(handler=run)


def _add_pose_arguments(p: Any) -> None:
    """``--goal-pose`` (repeatable: a goal set), its tolerances, ``--approach``/``--retreat``."""
    from tango_planner.cli._common import bounded_float

    p.add_argument("--goal-pose", metavar="X,Y,Z,QX,QY,QZ,QW", action="append",
                   help="goal pose of the TCP frame in the robot's base frame (m; quaternion "
                        "x, y, z, w as MoveIt writes it) instead of --goal; repeat it for a "
                        "goal set (the path goes to the best reachable one)")
    p.add_argument("--position-tolerance", metavar="M", type=bounded_float(0.0, 1.0,
                   lo_open=True), default=1e-3,
                   help="with --goal-pose: TCP position tolerance in m (default 0.001)")
    p.add_argument("--orientation-tolerance", metavar="DEG", type=bounded_float(
                   0.0, 180.0, lo_open=True), default=0.5,
                   help="with --goal-pose: TCP orientation tolerance in degrees (default 0.5)")
    p.add_argument("--approach", metavar="D", type=bounded_float(0.0, 1.0), default=0.0,
                   help="make the last D m a straight TCP move along the tool axis into the "
                        "goal (as MoveIt's computeCartesianPath for a grasp; default 0)")
    p.add_argument("--retreat", metavar="D", type=bounded_float(0.0, 1.0), default=0.0,
                   help="make the first D m a straight TCP move back along the start's tool "
                        "axis (default 0)")


def goal_options(args: argparse.Namespace) -> dict[str, Any]:
    """The keyword arguments of ``Planner.plan`` the pose flags ask for (``ik``, ``approach``,
    ``retreat``)."""
    import math

    from tango_planner.planning.ik import IKOptions

    return {"ik": IKOptions(position_tolerance=args.position_tolerance,
                            orientation_tolerance=math.radians(args.orientation_tolerance)),
            "approach": args.approach, "retreat": args.retreat}


def _solver_name(text: str) -> str:
    """argparse ``type`` of ``--solver``: a key of the solver table (imported only when the flag
    is given, so that building the parser stays cheap)."""
    from tango_planner.planning.gcs import SOLVERS

    if text not in SOLVERS:
        raise argparse.ArgumentTypeError(f"invalid choice: {text!r} (choose from "
                                         f"{', '.join(repr(k) for k in SOLVERS)})")
    return text


def run(args: argparse.Namespace) -> int:
    from tango_planner.cli import _execution
    from tango_planner.cli._common import parse_vector, print_json
    from tango_planner.mapping import load_map
    from tango_planner.planning.session import Planner

    _check_arguments(args)
    m = load_map(args.map)
    if args.queries is not None and _outputs(args):
        raise InputError("--trajectory, --plot and --view go with one --start/--goal query, "
                         "not with --queries")
    goal_kw: dict[str, Any] = {}
    if args.queries is None:
        start = parse_vector(args.start, "start")
        goal_kw = _goal_kwargs(args)
        goal = goal_kw.get("goal", start)
        _execution.validate(args, m, start, goal)
    # one query: no warm-up (the solver workspace is built by the query, and the point updates
    # gather only the rows they need); a batch warms up once for its many queries
    planner = Planner(m, plan_options(args), warm=args.queries is not None)
    if args.scene is not None:
        from tango_planner.cli._scene import scene_file

        planner.set_scene(scene_file(args.scene, m.robot))
    if args.queries is not None:
        planner.warm_query()
        return _batch(args, planner)
    res = planner.plan(start, options=None, **goal_kw, **goal_options(args))
    written: dict[str, object] = {}
    if res.success and res.trajectory is not None:
        traj = res.trajectory
        # the map in the query's scene (cached by the plan): the exported samples are re-checked
        # against that scene and the view draws it
        here = m if args.scene is None else planner.scene_view().map
        written = _execution.write_files(args, here, res)
        if args.plot:
            _plot(args.plot, traj.times, traj.positions, m.density(traj.positions),
                  m.safe_set.tau, m.robot.joint_names, res.waypoints.shape[0])
    if args.json:
        print_json({**res.to_json(trajectory_samples=not args.no_samples), "written": written})
    else:
        _print_result(res, m.safe_set.tau, written)
    return 0 if res.success else 1


def _goal_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    """``goal``, ``goal_pose`` or ``goals`` of the one query on the command line."""
    from tango_planner.cli._common import parse_vector
    from tango_planner.planning.ik import Pose

    if args.goal is not None:
        return {"goal": parse_vector(args.goal, "goal")}
    poses = [Pose.parse(v, "--goal-pose") for v in args.goal_pose]
    return {"goal_pose": poses[0]} if len(poses) == 1 else {"goals": poses}


def plan_options(args: argparse.Namespace) -> Any:
    """The :class:`~tango_planner.planning.plan.PlanOptions` the flags ask for (every default
    not set by a flag is the library's)."""
    from tango_planner.cli import _execution
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.plan import PlanOptions
    from tango_planner.planning.solution import GcsOptions

    return PlanOptions(gcs=GcsOptions(cost=args.cost, solver=args.solver), smooth=args.smooth,
                       clearance=args.clearance, attach_order=args.attach,
                       shortcut=args.shortcut,
                       escape_distance=args.escape_distance,
                       trajectory=_execution.trajectory_options(args),
                       fallback=FallbackOptions(enabled=not args.no_fallback))


def _outputs(args: argparse.Namespace) -> list[str]:
    return [o for o in (args.trajectory, args.plot, args.view) if o]


def _check_arguments(args: argparse.Namespace) -> None:
    """Argument combinations and output paths, before the map is loaded.

    Raises
    ------
    InputError
        Neither or both of --start/--goal and --queries, --out without --queries, a missing
        map, unwritable or clashing output files.
    """
    from tango_planner.cli._common import check_input_file, check_output_path, clean_stale_outputs
    from tango_planner.io.trajectory_export import FORMATS

    one = args.start is not None or args.goal is not None or bool(args.goal_pose)
    if args.goal is not None and args.goal_pose:
        raise InputError("give --goal or --goal-pose, not both")
    if (args.queries is not None and one) or (args.queries is None and (
            args.start is None or (args.goal is None and not args.goal_pose))):
        raise InputError("give either --start and --goal (or --goal-pose), or --queries "
                         "FILE.jsonl")
    if args.queries is None and args.out:
        raise InputError("--out goes with --queries (use --json and a redirect otherwise)")
    check_input_file(args.map, "map")
    if args.trajectory:
        check_output_path(args.trajectory, tuple(FORMATS), force=args.force, what="trajectory")
    if args.plot:
        check_output_path(args.plot, PLOT_SUFFIXES, force=args.force, what="plot")
    if args.view:
        check_output_path(args.view, (".html", ".htm"), force=args.force, what="view")
    outs = _outputs(args)
    if len({os.path.realpath(o) for o in outs}) < len(outs):
        raise InputError("--trajectory, --plot and --view must name different files")
    for out in outs:
        clean_stale_outputs(out)


def _print_result(res: Any, tau: float, written: dict[str, Any]) -> None:
    """The human-readable answer of ``tango plan`` (without ``--json``)."""
    print(f"{res.status}: {res.message}")
    if not res.success:
        return
    t = res.trajectory
    print(f"waypoints {res.waypoints.shape[0]}, path length {res.path_length:.4f} rad, "
          f"cost {res.cost:.4f}"
          + (f" (lower bound {res.lower_bound:.4f})" if res.lower_bound is not None else "")
          + f", regions {' → '.join(str(k) for k in res.regions) or 'none'}")
    if t is not None:
        print(f"trajectory {t.duration_s:.3f} s ({t.method}, speed {t.speed:g}), PDF "
              f"score {res.pdf_score:.4g} (τ = {tau:.4g}), max |q̇|/v "
              f"{t.max_vel_ratio:.3f}, max |q̈|/a {t.max_acc_ratio:.3f}"
              + ("" if t.max_jerk_ratio is None
                 else f", max |q⃛|/j {t.max_jerk_ratio:.3f}"))
    if res.fallback:
        print(f"fallback: {res.fallback} (the region graph said {res.graph_status})")
    gp = res.goal_info.get("goal_pose")
    if gp and gp.get("reached"):
        print(f"goal pose reached within {1e3 * gp['position_error_m']:.3g} mm and "
              f"{gp['orientation_error_deg']:.3g}° (IK {1e3 * gp['ik_time_s']:.1f} ms, "
              f"{gp['n_candidates']} candidates, goal p {gp['goal_p']:.4g})")
    for what, info in written.items():
        print(f"wrote {what}: {info['file']}")
    print(f"plan time {1e3 * res.plan_time_s:.1f} ms ("
          + "".join(f"{k} {how}, " for k, how in res.attached.items())
          + f"{res.n_repairs} repair{'' if res.n_repairs == 1 else 's'})")
    for i, w in enumerate(res.waypoints):
        print(f"  q{i}: " + ", ".join(f"{v:.4f}" for v in w))


def _batch(args: argparse.Namespace, planner: Any) -> int:
    import sys

    from tango_planner.cli._batch import run_batch

    if args.trajectory or args.plot:
        raise InputError("--trajectory/--plot are for one query, not with --queries")
    if args.queries != "-" and not os.path.isfile(args.queries):
        raise InputError(f"queries file {args.queries!r} does not exist")
    if args.out:
        import io

        from tango_planner.cli._common import check_output_path
        from tango_planner.io.atomic import atomic_output

        check_output_path(args.out, (".jsonl", ".ndjson", ".json"), force=args.force,
                          what="results", inputs=(args.queries,))
        with atomic_output(args.out) as fh:  # replaced atomically when the batch is done
            text = io.TextIOWrapper(fh, encoding="utf-8", write_through=True)
            n, solved, invalid = run_batch(planner, args.queries, text,
                                           goal_options=goal_options(args))
            text.flush()
            text.detach()
    else:
        n, solved, invalid = run_batch(planner, args.queries, sys.stdout,
                                       goal_options=goal_options(args))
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
    from tango_planner.io.atomic import save_figure

    try:
        save_figure(fig, path, dpi=110)
    finally:
        plt.close(fig)
