"""The session scene on the server: ``GET /scene``, ``PUT /scene`` (replace), ``PATCH /scene``
(a planning-scene diff), and the optional ``"scene"`` of ``POST /plan``.

* ``GET /scene`` — ``{"scene": <tango scene dictionary> | null, "summary": ...}``: the
  session scene the queries without a ``"scene"`` are planned in (initially the map's own).
* ``PUT /scene`` — body: a scene (the project mapping with ``objects``/``attached``, or a
  MoveIt ``PlanningScene`` with ``world``/``robot_state``); ``null`` goes back to the map's own
  scene. Answers the new scene's summary.
* ``PATCH /scene`` — body: a diff (:class:`~tango_planner.scenes.diff.SceneDiff`: ``add``,
  ``remove``, ``move``, ``attach``, ``detach``; or a MoveIt ``PlanningScene`` diff). Applied
  atomically; answers the new scene's summary.

A bad scene or diff is a 422 with the message; the session scene is then unchanged.
"""


from typing import Any

from tango_planner.errors import ConfigError, InputError
from tango_planner.scenes.scene import Scene

__all__ = ["add_scene_routes", "request_scene"]


def request_scene(planner: Any, body: Any) -> Scene:
    """The scene of a request body (raises InputError for a bad one)."""
    from tango_planner.scenes.diff import scene_from_document

    return scene_from_document(body, base_frame=planner.map.robot.base_frame)


def _summary(scene: Scene | None) -> dict[str, Any]:
    return {"scene": None if scene is None else scene.to_dict(),
            "summary": None if scene is None else scene.summary()}


def add_scene_routes(app: Any, planner: Any) -> None:
    """Register ``GET``, ``PUT`` and ``PATCH /scene`` on ``app`` for ``planner``'s session."""
    from fastapi import Body
    from fastapi.responses import JSONResponse

    from tango_planner._format import to_jsonable

    def answer(fn: Any) -> Any:
        try:
            return JSONResponse(content=to_jsonable(_summary(fn())))
        except (InputError, ConfigError) as exc:
            return JSONResponse(status_code=422, content={"detail": str(exc)})

    @app.get("/scene", summary="The session scene")
    def get_scene() -> Any:
        """The scene queries without their own ``scene`` are planned in."""
        return JSONResponse(content=to_jsonable(_summary(planner.scene)))

    @app.put("/scene", summary="Replace the session scene")
    def put_scene(body: Any = Body(default=None)) -> Any:  # noqa: B008
        """A tango scene object or a MoveIt planning scene; ``null``: the map's own scene."""
        return answer(lambda: planner.set_scene(
            None if body is None else request_scene(planner, body)))

    @app.patch("/scene", summary="Update the session scene by a diff")
    def patch_scene(body: Any = Body(...)) -> Any:  # noqa: B008
        """A diff (add, remove, move, attach, detach) or a MoveIt planning-scene diff."""
        if not isinstance(body, dict):
            return JSONResponse(status_code=422, content={
                "detail": "PATCH /scene expects a diff object (add, remove, move, attach, "
                          "detach, or a MoveIt planning scene diff)"})
        return answer(lambda: planner.update_scene(body))
