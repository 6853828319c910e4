"""``tango bench poses``: pose goals against joint goals on the MBM Panda problems (issue 24).

For every MotionBenchMaker problem whose start and joint goal are both in the map's safe set
(a robot-only panda7 map: the scenes are not planned in, so only the endpoints' own safety —
limits, self-collision, ``p ≥ τ`` — decides), the goal pose is the TCP pose of the joint goal
(pinocchio forward kinematics). On the same map and session it plans

* ``joint``: start → the problem's joint goal;
* ``pose``: start → the goal pose (IK + goal set; wall time of the whole call);
* ``first``: start → the first IK solution found (TANGO), for the chosen-vs-first comparison;
* ``rrtconnect``: OMPL RRT-Connect on the same safe set from the start to the first IK
  solution (the baseline of the issue);

and runs the IK with one seed source at a time (``regions``, ``tt``, ``uniform``) to see which
finds better-conditioned goals (higher p). Every returned path is re-checked densely with the
true safe set here, and every reached pose by an independent pinocchio FK.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time
from pathlib import Path
from typing import Any

import numpy as np

DESCRIPTION = "pose goals vs joint goals on the MBM Panda problems (IK, goal sets, RRT-Connect)"

#: Where the MBM Panda problems are looked for by default (the repository's copy).
DEFAULT_MBM = ("data/mbm/panda",)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("map", help="a panda7 map file (robot only, e.g. built with "
                   "--tau-quantile 0.05)")
    p.add_argument("--mbm", default=None, metavar="DIR",
                   help=f"MBM Panda folder (default: the first of {', '.join(DEFAULT_MBM)})")
    p.add_argument("--limit", type=int, default=None, metavar="N",
                   help="at most N problems per scenario (default: all)")
    p.add_argument("--rrt-time", type=float, default=2.0, metavar="S",
                   help="RRT-Connect time limit per problem in s (default 2)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")


def _mbm_root(arg: str | None) -> str:
    from tango_planner.errors import InputError

    for cand in ([arg] if arg else list(DEFAULT_MBM)):
        if cand and os.path.isdir(cand):
            return cand
    raise InputError(f"no MBM Panda folder found (tried {arg or ', '.join(DEFAULT_MBM)}); "
                     "hint: --mbm DIR")


def _recheck(m: Any, wps: np.ndarray) -> bool:
    from tango_planner.planning.verify import densify, verify_path

    return bool(wps.shape[0] > 0 and verify_path(densify(wps, 0.002), m.safe_set).ok)


def _tcp_error(m: Any, q: np.ndarray, target: Any) -> tuple[float, float]:
    """Position (m) and orientation (deg) error of ``q``'s TCP by a fresh pinocchio FK."""
    import pinocchio as pin

    model = m.robot.collision.model
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    M = pin.updateFramePlacement(model, data, model.getFrameId(m.robot.tcp_frame))
    R = target.rotation.T @ np.array(M.rotation)
    ang = math.acos(max(-1.0, min(1.0, (float(np.trace(R)) - 1.0) / 2.0)))
    return float(np.linalg.norm(np.array(M.translation) - target.position)), math.degrees(ang)


