"""Built-in robots, their defaults, and :func:`load_robot`, which rebuilds a robot from its spec.

This module also registers how a :class:`Robot` is pickled (with :mod:`copyreg`): a robot is
sent as its :class:`RobotSpec` and rebuilt by :func:`load_robot` on the other side (process
pools), so its back ends (pinocchio/coal objects) never need to be picklable. The registration
lives here, not in ``robot.py``, because rebuilding needs the constructors (``planar``, ``urdf``)
that themselves import ``robot.py``; importing any ``tango_planner.robots`` module runs the
package ``__init__``, which imports this module, so the registration is always in place.

Built robots are kept in :data:`ROBOT_CACHE`, an explicit bounded LRU cache (:class:`RobotCache`,
at most :data:`DEFAULT_CACHE_SIZE` robots, ``ROBOT_CACHE.clear()`` empties it): the only state
of this module besides the built-in table.
"""

from __future__ import annotations

import copyreg
import threading
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from tango_planner.errors import ConfigError
from tango_planner.robots.defaults import (
    PANDA7_DEFAULTS,
    PANDA_DEFAULTS,
    PLANAR_DEFAULTS,
    RobotDefaults,
    derive_defaults,
)
from tango_planner.robots.planar import make_planar
from tango_planner.robots.robot import Robot, RobotSpec

__all__ = ["BUILTIN_ROBOTS", "DEFAULT_CACHE_SIZE", "ROBOT_CACHE", "BuiltinRobot", "RobotCache",
           "builtin_names", "builtin_params", "default_gamma", "get_robot", "load_robot",
           "robot_defaults"]

#: Robots kept by :data:`ROBOT_CACHE` (a robot with a scene holds its own collision pool).
DEFAULT_CACHE_SIZE = 32


def _panda4(finger_opening: float = 0.0) -> Robot:
    # urdf.py (pinocchio, coal, the meshes) is imported only when a Panda is built, so that
    # ``tango robots --help`` and planar-only work do not pay for it; there is no cycle to dodge
    from tango_planner.robots.urdf import make_panda

    return make_panda(n_active=4, finger_opening=finger_opening)


def _panda7(finger_opening: float = 0.0) -> Robot:
    from tango_planner.robots.urdf import make_panda

    return make_panda(n_active=7, finger_opening=finger_opening)


def _ur5() -> Robot:
    from tango_planner.robots.urdf import make_ur5

    return make_ur5()


@dataclass(frozen=True)
class BuiltinRobot:
    """A built-in robot: how to make it, a one-line description and its paper defaults.

    Attributes
    ----------
    factory : callable
        Builds the robot (no arguments).
    description : str
        One line for ``tango robots``.
    defaults : RobotDefaults or None
        γ per metric and the draw/seed counts of the paper for this robot; ``None``: the
        rule of :func:`~tango_planner.robots.defaults.derive_defaults` (the ``ur5``).
    params : tuple of str
        Spec parameters the robot takes (the Pandas: ``finger_opening``, the opening in m
        passed to the factory).
    limit_sources : tuple of (str, str)
        Where the joint limits come from (``position``, ``velocity``, ...), when cited.
    """

    factory: Callable[..., Robot]
    description: str
    defaults: RobotDefaults | None
    params: tuple[str, ...] = ()
    limit_sources: tuple[tuple[str, str], ...] = ()


_PANDA_SOURCES = (
    ("position", "example-robot-data panda.urdf"),
    ("velocity", "Franka's published limits (equal to the URDF's)"),
    ("acceleration", "Franka's published limits (the URDF has none)"),
    ("jerk", "Franka's published limits"),
)
#: Where the UR5's limits come from (:data:`tango_planner.robots.urdf.UR5_LIMIT_SOURCES`,
#: repeated here so that listing robots does not import pinocchio).
_UR5_SOURCES = (
    ("position", "ur5.urdf (±π on every joint; the UR5 CB3 datasheet allows ±360°, and every "
                 "MotionBenchMaker UR5 problem fits ±π)"),
    ("velocity", "UR5 (CB3) technical specifications: 180°/s on every joint (the URDF's 0.5 "
                 "rad/s is not used)"),
    ("acceleration", "UR publishes no joint acceleration limit; 5 rad/s², the value of UR's "
                     "own MoveIt configuration (Universal_Robots_ROS2_Driver, ur_moveit_config/"
                     "config/joint_limits.yaml, 'chosen conservatively')"),
    ("jerk", "UR publishes none; 500 s⁻¹ × acceleration (the project's default ratio, "
             "Franka's published Panda ratio)"),
)

BUILTIN_ROBOTS: dict[str, BuiltinRobot] = {
    "planar3": BuiltinRobot(lambda: make_planar(3),
                            "3R planar arm, unit links, ±2.8 rad, no collision model",
                            PLANAR_DEFAULTS),
    "panda4": BuiltinRobot(_panda4,
                           "Franka Panda, joints 5-7 locked at the SRDF default (0, π/2, π/4)",
                           PANDA_DEFAULTS, ("finger_opening",), _PANDA_SOURCES),
    "panda7": BuiltinRobot(_panda7, "Franka Panda, all seven joints", PANDA7_DEFAULTS,
                           ("finger_opening",), _PANDA_SOURCES),
    "ur5": BuiltinRobot(_ur5, "UR5 + Robotiq 2F-85 + FT-300 (the MotionBenchMaker UR5), six "
                        "joints, datasheet velocity limits", None, (), _UR5_SOURCES),
}



