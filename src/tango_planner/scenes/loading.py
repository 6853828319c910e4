"""Reading scenes from YAML: MoveIt planning scenes and the project's own scene format.

:func:`load_scene` reads either format and tells them apart by their top-level keys:

**MoveIt planning scene** (``moveit_msgs/PlanningScene`` as YAML, e.g. the MotionBenchMaker
files): ``world.collision_objects`` is a list of objects, each with an ``id``, an optional
object ``pose``, and ``primitives`` + ``primitive_poses`` (``type`` ``box``: ``dimensions`` =
full sides x, y, z; ``cylinder``: ``[height, radius]``, axis local z; ``sphere``: ``[radius]``)
and/or ``meshes`` + ``mesh_poses`` (``vertices`` as ``{x, y, z}`` and ``triangles`` as
``{vertex_indices: [i, j, k]}``). Positions are lists ``[x, y, z]`` or mappings ``{x, y, z}``;
orientations lists ``[x, y, z, w]`` or mappings ``{x, y, z, w}``. An object with one shape keeps
its id as name; with several, shape ``k`` is named ``<id>/<k>``. Objects whose ``operation`` is
``remove`` are skipped. Frames other than the robot's base are refused (``header.frame_id``
must be empty, ``world``, ``base``, ``base_link`` or the given ``base_frame``, and
``fixed_frame_transforms`` must be identities): poses are taken as given in the base frame.
``robot_state`` and ``allowed_collision_matrix`` are ignored (the robot model's own SRDF decides
self-collision; every robot link is checked against every object).

**Project scene YAML** (``format: tango-scene``, what :meth:`Scene.to_dict` writes)::

    format: tango-scene          # optional
    version: 1                   # optional
    name: table-and-post
    objects:
      - {name: table, type: box, size: [1.0, 0.8, 0.04], position: [0.5, 0.0, -0.03]}
      - {name: post, type: cylinder, radius: 0.03, length: 0.6,
         position: [0.45, 0.3, 0.3], quaternion: [0, 0, 0, 1]}     # x, y, z, w
      - {name: ball, type: sphere, radius: 0.05, position: [0.4, -0.3, 0.5]}
      - {name: part, type: mesh, path: part.stl, scale: [0.001, 0.001, 0.001],
         position: [0.6, 0.0, 0.1]}

Lengths in m, in the robot's base frame; ``quaternion`` defaults to the identity, ``position``
to the origin; relative mesh paths are resolved against the YAML file's folder.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tango_planner.errors import InputError
from tango_planner.scenes.scene import (
    MAX_MESH_FACES,
    MAX_MESH_VERTICES,
    MAX_PATH_CHARS,
    MAX_SCENE_OBJECTS,
    Box,
    Cylinder,
    Mesh,
    Pose,
    Scene,
    SceneObject,
    Sphere,
)

__all__ = ["MAX_SCENE_FILE_BYTES", "load_scene", "scene_from_moveit"]

#: Largest scene file read (bytes; a 10 000-object MoveIt scene is about 3 MB).
MAX_SCENE_FILE_BYTES = 16 * 1024**2
_BASE_FRAMES = frozenset({"", "world", "base", "base_link", "/world"})


def load_scene(path: str | os.PathLike[str], *, base_frame: str | None = None) -> Scene:
    """Read a scene from a MoveIt planning-scene YAML or a project scene YAML (auto-detected).

    Parameters
    ----------
    path : path
        The YAML file.
    base_frame : str, optional
        The robot's base frame name (e.g. ``"panda_link0"``), also accepted as a MoveIt
        ``frame_id``.

    Returns
    -------
    Scene
        Named after the file's stem.

    Raises
    ------
    InputError
        Missing, unreadable or too large file, a YAML syntax error (with its line), a document
        that is neither format, or any bad object (the message names it; see
        :class:`~tango_planner.scenes.Scene`).
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"scene file not found: {str(p)!r}")
    try:
        size = p.stat().st_size
        if size > MAX_SCENE_FILE_BYTES:
            raise InputError(f"scene file {p.name}: {size} bytes, at most "
                             f"{MAX_SCENE_FILE_BYTES} are read")
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read scene file {str(p)!r}: {exc}") from None
    from tango_planner.scenes._yaml import load_yaml  # PyYAML loads with the first scene file

    doc = load_yaml(text, f"scene file {p.name}")
    if not isinstance(doc, Mapping):
        raise InputError(f"scene file {p.name}: expected a mapping at the top level, got "
                         f"{type(doc).__name__}")
    try:
        if "world" in doc or "collision_objects" in doc:
            return scene_from_moveit(doc, name=p.stem, base_dir=p.parent, base_frame=base_frame)
        if "objects" in doc:
            d = dict(doc)
            d.setdefault("name", p.stem)
            return Scene.from_dict(d, base_dir=p.parent)
    except InputError as exc:
        raise InputError(f"scene file {p.name}: {exc}") from None
    raise InputError(f"scene file {p.name}: neither a MoveIt planning scene (no "
                     "'world.collision_objects') nor a tango scene (no 'objects')")


