"""``tango robots``: list the built-in robots."""

from __future__ import annotations

import argparse
import dataclasses
from typing import Any

from tango_planner.cli._common import format_table, print_json


def register(sub: Any) -> None:
    p = sub.add_parser("robots", help="list the built-in robots (dof, limits, locked joints, TCP)")
    p.add_argument("--json", action="store_true", help="print a JSON list instead of a table")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from tango_planner.robots import BUILTIN_ROBOTS, get_robot

    infos = []
    for name, entry in BUILTIN_ROBOTS.items():
        info = get_robot(name).describe()
        info["description"] = entry.description
        info["defaults"] = dataclasses.asdict(entry.defaults)
        infos.append(info)
    if args.json:
        print_json(infos)
        return 0
    rows = []
    for d in infos:
        limits = ", ".join(
            f"[{lo:.3g}, {hi:.3g}]" for lo, hi in zip(d["lower"], d["upper"], strict=True)
        )
        locked = ", ".join(f"{k}={v:.4g}" for k, v in d["locked"].items()) or "-"
        rows.append(
            [d["name"], d["dof"], limits, locked, d["tcp_frame"], d["collision_pairs"] or "none"]
        )
    print(format_table(["robot", "dof", "limits [rad]", "locked", "TCP", "collision pairs"], rows))
    return 0
