"""A/B of ``PlanOptions.attach_order`` on the queries that need an attachment.

For random safe pairs of a map (the ``tango bench plan`` rule, seeded), every pair with an
endpoint outside every map region is planned twice with the full ``tango plan`` options
(clearance 0.5, TOPPRA trajectory): once connector-first, once grow-first. Prints how many were
solved, and the medians of the PDF score, path length, trajectory duration and process CPU time
per query, with the per-pair ratios. Used for docs/results.md §13.

Usage: ``python tools/ab_attach_order.py MAP [--pairs N] [--seed S]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from tango_planner.bench._pairs import random_pairs
from tango_planner.mapping import load_map
from tango_planner.planning.plan import PlanningWorkspace, PlanOptions, plan


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map")
    ap.add_argument("--pairs", type=int, default=60)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    m = load_map(args.map)
    pairs = random_pairs(m.safe_set, args.pairs, rng=args.seed)
    ws = PlanningWorkspace(m)
    plan(m, pairs[0, 0], pairs[0, 1], PlanOptions(), workspace=ws)  # warm the workspace
    rows = []
    for s, g in pairs:
        if m.graph.containing(s).size and m.graph.containing(g).size:
            continue
        row = {}
        for order in ("connector", "grow"):
            t = time.process_time()
            res = plan(m, s, g, PlanOptions(attach_order=order), workspace=ws)  # type: ignore[arg-type]
            row[order] = {"ok": res.success, "pdf": res.pdf_score, "len": res.path_length,
                          "dur": res.trajectory.duration_s if res.trajectory else np.nan,
                          "cpu_ms": 1e3 * (time.process_time() - t)}
        rows.append(row)
    both = [r for r in rows if r["connector"]["ok"] and r["grow"]["ok"]]
    print(f"{m.robot.name}: {len(rows)} of {args.pairs} pairs have an endpoint outside every "
          f"region; solved connector {sum(r['connector']['ok'] for r in rows)}, grow "
          f"{sum(r['grow']['ok'] for r in rows)}, both {len(both)}")
    if not both:
        return
    for key in ("pdf", "len", "dur", "cpu_ms"):
        a = np.array([r["connector"][key] for r in both], dtype=float)
        b = np.array([r["grow"][key] for r in both], dtype=float)
        print(f"{key:7s} median connector {np.median(a):.4g}  grow {np.median(b):.4g}  "
              f"per-pair ratio median {np.median(a / b):.3f}  connector lower on "
              f"{100 * np.mean(a < b):.0f} %")


if __name__ == "__main__":
    main()
