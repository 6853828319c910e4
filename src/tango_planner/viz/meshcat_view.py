"""A self-contained Meshcat page: the robot animated along a trajectory, its TCP path, obstacles.

:func:`write_view` uses Drake's :class:`~pydrake.geometry.Meshcat` (a local server on a free
localhost port, started and stopped here) and writes :meth:`Meshcat.StaticHtml`: one HTML file
with the viewer's JavaScript and every mesh embedded, which opens in a browser with no network.

* **URDF robots** (the Panda): the URDF's visual meshes (Collada files from
  ``example-robot-data``, read by coal's mesh loader) are simplified by vertex clustering on a
  :data:`MESH_CELL` grid and sent as triangle meshes, placed with pinocchio's forward kinematics
  of the *full* model (locked joints at their locked values), one
  :class:`~pydrake.geometry.MeshcatAnimation` key frame per frame. The Panda's ten Collada files
  are 10.5 MB of text (133 k triangles): embedded as they are, they made a 16 MB page that took
  headless Chromium minutes to draw; at 5 mm they are 48 k triangles (see docs/execution.md for
  the measured page size). (Drake's own parser is not used: it rejects the Panda URDF's ``.stl``
  collision meshes.)
* **Planar arms**: links as cylinders, joints as spheres, in the ``z = 0`` plane.
* The **TCP path** of the whole trajectory is drawn as a line (orange), start and goal as
  small spheres (red, green).
* The **camera** looks at the robot's base from the distance at which the robot's bounding box
  over the whole motion fills the view.
* **Obstacles**: :class:`ViewObstacle` values (boxes, spheres, cylinders with a pose) are drawn
  as they are given, and the robot's scene (:attr:`Robot.scene
  <tango_planner.robots.Robot.scene>`, e.g. the one embedded in a map) is drawn with it: boxes,
  spheres and cylinders through :func:`scene_obstacles`, meshes as triangle meshes; its
  attached shapes (primitives; orange) move with their links (:func:`attached_obstacles`).
"""

from __future__ import annotations

import functools
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import DependencyMissingError, InputError
from tango_planner.viz.report import _write_atomic

if TYPE_CHECKING:
    from tango_planner.planning.trajectory import Trajectory
    from tango_planner.robots.robot import Robot
    from tango_planner.scenes.scene import Scene

__all__ = ["MESH_CELL", "ViewObstacle", "attached_obstacles", "scene_obstacles",
           "simplified_mesh", "view_html", "write_view"]

#: Colour of attached shapes (orange, translucent).
ATTACHED_RGBA = (0.95, 0.55, 0.15, 0.8)
#: Colour of scene objects (grey-blue, translucent).
SCENE_RGBA = (0.45, 0.55, 0.7, 0.55)
#: The primitives drawn, with their number of sizes; each is Drake's shape of that name
#: (``box`` → ``pydrake.geometry.Box(x, y, z)``, ``capsule`` → ``Capsule(radius, length)``, ...).
VIEW_PRIMITIVES = {"box": 3, "sphere": 1, "cylinder": 2, "capsule": 2, "ellipsoid": 3}

FloatArray = NDArray[np.float64]
#: Grid spacing (m) of the vertex clustering that simplifies a robot's visual meshes.
MESH_CELL = 0.005
#: Vertical field of view of Meshcat's default camera (three.js ``PerspectiveCamera``), degrees.
_FOV_DEG = 75.0
#: Fraction of the distance at which a sphere about the base holding the robot's box would touch
#: the edges of the view: the box is smaller than that sphere, so 0.75 still shows all of the
#: robot on an 800 × 600 view (checked on panda4, panda7 and planar3 pages in headless Chromium).
_FILL = 0.75


