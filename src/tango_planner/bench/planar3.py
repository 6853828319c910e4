"""``tango bench planar3 --out DIR``: the planar 3-DoF study with timings over ``--runs``.

The study itself (what is computed, the files written) is :mod:`tango_planner.studies.planar3`;
this module only adds the benchmark's command-line options and prints its tables. The study is
imported inside :func:`run`, so that listing the benchmarks (``tango bench --help``) stays fast.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from pathlib import Path

__all__ = ["DESCRIPTION", "add_arguments", "main", "run"]

DESCRIPTION = ("planar 3-DoF study: Yoshikawa/Riemannian density vs TT, draws near "
               "singularities, regions + path, arm motion (paper Figs. 5-8)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``tango bench planar3``."""
    parser.add_argument("--out", default="tango-planar3",
                        help="output folder, created if missing (default: tango-planar3)")
    parser.add_argument("--seed", type=int, default=0, help="master seed (default 0)")
    parser.add_argument("--runs", type=int, default=5,
                        help="repetitions of TT-cross and of the query's planning for median "
                             "times (default 5)")
    parser.add_argument("--bins", type=int, default=128, help="bins per joint (default 128)")
    parser.add_argument("--draws", type=int, default=10_000,
                        help="draws per sampler for the singularity comparison (default 1e4)")
    parser.add_argument("--smin-threshold", type=float, default=0.25,
                        help="near-singular: σ_min(J) below this, m (default 0.25)")
    parser.add_argument("--candidates", type=int, default=8,
                        help="random pairs planned to choose the query (default 8)")
    parser.add_argument("--json", action="store_true", help="print summary.json instead")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")


def _stderr(line: str) -> None:
    sys.stderr.write(f"[planar3] {line}\n")


def run(args: argparse.Namespace) -> int:
    """Run the study from parsed arguments; prints the tables (or JSON) and the machine.

    Raises
    ------
    ConfigError, InputError
        Invalid options or an output folder that cannot be written.
    """
    from tango_planner.mapping.options import BuildOptions
    from tango_planner.studies.machine import machine_line
    from tango_planner.studies.planar3 import (
        StudyOptions,
        prepare_out_dir,
        run_study,
        summary_json,
        summary_markdown,
        write_outputs,
    )

    t0 = time.perf_counter()
    opts = StudyOptions(bins=args.bins, n_draws=args.draws, smin_threshold=args.smin_threshold,
                        n_timing_runs=args.runs, n_candidates=args.candidates,
                        build=BuildOptions(bins=args.bins))
    out_dir = prepare_out_dir(args.out)
    study = run_study(opts, seed=args.seed, log=None if args.quiet else _stderr,
                      progress=not args.quiet)
    command = "tango bench planar3 " + " ".join(
        [f"--out {shlex.quote(str(args.out))}", f"--seed {args.seed}", f"--runs {args.runs}",
         f"--bins {args.bins}", f"--draws {args.draws}",
         f"--smin-threshold {args.smin_threshold:g}", f"--candidates {args.candidates}"])
    paths = write_outputs(study, out_dir, command=command, started_at=t0)
    if args.json:
        sys.stdout.write(json.dumps(summary_json(study), indent=2) + "\n")
    else:
        print(summary_markdown(study))
        print()
        print(machine_line())
        print(f"files: {', '.join(sorted(Path(p).name for p in paths.values()))} in {out_dir}")
    return 0


def main() -> int:
    """``python -m tango_planner.bench.planar3``: the same as ``tango bench planar3``."""
    parser = argparse.ArgumentParser(prog="python -m tango_planner.bench.planar3",
                                     description=DESCRIPTION)
    add_arguments(parser)
    return run(parser.parse_args())


if __name__ == "__main__":
    raise SystemExit(main())
