"""Issue 28, a Franka owner's first hour: a safe default speed, ROS 2 output, the server's timing
options, output that reads well, deprecated and aliased flags.

Ground truth: the limits each trajectory respects are re-measured from its samples; the MCAP file
is read back with ``mcap``'s reader and decoded with ``mcap-ros2-support``; the message's cost is
compared with the JSON field; an unsafe goal is found by brute-force sampling of the safe set.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.mapping import load_map
from tango_planner.planning.plan import PlanOptions
from tango_planner.planning.session import Planner, plan
from tango_planner.planning.trajectory import DEFAULT_SPEED
from tango_planner.studies.pairs import random_pairs

#: A small panda4 build (seconds), as tests/test_entry_points.py builds it.
PANDA4_BUILD = ["--seed", "0", "--quiet", "--n-good", "4000", "--n-bad", "4000", "--n-seeds",
                "150", "--n-obstacles", "1000", "--max-regions", "15", "--epsilon", "0.05",
                "--max-failed-seeds", "15", "--workers", "1"]


@pytest.fixture(scope="module")
def pair(tiny_map):
    return random_pairs(tiny_map.safe_set, 1, rng=11)[0]


@pytest.fixture(scope="module")
def panda4_path(tmp_path_factory):
    path = tmp_path_factory.mktemp("firsthour") / "panda4.tmap"
    assert main(["build", "panda4", "-o", str(path), *PANDA4_BUILD]) == 0
    return path


def _q(x) -> str:
    return ",".join(repr(float(v)) for v in x)


def _plan_json(capsys, path, s, g, *extra):
    capsys.readouterr()
    code = main(["plan", str(path), "--start", _q(s), "--goal", _q(g), "--json", *extra])
    out = capsys.readouterr()
    return code, json.loads(out.out), out.err


# ------------------------------------------------------------------------------------ speed
def test_default_speed_is_half_the_limits_everywhere(tiny_map, tiny_map_path, pair, capsys):
    """plan(), Planner and the CLI plan at DEFAULT_SPEED = 0.5 when no speed is given, and the
    samples respect half of every limit (measured, not read from the options)."""
    s, g = pair
    m = tiny_map
    assert DEFAULT_SPEED == 0.5
    res = plan(m, s, g)
    assert res.success, res.message
    t = res.trajectory
    assert t.speed == 0.5 and res.to_json()["trajectory"]["speed"] == 0.5
    assert np.max(np.abs(t.velocities) / m.robot.velocity_limits) <= 0.5 * (1 + 1e-9)
    assert np.max(np.abs(t.jerks) / m.robot.jerk_limits) <= 0.5 * (1 + 1e-9)
    assert Planner(m, warm=False).options.timing.speed == 0.5
    code, d, _ = _plan_json(capsys, tiny_map_path, s, g, "--no-samples")
    assert code == 0 and d["trajectory"]["speed"] == 0.5
    assert d["trajectory"]["duration_s"] == pytest.approx(t.duration_s, rel=1e-12)
    # --speed 1.0 is still allowed and faster
    code, d1, _ = _plan_json(capsys, tiny_map_path, s, g, "--no-samples", "--speed", "1.0")
    assert code == 0 and d1["trajectory"]["speed"] == 1.0
    assert d1["trajectory"]["duration_s"] < d["trajectory"]["duration_s"]


def test_smooth_trajectory_honours_the_speed(tiny_map, pair):
    """The smoothed (TOPPRA) trajectory is timed at the speed too (it ran at the full limits
    before the default became 0.5)."""
    from tango_planner.planning.trajectory import TrajectoryOptions

    s, g = pair
    m = tiny_map
    res = plan(m, s, g, PlanOptions(smooth=True, trajectory=TrajectoryOptions(speed=0.4)))
    assert res.success and res.trajectory is not None, res.message
    t = res.trajectory
    assert t.speed == 0.4
    v = np.max(np.abs(t.velocities) / m.robot.velocity_limits)
    a = np.max(np.abs(t.accelerations) / m.robot.acceleration_limits)
    assert v <= 0.4 * (1 + 1e-6) and a <= 0.4 * (1 + 1e-6)
    assert t.max_vel_ratio == pytest.approx(v, rel=1e-9)


# ------------------------------------------------------------------------------------ ROS 2
def test_cli_writes_mcap_with_driver_joint_names(panda4_path, tmp_path, capsys):
    """``tango plan ... --trajectory x.mcap --joint-names panda_=fr3_`` on a panda map: the file
    opens with mcap's reader and its JointTrajectory decodes with the FR3 names."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    m = load_map(panda4_path)
    s, g = random_pairs(m.safe_set, 1, rng=3)[0]
    out = tmp_path / "plan.mcap"
    code, d, _ = _plan_json(capsys, panda4_path, s, g, "--trajectory", str(out),
                            "--joint-names", "panda_=fr3_", "--rate", "100", "--no-samples")
    assert code == 0, d["message"]
    with open(out, "rb") as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        msgs = {ch.topic: (schema.name, dec) for schema, ch, _, dec in
                reader.iter_decoded_messages()}
    name, jt = msgs["/joint_trajectory"]
    assert name == "trajectory_msgs/msg/JointTrajectory"
    assert list(jt.joint_names) == [f"fr3_joint{i}" for i in range(1, 8)]
    assert d["written"]["trajectory"]["joint_names"] == list(jt.joint_names)
    assert d["written"]["trajectory"]["format"] == "mcap"
    assert len(jt.points) == d["written"]["trajectory"]["n_samples"]
    _, disp = msgs["/display_planned_path"]
    assert list(disp.trajectory[0].joint_trajectory.joint_names) == list(jt.joint_names)
    # the planned joints' last point is the goal (panda4 plans joints 1, 2, 4, 6 of seven)
    idx = [list(m.robot.joint_names).index(j) for j in m.robot.joint_names]
    last = np.asarray(jt.points[-1].positions)
    full_names = [n.replace("fr3_", "panda_") for n in jt.joint_names]
    cols = [full_names.index(j) for j in m.robot.joint_names]
    np.testing.assert_allclose(last[cols], np.asarray(g)[idx], atol=1e-9)


