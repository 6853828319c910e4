"""URDF/SRDF/mesh fingerprints (issue 10, defect 2): recorded at build, checked at load."""

from __future__ import annotations

import dataclasses
import json
import re
import shutil
import zipfile

import pytest

pytest.importorskip("pinocchio")

from tango_planner.errors import ConfigError, MapFormatError
from tango_planner.io.mapfile import manifest_checksum
from tango_planner.mapping import load_map
from tango_planner.robots import get_robot, load_robot
from tango_planner.robots.robot import RobotSpec
from tango_planner.robots.urdf import file_sha256, load_urdf_robot, panda_files

ROBOT = ("meta", "robot")  # manifest key path of the robot spec (adapt if the layout changes)


@pytest.fixture()
def copied(tmp_path):
    """A URDF robot built from copies of the Panda files (so the test may edit them)."""
    urdf, srdf, share = panda_files()
    u, s = tmp_path / "arm.urdf", tmp_path / "arm.srdf"
    shutil.copy(urdf, u)
    shutil.copy(srdf, s)
    robot = load_urdf_robot(u, s, tcp_frame="panda_hand_tcp", name="arm",
                            locked={"panda_joint5": None, "panda_joint6": None,
                                    "panda_joint7": None, "panda_finger_joint1": 0.0,
                                    "panda_finger_joint2": 0.0},
                            package_dirs=[share])
    return robot, u, s


def test_fingerprints_recorded_and_round_trip(copied):
    robot, u, s = copied
    fp = dict(robot.spec.fingerprints)
    assert set(fp) == {"urdf", "srdf", "collision_meshes"}
    assert fp["urdf"] == file_sha256(u) and fp["srdf"] == file_sha256(s)
    again = RobotSpec.from_dict(json.loads(json.dumps(robot.spec.to_dict())))
    assert again == robot.spec
    assert load_robot(again).dof == 4


@pytest.mark.parametrize("which", ["urdf", "srdf"])
def test_changed_file_is_refused_naming_it(copied, which):
    robot, u, s = copied
    path = u if which == "urdf" else s
    path.write_text(path.read_text() + "\n<!-- edited after the build -->\n")
    named = rf"{which.upper()} file {re.escape(str(path))}"
    with pytest.raises(ConfigError, match=rf"{named} changed since the map"):
        load_robot(robot.spec)
    path.unlink()
    with pytest.raises(ConfigError, match=rf"{named} is missing"):
        load_robot(robot.spec)


def test_builtin_panda_is_fingerprinted():
    spec = get_robot("panda4").spec
    assert spec.kind == "builtin" and {k for k, _ in spec.fingerprints} == {
        "urdf", "srdf", "collision_meshes"}
    assert load_robot(spec) is get_robot("panda4")
    # as if the map had been built with another example-robot-data version
    for role in ("urdf", "srdf", "collision_meshes"):
        other = dataclasses.replace(spec, fingerprints=tuple(
            (k, "0" * 64 if k == role else v) for k, v in spec.fingerprints))
        what = "collision mesh files" if role == "collision_meshes" else "panda." + role
        with pytest.raises(ConfigError, match=rf"panda4.*{what}.*changed since the map"):
            load_robot(other)
    fewer = dataclasses.replace(spec, fingerprints=spec.fingerprints[:1])
    with pytest.raises(ConfigError, match="do not match"):
        load_robot(fewer)


def test_map_with_an_edited_urdf_is_refused(copied, tiny_map_path, tmp_path):
    robot, u, _ = copied
    with zipfile.ZipFile(tiny_map_path) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    manifest = json.loads(entries.pop("manifest.json"))
    node = manifest
    for key in ROBOT[:-1]:
        node = node[key]
    node[ROBOT[-1]] = robot.spec.to_dict()
    manifest["manifest_sha256"] = manifest_checksum(manifest)
    out = tmp_path / "urdf_robot.tmap"
    with zipfile.ZipFile(out, "w") as zf:
        zf.writestr("manifest.json", json.dumps(manifest))
        for n, d in entries.items():
            zf.writestr(n, d)
    # unedited: the fingerprint passes and the map is refused for its 3-D content
    with pytest.raises(MapFormatError, match=r"has 4 joints|into shape \(22,4\)"):
        load_map(out)
    # fingerprints stripped (checksum recomputed): refused, the check cannot be switched off
    stripped = json.loads(json.dumps(manifest))
    node = stripped
    for key in ROBOT:
        node = node[key]
    node["fingerprints"] = {}
    stripped["manifest_sha256"] = manifest_checksum(stripped)
    out2 = tmp_path / "stripped.tmap"
    with zipfile.ZipFile(out2, "w") as zf:
        zf.writestr("manifest.json", json.dumps(stripped))
        for n, d in entries.items():
            zf.writestr(n, d)
    with pytest.raises(MapFormatError, match="records no fingerprints"):
        load_map(out2)
    assert load_robot(RobotSpec.from_dict(node)).dof == 4  # the API may still build it
    u.write_text(u.read_text().replace("panda_link1", "panda_link1 "))
    named = rf"URDF file {re.escape(str(u))}"
    with pytest.raises(MapFormatError, match=rf"{named} changed since the map was built"):
        load_map(out)