class RobotCache:
    """A bounded, thread-safe least-recently-used cache of robots, keyed by their spec.

    Building a robot (parsing a URDF, loading meshes, allocating collision pools) costs 0.1-1 s,
    so :func:`load_robot` keeps the robots it built here: the same spec gives the same
    :class:`Robot` object while it stays cached. A robot is immutable and shareable (its
    per-call scratch lives in its collision back ends, per thread), so sharing it is safe.

    Parameters
    ----------
    max_size : int
        Most robots kept (≥ 1); the least recently used one is dropped first.

    Raises
    ------
    ConfigError
        ``max_size`` below 1.
    """

    def __init__(self, max_size: int = DEFAULT_CACHE_SIZE) -> None:
        if isinstance(max_size, bool) or not isinstance(max_size, int) or max_size < 1:
            raise ConfigError(f"robot cache max_size must be an integer >= 1, got {max_size!r}")
        self.max_size = max_size
        self._items: OrderedDict[RobotSpec, Robot] = OrderedDict()
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._items)

    def __contains__(self, spec: object) -> bool:
        return spec in self._items

    def get(self, spec: RobotSpec) -> Robot | None:
        """The cached robot of ``spec`` (now the most recently used), or ``None``."""
        with self._lock:
            robot = self._items.get(spec)
            if robot is not None:
                self._items.move_to_end(spec)
            return robot

    def put(self, spec: RobotSpec, robot: Robot) -> Robot:
        """Cache ``robot`` under ``spec``, evicting the least recently used beyond the bound.

        Returns the cached robot: an earlier one for ``spec`` (built concurrently by another
        thread) wins, so one spec keeps one robot object.
        """
        with self._lock:
            held = self._items.get(spec)
            if held is not None:
                self._items.move_to_end(spec)
                return held
            self._items[spec] = robot
            while len(self._items) > self.max_size:
                self._items.popitem(last=False)
            return robot

    def items(self) -> list[tuple[RobotSpec, Robot]]:
        """The cached ``(spec, robot)`` pairs, least recently used first (a copy)."""
        with self._lock:
            return list(self._items.items())

    def clear(self) -> None:
        """Drop every cached robot (the next :func:`load_robot` builds again)."""
        with self._lock:
            self._items.clear()


#: The cache :func:`load_robot` and :func:`get_robot` use (``ROBOT_CACHE.clear()`` empties it).
ROBOT_CACHE = RobotCache()


def builtin_params(robot: Robot | RobotSpec) -> tuple[str, ...]:
    """Spec parameters a robot takes: its built-in entry's (the Pandas: ``finger_opening``);
    ``()`` for every other robot."""
    spec = robot.spec if isinstance(robot, Robot) else robot
    entry = BUILTIN_ROBOTS.get(spec.name) if spec.kind == "builtin" else None
    return entry.params if entry is not None else ()


def builtin_names() -> list[str]:
    """Names of the built-in robots."""
    return list(BUILTIN_ROBOTS)


def get_robot(name: str) -> Robot:
    """Return the built-in robot called ``name`` (kept in :data:`ROBOT_CACHE`).

    Raises
    ------
    ConfigError
        Unknown name.
    """
    if name not in BUILTIN_ROBOTS:
        raise ConfigError(
            f"unknown robot {name!r}; built-in robots are {', '.join(BUILTIN_ROBOTS)} "
            "(or load a URDF with tango_planner.robots.urdf.load_urdf_robot)"
        )
    return load_robot(RobotSpec(name=name))


_DERIVED: OrderedDict[RobotSpec, RobotDefaults] = OrderedDict()
_DERIVED_LOCK = threading.Lock()


