"""Helpers shared by the sub-commands: parsing joint vectors, printing JSON and tables."""

from __future__ import annotations

import argparse
import math
import os
import stat
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tango_planner._format import format_table, print_json, to_jsonable
from tango_planner.errors import InputError

__all__ = [
    "MAX_SEED",
    "bounded_float",
    "bounded_int",
    "check_input_file",
    "check_output_path",
    "clean_stale_outputs",
    "format_table",
    "parse_vector",
    "print_json",
    "to_jsonable",
]

#: Largest accepted ``--seed`` (seeds are non-negative 63-bit integers).
MAX_SEED = 2**63 - 1


def bounded_int(lo: int, hi: int) -> Callable[[str], int]:
    """argparse ``type`` for an integer in ``[lo, hi]`` with a readable error."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer in [{lo}, {hi}], got "
                                             f"{text!r}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"expected an integer in [{lo}, {hi}], got {v}")
        return v

    parse.__name__ = "integer"
    return parse


def bounded_float(lo: float, hi: float, *, lo_open: bool = False, hi_open: bool = False,
                  allow: Sequence[str] = ()) -> Callable[[str], Any]:
    """argparse ``type`` for a finite float in a range (open or closed ends), or a keyword."""
    rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
    words = "".join(f"{w!r} or " for w in allow)

    def parse(text: str) -> Any:
        if text in allow:
            return text
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {words}a number in {rng}, got "
                                             f"{text!r}") from None
        ok = math.isfinite(v) and (v > lo if lo_open else v >= lo) and (
            v < hi if hi_open else v <= hi)
        if not ok:
            raise argparse.ArgumentTypeError(f"expected {words}a number in {rng}, got {text}")
        return v

    parse.__name__ = "number"
    return parse


def check_input_file(path: str, what: str = "map") -> str:
    """Check that an input path is an existing regular file (before any work).

    Raises
    ------
    InputError
        Missing, a directory, or not a regular file.
    """
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{what} {path!r} is a directory, not a {what} file")
    if not p.exists():
        raise InputError(f"{what} file {path!r} does not exist")
    if not p.is_file():
        raise InputError(f"{what} {path!r} is not a regular file")
    return path


def check_output_path(path: str, suffixes: Sequence[str] | None = None, *, force: bool = False,
                      what: str = "output", option: str = "--force",
                      inputs: Sequence[str] = ()) -> Path:
    """Validate an output path before any work is done; returns the file a write replaces.

    Rules (those of careful command-line tools):

    * the directory must exist and be writable, the path must not be a directory, and its
      extension must be one of ``suffixes`` (case-insensitive) when given;
    * an existing file is refused unless ``force`` (like ``gzip``/``zstd -f``, ``ffmpeg -y``);
      with ``force`` it is replaced atomically (a temporary file renamed over it), so it is never
      left half-written;
    * a symlink is followed: its target is checked and later replaced atomically, the link is
      kept; a dangling symlink is refused (GNU ``cp``: "not writing through dangling
      symlink");
    * an output that is one of the ``inputs`` is refused even with ``force`` (GNU ``sort -o``
      and ``cp`` compare files by identity: device and inode, so ``./x``, ``../d/x``, a symlink
      and a hard link are all the same file).

    Parameters
    ----------
    path : str
    suffixes : sequence of str, optional
        Accepted extensions with the dot, e.g. ``(".tmap",)``.
    force : bool
        Allow replacing an existing file.
    what : str
        Name used in messages ("map", "trajectory", ...).
    option : str
        The option that allows overwriting, named in the message.
    inputs : sequence of str
        Files the command reads (``"-"``: standard input); the output must be none of them.

    Returns
    -------
    Path
        The real target (symlinks resolved).

    Raises
    ------
    InputError
        Any rule above broken (one readable line).
    """
    if not path:
        raise InputError(f"{what} path is empty")
    given = Path(path)
    if given.is_symlink() and not given.exists():
        raise InputError(f"{what} {path!r} is a dangling symlink (to "
                         f"{os.readlink(given)!r}); not writing through it")
    target = Path(os.path.realpath(path))
    if target.is_dir():
        raise InputError(f"{what} {path!r} is a directory; give a file name, e.g. "
                         f"{os.path.join(path, 'out' + (suffixes[0] if suffixes else ''))!r}")
    if suffixes is not None and given.suffix.lower() not in {s.lower() for s in suffixes}:
        raise InputError(f"{what} {path!r}: unsupported extension {given.suffix or '(none)'!r}; "
                         f"expected {', '.join(suffixes)}")
    parent = target.parent
    if not parent.is_dir():
        raise InputError(f"{what} {path!r}: directory {str(given.parent)!r} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(f"{what} {path!r}: directory {str(given.parent)!r} is not writable")
    _probe_writable(parent, path, what)
    if target.exists():
        if not stat.S_ISREG(target.stat().st_mode):
            raise InputError(f"{what} {path!r} exists and is not a regular file")
        same = same_file_as(target, inputs)
        if same is not None:
            raise InputError(f"{what} {path!r} is the input file {same!r}; writing there would "
                             "destroy the input (give another output path)")
        if not force:
            raise InputError(f"{what} {path!r} already exists; pass {option} to replace it")
    return target


def _probe_writable(parent: Path, path: str, what: str) -> None:
    """Create and remove a temporary file in ``parent`` (the atomic writer's own step): access
    bits do not tell, e.g. for root or on /proc, /sys and read-only mounts."""
    import tempfile

    try:
        fd, probe = tempfile.mkstemp(dir=parent, prefix=".tango-probe-")
    except OSError as exc:
        raise InputError(f"{what} {path!r}: cannot create a file in directory "
                         f"{str(parent)!r} ({exc.strerror or exc})") from None
    os.close(fd)
    os.unlink(probe)


def same_file_as(target: str | Path, inputs: Sequence[str]) -> str | None:
    """The first of ``inputs`` that is the same file as ``target`` (by device and inode), else
    ``None``; ``"-"`` stands for standard input, missing inputs are skipped."""
    try:
        st = os.stat(target)
    except OSError:
        return None
    for name in inputs:
        try:
            other = os.fstat(sys.stdin.fileno()) if name == "-" else os.stat(name)
        except (OSError, ValueError, AttributeError):
            continue
        if (other.st_dev, other.st_ino) == (st.st_dev, st.st_ino):
            return name
    return None


def clean_stale_outputs(path: str | Path) -> None:
    """Remove temporary files left next to ``path`` by a killed earlier run; one note each.

    Notes go to stderr (``tango: note: ...``); files that cannot be removed are reported.
    """
    from tango_planner.io.atomic import clean_stale_temp_files

    removed, failed = clean_stale_temp_files(path)
    for f in removed:
        sys.stderr.write(f"tango: note: removed {str(f)!r}, a temporary file left by an "
                         "interrupted earlier run\n")
    for f in failed:
        sys.stderr.write(f"tango: note: {str(f)!r} is a temporary file left by an interrupted "
                         "earlier run; it could not be removed (remove it by hand)\n")


def parse_vector(text: str, what: str = "configuration") -> np.ndarray:
    """Parse ``"q1,q2,..."`` (commas and/or spaces) into a float vector.

    Raises
    ------
    InputError
        Empty or non-numeric entries.
    """
    parts = [p for p in text.replace(",", " ").split() if p]
    if not parts:
        raise InputError(f"{what} is empty; expected comma-separated numbers like '0.1,-0.5,1.2'")
    try:
        return np.array([float(p) for p in parts])
    except ValueError:
        raise InputError(f"{what} {text!r} is not a list of numbers") from None