def test_joint_names_rename_csv_columns(tiny_map, tiny_map_path, pair, tmp_path, capsys):
    s, g = pair
    out = tmp_path / "t.csv"
    names = list(tiny_map.robot.joint_names)
    rename = ",".join(f"{n}=arm_{i}" for i, n in enumerate(names))
    code, d, _ = _plan_json(capsys, tiny_map_path, s, g, "--trajectory", str(out),
                            "--joint-names", rename, "--rate", "50", "--no-samples")
    assert code == 0 and d["written"]["trajectory"]["joint_names"][0] == "arm_0"
    header = out.read_text().splitlines()[0].split(",")
    assert header[1:1 + len(names)] == [f"arm_{i}" for i in range(len(names))]


# ----------------------------------------------------------------------------------- server
def test_post_plan_takes_timing_and_speed(tiny_map, pair):
    from fastapi.testclient import TestClient

    from tango_planner.service.app import create_app

    s, g = pair
    client = TestClient(create_app(Planner(tiny_map)))
    body = {"start": s.tolist(), "goal": g.tolist()}
    r = client.post("/plan?trajectory_samples=false", json=body)
    assert r.status_code == 200 and r.json()["trajectory"]["speed"] == DEFAULT_SPEED
    r = client.post("/plan?trajectory_samples=false",
                    json={**body, "timing": "stop", "speed": 0.25})
    t = r.json()["trajectory"]
    assert r.status_code == 200 and t["speed"] == 0.25 and t["method"] == "stop"
    ref = plan(tiny_map, s, g, PlanOptions(
        trajectory=__import__("tango_planner.planning.trajectory", fromlist=["x"])
        .TrajectoryOptions(method="stop", speed=0.25)))
    assert t["duration_s"] == pytest.approx(ref.trajectory.duration_s, rel=1e-12)
    for bad, needle in (({"speed": 1.5}, "speed"), ({"speed": 0}, "speed"),
                        ({"timing": "spline"}, "timing")):
        r = client.post("/plan", json={**body, **bad})
        assert r.status_code == 422, r.text
        detail = r.json()["detail"]
        assert any(needle in ".".join(map(str, e["loc"])) and e["msg"] for e in detail), detail