def _one(planner: Any, prob: Any, rrt_time: float) -> dict[str, Any]:
    """Every measurement of one usable problem."""
    import dataclasses

    from tango_planner.planning.fallback import FallbackOptions, rrt_connect
    from tango_planner.planning.ik import IKOptions, pose_kinematics, solve_ik

    m = planner.map
    s, g = prob.start, prob.goal
    target = pose_kinematics(m.robot).pose(g)
    row: dict[str, Any] = {"problem": prob.id}
    t0 = time.perf_counter()
    rj = planner.plan(s, g)
    row["joint"] = _summary(m, rj, time.perf_counter() - t0)
    t0, c0 = time.perf_counter(), time.process_time()
    rp = planner.plan(s, goal_pose=target)
    row["pose"] = _summary(m, rp, time.perf_counter() - t0)
    row["pose"]["cpu_s"] = time.process_time() - c0
    gp = rp.goal_info.get("goal_pose") or {}
    row["pose"].update({k: gp.get(k) for k in ("ik_time_s", "n_candidates", "goal_p",
                                                "first_p", "source", "ik_status")})
    if rp.success:
        row["pose"]["tcp_error_m"], row["pose"]["tcp_error_deg"] = _tcp_error(m, rp.goal, target)
    ik = solve_ik(m, target)
    row["joint_goal_p"] = float(m.safe_set.classify(g[None]).p[0])
    if ik.success:
        first = ik.candidates[0]
        t0 = time.perf_counter()
        row["first"] = _summary(m, planner.plan(s, first), time.perf_counter() - t0)
        fb = dataclasses.replace(FallbackOptions(), time_limit_s=rrt_time)
        rr = rrt_connect(m.safe_set, s, first, fb, max_step=planner.options.max_step)
        ok = rr.success and _recheck(m, rr.waypoints)
        row["rrtconnect"] = {"success": ok, "time_s": rr.time_s,
                             "path_length": _length(rr.waypoints) if ok else None,
                             "pdf_score": rr.min_p if ok else None}
    row["sources"] = {}
    for src in ("regions", "tt", "uniform"):
        r = solve_ik(m, target, IKOptions(sources=(src,), n_region_seeds=16, n_tt_seeds=16,
                                          n_uniform=16), rng=0)
        row["sources"][src] = {"success": r.success, "time_s": r.time_s,
                               "n_candidates": int(r.candidates.shape[0]),
                               "first_p": float(r.p[0]) if r.p.size else None,
                               "best_p": float(r.p.max()) if r.p.size else None}
    return row


def _length(w: np.ndarray) -> float:
    return float(np.sum(np.linalg.norm(np.diff(w, axis=0), axis=1))) if w.shape[0] > 1 else 0.0


def _summary(m: Any, res: Any, wall: float) -> dict[str, Any]:
    ok = bool(res.success) and _recheck(m, res.waypoints)
    return {"success": ok, "status": str(res.status.value), "wall_s": wall,
            "pdf_score": res.pdf_score if ok else None,
            "path_length": res.path_length if ok else None, "cost": res.cost if ok else None,
            "fallback": res.fallback}


def run_pose_benchmark(map_path: str, mbm: str | None = None, *, limit: int | None = None,
                       rrt_time: float = 2.0, progress: bool = True) -> dict[str, Any]:
    """Run the benchmark (see the module docstring): per-problem rows and a summary.

    Raises
    ------
    InputError
        No MBM folder, or a map of a robot without MBM problems (panda7, ur5).
    """
    from tango_planner.bench.mbm_problems import find_problems
    from tango_planner.errors import InputError
    from tango_planner.planning.session import Planner

    planner = Planner.from_file(map_path)
    m = planner.map
    from tango_planner.bench.mbm_problems import BENCH_ROBOTS

    if m.robot.name not in BENCH_ROBOTS:  # the robots MotionBenchMaker has problems for
        raise InputError(f"tango bench poses needs a map of a robot with MBM problems "
                         f"({', '.join(BENCH_ROBOTS)}), got {m.robot.name}")
    planner.warm_query()
    root = _mbm_root(mbm)
    probs = find_problems(root, limit=limit, joints=m.robot.joint_names)
    usable = [p for p in probs if m.safe_set(np.vstack([p.start, p.goal])).all()]
    rows = []
    c0, t0 = time.process_time(), time.perf_counter()
    for i, p in enumerate(usable):
        rows.append(_one(planner, p, rrt_time))
        if progress:
            print(f"\r{i + 1}/{len(usable)} {p.id}", end="", file=__import__("sys").stderr)
    if progress:
        print(file=__import__("sys").stderr)
    summary = _summarize(rows)
    summary.update(n_problems=len(probs), n_usable=len(usable), mbm=str(Path(root)),
                   map=map_path, wall_s=time.perf_counter() - t0,
                   cpu_s=time.process_time() - c0)
    return {"summary": summary, "rows": rows}


def _med(v: list[Any]) -> float | None:
    a = [x for x in v if x is not None]
    return float(np.median(a)) if a else None


