"""Execution options of ``tango plan``: timing, speed, trajectory file, its rate and joint names,
Meshcat view.

Kept apart from :mod:`tango_planner.cli.plan` so that the planning command only registers these
options (:func:`add_arguments`), validates them before planning (:func:`validate`), parses them
into trajectory options (:func:`trajectory_options`; the defaults are the library's,
:meth:`PlanOptions.resolved <tango_planner.planning.plan.PlanOptions.resolved>`) and writes the
files after a successful plan (:func:`write_files`).
"""

from __future__ import annotations

import argparse
import math
from typing import TYPE_CHECKING, Any

from tango_planner.errors import InputError

if TYPE_CHECKING:
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.planning.plan import PlanResult
    from tango_planner.planning.trajectory import TrajectoryOptions

__all__ = ["add_arguments", "joint_names_map", "trajectory_options", "validate", "write_files"]

#: Default controller rate of ``--rate`` (Hz): Franka's control loop.
DEFAULT_RATE = 1000.0


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Register ``--timing``, ``--speed``, ``--trajectory``, ``--joint-names``, ``--rate`` and
    ``--view``."""
    from tango_planner.planning.trajectory import DEFAULT_SPEED

    p.add_argument("--timing", choices=["jerk", "stop", "blend"], default=None,
                   help="time parameterization: 'jerk' (default: jerk-limited, Ruckig, rest at "
                        "each vertex), 'stop' (TOPPRA-equivalent trapezoids, unlimited jerk) or "
                        "'blend' (TOPPRA through blended corners)")
    p.add_argument("--speed", type=float, default=None,
                   help="fraction in (0, 1] of the robot's velocity, acceleration and jerk "
                        f"limits (default {DEFAULT_SPEED:g}; 1.0 runs at the published limits, "
                        "where a real arm may fault)")
    p.add_argument("--trajectory", metavar="FILE",
                   help="write uniformly sampled q, q̇, q̈ of every joint of the real robot "
                        "(locked joints filled in): .csv, .json, .yaml (JointTrajectory-style) "
                        "or .mcap (ROS 2 JointTrajectory + DisplayTrajectory messages)")
    p.add_argument("--joint-names", metavar="MAP",
                   help="with --trajectory: rename joints for the robot's driver, "
                        "'old=new,...' or a prefix rule, e.g. 'panda_=fr3_' for a Franka "
                        "Research 3 (default: the URDF's names)")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE,
                   help=f"samples per second of --trajectory (default {DEFAULT_RATE:g})")
    p.add_argument("--view", metavar="FILE.html",
                   help="write a self-contained Meshcat page animating the robot along the "
                        "trajectory")


def validate(args: argparse.Namespace, cspace_map: CSpaceMap, start: Any, goal: Any) -> None:
    """Check the execution options before planning.

    Raises
    ------
    InputError
        Unknown trajectory extension, ``--view`` not ``.html``, rate or speed out of range,
        ``--blend`` with another ``--timing``, or more samples than the exporter accepts even
        for the fastest possible motion from start to goal.
    """
    from tango_planner.io.trajectory_export import (
        MAX_SAMPLES,
        check_rate,
        export_format,
    )

    if args.blend and args.timing not in (None, "blend"):
        raise InputError(f"--blend contradicts --timing {args.timing}")
    if getattr(args, "smooth", False) and args.timing == "jerk":
        raise InputError("--smooth trajectories are timed by TOPPRA (not jerk-limited); drop "
                         "--timing jerk, or drop --smooth")
    speed = _speed(args)
    if not (math.isfinite(speed) and 0.0 < speed <= 1.0):
        raise InputError(f"--speed must be in (0, 1], got {speed}")
    if args.joint_names is not None and args.trajectory is None:
        raise InputError("--joint-names renames the joints of --trajectory; give --trajectory")
    if args.view is not None and not str(args.view).lower().endswith((".html", ".htm")):
        raise InputError(f"--view file {args.view!r} must end in .html")
    try:
        check_rate(args.rate)
    except InputError as exc:
        raise InputError(f"--rate: {exc}") from None
    if args.trajectory is None:
        return
    export_format(args.trajectory)
    if args.joint_names is not None:
        joint_names_map(args, cspace_map)
    import numpy as np

    from tango_planner.planning.execution import min_duration

    robot = cspace_map.robot
    try:
        s = robot.check_configs(start)[0]
        g = robot.check_configs(goal)[0]
    except InputError:
        return  # the planner reports bad endpoints itself
    t_min = min_duration(s, g, robot.velocity_limits, robot.acceleration_limits,
                         robot.jerk_limits, speed=speed)
    n = int(np.ceil(t_min * args.rate)) + 1
    if n > MAX_SAMPLES:
        raise InputError(f"even the fastest motion from start to goal ({t_min:.4g} s) needs "
                         f"{n} samples at {args.rate:g} Hz, more than {MAX_SAMPLES}; lower "
                         "--rate or raise --speed")


def trajectory_options(args: argparse.Namespace) -> TrajectoryOptions | None:
    """The trajectory options ``--timing``/``--blend`` and ``--speed`` ask for.

    None when neither is given: the library's default (``PlanOptions.resolved``: jerk-limited,
    or TOPPRA's ``stop`` with ``--smooth``). The robot's jerk limits and the sample spacing are
    filled in by ``PlanOptions.resolved`` too.
    """
    from tango_planner.planning.plan import DEFAULT_TIMING
    from tango_planner.planning.trajectory import TrajectoryOptions

    if args.blend:
        import sys

        sys.stderr.write("tango plan: --blend is deprecated; use --timing blend\n")
    method = "blend" if args.blend else args.timing
    if method is None and args.speed is None:
        return None
    if method is None:
        method = "stop" if getattr(args, "smooth", False) else DEFAULT_TIMING
    return TrajectoryOptions(method=method, speed=_speed(args))  # type: ignore[arg-type]


def _speed(args: argparse.Namespace) -> float:
    """``--speed``, or the library's default (:data:`~tango_planner.planning.trajectory.
    DEFAULT_SPEED`) when it is not given."""
    from tango_planner.planning.trajectory import DEFAULT_SPEED

    return DEFAULT_SPEED if args.speed is None else float(args.speed)


def joint_names_map(args: argparse.Namespace, cspace_map: CSpaceMap) -> dict[str, str]:
    """``--joint-names`` parsed against the exported joints of the map's robot (empty without it).

    Raises
    ------
    InputError
        A malformed map, an unknown joint or a prefix no joint has.
    """
    if args.joint_names is None:
        return {}
    from tango_planner.io.ros2 import parse_joint_names
    from tango_planner.io.trajectory_export import joint_layout

    names, _, _ = joint_layout(cspace_map.robot)
    try:
        return parse_joint_names(args.joint_names, names)
    except InputError as exc:
        raise InputError(f"--joint-names: {exc}") from None


def write_files(args: argparse.Namespace, cspace_map: CSpaceMap, res: PlanResult
                ) -> dict[str, Any]:
    """Write ``--trajectory`` and ``--view`` for a successful plan.

    Returns
    -------
    dict
        What was written (``trajectory``: file, format, rate, samples, joints; ``view``: file),
        for the JSON output.

    Raises
    ------
    InputError
        Too many samples, an unwritable file, or exported samples that fail the safety check
        (never expected: the planner checked the same trajectory).
    """
    from tango_planner.io.trajectory_export import (
        export_format,
        sample_trajectory,
        write_trajectory,
    )
    from tango_planner.planning.trajectory import verify_executed

    out: dict[str, Any] = {}
    traj = res.trajectory
    if traj is None:
        return out
    if args.trajectory:
        st = sample_trajectory(traj, cspace_map.robot, args.rate)
        check = verify_executed(traj, cspace_map.safe_set, st.times)
        if not check.ok:
            raise InputError(f"the sampled trajectory failed the safety re-check "
                             f"({check.message}); nothing written")
        rename = joint_names_map(args, cspace_map)
        if export_format(args.trajectory) == "mcap":
            from tango_planner.io.ros2 import write_mcap

            write_mcap(args.trajectory, st, joint_names=rename)
        else:
            write_trajectory(args.trajectory, st, joint_names=rename)
        out["trajectory"] = {"file": str(args.trajectory),
                             "format": export_format(args.trajectory), "rate_hz": st.rate_hz,
                             "n_samples": int(st.times.size),
                             "joint_names": [rename.get(n, n) for n in st.joint_names],
                             "speed": st.speed, "checked": check.n_checked}
    if args.view:
        from tango_planner.viz.meshcat_view import write_view

        write_view(args.view, cspace_map.robot, traj, title=f"tango plan: {cspace_map.robot.name}")
        out["view"] = {"file": str(args.view)}
    return out
