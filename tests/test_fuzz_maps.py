"""Fuzzing map files with hypothesis (issue 10): mutated bytes, truncation, mutated manifest values
(with and without recomputed checksums) and mutated array values (checksums recomputed).

Every case must end in ``MapFormatError`` at load, or in a map whose ``plan()`` returns a
``PlanResult``; a "solved" result must pass an independent dense re-check of its path against
the TRUE map (limits and p ≥ τ of the unmodified map). Never another exception.
"""

from __future__ import annotations

import hashlib
import io
import itertools
import json
import math
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from tango_planner.errors import MapFormatError
from tango_planner.io.mapfile import manifest_checksum
from tango_planner.mapping import load_map
from tango_planner.mapping.build import format_summary
from tango_planner.planning.plan import PlanResult
from tango_planner.planning.session import plan
from tango_planner.studies.pairs import random_pairs

FUZZ = settings(max_examples=50, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])


@pytest.fixture(scope="module")
def source(tiny_map_path, tiny_map):
    data = tiny_map_path.read_bytes()
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    manifest = json.loads(entries.pop("manifest.json"))
    # a query the true map solves (so that a corrupted map has something to get wrong)
    query = None
    for s, g in random_pairs(tiny_map.safe_set, 6, rng=2):
        if plan(tiny_map, s, g).success:
            query = (s, g)
            break
    assert query is not None
    return {"bytes": data, "manifest": manifest, "entries": entries, "query": query,
            "true": tiny_map, "leaves": _leaves(manifest), "seen": {}}


def _leaves(node: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [path] if path else []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _leaves(v, (*path, k))
    elif isinstance(node, list) and len(node) <= 8:
        for i, v in enumerate(node):
            out += _leaves(v, (*path, i))
    return out


def _true_recheck(true, res: PlanResult) -> None:
    W = res.waypoints
    assert np.allclose(W[0], res.start) and np.allclose(W[-1], res.goal)
    pts = [W[:1]]
    for a, b in itertools.pairwise(W):
        k = max(1, int(np.ceil(np.max(np.abs(b - a)) / 0.005)))
        pts.append(a + np.linspace(0, 1, k + 1)[1:, None] * (b - a))
    q = np.vstack(pts)
    assert np.all(true.robot.within_limits(q))
    assert np.all(true.density(q) >= true.safe_set.tau)


def _outcome(src: dict[str, Any], path: Path) -> str:
    try:
        m = load_map(path)
    except MapFormatError as exc:
        assert "\n" not in str(exc)
        event("refused")
        return "refused"
    # an accepted map: the same manifest checksum means the same content (all arrays verified)
    with zipfile.ZipFile(path) as zf:
        key = json.loads(zf.read("manifest.json"))["manifest_sha256"]
    json.dumps(m.info())  # what `tango info --json` prints
    format_summary(m)      # what `tango info` prints
    if key in src["seen"]:
        event(src["seen"][key])
        return src["seen"][key]
    s, g = src["query"]
    res = plan(m, s, g)
    assert isinstance(res, PlanResult)
    if res.success:
        _true_recheck(src["true"], res)
    src["seen"][key] = f"plan:{res.status}"
    event(src["seen"][key])
    return src["seen"][key]


def _write(out: Path, manifest: dict[str, Any], entries: dict[str, bytes], recompute: bool) -> None:
    manifest = dict(manifest)
    if recompute:
        try:
            manifest["manifest_sha256"] = manifest_checksum(manifest)
        except ValueError:  # NaN/inf cannot be checksummed canonically: keep the old checksum
            pass
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("manifest.json", json.dumps(manifest))  # NaN/Infinity allowed: hostile
        for n, d in entries.items():
            zf.writestr(n, d)


def _set(node: Any, path: tuple[Any, ...], value: Any) -> None:
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


def _get(node: Any, path: tuple[Any, ...]) -> Any:
    for key in path:
        node = node[key]
    return node


@FUZZ
@given(flips=st.lists(st.tuples(st.floats(0.0, 1.0, exclude_max=True), st.integers(1, 255)),
                      min_size=1, max_size=6))
def test_fuzz_mutated_bytes(source, tmp_path, flips):
    data = bytearray(source["bytes"])
    for where, xor in flips:
        data[int(where * len(data))] ^= xor
    out = tmp_path / "bytes.tmap"
    out.write_bytes(bytes(data))
    _outcome(source, out)


@settings(FUZZ, max_examples=20)
@given(frac=st.floats(0.0, 1.0, exclude_max=True))
def test_fuzz_truncated(source, tmp_path, frac):
    out = tmp_path / "cut.tmap"
    out.write_bytes(source["bytes"][: int(frac * len(source["bytes"]))])
    assert _outcome(source, out) == "refused"


_VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**20), 10**20),
    st.text(max_size=8),
    st.none(),
    st.booleans(),
    st.lists(st.integers(-3, 3), max_size=3),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
)


