"""Attached objects: shapes fixed to a robot link (MoveIt's ``AttachedCollisionObject``).

An :class:`AttachedObject` is a set of rigid shapes (the scene's :class:`~tango_planner.scenes.
scene.Box`, :class:`~tango_planner.scenes.scene.Cylinder`, ... with their poses given in the
*link's* frame, not the base frame) that move with one link of the robot. It collides with the
scene's world objects and with every robot link except its ``touch_links`` (the links it may
touch: the gripper holding it). For the Panda's ``panda_hand`` the default touch links are the
hand and both fingers, as MoveIt's ``attachObject`` with the hand group's links.

Attached objects are part of the :class:`~tango_planner.scenes.scene.Scene` value
(``Scene.attached``), so the scene's fingerprint covers them; attach and detach are scene
updates (:mod:`tango_planner.scenes.diff`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tango_planner.errors import InputError

if TYPE_CHECKING:
    from tango_planner.scenes.scene import SceneObject

__all__ = ["DEFAULT_TOUCH_LINKS", "AttachedObject", "attached_from_dict"]

#: Links an object attached to the key link may touch when ``touch_links`` is not given (the
#: link itself is always allowed).
DEFAULT_TOUCH_LINKS: dict[str, tuple[str, ...]] = {
    "panda_hand": ("panda_hand", "panda_leftfinger", "panda_rightfinger"),
}


@dataclass(frozen=True, eq=False)
class AttachedObject:
    """Shapes fixed to a robot link.

    Attributes
    ----------
    link : str
        The link (a frame of the robot model, e.g. ``panda_hand``) the shapes move with.
    objects : tuple of SceneObject
        The shapes, their poses in the link's frame (m, quaternion ``(x, y, z, w)``); at
        least one; names unique within the scene (world and attached together).
    touch_links : tuple of str or None
        Robot links the shapes may touch (not checked against them). ``None``: the link
        itself plus :data:`DEFAULT_TOUCH_LINKS` of the link. Stored sorted, the link included.

    Raises
    ------
    InputError
        (Constructor) an empty link name, no shapes, a shape that is not a scene object, or a
        touch link that is not a non-empty string.
    """

    link: str
    objects: tuple[SceneObject, ...]
    touch_links: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        from tango_planner.scenes.scene import OBJECT_TYPES, SceneObject

        if not isinstance(self.link, str) or not self.link:
            raise InputError(f"attached object: link must be a non-empty string, got "
                             f"{self.link!r:.80}")
        objs = tuple(self.objects) if isinstance(self.objects, Sequence) else ()
        if not objs:
            raise InputError(f"object attached to {self.link!r}: needs at least one shape")
        for o in objs:
            if not isinstance(o, SceneObject) or type(o) not in OBJECT_TYPES.values():
                raise InputError(f"object attached to {self.link!r}: shapes must be scene "
                                 f"objects (box, cylinder, sphere, mesh), got "
                                 f"{type(o).__name__}")
        touch = self.touch_links
        if touch is None:
            touch = DEFAULT_TOUCH_LINKS.get(self.link, ())
        if isinstance(touch, (str, bytes)) or not isinstance(touch, Sequence) or any(
                not isinstance(t, str) or not t for t in touch):
            raise InputError(f"object attached to {self.link!r}: touch_links must be a list of "
                             f"link names, got {touch!r:.80}")
        object.__setattr__(self, "objects", objs)
        object.__setattr__(self, "touch_links", tuple(sorted({self.link, *touch})))

    @property
    def names(self) -> tuple[str, ...]:
        """Names of the shapes, in order."""
        return tuple(o.name for o in self.objects)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe canonical form ``{"link", "objects", "touch_links"}``."""
        return {"link": self.link, "objects": [o.to_dict() for o in self.objects],
                "touch_links": list(self.touch_links or ())}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, AttachedObject) and self.to_dict() == other.to_dict()

    def __hash__(self) -> int:
        return hash((self.link, self.names, self.touch_links))


def attached_from_dict(d: Any, index: int, base_dir: str | Path | None = None
                       ) -> AttachedObject:
    """One attached object from ``{"link", "objects", "touch_links"?}`` (shapes as in
    :meth:`Scene.from_dict <tango_planner.scenes.scene.Scene.from_dict>`, poses in the link
    frame).

    Raises
    ------
    InputError
        Not a mapping, unknown keys, or bad fields (the message names the object).
    """
    from tango_planner.scenes.scene import object_from_dict

    if not isinstance(d, Mapping):
        raise InputError(f"attached object {index}: must be a mapping, got {type(d).__name__}")
    unknown = set(d) - {"link", "objects", "touch_links"}
    if unknown:
        raise InputError(f"attached object {index}: unknown key(s) "
                         f"{', '.join(sorted(map(str, unknown)))} (expected link, objects, "
                         "touch_links)")
    raw = d.get("objects")
    if not isinstance(raw, Sequence) or isinstance(raw, (str, bytes)):
        raise InputError(f"attached object {index}: 'objects' must be a list of shapes")
    objs = tuple(object_from_dict(o, i, base_dir) for i, o in enumerate(raw))
    touch = d.get("touch_links")
    return AttachedObject(link=d.get("link", ""), objects=objs,
                          touch_links=None if touch is None else tuple(touch)
                          if isinstance(touch, Sequence) and not isinstance(touch, str)
                          else touch)
