"""Benchmark of the GCS shortest-path solvers on random dense region graphs.

Maps: ``n`` random axis-aligned boxes in ``[0, 1]^d`` (side lengths uniform in a range), each
optionally cut by random half-spaces (so the regions are general polytopes), edges between
regions whose intersection has a Chebyshev radius above a minimum. Queries: random start and goal
points inside the union, far apart.

Compared, per query:

* ``ours``: :func:`~tango_planner.planning.gcs.solve_shortest_path` (``restriction``);
* ``dijkstra-only``: the exact convex restriction of the single Dijkstra sequence over the
  intersection centres (no further candidates, no improvement);
* ``exh20``: the best exact restriction over the 20 shortest region sequences (Yen's algorithm on
  the line graph);
* ``relax``: Drake's convex relaxation + rounding with Clarabel (small graphs only, when it
  finishes within its time limit); its relaxation optimum is a lower bound.

Run: ``python -m tango_planner.bench.gcs --regions 50 100 300 --queries 20``.
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.bench.gcs_baselines import exhaustive_restriction, k_shortest_sequences
from tango_planner.graph.build import build_graph
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.planning.gcs import GcsOptions, GcsWorkspace, solve_shortest_path
from tango_planner.planning.restriction import solve_restriction
from tango_planner.regions.polytope import Polytope

__all__ = ["DESCRIPTION", "add_arguments", "random_polytope_graph", "run"]

DESCRIPTION = ("GCS shortest path: our restriction solver vs exhaustive 20 sequences vs Drake "
               "relaxation")


def random_polytope_graph(n_regions: int, n_dim: int, *, side: tuple[float, float] = (0.15, 0.45),
                          n_cuts: int = 2, n_obstacles: int = 0,
                          obstacle_radius: tuple[float, float] = (0.12, 0.22),
                          rng: RngLike = None) -> RegionGraph:
    """A random dense region graph in ``[0, 1]^n_dim``.

    Each region is a box with uniform random corner and side lengths in ``side``, cut by
    ``n_cuts`` random half-spaces at a random depth that keep the box centre inside. With
    ``n_obstacles > 0``, random balls are placed first and boxes touching a ball are rejected,
    so the union of the regions has holes and shortest paths must wind around them.

    Parameters
    ----------
    n_regions, n_dim : int
    side : (float, float)
    n_cuts : int
    n_obstacles : int
    obstacle_radius : (float, float)
    rng : Generator, int or None

    Returns
    -------
    RegionGraph
    """
    gen = as_generator(rng)
    centres = gen.uniform(0.0, 1.0, (n_obstacles, n_dim))
    radii = gen.uniform(obstacle_radius[0], obstacle_radius[1], n_obstacles)
    regs: list[Polytope] = []
    for _ in range(1000 * n_regions):
        if len(regs) == n_regions:
            break
        w = gen.uniform(side[0], side[1], n_dim)
        lo = gen.uniform(0.0, 1.0 - w)
        if n_obstacles:
            nearest = np.clip(centres, lo, lo + w)
            if np.any(np.linalg.norm(nearest - centres, axis=1) < radii):
                continue
        P = Polytope.from_box(lo, lo + w)
        if n_cuts:
            a = gen.normal(size=(n_cuts, n_dim))
            a /= np.linalg.norm(a, axis=1)[:, None]
            c = lo + w / 2
            half = np.abs(a) @ (w / 2)  # support of the box around its centre
            b = a @ c + gen.uniform(0.3, 0.9, n_cuts) * half
            P = Polytope(np.vstack([P.A, a]), np.concatenate([P.b, b]))
        regs.append(P)
    return build_graph(regs, min_radius=1e-4)


def _random_query(graph: RegionGraph, gen: np.random.Generator,
                  min_dist: float) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
    """Start/goal: Chebyshev-ball-interior points of two random regions at least min_dist apart."""
    n = graph.regions[0].n_dim
    for _ in range(200):
        pts = []
        for r in gen.choice(graph.n_regions, 2, replace=False):
            P = graph.regions[int(r)]
            c, rad = P.chebyshev()
            for _ in range(50):
                x = c + gen.uniform(-1, 1, n) * 3 * rad
                if P.contains(x)[0]:
                    break
            else:
                x = c
            pts.append(x)
        if np.linalg.norm(pts[0] - pts[1]) >= min_dist and graph.containing(pts[0], 0.0).size > 0:
            return pts[0], pts[1]
    return None


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Command-line arguments of the benchmark."""
    parser.add_argument("--regions", type=int, nargs="+", default=[50, 100, 300],
                        help="numbers of regions of the random maps")
    parser.add_argument("--dim", type=int, default=4, help="dimension of the maps")
    parser.add_argument("--queries", type=int, default=20, help="queries per map (>= 5)")
    parser.add_argument("--cost", choices=["length", "energy"], default="length",
                        help="edge cost: Euclidean length or squared length (default: length)")
    parser.add_argument("--n-candidates", type=int, default=10,
                        help="cheapest distinct region sequences restricted (default 10)")
    parser.add_argument("--n-improve", type=int, default=2,
                        help="best candidates refined by alternating improvement (default 2)")
    parser.add_argument("--exhaustive", type=int, default=20,
                        help="number of shortest sequences for the exhaustive baseline (0: skip)")
    parser.add_argument("--relax-max-regions", type=int, default=30,
                        help="run Drake's relaxation on maps with at most this many regions")
    parser.add_argument("--relax-regions", type=int, nargs="*", default=[15, 25],
                        help="extra small maps on which the relaxation is compared")
    parser.add_argument("--relax-time-limit", type=float, default=60.0,
                        help="time limit of one relaxation solve, s (default 60)")
    parser.add_argument("--relax-queries", type=int, default=10,
                        help="at most this many queries per map run the relaxation")
    parser.add_argument("--side", type=float, nargs=2, default=[0.15, 0.45],
                        help="range of the random box side lengths (maps in [0,1]^dim)")
    parser.add_argument("--cuts", type=int, default=2, help="random half-space cuts per box")
    parser.add_argument("--obstacles", type=int, default=8,
                        help="random ball obstacles that the boxes avoid (holes in the map)")
    parser.add_argument("--trajectory", action="store_true",
                        help="also time-parameterize each path (stop vs blend vs smooth) with "
                             "the Panda joint 1-4 limits and report durations")
    parser.add_argument("--seed", type=int, default=0,
                        help="seed of the random maps and queries (default 0)")


