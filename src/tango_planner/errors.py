"""Exception and warning hierarchy of tango-planner.

Every error raised on purpose by the library derives from :class:`TangoError`, so a caller can
catch the package's errors without catching programming mistakes. The command line maps them to
exit code 2 with one readable line on stderr.

Messages say what was expected, what came, and a hint.
"""

from __future__ import annotations

__all__ = [
    "ConfigError",
    "ConvergenceWarning",
    "DependencyMissingError",
    "ExecutorError",
    "InputError",
    "MapFormatError",
    "SolverError",
    "TangoError",
]


class TangoError(Exception):
    """Root of all errors raised deliberately by tango-planner."""


class ConfigError(TangoError, ValueError):
    """An option or parameter is invalid (wrong range, inconsistent combination)."""


class InputError(TangoError, ValueError):
    """A user-supplied value (configuration, array) has the wrong shape, is not finite, or is
    outside the robot's joint limits."""


class DependencyMissingError(TangoError, ImportError):
    """An optional dependency needed for the requested feature is not installed."""


class ExecutorError(TangoError, RuntimeError):
    """A worker process or the cluster running a parallel stage was lost; nothing was written."""


class SolverError(TangoError, RuntimeError):
    """A numerical solver failed in a way the caller cannot fix by changing input."""


class MapFormatError(TangoError, ValueError):
    """A C-space map file is truncated, corrupted, of an unknown version, or not a map at all."""


class ConvergenceWarning(UserWarning):
    """An iterative algorithm stopped on its budget before reaching its tolerance."""
