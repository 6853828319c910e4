"""The HTTP JSON API of a planning session (FastAPI), and the server that runs it (uvicorn).

Endpoints (the contract of the README's "Planning service" section):

* ``POST /plan`` — body ``{"start": [...], "goal": [...], "id": optional, "timing": optional,
  "speed": optional}`` (``timing`` and ``speed`` as ``tango plan --timing/--speed``); answers the
  ``tango plan --json`` object (``PlanResult.to_json()``) plus ``id`` with status 200 for
  every *valid* query, solved or not (an unsafe start is ``"status": "start_unsafe"``). Query
  ``?trajectory_samples=false`` leaves the trajectory's ``times``/``positions`` out.
* ``GET /map`` — the ``tango info --json`` object of the served map.
* ``GET /health`` — ``{"status": "ok", ...}``: robot, map size, queries answered, uptime.
* ``GET /scene``, ``PUT /scene``, ``PATCH /scene`` — the session scene, replaced or updated
  by a planning-scene diff (:mod:`~tango_planner.service.scene_routes`); ``POST /plan`` takes
  an optional ``"scene"`` of its own.
* ``GET /docs``, ``GET /openapi.json`` — the generated OpenAPI description. The Swagger UI page
  loads its JavaScript, CSS and icon from this server (``/static/swagger-ui/...``, the files of
  the pinned ``swagger-ui-bundle-v2`` package), not from a CDN, so it works offline (FastAPI's
  "self-hosting JavaScript and CSS for docs"); ReDoc (``/redoc``) is not served (no local copy).

Errors: a body that is not JSON, misses a field or has a wrong type or a non-finite number, and a
configuration of the wrong length or outside the joint limits → **422** with a readable
``detail``; a body over ``max_body_bytes`` → **413**; an unexpected internal error → 500 with a
one-line ``detail`` (never a traceback in the response).

Concurrency: ``/plan`` is a plain (synchronous) endpoint, so FastAPI runs it in its threadpool;
every worker thread uses the shared :class:`~tango_planner.planning.session.Planner` (one
planning workspace per thread). ``max_threads`` bounds the pool.
"""

# no ``from __future__ import annotations``: FastAPI reads the endpoint annotations at run time,
# and the request models are local to create_app (they carry the map's joint names)
import ipaddress
import json
import logging
import math
import socket
import sys
from typing import Annotated, Any, Literal

from tango_planner.errors import ConfigError, InputError, TangoError
from tango_planner.service.scene_routes import add_scene_routes, request_scene

__all__ = ["DEFAULT_MAX_BODY_BYTES", "create_app", "is_loopback", "serve"]

_LOG = logging.getLogger("tango_planner.service")

#: Largest accepted request body (a query is a few hundred bytes).
DEFAULT_MAX_BODY_BYTES = 64 * 1024
#: A rejected body up to this size is read to its end before the 413 goes out.
_DRAIN_BYTES = 1 << 20
#: Longest joint vector accepted by the request model (the robot then checks its own length).
MAX_DOF = 64


class _BodyTooLarge(Exception):
    pass


def _body_problem(scope: Any, body: bytes) -> str | None:
    """Why a JSON request body cannot be read (not UTF-8, too deep, a huge integer, not JSON),
    by the batch's reader of query JSON; ``None`` for a readable or empty body."""
    if scope.get("method") not in ("POST", "PUT") or not body.strip():
        return None
    from tango_planner.io.query_json import decode_json

    try:
        json.loads(body)
        return None
    except json.JSONDecodeError:
        return None  # FastAPI's own 422 (json_invalid, with the position)
    except (ValueError, RecursionError):
        pass  # what FastAPI answers with 400: read again below for the message
    try:
        decode_json(body)
    except InputError as exc:
        return str(exc)
    return None


async def _send_json(send: Any, status: int, content: Any) -> None:
    body = json.dumps(content).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"),
                            (b"content-length", str(len(body)).encode())]})
    await send({"type": "http.response.body", "body": body})


