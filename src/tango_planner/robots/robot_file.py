"""Robot files: a robot described once in YAML (URDF, SRDF, TCP, joints, limits and their source).

A robot file names everything :func:`~tango_planner.robots.urdf.load_urdf_robot` needs, so that
``tango build --robot-file arm.yaml`` (or ``tango build arm.yaml``) builds a map of any arm
without Python. Paths are resolved against the folder of the robot file::

    format: tango-robot            # optional
    name: iiwa                     # robot name (stored in maps)
    urdf: iiwa_description/urdf/iiwa.urdf
    srdf: iiwa_description/srdf/iiwa.srdf       # optional: disabled pairs, group states
    tcp: iiwa_link_7               # TCP frame (a URDF link or joint frame)
    package_dirs: [..]             # optional: folders resolving package:// URIs
    joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4]   # optional: active joints
    locked: {iiwa_joint_7: 0.0, iiwa_joint_5: null}   # optional; null = the SRDF group state
    srdf_state: default            # optional: the group state locked joints take
    collision: true                # optional: self-collision from the URDF's meshes
    limits:                        # optional; each entry needs its source
      velocity: {values: [1.48, 1.48, 1.75, 1.31], source: "KUKA LBR iiwa 7 R800 data sheet"}
      acceleration: {values: 5.0, source: "our choice"}
      jerk: {values: {iiwa_joint_1: 2500}, source: "our choice"}

**Joints** (MoveIt's planning group): with ``joints`` given, every other movable joint of the
URDF is locked: at its ``locked`` value, else at the SRDF group state ``srdf_state`` when the
SRDF has one for it, else at 0, or at the middle of its range when 0 is outside it (MoveIt's
default state). Without ``joints``, the joints not in ``locked`` are active.

**Limits**: joint ranges always come from the URDF. ``values`` is one number (every active
joint), a list (one per active joint, in order) or a mapping joint → value (the others keep
their default). Defaults: velocity from the URDF, acceleration 10 rad/s² (URDFs have none),
jerk 500 s⁻¹ × acceleration. Every override names its ``source``, shown by ``tango robots``
and stored with the robot file's description (:attr:`RobotFile.sources`).

The map of such a robot stays self-contained as for any URDF robot: its spec records the
resolved URDF/SRDF paths, the locked values, the limits and the SHA-256 of the URDF, SRDF and
collision meshes (:class:`~tango_planner.robots.robot.RobotSpec`); the robot file itself is not
needed to plan with the map.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tango_planner.errors import ConfigError, InputError
from tango_planner.robots.robot import Robot

__all__ = ["ROBOT_FILE_SUFFIXES", "LimitOverride", "RobotFile", "is_robot_file",
           "load_robot_file", "read_robot_file", "resolve_robot", "robot_from_urdf_args"]

#: Extensions of robot files.
ROBOT_FILE_SUFFIXES = (".yaml", ".yml")
#: Largest robot file read (bytes): a robot file is a few hundred bytes.
MAX_ROBOT_FILE_BYTES = 1_000_000
_KEYS = {"format", "version", "name", "urdf", "srdf", "tcp", "tcp_frame", "package_dirs",
         "package_dir", "joints", "locked", "srdf_state", "collision", "limits", "description"}
_LIMIT_KINDS = ("velocity", "acceleration", "jerk")


@dataclass(frozen=True)
class LimitOverride:
    """One limit of a robot file: the values and where they come from.

    Attributes
    ----------
    values : float, tuple of float, or tuple of (str, float)
        One value for every active joint, one per active joint, or joint → value pairs.
    source : str
        Where the values come from (a data sheet, a configuration, "our choice").
    """

    values: float | tuple[float, ...] | tuple[tuple[str, float], ...]
    source: str

    def as_argument(self) -> Any:
        """The ``*_limits`` argument of :func:`~tango_planner.robots.urdf.load_urdf_robot`."""
        if isinstance(self.values, tuple) and self.values and isinstance(self.values[0], tuple):
            return dict(self.values)
        return self.values


@dataclass(frozen=True)
class RobotFile:
    """A parsed robot file (paths resolved, not yet loaded).

    Attributes
    ----------
    path : Path
        The robot file.
    name : str
    urdf : Path
    srdf : Path or None
    tcp_frame : str
    package_dirs : tuple of Path
    joints : tuple of str or None
        The active joints (None: every joint not locked).
    locked : tuple of (str, float or None)
        Joint → value (None: the SRDF state).
    srdf_state : str
    collision : bool
    limits : dict of str to LimitOverride
        ``velocity`` / ``acceleration`` / ``jerk`` overrides given.
    description : str
    """

    path: Path
    name: str
    urdf: Path
    srdf: Path | None
    tcp_frame: str
    package_dirs: tuple[Path, ...] = ()
    joints: tuple[str, ...] | None = None
    locked: tuple[tuple[str, float | None], ...] = ()
    srdf_state: str = "default"
    collision: bool = True
    limits: dict[str, LimitOverride] = field(default_factory=dict)
    description: str = ""

    @property
    def sources(self) -> dict[str, str]:
        """Where each limit comes from: the file's ``source`` or the default's."""
        out = {"position": "URDF"}
        defaults = {"velocity": "URDF", "acceleration": "default 10 rad/s² (URDFs have none)",
                    "jerk": "default 500 s⁻¹ × acceleration"}
        for k in _LIMIT_KINDS:
            out[k] = self.limits[k].source if k in self.limits else defaults[k]
        return out

    def load(self) -> Robot:
        """Load the robot (see :func:`load_robot_file`)."""
        return _load(self)


def is_robot_file(text: str) -> bool:
    """Whether a ``--robot`` argument names a robot file (a ``.yaml``/``.yml`` path) rather than
    a built-in robot."""
    return text.lower().endswith(ROBOT_FILE_SUFFIXES) or os.sep in text


def _fail(path: Path, msg: str) -> ConfigError:
    return ConfigError(f"robot file {path}: {msg}")


def _string(d: Mapping[str, Any], key: str, path: Path, *, required: bool) -> str | None:
    v = d.get(key)
    if v is None and not required:
        return None
    if not isinstance(v, str) or not v.strip():
        raise _fail(path, f"'{key}' must be a non-empty string, got {v!r:.60}")
    return v.strip()


def _number(v: Any, what: str, path: Path) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise _fail(path, f"{what} must be a number, got {v!r:.60}")
    return float(v)


def _file(base: Path, text: str, key: str, path: Path) -> Path:
    p = Path(text)
    full = p if p.is_absolute() else base / p
    if not full.is_file():
        raise _fail(path, f"{key} file not found: {full}" + (
            f" (relative paths are resolved against {base})" if not p.is_absolute() else ""))
    return full.resolve()


def _limit(raw: Any, kind: str, path: Path) -> LimitOverride:
    if not isinstance(raw, Mapping) or "values" not in raw:
        raise _fail(path, f"limits.{kind} must be a mapping with 'values' and 'source', got "
                          f"{raw!r:.60}")
    unknown = sorted(set(raw) - {"values", "source"})
    if unknown:
        raise _fail(path, f"limits.{kind}: unknown key(s) {', '.join(map(str, unknown))}")
    source = raw.get("source")
    if not isinstance(source, str) or not source.strip():
        raise _fail(path, f"limits.{kind} needs a 'source' (where the values come from: a data "
                          "sheet, a configuration file, 'our choice')")
    v = raw["values"]
    values: float | tuple[float, ...] | tuple[tuple[str, float], ...]
    if isinstance(v, Mapping):
        values = tuple((str(k), _number(x, f"limits.{kind}.values.{k}", path))
                       for k, x in v.items())
    elif isinstance(v, list):
        values = tuple(_number(x, f"limits.{kind}.values[{i}]", path) for i, x in enumerate(v))
    else:
        values = _number(v, f"limits.{kind}.values", path)
    return LimitOverride(values=values, source=source.strip())


def read_robot_file(path: str | os.PathLike[str]) -> RobotFile:
    """Parse a robot file (see the module notes), resolving its paths.

    Parameters
    ----------
    path : path
        The ``.yaml`` / ``.yml`` file.

    Returns
    -------
    RobotFile

    Raises
    ------
    ConfigError
        Missing or unreadable file, not valid YAML, an unknown key, a missing ``name``, ``urdf``
        or ``tcp``, a URDF/SRDF/package folder that does not exist, a malformed ``joints``,
        ``locked`` or ``limits`` entry, or a limit without its ``source``.
    """
    from tango_planner.scenes._yaml import load_yaml

    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"robot file not found: {p}")
    if p.stat().st_size > MAX_ROBOT_FILE_BYTES:
        raise _fail(p, f"larger than {MAX_ROBOT_FILE_BYTES} bytes")
    try:
        doc = load_yaml(p.read_text(encoding="utf-8"), f"robot file {p}")
    except (OSError, UnicodeDecodeError) as exc:
        raise _fail(p, f"cannot read it ({exc})") from None
    except InputError as exc:
        raise ConfigError(str(exc)) from None
    if not isinstance(doc, Mapping):
        raise _fail(p, "expected a mapping with name, urdf, tcp, ...")
    unknown = sorted(set(map(str, doc)) - _KEYS)
    if unknown:
        raise _fail(p, f"unknown key(s) {', '.join(unknown)}; expected "
                       f"{', '.join(sorted(_KEYS))}")
    if doc.get("format", "tango-robot") != "tango-robot":
        raise _fail(p, f"format must be 'tango-robot', got {doc.get('format')!r}")
    base = p.resolve().parent
    name = _string(doc, "name", p, required=True)
    tcp = _string(doc, "tcp", p, required=False) or _string(doc, "tcp_frame", p, required=False)
    if tcp is None:
        raise _fail(p, "'tcp' (the TCP frame, a URDF link) is missing")
    urdf = _file(base, str(_string(doc, "urdf", p, required=True)), "urdf", p)
    srdf_text = _string(doc, "srdf", p, required=False)
    srdf = None if srdf_text is None else _file(base, srdf_text, "srdf", p)
    pk = doc.get("package_dirs", doc.get("package_dir"))
    pk_list = [] if pk is None else ([pk] if isinstance(pk, str) else pk)
    if not isinstance(pk_list, list) or not all(isinstance(x, str) for x in pk_list):
        raise _fail(p, f"package_dirs must be a folder or a list of folders, got {pk!r:.60}")
    pkgs = []
    for d in pk_list:
        full = Path(d) if Path(d).is_absolute() else base / d
        if not full.is_dir():
            raise _fail(p, f"package folder not found: {full}")
        pkgs.append(full.resolve())
    joints = doc.get("joints")
    if joints is not None:
        if isinstance(joints, str):
            joints = [j.strip() for j in joints.split(",") if j.strip()]
        if (not isinstance(joints, list) or not joints
                or not all(isinstance(j, str) and j for j in joints)
                or len(set(joints)) != len(joints)):
            raise _fail(p, f"joints must be a non-empty list of distinct joint names, got "
                           f"{joints!r:.80}")
    locked_raw = doc.get("locked") or {}
    if isinstance(locked_raw, list) and all(isinstance(j, str) for j in locked_raw):
        locked_raw = {j: None for j in locked_raw}
    if not isinstance(locked_raw, Mapping):
        raise _fail(p, f"locked must map joint names to values (or null: the SRDF state), got "
                       f"{locked_raw!r:.60}")
    locked = tuple((str(k), None if v is None else _number(v, f"locked.{k}", p))
                   for k, v in locked_raw.items())
    if joints is not None:
        both = sorted(set(joints) & {k for k, _ in locked})
        if both:
            raise _fail(p, f"joint(s) {', '.join(both)} both active (joints) and locked")
    limits_raw = doc.get("limits") or {}
    if not isinstance(limits_raw, Mapping):
        raise _fail(p, "limits must be a mapping of velocity / acceleration / jerk")
    bad = sorted(set(map(str, limits_raw)) - set(_LIMIT_KINDS))
    if bad:
        raise _fail(p, f"unknown limit(s) {', '.join(bad)}; expected velocity, acceleration, "
                       "jerk (joint ranges come from the URDF)")
    limits = {k: _limit(v, k, p) for k, v in limits_raw.items()}
    collision = doc.get("collision", True)
    if not isinstance(collision, bool):
        raise _fail(p, f"collision must be true or false, got {collision!r}")
    state = _string(doc, "srdf_state", p, required=False) or "default"
    desc = doc.get("description", "")
    return RobotFile(path=p.resolve(), name=str(name), urdf=urdf, srdf=srdf, tcp_frame=tcp,
                     package_dirs=tuple(pkgs), joints=None if joints is None else tuple(joints),
                     locked=locked, srdf_state=state, collision=collision, limits=limits,
                     description=str(desc))


def _movable_joints(urdf: Path) -> list[tuple[str, float, float]]:
    """``(name, lower, upper)`` of the URDF's one-coordinate movable joints, in file order."""
    try:
        root = ET.parse(urdf).getroot()
    except ET.ParseError as exc:
        raise ConfigError(f"URDF {urdf} is not valid XML: {exc}") from None
    out = []
    for j in root.iter("joint"):
        kind = j.get("type")
        if kind not in ("revolute", "prismatic", "continuous"):
            continue
        lim = j.find("limit")
        lo = float(lim.get("lower", "0")) if lim is not None else 0.0
        hi = float(lim.get("upper", "0")) if lim is not None else 0.0
        if kind == "continuous":
            lo, hi = -float("inf"), float("inf")
        out.append((str(j.get("name")), lo, hi))
    return out


