"""Escape moves out of pockets of the scene, the tool frame they use, and the early-exit safety
check of segments (``SafeSet.all_safe``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tango_planner.bench.mbm_problems import find_problems
from tango_planner.bench.scene_checks import panda7
from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics.density import DensityOptions, make_density
from tango_planner.metrics.safety import SafeSet
from tango_planner.planning.escape import escape_directions, escape_path
from tango_planner.planning.plan import PlanOptions
from tango_planner.planning.verify import densify
from tango_planner.robots import get_robot
from tango_planner.scenes import load_scene

MBM = Path(__file__).resolve().parents[1] / "data" / "mbm"


def _safe_set(robot, tau: float = 0.05) -> SafeSet:
    return SafeSet(make_density(robot, DensityOptions(gamma=0.1)), tau=tau)


# ----------------------------------------------------------------------------- all_safe
def test_all_safe_equals_the_full_classification():
    robot = get_robot("panda4")
    ss = _safe_set(robot, tau=0.3)
    rng = np.random.default_rng(4)
    q = rng.uniform(robot.lower, robot.upper, size=(3000, 4))
    flags = ss(q)
    assert flags.any() and not flags.all()
    safe = q[flags]
    for n in (1, 5, 32, 33, 100, 700):
        block = safe[:n]
        assert ss.all_safe(block)
        for pos in sorted({0, n // 3, n - 1}):  # one unsafe row anywhere is found
            bad = block.copy()
            bad[pos] = q[~flags][0]
            assert not ss.all_safe(bad)
            assert not ss.all_safe(bad, stride=3)
    assert ss.all_safe(safe[:200], stride=1)
    # first_all_safe: the first array, in order, whose rows are all safe (brute force)
    unsafe = q[~flags]
    arrays = [np.vstack([safe[:40], unsafe[:1]]), unsafe[:3], safe[40:45], safe[45:400],
              safe[:2]]
    truth = next(i for i, a in enumerate(arrays) if ss(a).all())
    assert truth == 2 and ss.first_all_safe(arrays) == truth
    assert ss.first_all_safe(arrays[:2]) is None and ss.first_all_safe([]) is None
    assert ss.first_all_safe([arrays[0], arrays[3]], stride=4) == 1
    with pytest.raises(ConfigError, match="stride"):
        ss.all_safe(safe[:10], stride=0)
    with pytest.raises(InputError):
        ss.all_safe(np.zeros((3, 5)))


# ----------------------------------------------------------------------------- tool frame
def test_tool_frame_matches_pinocchio():
    """Position, tool axis (the TCP frame's z axis) and the 6-D Jacobian against pinocchio's
    frame Jacobian in the LOCAL_WORLD_ALIGNED convention."""
    pin = pytest.importorskip("pinocchio")
    from tango_planner.robots.urdf import PANDA_TCP_FRAME, panda_files

    robot = panda7(0.04)
    model = pin.buildModelFromUrdf(str(panda_files()[0]))
    fingers = [model.getJointId(n) for n in ("panda_finger_joint1", "panda_finger_joint2")]
    reduced = pin.buildReducedModel(model, fingers, pin.neutral(model))
    data = reduced.createData()
    fid = reduced.getFrameId(PANDA_TCP_FRAME)
    rng = np.random.default_rng(2)
    for _ in range(6):
        q = rng.uniform(robot.lower, robot.upper)
        pos, axis, jac = robot.kinematics.tool_frame(q)
        pin.forwardKinematics(reduced, data, q)
        pin.updateFramePlacements(reduced, data)
        ref = pin.computeFrameJacobian(reduced, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(pos, data.oMf[fid].translation, atol=1e-12)
        np.testing.assert_allclose(axis, data.oMf[fid].rotation[:, 2], atol=1e-12)
        np.testing.assert_allclose(jac, ref, atol=1e-12)
    with pytest.raises(InputError):
        robot.kinematics.tool_frame(np.zeros(6))


def test_escape_directions():
    names = [n for n, _ in escape_directions(np.array([1.0, 0.0, 0.0]))]
    assert names == ["retreat", "up", "retreat+up"]
    for _, d in escape_directions(np.array([0.6, 0.0, 0.8])):
        assert np.linalg.norm(d) == pytest.approx(1.0)
    # a tool pointing straight up: retreating is going down, retreat+up cancels out
    assert [n for n, _ in escape_directions(np.array([0.0, 0.0, 1.0]))] == ["retreat", "up"]
    assert [n for n, _ in escape_directions(np.zeros(3))] == ["up"]
    # a tool pointing down (a grasp into a box): retreating is going up, walked once
    assert [n for n, _ in escape_directions(np.array([0.05, 0.0, -1.0]) / np.hypot(0.05, 1))
            ] == ["retreat"]
    with pytest.raises(ConfigError, match="escape_distance"):
        PlanOptions(escape_distance=-0.1)


# ----------------------------------------------------------------------------- escape moves
def _shelf_problem():
    pr = find_problems(MBM, ["bookshelf_tall"], limit=2)[1]  # a grasp inside a shelf
    robot = panda7(0.04).with_scene(load_scene(pr.scene_file))
    return robot, pr.goal


def _independent_check(robot, ss, pts):
    """Limits, self-collision, the scene and p, each by its own call."""
    assert robot.within_limits(pts).all()
    assert not robot.self_collision(pts).any()
    assert not robot.world_collision(pts).any()
    assert (ss.density(pts) >= ss.tau).all()


def test_escape_retreats_along_the_tool_axis_out_of_a_shelf():
    robot, x = _shelf_problem()
    ss = _safe_set(robot)
    assert ss(x[None])[0]
    kin = robot.kinematics
    p0, axis0, _ = kin.tool_frame(x)

    def entry(q):  # "a region" 9 cm back from the grasp
        return q if np.linalg.norm(kin.tool_frame(q)[0] - p0) >= 0.09 else None

    out = escape_path(x, kin.tool_frame, robot.lower, robot.upper, ss, entry, distance=0.3,
                      max_step=0.005)
    assert out is not None
    path, name = out
    assert name == "retreat" and np.array_equal(path[0], x)
    _independent_check(robot, ss, densify(path, 0.005))
    tcp = robot.tcp_position(path)
    move = tcp[-1] - tcp[0]
    assert 0.09 <= np.linalg.norm(move) <= 0.125  # asked every 3 cm of travel
    assert np.dot(move / np.linalg.norm(move), -axis0) > 0.99  # straight back
    axis1 = kin.tool_frame(path[-1])[1]
    assert np.arccos(np.clip(np.dot(axis0, axis1), -1, 1)) < 0.05  # orientation held


def test_escape_without_an_entry_walks_safely_and_gives_up():
    """No entry is ever accepted: every configuration offered is safe (independent check), at
    most one per 3 cm of each direction's travel, and the answer is None."""
    robot, x = _shelf_problem()
    ss = _safe_set(robot)
    asked: list[np.ndarray] = []

    def entry(q):
        asked.append(q.copy())
        return None

    assert escape_path(x, robot.kinematics.tool_frame, robot.lower, robot.upper, ss, entry,
                       distance=0.3, max_step=0.005) is None
    assert 0 < len(asked) <= 3 * 10
    _independent_check(robot, ss, np.array(asked))


def test_escape_blocked_at_once_in_the_cage():
    """MBM cage 0007's grasp in the cage of problem 0001 (the multi-query scene; in its own
    scene the grasp collides): the first 1 cm step of every direction hits the cage's side
    panels, so no entry is ever asked for and there is no escape."""
    probs = find_problems(MBM, ["cage"], limit=7)
    pr = probs[6]
    assert pr.number == 7
    robot = panda7(0.04).with_scene(load_scene(probs[0].scene_file))
    ss = _safe_set(robot)
    assert ss(pr.goal[None])[0]
    asked: list[np.ndarray] = []
    out = escape_path(pr.goal, robot.kinematics.tool_frame, robot.lower, robot.upper, ss,
                      lambda q: asked.append(q) or q, distance=0.3, max_step=0.005)
    assert out is None and not asked


def test_no_escape_without_a_scene_or_when_disabled(tiny_map):
    from tango_planner.planning.plan import PlanningWorkspace

    ws = PlanningWorkspace(tiny_map)  # planar, no scene
    x = tiny_map.regions[0].seed
    assert ws._escape(x, PlanOptions()) is None
    assert not ws._can_escape(PlanOptions())
