"""A map that serves any scene (issue 23): scenes given with the query, session scenes updated by
diffs, attached objects.

Ground truth: every returned path is re-checked independently, densely (≤ 0.005 rad) against its
own scene with ``robot.with_scene(scene)`` (self and world collision, limits, p ≥ τ); attached
shapes are checked against a brute-force pinocchio + coal loop; diff results against the
equivalent full scene.
"""

from __future__ import annotations

import itertools
import json
import math
from dataclasses import replace
from typing import Any

import numpy as np
import pytest

from answers import TIMINGS, assert_same, strip_timings
from tango_planner.cli import main
from tango_planner.errors import InputError
from tango_planner.mapping import load_map
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning import Planner
from tango_planner.planning.session import plan
from tango_planner.planning.verify import densify
from tango_planner.scenes import AttachedObject, Box, Cylinder, Pose, Scene, SceneDiff, Sphere

PANDA4_BUILD = ["--seed", "0", "--quiet", "--n-good", "4000", "--n-bad", "4000", "--n-seeds",
                "150", "--n-obstacles", "1000", "--max-regions", "15", "--epsilon", "0.05",
                "--max-failed-seeds", "15", "--workers", "1"]
#: Fewer, larger regions with many edges (12 regions, 56 edges on seed 0): cut repairs need
#: a graph with alternatives.
PANDA4_WIDE_BUILD = ["--seed", "0", "--quiet", "--n-good", "4000", "--n-bad", "4000",
                     "--n-seeds", "400", "--n-obstacles", "1000", "--max-regions", "60",
                     "--epsilon", "0.05", "--max-failed-seeds", "30", "--workers", "1"]
HELD = AttachedObject("panda_hand", (Box("held", [0.1, 0.1, 0.1], Pose([0.0, 0.0, 0.16])),))


@pytest.fixture(scope="module")
def panda4(tmp_path_factory):
    """(path, map) of a small robot-only panda4 map built here."""
    path = tmp_path_factory.mktemp("scenes") / "panda4.tmap"
    assert main(["build", "panda4", "-o", str(path), *PANDA4_BUILD]) == 0
    return path, load_map(path)


@pytest.fixture(scope="module")
def panda4_wide(tmp_path_factory):
    """A robot-only panda4 map with a well-connected graph (PANDA4_WIDE_BUILD)."""
    path = tmp_path_factory.mktemp("scenes") / "panda4-wide.tmap"
    assert main(["build", "panda4", "-o", str(path), *PANDA4_WIDE_BUILD]) == 0
    m = load_map(path)
    assert m.graph.n_edges >= 2 * len(m.regions)
    return m


def _recheck(m: Any, scene: Scene | None, waypoints: np.ndarray) -> None:
    """Independent dense re-check of a polyline in ``scene``: limits, p ≥ τ, no collision."""
    robot = m.robot.with_scene(scene)
    w = np.asarray(waypoints, dtype=np.float64)
    parts = [w[:1]]
    for a, b in itertools.pairwise(w):  # Euclidean steps ≤ 0.005 rad
        k = max(1, math.ceil(np.linalg.norm(b - a) / 0.005))
        parts.append(a + np.linspace(0.0, 1.0, k + 1)[1:, None] * (b - a))
    pts = np.vstack(parts)
    assert np.linalg.norm(np.diff(pts, axis=0), axis=1).max() <= 0.005 + 1e-12
    assert np.all(robot.within_limits(pts))
    assert not np.any(robot.in_collision(pts)), "the path collides with its scene"
    safe = SafeSet(density=replace(m.density, robot=robot), tau=m.safe_set.tau)
    assert np.all(safe.density(pts) >= m.safe_set.tau)


def _blocking_box(m: Any, s: np.ndarray, g: np.ndarray, path: np.ndarray, seed: int,
                  name: str, attached: tuple[AttachedObject, ...] = ()) -> Scene:
    """A seeded 10-cm box that the scene-free path passes through, away from start and goal
    (with ``attached`` shapes in the scene)."""
    rng = np.random.default_rng(seed)
    dense = densify(path, 0.005)
    for _ in range(2000):
        sc = Scene((Box(name, [0.1, 0.1, 0.1], Pose(rng.uniform([-0.6, -0.6, 0.05],
                                                                 [0.6, 0.6, 0.9]))),),
                   attached=attached)
        robot = m.robot.with_scene(sc)
        if not robot.in_collision(np.vstack([s, g])).any() and robot.in_collision(dense).any():
            return sc
    raise AssertionError("no blocking box found")