class BodyLimit:
    """ASGI middleware: reject request bodies over ``max_bytes`` with 413.

    Checks ``Content-Length`` first; a body without it (chunked) is read up to the limit and
    replayed to the application.
    """

    def __init__(self, app: Any, max_bytes: int) -> None:
        self.app = app
        self.max_bytes = int(max_bytes)

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        length = None
        for name, value in scope.get("headers", []):
            if name == b"content-length":
                try:
                    length = int(value)
                except ValueError:
                    length = None
        if length is not None and length > self.max_bytes:
            if length <= _DRAIN_BYTES:  # let the client finish sending, then answer 413
                await self._drain(receive)
            await self._reject(send)
            return
        chunks: list[bytes] = []
        size = 0
        more = True
        while more:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            body = message.get("body", b"")
            size += len(body)
            if size > self.max_bytes:
                if message.get("more_body", False):
                    await self._drain(receive)
                await self._reject(send)
                return
            chunks.append(body)
            more = bool(message.get("more_body", False))
        problem = _body_problem(scope, b"".join(chunks))
        if problem is not None:  # answered here: FastAPI would say 400 "error parsing the body"
            await _send_json(send, 422, {"detail": [
                {"type": "json_invalid", "loc": ["body"], "msg": problem}]})
            return
        done = False

        async def replay() -> Any:
            nonlocal done
            if not done:
                done = True
                return {"type": "http.request", "body": b"".join(chunks), "more_body": False}
            return await receive()

        await self.app(scope, replay, send)

    @staticmethod
    async def _drain(receive: Any) -> None:
        """Read and drop the rest of a rejected body, up to ``_DRAIN_BYTES`` (a client still
        sending when the 413 comes would otherwise see a reset connection)."""
        seen = 0
        while seen <= _DRAIN_BYTES:
            message = await receive()
            if message["type"] != "http.request":
                return
            seen += len(message.get("body", b""))
            if not message.get("more_body", False):
                return

    async def _reject(self, send: Any) -> None:
        body = json.dumps({"detail": f"request body larger than {self.max_bytes} bytes"}
                          ).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode()),
                                (b"connection", b"close")]})
        await send({"type": "http.response.body", "body": body})


def create_app(planner: Any, *, max_body_bytes: int = DEFAULT_MAX_BODY_BYTES,
               max_threads: int | None = None) -> Any:
    """The FastAPI application serving ``planner``.

    Parameters
    ----------
    planner : Planner
        The shared session (its map is served).
    max_body_bytes : int
        Request bodies above this size get 413 (> 0).
    max_threads : int, optional
        Size of the threadpool that runs the queries (≥ 1; default: anyio's 40).

    Returns
    -------
    fastapi.FastAPI

    Raises
    ------
    ConfigError
        Non-positive limits.
    DependencyMissingError
        FastAPI is not installed.
    """
    if max_body_bytes <= 0:
        raise ConfigError(f"max_body_bytes must be > 0, got {max_body_bytes}")
    if max_threads is not None and max_threads < 1:
        raise ConfigError(f"max_threads must be >= 1, got {max_threads}")
    try:
        from contextlib import asynccontextmanager

        from fastapi import FastAPI
    except ImportError as exc:  # pragma: no cover - pinned dependencies
        from tango_planner.errors import DependencyMissingError

        raise DependencyMissingError(f"the service needs fastapi and uvicorn: {exc}") from None

    from tango_planner import __version__

    m = planner.map
    robot = m.robot

    @asynccontextmanager
    async def lifespan(_app: Any) -> Any:
        if max_threads is not None:
            import anyio.to_thread

            anyio.to_thread.current_default_thread_limiter().total_tokens = max_threads
        yield

    app = FastAPI(
        title="tango-planner",
        version=__version__,
        summary="Singularity-aware motion planning on a TANGO C-space map",
        description=f"Serving a `{robot.name}` map ({m.graph.n_regions} regions, "
                    f"{robot.dof} joints: {', '.join(robot.joint_names)}). `POST /plan` answers "
                    "a start/goal query with a densely verified, time-parameterized path.",
        lifespan=lifespan,
        docs_url=None,  # served below with local assets
        redoc_url=None,
    )
    _add_local_docs(app)
    _add_error_handlers(app)
    _add_routes(app, planner, *_models(m))
    add_scene_routes(app, planner)
    app.add_middleware(BodyLimit, max_bytes=max_body_bytes)
    return app


