"""``tango robots``: list the built-in robots (or describe a robot file); the robot arguments
that ``tango build`` shares (a name, ``--robot-file``, or ``--urdf ... --tcp ...``)."""

from __future__ import annotations

import argparse
import dataclasses
from typing import Any

from tango_planner.cli._common import format_table, print_json
from tango_planner.errors import ConfigError

__all__ = ["add_robot_source_arguments", "register", "robot_from_args", "run"]


def add_robot_source_arguments(p: argparse.ArgumentParser) -> None:
    """``--robot-file`` and the inline URDF robot (``--urdf --srdf --tcp --package-dir --lock
    --joints --name``), read by :func:`robot_from_args`."""
    g = p.add_argument_group("robot from files (instead of a built-in name; docs/robots.md)")
    g.add_argument("--robot-file", metavar="FILE", default=None,
                   help="robot file (YAML: urdf, srdf, tcp, joints, locked, limits with sources)")
    g.add_argument("--urdf", metavar="FILE", default=None, help="URDF of the robot")
    g.add_argument("--srdf", metavar="FILE", default=None,
                   help="SRDF: disabled collision pairs, default pose of locked joints")
    g.add_argument("--tcp", metavar="FRAME", default=None,
                   help="TCP frame of the metrics (a URDF link); required with --urdf")
    g.add_argument("--package-dir", metavar="DIR", action="append", default=[],
                   help="folder resolving package:// URIs (repeatable)")
    g.add_argument("--lock", metavar="JOINT=VALUE", action="append", default=[],
                   help="lock a joint at VALUE (rad or m), or at the SRDF default state with "
                        "JOINT alone (repeatable)")
    g.add_argument("--joints", metavar="J1,J2,...", default=None,
                   help="the active joints; every other movable joint is locked (SRDF default "
                        "state, else 0, else the middle of its range)")
    g.add_argument("--name", default=None, help="robot name with --urdf (default: the URDF "
                                                "file's stem)")


def robot_from_args(args: argparse.Namespace) -> Any:
    """The robot that ``ROBOT``, ``--robot-file`` or ``--urdf`` names (exactly one of them).

    Raises
    ------
    ConfigError
        None or several given, URDF options without ``--urdf``, ``--urdf`` without ``--tcp``,
        or any error of loading the robot.
    """
    from tango_planner.robots.robot_file import resolve_robot, robot_from_urdf_args

    given = [k for k, v in (("ROBOT", args.robot), ("--robot-file", args.robot_file),
                            ("--urdf", args.urdf)) if v is not None]
    if len(given) != 1:
        raise ConfigError("give the robot once: a built-in name or robot file (ROBOT), "
                          "--robot-file FILE, or --urdf FILE --tcp FRAME"
                          + (f" (got {', '.join(given)})" if given else ""))
    inline = [f for f, v in (("--srdf", args.srdf), ("--tcp", args.tcp),
                             ("--package-dir", args.package_dir), ("--lock", args.lock),
                             ("--joints", args.joints), ("--name", args.name)) if v]
    if args.urdf is None:
        if inline:
            raise ConfigError(f"{', '.join(inline)} need --urdf (a robot file names these "
                              "itself)")
        return resolve_robot(args.robot if args.robot is not None else args.robot_file)
    if args.tcp is None:
        raise ConfigError("--urdf needs --tcp FRAME (the TCP frame of the metrics)")
    return robot_from_urdf_args(args.urdf, args.srdf, args.tcp, name=args.name,
                                package_dirs=args.package_dir, lock=args.lock,
                                joints=args.joints)


def register(sub: Any) -> None:
    p = sub.add_parser("robots", help="list the built-in robots (dof, limits, locked joints, TCP)")
    p.add_argument("robot_file", nargs="?", default=None, metavar="ROBOT_FILE",
                   help="describe this robot file's robot instead (limits and their sources, "
                        "the defaults the rule gives)")
    p.add_argument("--json", action="store_true", help="print a JSON list instead of a table")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from tango_planner.robots import BUILTIN_ROBOTS, get_robot, robot_defaults

    infos = []
    if getattr(args, "robot_file", None):
        from tango_planner.robots.robot_file import read_robot_file

        rf = read_robot_file(args.robot_file)
        robot = rf.load()
        info = robot.describe()
        info["description"] = rf.description or f"robot file {rf.path}"
        info["limit_sources"] = rf.sources
        info["defaults"] = dataclasses.asdict(robot_defaults(robot))
        infos.append(info)
    else:
        for name, entry in BUILTIN_ROBOTS.items():
            robot = get_robot(name)
            info = robot.describe()
            info["description"] = entry.description
            if entry.limit_sources:
                info["limit_sources"] = dict(entry.limit_sources)
            info["defaults"] = dataclasses.asdict(robot_defaults(robot))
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
