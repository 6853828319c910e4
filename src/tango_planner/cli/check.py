"""``tango check MAP``: the full consistency check of a map file, and its verdict remembered.

Exit codes: 0 the map passed every check (integrity and re-derivation); 1 the map is refused
(the reason on stderr, or in the ``--json`` object); 2 bad arguments or no such file.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any


def register(sub: Any) -> None:
    p = sub.add_parser(
        "check", help="check a map file in full (integrity, re-derived density); exit 1 if "
                      "it is refused",
        description="Check a map file in full: every checksum, the integrity checks every "
                    "load runs, and the re-derivation of its density (sigma auto, quantile tau, "
                    "seeds safe and obstacles unsafe). A passing verdict is remembered by the "
                    "content's digest (see docs/map-file.md), so that loading this content "
                    "later skips the re-derivation. Exit 0: passed; 1: refused; 2: bad "
                    "arguments.")
    p.add_argument("map", help="map file written by 'tango build'")
    p.add_argument("--json", action="store_true",
                   help="print one JSON object (ok, error, digests, CPU seconds per level)")
    p.add_argument("--no-record", action="store_true",
                   help="do not remember a passing verdict (default: remember it)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from tango_planner.cli._common import check_input_file, print_json
    from tango_planner.errors import MapFormatError
    from tango_planner.mapping.loading import check_map_file, file_sha256

    path = check_input_file(args.map, "map")
    out: dict[str, Any] = {"file": path, "sha256": file_sha256(path)}
    try:
        res = check_map_file(path, record=not args.no_record)
    except MapFormatError as exc:
        if args.json:
            print_json({**out, "ok": False, "error": str(exc)})
        else:
            sys.stderr.write(f"tango: map refused: {exc}\n")
        return 1
    m = res.map
    out.update({
        "ok": True, "error": None, "content_sha256": res.content_sha256, "robot": m.robot.name,
        "n_regions": m.graph.n_regions, "n_edges": m.graph.n_edges,
        "cpu_s": {"read": res.read_cpu_s, "integrity": res.integrity_cpu_s,
                  "derived": res.derived_cpu_s},
        "verdict_file": res.verdict_file})
    if args.json:
        print_json(out)
    else:
        where = (f"verdict remembered in {res.verdict_file}" if res.verdict_file else
                 "verdict not remembered (--no-record, or the verdict cache is off or not "
                 "writable)")
        print(f"{path}: ok ({m.robot.name}, {m.graph.n_regions} regions; integrity "
              f"{res.integrity_cpu_s:.3f} CPU s, re-derivation {res.derived_cpu_s:.3f} CPU s); "
              f"{where}")
    return 0