def _models(m: Any) -> tuple[Any, Any, Any]:
    """The request and response models of the map ``m`` (``PlanRequest`` names its joints)."""
    from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, FiniteFloat

    robot = m.robot
    Vector = Annotated[list[FiniteFloat], Field(min_length=1, max_length=MAX_DOF),
                       BeforeValidator(_joint_list)]

    class PlanRequest(BaseModel):
        """One planning query."""

        model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [{
            "start": [float(v) for v in m.regions[0].seed] if m.graph.n_regions else [0.0],
            "goal": [float(v) for v in m.regions[-1].seed] if m.graph.n_regions else [0.0],
            "id": "query-1"}]})
        start: Vector = Field(description=f"start configuration, {robot.dof} joint values in "
                              f"rad ({', '.join(robot.joint_names)})")
        goal: Vector | None = Field(default=None, description="goal configuration (rad); "
                                    "exactly one of goal, goal_pose and goals")
        goal_pose: dict[str, Any] | None = Field(
            default=None, description="goal pose of the TCP frame in the base frame: "
            "{\"position\": [x, y, z] (m), \"orientation\": [qx, qy, qz, qw]}")
        goals: list[Any] | None = Field(default=None, description="a goal set: joint goals "
                                        "and/or pose objects; the path goes to the best one")
        approach: float = Field(default=0.0, ge=0.0, le=1.0, description="last m straight "
                                "along the tool axis into the goal")
        retreat: float = Field(default=0.0, ge=0.0, le=1.0, description="first m straight "
                               "back along the start's tool axis")
        position_tolerance: float = Field(default=1e-3, gt=0.0, le=1.0,
                                          description="pose goals: m")
        orientation_tolerance: float = Field(default=0.5, gt=0.0, le=180.0,
                                             description="pose goals: degrees")
        id: str | int | None = Field(default=None, description="echoed back in the result")
        timing: Literal["jerk", "stop", "blend"] | None = Field(
            default=None, description="time parameterization, as tango plan --timing "
            "(default: the server's, jerk-limited)")
        speed: float | None = Field(default=None, gt=0.0, le=1.0, description=(
            "fraction in (0, 1] of the velocity, acceleration and jerk limits, as tango plan "
            "--speed (default: the server's, 0.5)"))
        scene: dict[str, Any] | None = Field(
            default=None, description="plan in this scene (a tango scene object or a MoveIt "
            "planning scene) instead of the session scene (PUT/PATCH /scene)")

    class PlanResponse(BaseModel):
        """The ``tango plan --json`` object plus ``id`` (main fields; all in docs/json.md)."""

        model_config = ConfigDict(extra="allow")
        id: str | int | None = None
        robot: str
        success: bool
        status: str
        message: str
        waypoints: list[list[float]]
        trajectory: dict[str, Any] | None
        pdf_score: float | None
        path_length: float | None
        cost: float | None
        lower_bound: float | None
        plan_time_s: float
        regions: list[int]
        fallback: str | None
        graph_status: str | None

    class ErrorResponse(BaseModel):
        """An error: what was wrong."""

        detail: Any

    return PlanRequest, PlanResponse, ErrorResponse


def _joint_list(value: Any) -> Any:
    """A list's items checked by the batch's joint-vector validator (numbers only: no booleans,
    no numeric strings); anything else is left to the model's own list check."""
    if not isinstance(value, list) or not value:
        return value
    from tango_planner.io.query_json import joint_vector

    return joint_vector(value, "joint vector").tolist()  # InputError is a ValueError: 422


def _internal_error(exc: Exception) -> Any:
    """A 500 answer: the library's own errors carry a readable message, anything else only its
    type (the traceback goes to the server log, never into the response)."""
    from fastapi.responses import JSONResponse

    _LOG.error("internal error while answering a request", exc_info=exc)
    what = f"{type(exc).__name__}: {exc}" if isinstance(exc, TangoError) else type(exc).__name__
    return JSONResponse(status_code=500, content={
        "detail": f"internal error ({what}); see the server log"})