@dataclass(frozen=True)
class ViewObstacle:
    """A workspace obstacle to draw.

    Attributes
    ----------
    name : str
        Unique name (letters, digits, ``_``, ``-``).
    shape : {"box", "sphere", "cylinder", "capsule", "ellipsoid"}
        One of :data:`VIEW_PRIMITIVES`.
    size : tuple of float
        Box: full side lengths ``(x, y, z)`` in m; sphere: ``(radius,)``; cylinder and capsule:
        ``(radius, length)`` along its z axis; ellipsoid: the three semi-axes.
    pose : tuple of float
        Row-major 4×4 homogeneous transform world ← obstacle (16 values); default identity.
    rgba : tuple of float
        Colour, each in [0, 1].
    """

    name: str
    shape: str
    size: tuple[float, ...]
    pose: tuple[float, ...] = field(default=tuple(np.eye(4).ravel().tolist()))
    rgba: tuple[float, float, float, float] = (0.8, 0.2, 0.2, 0.6)

    def __post_init__(self) -> None:
        n = VIEW_PRIMITIVES.get(self.shape)
        if n is None:
            raise InputError(f"obstacle {self.name!r}: shape must be one of "
                             f"{', '.join(VIEW_PRIMITIVES)}, got {self.shape!r}")
        if len(self.size) != n or not all(np.isfinite(s) and s > 0 for s in self.size):
            raise InputError(f"obstacle {self.name!r}: a {self.shape} needs {n} positive sizes, "
                             f"got {self.size}")
        if len(self.pose) != 16 or not all(np.isfinite(self.pose)):
            raise InputError(f"obstacle {self.name!r}: pose must be 16 finite numbers (4×4)")


def _view_name(name: str) -> str:
    return "".join(c if c.isalnum() or c in "_-" else "_" for c in name) or "object"


def _pose_matrix(pose: Any) -> FloatArray:
    """The 4×4 homogeneous transform of a scene :class:`~tango_planner.scenes.scene.Pose`."""
    out = np.eye(4)
    out[:3, :3] = pose.rotation
    out[:3, 3] = pose.position
    return out


def _primitives(objects: Sequence[Any], prefix: str, rgba: tuple[float, float, float, float]
                ) -> list[ViewObstacle]:
    """``objects`` with a primitive as :class:`ViewObstacle` values named ``prefix`` + name."""
    out = []
    for obj in objects:
        prim = obj.primitive()
        if prim is None:
            continue
        flat = tuple(float(v) for v in _pose_matrix(obj.pose).ravel())
        out.append(ViewObstacle(prefix + _view_name(obj.name), prim[0], prim[1], flat, rgba))
    return out


def scene_obstacles(scene: Scene) -> list[ViewObstacle]:
    """The objects of ``scene`` drawn as primitives, as :class:`ViewObstacle` values.

    Each object says how it is drawn (:meth:`SceneObject.primitive
    <tango_planner.scenes.scene.SceneObject.primitive>`); objects without a primitive (meshes)
    are left out (:func:`view_html` draws their triangles). Names are made of letters, digits,
    ``_`` and ``-`` (other characters become ``_``), prefixed ``scene-``.
    """
    return _primitives(scene.objects, "scene-", SCENE_RGBA)


def attached_obstacles(scene: Scene) -> list[ViewObstacle]:
    """The attached shapes of ``scene`` drawn as primitives (poses in their link's frame;
    :meth:`_UrdfScene.attached_poses` places them), named ``attached-<name>``. Attached meshes
    are left out of the view (the collision checks still use them)."""
    return _primitives([o for a in scene.attached for o in a.objects], "attached-",
                       ATTACHED_RGBA)


def _drake() -> Any:
    try:
        import pydrake.geometry as geometry
        import pydrake.math as dmath
    except ImportError:  # pragma: no cover - drake is a hard dependency
        raise DependencyMissingError("the Meshcat view needs drake; install it with "
                                     "'pip install drake'") from None
    return geometry, dmath


def _urdf_path(robot: Robot) -> tuple[str, list[str]] | None:
    """The robot's URDF and package folders (any robot built from a URDF), or None."""
    from tango_planner.robots.urdf import robot_urdf

    return robot_urdf(robot)


