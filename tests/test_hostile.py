"""Issue 25: hostile scenes, batches and map writes are refused in one line, bounded, losing
nothing. Every input is generated here (no large files in the repository)."""

from __future__ import annotations

import json
import os
import struct
from pathlib import Path

import numpy as np
import pytest

from tango_planner.errors import InputError, MapFormatError
from tango_planner.scenes.loading import load_scene
from tango_planner.scenes.scene import MAX_MESH_FACES, MAX_SCENE_OBJECTS, Scene, Sphere


def _moveit(obj: str, top: str = "") -> str:
    return (f"{top}world:\n  collision_objects:\n  - id: a\n{obj}"
            "    primitives: [{type: box, dimensions: [0.1, 0.1, 0.1]}]\n"
            "    primitive_poses: [{position: [0.5, 0, 0]}]\n")


def _write(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize(("text", "match"), [
    ("world:\n  collision_objects:\n  - id: a\n    primitives: [{type: [box], dimensions: [1, 1, "
     "1]}]\n    primitive_poses: [{position: [0, 0, 0]}]\n", "'type' must be a string"),
    (_moveit("    header: {frame_id: [a, b]}\n"), "frame_id must be a string"),
    (_moveit("    header: camera_link\n"), "header must be a mapping"),
    (_moveit("", "fixed_frame_transforms: 5\n"), "fixed_frame_transforms must be a list"),
    (_moveit("", "fixed_frame_transforms: [abc]\n"), "each entry must be a mapping"),
    ("objects:\n- {name: a, type: [box], size: [1, 1, 1]}\n", "unknown type"),
    ("world:\n  collision_objects:\n  - id: a\n    primitives: [{type: box, dimensions: [1e300, "
     "1, 1]}]\n    primitive_poses: [{position: [0, 0, 0]}]\n", "at most 1000"),
    ("objects:\n- {name: a, type: sphere, radius: 0.1, position: [1e9, 0, 0]}\n", "at most 1000"),
    ("objects:\n- {name: a, type: sphere, radius: 2e3}\n", "at most 1000"),
])
def test_wrong_types_and_sizes_are_one_line_input_errors(tmp_path: Path, text: str,
                                                         match: str) -> None:
    with pytest.raises(InputError, match=match) as info:
        load_scene(_write(tmp_path, text))
    assert "\n" not in str(info.value)


def test_yaml_1_2_floats_as_moveit_writes_them(tmp_path: Path) -> None:
    text = ("world:\n  collision_objects:\n  - id: a\n    primitives: [{type: sphere, "
            "dimensions: [1e-1]}]\n    primitive_poses: [{position: [5e-1, 0, 2E+0]}]\n")
    (sphere,) = load_scene(_write(tmp_path, text)).objects
    assert isinstance(sphere, Sphere) and sphere.radius == 0.1
    assert sphere.pose.position.tolist() == [0.5, 0.0, 2.0]
    # a quoted value stays a string (and is refused as a radius)
    with pytest.raises(InputError, match="radius"):
        load_scene(_write(tmp_path, text.replace("[1e-1]", "['1e-1']")))


def test_yaml_alias_bomb_refused_before_expanding(tmp_path: Path) -> None:
    levels = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for prev, cur in zip("abcdefgh", "bcdefghi", strict=True):
        levels.append(f"{cur}: &{cur} [" + ", ".join([f"*{prev}"] * 9) + "]")
    text = "\n".join(levels) + "\nobjects: []\n"
    assert len(text) < 500
    with pytest.raises(InputError, match="YAML nodes"):
        load_scene(_write(tmp_path, text))
    with pytest.raises(InputError, match="recursive"):
        load_scene(_write(tmp_path, "objects: &o [*o]\n"))


def test_yaml_huge_integer_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="cannot be read"):
        load_scene(_write(tmp_path, "objects:\n- {name: a, type: sphere, radius: "
                          + "9" * 5000 + "}\n"))


