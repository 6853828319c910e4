"""`tango bench mbm --protocol own-scene|cell`: the cell's clutter generator and the harness."""

from __future__ import annotations

import itertools
import warnings
from pathlib import Path

import numpy as np
import pytest

from tango_planner.bench.scene_cell import (
    LIFT,
    CellOp,
    CellOptions,
    apply_ops,
    cell_updates,
    support_surfaces,
)
from tango_planner.errors import ConfigError, InputError
from tango_planner.scenes import Box, Cylinder, Pose, Scene, load_scene

MBM = Path(__file__).resolve().parents[1] / "data" / "mbm" / "panda"
#: Fast options of the tiny robot-only panda7 map (a handful of regions).
TINY = {"bins": 16, "n_good": 2000, "n_bad": 2000, "n_seeds": 4, "n_obstacles": 2000,
        "seeding": "paper", "epsilon": 0.1, "max_refinements": 1, "workers": 1,
        "tt_max_rank": 8, "refine_samples": 500}


def _yaw(a: float) -> np.ndarray:
    return np.array([0.0, 0.0, np.sin(a / 2), np.cos(a / 2)])


@pytest.fixture(scope="module")
def robot():
    from tango_planner.bench.scene_checks import panda7

    return panda7(0.04)


@pytest.fixture(scope="module")
def problems():
    from tango_planner.bench.mbm_problems import find_problems

    return list(find_problems(MBM, ["table_pick"], limit=4))


def test_support_surfaces_are_upward_faces_of_large_boxes() -> None:
    table = Box("table", size=np.array([0.8, 1.2, 0.05]),
                pose=Pose(np.array([0.6, 0.1, 0.3]), _yaw(0.4)))
    wall = Box("wall", size=np.array([0.02, 1.0, 0.6]), pose=Pose(np.array([1.0, 0, 0.6])))
    tilted = Box("tilted", size=np.array([0.5, 0.5, 0.05]),
                 pose=Pose(np.array([0, 0.8, 0.3]), np.array([0.3, 0.0, 0.0, 0.954])))
    can = Cylinder("can", radius=0.3, length=0.1, pose=Pose(np.array([0, -1, 0.3])))
    s = support_surfaces(Scene((table, wall, tilted, can)))
    assert [x.owner for x in s] == ["table"]
    assert s[0].z == pytest.approx(0.325)
    assert sorted(s[0].half) == pytest.approx([0.4, 0.6])
    # the face's corners, rotated by the yaw, are on it; a point just outside is not
    corner = np.array([0.6, 0.1]) + 0.399 * np.array([np.cos(0.4), np.sin(0.4)])
    assert s[0].contains(corner) and not s[0].contains(corner + 0.01 * np.array(
        [np.cos(0.4), np.sin(0.4)]))


def _on_a_surface(obj, surfaces) -> bool:
    center, half = obj.local_box()  # in the object's frame (yaw only: z is up)
    bottom = obj.pose.position[2] + center[2] - half[2]
    radius = float(np.hypot(half[0], half[1])) if isinstance(obj, Box) else obj.radius
    return any(abs(bottom - (s.z + LIFT)) < 1e-9 and s.contains(obj.pose.position[:2], radius)
               for s in surfaces)


def test_cell_updates_place_clutter_on_surfaces_clear_of_the_robot(robot, problems) -> None:
    cell = load_scene(problems[0].scene_file)
    queries = [(p.start, p.goal) for p in problems]
    ups = cell_updates(cell, queries, robot, 3)
    surfaces = support_surfaces(cell)
    assert {s.owner for s in surfaces} == {"table_top"}
    scene = cell
    for (s, g), u in zip(queries, ups, strict=True):
        assert 1 <= len(u.clutter) <= 5
        clutter = [u.scene[n] for n in u.clutter]
        assert all(isinstance(o, (Box, Cylinder)) for o in clutter)
        assert all(_on_a_surface(o, surfaces) for o in clutter)
        # the cell's own objects are unchanged, first and in order
        assert u.scene.objects[:len(cell)] == cell.objects
        # exact check of the clutter against the robot at both endpoints
        clutter_only = robot.with_scene(Scene(tuple(clutter)))
        assert not np.any(clutter_only.in_collision(np.stack([s, g])))
        # the diffs applied in order give the intended scene
        scene = apply_ops(scene, u.ops)
        assert scene == u.scene
        assert sum(u.counts().values()) == len(u.ops) >= 1
        assert len({o.name for o in u.ops}) == len(u.ops)  # one op per id (a MoveIt diff)
    assert sum(u.counts()["move"] + u.counts()["remove"] for u in ups[1:]) >= 1
    # a moved object keeps its shape (MoveIt MOVE)
    for a, b in itertools.pairwise(ups):
        for op in b.ops:
            if op.op == "move":
                assert op.object.local_box()[1] == pytest.approx(a.scene[op.name].local_box()[1])
    again = cell_updates(cell, queries, robot, 3)
    assert [u.scene.fingerprint() for u in again] == [u.scene.fingerprint() for u in ups]
    other = cell_updates(cell, queries, robot, 4)
    assert [u.scene.fingerprint() for u in other] != [u.scene.fingerprint() for u in ups]


def test_an_object_without_room_is_left_out_not_an_error(robot, problems) -> None:
    """A cell whose queries leave too little room (here: one draw per placement) gives updates
    with fewer objects, each still the scene its ops make (held-out box 0011 raised before)."""
    cell = load_scene(problems[0].scene_file)
    queries = [(p.start, p.goal) for p in problems]
    ups = cell_updates(cell, queries, robot, 0, CellOptions(min_objects=5, max_objects=5,
                                                           max_tries=1))
    assert sum(u.n_unplaced for u in ups) >= 1
    scene = cell
    for u in ups:
        scene = apply_ops(scene, u.ops)
        assert scene == u.scene and len(u.clutter) <= 5
        assert len(u.clutter) == 5 or u.n_unplaced >= 1