class _UrdfScene:
    """Visual meshes of a URDF robot placed by pinocchio forward kinematics."""

    def __init__(self, robot: Robot, urdf: str, package_dirs: list[str]) -> None:
        import pinocchio as pin

        self.pin = pin
        self.model = pin.buildModelFromUrdf(urdf)
        try:
            self.geom = pin.buildGeomFromUrdf(self.model, urdf, pin.VISUAL,
                                              package_dirs=package_dirs)
        except (ValueError, RuntimeError, OSError):
            # visual meshes missing (a URDF shipped with its collision meshes only, e.g. the
            # Fetch of robots/data/fetch): draw the collision geometry instead
            self.geom = pin.buildGeomFromUrdf(self.model, urdf, pin.COLLISION,
                                              package_dirs=package_dirs)
        self.data = self.model.createData()
        self.gdata = pin.GeometryData(self.geom)
        q0 = pin.neutral(self.model)
        locked = dict(robot.locked)
        self.active_idx: list[int] = []
        for name in robot.joint_names:
            self.active_idx.append(int(self.model.joints[self.model.getJointId(name)].idx_q))
        for name, v in locked.items():
            if self.model.existJointName(name):
                q0[self.model.joints[self.model.getJointId(name)].idx_q] = v
        self.q0 = q0

    def add_objects(self, meshcat: Any, geometry: Any, prefix: str) -> list[str]:
        paths = []
        for k, obj in enumerate(self.geom.geometryObjects):
            mesh_path = getattr(obj, "meshPath", "")
            if not mesh_path or not os.path.exists(mesh_path):
                continue
            path = f"{prefix}/{k:02d}_{obj.name}"
            scale = (tuple(float(c) for c in obj.meshScale) if obj.meshScale is not None
                     else (1.0, 1.0, 1.0))
            V, F = simplified_mesh(mesh_path, scale, MESH_CELL)
            meshcat.SetTriangleMesh(path, np.ascontiguousarray(V.T),
                                    np.ascontiguousarray(F.T),
                                    geometry.Rgba(*[float(c) for c in obj.meshColor]))
            paths.append(path)
        self._paths = paths
        return paths

    def attached_poses(self, q: FloatArray, scene: Scene) -> list[FloatArray]:
        """Base-frame poses (4×4) of the attached shapes of ``scene`` at ``q``, in the order of
        :func:`attached_obstacles` (each link's placement times the shape's pose in it).

        Raises
        ------
        InputError
            An attached link is not a frame of the robot's URDF.
        """
        full = self.q0.copy()
        full[self.active_idx] = q
        self.pin.forwardKinematics(self.model, self.data, full)
        self.pin.updateFramePlacements(self.model, self.data)
        out = []
        for att in scene.attached:
            if not self.model.existFrame(att.link):
                raise InputError(f"attached object: link {att.link!r} is not a frame of the "
                                 "robot's URDF")
            X = np.asarray(self.data.oMf[self.model.getFrameId(att.link)].homogeneous)
            out += [X @ _pose_matrix(o.pose) for o in att.objects if o.primitive() is not None]
        return out

    def poses(self, q: FloatArray) -> list[FloatArray]:
        full = self.q0.copy()
        full[self.active_idx] = q
        self.pin.forwardKinematics(self.model, self.data, full)
        self.pin.updateGeometryPlacements(self.model, self.data, self.geom, self.gdata)
        out = []
        for k, obj in enumerate(self.geom.geometryObjects):
            mesh_path = getattr(obj, "meshPath", "")
            if not mesh_path or not os.path.exists(mesh_path):
                continue
            out.append(np.asarray(self.gdata.oMg[k].homogeneous))
        return out


