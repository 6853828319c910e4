"""Controller-ready trajectory files: uniformly sampled q, q̇, q̈ of every joint of the real robot.

:func:`export_trajectory` samples a :class:`~tango_planner.planning.trajectory.Trajectory` at
``t_k = k / rate`` (``k = 0..N``, the last tick at or after the end, where the robot rests at the
goal) and writes, by the file's extension (the contract documented in docs/execution.md):

* ``.csv``: a header row ``t,<joint>...,<joint>_vel...,<joint>_acc...`` and one row per sample;
* ``.json``: ``joint_names``, ``times``, ``positions``, ``velocities``, ``accelerations`` (lists of
  rows), plus ``robot``, ``rate_hz``, ``speed``, ``duration_s`` and the limits (already scaled by
  the speed) the motion respects;
* ``.yaml`` / ``.yml``: a ROS ``trajectory_msgs/JointTrajectory``-style document
  (``joint_names``; ``points`` with ``positions``, ``velocities``, ``accelerations`` and
  ``time_from_start: {sec, nanosec}``);
* ``.mcap``: ROS 2 messages without ROS (:mod:`tango_planner.io.ros2`): one
  ``trajectory_msgs/msg/JointTrajectory`` and one ``moveit_msgs/msg/DisplayTrajectory``.

Joints: the real robot's joints in URDF order (:func:`joint_layout`): the planned ones with their
samples, the locked ones at their locked value with zero velocity and acceleration. The Panda's
two finger joints belong to the gripper, which has its own controller (``franka_gripper``), and
are left out unless ``include_gripper=True``. Numbers are written with 17 significant digits (they
read back bit-exactly), so finite differences of the positions reproduce the motion. The
``joint_names`` argument of :func:`write_trajectory` renames joints for the robot's driver (e.g.
a Franka Research 3's ``fr3_joint1..7``) in every format.

Files are written atomically (temp file in the same folder, then rename).
"""

from __future__ import annotations

import json
import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import InputError
from tango_planner.io.atomic import atomic_output

if TYPE_CHECKING:
    from tango_planner.robots.robot import Robot