def test_cell_errors(robot, problems) -> None:
    box = Box("b", size=np.array([0.1, 0.1, 0.1]))
    sc = Scene((box,))
    with pytest.raises(InputError):
        apply_ops(sc, [CellOp("add", "b", box)])
    with pytest.raises(InputError):
        apply_ops(sc, [CellOp("remove", "x")])
    with pytest.raises(InputError):
        apply_ops(sc, [CellOp("move", "b", None)])
    assert apply_ops(sc, [CellOp("remove", "b")]) == Scene()
    with pytest.raises(InputError, match="no box has an upward face"):
        cell_updates(sc, [(problems[0].start, problems[0].goal)], robot, 0)
    with pytest.raises(ConfigError):
        CellOptions(min_objects=3, max_objects=2)


@pytest.fixture(scope="module")
def tiny_map(robot):
    from tango_planner.mapping.build import build_map
    from tango_planner.mapping.options import BuildOptions

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return build_map(robot, BuildOptions(tau_quantile=0.05, **TINY), rng=0)


class _Planted:
    """A planner whose answer is a planted polyline (start → through the table → goal)."""

    mode = "planted"

    def __init__(self, cmap, via: np.ndarray) -> None:
        self.map, self.via = cmap, via

    def update(self, scene, ops=()) -> None:
        pass

    def query(self, start, goal, seed):
        from tango_planner.studies.planners import QueryOutcome

        return QueryOutcome(True, "solved", np.stack([start, self.via, goal]), 0.0, {})


def test_recheck_catches_a_planted_colliding_path(tiny_map, robot, problems) -> None:
    from tango_planner.bench.scene_protocols import measure_query

    pr = problems[0]
    scene = load_scene(pr.scene_file)
    in_scene = robot.with_scene(scene)
    rng = np.random.default_rng(0)
    q = rng.uniform(robot.lower, robot.upper, size=(400, robot.dof))
    via = q[in_scene.in_collision(q) & ~robot.in_collision(q)][0]
    rec = measure_query(_Planted(tiny_map, via), "planted", scene, Scene(), pr.start, pr.goal, 0,
                   1, 0.01, 0.005, {"protocol": "own-scene", "scenario": "table_pick",
                                    "problem": pr.id, "endpoint_p": 0.5, "diff": {}})
    assert rec.success and rec.collision_free is False and rec.safe is False

@pytest.mark.filterwarnings("ignore")
def test_harness_end_to_end_on_two_problems(tmp_path) -> None:
    from tango_planner.bench.scene_protocols import (
        SceneBenchOptions,
        run_scene_protocols,
        to_markdown,
    )

    opts = SceneBenchOptions(protocols=("own-scene", "cell"), scenarios=("table_pick",),
                             problems=2, time_limit=0.5, repeats=2, build=TINY)
    cache = tmp_path / "maps"
    res = run_scene_protocols(str(MBM), opts, cache_dir=str(cache))
    assert [p.suffix for p in cache.iterdir()] == [".tmap"]
    assert res["maps"]["panda7 (no scene)"]["n_regions"] >= 1
    recs = res["records"]
    assert {r["protocol"] for r in recs} == {"own-scene", "cell"}
    assert {r["planner"] for r in recs} == {"tango", "rrtconnect", "tango-short"}
    n_own = res["usability"]["table_pick"]["own_scene"]["usable"]
    assert n_own >= 1
    assert sum(r["protocol"] == "own-scene" for r in recs) == 3 * n_own
    for r in recs:
        assert r["update_time_s"] >= 0 and r["plan_time_s"] >= 0
        assert r["n_runs"] == (1 if r["planner"] == "rrtconnect" else 2)
        if r["success"]:
            assert r["collision_free"] is not None and np.isfinite(r["pdf_score"])
        if r["planner"] == "tango" and r["mode"] == "emulated" and r["success"]:
            assert r["collision_free"]  # verified in the scene before it counts
        if r["protocol"] == "own-scene":
            assert r["n_objects"] == len(load_scene(MBM / "table_pick" /
                                                    f"scene{r['problem'][-4:]}.yaml"))
    cell = [r for r in recs if r["protocol"] == "cell"]
    assert cell and all(sum(r["diff"].values()) >= 1 for r in cell)
    md = to_markdown(res)
    assert "## own-scene: one map per robot" in md and "| all | TANGO |" in md
    assert "| all | TANGO shortcut 0 |" in md
    # the length end is never longer than the graph path on the same problem
    by = {(r["protocol"], r["problem"], r["planner"]): r for r in recs}
    for (proto, prob, pl), r in by.items():
        other = by.get((proto, prob, "tango"))
        if pl == "tango-short" and r["success"] and other and other["success"] \
                and not r.get("fallback") and not other.get("fallback"):
            assert r["path_length"] <= other["path_length"] * (1 + 1e-9)
    assert "## cell:" in md


def test_ops_as_the_library_scene_diff(robot, problems) -> None:
    pytest.importorskip("tango_planner.scenes.diff")
    from tango_planner.bench.scene_cell import scene_diff

    cell = load_scene(problems[0].scene_file)
    scene = cell
    for u in cell_updates(cell, [(p.start, p.goal) for p in problems], robot, 5):
        scene = scene_diff(u.ops).apply(scene)
        assert scene == u.scene
