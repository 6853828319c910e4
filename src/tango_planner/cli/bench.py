"""``tango bench NAME ...``: benchmarks that print tables (medians of several runs, the machine).

Each benchmark is a module ``tango_planner.bench.NAME`` with ``DESCRIPTION``,
``add_arguments(parser)`` and ``run(args) -> int``; heavy imports happen inside ``run``.
"""

from __future__ import annotations

import argparse
import importlib
from typing import Any

from tango_planner.cli._common import bounded_float, bounded_int

#: Bounds applied to every numeric benchmark option that does not set its own ``type`` check:
#: counts, sizes, seeds and times are finite and non-negative (a benchmark's own option checks,
#: where it has them, come on top).
MAX_INT = 10**9
MAX_FLOAT = 1e9

#: Benchmark modules in ``tango_planner.bench`` (missing ones are skipped).
BENCHES = ("robots", "tt", "iris", "build", "gcs", "query", "plan", "cold", "planar3", "seeds",
           "trajectory", "serve", "study", "mbm", "iriszo", "poses")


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
        bound_numbers(bp)
        bp.set_defaults(handler=module.run)
    p.set_defaults(handler=None)


def bound_numbers(parser: argparse.ArgumentParser) -> None:
    """Replace plain ``int``/``float`` option types by bounded ones (``[0, MAX_INT]``, finite
    ``[0, MAX_FLOAT]``), so a negative, NaN or infinite value is one readable argparse error
    (exit 2) instead of a traceback deep inside a benchmark; sub-commands included."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                bound_numbers(sub)
        elif action.type is int:
            action.type = bounded_int(0, MAX_INT)
        elif action.type is float:
            action.type = bounded_float(0.0, MAX_FLOAT)

