"""Pose goals, goal sets and Cartesian approach/retreat moves (issue 24), on a small panda7 map.

Ground truth: pinocchio's own forward kinematics (``forwardKinematics`` +
``updateFramePlacement`` on a fresh ``Data``) for every reached pose and every straight segment,
the map's safe set for every candidate, brute force (one plan per candidate) for the goal set,
and the dense re-check of each returned path.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from answers import strip_timings
from tango_planner.cli import main
from tango_planner.errors import InputError
from tango_planner.mapping import load_map
from tango_planner.planning import Planner
from tango_planner.planning.escape import cartesian_path
from tango_planner.planning.ik import IKOptions, Pose, pose_kinematics, solve_ik
from tango_planner.planning.session import plan
from tango_planner.planning.verify import densify, verify_path

#: A small panda7 build (3 regions, ≈15 s): coarse TT, few draws.
PANDA7_BUILD = ["--seed", "0", "--quiet", "--bins", "16", "--tt-max-rank", "8",
                "--tt-max-sweeps", "4", "--tau-quantile", "0.05", "--n-good", "4000",
                "--n-bad", "4000", "--n-seeds", "150", "--n-obstacles", "1000",
                "--max-regions", "15", "--epsilon", "0.05", "--max-failed-seeds", "15",
                "--workers", "1"]
#: Wall times (differ between runs of one query).


@pytest.fixture(scope="module")
def panda7(tmp_path_factory):
    path = tmp_path_factory.mktemp("poses") / "panda7.tmap"
    assert main(["build", "panda7", "-o", str(path), *PANDA7_BUILD]) == 0
    return path, load_map(path)


def _fk(m: Any, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """pinocchio's TCP placement of ``q`` on a fresh Data: (position, rotation)."""
    import pinocchio as pin

    model = m.robot.collision.model
    data = model.createData()
    fid = model.getFrameId(m.robot.tcp_frame)
    pin.forwardKinematics(model, data, q)
    M = pin.updateFramePlacement(model, data, fid)
    return np.array(M.translation), np.array(M.rotation)


def _pose(m: Any, q: np.ndarray) -> Pose:
    return Pose.from_rotation(*_fk(m, q))


def _angle(R1: np.ndarray, R2: np.ndarray) -> float:
    return float(np.arccos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1.0, 1.0)))


def _safe_configs(m: Any, n: int, seed: int, in_region: bool = True) -> np.ndarray:
    q = np.random.default_rng(seed).uniform(m.robot.lower, m.robot.upper,
                                            size=(3000, m.robot.dof))
    q = q[m.safe_set(q)]
    if in_region:
        q = q[[m.graph.containing(x).size > 0 for x in q]]
    assert q.shape[0] >= n
    return q[:n]


def test_ik_reaches_the_pose_by_pinocchio_and_every_candidate_is_safe(panda7):
    _, m = panda7
    opts = IKOptions()
    for q in _safe_configs(m, 5, seed=1):
        target = _pose(m, q)
        r = solve_ik(m, target, opts, rng=0)
        assert r.success and r.status == "solved", r.message
        assert m.safe_set(r.candidates).all()
        assert np.all(r.candidates >= m.robot.lower) and np.all(r.candidates <= m.robot.upper)
        p_true = m.safe_set.classify(r.candidates).p
        np.testing.assert_allclose(r.p, p_true, rtol=1e-12)
        for c in r.candidates:
            pos, rot = _fk(m, c)
            assert np.linalg.norm(pos - target.position) <= 1e-3
            assert _angle(rot, target.rotation) <= math.radians(0.5)
        # distinct candidates
        d = np.abs(r.candidates[:, None] - r.candidates[None]).max(axis=2)
        assert np.all(d[~np.eye(len(d), dtype=bool)] >= 1e-3)


