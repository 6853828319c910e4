"""Before/after of warm planning queries (``tango bench query``'s solver-only options).

For each map, seeded random safe pairs (``random_pairs``, the benchmark's rule) are planned on one
warm :class:`PlanningWorkspace` (one warm-up query first) with the options of ``tango bench
query`` (no time parameterization, clearance 0, no fallback). Each query is timed in process CPU
time (``time.process_time``) and wall time. The "before" and "after" source trees run one after
the other in child processes of this run (same pairs, same machine, same load), alternating map
by map, and the answers are compared: status, region sequence, cost and waypoints (relative
1e-9 of their magnitude).

Usage::

    python tools/warm_ab.py --before /tmp/warm-base/src --after src MAP [MAP ...] \
        [--pairs 100] [--seed 0] [--rounds 1] [--json OUT]

``--profile FILE`` (child mode only) writes a cProfile of the timed loop.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np


def child(map_path: str, n_pairs: int, seed: int, profile: str | None) -> dict[str, Any]:
    from tango_planner.bench.query import solver_only
    from tango_planner.mapping import load_map
    from tango_planner.planning.plan import PlanningWorkspace
    from tango_planner.planning.session import plan
    from tango_planner.studies.pairs import random_pairs

    m = load_map(map_path)
    pairs = random_pairs(m.safe_set, n_pairs, rng=seed)
    ws = PlanningWorkspace(m)
    opts = solver_only()
    c0 = time.process_time()
    plan(m, pairs[0, 0], pairs[0, 1], opts, workspace=ws)
    warm_cpu = time.process_time() - c0
    prof = None
    if profile:
        import cProfile

        prof = cProfile.Profile(time.process_time)
        prof.enable()
    rows = []
    for s, g in pairs:
        c0, w0 = time.process_time(), time.perf_counter()
        res = plan(m, s, g, opts, workspace=ws)
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
        rows.append({"cpu_s": cpu, "wall_s": wall, "status": str(res.status),
                     "success": bool(res.success), "cost": float(res.cost),
                     "regions": [int(r) for r in res.regions],
                     "waypoints": np.asarray(res.waypoints).tolist(),
                     "timings": {k: float(v) for k, v in res.timings.items()}})
    if prof is not None:
        prof.disable()
        prof.dump_stats(profile)
    return {"map": map_path, "n_regions": m.graph.n_regions, "n_edges": m.graph.n_edges,
            "warmup_cpu_s": warm_cpu, "rows": rows}


def _run_child(src: str, map_path: str, n_pairs: int, seed: int) -> dict[str, Any]:
    env = dict(os.environ, PYTHONPATH=str(Path(src).resolve()))
    out = subprocess.run([sys.executable, __file__, "--child", map_path, "--pairs", str(n_pairs),
                          "--seed", str(seed)], env=env, check=True, capture_output=True,
                         text=True)
    return json.loads(out.stdout)


def compare(a: dict[str, Any], b: dict[str, Any], rtol: float) -> dict[str, Any]:
    same_status = same_regions = same_cost = same_wp = 0
    max_cost_rel = 0.0
    max_wp_rel = 0.0
    diffs = []
    for i, (ra, rb) in enumerate(zip(a["rows"], b["rows"], strict=True)):
        st = ra["status"] == rb["status"]
        same_status += st
        same_regions += ra["regions"] == rb["regions"]
        if ra["success"] and rb["success"]:
            rel = abs(ra["cost"] - rb["cost"]) / max(abs(ra["cost"]), 1e-300)
            max_cost_rel = max(max_cost_rel, rel)
            same_cost += rel <= rtol
            wa, wb = np.asarray(ra["waypoints"]), np.asarray(rb["waypoints"])
            if wa.shape == wb.shape:
                wr = float(np.max(np.abs(wa - wb)) / max(float(np.max(np.abs(wa))), 1e-300))
                max_wp_rel = max(max_wp_rel, wr)
                same_wp += wr <= rtol
            if rel > rtol or wa.shape != wb.shape:
                diffs.append({"pair": i, "cost_before": ra["cost"], "cost_after": rb["cost"],
                              "regions_before": ra["regions"], "regions_after": rb["regions"]})
        elif not st:
            diffs.append({"pair": i, "status_before": ra["status"], "status_after": rb["status"]})
        else:
            same_cost += 1
            same_wp += 1
    n = len(a["rows"])
    return {"n": n, "same_status": same_status, "same_regions": same_regions,
            "same_cost": same_cost, "same_waypoints": same_wp, "max_cost_rel": max_cost_rel,
            "max_waypoint_rel": max_wp_rel, "diffs": diffs}


def _stats(rows: list[dict[str, Any]], key: str) -> tuple[float, float]:
    v = 1e3 * np.asarray([r[key] for r in rows])
    return float(np.median(v)), float(np.quantile(v, 0.9))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("maps", nargs="+")
    ap.add_argument("--before", default=None)
    ap.add_argument("--after", default="src")
    ap.add_argument("--pairs", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--rtol", type=float, default=1e-9)
    ap.add_argument("--child", action="store_true")
    ap.add_argument("--profile", default=None)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(child(args.maps[0], args.pairs, args.seed, args.profile)))
        return 0
    out = []
    print(f"warm queries, {args.pairs} pairs (seed {args.seed}), CPU ms (process_time) and "
          f"wall ms; load {os.getloadavg()[0]:.2f}")
    head = ("map", "regions", "edges", "before CPU med/p90", "after CPU med/p90",
            "before wall med", "after wall med", "same status/seq/cost/wps", "max rel cost")
    print(" | ".join(head))
    for mp in args.maps:
        b = _run_child(args.before, mp, args.pairs, args.seed) if args.before else None
        a = _run_child(args.after, mp, args.pairs, args.seed)
        cmp = compare(b, a, args.rtol) if b else None
        bc = _stats(b["rows"], "cpu_s") if b else (float("nan"),) * 2
        ac = _stats(a["rows"], "cpu_s")
        bw = _stats(b["rows"], "wall_s")[0] if b else float("nan")
        aw = _stats(a["rows"], "wall_s")[0]
        same = (f"{cmp['same_status']}/{cmp['same_regions']}/{cmp['same_cost']}/"
                f"{cmp['same_waypoints']} of {cmp['n']}" if cmp else "-")
        print(" | ".join([Path(mp).name, str(a["n_regions"]), str(a["n_edges"]),
                          f"{bc[0]:.1f} / {bc[1]:.1f}", f"{ac[0]:.1f} / {ac[1]:.1f}",
                          f"{bw:.1f}", f"{aw:.1f}", same,
                          f"{cmp['max_cost_rel']:.2e}" if cmp else "-"]), flush=True)
        if cmp and cmp["diffs"]:
            for d in cmp["diffs"][:10]:
                print("   differs:", json.dumps(d))
        out.append({"map": mp, "before": b, "after": a, "compare": cmp})
    print(f"load after: {os.getloadavg()[0]:.2f}")
    if args.json:
        Path(args.json).write_text(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
