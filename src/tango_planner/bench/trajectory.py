"""``tango bench trajectory MAP --pairs N``: executable trajectories, checked from the file.

For ``N`` seeded random safe start/goal pairs (as in ``tango bench query``), each verified plan's
polyline is timed four ways:

* ``jerk`` at speed 1.0 and 0.5: Ruckig, rest to rest per segment, the robot's velocity,
  acceleration and jerk limits (Franka's for the Panda) times the speed;
* ``stop``: time-optimal trapezoids, rest at each vertex, no jerk limit (what TOPPRA computes on
  a straight segment);
* ``blend``: TOPPRA through corners blended inside the map regions (no jerk limit; re-checked,
  a failing blend falls back to ``stop``).

The ``jerk`` trajectories are exported as CSV at ``--rate`` Hz exactly as ``tango plan
--trajectory`` writes them, and the **file** is checked by :func:`check_exported`, which uses only
the file's numbers: uniform times, finite differences of the positions (velocity, acceleration,
jerk) within the limits × speed (the k-th difference quotient is a weighted mean of the k-th
derivative, so the limits hold without slack beyond float rounding), rest at both ends, start and
goal, locked joints constant, and every sampled configuration safe (true metric, self-collision,
limits). The table gives the pass counts and the durations (median, min, max).

``--robot NAME`` instead of a map (e.g. ``panda7``, whose map takes long to build): the motions
are straight start–goal segments of seeded random safe pairs (≥ 0.2 of the box diagonal apart)
that pass the dense verification, timed and checked the same way (no planner, so ``blend`` equals
``stop`` on a single segment).
"""

from __future__ import annotations

import argparse
import csv
import json
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from tango_planner.metrics.safety import SafeSet
    from tango_planner.robots.robot import Robot

__all__ = ["DESCRIPTION", "add_arguments", "check_exported", "run"]

DESCRIPTION = "jerk-limited vs unlimited-jerk durations; exported files checked independently"

FloatArray = NDArray[np.float64]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("map", nargs="?", default=None,
                   help="map file (or --robot for straight segments without a map)")
    p.add_argument("--robot", default=None,
                   help="no map: time straight start-goal segments of this robot that verify "
                        "safe (e.g. panda7, for which a map takes long to build)")
    p.add_argument("--pairs", type=int, default=20, help="random start/goal pairs (default 20)")
    p.add_argument("--seed", type=int, default=0, help="seed of the pairs (default 0)")
    p.add_argument("--rate", type=float, default=1000.0, help="export rate in Hz (default 1000)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")


def check_exported(path: str | Path, robot: Robot, safe_set: SafeSet, start: FloatArray,
                   goal: FloatArray, *, rate: float, speed: float) -> list[str]:
    """Check an exported CSV against the robot's limits, using only the file's numbers.

    Returns
    -------
    list of str
        The failed checks (empty: the file passes).
    """
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    n = (len(header) - 1) // 3
    names = header[1:1 + n]
    t, P, V, A = data[:, 0], data[:, 1:1 + n], data[:, 1 + n:1 + 2 * n], data[:, 1 + 2 * n:]
    fails: list[str] = []
    h = 1.0 / rate
    if t[0] != 0.0 or np.max(np.abs(np.diff(t) - h)) > 1e-12 * max(1.0, t[-1]):
        fails.append("spacing")
    active = [names.index(j) for j in robot.joint_names]
    Pa = P[:, active]
    eps = np.finfo(float).eps
    scale = float(np.max(np.abs(Pa)))
    for k, lim in ((1, robot.velocity_limits), (2, robot.acceleration_limits),
                   (3, robot.jerk_limits)):
        d = np.diff(Pa, n=k, axis=0) / h**k
        if np.any(np.abs(d) > lim * speed * (1 + 1e-9) + 2**k * 4 * eps * scale / h**k):
            fails.append(["", "velocity", "acceleration", "jerk"][k])
    if np.any(V[[0, -1]] != 0) or np.any(A[[0, -1]] != 0):
        fails.append("rest")
    if np.max(np.abs(Pa[0] - start)) > 1e-12 or np.max(np.abs(Pa[-1] - goal)) > 1e-12:
        fails.append("endpoints")
    for name, value in robot.locked:
        if name in names and np.any(P[:, names.index(name)] != value):
            fails.append(f"locked {name}")
    if not np.all(safe_set(Pa)):
        fails.append("safety")
    return fails


def _q(x: list[float]) -> list[float]:
    return [float(np.median(x)), float(np.min(x)), float(np.max(x))] if x else []