# ----------------------------------------------------------------------------------- output
def test_no_samples_message_cost_and_human_output(tiny_map_path, pair, capsys):
    s, g = pair
    code, full, _ = _plan_json(capsys, tiny_map_path, s, g)
    code2, lean, _ = _plan_json(capsys, tiny_map_path, s, g, "--no-samples")
    assert code == code2 == 0
    assert "times" in full["trajectory"] and "positions" in full["trajectory"]
    assert "times" not in lean["trajectory"] and "positions" not in lean["trajectory"]
    assert len(json.dumps(lean)) < len(json.dumps(full)) / 3
    # the message's cost is the reported cost (after the clearance re-solve and connectors)
    mm = re.search(r"path through (\d+) (regions?), cost ([0-9.e+-]+)", lean["message"])
    assert mm, lean["message"]
    n = int(mm.group(1))
    assert n == len(lean["regions"]) and mm.group(2) == ("region" if n == 1 else "regions")
    assert float(mm.group(3)) == pytest.approx(lean["cost"], rel=1e-5)
    capsys.readouterr()
    assert main(["plan", str(tiny_map_path), "--start", _q(s), "--goal", _q(g)]) == 0
    text = capsys.readouterr().out
    line = next(x for x in text.splitlines() if x.startswith("plan time"))
    assert "{" not in line and "'" not in line and "start " in line and "goal " in line, line


def test_path_message_singular():
    from tango_planner.planning.plan import _path_message
    from tango_planner.planning.solution import PathSolution, PathStatus

    sol = PathSolution(True, PathStatus.SOLVED, "solver text", np.zeros((2, 2)),
                       np.zeros((2, 2)), (4,), 1.0, None, 0.0, 1, "restriction")
    assert _path_message(sol, 1.25) == "path through 1 region, cost 1.25"


def test_goal_below_tau_says_how_to_fix_it(tiny_map, pair):
    m = tiny_map
    q = np.random.default_rng(2).uniform(m.robot.lower, m.robot.upper, size=(4000, m.robot.dof))
    rep = m.safe_set.classify(q)
    low = q[(~rep.safe) & (~rep.collides)]
    assert low.size, "no collision-free configuration below τ in 4000 samples"
    res = plan(m, pair[0], low[0])
    assert res.status.value == "goal_unsafe"
    assert "below the map's safety threshold τ" in res.message
    assert "--tau-quantile" in res.message and f"{m.safe_set.tau:.4g}" in res.message


# ------------------------------------------------------------------------------------ flags
def test_blend_is_deprecated_but_works(tiny_map_path, pair, capsys):
    s, g = pair
    code, d, err = _plan_json(capsys, tiny_map_path, s, g, "--blend", "--no-samples")
    assert code == 0 and d["trajectory"]["method"] in ("blend", "stop")
    assert "--blend is deprecated; use --timing blend" in err


def test_bench_robot_positional_or_flag_and_finger_alias():
    import argparse

    from tango_planner.bench import build as bench_build
    from tango_planner.bench import iriszo, tt
    from tango_planner.bench.robot_arg import robot_name
    from tango_planner.errors import InputError

    for mod, default in ((tt, "panda4"), (bench_build, None)):
        p = argparse.ArgumentParser()
        mod.add_arguments(p)
        assert robot_name(p.parse_args(["planar3"])) == "planar3"
        assert robot_name(p.parse_args(["--robot", "planar3"])) == "planar3"
        if default is None:
            with pytest.raises(InputError, match="--robot"):
                robot_name(p.parse_args([]))
        else:
            assert robot_name(p.parse_args([])) == default
        with pytest.raises(InputError, match="twice"):
            robot_name(p.parse_args(["panda4", "--robot", "planar3"]))
    p = argparse.ArgumentParser()
    iriszo.add_arguments(p)
    assert p.parse_args(["s.yaml", "--fingers", "0.01"]).fingers == 0.01
    assert p.parse_args(["s.yaml", "--finger-opening", "0.02"]).fingers == 0.02


# --------------------------------------------------------------------------------- progress
def test_build_progress_off_a_terminal_is_a_few_informative_lines(tmp_path, capsys):
    """stderr not a terminal (capsys): a small build writes its first line and the final one,
    not a bar per update; --quiet writes nothing on stderr."""
    argv = ["build", "planar3", "--bins", "32", "--n-good", "3000", "--n-bad", "3000",
            "--n-seeds", "100", "--n-obstacles", "2000", "--max-regions", "10", "--workers", "1"]
    capsys.readouterr()
    assert main([*argv, "-o", str(tmp_path / "a.tmap")]) == 0
    out = capsys.readouterr()
    lines = out.err.splitlines()
    assert 2 <= len(lines) <= 4, out.err  # a line a minute: this build takes seconds
    assert lines[0].startswith("build 1/") and "\r" not in out.err
    assert re.fullmatch(r"build: done, \d+ stages in \d\d:\d\d", lines[-1]), lines[-1]
    assert "map written to" in out.out
    assert main([*argv, "-o", str(tmp_path / "b.tmap"), "--quiet"]) == 0
    out = capsys.readouterr()
    assert out.err == "" and "map written to" in out.out


