"""``tango demo``: the whole TANGO pipeline on the built-in planar 3-DoF arm, with a fixed seed.

It builds the default map (the same as ``tango build planar3 --seed S``), chooses one query by a
fixed rule (see :func:`tango_planner.studies.planar3.choose_query`), plans it, runs the planar study
(densities vs their tensor trains, draws near singularities) and writes a folder with the figures,
``summary.md``/``summary.json``, ``plan.json``, the map file and a self-contained
``report.html``, whose path is printed on the last line of stdout. The work is done by
:mod:`tango_planner.studies.planar3` (one implementation for the demo and ``tango bench planar3``).

``--quick`` runs the same pipeline on a coarse grid with a small map (a smoke test of the
installation in seconds); ``--samples N`` only prints the density statistics over ``N`` uniform
samples and exits (no build).
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from typing import Any

#: Default output folder.
DEFAULT_OUT = "tango-demo"


def register(sub: Any) -> None:
    from tango_planner.cli._common import MAX_SEED, bounded_int

    p = sub.add_parser("demo", help="run the whole pipeline on planar3 and write an HTML report")
    p.add_argument("--out", default=DEFAULT_OUT,
                   help=f"output folder, created if missing (default: {DEFAULT_OUT})")
    p.add_argument("--seed", type=bounded_int(0, MAX_SEED), default=0,
                   help="random seed, an integer in [0, 2^63 - 1] (default 0)")
    p.add_argument("--draws", type=int, default=None,
                   help="draws per sampler for the singularity comparison (default 1e4; "
                        "--quick: 2000)")
    p.add_argument("--quick", action="store_true",
                   help="coarse 32-bin grid and a small map: a smoke run in seconds")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.add_argument("--samples", type=bounded_int(1, 10_000_000), default=None, metavar="N",
                   help="only print the planar3 density statistics over N uniform samples")
    p.add_argument("--panda", action=argparse.BooleanOptionalAction, default=None,
                   help="add a Panda plan (small panda4 map, ~25 s) to the report's execution "
                        "section (default: on, off with --quick)")
    p.set_defaults(handler=run)


def demo_options(quick: bool = False, draws: int | None = None) -> Any:
    """The :class:`~tango_planner.studies.planar3.StudyOptions` of the demo.

    Full: the paper's planar3 parameters (128 bins, default map, 10⁴ draws per sampler), one
    timing repetition. Quick: 32 bins, a small map (3000 + 3000 draws, ≤ 24 regions) and 2000
    draws per sampler.

    Raises
    ------
    ConfigError
        ``draws`` < 1.
    """
    from tango_planner.mapping import BuildOptions
    from tango_planner.studies.planar3 import StudyOptions

    if not quick:
        return StudyOptions(n_draws=10_000 if draws is None else draws)
    build = BuildOptions(bins=32, n_good=3000, n_bad=3000, n_seeds=100, n_obstacles=2000,
                         max_regions=24, workers=1)
    return StudyOptions(bins=32, n_draws=2000 if draws is None else draws, n_overlay=1000,
                        n_candidates=4, build=build)


def _stats(samples: int, seed: int) -> int:
    import numpy as np

    from tango_planner.cli._common import format_table
    from tango_planner.errors import ConfigError
    from tango_planner.metrics import DensityOptions, make_density
    from tango_planner.robots import default_gamma, get_robot

    if samples < 1:
        raise ConfigError(f"--samples must be >= 1, got {samples}")
    robot = get_robot("planar3")
    rng = np.random.default_rng(seed)
    q = rng.uniform(robot.lower, robot.upper, size=(samples, robot.dof))
    rows = []
    for metric in ("riemannian", "yoshikawa"):
        gamma = default_gamma(robot, metric)
        dens = make_density(robot, DensityOptions(metric=metric, gamma=gamma))
        p = dens(q)
        qs = np.quantile(p, [0.1, 0.2, 0.5, 0.9])
        rows.append([metric, gamma, f"{dens.sigma:.4f}", f"{p.mean():.4f}", f"{qs[0]:.4f}",
                     f"{qs[1]:.4f}", f"{qs[2]:.4f}", f"{qs[3]:.4f}", f"{np.mean(p < 1e-3):.4f}"])
    print(f"planar3 density over {samples} uniform samples (seed {seed})")
    print(format_table(["metric", "γ", "σ [m]", "mean p", "p10", "p20 (τ)", "median", "p90",
                        "frac p<1e-3"], rows))
    return 0


def _stderr(line: str) -> None:
    sys.stderr.write(f"[demo] {line}\n")


def run(args: argparse.Namespace) -> int:
    if args.samples is not None:
        return _stats(args.samples, args.seed)
    from tango_planner.studies.planar3 import prepare_out_dir, run_study, write_outputs

    t0 = time.perf_counter()
    opts = demo_options(args.quick, args.draws)  # validate options before touching the disk
    out_dir = prepare_out_dir(args.out)
    study = run_study(opts, seed=args.seed, log=None if args.quiet else _stderr,
                      progress=not args.quiet)
    command = " ".join(["tango demo", f"--out {shlex.quote(str(args.out))}",
                        f"--seed {args.seed}"]
                       + (["--quick"] if args.quick else [])
                       + ([f"--draws {args.draws}"] if args.draws is not None else []))
    paths = write_outputs(study, out_dir, command=command, started_at=t0)
    from tango_planner.cli._demo_execution import write_execution

    panda = (not args.quick) if args.panda is None else args.panda
    paths.update(write_execution(out_dir, study.cspace_map, study.query.result.start,
                                 study.query.result.goal, panda=panda, seed=args.seed,
                                 report=paths["report"], log=None if args.quiet else _stderr))
    r = study.query.result
    m = study.cspace_map
    y, rr = study.densities
    sing = {s.sampler: s for s in study.singularity}
    print(f"tango demo on planar3 (seed {args.seed}): map with {m.graph.n_regions} regions and "
          f"{m.graph.n_edges} edges; query {study.query.index}: {r.status}, "
          f"{r.waypoints.shape[0]} waypoints, path length {r.path_length:.3f} rad, PDF score "
          + ("n/a" if r.pdf_score is None else f"{r.pdf_score:.4g}")
          + f" (τ = {m.safe_set.tau:.4g})")
    print(f"TT grid error: Yoshikawa {y.full_rel_error:.2e}, Riemannian {rr.full_rel_error:.2e};"
          f" near-singular draws: "
          + ", ".join(f"{k} {v.frac_near_singular:.2%}" for k, v in sing.items()))
    print(f"done in {time.perf_counter() - t0:.1f} s; report:")
    print(paths["report"])
    return 0 if r.success else 1
