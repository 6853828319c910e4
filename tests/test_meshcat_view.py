"""The Meshcat page: self-contained, loads in headless Chromium without errors, draws the robot.

The browser tests need Debian's ``chromium`` (``.ci/run`` installs it when running as root); they
are skipped only where it is not installed.
"""

from __future__ import annotations

import re
import shutil
import subprocess

import numpy as np
import pytest

from tango_planner.errors import InputError
from tango_planner.planning.trajectory import TrajectoryOptions, time_parameterize
from tango_planner.robots import get_robot
from tango_planner.viz.meshcat_view import ViewObstacle, view_html, write_view

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed")

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--enable-logging=stderr",
                  "--v=0", "--window-size=800,600"]
#: Milliseconds Chromium waits before the screenshot; a second, longer try when the first
#: picture is not drawn yet (the Panda page is ~16 MB of meshes, slow to decode on a busy CPU).
SHOT_TIMEOUTS_MS = (10_000, 40_000)
#: Console messages that are not errors of the page (software WebGL in a headless browser).
BENIGN = ("Automatic fallback to software WebGL", "GL Driver Message", "ColladaLoader")


def _trajectory(robot, W):
    return time_parameterize(np.asarray(W), robot.velocity_limits, robot.acceleration_limits,
                             TrajectoryOptions(method="jerk",
                                               jerk_limits=tuple(robot.jerk_limits)))


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    d = tmp_path_factory.mktemp("view")
    planar = get_robot("planar3")
    panda = get_robot("panda4")
    out = {}
    out["planar3"] = write_view(d / "planar3.html", planar,
                                _trajectory(planar, [[0.3, 1.2, -0.8], [1.6, -0.9, 1.1]]))
    box = ViewObstacle("table", "box", (0.6, 0.6, 0.05),
                       tuple(np.array([[1, 0, 0, 0.55], [0, 1, 0, 0.0], [0, 0, 1, 0.2],
                                       [0, 0, 0, 1.0]]).ravel().tolist()))
    out["panda4"] = write_view(d / "panda4.html", panda,
                               _trajectory(panda, [[0.0, -0.5, 0.0, -2.0], [1.0, 0.3, 0.5, -1.2]]),
                               obstacles=[box], title="tango plan: panda4")
    return out


def test_page_is_self_contained(pages):
    for path in pages.values():
        text = open(path, encoding="utf-8").read()
        # no script, style sheet or image is loaded from the network
        remote = re.findall(r'(?:src|href)\s*=\s*["\']((?:https?:)?//[^"\']*)', text)
        assert remote == [] or all("immersiveweb" in m for m in remote), remote
        assert not re.search(r'<script[^>]+src=["\']https?://', text)
        assert "<canvas" in text or "three" in text.lower()
    assert "<title>tango plan: panda4</title>" in open(pages["panda4"], encoding="utf-8").read()


def _shoot(tmp_path, page, timeout_ms=SHOT_TIMEOUTS_MS[0]):
    shot = tmp_path / f"shot-{timeout_ms}.png"
    cmd = [CHROMIUM, *CHROMIUM_FLAGS, f"--timeout={timeout_ms}",
           f"--user-data-dir={tmp_path / f'profile-{timeout_ms}'}",
           f"--screenshot={shot}", f"file://{page}"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=180, check=False)
    return proc, shot


def _commands(page) -> bytes:
    """The page's Meshcat commands (base64 msgpack blobs), decoded and concatenated."""
    import base64

    text = open(page, encoding="utf-8").read()
    blobs = re.findall(r'data:application/octet-binary;base64,([A-Za-z0-9+/=]+)', text)
    assert blobs
    return b"".join(base64.b64decode(b) for b in blobs)


def _png(path):
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int64)


@needs_chromium
@pytest.mark.parametrize("robot", ["planar3", "panda4"])
def test_page_loads_in_chromium_without_errors_and_draws(pages, tmp_path, robot):
    for timeout_ms in SHOT_TIMEOUTS_MS:
        proc, shot = _shoot(tmp_path, pages[robot], timeout_ms)
        assert proc.returncode == 0, proc.stderr[-2000:]
        console = [ln for ln in proc.stderr.splitlines() if "CONSOLE" in ln]
        errors = [ln for ln in console
                  if re.search(r"Uncaught|Error|Failed|net::ERR", ln) and not any(
                      b in ln for b in BENIGN)]
        print(f"{robot} ({timeout_ms} ms): {len(console)} console lines, {len(errors)} errors")
        assert errors == [], errors
        drawn = _drawn(_png(shot), robot)
        if all(drawn.values()):
            break
    assert all(drawn.values()), drawn