def _locked_of(rf: RobotFile) -> dict[str, float | None]:
    """The locked joints of a robot file: its ``locked``, and with ``joints`` every other
    movable joint (SRDF state, else 0, else the middle of its range)."""
    locked: dict[str, float | None] = dict(rf.locked)
    if rf.joints is None:
        return locked
    movable = _movable_joints(rf.urdf)
    names = [n for n, _, _ in movable]
    unknown = [j for j in rf.joints if j not in names]
    if unknown:
        raise _fail(rf.path, f"unknown joint(s) {', '.join(unknown)} in joints; movable joints "
                             f"of {rf.urdf.name} are {', '.join(names)}")
    state: dict[str, float] = {}
    if rf.srdf is not None:
        from tango_planner.robots.urdf import read_srdf_state

        try:
            state = read_srdf_state(rf.srdf, rf.srdf_state)
        except ConfigError:
            state = {}
    for n, lo, hi in movable:
        if n in rf.joints or n in locked:
            continue
        if n in state:
            locked[n] = state[n]
        else:
            locked[n] = 0.0 if lo <= 0.0 <= hi else 0.5 * (lo + hi)
    return locked


def _load(rf: RobotFile) -> Robot:
    from tango_planner.robots.urdf import load_urdf_robot

    locked = _locked_of(rf)
    robot = load_urdf_robot(
        rf.urdf, rf.srdf, tcp_frame=rf.tcp_frame, locked=locked, name=rf.name,
        package_dirs=list(rf.package_dirs) or None,
        velocity_limits=rf.limits["velocity"].as_argument() if "velocity" in rf.limits
        else None,
        acceleration_limits=rf.limits["acceleration"].as_argument()
        if "acceleration" in rf.limits else None,
        jerk_limits=rf.limits["jerk"].as_argument() if "jerk" in rf.limits else None,
        collision=rf.collision, srdf_state=rf.srdf_state)
    if rf.joints is not None and tuple(robot.joint_names) != rf.joints:
        order = ", ".join(robot.joint_names)
        if set(robot.joint_names) == set(rf.joints):
            return robot  # the URDF's chain order; the file listed them in another order
        raise _fail(rf.path, f"active joints came out as {order}, not the file's joints")
    return robot


