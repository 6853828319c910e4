"""Loading a map file: read the archive, rebuild the map, check it against its robot.

:func:`load_map` is the one entry point for map files from disk or from anyone else: the archive
is read with bounded memory and every checksum verified
(:func:`~tango_planner.io.mapfile.read_archive_content`), the map is rebuilt from the payload
(:func:`~tango_planner.mapping.cspace_map.map_from_payload`, which checks the invariants of
construction and the robot files' fingerprints), its integrity is checked
(:func:`~tango_planner.mapping.validate.check_integrity`, milliseconds) and, unless this very
content passed before (:mod:`tango_planner.mapping.verified`), its density is re-derived
(:func:`~tango_planner.mapping.validate.check_derived`, 0.5–2 CPU s). :func:`check_map_file`
(``tango check``) always runs the full check and says what it found. This module lives apart
from both the format and the checks so that neither imports the other.
"""

from __future__ import annotations

import hashlib
import os
import time
from dataclasses import dataclass
from typing import Literal

from tango_planner.errors import ConfigError, MapFormatError, TangoError
from tango_planner.io.mapfile import read_archive_content
from tango_planner.mapping.cspace_map import CSpaceMap, map_from_payload
from tango_planner.mapping.validate import RecomputeCache, check_derived, check_integrity

__all__ = ["MapCheck", "check_map_file", "file_sha256", "load_map", "load_map_checked"]

#: How :func:`load_map` verifies: ``"auto"`` re-derives only content not verified before,
#: ``"full"`` always re-derives.
VERIFY_MODES = ("auto", "full")


@dataclass(frozen=True)
class MapCheck:
    """What loading a map file checked, and what it cost.

    Attributes
    ----------
    path : str
        The file as given.
    map : CSpaceMap
        The loaded map.
    content_sha256 : str
        Digest of the content (every array's SHA-256 and the metadata), 64 hex digits.
    derived : {"checked", "remembered"}
        Whether the density was re-derived now or this content had passed before.
    read_cpu_s, integrity_cpu_s, derived_cpu_s : float
        Process CPU seconds of reading and rebuilding (robot model included), of the integrity
        checks and of the re-derivation (0 when remembered).
    verdict_file : str or None
        Where the verdict is remembered (``None``: the memory is off or not writable).
    """

    path: str
    map: CSpaceMap
    content_sha256: str
    derived: Literal["checked", "remembered"]
    read_cpu_s: float
    integrity_cpu_s: float
    derived_cpu_s: float
    verdict_file: str | None


def load_map_checked(path: str | os.PathLike[str], *, cache: RecomputeCache | None = None,
                     verify: Literal["auto", "full"] = "auto", record: bool = True) -> MapCheck:
    """:func:`load_map`, returning what was checked and what it cost.

    Parameters
    ----------
    path : path-like
    cache : RecomputeCache, optional
        As for :func:`load_map`.
    verify : {"auto", "full"}
        As for :func:`load_map`.
    record : bool
        Remember the verdict when the re-derivation ran and passed.

    Returns
    -------
    MapCheck

    Raises
    ------
    MapFormatError
        As :func:`load_map`.
    ConfigError
        An unknown ``verify``.
    """
    from tango_planner.mapping import verified

    if verify not in VERIFY_MODES:
        raise ConfigError(f"verify must be one of {', '.join(VERIFY_MODES)}, got {verify!r}")
    t0 = time.process_time()
    content = read_archive_content(path)
    where = os.fspath(path)
    try:
        m = map_from_payload(content.meta, content.arrays)
        t1 = time.process_time()
        check_integrity(m)
        t2 = time.process_time()
        digest = content.content_sha256
        verdict = None
        if verify == "auto" and verified.is_verified(digest):
            derived: Literal["checked", "remembered"] = "remembered"
            t3 = t2
        else:
            check_derived(m, cache=cache)
            derived = "checked"
            t3 = time.process_time()
            if record:
                verdict = verified.record_verified(digest, {
                    "robot": m.robot.name, "n_regions": m.graph.n_regions,
                    "check_cpu_s": round(t3 - t1, 3)})
    except MapFormatError as exc:
        raise MapFormatError(f"{where!r}: {exc}") from None
    except Exception as exc:  # untrusted content: any failure is a bad map, never a traceback
        what = f"{type(exc).__name__}: {exc}" if isinstance(exc, TangoError) else repr(exc)
        msg = " ".join(f"{where!r}: inconsistent map content ({what})".split())
        raise MapFormatError(msg[:400]) from None
    return MapCheck(path=where, map=m, content_sha256=digest, derived=derived,
                    read_cpu_s=t1 - t0, integrity_cpu_s=t2 - t1, derived_cpu_s=t3 - t2,
                    verdict_file=None if verdict is None else str(verdict))


def load_map(path: str | os.PathLike[str], *, cache: RecomputeCache | None = None,
             verify: Literal["auto", "full"] = "auto") -> CSpaceMap:
    """Read a map written by :func:`save_map` (format version 3, or 2: see docs/map-file.md).

    Every load verifies every checksum and the map's integrity (shapes, values, ranges, region
    geometry, certificates, options: :func:`~tango_planner.mapping.validate.check_integrity`);
    the density is re-derived (:func:`~tango_planner.mapping.validate.check_derived`) unless
    this content passed that check before (:mod:`tango_planner.mapping.verified`; a passing
    check is remembered).

    Parameters
    ----------
    path : path-like
    cache : RecomputeCache, optional
        Memo of the recomputed σ auto and quantile τ for the re-derivation (default: the
        module's bounded :data:`~tango_planner.mapping.validate.RECOMPUTED`).
    verify : {"auto", "full"}
        ``"full"``: re-derive even content verified before.

    Raises
    ------
    MapFormatError
        Truncated, corrupted, wrong version (a version-1 file must be rebuilt with
        ``tango build``), or inconsistent content (values out of range, shapes that do not
        match the robot, a density that does not re-derive, see
        :mod:`~tango_planner.mapping.validate`), or a robot whose URDF/SRDF/mesh files changed
        since the build.
    ConfigError
        An unknown ``verify``.
    """
    return load_map_checked(path, cache=cache, verify=verify).map


def check_map_file(path: str | os.PathLike[str], *, cache: RecomputeCache | None = None,
                   record: bool = True) -> MapCheck:
    """The full check of a map file (``tango check``): read, integrity, re-derivation.

    Parameters
    ----------
    path : path-like
    cache : RecomputeCache, optional
        As for :func:`load_map`.
    record : bool
        Remember the verdict when the check passes (so later loads of this content skip the
        re-derivation).

    Returns
    -------
    MapCheck
        The map, its content digest and the CPU seconds of each level.

    Raises
    ------
    MapFormatError
        As :func:`load_map`.
    """
    return load_map_checked(path, cache=cache, verify="full", record=record)


def file_sha256(path: str | os.PathLike[str]) -> str:
    """SHA-256 (hex) of the file's bytes, as ``sha256sum`` and ``tango build`` print it."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()
