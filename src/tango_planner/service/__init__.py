"""The planning service: an HTTP JSON API over a :class:`~tango_planner.planning.Planner`.

* :func:`~tango_planner.service.app.create_app` — the FastAPI application (``POST /plan``,
  ``GET /map``, ``GET /health``, OpenAPI docs at ``/docs``);
* :func:`~tango_planner.service.app.serve` — run it with uvicorn until SIGINT/SIGTERM
  (``tango serve MAP``).

FastAPI and uvicorn are imported when these are called, not when this package is imported.
"""

from tango_planner.service.app import DEFAULT_MAX_BODY_BYTES, create_app, is_loopback, serve

__all__ = ["DEFAULT_MAX_BODY_BYTES", "create_app", "is_loopback", "serve"]
