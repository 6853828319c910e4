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

0. **Sphere-first test** (one thread, once ``spheres_after`` configurations have been checked;
   :class:`~tango_planner.robots.spheres.SphereSelfFilter`): per pair, the links' sphere covers,
   separating planes and surface points (compiled kernel) prove most (configuration, pair)
   entries apart and most colliding configurations in contact; coal (step 2) checks only the
   entries left (panda7, uniform samples: 2 % of configurations reach coal, 3.9 % collide).
   Without numba the numpy sphere test runs, then the capsules of step 1 on what it leaves.
1. **Conservative capsule pre-filter** (numpy, batched; optional). Every collision geometry is
   enclosed in a capsule fitted once to its vertices (box corners, mesh vertices; a capsule is
   convex, so it contains the hull of the points it contains), inflated by ``margin``. The
   batched kinematic chain places the capsules (:class:`ChainCapsules`, shared with the
   robot–world check), and a lower bound of the segment–segment distance
   decides, per configuration, whether some pair's capsules may touch (first a bounding-sphere
   cull over all pairs and configurations at once, then the segment test on the survivors). A
   configuration whose capsules are all apart is certainly free; the rest go to step 2. On
   uniform ``panda4`` samples about 10 % of configurations pass on (about 5 % collide). The
   filter costs about 2–3 µs per configuration plus about 0.7 ms per call, the exact check about
   0.15 ms per configuration (panda4), so batches below ``min_filter_batch`` (8) skip it.
2. **Exact check**: with one thread, ``pinocchio.computeCollision`` on the filter's candidate
   pairs of each configuration only (after ``updateGeometryPlacements``; the pairs the capsules
   prove apart are skipped), stopping at the first contact; with more threads, pinocchio's C++
   ``computeCollisionsInParallel`` over a ``GeometryPool`` on every pair of the configurations
   the filter passes on.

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

import itertools
import threading
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.robots.capsules import CAPSULE_FITS, Capsule, _rotate_row, bounding_capsule

if TYPE_CHECKING:
    from tango_planner.robots.kinematics import SerialChainKinematics
    from tango_planner.robots.spheres import SphereSelfFilter

