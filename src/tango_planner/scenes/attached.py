"""Attached objects: shapes fixed to a robot link (MoveIt's ``AttachedCollisionObject``).

An :class:`AttachedObject` is a set of rigid shapes (the scene's :class:`~tango_planner.scenes.
scene.Box`, :class:`~tango_planner.scenes.scene.Cylinder`, ... with their poses given in the
*link's* frame, not the base frame) that move with one link of the robot. It collides with the
scene's world objects and with every robot link except its ``touch_links`` (the links it may
touch: the gripper holding it). For the Panda's ``panda_hand`` the default touch links are the
hand and both fingers, as MoveIt's ``attachObject`` with the hand group's links.

Attached objects are part of the :class:`~tango_planner.scenes.scene.Scene` value
(``Scene.attached``), so the scene's fingerprint covers them; attach and detach are scene
updates (:mod:`tango_planner.scenes.diff`). The values live in
:mod:`tango_planner.scenes.scene` (a scene holds them); this module names them.
"""

from tango_planner.scenes.scene import DEFAULT_TOUCH_LINKS, AttachedObject, attached_from_dict

__all__ = ["DEFAULT_TOUCH_LINKS", "AttachedObject", "attached_from_dict"]
