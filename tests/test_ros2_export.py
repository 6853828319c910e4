"""ROS 2 MCAP output: written with mcap-ros2-support, read back with mcap's reader and decoded
both by mcap-ros2-support and, independently, by rosbags with the official ROS 2 Humble message
definitions."""

from __future__ import annotations

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from tango_planner.errors import InputError
from tango_planner.io import ros2
from tango_planner.io.trajectory_export import joint_layout, sample_trajectory
from tango_planner.planning.plan import PlanOptions
from tango_planner.planning.session import plan
from tango_planner.robots import get_robot

HUMBLE = get_typestore(Stores.ROS2_HUMBLE)


@pytest.fixture(scope="module")
def sampled(tiny_map):
    from tango_planner.studies.pairs import random_pairs

    s, g = random_pairs(tiny_map.safe_set, 1, 3)[0]
    res = plan(tiny_map, s, g, PlanOptions())
    assert res.success, res.message
    return sample_trajectory(res.trajectory, tiny_map.robot, 250.0)


def _messages(path):
    with open(path, "rb") as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        return {ch.topic: (schema, msg, dec)
                for schema, ch, msg, dec in reader.iter_decoded_messages()}


def test_mcap_round_trip_is_bit_exact(sampled, tmp_path):
    path = tmp_path / "plan.mcap"
    out = ros2.write_mcap(path, sampled)
    assert out.n_points == sampled.times.size and out.joint_names == sampled.joint_names
    msgs = _messages(path)
    assert set(msgs) == {ros2.TRAJECTORY_TOPIC, ros2.DISPLAY_TOPIC}
    schema, raw, jt = msgs[ros2.TRAJECTORY_TOPIC]
    assert schema.name == "trajectory_msgs/msg/JointTrajectory" and schema.encoding == "ros2msg"
    assert raw.log_time == 0 and jt.header.stamp.sec == 0 and jt.header.stamp.nanosec == 0
    assert list(jt.joint_names) == list(sampled.joint_names)
    assert len(jt.points) == sampled.times.size
    for k in (0, len(jt.points) // 2, len(jt.points) - 1):
        p = jt.points[k]
        assert np.array_equal(p.positions, sampled.positions[k])
        assert np.array_equal(p.velocities, sampled.velocities[k])
        assert np.array_equal(p.accelerations, sampled.accelerations[k])
        ns = p.time_from_start.sec * 1_000_000_000 + p.time_from_start.nanosec
        assert ns == round(sampled.times[k] * 1e9)
    # the motion ends at rest at the goal
    assert np.array_equal(jt.points[-1].velocities, np.zeros(len(jt.joint_names)))


def test_joint_trajectory_decodes_with_official_humble_definitions(sampled, tmp_path):
    path = tmp_path / "plan.mcap"
    ros2.write_mcap(path, sampled)
    with open(path, "rb") as fh:
        raw = {ch.topic: msg.data for _, ch, msg in make_reader(fh).iter_messages()}
    jt = HUMBLE.deserialize_cdr(raw[ros2.TRAJECTORY_TOPIC], "trajectory_msgs/msg/JointTrajectory")
    assert list(jt.joint_names) == list(sampled.joint_names)
    got = np.array([p.positions for p in jt.points])
    assert np.array_equal(got, sampled.positions)


def test_display_trajectory_holds_the_plan_and_its_start(sampled, tmp_path):
    path = tmp_path / "plan.mcap"
    names = {sampled.joint_names[0]: "first_joint"}
    ros2.write_mcap(path, sampled, joint_names=names, model_id="arm")
    schema, _, d = _messages(path)[ros2.DISPLAY_TOPIC]
    assert schema.name == "moveit_msgs/msg/DisplayTrajectory"
    assert d.model_id == "arm" and len(d.trajectory) == 1
    jt = d.trajectory[0].joint_trajectory
    assert jt.joint_names[0] == "first_joint"
    assert list(jt.joint_names[1:]) == list(sampled.joint_names[1:])
    assert np.array_equal(jt.points[-1].positions, sampled.positions[-1])
    start = d.trajectory_start.joint_state
    assert list(start.name) == list(jt.joint_names)
    assert np.array_equal(start.position, sampled.positions[0])
    assert not d.trajectory_start.is_diff


_STANDARD = [name for name in ros2._DEFS
             if not name.startswith(("moveit_msgs/", "object_recognition_msgs/"))]


@pytest.mark.parametrize("name", _STANDARD)
def test_embedded_definitions_match_ros2_humble(name):
    pkg, typ = name.split("/")
    full = f"{pkg}/msg/{typ}"
    parsed = get_types_from_msg(ros2._DEFS[name], full)
    consts, fields = parsed[full]
    want_consts, want_fields = HUMBLE.fielddefs[full]
    assert fields == want_fields
    assert sorted(consts) == sorted(want_consts)


def test_every_schema_lists_each_used_type_once():
    for name in ("trajectory_msgs/JointTrajectory", "moveit_msgs/DisplayTrajectory"):
        text = ros2.schema_text(name)
        used = [line[5:] for line in text.splitlines() if line.startswith("MSG: ")]
        assert len(used) == len(set(used))
        # the schema parses as a whole (every type it names is defined in it)
        pkg, typ = name.split("/")
        types = get_types_from_msg(text, f"{pkg}/msg/{typ}")
        assert f"{pkg}/msg/{typ}" in types


def test_file_bytes_do_not_depend_on_the_clock(sampled, tmp_path):
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    ros2.write_mcap(a, sampled)
    ros2.write_mcap(b, sampled)
    assert a.read_bytes() == b.read_bytes()


def test_parse_joint_names_for_a_franka_fr3():
    names, _, _ = joint_layout(get_robot("panda7"))
    prefix = ros2.parse_joint_names("panda_=fr3_", names)
    assert [prefix[n] for n in names] == [f"fr3_joint{i}" for i in range(1, 8)]
    explicit = ros2.parse_joint_names("panda_joint1=j1, panda_joint7=j7", names)
    assert explicit == {"panda_joint1": "j1", "panda_joint7": "j7"}


@pytest.mark.parametrize(("text", "match"), [
    ("", "old=new"), ("panda_joint1", "old=new"), ("a=b=c", "old=new"),
    ("panda_joint1=", "empty name"), ("kuka_=fr3_", "no joint name starts"),
    ("panda_joint1=x,nope=y", "unknown joint 'nope'"),
    ("panda_joint1=panda_joint2", "two joints to one name"),
])
def test_parse_joint_names_errors(text, match):
    names, _, _ = joint_layout(get_robot("panda7"))
    with pytest.raises(InputError, match=match):
        ros2.parse_joint_names(text, names)


def test_write_mcap_errors(sampled, tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        ros2.write_mcap(tmp_path / "missing" / "plan.mcap", sampled)
    with pytest.raises(InputError, match="not joints of the trajectory"):
        ros2.write_mcap(tmp_path / "plan.mcap", sampled, joint_names={"nope": "x"})
    assert not (tmp_path / "plan.mcap").exists()
