"""Jerk-limited trajectories and controller-ready export, checked independently of the exporter.

The independent check (:func:`independent_limit_check`) reads what a controller would read (the
exported file) and uses only the file's positions and times: uniform spacing, finite differences
for velocity, acceleration and jerk against the robot's published limits times the speed, rest at
both ends, first/last sample equal to start/goal, locked joints constant, and every sample safe
under the true metric and self-collision.

Why finite differences can be held to the limits themselves: the k-th difference of samples
``h`` apart, divided by ``h^k``, is a B-spline-weighted *average* of the k-th derivative over the
window, so it never exceeds the derivative's largest magnitude. The only slack is floating-point
rounding of the positions (written with 17 significant digits, i.e. read back exactly), bounded by
``2^k · 4 ε · max|q| / h^k``; we allow ``1e-9`` relative on top of it.
"""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.errors import ConfigError, InputError
from tango_planner.io.trajectory_export import (
    MAX_SAMPLES,
    check_rate,
    check_sample_count,
    export_format,
    export_trajectory,
    joint_layout,
)
from tango_planner.planning.execution import (
    jerk_limited_profile,
    min_duration,
    sample_uniform,
)
from tango_planner.planning.trajectory import (
    TrajectoryOptions,
    time_parameterize,
    verify_executed,
)
from tango_planner.planning.verify import densify, verify_path
from tango_planner.robots import get_robot

PANDA_V = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
PANDA_A = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])
PANDA_J = np.array([7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0])