def _xyz(value: Any, keys: str, what: str) -> Any:
    """A list as is; a mapping ``{x, y, z(, w)}`` as the list of its ``keys``."""
    if isinstance(value, Mapping):
        try:
            return [value[k] for k in keys]
        except KeyError as exc:
            raise InputError(f"{what}: missing {exc}") from None
    return value


def _moveit_pose(d: Any, owner: str) -> Pose:
    if d is None:
        return Pose(owner=owner)
    if not isinstance(d, Mapping):
        raise InputError(f"{owner}: pose must be a mapping with position and orientation")
    pos = _xyz(d.get("position", [0.0, 0.0, 0.0]), "xyz", f"{owner}: position")
    quat = _xyz(d.get("orientation", [0.0, 0.0, 0.0, 1.0]), "xyzw", f"{owner}: orientation")
    return Pose(pos, quat, owner=owner)


def _check_frame(frame: Any, owner: str, base_frame: str | None) -> None:
    ok = _BASE_FRAMES | ({base_frame} if base_frame else set())
    if frame is not None and not isinstance(frame, str):
        raise InputError(f"{owner}: header.frame_id must be a string, got {frame!r:.60}")
    if frame is not None and frame not in ok:
        raise InputError(f"{owner}: header.frame_id {frame!r:.60} is not the robot's base frame "
                         "(poses must be given in the base frame)")


def _primitive(prim: Any, name: str, pose: Pose) -> SceneObject:
    if not isinstance(prim, Mapping):
        raise InputError(f"object {name!r}: a primitive must be a mapping with type and "
                         "dimensions")
    kind = prim.get("type")
    if isinstance(kind, int):  # shape_msgs/SolidPrimitive constants
        kind = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}.get(kind, kind)
    if not isinstance(kind, str):
        raise InputError(f"object {name!r}: primitive 'type' must be a string (box, cylinder, "
                         f"sphere) or a SolidPrimitive constant, got {kind!r:.40}")
    kind = kind.lower()
    dims = prim.get("dimensions")
    if not isinstance(dims, Sequence) or isinstance(dims, (str, bytes)):
        raise InputError(f"object {name!r}: primitive 'dimensions' must be a list, got "
                         f"{dims!r:.60}")
    need = {"box": 3, "cylinder": 2, "sphere": 1}
    if kind not in need:
        raise InputError(f"object {name!r}: unknown primitive type {kind!r:.40} (supported: "
                         "box, cylinder, sphere; and meshes)")
    if len(dims) != need[kind]:
        raise InputError(f"{kind} {name!r}: dimensions must have {need[kind]} values, got "
                         f"{list(dims)!r:.80}")
    pose = Pose(pose.position, pose.quaternion, owner=f"{kind} {name!r}")
    if kind == "box":
        return Box(name=name, pose=pose, size=np.asarray(dims, dtype=object))
    if kind == "cylinder":
        return Cylinder(name=name, pose=pose, length=dims[0], radius=dims[1])
    return Sphere(name=name, pose=pose, radius=dims[0])


def _moveit_mesh(mesh: Any, name: str, pose: Pose, base_dir: Path) -> Mesh:
    owner = f"mesh {name!r}"
    if not isinstance(mesh, Mapping):
        raise InputError(f"{owner}: must be a mapping")
    pose = Pose(pose.position, pose.quaternion, owner=owner)
    if "path" in mesh or "resource" in mesh:  # a file reference (not in the ROS message)
        ref = mesh.get("path", mesh.get("resource"))
        if not isinstance(ref, str) or len(ref) > MAX_PATH_CHARS:
            raise InputError(f"{owner}: path must be a string of at most {MAX_PATH_CHARS} "
                             f"characters, got {ref!r:.60}")
        ref = ref.removeprefix("file://")
        full = ref if Path(ref).is_absolute() else str(base_dir / ref)
        return Mesh(name=name, pose=pose, path=full,
                    scale=mesh.get("scale", [1.0, 1.0, 1.0]))
    verts = mesh.get("vertices")
    tris = mesh.get("triangles")
    if not isinstance(verts, Sequence) or not isinstance(tris, Sequence):
        raise InputError(f"{owner}: needs 'vertices' and 'triangles' (or a 'path')")
    if len(verts) > MAX_MESH_VERTICES or len(tris) > MAX_MESH_FACES:
        raise InputError(f"{owner}: {len(verts)} vertices and {len(tris)} triangles; at most "
                         f"{MAX_MESH_VERTICES} and {MAX_MESH_FACES} are accepted")
    try:
        v = np.array([_xyz(p, "xyz", f"{owner}: vertex") for p in verts], dtype=np.float64)
        f = np.array([t["vertex_indices"] if isinstance(t, Mapping) else t for t in tris],
                     dtype=np.int64)
    except (TypeError, ValueError, KeyError):
        raise InputError(f"{owner}: vertices must be [x, y, z] / {{x, y, z}} and triangles "
                         "{vertex_indices: [i, j, k]}") from None
    return Mesh(name=name, pose=pose, vertices=v, faces=f)