def _pair(m: Any) -> tuple[np.ndarray, np.ndarray]:
    return np.array(m.regions[0].seed), np.array(m.regions[-1].seed)


# ------------------------------------------------------------------------------- diffs
def test_diffs_give_the_fingerprint_of_the_full_scene():
    a = Box("a", [0.1, 0.2, 0.3], Pose([0.5, 0.0, 0.2]))
    b = Sphere("b", 0.05, Pose([0.3, 0.3, 0.3]))
    c = Cylinder("c", 0.04, 0.3, Pose([0.4, -0.3, 0.2]))
    base = Scene((a, b), name="cell")
    moved = Pose([0.6, 0.1, 0.2], [0.0, 0.0, 0.38268343, 0.92387953])
    got = SceneDiff(add=(c,), move=(("a", moved),), remove=("b",), attach=(HELD,)).apply(base)
    want = Scene((replace(a, pose=moved), c), name="cell", attached=(HELD,))
    assert got.fingerprint() == want.fingerprint() and got == want
    # the same diff as a MoveIt PlanningScene diff
    moveit = {"world": {"collision_objects": [
        {"id": "b", "operation": "REMOVE"},
        {"id": "c", "operation": 0, "primitives": [{"type": "cylinder", "dimensions": [0.3, 0.04]}],
         "primitive_poses": [{"position": [0.4, -0.3, 0.2]}]},
        {"id": "a", "operation": "MOVE", "pose": {"position": [0.6, 0.1, 0.2],
                                                  "orientation": [0, 0, 0.38268343, 0.92387953]}}]},
        "robot_state": {"attached_collision_objects": [{"link_name": "panda_hand", "object": {
            "id": "held", "primitives": [{"type": "box", "dimensions": [0.1, 0.1, 0.1]}],
            "primitive_poses": [{"position": [0, 0, 0.16]}]}}]}}
    assert SceneDiff.from_dict(moveit).apply(base) == want
    # detach gives back the scene without the attached object; the round trip keeps the value
    assert SceneDiff(detach=("held",)).apply(want) == Scene(want.objects, name="cell")
    assert SceneDiff(detach=("panda_hand",)).apply(want) == Scene(want.objects, name="cell")
    assert Scene.from_dict(json.loads(json.dumps(want.to_dict()))) == want
    # adding an existing name replaces it in place
    a2 = Box("a", [0.2, 0.2, 0.2], Pose([0.1, 0.1, 0.1]))
    assert SceneDiff(add=(a2,)).apply(base).objects == (a2, b)
    # a scene without attached objects keeps its fingerprint format (no "attached" key)
    assert "attached" not in base.to_dict()
    with pytest.raises(InputError, match="no such world object"):
        SceneDiff(remove=("nope",)).apply(base)
    with pytest.raises(InputError, match="cannot detach"):
        SceneDiff(detach=("nope",)).apply(base)
    with pytest.raises(InputError, match="unknown key"):
        SceneDiff.from_dict({"ad": []})


# ----------------------------------------------------------------------- attached objects
def _brute_in_collision(robot: Any, scene: Scene, q: np.ndarray) -> bool:
    """World collision at ``q`` by a plain pinocchio + coal loop over every pair."""
    import coal
    import pinocchio as pin

    coll = robot.collision
    model, gm = coll.model, coll.geom_model
    data, gd = model.createData(), pin.GeometryData(gm)
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    pin.updateGeometryPlacements(model, data, gm, gd)

    def tf(M: Any) -> Any:
        return coal.Transform3s(np.asarray(M.rotation), np.asarray(M.translation))

    def hit(g1: Any, M1: Any, g2: Any, M2: Any) -> bool:
        req = coal.CollisionRequest()  # pinocchio's settings (a touching pair, distance 0,
        req.enable_contact = False  # is a contact or not depending on them)
        req.num_max_contacts = 1
        return coal.collide(g1, tf(M1), g2, tf(M2), req, coal.CollisionResult()) > 0

    world = [(o.coal_geometry(), pin.SE3(o.pose.rotation, o.pose.position))
             for o in scene.objects]
    held = []
    for att in scene.attached:
        link = data.oMf[model.getFrameId(att.link)]
        held += [(o.coal_geometry(), link * pin.SE3(o.pose.rotation, o.pose.position),
                  set(att.touch_links)) for o in att.objects]
    for g, M, touch in held:
        if any(hit(g, M, w, Mw) for w, Mw in world):
            return True
        for k, go in enumerate(gm.geometryObjects):
            # robot geometry first, the order of the world model's pairs
            if model.frames[go.parentFrame].name not in touch and hit(go.geometry, gd.oMg[k],
                                                                        g, M):
                return True
    for k, go in enumerate(gm.geometryObjects):
        if go.parentJoint != 0 and any(hit(go.geometry, gd.oMg[k], w, Mw) for w, Mw in world):
            return True
    return False


