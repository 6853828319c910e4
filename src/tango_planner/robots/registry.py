"""Built-in robots and :func:`load_robot`, which rebuilds any robot from its :class:`RobotSpec`."""

from __future__ import annotations

from collections.abc import Callable

from tango_planner.errors import ConfigError
from tango_planner.robots.planar import make_planar
from tango_planner.robots.robot import Robot, RobotSpec

__all__ = ["BUILTIN_ROBOTS", "builtin_names", "get_robot", "load_robot"]


def _panda4() -> Robot:
    from tango_planner.robots.urdf import make_panda

    return make_panda(n_active=4)


def _panda7() -> Robot:
    from tango_planner.robots.urdf import make_panda

    return make_panda(n_active=7)


BUILTIN_ROBOTS: dict[str, tuple[Callable[[], Robot], str]] = {
    "planar3": (lambda: make_planar(3), "3R planar arm, unit links, ±2.8 rad, no collision model"),
    "panda4": (_panda4, "Franka Panda, joints 5-7 locked at the SRDF default (0, π/2, π/4)"),
    "panda7": (_panda7, "Franka Panda, all seven joints"),
}

_CACHE: dict[RobotSpec, Robot] = {}


def builtin_names() -> list[str]:
    """Names of the built-in robots."""
    return list(BUILTIN_ROBOTS)


def get_robot(name: str) -> Robot:
    """Return the built-in robot called ``name`` (cached: robots are immutable).

    Raises
    ------
    ConfigError
        Unknown name.
    """
    if name not in BUILTIN_ROBOTS:
        raise ConfigError(
            f"unknown robot {name!r}; built-in robots are {', '.join(BUILTIN_ROBOTS)} "
            "(or load a URDF with tango_planner.robots.load_urdf_robot)"
        )
    return load_robot(RobotSpec(name=name))


def load_robot(spec: RobotSpec, *, require_fingerprints: bool = False) -> Robot:
    """Rebuild a robot from its spec (built-in, planar or URDF); cached per spec.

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
    if spec in _CACHE:
        return _CACHE[spec]
    robot: Robot
    if spec.kind == "builtin":
        if spec.name not in BUILTIN_ROBOTS:
            raise ConfigError(f"unknown built-in robot {spec.name!r}")
        robot = BUILTIN_ROBOTS[spec.name][0]()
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
        from tango_planner.robots.urdf import robot_from_spec

        robot = robot_from_spec(spec)
    else:
        raise ConfigError(f"unknown robot kind {spec.kind!r} (expected builtin, planar or urdf)")
    _CACHE[spec] = robot
    return robot