def run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from tango_planner._format import format_table, to_jsonable
    from tango_planner.errors import ConfigError
    from tango_planner.io.trajectory_export import check_rate, export_trajectory
    from tango_planner.mapping import load_map
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.plan import PlanningWorkspace, PlanOptions
    from tango_planner.planning.session import plan
    from tango_planner.planning.trajectory import TrajectoryOptions, time_parameterize
    from tango_planner.planning.verify import verify_path
    from tango_planner.studies.machine import machine_info, machine_line
    from tango_planner.studies.pairs import random_pairs

    if args.pairs < 1:
        raise ConfigError(f"--pairs must be >= 1, got {args.pairs}")
    if (args.map is None) == (args.robot is None):
        raise ConfigError("give either a map file or --robot NAME")
    rate = check_rate(args.rate)
    step = PlanOptions().max_step
    if args.map is not None:
        m = load_map(args.map)
        r, safe = m.robot, m.safe_set
        ws = PlanningWorkspace(m)
        pairs = random_pairs(safe, args.pairs, rng=args.seed)
        source = args.map
    else:
        from tango_planner.metrics import make_density
        from tango_planner.metrics.safety import make_safe_set
        from tango_planner.planning.verify import densify
        from tango_planner.robots import get_robot

        r = get_robot(args.robot)
        safe = make_safe_set(make_density(r))
        cand = random_pairs(safe, 20 * args.pairs, rng=args.seed, min_fraction=0.2)
        keep = [i for i, (s, g) in enumerate(cand)
                if verify_path(densify(np.vstack([s, g]), step), safe).ok][:args.pairs]
        pairs = cand[keep]
        source = f"--robot {r.name} (straight verified segments, no map)"
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="tango-bench-traj-") as tmp:
        for i, (s, g) in enumerate(tqdm(pairs, desc="plans", unit="pair")):
            row: dict[str, Any] = {"pair": i}
            rows.append(row)
            if args.map is not None:
                # the region graph's own paths (the fallback's would be another planner's)
                res = plan(m, s, g, PlanOptions(time_parameterize=False,
                                                fallback=FallbackOptions(enabled=False)),
                           workspace=ws)
                row.update(status=res.status, n_waypoints=int(res.waypoints.shape[0]))
                if not res.success:
                    continue
                W, seq = res.waypoints, [m.graph.regions[k] for k in res.regions
                                         if k < m.graph.n_regions]
            else:
                row.update(status="solved", n_waypoints=2)
                W, seq = np.vstack([s, g]), []
            for speed in (1.0, 0.5):
                tr = time_parameterize(W, r.velocity_limits, r.acceleration_limits,
                                       TrajectoryOptions(method="jerk", max_step=step,
                                                         jerk_limits=tuple(r.jerk_limits),
                                                         speed=speed))
                path = Path(tmp) / f"p{i}-{speed}.csv"
                export_trajectory(path, tr, r, rate)
                fails = check_exported(path, r, safe, s, g, rate=rate, speed=speed)
                row[f"jerk_{speed}"] = {"duration_s": tr.duration_s, "fails": fails,
                                        "planner_recheck": bool(
                                            verify_path(tr.positions, safe).ok)}
            tr = time_parameterize(W, r.velocity_limits, r.acceleration_limits,
                                   TrajectoryOptions(method="stop", max_step=step, speed=1.0))
            row["stop"] = {"duration_s": tr.duration_s}
            tb = time_parameterize(W, r.velocity_limits, r.acceleration_limits,
                                   TrajectoryOptions(method="blend", max_step=step, speed=1.0),
                                   regions=seq)
            ok = verify_path(tb.positions, safe).ok
            row["blend"] = {"duration_s": tb.duration_s if ok else tr.duration_s,
                            "fell_back": not ok or tb.method != "blend"}
    succ = [row for row in rows if row["status"] == "solved"]
    methods = ("jerk_1.0", "jerk_0.5", "stop", "blend")
    summary: dict[str, Any] = {
        "map": source, "robot": r.name, "pairs": args.pairs, "seed": args.seed,
        "rate_hz": rate, "n_solved": len(succ),
        "durations_median_min_max": {k: _q([row[k]["duration_s"] for row in succ])
                                     for k in methods},
        "export_check_passed": {k: sum(1 for row in succ if not row[k]["fails"])
                                for k in ("jerk_1.0", "jerk_0.5")},
        "failed_checks": sorted({f for row in succ for k in ("jerk_1.0", "jerk_0.5")
                                 for f in row[k]["fails"]}),
        "jerk_over_stop_median": float(np.median(
            [row["jerk_1.0"]["duration_s"] / row["stop"]["duration_s"] for row in succ]))
        if succ else None,
        "blend_fallbacks": sum(1 for row in succ if row["blend"]["fell_back"]),
        "machine": machine_info(),
    }
    if args.json:
        print(json.dumps(to_jsonable({"summary": summary, "rows": rows}), indent=1))
        return 0
    print(f"tango bench trajectory {source} --pairs {args.pairs} --seed {args.seed} "
          f"--rate {rate:g}  ({r.name}: {len(succ)}/{len(rows)} plans solved)")
    labels = {"jerk_1.0": "jerk-limited (Ruckig), speed 1.0",
              "jerk_0.5": "jerk-limited (Ruckig), speed 0.5",
              "stop": "unlimited jerk, stop at vertices (= TOPPRA per segment)",
              "blend": "unlimited jerk, TOPPRA through blended corners"}
    table = []
    for k in methods:
        d = summary["durations_median_min_max"][k]
        passed = (f"{summary['export_check_passed'][k]}/{len(succ)}" if k.startswith("jerk")
                  else "not jerk-limited")
        table.append([labels[k], " / ".join(f"{v:.3f}" for v in d) if d else "n/a", passed])
    print(format_table(["time parameterization", "duration s: median / min / max",
                        f"exported {rate:g} Hz file passes the limit check"], table))
    if summary["jerk_over_stop_median"] is not None:
        print(f"median duration ratio jerk-limited / stop-at-vertices: "
              f"{summary['jerk_over_stop_median']:.3f}; blend fell back to stop on "
              f"{summary['blend_fallbacks']} of {len(succ)}")
    if summary["failed_checks"]:
        print(f"failed checks: {', '.join(summary['failed_checks'])}")
    print(machine_line())
    return 0
