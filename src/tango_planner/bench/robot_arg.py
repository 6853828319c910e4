"""The robot argument of ``tango bench tt/build/seeds``: the positional ``ROBOT`` (kept working)
or ``--robot ROBOT``, as every other command names it; a built-in name or a robot file."""

from __future__ import annotations

import argparse
from typing import Any

from tango_planner.errors import InputError

__all__ = ["add_robot_argument", "robot_from_arg", "robot_name"]


def add_robot_argument(p: argparse.ArgumentParser, help_text: str,
                       default: str | None = None) -> None:
    """Register ``ROBOT`` (optional positional) and ``--robot ROBOT``, both into ``args.robot``.

    Parameters
    ----------
    p : argparse.ArgumentParser
    help_text : str
        What the robot is (e.g. "robot name (panda4, planar3)").
    default : str, optional
        The robot when neither is given; None: one of them is required (:func:`robot_name`).
    """
    # SUPPRESS: an absent positional leaves args.robot to --robot (or its default)
    p.add_argument("robot_positional", nargs="?", default=argparse.SUPPRESS, metavar="ROBOT",
                   help=f"{help_text}; same as --robot")
    p.add_argument("--robot", default=None, metavar="ROBOT",
                   help=f"{help_text}" + (f" (default {default})" if default else ""))
    p.set_defaults(robot_default=default)


def robot_name(args: argparse.Namespace) -> str:
    """The robot given positionally or by ``--robot`` (the positional wins when both are).

    Raises
    ------
    InputError
        Neither was given, or the two disagree.
    """
    pos = getattr(args, "robot_positional", None)
    if pos is not None and args.robot is not None and pos != args.robot:
        raise InputError(f"robot given twice: {pos!r} and --robot {args.robot!r}")
    name = pos or args.robot or getattr(args, "robot_default", None)
    if name is None:
        raise InputError("give the robot: ROBOT or --robot ROBOT")
    args.robot = name
    return str(name)


def robot_from_arg(args: argparse.Namespace) -> Any:
    """The robot :func:`robot_name` names: a built-in robot or a robot file
    (:func:`~tango_planner.robots.robot_file.resolve_robot`).

    Raises
    ------
    InputError
        As :func:`robot_name`.
    ConfigError
        Neither a built-in name nor a robot file, or the file's robot cannot be loaded.
    """
    from tango_planner.robots.robot_file import resolve_robot

    return resolve_robot(robot_name(args))