def test_an_unreachable_pose_is_a_status_naming_the_cause(panda7, capsys):
    path, m = panda7
    far = Pose.parse([3.0, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0])
    r = solve_ik(m, far)
    assert not r.success and r.status == "unreachable" and "unreachable" in r.message
    res = Planner(m).plan(m.regions[0].seed, goal_pose=far)
    assert res.status == "no_ik_solution" and not res.success and "unreachable" in res.message
    obj = res.to_json()
    assert obj["goal_pose"]["ik_status"] == "unreachable" and obj["goal_pose"]["reached"] is None
    capsys.readouterr()
    code = main(["plan", str(path), "--start", ",".join(map(repr, m.regions[0].seed.tolist())),
                 "--goal-pose", "3,0,0.5,0,0,0,1", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 1 and out["status"] == "no_ik_solution"


@pytest.mark.parametrize("bad, needle", [
    ([0.3, 0.0, 0.5, 0, 0, 0, 0], "zero norm"),
    ([0.3, 0.0, 0.5, 0, 0, 1], "expected 7 numbers"),
    ([0.3, float("nan"), 0.5, 0, 0, 0, 1], "finite"),
    ([0.3, 0.0, 0.5, 0, 0, 0, "w"], "not a number"),
    ({"position": [0.3, 0, 0.5]}, "orientation"),
    ({"position": [0.3, 0], "orientation": [0, 0, 0, 1]}, "expected 3 numbers"),
    ("0.3,0,0.5,0,0,0", "expected 7 numbers"),
])
def test_malformed_poses_are_input_errors(panda7, bad, needle):
    _, m = panda7
    with pytest.raises(InputError, match=needle):
        Pose.parse(bad)
    with pytest.raises(InputError, match=needle):
        Planner(m, warm=False).plan(m.regions[0].seed, goal_pose=bad)


def test_exactly_one_goal_kind(panda7, capsys):
    path, m = panda7
    s = m.regions[0].seed
    pl = Planner(m, warm=False)
    for kw in ({}, {"goal": s, "goal_pose": [0.3, 0, 0.5, 0, 0, 0, 1]},
               {"goal_pose": [0.3, 0, 0.5, 0, 0, 0, 1], "goals": [s]}):
        with pytest.raises(InputError, match="goal"):
            pl.plan(s, **kw)
    with pytest.raises(InputError, match="goals"):
        pl.plan(s, goals=[])
    text = ",".join(map(repr, s.tolist()))
    for argv, needle in ((["--goal", text, "--goal-pose", "0.3,0,0.5,0,0,0,1"], "not both"),
                         (["--goal-pose", "0.3,0,0.5,0,0,0,0"], "zero norm"),
                         (["--goal-pose", "0.3,0,nan,0,0,0,1"], "finite"),
                         (["--goal-pose", "0.3,0,0.5"], "expected 7")):
        capsys.readouterr()
        assert main(["plan", str(path), "--start", text, *argv]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and needle in err[0] and "Traceback" not in err[0]


def test_a_pose_goal_reports_the_reached_pose(panda7):
    _, m = panda7
    s, g = _safe_configs(m, 2, seed=2)
    target = _pose(m, g)
    res = Planner(m).plan(s, goal_pose=target)
    assert res.success, res.message
    np.testing.assert_array_equal(res.waypoints[-1], res.goal)
    assert verify_path(densify(res.waypoints, 0.01), m.safe_set).ok
    pos, rot = _fk(m, res.goal)
    gp = res.to_json()["goal_pose"]
    assert gp["position_error_m"] == pytest.approx(np.linalg.norm(pos - target.position),
                                                   abs=1e-12)
    assert gp["position_error_m"] <= 1e-3 and gp["orientation_error_deg"] <= 0.5
    assert gp["orientation_error_deg"] == pytest.approx(
        math.degrees(_angle(rot, target.rotation)), abs=1e-6)
    np.testing.assert_allclose(gp["reached"]["position"], pos, atol=1e-12)
    assert gp["goal_p"] == pytest.approx(float(m.safe_set.classify(res.goal[None]).p[0]))
    assert gp["n_candidates"] >= 1 and gp["ik_time_s"] > 0
    gs = res.to_json()["goal_set"]
    assert gs["n_candidates"] == gp["n_candidates"] and 0 <= gs["chosen"] < gs["n_candidates"]
    # docs/pose-goals.md lists exactly these fields
    doc = _doc_fields()
    assert {f"goal_pose.{k}" for k in gp} == {f for f in doc if f.startswith("goal_pose.")}
    assert {f"goal_set.{k}" for k in gs} == {f for f in doc if f.startswith("goal_set.")}


def _doc_fields() -> set[str]:
    """The nested field names of the JSON tables of docs/pose-goals.md."""
    import re

    text = (Path(__file__).resolve().parents[1] / "docs" / "pose-goals.md").read_text()
    out: set[str] = set()
    for line in text.splitlines():
        row = re.match(r"^\| ((?:goal_pose|goal_set)\.[\w., ]+) \|", line)
        if row:
            out |= {f.strip() for f in row.group(1).split(",")}
    return out


def test_the_goal_set_picks_the_cheapest_candidate(panda7):
    """Brute force: plan to each candidate alone; the goal set's answer is the cheapest."""
    _, m = panda7
    pl = Planner(m)
    q = _safe_configs(m, 8, seed=3)
    s, goals = q[0], q[1:4]
    res = pl.plan(s, goals=list(goals))
    alone = [pl.plan(s, g) for g in goals]
    costs = np.array([r.cost if r.success else np.inf for r in alone])
    assert np.isfinite(costs).any() and res.success
    best = int(np.argmin(costs))
    assert res.cost == pytest.approx(costs[best], rel=1e-9)
    np.testing.assert_array_equal(res.goal, goals[best])
    assert res.to_json()["goal_set"]["chosen_goal"] == best
    # a pose goal and a joint goal in one query
    mixed = pl.plan(s, goals=[_pose(m, goals[0]), goals[1]])
    assert mixed.success and mixed.to_json()["goal_set"]["n_goals"] == 2


def _straight(m: Any, seg: np.ndarray, distance: float, axis_sign: float) -> None:
    """``seg`` moves the TCP straight along the tool axis for ``distance`` m (within 1 mm),
    orientation held, checked by pinocchio FK on dense samples."""
    pts = densify(seg, 0.002)
    P = np.array([_fk(m, q)[0] for q in pts])
    R = [_fk(m, q)[1] for q in pts]
    a, b = P[0], P[-1]
    u = (b - a) / np.linalg.norm(b - a)
    off = P - a
    dev = np.linalg.norm(off - np.outer(off @ u, u), axis=1)
    assert dev.max() <= 1e-3, dev.max()
    assert np.linalg.norm(b - a) == pytest.approx(distance, abs=1e-3)
    z = R[-1][:, 2] if axis_sign > 0 else R[0][:, 2]
    assert float(u @ z) * axis_sign > 0.999
    assert max(_angle(R[0], r) for r in R) <= math.radians(1.0)


def test_approach_and_retreat_are_straight_and_verified(panda7):
    _, m = panda7
    pl = Planner(m)
    q = _safe_configs(m, 12, seed=4)
    done = 0
    for s, g in zip(q[::2], q[1::2], strict=True):
        res = pl.plan(s, goal_pose=_pose(m, g), approach=0.04, retreat=0.03)
        if not res.success:
            assert res.status in ("cartesian_failed", "no_path", "attach_failed"), res.message
            continue
        done += 1
        cart = res.to_json()["cartesian"]
        i, j = cart["approach"]["waypoints"]
        assert j == res.waypoints.shape[0] - 1 and cart["approach"]["distance_m"] == 0.04
        _straight(m, res.waypoints[i:j + 1], 0.04, +1.0)  # into the goal along +z
        a, b = cart["retreat"]["waypoints"]
        assert a == 0
        _straight(m, res.waypoints[a:b + 1], 0.03, -1.0)  # back out along −z
        assert verify_path(densify(res.waypoints, 0.01), m.safe_set).ok
        assert res.trajectory is not None
        assert verify_path(res.trajectory.positions, m.safe_set).ok
        np.testing.assert_array_equal(res.waypoints[0], s)
    assert done >= 2


def test_cartesian_path_stops_where_the_safe_set_ends(panda7):
    """A move beyond the arm's reach reports it did not finish; what it returns is safe and
    straight as far as it went."""
    _, m = panda7
    kin = pose_kinematics(m.robot)
    for x in _safe_configs(m, 3, seed=5):
        path, ok = cartesian_path(x, kin.tool_frame, np.array([0.0, 0.0, -1.0]), 2.0,
                                  m.robot.lower, m.robot.upper, m.safe_set, max_step=0.01,
                                  step=0.005, line_tolerance=5e-4)
        assert not ok  # 2 m down: beyond the reach of the arm
        assert verify_path(densify(path, 0.01), m.safe_set).ok
        if path.shape[0] > 1:
            P = np.array([_fk(m, q)[0] for q in path])
            off = P - P[0]
            assert np.all(np.abs(off[:, :2]) <= 5e-4 + 1e-9) and np.all(off[:, 2] <= 1e-9)




def test_entry_points_agree_on_goal_pose(panda7, tmp_path, capsys):
    from fastapi.testclient import TestClient

    from tango_planner.service.app import create_app

    path, m = panda7
    s, g = _safe_configs(m, 2, seed=6)
    target = _pose(m, g)
    body = target.to_json()
    text = ",".join(map(repr, [*target.position.tolist(), *target.quaternion.tolist()]))
    ref = strip_timings(plan(m, s, goal_pose=target).to_json())
    got = {"Planner.plan": strip_timings(Planner(m).plan(s, goal_pose=body).to_json())}
    capsys.readouterr()
    main(["plan", str(path), "--start", ",".join(map(repr, s.tolist())), "--goal-pose", text,
          "--json"])
    got["cli"] = strip_timings(json.loads(capsys.readouterr().out), "written")
    queries, results = tmp_path / "q.jsonl", tmp_path / "r.jsonl"
    queries.write_text(json.dumps({"id": 1, "start": s.tolist(), "goal_pose": body}) + "\n"
                       + json.dumps({"start": s.tolist(), "goal_pose": {"position": [1]}})
                       + "\n")
    main(["plan", str(path), "--queries", str(queries), "--out", str(results), "--force"])
    good, bad = (json.loads(x) for x in results.read_text().splitlines())
    got["batch"] = strip_timings(good, "id", "line")
    assert bad["status"] == "invalid_input" and set(bad) == set(good)
    with TestClient(create_app(Planner.from_file(path))) as client:
        r = client.post("/plan", json={"start": s.tolist(), "goal_pose": body})
        assert r.status_code == 200
        got["server"] = strip_timings(r.json(), "id")
        r = client.post("/plan", json={"start": s.tolist(),
                                       "goal_pose": {**body, "orientation": [0, 0, 0, 0]}})
        assert r.status_code == 422 and "zero norm" in r.json()["detail"]
    assert ref["success"] and ref["goal_pose"]["reached"] is not None
    for name, obj in got.items():
        assert set(obj) == set(ref), name
        for k in ref:
            a, b = ref[k], obj[k]
            if isinstance(a, float):
                assert b == pytest.approx(a, rel=1e-12, abs=1e-12), (name, k)
            elif k in ("waypoints", "start", "goal"):
                np.testing.assert_allclose(np.array(b), np.array(a), rtol=1e-12, atol=1e-12)
            elif k not in ("trajectory",):
                assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True), (name, k)


def test_joint_goals_unchanged_by_the_new_keywords(panda7):
    """A joint goal with no pose keyword is the plain query (same answer as before)."""
    _, m = panda7
    s, g = _safe_configs(m, 2, seed=7)
    a = Planner(m).plan(s, g).to_json()
    b = Planner(m).plan(s, goal=g).to_json()
    assert a["goal_pose"] is None and a["goal_set"] is None and a["cartesian"] is None
    assert a["waypoints"] == b["waypoints"] and a["cost"] == b["cost"]


def test_in_collision_and_below_tau_poses_name_their_cause(panda7):
    """Poses of self-colliding and of low-p configurations: where every configuration the IK
    finds collides (is below τ), the status and the message say so, and the planner answers
    ``no_ik_solution`` with that message."""
    _, m = panda7
    Q = np.random.default_rng(0).uniform(m.robot.lower, m.robot.upper, size=(4000, 7))
    coll = m.robot.self_collision(Q)
    low = (m.safe_set.classify(Q).p < m.safe_set.tau) & ~coll
    pl = Planner(m, warm=False)
    s = m.regions[0].seed
    for mask, status, words in ((coll, "in_collision", "in collision"),
                                (low, "below_tau", "below τ")):
        seen = 0
        for q in Q[mask][:15]:
            target = _pose(m, q)
            r = solve_ik(m, target)
            assert r.status in ("solved", status), r.message
            if r.status == "solved":
                assert m.safe_set(r.candidates).all()
                continue
            seen += 1
            assert words in r.message and r.candidates.shape[0] == 0
            res = pl.plan(s, goal_pose=target)
            assert res.status == "no_ik_solution" and words in res.message
        assert seen >= 3, status