# ------------------------------------------------------------------------------ readers
def read_csv(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    assert header[0] == "t"
    n = (len(header) - 1) // 3
    names = header[1:1 + n]
    assert header[1 + n:1 + 2 * n] == [f"{j}_vel" for j in names]
    assert header[1 + 2 * n:] == [f"{j}_acc" for j in names]
    return names, data[:, 0], data[:, 1:1 + n], data[:, 1 + n:1 + 2 * n], data[:, 1 + 2 * n:]


def read_json(path):
    d = json.loads(open(path).read())
    return (d["joint_names"], np.array(d["times"]), np.array(d["positions"]),
            np.array(d["velocities"]), np.array(d["accelerations"]))


def read_yaml(path):
    yaml = pytest.importorskip("yaml")
    d = yaml.load(open(path).read(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    pts = d["points"]
    t = np.array([p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"]
                  for p in pts])
    return (d["joint_names"], t, np.array([p["positions"] for p in pts]),
            np.array([p["velocities"] for p in pts]), np.array([p["accelerations"] for p in pts]))


READERS = {"csv": read_csv, "json": read_json, "yaml": read_yaml}


def independent_limit_check(names, t, P, V, A, *, rate, vel, acc, jerk, active, start, goal,
                            locked, safe_set=None, time_tol=1e-12):
    """Check exported samples against limits using finite differences of the positions."""
    h = 1.0 / rate
    T, J = P.shape
    assert T >= 4 and J == len(names)
    # uniform spacing, starting at 0
    assert t[0] == 0.0
    np.testing.assert_allclose(np.diff(t), h, rtol=0, atol=max(time_tol, 1e-12 * t[-1]))
    # finite differences within the limits (see the module docstring for the tolerance)
    Pa = P[:, active]
    scale = float(np.max(np.abs(Pa)))
    eps = np.finfo(float).eps
    for k, lim in ((1, vel), (2, acc), (3, jerk)):
        d = np.diff(Pa, n=k, axis=0) / h**k
        slack = (2**k) * 4 * eps * scale / h**k
        ratio = np.max(np.abs(d), axis=0) / lim
        assert np.all(np.abs(d) <= lim * (1 + 1e-9) + slack), (k, ratio)
    # the velocity and acceleration columns agree with the positions (bounds from the jerk)
    jmax = float(np.max(jerk))
    vc = (Pa[2:] - Pa[:-2]) / (2 * h)
    assert np.max(np.abs(vc - V[1:-1, active])) <= jmax * h * h / 6 * 1.01 + 1e-9
    ac = (Pa[2:] - 2 * Pa[1:-1] + Pa[:-2]) / h**2
    assert np.max(np.abs(ac - A[1:-1, active])) <= jmax * h / 3 * 1.01 + 1e-6
    # rest at both ends, start and goal
    for k in (0, -1):
        assert np.all(V[k] == 0.0) and np.all(A[k] == 0.0)
    np.testing.assert_allclose(Pa[0], start, rtol=0, atol=1e-12)
    np.testing.assert_allclose(Pa[-1], goal, rtol=0, atol=1e-12)
    # locked joints constant at their values, at rest
    for name, value in locked.items():
        j = names.index(name)
        assert np.all(P[:, j] == value) and np.all(V[:, j] == 0) and np.all(A[:, j] == 0)
    if safe_set is not None:
        rep = safe_set.classify(Pa)
        assert np.all(rep.safe), int(np.sum(~rep.safe))


# ------------------------------------------------------------------------------ the profile
def test_profile_is_ruckig_phase_synchronization_and_stays_on_segments():
    ruckig = pytest.importorskip("ruckig")
    W = np.array([[0.0, 0.0, 0.0, 0.0], [1.0, -0.5, 0.2, 0.7], [1.0, 0.3, 0.2, 0.0],
                  [1.001, 0.3, 0.2, 0.0]])
    v, a, j = PANDA_V[:4], PANDA_A[:4], PANDA_J[:4]
    prof = jerk_limited_profile(W, v, a, j)
    # the first segment against Ruckig's own n-joint phase-synchronized solution
    inp = ruckig.InputParameter(4)
    inp.current_position, inp.target_position = W[0].tolist(), W[1].tolist()
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = v.tolist(), a.tolist(), j.tolist()
    inp.synchronization = ruckig.Synchronization.Phase
    tr = ruckig.Trajectory(4)
    assert ruckig.Ruckig(4).calculate(inp, tr) == ruckig.Result.Working
    np.testing.assert_allclose(prof.t_breaks[1], tr.duration, rtol=1e-12)
    ts = np.linspace(0, tr.duration, 301)
    ref = np.array([tr.at_time(x)[0] for x in ts])
    np.testing.assert_allclose(prof.evaluate(ts)[0], ref, atol=1e-12)
    # every sample is on its straight segment and at rest at the vertices
    t = np.linspace(0, prof.duration, 5001)
    q, qd, qdd, qddd = prof.evaluate(t)
    k = np.clip(np.searchsorted(prof.t_breaks, t, side="right") - 1, 0, 2)
    rel = q - W[k]
    u = np.diff(W, axis=0)[k]
    s = np.sum(rel * u, axis=1) / np.sum(u * u, axis=1)
    assert np.all((s >= -1e-12) & (s <= 1 + 1e-12))
    np.testing.assert_allclose(rel, s[:, None] * u, atol=1e-12)
    for tb, w in zip(prof.t_breaks, W, strict=True):
        qb, vb, ab, _ = prof.evaluate([tb])
        np.testing.assert_allclose(qb[0], w, atol=1e-12)
        assert np.max(np.abs(vb)) < 1e-9 and np.max(np.abs(ab)) < 1e-6
    # analytic limits; the long segments reach them (time-optimal)
    for x, lim in ((qd, v), (qdd, a), (qddd, j)):
        assert np.all(np.abs(x) <= lim * (1 + 1e-9))
    assert np.max(np.abs(qd) / v) > 0.999


@pytest.mark.parametrize("speed", [1.0, 0.5, 0.1])
def test_speed_scales_all_three_limits(speed):
    W = np.array([[0.0, 0.0, 0.0], [2.0, -1.0, 0.5]])
    v, a, j = np.full(3, 2.0), np.full(3, 10.0), np.full(3, 5000.0)
    prof = jerk_limited_profile(W, v, a, j, speed=speed)
    _, _q, qd, qdd, qddd = sample_uniform(prof, 2000.0)
    for x, lim in ((qd, v), (qdd, a), (qddd, j)):
        peak = np.max(np.abs(x[:, 0]))
        assert peak <= speed * lim[0] * (1 + 1e-9)
        assert peak >= 0.99 * speed * lim[0]  # a 2-rad move reaches every limit
    # cruise phase L/(S v_s) plus ramps v_s/a_s + a_s/j_s, which do not change with S
    u = np.abs(W[1] - W[0]) / np.linalg.norm(W[1] - W[0])
    vs, as_, js = (np.min(x / u) for x in (v, a, j))
    expected = np.linalg.norm(W[1] - W[0]) / (speed * vs) + vs / as_ + as_ / js
    np.testing.assert_allclose(prof.duration, expected, rtol=1e-9)


def test_profile_errors_and_degenerate_paths():
    v, a, j = np.ones(2), np.ones(2), np.ones(2)
    with pytest.raises(InputError, match="speed"):
        jerk_limited_profile(np.zeros((2, 2)), v, a, j, speed=0.0)
    with pytest.raises(InputError, match="speed"):
        jerk_limited_profile(np.zeros((2, 2)), v, a, j, speed=1.5)
    with pytest.raises(InputError, match="jerk_limits"):
        jerk_limited_profile(np.zeros((2, 2)), v, a, [1.0, -1.0])
    with pytest.raises(InputError, match="finite"):
        jerk_limited_profile(np.array([[0.0, np.nan]]), v, a, j)
    with pytest.raises(ConfigError, match="jerk_limits"):  # None: PlanOptions fills them in
        time_parameterize(np.zeros((2, 2)), v, a, TrajectoryOptions(method="jerk"))
    with pytest.raises(ConfigError, match="speed"):
        TrajectoryOptions(speed=0.0)
    # a single point: zero duration, at rest
    tr = time_parameterize(np.array([[0.3, 0.4], [0.3, 0.4]]), v, a,
                           TrajectoryOptions(method="jerk", jerk_limits=(1.0, 1.0)))
    assert tr.duration_s == 0.0 and tr.positions.shape == (1, 2)
    q, qd, _ = tr.sample([0.0, 1.0])
    np.testing.assert_allclose(q, [[0.3, 0.4], [0.3, 0.4]])
    assert np.all(qd == 0)
    # min_duration bounds every path's duration from below
    W = np.array([[0.0, 0.0], [1.0, 0.2], [0.5, 1.0]])
    assert min_duration(W[0], W[-1], v, a, j) <= jerk_limited_profile(W, v, a, j).duration


def test_stop_trajectory_sample_is_exact_between_samples():
    W = np.array([[0.0, 0.0], [1.0, 0.5], [0.2, 0.9]])
    tr = time_parameterize(W, [2.0, 2.0], [10.0, 10.0], TrajectoryOptions(max_step=0.05))
    mid = 0.5 * (tr.times[1:] + tr.times[:-1])
    q, qd, _ = tr.sample(mid)
    # positions stay on the polyline and velocity is the mean of the neighbours' (constant acc.)
    np.testing.assert_allclose(qd, 0.5 * (tr.velocities[1:] + tr.velocities[:-1]), atol=1e-9)
    d = np.linalg.norm(q - tr.positions[:-1], axis=1) + np.linalg.norm(tr.positions[1:] - q,
                                                                       axis=1)
    np.testing.assert_allclose(d, np.linalg.norm(np.diff(tr.positions, axis=0), axis=1),
                               atol=1e-9)


# ------------------------------------------------------------------------------ panda4 export
@pytest.fixture(scope="module")
def panda4_case():
    from tango_planner.metrics import DensityOptions, make_density
    from tango_planner.metrics.safety import make_safe_set

    robot = get_robot("panda4")
    safe = make_safe_set(make_density(robot, DensityOptions(gamma=0.1)), n_samples=2000)
    W = np.array([[0.0, -0.5, 0.0, -2.0], [0.6, -0.1, 0.3, -1.7], [1.0, 0.3, 0.5, -1.2]])
    assert verify_path(densify(W, 0.005), safe).ok  # a safe polyline (ground truth for the test)
    return robot, safe, W


@pytest.mark.parametrize("speed", [1.0, 0.5])
@pytest.mark.parametrize("ext", ["csv", "json", "yaml"])
def test_panda4_export_passes_independent_check(panda4_case, tmp_path, speed, ext):
    robot, safe, W = panda4_case
    opts = TrajectoryOptions(method="jerk", jerk_limits=tuple(robot.jerk_limits), speed=speed,
                             max_step=0.005)
    tr = time_parameterize(W, robot.velocity_limits, robot.acceleration_limits, opts)
    assert tr.method == "jerk" and tr.max_jerk_ratio is not None
    assert tr.max_jerk_ratio <= speed * (1 + 1e-9)
    assert verify_path(tr.positions, safe).ok
    assert np.max(np.linalg.norm(np.diff(tr.positions, axis=0), axis=1)) <= 0.005 + 1e-12
    path = tmp_path / f"traj.{ext}"
    st = export_trajectory(path, tr, robot, rate=1000.0)
    assert verify_executed(tr, safe, st.times).ok
    names, t, P, V, A = READERS[ext](path)
    # every joint of the real arm, in URDF order; the locked ones at the SRDF pose
    assert names == [f"panda_joint{i}" for i in range(1, 8)]
    locked = {k: v for k, v in robot.locked if k in names}
    assert set(locked) == {"panda_joint5", "panda_joint6", "panda_joint7"}
    independent_limit_check(names, t, P, V, A, rate=1000.0, vel=PANDA_V[:4] * speed,
                            acc=PANDA_A[:4] * speed, jerk=PANDA_J[:4] * speed,
                            active=[0, 1, 2, 3], start=W[0], goal=W[-1], locked=locked,
                            safe_set=safe, time_tol=1e-9 if ext == "yaml" else 1e-12)


def test_independent_check_catches_a_violation(panda4_case, tmp_path):
    """The check can fail: an unlimited-jerk (trapezoid) trajectory violates the jerk limits."""
    robot, _safe, W = panda4_case
    tr = time_parameterize(W, robot.velocity_limits, robot.acceleration_limits,
                           TrajectoryOptions(method="stop", max_step=0.005))
    export_trajectory(tmp_path / "stop.json", tr, robot, rate=1000.0)
    names, t, P, V, A = read_json(tmp_path / "stop.json")
    with pytest.raises(AssertionError):
        independent_limit_check(names, t, P, V, A, rate=1000.0, vel=PANDA_V[:4],
                                acc=PANDA_A[:4], jerk=PANDA_J[:4], active=[0, 1, 2, 3],
                                start=W[0], goal=W[-1], locked={})


def test_export_errors(panda4_case, tmp_path):
    robot, _, W = panda4_case
    tr = time_parameterize(W, robot.velocity_limits, robot.acceleration_limits,
                           TrajectoryOptions(method="jerk", jerk_limits=tuple(robot.jerk_limits)))
    with pytest.raises(InputError, match=r"\.csv, \.json"):
        export_format("traj.txt")
    for bad in (0.0, -5.0, float("nan"), float("inf"), 1e6):
        with pytest.raises(InputError, match="rate"):
            check_rate(bad)
    with pytest.raises(InputError, match="samples"):
        check_sample_count(MAX_SAMPLES, 1000.0)
    with pytest.raises(InputError, match="does not exist"):
        export_trajectory(tmp_path / "missing" / "t.csv", tr, robot)
    names, values, active = joint_layout(robot, include_gripper=True)
    assert names[-2:] == ("panda_finger_joint1", "panda_finger_joint2")
    assert np.isnan(values[active]).all()


def test_export_is_atomic_and_follows_a_symlink(panda4_case, tmp_path, monkeypatch):
    """The shared atomic writer: a symlink's target is replaced (the link kept), and a write
    that fails half-way leaves the old file and no temporary file behind."""
    import tango_planner.io.trajectory_export as te

    robot, _, W = panda4_case
    tr = time_parameterize(W, robot.velocity_limits, robot.acceleration_limits,
                           TrajectoryOptions(method="stop", max_step=0.005))
    real = tmp_path / "real.json"
    real.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(real)
    export_trajectory(link, tr, robot, rate=200.0)
    assert link.is_symlink() and read_json(real)[2].shape[1] == 7

    def broken(st):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(te, "_json_text", broken)
    before = real.read_text()
    with pytest.raises(InputError, match="No space left"):
        export_trajectory(real, tr, robot, rate=200.0)
    assert real.read_text() == before
    assert not [f for f in tmp_path.iterdir() if f.name.endswith(".tmp")]


# ------------------------------------------------------------------------------ CLI, planar3
def _pair(m):
    return ",".join(map(str, m.regions[0].seed)), ",".join(map(str, m.regions[-1].seed))


@pytest.mark.parametrize("speed", ["1.0", "0.5"])
def test_cli_plan_exports_checked_trajectory(tiny_map_path, tiny_map, tmp_path, capsys, speed):
    s, g = _pair(tiny_map)
    out = tmp_path / "t.csv"
    capsys.readouterr()
    view = tmp_path / "v.html"
    code = main(["plan", str(tiny_map_path), "--start", s, "--goal", g, "--trajectory",
                 str(out), "--rate", "500", "--speed", speed, "--json", "--view", str(view)])
    d = json.loads(capsys.readouterr().out)
    assert code == (0 if d["success"] else 1)
    if not d["success"]:
        pytest.skip(f"query failed: {d['status']}")
    assert d["trajectory"]["method"] == "jerk" and d["trajectory"]["speed"] == float(speed)
    assert d["written"]["trajectory"]["rate_hz"] == 500.0
    assert d["written"]["view"]["file"] == str(view)
    assert "<title>tango plan: planar3</title>" in view.read_text(encoding="utf-8")
    r = tiny_map.robot
    names, t, P, V, A = read_csv(out)
    assert names == list(r.joint_names)
    sp = float(speed)
    independent_limit_check(names, t, P, V, A, rate=500.0, vel=r.velocity_limits * sp,
                            acc=r.acceleration_limits * sp, jerk=np.full(3, 5000.0) * sp,
                            active=[0, 1, 2], start=np.array(d["start"]),
                            goal=np.array(d["goal"]), locked={}, safe_set=tiny_map.safe_set)


@pytest.mark.parametrize("argv, needle", [
    (["--trajectory", "t.txt"], ".csv, .json"),
    (["--trajectory", "t.csv", "--rate", "0"], "--rate"),
    (["--trajectory", "t.csv", "--rate", "nan"], "--rate"),
    (["--trajectory", "t.csv", "--rate", "1e7"], "--rate"),
    (["--speed", "0"], "--speed"),
    (["--speed", "1.5"], "--speed"),
    (["--view", "v.png"], ".html"),
    (["--blend", "--timing", "jerk"], "--blend"),
    (["--joint-names", "panda_=fr3_"], "--trajectory"),
    (["--trajectory", "t.csv", "--joint-names", "nope"], "--joint-names"),
    (["--trajectory", "t.csv", "--joint-names", "zz_=fr3_"], "--joint-names"),
    (["--smooth", "--timing", "jerk"], "--smooth"),
    (["--trajectory", "t.csv", "--rate", "10000", "--speed", "1e-4"], "samples"),
])
def test_cli_execution_option_errors_exit_2(tiny_map_path, tiny_map, tmp_path, capsys, argv,
                                            needle):
    s, g = _pair(tiny_map)
    argv = [str(tmp_path / a) if a.startswith(("t.", "v.")) else a for a in argv]
    capsys.readouterr()
    assert main(["plan", str(tiny_map_path), "--start", s, "--goal", g, *argv]) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1, err
    assert not list(tmp_path.iterdir())  # nothing written before the error


def test_bench_trajectory_runs_and_checks_files(tiny_map_path, capsys):
    capsys.readouterr()
    assert main(["bench", "trajectory", str(tiny_map_path), "--pairs", "2", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)["summary"]
    assert d["robot"] == "planar3" and d["pairs"] == 2
    assert d["export_check_passed"] == {"jerk_1.0": d["n_solved"], "jerk_0.5": d["n_solved"]}
    if d["n_solved"]:
        med = d["durations_median_min_max"]
        assert med["jerk_0.5"][0] > med["jerk_1.0"][0] >= med["stop"][0] * 0.999


def test_panda7_export_all_joints_and_dense_recheck(tmp_path):
    """panda7: no locked arm joint; at 1 kHz samples can be > 0.005 rad apart (2-norm of the
    seven velocity limits ≈ 6.3 rad/s), so the re-check also runs on a denser sampling."""
    from tango_planner.metrics import DensityOptions, make_density
    from tango_planner.metrics.safety import make_safe_set

    robot = get_robot("panda7")
    safe = make_safe_set(make_density(robot, DensityOptions(gamma=0.1)), n_samples=2000)
    W = np.array([[0.0, -0.5, 0.0, -2.0, 0.0, 1.57, 0.785],
                  [0.8, 0.2, 0.4, -1.4, 0.6, 1.9, 0.2]])
    assert verify_path(densify(W, 0.005), safe).ok
    tr = time_parameterize(W, robot.velocity_limits, robot.acceleration_limits,
                           TrajectoryOptions(method="jerk", jerk_limits=tuple(robot.jerk_limits),
                                             max_step=0.005))
    st = export_trajectory(tmp_path / "t.json", tr, robot, rate=250.0)
    assert np.max(np.linalg.norm(np.diff(st.positions, axis=0), axis=1)) > 0.005
    check = verify_executed(tr, safe, st.times)
    assert check.ok and check.n_checked > st.times.size  # the denser sampling was checked
    names, t, P, V, A = read_json(tmp_path / "t.json")
    assert names == [f"panda_joint{i}" for i in range(1, 8)]
    independent_limit_check(names, t, P, V, A, rate=250.0, vel=PANDA_V, acc=PANDA_A,
                            jerk=PANDA_J, active=list(range(7)), start=W[0], goal=W[-1],
                            locked={}, safe_set=safe)


def test_bench_trajectory_needs_a_map_or_a_robot(tiny_map_path, capsys):
    capsys.readouterr()
    assert main(["bench", "trajectory", "--pairs", "1"]) == 2
    assert main(["bench", "trajectory", str(tiny_map_path), "--robot", "planar3"]) == 2
    assert main(["bench", "trajectory", "--robot", "planar3", "--pairs", "0"]) == 2
    assert "either a map" in capsys.readouterr().err
