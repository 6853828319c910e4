"""Robot–world collision: exactness, the pre-filter, pickling, and the safe set downstream."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.robots import RobotSpec, get_robot, load_robot
from tango_planner.scenes import Box, Cylinder, Mesh, Pose, Scene, Sphere, load_scene

#: The MotionBenchMaker problems shipped with the repository (data/mbm, licences there).
MBM = Path(__file__).resolve().parents[1] / "data" / "mbm" / "panda"

TETRA_V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def mixed_scene() -> Scene:
    """One object of each type, placed where the Panda reaches."""
    rot = [0.0, 0.3826834323650898, 0.0, 0.9238795325112867]  # 45° about y
    return Scene((
        Box("block", pose=Pose([0.5, 0.0, 0.3], rot), size=[0.1, 0.4, 0.2]),
        Cylinder("post", pose=Pose([0.0, 0.5, 0.4], [0.7071067811865476, 0, 0, 0.7071067811865476]),
                 radius=0.05, length=0.5),
        Sphere("ball", pose=Pose([-0.4, -0.3, 0.6]), radius=0.12),
        Mesh("tetra", pose=Pose([0.3, -0.5, 0.2]), vertices=TETRA_V, faces=TETRA_F,
             scale=[0.3, 0.3, 0.3]),
    ), name="mixed")


@pytest.fixture(scope="module")
def panda7():
    return get_robot("panda7")


@pytest.fixture(scope="module")
def scenes():
    out = {"mixed": mixed_scene()}
    for sc in ("table_pick", "bookshelf_small", "cage"):
        out[sc] = load_scene(MBM / sc / "scene0001.yaml")
    return out


def _boundary_configs(world, lo, hi, rng, n_pairs=60, iters=14):
    """Configurations within ~1e-4 rad of a contact, by bisection between free and colliding."""
    q = rng.uniform(lo, hi, size=(1500, lo.size))
    hit = world.in_collision_exact(q)
    free, coll = q[~hit], q[hit]
    if len(free) == 0 or len(coll) == 0:
        return np.zeros((0, lo.size))
    a = free[rng.integers(0, len(free), n_pairs)]
    b = coll[rng.integers(0, len(coll), n_pairs)]
    for _ in range(iters):
        m = 0.5 * (a + b)
        c = world.in_collision_exact(m)
        a = np.where(c[:, None], a, m)
        b = np.where(c[:, None], m, b)
    return np.vstack([a, b])


def test_prefilter_never_hides_a_collision(panda7, scenes):
    rng = np.random.default_rng(11)
    for name, scene in scenes.items():
        world = panda7.with_scene(scene).world
        q = rng.uniform(panda7.lower, panda7.upper, size=(2500, 7))
        q = np.vstack([q, _boundary_configs(world, panda7.lower, panda7.upper, rng)])
        exact = world.in_collision_exact(q)
        maybe = world.maybe_colliding(q)
        assert exact.any() and (~exact).any(), name
        assert not np.any(exact & ~maybe), f"{name}: the filter hid {np.sum(exact & ~maybe)}"
        assert maybe.mean() < 0.9, f"{name}: the filter prunes nothing"  # it does prune
        assert np.array_equal(world.in_collision(q), exact)
        assert np.array_equal(world.in_collision_loop(q[:300]), exact[:300])


def test_world_batching_paths_agree(panda7, scenes):
    """Small batches (no filter), other chunks and threads, no filter at all: one answer."""
    from tango_planner.robots.world import WorldCollision

    world = panda7.with_scene(scenes["mixed"]).world
    rng = np.random.default_rng(23)
    q = rng.uniform(panda7.lower, panda7.upper, size=(700, 7))
    base = world.in_collision_exact(q)
    assert base.any() and (~base).any()
    small = np.concatenate([world.in_collision(q[s : s + 7]) for s in range(0, 700, 7)])
    np.testing.assert_array_equal(small, base)  # below min_filter_batch: straight to C++
    other = WorldCollision(panda7.collision, scenes["mixed"], n_threads=2, chunk=97)
    np.testing.assert_array_equal(other.in_collision(q), base)
    np.testing.assert_array_equal(other.in_collision_exact(q), base)
    other.filter = None  # no pre-filter: every configuration exact, maybe_colliding all True
    np.testing.assert_array_equal(other.in_collision(q), base)
    assert other.maybe_colliding(q[:5]).all()
    assert world.maybe_colliding(np.zeros((0, 7))).shape == (0,)
    hit = int(np.flatnonzero(base)[0])
    assert world.colliding_objects(q[hit]) and world.colliding_objects(q[~base][0]) == []


def test_world_batching_errors_and_empty_scene(panda7):
    from tango_planner.robots.world import WorldCollision

    for kwargs, msg in (({"n_threads": 0}, "n_threads"), ({"chunk": 0}, "chunk"),
                        ({"margin": -1.0}, "margin")):
        with pytest.raises(ConfigError, match=msg):
            WorldCollision(panda7.collision, mixed_scene(), **kwargs)
    empty = WorldCollision(panda7.collision, Scene())
    q = np.zeros((3, 7))
    assert empty.n_pairs == 0 and empty.n_objects == 0 and empty.pairs == ()
    for check in (empty.in_collision, empty.in_collision_exact, empty.in_collision_loop):
        out = check(q)
        assert out.shape == (3,) and not out.any()
    assert empty.colliding_objects(q[0]) == []
    world = panda7.with_scene(mixed_scene()).world
    with pytest.raises(InputError, match="shape"):
        world.in_collision(np.zeros((2, 4)))
    with pytest.raises(InputError, match="NaN"):
        world.in_collision_loop(np.full((1, 7), np.nan))
    with pytest.raises(InputError, match="shape"):
        world.colliding_objects(np.zeros(3))


def _independent(robot, scene, q):
    """Per-configuration world collision with pinocchio placements and hand-built coal shapes."""
    import coal
    import pinocchio as pin

    coll = robot.collision
    model, gmodel = coll.model, coll.geom_model
    data, gdata = model.createData(), pin.GeometryData(gmodel)
    shapes = []
    for o in scene.objects:
        x, y, z, w = o.pose.quaternion
        rot = pin.Quaternion(w, x, y, z).toRotationMatrix()  # Eigen order: w first
        tf = coal.Transform3s(rot, np.array(o.pose.position))
        if isinstance(o, Box):
            g = coal.Box(*o.size)
        elif isinstance(o, Cylinder):
            g = coal.Cylinder(o.radius, o.length)
        elif isinstance(o, Sphere):
            g = coal.Sphere(o.radius)
        else:
            g = coal.BVHModelOBBRSS()
            g.beginModel(len(o.faces), len(o.vertices))
            g.addVertices(o.vertices * o.scale)
            g.addTriangles(o.faces)
            g.endModel()
        shapes.append((g, tf))
    out = []
    for qi in q:
        pin.updateGeometryPlacements(model, data, gmodel, gdata, qi)
        hit = False
        for k, go in enumerate(gmodel.geometryObjects):
            if go.parentJoint == 0:
                continue
            m = gdata.oMg[k]
            tf_r = coal.Transform3s(m.rotation, m.translation)
            for g, tf in shapes:
                res = coal.CollisionResult()
                if coal.collide(go.geometry, tf_r, g, tf, coal.CollisionRequest(), res):
                    hit = True
        out.append(hit)
    return np.array(out)


def test_world_collision_matches_an_independent_check(panda7, scenes):
    rng = np.random.default_rng(5)
    for name, scene in scenes.items():
        robot = panda7.with_scene(scene)
        q = rng.uniform(panda7.lower, panda7.upper, size=(600, 7))
        flags = robot.world_collision(q)
        pick = np.concatenate([np.flatnonzero(flags)[:8], np.flatnonzero(~flags)[:8]])
        assert flags[pick].sum() >= 3, name
        np.testing.assert_array_equal(_independent(robot, scene, q[pick]), flags[pick])
        # names of what is hit
        i = int(np.flatnonzero(flags)[0])
        objs = robot.colliding_objects(q[i])
        assert objs and set(objs) <= set(scene.names)
        assert any(b == f"scene:{objs[0]}" for _, b in robot.colliding_pairs(q[i]))


def test_in_collision_is_self_or_world(panda7, scenes):
    robot = panda7.with_scene(scenes["mixed"])
    q = np.random.default_rng(2).uniform(panda7.lower, panda7.upper, size=(3000, 7))
    self_c = panda7.in_collision(q)
    world_c = robot.world_collision(q)
    np.testing.assert_array_equal(robot.in_collision(q), self_c | world_c)
    np.testing.assert_array_equal(robot.self_collision(q), self_c)
    assert world_c.any() and (world_c & ~self_c).any()
    assert not panda7.world_collision(q).any() and panda7.scene is None and panda7.world is None
    assert robot.scene == scenes["mixed"] and robot.describe()["scene"]["n_objects"] == 4
    assert robot.with_scene(None).scene is None
    assert np.array_equal(robot.with_scene(None).in_collision(q), self_c)


def test_pickling_and_spec_carry_the_scene(panda7, scenes):
    robot = panda7.with_scene(scenes["mixed"])
    back = pickle.loads(pickle.dumps(robot))
    assert back.scene == robot.scene and back.spec == robot.spec
    q = np.random.default_rng(4).uniform(panda7.lower, panda7.upper, size=(500, 7))
    np.testing.assert_array_equal(back.in_collision(q), robot.in_collision(q))
    d = robot.spec.to_dict()
    assert "scene" in d and "scene" not in panda7.spec.to_dict()
    spec = RobotSpec.from_dict(d)
    assert spec == robot.spec and hash(spec) == hash(robot.spec) and spec != panda7.spec
    again = load_robot(spec, require_fingerprints=True)
    np.testing.assert_array_equal(again.in_collision(q), robot.in_collision(q))
    d["scene"]["objects"][0]["size"][0] = 0.5  # edited without a new fingerprint
    with pytest.raises(ConfigError, match="fingerprint mismatch"):
        RobotSpec.from_dict(d)


def test_scene_errors(panda7):
    with pytest.raises(ConfigError, match="no collision geometry"):
        get_robot("planar3").with_scene(mixed_scene())
    # a table the robot stands on touches its fixed base: recorded, not a collision
    table = Scene((Box("table", pose=Pose([0.3, 0.0, -0.02]), size=[1.0, 1.0, 0.04]),))
    stands = panda7.with_scene(table)
    assert stands.world.base_contacts and stands.world.base_contacts[0][1] == "table"
    assert not stands.world_collision(np.zeros((1, 7)))[0]
    assert panda7.with_scene(mixed_scene()).world.base_contacts == ()
    with pytest.raises(InputError, match="expects a Scene"):
        panda7.with_scene("table.yaml")  # type: ignore[arg-type]
    empty = panda7.with_scene(Scene())
    assert not empty.world_collision(np.zeros((3, 7))).any()


# ------------------------------------------------------------------------------ the safe set
@pytest.fixture(scope="module")
def wall_case():
    """panda4 with a ball on the straight path between two free configurations."""
    from tango_planner.metrics import DensityOptions, make_density
    from tango_planner.metrics.safety import make_safe_set

    base = get_robot("panda4")
    qa = np.array([-1.0, 0.3, 0.0, -1.8])
    qb = np.array([1.0, 0.3, 0.0, -1.8])
    qm = 0.5 * (qa + qb)
    centre = base.tcp_position(qm[None])[0]
    scene = Scene((Sphere("ball", pose=Pose(centre), radius=0.08),), name="ball")
    robot = base.with_scene(scene)
    density = make_density(robot, DensityOptions(gamma=0.1))
    safe = make_safe_set(density, tau=1e-6)
    safe_free = make_safe_set(make_density(base, DensityOptions(gamma=0.1)), tau=1e-6)
    return robot, safe, safe_free, qa, qb, qm


def test_safe_set_and_verification_reject_a_path_through_the_scene(wall_case):
    from tango_planner.planning.verify import densify, verify_path

    robot, safe, safe_free, qa, qb, qm = wall_case
    rep = safe.classify(np.vstack([qa, qb, qm]))
    np.testing.assert_array_equal(rep.safe, [True, True, False])
    np.testing.assert_array_equal(rep.world_collides, [False, False, True])
    np.testing.assert_array_equal(rep.collides, rep.world_collides)
    pts = densify(np.vstack([qa, qb]), 0.005)
    assert verify_path(pts, safe_free).ok  # ground truth: only the ball is in the way
    check = verify_path(pts, safe)
    assert not check.ok and check.reason == "world_collision"
    assert robot.colliding_objects(check.point) == ["ball"]


@pytest.mark.parametrize("kind", ["ompl", "optimal"])
def test_baseline_validity_checkers_see_the_scene(wall_case, kind):
    from tango_planner.baselines.ompl_objectives import DensityObjectivePlanner, OptimalOptions
    from tango_planner.baselines.ompl_planners import OmplOptions, OmplPlanner
    from tango_planner.planning.verify import densify, verify_path

    _, safe, safe_free, qa, qb, qm = wall_case

    def make(s):
        if kind == "ompl":
            return OmplPlanner(s, OmplOptions(planner="rrtconnect", time_limit=5.0,
                                              resolution=0.01))
        return DensityObjectivePlanner(s, OptimalOptions(planner="rrtstar", time_limit=0.5))

    for s, expect in ((safe, False), (safe_free, True)):
        p = make(s)
        si = p._si
        a, b, m = si.allocState(), si.allocState(), si.allocState()
        a[0:4], b[0:4], m[0:4] = list(qa), list(qb), list(qm)
        assert si.isValid(m) is expect
        assert si.isValid(a) and si.isValid(b)
        assert si.checkMotion(a, b) is expect
    if kind == "ompl":
        res = make(safe).plan(qa, qb, rng=0)
        assert res.success
        # the planner checks motions at 0.01 rad: the returned path is safe at that spacing
        assert np.all(safe(densify(res.waypoints, 0.01)))
        assert verify_path(densify(res.waypoints, 0.01), safe).ok


def test_fallback_plans_around_the_scene(wall_case):
    from tango_planner.planning.fallback import FallbackOptions, rrt_connect
    from tango_planner.planning.verify import densify, verify_path

    robot, safe, _, qa, qb, _ = wall_case
    res = rrt_connect(safe, qa, qb, FallbackOptions(time_limit_s=5.0), max_step=0.005)
    assert res.success, res.message
    assert verify_path(densify(res.waypoints, 0.005), safe).ok
    assert not robot.world_collision(densify(res.waypoints, 0.005)).any()


def test_scene_is_drawn_in_the_view(panda7):
    from tango_planner.viz.meshcat_view import scene_obstacles

    scene = Scene((*mixed_scene().objects, Box("shelf/0", pose=Pose([1, 0, 0]), size=[1, 2, 3])))
    obs = scene_obstacles(scene)
    assert [o.name for o in obs] == ["scene-block", "scene-post", "scene-ball", "scene-shelf_0"]
    assert [o.shape for o in obs] == ["box", "cylinder", "sphere", "box"]
    assert obs[1].size == (0.05, 0.5) and obs[2].size == (0.12,)
    pose = np.asarray(obs[0].pose).reshape(4, 4)
    np.testing.assert_allclose(pose[:3, :3], scene["block"].pose.rotation)
    np.testing.assert_allclose(pose[:3, 3], [0.5, 0.0, 0.3])


def test_cli_build_scene_errors(tmp_path, capsys):
    from tango_planner.cli import main

    out = str(tmp_path / "m.tmap")
    assert main(["build", "planar3", "--scene", str(tmp_path / "none.yaml"), "-o", out]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "scene file" in err and "does not exist" in err
    (tmp_path / "s.yaml").write_text("objects:\n  - {name: b, type: box, size: [1, 1, 1]}\n")
    assert main(["build", "planar3", "--scene", str(tmp_path / "s.yaml"), "-o", out]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "no collision geometry" in err
    (tmp_path / "bad.yaml").write_text("objects:\n  - {name: b, type: box, size: [1, 0, 1]}\n")
    assert main(["build", "panda4", "--scene", str(tmp_path / "bad.yaml"), "-o", out]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "box 'b'" in err
    assert not (tmp_path / "m.tmap").exists()


def test_finger_opening_decides_grasp_goals(panda7):
    """MotionBenchMaker goals are grasps: they collide with closed fingers, not with open ones."""
    import yaml

    from tango_planner.robots.urdf import make_panda

    open7 = make_panda(7, finger_opening=0.04)
    assert open7.spec.params == (("finger_opening", 0.04),) and not panda7.spec.params
    assert dict(open7.locked)["panda_finger_joint1"] == 0.04
    assert load_robot(open7.spec) is not panda7
    assert pickle.loads(pickle.dumps(open7)).locked == open7.locked
    for k in ("0001", "0002", "0003"):
        req = yaml.safe_load((MBM / "table_pick" / f"request{k}.yaml").read_text())
        goal = {c["joint_name"]: c["position"]
                for c in req["goal_constraints"][0]["joint_constraints"]}
        q = np.array([goal[n] for n in panda7.joint_names])
        scene = load_scene(MBM / "table_pick" / f"scene{k}.yaml")
        closed, opened = panda7.with_scene(scene), open7.with_scene(scene)
        assert closed.world_collision(q)[0] and not opened.in_collision(q)[0]
        hit = {g for g, _ in closed.world.colliding_objects(q)}
        assert hit and all("finger" in g for g in hit)
    with pytest.raises(ConfigError, match="finger_opening"):
        make_panda(7, finger_opening=0.05)
    with pytest.raises(ConfigError, match="unknown parameter"):
        load_robot(RobotSpec("planar3", params=(("finger_opening", 0.01),)))


def test_concurrent_callers_get_the_serial_answers_on_their_own_scratch(panda7, scenes):
    """No lock and no shared scratch: threads checking at once give the one-thread answers."""
    import threading

    robot = panda7.with_scene(scenes["mixed"])
    rng = np.random.default_rng(7)
    batches = [rng.uniform(robot.lower, robot.upper, size=(300, robot.dof)) for _ in range(4)]
    expected = [(robot.collision.in_collision_loop(q), robot.world.in_collision_loop(q))
                for q in batches]
    got: dict[int, tuple[np.ndarray, np.ndarray, object, object]] = {}

    def work(i: int) -> None:
        for _ in range(3):
            self_hit = robot.collision.in_collision(batches[i])
            world_hit = robot.world.in_collision(batches[i])
        # the scratch objects themselves (held, so no id is reused by a later thread)
        got[i] = (self_hit, world_hit, robot.collision._scratch(), robot.world._scratch())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i, (self_exp, world_exp) in enumerate(expected):
        assert np.array_equal(got[i][0], self_exp)
        assert np.array_equal(got[i][1], world_exp)
    assert len({id(got[i][2]) for i in got}) == 4  # one scratch per thread
    assert len({id(got[i][3]) for i in got}) == 4
    assert any(e[0].any() for e in expected) and any(e[1].any() for e in expected)
