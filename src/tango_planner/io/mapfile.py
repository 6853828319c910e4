"""The C-space map file: one zip archive holding a JSON manifest and ``.npy`` arrays.

Layout (schema ``tango-map`` version :data:`FORMAT_VERSION`)::

    manifest.json        {"format": "tango-map", "version": 3, "meta": {...},
                          "arrays": {name: {"file", "shape", "dtype", "sha256"}},
                          "manifest_sha256": "<hex>"}
    arrays/<name>.npy    one array each, written with ``allow_pickle=False``

Guarantees:

* **No pickle**: arrays are plain numeric ``.npy`` (dtype in :data:`ALLOWED_DTYPES`), metadata is
  JSON.
* **Atomic**: written to a temporary file in the target directory, flushed and fsynced, then
  renamed over the target; an interrupted write never leaves a broken file at the target path.
* **Deterministic bytes**: fixed zip timestamps and sorted entries, so equal content gives a
  byte-identical file.
* **Integrity of everything**: every array's SHA-256 is in the manifest, and ``manifest_sha256``
  covers the rest of the manifest (its canonical JSON, :func:`manifest_checksum`), so any change to
  any byte of content is detected. This is *integrity, not authentication*: whoever can edit the
  file can recompute the checksums, so the loader (:func:`tango_planner.mapping.load_map`) also
  validates every value (ranges, types, shapes, consistency) and never relies on the checksum
  alone.
* **Bounded reading**: nothing is inflated before the member's declared size, its compression
  ratio and its ``.npy`` header (dtype, shape, order) agree with the manifest and with the caps
  below; members are inflated in chunks of :data:`READ_CHUNK` bytes with a hard stop at the
  declared size, so a member whose zip headers lie cannot inflate beyond it. Peak memory of a
  read is the arrays' declared size (at most ``max_bytes``) plus a few MiB.
* **Strict archive**: only ``manifest.json`` and ``arrays/<name>.npy`` members, no duplicates, no
  encryption, stored or deflated only; the manifest is strict JSON (no NaN/Infinity, no duplicate
  keys, nesting at most :data:`MAX_JSON_DEPTH`) with exactly the expected keys and types.

Any violation raises :class:`~tango_planner.errors.MapFormatError` with one line naming the file
and the problem.
"""

from __future__ import annotations

import hashlib
import io
import json
import math
import os
import re
import warnings
import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import IO, Any, NamedTuple

import numpy as np
import numpy.lib.format as npy_format
from numpy.typing import NDArray

from tango_planner.errors import MapFormatError
from tango_planner.io.atomic import atomic_output

__all__ = [
    "ALLOWED_DTYPES",
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "MAX_ARRAY_BYTES",
    "MAX_MANIFEST_BYTES",
    "MAX_MAP_BYTES",
    "READ_VERSIONS",
    "ArchiveContent",
    "check_manifest_limits",
    "manifest_checksum",
    "read_archive",
    "read_archive_content",
    "write_archive",
]

FORMAT_NAME = "tango-map"
FORMAT_VERSION = 3
#: Versions this reader accepts (2: flat build options, converted on load; docs/map-file.md).
READ_VERSIONS = (2, 3)
_EPOCH = (1980, 1, 1, 0, 0, 0)