def test_yaml_depth_capped(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"nests deeper|nesting"):
        load_scene(_write(tmp_path, "objects: " + "[" * 100 + "]" * 100 + "\n"))


def test_object_count_capped_before_objects_are_built(tmp_path: Path) -> None:
    n = MAX_SCENE_OBJECTS + 1
    body = "".join(f"- {{name: s{i}, type: sphere, radius: 0.01}}\n" for i in range(n))
    with pytest.raises(InputError, match=f"{n} objects"):
        load_scene(_write(tmp_path, "objects:\n" + body))


def test_long_names_and_paths_refused(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="name must be a string of at most"):
        Scene(objects=(), name="x" * 5_000_000)
    text = ("objects:\n- {name: m, type: mesh, path: " + "p" * 10_000 + ", vertices: [[0, 0, 0], "
            "[1, 0, 0], [0, 1, 0]], faces: [[0, 1, 2]]}\n")
    with pytest.raises(InputError, match="path must be a string of at most"):
        load_scene(_write(tmp_path, text))


def test_binary_stl_triangle_count_checked_from_its_header(tmp_path: Path) -> None:
    # a sparse 200 MB file: only its header is ever read
    n_tris = 4_000_000
    p = tmp_path / "big.stl"
    with p.open("wb") as fh:
        fh.write(b"\0" * 80 + struct.pack("<I", n_tris))
        fh.truncate(84 + 50 * n_tris)
    text = "objects:\n- {name: m, type: mesh, path: big.stl}\n"
    with pytest.raises(InputError, match=r"bytes; at most|declares 4000000 triangles"):
        load_scene(_write(tmp_path, text))
    # within the file-size cap, the header's count alone decides
    n_tris = MAX_MESH_FACES + 1
    with p.open("wb") as fh:
        fh.write(b"\0" * 80 + struct.pack("<I", n_tris))
        fh.truncate(84 + 50 * n_tris)
    with pytest.raises(InputError, match=f"declares {n_tris} triangles"):
        load_scene(_write(tmp_path, text))


def test_writer_refuses_a_manifest_the_reader_refuses(tmp_path: Path) -> None:
    from tango_planner.io.mapfile import MAX_MANIFEST_BYTES, read_archive, write_archive

    target = tmp_path / "m.tmap"
    write_archive(target, {"ok": 1}, {"a": np.zeros(3)})
    good = target.read_bytes()
    with pytest.raises(MapFormatError, match="nothing was written"):
        write_archive(target, {"big": "x" * (MAX_MANIFEST_BYTES + 1)}, {"a": np.zeros(3)})
    deep: object = 1
    for _ in range(100):
        deep = [deep]
    with pytest.raises(MapFormatError, match="nothing was written"):
        write_archive(target, {"deep": deep}, {"a": np.zeros(3)})
    assert target.read_bytes() == good  # the good map is untouched
    assert read_archive(target)[0] == {"ok": 1}
    assert sorted(os.listdir(tmp_path)) == ["m.tmap"]  # no temporary left behind


# ------------------------------------------------------------------------------------ batches
def _run_batch(tiny_map_path: Path, tmp_path: Path, lines: list[bytes],
               capsys: pytest.CaptureFixture[str]) -> tuple[int, list[dict]]:
    from tango_planner.cli import main

    queries, results = tmp_path / "q.jsonl", tmp_path / "r.jsonl"
    queries.write_bytes(b"\n".join(lines) + b"\n")
    code = main(["plan", str(tiny_map_path), "--queries", str(queries), "--out", str(results)])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return code, [json.loads(x) for x in results.read_text().splitlines()]


