"""The scene state of a planning session: its current scene, the map's views and their planners.

A :class:`~tango_planner.planning.session.Planner` holds one :class:`SessionScenes`: the session
scene (initially the map's own scene), the map's scene index (drawn once, seeded, on first use),
and a bounded cache, per scene fingerprint, of the map's :class:`~tango_planner.planning.
scene_view.SceneView` in that scene together with the session (a ``Planner`` on the view's map)
that plans in it. Nothing is stored on the map.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Mapping
from typing import Any

from tango_planner.errors import InputError
from tango_planner.mapping.cspace_map import CSpaceMap
from tango_planner.planning.scene_view import (
    DEFAULT_SAMPLES_PER_REGION,
    DEFAULT_VIEW_CACHE,
    RegionSamples,
    SceneView,
    SceneViewCache,
    scene_view,
)
from tango_planner.scenes.diff import SceneDiff
from tango_planner.scenes.scene import Scene

__all__ = ["SessionScenes"]


class SessionScenes:
    """Scene state of one session (thread-safe).

    Parameters
    ----------
    cspace_map : CSpaceMap
        The session's map (read-only).
    samples_per_region : int
        ``K`` of the scene index.
    max_views : int
        Scene views (and their planners) kept, least recently used dropped first.
    seed : int
        Seed of the scene index's samples.
    """

    def __init__(self, cspace_map: CSpaceMap, *,
                 samples_per_region: int = DEFAULT_SAMPLES_PER_REGION,
                 max_views: int = DEFAULT_VIEW_CACHE, seed: int = 0) -> None:
        self.map = cspace_map
        self.own_scene: Scene | None = cspace_map.robot.scene
        self._scene = self.own_scene
        self._k = samples_per_region
        self._seed = seed
        self._samples: RegionSamples | None = None
        self._views = SceneViewCache(max_views)
        #: The last view made: the base of the next (only what differs is checked again).
        self._last: SceneView | None = None
        self._planners = SceneViewCache(max_views)
        self._lock = threading.Lock()

    @property
    def scene(self) -> Scene | None:
        """The current session scene."""
        return self._scene

    def set(self, scene: Scene | None) -> Scene | None:
        """Replace the session scene (``None``: the map's own)."""
        if scene is not None and not isinstance(scene, Scene):
            raise InputError(f"set_scene expects a Scene or None, got {type(scene).__name__}")
        with self._lock:
            self._scene = self.own_scene if scene is None else scene
            return self._scene

    def update(self, diff: SceneDiff | Mapping[str, Any]) -> Scene | None:
        """Apply ``diff`` to the session scene (atomically) and return the new scene."""
        d = diff if isinstance(diff, SceneDiff) else SceneDiff.from_dict(
            diff, base_frame=self.map.robot.base_frame)
        with self._lock:
            self._scene = d.apply(self._scene)
            return self._scene

    def is_own(self, scene: Scene | None) -> bool:
        """Whether planning in ``scene`` is planning on the map itself (its own scene, or no
        scene / an empty one on a map built without a scene)."""
        own = self.own_scene
        if own is None:
            return scene is None or scene.is_empty
        return scene is not None and scene == own

    def samples(self) -> RegionSamples:
        """The map's scene index (drawn on first use)."""
        with self._lock:
            if self._samples is None:
                self._samples = RegionSamples.build(self.map, self._k, self._seed)
            return self._samples

    def view(self, scene: Scene | None) -> SceneView:
        """The map's view in ``scene``, cached per fingerprint; a new one is derived from the
        last view made (``scene_view(..., base=)``: a diff's few objects are checked, not the
        whole scene)."""
        key = "none" if scene is None else scene.fingerprint()
        idx = self.samples()

        def make() -> SceneView:
            v = scene_view(self.map, scene, idx, base=self._last)
            if v.hit is not None:
                self._last = v
            return v

        view: SceneView = self._views.get(key, make)
        return view

    def planner(self, view: SceneView, make: Callable[[], Any]) -> Any:
        """The session planning on ``view``'s map (made by ``make`` on a miss)."""
        key = "none" if view.scene is None else view.scene.fingerprint()
        return self._planners.get(key, make)

    def own_json(self, scene: Scene, path_regions: tuple[int, ...]) -> dict[str, Any]:
        """The answer's ``scene`` object when the map plans in its own scene (every region is
        certified for it; an empty scene on a robot-only map likewise)."""
        n = len(self.map.regions)
        return {"sha256": scene.fingerprint(), "n_objects": len(scene.objects),
                "n_attached": sum(len(a.objects) for a in scene.attached), "n_regions": n,
                "n_touched": 0, "n_dropped": 0, "n_certified_regions": n,
                "regions_certified": True if path_regions else None}
