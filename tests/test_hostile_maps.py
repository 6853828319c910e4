"""Hostile map files (issue 10, defects 1, 2 and 5): bounded reads, strict archive, checked values.

Every case is built small inside the test and must end in ``MapFormatError`` (CLI: exit 2, one
line), fast and without inflating what the file claims.
"""

from __future__ import annotations

import hashlib
import io
import json
import struct
import time
import tracemalloc
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.errors import MapFormatError
from tango_planner.io.mapfile import manifest_checksum, read_archive
from tango_planner.mapping import load_map
from tango_planner.mapping.cspace_map import ADDED_OPTIONS

# Manifest key paths and array names the tests mutate: the only places that know the payload
# layout (adapt here if the layout changes).
TAU = ("meta", "tau")
TAU_QUANTILE = ("meta", "tau_quantile")
TAU_BUILD = ("meta", "tau_build")
GAMMA = ("meta", "density", "gamma")
SIGMA = ("meta", "density", "sigma")
ROBOT = ("meta", "robot")
EPSILON = ("meta", "options", "epsilon")
DELTA = ("meta", "options", "delta")
BINS = ("meta", "options", "tt", "bins")
RESHAPE = ("meta", "options", "reshape")
SEEDS = "region_seed"      # an (n_regions, dof) float array
TT_CORE = "tt_core_000"    # the first TT core, shape (1, n_1, r_1)
REGION_A = "region_A"      # stacked face normals of all regions, (sum of faces, dof)
REGION_OFFSETS = "region_offsets"  # int64 row offsets of each region in REGION_A

BOMB_BYTES = 64 * 1024**2  # zeros inflated by the bomb members (compress to ~64 kB; > the
#                            ratio-check threshold and > the 32 MB memory bound asserted)


# ------------------------------------------------------------------------------------ helpers
def read_entries(path: Path) -> tuple[dict[str, Any], dict[str, bytes]]:
    with zipfile.ZipFile(path) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    return json.loads(entries.pop("manifest.json")), entries


def npy(arr: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, arr, allow_pickle=False)
    return buf.getvalue()


def write_entries(out: Path, manifest: dict[str, Any], entries: dict[str, bytes], *,
                  recompute: bool = True, manifest_text: bytes | None = None) -> Path:
    """A map archive with the given content; ``recompute`` refreshes ``manifest_sha256``."""
    if recompute:
        manifest = dict(manifest, manifest_sha256=manifest_checksum(manifest))
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("manifest.json", manifest_text if manifest_text is not None
                    else json.dumps(manifest).encode())
        for name, data in entries.items():
            zf.writestr(name, data)
    return out


def set_key(manifest: dict[str, Any], path: tuple[str, ...], value: Any) -> None:
    node = manifest
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


def get_key(manifest: dict[str, Any], path: tuple[str, ...]) -> Any:
    node = manifest
    for key in path:
        node = node[key]
    return node


def replace_array(manifest: dict[str, Any], entries: dict[str, bytes], name: str,
                  arr: np.ndarray) -> None:
    data = npy(arr)
    entries[f"arrays/{name}.npy"] = data
    manifest["arrays"][name].update(shape=list(arr.shape), dtype=arr.dtype.str,
                                    sha256=hashlib.sha256(data).hexdigest())


def mutated(src: Path, out: Path, path: tuple[str, ...], value: Any, *,
            recompute: bool = True) -> Path:
    manifest, entries = read_entries(src)
    set_key(manifest, path, value)
    return write_entries(out, manifest, entries, recompute=recompute)