def robot_defaults(robot: Robot | RobotSpec | str) -> RobotDefaults:
    """The defaults (γ per metric, draw and seed counts, ...) of a robot.

    Parameters
    ----------
    robot : Robot, RobotSpec or str
        A robot, its spec, or a built-in name.

    Returns
    -------
    RobotDefaults
        The built-in entry's table (the paper's values: planar3, panda4, panda7);
        :data:`~tango_planner.robots.defaults.PLANAR_DEFAULTS` for any planar arm made by
        :func:`make_planar`; for every other robot (``ur5``, a URDF robot, a robot file) what
        the rule of :func:`~tango_planner.robots.defaults.derive_defaults` gives (computed
        once per robot, ≈ 0.1 s, then kept; a spec is loaded to compute it).

    Raises
    ------
    ConfigError
        A name that is not a built-in robot, or a spec that cannot be loaded.
    """
    spec = robot.spec if isinstance(robot, Robot) else robot
    if isinstance(spec, str):
        if spec not in BUILTIN_ROBOTS:
            raise ConfigError(f"unknown robot {spec!r}; built-in robots are "
                              f"{', '.join(BUILTIN_ROBOTS)}")
        spec = RobotSpec(name=spec)
    if spec.kind == "planar":
        return PLANAR_DEFAULTS
    if spec.kind == "builtin" and spec.name in BUILTIN_ROBOTS:
        table = BUILTIN_ROBOTS[spec.name].defaults
        if table is not None:
            return table
    key = spec.without_scene.unchecked
    with _DERIVED_LOCK:
        held = _DERIVED.get(key)
    if held is not None:
        return held
    derived = derive_defaults(robot if isinstance(robot, Robot) else load_robot(spec))
    with _DERIVED_LOCK:
        _DERIVED[key] = derived
        while len(_DERIVED) > DEFAULT_CACHE_SIZE:
            _DERIVED.popitem(last=False)
    return derived


def default_gamma(robot: Robot | RobotSpec | str, metric: str) -> float:
    """The robot's density scale γ for ``metric`` (see :func:`robot_defaults`).

    Raises
    ------
    ConfigError
        An unknown built-in name or an unknown metric.
    """
    return robot_defaults(robot).gamma(metric)


def load_robot(spec: RobotSpec, *, require_fingerprints: bool = False) -> Robot:
    """Rebuild a robot from its spec (built-in, planar or URDF), through :data:`ROBOT_CACHE`.

    A spec with ``fingerprints`` (as stored in a map) is also checked against the robot's files
    as they are now (:func:`~tango_planner.robots.urdf.verify_fingerprints`).

    Parameters
    ----------
    spec : RobotSpec
    require_fingerprints : bool
        Refuse a spec without fingerprints for a robot built from files (what a map loader
        wants: a stripped fingerprint must not disable the check).

    Raises
    ------
    ConfigError
        Unknown built-in name or kind, bad parameters, a URDF/SRDF/mesh file that changed
        since the fingerprint was taken (the message names it), or missing fingerprints when
        ``require_fingerprints``.
    """
    robot = _build(spec.unchecked)
    if require_fingerprints and robot.spec.fingerprints and not spec.fingerprints:
        raise ConfigError(f"robot {spec.name!r} is built from URDF/SRDF files, but the spec "
                          "records no fingerprints of them")
    if spec.fingerprints:
        if not robot.spec.fingerprints:
            raise ConfigError(f"robot {spec.name!r} is not built from files, but the spec "
                              "records file fingerprints")
        from tango_planner.robots.urdf import verify_fingerprints

        verify_fingerprints(spec, robot)
    return robot


def _build(spec: RobotSpec) -> Robot:
    cached = ROBOT_CACHE.get(spec)
    if cached is not None:
        return cached
    return ROBOT_CACHE.put(spec, _construct(spec))


def _construct(spec: RobotSpec) -> Robot:
    """A new robot for ``spec`` (no cache)."""
    robot: Robot
    if spec.scene is not None:
        # the robot without the scene (cached on its own), then the world model on top
        robot = _build(spec.without_scene).with_scene(spec.scene)
    elif spec.kind == "builtin":
        if spec.name not in BUILTIN_ROBOTS:
            raise ConfigError(f"unknown built-in robot {spec.name!r}")
        params = dict(spec.params)
        entry = BUILTIN_ROBOTS[spec.name]
        if not params:
            robot = entry.factory()
        elif set(params) <= set(entry.params):
            robot = entry.factory(**params)
        else:
            takes = ", ".join(entry.params) or "none"
            raise ConfigError(f"built-in robot {spec.name!r}: unknown parameter(s) "
                              f"{', '.join(sorted(params))} (it takes: {takes})")
    elif spec.kind == "planar":
        p = dict(spec.params)
        try:
            dof = int(p["dof"])
            if not (p["dof"] == dof and 1 <= dof <= 64):
                raise ConfigError(f"planar robot {spec.name!r}: dof must be an integer in "
                                  f"[1, 64], got {p['dof']}")
            robot = make_planar(
                dof,
                link_lengths=tuple(p[f"l{i + 1}"] for i in range(dof)),
                limit=p["limit"],
                velocity_limit=p["velocity_limit"],
                acceleration_limit=p["acceleration_limit"],
                name=spec.name,
            )
        except KeyError as exc:
            raise ConfigError(f"planar robot {spec.name!r}: parameter {exc} is missing") from None
    elif spec.kind == "urdf":
        from tango_planner.robots.urdf import robot_from_spec  # pinocchio only when needed

        robot = robot_from_spec(spec)
    else:
        raise ConfigError(f"unknown robot kind {spec.kind!r} (expected builtin, planar or urdf)")
    return robot


def _reduce_robot(robot: Robot) -> tuple[Any, ...]:
    """Pickle a robot as its spec; :func:`load_robot` rebuilds it (see the module docstring)."""
    return (load_robot, (robot.spec,))


copyreg.pickle(Robot, _reduce_robot)
