"""Batched self-collision checking with pinocchio + coal on a robot's collision geometry.

Pair selection (done by :func:`tango_planner.robots.urdf.load_urdf_robot`, in this order; the
last step is :func:`select_collision_pairs`):

1. every pair of collision geometries (``GeometryModel.addAllCollisionPairs``);
2. minus the SRDF's ``disable_collisions`` entries (``pinocchio.removeCollisionPairs``);
3. minus the pairs made rigid by locking joints: after ``buildReducedModel`` both geometries hang
   on the same joint, so their relative pose never changes. (Such a pair is either always or never
   in collision; for the Panda none of them collides.)

For the Panda with joints 5–7 and the fingers locked this leaves 36 movable pairs (44 after the
SRDF, 123 before).

Checking (:meth:`PinocchioCollision.in_collision`), per chunk of configurations:

1. **Conservative capsule pre-filter** (numpy, batched; optional). Every collision geometry is
   enclosed in a capsule fitted once to its vertices (box corners, mesh vertices; a capsule is
   convex, so it contains the hull of the points it contains), inflated by ``margin``. The
   batched kinematic chain places the capsules, and a lower bound of the segment–segment distance
   decides, per configuration, whether some pair's capsules may touch (first a bounding-sphere
   cull over all pairs and configurations at once, then the segment test on the survivors). A
   configuration whose capsules are all apart is certainly free; the rest go to step 2. On
   uniform ``panda4`` samples about 10 % of configurations pass on (about 5 % collide). The
   filter costs about 2–3 µs per configuration plus about 0.7 ms per call, the exact check about
   0.15 ms per configuration (panda4), so batches below ``min_filter_batch`` (8) skip it.
2. **Exact check**: pinocchio's C++ ``computeCollisionsInParallel`` over a ``GeometryPool``
   (stopping at the first colliding pair of each configuration): no Python call per
   configuration.

Each configuration is decided independently, exactly by the coal narrow phase (the filter only
skips configurations it proves free), so the answer equals a plain per-configuration
``computeCollisions`` loop and does not depend on the number of threads or the chunk size.

Segment distance lower bound: the minimum distance of two segments is attained either at an
interior critical point (then it equals the distance of the two lines) or with an endpoint on one
of them (then it is one of the four endpoint-to-segment distances). We take the minimum of the
four endpoint distances and, where the unclamped critical point is interior and the segments are
not nearly parallel (``sin θ > 1e-5``), the line distance. For nearly parallel segments the
endpoint bound overestimates by at most ``L sin θ`` (≤ 3 µm for 0.3 m links), far below the
default ``margin`` of 1 mm, which also absorbs the narrow phase's tolerances.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, InputError

if TYPE_CHECKING:
    from tango_planner.robots.kinematics import SerialChainKinematics

__all__ = [
    "DEFAULT_COLLISION_CHUNK",
    "DEFAULT_MARGIN",
    "DEFAULT_MIN_FILTER_BATCH",
    "BatchedCollisionCheck",
    "Capsule",
    "CapsuleFilter",
    "PinocchioCollision",
    "bounding_capsule",
    "select_collision_pairs",
]

FloatArray = NDArray[np.float64]
#: Configurations per pre-filter pass and per call of ``computeCollisionsInParallel``.
DEFAULT_COLLISION_CHUNK = 4096
#: Inflation of the pre-filter capsules in m (only affects speed, never the answer).
DEFAULT_MARGIN = 1e-3
#: Batches smaller than this go straight to the exact check (the filter has a fixed cost of
#: about five exact checks; the certificate's bisection steps classify batches of 5-30).
DEFAULT_MIN_FILTER_BATCH = 8
#: Capsule half-lengths tried per geometry, as fractions of its half-extent along its main axis.
_N_HALF_LENGTHS = 25
#: Segments are treated as parallel below this ``sin² θ``.
_PARALLEL_SIN2 = 1e-10


@dataclass(frozen=True)
class Capsule:
    """A capsule: points within ``radius`` of the segment ``a``–``b`` (m, in a joint frame).

    Attributes
    ----------
    a, b : ndarray of shape (3,)
        Segment end points (``a == b`` for a sphere).
    radius : float
        Radius in m (≥ 0).
    """

    a: FloatArray
    b: FloatArray
    radius: float


def _point_segment_radius(points: FloatArray, a: FloatArray, b: FloatArray) -> float:
    d = b - a
    length2 = float(d @ d)
    w = points - a
    t = np.clip(w @ d / length2, 0.0, 1.0) if length2 > 0 else np.zeros(len(points))
    return float(np.sqrt(np.max(np.sum((w - t[:, None] * d) ** 2, axis=1))))


def _fit_capsule(points: FloatArray) -> Capsule:
    """Small-volume capsule containing ``points`` (axis: principal axis; grid over half-length).

    The radius is the exact maximum distance of the points to the chosen segment, so the capsule
    contains every point whatever the quality of the fit.
    """
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (lo + hi)
    if len(points) < 2 or np.allclose(lo, hi):
        return Capsule(centre, centre.copy(), _point_segment_radius(points, centre, centre))
    _, _, vt = np.linalg.svd(points - points.mean(axis=0), full_matrices=False)
    u = vt[0]
    s = (points - centre) @ u
    centre = centre + 0.5 * (s.max() + s.min()) * u
    half_extent = 0.5 * float(s.max() - s.min())
    best: tuple[float, Capsule] | None = None
    for h in np.linspace(0.0, half_extent, _N_HALF_LENGTHS):
        a, b = centre - h * u, centre + h * u
        r = _point_segment_radius(points, a, b)
        volume = np.pi * r * r * 2.0 * h + 4.0 / 3.0 * np.pi * r**3
        if best is None or volume < best[0]:
            best = (volume, Capsule(a, b, r))
    assert best is not None
    return best[1]


def bounding_capsule(geometry_object: Any) -> Capsule | None:
    """A capsule containing a pinocchio ``GeometryObject``, in its parent joint's frame.

    Supports coal meshes (``BVHModel*``), convex meshes, boxes, spheres, capsules, cylinders,
    cones and ellipsoids; returns ``None`` for anything else (such pairs are never skipped).
    """
    import coal

    g = geometry_object.geometry
    placement = geometry_object.placement
    rot = np.asarray(placement.rotation)
    trans = np.asarray(placement.translation)
    local: Capsule | None = None
    if isinstance(g, coal.BVHModelBase):
        pts = np.asarray(g.vertices(), dtype=np.float64)
        local = _fit_capsule(pts) if pts.size else None
    elif isinstance(g, coal.ConvexBase):
        pts = np.asarray(g.points(), dtype=np.float64)
        local = _fit_capsule(pts) if pts.size else None
    elif isinstance(g, coal.Box):
        h = np.asarray(g.halfSide, dtype=np.float64)
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
        local = _fit_capsule(corners)
    elif isinstance(g, coal.Sphere):
        local = Capsule(np.zeros(3), np.zeros(3), float(g.radius))
    elif isinstance(g, (coal.Capsule, coal.Cylinder, coal.Cone)):
        # a cylinder / cone of radius r lies inside the capsule of radius r on its axis segment
        e = np.array([0.0, 0.0, float(g.halfLength)])
        local = Capsule(-e, e, float(g.radius))
    elif isinstance(g, coal.Ellipsoid):
        local = Capsule(np.zeros(3), np.zeros(3), float(np.max(g.radii)))
    if local is None:
        return None
    return Capsule(rot @ local.a + trans, rot @ local.b + trans, local.radius)


def _dot(u: FloatArray, v: FloatArray) -> FloatArray:
    """Row-wise dot products of ``(..., 3)`` arrays."""
    return u[..., 0] * v[..., 0] + u[..., 1] * v[..., 1] + u[..., 2] * v[..., 2]


def _point_segment_d2(
    p: FloatArray, a: FloatArray, d: FloatArray, length2: FloatArray
) -> FloatArray:
    """Squared distance of points ``p`` to segments ``a + t d``, ``t ∈ [0, 1]`` (rows)."""
    w = p - a
    t = np.clip(_dot(w, d) / np.where(length2 > 0.0, length2, 1.0), 0.0, 1.0)
    e = w - t[..., None] * d
    return _dot(e, e)


def _segment_d2_lower(
    p1: FloatArray,
    d1: FloatArray,
    l1: FloatArray,
    p2: FloatArray,
    d2: FloatArray,
    l2: FloatArray,
) -> FloatArray:
    """Lower bound of the squared distance of segments ``p1 + s d1`` and ``p2 + t d2``.

    Rows of ``(m, 3)`` arrays; ``l1 = |d1|²`` and ``l2 = |d2|²`` of shape ``(m,)`` (zero for a
    point). Exact up to round-off, except for nearly parallel segments, where it may exceed the
    true value by ``L sin θ`` (see the module notes).
    """
    q1 = p1 + d1
    q2 = p2 + d2
    best = np.minimum(
        np.minimum(_point_segment_d2(p1, p2, d2, l2), _point_segment_d2(q1, p2, d2, l2)),
        np.minimum(_point_segment_d2(p2, p1, d1, l1), _point_segment_d2(q2, p1, d1, l1)),
    )
    r = p1 - p2
    b = _dot(d1, d2)
    c = _dot(d1, r)
    f = _dot(d2, r)
    den = l1 * l2 - b * b
    ok = den > _PARALLEL_SIN2 * l1 * l2  # False for points (l = 0) and parallel segments
    den_safe = np.where(ok, den, 1.0)
    s = (b * f - c * l2) / den_safe
    t = (l1 * f - b * c) / den_safe
    inside = ok & (s >= 0.0) & (s <= 1.0) & (t >= 0.0) & (t <= 1.0)
    e = r + s[..., None] * d1 - t[..., None] * d2
    return np.where(inside, np.minimum(best, _dot(e, e)), best)


class CapsuleFilter:
    """Conservative batched pre-filter: flags configurations whose capsules may touch.

    Parameters
    ----------
    kinematics : SerialChainKinematics
        Chain of the reduced model (its joints are the model's joints, in order).
    model : pinocchio.Model
        Reduced model (for joint names).
    geom_model : pinocchio.GeometryModel
        Reduced geometry with the pairs to check.
    margin : float
        Capsule inflation in m (≥ 0).

    Raises
    ------
    ConfigError
        Negative margin, or a geometry attached to a joint that is not in the chain.
    """

    def __init__(
        self, kinematics: SerialChainKinematics, model: Any, geom_model: Any, *, margin: float
    ) -> None:
        if not margin >= 0.0:
            raise ConfigError(f"margin must be >= 0, got {margin}")
        self.kinematics = kinematics
        self.margin = float(margin)
        chain_index = {j.name: i for i, j in enumerate(kinematics.joints)}
        objs = geom_model.geometryObjects
        # per geometry: (chain index or -1 for the fixed base, a_F, d_F, |d|², radius)
        self._geoms: dict[int, tuple[int, FloatArray, FloatArray, float, float]] = {}
        self.unfiltered_pairs: list[int] = []
        pairs: list[tuple[int, int, int, float]] = []
        for k, pair in enumerate(geom_model.collisionPairs):
            ids = (int(pair.first), int(pair.second))
            ok = True
            for gid in ids:
                if gid in self._geoms:
                    continue
                cap = bounding_capsule(objs[gid])
                if cap is None:
                    ok = False
                    continue
                joint = int(objs[gid].parentJoint)
                if joint == 0:
                    ci, a, b = -1, cap.a, cap.b
                else:
                    name = model.names[joint]
                    if name not in chain_index:
                        raise ConfigError(f"geometry {objs[gid].name!r} hangs on joint {name!r}, "
                                          "which is not in the kinematic chain")
                    ci = chain_index[name]
                    r0 = kinematics.joints[ci].axis_frame
                    r0 = np.eye(3) if r0 is None else r0
                    a, b = r0.T @ cap.a, r0.T @ cap.b
                d = b - a
                self._geoms[gid] = (ci, a, d, float(d @ d), cap.radius)
            if not ok or any(g not in self._geoms for g in ids):
                self.unfiltered_pairs.append(k)
                continue
            reach = self._geoms[ids[0]][4] + self._geoms[ids[1]][4] + self.margin
            pairs.append((k, ids[0], ids[1], reach * reach))
        self._pairs = pairs
        order = sorted(self._geoms, key=lambda g: (self._geoms[g][0], g))  # grouped by frame
        pos = {gid: i for i, gid in enumerate(order)}
        self._g_frame = np.array([self._geoms[g][0] + 1 for g in order], dtype=np.intp)
        self._g_start = np.array([self._geoms[g][1] for g in order]).reshape(-1, 3)
        self._g_dir = np.array([self._geoms[g][2] for g in order]).reshape(-1, 3)
        self._g_len2 = np.array([self._geoms[g][3] for g in order])
        self._p_first = np.array([pos[p[1]] for p in pairs], dtype=np.intp)
        self._p_second = np.array([pos[p[2]] for p in pairs], dtype=np.intp)
        self._p_reach2 = np.array([p[3] for p in pairs])
        radius = np.array([self._geoms[g][4] for g in order])
        bound = radius + 0.5 * np.sqrt(self._g_len2) if order else radius
        sphere = (
            bound[self._p_first] + bound[self._p_second] + self.margin
            if pairs else np.zeros(0)
        )
        self._p_sphere2 = sphere * sphere
        # geometries grouped by frame (0 = fixed base; contiguous slices), stacked (start; dir)
        self._frame_groups: list[tuple[int, slice, FloatArray]] = []
        for f in sorted(set(self._g_frame.tolist())):
            idx = np.flatnonzero(self._g_frame == f)
            local = np.vstack([self._g_start[idx], self._g_dir[idx]])
            sl = slice(int(idx[0]), int(idx[-1]) + 1)
            self._frame_groups.append((int(f), sl, local))

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags, shape ``(n,)``: ``False`` only where no checked pair can be in contact.

        Parameters
        ----------
        q : ndarray of shape (n, dof)
            One chunk of configurations (no chunking is done here).
        """
        n = q.shape[0]
        if self.unfiltered_pairs:
            return np.ones(n, dtype=bool)
        out = np.zeros(n, dtype=bool)
        if n == 0 or not self._pairs:
            return out
        frames = self.kinematics.frames(np.ascontiguousarray(q.T))
        n_geoms = len(self._g_len2)
        # world capsules, geometry-major: start/direction[g, r, :]
        start = np.empty((n_geoms, 3, n))
        direction = np.empty((n_geoms, 3, n))
        rot_t = np.empty((3, 3, n))  # rot_t[c, r] = R[r][c]
        for f, sl, local in self._frame_groups:
            k = sl.stop - sl.start
            if f == 0:  # fixed base: constant
                start[sl] = local[:k, :, None]
                direction[sl] = local[k:, :, None]
                continue
            fr, fo = frames[f - 1]
            for r in range(3):
                for c in range(3):
                    rot_t[c, r] = fr[r][c]
            # one gemm places all capsules of this frame: (2 G_f, 3) @ (3, 3 n)
            placed = (local @ rot_t.reshape(3, 3 * n)).reshape(2 * k, 3, n)
            start[sl] = placed[:k]
            for r in range(3):
                start[sl, r] += fo[r]
            direction[sl] = placed[k:]
        centre = start + 0.5 * direction
        # cheap cull on the capsules' bounding spheres, all pairs and configurations at once
        p1, p2 = self._p_first, self._p_second
        dist2 = (centre[p1, 0] - centre[p2, 0]) ** 2
        dist2 += (centre[p1, 1] - centre[p2, 1]) ** 2
        dist2 += (centre[p1, 2] - centre[p2, 2]) ** 2
        kk, bb = np.nonzero(dist2 <= self._p_sphere2[:, None])
        if kk.size == 0:
            return out
        g1, g2 = p1[kk], p2[kk]
        d2 = _segment_d2_lower(  # rows (m, 3) of the near (pair, configuration) entries
            start[g1, :, bb], direction[g1, :, bb], self._g_len2[g1],
            start[g2, :, bb], direction[g2, :, bb], self._g_len2[g2],
        )
        out[bb[d2 <= self._p_reach2[kk]]] = True
        return out



def select_collision_pairs(reduced_model: Any, geom_model: Any) -> int:
    """Remove, in place, the pairs of ``geom_model`` whose geometries share a parent joint.

    Parameters
    ----------
    reduced_model : pinocchio.Model
        The reduced model (locked joints removed); only used for its joint names.
    geom_model : pinocchio.GeometryModel
        The reduced geometry model, with the SRDF's disabled pairs already removed.

    Returns
    -------
    int
        Number of rigid pairs removed.
    """
    geoms = geom_model.geometryObjects
    keep = []
    removed = 0
    for pair in geom_model.collisionPairs:
        if geoms[pair.first].parentJoint == geoms[pair.second].parentJoint:
            removed += 1
        else:
            keep.append((int(pair.first), int(pair.second)))
    geom_model.removeAllCollisionPairs()
    import pinocchio as pin

    for a, b in keep:
        geom_model.addCollisionPair(pin.CollisionPair(a, b))
    return removed


class _PreFilter(Protocol):
    """A conservative batched pre-filter (:class:`CapsuleFilter`, the world's box filter)."""

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags ``(n,)`` for one chunk ``q`` of shape ``(n, dof)``: ``False`` only where
        certainly free."""
        ...


class BatchedCollisionCheck:
    """Exact batched checking of a pinocchio geometry model's pairs behind an optional filter.

    The batching shared by the self-collision model (:class:`PinocchioCollision`) and the
    robot–world model (:class:`tango_planner.robots.world.WorldCollision`): input checks,
    chunking, the pre-filter pass, the C++ ``computeCollisionsInParallel`` call on the
    configurations the filter cannot prove free, and the per-configuration reference loop.
    Subclasses validate with :meth:`_check_batching`, build their geometry model, then call
    :meth:`_init_batching`.
    """

    model: Any
    geom_model: Any
    n_threads: int
    chunk: int
    min_filter_batch: int
    filter: _PreFilter | None
    _pairs: tuple[tuple[str, str], ...]

    @staticmethod
    def _check_batching(n_threads: int, chunk: int) -> None:
        """Raise :class:`ConfigError` for ``n_threads`` or ``chunk`` below 1."""
        if n_threads < 1:
            raise ConfigError(f"n_threads must be >= 1, got {n_threads}")
        if chunk < 1:
            raise ConfigError(f"chunk must be >= 1, got {chunk}")

    def _init_batching(self, model: Any, geom_model: Any, pairs: tuple[tuple[str, str], ...],
                       pre_filter: _PreFilter | None, *, n_threads: int, chunk: int,
                       min_filter_batch: int) -> None:
        """Keep the models and settings; allocate pinocchio's pool and scratch data."""
        import pinocchio as pin

        self._pin = pin
        self.model = model
        self.geom_model = geom_model
        self._pairs = pairs
        self.filter = pre_filter
        self.n_threads = int(n_threads)
        self.chunk = int(chunk)
        self.min_filter_batch = int(min_filter_batch)
        self._dof = int(model.nq)
        self._pool = pin.GeometryPool(model, geom_model, self.n_threads)
        self._data = model.createData()
        self._gdata = pin.GeometryData(geom_model)
        # pinocchio's pool and data are scratch space: serialise concurrent callers
        self._lock = threading.Lock()

    @property
    def n_pairs(self) -> int:
        """Number of geometry pairs checked."""
        return len(self._pairs)

    @property
    def pairs(self) -> tuple[tuple[str, str], ...]:
        """Names of the checked geometry pairs, in pinocchio's order."""
        return self._pairs

    def _check(self, q: FloatArray) -> FloatArray:
        q = np.asarray(q, dtype=np.float64)
        if q.ndim != 2 or q.shape[1] != self._dof:
            raise InputError(
                f"expected configurations of shape (n, {self._dof}), got {q.shape}"
            )
        if not np.all(np.isfinite(q)):
            raise InputError("configurations contain NaN or inf")
        return q

    def _exact(self, block: FloatArray) -> NDArray[np.bool_]:
        res = self._pin.computeCollisionsInParallel(
            self.n_threads, self._pool, np.asfortranarray(block.T), True, False
        )
        return np.asarray(res, dtype=bool)

    def _exact_chunks(self, q: FloatArray, out: NDArray[np.bool_]) -> NDArray[np.bool_]:
        """``out[:] =`` the exact flags of every configuration, chunk by chunk (lock held)."""
        for s in range(0, q.shape[0], self.chunk):
            out[s : s + self.chunk] = self._exact(q[s : s + self.chunk])
        return out

    def in_collision(self, q: FloatArray) -> NDArray[np.bool_]:
        """Collision flags, shape ``(n,)`` for ``q`` of shape ``(n, dof)``.

        Exact: configurations the pre-filter cannot prove free are checked by the coal narrow
        phase on every checked pair; ``True`` when at least one pair is in contact or
        penetrating. Equal to :meth:`in_collision_loop`.

        Raises
        ------
        InputError
            Wrong shape or non-finite values.
        """
        q = self._check(q)
        n = q.shape[0]
        out = np.zeros(n, dtype=bool)
        if self.n_pairs == 0 or n == 0:
            return out
        with self._lock:
            if self.filter is None or n < self.min_filter_batch:
                return self._exact_chunks(q, out)
            todo = np.concatenate([
                s + np.flatnonzero(self.filter.maybe_colliding(q[s : s + self.chunk]))
                for s in range(0, n, self.chunk)
            ])
            # the undecided configurations go to C++ in full chunks (fewer thread start-ups)
            for s in range(0, todo.size, self.chunk):
                idx = todo[s : s + self.chunk]
                out[idx] = self._exact(q[idx])
        return out

    def in_collision_exact(self, q: FloatArray) -> NDArray[np.bool_]:
        """Like :meth:`in_collision` but without the pre-filter (every configuration in C++).

        Raises
        ------
        InputError
            Wrong shape or non-finite values.
        """
        q = self._check(q)
        out = np.zeros(q.shape[0], dtype=bool)
        if self.n_pairs == 0:
            return out
        with self._lock:
            return self._exact_chunks(q, out)

    def in_collision_loop(self, q: FloatArray) -> NDArray[np.bool_]:
        """Reference implementation: one ``pinocchio.computeCollisions`` call per configuration.

        Same answer as :meth:`in_collision` (used by the tests and the benchmark).

        Raises
        ------
        InputError
            Wrong shape or non-finite values.
        """
        q = self._check(q)
        out = np.zeros(q.shape[0], dtype=bool)
        if self.n_pairs == 0:
            return out
        with self._lock:
            for i, qi in enumerate(q):
                out[i] = self._pin.computeCollisions(
                    self.model, self._data, self.geom_model, self._gdata, qi, False
                )
        return out

    def colliding_pairs(self, q: FloatArray) -> list[tuple[str, str]]:
        """Names of the checked pairs in collision at one configuration ``q`` of shape ``(dof,)``.

        Raises
        ------
        InputError
            ``q`` does not have ``dof`` finite values.
        """
        q2 = self._check(np.asarray(q, dtype=np.float64).reshape(1, -1))
        if self.n_pairs == 0:
            return []
        with self._lock:
            self._pin.computeCollisions(
                self.model, self._data, self.geom_model, self._gdata, q2[0], False
            )
            return [self._pairs[k] for k, res in enumerate(self._gdata.collisionResults)
                    if res.isCollision()]


class PinocchioCollision(BatchedCollisionCheck):
    """Self-collision model over the movable collision pairs of a reduced pinocchio model.

    Implements the :class:`~tango_planner.robots.robot.CollisionModel` protocol; the batched
    checks (:meth:`in_collision`, :meth:`in_collision_exact`, :meth:`in_collision_loop`) and
    :meth:`colliding_pairs` come from :class:`BatchedCollisionCheck`.

    Parameters
    ----------
    model : pinocchio.Model
        Reduced kinematic model; its configuration is the robot's active joints (``nq == dof``).
    geom_model : pinocchio.GeometryModel
        Reduced collision geometry with the pairs to check (see :func:`select_collision_pairs`).
    kinematics : SerialChainKinematics, optional
        The reduced model's chain; enables the conservative capsule pre-filter (same answers,
        faster). ``None`` checks every configuration exactly.
    n_threads : int
        C++ threads used by :meth:`in_collision` (≥ 1). Results do not depend on it.
    chunk : int
        Configurations per pre-filter pass and per C++ call (≥ 1).
    margin : float
        Inflation of the pre-filter capsules in m (≥ 0; speed only, never the answer).
    min_filter_batch : int
        Batches smaller than this skip the pre-filter (its fixed cost, about 0.7 ms per call,
        exceeds the exact check of a few configurations).

    Raises
    ------
    ConfigError
        ``n_threads`` or ``chunk`` below 1, negative ``margin``, or a model with ``nq != nv``
        (continuous joints).
    """

    filter: CapsuleFilter | None

    def __init__(
        self,
        model: Any,
        geom_model: Any,
        *,
        kinematics: SerialChainKinematics | None = None,
        n_threads: int = 1,
        chunk: int = DEFAULT_COLLISION_CHUNK,
        margin: float = DEFAULT_MARGIN,
        min_filter_batch: int = DEFAULT_MIN_FILTER_BATCH,
    ) -> None:
        self._check_batching(n_threads, chunk)
        if model.nq != model.nv:
            raise ConfigError(
                f"collision model needs nq == nv, got nq={model.nq}, nv={model.nv}"
            )
        # checked here too: without kinematics there is no pre-filter to check it
        if not (isinstance(margin, (int, float, np.integer, np.floating))
                and not isinstance(margin, bool) and margin >= 0.0):
            raise ConfigError(f"margin must be a number >= 0, got {margin!r}")
        names = [g.name for g in geom_model.geometryObjects]
        pairs = tuple((names[p.first], names[p.second]) for p in geom_model.collisionPairs)
        self.kinematics = kinematics
        pre_filter = (
            None if kinematics is None
            else CapsuleFilter(kinematics, model, geom_model, margin=margin)
        )
        self._init_batching(model, geom_model, pairs, pre_filter, n_threads=n_threads,
                            chunk=chunk, min_filter_batch=min_filter_batch)

    @property
    def base_frame(self) -> str | None:
        """Name of the root link (the first body frame fixed to the universe), if any."""
        pin = self._pin
        for f in self.model.frames:
            if f.type == pin.FrameType.BODY and int(f.parentJoint) == 0:
                return str(f.name)
        return None
