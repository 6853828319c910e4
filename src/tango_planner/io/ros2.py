"""ROS 2 output without ROS: an MCAP file holding the trajectory as ROS 2 messages.

:func:`write_mcap` writes a :class:`~tango_planner.io.trajectory_export.SampledTrajectory` to an
`MCAP <https://mcap.dev>`_ file (ROS 2 profile, CDR-encoded messages) with the maintained
``mcap`` and ``mcap-ros2-support`` libraries, on two topics:

* ``/joint_trajectory``: one ``trajectory_msgs/msg/JointTrajectory``, what a
  ``FollowJointTrajectory`` action (``joint_trajectory_controller``, ``franka_ros2``) executes:
  ``header.stamp = 0`` ("start when received"), ``joint_names``, and one point per sample with
  ``positions``, ``velocities``, ``accelerations`` and ``time_from_start``;
* ``/display_planned_path``: one ``moveit_msgs/msg/DisplayTrajectory`` (MoveIt's planned-path
  topic that RViz's *Trajectory* display and Foxglove show): ``model_id``, the same joint
  trajectory inside a ``moveit_msgs/RobotTrajectory``, and the start state as a
  ``moveit_msgs/RobotState``.

The message definitions are embedded in the file (the ROS 2 Humble definitions of the packages
``std_msgs``, ``builtin_interfaces``, ``trajectory_msgs``, ``sensor_msgs``, ``geometry_msgs``,
``shape_msgs``, ``object_recognition_msgs`` and ``moveit_msgs``), so any MCAP reader decodes them
without a ROS installation: ``mcap_ros2.reader.read_ros2_messages``, Foxglove, or
``ros2 bag play`` with the MCAP storage plugin.

Joint names: the planner's names (the URDF's) unless ``joint_names`` maps them to what the
robot's driver expects, e.g. ``{"panda_joint1": "fr3_joint1", ...}`` for a Franka Research 3
(:func:`parse_joint_names` reads ``"panda_joint1=fr3_joint1,..."`` or the prefix form
``"panda_=fr3_"``).

The file is written atomically (:func:`tango_planner.io.atomic.atomic_output`) and its bytes do
not depend on the wall clock (the messages' log times are the ``stamp_ns`` argument).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tango_planner.errors import DependencyMissingError, InputError
from tango_planner.io.atomic import atomic_output

if TYPE_CHECKING:
    from tango_planner.io.trajectory_export import SampledTrajectory

__all__ = ["DISPLAY_TOPIC", "TRAJECTORY_TOPIC", "McapSummary", "parse_joint_names",
           "write_mcap"]

#: Topic of the ``trajectory_msgs/msg/JointTrajectory`` message.
TRAJECTORY_TOPIC = "/joint_trajectory"
#: Topic of the ``moveit_msgs/msg/DisplayTrajectory`` message (MoveIt's default).
DISPLAY_TOPIC = "/display_planned_path"

_SEP = "=" * 80 + "\n"

#: ROS 2 (Humble) message definitions by full type name (``pkg/msg/Type`` is written
#: ``pkg/Type`` inside definitions, as ``ros2 bag`` does); those of the standard packages are
#: tested field by field against the Humble type store of the ``rosbags`` library.
_DEFS: dict[str, str] = {
    "builtin_interfaces/Time": "int32 sec\nuint32 nanosec\n",
    "builtin_interfaces/Duration": "int32 sec\nuint32 nanosec\n",
    "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
    "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/Point32": "float32 x\nfloat32 y\nfloat32 z\n",
    "geometry_msgs/Polygon": "Point32[] points\n",
    "geometry_msgs/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
    "geometry_msgs/Pose": "Point position\nQuaternion orientation\n",
    "geometry_msgs/Transform": "Vector3 translation\nQuaternion rotation\n",
    "geometry_msgs/Twist": "Vector3 linear\nVector3 angular\n",
    "geometry_msgs/Wrench": "Vector3 force\nVector3 torque\n",
    "trajectory_msgs/JointTrajectoryPoint": (
        "float64[] positions\nfloat64[] velocities\nfloat64[] accelerations\nfloat64[] effort\n"
        "builtin_interfaces/Duration time_from_start\n"),
    "trajectory_msgs/JointTrajectory": (
        "std_msgs/Header header\nstring[] joint_names\nJointTrajectoryPoint[] points\n"),
    "trajectory_msgs/MultiDOFJointTrajectoryPoint": (
        "geometry_msgs/Transform[] transforms\ngeometry_msgs/Twist[] velocities\n"
        "geometry_msgs/Twist[] accelerations\nbuiltin_interfaces/Duration time_from_start\n"),
    "trajectory_msgs/MultiDOFJointTrajectory": (
        "std_msgs/Header header\nstring[] joint_names\nMultiDOFJointTrajectoryPoint[] points\n"),
    "sensor_msgs/JointState": (
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n"
        "float64[] effort\n"),
    "sensor_msgs/MultiDOFJointState": (
        "std_msgs/Header header\nstring[] joint_names\ngeometry_msgs/Transform[] transforms\n"
        "geometry_msgs/Twist[] twist\ngeometry_msgs/Wrench[] wrench\n"),
    "object_recognition_msgs/ObjectType": "string key\nstring db\n",
    "shape_msgs/SolidPrimitive": (
        "uint8 BOX=1\nuint8 SPHERE=2\nuint8 CYLINDER=3\nuint8 CONE=4\nuint8 PRISM=5\n"
        "uint8 type\nfloat64[<=3] dimensions\nuint8 BOX_X=0\nuint8 BOX_Y=1\nuint8 BOX_Z=2\n"
        "uint8 SPHERE_RADIUS=0\nuint8 CYLINDER_HEIGHT=0\nuint8 CYLINDER_RADIUS=1\n"
        "uint8 CONE_HEIGHT=0\nuint8 CONE_RADIUS=1\nuint8 PRISM_HEIGHT=0\n"
        "geometry_msgs/Polygon polygon\n"),
    "shape_msgs/MeshTriangle": "uint32[3] vertex_indices\n",
    "shape_msgs/Mesh": "MeshTriangle[] triangles\ngeometry_msgs/Point[] vertices\n",
    "shape_msgs/Plane": "float64[4] coef\n",
    "moveit_msgs/CollisionObject": (
        "std_msgs/Header header\ngeometry_msgs/Pose pose\nstring id\n"
        "object_recognition_msgs/ObjectType type\nshape_msgs/SolidPrimitive[] primitives\n"
        "geometry_msgs/Pose[] primitive_poses\nshape_msgs/Mesh[] meshes\n"
        "geometry_msgs/Pose[] mesh_poses\nshape_msgs/Plane[] planes\n"
        "geometry_msgs/Pose[] plane_poses\nstring[] subframe_names\n"
        "geometry_msgs/Pose[] subframe_poses\nbyte ADD=0\nbyte REMOVE=1\nbyte APPEND=2\n"
        "byte MOVE=3\nbyte operation\n"),
    "moveit_msgs/AttachedCollisionObject": (
        "string link_name\nCollisionObject object\nstring[] touch_links\n"
        "trajectory_msgs/JointTrajectory detach_posture\nfloat64 weight\n"),
    "moveit_msgs/RobotState": (
        "sensor_msgs/JointState joint_state\nsensor_msgs/MultiDOFJointState multi_dof_joint_state\n"
        "AttachedCollisionObject[] attached_collision_objects\nbool is_diff\n"),
    "moveit_msgs/RobotTrajectory": (
        "trajectory_msgs/JointTrajectory joint_trajectory\n"
        "trajectory_msgs/MultiDOFJointTrajectory multi_dof_joint_trajectory\n"),
    "moveit_msgs/DisplayTrajectory": (
        "string model_id\nRobotTrajectory[] trajectory\nRobotState trajectory_start\n"),
}

#: The types each definition uses (directly), so that a schema lists exactly what it needs.
_USES: dict[str, tuple[str, ...]] = {
    "std_msgs/Header": ("builtin_interfaces/Time",),
    "geometry_msgs/Pose": ("geometry_msgs/Point", "geometry_msgs/Quaternion"),
    "geometry_msgs/Transform": ("geometry_msgs/Vector3", "geometry_msgs/Quaternion"),
    "geometry_msgs/Twist": ("geometry_msgs/Vector3",),
    "geometry_msgs/Wrench": ("geometry_msgs/Vector3",),
    "trajectory_msgs/JointTrajectoryPoint": ("builtin_interfaces/Duration",),
    "trajectory_msgs/JointTrajectory": ("std_msgs/Header", "trajectory_msgs/JointTrajectoryPoint"),
    "trajectory_msgs/MultiDOFJointTrajectoryPoint": (
        "geometry_msgs/Transform", "geometry_msgs/Twist", "builtin_interfaces/Duration"),
    "trajectory_msgs/MultiDOFJointTrajectory": (
        "std_msgs/Header", "trajectory_msgs/MultiDOFJointTrajectoryPoint"),
    "sensor_msgs/JointState": ("std_msgs/Header",),
    "sensor_msgs/MultiDOFJointState": (
        "std_msgs/Header", "geometry_msgs/Transform", "geometry_msgs/Twist",
        "geometry_msgs/Wrench"),
    "geometry_msgs/Polygon": ("geometry_msgs/Point32",),
    "shape_msgs/SolidPrimitive": ("geometry_msgs/Polygon",),
    "shape_msgs/Mesh": ("shape_msgs/MeshTriangle", "geometry_msgs/Point"),
    "moveit_msgs/CollisionObject": (
        "std_msgs/Header", "geometry_msgs/Pose", "object_recognition_msgs/ObjectType",
        "shape_msgs/SolidPrimitive", "shape_msgs/Mesh", "shape_msgs/Plane"),
    "moveit_msgs/AttachedCollisionObject": (
        "moveit_msgs/CollisionObject", "trajectory_msgs/JointTrajectory"),
    "moveit_msgs/RobotState": (
        "sensor_msgs/JointState", "sensor_msgs/MultiDOFJointState",
        "moveit_msgs/AttachedCollisionObject"),
    "moveit_msgs/RobotTrajectory": (
        "trajectory_msgs/JointTrajectory", "trajectory_msgs/MultiDOFJointTrajectory"),
    "moveit_msgs/DisplayTrajectory": ("moveit_msgs/RobotTrajectory", "moveit_msgs/RobotState"),
}


def schema_text(name: str) -> str:
    """The ``ros2msg`` schema of ``name`` (``pkg/Type``): its definition, then each type it
    uses (transitively, depth first, once each) behind a ``MSG: pkg/Type`` separator."""
    order: list[str] = []

    def visit(t: str) -> None:
        for u in _USES.get(t, ()):
            if u not in order:
                order.append(u)
                visit(u)

    visit(name)
    return _DEFS[name] + "".join(f"{_SEP}MSG: {t}\n{_DEFS[t]}" for t in order)


@dataclass(frozen=True)
class McapSummary:
    """What :func:`write_mcap` wrote.

    Attributes
    ----------
    file : str
    topics : tuple of str
    n_points : int
        Points of the joint trajectory.
    joint_names : tuple of str
        Names as written (after renaming).
    """

    file: str
    topics: tuple[str, ...]
    n_points: int
    joint_names: tuple[str, ...]


def parse_joint_names(text: str, names: tuple[str, ...] | list[str]) -> dict[str, str]:
    """Parse a ``--joint-names`` value into a map from the robot's joint names to new ones.

    Parameters
    ----------
    text : str
        ``"old=new,old=new,..."`` (each old name one of ``names``), or one prefix rule
        ``"panda_=fr3_"`` (an old name ending in ``_`` or not among ``names``) that replaces the
        prefix of every name that has it.
    names : sequence of str
        The robot's joint names (those written to the file).

    Returns
    -------
    dict of str to str

    Raises
    ------
    InputError
        Empty or malformed items, an unknown joint, a prefix no joint has, or two joints
        mapped to the same name.
    """
    items = [t.strip() for t in text.split(",")]
    if not text.strip() or any(t.count("=") != 1 for t in items):
        raise InputError(f"joint names must be 'old=new,...' or a prefix rule 'panda_=fr3_', "
                         f"got {text!r}"[:300])
    pairs = [tuple(s.strip() for s in t.split("=")) for t in items]
    if any(not a or not b for a, b in pairs):
        raise InputError(f"empty name in joint names {text!r}"[:300])
    known = list(names)
    if len(pairs) == 1 and pairs[0][0] not in known:
        old, new = pairs[0]
        out = {n: new + n[len(old):] for n in known if n.startswith(old)}
        if not out:
            raise InputError(f"no joint name starts with {old!r} (joints: {', '.join(known)})")
    else:
        out = {}
        for old, new in pairs:
            if old not in known:
                raise InputError(f"unknown joint {old!r} in joint names (joints: "
                                 f"{', '.join(known)})")
            out[old] = new
    renamed = [out.get(n, n) for n in known]
    if len(set(renamed)) < len(renamed):
        raise InputError(f"joint names {text!r} map two joints to one name"[:300])
    return out


def _duration(t: float) -> dict[str, int]:
    ns = round(t * 1e9)
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def _joint_trajectory(st: SampledTrajectory, names: list[str]) -> dict[str, Any]:
    points = [{"positions": st.positions[k].tolist(), "velocities": st.velocities[k].tolist(),
               "accelerations": st.accelerations[k].tolist(), "effort": [],
               "time_from_start": _duration(float(st.times[k]))}
              for k in range(st.times.size)]
    return {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""},
            "joint_names": names, "points": points}


def _display(st: SampledTrajectory, jt: dict[str, Any], model_id: str) -> dict[str, Any]:
    empty_header = {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}
    start = {"joint_state": {"header": empty_header, "name": jt["joint_names"],
                             "position": st.positions[0].tolist(), "velocity": [],
                             "effort": []},
             "multi_dof_joint_state": {"header": empty_header, "joint_names": [],
                                       "transforms": [], "twist": [], "wrench": []},
             "attached_collision_objects": [], "is_diff": False}
    traj = {"joint_trajectory": jt,
            "multi_dof_joint_trajectory": {"header": empty_header, "joint_names": [],
                                           "points": []}}
    return {"model_id": model_id, "trajectory": [traj], "trajectory_start": start}


def write_mcap(path: str | os.PathLike[str], st: SampledTrajectory, *,
               joint_names: Mapping[str, str] | None = None, model_id: str | None = None,
               stamp_ns: int = 0) -> McapSummary:
    """Write ``st`` as ROS 2 ``JointTrajectory`` and ``DisplayTrajectory`` messages to an MCAP
    file, atomically.

    Parameters
    ----------
    path : path-like
        Target ``.mcap`` file (its folder must exist).
    st : SampledTrajectory
        Uniform samples of every joint of the real robot (times of shape (T,), positions,
        velocities and accelerations of shape (T, J)).
    joint_names : mapping of str to str, optional
        Renaming of joints for the robot's driver (see :func:`parse_joint_names`); names not in
        the mapping are kept.
    model_id : str, optional
        ``DisplayTrajectory.model_id`` (MoveIt's robot model name); default: the robot's name.
    stamp_ns : int
        Log and publish time of both messages (ns since the epoch; default 0, so the file's
        bytes depend only on the trajectory).

    Returns
    -------
    McapSummary

    Raises
    ------
    DependencyMissingError
        ``mcap`` / ``mcap-ros2-support`` are not installed.
    InputError
        A joint in ``joint_names`` the trajectory does not have, a missing folder, or a file
        that cannot be written.
    """
    try:
        from mcap_ros2.writer import Writer
    except ImportError:  # pragma: no cover - both are pinned dependencies
        raise DependencyMissingError("MCAP output needs the packages mcap and "
                                     "mcap-ros2-support (pip install mcap-ros2-support)") from None
    rename = dict(joint_names or {})
    unknown = sorted(set(rename) - set(st.joint_names))
    if unknown:
        raise InputError(f"joint names to rename {unknown} are not joints of the trajectory "
                         f"({', '.join(st.joint_names)})")
    names = [rename.get(n, n) for n in st.joint_names]
    p = Path(path)
    if not p.parent.is_dir():
        raise InputError(f"folder {p.parent} of trajectory file {p.name} does not exist")
    jt = _joint_trajectory(st, names)
    display = _display(st, jt, model_id or st.robot)
    try:
        with atomic_output(p) as fh:
            writer = Writer(fh)
            for topic, msg_type, msg in ((TRAJECTORY_TOPIC, "trajectory_msgs/msg/JointTrajectory",
                                          jt),
                                         (DISPLAY_TOPIC, "moveit_msgs/msg/DisplayTrajectory",
                                          display)):
                short = msg_type.replace("/msg/", "/")
                schema = writer.register_msgdef(msg_type, schema_text(short))
                writer.write_message(topic, schema, msg, log_time=stamp_ns,
                                     publish_time=stamp_ns)
            writer.finish()
    except OSError as exc:
        raise InputError(f"cannot write trajectory file {p}: {exc.strerror}") from None
    return McapSummary(str(p), (TRAJECTORY_TOPIC, DISPLAY_TOPIC), int(st.times.size),
                       tuple(names))