def test_bad_batch_lines_are_answered_and_the_others_go_on(tiny_map_path: Path, tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str]
                                                           ) -> None:
    good = json.dumps({"id": "ok", "start": [0.1, 0.2, 0.3], "goal": [0.2, 0.1, 0.0]}).encode()
    bad = [
        b'{"id": ' + b"9" * 5000 + b', "start": [0, 0, 0], "goal": [0, 0, 0]}',
        b'{"id": "deep", "start": ' + b"[" * 100_000 + b"]" * 100_000 + b', "goal": [0, 0, 0]}',
        b'{"id": "latin1", "start": [0, 0, 0], "goal": [0, 0, 0], "x": "\xe9"}',
        b'{"id": "bools", "start": [true, true, true], "goal": [0, 0, 0]}',
        b'{"id": "strs", "start": ["0.1", "0.2", "0.3"], "goal": [0, 0, 0]}',
        b'{"id": 7, "start": [0, 0], "goal": [0, 0, 0]}',
        b"[" * 100_000,
    ]
    code, out = _run_batch(tiny_map_path, tmp_path, [good, *bad, good], capsys)
    assert code == 1
    assert [r["line"] for r in out] == list(range(1, len(bad) + 3))
    assert [r["status"] for r in out[1:-1]] == ["invalid_input"] * len(bad)
    assert [r["id"] for r in out[1:-1]] == [None, "deep", None, "bools", "strs", 7, None]
    assert out[0]["id"] == out[-1]["id"] == "ok" and out[0]["status"] != "invalid_input"
    assert all("\n" not in r["message"] for r in out)


def test_overlong_line_skipped_without_holding_it(tmp_path: Path) -> None:
    from tango_planner.cli._batch import MAX_LINE_BYTES, _lines

    p = tmp_path / "q.jsonl"
    p.write_bytes(b"x" * (3 * MAX_LINE_BYTES) + b"\n{}\n")
    got = list(_lines(str(p)))
    assert isinstance(got[0][1], InputError) and got[1] == (2, "{}\n")


