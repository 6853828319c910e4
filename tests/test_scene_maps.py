"""A map built in a scene: embedded, fingerprinted, reloaded, and every returned path re-checked."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.errors import MapFormatError
from tango_planner.io.mapfile import manifest_checksum
from tango_planner.mapping import BuildOptions, build_map, load_map, save_map
from tango_planner.robots import get_robot
from tango_planner.scenes import Box, Pose, Scene, Sphere

#: Small panda4 build (every stage runs, a few regions certified at ε = 0.05); the obstacles
#: are small (large world obstacles are the subject of ``tango bench mbm``).
OPTIONS = BuildOptions(bins=32, n_good=6000, n_bad=6000, n_seeds=10, n_obstacles=6000,
                       seeding="paper", epsilon=0.05, max_refinements=3, workers=1)


def _scene() -> Scene:
    return Scene((Sphere("ball", pose=Pose([0.45, 0.25, 0.45]), radius=0.07),
                  Box("plate", pose=Pose([-0.45, -0.3, 0.3]), size=[0.12, 0.12, 0.02])),
                 name="ball-and-plate")


@pytest.fixture(scope="module")
def scene_map(tmp_path_factory):
    robot = get_robot("panda4").with_scene(_scene())
    m = build_map(robot, OPTIONS, rng=3, progress=False)
    path = tmp_path_factory.mktemp("scene_maps") / "ball.tmap"
    save_map(m, path)
    return m, path


def test_map_embeds_and_reloads_the_scene(scene_map, capsys):
    m, path = scene_map
    back = load_map(path)
    assert back.robot.scene == _scene() and m.robot.scene == _scene()
    info = back.info()
    assert info["scene"]["n_objects"] == 2
    assert info["scene"]["sha256"] == _scene().fingerprint()
    q = np.random.default_rng(0).uniform(back.robot.lower, back.robot.upper, size=(2000, 4))
    np.testing.assert_array_equal(back.robot.in_collision(q), m.robot.in_collision(q))
    assert back.robot.world_collision(q).any()
    with zipfile.ZipFile(path) as zf:
        meta = json.loads(zf.read("manifest.json"))["meta"]
    assert meta["robot"]["scene"]["fingerprint"] == _scene().fingerprint()
    # tango info shows it
    assert main(["info", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["scene"]["objects"] == ["ball", "plate"]
    assert main(["info", str(path)]) == 0
    assert "ball-and-plate: 2 objects (1 box, 1 sphere)" in capsys.readouterr().out


def _edited(path, out, edit):
    with zipfile.ZipFile(path) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    manifest = json.loads(entries.pop("manifest.json"))
    edit(manifest["meta"]["robot"])
    manifest["manifest_sha256"] = manifest_checksum(manifest)  # checksums made consistent
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("manifest.json", json.dumps(manifest).encode())
        for name, data in entries.items():
            zf.writestr(name, data)
    return out


def test_edited_scene_in_a_map_is_refused(scene_map, tmp_path):
    _, path = scene_map

    def shrink(robot):
        robot["scene"]["objects"][0]["radius"] = 0.01  # the ball, fingerprint kept

    with pytest.raises(MapFormatError, match=r"scene.*fingerprint mismatch"):
        load_map(_edited(path, tmp_path / "edited.tmap", shrink))


def _set(key, value):
    def edit(robot):
        node = robot
        for k in key[:-1]:
            node = node[k]
        node[key[-1]] = value
    return edit


@pytest.mark.parametrize(("edit", "match"), [
    (_set(("scene",), [1, 2]), "scene"),
    (_set(("scene",), {"objects": []}), "fingerprint"),
    (_set(("scene", "objects", 0, "type"), "cone"), "unknown type 'cone'"),
    (_set(("scene", "objects", 0, "radius"), -1.0), "radius"),
    (_set(("scene", "objects", 1, "quaternion"), [0, 0, 0, 3]), "norm"),
    (_set(("scene", "version"), 9), "version"),
])
def test_hostile_scene_in_a_map_is_one_line(scene_map, tmp_path, edit, match):
    _, path = scene_map
    with pytest.raises(MapFormatError, match=match) as info:
        load_map(_edited(path, tmp_path / "hostile.tmap", edit))
    assert "\n" not in str(info.value)


def test_every_returned_path_passes_the_scene_recheck(scene_map):
    from tango_planner.planning.session import plan
    from tango_planner.planning.verify import densify, verify_path

    m, _ = scene_map
    robot = m.robot
    rng = np.random.default_rng(8)
    q = rng.uniform(robot.lower, robot.upper, size=(400, 4))
    safe = q[m.safe_set(q)]
    # endpoints on both sides of the objects: pairs of safe configurations far apart in joint 1
    pairs = [(a, b) for a, b in zip(safe[0::2], safe[1::2], strict=False)
             if abs(a[0] - b[0]) > 1.0][:6]
    assert len(pairs) >= 4
    n_ok = 0
    for a, b in pairs:
        res = plan(m, a, b)
        if not res.success:
            continue
        n_ok += 1
        pts = densify(res.waypoints, 0.005)
        assert verify_path(pts, m.safe_set).ok
        assert not robot.world_collision(pts).any()
        assert not robot.world_collision(res.trajectory.positions).any()
    assert n_ok >= 2
    # an endpoint in the ball: the unsafe-endpoint status names the object
    inside = q[robot.world_collision(q) & ~robot.self_collision(q)
               & robot.within_limits(q)]
    assert inside.size
    res = plan(m, inside[0], pairs[0][1])
    assert not res.success and res.status == "start_unsafe"
    assert "collides with the scene" in res.message
    assert any(name in res.message for name in ("ball", "plate"))


def test_escape_attaches_an_endpoint_no_connector_reaches(scene_map, monkeypatch):
    """Connectors are made to fail from the endpoint itself (as in a pocket of the scene): the
    endpoint is attached by an escape move, the returned path starts with that polyline, and it
    passes the independent re-check against the scene."""
    from tango_planner.planning.plan import PlanningWorkspace
    from tango_planner.planning.session import plan
    from tango_planner.planning.verify import densify, verify_path

    m, _ = scene_map
    robot = m.robot
    rng = np.random.default_rng(11)
    q = rng.uniform(robot.lower, robot.upper, size=(3000, 4))
    q = q[m.safe_set(q)]
    outside = [x for x in q if m.graph.containing(x).size == 0]
    assert len(outside) >= 5
    real = PlanningWorkspace._connector
    goal = m.regions[0].seed
    n_escaped = 0
    for x in outside[:10]:
        def connector(self, y, max_step, n_try=8, skip=0, _x=x):
            return None if np.array_equal(y, _x) else real(self, y, max_step, n_try, skip)

        monkeypatch.setattr(PlanningWorkspace, "_connector", connector)
        res = plan(m, x, goal)
        if not res.success or res.attached.get("start") != "escape":
            continue
        n_escaped += 1
        pts = densify(res.waypoints, 0.005)
        assert np.array_equal(res.waypoints[0], x)
        assert verify_path(pts, m.safe_set).ok
        assert not robot.world_collision(pts).any() and not robot.self_collision(pts).any()
        assert not robot.world_collision(res.trajectory.positions).any()
        # the first steps move the TCP ~1 cm each, not a long joint-space jump
        step = np.linalg.norm(np.diff(robot.tcp_position(res.waypoints[:3]), axis=0), axis=1)
        assert np.all(step < 0.02)
    assert n_escaped >= 2


def test_escape_distance_option(scene_map, capsys):
    """``--escape-distance`` reaches the planner (0 turns escape moves off); a bad value is exit 2
    with one line."""
    from tango_planner.planning.plan import PlanningWorkspace, PlanOptions

    m, path = scene_map
    ws = PlanningWorkspace(m)
    assert ws._can_escape(PlanOptions()) and not ws._can_escape(PlanOptions(escape_distance=0))
    assert ws._escape(m.regions[0].seed, PlanOptions(escape_distance=0)) is None
    a, b = m.regions[0].seed, m.regions[-1].seed
    fmt = ",".join
    capsys.readouterr()
    code = main(["plan", str(path), "--start", fmt(map(str, a)), "--goal", fmt(map(str, b)),
                 "--json", "--escape-distance", "0"])
    d = json.loads(capsys.readouterr().out)
    assert code == (0 if d["success"] else 1) and "escape" not in d["attached"].values()
    with pytest.raises(SystemExit) as exc:
        main(["plan", str(path), "--start", fmt(map(str, a)), "--goal", fmt(map(str, b)),
              "--escape-distance", "-1"])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert "escape-distance" in err[-1]
