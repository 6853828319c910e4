"""Loading a map file: read the archive, rebuild the map, check it against its robot.

:func:`load_map` is the one entry point for map files from disk or from anyone else: the archive
is read with bounded memory (:func:`~tango_planner.io.mapfile.read_archive`), the map is rebuilt
from the payload (:func:`~tango_planner.mapping.cspace_map.map_from_payload`, which checks the
invariants of construction), and then cross-checked against the robot and the density it
records (:func:`~tango_planner.mapping.validate.check_map`). It lives apart from both so that
neither imports the other.
"""

from __future__ import annotations

import os

from tango_planner.errors import MapFormatError, TangoError
from tango_planner.io.mapfile import read_archive
from tango_planner.mapping.cspace_map import CSpaceMap, map_from_payload
from tango_planner.mapping.validate import RecomputeCache, check_map

__all__ = ["load_map"]


def load_map(path: str | os.PathLike[str], *, cache: RecomputeCache | None = None) -> CSpaceMap:
    """Read a map written by :func:`save_map` (format version 3, or 2: see docs/map-file.md).

    Parameters
    ----------
    path : path-like
    cache : RecomputeCache, optional
        Memo of the recomputed σ auto and quantile τ for :func:`check_map` (default: the
        module's bounded :data:`~tango_planner.mapping.validate.RECOMPUTED`).

    Raises
    ------
    MapFormatError
        Truncated, corrupted, wrong version (a version-1 file must be rebuilt with
        ``tango build``), or inconsistent content (values out of range, shapes that do not
        match the robot, see :func:`~tango_planner.mapping.validate.check_map`), or a robot
        whose URDF/SRDF/mesh files changed since the build.
    """
    meta, arrays = read_archive(path)
    try:
        m = map_from_payload(meta, arrays)
        check_map(m, cache=cache)
        return m
    except MapFormatError as exc:
        raise MapFormatError(f"{os.fspath(path)!r}: {exc}") from None
    except Exception as exc:  # untrusted content: any failure is a bad map, never a traceback
        what = f"{type(exc).__name__}: {exc}" if isinstance(exc, TangoError) else repr(exc)
        msg = " ".join(f"{os.fspath(path)!r}: inconsistent map content ({what})".split())
        raise MapFormatError(msg[:400]) from None
