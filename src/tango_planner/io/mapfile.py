"""The C-space map file: one zip archive holding a JSON manifest and ``.npy`` arrays.

Layout (schema ``tango-map`` version :data:`FORMAT_VERSION`)::

    manifest.json        {"format": "tango-map", "version": 2, "meta": {...},
                          "arrays": {name: {"file", "shape", "dtype", "sha256"}}}
    arrays/<name>.npy    one array each, written with ``allow_pickle=False``

Guarantees:

* **No pickle**: arrays are plain numeric ``.npy`` (loaded with ``allow_pickle=False``), metadata is
  JSON.
* **Atomic**: written to a temporary file in the target directory, flushed and fsynced, then
  renamed over the target; an interrupted write never leaves a broken file at the target path.
* **Deterministic bytes**: fixed zip timestamps and sorted entries, so equal content gives a
  byte-identical file.
* **Integrity**: every array's SHA-256 is in the manifest and checked on load; any truncation,
  corruption, unknown format or version raises :class:`~tango_planner.errors.MapFormatError`.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import MapFormatError
from tango_planner.io.atomic import atomic_output

__all__ = ["FORMAT_NAME", "FORMAT_VERSION", "read_archive", "write_archive"]

FORMAT_NAME = "tango-map"
FORMAT_VERSION = 2
_EPOCH = (1980, 1, 1, 0, 0, 0)


def _npy_bytes(arr: NDArray[Any]) -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(arr), allow_pickle=False)
    return buf.getvalue()


def write_archive(path: str | os.PathLike[str], meta: Mapping[str, Any],
                  arrays: Mapping[str, NDArray[Any]]) -> None:
    """Write ``meta`` (JSON-serialisable) and ``arrays`` to ``path`` atomically.

    Parameters
    ----------
    path : path-like
        Target file; its directory must exist. An existing file is replaced atomically; a
        symlink is followed (its target is replaced, the link kept).
    meta : mapping
        JSON-serialisable metadata (stored under ``"meta"`` in the manifest).
    arrays : mapping of str to ndarray
        Numeric arrays (object dtype is refused).

    Raises
    ------
    MapFormatError
        An array has object dtype, or ``meta`` is not JSON-serialisable.
    OSError
        The directory does not exist or is not writable.
    """
    target = Path(path)
    entries: dict[str, bytes] = {}
    index: dict[str, dict[str, Any]] = {}
    for name in sorted(arrays):
        arr = np.asarray(arrays[name])
        if arr.dtype == object:
            raise MapFormatError(f"array {name!r} has object dtype; only numeric arrays are stored")
        data = _npy_bytes(arr)
        fname = f"arrays/{name}.npy"
        entries[fname] = data
        index[name] = {"file": fname, "shape": list(arr.shape), "dtype": arr.dtype.str,
                       "sha256": hashlib.sha256(data).hexdigest()}
    try:
        manifest = json.dumps({"format": FORMAT_NAME, "version": FORMAT_VERSION,
                               "meta": meta, "arrays": index}, indent=1, sort_keys=True,
                              allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise MapFormatError(f"map metadata is not JSON-serialisable: {exc}") from None
    # temporary file next to the real target (a symlink is followed and kept), fsynced, renamed
    # over the target; removed on every exit path that runs Python (see tango_planner.io.atomic)
    with atomic_output(target, mode=0o644) as fh:  # a map is a shareable artifact
        with zipfile.ZipFile(fh, "w", compression=zipfile.ZIP_DEFLATED) as zf:
            for fname, data in [("manifest.json", manifest.encode()), *sorted(entries.items())]:
                info = zipfile.ZipInfo(fname, date_time=_EPOCH)
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = 0o644 << 16
                zf.writestr(info, data)


def read_archive(path: str | os.PathLike[str]) -> tuple[dict[str, Any], dict[str, NDArray[Any]]]:
    """Read and verify an archive written by :func:`write_archive`.

    Returns
    -------
    meta : dict
    arrays : dict of str to ndarray (read-only)

    Raises
    ------
    MapFormatError
        Missing file, not a zip, no/invalid manifest, wrong format name or version, missing array,
        checksum mismatch, or an array that does not match its recorded shape/dtype.
    """
    p = Path(path)
    if not p.is_file():
        raise MapFormatError(f"map file {str(p)!r} does not exist")
    try:
        zf = zipfile.ZipFile(p, "r")
    except (zipfile.BadZipFile, OSError) as exc:
        raise MapFormatError(f"{str(p)!r} is not a tango map (not a valid archive: {exc}); "
                             "it may be truncated") from None
    with zf:
        try:
            manifest = json.loads(zf.read("manifest.json"))
        except KeyError:
            raise MapFormatError(f"{str(p)!r} has no manifest.json; not a tango map") from None
        except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
            raise MapFormatError(f"{str(p)!r}: unreadable manifest ({exc})") from None
        if not isinstance(manifest, dict) or manifest.get("format") != FORMAT_NAME:
            found = manifest.get("format") if isinstance(manifest, dict) else "?"
            raise MapFormatError(f"{str(p)!r} is not a tango map (format {found!r})")
        version = manifest.get("version")
        if version != FORMAT_VERSION:
            raise MapFormatError(f"{str(p)!r} has map format version {version!r}; this "
                                 f"tango-planner reads version {FORMAT_VERSION} (rebuild the map "
                                 "with 'tango build')")
        arrays: dict[str, NDArray[Any]] = {}
        for name, info in manifest.get("arrays", {}).items():
            try:
                data = zf.read(info["file"])
            except KeyError:
                raise MapFormatError(f"{str(p)!r}: array {name!r} is missing") from None
            except (zipfile.BadZipFile, OSError, EOFError, Exception) as exc:  # zlib errors
                raise MapFormatError(f"{str(p)!r}: array {name!r} is corrupted ({exc})") from None
            if hashlib.sha256(data).hexdigest() != info.get("sha256"):
                raise MapFormatError(f"{str(p)!r}: checksum mismatch for array {name!r}; "
                                     "the file is corrupted")
            try:
                arr = np.load(io.BytesIO(data), allow_pickle=False)
            except ValueError as exc:
                raise MapFormatError(f"{str(p)!r}: array {name!r} unreadable ({exc})") from None
            if list(arr.shape) != info.get("shape") or arr.dtype.str != info.get("dtype"):
                raise MapFormatError(f"{str(p)!r}: array {name!r} does not match its manifest")
            arr.setflags(write=False)
            arrays[name] = arr
        meta = manifest.get("meta")
        if not isinstance(meta, dict):
            raise MapFormatError(f"{str(p)!r}: manifest has no metadata")
    return meta, arrays