#: Default cap on the total uncompressed size of a map's arrays, in bytes (2 GiB). The largest
#: real maps (panda7, paper options) hold ~50 MB of arrays, so this leaves 40x headroom while a
#: hostile file cannot make a reader allocate more than this. Pass ``max_bytes`` to
#: :func:`read_archive` to change it.
MAX_MAP_BYTES = 2 * 1024**3
#: Cap on one array member's uncompressed size, in bytes (1 GiB).
MAX_ARRAY_BYTES = 1024**3
#: Cap on ``manifest.json``'s uncompressed size, in bytes (4 MiB; real manifests are ~10 kB).
MAX_MANIFEST_BYTES = 4 * 1024**2
#: Maximum nesting depth of the manifest JSON (real manifests nest about 6 deep).
MAX_JSON_DEPTH = 64
#: Maximum number of members of the archive (a map has about 30).
MAX_MEMBERS = 10_000
#: Maximum ``.npy`` header length in bytes (``np.save`` writes 128; numpy's own limit is 10 000).
MAX_NPY_HEADER = 4096
#: Maximum number of dimensions of a stored array.
MAX_NDIM = 8
#: Members larger than this (uncompressed) must not compress better than :data:`MAX_RATIO`:1.
#: Real map arrays that large are float data that deflate compresses less than 2:1; a
#: ratio near deflate's limit (1032:1) on a large member is a decompression bomb.
RATIO_CHECK_BYTES = 16 * 1024**2
#: See :data:`RATIO_CHECK_BYTES`.
MAX_RATIO = 100
#: Bytes inflated per read call.
READ_CHUNK = 1024**2
#: The ``.npy`` dtypes a map may hold: little-endian numeric and bool (never object, string,
#: structured or big-endian).
ALLOWED_DTYPES = frozenset(
    {"<f8", "<f4", "<i8", "<i4", "<i2", "|i1", "<u8", "<u4", "<u2", "|u1", "|b1"}
)
_MANIFEST = "manifest.json"
_NAME_RE = re.compile(r"[A-Za-z0-9_]{1,64}")
_MEMBER_RE = re.compile(r"arrays/([A-Za-z0-9_]{1,64})\.npy")
_SHA_RE = re.compile(r"[0-9a-f]{64}")
_TOP_KEYS = frozenset({"format", "version", "meta", "arrays", "manifest_sha256"})
_ENTRY_KEYS = frozenset({"file", "shape", "dtype", "sha256"})


def _canonical(obj: Any) -> bytes:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True,
                      allow_nan=False).encode("ascii")


def manifest_checksum(manifest: Mapping[str, Any]) -> str:
    """SHA-256 (hex) of the canonical JSON of ``manifest`` without its ``manifest_sha256`` key.

    Canonical JSON: sorted keys, no whitespace, ASCII, no NaN/Infinity. The value is stored as
    ``manifest_sha256``; it detects accidental changes, not deliberate ones (see module notes).

    Parameters
    ----------
    manifest : mapping
        The parsed manifest (JSON types only).

    Returns
    -------
    str
        64 lowercase hex digits.

    Raises
    ------
    ValueError
        ``manifest`` holds non-JSON values or non-finite floats.
    """
    body = {k: v for k, v in manifest.items() if k != "manifest_sha256"}
    return hashlib.sha256(_canonical(body)).hexdigest()


def _npy_bytes(arr: NDArray[Any]) -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(arr), allow_pickle=False)
    return buf.getvalue()


def check_manifest_limits(raw: bytes, doc: Any) -> None:
    """Refuse a manifest the reader would refuse: over :data:`MAX_MANIFEST_BYTES` bytes or
    nested deeper than :data:`MAX_JSON_DEPTH` (the writer calls this before writing anything).

    Parameters
    ----------
    raw : bytes
        The manifest as it would be stored.
    doc : object
        The same manifest, parsed.

    Raises
    ------
    MapFormatError
        A limit exceeded (the message says which and by how much).
    """
    if len(raw) > MAX_MANIFEST_BYTES:
        raise MapFormatError(f"the map's manifest would hold {len(raw)} bytes, more than a "
                             f"reader accepts (MAX_MANIFEST_BYTES = {MAX_MANIFEST_BYTES}); "
                             "nothing was written (long names or paths in the scene?)")
    if not _json_depth_ok(doc, MAX_JSON_DEPTH):
        raise MapFormatError(f"the map's manifest would nest deeper than {MAX_JSON_DEPTH} "
                             "levels, which a reader refuses; nothing was written")


