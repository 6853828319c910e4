"""Robots from files: robot files (every error path), ``tango build --urdf``, the built-in UR5
(kinematics against pinocchio, limits and their sources), and an arm of example-robot-data from
a robot file alone, through the CLI, to a verified plan and a Meshcat page."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.errors import ConfigError
from tango_planner.robots import get_robot, load_robot
from tango_planner.robots.robot_file import (
    load_robot_file,
    read_robot_file,
    resolve_robot,
    robot_from_urdf_args,
)
from tango_planner.robots.urdf import (
    example_robot_data_share,
    gripper_joints,
    robot_urdf,
    ur5_files,
)

UR5_JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
              "wrist_2_joint", "wrist_3_joint"]
#: Tiny build budgets: every stage runs, in seconds.
TINY = ["--seed", "0", "--quiet", "--bins", "32", "--n-good", "3000", "--n-bad", "3000",
        "--n-seeds", "100", "--n-obstacles", "1000", "--max-regions", "20", "--epsilon", "0.1",
        "--max-failed-seeds", "20", "--max-refinements", "3", "--workers", "1"]


def _xarm_dir() -> Path:
    return example_robot_data_share() / "example-robot-data" / "robots" / "xarm_description"


def _write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def _ur5_file(tmp_path: Path, extra: str = "", name: str = "arm.yaml") -> Path:
    """A robot file for the shipped UR5 with paths relative to its own folder."""
    base = ur5_files()[2]
    link = tmp_path / "ur5"
    if not link.exists():
        link.symlink_to(base)
    return _write(tmp_path / name, "name: myur5\nurdf: ur5/ur5.urdf\nsrdf: ur5/ur5.srdf\n"
                                   "tcp: ee_link\npackage_dirs: [ur5]\n" + extra)


# ------------------------------------------------------------------------------ robot files
def test_a_robot_file_is_read_with_paths_relative_to_its_folder(tmp_path):
    path = _ur5_file(tmp_path, "joints: [shoulder_pan_joint, shoulder_lift_joint, "
                               "elbow_joint]\nlocked: {wrist_1_joint: -1.57}\nsrdf_state: home\n"
                               "limits:\n  velocity: {values: 3.14159, source: datasheet}\n"
                               "  acceleration: {values: [5, 5, 4], source: moveit}\n"
                               "  jerk: {values: {elbow_joint: 900}, source: our choice}\n")
    rf = read_robot_file(path)
    assert rf.urdf == (tmp_path / "ur5" / "ur5.urdf").resolve()
    assert rf.package_dirs == ((tmp_path / "ur5").resolve(),)
    assert rf.joints == ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint")
    assert rf.sources == {"position": "URDF", "velocity": "datasheet",
                          "acceleration": "moveit", "jerk": "our choice"}
    robot = rf.load()
    assert list(robot.joint_names) == UR5_JOINTS[:3]
    # the joints left out are locked: the file's value, else the SRDF state 'home'
    assert robot.locked_dict == {"wrist_1_joint": -1.57, "wrist_2_joint": 0.0,
                                 "wrist_3_joint": 0.0}
    np.testing.assert_allclose(robot.velocity_limits, 3.14159)
    np.testing.assert_allclose(robot.acceleration_limits, [5, 5, 4])
    np.testing.assert_allclose(robot.jerk_limits, [2500, 2500, 900])
    # the spec rebuilds the same robot without the robot file (what a map stores)
    again = load_robot(robot.spec, require_fingerprints=True)
    assert again.joint_names == robot.joint_names and again.locked == robot.locked
    np.testing.assert_array_equal(again.jerk_limits, robot.jerk_limits)
    assert resolve_robot(str(path)).spec == robot.spec


def _error(tmp_path: Path, text: str, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        load_robot_file(_write(tmp_path / "bad.yaml", text))


@pytest.mark.parametrize(("text", "match"), [
    ("name: a\n", "'tcp'"),
    ("tcp: ee_link\nurdf: ur5/ur5.urdf\n", "'name' must be a non-empty string"),
    ("name: a\ntcp: ee_link\n", "'urdf' must be a non-empty string"),
    ("name: a\ntcp: ee_link\nurdf: nope.urdf\n", "urdf file not found.*relative paths"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nsrdf: nope.srdf\n", "srdf file not found"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\npackage_dirs: [nope]\n",
     "package folder not found"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\ncolour: red\n", r"unknown key\(s\) colour"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nformat: urdf\n", "format must be"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\njoints: []\n", "joints must be a non-empty"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\njoints: [elbow_joint, elbow_joint]\n",
     "distinct"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\njoints: [elbow, wrist_1_joint]\n",
     r"unknown joint\(s\) elbow in joints; movable joints"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\njoints: [elbow_joint]\n"
     "locked: {elbow_joint: 0}\n", "both active"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlocked: {nope_joint: 0}\n",
     r"unknown locked joint\(s\) nope_joint"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlocked: {elbow_joint: 4.0}\n",
     "outside its URDF limits"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlocked: {elbow_joint: fast}\n",
     "must be a number"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlocked: [elbow_joint]\n",
     "has no value and no SRDF"),
    ("name: a\ntcp: tool_tip\nurdf: ur5/ur5.urdf\n", "unknown TCP frame 'tool_tip'"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlimits:\n  velocity: {values: 1}\n",
     "needs a 'source'"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlimits:\n  velocity: 1\n",
     "mapping with 'values' and 'source'"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlimits:\n  position: {values: 1, source: x}\n",
     r"unknown limit\(s\) position"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlimits:\n  velocity: {values: -1, source: x}\n",
     "must be finite and > 0"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlimits:\n"
     "  velocity: {values: [1, 2], source: x}\n", "expected 6 values"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\nlimits:\n"
     "  jerk: {values: {nope: 2}, source: x}\n", r"jerk_limits: unknown joint\(s\) nope"),
    ("name: a\ntcp: ee_link\nurdf: ur5/ur5.urdf\ncollision: maybe\n", "collision must be"),
    ("- a\n- b\n", "expected a mapping"),
    ("name: [unclosed\n", "not valid YAML|YAML"),
])
def test_robot_file_errors(tmp_path, text, match):
    _ur5_file(tmp_path)  # the ur5/ folder beside bad.yaml
    _error(tmp_path, text, match)


def test_missing_robot_file_and_unknown_names():
    with pytest.raises(ConfigError, match="robot file not found"):
        load_robot_file("/nonexistent/arm.yaml")
    with pytest.raises(ConfigError, match="robot file not found"):
        resolve_robot("nope/arm.yaml")
    with pytest.raises(ConfigError, match=r"unknown robot 'ur6'.*robot file"):
        resolve_robot("ur6")


def test_an_srdf_that_names_unknown_links_is_refused(tmp_path):
    urdf, srdf, base = ur5_files()
    text = srdf.read_text().replace('link1="base_link" link2="shoulder_link"',
                                    'link1="base_link" link2="shoulder_lnk"')
    bad = _write(tmp_path / "other.srdf", text)
    with pytest.raises(ConfigError, match=r"names link\(s\) shoulder_lnk that ur5.urdf does "
                                          "not have"):
        robot_from_urdf_args(str(urdf), str(bad), "ee_link", package_dirs=[str(base)])
    text = srdf.read_text().replace('<joint name="elbow_joint" value="0.0" />',
                                    '<joint name="elbow_jnt" value="0.0" />')
    bad = _write(tmp_path / "other2.srdf", text)
    with pytest.raises(ConfigError, match=r"joint\(s\) elbow_jnt"):
        robot_from_urdf_args(str(urdf), str(bad), "ee_link", package_dirs=[str(base)])


def test_urdf_arguments_errors(tmp_path):
    urdf, srdf, _ = ur5_files()
    with pytest.raises(ConfigError, match="--lock: expected JOINT=VALUE"):
        robot_from_urdf_args(str(urdf), str(srdf), "ee_link", lock=["=1"])
    with pytest.raises(ConfigError, match="--lock elbow_joint: expected a number"):
        robot_from_urdf_args(str(urdf), str(srdf), "ee_link", lock=["elbow_joint=x"])
    with pytest.raises(ConfigError, match="--joints"):
        robot_from_urdf_args(str(urdf), str(srdf), "ee_link", joints=",")
    with pytest.raises(ConfigError, match="both in --joints and --lock"):
        robot_from_urdf_args(str(urdf), str(srdf), "ee_link", joints="elbow_joint",
                             lock=["elbow_joint=0"])
    with pytest.raises(ConfigError, match="--package-dir: folder not found"):
        robot_from_urdf_args(str(urdf), None, "ee_link", package_dirs=[str(tmp_path / "x")])


def test_cli_robot_argument_errors(tmp_path, capsys):
    out = str(tmp_path / "m.tmap")
    assert main(["build", "-o", out]) == 2
    assert "give the robot once" in capsys.readouterr().err
    assert main(["build", "planar3", "--robot-file", "x.yaml", "-o", out]) == 2
    assert "got ROBOT, --robot-file" in capsys.readouterr().err
    assert main(["build", "planar3", "--tcp", "tip", "-o", out]) == 2
    assert "--tcp need --urdf" in capsys.readouterr().err
    assert main(["build", "--urdf", str(ur5_files()[0]), "-o", out]) == 2
    assert "--urdf needs --tcp" in capsys.readouterr().err
    assert main(["build", "ur5", "--finger-opening", "0.02", "-o", out]) == 2
    assert "--finger-opening applies to built-in robots with fingers" in capsys.readouterr().err


# --------------------------------------------------------------------------------- the UR5
def test_ur5_kinematics_match_pinocchio_on_the_full_urdf():
    """Batched TCP positions and Jacobians of the built-in ur5 against pinocchio's frame
    Jacobian on the unreduced model of the shipped URDF."""
    import pinocchio as pin

    robot = get_robot("ur5")
    assert list(robot.joint_names) == UR5_JOINTS and robot.tcp_frame == "ee_link"
    urdf, _, _ = ur5_files()
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    fid = model.getFrameId("ee_link")
    q = np.random.default_rng(3).uniform(robot.lower, robot.upper, size=(25, 6))
    jac, pos = robot.jacobian(q), robot.tcp_position(q)
    for i in range(q.shape[0]):
        pin.computeJointJacobians(model, data, q[i])
        pin.framesForwardKinematics(model, data, q[i])
        ref = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
        np.testing.assert_allclose(jac[i], ref, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(pos[i], data.oMf[fid].translation, rtol=1e-9, atol=1e-12)


def test_ur5_limits_and_their_sources():
    from tango_planner.robots import BUILTIN_ROBOTS
    from tango_planner.robots.urdf import UR5_LIMIT_SOURCES

    robot = get_robot("ur5")
    np.testing.assert_allclose(robot.lower, -np.pi, rtol=1e-8)  # the URDF's ±π
    np.testing.assert_allclose(robot.upper, np.pi, rtol=1e-8)
    np.testing.assert_allclose(robot.velocity_limits, np.pi)  # datasheet 180°/s, not 0.5
    np.testing.assert_allclose(robot.acceleration_limits, 5.0)
    np.testing.assert_allclose(robot.jerk_limits, 2500.0)
    assert robot.spec.kind == "builtin" and robot.spec.name == "ur5"
    assert {r for r, _ in robot.spec.fingerprints} == {"urdf", "srdf", "collision_meshes"}
    assert dict(BUILTIN_ROBOTS["ur5"].limit_sources) == UR5_LIMIT_SOURCES
    assert "180°/s" in UR5_LIMIT_SOURCES["velocity"]
    assert robot.collision is not None and robot.base_frame == "offset_link"
    # the home pose of the SRDF is free of self-collision; folded onto itself it is not
    assert not robot.in_collision(np.array([[0, -1.57, 0, -1.57, 0, 0]]))[0]
    assert robot.in_collision(np.array([[0, 0, 3.1, 0, 0, 0]]))[0]
    assert gripper_joints(robot) == ()
    assert robot_urdf(robot) == (str(ur5_files()[0]), [str(ur5_files()[2])])


def test_gripper_joints_are_the_locked_joints_off_the_tcp_chain():
    assert gripper_joints(get_robot("panda4")) == ("panda_finger_joint1", "panda_finger_joint2")
    assert gripper_joints(get_robot("planar3")) == ()


def test_cli_build_from_urdf_arguments_tiny_ur5(tmp_path, capsys):
    """``tango build --urdf --srdf --tcp --package-dir --joints --lock``: a 3-joint UR5 map
    in seconds; the map records the URDF robot and rebuilds it without the arguments."""
    urdf, srdf, base = ur5_files()
    out = tmp_path / "ur5-3.tmap"
    assert main(["build", "--urdf", str(urdf), "--srdf", str(srdf), "--tcp", "ee_link",
                 "--package-dir", str(base), "--joints",
                 "shoulder_pan_joint,shoulder_lift_joint,elbow_joint",
                 "--lock", "wrist_1_joint=-1.57", "--name", "ur5-3", "-o", str(out),
                 *TINY, "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["robot"] == "ur5-3" and info["dof"] == 3
    assert info["locked"] == {"wrist_1_joint": -1.57, "wrist_2_joint": 0.0,
                              "wrist_3_joint": 0.0}
    assert info["n_regions"] >= 1 and info["gamma"] == 0.1  # the rule's γ
    from tango_planner.mapping import load_map

    m = load_map(out)
    assert m.robot.spec.kind == "urdf" and m.robot.joint_names == tuple(UR5_JOINTS[:3])


# ------------------------------------------------------------- a new arm, robot file alone
def test_an_example_robot_data_arm_from_a_robot_file_alone(tmp_path, capsys):
    """The xArm 7 of example-robot-data, four joints active, described by one robot file:
    ``tango build FILE`` then ``tango plan MAP --view`` give a verified plan and a page."""
    from tango_planner.bench.scene_checks import free_and_safe
    from tango_planner.mapping import load_map
    from tango_planner.planning.verify import densify

    share = example_robot_data_share()
    xarm = _xarm_dir()
    rf = _write(tmp_path / "xarm4.yaml", f"""\
