"""The ``tango`` command line.

Each sub-command lives in its own module of this package and exposes ``register(subparsers)``;
handlers return an exit code. Exit codes: 0 success, 1 no path found (result still printed),
2 bad input or arguments (one readable line on stderr, no traceback).
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
import threading
from collections.abc import Sequence
from types import FrameType
from typing import Any

from tango_planner.errors import TangoError

__all__ = ["build_parser", "main"]

#: Sub-command modules, in the order ``tango --help`` lists them.
COMMANDS = ("robots", "density", "build", "check", "info", "plan", "serve", "demo", "bench")
#: The one-line help of each sub-command, as its module registers it: ``tango --help`` lists
#: these without importing any sub-command (tests/test_cli_help.py checks that they match).
SUMMARIES = {
    "robots": "list the built-in robots (dof, limits, locked joints, TCP)",
    "density": "print ξ or w and p = exp(−γ C) for one configuration",
    "build": "build a C-space map (TT, samples, obstacles, regions, graph)",
    "check": "check a map file in full (integrity, re-derived density); exit 1 if it is refused",
    "info": "describe a map file",
    "plan": "plan a verified, time-parameterized path on a map",
    "serve": "serve a map over HTTP (POST /plan, GET /map, GET /health)",
    "demo": "run the whole pipeline on planar3 and write an HTML report",
    "bench": "run a benchmark and print its table",
}


class _VersionAction(argparse.Action):
    """``--version``: print the installed version and exit (read only when asked for)."""

    def __init__(self, option_strings: Sequence[str], dest: str = argparse.SUPPRESS,
                 default: str = argparse.SUPPRESS, help: str | None = None) -> None:
        super().__init__(option_strings=option_strings, dest=dest, default=default, nargs=0,
                         help=help or "show program's version number and exit")

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: Any, option_string: str | None = None) -> None:
        from tango_planner import __version__

        sys.stdout.write(f"tango-planner {__version__}\n")
        parser.exit()


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        # argparse prints usage + message and exits 2; keep it to one readable line.
        sys.stderr.write(f"tango: error: {message} (see 'tango --help')\n")
        raise SystemExit(2)


def build_parser(only: str | None = None, *, summaries: bool = False
                 ) -> argparse.ArgumentParser:
    """The argument parser with every available sub-command registered (or just ``only``).

    ``main`` registers only the sub-command it runs: each ``register`` imports its module's
    option types (``build`` the build options and the tensor-train code, ``bench`` every
    benchmark module), which a ``tango plan`` would otherwise pay for on every call. With
    ``summaries``, the sub-commands are listed by their :data:`SUMMARIES` only (no module
    imported, no options): what ``tango --help`` prints.
    """
    parser = _Parser(
        prog="tango",
        description="TANGO: singularity-aware motion planning with tensor trains and graphs of "
        "convex sets.",
    )
    parser.add_argument("--version", action=_VersionAction)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    if summaries:
        for name in COMMANDS:
            sub.add_parser(name, help=SUMMARIES[name])
        return parser
    for name in COMMANDS if only is None else (only,):
        try:
            module = importlib.import_module(f"tango_planner.cli.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"tango_planner.cli.{name}":
                continue  # stage not built yet
            raise
        module.register(sub)
    return parser


#: Options whose value is a joint vector that may start with a minus sign ("-1.5,0.2").
VECTOR_OPTIONS = ("--start", "--goal", "--q")


def _join_vector_values(argv: Sequence[str]) -> list[str]:
    """Turn ``--goal -1.5,0.2`` into ``--goal=-1.5,0.2`` so argparse does not read an option."""
    out: list[str] = []
    it = iter(argv)
    for tok in it:
        if tok in VECTOR_OPTIONS:
            nxt = next(it, None)
            out.append(tok if nxt is None else f"{tok}={nxt}")
        else:
            out.append(tok)
    return out


class Terminated(BaseException):
    """Raised in the main thread on SIGTERM, so cleanup (worker pools, temporary files) runs."""


#: The signal received while the current command ran (a C extension may turn the exception it
#: raised into another one, e.g. ``ImportError: initialization failed`` during an import).
_RECEIVED: list[int] = []


def _on_sigterm(signum: int, frame: FrameType | None) -> None:
    _RECEIVED.append(signum)
    raise Terminated


def _on_sigint(signum: int, frame: FrameType | None) -> None:
    _RECEIVED.append(signum)
    raise KeyboardInterrupt


def _quiet_signals() -> None:
    """Ignore further Ctrl-C / SIGTERM while the exit message is written (no second traceback)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``tango``; returns the exit code.

    SIGTERM is turned into an exception while a command runs (and Ctrl-C is Python's
    ``KeyboardInterrupt``), so worker pools are stopped and temporary files removed; the command
    then ends with one line on stderr ("tango: interrupted", exit 130, or "tango: terminated",
    exit 143).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    # `tango COMMAND ...`: register that sub-command only; without a command (`tango --help`,
    # `tango --version`, a mistyped command) the sub-commands are listed, not imported
    command = argv[0] if argv and argv[0] in COMMANDS else None
    parser = build_parser(command, summaries=command is None)
    args = parser.parse_args(_join_vector_values(argv))
    if getattr(args, "handler", None) is None:
        parser.print_help()
        return 2
    in_main = threading.current_thread() is threading.main_thread()
    _RECEIVED.clear()
    old_term = signal.signal(signal.SIGTERM, _on_sigterm) if in_main else None
    old_int = signal.getsignal(signal.SIGINT) if in_main else None
    if in_main and old_int is signal.default_int_handler:  # not when SIGINT is ignored
        signal.signal(signal.SIGINT, _on_sigint)
    try:
        code = int(args.handler(args))
    except TangoError as exc:
        sys.stderr.write(f"tango: {type(exc).__name__}: {exc}\n")
        return 2
    except KeyboardInterrupt:
        _quiet_signals()
        sys.stderr.write("tango: interrupted\n")
        return 130
    except Terminated:
        _quiet_signals()
        sys.stderr.write("tango: terminated\n")
        return 143
    except MemoryError:
        sys.stderr.write("tango: out of memory: the options ask for more than this machine has "
                         "(reduce the sizes or counts given)\n")
        return 2
    except BrokenPipeError:  # e.g. `tango info MAP | head`
        sys.stderr.close()
        return 0
    except Exception:
        # Ctrl-C / SIGTERM inside a C extension can surface as another exception
        if not _RECEIVED:
            raise
        _quiet_signals()
        if _RECEIVED[0] == signal.SIGTERM:
            sys.stderr.write("tango: terminated\n")
            return 143
        sys.stderr.write("tango: interrupted\n")
        return 130
    finally:
        if in_main:
            signal.signal(signal.SIGTERM, old_term if old_term is not None else signal.SIG_DFL)
            signal.signal(signal.SIGINT, old_int if old_int is not None else
                          signal.default_int_handler)
    return code


def entry() -> None:
    """Console-script entry point: :func:`main`, then exit.

    Exit with ``os._exit`` after flushing when OMPL was used (its nanobind bindings otherwise
    print harmless "leaked instances" warnings at interpreter shutdown) and when a worker pool's
    management thread is still alive after the pool was torn down (a killed worker, Ctrl-C):
    the interpreter's exit hook joins such threads without a bound, and a worker pool that was
    stopped abnormally must not keep the command from ending.
    """
    import os

    code = main()
    if "ompl" in sys.modules or _pool_threads_alive():
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    raise SystemExit(code)


def _pool_threads_alive() -> bool:
    """Whether a ``ProcessPoolExecutor`` management thread is still running."""
    proc = sys.modules.get("concurrent.futures.process")
    threads = getattr(proc, "_threads_wakeups", None) or {}
    return any(t.is_alive() for t in list(threads))


if __name__ == "__main__":  # pragma: no cover
    entry()