def patch_central_directory(path: Path, member: str, *, file_size: int | None = None,
                            method: int | None = None, flags: int | None = None) -> None:
    """Overwrite fields of ``member``'s zip headers in place (what a hand-crafted file does)."""
    data = bytearray(path.read_bytes())
    name = member.encode()
    pos = 0
    while (pos := data.find(b"PK\x01\x02", pos)) >= 0:
        n_len = struct.unpack_from("<H", data, pos + 28)[0]
        if bytes(data[pos + 46 : pos + 46 + n_len]) == name:
            local = struct.unpack_from("<I", data, pos + 42)[0]
            if file_size is not None:
                struct.pack_into("<I", data, pos + 24, file_size)
                struct.pack_into("<I", data, local + 22, file_size)
            if method is not None:
                struct.pack_into("<H", data, pos + 10, method)
                struct.pack_into("<H", data, local + 8, method)
            if flags is not None:
                struct.pack_into("<H", data, pos + 8, flags)
                struct.pack_into("<H", data, local + 6, flags)
            path.write_bytes(bytes(data))
            return
        pos += 4
    raise AssertionError(f"{member} not found")


def write_bomb(out: Path, manifest: dict[str, Any], entries: dict[str, bytes], member: str,
               header: bytes, n_zero: int) -> None:
    """Like :func:`write_entries`, but ``member`` is ``header`` + ``n_zero`` zero bytes, streamed
    through the compressor (the test never holds the inflated bytes)."""
    manifest = dict(manifest, manifest_sha256=manifest_checksum(manifest))
    block = bytes(1024**2)
    info = zipfile.ZipInfo(member)
    info.compress_type = zipfile.ZIP_DEFLATED
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        if member != "manifest.json":
            zf.writestr("manifest.json", json.dumps(manifest).encode())
        for name, data in entries.items():
            if name != member:
                zf.writestr(name, data)
        with zf.open(info, "w") as fh:
            fh.write(header)
            for _ in range(n_zero // len(block)):
                fh.write(block)


def npy_header(shape: tuple[int, ...], dtype: str = "<f8") -> bytes:
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        buf, {"descr": dtype, "fortran_order": False, "shape": shape})
    return buf.getvalue()


def refused_fast(fn: Any, match: str, *, max_s: float = 2.0, max_mb: float = 32.0) -> str:
    """Run ``fn``; it must raise MapFormatError matching ``match`` within the time and Python
    memory bounds. Returns the message."""
    tracemalloc.start()
    t0 = time.perf_counter()
    try:
        with pytest.raises(MapFormatError, match=match) as info:
            fn()
        elapsed = time.perf_counter() - t0
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert elapsed < max_s, elapsed
    assert peak < max_mb * 1024**2, peak / 1024**2
    msg = str(info.value)
    assert "\n" not in msg
    return msg


@pytest.fixture()
def parts(tiny_map_path):
    return read_entries(tiny_map_path)


# ------------------------------------------------------------------ defect 1: bounded memory
def test_member_bomb_refused_before_inflating(parts, tmp_path):
    """seeds.npy declares (and inflates to) 200 MB while the manifest says (n, 3)."""
    manifest, entries = parts
    out = tmp_path / "bomb.tmap"
    n = BOMB_BYTES // 24
    write_bomb(out, manifest, entries, f"arrays/{SEEDS}.npy", npy_header((n, 3)), BOMB_BYTES)
    assert out.stat().st_size < 2 * 1024**2
    refused_fast(lambda: load_map(out), r"(seeds|region_seed).*member declares \d+ bytes")