class Trajectory(Protocol):
    """What the exporter needs of a trajectory (``planning.trajectory.Trajectory`` has it): the
    exporter sits below the planner in the layers and depends on this interface only."""

    @property
    def positions(self) -> NDArray[np.float64]: ...

    @property
    def duration_s(self) -> float: ...

    @property
    def speed(self) -> float: ...

    @property
    def method(self) -> str: ...

    def sample(self, times: NDArray[np.float64]) -> tuple[
            NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...

__all__ = ["FORMATS", "MAX_RATE_HZ", "MAX_SAMPLES", "SampledTrajectory", "check_rate",
           "check_sample_count", "export_format", "export_trajectory", "joint_layout", "renamed",
           "sample_trajectory", "write_trajectory"]

FloatArray = NDArray[np.float64]

#: File extension → format.
FORMATS = {".csv": "csv", ".json": "json", ".yaml": "yaml", ".yml": "yaml", ".mcap": "mcap"}
#: Largest sampling rate accepted (Hz); Franka's control loop runs at 1 kHz.
MAX_RATE_HZ = 10_000.0
#: Largest number of samples written (1000 s at 1 kHz: ≈ 0.2 GB of arrays for 7 joints, more as
#: text); beyond it the file would not fit a controller's buffer or a reader's memory.
MAX_SAMPLES = 1_000_000


def export_format(path: str | os.PathLike[str]) -> str:
    """The format of a trajectory file from its extension.

    Returns
    -------
    str
        ``"csv"``, ``"json"`` or ``"yaml"``.

    Raises
    ------
    InputError
        Any other extension.
    """
    ext = Path(path).suffix.lower()
    if ext not in FORMATS:
        raise InputError(f"trajectory file {os.fspath(path)!r} must end in .csv, .json, .yaml, "
                         f".yml or .mcap, got {ext or 'no extension'!r}")
    return FORMATS[ext]


def check_rate(rate: float) -> float:
    """Validate a sampling rate: finite, ``0 < rate ≤ MAX_RATE_HZ``.

    Raises
    ------
    InputError
        Out of range or not finite.
    """
    r = float(rate)
    if not (math.isfinite(r) and 0.0 < r <= MAX_RATE_HZ):
        raise InputError(f"rate must be in (0, {MAX_RATE_HZ:g}] Hz, got {rate}")
    return r


def check_sample_count(duration_s: float, rate: float) -> int:
    """Number of samples of a ``duration_s`` motion at ``rate``; ≤ :data:`MAX_SAMPLES`.

    Raises
    ------
    InputError
        More than :data:`MAX_SAMPLES` samples would be needed.
    """
    n = math.ceil(duration_s * rate - 1e-9) + 1
    if n > MAX_SAMPLES:
        raise InputError(f"a {duration_s:.4g} s trajectory at {rate:g} Hz needs {n} samples, "
                         f"more than {MAX_SAMPLES}; lower --rate or raise --speed")
    return n


def _urdf_joint_order(robot: Robot) -> list[str] | None:
    from tango_planner.robots.urdf import robot_urdf

    found = robot_urdf(robot)
    if found is None:
        return None
    urdf = found[0]
    try:
        root = ET.parse(urdf).getroot()
    except (OSError, ET.ParseError):
        return None
    return [j.get("name", "") for j in root.iter("joint")
            if j.get("type") not in ("fixed", None)]


def joint_layout(robot: Robot, *, include_gripper: bool = False
                 ) -> tuple[tuple[str, ...], FloatArray, NDArray[np.int64]]:
    """The real robot's joints: names in URDF order, locked values, index of each active joint.

    Parameters
    ----------
    robot : Robot
    include_gripper : bool
        Keep the gripper's joints: the locked joints off the chain from the base to the TCP
        (:func:`~tango_planner.robots.urdf.gripper_joints`, e.g. the Panda's fingers), which
        have their own controller and are left out by default.

    Returns
    -------
    names : tuple of str
        Active and locked joints, in URDF order (active first, then locked, when no URDF).
    values : ndarray of shape (J,)
        Locked value of each joint (NaN for the active ones).
    active : ndarray of shape (dof,)
        Position of each active joint in ``names``.
    """
    locked = dict(robot.locked)
    if not include_gripper:
        from tango_planner.robots.urdf import gripper_joints

        gripper = set(gripper_joints(robot))
        locked = {k: v for k, v in locked.items() if k not in gripper}
    known = set(robot.joint_names) | set(locked)
    order = _urdf_joint_order(robot)
    if order is None or not known <= set(order):
        names = list(robot.joint_names) + [k for k in locked]
    else:
        names = [j for j in order if j in known]
    values = np.array([locked.get(j, np.nan) for j in names], dtype=np.float64)
    active = np.array([names.index(j) for j in robot.joint_names], dtype=np.int64)
    return tuple(names), values, active


@dataclass(frozen=True, eq=False)
class SampledTrajectory:
    """Uniform samples of every joint of the real robot.

    Attributes
    ----------
    joint_names : tuple of str
    times : ndarray of shape (T,)
        ``k / rate_hz``.
    positions, velocities, accelerations : ndarray of shape (T, J)
    active : ndarray of shape (dof,)
        Column of each planned joint.
    rate_hz, speed, duration_s : float
    robot : str
    limits : dict of str to list of float
        ``velocity``, ``acceleration`` and (when known) ``jerk`` limits of the planned joints,
        scaled by ``speed``.
    """

    joint_names: tuple[str, ...]
    times: FloatArray
    positions: FloatArray
    velocities: FloatArray
    accelerations: FloatArray
    active: NDArray[np.int64]
    rate_hz: float
    speed: float
    duration_s: float
    robot: str
    limits: dict[str, list[float]]


def sample_trajectory(traj: Trajectory, robot: Robot, rate: float, *,
                      include_gripper: bool = False) -> SampledTrajectory:
    """Sample ``traj`` uniformly at ``rate`` for every joint of the real robot.

    Parameters
    ----------
    traj : Trajectory
        A rest-to-rest trajectory of ``robot``'s active joints.
    robot : Robot
    rate : float
        Samples per second, in (0, :data:`MAX_RATE_HZ`].
    include_gripper : bool
        Keep the gripper's finger joints.

    Returns
    -------
    SampledTrajectory

    Raises
    ------
    InputError
        Bad rate, too many samples, or a trajectory of the wrong dimension.
    """
    r = check_rate(rate)
    if traj.positions.shape[1] != robot.dof:
        raise InputError(f"trajectory has {traj.positions.shape[1]} joints, robot "
                         f"{robot.name!r} has {robot.dof}")
    n = check_sample_count(traj.duration_s, r)
    times = np.arange(n, dtype=np.float64) / r
    q, qd, qdd = traj.sample(times)
    # the last tick is at or after the end: exactly the goal, at rest
    q[-1] = traj.positions[-1]
    qd[-1] = 0.0
    qdd[-1] = 0.0
    names, values, active = joint_layout(robot, include_gripper=include_gripper)
    P = np.broadcast_to(values, (n, len(names))).copy()
    V = np.zeros((n, len(names)))
    A = np.zeros((n, len(names)))
    P[:, active] = q
    V[:, active] = qd
    A[:, active] = qdd
    s = traj.speed
    limits = {"velocity": (robot.velocity_limits * s).tolist(),
              "acceleration": (robot.acceleration_limits * s).tolist()}
    if traj.method == "jerk":
        limits["jerk"] = (robot.jerk_limits * s).tolist()
    return SampledTrajectory(names, times, P, V, A, active, r, float(s), traj.duration_s,
                             robot.name, limits)


def _num(x: float) -> str:
    return repr(float(x)) if math.isfinite(x) else "0.0"


def _row(v: FloatArray) -> str:
    return "[" + ", ".join(_num(x) for x in v) + "]"


def _csv_lines(st: SampledTrajectory) -> Iterator[str]:
    names = st.joint_names
    yield ",".join(["t", *names, *(f"{j}_vel" for j in names), *(f"{j}_acc" for j in names)])
    for k in range(st.times.size):
        vals = np.concatenate([[st.times[k]], st.positions[k], st.velocities[k],
                               st.accelerations[k]])
        yield ",".join(_num(x) for x in vals)


def _yaml_lines(st: SampledTrajectory) -> Iterator[str]:
    yield "# trajectory_msgs/JointTrajectory written by tango-planner"
    yield f"# robot: {st.robot}, rate: {st.rate_hz:g} Hz, speed: {st.speed:g}"
    yield "joint_names: [" + ", ".join(json.dumps(j) for j in st.joint_names) + "]"
    yield "points:"
    for k in range(st.times.size):
        ns = round(k * 1e9 / st.rate_hz)
        sec, nanosec = divmod(ns, 1_000_000_000)
        yield f"  - positions: {_row(st.positions[k])}"
        yield f"    velocities: {_row(st.velocities[k])}"
        yield f"    accelerations: {_row(st.accelerations[k])}"
        yield f"    time_from_start: {{sec: {sec}, nanosec: {nanosec}}}"


def _json_text(st: SampledTrajectory) -> str:
    obj: dict[str, Any] = {
        "robot": st.robot, "rate_hz": st.rate_hz, "speed": st.speed,
        "duration_s": st.duration_s, "n_samples": int(st.times.size),
        "joint_names": list(st.joint_names),
        "active_joints": [st.joint_names[i] for i in st.active],
        "limits": st.limits,
        "times": st.times.tolist(), "positions": st.positions.tolist(),
        "velocities": st.velocities.tolist(), "accelerations": st.accelerations.tolist(),
    }
    return json.dumps(obj) + "\n"


def write_trajectory(path: str | os.PathLike[str], st: SampledTrajectory, *,
                     joint_names: Mapping[str, str] | None = None) -> str:
    """Write sampled trajectory ``st`` to ``path`` (format by extension), atomically.

    ``.mcap`` (ROS 2 messages) is written by :func:`tango_planner.io.ros2.write_mcap`, which
    builds on this module (``tango plan --trajectory x.mcap`` dispatches to it).

    Parameters
    ----------
    path : path-like
        ``.csv``, ``.json`` or ``.yaml``/``.yml``.
    st : SampledTrajectory
    joint_names : mapping of str to str, optional
        Renaming of joints for the robot's driver, in every format
        (:func:`tango_planner.io.ros2.parse_joint_names`), e.g. ``panda_joint1`` →
        ``fr3_joint1``; joints not in it keep their names.

    Returns
    -------
    str
        The format written.

    Raises
    ------
    InputError
        Unknown extension (``.mcap``: use :func:`tango_planner.io.ros2.write_mcap`), missing
        folder, or the file cannot be written.
    """
    fmt = export_format(path)
    if fmt == "mcap":
        raise InputError(f"{os.fspath(path)!r}: MCAP files are written by "
                         "tango_planner.io.ros2.write_mcap (ROS 2 messages)")
    if joint_names:
        st = renamed(st, joint_names)
    p = Path(path)
    if not p.parent.is_dir():
        raise InputError(f"folder {p.parent} of trajectory file {p.name} does not exist")
    try:
        # the shared atomic writer (temp file beside the real target, fsync, rename; symlinks
        # followed; stale temp files of killed writers found by io.atomic)
        with atomic_output(p) as fh:
            if fmt == "json":
                fh.write(_json_text(st).encode("utf-8"))
            else:
                lines = _csv_lines(st) if fmt == "csv" else _yaml_lines(st)
                fh.write("".join(line + "\n" for line in lines).encode("utf-8"))
    except OSError as exc:
        raise InputError(f"cannot write trajectory file {p}: {exc.strerror}") from None
    return fmt


def renamed(st: SampledTrajectory, joint_names: Mapping[str, str]) -> SampledTrajectory:
    """``st`` with its joints renamed by ``joint_names`` (old → new; others unchanged).

    Raises
    ------
    InputError
        A name to rename that is not a joint of ``st``, or two joints given one name.
    """
    unknown = sorted(set(joint_names) - set(st.joint_names))
    if unknown:
        raise InputError(f"joint names to rename {unknown} are not joints of the trajectory "
                         f"({', '.join(st.joint_names)})")
    names = tuple(joint_names.get(n, n) for n in st.joint_names)
    if len(set(names)) < len(names):
        raise InputError(f"joint names {dict(joint_names)} map two joints to one name")
    return replace(st, joint_names=names)


def export_trajectory(path: str | os.PathLike[str], traj: Trajectory, robot: Robot,
                      rate: float = 1000.0, *, include_gripper: bool = False
                      ) -> SampledTrajectory:
    """Sample ``traj`` at ``rate`` (every joint of the real robot) and write it to ``path``.

    Parameters
    ----------
    path : path-like
        ``.csv``, ``.json``, ``.yaml`` or ``.yml``.
    traj : Trajectory
    robot : Robot
    rate : float
        Hz, in (0, :data:`MAX_RATE_HZ`].
    include_gripper : bool
        Keep the gripper's finger joints.

    Returns
    -------
    SampledTrajectory
        What was written.

    Raises
    ------
    InputError
        Bad extension, rate, sample count, or an unwritable path.
    """
    export_format(path)
    st = sample_trajectory(traj, robot, rate, include_gripper=include_gripper)
    write_trajectory(path, st)
    return st
