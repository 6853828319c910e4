"""The Fetch (torso + arm, eight joints, a prismatic first joint) from its shipped robot file:
kinematics against pinocchio, limits and their sources, self-collision against coal, and its
MotionBenchMaker problems (data/mbm/fetch)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tango_planner.bench.mbm_problems import FETCH_ROBOT_FILE, bench_robot, find_problems
from tango_planner.robots.robot_file import load_robot_file

FETCH_JOINTS = ["torso_lift_joint", "shoulder_pan_joint", "shoulder_lift_joint",
                "upperarm_roll_joint", "elbow_flex_joint", "forearm_roll_joint",
                "wrist_flex_joint", "wrist_roll_joint"]
MBM_FETCH = Path(__file__).resolve().parents[1] / "data" / "mbm" / "fetch"


@pytest.fixture(scope="module")
def fetch():
    return load_robot_file(FETCH_ROBOT_FILE)


def test_fetch_robot_file_joints_limits_and_sources(fetch):
    assert fetch.dof == 8 and list(fetch.joint_names) == FETCH_JOINTS
    assert fetch.tcp_frame == "gripper_link"
    # the torso is prismatic: metres, not radians
    assert fetch.lower[0] == 0.0 and fetch.upper[0] == pytest.approx(0.38615)
    np.testing.assert_allclose(fetch.upper[[3, 5, 7]], np.pi, rtol=0, atol=1e-15)
    np.testing.assert_allclose(fetch.velocity_limits[:2], [0.1, 1.256])
    np.testing.assert_allclose(fetch.acceleration_limits[:2], [0.5, 10.0])
    assert bench_robot("fetch").joint_names == fetch.joint_names


def test_fetch_kinematics_match_pinocchio(fetch):
    """TCP positions and position Jacobians (including the prismatic column) against
    pinocchio's frame Jacobian on the shipped URDF."""
    import pinocchio as pin

    urdf = FETCH_ROBOT_FILE.parent / "fetch.urdf"
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    fid = model.getFrameId("gripper_link")
    q = np.random.default_rng(7).uniform(fetch.lower, fetch.upper, size=(20, 8))
    jac, pos = fetch.jacobian(q), fetch.tcp_position(q)
    idx = [model.joints[model.getJointId(n)].idx_q for n in FETCH_JOINTS]
    for i in range(q.shape[0]):
        qf = pin.neutral(model)
        qf[idx] = q[i]
        pin.computeJointJacobians(model, data, qf)
        pin.framesForwardKinematics(model, data, qf)
        ref = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
        vidx = [model.joints[model.getJointId(n)].idx_v for n in FETCH_JOINTS]
        np.testing.assert_allclose(jac[i], ref[:, vidx], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(pos[i], data.oMf[fid].translation, rtol=1e-9, atol=1e-12)
    # moving the torso up by d lifts the TCP by d (the prismatic axis is vertical)
    up = q.copy()
    up[:, 0] = np.minimum(q[:, 0] + 0.05, fetch.upper[0])
    np.testing.assert_allclose(fetch.tcp_position(up)[:, 2] - pos[:, 2], up[:, 0] - q[:, 0],
                               atol=1e-12)


def test_fetch_self_collision_agrees_with_coal(fetch):
    """The batched self-collision check (with its filters) against the exact check of every
    pair on random configurations."""
    q = np.random.default_rng(1).uniform(fetch.lower, fetch.upper, size=(300, 8))
    fast = fetch.self_collision(q)
    exact = fetch.collision.in_collision_exact(q)
    np.testing.assert_array_equal(fast, exact)
    assert 0 < exact.sum() < q.shape[0]  # both classes occur: the test shows something


def test_fetch_mbm_problems_are_read_with_the_robots_joints(fetch):
    probs = find_problems(MBM_FETCH, joints=fetch.joint_names)
    assert len(probs) == 7 * 20
    assert {p.scenario for p in probs} == {"bookshelf_small", "bookshelf_tall",
                                           "bookshelf_thin", "box", "cage", "table_pick",
                                           "table_under_pick"}
    q = np.vstack([np.vstack([p.start, p.goal]) for p in probs])
    assert fetch.within_limits(q).all()
