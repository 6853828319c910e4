"""``tango info MAP``: what a map holds (``--json``: the keys of :meth:`CSpaceMap.info`)."""

from __future__ import annotations

import argparse
from typing import Any


def register(sub: Any) -> None:
    p = sub.add_parser("info", help="describe a map file")
    p.add_argument("map", help="map file written by 'tango build'")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from tango_planner.cli._common import check_input_file, print_json
    from tango_planner.mapping.build import format_summary
    from tango_planner.mapping.loading import load_map

    m = load_map(check_input_file(args.map, "map"))
    if args.json:
        print_json(m.info())
    else:
        print(format_summary(m))
    return 0