def load_robot_file(path: str | os.PathLike[str]) -> Robot:
    """Load the robot a robot file describes.

    Parameters
    ----------
    path : path

    Returns
    -------
    Robot
        Of kind ``"urdf"`` (its spec rebuilds it without the robot file, and carries the
        fingerprints of the URDF, SRDF and collision meshes).

    Raises
    ------
    ConfigError
        Any error of :func:`read_robot_file`, an unknown joint (in ``joints``, ``locked`` or
        a limit mapping), an unknown TCP frame, a locked value outside the joint's range, an
        SRDF that names links the URDF does not have, or bad limit values.
    """
    return read_robot_file(path).load()


def robot_from_urdf_args(urdf: str, srdf: str | None, tcp: str, *, name: str | None = None,
                         package_dirs: list[str] | None = None,
                         lock: list[str] | None = None, joints: str | None = None) -> Robot:
    """The robot of ``tango build --urdf FILE --srdf FILE --tcp FRAME [--package-dir DIR]
    [--lock JOINT=VALUE ...] [--joints J1,J2,...]``: the same rules as a robot file.

    Parameters
    ----------
    urdf, srdf : str
        Files (relative to the working directory).
    tcp : str
        TCP frame.
    name : str, optional
        Robot name (default: the URDF file's stem).
    package_dirs : list of str, optional
    lock : list of str, optional
        ``JOINT=VALUE`` (rad or m) or ``JOINT`` (the SRDF's default state).
    joints : str, optional
        Comma-separated active joints; every other movable joint is locked.

    Raises
    ------
    ConfigError
        As :func:`load_robot_file`, or a ``--lock`` item that is not ``JOINT[=VALUE]``.
    """
    locked: list[tuple[str, float | None]] = []
    for item in lock or []:
        jn, sep, text = item.partition("=")
        if not jn.strip():
            raise ConfigError(f"--lock: expected JOINT=VALUE, got {item!r}")
        if not sep:
            locked.append((jn.strip(), None))
            continue
        try:
            locked.append((jn.strip(), float(text)))
        except ValueError:
            raise ConfigError(f"--lock {jn}: expected a number, got {text!r}") from None
    active = None
    if joints is not None:
        active = tuple(j.strip() for j in joints.split(",") if j.strip())
        if not active or len(set(active)) != len(active):
            raise ConfigError(f"--joints: expected distinct comma-separated joint names, got "
                              f"{joints!r}")
    cwd = Path.cwd()
    where = Path("<command line>")
    urdf_p = _file(cwd, urdf, "urdf", where)
    srdf_p = None if srdf is None else _file(cwd, srdf, "srdf", where)
    pkgs = []
    for d in package_dirs or []:
        if not Path(d).is_dir():
            raise ConfigError(f"--package-dir: folder not found: {d}")
        pkgs.append(Path(d).resolve())
    rf = RobotFile(path=where, name=name or urdf_p.stem, urdf=urdf_p, srdf=srdf_p,
                   tcp_frame=tcp, package_dirs=tuple(pkgs), joints=active,
                   locked=tuple(locked))
    if active is not None:
        both = sorted(set(active) & {k for k, _ in locked})
        if both:
            raise ConfigError(f"joint(s) {', '.join(both)} both in --joints and --lock")
    return rf.load()


def resolve_robot(text: str) -> Robot:
    """A ``ROBOT`` argument: a built-in name (``tango robots``) or a robot file path.

    Raises
    ------
    ConfigError
        Neither a built-in name nor an existing robot file (the message lists the built-ins),
        or any error of :func:`load_robot_file`.
    """
    from tango_planner.robots.registry import BUILTIN_ROBOTS, get_robot

    if text in BUILTIN_ROBOTS:
        return get_robot(text)
    if Path(text).is_file():
        return load_robot_file(text)
    if is_robot_file(text):
        raise ConfigError(f"robot file not found: {text}")
    raise ConfigError(f"unknown robot {text!r}; built-in robots are "
                      f"{', '.join(BUILTIN_ROBOTS)}, or give a robot file (.yaml, see "
                      "docs/robots.md)")
