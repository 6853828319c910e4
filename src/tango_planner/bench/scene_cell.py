"""The ``cell`` protocol's scene updates: clutter on a cell's support surfaces, as object diffs.

A *cell* is one MBM scene (its fixed objects: tables, shelves, the objects already on them).
Per query, 1–5 boxes and cylinders (the *clutter*) are added, moved and removed, as a MoveIt
planning-scene user would send them: one :class:`CellOp` per object (``add`` a new id, ``move``
an existing id to a new pose, its shape kept, ``remove`` an id). Every clutter placement

* stands on a **support surface**: the upward top face of one of the cell's boxes (tables,
  shelf boards; :func:`support_surfaces`), its footprint inside the face, its bottom
  :data:`LIFT` m above it;
* overlaps no other object's axis-aligned bounding box (so it is free of the furniture above it
  and of the other objects, not merely of the surface it stands on);
* never collides with the robot at the query's start or goal (checked exactly, coal, against
  the robot at both endpoints); an object kept from the previous query that would is moved.

Sizes, kinds, places and which objects move or leave are drawn from the generator's ``rng``, so
a seed gives the same updates.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.robots.robot import Robot
from tango_planner.scenes import Box, Cylinder, Pose, Scene, SceneObject

__all__ = ["LIFT", "CellOp", "CellOptions", "CellUpdate", "Surface", "apply_ops",
           "cell_updates", "scene_diff", "support_surfaces"]

FloatArray = NDArray[np.float64]
#: Gap between a placed object's bottom and its support surface, m.
LIFT = 1e-3
#: A box face is "up" when its normal is within this cosine of +z.
_UP_COS = 0.999


@dataclass(frozen=True)
class Surface:
    """An upward rectangular face of a scene box, in the base frame.

    Attributes
    ----------
    owner : str
        Name of the box.
    z : float
        Height of the face, m.
    center : ndarray of shape (2,)
        Face centre (x, y), m.
    axes : ndarray of shape (2, 2)
        Rows: the face's two in-plane unit directions (x, y).
    half : ndarray of shape (2,)
        Half side lengths along ``axes``, m.
    """

    owner: str
    z: float
    center: FloatArray
    axes: FloatArray
    half: FloatArray

    def contains(self, xy: FloatArray, margin: float = 0.0) -> bool:
        """Whether the point ``xy`` (2,) lies on the face, ``margin`` m inside its edges."""
        d = self.axes @ (np.asarray(xy, dtype=float) - self.center)
        return bool(np.all(np.abs(d) <= self.half - margin + 1e-12))


def support_surfaces(scene: Scene, min_side: float = 0.3) -> list[Surface]:
    """The upward top faces of the scene's boxes whose sides are both ≥ ``min_side`` m.

    A box's face is upward when one of its local axes is within ``acos(0.999)`` of +z or −z
    (the face on the +z side is taken). Tables, shelf boards and cage tops qualify; walls,
    posts and the pick objects (table_pick's 0.24 m cube) do not.

    Parameters
    ----------
    scene : Scene
    min_side : float
        Smallest side of a usable face, m (> 0).

    Returns
    -------
    list of Surface
        In scene order.
    """
    out = []
    for obj in scene.objects:
        if not isinstance(obj, Box):
            continue
        R = obj.pose.rotation
        k = int(np.argmax(np.abs(R[2])))
        if abs(R[2, k]) < _UP_COS:
            continue
        i, j = [a for a in range(3) if a != k]
        size = np.asarray(obj.size, dtype=float)
        if min(size[i], size[j]) < min_side:
            continue
        axes = np.stack([R[:2, i], R[:2, j]])
        axes /= np.linalg.norm(axes, axis=1, keepdims=True)
        out.append(Surface(obj.name, float(obj.pose.position[2] + size[k] / 2),
                           np.array(obj.pose.position[:2], dtype=float), axes,
                           np.array([size[i], size[j]]) / 2))
    return out


@dataclass(frozen=True)
class CellOp:
    """One planning-scene diff entry (MoveIt ``CollisionObject`` semantics).

    Attributes
    ----------
    op : {"add", "move", "remove"}
        ``add``: a new id; ``move``: the object with this id at a new pose; ``remove``: drop it.
    name : str
        The object's id.
    object : SceneObject or None
        The object (``add``, ``move``: at its new pose); None for ``remove``.
    """

    op: Literal["add", "move", "remove"]
    name: str
    object: SceneObject | None = None


def apply_ops(scene: Scene, ops: Sequence[CellOp]) -> Scene:
    """The scene after ``ops`` in order: adds appended, moves in place, removes dropped.

    Raises
    ------
    InputError
        ``add`` of an id that exists, ``move``/``remove`` of one that does not, or an
        ``add``/``move`` without its object.
    """
    objs = dict((o.name, o) for o in scene.objects)
    for op in ops:
        if op.op == "remove":
            if op.name not in objs:
                raise InputError(f"remove {op.name!r}: no such object in the scene")
            del objs[op.name]
            continue
        if op.object is None or op.object.name != op.name:
            raise InputError(f"{op.op} {op.name!r}: needs the object of that name")
        if (op.op == "add") == (op.name in objs):
            raise InputError(f"{op.op} {op.name!r}: the id "
                             f"{'exists already' if op.op == 'add' else 'is not in the scene'}")
        objs[op.name] = op.object
    return Scene(tuple(objs.values()), name=scene.name)


def scene_diff(ops: Sequence[CellOp]) -> Any:
    """``ops`` as the library's :class:`~tango_planner.scenes.diff.SceneDiff` (add, remove,
    move by id), or None where the library has none.

    The diff applies its removes, then its adds, then its moves; since one update names each
    id once, that gives the scene :func:`apply_ops` gives.
    """
    try:
        from tango_planner.scenes.diff import SceneDiff
    except ImportError:
        return None
    return SceneDiff(add=tuple(o.object for o in ops if o.op == "add" and o.object is not None),
                     remove=tuple(o.name for o in ops if o.op == "remove"),
                     move=tuple((o.name, o.object.pose) for o in ops
                                if o.op == "move" and o.object is not None))


@dataclass(frozen=True)
class CellOptions:
    """Clutter of the cell protocol.

    Attributes
    ----------
    min_objects, max_objects : int
        Clutter objects present after each update, drawn uniformly in this range (1 ≤ min ≤ max).
    box_side : tuple of float
        Box side lengths (x, y and height) drawn uniformly in this range, m.
    cylinder_radius, cylinder_length : tuple of float
        Cylinder radius and height ranges, m.
    max_tries : int
        Placements drawn per object before giving up on it (≥ 1).
    min_side : float
        Smallest side of a support face, m.
    """

    min_objects: int = 1
    max_objects: int = 5
    box_side: tuple[float, float] = (0.03, 0.12)
    cylinder_radius: tuple[float, float] = (0.02, 0.05)
    cylinder_length: tuple[float, float] = (0.05, 0.2)
    max_tries: int = 200
    min_side: float = 0.3

    def __post_init__(self) -> None:
        if not 1 <= self.min_objects <= self.max_objects or self.max_tries < 1:
            raise ConfigError(f"need 1 <= min_objects <= max_objects and max_tries >= 1, got "
                              f"{self.min_objects}, {self.max_objects}, {self.max_tries}")
        for lo, hi in (self.box_side, self.cylinder_radius, self.cylinder_length):
            if not 0 < lo <= hi:
                raise ConfigError(f"size ranges need 0 < low <= high, got ({lo}, {hi})")


@dataclass(frozen=True, eq=False)
class CellUpdate:
    """The scene diff before one query and the scene it gives.

    Attributes
    ----------
    ops : tuple of CellOp
        In order, at most one per id; applied to the previous update's scene (the first: to
        the cell).
    scene : Scene
        The cell plus the clutter after ``ops`` (what :func:`apply_ops` gives).
    clutter : tuple of str
        Names of the clutter objects in ``scene``.
    n_rejected : int
        Placements drawn and rejected (off the surface, overlapping, or hitting the robot).
    n_unplaced : int
        Objects with no valid place within ``max_tries`` draws (a move became a removal, an
        addition was left out: the update has fewer objects than drawn).
    """

    ops: tuple[CellOp, ...]
    scene: Scene
    clutter: tuple[str, ...]
    n_rejected: int
    n_unplaced: int = 0

    def counts(self) -> dict[str, int]:
        """``add``, ``move``, ``remove`` counts of :attr:`ops`."""
        return {k: sum(1 for o in self.ops if o.op == k) for k in ("add", "move", "remove")}


def _shape(name: str, kind: str, opts: CellOptions, rng: np.random.Generator
           ) -> tuple[Callable[[Pose], SceneObject], float, float]:
    """A maker of the object at a pose, its footprint radius and its height (sizes drawn)."""
    if kind == "box":
        s = rng.uniform(*opts.box_side, size=3)
        return (lambda pose: Box(name, size=s, pose=pose)), float(np.hypot(s[0], s[1]) / 2), \
            float(s[2])
    r, h = float(rng.uniform(*opts.cylinder_radius)), float(rng.uniform(*opts.cylinder_length))
    return (lambda pose: Cylinder(name, radius=r, length=h, pose=pose)), r, h


def _overlaps(box: FloatArray, others: FloatArray) -> bool:
    """Whether the AABB ``box`` (2, 3) intersects any of ``others`` (m, 2, 3)."""
    if others.shape[0] == 0:
        return False
    return bool(np.any(np.all((box[0] < others[:, 1]) & (others[:, 0] < box[1]), axis=1)))


def _same_shape(obj: SceneObject) -> tuple[Callable[[Pose], SceneObject], float, float]:
    """A maker of ``obj`` at another pose (a MoveIt MOVE keeps the shape), its footprint
    radius and its height."""
    _, half = obj.local_box()
    radius = float(obj.radius) if isinstance(obj, Cylinder) else float(np.hypot(*half[:2]))
    return (lambda pose: dataclasses.replace(obj, pose=pose)  # type: ignore[type-var]
            ), radius, float(2 * half[2])


def _place(name: str, kind: str | SceneObject, surfaces: list[Surface],
           others: list[SceneObject], ends: FloatArray, robot: Robot, opts: CellOptions,
           rng: np.random.Generator) -> tuple[SceneObject | None, int]:
    """A placement on one of ``surfaces`` of a new ``kind`` object, or of the given object
    (moved, shape kept), or None; and the number of rejected draws."""
    make, radius, height = (_shape(name, kind, opts, rng) if isinstance(kind, str) else
                            _same_shape(kind))
    aabbs = np.stack([o.aabb() for o in others]) if others else np.zeros((0, 2, 3))
    for tries in range(opts.max_tries):
        s = surfaces[int(rng.integers(len(surfaces)))]
        room = s.half - radius
        if np.any(room <= 0):
            continue
        xy = s.center + rng.uniform(-room, room) @ s.axes
        yaw = rng.uniform(-np.pi, np.pi)
        pose = Pose(np.array([xy[0], xy[1], s.z + LIFT + height / 2]),
                    np.array([0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)]), owner=name)
        obj = make(pose)
        if _overlaps(obj.aabb(), aabbs):
            continue
        if np.any(robot.with_scene(Scene((obj,))).in_collision(ends)):
            continue
        return obj, tries
    return None, opts.max_tries


def cell_updates(cell: Scene, queries: Sequence[tuple[FloatArray, FloatArray]], robot: Robot,
                 rng: np.random.Generator | int | None, options: CellOptions | None = None
                 ) -> list[CellUpdate]:
    """One scene diff per query: clutter moved, removed and added on the cell's surfaces.

    Per query: each clutter object left by the previous update is removed, moved or kept
    (probability 1/3 each; kept objects that would touch the robot at this query's start or
    goal are moved instead); then objects are removed or added (a box or a cylinder, equally
    likely) until the clutter count is the one drawn in ``[min_objects, max_objects]``.

    Parameters
    ----------
    cell : Scene
        The fixed objects. Clutter ids are ``clutter1``, ``clutter2``, ... (never reused); they
        must not be in it.
    queries : sequence of (start, goal), each ndarray of shape (dof,)
    robot : Robot
        The robot *without* a scene (its collision geometry is checked against each object).
    rng : Generator, int or None
    options : CellOptions, optional

    Returns
    -------
    list of CellUpdate
        One per query, in order; applying every update's ops in order to ``cell`` gives each
        update's ``scene``.

    Raises
    ------
    InputError
        The cell has no support surface.
    Notes
    -----
    An object with no valid placement within ``max_tries`` draws (a query whose endpoints leave
    no room) is removed (a move) or left out (an addition): :attr:`CellUpdate.n_unplaced`.
    """
    opts = options or CellOptions()
    gen = np.random.default_rng(rng)
    surfaces = support_surfaces(cell, opts.min_side)
    if not surfaces:
        raise InputError(f"cell {cell.name!r}: no box has an upward face with both sides >= "
                         f"{opts.min_side} m to put objects on")
    clutter: dict[str, SceneObject] = {}
    ids = itertools.count(1)
    out = []
    for start, goal in queries:
        ends = np.stack([np.asarray(start, float), np.asarray(goal, float)])
        out.append(_next_update(cell, clutter, ids, ends, surfaces, robot, opts, gen))
    return out


class _Placer:
    """Places the objects of one update (the query's endpoints fixed), counting rejections."""

    def __init__(self, cell: Scene, clutter: dict[str, SceneObject], ends: FloatArray,
                 surfaces: list[Surface], robot: Robot, opts: CellOptions,
                 rng: np.random.Generator) -> None:
        self.cell, self.clutter, self.ends = cell, clutter, ends
        self.surfaces, self.robot, self.opts, self.rng = surfaces, robot, opts, rng
        self.rejected = 0
        self.unplaced = 0

    def hits_robot(self, obj: SceneObject) -> bool:
        """Whether ``obj`` touches the robot at the start or the goal."""
        return bool(np.any(self.robot.with_scene(Scene((obj,))).in_collision(self.ends)))

    def place(self, name: str, kind: str | SceneObject) -> SceneObject | None:
        """A new ``kind`` object, or ``kind`` itself moved, placed clear of the robot (None: no
        free place within ``max_tries`` draws, counted in :attr:`unplaced`)."""
        others = [*self.cell.objects, *(o for n, o in self.clutter.items() if n != name)]
        obj, n_bad = _place(name, kind, self.surfaces, others, self.ends, self.robot,
                            self.opts, self.rng)
        self.rejected += n_bad
        self.unplaced += obj is None
        return obj


def _next_update(cell: Scene, clutter: dict[str, SceneObject], ids: Iterator[int],
                 ends: FloatArray,
                 surfaces: list[Surface], robot: Robot, opts: CellOptions,
                 rng: np.random.Generator) -> CellUpdate:
    """The update before one query; ``clutter`` (name → object, in scene order) is updated in
    place, new ids are ``clutterN`` with N from ``ids``."""
    placer = _Placer(cell, clutter, ends, surfaces, robot, opts, rng)
    ops: list[CellOp] = []
    for name in list(clutter):
        r = rng.random()
        if r < 1 / 3 and not placer.hits_robot(clutter[name]):
            continue  # kept
        if 1 / 3 <= r < 2 / 3:
            del clutter[name]
            ops.append(CellOp("remove", name))
            continue
        moved = placer.place(name, clutter[name])
        if moved is None:  # nowhere to go at this query: it leaves
            del clutter[name]
            ops.append(CellOp("remove", name))
            continue
        clutter[name] = moved
        ops.append(CellOp("move", name, moved))
    target = int(rng.integers(opts.min_objects, opts.max_objects + 1))
    while len(clutter) > target:
        name = next(reversed(clutter))
        del clutter[name]
        ops = [o for o in ops if o.name != name]  # one op per id: a moved object leaves
        ops.append(CellOp("remove", name))
    while len(clutter) < target:
        name = f"clutter{next(ids)}"
        if name in cell.names:
            raise InputError(f"cell {cell.name!r} already has an object named {name!r}")
        new = placer.place(name, "box" if rng.random() < 0.5 else "cylinder")
        if new is None:  # no room left around this query's endpoints
            break
        clutter[name] = new
        ops.append(CellOp("add", name, new))
    scene = Scene((*cell.objects, *clutter.values()), name=cell.name)
    return CellUpdate(tuple(ops), scene, tuple(clutter), placer.rejected, placer.unplaced)