def test_member_bomb_matching_manifest_refused_by_ratio(parts, tmp_path):
    """The manifest agrees with the bomb (shape, checksums recomputed): the ratio check refuses."""
    manifest, entries = parts
    n = BOMB_BYTES // 24
    header = npy_header((n, 3))
    sha = hashlib.sha256(header)
    block = bytes(1024**2)
    for _ in range(BOMB_BYTES // len(block)):
        sha.update(block)
    manifest["arrays"][SEEDS].update(shape=[n, 3], sha256=sha.hexdigest())
    out = tmp_path / "bomb2.tmap"
    write_bomb(out, manifest, entries, f"arrays/{SEEDS}.npy", header, BOMB_BYTES)
    refused_fast(lambda: load_map(out), r"decompression bomb")
    # with a lower cap, the same file is refused by size
    refused_fast(lambda: read_archive(out, max_bytes=1024**2), r"max_bytes")


def test_member_lying_about_its_size_stops_at_the_declared_size(parts, tmp_path):
    """Zip headers claim the legit size, but the deflate stream inflates to 200 MB."""
    manifest, entries = parts
    member = f"arrays/{SEEDS}.npy"
    legit = entries[member]
    out = tmp_path / "liar.tmap"
    write_bomb(out, manifest, entries, member, legit, BOMB_BYTES)
    patch_central_directory(out, member, file_size=len(legit))
    refused_fast(lambda: load_map(out), r"CRC|corrupted|longer than declared")


def test_manifest_bomb_refused(parts, tmp_path):
    manifest, entries = parts
    out = tmp_path / "mbomb.tmap"
    write_bomb(out, manifest, entries, "manifest.json", b'{"format": "tango-map"' + b" " * 10,
               BOMB_BYTES)
    refused_fast(lambda: load_map(out), r"manifest.json declares \d+ bytes")
    # and lying about its size: the read stops at the declared size
    patch_central_directory(out, "manifest.json", file_size=1000)
    refused_fast(lambda: load_map(out), r"CRC|not valid JSON|longer than declared")


def test_npy_header_claiming_huge_shape(parts, tmp_path):
    manifest, entries = parts
    member = f"arrays/{SEEDS}.npy"
    # header says (1e11, 3), manifest unchanged
    entries[member] = npy_header((10**11, 3)) + entries[member][128:]
    out = write_entries(tmp_path / "h1.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"(seeds|region_seed)|out of bounds")
    # manifest agrees (checksum recomputed): the size cap refuses before any allocation
    manifest["arrays"][SEEDS]["shape"] = [10**11, 3]
    out = write_entries(tmp_path / "h2.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"declares 2400000000000 bytes")


@pytest.mark.parametrize("descr, fortran", [("|O", False), (">f8", False), ("<f8", True),
                                            ("<c16", False), ("<U8", False)])
def test_npy_header_dtype_and_order_checked(parts, tmp_path, descr, fortran):
    manifest, entries = parts
    member = f"arrays/{SEEDS}.npy"
    shape = tuple(manifest["arrays"][SEEDS]["shape"])
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        buf, {"descr": descr, "fortran_order": fortran, "shape": shape})
    entries[member] = buf.getvalue() + entries[member][128:]
    out = write_entries(tmp_path / "d.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"seed.*(does not match the manifest|header)")
    # a manifest claiming such a dtype is refused too
    manifest["arrays"][SEEDS]["dtype"] = descr
    out = write_entries(tmp_path / "d2.tmap", manifest, entries)
    if descr in ("<f8",):
        refused_fast(lambda: load_map(out), r"(seeds|region_seed)|out of bounds")
    else:
        refused_fast(lambda: load_map(out), r"dtype")


@pytest.mark.parametrize("text", [
    b"{'descr': '<f8', " + b"'" * 3,
    b"{'descr': '<f8', 'fortran_order': False, 'shape': (1e11, 3), }",
    b"__import__('os').system('true')",
    b"{'descr': [('a', '<f8')], 'fortran_order': False, 'shape': (2,)}",
])
def test_npy_header_text_is_untrusted(parts, tmp_path, text):
    """Header text that numpy's parser chokes on (a tokenizer error was found by fuzzing)."""
    manifest, entries = parts
    member = f"arrays/{SEEDS}.npy"
    body = text.ljust(117) + b"\n"
    header = b"\x93NUMPY\x01\x00" + struct.pack("<H", len(body)) + body
    entries[member] = header + entries[member][128:]
    manifest["arrays"][SEEDS]["sha256"] = hashlib.sha256(entries[member]).hexdigest()
    out = write_entries(tmp_path / "hdr.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"seed.*(invalid \.npy header|does not match)")


# --------------------------------------------------------- defect 5: archive-level errors
def test_encrypted_flag(tiny_map_path, tmp_path):
    out = tmp_path / "enc.tmap"
    out.write_bytes(tiny_map_path.read_bytes())
    patch_central_directory(out, f"arrays/{SEEDS}.npy", flags=0x1)
    refused_fast(lambda: load_map(out), r"encrypted")


@pytest.mark.parametrize("method", [14, 99])  # LZMA (known, not allowed), unknown
def test_compression_method(tiny_map_path, tmp_path, method):
    out = tmp_path / "meth.tmap"
    out.write_bytes(tiny_map_path.read_bytes())
    patch_central_directory(out, f"arrays/{SEEDS}.npy", method=method)
    refused_fast(lambda: load_map(out), rf"compression method {method}")


def test_arrays_not_an_object(parts, tmp_path):
    manifest, entries = parts
    manifest["arrays"] = [1, 2]
    out = write_entries(tmp_path / "a.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"'arrays' must be an object")
    out = write_entries(tmp_path / "a2.tmap", manifest, entries, recompute=False)
    refused_fast(lambda: load_map(out), r"manifest checksum mismatch")


def test_manifest_nested_200000_deep(parts, tmp_path):
    manifest, entries = parts
    depth = 200_000
    text = (b'{"format": "tango-map", "version": 2, "meta": ' + b"[" * depth + b"]" * depth
            + b"}")
    out = write_entries(tmp_path / "deep.tmap", manifest, entries, manifest_text=text)
    refused_fast(lambda: load_map(out), r"nests deeper")


@pytest.mark.parametrize("text, match", [
    (b'{"format": "tango-map", "version": 2, "version": 2}', "duplicate key"),
    (b'{"format": "tango-map", "version": NaN}', "NaN"),
    (b'{"format": "tango-map", "version": 1e999}', "overflows"),
    (b"\xff\xfe", "UTF-8"),
    (b'{"format": "tango-map", "version": 2.0}', "version 2.0"),
    (b'{"format": "tango-map", "version": true}', "version True"),
    (b"[1, 2]", "not a tango map"),
])
def test_manifest_json_strict(parts, tmp_path, text, match):
    manifest, entries = parts
    out = write_entries(tmp_path / "j.tmap", manifest, entries, manifest_text=text)
    refused_fast(lambda: load_map(out), match)


def test_duplicate_members_and_path_traversal(parts, tmp_path):
    manifest, entries = parts
    member = f"arrays/{SEEDS}.npy"
    out = tmp_path / "dup.tmap"
    write_entries(out, manifest, entries)
    with zipfile.ZipFile(out, "a") as zf, pytest.warns(UserWarning, match="Duplicate"):
        zf.writestr(member, entries[member])
    refused_fast(lambda: load_map(out), r"duplicate member")
    # a manifest entry pointing outside arrays/
    m2 = json.loads(json.dumps(manifest))
    m2["arrays"][SEEDS]["file"] = "../../etc/passwd"
    refused_fast(lambda: load_map(write_entries(tmp_path / "t1.tmap", m2, entries)),
                 r"points to member")
    # a member outside arrays/*.npy
    e3 = dict(entries, **{"../evil.npy": b"x"})
    refused_fast(lambda: load_map(write_entries(tmp_path / "t2.tmap", manifest, e3)),
                 r"unexpected member")
    # a member not listed in the manifest
    e4 = dict(entries, **{"arrays/extra.npy": npy(np.zeros(3))})
    refused_fast(lambda: load_map(write_entries(tmp_path / "t3.tmap", manifest, e4)),
                 r"not listed")


@pytest.mark.parametrize("change, match", [
    (lambda e: e.update(shape=[-1, 3]), "shape"),
    (lambda e: e.update(shape=[True, 3]), "shape"),
    (lambda e: e.update(shape="3"), "shape"),
    (lambda e: e.update(dtype=5), "dtype"),
    (lambda e: e.update(sha256="XYZ"), "sha256"),
    (lambda e: e.pop("sha256"), "keys"),
    (lambda e: e.update(extra=1), "keys"),
])
def test_manifest_entry_types(parts, tmp_path, change, match):
    manifest, entries = parts
    change(manifest["arrays"][SEEDS])
    out = write_entries(tmp_path / "e.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), match)


def test_tt_core_of_wrong_ndim(parts, tmp_path, capsys):
    manifest, entries = parts
    core = np.frombuffer(entries[f"arrays/{TT_CORE}.npy"][128:], dtype="<f8")
    replace_array(manifest, entries, TT_CORE, core.reshape(1, -1).copy())
    out = write_entries(tmp_path / "tt.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"tt_cores\[0\].*expected shape")
    capsys.readouterr()
    assert main(["info", str(out)]) == 2
    err = capsys.readouterr().err
    assert "MapFormatError" in err and "tt_cores[0]" in err and len(err.splitlines()) == 1


def test_truncated_and_bit_flipped(tiny_map_path, tmp_path):
    data = tiny_map_path.read_bytes()
    for cut in (10, len(data) // 3, len(data) - 30):
        out = tmp_path / f"cut{cut}.tmap"
        out.write_bytes(data[:cut])
        refused_fast(lambda out=out: load_map(out), r".")
    out = tmp_path / "flip.tmap"
    blob = bytearray(data)
    blob[len(blob) // 2] ^= 0x40
    out.write_bytes(bytes(blob))
    refused_fast(lambda: load_map(out), r".")


def test_version_1_maps_are_refused_with_a_hint(parts, tmp_path):
    manifest, entries = parts
    manifest["version"] = 1
    out = write_entries(tmp_path / "v1.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"version 1; .* reads versions 2, 3 \(rebuild")


def test_directory_is_not_a_map(tmp_path):
    with pytest.raises(MapFormatError, match="not a regular file"):
        load_map(tmp_path)


# ----------------------------------------------------- defect 2: the manifest is not trusted
def test_every_manifest_byte_is_covered_by_the_checksum(tiny_map_path, tmp_path):
    """A value edited without recomputing the checksum is refused as a checksum mismatch."""
    manifest, _ = read_entries(tiny_map_path)
    for path, value in ((TAU, 0.5), (GAMMA, 2.0), (("meta", "report", "tt"), {}),
                        (("meta", "seed"), 8)):
        out = mutated(tiny_map_path, tmp_path / "c.tmap", path, value, recompute=False)
        refused_fast(lambda out=out: load_map(out), r"manifest checksum mismatch")
    assert manifest_checksum(manifest) == manifest["manifest_sha256"]


def test_tau_zero_no_longer_gives_solved(tiny_map, tiny_map_path, tmp_path, capsys):
    """Issue repro: τ edited to 0 made a singular start 'solved' with PDF score 0."""
    start, goal = "0,0,0", "0.5,1.0,0.5"
    true = tiny_map.safe_set.classify(np.array([[0.0, 0.0, 0.0]]))
    assert not true.safe[0]  # the true map says start_unsafe
    out = mutated(tiny_map_path, tmp_path / "tau0.tmap", TAU, 0.0)
    refused_fast(lambda: load_map(out), r"tau must be a number in \(0, 1\]")
    capsys.readouterr()
    assert main(["plan", str(out), "--start", start, "--goal", goal]) == 2
    err = capsys.readouterr().err
    assert "tau" in err and len(err.splitlines()) == 1


@pytest.mark.parametrize("path, value, match", [
    (GAMMA, -1.0, r"gamma must be a finite number > 0"),
    (GAMMA, 0, r"gamma must be a finite number > 0"),
    (GAMMA, "1", r"gamma"),
    (SIGMA, 0.0, r"sigma must be a finite number > 0"),
    (SIGMA, None, r"sigma"),
    (TAU, 1.5, r"tau must be a number in \(0, 1\]"),
    (TAU, True, r"tau"),
    (TAU_QUANTILE, 1.0, r"tau_quantile"),
    (EPSILON, 1.5, r"epsilon"),
    (DELTA, 0.0, r"delta"),
    (BINS, 1, r"bins"),
    (BINS, 16, r"bins\*\*dof"),
    (RESHAPE, "spiral", r"reshape"),
    (TAU_BUILD, 2.0, r"tau_build"),
    (("meta", "seed"), -3, r"seed"),
    (("meta", "density", "metric"), "other", r"metric"),
    (("meta", "options", "iris_iterations"), 10**9, r"iris_iterations"),
    (("meta", "options", "iris_iterations"), None, r"options|not supported"),
    (("meta", "options", "max_refinements"), 2.5, r"max_refinements"),
    (("meta", "options", "min_edge_radius"), -1.0, r"min_edge_radius"),
    (("meta", "options", "warp_drive"), 1, r"options"),
    (("meta", "options"), [], r"options"),
])
def test_manifest_values_validated(tiny_map_path, tmp_path, path, value, match):
    """Out-of-range values with a recomputed checksum: refused by validation, naming the field."""
    out = mutated(tiny_map_path, tmp_path / "v.tmap", path, value)
    refused_fast(lambda: load_map(out), match, max_s=5.0, max_mb=64.0)


@pytest.mark.parametrize("path, factor", [(GAMMA, 1.05), (GAMMA, 0.95), (SIGMA, 1.02),
                                          (TAU, 0.9), (TAU, 1.1), (TAU_BUILD, 0.9),
                                          (TAU_BUILD, 1.05)])
def test_plausible_but_false_values_refused(tiny_map_path, tmp_path, path, factor):
    """In-range edits that would change which paths count as safe: recomputation refuses them."""
    manifest, _ = read_entries(tiny_map_path)
    value = get_key(manifest, path) * factor
    out = mutated(tiny_map_path, tmp_path / "p.tmap", path, value)
    refused_fast(lambda: load_map(out), r"map field (density|tau|provenance)", max_s=5.0,
                 max_mb=64.0)


def test_absolute_tau_edited_is_refused(tiny_map_path, tmp_path):
    """τ recorded as absolute (no quantile to recompute): τ_build = margin·τ still pins it."""
    manifest, entries = read_entries(tiny_map_path)
    set_key(manifest, TAU_QUANTILE, None)
    out = write_entries(tmp_path / "abs.tmap", manifest, entries)
    assert load_map(out).safe_set.tau_quantile is None  # consistent: accepted
    set_key(manifest, TAU, get_key(manifest, TAU) * 0.9)
    out = write_entries(tmp_path / "abs2.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"tau_build .* is not min\(1, tau_margin \* tau\)")


def test_gamma_negative_no_longer_plans(tiny_map_path, tmp_path, capsys):
    out = mutated(tiny_map_path, tmp_path / "g.tmap", GAMMA, -1.0)
    capsys.readouterr()
    assert main(["plan", str(out), "--start", "0.3,1.0,0.5", "--goal", "0.5,1.0,0.5"]) == 2
    err = capsys.readouterr().err
    assert "gamma" in err and len(err.splitlines()) == 1


def test_robot_spec_swapped_to_panda4(tiny_map_path, tmp_path, capsys):
    """Issue repro: info reported 4 DoF over 3-D regions and plan died with a ValueError."""
    from tango_planner.robots import get_robot

    bare = mutated(tiny_map_path, tmp_path / "r0.tmap", ROBOT,
                   {"name": "panda4", "kind": "builtin"})
    refused_fast(lambda: load_map(bare), r"panda4.*records no fingerprints", max_s=10.0,
                 max_mb=256.0)
    out = mutated(tiny_map_path, tmp_path / "r.tmap", ROBOT, get_robot("panda4").spec.to_dict())
    refused_fast(lambda: load_map(out), r"has 4 joints|into shape \(22,4\)",
                 max_s=10.0, max_mb=256.0)
    for argv in (["info", str(out)],
                 ["plan", str(out), "--start", "0,0,0,-1", "--goal", "0.1,0,0,-1"]):
        capsys.readouterr()
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert "MapFormatError" in err and len(err.splitlines()) == 1


@pytest.mark.parametrize("spec, match", [
    ({"name": 3}, "name"),
    ({"name": "planar3", "kind": "planar", "params": [["dof", 3.0]]}, "missing"),
    ({"name": "planar3", "kind": "planar", "params": "x"}, "params"),
    ({"name": "planar3", "kind": "warp"}, "unknown robot kind"),
    ({"name": "planar3", "kind": "builtin", "extra": 1}, "unknown key"),
    ({"name": "planar3", "kind": "builtin", "fingerprints": {"urdf": "0" * 64}},
     "not built from files"),
])
def test_robot_spec_types_checked(tiny_map_path, tmp_path, spec, match):
    out = mutated(tiny_map_path, tmp_path / "s.tmap", ROBOT, spec)
    refused_fast(lambda: load_map(out), match, max_mb=64.0)


def test_provenance_types_checked(tiny_map_path, tmp_path, capsys):
    """A provenance value of the wrong type used to fail only when `tango info` printed it."""
    out = mutated(tiny_map_path, tmp_path / "prov.tmap", ("meta", "report", "samples"),
                  {"good_draws_safe_fraction": "most"})
    refused_fast(lambda: load_map(out), r"report")
    out = mutated(tiny_map_path, tmp_path / "prov2.tmap", ("meta", "report"), [1])
    refused_fast(lambda: load_map(out), r"report must be an object|inconsistent map content")
    capsys.readouterr()
    assert main(["info", str(out)]) == 2
    assert len(capsys.readouterr().err.splitlines()) == 1


def test_array_values_checked(parts, tmp_path):
    manifest, entries = parts
    seeds = np.frombuffer(entries[f"arrays/{SEEDS}.npy"][128:], dtype="<f8").reshape(-1, 3)
    bad = seeds.copy()
    bad[0, 0] = np.nan
    replace_array(manifest, entries, SEEDS, bad)
    out = write_entries(tmp_path / "nan.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"(seeds|region_seed).*finite")
    replace_array(manifest, entries, SEEDS, seeds[:-1].copy())
    out = write_entries(tmp_path / "short.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"(seeds|region_seed)|out of bounds")


def test_region_geometry_checked(parts, tmp_path):
    """Region arrays edited with recomputed checksums (found by fuzzing: plan then raised)."""
    manifest, entries = parts
    load = lambda name: np.load(io.BytesIO(entries[f"arrays/{name}.npy"]))  # noqa: E731
    off = load(REGION_OFFSETS).copy()
    off[1] = off[0]  # region 0 loses all its faces
    m1, e1 = json.loads(json.dumps(manifest)), dict(entries)
    replace_array(m1, e1, REGION_OFFSETS, off)
    refused_fast(lambda: load_map(write_entries(tmp_path / "o.tmap", m1, e1)), r"faces")
    A = load(REGION_A).copy()
    A[: load(REGION_OFFSETS)[1]] = [1.0, 0.0, 0.0]  # region 0: every face the same
    m2, e2 = json.loads(json.dumps(manifest)), dict(entries)
    replace_array(m2, e2, REGION_A, A)
    refused_fast(lambda: load_map(write_entries(tmp_path / "a.tmap", m2, e2)),
                 r"regions\[0\]: is unbounded")
    seeds = load(SEEDS).copy()
    seeds[0] += 10.0
    m3, e3 = json.loads(json.dumps(manifest)), dict(entries)
    replace_array(m3, e3, SEEDS, seeds)
    refused_fast(lambda: load_map(write_entries(tmp_path / "s.tmap", m3, e3)),
                 r"(seeds|region_seed)\[0\]: is not inside its region")


def test_untouched_map_still_loads(tiny_map_path):
    m = load_map(tiny_map_path)
    assert m.robot.name == "planar3" and m.graph.n_regions > 0


@pytest.mark.parametrize("name", sorted(ADDED_OPTIONS))
def test_map_without_later_added_option_reads_with_the_old_behaviour(name, tiny_map_path,
                                                                     tmp_path):
    """A map written before an option existed lacks its key: it reads with the value every such
    map was built with (e.g. ``refinement_points = own``, no world draws)."""
    manifest, entries = read_entries(tiny_map_path)
    _as_version_2(manifest, load_map(tiny_map_path))
    del manifest["meta"]["options"][name]
    out = write_entries(tmp_path / "old.tmap", manifest, entries)
    assert getattr(load_map(out).options, name) == ADDED_OPTIONS[name]


def _as_version_2(manifest: dict[str, Any], m: Any) -> None:
    """Rewrite ``manifest`` in place as format version 2 wrote it: flat build options."""
    flat = m.options.to_dict()
    flat.pop("workers")
    manifest["version"] = 2
    manifest["meta"]["options"] = flat


def test_version_2_map_loads_with_the_same_options_and_plans_alike(tiny_map_path, tmp_path):
    """A map of format version 2 (flat options, as the previous release wrote them) reads as the
    same map as its version-3 original: equal resolved options, the same plans."""
    from tango_planner.planning import Planner

    m3 = load_map(tiny_map_path)
    manifest, entries = read_entries(tiny_map_path)
    assert manifest["version"] == 3 and isinstance(manifest["meta"]["options"]["iris"], dict)
    _as_version_2(manifest, m3)
    m2 = load_map(write_entries(tmp_path / "v2.tmap", manifest, entries))
    assert m2.options == m3.options and m2.options.robot_defaulted == frozenset()
    for i, j in ((0, -1), (1, len(m3.regions) // 2)):
        a = Planner(m3).plan(m3.regions[i].seed, m3.regions[j].seed)
        b = Planner(m2).plan(m3.regions[i].seed, m3.regions[j].seed)
        assert a.status == b.status and a.cost == b.cost
        assert np.array_equal(a.waypoints, b.waypoints)


def test_version_3_map_with_unknown_option_is_refused(tiny_map_path, tmp_path):
    manifest, entries = read_entries(tiny_map_path)
    manifest["meta"]["options"]["iris"]["certificate"]["max_samplez"] = 3
    out = write_entries(tmp_path / "bad.tmap", manifest, entries)
    refused_fast(lambda: load_map(out), r"iris.certificate with unknown keys \['max_samplez'\]")


def test_map_of_the_previous_release_loads_and_plans(tmp_path):
    """tests/data/planar3-7ee575b.tmap was written by the previous release (commit 7ee575b, tiny
    planar3 build); this release reads it and plans on it."""
    from tango_planner.planning import Planner

    path = Path(__file__).resolve().parent / "data" / "planar3-7ee575b.tmap"
    m = load_map(path)
    assert m.robot.name == "planar3" and m.graph.n_regions > 0
    res = Planner(m).plan(m.regions[0].seed, m.regions[-1].seed)
    assert res.success, res.message


def test_bad_value_of_a_later_added_option_is_refused(tiny_map_path, tmp_path):
    bad = mutated(tiny_map_path, tmp_path / "bad.tmap", ("meta", "options", "refinement_points"),
                  "all")
    refused_fast(lambda: load_map(bad), r"refinement_points", max_s=5.0, max_mb=64.0)