@FUZZ
@given(data=st.data(), recompute=st.booleans(), scale=st.booleans())
def test_fuzz_manifest_values(source, tmp_path, data, recompute, scale):
    manifest = json.loads(json.dumps(source["manifest"]))
    path = data.draw(st.sampled_from(source["leaves"]), label="path")
    old = _get(manifest, path)
    if scale and isinstance(old, float) and not isinstance(old, bool):
        # plausible but false: the same field, a nearby value
        new: Any = old * data.draw(st.floats(0.5, 2.0), label="factor")
    else:
        new = data.draw(_VALUES, label="value")
    _set(manifest, path, new)
    out = tmp_path / "manifest.tmap"
    _write(out, manifest, source["entries"], recompute)
    outcome = _outcome(source, out)
    if not recompute and new != old and not (isinstance(new, float) and math.isnan(new)):
        assert outcome == "refused"


@settings(FUZZ, max_examples=30)
@given(data=st.data())
def test_fuzz_array_values(source, tmp_path, data):
    """Array contents changed and every checksum recomputed: what the checksums cannot catch."""
    manifest = json.loads(json.dumps(source["manifest"]))
    entries = dict(source["entries"])
    name = data.draw(st.sampled_from(sorted(manifest["arrays"])), label="array")
    arr = np.load(io.BytesIO(entries[f"arrays/{name}.npy"]), allow_pickle=False).copy()
    if arr.size == 0:
        return
    i = data.draw(st.integers(0, arr.size - 1), label="index")
    flat = arr.reshape(-1)
    if arr.dtype.kind == "f":
        flat[i] = data.draw(st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                                      st.floats(0.5, 2.0).map(lambda f: flat[i] * f)),
                            label="value")
    else:
        flat[i] = data.draw(st.integers(-5, 2**40), label="value")
    buf = io.BytesIO()
    np.save(buf, arr, allow_pickle=False)
    entries[f"arrays/{name}.npy"] = buf.getvalue()
    manifest["arrays"][name]["sha256"] = hashlib.sha256(buf.getvalue()).hexdigest()
    out = tmp_path / "array.tmap"
    _write(out, manifest, entries, recompute=True)
    _outcome(source, out)


@settings(FUZZ, max_examples=30)
@given(data=st.data(), recompute=st.booleans())
def test_fuzz_member_bytes(source, tmp_path, data, recompute):
    """Bytes of one member's uncompressed content mutated (JSON text, .npy header or data); for
    arrays the checksums may be recomputed so that the header and value checks are reached."""
    manifest = json.loads(json.dumps(source["manifest"]))
    entries = dict(source["entries"])
    member = data.draw(st.sampled_from(["manifest.json", *sorted(entries)]), label="member")
    blob = bytearray(json.dumps(manifest).encode() if member == "manifest.json"
                     else entries[member])
    head = data.draw(st.booleans(), label="in_header")  # bias towards the first 128 bytes
    for _ in range(data.draw(st.integers(1, 4), label="n")):
        i = data.draw(st.integers(0, (min(len(blob), 128) if head else len(blob)) - 1))
        blob[i] = data.draw(st.integers(0, 255))
    out = tmp_path / "member.tmap"
    if member == "manifest.json":
        with zipfile.ZipFile(out, "w") as zf:
            zf.writestr("manifest.json", bytes(blob))
            for n, d in entries.items():
                zf.writestr(n, d)
    else:
        entries[member] = bytes(blob)
        name = member[len("arrays/"):-len(".npy")]
        if recompute:
            manifest["arrays"][name]["sha256"] = hashlib.sha256(blob).hexdigest()
        _write(out, manifest, entries, recompute=recompute)
    outcome = _outcome(source, out)
    if member != "manifest.json" and not recompute and bytes(blob) != source["entries"][member]:
        assert outcome == "refused"  # array bytes changed, checksum kept
