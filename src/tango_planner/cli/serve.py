"""``tango serve MAP [--host 127.0.0.1] [--port N]``: the planning service over HTTP."""

from __future__ import annotations

import argparse
from typing import Any


def register(sub: Any) -> None:
    p = sub.add_parser("serve", help="serve a map over HTTP (POST /plan, GET /map, GET /health)")
    p.add_argument("map", help="map file written by 'tango build'")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=int, default=8000,
                   help="TCP port (default 8000; 0 = any free port, printed on stderr)")
    p.add_argument("--threads", type=int, default=None,
                   help="threads answering queries concurrently (default: the framework's 40)")
    p.add_argument("--max-body", type=int, default=64 * 1024, metavar="BYTES",
                   help="largest request body accepted (default 65536; larger gets 413)")
    p.add_argument("--no-fallback", action="store_true",
                   help="answer from the region graph only (no RRT-Connect fallback)")
    p.add_argument("--log-level", choices=["critical", "error", "warning", "info", "debug"],
                   default="warning", help="server log level (default warning)")
    p.add_argument("--access-log", action="store_true", help="log every request on stdout")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from tango_planner.errors import InputError
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.session import Planner
    from tango_planner.service.app import serve

    if args.threads is not None and args.threads < 1:
        raise InputError(f"--threads must be >= 1, got {args.threads}")
    if args.max_body < 1:
        raise InputError(f"--max-body must be >= 1, got {args.max_body}")
    if not 0 <= args.port <= 65535:
        raise InputError(f"--port must be in 0..65535, got {args.port}")
    planner = Planner.from_file(args.map, fallback=FallbackOptions(enabled=not args.no_fallback))
    planner.warm_query()  # first-call solver costs before the first request
    return serve(planner, args.host, args.port, max_body_bytes=args.max_body,
                 max_threads=args.threads, log_level=args.log_level,
                 access_log=args.access_log)