def scene_from_moveit(
    doc: Mapping[str, Any], *, name: str = "", base_dir: str | Path = ".",
    base_frame: str | None = None,
) -> Scene:
    """Build a scene from a parsed MoveIt planning-scene document (see the module notes).

    Raises
    ------
    InputError
        Missing or malformed ``world.collision_objects``, a non-identity fixed frame transform,
        an object in another frame, an unknown primitive type, or bad dimensions/poses (the
        message names the object).
    """
    fixed = doc.get("fixed_frame_transforms") or []
    if not isinstance(fixed, Sequence) or isinstance(fixed, (str, bytes)):
        raise InputError(f"fixed_frame_transforms must be a list, got {fixed!r:.60}")
    for t in fixed:
        tr = t.get("transform", {}) if isinstance(t, Mapping) else None
        if not isinstance(tr, Mapping):
            raise InputError("fixed_frame_transforms: each entry must be a mapping with a "
                             f"'transform' mapping, got {t!r:.60}")
        trans = _xyz(tr.get("translation", [0, 0, 0]), "xyz", "fixed_frame_transforms")
        rot = _xyz(tr.get("rotation", [0, 0, 0, 1]), "xyzw", "fixed_frame_transforms")
        try:
            ident = (np.allclose(np.asarray(trans, float), 0.0, atol=1e-9)
                     and np.allclose(np.abs(np.asarray(rot, float)), [0, 0, 0, 1], atol=1e-9))
        except (TypeError, ValueError):
            ident = False
        if not ident:
            raise InputError("fixed_frame_transforms must be identities (poses are read in the "
                             f"robot's base frame), got {tr!r:.120}")
    world = doc.get("world", doc)
    objs = world.get("collision_objects") if isinstance(world, Mapping) else None
    if objs is None:
        objs = []
    if not isinstance(objs, Sequence) or isinstance(objs, (str, bytes)):
        raise InputError("world.collision_objects must be a list")
    if len(objs) > MAX_SCENE_OBJECTS:
        raise InputError(f"{len(objs)} collision objects; at most {MAX_SCENE_OBJECTS} are read")
    out: list[SceneObject] = []
    for i, co in enumerate(objs):
        if not isinstance(co, Mapping):
            raise InputError(f"collision object {i}: must be a mapping")
        oid = co.get("id")
        if not isinstance(oid, str) or not oid:
            raise InputError(f"collision object {i}: needs a non-empty string 'id'")
        op = co.get("operation")
        if (isinstance(op, str) and op.lower() == "remove") or op == 1:
            continue
        header = co.get("header")
        if header is not None and not isinstance(header, Mapping):
            raise InputError(f"object {oid!r}: header must be a mapping with a frame_id, got "
                             f"{header!r:.60}")
        _check_frame(header.get("frame_id") if header is not None else None,
                     f"object {oid!r}", base_frame)
        outer = _moveit_pose(co.get("pose"), f"object {oid!r}")
        shapes: list[tuple[str, Any, Any]] = []
        for key, pkey in (("primitives", "primitive_poses"), ("meshes", "mesh_poses")):
            items = co.get(key) or []
            poses = co.get(pkey) or []
            if not isinstance(items, Sequence) or not isinstance(poses, Sequence):
                raise InputError(f"object {oid!r}: {key} and {pkey} must be lists")
            if len(poses) != len(items):
                raise InputError(f"object {oid!r}: {len(items)} {key} but {len(poses)} {pkey}")
            shapes += [(key, it, ps) for it, ps in zip(items, poses, strict=True)]
        if co.get("planes"):
            raise InputError(f"object {oid!r}: planes are not supported (use a thin box)")
        if not shapes:
            raise InputError(f"object {oid!r}: has no primitives or meshes")
        if len(out) + len(shapes) > MAX_SCENE_OBJECTS:
            raise InputError(f"more than {MAX_SCENE_OBJECTS} shapes; at most "
                             f"{MAX_SCENE_OBJECTS} are read")
        for k, (key, item, pose_d) in enumerate(shapes):
            sname = oid if len(shapes) == 1 else f"{oid}/{k}"
            pose = outer.compose(_moveit_pose(pose_d, f"object {sname!r}"))
            if key == "primitives":
                out.append(_primitive(item, sname, pose))
            else:
                out.append(_moveit_mesh(item, sname, pose, Path(base_dir)))
    return Scene(objects=tuple(out), name=name)