def test_attached_shapes_collide_as_a_brute_force_check_says():
    from tango_planner.robots.registry import get_robot

    robot = get_robot("panda7")
    scene = Scene((Box("table", [0.6, 1.0, 0.04], Pose([0.6, 0.0, 0.1])),
                   Cylinder("post", 0.04, 0.6, Pose([0.4, 0.3, 0.3]))), attached=(HELD,))
    checked = robot.with_scene(scene)
    rng = np.random.default_rng(0)
    q = rng.uniform(robot.lower, robot.upper, size=(300, robot.dof))
    want = np.array([_brute_in_collision(robot, scene, x) for x in q])
    assert 0 < want.sum() < len(q)
    assert np.array_equal(checked.world.in_collision(q), want)
    # near contact: bisect free → colliding pairs to 2^-12 of their distance (~2e-3 rad; at
    # 2^-16, ~1e-4 rad, coal answers differently by call path, for robot-only pairs too)
    near = []
    for a, b in zip(q[~want][:40], q[want][:40], strict=False):
        for _ in range(12):
            mid = 0.5 * (a + b)
            a, b = (a, mid) if _brute_in_collision(robot, scene, mid) else (mid, b)
        near += [a, b]
    near_q = np.array(near)
    want_near = np.array([_brute_in_collision(robot, scene, x) for x in near_q])
    assert np.array_equal(checked.world.in_collision(near_q), want_near)
    # an attached shape hits the world where the arm alone is free
    arm_only = robot.with_scene(Scene(scene.objects))
    assert np.any(checked.world.in_collision(q) & ~arm_only.world.in_collision(q))
    with pytest.raises(InputError, match="no link"):
        robot.with_scene(Scene(attached=(AttachedObject("nope", HELD.objects),)))


# ------------------------------------------------------------------------- planning
def test_two_scenes_each_answer_rechecked_in_its_own(panda4):
    _, m = panda4
    s, g = _pair(m)
    free = plan(m, s, g)
    assert free.success and free.scene is None
    session = Planner(m)
    for seed, name in ((1, "box-a"), (2, "box-b")):
        sc = _blocking_box(m, s, g, free.waypoints, seed, name)
        res = session.plan(s, g, scene=sc)
        assert res.success, res.message
        assert res.scene is not None and res.scene["sha256"] == sc.fingerprint()
        assert res.scene["n_touched"] > 0 and res.scene["n_certified_regions"] < len(m.regions)
        _recheck(m, sc, res.waypoints)
        _recheck(m, sc, res.trajectory.positions)
        # the session's own scene is unchanged by a query's scene
        assert session.scene is None
    # an attached cube in the hand, in a scene with a blocking box
    sc = _blocking_box(m, s, g, free.waypoints, 3, "box-c", attached=(HELD,))
    res = session.plan(s, g, scene=sc)
    assert res.success, res.message
    assert res.scene["n_attached"] == 1 and res.scene["sha256"] == sc.fingerprint()
    _recheck(m, sc, res.waypoints)
    _recheck(m, sc, res.trajectory.positions)


def test_an_empty_scene_gives_the_scene_free_answer(panda4):
    _, m = panda4
    s, g = _pair(m)
    a = plan(m, s, g).to_json()
    b = plan(m, s, g, scene=Scene()).to_json()
    assert b["scene"]["sha256"] == Scene().fingerprint() and a["scene"] is None
    strip = TIMINGS | {"scene"}
    assert {k: v for k, v in a.items() if k not in strip} == \
        {k: v for k, v in b.items() if k not in strip}