def _drawn(img, robot):
    """Which of the expected things the screenshot shows."""
    assert img.shape[0] >= 500 and img.shape[1] >= 700
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    n_colours = len(np.unique(img.reshape(-1, 3), axis=0))
    # the start marker (red sphere) and, for planar3, the blue links are on screen
    red = np.sum((r > 150) & (g < 80) & (b < 80))
    print(f"{robot}: {n_colours} colours, {red} red pixels")
    out = {"colours": bool(n_colours > 50), "start marker": bool(red > 10)}
    if robot == "planar3":
        out["links"] = bool(np.sum((b > r + 60) & (b > 120)) > 500)
    else:
        # the robot's light meshes stand out from the background near the image centre
        centre = img[150:450, 250:550].reshape(-1, 3)
        out["meshes"] = bool(np.sum(np.all(centre > 215, axis=1)) > 500)
    return out


def test_view_errors(tmp_path):
    robot = get_robot("planar3")
    tr = _trajectory(robot, [[0.3, 1.2, -0.8], [1.6, -0.9, 1.1]])
    with pytest.raises(InputError, match="fps"):
        view_html(robot, tr, fps=0.0)
    with pytest.raises(InputError, match="joints"):
        view_html(get_robot("panda4"), tr)
    with pytest.raises(InputError, match="does not exist"):
        write_view(tmp_path / "no" / "v.html", robot, tr)
    with pytest.raises(InputError, match="shape"):
        ViewObstacle("x", "cone", (1.0,))
    with pytest.raises(InputError, match="positive sizes"):
        ViewObstacle("x", "box", (1.0, 1.0))


def test_attached_shapes_move_with_their_link(tmp_path):
    """The view places an attached box at the link's pinocchio placement times its pose, and
    draws it (its object is in the page)."""
    import pinocchio as pin

    from tango_planner.robots.urdf import panda_files
    from tango_planner.scenes import AttachedObject, Box, Pose, Scene
    from tango_planner.viz.meshcat_view import _UrdfScene, attached_obstacles

    held = AttachedObject("panda_hand", (Box("held part", [0.1, 0.1, 0.1],
                                             Pose([0.0, 0.0, 0.16], [0.0, 0.0, 0.3826834,
                                                                     0.9238795])),))
    robot = get_robot("panda4").with_scene(Scene(attached=(held,)))
    (ob,) = attached_obstacles(robot.scene)
    assert ob.name == "attached-held_part" and ob.shape == "box"
    urdf, _, share = panda_files()
    view = _UrdfScene(robot, str(urdf), [str(share)])
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    rng = np.random.default_rng(4)
    for _ in range(5):
        q = rng.uniform(robot.lower, robot.upper)
        full = pin.neutral(model)
        for name, v in zip(robot.joint_names, q, strict=True):
            full[model.joints[model.getJointId(name)].idx_q] = v
        for name, v in dict(robot.locked).items():
            if model.existJointName(name):
                full[model.joints[model.getJointId(name)].idx_q] = v
        pin.framesForwardKinematics(model, data, full)
        hand = data.oMf[model.getFrameId("panda_hand")].homogeneous
        want = hand @ np.asarray(ob.pose).reshape(4, 4)
        (got,) = view.attached_poses(q, robot.scene)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
    traj = _trajectory(robot, [[0.0, -0.5, 0.0, -2.0], [1.0, 0.3, 0.5, -1.2]])
    page = write_view(tmp_path / "held.html", robot, traj)
    assert b"/tango/attached/attached-held_part" in _commands(page)
    bad = Scene(attached=(AttachedObject("no_such_link", (Box("x", [0.1, 0.1, 0.1],
                                                              Pose([0, 0, 0])),)),))
    with pytest.raises(InputError):
        view.attached_poses(np.zeros(4), bad)


def test_a_urdf_without_its_visual_meshes_is_drawn_with_its_collision_meshes(tmp_path):
    """The shipped Fetch has its collision meshes only (its URDF names .dae visuals that are
    not there): the page still draws the robot, from the collision geometry."""
    from tango_planner.bench.mbm_problems import FETCH_ROBOT_FILE
    from tango_planner.robots.robot_file import load_robot_file

    fetch = load_robot_file(FETCH_ROBOT_FILE)
    assert not list(FETCH_ROBOT_FILE.parent.glob("meshes/*.dae"))
    mid = 0.5 * (fetch.lower + fetch.upper)
    path = write_view(tmp_path / "fetch.html", fetch,
                      _trajectory(fetch, [mid, mid + 0.2 * (fetch.upper - mid)]))
    # one object per collision geometry: the base, the torso, every arm link, the fingers
    drawn = set(re.findall(rb"/tango/robot/\d+_([A-Za-z_]+?)_\d+", _commands(path)))
    assert {b"base_link", b"torso_lift_link", b"shoulder_pan_link", b"wrist_roll_link",
            b"gripper_link", b"l_gripper_finger_link"} <= drawn