__all__ = [
    "CAPSULE_FITS",
    "DEFAULT_COLLISION_CHUNK",
    "DEFAULT_MARGIN",
    "DEFAULT_MIN_FILTER_BATCH",
    "BatchedCollisionCheck",
    "Capsule",
    "CapsuleFilter",
    "ChainCapsules",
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
#: Models with more pairs than this use the pre-filter on every batch, however small (the
#: exact check of one configuration of a 256-object world block, 4 096 pairs, costs more than
#: the filter's fixed cost).
SMALL_BATCH_MAX_PAIRS = 512
#: Segments are treated as parallel below this ``sin² θ``.
_PARALLEL_SIN2 = 1e-10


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


class ChainCapsules:
    """Bounding capsules of geometries hung on a serial chain, placed for batches of ``q``.

    The part of the pre-filters shared by self-collision (:class:`CapsuleFilter`) and the
    robot–world check (:mod:`tango_planner.robots.world`): each geometry's
    :func:`bounding_capsule`, expressed in the rotated joint frame ``F_i`` of its chain joint
    (see :mod:`~tango_planner.robots.kinematics`), grouped by frame so that one matrix product
    per frame places all its capsules.

    Parameters
    ----------
    kinematics : SerialChainKinematics
        Chain of the reduced model.
    model : pinocchio.Model
        Reduced model (for joint names).
    objects : sequence of (key, pinocchio.GeometryObject)
        The geometries, each under a sortable key (a geometry id, a position).

    Attributes
    ----------
    keys : tuple
        Keys of the geometries with a capsule on the chain (or the fixed base), grouped by frame:
        row ``i`` of every array below is ``keys[i]``.
    position : dict
        Key → row.
    missing : list
        Keys of geometries without a bounding capsule (unsupported coal type).
    off_chain : list of (key, str, str)
        ``(key, geometry name, joint name)`` of geometries on a joint that is not in the chain.
    frame : ndarray of int of shape (G,)
        0 for the fixed base, ``i + 1`` for chain joint ``i``.
    radius, len2, bound : ndarray of shape (G,)
        Capsule radius, squared segment length, and radius of a bounding sphere about the
        segment's midpoint (m, m², m).
    """

    def __init__(self, kinematics: SerialChainKinematics, model: Any,
                 objects: Sequence[tuple[Any, Any]]) -> None:
        self.kinematics = kinematics
        chain_index = {j.name: i for i, j in enumerate(kinematics.joints)}
        entries: dict[Any, tuple[int, FloatArray, FloatArray, float]] = {}
        self.missing: list[Any] = []
        self.off_chain: list[tuple[Any, str, str]] = []
        for key, obj in objects:
            cap = bounding_capsule(obj)
            joint = int(obj.parentJoint)
            if cap is None:
                self.missing.append(key)
            elif joint == 0:
                entries[key] = (0, cap.a, cap.b - cap.a, cap.radius)
            elif model.names[joint] not in chain_index:
                self.off_chain.append((key, str(obj.name), str(model.names[joint])))
            else:
                ci = chain_index[model.names[joint]]
                r0 = kinematics.joints[ci].axis_frame
                r0 = np.eye(3) if r0 is None else r0
                a, b = r0.T @ cap.a, r0.T @ cap.b
                entries[key] = (ci + 1, a, b - a, cap.radius)
        self.keys = tuple(sorted(entries, key=lambda k: (entries[k][0], k)))
        self.position = {k: i for i, k in enumerate(self.keys)}
        self.frame = np.array([entries[k][0] for k in self.keys], dtype=np.intp)
        self.start = np.array([entries[k][1] for k in self.keys]).reshape(-1, 3)
        self.direction = np.array([entries[k][2] for k in self.keys]).reshape(-1, 3)
        self.len2 = np.einsum("ij,ij->i", self.direction, self.direction)
        self.radius = np.array([entries[k][3] for k in self.keys], dtype=np.float64)
        self.bound = self.radius + 0.5 * np.sqrt(self.len2)
        # per frame: (frame, contiguous slice of rows, stacked local (start; direction))
        self._groups: list[tuple[int, slice, FloatArray]] = []
        for f in sorted(set(self.frame.tolist())):
            idx = np.flatnonzero(self.frame == f)
            sl = slice(int(idx[0]), int(idx[-1]) + 1)
            self._groups.append((int(f), sl, np.vstack([self.start[sl], self.direction[sl]])))

    def __len__(self) -> int:
        return len(self.keys)

    def place(self, q: FloatArray) -> tuple[FloatArray, FloatArray]:
        """World segment start points and directions, each of shape ``(G, 3, n)``.

        Parameters
        ----------
        q : ndarray of shape (n, dof)
            One chunk of configurations.
        """
        n = q.shape[0]
        n_geoms = len(self.keys)
        start = np.empty((n_geoms, 3, n))
        direction = np.empty((n_geoms, 3, n))
        if n_geoms == 0 or n == 0:
            return start, direction
        frames = self.kinematics.frames(np.ascontiguousarray(q.T))
        for f, sl, local in self._groups:
            k = sl.stop - sl.start
            if f == 0:  # fixed base: constant
                start[sl] = local[:k, :, None]
                direction[sl] = local[k:, :, None]
                continue
            fr, fo = frames[f - 1]
            # rows R[r] · local by broadcasting, not a BLAS product: OpenBLAS threads spin on
            # such thin products and burn ~20x the CPU time of the work itself
            for r in range(3):
                placed = _rotate_row(local, fr[r], n)
                start[sl, r] = placed[:k]
                start[sl, r] += fo[r]
                direction[sl, r] = placed[k:]
        return start, direction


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
        objs = geom_model.geometryObjects
        pair_ids = [(int(p.first), int(p.second)) for p in geom_model.collisionPairs]
        gids = list(dict.fromkeys(g for ids in pair_ids for g in ids))
        self.capsules = caps = ChainCapsules(kinematics, model, [(g, objs[g]) for g in gids])
        if caps.off_chain:
            _, geom_name, joint_name = caps.off_chain[0]
            raise ConfigError(f"geometry {geom_name!r} hangs on joint {joint_name!r}, "
                              "which is not in the kinematic chain")
        pos = caps.position
        self.unfiltered_pairs = [k for k, ids in enumerate(pair_ids)
                                 if any(g not in pos for g in ids)]
        kept = [k for k, ids in enumerate(pair_ids) if all(g in pos for g in ids)]
        pairs = [pair_ids[k] for k in kept]
        #: index in ``geom_model.collisionPairs`` of each filtered pair
        self._p_index = np.array(kept, dtype=np.intp)
        #: filtered index of each pair of ``geom_model.collisionPairs`` (-1: unfiltered)
        self._filtered_of = np.full(len(pair_ids), -1, dtype=np.intp)
        self._filtered_of[self._p_index] = np.arange(len(kept))
        self._n_pairs = len(pairs)
        self._p_first = np.array([pos[a] for a, _ in pairs], dtype=np.intp)
        self._p_second = np.array([pos[b] for _, b in pairs], dtype=np.intp)
        reach = caps.radius[self._p_first] + caps.radius[self._p_second] + self.margin
        self._p_reach2 = reach * reach
        sphere = caps.bound[self._p_first] + caps.bound[self._p_second] + self.margin
        self._p_sphere2 = sphere * sphere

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
        rows, _ = self._near(q)
        out[rows] = True
        return out

    def pair_candidates(self, q: FloatArray
                        ) -> tuple[NDArray[np.bool_], NDArray[np.intp], NDArray[np.intp]] | None:
        """The (configuration, pair) entries whose capsules may touch, for one chunk.

        Returns
        -------
        sure : ndarray of bool of shape (n,)
            All ``False`` (capsules prove nothing in collision).
        rows, pairs : ndarray of int of shape (m,)
            Configuration row and index in ``geom_model.collisionPairs`` of every entry; every
            pair in contact at a configuration is among its entries. ``None`` when some pair
            has no capsule (then every pair of every configuration is a candidate).
        """
        if self.unfiltered_pairs:
            return None
        rows, kk = self._near(q)
        return np.zeros(q.shape[0], dtype=bool), rows, self._p_index[kk]

    def entries_near(self, q: FloatArray, rows: NDArray[np.intp], pairs: NDArray[np.intp]
                     ) -> NDArray[np.bool_]:
        """Flags ``(m,)`` of given entries: ``False`` only where the capsules of pair
        ``pairs[e]`` (index in ``geom_model.collisionPairs``) are certainly apart at
        configuration ``q[rows[e]]`` (the segment test, without the bounding-sphere cull).

        Parameters
        ----------
        q : ndarray of shape (n, dof)
            One chunk of configurations.
        rows, pairs : ndarray of int of shape (m,)
            The entries.
        """
        out = np.ones(rows.size, dtype=bool)
        kk = self._filtered_of[pairs]  # -1: a pair without capsules stays near
        sel = np.flatnonzero(kk >= 0)
        if sel.size == 0:
            return out
        kk = kk[sel]
        used, bb = np.unique(rows[sel], return_inverse=True)
        start, direction = self.capsules.place(q[used])
        g1, g2 = self._p_first[kk], self._p_second[kk]
        len2 = self.capsules.len2
        d2 = _segment_d2_lower(
            start[g1, :, bb], direction[g1, :, bb], len2[g1],
            start[g2, :, bb], direction[g2, :, bb], len2[g2],
        )
        out[sel] = d2 <= self._p_reach2[kk]
        return out

    def _near(self, q: FloatArray) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        """Rows and filtered-pair indices of the entries whose capsules may touch."""
        n = q.shape[0]
        empty = np.zeros(0, dtype=np.intp)
        if n == 0 or not self._n_pairs:
            return empty, empty
        start, direction = self.capsules.place(q)
        centre = start + 0.5 * direction
        # cheap cull on the capsules' bounding spheres, all pairs and configurations at once
        p1, p2 = self._p_first, self._p_second
        dist2 = (centre[p1, 0] - centre[p2, 0]) ** 2
        dist2 += (centre[p1, 1] - centre[p2, 1]) ** 2
        dist2 += (centre[p1, 2] - centre[p2, 2]) ** 2
        kk, bb = np.nonzero(dist2 <= self._p_sphere2[:, None])
        if kk.size == 0:
            return empty, empty
        g1, g2 = p1[kk], p2[kk]
        len2 = self.capsules.len2
        d2 = _segment_d2_lower(  # rows (m, 3) of the near (pair, configuration) entries
            start[g1, :, bb], direction[g1, :, bb], len2[g1],
            start[g2, :, bb], direction[g2, :, bb], len2[g2],
        )
        near = d2 <= self._p_reach2[kk]
        return bb[near], kk[near]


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
    """A conservative batched pre-filter (:class:`CapsuleFilter`, the world's filters).

    A filter may also have ``classify(q) -> (maybe, sure)`` (the world's sphere filter,
    :class:`~tango_planner.robots.spheres.SphereWorldFilter`): ``sure`` flags configurations it
    proves in collision; they are answered without the exact check.
    """

    def maybe_colliding(self, q: FloatArray) -> NDArray[np.bool_]:
        """Flags ``(n,)`` for one chunk ``q`` of shape ``(n, dof)``: ``False`` only where
        certainly free."""
        ...


def _no_cached_guess(gdata: Any) -> None:
    """Make every collision request of ``gdata`` start GJK from coal's default guess.

    pinocchio's ``GeometryData`` enables coal's cached GJK guess: each pair's narrow phase
    starts from the previous call's result, so the answer at a contact within a few µm
    (a penetration of 1.7 µm, seen) depended on which configurations that scratch had checked
    before. Without the cache the answer is a function of the configuration alone (equal for
    the pool, the loop and the per-pair path, whatever the batch, chunk or thread count).
    """
    with warnings.catch_warnings():  # the flag is deprecated in coal 3, and still read
        warnings.simplefilter("ignore", DeprecationWarning)
        for req in gdata.collisionRequests:
            req.enable_cached_gjk_guess = False


@dataclass
class _Scratch:
    """One thread's pinocchio scratch: the pool of the parallel check (lazy), Data and
    GeometryData."""

    pool: Any
    data: Any
    gdata: Any


class BatchedCollisionCheck:
    """Exact batched checking of a pinocchio geometry model's pairs behind an optional filter.

    The batching shared by the self-collision model (:class:`PinocchioCollision`) and the
    robot–world model (:class:`tango_planner.robots.world.WorldCollision`): input checks,
    chunking, the pre-filter pass, the C++ ``computeCollisionsInParallel`` call on the
    configurations the filter cannot prove free, and the per-configuration reference loop.
    Subclasses validate with :meth:`_check_batching`, build their geometry model, then call
    :meth:`_init_batching`.

    Thread-safe without a lock, as pinocchio's Model/Data split: the models and the pre-filter
    are shared and only read; each calling thread gets its own scratch (``GeometryPool``,
    ``Data``, ``GeometryData``) on its first check, so concurrent callers never share one.
    """

    model: Any
    geom_model: Any
    n_threads: int
    chunk: int
    min_filter_batch: int
    filter: _PreFilter | None
    _pairs: tuple[tuple[str, str], ...]
    #: With one thread, send only the filter's candidate pairs to coal (``False``: every pair
    #: of the configurations the filter cannot decide, in the C++ pool; same answers).
    per_pair: bool = True

    @staticmethod
    def _check_batching(n_threads: int, chunk: int, margin: float) -> None:
        """Raise :class:`ConfigError` for ``n_threads`` or ``chunk`` below 1, or a ``margin``
        that is not a number ≥ 0."""
        if n_threads < 1:
            raise ConfigError(f"n_threads must be >= 1, got {n_threads}")
        if chunk < 1:
            raise ConfigError(f"chunk must be >= 1, got {chunk}")
        if not (isinstance(margin, (int, float, np.integer, np.floating))
                and not isinstance(margin, bool) and margin >= 0.0):
            raise ConfigError(f"margin must be a number >= 0, got {margin!r}")

    def _init_batching(self, model: Any, geom_model: Any, pairs: tuple[tuple[str, str], ...],
                       pre_filter: _PreFilter | None, *, n_threads: int, chunk: int,
                       min_filter_batch: int) -> None:
        """Keep the (shared, read-only) models and settings; scratch is made per thread."""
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
        # pinocchio's Model/Data split: the models above are shared by every caller; the pool
        # and the Data/GeometryData written by each check are per-thread scratch
        self._local = threading.local()

    def _scratch(self) -> _Scratch:
        """This thread's pinocchio scratch (made on its first check)."""
        scratch: _Scratch | None = getattr(self._local, "scratch", None)
        if scratch is None:
            pin = self._pin
            scratch = _Scratch(pool=None, data=self.model.createData(),
                               gdata=pin.GeometryData(self.geom_model))
            _no_cached_guess(scratch.gdata)
            self._local.scratch = scratch
        return scratch

    def _pool(self) -> Any:
        """This thread's ``GeometryPool`` (made on its first exact batch: it copies the models
        and holds one ``GeometryData`` per thread, so paths that do not need it never pay)."""
        scratch = self._scratch()
        if scratch.pool is None:
            scratch.pool = self._pin.GeometryPool(self.model, self.geom_model, self.n_threads)
            for gdata in scratch.pool.getGeometryDatas():
                _no_cached_guess(gdata)
        return scratch.pool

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
            self.n_threads, self._pool(), np.asfortranarray(block.T), True, False
        )
        return np.asarray(res, dtype=bool)

    def _exact_chunks(self, q: FloatArray, out: NDArray[np.bool_]) -> NDArray[np.bool_]:
        """``out[:] =`` the exact flags of every configuration, chunk by chunk (no pairs: no
        call, ``out`` as given)."""
        if self.n_pairs == 0:
            return out
        for s in range(0, q.shape[0], self.chunk):
            out[s : s + self.chunk] = self._exact(q[s : s + self.chunk])
        return out

    def _compute_one(self, qi: FloatArray) -> tuple[bool, Any]:
        """``pinocchio.computeCollisions`` at one configuration: (any contact, this thread's
        GeometryData holding the per-pair results)."""
        sc = self._scratch()
        hit = self._pin.computeCollisions(self.model, sc.data, self.geom_model, sc.gdata, qi,
                                          False)
        return bool(hit), sc.gdata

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
        if self.filter is None or (n < self.min_filter_batch
                                   and self.n_pairs <= SMALL_BATCH_MAX_PAIRS):
            return self._exact_chunks(q, out)
        candidates = self._pair_source()
        if candidates is not None and self.n_threads == 1 and self.per_pair:
            if self._in_collision_pairs(q, out, candidates):
                return out
        classify = getattr(self.filter, "classify", None)
        parts = []
        for s in range(0, n, self.chunk):
            if classify is None:
                maybe = self.filter.maybe_colliding(q[s : s + self.chunk])
            else:  # a three-way filter also proves some configurations in collision
                maybe, sure = classify(q[s : s + self.chunk])
                out[s : s + self.chunk] = sure
                maybe = maybe & ~sure
            parts.append(s + np.flatnonzero(maybe))
        todo = np.concatenate(parts)
        # the undecided configurations go to C++ in full chunks (fewer thread start-ups)
        for s in range(0, todo.size, self.chunk):
            idx = todo[s : s + self.chunk]
            out[idx] = self._exact(q[idx])
        return out

    def _pair_source(self) -> Callable[[FloatArray], Any] | None:
        """The function naming each chunk's candidate pairs for the per-pair exact path
        (``None``: the filter names none)."""
        got: Callable[[FloatArray], Any] | None = getattr(self.filter, "pair_candidates", None)
        return got

    def _in_collision_pairs(self, q: FloatArray, out: NDArray[np.bool_],
                            candidates: Callable[[FloatArray], Any]) -> bool:
        """``out[:] =`` the flags of ``q``, the filter naming the candidate pairs of each
        configuration and only those going to coal (one ``computeCollision`` per pair, on the
        placements of ``updateGeometryPlacements``: the narrow phase and request of the full
        check, on a subset of pairs that contains every pair in contact). Returns ``False``
        (``out`` untouched) when the filter cannot name pairs for this batch."""
        pin = self._pin
        sc = self._scratch()
        model, geom, data, gdata = self.model, self.geom_model, sc.data, sc.gdata
        update, collide = pin.updateGeometryPlacements, pin.computeCollision

        def row_collides(qr: FloatArray, ks: list[int]) -> bool:
            update(model, data, geom, gdata, qr)
            return any(collide(geom, gdata, k) for k in ks)

        return check_candidates(q, out, self.chunk, candidates, row_collides)

    def in_collision_exact(self, q: FloatArray) -> NDArray[np.bool_]:
        """Like :meth:`in_collision` but without the pre-filter (every configuration in C++).

        Raises
        ------
        InputError
            Wrong shape or non-finite values.
        """
        q = self._check(q)
        return self._exact_chunks(q, np.zeros(q.shape[0], dtype=bool))

    def in_collision_loop(self, q: FloatArray) -> NDArray[np.bool_]:
        """Reference implementation: one ``pinocchio.computeCollisions`` call per configuration.

        Same answer as :meth:`in_collision` (used by the tests and the benchmark).

        Raises
        ------
        InputError
            Wrong shape or non-finite values.
        """
        q = self._check(q)
        if self.n_pairs == 0:
            return np.zeros(q.shape[0], dtype=bool)
        return np.array([self._compute_one(qi)[0] for qi in q], dtype=bool).reshape(-1)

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
        _, gdata = self._compute_one(q2[0])
        return [self._pairs[k] for k, res in enumerate(gdata.collisionResults)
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
    sphere_first : bool
        With one thread, test the pairs' sphere covers before their capsules
        (:class:`~tango_planner.robots.spheres.SphereSelfFilter`, from the
        ``spheres_after``-th checked configuration on; same answers, faster). ``False``: the
        capsules alone.
    spheres_after : int
        Configurations checked with the capsules alone before the covers are computed.

    Raises
    ------
    ConfigError
        ``n_threads`` or ``chunk`` below 1, negative ``margin``, or a model with ``nq != nv``
        (continuous joints).

    Attributes
    ----------
    sphere_filter : SphereSelfFilter or None
        The sphere-first test in front of :attr:`filter` (``None``: off, or no chain).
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
        sphere_first: bool = True,
        spheres_after: int | None = None,
    ) -> None:
        self._check_batching(n_threads, chunk, margin)
        if model.nq != model.nv:
            raise ConfigError(
                f"collision model needs nq == nv, got nq={model.nq}, nv={model.nv}"
            )
        names = [g.name for g in geom_model.geometryObjects]
        pairs = tuple((names[p.first], names[p.second]) for p in geom_model.collisionPairs)
        self.kinematics = kinematics
        pre_filter = (
            None if kinematics is None
            else CapsuleFilter(kinematics, model, geom_model, margin=margin)
        )
        self._init_batching(model, geom_model, pairs, pre_filter, n_threads=n_threads,
                            chunk=chunk, min_filter_batch=min_filter_batch)
        self.sphere_filter: SphereSelfFilter | None = None
        if sphere_first and pre_filter is not None and pairs:
            from tango_planner.robots.spheres import GRID_AFTER, SphereSelfFilter

            self.sphere_filter = SphereSelfFilter(
                self, pre_filter, margin=margin,
                spheres_after=GRID_AFTER if spheres_after is None else spheres_after)

    def _pair_source(self) -> Callable[[FloatArray], Any] | None:
        """The sphere test's candidate pairs when it is on, else the capsules'."""
        if self.sphere_filter is not None:
            return self.sphere_filter.pair_candidates
        return super()._pair_source()

    @property
    def base_frame(self) -> str | None:
        """Name of the root link (the first body frame fixed to the universe), if any."""
        pin = self._pin
        for f in self.model.frames:
            if f.type == pin.FrameType.BODY and int(f.parentJoint) == 0:
                return str(f.name)
        return None


