"""Scene updates with MoveIt's planning-scene diff semantics.

A :class:`SceneDiff` is a value; :meth:`SceneDiff.apply` returns a new
:class:`~tango_planner.scenes.scene.Scene` (the old one is never changed). Its operations, in the
order they are applied:

1. ``remove``: world objects by name; a name also removes the shapes ``<name>/<k>`` of a
   multi-shape MoveIt object; the empty name removes every world object (MoveIt's REMOVE with
   an empty id). An unknown name is an error.
2. ``add``: world objects; adding a name that exists replaces that object in place (MoveIt's
   ADD), a new name is appended (so a diff gives the same scene, and fingerprint, as the full
   scene listing the kept objects in order, then the added ones).
3. ``append``: shapes added to an existing (or new) object ``id`` as ``<id>/<k>`` (MoveIt's
   APPEND).
4. ``move``: a new pose for existing objects (MoveIt's MOVE); the shapes keep their geometry.
5. ``detach``: attached shapes by name, or every shape attached to a link by the link's name
   (MoveIt's REMOVE of an ``AttachedCollisionObject``; the empty name detaches all). A detached
   object is dropped, not put back into the world (the diff carries no robot state to place
   it; add it to the world in the same diff if it stays in the cell).
6. ``attach``: :class:`~tango_planner.scenes.attached.AttachedObject` values; an attached shape
   whose name is a world object's removes that world object (MoveIt moves it to the robot), an
   attached name that exists is replaced.

:meth:`SceneDiff.from_dict` reads the project's diff mapping (``add``, ``move``, ``remove``,
``attach``, ``detach``) or a MoveIt ``PlanningScene`` diff (``world.collision_objects`` with
``operation`` ADD/REMOVE/APPEND/MOVE, as strings or the message constants 0/1/2/3, and
``robot_state.attached_collision_objects`` with ``link_name``, ``object`` and
``touch_links``; attached shapes' poses are read in the link's frame).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tango_planner.errors import InputError
from tango_planner.scenes.attached import AttachedObject, attached_from_dict
from tango_planner.scenes.scene import Pose, Scene, SceneObject, object_from_dict

__all__ = ["SceneDiff", "scene_from_document"]

#: ``moveit_msgs/CollisionObject`` operation constants.
_OPERATIONS = {0: "add", 1: "remove", 2: "append", 3: "move"}


def _same_object(name: str, oid: str) -> bool:
    """Whether shape ``name`` belongs to MoveIt object ``oid`` (``oid`` or ``oid/<k>``)."""
    return name == oid or (name.startswith(oid + "/") and name[len(oid) + 1:].isdigit())


def _with_pose(obj: SceneObject, pose: Pose) -> SceneObject:
    import dataclasses

    return dataclasses.replace(obj, pose=Pose(pose.position, pose.quaternion,  # type: ignore[type-var]
                                              owner=obj.label))


@dataclass(frozen=True)
class SceneDiff:
    """An update of a scene (see the module notes for the order and the semantics).

    Attributes
    ----------
    add : tuple of SceneObject
        World objects added or replaced (poses in the base frame).
    remove : tuple of str
        World object names (or MoveIt object ids) removed; ``""`` removes all.
    append : tuple of (str, tuple of SceneObject)
        Shapes appended to object ``id`` as ``<id>/<k>``.
    move : tuple of (str, Pose)
        New base-frame poses of existing world objects, by name.
    detach : tuple of str
        Attached shape names, or link names (all shapes on that link); ``""`` detaches all.
    attach : tuple of AttachedObject
        Shapes attached to links (poses in the link frame).
    replace_ids : tuple of str
        MoveIt object ids whose shapes ``add`` replaces as a whole (MoveIt's ADD of an
        existing id): their old shapes not re-added are removed first.
    """

    add: tuple[SceneObject, ...] = ()
    remove: tuple[str, ...] = ()
    append: tuple[tuple[str, tuple[SceneObject, ...]], ...] = ()
    move: tuple[tuple[str, Pose], ...] = ()
    detach: tuple[str, ...] = ()
    attach: tuple[AttachedObject, ...] = ()
    replace_ids: tuple[str, ...] = ()

    @property
    def is_empty(self) -> bool:
        """No operation at all."""
        return not (self.add or self.remove or self.append or self.move or self.detach
                    or self.attach)

    def apply(self, scene: Scene | None) -> Scene:
        """The scene after this update (``None``: start from the empty scene).

        Raises
        ------
        InputError
            Removing, moving or detaching a name the scene does not have, or a result with two
            objects of one name.
        """
        base = scene if scene is not None else Scene()
        objs = list(base.objects)
        for oid in self.remove:
            kept = [] if oid == "" else [o for o in objs if not _same_object(o.name, oid)]
            if oid and len(kept) == len(objs):
                raise InputError(f"scene diff: cannot remove {oid!r}: no such world object "
                                 f"(the scene has {', '.join(o.name for o in objs) or 'none'})")
            objs = kept
        added = {o.name for o in self.add}
        for oid in self.replace_ids:
            objs = [o for o in objs if o.name in added or not _same_object(o.name, oid)]
        for obj in self.add:
            at = [i for i, o in enumerate(objs) if o.name == obj.name]
            if at:
                objs[at[0]] = obj
            else:
                objs.append(obj)
        for oid, shapes in self.append:
            n = sum(_same_object(o.name, oid) for o in objs)
            for k, shp in enumerate(shapes):
                objs.append(_renamed(shp, f"{oid}/{n + k}"))
        for name, pose in self.move:
            at = [i for i, o in enumerate(objs) if o.name == name]
            if not at:
                raise InputError(f"scene diff: cannot move {name!r}: no such world object")
            objs[at[0]] = _with_pose(objs[at[0]], pose)
        attached = self._attached(base.attached)
        held = {o.name for a in attached for o in a.objects}
        objs = [o for o in objs if o.name not in held]
        return Scene(objects=tuple(objs), name=base.name, attached=tuple(attached))

    def _attached(self, current: tuple[AttachedObject, ...]) -> list[AttachedObject]:
        att = list(current)
        for name in self.detach:
            out: list[AttachedObject] = []
            found = False
            for a in att:
                if name in ("", a.link):
                    found = True
                    continue
                keep = tuple(o for o in a.objects if o.name != name)
                found |= len(keep) < len(a.objects)
                if keep:
                    out.append(AttachedObject(a.link, keep, a.touch_links))
            if name and not found:
                raise InputError(f"scene diff: cannot detach {name!r}: no attached object or "
                                 "link of that name")
            att = out
        for new in self.attach:
            names = set(new.names)
            att = [AttachedObject(a.link, keep, a.touch_links) for a in att
                   if (keep := tuple(o for o in a.objects if o.name not in names))]
            att.append(new)
        return att

    # ------------------------------------------------------------------------------ reading
    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, base_dir: str | Path | None = None,
                  base_frame: str | None = None) -> SceneDiff:
        """A diff from the project mapping or a MoveIt ``PlanningScene`` diff (module notes).

        Project mapping: ``{"add": [object, ...], "remove": [name, ...], "move": [{"name",
        "position", "quaternion"}, ...], "attach": [{"link", "objects", "touch_links"}, ...],
        "detach": [name, ...]}`` (objects as in :meth:`Scene.from_dict
        <tango_planner.scenes.scene.Scene.from_dict>`).

        Raises
        ------
        InputError
            Not a mapping, unknown keys, or malformed operations (the message names them).
        """
        if not isinstance(d, Mapping):
            raise InputError(f"scene diff must be a mapping, got {type(d).__name__}")
        if "world" in d or "robot_state" in d:
            return _from_moveit(d, base_dir, base_frame)
        unknown = set(d) - {"add", "remove", "move", "attach", "detach"}
        if unknown:
            raise InputError(f"scene diff has unknown key(s) "
                             f"{', '.join(sorted(map(str, unknown)))} (expected add, remove, "
                             "move, attach, detach; or a MoveIt planning scene with world / "
                             "robot_state)")
        add = tuple(object_from_dict(o, i, base_dir) for i, o in enumerate(_list(d, "add")))
        move = tuple(_move_entry(m, i) for i, m in enumerate(_list(d, "move")))
        attach = tuple(attached_from_dict(a, i, base_dir)
                       for i, a in enumerate(_list(d, "attach")))
        return cls(add=add, remove=_names(d, "remove"), move=move, attach=attach,
                   detach=_names(d, "detach"))


def _renamed(obj: SceneObject, name: str) -> SceneObject:
    import dataclasses

    return dataclasses.replace(obj, name=name)  # type: ignore[type-var]


def _list(d: Mapping[str, Any], key: str) -> Sequence[Any]:
    raw = d.get(key) or []
    if not isinstance(raw, Sequence) or isinstance(raw, (str, bytes)):
        raise InputError(f"scene diff: {key!r} must be a list, got {type(raw).__name__}")
    return raw


def _names(d: Mapping[str, Any], key: str) -> tuple[str, ...]:
    raw = _list(d, key)
    if any(not isinstance(n, str) for n in raw):
        raise InputError(f"scene diff: {key!r} must be a list of object names")
    return tuple(raw)


def _move_entry(m: Any, i: int) -> tuple[str, Pose]:
    if not isinstance(m, Mapping) or not isinstance(m.get("name"), str):
        raise InputError(f"scene diff: move {i} must be {{name, position, quaternion}}")
    unknown = set(m) - {"name", "position", "quaternion"}
    if unknown:
        raise InputError(f"scene diff: move {m['name']!r}: unknown key(s) "
                         f"{', '.join(sorted(map(str, unknown)))}")
    return m["name"], Pose(m.get("position", [0.0, 0.0, 0.0]),
                           m.get("quaternion", [0.0, 0.0, 0.0, 1.0]),
                           owner=f"move {m['name']!r}")


def _operation(co: Mapping[str, Any], what: str) -> str:
    op = co.get("operation", "add")
    if isinstance(op, int) and not isinstance(op, bool):
        op = _OPERATIONS.get(op, op)
    op = op.lower() if isinstance(op, str) else op
    if op not in _OPERATIONS.values():
        raise InputError(f"{what}: unknown operation {op!r:.40} (expected ADD, REMOVE, APPEND, "
                         "MOVE or 0-3)")
    return str(op)


def _shapes(co: Mapping[str, Any], base_dir: str | Path | None, base_frame: str | None
            ) -> tuple[SceneObject, ...]:
    """The shapes of one MoveIt collision object, named as :func:`load_scene` names them."""
    from tango_planner.scenes.loading import scene_from_moveit

    one = dict(co, operation=0)
    return scene_from_moveit({"world": {"collision_objects": [one]}},
                             base_dir=base_dir or ".", base_frame=base_frame).objects


def _from_moveit(d: Mapping[str, Any], base_dir: str | Path | None, base_frame: str | None
                 ) -> SceneDiff:
    world = d.get("world") or {}
    objs = world.get("collision_objects") if isinstance(world, Mapping) else None
    if not isinstance(objs or [], Sequence) or isinstance(objs, (str, bytes)):
        raise InputError("scene diff: world.collision_objects must be a list")
    add: list[SceneObject] = []
    remove: list[str] = []
    append: list[tuple[str, tuple[SceneObject, ...]]] = []
    move: list[tuple[str, Pose]] = []
    replace_ids: list[str] = []
    for i, co in enumerate(objs or []):
        if not isinstance(co, Mapping) or not isinstance(co.get("id", ""), str):
            raise InputError(f"scene diff: collision object {i} must be a mapping with an id")
        oid = co.get("id", "")
        op = _operation(co, f"collision object {oid or i!r}")
        if op == "remove":
            remove.append(oid)
        elif op == "add":
            add.extend(_shapes(co, base_dir, base_frame))
            replace_ids.append(oid)
        elif op == "append":
            append.append((oid, _shapes(co, base_dir, base_frame)))
        else:
            move.extend(_moveit_move(co, oid))
    detach: list[str] = []
    attach: list[AttachedObject] = []
    state = d.get("robot_state") or {}
    acos = state.get("attached_collision_objects") if isinstance(state, Mapping) else None
    if not isinstance(acos or [], Sequence) or isinstance(acos, (str, bytes)):
        raise InputError("scene diff: robot_state.attached_collision_objects must be a list")
    for i, aco in enumerate(acos or []):
        if not isinstance(aco, Mapping) or not isinstance(aco.get("object", {}), Mapping):
            raise InputError(f"scene diff: attached collision object {i} must be a mapping "
                             "with link_name and object")
        link = aco.get("link_name", "")
        obj = dict(aco.get("object") or {})
        oid = obj.get("id", "")
        if _operation(obj, f"attached object {oid or i!r}") == "remove":
            detach.append(oid if oid else link)
            continue
        obj.pop("header", None)  # poses are in the link's frame
        touch = aco.get("touch_links")
        attach.append(AttachedObject(link, _shapes(obj, base_dir, None),
                                     tuple(touch) if touch else None))
    return SceneDiff(add=tuple(add), remove=tuple(remove), append=tuple(append),
                     move=tuple(move), detach=tuple(detach), attach=tuple(attach),
                     replace_ids=tuple(replace_ids))


def _moveit_move(co: Mapping[str, Any], oid: str) -> list[tuple[str, Pose]]:
    """MOVE: shape ``k`` of ``oid`` goes to ``pose ∘ primitive_poses[k]`` (the object's pose
    alone for a single shape without primitive poses)."""
    from tango_planner.scenes.loading import _moveit_pose

    outer = _moveit_pose(co.get("pose"), f"object {oid!r}")
    inner = list(co.get("primitive_poses") or []) + list(co.get("mesh_poses") or [])
    if len(inner) <= 1:
        pose = outer if not inner else outer.compose(_moveit_pose(inner[0], f"object {oid!r}"))
        return [(oid, pose)]
    return [(f"{oid}/{k}", outer.compose(_moveit_pose(p, f"object {oid}/{k}")))
            for k, p in enumerate(inner)]


def scene_from_document(doc: Any, *, base_dir: str | Path | None = None,
                        base_frame: str | None = None) -> Scene:
    """A full scene from a parsed document: the project scene mapping (``objects``, optional
    ``attached``) or a MoveIt ``PlanningScene`` (``world.collision_objects`` and
    ``robot_state.attached_collision_objects``; objects marked REMOVE are skipped).

    Raises
    ------
    InputError
        Neither format, or malformed contents (the message names the object).
    """
    from tango_planner.scenes.loading import scene_from_moveit

    if not isinstance(doc, Mapping):
        raise InputError(f"scene must be a mapping (a tango scene with 'objects' or a MoveIt "
                         f"planning scene with 'world'), got {type(doc).__name__}")
    if "world" not in doc and "collision_objects" not in doc and "robot_state" not in doc:
        return Scene.from_dict(doc, base_dir=base_dir)
    world = scene_from_moveit({k: v for k, v in doc.items() if k != "robot_state"},
                              base_dir=base_dir or ".", base_frame=base_frame)
    state = doc.get("robot_state")
    if not state:
        return world
    attached = _from_moveit({"robot_state": state}, base_dir, base_frame).attach
    return SceneDiff(attach=attached).apply(world)
