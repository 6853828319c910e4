"""Verdicts of the full map check, remembered across processes by the map's content digest.

:func:`~tango_planner.mapping.load_map` checks a map's integrity on every load (milliseconds)
and re-derives its density (:func:`~tango_planner.mapping.validate.check_derived`, 0.5–2 CPU s)
only for content it has not verified before. This module is that memory: one small JSON file per
verified content, named by the content digest (the manifest's checked ``manifest_sha256``,
which covers the SHA-256 of every array and all metadata;
:class:`~tango_planner.io.mapfile.ArchiveContent`).

Where: ``$TANGO_VERIFIED_CACHE`` if set (an empty value or ``off`` disables the memory: every load
re-derives), else ``$XDG_CACHE_HOME/tango-planner/verified``, else
``~/.cache/tango-planner/verified``.

Trust (docs/map-file.md, "What a loader trusts"):

* a verdict is only ever written after the full check passed on exactly that content; an edited
  file has another digest (unless SHA-256 is broken), so it is checked in full before it is used;
* a verdict records :data:`~tango_planner.mapping.validate.CHECKS_VERSION`; verdicts of other
  checks are not reused;
* the directory and its files must belong to the current user and be writable by nobody else
  (as ``ssh`` requires of ``~/.ssh``); otherwise the memory is ignored (never read, never
  written), so another local user cannot plant verdicts;
* the memory is bounded (:data:`MAX_ENTRIES` files, least recently used out first) and written
  atomically (:mod:`tango_planner.io.atomic`); any failure to read or write it only costs the
  full check, never a wrong answer.
"""

from __future__ import annotations

import json
import os
import re
import stat
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from tango_planner.io.atomic import write_bytes
from tango_planner.mapping.validate import CHECKS_VERSION

__all__ = ["ENV_VAR", "MAX_ENTRIES", "cache_dir", "is_verified", "record_verified"]

#: Environment variable naming the verdict directory (empty or ``off``: no memory).
ENV_VAR = "TANGO_VERIFIED_CACHE"
#: Values of :data:`ENV_VAR` that switch the memory off.
OFF_VALUES = frozenset({"", "0", "off", "no", "none", "false"})
#: Most verdict files kept (each ~300 bytes); the least recently used are removed beyond it.
MAX_ENTRIES = 256
#: Largest verdict file read (bytes); a real one has ~300.
MAX_VERDICT_BYTES = 4096
_FORMAT = "tango-map-verdict"
_VERSION = 1
_DIGEST_RE = re.compile(r"[0-9a-f]{64}")


def cache_dir() -> Path | None:
    """The verdict directory, or ``None`` when :data:`ENV_VAR` switches the memory off."""
    env = os.environ.get(ENV_VAR)
    if env is not None:
        return None if env.strip().lower() in OFF_VALUES else Path(env).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "tango-planner" / "verified"


def _private(st: os.stat_result) -> bool:
    """Owned by this user and writable by nobody else."""
    uid = os.getuid() if hasattr(os, "getuid") else st.st_uid
    return st.st_uid == uid and not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


def _trusted_dir(directory: Path) -> bool:
    try:
        st = os.stat(directory)
    except OSError:
        return False
    return stat.S_ISDIR(st.st_mode) and _private(st)


def _entry(directory: Path, digest: str) -> Path:
    if not _DIGEST_RE.fullmatch(digest):
        raise ValueError(f"content digest must be 64 lowercase hex digits, got {digest[:80]!r}")
    return directory / f"{digest}.json"


def is_verified(digest: str, *, directory: Path | None = None) -> bool:
    """Whether the content with this digest passed the full check of this
    :data:`~tango_planner.mapping.validate.CHECKS_VERSION` (and the memory is trusted).

    Parameters
    ----------
    digest : str
        Content digest (64 lowercase hex digits).
    directory : Path, optional
        Verdict directory (default :func:`cache_dir`).

    Returns
    -------
    bool
        False when the memory is off, untrusted, unreadable or holds no such verdict.

    Raises
    ------
    ValueError
        ``digest`` is not 64 lowercase hex digits.
    """
    directory = cache_dir() if directory is None else directory
    if directory is None:
        return False
    path = _entry(directory, digest)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
    except OSError:
        return False
    try:
        st = os.fstat(fd)
        if not (stat.S_ISREG(st.st_mode) and _private(st) and st.st_size <= MAX_VERDICT_BYTES
                and _trusted_dir(directory)):
            return False
        raw = os.read(fd, MAX_VERDICT_BYTES + 1)
    except OSError:
        return False
    finally:
        os.close(fd)
    try:
        doc = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        return False
    ok = (isinstance(doc, dict) and doc.get("format") == _FORMAT
          and doc.get("version") == _VERSION and doc.get("content_sha256") == digest
          and doc.get("checks") == CHECKS_VERSION and doc.get("verdict") == "ok")
    if ok:
        try:  # least recently *used* goes first when the memory is pruned
            os.utime(path)
        except OSError:
            pass
    return ok


def record_verified(digest: str, details: Mapping[str, Any] | None = None, *,
                    directory: Path | None = None) -> Path | None:
    """Remember that the content with this digest passed the full check (atomic write).

    Call it only after :func:`~tango_planner.mapping.validate.check_map` passed on exactly
    this content.

    Parameters
    ----------
    digest : str
        Content digest (64 lowercase hex digits).
    details : mapping, optional
        JSON values stored beside the verdict for people reading the file (robot, CPU seconds
        of the check, ...); never read back as part of the verdict.
    directory : Path, optional
        Verdict directory (default :func:`cache_dir`; created with mode 0700).

    Returns
    -------
    Path or None
        The verdict file, or ``None`` when the memory is off, untrusted or not writable (the
        verdict is then simply not remembered).

    Raises
    ------
    ValueError
        ``digest`` is not 64 lowercase hex digits.
    """
    directory = cache_dir() if directory is None else directory
    if directory is None:
        return None
    path = _entry(directory, digest)
    doc = {**dict(details or {}), "format": _FORMAT, "version": _VERSION,
           "content_sha256": digest, "checks": CHECKS_VERSION, "verdict": "ok",
           "checked_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    try:
        directory.mkdir(mode=0o700, parents=True, exist_ok=True)
        if not _trusted_dir(directory):
            return None
        write_bytes(path, (json.dumps(doc, sort_keys=True, allow_nan=False) + "\n").encode(),
                    mode=0o600)
        _prune(directory, keep=path)
    except (OSError, TypeError, ValueError):
        return None
    return path


def _prune(directory: Path, keep: Path) -> None:
    """Remove the least recently used verdicts beyond :data:`MAX_ENTRIES`."""
    entries = []
    with os.scandir(directory) as it:
        for e in it:
            if e.is_file(follow_symlinks=False) and e.name.endswith(".json") \
                    and _DIGEST_RE.fullmatch(e.name[:-5]):
                entries.append((e.stat(follow_symlinks=False).st_mtime, e.path))
    if len(entries) <= MAX_ENTRIES:
        return
    entries.sort()
    for _, p in entries[: len(entries) - MAX_ENTRIES]:
        if p != str(keep):
            try:
                os.unlink(p)
            except OSError:
                pass
