"""URDF robots: batched kinematics and self-collision cross-checked against plain pinocchio/coal."""

from __future__ import annotations

import json
import pickle
import xml.etree.ElementTree as ET
from typing import Any

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from tango_planner.errors import ConfigError, InputError  # noqa: E402
from tango_planner.robots import RobotSpec, get_robot, load_robot  # noqa: E402
from tango_planner.robots.collision import (  # noqa: E402
    PinocchioCollision,
    _segment_d2_lower,
    bounding_capsule,
)
from tango_planner.robots.kinematics import SerialChainKinematics  # noqa: E402
from tango_planner.robots.urdf import (  # noqa: E402
    PANDA_ACCELERATION_LIMITS,
    load_urdf_robot,
    make_panda,
    panda_files,
    read_srdf_state,
)

TCP = "panda_hand_tcp"
FINGERS = {"panda_finger_joint1": 0.0, "panda_finger_joint2": 0.0}


# ------------------------------------------------------------------ independent pinocchio reference
class Reference:
    """A pinocchio model built here from the raw files, independently of the library."""

    def __init__(self, n_active: int) -> None:
        urdf, srdf, share = panda_files()
        full = pin.buildModelFromUrdf(str(urdf))
        geom = pin.buildGeomFromUrdf(full, str(urdf), pin.COLLISION, package_dirs=[str(share)])
        geom.addAllCollisionPairs()
        pin.removeCollisionPairs(full, geom, str(srdf))
        pin.loadReferenceConfigurations(full, str(srdf))
        q_ref = full.referenceConfigurations["default"].copy()
        q_ref[7:] = 0.0  # fingers locked at 0
        lock = [full.getJointId(f"panda_joint{i}") for i in range(n_active + 1, 8)]
        lock += [full.getJointId(f) for f in FINGERS]
        self.q_ref = q_ref
        self.model, self.geom = pin.buildReducedModel(full, geom, lock, q_ref)
        objs = self.geom.geometryObjects
        rigid = [  # copy the indices: the pair objects are views into a vector we shrink
            (int(p.first), int(p.second)) for p in self.geom.collisionPairs
            if objs[p.first].parentJoint == objs[p.second].parentJoint
        ]
        for a, b in rigid:
            self.geom.removeCollisionPair(pin.CollisionPair(a, b))
        self.data = self.model.createData()
        self.gdata = pin.GeometryData(self.geom)
        self.fid = self.model.getFrameId(TCP)

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        return np.array([
            pin.computeFrameJacobian(
                self.model, self.data, qi, self.fid, pin.LOCAL_WORLD_ALIGNED
            )[:3]
            for qi in q
        ])

    def tcp(self, q: np.ndarray) -> np.ndarray:
        out = []
        for qi in q:
            pin.forwardKinematics(self.model, self.data, qi)
            pin.updateFramePlacements(self.model, self.data)
            out.append(self.data.oMf[self.fid].translation.copy())
        return np.array(out)

    def collides(self, q: np.ndarray) -> np.ndarray:
        return np.array([
            pin.computeCollisions(self.model, self.data, self.geom, self.gdata, qi, False)
            for qi in q
        ])


@pytest.fixture(scope="module")
def panda4() -> Any:
    return get_robot("panda4")


@pytest.fixture(scope="module")
def panda7() -> Any:
    return get_robot("panda7")


@pytest.fixture(scope="module")
def ref4() -> Reference:
    return Reference(4)


@pytest.fixture(scope="module")
def ref7() -> Reference:
    return Reference(7)


