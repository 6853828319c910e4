"""Robots from URDF + SRDF files (pinocchio) and the built-in arms (``panda4``/``panda7``, ``ur5``).

:func:`load_urdf_robot` parses a URDF with pinocchio, locks the joints you name (at values you give
or at the SRDF's default pose), reduces the model with ``buildReducedModel`` and builds

* a :class:`~tango_planner.robots.kinematics.SerialChainKinematics` (batched numpy TCP Jacobians),
* a :class:`~tango_planner.robots.collision.PinocchioCollision` (batched coal self-collision over
  the movable pairs left after the SRDF's disabled pairs and the rigid pairs are removed).

The Panda files come from the ``example-robot-data`` wheel (its ``cmeel.prefix/share`` folder);
nothing is downloaded at run time. The Panda's limits are Franka's published ones: velocity 2.175
rad/s (joints 1–4) and 2.61 rad/s (5–7), equal to the URDF's; acceleration 15, 7.5, 10, 12.5, 15,
20, 20 rad/s² (the URDF has none); jerk 7500, 3750, 5000, 6250, 7500, 10000, 10000 rad/s³.
``panda4`` locks joints 5–7 at the SRDF ``default`` group state
(0, 1.5707, 0.785398 — the SRDF's rounded π/2 and π/4) and both fingers at 0 m.

The ``ur5`` is the MotionBenchMaker UR5 (a UR5 with a Robotiq 2F-85 gripper and an FT-300
sensor, the gripper joints fixed in its URDF), shipped in ``robots/data/ur5`` (from the VAMP
repository, Apache-2.0): joint ranges of its URDF (±π, which every MBM UR5 problem fits; the
datasheet allows ±360°), velocity 180°/s on every joint (UR5 CB3 technical specifications; the
URDF says 0.5 rad/s), acceleration 5 rad/s² (UR's own MoveIt configuration, ``ur_moveit_config``
``joint_limits.yaml`` of Universal_Robots_ROS2_Driver: the arm publishes none), jerk 500 s⁻¹ ×
acceleration (the project's default ratio: UR publishes none); TCP ``ee_link`` (the SRDF's
end-effector parent link).

Every robot built from files records the SHA-256 of its URDF, SRDF and collision meshes in its
spec (:attr:`RobotSpec.fingerprints`, also for the built-in Pandas); :func:`load_robot` refuses a
spec whose files changed since (:func:`verify_fingerprints`). A map therefore records which bytes
it was built from instead of embedding them (a URDF alone is not self-contained: it references
meshes and an SRDF).
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.metadata
import os
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from tango_planner.errors import ConfigError, DependencyMissingError
from tango_planner.robots.collision import PinocchioCollision, select_collision_pairs
from tango_planner.robots.kinematics import SerialChainKinematics
from tango_planner.robots.robot import Robot, RobotSpec

__all__ = [
    "DEFAULT_ACCELERATION_LIMIT",
    "PANDA_ACCELERATION_LIMITS",
    "PANDA_JERK_LIMITS",
    "PANDA_TCP_FRAME",
    "PANDA_VELOCITY_LIMITS",
    "UR5_ACCELERATION_LIMITS",
    "UR5_JERK_LIMITS",
    "UR5_LIMIT_SOURCES",
    "UR5_TCP_FRAME",
    "UR5_VELOCITY_LIMITS",
    "builtin_files",
    "check_srdf_links",
    "example_robot_data_share",
    "file_sha256",
    "gripper_joints",
    "load_urdf_robot",
    "make_panda",
    "make_ur5",
    "panda_files",
    "read_srdf_state",
    "robot_from_spec",
    "robot_urdf",
    "tcp_chain_joints",
    "ur5_files",
    "verify_fingerprints",
]

#: Franka Panda joint velocity limits in rad/s, joints 1–7 (Franka docs; equal to the URDF).
PANDA_VELOCITY_LIMITS = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)
#: Franka Panda joint acceleration limits in rad/s², joints 1–7 (Franka docs).
PANDA_ACCELERATION_LIMITS = (15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0)
#: Franka Panda joint jerk limits in rad/s³, joints 1–7 (Franka docs, "Limits for Panda").
PANDA_JERK_LIMITS = (7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0)
#: TCP frame of the Panda URDF (10.34 cm beyond the hand along its z axis).
PANDA_TCP_FRAME = "panda_hand_tcp"
PANDA_JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
PANDA_FINGERS = ("panda_finger_joint1", "panda_finger_joint2")
#: Acceleration limit in rad/s² used for every joint when the caller gives none (URDFs have none).
DEFAULT_ACCELERATION_LIMIT = 10.0
#: UR5 joints in ``q`` order (the URDF's chain order).
UR5_JOINTS = ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
              "wrist_2_joint", "wrist_3_joint")
#: UR5 joint velocity limits in rad/s: 180°/s on every joint (UR5 CB3 technical specifications).
UR5_VELOCITY_LIMITS = (np.pi,) * 6
#: UR5 joint acceleration limits in rad/s² (UR publishes none; UR's MoveIt configuration).
UR5_ACCELERATION_LIMITS = (5.0,) * 6
#: UR5 joint jerk limits in rad/s³ (UR publishes none; 500 s⁻¹ × acceleration, the default ratio).
UR5_JERK_LIMITS = tuple(500.0 * a for a in UR5_ACCELERATION_LIMITS)
#: Where each of the UR5's limits comes from (shown by ``tango robots --json`` and docs/robots.md).
UR5_LIMIT_SOURCES = {
    "position": "ur5.urdf (±π on every joint; the UR5 CB3 datasheet allows ±360°, and every "
                "MotionBenchMaker UR5 problem fits ±π)",
    "velocity": "UR5 (CB3) technical specifications: 180°/s on every joint (the URDF's 0.5 "
                "rad/s is not used)",
    "acceleration": "UR publishes no joint acceleration limit; 5 rad/s², the value of UR's own "
                    "MoveIt configuration (Universal_Robots_ROS2_Driver, ur_moveit_config/"
                    "config/joint_limits.yaml, 'chosen conservatively')",
    "jerk": "UR publishes none; 500 s⁻¹ × acceleration (the project's default ratio, Franka's "
            "published Panda ratio)",
}
#: TCP frame of the UR5: the SRDF's end-effector parent link (the flange, 82.3 mm beyond wrist 3).
UR5_TCP_FRAME = "ee_link"
#: SRDF group state the UR5's locked joints would take (the SRDF has no ``default`` state).
UR5_SRDF_STATE = "home"
_PARAM_JERK = "jerk_limit:"
_PARAM_VEL = "velocity_limit:"
_PARAM_ACC = "acceleration_limit:"
_PARAM_PKG = "package_dir:"
_PARAM_COLLISION = "collision"
_PARAM_THREADS = "collision_threads"


def _pin() -> Any:
    try:
        import pinocchio as pin
    except ImportError as exc:  # pragma: no cover - pin is a hard dependency
        raise DependencyMissingError(
            "URDF robots need pinocchio; install it with 'pip install pin'"
        ) from exc
    return pin


def example_robot_data_share() -> Path:
    """The ``share`` folder of the installed ``example-robot-data`` wheel (holds its robots).

    Raises
    ------
    DependencyMissingError
        The package is not installed or its files are missing.
    """
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        raise DependencyMissingError(
            "the Panda model needs the 'example-robot-data' package; "
            "install it with 'pip install example-robot-data'"
        ) from None
    share = Path(str(dist.locate_file("cmeel.prefix/share")))
    if not (share / "example-robot-data" / "robots").is_dir():
        raise DependencyMissingError(
            f"example-robot-data is installed but its robots folder is missing under {share}"
        )
    return share


def panda_files() -> tuple[Path, Path, Path]:
    """Paths of the Panda URDF, SRDF, and the package directory resolving ``package://`` URIs.

    Raises
    ------
    DependencyMissingError
        ``example-robot-data`` is missing.
    """
    share = example_robot_data_share()
    base = share / "example-robot-data" / "robots" / "panda_description"
    return base / "urdf" / "panda.urdf", base / "srdf" / "panda.srdf", share


def ur5_files() -> tuple[Path, Path, Path]:
    """Paths of the UR5 URDF, SRDF and its package directory (shipped in ``robots/data/ur5``).

    Raises
    ------
    DependencyMissingError
        The files are missing from the installed package.
    """
    base = Path(__file__).resolve().parent / "data" / "ur5"
    urdf, srdf = base / "ur5.urdf", base / "ur5.srdf"
    if not (urdf.is_file() and srdf.is_file()):
        raise DependencyMissingError(f"the UR5 model files are missing from {base} (a broken "
                                     "installation: reinstall tango-planner)")
    return urdf, srdf, base


def builtin_files(name: str) -> tuple[Path, Path, Path] | None:
    """URDF, SRDF and package directory of a built-in robot made from files (``None``: the
    planar arms, which have none).

    Raises
    ------
    DependencyMissingError
        The robot's files are missing.
    """
    if name in ("panda4", "panda7"):
        return panda_files()
    if name == "ur5":
        return ur5_files()
    return None


def read_srdf_state(srdf: str | os.PathLike[str], state: str = "default") -> dict[str, float]:
    """Joint values of the SRDF ``group_state`` called ``state``.

    Parameters
    ----------
    srdf : path
        SRDF file.
    state : str
        Name of the ``group_state``.

    Returns
    -------
    dict of str to float
        Joint name → value (rad or m), for the joints the state lists.

    Raises
    ------
    ConfigError
        The file is missing or not valid XML, or it has no such group state.
    """
    path = Path(srdf)
    if not path.is_file():
        raise ConfigError(f"SRDF file not found: {path}")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ConfigError(f"SRDF file {path} is not valid XML: {exc}") from None
    states = root.findall("group_state")
    for gs in states:
        if gs.get("name") == state:
            out: dict[str, float] = {}
            for j in gs.findall("joint"):
                name, value = j.get("name"), j.get("value")
                if name is None or value is None:
                    continue
                try:
                    out[name] = float(value.split()[0])
                except (ValueError, IndexError):
                    raise ConfigError(
                        f"SRDF {path}: group_state {state!r} joint {name!r} has a non-numeric "
                        f"value {value!r}"
                    ) from None
            return out
    names = sorted({str(gs.get("name")) for gs in states})
    raise ConfigError(
        f"SRDF {path} has no group_state {state!r}; "
        + (f"it has {', '.join(names)}" if names else "it has none")
    )


def file_sha256(path: str | os.PathLike[str]) -> str:
    """SHA-256 (hex) of a file's bytes, read in chunks.

    Raises
    ------
    OSError
        The file cannot be read.
    """
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _mesh_paths(geom: Any) -> list[str]:
    """Mesh files of a pinocchio geometry model, in model order (primitives have none)."""
    if geom is None:
        return []
    return [str(o.meshPath) for o in geom.geometryObjects
            if o.meshPath and Path(str(o.meshPath)).is_file()]


def _meshes_sha256(paths: Sequence[str]) -> str:
    h = hashlib.sha256()
    for path in paths:
        h.update(Path(path).name.encode() + b"\0" + bytes.fromhex(file_sha256(path)))
    return h.hexdigest()


def _fingerprints(urdf: Path, srdf: Path | None, geom: Any) -> tuple[tuple[str, str], ...]:
    out = [("urdf", file_sha256(urdf))]
    if srdf is not None:
        out.append(("srdf", file_sha256(srdf)))
    meshes = _mesh_paths(geom)
    if meshes:
        out.append(("collision_meshes", _meshes_sha256(meshes)))
    return tuple(sorted(out))


def verify_fingerprints(spec: RobotSpec, robot: Robot) -> None:
    """Check that the files ``robot`` comes from still have the digests recorded in ``spec``.

    The URDF and SRDF are hashed again now; the collision meshes are those of ``robot``'s
    collision model, hashed again now. A spec without fingerprints is not checked.

    Parameters
    ----------
    spec : RobotSpec
        The recorded spec (e.g. from a map file).
    robot : Robot
        The robot rebuilt from ``spec`` (its ``spec.fingerprints`` were taken at construction).

    Raises
    ------
    ConfigError
        A file is missing or changed (the message names it), or the recorded fingerprints do
        not cover the robot's files.
    """
    if not spec.fingerprints:
        return
    recorded = dict(spec.fingerprints)
    built = dict(robot.spec.fingerprints)
    if set(recorded) != set(built):
        raise ConfigError(
            f"robot {spec.name!r}: the recorded file fingerprints ({', '.join(sorted(recorded))})"
            f" do not match the files the robot is built from ({', '.join(sorted(built))})"
        )
    builtin = None if spec.kind == "urdf" else builtin_files(spec.name)
    if builtin is None:
        files = {"urdf": spec.urdf, "srdf": spec.srdf}
    else:
        files = {"urdf": str(builtin[0]), "srdf": str(builtin[1])}
    for role in sorted(recorded):
        if role == "collision_meshes":
            coll = robot.collision
            paths = _mesh_paths(getattr(coll, "geom_model", None))
            try:
                now = _meshes_sha256(paths)
            except OSError:
                now = ""
            what = f"collision mesh files ({', '.join(Path(p).name for p in paths[:4])}" + (
                ", ...)" if len(paths) > 4 else ")")
        else:
            path = files.get(role)
            what = f"{role.upper()} file {path}"
            try:
                now = file_sha256(path) if path else ""
            except OSError:
                raise ConfigError(
                    f"robot {spec.name!r}: {what} is missing or unreadable; the map was built "
                    "from it"
                ) from None
        if now != recorded[role]:
            raise ConfigError(
                f"robot {spec.name!r}: {what} changed since the map was built (sha256 "
                f"{recorded[role][:12]}... recorded, {now[:12] or 'none'}... now); restore it or "
                "rebuild the map"
            )


def _package_dirs(urdf: Path, extra: Sequence[str | os.PathLike[str]] | None) -> list[str]:
    dirs = [str(Path(d).resolve()) for d in (extra or [])]
    # the URDF's ancestors resolve 'package://<pkg>/...' when the file sits inside its package tree
    dirs += [str(p) for p in urdf.resolve().parents]
    try:
        dirs.append(str(example_robot_data_share()))
    except DependencyMissingError:
        pass
    seen: list[str] = []
    for d in dirs:
        if d not in seen:
            seen.append(d)
    return seen


def _limits(
    value: ArrayLike | Mapping[str, float] | None,
    active: Sequence[str],
    default: np.ndarray,
    what: str,
) -> np.ndarray:
    if value is None:
        if not np.all(np.isfinite(default) & (default > 0)):
            raise ConfigError(
                f"{what}: the URDF gives {default.tolist()} for joints {', '.join(active)}; "
                f"expected finite values > 0; hint: pass {what}= explicitly"
            )
        return default
    if isinstance(value, Mapping):
        unknown = sorted(set(value) - set(active))
        if unknown:
            raise ConfigError(
                f"{what}: unknown joint(s) {', '.join(unknown)}; active joints are "
                f"{', '.join(active)}"
            )
        out = default.copy()
        for i, name in enumerate(active):
            if name in value:
                out[i] = float(value[name])
    else:
        out = np.asarray(value, dtype=np.float64).reshape(-1)
        if out.size == 1:
            out = np.full(len(active), float(out[0]))
        if out.shape != (len(active),):
            raise ConfigError(
                f"{what}: expected {len(active)} values (one per active joint: "
                f"{', '.join(active)}), got {out.size}"
            )
    if not np.all(np.isfinite(out) & (out > 0)):
        raise ConfigError(f"{what} must be finite and > 0, got {out.tolist()}")
    return out


def load_urdf_robot(
    urdf: str | os.PathLike[str],
    srdf: str | os.PathLike[str] | None = None,
    *,
    tcp_frame: str,
    locked: Mapping[str, float | None] | Sequence[str] | None = None,
    name: str,
    package_dirs: Sequence[str | os.PathLike[str]] | None = None,
    velocity_limits: ArrayLike | Mapping[str, float] | None = None,
    acceleration_limits: ArrayLike | Mapping[str, float] | None = None,
    jerk_limits: ArrayLike | Mapping[str, float] | None = None,
    collision: bool = True,
    srdf_state: str = "default",
    collision_threads: int = 1,
) -> Robot:
    """Load a serial manipulator from a URDF (+ SRDF), lock some joints, and build a :class:`Robot`.

    Parameters
    ----------
    urdf : path
        URDF file. ``package://`` mesh URIs are resolved against ``package_dirs``, the URDF's
        parent folders, and the ``example-robot-data`` share folder.
    srdf : path, optional
        SRDF file: its ``disable_collisions`` pairs are not checked, and its group state
        ``srdf_state`` gives the values of joints locked with value ``None``.
    tcp_frame : str
        Frame whose translational Jacobian defines the metrics (a URDF link or joint name).
    locked : mapping of str to (float or None), or sequence of str, optional
        Joints removed from the planning problem. A mapping gives each joint's value (rad or m);
        a value of ``None``, or a bare sequence of names, takes the value from the SRDF group
        state. ``None`` (default) locks nothing. Every joint that stays active must move the TCP.
    name : str
        Robot name.
    package_dirs : sequence of path, optional
        Extra folders to resolve ``package://`` URIs (recorded in the spec).
    velocity_limits, acceleration_limits : array_like of shape (dof,), scalar or mapping, optional
        Limits in rad/s and rad/s² per active joint (a mapping overrides single joints). Default:
        the URDF's ``velocity`` attributes, and ``DEFAULT_ACCELERATION_LIMIT`` for every joint
        (URDFs carry no acceleration limits).
    jerk_limits : array_like of shape (dof,), scalar or mapping, optional
        Jerk limits in rad/s³ per active joint. Default: 500 s⁻¹ × the acceleration limits
        (:class:`~tango_planner.robots.robot.Robot`'s default).
    collision : bool
        Build the self-collision model (needs collision geometry in the URDF). Without an SRDF
        every pair of geometries on different joints is checked, adjacent links included.
    srdf_state : str
        SRDF group state used for locked joints given without a value.
    collision_threads : int
        C++ threads used per batched collision call (results do not depend on it).

    Returns
    -------
    Robot
        Joint limits from the URDF; ``spec`` of kind ``"urdf"`` that rebuilds the same robot with
        :func:`~tango_planner.robots.load_robot`.

    Raises
    ------
    ConfigError
        Missing or unparsable URDF/SRDF, unknown TCP frame, unknown locked joint, a locked value
        outside the joint's limits or missing from the SRDF state, an active joint that does not
        move the TCP or is not revolute/prismatic, infinite joint limits, bad velocity or
        acceleration limits.
    DependencyMissingError
        pinocchio is not installed.
    """
    urdf_path, srdf_path = _existing_files(urdf, srdf)
    model = _parse_urdf(urdf_path, tcp_frame)
    if srdf_path is not None:
        check_srdf_links(model, urdf_path, srdf_path)
    locked_items = _resolve_locked(model, locked, urdf_path, srdf_path, srdf_state)
    reduced, rgeom = _reduce(model, urdf_path, srdf_path, locked_items,
                             _package_dirs(urdf_path, package_dirs) if collision else None)
    kin = SerialChainKinematics.from_pinocchio(reduced, tcp_frame)
    active, lower, upper, vel, acc = _active_limits(reduced, kin, name, velocity_limits,
                                                    acceleration_limits)
    jerk = None if jerk_limits is None else _limits(jerk_limits, active, 500.0 * acc,
                                                    "jerk_limits")
    coll = (PinocchioCollision(reduced, rgeom, kinematics=kin, n_threads=collision_threads)
            if rgeom is not None and len(rgeom.collisionPairs) > 0 else None)
    params = _spec_params(collision, collision_threads, active, vel, acc, package_dirs, jerk)
    spec = _urdf_spec(name, urdf_path, srdf_path, tcp_frame, locked_items, params,
                      rgeom if coll is not None else None)
    return Robot(
        name=name, joint_names=tuple(active), lower=lower, upper=upper, velocity_limits=vel,
        acceleration_limits=acc, locked=locked_items, tcp_frame=tcp_frame, kinematics=kin,
        collision=coll, spec=spec, jerk_limits=jerk,  # type: ignore[arg-type]
    )


def _existing_files(urdf: str | os.PathLike[str],
                    srdf: str | os.PathLike[str] | None) -> tuple[Path, Path | None]:
    """The URDF and SRDF paths, checked to be files (``ConfigError`` otherwise)."""
    urdf_path = Path(urdf)
    if not urdf_path.is_file():
        raise ConfigError(f"URDF file not found: {urdf_path}")
    srdf_path = None if srdf is None else Path(srdf)
    if srdf_path is not None and not srdf_path.is_file():
        raise ConfigError(f"SRDF file not found: {srdf_path}")
    return urdf_path, srdf_path


def _parse_urdf(urdf_path: Path, tcp_frame: str) -> Any:
    """The full pinocchio model of the URDF, which must have the frame ``tcp_frame``.

    Raises
    ------
    ConfigError
        The URDF cannot be parsed, or it has no such frame (the message lists its links).
    """
    pin = _pin()
    try:
        model = pin.buildModelFromUrdf(str(urdf_path))
    except (RuntimeError, ValueError) as exc:
        raise ConfigError(f"could not parse URDF {urdf_path}: {exc}") from None
    if not model.existFrame(tcp_frame):
        links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
        raise ConfigError(
            f"unknown TCP frame {tcp_frame!r} in {urdf_path.name}; links are: {', '.join(links)}"
        )
    return model


def check_srdf_links(model: Any, urdf_path: Path, srdf_path: Path) -> None:
    """Check that every link and joint the SRDF names exists in the URDF's model.

    The SRDF's ``disable_collisions`` pairs, group links, chains, end effectors and group-state
    joints are looked up; a name the URDF does not have is almost always an SRDF written for
    another URDF (pinocchio would ignore the pair silently and check a pair the author meant to
    disable, or leave out one meant to be checked).

    Raises
    ------
    ConfigError
        The SRDF is not valid XML, or it names links or joints the URDF lacks (the message
        lists up to five of each).
    """
    pin = _pin()
    try:
        root = ET.parse(srdf_path).getroot()
    except ET.ParseError as exc:
        raise ConfigError(f"SRDF file {srdf_path} is not valid XML: {exc}") from None
    links = {f.name for f in model.frames if f.type == pin.FrameType.BODY}
    joints = {model.names[i] for i in range(1, model.njoints)}
    joints |= {f.name for f in model.frames if f.type == pin.FrameType.FIXED_JOINT}
    named_links: list[str] = []
    for e in root.iter("disable_collisions"):
        named_links += [str(e.get("link1")), str(e.get("link2"))]
    for e in root.iter("link"):
        if e.get("name"):
            named_links.append(str(e.get("name")))
    for e in root.iter("chain"):
        named_links += [str(e.get("base_link")), str(e.get("tip_link"))]
    for e in root.iter("end_effector"):
        if e.get("parent_link"):
            named_links.append(str(e.get("parent_link")))
    named_joints = [str(e.get("name")) for gs in root.iter("group_state")
                    for e in gs.iter("joint")]
    named_joints += [str(e.get("name")) for e in root.iter("passive_joint")]
    bad_links = sorted({n for n in named_links if n not in links})
    bad_joints = sorted({n for n in named_joints if n not in joints})
    if bad_links or bad_joints:
        parts = []
        if bad_links:
            parts.append(f"link(s) {', '.join(bad_links[:5])}"
                         + (f" and {len(bad_links) - 5} more" if len(bad_links) > 5 else ""))
        if bad_joints:
            parts.append(f"joint(s) {', '.join(bad_joints[:5])}"
                         + (f" and {len(bad_joints) - 5} more" if len(bad_joints) > 5 else ""))
        raise ConfigError(f"SRDF {srdf_path.name} names {' and '.join(parts)} that "
                          f"{urdf_path.name} does not have (an SRDF written for another URDF?)")


def _active_limits(
    reduced: Any, kin: SerialChainKinematics, name: str,
    velocity_limits: ArrayLike | Mapping[str, float] | None,
    acceleration_limits: ArrayLike | Mapping[str, float] | None,
) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Active joint names (in ``q`` order), position, velocity and acceleration limits.

    Raises
    ------
    ConfigError
        Infinite position limits, or bad velocity/acceleration limits (see :func:`_limits`).
    """
    active = [j.name for j in sorted(kin.joints, key=lambda j: j.q_index)]
    lower = np.array(reduced.lowerPositionLimit, dtype=np.float64)
    upper = np.array(reduced.upperPositionLimit, dtype=np.float64)
    if not (np.all(np.isfinite(lower)) and np.all(np.isfinite(upper))):
        raise ConfigError(f"robot {name!r}: every active joint needs finite URDF limits")
    vel = _limits(
        velocity_limits, active, np.array(reduced.velocityLimit, dtype=np.float64),
        "velocity_limits",
    )
    acc = _limits(
        acceleration_limits, active, np.full(len(active), DEFAULT_ACCELERATION_LIMIT),
        "acceleration_limits",
    )
    return active, lower, upper, vel, acc


def _spec_params(collision: bool, collision_threads: int, active: Sequence[str],
                 vel: np.ndarray, acc: np.ndarray,
                 package_dirs: Sequence[str | os.PathLike[str]] | None,
                 jerk: np.ndarray | None = None) -> tuple[tuple[str, float], ...]:
    """The spec's ``params``, sorted by name: they record every choice of the load, so that
    :func:`robot_from_spec` (and so ``load_robot(spec)``) rebuilds the same robot."""
    params: list[tuple[str, float]] = [(_PARAM_COLLISION, 1.0 if collision else 0.0)]
    params += [(_PARAM_THREADS, float(collision_threads))]
    params += [(_PARAM_VEL + j, float(v)) for j, v in zip(active, vel, strict=True)]
    params += [(_PARAM_ACC + j, float(a)) for j, a in zip(active, acc, strict=True)]
    if jerk is not None:
        params += [(_PARAM_JERK + j, float(a)) for j, a in zip(active, jerk, strict=True)]
    params += [
        (_PARAM_PKG + str(Path(d).resolve()), float(i))
        for i, d in enumerate(package_dirs or [])
    ]
    return tuple(sorted(params))


def _urdf_spec(name: str, urdf_path: Path, srdf_path: Path | None, tcp_frame: str,
               locked_items: tuple[tuple[str, float], ...],
               params: tuple[tuple[str, float], ...], geom: Any) -> RobotSpec:
    """The ``"urdf"`` spec of a loaded robot, with the fingerprints of its files (the
    collision meshes of ``geom`` when it has a collision model).

    Raises
    ------
    ConfigError
        A file cannot be read to fingerprint it.
    """
    try:
        fingerprints = _fingerprints(urdf_path, srdf_path, geom)
    except OSError as exc:
        raise ConfigError(f"robot {name!r}: cannot read its files to fingerprint them: {exc}"
                          ) from None
    return RobotSpec(
        name=name, kind="urdf", urdf=str(urdf_path.resolve()),
        srdf=None if srdf_path is None else str(srdf_path.resolve()), tcp_frame=tcp_frame,
        locked=locked_items, params=params, fingerprints=fingerprints,
    )


def _resolve_locked(model: Any, locked: Mapping[str, float | None] | Sequence[str] | None,
                    urdf_path: Path, srdf_path: Path | None,
                    srdf_state: str) -> tuple[tuple[str, float], ...]:
    """The locked joints with their values (SRDF state for ``None``), in the URDF's order.

    Raises
    ------
    ConfigError
        Unknown joint, a value missing (no SRDF, or not in its state), a joint of more than one
        coordinate, or a value outside the joint's URDF limits.
    """
    joint_names = [model.names[i] for i in range(1, model.njoints)]
    requested: dict[str, float | None]
    if locked is None:
        requested = {}
    elif isinstance(locked, Mapping):
        requested = {str(k): (None if v is None else float(v)) for k, v in locked.items()}
    elif isinstance(locked, str):
        raise ConfigError(f"locked must be a mapping or a sequence of joint names, got {locked!r}")
    else:
        requested = {str(k): None for k in locked}
    unknown = [k for k in requested if k not in joint_names]
    if unknown:
        raise ConfigError(
            f"unknown locked joint(s) {', '.join(unknown)}; joints of {urdf_path.name} are "
            f"{', '.join(joint_names)}"
        )
    state: dict[str, float] | None = None
    values: dict[str, float] = {}
    for jn, v in requested.items():
        if v is None:
            if srdf_path is None:
                raise ConfigError(
                    f"locked joint {jn!r} has no value and no SRDF was given; "
                    "hint: give a value, e.g. locked={'" + jn + "': 0.0}"
                )
            if state is None:
                state = read_srdf_state(srdf_path, srdf_state)
            if jn not in state:
                raise ConfigError(
                    f"locked joint {jn!r} has no value in SRDF group_state {srdf_state!r} "
                    f"({srdf_path.name}); hint: give a value explicitly"
                )
            v = state[jn]
        jm = model.joints[model.getJointId(jn)]
        if jm.nq != 1:
            raise ConfigError(f"cannot lock joint {jn!r} of type {jm.shortname()} (nq={jm.nq})")
        lo = float(model.lowerPositionLimit[jm.idx_q])
        hi = float(model.upperPositionLimit[jm.idx_q])
        if not (np.isfinite(v) and lo - 1e-9 <= v <= hi + 1e-9):
            raise ConfigError(
                f"locked joint {jn!r} = {v} is outside its URDF limits [{lo}, {hi}]"
            )
        values[jn] = float(v)
    return tuple((jn, values[jn]) for jn in joint_names if jn in values)


def _reduce(model: Any, urdf_path: Path, srdf_path: Path | None,
            locked_items: tuple[tuple[str, float], ...],
            package_dirs: list[str] | None) -> tuple[Any, Any]:
    """The reduced model and, with ``package_dirs`` (collision wanted), its collision geometry
    with the pairs to check (SRDF's disabled pairs and rigid pairs removed; ``None`` when the
    URDF has fewer than two collision geometries).

    Raises
    ------
    ConfigError
        The collision geometry cannot be loaded, or the SRDF cannot be applied.
    """
    pin = _pin()
    q_ref = pin.neutral(model)
    for jn, v in locked_items:
        q_ref[model.joints[model.getJointId(jn)].idx_q] = v
    lock_ids = [model.getJointId(jn) for jn, _ in locked_items]
    geom = None
    if package_dirs is not None:
        try:
            geom = pin.buildGeomFromUrdf(model, str(urdf_path), pin.COLLISION,
                                         package_dirs=package_dirs)
        except (RuntimeError, ValueError, OSError) as exc:
            raise ConfigError(
                f"could not load the collision geometry of {urdf_path}: {exc}; hint: check "
                "package_dirs, or pass collision=False"
            ) from None
        if geom.ngeoms < 2:
            geom = None
    if geom is None:
        return pin.buildReducedModel(model, lock_ids, q_ref), None
    geom.addAllCollisionPairs()
    if srdf_path is not None:
        try:
            pin.removeCollisionPairs(model, geom, str(srdf_path))
        except (RuntimeError, ValueError) as exc:
            raise ConfigError(f"could not apply SRDF {srdf_path}: {exc}") from None
    reduced, rgeom = pin.buildReducedModel(model, geom, lock_ids, q_ref)
    select_collision_pairs(reduced, rgeom)
    return reduced, rgeom


def robot_from_spec(spec: RobotSpec) -> Robot:
    """Rebuild a URDF robot from its spec (inverse of ``load_urdf_robot(...).spec``).

    Raises
    ------
    ConfigError
        Not a ``"urdf"`` spec, missing URDF path or TCP frame, or any error of
        :func:`load_urdf_robot`.
    """
    if spec.kind != "urdf":
        raise ConfigError(f"robot_from_spec expects a spec of kind 'urdf', got {spec.kind!r}")
    if not spec.urdf or not spec.tcp_frame:
        raise ConfigError(f"URDF robot spec {spec.name!r} needs both 'urdf' and 'tcp_frame'")
    params = dict(spec.params)
    vel = {k[len(_PARAM_VEL):]: v for k, v in params.items() if k.startswith(_PARAM_VEL)}
    acc = {k[len(_PARAM_ACC):]: v for k, v in params.items() if k.startswith(_PARAM_ACC)}
    jerk = {k[len(_PARAM_JERK):]: v for k, v in params.items() if k.startswith(_PARAM_JERK)}
    pkgs = sorted(
        ((v, k[len(_PARAM_PKG):]) for k, v in params.items() if k.startswith(_PARAM_PKG)),
    )
    robot = load_urdf_robot(
        spec.urdf,
        spec.srdf,
        tcp_frame=spec.tcp_frame,
        locked=dict(spec.locked),
        name=spec.name,
        package_dirs=[p for _, p in pkgs] or None,
        velocity_limits=vel or None,
        acceleration_limits=acc or None,
        jerk_limits=jerk or None,
        collision=bool(params.get(_PARAM_COLLISION, 1.0)),
        collision_threads=int(params.get(_PARAM_THREADS, 1.0)),
    )
    # keep the fingerprints of the files as they are now: load_robot compares them with the
    # recorded ones (verify_fingerprints)
    return dataclasses.replace(
        robot, spec=dataclasses.replace(spec, fingerprints=robot.spec.fingerprints)
    )


#: Spec parameter of the built-in Pandas: both fingers' opening in m (absent = 0, closed).
FINGER_PARAM = "finger_opening"
#: Largest finger opening (the URDF's limit of each finger joint), in m.
MAX_FINGER_OPENING = 0.04


def make_panda(n_active: int = 4, *, finger_opening: float = 0.0) -> Robot:
    """The Franka Panda from ``example-robot-data`` with its first ``n_active`` joints active.

    Parameters
    ----------
    n_active : {4, 7}
        4 → ``panda4`` (joints 5–7 locked at the SRDF default pose), 7 → ``panda7``.
    finger_opening : float
        Both finger joints are locked at this value, in m, in ``[0, 0.04]``. 0 (default, the
        built-in robots) = closed, the fingers touching; 0.04 = fully open. It matters only
        for collisions (e.g. a grasped object between the fingers in a scene).

    Returns
    -------
    Robot
        With spec ``RobotSpec(name="panda4")`` (or ``"panda7"``), kind ``"builtin"``, carrying
        the fingerprints of the example-robot-data URDF, SRDF and collision meshes; a non-zero
        opening is recorded as the spec parameter ``finger_opening`` (so it pickles and is
        stored in maps).

    Raises
    ------
    ConfigError
        ``n_active`` is not 4 or 7, or the opening is not in ``[0, 0.04]``.
    DependencyMissingError
        pinocchio or example-robot-data is missing.
    """
    if n_active not in (4, 7):
        raise ConfigError(f"n_active must be 4 or 7 (panda4 / panda7), got {n_active}")
    opening = float(finger_opening)
    if not (np.isfinite(opening) and 0.0 <= opening <= MAX_FINGER_OPENING):
        raise ConfigError(f"finger_opening must be in [0, {MAX_FINGER_OPENING}] m, got "
                          f"{finger_opening!r}")
    urdf, srdf, share = panda_files()
    locked: dict[str, float | None] = {j: None for j in PANDA_JOINTS[n_active:]}
    locked.update({f: opening for f in PANDA_FINGERS})
    name = f"panda{n_active}"
    robot = load_urdf_robot(
        urdf,
        srdf,
        tcp_frame=PANDA_TCP_FRAME,
        locked=locked,
        name=name,
        package_dirs=[share],
        velocity_limits=PANDA_VELOCITY_LIMITS[:n_active],
        acceleration_limits=PANDA_ACCELERATION_LIMITS[:n_active],
    )
    # the built-in's spec is its name, plus the fingerprints of the example-robot-data files it
    # was built from (a map built with another version of that package is refused)
    params = ((FINGER_PARAM, opening),) if opening != 0.0 else ()
    return dataclasses.replace(
        robot, spec=RobotSpec(name=name, params=params, fingerprints=robot.spec.fingerprints),
        jerk_limits=np.array(PANDA_JERK_LIMITS[:n_active]))



def make_ur5() -> Robot:
    """The built-in ``ur5``: the MotionBenchMaker UR5 (+ Robotiq 2F-85, FT-300), six joints.

    Joint ranges from its URDF (±π), velocity, acceleration and jerk limits as
    :data:`UR5_LIMIT_SOURCES` says, TCP :data:`UR5_TCP_FRAME`, self-collision over the URDF's
    collision meshes with the SRDF's disabled pairs removed.

    Returns
    -------
    Robot
        With spec ``RobotSpec(name="ur5")`` (kind ``"builtin"``) carrying the fingerprints of
        the shipped URDF, SRDF and collision meshes.

    Raises
    ------
    DependencyMissingError
        pinocchio or the shipped files are missing.
    """
    urdf, srdf, base = ur5_files()
    robot = load_urdf_robot(
        urdf, srdf, tcp_frame=UR5_TCP_FRAME, name="ur5", package_dirs=[base],
        velocity_limits=UR5_VELOCITY_LIMITS, acceleration_limits=UR5_ACCELERATION_LIMITS,
        jerk_limits=UR5_JERK_LIMITS, srdf_state=UR5_SRDF_STATE)
    if robot.joint_names != UR5_JOINTS:  # pragma: no cover - the shipped file is fixed
        raise ConfigError(f"ur5: unexpected joints {robot.joint_names}")
    return dataclasses.replace(
        robot, spec=RobotSpec(name="ur5", fingerprints=robot.spec.fingerprints))


def robot_urdf(robot: Robot) -> tuple[str, list[str]] | None:
    """The URDF a robot is built from and the folders resolving its ``package://`` URIs
    (``None``: a robot without a URDF, the planar arms).

    Raises
    ------
    DependencyMissingError
        A built-in robot's files are missing.
    """
    spec = robot.spec
    if spec.kind == "urdf" and spec.urdf:
        pkgs = [k[len(_PARAM_PKG):] for k, _ in spec.params if k.startswith(_PARAM_PKG)]
        return spec.urdf, pkgs or [str(Path(spec.urdf).parent)]
    files = builtin_files(spec.name) if spec.kind == "builtin" else None
    if files is None:
        return None
    return str(files[0]), [str(files[2])]


def tcp_chain_joints(urdf: str | os.PathLike[str], tcp_frame: str) -> set[str]:
    """Names of the joints on the URDF's chain from the root to the TCP frame (a link, or a
    joint whose child link is taken).

    Raises
    ------
    ConfigError
        The URDF cannot be parsed, or the frame is neither a link nor a joint of it.
    """
    try:
        root = ET.parse(urdf).getroot()
    except (OSError, ET.ParseError) as exc:
        raise ConfigError(f"cannot read URDF {urdf}: {exc}") from None
    parent_joint: dict[str, tuple[str, str]] = {}  # child link -> (joint, parent link)
    joint_child: dict[str, str] = {}
    for j in root.iter("joint"):
        p, c = j.find("parent"), j.find("child")
        if p is None or c is None:
            continue
        parent_joint[str(c.get("link"))] = (str(j.get("name")), str(p.get("link")))
        joint_child[str(j.get("name"))] = str(c.get("link"))
    links = {str(e.get("name")) for e in root.iter("link")}
    link = joint_child.get(tcp_frame, tcp_frame)
    if link not in links:
        raise ConfigError(f"{tcp_frame!r} is neither a link nor a joint of {urdf}")
    out: set[str] = set()
    while link in parent_joint and len(out) <= len(parent_joint):
        jn, link = parent_joint[link]
        out.add(jn)
    return out


def gripper_joints(robot: Robot) -> tuple[str, ...]:
    """The robot's locked joints that are off the chain from the base to the TCP (a gripper's
    fingers: they never move the TCP frame), in ``robot.locked`` order; ``()`` for a robot
    without a URDF.

    Raises
    ------
    ConfigError
        The robot's URDF cannot be read.
    """
    found = robot_urdf(robot)
    if found is None or not robot.locked:
        return ()
    chain = tcp_chain_joints(found[0], robot.tcp_frame)
    return tuple(j for j, _ in robot.locked if j not in chain)
