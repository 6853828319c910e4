"""Robot models: limits, locked joints, TCP frame, batched Jacobians and self-collision."""

from tango_planner.robots.defaults import (
    GENERIC_DEFAULTS,
    PANDA7_DEFAULTS,
    PANDA_DEFAULTS,
    PLANAR_DEFAULTS,
    RobotDefaults,
)
from tango_planner.robots.planar import make_planar
from tango_planner.robots.registry import (
    BUILTIN_ROBOTS,
    BuiltinRobot,
    builtin_names,
    default_gamma,
    get_robot,
    load_robot,
    robot_defaults,
)
from tango_planner.robots.robot import CollisionModel, Kinematics, Robot, RobotSpec

__all__ = [
    "BUILTIN_ROBOTS",
    "GENERIC_DEFAULTS",
    "PANDA7_DEFAULTS",
    "PANDA_DEFAULTS",
    "PLANAR_DEFAULTS",
    "BuiltinRobot",
    "CollisionModel",
    "Kinematics",
    "Robot",
    "RobotDefaults",
    "RobotSpec",
    "builtin_names",
    "default_gamma",
    "get_robot",
    "load_robot",
    "make_planar",
    "robot_defaults",
]
