"""docs/json.md lists exactly the fields that ``tango plan/info/density --json`` print."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from tango_planner.cli import main

DOC = Path(__file__).resolve().parents[1] / "docs" / "json.md"


def documented_fields(text: str) -> dict[str, set[str]]:
    """Section command (``plan``, ``info``, ``density``) → the backticked names of its table
    rows' first column (nested fields as ``parent.child``)."""
    out: dict[str, set[str]] = {}
    section = None
    for line in text.splitlines():
        head = re.match(r"^## `tango (\w+)", line)
        if head:
            section = head.group(1)
            out[section] = set()
            continue
        row = re.match(r"^\| `([\w.]+)` \|", line)
        if row and section is not None:
            assert row.group(1) not in out[section], f"{row.group(1)} listed twice"
            out[section].add(row.group(1))
    return out


DOCUMENTED = documented_fields(DOC.read_text(encoding="utf-8"))


def fields_of(obj: dict, nested: tuple[str, ...]) -> set[str]:
    """Top-level keys, plus ``key.sub`` for the keys of the objects named in ``nested``."""
    keys = set(obj)
    for name in nested:
        if isinstance(obj.get(name), dict):
            keys |= {f"{name}.{k}" for k in obj[name]}
    return keys


def _run_json(argv: list[str], capsys) -> tuple[int, dict]:
    capsys.readouterr()
    code = main(argv)
    return code, json.loads(capsys.readouterr().out)


def test_reader_finds_sections_and_rows():
    text = "## `tango plan X`\n| field | t |\n|---|---|\n| `a` | x |\n| `b.c` | y |\n" \
           "## `tango info`\n| `d` | z |\nnot a row `e`\n"
    assert documented_fields(text) == {"plan": {"a", "b.c"}, "info": {"d"}}
    with pytest.raises(AssertionError, match="twice"):
        documented_fields("## `tango plan`\n| `a` | x |\n| `a` | y |\n")
    assert set(DOCUMENTED) == {"plan", "info", "density", "check"}


def test_plan_fields_match_the_doc(tiny_map, tiny_map_path, capsys):
    fmt = ",".join
    s, g = tiny_map.regions[0].seed, tiny_map.regions[-1].seed
    code, solved = _run_json(["plan", str(tiny_map_path), "--start", fmt(map(str, s)),
                              "--goal", fmt(map(str, g)), "--json"], capsys)
    assert code == 0 and solved["success"], solved["message"]
    assert fields_of(solved, ("trajectory",)) == DOCUMENTED["plan"]
    # a failed query prints a subset (its trajectory is null), never an undocumented field
    code, unsafe = _run_json(["plan", str(tiny_map_path), "--start", "0,0,0", "--goal",
                              fmt(map(str, g)), "--json"], capsys)
    assert code == 1 and unsafe["status"] == "start_unsafe" and unsafe["trajectory"] is None
    assert fields_of(unsafe, ("trajectory",)) <= DOCUMENTED["plan"]


def test_info_fields_match_the_doc(tiny_map_path, capsys):
    code, info = _run_json(["info", str(tiny_map_path), "--json"], capsys)
    assert code == 0 and info["scene"] is None
    scene_rows = {f for f in DOCUMENTED["info"] if f.startswith("scene.")}
    report_rows = {f for f in DOCUMENTED["info"] if f.startswith("provenance.")}
    assert scene_rows and report_rows
    assert fields_of(info, ("certificate", "scene")) == \
        DOCUMENTED["info"] - scene_rows - report_rows
    prov = info["provenance"]
    for stage in ("samples", "regions"):
        assert {f"provenance.{stage}.{k}" for k in prov[stage]} == \
            {f for f in report_rows if f.startswith(f"provenance.{stage}.")}
    assert prov["samples"]["n_self_colliding"] + prov["samples"]["n_world_colliding"] == \
        prov["samples"]["n_colliding"]


def test_info_scene_fields_match_the_doc():
    from tango_planner.scenes import Box, Pose, Scene

    scene = Scene(objects=(Box(name="table", size=(1.0, 2.0, 0.1),
                               pose=Pose(position=(0.5, 0.0, -0.05))),), name="cell")
    summary = scene.summary()
    assert {f"scene.{k}" for k in summary} == {f for f in DOCUMENTED["info"]
                                                if f.startswith("scene.")}
    assert summary["n_objects"] == 1 and summary["sha256"] == scene.fingerprint()


def test_density_fields_match_the_doc(capsys):
    seen: set[str] = set()
    for metric in ("riemannian", "yoshikawa"):
        code, d = _run_json(["density", "planar3", "--q", "0.3,1.0,-0.5", "--metric", metric,
                             "--json"], capsys)
        assert code == 0 and d["metric"] == metric
        assert set(d) <= DOCUMENTED["density"], set(d) - DOCUMENTED["density"]
        seen |= set(d)
    assert seen == DOCUMENTED["density"]


def test_check_fields_match_the_doc(tiny_map_path, tmp_path, capsys):
    code, out = _run_json(["check", str(tiny_map_path), "--json"], capsys)
    assert code == 0 and out["ok"] is True
    assert fields_of(out, ("cpu_s",)) == DOCUMENTED["check"]
    bad = tmp_path / "bad.tmap"
    bad.write_bytes(b"not a map")
    code, out = _run_json(["check", str(bad), "--json"], capsys)
    assert code == 1 and set(out) == {"file", "sha256", "ok", "error"} <= DOCUMENTED["check"]