def test_session_scene_updates(panda4):
    _, m = panda4
    session = Planner(m, warm=False)
    box = Box("box", [0.1, 0.1, 0.1], Pose([0.5, 0.0, 0.3]))
    session.update_scene({"add": [box.to_dict()]})
    assert session.scene == Scene((box,))
    session.update_scene(SceneDiff(move=(("box", Pose([0.4, 0.1, 0.3])),), attach=(HELD,)))
    assert session.scene == Scene((replace(box, pose=Pose([0.4, 0.1, 0.3])),), attached=(HELD,))
    with pytest.raises(InputError):
        session.update_scene({"remove": ["nope"]})
    session.update_scene({"remove": ["box"], "detach": ["held"]})
    assert session.scene == Scene()
    assert session.set_scene(None) is None


def test_five_entry_points_agree_in_a_scene(panda4, tmp_path, capsys):
    from fastapi.testclient import TestClient

    from tango_planner.service.app import create_app

    path, m = panda4
    s, g = _pair(m)
    sc = _blocking_box(m, s, g, plan(m, s, g).waypoints, 1, "box-a")
    scene_file = tmp_path / "scene.yaml"
    scene_file.write_text(json.dumps(sc.to_dict()))
    ref = plan(m, s, g, scene=sc).to_json()
    assert ref["success"] and ref["scene"]["sha256"] == sc.fingerprint()
    answers = {"Planner.plan()": Planner(m).plan(s, g, scene=sc).to_json()}
    text = [",".join(repr(float(v)) for v in x) for x in (s, g)]
    capsys.readouterr()
    main(["plan", str(path), "--start", text[0], "--goal", text[1], "--scene", str(scene_file),
          "--json"])
    answers["tango plan --scene"] = json.loads(capsys.readouterr().out)
    queries, results = tmp_path / "q.jsonl", tmp_path / "r.jsonl"
    queries.write_text(json.dumps({"id": 0, "start": s.tolist(), "goal": g.tolist(),
                                   "scene": sc.to_dict()}) + "\n"
                       + json.dumps({"id": 1, "start": s.tolist(), "goal": g.tolist(),
                                     "scene": str(scene_file)}) + "\n")
    main(["plan", str(path), "--queries", str(queries), "--out", str(results), "--force"])
    inline, by_file = (json.loads(x) for x in results.read_text().splitlines())
    answers["batch inline scene"], answers["batch scene file"] = inline, by_file
    with TestClient(create_app(Planner.from_file(path))) as client:
        r = client.post("/plan", json={"start": s.tolist(), "goal": g.tolist(),
                                       "scene": sc.to_dict()})
        assert r.status_code == 200
        answers["POST /plan scene"] = r.json()
        assert client.get("/scene").json()["scene"] is None
        put = client.put("/scene", json=sc.to_dict())
        assert put.status_code == 200 and put.json()["summary"]["sha256"] == sc.fingerprint()
        answers["PUT /scene + POST /plan"] = client.post(
            "/plan", json={"start": s.tolist(), "goal": g.tolist()}).json()
        patched = client.patch("/scene", json={"remove": ["box-a"]})
        assert patched.json()["summary"]["sha256"] == Scene().fingerprint()
        assert client.patch("/scene", json={"remove": ["box-a"]}).status_code == 422
        bad = client.post("/plan", json={"start": s.tolist(), "goal": g.tolist(),
                                         "scene": {"objects": [{"name": "x"}]}})
        assert bad.status_code == 422
    for name, got in answers.items():
        assert_same(strip_timings(ref), strip_timings(got, "id", "line", "written"), name)


def test_batch_scene_files_are_read_once_within_a_bound(monkeypatch):
    from tango_planner.cli import _scene

    reads: list[str] = []

    def fake(path, robot):
        reads.append(path)
        return Scene(name=path)

    monkeypatch.setattr(_scene, "scene_file", fake)
    files = _scene.SceneFiles(robot=None, max_files=2)
    for path in ("a", "b", "a", "c", "a", "b"):
        assert files.get(path).name == path
    # a and b cached; c evicts b (a was used more recently); b is read again at the end
    assert reads == ["a", "b", "c", "b"]
    assert files.get(None) is None
    with pytest.raises(InputError, match="scene file path or a scene object"):
        files.get(5)