def check_candidates(q: FloatArray, out: NDArray[np.bool_], chunk: int,
                     candidates: Callable[[FloatArray], Any],
                     row_collides: Callable[[FloatArray, list[int]], bool]) -> bool:
    """The exact stage behind a filter, shared by the self and the world checks: ``out[:] =``
    the flags of ``q`` ``(n, dof)``, chunk by chunk; a configuration the filter proves in
    collision is set, and each one it cannot decide is set by ``row_collides(q_row, pairs)``
    on its candidate pairs (sorted, :func:`candidate_groups`). Returns ``False`` (``out``
    partly written, to be overwritten) when the filter cannot name pairs for a chunk."""
    for s in range(0, q.shape[0], chunk):
        qc = q[s : s + chunk]
        got = candidates(qc)
        if got is None:
            return False
        sure, rows, pairs = got
        hit = out[s : s + chunk]
        hit[:] = sure
        if rows.size == 0:
            continue
        for r, ks in candidate_groups(rows, pairs):
            if not hit[r] and row_collides(qc[r], ks):
                hit[r] = True
    return True


def candidate_groups(rows: NDArray[np.int64], pairs: NDArray[np.int64]
                     ) -> list[tuple[int, list[int]]]:
    """The candidate pairs of a filter grouped by configuration: ``(row, [pair, ...])`` in
    increasing row order, each row's pairs sorted (the exact stages of the self and the world
    checks walk them so, one placement update per row)."""
    order = np.lexsort((pairs, rows))
    rows, pairs = rows[order], pairs[order]
    cut = np.flatnonzero(rows[1:] != rows[:-1]) + 1
    bounds = np.concatenate([[0], cut, [rows.size]]).tolist()
    row_list, pair_list = rows.tolist(), pairs.tolist()
    return [(row_list[a], pair_list[a:b]) for a, b in itertools.pairwise(bounds)]
