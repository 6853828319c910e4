"""Map archive: round trip, byte-identical rewrite, and MapFormatError on every kind of damage."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest

from tango_planner.errors import MapFormatError
from tango_planner.io import read_archive, write_archive
from tango_planner.io.mapfile import FORMAT_VERSION, MAX_MANIFEST_BYTES, manifest_checksum


@pytest.fixture()
def archive(tmp_path):
    path = tmp_path / "m.tmap"
    arrays = {"A": np.arange(12.0).reshape(3, 4), "idx": np.array([3, 1, 2], dtype=np.int64)}
    write_archive(path, {"robot": "planar3", "tau": 0.25}, arrays)
    return path, arrays


def test_round_trip_and_read_only(archive):
    path, arrays = archive
    meta, got = read_archive(path)
    assert meta == {"robot": "planar3", "tau": 0.25}
    for k, v in arrays.items():
        np.testing.assert_array_equal(got[k], v)
        assert got[k].dtype == v.dtype
        assert not got[k].flags.writeable


def test_rewrite_is_byte_identical(archive, tmp_path):
    path, arrays = archive
    other = tmp_path / "n.tmap"
    write_archive(other, {"tau": 0.25, "robot": "planar3"}, dict(reversed(list(arrays.items()))))
    assert path.read_bytes() == other.read_bytes()


def test_truncated(archive):
    path, _ = archive
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(MapFormatError, match=r"truncated|not a valid archive"):
        read_archive(path)


def test_corrupted_array_bytes(archive, tmp_path):
    path, _arrays = archive
    # rewrite the archive with one array's bytes changed but the old checksum kept
    with zipfile.ZipFile(path) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    blob = bytearray(entries["arrays/A.npy"])
    blob[-1] ^= 0xFF
    entries["arrays/A.npy"] = bytes(blob)
    bad = tmp_path / "bad.tmap"
    with zipfile.ZipFile(bad, "w") as zf:
        for n, d in entries.items():
            zf.writestr(n, d)
    with pytest.raises(MapFormatError, match="checksum mismatch"):
        read_archive(bad)


def _rewrite_manifest(path, tmp_path, change, *, recompute=False):
    with zipfile.ZipFile(path) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    manifest = json.loads(entries["manifest.json"])
    change(manifest)
    if recompute:
        manifest["manifest_sha256"] = manifest_checksum(manifest)
    entries["manifest.json"] = json.dumps(manifest).encode()
    out = tmp_path / "changed.tmap"
    with zipfile.ZipFile(out, "w") as zf:
        for n, d in entries.items():
            zf.writestr(n, d)
    return out


def test_wrong_version(archive, tmp_path):
    path, _ = archive
    out = _rewrite_manifest(path, tmp_path, lambda m: m.update(version=99))
    with pytest.raises(MapFormatError, match="version 99"):
        read_archive(out)


def test_wrong_format_name(archive, tmp_path):
    path, _ = archive
    out = _rewrite_manifest(path, tmp_path, lambda m: m.update(format="other"))
    with pytest.raises(MapFormatError, match="not a tango map"):
        read_archive(out)


def test_missing_array(archive, tmp_path):
    path, _ = archive
    def add_missing(m):
        m["arrays"]["Z"] = dict(m["arrays"]["A"], file="arrays/Z.npy")

    out = _rewrite_manifest(path, tmp_path, add_missing, recompute=True)
    with pytest.raises(MapFormatError, match="array 'Z' is missing"):
        read_archive(out)
    out = _rewrite_manifest(path, tmp_path, add_missing)
    with pytest.raises(MapFormatError, match="manifest checksum mismatch"):
        read_archive(out)


def test_manifest_is_checksummed_and_versioned(archive):
    path, _ = archive
    with zipfile.ZipFile(path) as zf:
        manifest = json.loads(zf.read("manifest.json"))
    assert manifest["version"] == FORMAT_VERSION == 3
    assert manifest["manifest_sha256"] == manifest_checksum(manifest)
    # the checksum is over everything but itself, independent of key order
    shuffled = dict(reversed(list(manifest.items())))
    assert manifest_checksum(shuffled) == manifest["manifest_sha256"]
    assert manifest_checksum(dict(manifest, meta={"tau": 0.26})) != manifest["manifest_sha256"]


def test_meta_value_change_detected(archive, tmp_path):
    path, _ = archive
    out = _rewrite_manifest(path, tmp_path, lambda m: m["meta"].update(tau=0.0))
    with pytest.raises(MapFormatError, match="manifest checksum mismatch"):
        read_archive(out)
    # recomputed: the archive layer accepts it (values are the loader's job, test_hostile_maps)
    out = _rewrite_manifest(path, tmp_path, lambda m: m["meta"].update(tau=0.0), recompute=True)
    assert read_archive(out)[0]["tau"] == 0.0


@pytest.mark.parametrize("arrays, match", [
    ({"x": np.array(["a", "b"])}, "dtype '<U1'"),
    ({"x": np.arange(3, dtype=">f8")}, "dtype '>f8'"),
    ({"x": np.zeros(2, dtype=complex)}, "dtype '<c16'"),
    ({"../x": np.zeros(2)}, "array name"),
    ({"a b": np.zeros(2)}, "array name"),
    ({"x": np.zeros((1,) * 9)}, "exceeds"),
])
def test_write_refuses_what_a_reader_would_refuse(tmp_path, arrays, match):
    with pytest.raises(MapFormatError, match=match):
        write_archive(tmp_path / "w.tmap", {}, arrays)
    assert list(tmp_path.iterdir()) == []


def test_all_allowed_dtypes_round_trip(tmp_path):
    arrays = {f"a{i}": np.arange(6).reshape(2, 3).astype(dt)
              for i, dt in enumerate(["<f8", "<f4", "<i8", "<i4", "<i2", "|i1", "<u8", "<u4",
                                      "<u2", "|u1", "|b1"])}
    arrays["empty"] = np.zeros((0, 3))
    write_archive(tmp_path / "d.tmap", {"ok": True}, arrays)
    _, got = read_archive(tmp_path / "d.tmap")
    for k, v in arrays.items():
        np.testing.assert_array_equal(got[k], v)
        assert got[k].dtype == v.dtype and got[k].shape == v.shape


def test_manifest_size_cap(archive, tmp_path):
    path, _ = archive
    big = "x" * (MAX_MANIFEST_BYTES + 1)
    out = _rewrite_manifest(path, tmp_path, lambda m: m["meta"].update(pad=big), recompute=True)
    with pytest.raises(MapFormatError, match=r"manifest\.json declares"):
        read_archive(out)


def test_not_a_file_and_not_zip(tmp_path):
    with pytest.raises(MapFormatError, match="does not exist"):
        read_archive(tmp_path / "nope.tmap")
    junk = tmp_path / "junk.tmap"
    junk.write_text("hello")
    with pytest.raises(MapFormatError):
        read_archive(junk)


def test_object_arrays_and_bad_meta_refused(tmp_path):
    with pytest.raises(MapFormatError, match="object dtype"):
        write_archive(tmp_path / "o.tmap", {}, {"x": np.array([{"a": 1}], dtype=object)})
    with pytest.raises(MapFormatError, match="JSON"):
        write_archive(tmp_path / "o.tmap", {"x": float("nan")}, {})
    assert not (tmp_path / "o.tmap").exists()
    assert list(tmp_path.iterdir()) == []  # no temp file left behind


def test_interrupted_write_leaves_previous_file_intact(tmp_path, monkeypatch):
    import os

    path = tmp_path / "m.tmap"
    write_archive(path, {"v": 1}, {"a": np.arange(3.0)})
    before = path.read_bytes()

    def boom(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(KeyboardInterrupt):
        write_archive(path, {"v": 2}, {"a": np.arange(4.0)})
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.tmap"]  # temp file removed