def _add_error_handlers(app: Any) -> None:
    """422 with the validation errors (type, location, message); 500 for anything else."""
    from fastapi import Request
    from fastapi.exceptions import RequestValidationError
    from fastapi.responses import JSONResponse

    from tango_planner._format import to_jsonable

    @app.exception_handler(RequestValidationError)
    async def _invalid(_request: Request, exc: RequestValidationError) -> Any:
        errors = [{k: v for k, v in e.items() if k in ("type", "loc", "msg")}
                  for e in exc.errors()]
        return JSONResponse(status_code=422, content=to_jsonable({"detail": errors}))

    @app.exception_handler(Exception)
    async def _internal(_request: Request, exc: Exception) -> Any:
        return _internal_error(exc)


def _add_routes(app: Any, planner: Any, PlanRequest: Any, PlanResponse: Any,
                ErrorResponse: Any) -> None:
    """``POST /plan``, ``GET /map`` and ``GET /health``."""
    import numpy as np
    from fastapi import Query
    from fastapi.responses import JSONResponse

    from tango_planner._format import to_jsonable
    from tango_planner.service._timing import with_timing

    @app.post("/plan", response_model=None, summary="Plan a path",
              responses={200: {"model": PlanResponse}, 413: {"model": ErrorResponse},
                         422: {"model": ErrorResponse}})
    def plan(query: PlanRequest,
             trajectory_samples: Annotated[bool, Query(
                 description="include the trajectory's times and positions")] = True) -> Any:
        """A verified path from ``start`` to ``goal``: status 200 whatever the planning status
        (``solved``, ``start_unsafe``, ``no_path``, ...); 422 for invalid configurations."""
        try:
            opts = (None if query.timing is None and query.speed is None
                    else with_timing(planner.options, planner.map, query.timing, query.speed))
            sc = None if query.scene is None else request_scene(planner, query.scene)
            from tango_planner.planning.goals import json_goal
            from tango_planner.planning.ik import IKOptions

            goal = json_goal(query.model_dump())
            extra: dict[str, Any] = {k: v for k, v in (("approach", query.approach),
                                                       ("retreat", query.retreat)) if v}
            if "goal" not in goal:  # pose goals: the IK tolerances
                extra["ik"] = IKOptions(
                    position_tolerance=query.position_tolerance,
                    orientation_tolerance=math.radians(query.orientation_tolerance))
            if sc is not None:
                extra["scene"] = sc
            res = planner.plan(np.asarray(query.start, dtype=np.float64),
                               goal.pop("goal", None), opts, **goal, **extra)
        except (InputError, ConfigError) as exc:
            return JSONResponse(status_code=422, content={"detail": str(exc)})
        except Exception as exc:  # answered here: a re-raised error would drop the connection
            return _internal_error(exc)
        body = {"id": query.id,
                **res.to_json(trajectory_samples=trajectory_samples)}
        return JSONResponse(content=body)

    @app.get("/map", summary="Describe the served map")
    def map_info() -> Any:
        """The ``tango info --json`` object of the map."""
        return JSONResponse(content=to_jsonable(planner.info()))

    @app.get("/health", summary="Liveness and counters")
    def health() -> Any:
        """``status`` ``ok``, the robot, queries answered, uptime."""
        return JSONResponse(content=to_jsonable(planner.health()))


#: Where the Swagger UI assets are mounted.
DOCS_STATIC = "/static/swagger-ui"


