"""The Panda of example-robot-data and a :class:`~tango_planner.scenes.Scene` as a Drake plant.

Drake represents a mesh collision geometry by its convex hull and reads only ``.obj``, ``.vtk``
and ``.gltf`` files for it; example-robot-data's Panda has ``.stl`` collision meshes, which Drake
refuses. :func:`write_drake_panda_urdf` therefore writes, into a folder of the caller's choice,

* every collision mesh as a Wavefront ``.obj`` (vertices and triangles read with coal's mesh
  loader, the loader pinocchio uses for TANGO's own collision model),
* a copy of the URDF whose collision meshes point to those files, without ``<visual>`` elements
  (Drake would try to load their ``.dae`` files), and with both finger joints replaced by fixed
  joints at the given opening (TANGO locks the fingers too).

:func:`make_collision_checker` builds the plant (base welded to the world, the scene's boxes,
cylinders and spheres as world collision geometry, meshes through their convex hull) and a
``SceneGraphCollisionChecker`` over the seven arm joints, with the SRDF's ``disable_collisions``
pairs filtered (Drake filters only adjacent bodies by default) and zero padding.

Model difference, stated where it is measured: Drake collides the *convex hulls* of the link
meshes, TANGO the meshes themselves (coal BVH); Drake's robot is therefore slightly larger, so a
configuration free for Drake's checker is free for TANGO's up to the self-collision pairs both
ignore.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tango_planner.errors import DependencyMissingError, InputError
from tango_planner.io.atomic import write_text

__all__ = ["DrakePanda", "make_collision_checker", "write_drake_panda_urdf", "write_obj"]


def write_obj(vertices: Any, faces: Any, path: str | os.PathLike[str]) -> None:
    """Write a triangle mesh as a Wavefront OBJ file (1-based face indices).

    Parameters
    ----------
    vertices : array_like of shape (n, 3)
    faces : array_like of int, shape (m, 3)
    path : path

    Raises
    ------
    InputError
        Shapes other than ``(n, 3)`` / ``(m, 3)``, non-finite vertices, or face indices out of
        range.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or not np.all(np.isfinite(v)):
        raise InputError(f"write_obj: vertices must be finite (n, 3), got shape {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or (f.size and (f.min() < 0 or f.max() >= len(v))):
        raise InputError(f"write_obj: faces must be (m, 3) indices into {len(v)} vertices")
    lines = [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in v]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in f]
    write_text(path, "\n".join(lines) + "\n")