def _pct(x: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(x), q)) if x else float("nan")


def run(args: argparse.Namespace) -> int:
    """Run the benchmark and print Markdown tables."""
    from tango_planner.studies.machine import machine_line

    gen = as_generator(args.seed)
    sizes = sorted(set(args.regions) | set(args.relax_regions))
    rows: list[dict[str, Any]] = []
    for n_reg in sizes:
        t_build = time.perf_counter()
        graph = random_polytope_graph(n_reg, args.dim, side=(args.side[0], args.side[1]),
                                      n_cuts=args.cuts, n_obstacles=args.obstacles, rng=gen)
        t_build = time.perf_counter() - t_build
        t_ws = time.perf_counter()
        ws = GcsWorkspace.build(graph)
        t_ws = time.perf_counter() - t_ws
        opts = GcsOptions(cost=args.cost, n_candidates=args.n_candidates,
                          n_improve=args.n_improve)
        stats: dict[str, list[float]] = {k: [] for k in (
            "t_ours", "t_dij", "t_exh", "t_relax", "gap_dij", "gap_ours", "gap_exh", "gap_relax",
            "lb_gap", "solves", "T_stop", "T_blend", "T_smooth", "t_stop", "t_blend",
            "t_smooth", "out_blend", "out_smooth")}
        warm = _random_query(graph, gen, 0.0)  # untimed warm-up (imports, caches)
        if warm is not None:
            solve_shortest_path(graph, warm[0], warm[1], options=opts, workspace=ws)
        n_q = 0
        n_relax_ok = 0
        n_relax_try = 0
        worst = 0.0
        for _ in range(args.queries):
            q = _random_query(graph, gen, 0.6)
            if q is None:
                continue
            s, t = q
            t0 = time.perf_counter()
            ours = solve_shortest_path(graph, s, t, options=opts, workspace=ws)
            t_ours = time.perf_counter() - t0
            if not ours.success:
                continue
            n_q += 1
            stats["t_ours"].append(t_ours)
            stats["solves"].append(ours.n_solves)
            t0 = time.perf_counter()
            dseq = solve_shortest_path(graph, s, t, options=GcsOptions(
                cost=args.cost, n_candidates=1, n_improve=1, max_improve_iters=0,
                max_point_updates=0, line_candidate=False), workspace=ws)
            stats["t_dij"].append(time.perf_counter() - t0)
            refs = {"ours": ours.cost, "dij": dseq.cost}
            if args.exhaustive:
                t0 = time.perf_counter()
                seqs = k_shortest_sequences(graph, s, t, args.exhaustive, cost=args.cost)
                _, ex = exhaustive_restriction(graph, s, t, seqs, args.cost)
                stats["t_exh"].append(time.perf_counter() - t0)
                refs["exh"] = ex.cost
            if n_reg <= args.relax_max_regions and n_relax_try < args.relax_queries:
                n_relax_try += 1
                t0 = time.perf_counter()
                rl = solve_shortest_path(graph, s, t, options=GcsOptions(
                    cost=args.cost, solver="gcs-relaxation",
                    relaxation_time_limit_s=args.relax_time_limit))
                stats["t_relax"].append(time.perf_counter() - t0)
                if rl.success:
                    n_relax_ok += 1
                    refs["relax"] = solve_restriction(graph.regions, rl.regions, s, t,
                                                      args.cost).cost
                    if rl.lower_bound is not None:
                        stats["lb_gap"].append(ours.cost / rl.lower_bound - 1.0)
            best_ref = min(v for k, v in refs.items() if k != "ours" and k != "dij")\
                if len(refs) > 2 else ours.cost
            best = min(best_ref, ours.cost)
            for k, v in refs.items():
                stats[f"gap_{k}" if k != "dij" else "gap_dij"].append(v / best - 1.0)
            worst = max(worst, ours.cost / best_ref - 1.0)
            if args.trajectory:
                _trajectory_stats(graph, ours, stats)
        rows.append({"n": n_reg, "edges": graph.n_edges, "lg": int(
            ws.lg_indices.size // 2), "build": t_build, "ws": t_ws, "q": n_q,
            "relax": f"{n_relax_ok}/{n_relax_try}", "worst": worst, **stats})

    print(f"## GCS shortest path, random {args.dim}-D polytope maps (box sides "
          f"{args.side[0]}–{args.side[1]}, {args.cuts} cuts, {args.obstacles} ball obstacles), "
          f"cost={args.cost}, "
          f"n_candidates={args.n_candidates}, n_improve={args.n_improve}, seed={args.seed}\n")
    print(f"command: python -m tango_planner.bench.gcs {' '.join(sys.argv[1:])}\n")
    print("| regions | edges | line-graph edges | workspace s | queries | ours median ms | "
          "ours p90 ms | solves median | dijkstra-only median ms | exh20 median ms | relax "
          "finished | relax median s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['n']} | {r['edges']} | {r['lg']} | {r['ws']:.3f} | {r['q']} | "
              f"{1e3 * _pct(r['t_ours'], 50):.1f} | {1e3 * _pct(r['t_ours'], 90):.1f} | "
              f"{_pct(r['solves'], 50):.0f} | {1e3 * _pct(r['t_dij'], 50):.1f} | "
              f"{1e3 * _pct(r['t_exh'], 50):.0f} | {r['relax']} | {_pct(r['t_relax'], 50):.2f} |")
    print("\nCost excess over the best solution found by any method (0 % = best):\n")
    print("| regions | ours median | ours p90 | ours max | dijkstra-only median | dijkstra-only "
          "p90 | exh20 median | exh20 p90 | relax+round median | ours vs best baseline max | "
          "ours / relaxation LB − 1, median | same, max |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        def f(key: str, q: float, r: dict[str, Any] = r) -> str:
            v = r[key]
            return f"{100 * _pct(v, q):.2f} %" if v else "–"
        print(f"| {r['n']} | {f('gap_ours', 50)} | {f('gap_ours', 90)} | {f('gap_ours', 100)} | "
              f"{f('gap_dij', 50)} | {f('gap_dij', 90)} | {f('gap_exh', 50)} | "
              f"{f('gap_exh', 90)} | {f('gap_relax', 50)} | {100 * r['worst']:.2f} % | "
              f"{f('lb_gap', 50)} | {f('lb_gap', 100)} |")
    if args.trajectory:
        print("\nTrajectories (Panda joint 1-4 limits: 2.175 rad/s; 15, 7.5, 10, 12.5 rad/s²), "
              "medians; 'outside' = samples outside every region (must be 0):\n")
        print("| regions | stop duration s | blend duration s | smooth duration s | stop ms | "
              "blend ms | smooth ms | blend outside | smooth outside |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            if not r["T_stop"]:
                continue
            print(f"| {r['n']} | {_pct(r['T_stop'], 50):.3f} | {_pct(r['T_blend'], 50):.3f} | "
                  f"{_pct(r['T_smooth'], 50):.3f} | {1e3 * _pct(r['t_stop'], 50):.1f} | "
                  f"{1e3 * _pct(r['t_blend'], 50):.1f} | {1e3 * _pct(r['t_smooth'], 50):.1f} | "
                  f"{int(sum(r['out_blend']))} | {int(sum(r['out_smooth']))} |")
    print()
    print(machine_line())
    return 0


def _trajectory_stats(graph: RegionGraph, sol: Any, stats: dict[str, list[float]]) -> None:
    """Durations and safety (samples inside the union of regions) of stop / blend / smooth."""
    from tango_planner.planning.smooth import smooth_trajectory
    from tango_planner.planning.trajectory import TrajectoryOptions, time_parameterize

    n = graph.regions[0].n_dim
    vel = np.full(n, 2.175)
    acc = np.resize(np.array([15.0, 7.5, 10.0, 12.5]), n)
    def outside(P: NDArray[np.float64]) -> int:
        return int(np.sum(np.all(graph.violation(P) > 1e-6, axis=1)))

    t0 = time.perf_counter()
    tr = time_parameterize(sol.waypoints, vel, acc, TrajectoryOptions(speed=1.0))
    stats["t_stop"].append(time.perf_counter() - t0)
    stats["T_stop"].append(tr.duration_s)
    t0 = time.perf_counter()
    tb = time_parameterize(sol.waypoints, vel, acc, TrajectoryOptions(method="blend", speed=1.0),
                           regions=graph.regions)
    stats["t_blend"].append(time.perf_counter() - t0)
    stats["T_blend"].append(tb.duration_s)
    stats["out_blend"].append(outside(tb.positions))
    t0 = time.perf_counter()
    sm = smooth_trajectory(graph.regions, sol.regions, sol.points[0], sol.points[-1], vel, acc)
    stats["t_smooth"].append(time.perf_counter() - t0)
    if sm.trajectory is not None:
        stats["T_smooth"].append(sm.trajectory.duration_s)
        stats["out_smooth"].append(outside(sm.trajectory.positions))


def main(argv: list[str] | None = None) -> int:
    """Entry point for ``python -m tango_planner.bench.gcs``."""
    parser = argparse.ArgumentParser(description=DESCRIPTION)
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