def _add_local_docs(app: Any) -> None:
    """``GET /docs`` (and its OAuth2 redirect page) with the Swagger UI assets served from the
    pinned ``swagger-ui-bundle-v2`` package under :data:`DOCS_STATIC`.

    Raises
    ------
    DependencyMissingError
        The package is not installed.
    """
    from fastapi.openapi.docs import get_swagger_ui_html, get_swagger_ui_oauth2_redirect_html
    from fastapi.staticfiles import StaticFiles

    try:
        from swagger_ui_bundle import swagger_ui_path
    except ImportError as exc:  # pragma: no cover - pinned dependency
        from tango_planner.errors import DependencyMissingError

        raise DependencyMissingError(f"the service's /docs needs swagger-ui-bundle-v2: "
                                     f"{exc}") from None
    app.mount(DOCS_STATIC, StaticFiles(directory=str(swagger_ui_path)), name="swagger-ui")
    redirect = "/docs/oauth2-redirect"

    @app.get("/docs", include_in_schema=False)
    def docs() -> Any:
        return get_swagger_ui_html(
            openapi_url=app.openapi_url, title=f"{app.title} - API docs",
            oauth2_redirect_url=redirect,
            swagger_js_url=f"{DOCS_STATIC}/swagger-ui-bundle.js",
            swagger_css_url=f"{DOCS_STATIC}/swagger-ui.css",
            swagger_favicon_url=f"{DOCS_STATIC}/favicon-32x32.png")

    @app.get(redirect, include_in_schema=False)
    def docs_redirect() -> Any:
        return get_swagger_ui_oauth2_redirect_html()


def is_loopback(host: str) -> bool:
    """Whether ``host`` is a loopback address (``localhost`` counts)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _limit_malloc_arenas(n: int = 2) -> bool:
    """Cap glibc's malloc arenas (``M_ARENA_MAX``) unless ``MALLOC_ARENA_MAX`` is set.

    glibc gives each thread that allocates its own arena; with the threadpool's many threads the
    server's RSS then keeps climbing for a while (measured on panda4, 8 clients × 1000
    queries: 271 → 638 MiB by default, 271 → 502 MiB and flat from the first quarter on with
    2 arenas). Returns whether the cap was set (False off glibc).
    """
    import ctypes
    import ctypes.util
    import os

    if "MALLOC_ARENA_MAX" in os.environ:
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        return bool(libc.mallopt(-8, int(n)))  # M_ARENA_MAX = -8
    except (OSError, AttributeError):
        return False


def serve(planner: Any, host: str = "127.0.0.1", port: int = 8000, *,
          max_body_bytes: int = DEFAULT_MAX_BODY_BYTES, max_threads: int | None = None,
          log_level: str = "warning", access_log: bool = False) -> int:
    """Serve ``planner`` over HTTP until SIGINT/SIGTERM; returns 0 after a clean shutdown.

    The socket is bound before the server starts, so ``port=0`` picks a free port; the address
    is printed as one line on stderr (``tango serve: listening on http://HOST:PORT``).

    Raises
    ------
    InputError
        The address cannot be bound (in use, not a local address, bad port).
    """
    import uvicorn

    _limit_malloc_arenas()
    if not 0 <= int(port) <= 65535:
        raise InputError(f"port must be in 0..65535, got {port}")
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, int(port)))
    except (OSError, OverflowError) as exc:
        sock.close()
        raise InputError(f"cannot listen on {host}:{port}: {exc}") from None
    sock.listen(2048)
    bound = sock.getsockname()[1]
    app = create_app(planner, max_body_bytes=max_body_bytes, max_threads=max_threads)
    config = uvicorn.Config(app, log_level=log_level, access_log=access_log,
                            timeout_graceful_shutdown=10)
    shown = f"[{host}]" if family == socket.AF_INET6 else host
    banner = (f"tango serve: listening on http://{shown}:{bound} ({planner.map.robot.name}, "
              f"{planner.map.graph.n_regions} regions; Ctrl-C stops)\n")

    class _Server(uvicorn.Server):
        async def startup(self, sockets: Any = None) -> None:
            await super().startup(sockets=sockets)
            if self.started:  # signal handlers are installed by now
                sys.stderr.write(banner)
                if not is_loopback(host):
                    sys.stderr.write("tango serve: warning: not a loopback address; the API "
                                     "has no authentication\n")
                sys.stderr.flush()

        def handle_exit(self, sig: int, frame: Any) -> None:
            super().handle_exit(sig, frame)
            # shut down gracefully and return (uvicorn would re-raise the signal afterwards,
            # turning a requested stop into exit code 130 / a kill by SIGTERM)
            captured = getattr(self, "_captured_signals", None)
            if isinstance(captured, list):
                captured.clear()

    server = _Server(config)
    try:
        server.run(sockets=[sock])
    finally:
        sock.close()
    sys.stderr.write("tango serve: stopped\n")
    return 0