class _PlanarScene:
    """Links as cylinders and joints as spheres in the z = 0 plane."""

    def __init__(self, robot: Robot) -> None:
        self.kin = robot.kinematics
        self.n = robot.dof

    def add_objects(self, meshcat: Any, geometry: Any, prefix: str) -> list[str]:
        lengths = np.asarray(self.kin.link_lengths)  # type: ignore[attr-defined]
        paths = []
        for k in range(self.n):
            p = f"{prefix}/link{k + 1}"
            meshcat.SetObject(p, geometry.Cylinder(0.04, float(lengths[k])),
                              geometry.Rgba(0.25, 0.45, 0.8, 1.0))
            paths.append(p)
        for k in range(self.n + 1):
            p = f"{prefix}/joint{k}"
            meshcat.SetObject(p, geometry.Sphere(0.06 if k < self.n else 0.045),
                              geometry.Rgba(0.15, 0.15, 0.15, 1.0))
            paths.append(p)
        return paths

    def poses(self, q: FloatArray) -> list[FloatArray]:
        pts = np.asarray(self.kin.joint_positions(q[None]))[0]  # type: ignore[attr-defined]
        pts = pts.reshape(-1, 2)
        out = []
        for k in range(self.n):
            a, b = pts[k], pts[k + 1]
            phi = float(np.arctan2(b[1] - a[1], b[0] - a[0]))
            c, s = np.cos(phi), np.sin(phi)
            # cylinder axis z → link direction: R = Rz(φ) · Ry(π/2)
            R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ np.array(
                [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
            X = np.eye(4)
            X[:3, :3] = R
            X[:2, 3] = 0.5 * (a + b)
            out.append(X)
        for k in range(self.n + 1):
            X = np.eye(4)
            X[:2, 3] = pts[k]
            out.append(X)
        return out


@functools.lru_cache(maxsize=64)
def simplified_mesh(path: str, scale: tuple[float, float, float], cell: float
                    ) -> tuple[FloatArray, NDArray[np.int64]]:
    """A mesh file's triangles, simplified by vertex clustering (cached per file and scale).

    Vertices in one ``cell``-sized cube of a grid merge into their mean; triangles that lose a
    corner that way, and repeated ones, are dropped. Surfaces move by at most about one cell.

    Parameters
    ----------
    path : str
        A mesh file coal reads (Collada, STL, OBJ).
    scale : tuple of float
        Per-axis scale applied first.
    cell : float
        Grid spacing in m, > 0.

    Returns
    -------
    vertices : ndarray of shape (V, 3)
    faces : ndarray of shape (F, 3)
        Indices into ``vertices``.
    """
    import coal

    m = coal.MeshLoader().load(path, np.asarray(scale, dtype=np.float64))
    V = np.asarray(m.vertices(), dtype=np.float64).reshape(-1, 3)
    F = np.array([[t[0], t[1], t[2]] for t in (m.tri_indices(i) for i in range(m.num_tris))],
                 dtype=np.int64).reshape(-1, 3)
    _, cluster = np.unique(np.floor(V / cell).astype(np.int64), axis=0, return_inverse=True)
    cluster = cluster.ravel()
    n = int(cluster.max()) + 1 if cluster.size else 0
    C = np.zeros((n, 3))
    np.add.at(C, cluster, V)
    C /= np.maximum(np.bincount(cluster, minlength=n), 1)[:, None]
    G = cluster[F]
    G = G[(G[:, 0] != G[:, 1]) & (G[:, 1] != G[:, 2]) & (G[:, 0] != G[:, 2])]
    _, first = np.unique(np.sort(G, axis=1), axis=0, return_index=True)
    G = G[np.sort(first)]  # one of each triangle, its winding kept
    used, faces = np.unique(G, return_inverse=True)
    return C[used], faces.reshape(-1, 3).astype(np.int64)


def _scene(robot: Robot) -> _UrdfScene | _PlanarScene:
    if hasattr(robot.kinematics, "joint_positions") and robot.kinematics.n_task == 2:
        return _PlanarScene(robot)
    found = _urdf_path(robot)
    if found is None:
        raise InputError(f"robot {robot.name!r}: no URDF to draw it from")
    return _UrdfScene(robot, *found)


def view_html(robot: Robot, trajectory: Trajectory, *, fps: float = 30.0,
              obstacles: Sequence[ViewObstacle] = (), title: str = "") -> str:
    """The self-contained Meshcat page of ``robot`` moving along ``trajectory``.

    Parameters
    ----------
    robot : Robot
    trajectory : Trajectory
        Of the robot's active joints; sampled at ``fps`` with :meth:`Trajectory.sample`.
    fps : float
        Animation frames per second, in (0, 240].
    obstacles : sequence of ViewObstacle
        Workspace obstacles to draw, besides the robot's scene (drawn whenever it has one).
    title : str
        Page title (plain text).

    Returns
    -------
    str
        HTML with no network references needed to render it.

    Raises
    ------
    InputError
        Bad ``fps``, a trajectory of the wrong dimension, or a robot with nothing to draw.
    DependencyMissingError
        Drake is not installed.
    """
    if not (np.isfinite(fps) and 0 < fps <= 240):
        raise InputError(f"fps must be in (0, 240], got {fps}")
    if trajectory.positions.shape[1] != robot.dof:
        raise InputError(f"trajectory has {trajectory.positions.shape[1]} joints, robot "
                         f"{robot.name!r} has {robot.dof}")
    geometry, dmath = _drake()
    scene = _scene(robot)
    import logging

    logging.getLogger("drake").setLevel(logging.WARNING)
    meshcat = geometry.Meshcat()
    try:
        meshcat.Delete()
        held = robot.scene if robot.scene is not None and robot.scene.attached else None
        n_frames = _animate_robot(meshcat, geometry, dmath, scene, trajectory, fps, held)
        _draw_tcp_path(meshcat, geometry, dmath, robot, trajectory, n_frames)
        drawn = list(obstacles)
        if robot.scene is not None:
            drawn += scene_obstacles(robot.scene)
            _draw_scene_triangles(meshcat, geometry, robot.scene)
        for ob in drawn:
            path = f"/tango/obstacles/{ob.name}"
            meshcat.SetObject(path, getattr(geometry, ob.shape.capitalize())(*ob.size),
                              geometry.Rgba(*ob.rgba))
            meshcat.SetTransform(path, dmath.RigidTransform(np.asarray(ob.pose).reshape(4, 4)))
        _set_camera(meshcat, robot, scene, trajectory)
        html: str = meshcat.StaticHtml()
    finally:
        del meshcat
    return _with_title(html, title) if title else html


def _animate_robot(meshcat: Any, geometry: Any, dmath: Any, scene: _UrdfScene | _PlanarScene,
                   trajectory: Trajectory, fps: float, held: Scene | None = None) -> int:
    """The robot's objects (and the attached shapes of ``held``, moving with their links) and
    one animation key frame per frame; returns the frame count."""
    paths = scene.add_objects(meshcat, geometry, "/tango/robot")
    poses = scene.poses
    if held is not None and isinstance(scene, _UrdfScene):
        for ob in attached_obstacles(held):
            path = f"/tango/attached/{ob.name}"
            meshcat.SetObject(path, getattr(geometry, ob.shape.capitalize())(*ob.size),
                              geometry.Rgba(*ob.rgba))
            paths.append(path)

        def poses(q: FloatArray) -> list[FloatArray]:
            return scene.poses(q) + scene.attached_poses(q, held)

    n_frames = max(int(np.ceil(trajectory.duration_s * fps)), 0) + 1
    q, _, _ = trajectory.sample(np.arange(n_frames) / fps)
    anim = geometry.MeshcatAnimation(fps)
    for f in range(n_frames):
        for path, X in zip(paths, poses(q[f]), strict=True):
            anim.SetTransform(f, path, dmath.RigidTransform(X))
    # the first pose as the static state too (seen before the animation starts)
    for path, X in zip(paths, poses(q[0]), strict=True):
        meshcat.SetTransform(path, dmath.RigidTransform(X))
    anim.set_autoplay(True)
    anim.set_loop_mode(geometry.MeshcatAnimation.LoopMode.kLoopRepeat)
    meshcat.SetAnimation(anim)
    return n_frames


def _draw_tcp_path(meshcat: Any, geometry: Any, dmath: Any, robot: Robot,
                   trajectory: Trajectory, n_frames: int) -> None:
    """The TCP path of the executed motion (dense samples) and start/goal markers."""
    dense = trajectory.sample(np.linspace(0.0, trajectory.duration_s,
                                          max(200, 4 * n_frames)))[0]
    tcp = np.asarray(robot.tcp_position(dense), dtype=np.float64)
    if tcp.shape[1] == 2:
        tcp = np.column_stack([tcp, np.full(tcp.shape[0], 0.002)])
    meshcat.SetLine("/tango/tcp_path", tcp.T.copy(), 4.0, geometry.Rgba(1.0, 0.5, 0.0, 1.0))
    marker = 0.07 if robot.kinematics.n_task == 2 else 0.02
    for name, x, rgba in (("start", tcp[0], (0.85, 0.1, 0.1, 1.0)),
                          ("goal", tcp[-1], (0.1, 0.7, 0.2, 1.0))):
        meshcat.SetObject(f"/tango/{name}", geometry.Sphere(marker), geometry.Rgba(*rgba))
        meshcat.SetTransform(f"/tango/{name}", dmath.RigidTransform(x))


def _draw_scene_triangles(meshcat: Any, geometry: Any, scene: Scene) -> None:
    """The scene objects without a primitive (meshes), as triangle meshes in the base frame."""
    for obj in scene.objects:
        if obj.primitive() is not None:
            continue
        verts, faces = obj.triangles()
        meshcat.SetTriangleMesh(
            f"/tango/obstacles/scene-{_view_name(obj.name)}",
            np.ascontiguousarray(obj.pose.transform(verts).T), np.ascontiguousarray(faces.T),
            geometry.Rgba(*SCENE_RGBA))


def _set_camera(meshcat: Any, robot: Robot, scene: _UrdfScene | _PlanarScene,
                trajectory: Trajectory) -> None:
    """Place the camera so that the robot's bounding box over the motion fills the view.

    StaticHtml keeps scene-tree properties, not SetCameraPose or SetCameraTarget, so the orbit
    target stays at the world origin (the robot's base); the camera's position, relative to
    /Cameras/default in the viewer's y-up frame (x, z, −y), is along a fixed direction at the
    distance where a sphere about the origin holding the box would fill the vertical field of
    view, times :data:`_FILL`.
    """
    qs = trajectory.sample(np.linspace(0.0, trajectory.duration_s, 12))[0]
    pts = np.array([X[:3, 3] for q in qs for X in scene.poses(q)])
    pad = 0.12 if robot.kinematics.n_task != 2 else 0.08  # mesh extent beyond its origin
    lo, hi = pts.min(axis=0) - pad, pts.max(axis=0) + pad
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    radius = float(np.max(np.linalg.norm(corners, axis=1)))
    dist = _FILL * radius / np.tan(np.radians(_FOV_DEG) / 2)
    if robot.kinematics.n_task == 2:
        direction = np.array([0.0, -0.2, 1.0])  # from above, slightly in front
    else:
        direction = np.array([1.0, -1.0, 0.45])  # in front, to the right, a bit above
    offset = dist * direction / np.linalg.norm(direction)
    meshcat.SetProperty("/Cameras/default/rotated/<object>", "position",
                        [float(offset[0]), float(offset[2]), float(-offset[1])])


def _with_title(html: str, title: str) -> str:
    """``html`` with its ``<title>`` replaced by ``title`` (plain text, escaped)."""
    import html as html_mod
    import re

    return re.sub(r"<title>[^<]*</title>", lambda _: f"<title>{html_mod.escape(title)}"
                  "</title>", html, count=1)


def write_view(path: str | os.PathLike[str], robot: Robot, trajectory: Trajectory, *,
               fps: float = 30.0, obstacles: Sequence[ViewObstacle] = (), title: str = "") -> str:
    """Write :func:`view_html` to ``path`` atomically.

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        The folder does not exist or cannot be written; the errors of :func:`view_html`.
    """
    p = Path(path)
    if not p.parent.is_dir():
        raise InputError(f"folder {p.parent} of view file {p.name} does not exist")
    text = view_html(robot, trajectory, fps=fps, obstacles=obstacles, title=title)
    _write_atomic(p, text, "the view")
    return os.fspath(p)