@pytest.mark.parametrize("how", ["same", "dot", "dotdot", "symlink", "hardlink"])
def test_batch_out_never_overwrites_its_input(tiny_map_path: Path, tmp_path: Path, how: str,
                                              monkeypatch: pytest.MonkeyPatch,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    from tango_planner.cli import main

    sub = tmp_path / "d"
    sub.mkdir()
    queries = sub / "q.jsonl"
    text = json.dumps({"start": [0.1, 0.2, 0.3], "goal": [0.2, 0.1, 0.0]}) + "\n"
    queries.write_text(text)
    monkeypatch.chdir(sub)
    out = {"same": str(queries), "dot": "./q.jsonl", "dotdot": "../d/q.jsonl",
           "symlink": "link.jsonl", "hardlink": "hard.jsonl"}[how]
    if how == "symlink":
        os.symlink(queries, sub / "link.jsonl")
    if how == "hardlink":
        os.link(queries, sub / "hard.jsonl")
    code = main(["plan", str(tiny_map_path), "--queries", "q.jsonl", "--out", out, "--force"])
    err = capsys.readouterr().err
    assert code == 2 and "is the input file" in err and len(err.strip().splitlines()) == 1
    assert queries.read_text() == text


# ------------------------------------------------------------------------------------- server
def test_server_refuses_what_the_batch_refuses_with_422(tiny_map) -> None:
    from fastapi.testclient import TestClient

    from tango_planner.planning import Planner
    from tango_planner.service.app import create_app

    client = TestClient(create_app(Planner(tiny_map, warm=False)))
    ok = [0.1, 0.2, 0.3]
    for bad in ([True, True, True], ["0.1", "0.2", "0.3"]):
        r = client.post("/plan", json={"start": bad, "goal": ok})
        assert r.status_code == 422, bad
        assert "only numbers" in json.dumps(r.json()["detail"])
    head = {"content-type": "application/json"}
    bodies = {
        b'{"start": [0.1, 0.2, 0.3], "goal": [0.1, 0.2, 0.3], "id": ' + b"9" * 5000 + b"}":
            "digits",
        b'{"start": ' + b"[" * 10_000 + b"]" * 10_000 + b', "goal": [0, 0, 0]}': "nests deeper",
        b'{"start": [0.1, 0.2, 0.3], "goal": [0.1, 0.2, 0.3], "id": "\xff"}': "not UTF-8",
    }
    for body, why in bodies.items():
        r = client.post("/plan", content=body, headers=head)
        assert r.status_code == 422, why
        assert why in r.json()["detail"][0]["msg"]
    assert client.post("/plan", json={"start": ok, "goal": ok, "id": 3}).status_code == 200


# -------------------------------------------------------------------------------- large scenes
def test_blocked_world_model_equals_one_model(monkeypatch: pytest.MonkeyPatch) -> None:
    from tango_planner.robots import get_robot
    from tango_planner.robots import world as world_mod
    from tango_planner.scenes.scene import Box, Pose

    robot = get_robot("panda4")
    rng = np.random.default_rng(3)
    objs = [Sphere(name=f"s{i}", radius=float(rng.uniform(0.03, 0.12)),
                   pose=Pose(rng.uniform([-0.7, -0.7, -0.1], [0.7, 0.7, 1.0])))
            for i in range(30)]
    objs.append(Box(name="floor", size=[2.0, 2.0, 0.02], pose=Pose([0.0, 0.0, -0.011])))
    scene = Scene(objects=tuple(objs), name="many")
    one = world_mod.WorldCollision(robot.collision, scene)
    monkeypatch.setattr(world_mod, "WORLD_BLOCK", 7)
    blocked = world_mod.WorldCollision(robot.collision, scene)
    assert len(blocked._parts) == 5 and not one._parts
    assert sorted(blocked.pairs) == sorted(one.pairs)
    assert sorted(blocked.base_contacts) == sorted(one.base_contacts)
    lo, hi = robot.lower, robot.upper
    q = rng.uniform(lo, hi, size=(400, lo.size))
    ref = one.in_collision_loop(q)
    assert 0 < ref.sum() < q.shape[0]  # both answers occur
    for method in ("in_collision", "in_collision_exact", "in_collision_loop"):
        np.testing.assert_array_equal(getattr(blocked, method)(q), ref)
    assert np.all(blocked.maybe_colliding(q)[ref])  # the filter never misses a collision
    for qi in q[ref][:10]:
        assert sorted(blocked.colliding_objects(qi)) == sorted(one.colliding_objects(qi))


# ------------------------------------------------------------------------ dask scheduler checks
def _server(greeting: bytes | None) -> tuple[object, int]:
    """A loopback TCP server that accepts and sends ``greeting`` (None: stays silent)."""
    import socket
    import threading

    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(4)
    held = []

    def serve() -> None:
        while True:
            try:
                conn, _ = srv.accept()
            except OSError:
                return
            held.append(conn)
            if greeting is not None:
                conn.sendall(greeting)

    threading.Thread(target=serve, daemon=True).start()
    return srv, srv.getsockname()[1]


def test_scheduler_addresses_fail_fast_in_one_line(tmp_path: Path) -> None:
    import socket
    import time

    from tango_planner._parallel import check_scheduler, dask_executor
    from tango_planner.errors import ConfigError, ExecutorError

    # bound but not listening: connections are refused, and no other socket of this test can
    # be given the port while it is held (a closed port was once handed to the silent server)
    closed = socket.socket()
    closed.bind(("127.0.0.1", 0))
    closed_port = closed.getsockname()[1]
    silent, silent_port = _server(None)
    http, http_port = _server(b"HTTP/1.0 200 OK\r\n\r\nhello world")
    nofile = tmp_path / "missing.json"
    noaddr = tmp_path / "noaddr.json"
    noaddr.write_text("{}")
    cases = [
        ("not a url", ConfigError, "not a Dask scheduler address"),
        (str(nofile), ConfigError, "cannot read the Dask scheduler file"),
        (str(noaddr), ConfigError, "has no 'address'"),
        (f"tcp://127.0.0.1:{closed_port}", ExecutorError, "cannot connect"),
        (f"tcp://127.0.0.1:{silent_port}", ExecutorError, "did not answer within 1 s"),
        (f"127.0.0.1:{http_port}", ExecutorError, "is not a Dask scheduler"),
    ]
    try:
        for address, exc, match in cases:
            t0 = time.monotonic()
            with pytest.raises(exc, match=match) as info:
                check_scheduler(address, timeout_s=1.0)
            assert time.monotonic() - t0 < 10.0  # bounded (the limit is generous: CI load)
            assert "\n" not in str(info.value) and "memory" not in str(info.value)
        with pytest.raises(ExecutorError, match="is not a Dask scheduler"):  # not MemoryError
            with dask_executor(f"tcp://127.0.0.1:{http_port}", 1, timeout_s=1.0):
                pass
    finally:
        closed.close()
        silent.close()  # type: ignore[attr-defined]
        http.close()  # type: ignore[attr-defined]


@pytest.mark.skipif(not Path("/proc/self").exists(), reason="needs Linux /proc")
def test_plot_into_an_unwritable_place_is_one_line(tiny_map_path: Path, tiny_map,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    from tango_planner.cli import main

    s, g = tiny_map.regions[0].seed, tiny_map.regions[-1].seed
    code = main(["plan", str(tiny_map_path), "--start", ",".join(map(str, s)), "--goal",
                 ",".join(map(str, g)), "--plot", "/proc/x.png"])
    err = capsys.readouterr().err
    assert code == 2 and "cannot create a file in directory '/proc'" in err
    assert len(err.strip().splitlines()) == 1


# -------------------------------------------------------------------------------------- noise
def test_no_nanobind_leak_report_after_the_fallback(tiny_map_path: Path) -> None:
    import subprocess
    import sys

    script = (
        "import sys\n"
        "import numpy as np\n"
        "from tango_planner.mapping import load_map\n"
        "from tango_planner.planning import Planner, PlanOptions\n"
        "m = load_map(sys.argv[1])\n"
        "q = np.random.default_rng(3).uniform(m.robot.lower, m.robot.upper, size=(3000, "
        "m.robot.dof))\n"
        "q = q[m.safe_set(q)]\n"
        "inside = np.array([m.graph.containing(x).size > 0 for x in q])\n"
        "p = Planner(m)\n"
        "r = p.plan(q[~inside][0], q[inside][0], PlanOptions(attach=False))\n"
        "print(r.fallback)\n"
    )
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parents[1] / "src")}
    proc = subprocess.run([sys.executable, "-c", script, str(tiny_map_path)], env=env,
                          capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip() == "rrtconnect-endpoint"  # the fallback (OMPL) answered
    assert "leaked" not in proc.stderr, proc.stderr[:2000]


# ------------------------------------------------------------------ silently wrong map values
@pytest.mark.parametrize("edit", ["delta", "delta_and_test_delta", "epsilon"])
def test_edited_certificate_options_are_refused(tiny_map_path: Path, tmp_path: Path,
                                                edit: str) -> None:
    from tango_planner.io.mapfile import read_archive, write_archive
    from tango_planner.mapping import load_map

    meta, arrays = read_archive(tiny_map_path)
    arrays = dict(arrays)
    cert = meta["options"]["iris"]["certificate"]
    if edit.startswith("delta"):
        cert["delta"] = 1e-9
    else:
        cert["epsilon"] = 0.5 * cert["epsilon"]
    if edit == "delta_and_test_delta":  # the per-region levels edited to match as well
        arrays["cert_test_delta"] = np.full_like(arrays["cert_test_delta"],
                                                 1e-9 / (cert["max_refinements"] + 1))
    edited = tmp_path / "edited.tmap"
    write_archive(edited, meta, arrays)  # every checksum recomputed
    with pytest.raises(MapFormatError, match="certificate") as info:
        load_map(edited)
    assert "\n" not in str(info.value)
    load_map(tiny_map_path)  # the original loads
