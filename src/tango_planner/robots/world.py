"""Batched robot–world collision checking: the robot's collision geometry against a scene.

The check is built like the self-collision check of :mod:`tango_planner.robots.collision`:

* **Geometry**: a pinocchio ``GeometryModel`` holding the robot's collision geometries (the URDF's
  collision meshes, as loaded by pinocchio/coal; placements after the joint reduction) and one
  ``GeometryObject`` per scene object, fixed to the universe at its pose (coal ``Box``,
  ``Cylinder``, ``Sphere``, or an OBBRSS ``BVHModel`` for a mesh). The checked pairs are every
  *movable* robot geometry × every scene object. Robot geometries fixed to the base (the Panda's
  ``panda_link0``) never move, so their pairs would give the same answer for every
  configuration: they are not checked (what a MoveIt allowed-collision entry for the base does;
  a table the robot stands on touches its base). The contacts found there at construction are
  recorded in :attr:`WorldCollision.base_contacts`.
* **Sphere test** (:mod:`tango_planner.robots.spheres`, compiled kernels, numpy without numba):
  a conservative sphere cover of the movable geometries against a distance grid of the scene
  proves most configurations free or surely in collision (three-way; built once the scene has
  been checked on ``GRID_AFTER`` configurations); on the undecided ones a (geometry, object)
  pass (balls, separating planes) proves more free and names the pairs left.
* **Conservative pre-filter** (numpy, batched), on what the spheres leave undecided: each
  movable robot geometry is enclosed in the same capsule as for self-collision
  (:func:`~tango_planner.robots.collision.bounding_capsule`), each scene object in its oriented
  bounding box (exact for a box; the enclosing box of a cylinder, sphere or mesh). A capsule of
  radius ``r`` can touch the box only if its segment meets the box inflated by ``r + margin``
  on every side (this inflated box contains every point within ``r`` of the box), tested by the
  slab method in the object's frame, after a cull on bounding spheres. It names the (geometry,
  object) pairs that may touch; the others certainly do not. Skipped after the compiled
  sphere test, whose pair pass names the candidates (the capsules pruned none of them).
* **Exact check** of the candidate pairs only (one thread): coal's narrow phase on the robot
  geometry's pinocchio placement and the object's shape, with pinocchio's collision request,
  stopping at the first contact. With more threads, or in :meth:`in_collision_exact`,
  pinocchio's C++ ``computeCollisionsInParallel`` over a ``GeometryPool`` of the geometry model
  checks every pair of the undecided configurations.

The answer of :meth:`WorldCollision.in_collision` therefore equals a per-configuration
``computeCollisions`` loop over the same pairs (:meth:`WorldCollision.in_collision_loop`), for
any thread count and chunk size. A mesh is a surface (coal/FCL semantics): a link strictly inside
a closed scene mesh, touching none of its triangles, is not reported.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import InputError
from tango_planner.robots.collision import (
    DEFAULT_COLLISION_CHUNK,
    DEFAULT_MARGIN,
    DEFAULT_MIN_FILTER_BATCH,
    BatchedCollisionCheck,
    ChainCapsules,
    _no_cached_guess,
    check_candidates,
)
from tango_planner.robots.spheres import SphereFirstFilter, SphereWorldFilter, movable_spheres
from tango_planner.scenes.scene import Scene, SceneObject

if TYPE_CHECKING:
    from tango_planner.robots.collision import PinocchioCollision

__all__ = ["WORLD_BLOCK", "WORLD_PREFIX", "WorldCollision", "coal_geometry"]

FloatArray = NDArray[np.float64]
#: Prefix of the scene objects' geometry names in the world geometry model.
WORLD_PREFIX = "world/"
#: Prefix of the attached shapes' geometry names (``attached/<link>/<shape>``); in the checked
#: pairs an attached shape appears as ``"<link>:<shape>"`` on the robot side, or as
#: ``"attached/<link>/<shape>"`` on the object side (against a robot link).
ATTACHED_PREFIX = "attached/"
#: Most scene objects in one pinocchio geometry model (see ``WorldCollision._init_parts``).
WORLD_BLOCK = 256
#: Most (geometry, configuration, object) entries of one pass of the capsule/box cull (16 M:
#: 128 MB of float64 for a 256-object block and 4 096 configurations; 2 M: 16 MB).
FILTER_CELLS = 1 << 21
#: Whether the capsule/box filter runs on what the sphere test leaves undecided.
CAPSULES_AFTER_SPHERES = True


def coal_geometry(obj: SceneObject) -> Any:
    """The coal collision geometry of a scene object (in the object's own frame).

    Dispatched by the object's own class (:meth:`SceneObject.coal_geometry
    <tango_planner.scenes.scene.SceneObject.coal_geometry>`).

    Raises
    ------
    InputError
        An object type coal cannot represent here.
    """
    try:
        return obj.coal_geometry()
    except NotImplementedError:
        raise InputError(f"{obj.label}: unsupported scene object type {type(obj).__name__}"
                         ) from None


class _WorldFilter:
    """Capsules of the movable robot geometries against the scene objects' inflated boxes."""

    def __init__(self, capsules: ChainCapsules, scene: Scene, margin: float) -> None:
        self.capsules = capsules
        # capsule row -> index of its geometry among the movable ones
        self._keys = np.array(self.capsules.keys, dtype=np.intp)
        # every movable geometry needs a capsule on the chain, else there is no filter
        self.ok = not (self.capsules.missing or self.capsules.off_chain)
        centres, rots, halves = [], [], []
        for obj in scene.objects:
            c, h = obj.local_box()
            rot = obj.pose.rotation
            centres.append(obj.pose.position + rot @ c)
            rots.append(rot)
            halves.append(h)
        self._w_centre = np.array(centres).reshape(-1, 3)
        self._w_rot = np.array(rots).reshape(-1, 3, 3)
        self._w_half = np.array(halves).reshape(-1, 3)
        self._w_bound = np.linalg.norm(self._w_half, axis=1)
        self.margin = float(margin)

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags ``(n,)``: ``False`` only where no capsule can touch any object's box."""
        out = np.zeros(q.shape[0], dtype=bool)
        out[self._near(q)[0]] = True
        return out

    def pair_candidates(self, q: FloatArray
                        ) -> tuple[NDArray[np.bool_], NDArray[np.intp], NDArray[np.intp]]:
        """``(sure, rows, pairs)`` of one chunk: no configuration proven in collision, and the
        (configuration, pair) entries whose capsule meets the object's inflated box (pair
        index ``geometry * n_objects + object`` of the world geometry model)."""
        rows, gg, ww = self._near(q)
        return (np.zeros(q.shape[0], dtype=bool), rows,
                self._keys[gg] * self._w_centre.shape[0] + ww)

    def _near(self, q: FloatArray) -> tuple[NDArray[np.intp], NDArray[np.intp],
                                             NDArray[np.intp]]:
        """Configuration rows, capsule rows and objects of the entries that may touch (in
        slices of configurations: the cull's (geometry, configuration, object) array stays
        below :data:`FILTER_CELLS` entries)."""
        n = q.shape[0]
        n_w = self._w_centre.shape[0]
        n_g = len(self.capsules)
        empty = np.zeros(0, dtype=np.intp)
        if n == 0 or n_w == 0 or n_g == 0:
            return empty, empty, empty
        step = max(1, FILTER_CELLS // (n_g * n_w))
        if n > step:
            parts = [self._near(q[s : s + step]) for s in range(0, n, step)]
            return (np.concatenate([p[0] + s for p, s in zip(parts, range(0, n, step),
                                                               strict=True)]),
                    np.concatenate([p[1] for p in parts]),
                    np.concatenate([p[2] for p in parts]))
        start, direction = self.capsules.place(q)
        centre = (start + 0.5 * direction).transpose(0, 2, 1).reshape(n_g * n, 3)  # (G n, 3)
        # bounding-sphere cull over (geometry, configuration, object); the 1e-9 slack covers
        # round-off
        wc = self._w_centre
        dist2 = np.zeros((n_g * n, n_w))
        for a in range(3):  # broadcast, not a BLAS product (see ChainCapsules.place)
            dist2 += (centre[:, a, None] - wc[None, :, a]) ** 2
        dist2 = dist2.reshape(n_g, n, n_w)
        reach = self.capsules.bound[:, None] + self._w_bound[None, :] + self.margin
        gg, bb, ww = np.nonzero(dist2 <= (reach * reach + 1e-9)[:, None, :])
        if gg.size == 0:
            return empty, empty, empty
        hit = self._segment_meets_box(start[gg, :, bb], direction[gg, :, bb], gg, ww)
        return bb[hit], gg[hit], ww[hit]

    def _segment_meets_box(self, p0: FloatArray, d0: FloatArray, gg: NDArray[np.intp],
                           ww: NDArray[np.intp]) -> NDArray[np.bool_]:
        """Slab test of segments ``p0 + t d0`` (rows ``(m, 3)``) against the boxes ``ww``
        inflated by capsule radius ``gg`` plus the margin, in the object's frame."""
        rt = self._w_rot[ww]  # (m, 3, 3): columns = object axes in the base frame
        p = np.einsum("mrc,mr->mc", rt, p0 - self._w_centre[ww])
        d = np.einsum("mrc,mr->mc", rt, d0)
        h = self._w_half[ww] + (self.capsules.radius[gg] + self.margin)[:, None]
        small = np.abs(d) < 1e-12
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / np.where(small, 1.0, d)
            t1 = (-h - p) * inv
            t2 = (h - p) * inv
        lo = np.where(small, -np.inf, np.minimum(t1, t2))
        hi = np.where(small, np.inf, np.maximum(t1, t2))
        inside_par = ~small | (np.abs(p) <= h)  # a parallel axis must already be in its slab
        t_lo = np.maximum(lo.max(axis=1), 0.0)
        t_hi = np.minimum(hi.min(axis=1), 1.0)
        hit: NDArray[np.bool_] = np.all(inside_par, axis=1) & (t_lo <= t_hi)
        return hit


class WorldCollision(BatchedCollisionCheck):
    """Collision of a robot's geometry with a :class:`~tango_planner.scenes.Scene`.

    The batched checks (:meth:`in_collision`, :meth:`in_collision_exact`,
    :meth:`in_collision_loop`) come from
    :class:`~tango_planner.robots.collision.BatchedCollisionCheck`.

    Parameters
    ----------
    robot_collision : PinocchioCollision
        The robot's self-collision model (its reduced pinocchio model, geometry and chain).
    scene : Scene
        The obstacles, in the robot's base frame.
    n_threads : int
        C++ threads per batched call (≥ 1; results do not depend on it).
    chunk : int
        Configurations per pre-filter pass and per C++ call (≥ 1).
    margin : float
        Inflation of the pre-filter's capsules and boxes in m (≥ 0; speed only, never the
        answer).
    min_filter_batch : int
        Batches smaller than this skip the pre-filter.

    Raises
    ------
    ConfigError
        ``n_threads`` or ``chunk`` below 1, or a negative margin.

    Attributes
    ----------
    base_contacts : tuple of (str, str)
        ``(robot geometry, scene object)`` pairs in contact with the robot's fixed base (not
        checked per configuration; see the module notes).
    """

    def __init__(
        self,
        robot_collision: PinocchioCollision,
        scene: Scene,
        *,
        n_threads: int = 1,
        chunk: int = DEFAULT_COLLISION_CHUNK,
        margin: float = DEFAULT_MARGIN,
        min_filter_batch: int = DEFAULT_MIN_FILTER_BATCH,
        sphere_first: bool = True,
    ) -> None:
        import coal
        import pinocchio as pin

        self._check_batching(n_threads, chunk, margin)
        self.scene = scene
        self._parts: tuple[WorldCollision, ...] = ()
        self.sphere_filter: SphereWorldFilter | None = None
        if (sphere_first and scene.objects and not scene.attached
                and robot_collision.kinematics is not None):
            # the robot's cover is computed when the grid is due (see SphereFirstFilter)
            self.sphere_filter = SphereWorldFilter(lambda: movable_spheres(robot_collision),
                                                   scene, margin=margin,
                                                   robot_collision=robot_collision)
        if len(scene.objects) > WORLD_BLOCK:
            self._init_parts(robot_collision, scene, n_threads=n_threads, chunk=chunk,
                             margin=margin, min_filter_batch=min_filter_batch)
            return
        model = robot_collision.model
        robot_geoms = list(robot_collision.geom_model.geometryObjects)
        geom = pin.GeometryModel()
        movable: list[int] = []
        fixed: list[int] = []
        for g in robot_geoms:
            gid = geom.addGeometryObject(pin.GeometryObject(g))
            (fixed if int(g.parentJoint) == 0 else movable).append(gid)
        world: list[int] = []
        for obj in scene.objects:
            rot = obj.pose.rotation
            placement = pin.SE3(rot, np.asarray(obj.pose.position, dtype=np.float64))
            go = pin.GeometryObject(WORLD_PREFIX + obj.name, 0, 0, placement, coal_geometry(obj))
            world.append(geom.addGeometryObject(go))
        # pairs fixed to the base never change: not checked, contacts recorded once
        contacts = []
        for f in fixed:
            for w, obj in zip(world, scene.objects, strict=True):
                gf, gw = geom.geometryObjects[f], geom.geometryObjects[w]
                req, res = coal.CollisionRequest(), coal.CollisionResult()
                if coal.collide(gf.geometry, _transform(gf.placement), gw.geometry,
                                _transform(gw.placement), req, res):
                    contacts.append((str(gf.name), obj.name))
        self.base_contacts: tuple[tuple[str, str], ...] = tuple(contacts)
        for g in movable:
            for w in world:
                geom.addCollisionPair(pin.CollisionPair(g, w))
        n_attached = _add_attached(pin, model, geom, scene, world, robot_geoms)
        names = [g.name for g in geom.geometryObjects]
        # (robot geometry name, scene object name) of the checked pairs
        pairs = tuple((names[p.first].removeprefix(ATTACHED_PREFIX).replace("/", ":", 1)
                       if names[p.first].startswith(ATTACHED_PREFIX) else names[p.first],
                       names[p.second].removeprefix(WORLD_PREFIX))
                      for p in geom.collisionPairs)
        # the per-pair exact path works on the robot's own geometry model (placements of the
        # movable geometries) and the objects' coal shapes at fixed transforms: no GeometryData
        # over the (robot geometry, object) pairs, whose per-pair requests, results and solver
        # functors cost ~5 kB each (10 000 objects: 160 000 pairs)
        self._robot_model = model
        self._robot_geom = robot_collision.geom_model
        self._movable = movable
        self._object_shapes = [(geom.geometryObjects[w].geometry,
                                _transform(geom.geometryObjects[w].placement)) for w in world]
        self._robot_shapes = [robot_geoms[g].geometry for g in movable]
        kin = robot_collision.kinematics
        pre_filter: _WorldFilter | SphereFirstFilter | None = None
        if kin is not None and n_attached == 0:  # attached shapes have no capsule: no filter
            filt = _WorldFilter(_movable_capsules(robot_collision), scene, margin)
            pre_filter = filt if filt.ok else None
        if self.sphere_filter is not None:
            pre_filter = SphereFirstFilter(self.sphere_filter,
                                           pre_filter if CAPSULES_AFTER_SPHERES else None)
        self._init_batching(model, geom, pairs, pre_filter, n_threads=n_threads, chunk=chunk,
                            min_filter_batch=min_filter_batch)

    def _init_parts(self, robot_collision: PinocchioCollision, scene: Scene, **kw: Any) -> None:
        """A large scene as blocks of :data:`WORLD_BLOCK` objects, one geometry model each.

        pinocchio's ``GeometryModel`` keeps an ``(n, n)`` pair-index matrix, resized on every
        ``addGeometryObject``: one model of ``n`` objects costs O(n³) time and O(n²) memory
        (4 000 spheres: 109 s; 10 000: 400 MB). Blocks of a bounded size make both linear in
        the object count; a configuration collides when it collides in some block.
        """
        objs = scene.objects
        # every block carries the attached shapes (they must meet each block's objects; their
        # pairs with the robot's links are then checked once per block, which is redundant but
        # exact)
        # the sphere test runs once on the whole scene (self.sphere_filter), not per block
        self._parts = tuple(
            WorldCollision(robot_collision, Scene(objects=objs[s : s + WORLD_BLOCK],
                                                  name=scene.name, attached=scene.attached),
                           sphere_first=False, **kw)
            for s in range(0, len(objs), WORLD_BLOCK))
        self.base_contacts = tuple(c for p in self._parts for c in p.base_contacts)
        first = self._parts[0]
        self._init_batching(first.model, None, tuple(pr for p in self._parts for pr in p.pairs),
                            None, n_threads=first.n_threads, chunk=first.chunk,
                            min_filter_batch=first.min_filter_batch)

    def _any_part(self, q: FloatArray, check: str) -> NDArray[np.bool_]:
        """``check`` of every block on the configurations no earlier block found colliding
        (after the whole scene's sphere test for ``in_collision``)."""
        q = self._check(q)
        out = np.zeros(q.shape[0], dtype=bool)
        todo_first = None
        if (check == "in_collision" and self.sphere_filter is not None
                and q.shape[0] >= self.min_filter_batch and self.sphere_filter.available):
            for s in range(0, q.shape[0], self.chunk):
                maybe, sure = self.sphere_filter.classify(q[s : s + self.chunk])
                out[s : s + self.chunk] = sure
                maybe &= ~sure
                if todo_first is None:
                    todo_first = [s + np.flatnonzero(maybe)]
                else:
                    todo_first.append(s + np.flatnonzero(maybe))
        undecided = (np.concatenate(todo_first) if todo_first is not None
                     else np.arange(q.shape[0]))
        for part in self._parts:
            todo = undecided[~out[undecided]]
            if todo.size == 0:
                break
            out[todo] = getattr(part, check)(q[todo])
        return out

    def _request(self, gdata: Any) -> Any:
        """The collision request of pinocchio's ``GeometryData`` ``gdata`` (coal's own default
        differs: ``enable_contact``), without the cached GJK guess (``_no_cached_guess``)."""
        import coal

        if gdata.collisionRequests:
            _no_cached_guess(gdata)
            return gdata.collisionRequests[0]  # kept alive by the scratch that holds gdata
        req = coal.CollisionRequest()
        req.enable_contact = False
        return req

    def _robot_scratch(self) -> tuple[Any, Any, Any]:
        """This thread's (Data, GeometryData of the robot's own model, request)."""
        scratch: tuple[Any, Any, Any] | None = getattr(self._local, "robot_scratch", None)
        if scratch is None:
            gd = self._pin.GeometryData(self._robot_geom)
            scratch = (self._robot_model.createData(), gd, self._request(gd))
            self._local.robot_scratch = scratch
        return scratch

    def _in_collision_pairs(self, q: FloatArray, out: NDArray[np.bool_],
                            candidates: Any) -> bool:
        """The base class's per-pair exact path, with coal called on the robot geometry's
        placement (``updateGeometryPlacements`` of the robot's own model) and the object's
        shape: the same narrow phase and default request as pinocchio's pair check, with one
        shared request instead of a ``GeometryData`` over all pairs."""
        import coal

        data, gdata, req = self._robot_scratch()
        pin = self._pin
        update = pin.updateGeometryPlacements
        model, rgeom = self._robot_model, self._robot_geom
        collide, result, tf3 = coal.collide, coal.CollisionResult, coal.Transform3s
        movable, shapes, objects = self._movable, self._robot_shapes, self._object_shapes
        n_w = len(objects)

        def row_collides(qr: FloatArray, ks: list[int]) -> bool:
            update(model, data, rgeom, gdata, qr)
            placed: dict[int, Any] = {}
            for k in ks:
                g, w = divmod(k, n_w)
                tf = placed.get(g)
                if tf is None:
                    m = gdata.oMg[movable[g]]
                    tf = placed[g] = tf3(m.rotation, m.translation)
                shape, tf_w = objects[w]
                if collide(shapes[g], tf, shape, tf_w, req, result()):
                    return True
            return False

        return check_candidates(q, out, self.chunk, candidates, row_collides)

    def in_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Collision flags ``(n,)`` (every block of a large scene; see the base class)."""
        if self._parts:
            return self._any_part(q, "in_collision")
        return super().in_collision(q)

    def in_collision_exact(self, q: FloatArray) -> NDArray[np.bool_]:
        """Like :meth:`in_collision` without the pre-filter, shape ``(n,)``."""
        if self._parts:
            return self._any_part(q, "in_collision_exact")
        return super().in_collision_exact(q)

    def in_collision_loop(self, q: FloatArray) -> NDArray[np.bool_]:
        """Reference loop, shape ``(n,)`` (same answer as :meth:`in_collision`)."""
        if self._parts:
            return self._any_part(q, "in_collision_loop")
        return super().in_collision_loop(q)

    def colliding_pairs(self, q: FloatArray) -> list[tuple[str, str]]:
        """Checked pairs in collision at one ``q`` of shape ``(dof,)``, block by block.

        Only the capsule/box filter's candidate pairs (a superset of the pairs in contact) go
        to coal, as in :meth:`in_collision`, so no ``GeometryData`` over all pairs is made.
        """
        if self._parts:
            return [pr for part in self._parts for pr in part.colliding_pairs(q)]
        boxes = self.filter.then if isinstance(self.filter, SphereFirstFilter) else self.filter
        if not isinstance(boxes, _WorldFilter):
            return super().colliding_pairs(q)
        import coal

        q2 = self._check(np.asarray(q, dtype=np.float64).reshape(1, -1))
        _, _, pairs = boxes.pair_candidates(q2)
        data, gdata, req = self._robot_scratch()
        self._pin.updateGeometryPlacements(self._robot_model, data, self._robot_geom, gdata,
                                           q2[0])
        n_w = len(self._object_shapes)
        hits = []
        for k in sorted(pairs.tolist()):
            g, w = divmod(k, n_w)
            m = gdata.oMg[self._movable[g]]
            shape, tf_w = self._object_shapes[w]
            if coal.collide(self._robot_shapes[g], coal.Transform3s(m.rotation, m.translation),
                            shape, tf_w, req, coal.CollisionResult()):
                hits.append(self._pairs[k])
        return hits

    @property
    def n_objects(self) -> int:
        """Number of scene objects."""
        return len(self.scene.objects)

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """The pre-filter alone: ``False`` only where no pair can touch, shape ``(n,)``.

        All ``True`` when there is no filter (a geometry without a bounding capsule).

        Raises
        ------
        InputError
            Wrong shape or non-finite values.
        """
        q = self._check(q)
        if self._parts:
            maybe = np.any([p.maybe_colliding(q) for p in self._parts], axis=0)
            if self.sphere_filter is not None and self.sphere_filter.available:
                maybe &= np.concatenate([self.sphere_filter.classify(q[s : s + self.chunk])[0]
                                         for s in range(0, q.shape[0], self.chunk)]
                                        or [np.zeros(0, dtype=bool)])
            return maybe
        if self.filter is None:
            return np.ones(q.shape[0], dtype=bool)
        return np.concatenate([
            self.filter.maybe_colliding(q[s : s + self.chunk])
            for s in range(0, q.shape[0], self.chunk)
        ] or [np.zeros(0, dtype=bool)])

    def colliding_objects(self, q: FloatArray) -> list[tuple[str, str]]:
        """``(robot geometry, scene object)`` pairs in collision at one ``q`` of shape
        ``(dof,)`` (:meth:`colliding_pairs`)."""
        return self.colliding_pairs(q)


def _movable_capsules(robot_collision: PinocchioCollision) -> ChainCapsules:
    """The capsules of the robot's movable geometries (in geometry-model order), fitted once
    per collision model and cached on it: they do not depend on the scene, and a large scene's
    blocks or a session's scenes would otherwise refit them (16 fits, ~50 ms, for panda7)."""
    cached: ChainCapsules | None = getattr(robot_collision, "_movable_capsules", None)
    if cached is None:
        kin = robot_collision.kinematics
        assert kin is not None
        geoms = [g for g in robot_collision.geom_model.geometryObjects if int(g.parentJoint) != 0]
        cached = ChainCapsules(kin, robot_collision.model, list(enumerate(geoms)))
        setattr(robot_collision, "_movable_capsules", cached)  # noqa: B010
    return cached


def _add_attached(pin: Any, model: Any, geom: Any, scene: Scene, world: list[int],
                  robot_geoms: list[Any]) -> int:
    """Add the scene's attached shapes to ``geom``, fixed to their link's frame, with their
    pairs: every attached shape × every world object, and × every robot geometry whose link
    is not one of its touch links. Returns the number of attached shapes.

    Raises
    ------
    InputError
        An attached object's link is not a frame of the robot model.
    """
    n = 0
    link_of = [str(model.frames[int(g.parentFrame)].name) for g in robot_geoms]
    for att in scene.attached:
        if not model.existFrame(att.link):
            raise InputError(f"object attached to {att.link!r}: the robot has no link of that "
                             "name (hint: panda_hand for the Panda's gripper)")
        fid = int(model.getFrameId(att.link))
        frame = model.frames[fid]
        touch = set(att.touch_links or ())
        for obj in att.objects:
            local = pin.SE3(obj.pose.rotation, np.asarray(obj.pose.position, dtype=np.float64))
            go = pin.GeometryObject(f"{ATTACHED_PREFIX}{att.link}/{obj.name}",
                                    int(frame.parentJoint), fid, frame.placement * local,
                                    coal_geometry(obj))
            gid = geom.addGeometryObject(go)
            for w in world:
                geom.addCollisionPair(pin.CollisionPair(gid, w))
            for r, link in enumerate(link_of):  # robot geometries are the first ids
                if link not in touch:
                    geom.addCollisionPair(pin.CollisionPair(r, gid))
            n += 1
    return n


def _transform(placement: Any) -> Any:
    import coal

    return coal.Transform3s(np.asarray(placement.rotation), np.asarray(placement.translation))