def test_build_progress_on_a_terminal_rewrites_one_line():
    import io

    from tango_planner.mapping._progress import BuildProgress

    class Tty(io.StringIO):
        def isatty(self):
            return True

    s = Tty()
    p = BuildProgress(True, 3, stream=s)
    with p.stage("TT-cross"):
        c = p.counter("  TT-cross sweeps", 8, "sweep")
        for _ in range(3):
            p._last_emit = -1e9  # as if 0.2 s had passed
            c.update(1)
            c.set_postfix_str("rank 12", refresh=False)
    with p.stage("regions"):
        pass
    p.close()
    text = s.getvalue()
    assert text.count("\n") == 1 and text.endswith("\n")  # one line, ended by the summary
    assert "\rbuild 1/3 TT-cross [00:00] TT-cross sweeps 3/8" in text
    assert "build: done, 2 stages in 00:00" in text
    quiet = Tty()
    q = BuildProgress(False, 3, stream=quiet)
    with q.stage("x"):
        assert q.counter("c", 1, "u") is None
    q.close()
    assert quiet.getvalue() == "" and "x" in q.times


# ----------------------------------------------------------------------------------- report
def test_report_sections_first_and_markdown_tables(tmp_path):
    from tango_planner.viz.report import (
        Section,
        append_sections,
        html_markdown,
        write_html_report,
    )

    path = tmp_path / "r.html"
    write_html_report(path, "t", [Section("Study", "<p>s</p>", "study")])
    append_sections(path, [Section("The Panda plan", "<p>p</p>", "execution")], first=True)
    append_sections(path, [Section("Appendix", "<p>a</p>", "appendix")])
    text = path.read_text()
    assert text.index('id="execution"') < text.index('id="study"') < text.index('id="appendix"')
    assert text.index('href="#execution"') < text.index('href="#study"')
    md = "C-space map of x\n| quantity | value |\n|---|---|\n| τ | 0.3890 |\n| regions | a, b |\n"
    html = html_markdown(md)
    assert "<pre>" not in html and html.count("<table") == 1 and "<th>quantity</th>" in html
    assert "<td>τ</td><td>0.3890</td>" in html and "<p>C-space map of x</p>" in html


# ---------------------------------------------------------------------------------- Meshcat
def test_panda7_scene_page_is_small(tmp_path):
    """A panda7 page in a MotionBenchMaker scene: < 5 MB (16.4 MB before the meshes were
    simplified); every simplified link mesh stays within one cell of the original's box."""
    import os

    from tango_planner.planning.trajectory import TrajectoryOptions, time_parameterize
    from tango_planner.robots import get_robot
    from tango_planner.robots.urdf import panda_files
    from tango_planner.scenes import load_scene
    from tango_planner.viz.meshcat_view import MESH_CELL, simplified_mesh, write_view

    r0 = get_robot("panda7")
    robot = r0.with_scene(load_scene("data/mbm/panda/table_pick/scene0001.yaml",
                                     base_frame=r0.base_frame))
    s = np.array([0, -0.785, 0, -2.356, 0, 1.571, 0.785])
    g = np.array([-1.4511, -0.951, 2.419, -1.1391, -2.6474, 2.8246, 0.887])
    tr = time_parameterize(np.vstack([s, g]), robot.velocity_limits, robot.acceleration_limits,
                           TrajectoryOptions(method="jerk", jerk_limits=tuple(robot.jerk_limits)))
    page = write_view(tmp_path / "p7.html", robot, tr)
    assert os.path.getsize(page) < 5e6
    import coal

    mesh = str(panda_files()[0].parents[1] / "meshes" / "visual" / "link0.dae")
    full = coal.MeshLoader().load(mesh, np.ones(3))
    V0 = np.asarray(full.vertices())
    V, F = simplified_mesh(mesh, (1.0, 1.0, 1.0), MESH_CELL)
    assert 0 < F.shape[0] < full.num_tris / 2 and F.max() < V.shape[0]
    assert np.all(V.min(0) >= V0.min(0) - 1e-12) and np.all(V.max(0) <= V0.max(0) + 1e-12)
    assert np.all(np.abs(V.min(0) - V0.min(0)) < MESH_CELL)
    assert np.all(np.abs(V.max(0) - V0.max(0)) < MESH_CELL)