def write_archive(path: str | os.PathLike[str], meta: Mapping[str, Any],
                  arrays: Mapping[str, NDArray[Any]]) -> None:
    """Write ``meta`` (JSON-serialisable) and ``arrays`` to ``path`` atomically.

    Parameters
    ----------
    path : path-like
        Target file; its directory must exist. An existing file is replaced atomically; a
        symlink is followed (its target is replaced, the link kept).
    meta : mapping
        JSON-serialisable metadata (stored under ``"meta"`` in the manifest; finite floats only).
    arrays : mapping of str to ndarray
        Numeric arrays, names matching ``[A-Za-z0-9_]{1,64}``, dtype in :data:`ALLOWED_DTYPES`.

    Raises
    ------
    MapFormatError
        An array has a dtype other than :data:`ALLOWED_DTYPES` (object, string, big-endian), a
        bad name, or exceeds the read caps; or ``meta`` is not JSON-serialisable.
    OSError
        The directory does not exist or is not writable.
    """
    target = Path(path)
    entries: dict[str, bytes] = {}
    index: dict[str, dict[str, Any]] = {}
    total = 0
    for name in sorted(arrays):
        arr = np.asarray(arrays[name])
        if arr.dtype == object:
            raise MapFormatError(f"array {name!r} has object dtype; only numeric arrays are stored")
        if not isinstance(name, str) or not _NAME_RE.fullmatch(name):
            raise MapFormatError(f"array name {name!r} must match [A-Za-z0-9_]{{1,64}}")
        if arr.dtype.str not in ALLOWED_DTYPES:
            raise MapFormatError(f"array {name!r} has dtype {arr.dtype.str!r}; a map stores only "
                                 f"{', '.join(sorted(ALLOWED_DTYPES))}")
        if arr.ndim > MAX_NDIM or arr.nbytes > MAX_ARRAY_BYTES:
            raise MapFormatError(f"array {name!r} of shape {arr.shape} exceeds the map file's "
                                 f"limits ({MAX_NDIM} dimensions, {MAX_ARRAY_BYTES} bytes)")
        total += arr.nbytes
        data = _npy_bytes(arr)
        fname = f"arrays/{name}.npy"
        entries[fname] = data
        index[name] = {"file": fname, "shape": list(arr.shape), "dtype": arr.dtype.str,
                       "sha256": hashlib.sha256(data).hexdigest()}
    if total > MAX_MAP_BYTES:
        raise MapFormatError(f"the map's arrays hold {total} bytes, more than a reader accepts "
                             f"by default (MAX_MAP_BYTES = {MAX_MAP_BYTES})")
    try:
        # round-trip through JSON first so that the checksum is over exactly what is stored
        doc = json.loads(json.dumps({"format": FORMAT_NAME, "version": FORMAT_VERSION,
                                     "meta": meta, "arrays": index}, allow_nan=False))
        doc["manifest_sha256"] = manifest_checksum(doc)
        manifest = json.dumps(doc, indent=1, sort_keys=True, allow_nan=False)
    except (TypeError, ValueError, RecursionError) as exc:
        raise MapFormatError(f"map metadata is not JSON-serialisable: {exc}") from None
    check_manifest_limits(manifest.encode(), doc)
    # temporary file next to the real target (a symlink is followed and kept), fsynced, renamed
    # over the target; removed on every exit path that runs Python (see tango_planner.io.atomic)
    with atomic_output(target, mode=0o644) as fh:  # a map is a shareable artifact
        with zipfile.ZipFile(fh, "w", compression=zipfile.ZIP_DEFLATED) as zf:
            for fname, data in [("manifest.json", manifest.encode()), *sorted(entries.items())]:
                info = zipfile.ZipInfo(fname, date_time=_EPOCH)
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = 0o644 << 16
                zf.writestr(info, data)


# ------------------------------------------------------------------------------------- reading
class _Bad(Exception):
    """Internal: a problem with the archive; becomes a MapFormatError naming the file."""


def _one_line(text: object, limit: int = 240) -> str:
    s = " ".join(str(text).split())
    return s if len(s) <= limit else s[: limit - 1] + "…"


