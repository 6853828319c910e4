"""MotionBenchMaker problem reader and usability accounting, on the real files when present."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from tango_planner.bench.mbm_problems import (
    ARM_JOINTS,
    REASONS,
    classify_endpoints,
    count_reasons,
    find_problems,
    read_request,
    scenario_dirs,
    usability,
)
from tango_planner.errors import InputError

MBM = Path(os.environ.get("TANGO_MBM_DIR", Path(__file__).resolve().parents[1] / "data" / "mbm"))
needs_mbm = pytest.mark.skipif(not (MBM / "panda").is_dir(), reason="MBM files not present")

REQUEST = """
goal_constraints:
  - joint_constraints:
{goal}
start_state:
  joint_state:
    name: [{names}]
    position: [{pos}]
"""


def _write_request(tmp: Path, goal: dict[str, object], names: list[str], pos: list[object],
                   name: str = "request0001.yaml") -> Path:
    g = "\n".join(f"      - joint_name: {k}\n        position: {v}" for k, v in goal.items())
    p = tmp / name
    p.write_text(REQUEST.format(goal=g, names=", ".join(names),
                                pos=", ".join(str(x) for x in pos)))
    return p


def _good(tmp: Path) -> Path:
    goal = {j: 0.1 * (i + 1) for i, j in reversed(list(enumerate(ARM_JOINTS)))}
    names = [*ARM_JOINTS, "panda_finger_joint1", "panda_finger_joint2"]
    return _write_request(tmp, goal, names, [0.0, -0.5, 0, -2, 0, 1.5, 0.7, 0.065, 0.065])


def test_read_request_by_name(tmp_path: Path) -> None:
    start, goal, fingers = read_request(_good(tmp_path))
    # the goal was written in reverse joint order: it must come back in joint order
    assert np.allclose(goal, 0.1 * np.arange(1, 8), rtol=0, atol=1e-12)
    assert np.allclose(start, [0.0, -0.5, 0, -2, 0, 1.5, 0.7], rtol=0, atol=1e-12)
    assert fingers == (0.065, 0.065)


@pytest.mark.parametrize("case", ["missing_goal_joint", "twice", "nan", "lengths", "notyaml",
                                  "section", "missing_file"])
def test_read_request_errors(tmp_path: Path, case: str) -> None:
    goal = {j: 0.1 for j in ARM_JOINTS}
    names = list(ARM_JOINTS)
    pos: list[object] = [0.0] * 7
    if case == "missing_goal_joint":
        del goal["panda_joint5"]
    elif case == "twice":
        names = [*ARM_JOINTS[:6], "panda_joint1"]
    elif case == "nan":
        pos[3] = ".nan"
    elif case == "lengths":
        pos = pos[:6]
    p = _write_request(tmp_path, goal, names, pos)
    if case == "notyaml":
        p.write_text("a: [1, 2\n")
    elif case == "section":
        p.write_text("start_state: {}\n")
    elif case == "missing_file":
        p = tmp_path / "nope.yaml"
    with pytest.raises(InputError) as exc:
        read_request(p)
    assert str(p.name) in str(exc.value)


def test_find_problems_errors(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="not found"):
        scenario_dirs(tmp_path / "absent")
    with pytest.raises(InputError, match="no MotionBenchMaker scenario"):
        scenario_dirs(tmp_path)
    sc = tmp_path / "panda" / "demo"
    sc.mkdir(parents=True)
    _good(sc)
    with pytest.raises(InputError, match=r"scene0001\.yaml is missing"):
        find_problems(tmp_path)
    (sc / "scene0001.yaml").write_text("world: {}\n")
    probs = find_problems(tmp_path)
    assert [p.id for p in probs] == ["demo/0001"]
    with pytest.raises(InputError, match="unknown MBM scenario"):
        find_problems(tmp_path, ["cage"])
    with pytest.raises(InputError, match="limit"):
        find_problems(tmp_path, limit=0)


def _flags(n: int, bad: dict[str, list[int]]) -> dict[str, object]:
    def mask(key: str, value: bool) -> object:
        return lambda q: np.array([value if i in bad.get(key, []) else not value
                                   for i in range(len(q))])

    return {"within_limits": mask("limits", False), "self_collision": mask("self", True),
            "world_collision": mask("world", True),
            "density": lambda q: np.array([0.01 if i in bad.get("p", []) else 0.9
                                           for i in range(len(q))]),
            "tau": 0.1}


def test_classify_reason_order() -> None:
    q = np.zeros((5, 7))
    st = classify_endpoints(q, **_flags(5, {"limits": [0], "self": [0, 1], "world": [1, 2],
                                            "p": [0, 2, 3]}))  # type: ignore[arg-type]
    assert [s.reason for s in st] == ["outside_limits", "self_collision", "world_collision",
                                      "low_density", None]
    assert [s.low_density for s in st] == [True, False, True, True, False]
    with pytest.raises(InputError):
        classify_endpoints(np.full((1, 7), np.nan), **_flags(1, {}))  # type: ignore[arg-type]


@needs_mbm
def test_real_files_read_and_count() -> None:
    probs = find_problems(MBM)
    assert len(probs) == 140
    assert {p.scenario for p in probs} == {"bookshelf_small", "bookshelf_tall", "bookshelf_thin",
                                           "box", "cage", "table_pick", "table_under_pick"}
    cage1 = next(p for p in probs if p.id == "cage/0001")
    # request0001.yaml of cage lists the goal as joint1 -0.5545..., joint5 2.8973, joint7 -2.3178
    assert np.isclose(cage1.goal[0], -0.5545218656333819, rtol=1e-12)
    assert np.isclose(cage1.goal[4], 2.8973, rtol=1e-12)
    assert np.isclose(cage1.goal[6], -2.31787312121598, rtol=1e-12)
    assert np.allclose(cage1.start, [0, -0.785, 0, -2.356, 0, 1.571, 0.785], rtol=0, atol=0)
    assert cage1.fingers == (0.065, 0.065)
    assert len(find_problems(MBM / "panda", ["box"], limit=3, first=5)) == 3


@needs_mbm
def test_real_limits_reason_table_under_pick_0003() -> None:
    from tango_planner.robots import get_robot

    robot = get_robot("panda7")
    probs = find_problems(MBM, ["table_under_pick"], limit=4)
    no = lambda q: np.zeros(len(q), dtype=bool)  # noqa: E731
    us = usability(probs, within_limits=robot.within_limits, self_collision=no,
                   world_collision=no, density=lambda q: np.ones(len(q)), tau=0.5)
    by = {u.problem: u for u in us}
    # the README: joint 4 of this goal is 0.027 rad above example-robot-data's upper limit
    assert by["table_under_pick/0003"].reason == "outside_limits"
    assert not by["table_under_pick/0003"].goal.in_limits
    assert sum(u.usable for u in us) == 3
    c = count_reasons(us)
    assert c["usable"] == 3 and c["outside_limits"] == 1
    assert set(REASONS) <= set(c)


def test_write_obj_and_drake_urdf(tmp_path: Path) -> None:
    import xml.etree.ElementTree as ET

    from tango_planner.bench.drake_panda import write_drake_panda_urdf, write_obj

    write_obj(np.eye(3), [[0, 1, 2]], tmp_path / "t.obj")
    assert (tmp_path / "t.obj").read_text().splitlines()[-1] == "f 1 2 3"
    with pytest.raises(InputError):
        write_obj(np.eye(3), [[0, 1, 3]], tmp_path / "u.obj")
    urdf = write_drake_panda_urdf(tmp_path, fingers=0.03)
    root = ET.parse(urdf).getroot()
    meshes = [m.get("filename") for m in root.iter("mesh")]
    assert meshes and all(str(m).endswith(".obj") and Path(str(m)).is_file() for m in meshes)
    assert not list(root.iter("visual"))
    j1 = next(j for j in root.iter("joint") if j.get("name") == "panda_finger_joint1")
    assert j1.get("type") == "fixed"
    xyz = [float(v) for v in j1.find("origin").get("xyz").split()]  # type: ignore[union-attr]
    assert np.allclose(xyz, [0, 0.03, 0.0584], rtol=0, atol=1e-12)
    with pytest.raises(InputError):
        write_drake_panda_urdf(tmp_path, fingers=0.1)


UR5_ARM = ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
           "wrist_2_joint", "wrist_3_joint")


def test_ur5_requests_are_read_by_the_robots_joint_names(tmp_path: Path) -> None:
    """A UR5 request (its arm joints first, then six gripper joints) read with the ur5's
    joint names; the Panda's names are missing from it."""
    from tango_planner.bench.mbm_problems import BENCH_ROBOTS, bench_robot

    robot = bench_robot("ur5")
    assert robot.joint_names == UR5_ARM and "ur5" in BENCH_ROBOTS
    goal = {j: -0.1 * (i + 1) for i, j in reversed(list(enumerate(UR5_ARM)))}
    names = [*UR5_ARM, *(f"robotiq_85_{k}_joint" for k in ("a", "b", "c", "d", "e", "f"))]
    d = tmp_path / "box"
    d.mkdir()
    _write_request(d, goal, names, [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0])
    (d / "scene0001.yaml").write_text("world: {collision_objects: []}\n")
    (pr,) = find_problems(tmp_path, joints=robot.joint_names)
    assert np.allclose(pr.goal, -0.1 * np.arange(1, 7), rtol=0, atol=1e-12)
    assert np.allclose(pr.start, [1.57, -1.5707, 0, -1.5707, -1.57, 3.14], rtol=0, atol=1e-12)
    assert robot.within_limits(np.stack([pr.start, pr.goal])).all()
    with pytest.raises(InputError, match="lacks panda_joint1"):
        find_problems(tmp_path)
    with pytest.raises(InputError, match="MBM benchmarks run on panda7, ur5"):
        bench_robot("planar3")