name: xarm4
urdf: {xarm / 'urdf' / 'xarm7.urdf'}
srdf: {xarm / 'srdf' / 'xarm7.srdf'}
tcp: link_eef
package_dirs: [{share}]
joints: [joint1, joint2, joint3, joint4]
limits:
  velocity: {{values: 3.14, source: "xarm7.urdf"}}
  acceleration: {{values: 10.0, source: "our choice"}}
""")
    out = tmp_path / "xarm4.tmap"
    assert main(["build", str(rf), "-o", str(out), *TINY]) == 0
    capsys.readouterr()
    m = load_map(out)
    assert m.robot.name == "xarm4" and m.robot.dof == 4
    assert m.robot.locked_dict == {"joint5": 0.0, "joint6": 0.0, "joint7": 0.0}
    assert m.graph.n_regions >= 2
    # start and goal: the seeds of the two regions farthest apart
    seeds = np.stack([r.seed for r in m.regions])
    d = np.linalg.norm(seeds[:, None] - seeds[None], axis=2)
    i, j = np.unravel_index(int(np.argmax(d)), d.shape)
    page = tmp_path / "plan.html"
    code = main(["plan", str(out), "--start", ",".join(map(repr, seeds[i].tolist())), "--goal",
                 ",".join(map(repr, seeds[j].tolist())), "--json", "--view", str(page)])
    res = json.loads(capsys.readouterr().out)
    assert code == 0 and res["success"], res["message"]
    w = np.array(res["waypoints"])
    np.testing.assert_allclose(w[0], seeds[i], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(w[-1], seeds[j], rtol=1e-9, atol=1e-12)
    # ground truth: the exact coal checks and the true density at 0.005 rad along the path
    free, safe = free_and_safe(densify(w, 0.005), m.robot, m.safe_set)
    assert free.all() and safe.all()
    html = page.read_text()
    assert "meshcat" in html.lower() and len(html) > 10_000