def _reject_constant(name: str) -> Any:
    raise ValueError(f"non-standard JSON constant {name}")


def _finite_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"number {text[:40]} overflows a float")
    return value


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise ValueError(f"duplicate key {key[:60]!r}")
        out[key] = value
    return out


def _json_depth_ok(obj: Any, limit: int) -> bool:
    """Whether ``obj`` nests at most ``limit`` containers deep (iterative: no recursion)."""
    stack: list[tuple[Any, int]] = [(obj, 1)]
    while stack:
        node, depth = stack.pop()
        if isinstance(node, dict | list):
            if depth > limit:
                return False
            children = node.values() if isinstance(node, dict) else node
            stack.extend((child, depth + 1) for child in children)
    return True


def _parse_manifest(raw: bytes) -> Any:
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _Bad(f"manifest.json is not UTF-8 ({exc})") from None
    try:
        obj = json.loads(text, object_pairs_hook=_unique_keys, parse_float=_finite_float,
                         parse_constant=_reject_constant)
    except RecursionError:
        raise _Bad(f"manifest.json nests deeper than {MAX_JSON_DEPTH} levels") from None
    except ValueError as exc:  # JSONDecodeError, our hooks, int digit limits
        raise _Bad(f"manifest.json is not valid JSON ({_one_line(exc, 120)})") from None
    if not _json_depth_ok(obj, MAX_JSON_DEPTH):
        raise _Bad(f"manifest.json nests deeper than {MAX_JSON_DEPTH} levels")
    return obj


def _is_int(x: Any) -> bool:
    return type(x) is int


def _check_index(arrays: Any) -> dict[str, dict[str, Any]]:
    if not isinstance(arrays, dict):
        raise _Bad(f"manifest 'arrays' must be an object, got {type(arrays).__name__}")
    for name, entry in arrays.items():
        if not _NAME_RE.fullmatch(name):
            raise _Bad(f"manifest array name {name[:60]!r} is not [A-Za-z0-9_]{{1,64}}")
        if not isinstance(entry, dict) or set(entry) != _ENTRY_KEYS:
            raise _Bad(f"manifest entry of array {name!r} must be an object with keys "
                       f"{', '.join(sorted(_ENTRY_KEYS))}")
        if entry["file"] != f"arrays/{name}.npy":
            raise _Bad(f"array {name!r} points to member {str(entry['file'])[:80]!r}; expected "
                       f"'arrays/{name}.npy'")
        shape = entry["shape"]
        if (not isinstance(shape, list) or len(shape) > MAX_NDIM
                or not all(_is_int(n) and n >= 0 for n in shape)):
            raise _Bad(f"array {name!r}: shape must be a list of at most {MAX_NDIM} integers "
                       f">= 0, got {_one_line(shape, 80)}")
        if not isinstance(entry["dtype"], str) or entry["dtype"] not in ALLOWED_DTYPES:
            raise _Bad(f"array {name!r}: dtype {_one_line(entry['dtype'], 40)!r} is not one of "
                       f"{', '.join(sorted(ALLOWED_DTYPES))}")
        if not isinstance(entry["sha256"], str) or not _SHA_RE.fullmatch(entry["sha256"]):
            raise _Bad(f"array {name!r}: sha256 must be 64 lowercase hex digits")
    return arrays


class _HashingReader:
    """File-like wrapper hashing and counting what is read through it (for numpy.lib.format)."""

    def __init__(self, raw: IO[bytes]) -> None:
        self.raw = raw
        self.sha = hashlib.sha256()
        self.count = 0

    def read(self, n: int = -1) -> bytes:
        if n is None or n < 0:
            raise _Bad("internal: unbounded read")  # never inflate without a bound
        data = self.raw.read(n)
        self.sha.update(data)
        self.count += len(data)
        return data