def test_cli_files_of_a_scene_query_show_and_check_that_scene(panda4, tmp_path, capsys,
                                                               monkeypatch):
    """``tango plan --scene`` writes its --view and --trajectory for the query's scene: the view
    is drawn for the robot in that scene, and the exported samples are re-checked against it."""
    from tango_planner.planning import trajectory as trajectory_module
    from tango_planner.viz import meshcat_view

    seen: dict[str, Any] = {}
    draw, recheck = meshcat_view.write_view, trajectory_module.verify_executed

    def spy_view(path, robot, *args, **kwargs):
        seen["view"] = robot.scene
        return draw(path, robot, *args, **kwargs)

    def spy_check(traj, safe_set, *args, **kwargs):
        seen["check"] = safe_set.density.robot.scene
        return recheck(traj, safe_set, *args, **kwargs)

    monkeypatch.setattr(meshcat_view, "write_view", spy_view)
    monkeypatch.setattr(trajectory_module, "verify_executed", spy_check)
    path, m = panda4
    s, g = _pair(m)
    sc = _blocking_box(m, s, g, plan(m, s, g).waypoints, 1, "box-view")
    scene_file = tmp_path / "scene.yaml"
    scene_file.write_text(json.dumps(sc.to_dict()))
    text = [",".join(repr(float(v)) for v in x) for x in (s, g)]
    view, traj = tmp_path / "v.html", tmp_path / "t.csv"
    capsys.readouterr()
    assert main(["plan", str(path), "--start", text[0], "--goal", text[1], "--scene",
                 str(scene_file), "--view", str(view), "--trajectory", str(traj), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["scene"]["sha256"] == sc.fingerprint()
    assert seen["view"].fingerprint() == sc.fingerprint()
    assert seen["check"].fingerprint() == sc.fingerprint()
    assert view.stat().st_size > 0 and out["written"]["trajectory"]["checked"] > 0


# ------------------------------------------------------------------------- repairs in a scene
def _blocked_cases(m: Any, n: int) -> list[tuple[np.ndarray, np.ndarray, Scene]]:
    """``n`` seeded queries whose scene-free answer a 15-cm box blocks (endpoints free)."""
    from tango_planner.studies import random_pairs

    out = []
    for k, (s, g) in enumerate(random_pairs(m.safe_set, 4 * n, rng=11)):
        free = plan(m, s, g)
        if free.success and len(out) < n:
            try:
                out.append((s, g, _blocking_box(m, s, g, free.waypoints, 100 + k, f"b{k}")))
            except AssertionError:
                continue
    assert len(out) == n
    return out


def test_patch_fallback_replaces_only_the_blocked_stretches(panda4):
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.plan import PlanOptions

    _, m = panda4
    graph_only = Planner(m, PlanOptions(max_repairs=0, max_cuts=0,
                                        fallback=FallbackOptions(enabled=False)))
    patched = Planner(m, PlanOptions(max_repairs=0, max_cuts=0,
                                     fallback=FallbackOptions(variants=("patch",))))
    n_patched = 0
    for s, g, sc in _blocked_cases(m, 6):
        failed = graph_only.plan(s, g, scene=sc)
        res = patched.plan(s, g, scene=sc)
        if failed.status != "verification_failed":
            continue
        assert res.graph_status == "verification_failed"
        if not res.success:
            continue
        n_patched += 1
        assert res.fallback == "rrtconnect-patch"
        _recheck(m, sc, res.waypoints)
        _recheck(m, sc, res.trajectory.positions)
        # the answer starts along the failed graph path: its first stretch is kept
        dense = densify(failed.waypoints, 0.005)
        first_bad = int(np.argmax(m.robot.with_scene(sc).in_collision(dense)))
        assert first_bad > 0
        head = dense[: max(first_bad - 4, 1)]
        out = densify(res.waypoints, 0.005)
        d = np.min(np.linalg.norm(out[:, None, :] - head[None, ::10, :], axis=2), axis=0)
        assert d.max() <= 0.01
    assert n_patched >= 1, "no failed graph path was patched: the test shows nothing"


def test_cut_repairs_answer_queries_the_graph_alone_could_not(panda4_wide):
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.plan import PlanOptions

    m = panda4_wide
    no_fb = FallbackOptions(enabled=False)
    without = Planner(m, PlanOptions(max_repairs=0, max_cuts=0, fallback=no_fb))
    with_cuts = Planner(m, PlanOptions(max_repairs=0, max_cuts=12, fallback=no_fb))
    n_better = 0
    cases = _blocked_cases(m, 8)
    for s, g, sc in cases:
        a, b = without.plan(s, g, scene=sc), with_cuts.plan(s, g, scene=sc)
        if b.success:
            _recheck(m, sc, b.waypoints)
            assert b.fallback is None
            if not a.success:
                n_better += 1
                assert a.status == "verification_failed" and b.n_repairs >= 1
    # measured: 20 of 30 such queries answered with cuts against 1 without (seed 0)
    assert n_better >= len(cases) // 4, f"cuts turned only {n_better} failures into answers"


def test_a_view_derived_from_the_last_equals_the_view_from_scratch(panda4):
    from tango_planner.planning.scene_view import RegionSamples, scene_view

    _, m = panda4
    idx = RegionSamples.build(m, 32, 0)
    a = Box("a", [0.3, 0.3, 0.3], Pose([0.45, 0.0, 0.3]))
    b = Cylinder("b", 0.08, 0.5, Pose([0.0, 0.45, 0.25]))
    c = Sphere("c", 0.12, Pose([-0.35, -0.35, 0.5]))
    scenes = [Scene((a, b)), Scene((a, b, c)),                      # add
              Scene((replace(a, pose=Pose([0.4, 0.2, 0.35])), b, c)),  # move
              Scene((b, c)),                                        # remove
              Scene((b, c), attached=(HELD,)),                      # attach: from scratch
              Scene()]
    last = None
    n_derived = n_reused = 0
    for sc in scenes:
        full = scene_view(m, sc, idx)
        got = scene_view(m, sc, idx, base=last)
        n_derived += int(got.timings.get("derived", 0.0))
        if full.hit is not None:
            np.testing.assert_array_equal(got.hit, full.hit)
        assert got.touched == full.touched and got.dropped == full.dropped
        assert got.certified_regions == full.certified_regions
        np.testing.assert_array_equal(got.map.graph.edges, full.map.graph.edges)
        np.testing.assert_allclose(got.map.graph.centers, full.map.graph.centers, rtol=0,
                                   atol=1e-12)
        np.testing.assert_allclose(got.map.graph.radii, full.map.graph.radii, rtol=0,
                                   atol=1e-12)
        n_reused += int(got.timings.get("reused", 0.0) and 0 < got.timings["n_recut"]
                        < len(got.touched))
        for P, Q in zip(got.map.polytopes, full.map.polytopes, strict=True):
            np.testing.assert_allclose(P.A, Q.A, rtol=0, atol=1e-12)
            np.testing.assert_allclose(P.b, Q.b, rtol=0, atol=1e-12)
        last = got if got.hit is not None else last
    assert n_derived >= 3, "no view was derived: the test shows nothing"
    assert n_reused >= 1, "no derived view reused its base's edges: the test shows nothing"


def test_fallback_answers_are_shortcut_too(panda4):
    from tango_planner.planning.fallback import FallbackOptions
    from tango_planner.planning.plan import PlanOptions

    _, m = panda4
    fb = FallbackOptions(variants=("patch",))
    plain = Planner(m, PlanOptions(max_repairs=0, max_cuts=0, fallback=fb))
    short = Planner(m, PlanOptions(max_repairs=0, max_cuts=0, fallback=fb, shortcut=0.0))
    n_short = 0
    for s, g, sc in _blocked_cases(m, 6):
        a, b = plain.plan(s, g, scene=sc), short.plan(s, g, scene=sc)
        if not (a.success and b.success and a.fallback == "rrtconnect-patch"):
            continue
        _recheck(m, sc, b.waypoints)
        assert b.path_length <= a.path_length * (1 + 1e-9)
        if b.path_length < a.path_length * (1 - 1e-6):
            n_short += 1
            assert b.regions == () and "shortcut" in b.message
    assert n_short >= 1, "no fallback answer was shortened: the test shows nothing"
