"""Atomic file output: write a temporary file next to the target, fsync, rename over the target.

Rules (shared by the map file, trajectories, figures and reports):

* the temporary file is ``.<name>.<pid>.<random>.tmp`` in the directory of the *real* target, so
  the final :func:`os.replace` never crosses a file system;
* a symlink output is followed (like GNU ``cp`` and ``sed --follow-symlinks``): its target is
  replaced atomically and the link is kept; a dangling symlink is refused by the CLI's path
  check (``cp``: "not writing through dangling symlink");
* the temporary file is removed on every exit path that runs Python (errors, Ctrl-C and, in the
  CLI, SIGTERM); one left by a process that was SIGKILLed is found by :func:`stale_temp_files`
  and removed by :func:`clean_stale_temp_files` once its writer is gone.
"""

from __future__ import annotations

import os
import re
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

__all__ = ["atomic_output", "clean_stale_temp_files", "real_target", "save_figure",
           "stale_temp_files", "write_bytes", "write_text"]

#: A temporary file of a live writer is never older than this (s); older ones of dead writers
#: are removed, older ones in the pre-PID naming (``.<name>.<random>.tmp``) are reported.
STALE_AFTER_S = 60.0


def real_target(path: str | os.PathLike[str]) -> Path:
    """The file a write to ``path`` replaces (symlinks followed, made absolute)."""
    return Path(os.path.realpath(os.fspath(path)))


@contextmanager
def atomic_output(path: str | os.PathLike[str], mode: int = 0o644) -> Iterator[IO[bytes]]:
    """Open a temporary binary file that replaces ``path`` atomically when the block succeeds.

    Parameters
    ----------
    path : path-like
        Target (its directory must exist); a symlink is followed and its target replaced.
    mode : int
        Permission bits of the final file (``mkstemp`` creates 0600).

    Yields
    ------
    file object
        Opened for binary writing; flushed and fsynced before the rename.

    Raises
    ------
    OSError
        The directory does not exist or is not writable.
    """
    target = real_target(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.{os.getpid()}.", suffix=".tmp",
                               dir=str(target.parent))
    try:
        with os.fdopen(fd, "wb") as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def write_bytes(path: str | os.PathLike[str], data: bytes, mode: int = 0o644) -> Path:
    """Write ``data`` to ``path`` atomically (:func:`atomic_output`); the one byte writer.

    Parameters
    ----------
    path : path-like
        Target (its directory must exist); a symlink is followed.
    data : bytes
    mode : int
        Permission bits of the final file (default 0644: outputs are meant to be shared).

    Returns
    -------
    Path
        ``path`` as given.

    Raises
    ------
    OSError
        The directory does not exist or is not writable (no partial file is left).
    """
    with atomic_output(path, mode=mode) as fh:
        fh.write(data)
    return Path(path)


def write_text(path: str | os.PathLike[str], text: str, mode: int = 0o644) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically; see :func:`write_bytes`.

    Raises
    ------
    OSError
        The directory does not exist or is not writable (no partial file is left).
    """
    return write_bytes(path, text.encode("utf-8"), mode=mode)


def save_figure(fig: Any, path: str | os.PathLike[str], **savefig_kw: Any) -> Path:
    """Write a matplotlib figure to ``path`` atomically (it stays open; the caller closes it).

    The format comes from the file's suffix (PNG without one); ``savefig_kw`` go to
    ``Figure.savefig`` (``dpi``, ``bbox_inches``, ...).

    Raises
    ------
    OSError
        The directory does not exist or is not writable (no partial file is left).
    ValueError
        A suffix matplotlib cannot write.
    """
    fmt = os.path.splitext(os.fspath(path))[1][1:].lower() or "png"
    with atomic_output(path) as fh:
        fig.savefig(fh, format=fmt, **savefig_kw)
    return Path(path)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's live process
        return True
    return True


def stale_temp_files(path: str | os.PathLike[str]) -> list[Path]:
    """Temporary files of earlier writes to ``path`` whose writer is gone.

    A file ``.<name>.<pid>.<random>.tmp`` is stale when process ``pid`` does not exist and the
    file is older than :data:`STALE_AFTER_S`; a file of the older naming
    ``.<name>.<random>.tmp`` (no PID) is stale when older than :data:`STALE_AFTER_S`.

    Parameters
    ----------
    path : path-like
        The output path (a symlink is followed).

    Returns
    -------
    list of Path
        Sorted.
    """
    target = real_target(path)
    out: list[Path] = []
    try:
        candidates = list(target.parent.glob(f".{glob_escape(target.name)}.*.tmp"))
    except OSError:
        return out
    now = time.time()
    with_pid = re.compile(rf"^\.{re.escape(target.name)}\.(\d+)\.[a-z0-9_]+\.tmp$")
    old_style = re.compile(rf"^\.{re.escape(target.name)}\.[a-z0-9_]{{8}}\.tmp$")
    for c in sorted(candidates):
        try:
            st = c.lstat()
        except OSError:
            continue
        if not c.is_file() or c.is_symlink() or now - st.st_mtime < STALE_AFTER_S:
            continue
        m = with_pid.match(c.name)
        if m is not None:
            if not _alive(int(m.group(1))):
                out.append(c)
        elif old_style.match(c.name):
            out.append(c)
    return out


def clean_stale_temp_files(path: str | os.PathLike[str]) -> tuple[list[Path], list[Path]]:
    """Remove the stale temporary files of ``path`` (see :func:`stale_temp_files`).

    Returns
    -------
    removed : list of Path
    failed : list of Path
        Stale files that could not be removed (e.g. no permission); report them.
    """
    removed: list[Path] = []
    failed: list[Path] = []
    for c in stale_temp_files(path):
        try:
            c.unlink()
            removed.append(c)
        except FileNotFoundError:
            continue
        except OSError:
            failed.append(c)
    return removed, failed


def glob_escape(name: str) -> str:
    """``name`` with glob metacharacters escaped."""
    return re.sub(r"([*?\[])", r"[\1]", name)