def _uniform(robot: Any, n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(robot.lower, robot.upper, size=(n, robot.dof))


# ------------------------------------------------------------------ kinematics
@pytest.mark.parametrize("which", ["4", "7"])
def test_jacobian_and_tcp_match_pinocchio(which: str, request: pytest.FixtureRequest) -> None:
    robot = request.getfixturevalue(f"panda{which}")
    ref = request.getfixturevalue(f"ref{which}")
    q = _uniform(robot, 1500, seed=11)
    jac = robot.jacobian(q)
    assert jac.shape == (1500, 3, robot.dof)
    np.testing.assert_allclose(jac, ref.jacobian(q), rtol=0, atol=1e-10)
    np.testing.assert_allclose(robot.tcp_position(q), ref.tcp(q), rtol=0, atol=1e-10)


def test_chunking_does_not_change_results(panda4: Any) -> None:
    q = _uniform(panda4, 1000, seed=3)
    kin = panda4.kinematics
    small = SerialChainKinematics(kin.joints, kin.tcp_translation, chunk=7)
    pos, jac = kin.forward(q)
    # Same operations on arrays of other lengths, or on scalars (the small-batch path): equal
    # up to a few ulps of the magnitude (vectorised libm kernels may round differently on
    # another CPU, so no bit-equality is asserted across paths).
    ulps = 8 * np.finfo(np.float64).eps

    def close(a: Any, b: Any) -> None:
        np.testing.assert_allclose(a, b, rtol=ulps, atol=ulps * float(np.max(np.abs(b))))

    close(small.jacobian(q), jac)
    np.testing.assert_array_equal(pos, kin.tcp_position(q))  # one code path, same call
    np.testing.assert_array_equal(jac, kin.jacobian(q))
    for j in range(0, 40, 3):
        close(kin.jacobian(q[j : j + 3]), jac[j : j + 3])
        close(kin.tcp_position(q[j : j + 1]), pos[j : j + 1])


def test_generic_chain_with_unaligned_and_prismatic_joints() -> None:
    """A synthetic chain (tilted revolute axes, prismatic joints, odd placements) vs pinocchio."""
    rng = np.random.default_rng(5)
    model = pin.Model()
    parent = 0
    joints = [
        pin.JointModelRX(),
        pin.JointModelRevoluteUnaligned(np.array([0.3, -0.5, 0.8]) / np.sqrt(0.98)),
        pin.JointModelPZ(),
        pin.JointModelRY(),
        pin.JointModelPrismaticUnaligned(np.array([1.0, 2.0, -1.0]) / np.sqrt(6.0)),
        pin.JointModelRZ(),
    ]
    for k, jm in enumerate(joints):
        rot = pin.rpy.rpyToMatrix(*rng.uniform(-np.pi, np.pi, 3))
        placement = pin.SE3(rot, rng.normal(size=3) * 0.2)
        parent = model.addJoint(parent, jm, placement, f"j{k}")
        model.addJointFrame(parent)
    model.addFrame(pin.Frame("tool", parent, pin.SE3(np.eye(3), np.array([0.1, -0.05, 0.2])),
                             pin.FrameType.OP_FRAME))
    kin = SerialChainKinematics.from_pinocchio(model, "tool")
    q = rng.uniform(-2.0, 2.0, size=(500, model.nq))
    data = model.createData()
    fid = model.getFrameId("tool")
    ref_j = np.array([
        pin.computeFrameJacobian(model, data, qi, fid, pin.LOCAL_WORLD_ALIGNED)[:3] for qi in q
    ])
    ref_p = []
    for qi in q:
        pin.framesForwardKinematics(model, data, qi)
        ref_p.append(data.oMf[fid].translation.copy())
    pos, jac = kin.forward(q)
    np.testing.assert_allclose(jac, ref_j, rtol=0, atol=1e-10)
    np.testing.assert_allclose(pos, np.array(ref_p), rtol=0, atol=1e-10)


def test_kinematics_rejects_bad_shapes(panda4: Any) -> None:
    with pytest.raises(InputError, match=r"shape \(n, 4\)"):
        panda4.kinematics.jacobian(np.zeros((3, 5)))
    with pytest.raises(InputError):
        panda4.kinematics.tcp_position(np.zeros(4))


# ------------------------------------------------------------------ collision
def test_back_ends_implement_the_protocols(panda4: Any) -> None:
    from tango_planner.robots import CollisionModel, Kinematics

    assert isinstance(panda4.kinematics, Kinematics) and panda4.kinematics.n_task == 3
    assert isinstance(panda4.collision, CollisionModel)
    assert panda4.in_collision(np.zeros((0, 4))).shape == (0,)
    assert panda4.jacobian(np.zeros((0, 4))).shape == (0, 3, 4)


def test_pair_counts(panda4: Any, panda7: Any, ref4: Reference) -> None:
    assert panda4.collision.n_pairs == 36
    assert len(ref4.geom.collisionPairs) == 36
    assert panda7.collision.n_pairs == 44
    names = {g.name for g in ref4.geom.geometryObjects}
    assert all(a in names and b in names for a, b in panda4.collision.pairs)


def test_collision_equals_plain_coal_loop(panda4: Any, ref4: Reference) -> None:
    q = _uniform(panda4, 3000, seed=2026)
    ours = panda4.in_collision(q)
    expected = ref4.collides(q)
    assert 60 < expected.sum() < 300  # about 5 % of uniform samples collide
    np.testing.assert_array_equal(ours, expected)


def test_collision_panda7_equals_plain_loop(panda7: Any, ref7: Reference) -> None:
    q = _uniform(panda7, 1000, seed=7)
    expected = ref7.collides(q)
    assert expected.any() and not expected.all()
    np.testing.assert_array_equal(panda7.in_collision(q), expected)


def test_collision_independent_of_threads_and_chunks(panda4: Any) -> None:
    coll = panda4.collision
    q = _uniform(panda4, 1500, seed=9)
    base = coll.in_collision(q)
    other = PinocchioCollision(coll.model, coll.geom_model, n_threads=2, chunk=101)
    np.testing.assert_array_equal(other.in_collision(q), base)
    filtered = PinocchioCollision(
        coll.model, coll.geom_model, kinematics=coll.kinematics, n_threads=2, chunk=333
    )
    np.testing.assert_array_equal(filtered.in_collision(q), base)
    small = np.concatenate([coll.in_collision(q[s : s + 5]) for s in range(0, 200, 5)])
    np.testing.assert_array_equal(small, base[:200])  # small batches bypass the filter
    np.testing.assert_array_equal(coll.in_collision_loop(q[:300]), base[:300])


def test_filter_is_conservative_and_useful(panda4: Any, ref4: Reference) -> None:
    coll = panda4.collision
    assert coll.filter is not None and not coll.filter.unfiltered_pairs
    q = _uniform(panda4, 4000, seed=12)
    maybe = coll.filter.maybe_colliding(q)
    colliding = ref4.collides(q)
    assert np.all(maybe[colliding])  # never skips a colliding configuration
    assert maybe.mean() < 0.2  # and proves most configurations free (about 9-11 % pass)
    np.testing.assert_array_equal(coll.in_collision_exact(q), colliding)


def test_bounding_capsules_contain_their_geometry(panda4: Any) -> None:
    import coal

    for obj in panda4.collision.geom_model.geometryObjects:
        cap = bounding_capsule(obj)
        assert cap is not None
        g = obj.geometry
        if isinstance(g, coal.Box):
            h = np.asarray(g.halfSide)
            pts = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
        else:
            pts = np.asarray(g.vertices())
        pts = pts @ np.asarray(obj.placement.rotation).T + np.asarray(obj.placement.translation)
        d = cap.b - cap.a
        t = np.clip((pts - cap.a) @ d / max(d @ d, 1e-300), 0, 1)
        dist = np.linalg.norm(pts - (cap.a + t[:, None] * d), axis=1)
        assert dist.max() <= cap.radius + 1e-12, obj.name


def test_segment_distance_lower_bound_against_brute_force() -> None:
    rng = np.random.default_rng(4)
    n = 400
    p1, p2 = rng.normal(size=(3, n)), rng.normal(size=(3, n))
    d1, d2 = rng.normal(size=(3, n)), rng.normal(size=(3, n))
    d2[:, :50] = d1[:, :50] * rng.uniform(-2, 2, 50) + 1e-9 * rng.normal(size=(3, 50))  # parallel
    s = np.linspace(0, 1, 301)
    for l1_scale, l2_scale in ((1.0, 1.0), (0.0, 1.0), (1.0, 0.0)):
        e1, e2 = d1 * l1_scale, d2 * l2_scale
        bounds = _segment_d2_lower(
            p1.T, e1.T, np.sum(e1 * e1, axis=0), p2.T, e2.T, np.sum(e2 * e2, axis=0)
        )
        for j in range(0, n, 7):
            a = p1[:, j] + s[:, None] * e1[:, j]
            b = p2[:, j] + s[:, None] * e2[:, j]
            brute = np.min(np.sum((a[:, None, :] - b[None, :, :]) ** 2, axis=2))
            # a lower bound (up to round-off) that is tight (grid step ~3e-3 of the length)
            assert bounds[j] <= brute + 1e-12
            assert np.sqrt(brute) - np.sqrt(bounds[j]) < 2e-2


def test_known_colliding_and_free_configurations(panda4: Any) -> None:
    folded = np.array([0.0, 1.0, 0.0, -3.0])  # hand folded back onto the base
    pairs = panda4.colliding_pairs(folded)
    assert ("panda_link0_0", "panda_hand_0") in pairs
    assert panda4.in_collision(folded[None])[0]
    ready = np.array([0.0, -0.785398, 0.0, -2.35619])  # SRDF default pose
    assert panda4.colliding_pairs(ready) == []
    assert not panda4.in_collision(ready[None])[0]


def test_colliding_pairs_rejects_wrong_size(panda4: Any) -> None:
    with pytest.raises(InputError):
        panda4.collision.colliding_pairs(np.zeros(3))
    with pytest.raises(InputError):
        panda4.collision.in_collision(np.full((2, 4), np.nan))


# ------------------------------------------------------------------ model facts
def test_locked_values_are_srdf_default(panda4: Any) -> None:
    _, srdf, _ = panda_files()
    state = read_srdf_state(srdf)
    locked = panda4.locked_dict
    for j in ("panda_joint5", "panda_joint6", "panda_joint7"):
        assert locked[j] == state[j]
    assert locked["panda_joint6"] == pytest.approx(np.pi / 2, abs=1e-4)
    assert locked["panda_joint7"] == pytest.approx(np.pi / 4, abs=1e-6)
    assert locked["panda_finger_joint1"] == 0.0 and locked["panda_finger_joint2"] == 0.0


def test_limits_equal_urdf(panda7: Any) -> None:
    urdf, _, _ = panda_files()
    root = ET.parse(urdf).getroot()
    lims = {j.get("name"): j.find("limit") for j in root.findall("joint")}
    for i, name in enumerate(panda7.joint_names):
        lim = lims[name]
        assert lim is not None
        assert panda7.lower[i] == float(lim.get("lower", "nan"))
        assert panda7.upper[i] == float(lim.get("upper", "nan"))
        assert panda7.velocity_limits[i] == float(lim.get("velocity", "nan"))
    np.testing.assert_array_equal(panda7.acceleration_limits, PANDA_ACCELERATION_LIMITS)
    assert panda7.tcp_frame == TCP


def test_builtin_spec_and_pickle(panda4: Any) -> None:
    assert panda4.spec.kind == "builtin" and panda4.spec.name == "panda4"
    assert load_robot(panda4.spec) is panda4
    again = pickle.loads(pickle.dumps(panda4))
    assert again.name == "panda4" and again.locked == panda4.locked


@pytest.fixture(scope="module")
def custom() -> Any:
    urdf, srdf, share = panda_files()
    return load_urdf_robot(
        urdf, srdf, tcp_frame="panda_link8",
        locked={"panda_joint7": 0.3, "panda_joint6": None, **FINGERS},
        name="panda5", package_dirs=[share], acceleration_limits={"panda_joint2": 5.0},
    )


def test_custom_urdf_robot_spec_round_trip(custom: Any) -> None:
    assert custom.dof == 5 and custom.spec.kind == "urdf"
    assert custom.locked_dict["panda_joint6"] == 1.5707
    assert custom.acceleration_limits[1] == 5.0 and custom.acceleration_limits[0] == 10.0
    rebuilt = load_robot(custom.spec)
    assert rebuilt is not custom
    for attr in ("name", "joint_names", "locked", "tcp_frame", "spec"):
        assert getattr(rebuilt, attr) == getattr(custom, attr)
    for attr in ("lower", "upper", "velocity_limits", "acceleration_limits"):
        np.testing.assert_array_equal(getattr(rebuilt, attr), getattr(custom, attr))
    assert isinstance(rebuilt.collision, PinocchioCollision)
    assert isinstance(custom.collision, PinocchioCollision)
    assert rebuilt.collision.pairs == custom.collision.pairs
    q = _uniform(custom, 200, seed=1)
    np.testing.assert_array_equal(rebuilt.jacobian(q), custom.jacobian(q))
    np.testing.assert_array_equal(rebuilt.in_collision(q), custom.in_collision(q))
    via_json = RobotSpec.from_dict(json.loads(json.dumps(custom.spec.to_dict())))
    assert via_json == custom.spec and load_robot(via_json) is rebuilt
    unpickled = pickle.loads(pickle.dumps(custom))
    assert unpickled.spec == custom.spec
    np.testing.assert_array_equal(unpickled.jacobian(q), custom.jacobian(q))


# ------------------------------------------------------------------ error paths
def _load(**kw: Any) -> Any:
    urdf, srdf, _ = panda_files()
    args: dict[str, Any] = dict(
        tcp_frame=TCP, locked={"panda_joint5": None, "panda_joint6": None, "panda_joint7": None,
                               **FINGERS},
        name="t", collision=False,
    )
    args.update(kw)
    return load_urdf_robot(args.pop("urdf", urdf), args.pop("srdf", srdf), **args)


def test_error_unknown_tcp_frame() -> None:
    with pytest.raises(ConfigError, match=r"unknown TCP frame 'gripper'.*panda_hand_tcp"):
        _load(tcp_frame="gripper")


def test_error_unknown_locked_joint() -> None:
    with pytest.raises(ConfigError, match=r"unknown locked joint.*panda_joint9.*panda_joint1"):
        _load(locked={"panda_joint9": 0.0})


def test_error_missing_files(tmp_path: Any) -> None:
    with pytest.raises(ConfigError, match="URDF file not found"):
        _load(urdf=tmp_path / "nope.urdf")
    with pytest.raises(ConfigError, match="SRDF file not found"):
        _load(srdf=tmp_path / "nope.srdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name=")
    with pytest.raises(ConfigError, match="could not parse URDF"):
        _load(urdf=bad)


def test_error_locked_values() -> None:
    with pytest.raises(ConfigError, match="outside its URDF limits"):
        _load(locked={"panda_joint4": 0.5, **FINGERS})
    with pytest.raises(ConfigError, match="no value and no SRDF"):
        _load(srdf=None)
    with pytest.raises(ConfigError, match="no value in SRDF group_state"):
        _load(locked=["panda_finger_joint2"])
    with pytest.raises(ConfigError, match=r"no group_state 'home'.*default"):
        _load(srdf_state="home")


def test_error_active_joint_not_moving_tcp() -> None:
    with pytest.raises(ConfigError, match="panda_finger_joint1, panda_finger_joint2 do not move"):
        _load(locked=None)


def test_error_bad_limits() -> None:
    with pytest.raises(ConfigError, match="expected 4 values"):
        _load(velocity_limits=[1.0, 2.0])
    with pytest.raises(ConfigError, match="must be finite and > 0"):
        _load(acceleration_limits=[1.0, 2.0, 0.0, 1.0])
    with pytest.raises(ConfigError, match="unknown joint"):
        _load(acceleration_limits={"panda_joint7": 1.0})
    with pytest.raises(ConfigError, match="n_active must be 4 or 7"):
        make_panda(5)


def test_no_collision_model_when_disabled() -> None:
    robot = _load()
    assert robot.collision is None
    assert not robot.in_collision(np.array([[0.0, 1.0, 0.0, -3.0]]))[0]


@pytest.mark.parametrize("margin", [-1e-3, float("nan"), True, "1"])
def test_collision_margin_checked_with_or_without_kinematics(panda4: Any, margin: Any) -> None:
    coll = panda4.collision
    for kin in (None, coll.kinematics):
        with pytest.raises(ConfigError, match="margin"):
            PinocchioCollision(coll.model, coll.geom_model, kinematics=kin, margin=margin)