def _summarize(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Rates and medians against the issue's targets."""
    n = len(rows)
    ok_j = [r["joint"]["success"] for r in rows]
    ok_p = [r["pose"]["success"] for r in rows]
    both = [r for r in rows if r["joint"]["success"] and r["pose"]["success"]]
    chosen = [r for r in rows if r["pose"]["success"] and r["pose"]["first_p"] is not None]
    with_first = [r for r in chosen if r.get("first", {}).get("success")]
    rrt = [r["rrtconnect"] for r in rows if "rrtconnect" in r]
    src = {k: [r["sources"][k] for r in rows] for k in ("regions", "tt", "uniform")}
    return {
        "n": n,
        "joint_success": float(np.mean(ok_j)) if n else None,
        "pose_success": float(np.mean(ok_p)) if n else None,
        "tcp_error_max_mm": 1e3 * max((r["pose"].get("tcp_error_m", 0.0) for r in rows),
                                      default=0.0),
        "tcp_error_max_deg": max((r["pose"].get("tcp_error_deg", 0.0) for r in rows),
                                 default=0.0),
        "pose_wall_ms_median": 1e3 * (_med([r["pose"]["wall_s"] for r in rows]) or math.nan),
        "pose_cpu_ms_median": 1e3 * (_med([r["pose"]["cpu_s"] for r in rows]) or math.nan),
        "joint_wall_ms_median": 1e3 * (_med([r["joint"]["wall_s"] for r in rows]) or math.nan),
        "ik_ms_median": 1e3 * (_med([r["pose"]["ik_time_s"] for r in rows]) or math.nan),
        "pdf_pose_ge_joint": float(np.mean([r["pose"]["pdf_score"] >= r["joint"]["pdf_score"]
                                            - 1e-12 for r in both])) if both else None,
        "goal_p_pose_median": _med([r["pose"]["goal_p"] for r in rows]),
        "goal_p_joint_median": _med([r["joint_goal_p"] for r in rows]),
        "chosen_p_gt_first": float(np.mean([r["pose"]["goal_p"] > r["pose"]["first_p"] + 1e-12
                                            for r in chosen])) if chosen else None,
        "chosen_p_ge_first": float(np.mean([r["pose"]["goal_p"] >= r["pose"]["first_p"] - 1e-12
                                            for r in chosen])) if chosen else None,
        "cost_chosen_over_first_median": _med([r["pose"]["cost"] / r["first"]["cost"]
                                               for r in with_first]),
        "length_pose_median": _med([r["pose"]["path_length"] for r in rows]),
        "length_joint_median": _med([r["joint"]["path_length"] for r in rows]),
        "rrtconnect_success": float(np.mean([x["success"] for x in rrt])) if rrt else None,
        "rrtconnect_ms_median": 1e3 * (_med([x["time_s"] for x in rrt]) or math.nan),
        "rrtconnect_length_median": _med([x["path_length"] for x in rrt]),
        "rrtconnect_pdf_median": _med([x["pdf_score"] for x in rrt]),
        "sources": {k: {"success": float(np.mean([x["success"] for x in v])) if v else None,
                        "first_p_median": _med([x["first_p"] for x in v]),
                        "best_p_median": _med([x["best_p"] for x in v]),
                        "ms_median": 1e3 * (_med([x["time_s"] for x in v]) or math.nan)}
                    for k, v in src.items()},
    }


def run(args: argparse.Namespace) -> int:
    """``tango bench poses``: print the summary table (or JSON)."""
    from tango_planner._format import format_table, to_jsonable

    obj = run_pose_benchmark(args.map, args.mbm, limit=args.limit, rrt_time=args.rrt_time)
    if args.json:
        print(json.dumps(to_jsonable(obj), indent=1))
        return 0
    s = obj["summary"]
    print(f"tango bench poses {args.map}: {s['n_usable']} of {s['n_problems']} MBM problems "
          f"usable (start and joint goal safe on the map); {s['wall_s']:.1f} s wall, "
          f"{s['cpu_s']:.1f} s CPU")
    rows = [[k, _fmt(v)] for k, v in s.items() if k not in ("sources", "mbm", "map")]
    rows += [[f"IK seeds {k}", ", ".join(f"{a} {_fmt(b)}" for a, b in v.items())]
             for k, v in s["sources"].items()]
    print(format_table(["metric", "value"], rows))
    return 0


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)
