"""``tango bench seeds ROBOT --seeds 0 1 2``: build-dependent figures, median and range over seeds.

A map built with one seed is byte-identical on one machine, but not across CPUs: OpenBLAS picks
different kernels (AMD EPYC vs Intel Xeon with AVX-512), floating-point results differ in the
last bits, and seeded builds then differ in their regions. A figure that depends on the build
(region and edge counts, coverage, query success, PDF scores, durations) is therefore reported as
the median and the range over several seeds, so that a reader on another machine lands inside
the range.

For every seed the benchmark calls the library and the benchmarks the commands below run:

1. :func:`~tango_planner.mapping.build.build_map` (``tango build ROBOT --seed S [--workers W]``),
   saved as ``DIR/ROBOT-seedS.tmap``;
2. the map's regions, edges and coverage (``tango info MAP --json``);
3. :func:`tango_planner.bench.query.run_query_benchmark` (``tango bench query MAP --pairs P
   --seed S``: warm query success and time);
4. :func:`tango_planner.bench.plan.benchmark_map` (``tango bench plan MAP --pairs P --seed S``:
   TANGO vs OMPL and the ablation), its results written to ``DIR/plan-seedS``;

and prints one table per step with ``median [min – max]`` over the seeds. JSON and Markdown are
written to ``--out``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

DESCRIPTION = "build-dependent figures (regions, coverage, queries, PDF scores) over seeds"

#: bench-plan summary fields reported per planner, with their labels and formats.
PLAN_FIELDS = (
    ("success_rate", "success", "pct"),
    ("plan_time_s", "planning time [s]", "g3"),
    ("duration_s", "duration [s]", "f2"),
    ("pdf_score", "PDF score", "g3"),
    ("n_waypoints", "waypoints", "f0"),
    ("path_length", "length [rad]", "f2"),
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    from tango_planner.bench.robot_arg import add_robot_argument

    add_robot_argument(p, "robot name (planar3, panda4, panda7)")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2],
                   help="build seeds (default 0 1 2); at least 3 for a meaningful range")
    p.add_argument("--pairs", type=int, default=100, help="query pairs per map (default 100)")
    p.add_argument("--planners", nargs="+", default=None,
                   help="planners of `tango bench plan` (default: all)")
    p.add_argument("--workers", type=int, default=None, help="build workers")
    p.add_argument("--skip-plan", action="store_true", help="skip `tango bench plan`")
    p.add_argument("--out", default=None, help="output directory (default bench-out/seeds-ROBOT)")


def span(values: Sequence[float | None], fmt: str) -> str:
    """``median [min – max]`` of the finite values, formatted.

    Parameters
    ----------
    values : sequence of float or None
        None and non-finite values are left out.
    fmt : str
        ``"pct"`` (a fraction as a percentage), ``"g3"`` (3 significant digits) or ``"fN"``
        (N decimals).

    Returns
    -------
    str
        ``"–"`` without finite values; the median alone when min = max.
    """
    v = np.array([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if v.size == 0:
        return "–"

    def f(x: float) -> str:
        if fmt == "pct":
            return f"{100 * x:.0f} %"
        if fmt == "g3":
            return f"{x:.3g}"
        return f"{x:.{int(fmt[1:])}f}"

    med, lo, hi = float(np.median(v)), float(v.min()), float(v.max())
    return f(med) if lo == hi else f"{f(med)} [{f(lo)} – {f(hi)}]"


def _table(headers: list[str], rows: list[list[str]]) -> str:
    widths = [max(len(str(r[i])) for r in [headers, *rows]) for i in range(len(headers))]
    line = "| " + " | ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)) + " |"
    sep = "|" + "|".join("-" * (w + 2) for w in widths) + "|"
    body = ["| " + " | ".join(str(c).ljust(w) for c, w in zip(r, widths, strict=True)) + " |"
            for r in rows]
    return "\n".join([line, sep, *body])


def _one_seed(args: argparse.Namespace, seed: int, out: Path) -> dict[str, Any]:
    from tango_planner._format import to_jsonable
    from tango_planner.bench.plan import PLANNERS, BenchPlanOptions, benchmark_map, write_results
    from tango_planner.bench.query import run_query_benchmark
    from tango_planner.mapping import BuildOptions, build_map, save_map
    from tango_planner.robots import get_robot

    path = out / f"{args.robot}-seed{seed}.tmap"
    opts = BuildOptions(workers=args.workers) if args.workers else BuildOptions()
    from tango_planner.bench.build import cpu_seconds

    t0, c0 = time.perf_counter(), cpu_seconds()
    m = build_map(get_robot(args.robot), opts, rng=seed)
    build_s, build_cpu_s = time.perf_counter() - t0, cpu_seconds() - c0
    save_map(m, path)
    info = {"n_regions": int(m.graph.n_regions), "n_edges": int(m.graph.n_edges),
            "coverage": float(m.report.coverage.coverage)}
    query = to_jsonable(run_query_benchmark(m, args.pairs, seed, map_path=os.fspath(path),
                                            progress=False))
    plan: dict[str, Any] | None = None
    if not args.skip_plan:
        plan_dir = out / f"plan-seed{seed}"
        plan_dir.mkdir(parents=True, exist_ok=True)
        popts = BenchPlanOptions(n_pairs=args.pairs,
                                 planners=tuple(args.planners) if args.planners else PLANNERS)
        res = benchmark_map(m, popts, seed=seed, out_dir=os.fspath(plan_dir))
        plan, _ = write_results(res, os.fspath(plan_dir),
                                f"tango bench plan {path} --pairs {args.pairs} --seed {seed}")
    return {"seed": seed, "build_wall_s": build_s, "build_cpu_s": build_cpu_s, "info": info,
            "query": query, "plan": plan}


def report(runs: list[dict[str, Any]], args: argparse.Namespace, machine: str) -> str:
    """Markdown tables, ``median [min – max]`` over the seeds."""
    seeds = " ".join(str(r["seed"]) for r in runs)
    lines = [f"## `{args.robot}`: build-dependent figures over seeds {seeds}", "",
             f"Command: `tango bench seeds {args.robot} --seeds {seeds} --pairs {args.pairs}`"
             + (f" `--planners {' '.join(args.planners)}`" if args.planners else ""),
             f"({machine}). Each cell: median [min – max] over the seeds.", ""]
    maps = [["regions", span([r["info"]["n_regions"] for r in runs], "f0")],
            ["edges", span([r["info"]["n_edges"] for r in runs], "f0")],
            ["coverage of uniform safe configurations",
             span([r["info"]["coverage"] for r in runs], "pct")],
            ["build wall time [s]", span([r["build_wall_s"] for r in runs], "f1")],
            ["build CPU time [s] (with workers)",
             span([r.get("build_cpu_s", float("nan")) for r in runs], "f1")]]
    lines += [_table(["map", "value"], maps), ""]
    qs = [r["query"]["summary"] for r in runs]
    qrows = [["success", span([q["success_rate"] for q in qs], "pct")],
             ["independent re-check pass", span([q["recheck_pass_rate"] for q in qs], "pct")],
             ["query median [ms]", span([q["query_ms_p10_median_p90_max"][1] for q in qs],
                                         "g3")],
             ["query p90 [ms]", span([q["query_ms_p10_median_p90_max"][2] for q in qs], "g3")],
             ["query CPU median [ms]",
              span([q.get("query_cpu_ms_p10_median_p90_max", [np.nan] * 4)[1] for q in qs],
                   "g3")],
             ["query CPU p90 [ms]",
              span([q.get("query_cpu_ms_p10_median_p90_max", [np.nan] * 4)[2] for q in qs],
                   "g3")]]
    lines += [f"`tango bench query MAP --pairs {args.pairs}` (clearance 0, no trajectory):", "",
              _table(["query", "value"], qrows), ""]
    plans = [r["plan"] for r in runs if r["plan"] is not None]
    if plans:
        planners = list(plans[0]["summary"])
        rows = []
        for name in planners:
            row = [plans[0]["summary"][name].get("label", name)]
            for key, _, fmt in PLAN_FIELDS:
                vals = []
                for p in plans:
                    v = p["summary"].get(name, {}).get(key)
                    vals.append(v.get("median") if isinstance(v, dict) else v)
                row.append(span(vals, fmt))
            rows.append(row)
        lines += [f"`tango bench plan MAP --pairs {args.pairs}` (medians per run):", "",
                  _table(["planner", *[lab for _, lab, _ in PLAN_FIELDS]], rows), ""]
        comp_rows = []
        for c0 in plans[0].get("comparisons", []):
            b = c0["b"]
            fr = [next((c["fraction_higher"] for c in p["comparisons"] if c["b"] == b), None)
                  for p in plans]
            nb = [next((c["n_both"] - c["n_equal"] for c in p["comparisons"] if c["b"] == b),
                       None) for p in plans]
            of_nt = [next((c["n_higher"] / (c["n_both"] - c["n_equal"])
                           for c in p["comparisons"]
                           if c["b"] == b and c["n_both"] > c["n_equal"]), None)
                     for p in plans]
            comp_rows.append([f"TANGO vs {plans[0]['summary'].get(b, {}).get('label', b)}",
                              span(fr, "pct"), span(nb, "f0"), span(of_nt, "pct")])
        if comp_rows:
            lines += ["PDF score per pair, TANGO higher: of the pairs both solve, and of those "
                      "that do not tie (a tie is forced when the worst point of every path is "
                      "its start or goal):", "",
                      _table(["comparison", "TANGO higher", "pairs not tied",
                              "TANGO higher of not tied"], comp_rows), ""]
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from tango_planner.bench.robot_arg import robot_name
    from tango_planner.io.atomic import write_text
    from tango_planner.studies.machine import machine_line

    robot_name(args)
    if len(args.seeds) < 1 or args.pairs < 1:
        print("tango: error: need at least one seed and one pair", file=sys.stderr)
        return 2
    out = Path(args.out or f"bench-out/seeds-{args.robot}")
    out.mkdir(parents=True, exist_ok=True)
    runs = []
    for seed in args.seeds:
        print(f"seed {seed} ...", file=sys.stderr, flush=True)
        runs.append(_one_seed(args, seed, out))
    md = report(runs, args, machine_line())
    write_text(out / "seeds.md", md + "\n")
    write_text(out / "seeds.json", json.dumps(
        {"robot": args.robot, "seeds": args.seeds, "pairs": args.pairs, "runs": runs},
        indent=1, default=str))
    print(md)
    print(f"written: {os.fspath(out / 'seeds.md')}, {os.fspath(out / 'seeds.json')}")
    return 0
