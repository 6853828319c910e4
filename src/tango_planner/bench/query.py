"""``tango bench query MAP --pairs 100``: planning-query speed, success and optimality on a map.

For seeded random safe pairs (the paper's distance rule), each query is timed without time
parameterization (attach + solve + verify) in wall time and in this process's CPU time
(``time.process_time``, which a loaded machine inflates far less), with ``clearance=0`` so that
the solver's shortest path is what is compared. Every success is re-checked independently (the
polyline sampled at 0.002 rad, true metric, self-collision and limits). Costs are compared with

* (b) the exhaustive convex restriction over the 20 shortest region sequences (Yen's algorithm on
  the intersection-centre graph), for queries whose endpoints lie in map regions;
* (a) Drake's convex relaxation + rounding (``--relaxation K`` pairs, 60 s limit each), on MAP or
  on a smaller ``--relaxation-map``; its relaxation optimum is a lower bound.
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.planning.plan import PlanOptions



def solver_only(attach_order: str = "connector") -> PlanOptions:
    """Query options of this benchmark: the region graph alone (no fallback), no time
    parameterization, exact shortest path."""
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.plan import PlanOptions

    return PlanOptions(time_parameterize=False, clearance=0.0,
                       attach_order=attach_order,  # type: ignore[arg-type]
                       fallback=FallbackOptions(enabled=False))

DESCRIPTION = "query time, success and cost vs exhaustive restriction / Drake relaxation"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("map", help="map file")
    p.add_argument("--pairs", type=int, default=100, help="random start/goal pairs (default 100)")
    p.add_argument("--seed", type=int, default=0, help="seed of the pairs (default 0)")
    p.add_argument("--k-sequences", type=int, default=20,
                   help="region sequences of the exhaustive baseline (default 20)")
    p.add_argument("--relaxation", type=int, default=0, metavar="K",
                   help="also solve K pairs with Drake's relaxation + rounding (default 0)")
    p.add_argument("--relaxation-map", default=None,
                   help="smaller map for the relaxation comparison (default: MAP)")
    p.add_argument("--attach", choices=["connector", "grow"], default="connector",
                   help="attach order for endpoints outside every region (as tango plan)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")


def _q(v: list[float], qs: tuple[float, ...] = (0.1, 0.5, 0.9)) -> list[float]:
    a = np.asarray([x for x in v if x is not None and np.isfinite(x)], dtype=float)
    if a.size == 0:
        return [float("nan")] * (len(qs) + 1)
    return [float(np.quantile(a, q)) for q in qs] + [float(a.max())]


def recheck(m: Any, waypoints: np.ndarray, step: float = 0.002) -> bool:
    """Independent dense check of a polyline with the true safe set (finer than the planner's
    0.005-rad verification, so it samples other points)."""
    pts = [waypoints[:1]]
    for a, b in itertools.pairwise(waypoints):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
        pts.append(a + np.linspace(0.0, 1.0, k + 1)[1:, None] * (b - a))
    return bool(np.all(m.safe_set(np.vstack(pts))))


def _relaxation_rows(rmap: Any, k: int, seed: int) -> list[dict[str, Any]]:
    from tango_planner.planning.plan import PlanningWorkspace
    from tango_planner.planning.session import plan
    from tango_planner.studies.pairs import random_pairs

    pairs = random_pairs(rmap.safe_set, k, rng=seed + 1)
    ws = PlanningWorkspace(rmap)
    rows = []
    for s, g in pairs:
        ours = plan(rmap, s, g, solver_only(), workspace=ws)
        t0 = time.perf_counter()
        base = solver_only()
        rel = plan(rmap, s, g, replace(base, gcs=replace(base.gcs, solver="gcs-relaxation")),
                   workspace=ws)
        rows.append({"ours_cost": ours.cost if ours.success else None,
                     "ours_time_s": ours.plan_time_s,
                     "relaxation_cost": rel.cost if rel.success else None,
                     "relaxation_lower_bound": rel.lower_bound,
                     "relaxation_status": rel.status,
                     "relaxation_time_s": time.perf_counter() - t0})
    return rows


def run_query_benchmark(cspace_map: CSpaceMap, n_pairs: int, seed: int = 0, *,
                        attach: str = "connector", k_sequences: int = 20,
                        relaxation: int = 0, relaxation_map: CSpaceMap | None = None,
                        map_path: str = "", progress: bool = True) -> dict[str, Any]:
    """Time, check and compare ``n_pairs`` seeded queries on ``cspace_map``.

    Parameters
    ----------
    cspace_map : CSpaceMap
    n_pairs : int
        Random safe pairs (≥ 1), drawn with ``seed``.
    seed : int
    attach : {"connector", "grow"}
        Attach order for endpoints outside every region.
    k_sequences : int
        Region sequences of the exhaustive baseline.
    relaxation : int
        Also solve this many pairs with Drake's relaxation + rounding (0: none).
    relaxation_map : CSpaceMap, optional
        Smaller map for the relaxation comparison (default: ``cspace_map``).
    map_path : str
        Recorded in the summary.
    progress : bool
        tqdm bar over the queries on stderr.

    Returns
    -------
    dict
        ``{"summary": ..., "rows": [...], "relaxation": [...]}`` (the ``--json`` object).
    """
    from tqdm import tqdm

    from tango_planner.bench.gcs_baselines import exhaustive_restriction, k_shortest_sequences
    from tango_planner.planning.plan import PlanningWorkspace
    from tango_planner.planning.session import plan
    from tango_planner.studies.machine import machine_info
    from tango_planner.studies.pairs import random_pairs

    m = cspace_map
    pairs = random_pairs(m.safe_set, n_pairs, rng=seed)
    ws = PlanningWorkspace(m)
    # warm-up: the solver workspace of the map graph is built once per map (not per query)
    t0 = time.perf_counter()
    plan(m, pairs[0, 0], pairs[0, 1], solver_only(attach), workspace=ws)
    warmup_s = time.perf_counter() - t0
    rows: list[dict[str, Any]] = []
    for s, g in tqdm(pairs, desc="queries", unit="pair", disable=not progress):
        c0 = time.process_time()
        res = plan(m, s, g, solver_only(attach), workspace=ws)
        cpu_s = time.process_time() - c0
        row: dict[str, Any] = {"success": res.success, "status": res.status,
                               "time_s": res.plan_time_s, "cpu_s": cpu_s, "cost": res.cost,
                               "lower_bound": res.lower_bound, "attached": res.attached,
                               "n_repairs": res.n_repairs, "n_waypoints": len(res.waypoints),
                               "timings_s": res.timings}
        if res.success:
            row["recheck_ok"] = recheck(m, res.waypoints)
            if res.attached == {"start": "region", "goal": "region"}:
                S, T = m.graph.containing(s), m.graph.containing(g)
                seqs = k_shortest_sequences(m.graph, s, g, k_sequences, S, T)
                if seqs:
                    _, best = exhaustive_restriction(m.graph, s, g, seqs)
                    row["exhaustive_cost"] = float(best.cost)
                    row["cost_ratio"] = float(res.cost / best.cost) if best.cost > 0 else 1.0
        rows.append(row)
    rel_rows = _relaxation_rows(relaxation_map or m, relaxation, seed) if relaxation > 0 else []
    summary = _summary(m, rows, warmup_s, map_path=map_path, n_pairs=n_pairs, seed=seed,
                       attach=attach)
    summary["machine"] = machine_info()
    return {"summary": summary, "rows": rows, "relaxation": rel_rows}


def _summary(m: CSpaceMap, rows: list[dict[str, Any]], warmup_s: float, *, map_path: str,
             n_pairs: int, seed: int, attach: str) -> dict[str, Any]:
    succ = [r for r in rows if r["success"]]
    ratios = [r["cost_ratio"] for r in succ if "cost_ratio" in r]
    times_ms = [1e3 * r["time_s"] for r in rows]
    cpu_ms = [1e3 * r["cpu_s"] for r in rows]
    return {
        "map": map_path, "robot": m.robot.name, "n_regions": m.graph.n_regions,
        "n_edges": m.graph.n_edges, "pairs": n_pairs, "seed": seed,
        "attach_order": attach,
        "cost_median": (float(np.median([r["cost"] for r in succ])) if succ else None),
        "success_rate": len(succ) / len(rows),
        "recheck_pass_rate": (sum(r["recheck_ok"] for r in succ) / len(succ)) if succ else None,
        "query_ms_p10_median_p90_max": _q(times_ms),
        "query_cpu_ms_p10_median_p90_max": _q(cpu_ms),
        "solve_ms_median": float(np.median([1e3 * r["timings_s"].get("solve", 0.0)
                                            for r in rows])),
        "cost_ratio_vs_exhaustive_p10_median_p90_max": _q(ratios),
        "within_2pct_of_exhaustive": (float(np.mean(np.asarray(ratios) <= 1.02))
                                      if ratios else None),
        "n_compared_exhaustive": len(ratios),
        "attached": {k: sum(1 for r in rows if k in r["attached"].values())
                     for k in ("region", "grown", "connector")},
        "statuses": {str(st): sum(1 for r in rows if r["status"] == st)
                     for st in sorted({r["status"] for r in rows})},
        "warmup_s": warmup_s,
    }


def run(args: argparse.Namespace) -> int:
    """``tango bench query``: run :func:`run_query_benchmark` and print its table or JSON."""
    from tango_planner._format import format_table, to_jsonable
    from tango_planner.mapping import load_map
    from tango_planner.studies.machine import machine_line

    m = load_map(args.map)
    obj = run_query_benchmark(
        m, args.pairs, args.seed, attach=args.attach, k_sequences=args.k_sequences,
        relaxation=args.relaxation,
        relaxation_map=load_map(args.relaxation_map) if args.relaxation_map else None,
        map_path=args.map)
    summary, rel_rows = obj["summary"], obj["relaxation"]
    warmup_s = summary["warmup_s"]
    ratios = summary["n_compared_exhaustive"]
    if args.json:
        print(json.dumps(to_jsonable(obj), indent=1))
        return 0
    q = summary["query_ms_p10_median_p90_max"]
    qc = summary["query_cpu_ms_p10_median_p90_max"]
    c = summary["cost_ratio_vs_exhaustive_p10_median_p90_max"]
    print(f"tango bench query {args.map} --pairs {args.pairs} --seed {args.seed} "
          f"--attach {args.attach}  "
          f"({m.robot.name}: {m.graph.n_regions} regions, {m.graph.n_edges} edges)")
    print(format_table(["metric", "value"], [
        ["success", f"{summary['success_rate']:.1%} ("
                    + ", ".join(f"{k}: {n}" for k, n in summary["statuses"].items()) + ")"],
        ["independent re-check of successes",
         "n/a" if summary["recheck_pass_rate"] is None else f"{summary['recheck_pass_rate']:.1%}"],
        ["query wall ms (attach+solve+verify) p10 / median / p90 / max",
         " / ".join(f"{v:.1f}" for v in q)],
        ["query CPU ms (process time) p10 / median / p90 / max",
         " / ".join(f"{v:.1f}" for v in qc)],
        ["median solve ms", f"{summary['solve_ms_median']:.1f}"],
        ["median path cost (length, rad)", "n/a" if summary["cost_median"] is None
         else f"{summary['cost_median']:.4f}"],
        ["cost / exhaustive-20 p10 / median / p90 / max", " / ".join(f"{v:.4f}" for v in c)],
        ["within 2 % of exhaustive-20",
         "n/a" if summary["within_2pct_of_exhaustive"] is None
         else f"{summary['within_2pct_of_exhaustive']:.1%} of {ratios}"],
        ["queries with an endpoint in a region / grown / connector",
         " / ".join(str(summary["attached"][k]) for k in ("region", "grown", "connector"))],
        ["one-off solver workspace build (first query) [s]", f"{warmup_s:.2f}"],
    ]))
    if rel_rows:
        print("\nDrake relaxation + rounding (Clarabel, 60 s limit) vs ours:")
        print(format_table(["ours cost", "relaxation cost", "lower bound", "status",
                            "ours ms", "relaxation s"],
                           [[r["ours_cost"], r["relaxation_cost"], r["relaxation_lower_bound"],
                             r["relaxation_status"], 1e3 * r["ours_time_s"],
                             r["relaxation_time_s"]] for r in rel_rows]))
    print(machine_line())
    return 0


if __name__ == "__main__":  # pragma: no cover
    parser = argparse.ArgumentParser(prog="python -m tango_planner.bench.query")
    add_arguments(parser)
    raise SystemExit(run(parser.parse_args()))