def _read_exact(zf: zipfile.ZipFile, info: zipfile.ZipInfo, size: int) -> bytes:
    """Member bytes, inflated in chunks, refusing anything but exactly ``size`` bytes."""
    buf = bytearray()
    with zf.open(info) as fh:
        while len(buf) < size:
            chunk = fh.read(min(READ_CHUNK, size - len(buf)))
            if not chunk:
                raise _Bad(f"member {info.filename!r} is truncated")
            buf += chunk
        if fh.read(1):  # also makes zipfile check the CRC
            raise _Bad(f"member {info.filename!r} is longer than declared")
    return bytes(buf)


def _read_npy_header(fh: _HashingReader, name: str) -> tuple[Any, bool, np.dtype[Any]]:
    """(shape, fortran_order, dtype) of a ``.npy`` header, versions 1.0 and 2.0 only."""
    version = npy_format.read_magic(fh)
    if version == (1, 0):
        return npy_format.read_array_header_1_0(fh, max_header_size=MAX_NPY_HEADER)
    if version == (2, 0):
        return npy_format.read_array_header_2_0(fh, max_header_size=MAX_NPY_HEADER)
    raise _Bad(f"array {name!r}: unsupported .npy version {version}")


def _read_npy(zf: zipfile.ZipFile, info: zipfile.ZipInfo, name: str,
              entry: Mapping[str, Any], nbytes: int) -> NDArray[Any]:
    """Read one array member: header checked against ``entry`` before allocating the array."""
    want_shape = tuple(entry["shape"])
    with zf.open(info) as raw:
        fh = _HashingReader(raw)
        try:
            with warnings.catch_warnings():  # numpy parses the header text with ast
                warnings.simplefilter("ignore", DeprecationWarning)
                warnings.simplefilter("ignore", SyntaxWarning)
                shape, fortran, dtype = _read_npy_header(fh, name)
        except _Bad:
            raise
        except Exception as exc:  # numpy parses the header text: ValueError, tokenize errors...
            raise _Bad(f"array {name!r}: invalid .npy header ({type(exc).__name__}: "
                       f"{_one_line(exc, 120)})") from None
        if dtype.str != entry["dtype"] or tuple(shape) != want_shape or fortran:
            raise _Bad(f"array {name!r}: .npy header (shape {tuple(shape)}, dtype {dtype.str}, "
                       f"fortran_order {fortran}) does not match the manifest (shape "
                       f"{want_shape}, dtype {entry['dtype']}, C order)")
        if info.file_size != fh.count + nbytes:
            raise _Bad(f"array {name!r}: member size {info.file_size} does not match its header "
                       f"({fh.count} + {nbytes} bytes)")
        arr = np.empty(want_shape, dtype=np.dtype(entry["dtype"]))
        flat = arr.reshape(-1).view(np.uint8)
        pos = 0
        while pos < nbytes:
            chunk = fh.read(min(READ_CHUNK, nbytes - pos))
            if not chunk:
                raise _Bad(f"array {name!r} is truncated")
            flat[pos : pos + len(chunk)] = np.frombuffer(chunk, dtype=np.uint8)
            pos += len(chunk)
        if raw.read(1):  # also makes zipfile check the CRC
            raise _Bad(f"array {name!r}: member is longer than declared")
    if fh.sha.hexdigest() != entry["sha256"]:
        raise _Bad(f"checksum mismatch for array {name!r}; the file is corrupted")
    arr.setflags(write=False)
    return arr


def _check_members(infos: list[zipfile.ZipInfo]) -> dict[str, zipfile.ZipInfo]:
    """Members by name: each listed once, only the manifest and ``arrays/<name>.npy``, not
    encrypted, stored or deflate only."""
    if len(infos) > MAX_MEMBERS:
        raise _Bad(f"archive has {len(infos)} members (at most {MAX_MEMBERS})")
    seen: set[str] = set()
    for info in infos:
        fname = info.filename
        if fname in seen:
            raise _Bad(f"duplicate member {fname[:80]!r}")
        seen.add(fname)
        if fname != _MANIFEST and not _MEMBER_RE.fullmatch(fname):
            raise _Bad(f"unexpected member {fname[:80]!r} (a map holds only manifest.json "
                       "and arrays/<name>.npy)")
        if info.flag_bits & 0x1:
            raise _Bad(f"member {fname!r} is encrypted; maps are never encrypted")
        if info.compress_type not in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED):
            raise _Bad(f"member {fname!r} uses compression method {info.compress_type}; "
                       "maps use only stored (0) or deflate (8)")
    return {info.filename: info for info in infos}


