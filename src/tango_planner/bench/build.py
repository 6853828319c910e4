"""``tango bench build ROBOT``: the whole map build, stage by stage, with an independent check.

Each run builds the map with the paper's parameters (``BuildOptions`` defaults for the robot) and a
different seed; the table shows the median over runs of each stage's wall time and CPU time (of
the building process; the total also with its worker processes), the median IRIS
time per region, counts, coverage, and an **independent certificate check**: 10⁴ fresh uniform
points per region (rejection sampling from its exact bounding box), classified with the true
metric and self-collision at the build threshold, reporting the measured unsafe fraction.

``--variants`` adds builds with single options changed (our deviations from a literal reading
of the paper), so their effect is measured side by side in the same run.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from typing import Any

import numpy as np

DESCRIPTION = "map build time per stage, counts, coverage, independent certificate check"

#: Named single-option changes for --variants.
VARIANTS: dict[str, dict[str, Any]] = {
    "paper-seeding": {"seeding": "paper"},
    "worst-obstacles": {"obstacle_selection": "worst"},
    "no-margin": {"tau_margin": 1.0},
    "uniform-draws": {"sampler": "uniform"},
}


def add_arguments(p: argparse.ArgumentParser) -> None:
    from tango_planner.bench.robot_arg import add_robot_argument

    add_robot_argument(p, "built-in robot name")
    p.add_argument("--runs", type=int, default=3, help="builds with seeds 0..runs-1 (default 3)")
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--check-points", type=int, default=10_000,
                   help="uniform points per region of the independent check (default 1e4)")
    p.add_argument("--variants", default="",
                   help=f"comma-separated extra builds (one run each): {', '.join(VARIANTS)}")
    p.add_argument("--json", action="store_true", help="print JSON")


def independent_check(m: Any, n_points: int, seed: int = 12345) -> dict[str, float]:
    """Fresh uniform points in every region, checked at the build threshold (and at τ)."""
    from tango_planner.regions.certify import sample_uniform

    rng = np.random.default_rng(seed)
    strict = m.build_safe_set
    fr_build, fr_tau = [], []
    for reg in m.regions:
        x = sample_uniform(reg.polytope, n_points, rng, box=(reg.box_lower, reg.box_upper))
        rep = strict.classify(x)
        fr_build.append(1.0 - float(rep.safe.mean()))
        fr_tau.append(1.0 - float(np.mean(rep.in_limits & ~rep.collides
                                          & (rep.p >= m.safe_set.tau))))
    fb = np.asarray(fr_build)
    ft = np.asarray(fr_tau)
    eps = m.epsilon
    return {"max_unsafe_build": float(fb.max()), "mean_unsafe_build": float(fb.mean()),
            "n_above_eps_build": int(np.sum(fb > eps)), "max_unsafe_tau": float(ft.max()),
            "n_above_eps_tau": int(np.sum(ft > eps)), "n_regions": len(fb)}


def cpu_seconds() -> float:
    """User + system CPU seconds of this process and of its waited-for children (the build's
    worker pools are waited for when the build ends)."""
    import resource

    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def _one(robot: Any, opts: Any, seed: int, n_check: int) -> dict[str, Any]:
    from tango_planner.mapping import build_map

    c0 = cpu_seconds()
    m = build_map(robot, opts, rng=seed)
    cpu_s = cpu_seconds() - c0
    rep = m.report.to_dict()
    return {"seed": seed, "timings_s": rep["timings_s"], "cpu_s": cpu_s, "regions": rep["regions"],
            "coverage": rep["coverage"], "tt": rep["tt"], "samples": rep["samples"],
            "n_regions": m.graph.n_regions, "n_edges": m.graph.n_edges,
            "check": independent_check(m, n_check)}


def run(args: argparse.Namespace) -> int:
    from tango_planner._format import format_table, to_jsonable
    from tango_planner.bench.robot_arg import robot_from_arg
    from tango_planner.mapping import BuildOptions
    from tango_planner.mapping.build import STAGES
    from tango_planner.studies.machine import machine_info, machine_line

    robot = robot_from_arg(args)
    base = BuildOptions(workers=args.workers)
    runs = [_one(robot, base, seed, args.check_points) for seed in range(args.runs)]
    variants = {}
    for name in [v for v in args.variants.split(",") if v]:
        if name not in VARIANTS:
            from tango_planner.errors import ConfigError

            raise ConfigError(f"unknown variant {name!r}; choose from {', '.join(VARIANTS)}")
        variants[name] = _one(robot, replace(base, **VARIANTS[name]), 0, args.check_points)
    if args.json:
        print(json.dumps(to_jsonable({"runs": runs, "variants": variants,
                                      "machine": machine_info()}), indent=1))
        return 0

    def med(get: Any, rs: list[dict[str, Any]]) -> float:
        return float(np.median([get(r) for r in rs]))

    print(f"tango bench build {args.robot} --runs {args.runs} --workers {args.workers} "
          f"(paper parameters: {base.resolved(robot).to_dict()})")
    rows = [[st, f"{med(lambda r, s=st: r['timings_s'].get(s, np.nan), runs):.2f}",
             f"{med(lambda r, s=st: r['timings_s'].get('cpu:' + s, np.nan), runs):.2f}"]
            for st in STAGES]
    rows.append(["total", f"{med(lambda r: r['timings_s']['total'], runs):.2f}",
                 f"{med(lambda r: r['timings_s'].get('cpu:total', np.nan), runs):.2f}"])
    rows.append(["total with worker processes", "",
                 f"{med(lambda r: r['cpu_s'], runs):.2f}"])
    rows.append(["median IRIS per region [ms]",
                 f"{1e3 * med(lambda r: r['timings_s']['median_iris_region'], runs):.1f}", ""])
    print(format_table(["stage (median over runs)", "wall [s]", "CPU [s]"], rows))
    print("CPU: this process's time.process_time per stage (worker processes' CPU only in the "
          "'with worker processes' total; --workers 1 puts every stage's CPU in its row)")

    def facts(r: dict[str, Any]) -> list[Any]:
        c, reg, ck = r["coverage"], r["regions"], r["check"]
        return [r["timings_s"]["total"], r["cpu_s"], reg["n_grown"], reg["n_dropped"],
                r["n_regions"], r["n_edges"], f"{c['coverage']:.1%}",
                f"{c['coverage_best_half']:.1%}",
                f"{ck['max_unsafe_build']:.4f}", ck["n_above_eps_build"],
                f"{ck['max_unsafe_tau']:.4f}"]

    head = ["build", "wall s", "CPU s", "grown", "dropped", "kept", "edges", "coverage",
            "cov. best half", "max unsafe (build τ)", "#>ε", "max unsafe (τ)"]
    table = [[f"seed {r['seed']}", *facts(r)] for r in runs]
    table += [[f"{name} (seed 0)", *facts(r)] for name, r in variants.items()]
    print(format_table(head, table))
    print(f"independent check: {args.check_points} fresh uniform points per region; ε = "
          f"{base.epsilon}, δ = {base.delta}")
    print(machine_line())
    return 0


if __name__ == "__main__":  # pragma: no cover
    parser = argparse.ArgumentParser(prog="python -m tango_planner.bench.build")
    add_arguments(parser)
    raise SystemExit(run(parser.parse_args()))
