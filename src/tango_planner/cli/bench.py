"""``tango bench NAME ...``: benchmarks that print tables (medians of several runs, the machine).

Each benchmark is a module ``tango_planner.bench.NAME`` with ``DESCRIPTION``,
``add_arguments(parser)`` and ``run(args) -> int``; heavy imports happen inside ``run``.
"""

from __future__ import annotations

import importlib
from typing import Any

#: Benchmark modules in ``tango_planner.bench`` (missing ones are skipped).
BENCHES = ("robots", "tt", "iris", "build", "gcs", "query", "plan", "planar3", "seeds",
           "trajectory", "serve", "study")


def register(sub: Any) -> None:
    p = sub.add_parser("bench", help="run a benchmark and print its table")
    bsub = p.add_subparsers(dest="bench", metavar="BENCH", parser_class=type(p))
    for name in BENCHES:
        try:
            module = importlib.import_module(f"tango_planner.bench.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"tango_planner.bench.{name}":
                continue
            raise
        bp = bsub.add_parser(name, help=module.DESCRIPTION)
        module.add_arguments(bp)
        bp.set_defaults(handler=module.run)
    p.set_defaults(handler=None)