def _check_manifest(manifest: Any) -> tuple[dict[str, Any], dict[str, Any], str]:
    """(meta, array index, manifest checksum) of a parsed manifest: format name, a readable
    version, checksum, known top-level keys."""
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT_NAME:
        found = manifest.get("format") if isinstance(manifest, dict) else "?"
        raise _Bad(f"not a tango map (format {_one_line(repr(found), 40)})")
    version = manifest.get("version")
    if not _is_int(version) or version not in READ_VERSIONS:
        raise _Bad(f"has map format version {_one_line(repr(version), 20)}; this tango-planner "
                   f"reads versions {', '.join(map(str, READ_VERSIONS))} (rebuild the map "
                   f"with 'tango build')")
    stored = manifest.get("manifest_sha256")
    if not isinstance(stored, str) or stored != manifest_checksum(manifest):
        raise _Bad("manifest checksum mismatch (manifest_sha256); the manifest was changed "
                   "or corrupted")
    unknown = set(manifest) - _TOP_KEYS
    if unknown:
        raise _Bad(f"manifest has unknown key(s) {', '.join(sorted(unknown))[:80]}")
    meta = manifest.get("meta")
    if not isinstance(meta, dict):
        raise _Bad("manifest has no metadata object ('meta')")
    return meta, _check_index(manifest.get("arrays")), stored


def _check_sizes(index: dict[str, Any], by_name: dict[str, zipfile.ZipInfo],
                 max_bytes: int) -> dict[str, int]:
    """Declared bytes per array, before anything is inflated: within the caps, every member
    listed, sizes consistent with the manifest, no decompression bomb."""
    sizes: dict[str, int] = {}
    total = 0
    for name, entry in index.items():
        nbytes = math.prod(entry["shape"]) * np.dtype(entry["dtype"]).itemsize
        total += nbytes
        if nbytes > MAX_ARRAY_BYTES:
            raise _Bad(f"array {name!r} declares {nbytes} bytes (shape {entry['shape']}); "
                       f"at most {MAX_ARRAY_BYTES} per array")
        if total > max_bytes:
            raise _Bad(f"arrays declare more than {max_bytes} bytes in total (max_bytes)")
        sizes[name] = nbytes
    listed = {entry["file"] for entry in index.values()}
    extra = sorted(set(by_name) - listed - {_MANIFEST})
    if extra:
        raise _Bad(f"member {extra[0]!r} is not listed in the manifest")
    for name in sorted(index):
        member = by_name.get(index[name]["file"])
        if member is None:
            raise _Bad(f"array {name!r} is missing")
        nbytes = sizes[name]
        if not nbytes + 10 <= member.file_size <= nbytes + MAX_NPY_HEADER:
            raise _Bad(f"array {name!r}: member declares {member.file_size} bytes, but the "
                       f"manifest's shape {index[name]['shape']} and dtype "
                       f"{index[name]['dtype']} need {nbytes} + header")
        if (member.file_size > RATIO_CHECK_BYTES
                and member.file_size > MAX_RATIO * max(member.compress_size, 1)):
            raise _Bad(f"array {name!r} compresses {member.file_size} bytes into "
                       f"{member.compress_size} (more than {MAX_RATIO}:1); refusing a "
                       "decompression bomb")
    return sizes


