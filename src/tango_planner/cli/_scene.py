"""The scene of a query on the command line and in a batch file (``tango plan --scene FILE``
and a batch line's ``"scene"``).

A scene is a file (MoveIt planning-scene YAML or the project's scene YAML, read by
:func:`~tango_planner.scenes.load_scene` as ``tango build --scene`` reads it) or, in a batch
line, an inline scene object (the project mapping with ``objects`` / ``attached``, or a MoveIt
planning scene with ``world`` / ``robot_state``, :func:`~tango_planner.scenes.diff.
scene_from_document`). Files named in a batch are read once per batch.
"""

from __future__ import annotations

import argparse
from typing import Any

from tango_planner.errors import InputError
from tango_planner.scenes.scene import Scene

__all__ = ["SceneFiles", "add_scene_argument", "scene_file"]


def add_scene_argument(p: argparse.ArgumentParser) -> None:
    """``--scene FILE``."""
    p.add_argument("--scene", metavar="FILE",
                   help="plan in this scene (MoveIt planning-scene YAML or a tango scene YAML) "
                        "instead of the map's own; with --queries, the scene of every line "
                        "without a \"scene\" key")


def scene_file(path: str, robot: Any) -> Scene:
    """The scene in file ``path`` (poses in ``robot``'s base frame).

    Raises
    ------
    InputError
        A missing or malformed file.
    """
    from tango_planner.cli._common import check_input_file
    from tango_planner.scenes import load_scene

    return load_scene(check_input_file(path, "scene"), base_frame=robot.base_frame)


class SceneFiles:
    """Scenes of a batch's lines: each file read once while it is among the ``max_files`` most
    recently used (a bounded cache: a batch may name many large scene files)."""

    def __init__(self, robot: Any, max_files: int = 16) -> None:
        from collections import OrderedDict

        self.robot = robot
        self.max_files = max_files
        self._files: OrderedDict[str, Scene] = OrderedDict()

    def get(self, value: Any) -> Scene | None:
        """The scene of a line's ``"scene"`` value (``None``: the line has none).

        Raises
        ------
        InputError
            Not a path or a scene object, or a bad scene.
        """
        from tango_planner.scenes.diff import scene_from_document

        if value is None:
            return None
        if isinstance(value, str):
            if value in self._files:
                self._files.move_to_end(value)
            else:
                self._files[value] = scene_file(value, self.robot)
                while len(self._files) > self.max_files:
                    self._files.popitem(last=False)
            return self._files[value]
        if isinstance(value, dict):
            return scene_from_document(value, base_frame=self.robot.base_frame)
        raise InputError(f"'scene' must be a scene file path or a scene object, got "
                         f"{type(value).__name__}")