def _read_mesh(path: str, scale: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import coal

    m = coal.MeshLoader().load(path, scale)
    verts = np.array(m.vertices(), dtype=np.float64)
    tris = [m.tri_indices(i) for i in range(m.num_tris)]
    faces = np.array([[t[0], t[1], t[2]] for t in tris], dtype=np.int64).reshape(-1, 3)
    return verts, faces


def _resolve(uri: str, share: Path, urdf_dir: Path) -> Path:
    if uri.startswith("package://"):
        return share / uri[len("package://"):]
    if uri.startswith("file://"):
        return Path(uri[len("file://"):])
    p = Path(uri)
    return p if p.is_absolute() else urdf_dir / p


def write_drake_panda_urdf(out_dir: str | os.PathLike[str], fingers: float = 0.0) -> Path:
    """Write a Drake-readable copy of example-robot-data's Panda URDF into ``out_dir``.

    Parameters
    ----------
    out_dir : path
        Existing folder; receives ``panda_drake.urdf`` and one ``.obj`` per collision mesh.
    fingers : float
        Opening of each finger in m (the two finger joints become fixed joints there).

    Returns
    -------
    Path
        The URDF written.

    Raises
    ------
    InputError
        ``out_dir`` is not a folder, or ``fingers`` is not in [0, 0.04].
    DependencyMissingError
        example-robot-data or coal is missing.
    """
    from tango_planner.robots.urdf import MAX_FINGER_OPENING, PANDA_FINGERS, panda_files

    out = Path(out_dir)
    if not out.is_dir():
        raise InputError(f"not a folder: {out}")
    if not (np.isfinite(fingers) and 0.0 <= fingers <= MAX_FINGER_OPENING):
        raise InputError(f"fingers must be in [0, {MAX_FINGER_OPENING}] m, got {fingers}")
    urdf, _srdf, share = panda_files()
    tree = ET.parse(urdf)
    root = tree.getroot()
    for link in root.iter("link"):
        for vis in list(link.findall("visual")):
            link.remove(vis)
        for k, col in enumerate(link.findall("collision")):
            mesh = col.find("geometry/mesh")
            if mesh is None:
                continue
            src = _resolve(mesh.get("filename", ""), share, urdf.parent)
            scale = np.array([float(s) for s in mesh.get("scale", "1 1 1").split()])
            try:
                verts, faces = _read_mesh(str(src), scale)
            except ImportError as exc:  # pragma: no cover - coal comes with pin
                raise DependencyMissingError(f"coal is needed to read {src}: {exc}") from None
            dst = out / f"{link.get('name')}_{k}.obj"
            write_obj(verts, faces, dst)
            mesh.set("filename", str(dst.resolve()))
            mesh.attrib.pop("scale", None)
    for joint in root.iter("joint"):
        if joint.get("name") not in PANDA_FINGERS:
            continue
        axis = np.array([float(s) for s in joint.find("axis").get("xyz").split()])  # type: ignore[union-attr]
        origin = joint.find("origin")
        xyz = np.array([float(s) for s in origin.get("xyz", "0 0 0").split()]) \
            if origin is not None else np.zeros(3)
        if origin is None:
            origin = ET.SubElement(joint, "origin")
        origin.set("xyz", " ".join(f"{v:.9g}" for v in xyz + fingers * axis))
        joint.set("type", "fixed")
        for tag in ("axis", "limit", "mimic", "dynamics", "safety_controller"):
            for el in list(joint.findall(tag)):
                joint.remove(el)
    for el in list(root.iter()):
        for child in list(el):
            if child.tag in ("transmission", "gazebo"):
                el.remove(child)
    path = out / "panda_drake.urdf"
    write_text(path, ET.tostring(tree.getroot(), encoding="unicode"))
    return path


@dataclass
class DrakePanda:
    """A Drake collision checker for the Panda's arm in a scene.

    Attributes
    ----------
    checker : pydrake.planning.SceneGraphCollisionChecker
    lower, upper : ndarray of shape (7,)
        Joint limits of the arm in the plant.
    n_filtered_pairs : int
        SRDF pairs filtered in the checker.
    """

    checker: Any
    lower: np.ndarray
    upper: np.ndarray
    n_filtered_pairs: int

    def collision_free(self, q: np.ndarray) -> np.ndarray:
        """Drake's verdict for configurations ``q`` of shape ``(n, 7)``: ``(n,)`` bool."""
        qs = [np.asarray(x, dtype=np.float64) for x in np.atleast_2d(q)]
        return np.array(self.checker.CheckConfigsCollisionFree(qs), dtype=bool)


def _shape(obj: Any, tmp: Path, k: int) -> Any:
    import pydrake.geometry as geometry_module

    geometry: Any = geometry_module  # the stubs are stricter than the bindings
    prim = obj.primitive()  # each scene shape says how it is drawn (Drake's constructor order)
    if prim is not None:
        return getattr(geometry, prim[0].capitalize())(*prim[1])
    path = tmp / f"scene_mesh_{k}.obj"
    verts, faces = obj.triangles()
    write_obj(verts, faces, path)
    return geometry.Mesh(str(path))


def make_collision_checker(scene: Any, tmp_dir: str | os.PathLike[str], *, fingers: float = 0.0,
                           edge_step_size: float = 0.01) -> DrakePanda:
    """Drake plant of the Panda (arm joints free, fingers fixed) in ``scene``, and its checker.

    Parameters
    ----------
    scene : Scene or None
        The obstacles (in the robot base frame, ``panda_link0`` at the world origin).
    tmp_dir : path
        Existing folder for the converted meshes and URDF.
    fingers : float
        Finger opening in m.
    edge_step_size : float
        The checker's edge discretisation in rad (> 0).

    Returns
    -------
    DrakePanda

    Raises
    ------
    DependencyMissingError
        Drake is not installed.
    InputError
        As :func:`write_drake_panda_urdf`, or an object type without a Drake shape.
    """
    try:
        import pydrake.math as math_module
        import pydrake.multibody.plant as plant_module
        import pydrake.planning as planning_module
    except ImportError as exc:  # pragma: no cover - drake is pinned
        raise DependencyMissingError(f"Drake is required: {exc}") from None
    # the stubs are stricter than the bindings (str paths, keyword constructors)
    dmath: Any = math_module
    dplant: Any = plant_module
    dplanning: Any = planning_module
    RigidTransform, RotationMatrix = dmath.RigidTransform, dmath.RotationMatrix
    CoulombFriction = dplant.CoulombFriction
    RobotDiagramBuilder = dplanning.RobotDiagramBuilder
    SceneGraphCollisionChecker = dplanning.SceneGraphCollisionChecker
    from tango_planner.robots.urdf import panda_files

    tmp = Path(tmp_dir)
    urdf = write_drake_panda_urdf(tmp, fingers)
    builder = RobotDiagramBuilder(time_step=0.0)
    plant: Any = builder.plant()
    parser = builder.parser()
    (inst,) = parser.AddModels(str(urdf))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("panda_link0", inst))
    for k, obj in enumerate(scene.objects if scene is not None else ()):
        X = RigidTransform(RotationMatrix(np.asarray(obj.pose.rotation)),
                           np.asarray(obj.pose.position, dtype=np.float64))
        plant.RegisterCollisionGeometry(plant.world_body(), X, _shape(obj, tmp, k),
                                        f"scene_{k}_{obj.name}", CoulombFriction(0.5, 0.5))
    plant.Finalize()
    diagram = builder.Build()
    checker = SceneGraphCollisionChecker(model=diagram, robot_model_instances=[inst],
                                         edge_step_size=edge_step_size,
                                         env_collision_padding=0.0, self_collision_padding=0.0)
    srdf = panda_files()[1]
    n = 0
    for el in ET.parse(srdf).getroot().iter("disable_collisions"):
        a, b = el.get("link1"), el.get("link2")
        if not (plant.HasBodyNamed(a, inst) and plant.HasBodyNamed(b, inst)):
            continue
        checker.SetCollisionFilteredBetween(plant.GetBodyByName(a, inst),
                                            plant.GetBodyByName(b, inst), True)
        n += 1
    return DrakePanda(checker, np.array(plant.GetPositionLowerLimits()),
                      np.array(plant.GetPositionUpperLimits()), n)