def _read(p: Path, max_bytes: int) -> ArchiveContent:
    try:
        zf = zipfile.ZipFile(p, "r")
    except zipfile.BadZipFile as exc:
        raise _Bad(f"not a valid archive ({exc}); it may be truncated") from None
    with zf:
        by_name = _check_members(zf.infolist())
        minfo = by_name.get(_MANIFEST)
        if minfo is None:
            raise _Bad("no manifest.json; not a tango map")
        if minfo.file_size > MAX_MANIFEST_BYTES:
            raise _Bad(f"manifest.json declares {minfo.file_size} bytes (at most "
                       f"{MAX_MANIFEST_BYTES})")
        meta, index, digest = _check_manifest(
            _parse_manifest(_read_exact(zf, minfo, minfo.file_size)))
        sizes = _check_sizes(index, by_name, max_bytes)
        arrays = {name: _read_npy(zf, by_name[index[name]["file"]], name, index[name],
                                  sizes[name]) for name in sorted(index)}
    return ArchiveContent(meta=meta, arrays=arrays, content_sha256=digest)


class ArchiveContent(NamedTuple):
    """What :func:`read_archive_content` read and verified.

    Attributes
    ----------
    meta : dict
        The manifest's ``meta`` object.
    arrays : dict of str to ndarray
        Every array, read-only, its SHA-256 checked against the manifest.
    content_sha256 : str
        The manifest's ``manifest_sha256`` (64 hex digits), checked: a digest of the whole
        content (the manifest lists every array's SHA-256), so two files with equal digests hold
        equal meta and arrays, however their zip containers differ.
    """

    meta: dict[str, Any]
    arrays: dict[str, NDArray[Any]]
    content_sha256: str


def read_archive(path: str | os.PathLike[str], *, max_bytes: int = MAX_MAP_BYTES
                 ) -> tuple[dict[str, Any], dict[str, NDArray[Any]]]:
    """Read and verify an archive written by :func:`write_archive`, with bounded memory.

    Parameters
    ----------
    path : path-like
    max_bytes : int
        Cap on the arrays' total uncompressed size in bytes (default :data:`MAX_MAP_BYTES`);
        one array is also capped at :data:`MAX_ARRAY_BYTES`.

    Returns
    -------
    meta : dict
    arrays : dict of str to ndarray (read-only)

    Raises
    ------
    MapFormatError
        Missing file, not a zip, unexpected/duplicate/encrypted members or compression methods,
        an oversized, too deeply nested or invalid manifest, wrong format name or version,
        manifest or array checksum mismatch, members or ``.npy`` headers that disagree with the
        manifest, sizes over the caps, a decompression bomb, truncation or corruption.
    """
    content = read_archive_content(path, max_bytes=max_bytes)
    return content.meta, content.arrays


def read_archive_content(path: str | os.PathLike[str], *, max_bytes: int = MAX_MAP_BYTES
                         ) -> ArchiveContent:
    """:func:`read_archive`, also returning the verified content digest.

    Parameters
    ----------
    path : path-like
    max_bytes : int
        As for :func:`read_archive`.

    Returns
    -------
    ArchiveContent
        ``(meta, arrays, content_sha256)``.

    Raises
    ------
    MapFormatError
        As :func:`read_archive`.
    """
    p = Path(path)
    where = repr(str(p))
    if not p.exists():
        raise MapFormatError(f"map file {where} does not exist")
    if not p.is_file():
        raise MapFormatError(f"map file {where} is not a regular file")
    try:
        return _read(p, max_bytes)
    except _Bad as exc:
        raise MapFormatError(f"{where}: {exc}") from None
    except PermissionError as exc:
        raise MapFormatError(f"{where}: cannot read the map ({exc.strerror})") from None
    except MemoryError:
        raise MapFormatError(f"{where}: not enough memory to read the map") from None
    except Exception as exc:  # untrusted bytes: whatever zipfile, zlib or numpy raise

        raise MapFormatError(f"{where} is not a valid tango map ({type(exc).__name__}: "
                             f"{_one_line(exc, 160)}); it may be truncated or corrupted") from None
