"""Obstacles in the robot's workspace: boxes, cylinders, spheres and meshes, and their loaders.

See :mod:`tango_planner.scenes.scene` (the values) and :mod:`tango_planner.scenes.loading`
(MoveIt planning-scene YAML and the project scene YAML).
"""

from tango_planner.scenes.attached import AttachedObject
from tango_planner.scenes.diff import SceneDiff
from tango_planner.scenes.loading import load_scene, scene_from_moveit
from tango_planner.scenes.scene import Box, Cylinder, Mesh, Pose, Scene, SceneObject, Sphere

__all__ = ["AttachedObject", "Box", "Cylinder", "Mesh", "Pose", "Scene", "SceneDiff",
           "SceneObject", "Sphere", "load_scene", "scene_from_moveit"]
